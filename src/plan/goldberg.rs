//! Goldberg's shortest-plan search on a monotone step function (Goldberg,
//! Algorithmica 10, 1993; as summarised in `papers/INDEX.md`).
//!
//! Let `W₁` be the widest open interval whose image is a single rest, and
//! `W_{i+1}` the widest open interval (a run of consecutive steps) whose
//! image spans less than `W_i`. A set of rests spanning `s` can be finished in
//! `i` actions iff `s < W_i`: it fits strictly inside an interval of width
//! `W_i`, and conversely a minimal covering run of steps of a rotated set
//! contains its first and last steps, so its image has the same span. The
//! plan is recovered backwards, each set centred in its interval, so the slack
//! `(|J_i| − span)/2` is the angle margin of that action.

use super::angle_steps::{AngleSteps, mod_period};
use super::{PlanError, PlanStep};

/// One level of the search: the widest run of steps `first..=last` (lifted
/// indices) with image span below the previous level.
#[derive(Clone, Debug)]
pub struct Level {
    /// First step of the run.
    pub first: usize,
    /// Last step of the run (lifted: may exceed the step count).
    pub last: usize,
    /// Width of the run.
    pub width: f64,
    /// Span of its image.
    pub image_span: f64,
}

/// The widest run of consecutive steps whose image spans less than `bound`
/// (`None` bound: the image must be a single rest).
fn widest_run(sf: &AngleSteps, bound: Option<f64>, tol: f64) -> Option<Level> {
    let n = sf.len();
    let mut best: Option<Level> = None;
    let mut end = 0usize; // exclusive lifted end, monotone in start
    for start in 0..n {
        if end < start {
            end = start;
        }
        let fits = |last: usize| -> bool {
            if last >= start + n {
                return false;
            }
            match bound {
                None => {
                    let o1 = sf.steps[start % n];
                    let o2 = sf.steps[last % n];
                    o1.is_single()
                        && (last == start
                            || (o1 == o2 && (start..=last).all(|j| sf.steps[j % n] == o1)))
                }
                Some(b) => sf.last_lifted(last) - sf.first_lifted(start) < b - 3.0 * tol,
            }
        };
        while end < start + n && fits(end) {
            end += 1;
        }
        if end > start {
            let last = end - 1;
            let width = sf.break_lifted(last + 1) - sf.break_lifted(start);
            let span = sf.last_lifted(last) - sf.first_lifted(start);
            if best.as_ref().is_none_or(|b| {
                width > b.width + tol || (width > b.width - tol && span < b.image_span)
            }) {
                best = Some(Level {
                    first: start,
                    last,
                    width,
                    image_span: span,
                });
            }
        }
    }
    best
}

/// Goldberg's levels until the set of all rests fits.
pub fn levels(sf: &AngleSteps, tol: f64) -> Result<Vec<Level>, PlanError> {
    let (_, initial_span) = sf.all_rests_arc();
    let mut out: Vec<Level> = Vec::new();
    if sf.rests.len() == 1 {
        return Ok(out);
    }
    loop {
        let bound = out.last().map(|l| l.width);
        let lvl = widest_run(sf, bound, tol).ok_or(PlanError::NoPlan {
            reason: "no interval of the transfer function has a single outcome".into(),
        })?;
        if let Some(prev) = out.last()
            && lvl.width <= prev.width + tol
        {
            return Err(PlanError::NoPlan {
                reason: format!(
                    "the widest interval stopped growing at {:.6} rad after {} levels",
                    prev.width,
                    out.len()
                ),
            });
        }
        let done = initial_span < lvl.width - 3.0 * tol;
        out.push(lvl);
        if done {
            return Ok(out);
        }
        if out.len() > 4 * sf.len() + 8 {
            return Err(PlanError::NoPlan {
                reason: "search did not converge".into(),
            });
        }
    }
}

/// The shortest plan: relative jaw rotations `Δ_i` (the first action is at
/// angle 0) with predicted sets and margins.
pub fn shortest_plan(sf: &AngleSteps, tol: f64) -> Result<Vec<PlanStep>, PlanError> {
    let lv = levels(sf, tol)?;
    let (mut lo, mut span) = sf.all_rests_arc();
    let mut steps = vec![PlanStep {
        shift: 0.0,
        state_lo: lo,
        state_span: span,
        margin: f64::INFINITY,
    }];
    for l in lv.iter().rev() {
        let j_lo = sf.break_lifted(l.first);
        let j_width = l.width;
        let mid_j = j_lo + j_width / 2.0;
        let mid_s = lo + span / 2.0;
        let mut shift = mod_period(mid_j - mid_s, sf.period);
        if shift > sf.period / 2.0 {
            shift -= sf.period;
        }
        let margin = (j_width - span) / 2.0;
        let (a, s) = sf.image(lo + shift, span, tol).ok_or(PlanError::NoPlan {
            reason: "a planned set lands within the tolerance of a break".into(),
        })?;
        lo = a;
        span = s;
        steps.push(PlanStep {
            shift,
            state_lo: lo,
            state_span: span,
            margin,
        });
    }
    Ok(steps)
}
