//! The f64 step function the planners search: breaks and rests as angles,
//! with a monotone lifting of the outcomes so that image spans are plain
//! differences.

use std::f64::consts::TAU;

use crate::geom::Point;
use crate::mech::{Outcome, StepFunction};

/// A step function on `[0, T)` with angles in radians.
#[derive(Clone, Debug)]
pub struct AngleSteps {
    /// Period `T = 2π/k`.
    pub period: f64,
    /// Symmetry order `k`.
    pub symmetry: u32,
    /// Break angles in `[0, T)`, increasing.
    pub breaks: Vec<f64>,
    /// Rest angles in `[0, T)`, increasing.
    pub rests: Vec<f64>,
    /// Outcome of each step (rest indices).
    pub steps: Vec<Outcome>,
    /// Lifted angle of each step's first outcome (non-decreasing over the steps).
    pub first_lift: Vec<f64>,
    /// Lifted angle of each step's last outcome.
    pub last_lift: Vec<f64>,
}

fn angle(p: &Point<f64>) -> f64 {
    let a = p.y.atan2(p.x);
    if a < 0.0 { a + TAU } else { a }
}

fn modp(x: f64, t: f64) -> f64 {
    let r = x.rem_euclid(t);
    if r >= t { 0.0 } else { r }
}

impl AngleSteps {
    /// Convert a vector step function.
    pub fn from_step_function(sf: &StepFunction<f64>) -> AngleSteps {
        let period = TAU / sf.symmetry as f64;
        let breaks: Vec<f64> = sf.breaks.iter().map(|b| modp(angle(b), period)).collect();
        let rests: Vec<f64> = sf.rests.iter().map(|r| modp(angle(r), period)).collect();
        let n = sf.steps.len();
        let mut first_lift = Vec::with_capacity(n);
        let mut last_lift = Vec::with_capacity(n);
        let mut cur = rests[sf.steps[0].first];
        // put the first outcome in [B0 − T/2, B0 + T/2) so lifted values stay near their steps
        while cur < breaks[0] - period / 2.0 {
            cur += period;
        }
        while cur >= breaks[0] + period / 2.0 {
            cur -= period;
        }
        let mut prev_rest = sf.steps[0].first;
        for (j, o) in sf.steps.iter().enumerate() {
            if j > 0 {
                cur += modp(rests[o.first] - rests[prev_rest], period);
            }
            first_lift.push(cur);
            let last = cur + modp(rests[o.last] - rests[o.first], period);
            last_lift.push(last);
            cur = last;
            prev_rest = o.last;
        }
        AngleSteps {
            period,
            symmetry: sf.symmetry,
            breaks,
            rests,
            steps: sf.steps.clone(),
            first_lift,
            last_lift,
        }
    }

    /// Number of steps.
    pub fn len(&self) -> usize {
        self.breaks.len()
    }

    /// `true` when there are no steps.
    pub fn is_empty(&self) -> bool {
        self.breaks.is_empty()
    }

    /// Lifted break `j` (any integer `j ≥ 0`): `breaks[j mod N] + ⌊j/N⌋·T`.
    pub fn break_lifted(&self, j: usize) -> f64 {
        let n = self.len();
        self.breaks[j % n] + (j / n) as f64 * self.period
    }

    /// Lifted first outcome of lifted step `j`: the outcome lifting gains one
    /// period per turn (the function is monotone of degree one).
    pub fn first_lifted(&self, j: usize) -> f64 {
        let n = self.len();
        self.first_lift[j % n] + (j / n) as f64 * self.period
    }

    /// Lifted last outcome of lifted step `j`.
    pub fn last_lifted(&self, j: usize) -> f64 {
        let n = self.len();
        self.last_lift[j % n] + (j / n) as f64 * self.period
    }

    /// Width of step `j`.
    pub fn step_width(&self, j: usize) -> f64 {
        self.break_lifted(j + 1) - self.break_lifted(j)
    }

    /// The step containing angle `x` (any real); `None` when `x` is within
    /// `tol` of a break.
    pub fn locate(&self, x: f64, tol: f64) -> Option<usize> {
        let x = modp(x, self.period);
        let n = self.len();
        let idx = self.breaks.partition_point(|&b| b <= x);
        let j = (idx + n - 1) % n;
        let d_lo = modp(x - self.breaks[j], self.period);
        let d_hi = self.step_width(j) - d_lo;
        if d_lo < tol || d_hi < tol {
            None
        } else {
            Some(j)
        }
    }

    /// Image of the arc `[lo, lo + span]` (`0 ≤ span < T`): `(a, s)` with `a`
    /// the first outcome angle in `[0, T)` and `s` the span of the outcome
    /// arc; `None` if an end of the arc is within `tol` of a break.
    pub fn image(&self, lo: f64, span: f64, tol: f64) -> Option<(f64, f64)> {
        self.image_with(lo, span, tol, true)
    }

    /// As [`AngleSteps::image`] but without replacing an image of every rest
    /// by the smallest arc covering them (Chen–Ierardi keeps its anchor).
    pub fn image_raw(&self, lo: f64, span: f64, tol: f64) -> Option<(f64, f64)> {
        self.image_with(lo, span, tol, false)
    }

    fn image_with(&self, lo: f64, span: f64, tol: f64, normalize: bool) -> Option<(f64, f64)> {
        let j1 = self.locate(lo, tol)?;
        let off = modp(lo - self.breaks[j1], self.period);
        let target = off + span;
        let base = self.breaks[j1];
        let mut jj = j1;
        while self.break_lifted(jj + 1) - base <= target {
            jj += 1;
            if jj > j1 + 2 * self.len() {
                return None;
            }
        }
        let from_lo = target - (self.break_lifted(jj) - base);
        let to_hi = self.break_lifted(jj + 1) - base - target;
        if from_lo < tol || to_hi < tol {
            return None;
        }
        if normalize && jj + 1 >= j1 + self.len() {
            // The arc meets every step: its image is every rest.
            return Some(self.all_rests_arc());
        }
        let a = self.first_lifted(j1);
        let b = self.last_lifted(jj);
        Some((modp(self.rests[self.steps[j1].first], self.period), b - a))
    }

    /// Angular distance from `x` to the nearer end of the step containing it.
    pub fn slack(&self, x: f64) -> (f64, f64) {
        let x = modp(x, self.period);
        let n = self.len();
        let idx = self.breaks.partition_point(|&b| b <= x);
        let j = (idx + n - 1) % n;
        let d_lo = modp(x - self.breaks[j], self.period);
        (d_lo, self.step_width(j) - d_lo)
    }

    /// The smallest arc containing every rest: `(start angle, span)`.
    pub fn all_rests_arc(&self) -> (f64, f64) {
        let r = &self.rests;
        if r.len() == 1 {
            return (r[0], 0.0);
        }
        let mut best_gap = -1.0;
        let mut best_i = 0;
        for i in 0..r.len() {
            let next = r[(i + 1) % r.len()];
            let gap = modp(next - r[i], self.period);
            let gap = if gap == 0.0 { self.period } else { gap };
            if gap > best_gap {
                best_gap = gap;
                best_i = (i + 1) % r.len();
            }
        }
        (r[best_i], self.period - best_gap)
    }
}

/// `x mod t` in `[0, t)`.
pub fn mod_period(x: f64, t: f64) -> f64 {
    modp(x, t)
}
