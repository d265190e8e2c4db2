//! Certified angles on the circle `ℝ / (2π/k)` of an exact step function:
//! the maximal intervals without equilibrium (half-steps) as exact gap
//! vectors, `α`, `⌈L/α⌉` decided exactly or by enclosures, and a certified
//! executor that runs a plan (or repeated basic actions) on the exact step
//! function.
//!
//! The executor never computes the angle of a rest or a break: a relative
//! jaw rotation `Δ` (an exact rational, e.g. the binary value of an f64
//! plan angle difference) is bracketed by two exact directions
//! `angle(lo) < Δ < angle(hi)` ([`enclosure::dir_enclosure`]); the rest
//! rotated by both is located by exact predicates, and the image is certain
//! when both land strictly inside the same step with no break between them.
//! A bracket that straddles a break is retried at higher precision and, if
//! still open, reported as undecided — never guessed.

use std::collections::BTreeSet;

use crate::exact::enclosure::{self, RInterval};
use crate::exact::{Dir, Rational};
use crate::geom::{QPoint, canonical_mod, cmp_angle, same_direction};
use crate::mech::{Outcome, StepFunction, arc_contains};

/// `L = 2π/k`, enclosed.
pub(crate) fn period(k: u32, bits: u32) -> RInterval {
    let k = if k == 0 { 1 } else { k };
    enclosure::pi(bits + 3).scale(&Rational::from_frac(2, k as i64).unwrap_or(Rational::ONE))
}

/// `j` when the angle of `v` is exactly `j·π/4` (`j ∈ 0..8`). By Niven's
/// theorem these are the only rational multiples of π whose tangent is
/// rational (or infinite), so for every other rational vector the angle
/// divided by π is irrational.
pub(crate) fn quarter_pi_multiple(v: &QPoint) -> Option<u32> {
    let (x, y) = (&v.x, &v.y);
    let (sx, sy) = (x.sign(), y.sign());
    use crate::exact::Sign::*;
    match (sx, sy) {
        (Positive, Zero) => Some(0),
        (Zero, Positive) => Some(2),
        (Negative, Zero) => Some(4),
        (Zero, Negative) => Some(6),
        _ if x == y => Some(if sx == Positive { 1 } else { 5 }),
        _ if x == &-y => Some(if sy == Positive { 3 } else { 7 }),
        _ => None,
    }
}

/// An enclosure of the angle of `v` in `[0, 2π)` (exact multiples of π/4
/// come out as enclosures of `j·π/4` too; use [`quarter_pi_multiple`] to
/// know them exactly).
pub(crate) fn angle(v: &QPoint, bits: u32) -> RInterval {
    enclosure::angle_of(&v.x, &v.y, bits).unwrap_or_else(|| RInterval::point(Rational::ZERO))
}

/// `b · conj(a)`: a vector whose angle is `angle(b) − angle(a)`.
pub(crate) fn rel(a: &QPoint, b: &QPoint) -> QPoint {
    QPoint::new(
        &(&a.x * &b.x) + &(&a.y * &b.y),
        &(&a.x * &b.y) - &(&a.y * &b.x),
    )
}

/// `p` rotated by the direction `d` (complex product).
pub(crate) fn rotate(p: &QPoint, d: &Dir) -> QPoint {
    QPoint::new(
        &(&p.x * d.x()) - &(&p.y * d.y()),
        &(&p.x * d.y()) + &(&p.y * d.x()),
    )
}

/// `⌈x⌉` of a rational as `i64` (saturating).
pub(crate) fn ceil_i64(x: &Rational) -> i64 {
    let f = (-x).floor();
    i64::try_from(-f).unwrap_or(i64::MAX)
}

/// The maximal open intervals without equilibrium of a step function whose
/// rests lie in their steps (push, squeeze): the gaps between consecutive
/// equilibria (rests and breaks, i.e. local minima and maxima), each as an
/// exact vector whose angle in `(0, 2π/k)` is the gap length.
#[derive(Clone, Debug)]
pub(crate) struct HalfSteps {
    /// Symmetry order (period `2π/k`).
    pub k: u32,
    /// Equilibria in angular order (representatives), with `true` for rests.
    pub equilibria: Vec<(QPoint, bool)>,
    /// `gaps[i]`: from `equilibria[i]` to `equilibria[i+1]` (cyclic).
    pub gaps: Vec<QPoint>,
    /// Index of a longest gap (`α`).
    pub alpha: usize,
    /// How many gaps have exactly that length.
    pub alpha_ties: usize,
    /// Index of the longest gap strictly shorter than `α`, if any.
    pub second: Option<usize>,
}

impl HalfSteps {
    /// Build from an exact step function.
    pub fn new(sf: &StepFunction<Rational>) -> Option<HalfSteps> {
        let k = sf.symmetry;
        let mut eq: Vec<(QPoint, bool)> = sf
            .rests
            .iter()
            .map(|r| (canonical_mod(r, k), true))
            .collect();
        for b in &sf.breaks {
            let b = canonical_mod(b, k);
            if !eq.iter().any(|(e, _)| same_direction(e, &b)) {
                eq.push((b, false));
            }
        }
        eq.sort_by(|a, b| cmp_angle(&a.0, &b.0));
        let m = eq.len();
        if m < 2 {
            return None;
        }
        let gaps: Vec<QPoint> = (0..m)
            .map(|i| canonical_mod(&rel(&eq[i].0, &eq[(i + 1) % m].0), k))
            .collect();
        let mut alpha = 0usize;
        for i in 1..m {
            if cmp_angle(&gaps[i], &gaps[alpha]) == std::cmp::Ordering::Greater {
                alpha = i;
            }
        }
        let alpha_ties = gaps
            .iter()
            .filter(|g| same_direction(g, &gaps[alpha]))
            .count();
        let mut second: Option<usize> = None;
        for i in 0..m {
            if cmp_angle(&gaps[i], &gaps[alpha]) == std::cmp::Ordering::Less
                && second
                    .is_none_or(|s| cmp_angle(&gaps[i], &gaps[s]) == std::cmp::Ordering::Greater)
            {
                second = Some(i);
            }
        }
        Some(HalfSteps {
            k,
            equilibria: eq,
            gaps,
            alpha,
            alpha_ties,
            second,
        })
    }

    /// The longest gap's vector.
    pub fn alpha_vec(&self) -> &QPoint {
        &self.gaps[self.alpha]
    }

    /// `true` when the longest gap starts at a rest: it is a right
    /// half-step `r(a)`, and basic actions rotate by `+(α − μ)`.
    pub fn alpha_is_right(&self) -> bool {
        self.equilibria[self.alpha].1
    }

    /// `⌈L/α⌉` with `L = 2π/k`: exact when `α` is a multiple of π/4,
    /// otherwise by enclosures of growing precision up to `max_bits`
    /// (`L/α` is then irrational, so some precision decides). Returns the
    /// value and the bits used (`0` for exact).
    pub fn ceil_period_over_alpha(&self, max_bits: u32) -> Option<(i64, u32)> {
        let a = self.alpha_vec();
        if let Some(j) = quarter_pi_multiple(a) {
            if j == 0 {
                return None;
            }
            // L/α = (8/k) / j.
            let r = Rational::from_frac(8, (self.k * j) as i64)?;
            return Some((ceil_i64(&r), 0));
        }
        ceil_ratio(&period(self.k, max_bits), a, max_bits)
    }
}

/// `⌈X/α⌉` for an enclosure `x` of a positive `X` (precision `x_bits`) and
/// the angle of `a`, escalating the angle precision up to `max_bits`.
pub(crate) fn ceil_ratio(x: &RInterval, a: &QPoint, max_bits: u32) -> Option<(i64, u32)> {
    let mut bits = 32u32;
    loop {
        let b = bits.min(max_bits);
        let al = angle(a, b);
        let xb = x.clone();
        if al.lo.sign() == crate::exact::Sign::Positive {
            let lo = &xb.lo / &al.hi;
            let hi = &xb.hi / &al.lo;
            let (cl, ch) = (ceil_i64(&lo), ceil_i64(&hi));
            if cl == ch {
                return Some((cl, b));
            }
        }
        if b >= max_bits {
            return None;
        }
        bits *= 2;
    }
}

/// What running a plan on the exact step function gave.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum PlanVerdict {
    /// Every initial orientation ends at this rest (up to the symmetry).
    Oriented {
        /// Rest index.
        rest: usize,
    },
    /// More than one rest remains possible.
    NotOriented {
        /// The possible rests.
        remaining: Vec<usize>,
    },
    /// Action `action` (from 0) could not be decided at the top precision.
    Undecided {
        /// Index of the action.
        action: usize,
    },
    /// A plan angle is not finite.
    BadAngle {
        /// Index of the action.
        action: usize,
    },
}

/// The certified executor on an exact step function.
pub(crate) struct Executor<'a> {
    sf: &'a StepFunction<Rational>,
    max_bits: u32,
}

impl<'a> Executor<'a> {
    /// An executor with precision up to `max_bits`.
    pub fn new(sf: &'a StepFunction<Rational>, max_bits: u32) -> Self {
        Executor {
            sf,
            max_bits: max_bits.max(64),
        }
    }

    fn outcome_set(&self, o: Outcome, out: &mut BTreeSet<usize>) {
        let r = self.sf.rests.len();
        if r == 0 {
            return;
        }
        let mut i = o.first % r;
        for _ in 0..r {
            out.insert(i);
            if i == o.last % r {
                break;
            }
            i = (i + 1) % r;
        }
    }

    /// The rests possible after the first action from an unknown orientation:
    /// every step's outcome.
    pub fn initial_state(&self) -> BTreeSet<usize> {
        let mut s = BTreeSet::new();
        for o in &self.sf.steps {
            self.outcome_set(*o, &mut s);
        }
        s
    }

    /// The step whose open arc contains `p` (`None` exactly at a break).
    fn locate_strict(&self, p: &QPoint) -> Option<usize> {
        let n = self.sf.breaks.len();
        let k = self.sf.symmetry;
        (0..n).find(|&j| arc_contains(&self.sf.breaks[j], &self.sf.breaks[(j + 1) % n], p, k))
    }

    fn image_at(
        &self,
        state: &BTreeSet<usize>,
        delta: &Rational,
        bits: u32,
    ) -> Option<BTreeSet<usize>> {
        let (lo, hi) = enclosure::dir_enclosure(delta, bits);
        let k = self.sf.symmetry;
        let mut out = BTreeSet::new();
        for &r in state {
            let rest = self.sf.rests.get(r)?;
            let (plo, phi) = (rotate(rest, &lo), rotate(rest, &hi));
            let j = self.locate_strict(&plo)?;
            if self.locate_strict(&phi)? != j {
                return None;
            }
            if self
                .sf
                .breaks
                .iter()
                .any(|b| arc_contains(&plo, &phi, b, k))
            {
                return None;
            }
            self.outcome_set(self.sf.steps[j], &mut out);
        }
        Some(out)
    }

    /// The possible rests after rotating the jaw by `delta` (radians,
    /// exact) and applying it, from the possible rests `state`; `None` when
    /// undecided at the top precision.
    pub fn apply(&self, state: &BTreeSet<usize>, delta: &Rational) -> Option<BTreeSet<usize>> {
        let mut bits = 64u32;
        loop {
            if let Some(s) = self.image_at(state, delta, bits) {
                return Some(s);
            }
            if bits >= self.max_bits {
                return None;
            }
            bits = (bits * 2).min(self.max_bits);
        }
    }

    /// Run a plan given as world jaw directions (radians; each f64 taken as
    /// its exact binary value).
    pub fn run_plan(&self, angles: &[f64]) -> PlanVerdict {
        let mut state = self.initial_state();
        let mut prev: Option<Rational> = None;
        for (i, &a) in angles.iter().enumerate() {
            let Some(beta) = Rational::from_f64(a) else {
                return PlanVerdict::BadAngle { action: i };
            };
            if let Some(p) = &prev {
                let delta = &beta - p;
                match self.apply(&state, &delta) {
                    Some(s) => state = s,
                    None => return PlanVerdict::Undecided { action: i },
                }
            }
            prev = Some(beta);
        }
        verdict(state)
    }

    /// Repeat the basic action "rotate by `delta`, apply" after one first
    /// action until one rest remains; `Ok(N)` is the total number of
    /// applications, `Err` the verdict when that does not happen within
    /// `cap` applications (or is undecided).
    pub fn run_basic(&self, delta: &Rational, cap: usize) -> Result<usize, PlanVerdict> {
        let mut state = self.initial_state();
        let mut n = 1usize;
        while state.len() > 1 {
            if n >= cap {
                return Err(PlanVerdict::NotOriented {
                    remaining: state.into_iter().collect(),
                });
            }
            state = self
                .apply(&state, delta)
                .ok_or(PlanVerdict::Undecided { action: n })?;
            n += 1;
        }
        Ok(n)
    }
}

fn verdict(state: BTreeSet<usize>) -> PlanVerdict {
    if state.len() == 1 {
        PlanVerdict::Oriented {
            rest: state.into_iter().next().unwrap_or(0),
        }
    } else {
        PlanVerdict::NotOriented {
            remaining: state.into_iter().collect(),
        }
    }
}

/// f64 view of an enclosure's midpoint (for humans).
pub(crate) fn mid_f64(x: &RInterval) -> f64 {
    x.mid().to_f64()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mech::{Action, TransferFunction};

    fn tf(pts: &[(i64, i64)], c: (i64, i64), action: Action) -> StepFunction<Rational> {
        let hull = pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        TransferFunction::new(action, hull, QPoint::from_ints(c.0, c.1))
            .unwrap()
            .steps
    }

    #[test]
    fn rectangle_half_steps_are_quarter_pi_and_ceil_is_exact() {
        let sf = tf(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], (0, 0), Action::Push);
        let hs = HalfSteps::new(&sf).unwrap();
        // period π; gaps: atan(1/2) and π/2 − atan(1/2); α = π/2 − atan(1/2) ≈ 1.107
        assert_eq!(hs.gaps.len(), 4);
        let (c, _) = hs.ceil_period_over_alpha(200).unwrap();
        assert_eq!(c, 3); // π / 1.107 = 2.84
        let sq = tf(&[(-1, -1), (1, -1), (1, 1), (-1, 1)], (0, 0), Action::Push);
        let hs = HalfSteps::new(&sq).unwrap();
        assert_eq!(quarter_pi_multiple(hs.alpha_vec()), Some(1));
        assert_eq!(hs.ceil_period_over_alpha(200), Some((2, 0)));
    }

    #[test]
    fn executor_runs_a_two_push_rectangle_plan() {
        let sf = tf(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], (0, 0), Action::Push);
        let ex = Executor::new(&sf, 200);
        assert_eq!(ex.initial_state().len(), 2);
        // Rests at 0 and π/2 (period π). Rotating by π/4: rest 0 → π/4 lies
        // in the step of π/2? break at atan(1/2) ≈ 0.46 < π/4 ≈ 0.785 < π−0.46: yes.
        let v = ex.run_plan(&[0.0, std::f64::consts::FRAC_PI_4]);
        assert!(matches!(v, PlanVerdict::Oriented { .. }), "{v:?}");
        let v1 = ex.run_plan(&[0.0]);
        assert!(matches!(v1, PlanVerdict::NotOriented { .. }));
    }
}
