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

/// Where Chen–Ierardi's method stops applying, the caller is pointed to the
/// planner that handles every monotone step function.
const USE_GOLDBERG: &str = "use the Goldberg planner (`--planner goldberg`), whose search handles any monotone step function";

fn unsupported(reason: String) -> PlanError {
    PlanError::Unsupported {
        reason: format!("{reason}; {USE_GOLDBERG}"),
    }
}

/// Chen–Ierardi plan: relative rotations and predicted sets.
///
/// The set of possible orientations is kept as an arc `[b, a]` ending at the
/// anchor `a` (right half-step; mirrored for a left one). A basic action keeps
/// `a` and strictly raises `b` unless `b` is itself a rest whose half-step on
/// the rotation side has the longest length `α` (a tie, e.g. on a mirror-
/// symmetric part, or the push-squeeze function of any part whose rests come in
/// pairs half a turn apart): then the basic action fixes both ends, and the
/// stretching lemma (Chen–Ierardi Lemma 2.5, eccentricity paper §3 after
/// Lemma 2) is applied: one action that maps `[b, a]` onto a shorter arc
/// `[v, v']`, after which the next basic action is taken *relative to the
/// anchor* — rotated by `a − v'` more — so that `v'` lands back on `a` and `v`
/// on `b + δ` (`δ` the shortening), with `μ < δ` so that `b + δ + α − μ` lies
/// beyond `r(b)`. Each stretch-plus-basic pair therefore raises `b` strictly,
/// and the plan ends after finitely many actions. Where no stretching action
/// exists (the lemma is proved for push functions only), the planner returns
/// [`PlanError::Unsupported`].
pub fn basic_action_plan(sf: &AngleSteps, tol: f64) -> Result<Vec<PlanStep>, PlanError> {
    let hs = half_steps(sf).map_err(|e| match e {
        PlanError::Unsupported { reason } => unsupported(reason),
        e => e,
    })?;
    let (alpha, right, rot) = basic_rotation(sf, tol)?;
    let mu = alpha - rot;
    let dir = if right { 1.0 } else { -1.0 };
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
    // Rests fixed by every basic action: their half-step on the rotation side
    // is (up to `tol`) the longest one.
    let mut fixed = vec![false; r];
    for (j, &(l, rr)) in hs.iter().enumerate() {
        let side = if right { rr } else { l };
        if side >= alpha - tol {
            fixed[sf.steps[j].first] = true;
        }
    }
    let mut steps = vec![PlanStep {
        shift: 0.0,
        state_lo: lo,
        state_span: span,
        margin: f64::INFINITY,
    }];
    let limit = 4 * r + 8;
    // Rotation still owed to bring the anchor end back onto `a` after a
    // stretching action, and the `μ` of the next basic action.
    let mut pending: Option<(f64, f64)> = None;
    while !(r == 1 || is_single(sf, lo, span)) {
        if steps.len() > limit {
            return Err(unsupported(format!(
                "basic and stretching actions did not orient the part within {limit} actions"
            )));
        }
        let far = nearest_rest(sf, if right { lo } else { lo + span });
        let stuck = pending.is_none() && fixed[far] && far != a;
        let basic = if stuck {
            None
        } else {
            let (correction, m) = pending.unwrap_or((0.0, mu));
            let shift = correction + dir * (alpha - m);
            sf.image_raw(lo + shift, span, tol).map(|im| (shift, im))
        };
        let (shift, im, stretched) = match basic {
            Some((shift, im)) => (shift, im, false),
            None => {
                let (shift, im) = stretch(sf, lo, span, tol).ok_or_else(|| {
                    unsupported(format!(
                        "no stretching action shortens the {span:.6}-rad arc of possible orientations \
                         (Chen–Ierardi's stretching lemma is proved for push functions only)"
                    ))
                })?;
                (shift, im, true)
            }
        };
        let m = margin(sf, lo + shift, span);
        steps.push(PlanStep {
            shift,
            state_lo: im.0,
            state_span: im.1,
            margin: m,
        });
        pending = if stretched {
            // Put the image's anchor end back on `a` with the next action,
            // and keep that action's overshoot `μ` below the shortening `δ`.
            let anchor_end = if right { im.0 + im.1 } else { im.0 };
            let delta = span - im.1;
            Some((
                signed_mod(sf.rests[a] - anchor_end, sf.period),
                mu.min(delta / 2.0),
            ))
        } else {
            None
        };
        lo = im.0;
        span = im.1;
    }
    Ok(steps)
}

fn is_single(sf: &AngleSteps, _lo: f64, span: f64) -> bool {
    span == 0.0 || sf.rests.len() == 1
}

/// `x mod t` in `[−t/2, t/2)`.
fn signed_mod(x: f64, t: f64) -> f64 {
    let m = mod_period(x, t);
    if m >= t / 2.0 { m - t } else { m }
}

/// Index of the rest nearest to angle `x` (mod the period).
fn nearest_rest(sf: &AngleSteps, x: f64) -> usize {
    let mut best = (0usize, f64::INFINITY);
    for (i, &q) in sf.rests.iter().enumerate() {
        let d = signed_mod(x - q, sf.period).abs();
        if d < best.1 {
            best = (i, d);
        }
    }
    best.0
}

fn margin(sf: &AngleSteps, lo: f64, span: f64) -> f64 {
    let (a, _) = sf.slack(lo);
    let (_, b) = sf.slack(lo + span);
    a.min(b)
}

/// The stretching action: over every combinatorial placement of the arc
/// `[lo, lo + span]` — its lower end in step `j`, its upper end in step
/// `j + c` — the one whose image is shortest (ties: the most room), placed in
/// the middle of its feasible range; `None` when no placement shortens the
/// arc by more than `tol`.
fn stretch(sf: &AngleSteps, lo: f64, span: f64, tol: f64) -> Option<(f64, (f64, f64))> {
    let n = sf.len();
    let mut best: Option<(f64, (f64, f64), f64)> = None;
    for j in 0..n {
        for c in 0..=n {
            let jj = j + c;
            let x_lo = sf.break_lifted(j).max(sf.break_lifted(jj) - span);
            let x_hi = sf.break_lifted(j + 1).min(sf.break_lifted(jj + 1) - span);
            let room = x_hi - x_lo;
            if room <= 4.0 * tol {
                continue;
            }
            let shift = signed_mod((x_lo + x_hi) / 2.0 - lo, sf.period);
            let Some(im) = sf.image_raw(lo + shift, span, tol) else {
                continue;
            };
            if im.1 >= span - tol {
                continue;
            }
            let better = match &best {
                None => true,
                Some(b) => im.1 < b.1.1 - tol || (im.1 <= b.1.1 + tol && room > b.2),
            };
            if better {
                best = Some((shift, im, room));
            }
        }
    }
    best.map(|(s, im, _)| (s, im))
}
