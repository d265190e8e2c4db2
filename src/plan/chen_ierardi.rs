//! Chen and Ierardi's basic-action plan, as described in the eccentricity
//! paper (§3): after one action from any orientation, repeat the *basic
//! action* — rotate the gripper by `α − μ` (or `−(α − μ)` when the longest
//! half-step is a left one) and apply it — where `α` is the longest half-step
//! and `0 < μ` makes `α − μ` longer than every other half-step. Each basic
//! action removes the last possible orientation, so `m + 1` actions suffice
//! for `m` equilibria (Chen–Ierardi prove `m/2 + 1`). When the longest
//! half-step is not unique, the paper's "stretching lemma" inserts a special
//! action; here that action is found by searching the break-aligned shifts
//! for one that shrinks the set.

use super::angle_steps::{AngleSteps, mod_period};
use super::{PlanError, PlanStep};

/// Half-steps of a step function whose rests lie inside their steps:
/// `(left length, right length)` per step.
pub fn half_steps(sf: &AngleSteps) -> Result<Vec<(f64, f64)>, PlanError> {
    let n = sf.len();
    let mut out = Vec::with_capacity(n);
    for j in 0..n {
        let o = sf.steps[j];
        if !o.is_single() {
            return Err(PlanError::Unsupported {
                reason: format!(
                    "step {j} has several possible outcomes (a semi-stable point); Chen–Ierardi's half-steps are undefined there"
                ),
            });
        }
        let b0 = sf.break_lifted(j);
        let b1 = sf.break_lifted(j + 1);
        let r = sf.rests[o.first];
        let mut x = r;
        while x <= b0 {
            x += sf.period;
        }
        while x > b0 + sf.period {
            x -= sf.period;
        }
        if x >= b1 {
            return Err(PlanError::Unsupported {
                reason: format!(
                    "the outcome of step {j} lies outside the step (push-squeeze); basic actions need fixed points inside their steps"
                ),
            });
        }
        out.push((x - b0, b1 - x));
    }
    Ok(out)
}

/// Index of the rest `a` whose half-step is the longest.
pub fn anchor(sf: &AngleSteps, _tol: f64) -> Result<usize, PlanError> {
    let hs = half_steps(sf)?;
    let mut best = (0usize, -1.0);
    for (j, &(l, r)) in hs.iter().enumerate() {
        let m = l.max(r);
        if m > best.1 {
            best = (sf.steps[j].first, m);
        }
    }
    Ok(best.0)
}

/// The longest half-step `α`, whether it is a right one, and the basic
/// rotation `α − μ` with `μ` half the gap to the next shorter half-step.
pub fn basic_rotation(sf: &AngleSteps, tol: f64) -> Result<(f64, bool, f64), PlanError> {
    let hs = half_steps(sf)?;
    let mut all: Vec<(f64, bool)> = hs
        .iter()
        .flat_map(|&(l, r)| [(l, false), (r, true)])
        .collect();
    all.sort_by(|a, b| b.0.total_cmp(&a.0));
    let (alpha, right) = all[0];
    let second = all
        .iter()
        .map(|x| x.0)
        .find(|&x| x < alpha - tol)
        .unwrap_or(0.0);
    let mu = (alpha - second) / 2.0;
    Ok((alpha, right, alpha - mu))
}

/// Chen–Ierardi plan: relative rotations and predicted sets.
pub fn basic_action_plan(sf: &AngleSteps, tol: f64) -> Result<Vec<PlanStep>, PlanError> {
    let (_, right, rot) = basic_rotation(sf, tol)?;
    let shift = if right { rot } else { -rot };
    // The interval of possible orientations after the first action, as in
    // Lemma 2's proof: everything but the longest half-step, so it ends at `a`
    // (right half-step) or starts at `a` (left half-step).
    let a = anchor(sf, tol)?;
    let r = sf.rests.len();
    let (mut lo, mut span) = if r == 1 {
        (sf.rests[0], 0.0)
    } else if right {
        let next = (a + 1) % r;
        (
            sf.rests[next],
            mod_period(sf.rests[a] - sf.rests[next], sf.period),
        )
    } else {
        let prev = (a + r - 1) % r;
        (
            sf.rests[a],
            mod_period(sf.rests[prev] - sf.rests[a], sf.period),
        )
    };
    let mut steps = vec![PlanStep {
        shift: 0.0,
        state_lo: lo,
        state_span: span,
        margin: f64::INFINITY,
    }];
    let limit = 2 * sf.rests.len() + 4;
    let mut stalled = 0;
    while !(sf.rests.len() == 1 || is_single(sf, lo, span)) {
        if steps.len() > limit {
            return Err(PlanError::NoPlan {
                reason: format!("basic actions did not orient the part within {limit} actions"),
            });
        }
        let (a, s) = match sf.image_raw(lo + shift, span, tol) {
            Some(im) if stalled < 2 => im,
            _ => {
                // stretching action: best break-aligned shift
                let (best_shift, im) = stretch(sf, lo, span, tol).ok_or(PlanError::NoPlan {
                    reason: "no stretching action shrinks the set of orientations".into(),
                })?;
                stalled = 0;
                let m = margin(sf, lo + best_shift, span);
                steps.push(PlanStep {
                    shift: best_shift,
                    state_lo: im.0,
                    state_span: im.1,
                    margin: m,
                });
                lo = im.0;
                span = im.1;
                continue;
            }
        };
        if s >= span - tol && !is_single(sf, a, s) {
            stalled += 1;
        } else {
            stalled = 0;
        }
        let m = margin(sf, lo + shift, span);
        steps.push(PlanStep {
            shift,
            state_lo: a,
            state_span: s,
            margin: m,
        });
        lo = a;
        span = s;
    }
    Ok(steps)
}

fn is_single(sf: &AngleSteps, _lo: f64, span: f64) -> bool {
    span == 0.0 || sf.rests.len() == 1
}

fn margin(sf: &AngleSteps, lo: f64, span: f64) -> f64 {
    let (a, _) = sf.slack(lo);
    let (_, b) = sf.slack(lo + span);
    a.min(b)
}

/// The stretching action: among all placements of the set centred in a run of
/// consecutive steps wider than the set, the one whose image spans least
/// (ties: the most room).
fn stretch(sf: &AngleSteps, lo: f64, span: f64, tol: f64) -> Option<(f64, (f64, f64))> {
    let n = sf.len();
    let mut best: Option<(f64, (f64, f64), f64)> = None;
    for j in 0..n {
        for c in 1..=n {
            let width = sf.break_lifted(j + c) - sf.break_lifted(j);
            let room = width - span;
            if room <= 2.0 * tol {
                continue;
            }
            let target = sf.break_lifted(j) + room / 2.0;
            let shift = mod_period(target - lo, sf.period);
            if let Some(im) = sf.image(lo + shift, span, tol) {
                let better = match &best {
                    None => true,
                    Some(b) => im.1 < b.1.1 - tol || (im.1 <= b.1.1 + tol && room > b.2),
                };
                if im.1 < span - tol && better {
                    best = Some((shift, im, room));
                }
            }
        }
    }
    best.map(|(s, im, _)| (s, im))
}
