//! Turn a plan (from any source: pushproof's planners or a hand-written plan
//! file) into a certificate: the exact transfer function is re-derived from
//! the part (`mech`, exact path), the plan is executed on the exact set of
//! possible orientations, and every step records the hints that let `check`
//! verify it locally. Every certificate written is run through `check`
//! before it is returned.

mod landings;
pub mod toleranced;

use landings::Landings;

use std::time::{Duration, Instant};

use serde_json::Value;
use thiserror::Error;

use crate::check::landing::{Enclosed, left_room, position, right_room};
use crate::check::with_part::check_certificate_with_part;
use crate::check::{CheckReport, check_certificate, dir_text, orientations};
use crate::exact::Rational;
use crate::geom::{Part, Point, cmp_angle};
use crate::io::SourcedPart;
use crate::io::certificate_file::{
    CERTIFICATE_FORMAT, CERTIFICATE_VERSION, CertOutcome, CertStep, Certificate, ExactValue,
    Landing, OrientationEnclosure, RestRef,
};
use crate::mech::{Action, StepFunction, StepFunctionError, TransferFunction};

/// Enclosure precisions tried, in order, before a landing is declared not robust.
pub const PRECISIONS: [u32; 4] = [64, 128, 256, 512];

/// How far (radians) a plan's claimed f64 final orientation may be from the
/// exact one and still count as the same claim.
pub const CLAIM_TOLERANCE: f64 = 1e-6;

/// Why a plan cannot be certified.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum CertifyError {
    /// An angle is NaN, infinite, or beyond ±2^20 rad.
    #[error("angles[{0}] is not a finite angle within ±2^20 rad")]
    NonFinite(usize),
    /// The plan is empty.
    #[error("the plan has no actions")]
    Empty,
    /// The exact transfer function could not be built.
    #[error(transparent)]
    Transfer(#[from] StepFunctionError),
    /// A landing straddles a break at every precision tried.
    #[error("NOT ROBUST: step {step}: {reason}")]
    NotRobust {
        /// 1-based action.
        step: usize,
        /// Explanation.
        reason: String,
    },
    /// A shifted direction lands exactly on an unstable equilibrium.
    #[error("INVALID: step {step}: {reason}")]
    OnBreak {
        /// 1-based action.
        step: usize,
        /// Explanation.
        reason: String,
    },
    /// The plan leaves more than one orientation (beyond symmetry).
    #[error(
        "the plan does not orient the part: after {steps} actions, rests {first}..{last} of {total} remain possible (≈ {approx:?} rad)"
    )]
    NotOriented {
        /// Number of actions.
        steps: usize,
        /// First rest index.
        first: usize,
        /// Last rest index.
        last: usize,
        /// Number of rests.
        total: usize,
        /// Approximate remaining contact directions.
        approx: Vec<f64>,
    },
    /// The plan's claimed outcome is not the exact outcome.
    #[error(
        "the plan claims final orientation {claimed} rad, but exact execution gives {exact:?} rad"
    )]
    ClaimMismatch {
        /// Claimed value.
        claimed: f64,
        /// Exact outcome (approximations).
        exact: Vec<f64>,
    },
    /// certify and check disagree (a bug in pushproof; please report).
    #[error("internal error: the checker rejects the certificate certify wrote: {0}")]
    CheckerDisagrees(String),
}

/// A certificate and the checker's report on it.
#[derive(Clone, Debug)]
pub struct Certified {
    /// The certificate.
    pub certificate: Certificate,
    /// The checker's report (always valid).
    pub report: CheckReport,
}

fn ev(r: &Rational) -> ExactValue {
    ExactValue {
        exact: r.to_exact_string(),
        approx: r.to_f64(),
    }
}

/// The exact texts of a step function's rests and breaks, each made once
/// (a plan step names two rests and four breaks; most recur).
struct DirTexts<'a> {
    sf: &'a StepFunction<Rational>,
    rests: Vec<std::cell::OnceCell<String>>,
    breaks: Vec<std::cell::OnceCell<String>>,
}

impl<'a> DirTexts<'a> {
    fn new(sf: &'a StepFunction<Rational>) -> Self {
        DirTexts {
            sf,
            rests: vec![std::cell::OnceCell::new(); sf.rests.len()],
            breaks: vec![std::cell::OnceCell::new(); sf.breaks.len()],
        }
    }

    fn rest(&self, i: usize) -> String {
        self.rests[i]
            .get_or_init(|| dir_text(&self.sf.rests[i]))
            .clone()
    }

    fn brk(&self, j: usize) -> String {
        self.breaks[j]
            .get_or_init(|| dir_text(&self.sf.breaks[j]))
            .clone()
    }

    fn rest_ref(&self, i: usize) -> RestRef {
        RestRef {
            index: i,
            dir: self.rest(i),
        }
    }
}

/// Index of the rest after the largest gap (the smallest arc covering all rests starts there).
fn after_largest_gap(sf: &StepFunction<Rational>) -> usize {
    let r = &sf.rests;
    let n = r.len();
    if n == 1 {
        return 0;
    }
    let k = sf.symmetry;
    let mut best = 0usize;
    let mut best_gap = position(&r[1 % n], &r[0], k);
    for i in 1..n {
        let g = position(&r[(i + 1) % n], &r[i], k);
        if cmp_angle(&g, &best_gap) == std::cmp::Ordering::Greater {
            best_gap = g;
            best = i;
        }
    }
    (best + 1) % n
}

/// Per-step records (margins not yet filled in), the landings the margins
/// are measured at (per step: the step of the transfer function and the
/// enclosure of each end of the shifted set; `None` for the first action),
/// and the final run `(first, last)` of an exact execution.
struct Execution {
    steps: Vec<CertStep>,
    landings: Vec<Option<[(usize, Enclosed); 2]>>,
    first: usize,
    last: usize,
}

/// Execute the plan exactly, starting from the run of all rests that begins
/// at rest `start`; returns the per-step records and the final run.
fn execute(
    sf: &StepFunction<Rational>,
    texts: &DirTexts<'_>,
    landings_memo: &mut Landings<'_>,
    start: usize,
) -> Result<Execution, CertifyError> {
    let nr = sf.rests.len();
    let k = sf.symmetry;
    let mut first = start;
    let mut last = (first + nr - 1) % nr;
    let mut steps = vec![CertStep {
        step: 1,
        shift: None,
        first_lands: None,
        last_lands: None,
        state_first: texts.rest_ref(first),
        state_last: texts.rest_ref(last),
        margin: None,
    }];
    let mut landings = vec![None];
    for i in 1..landings_memo.deltas.len() {
        let step = i + 1;
        let (j1, e1, bits1) = landings_memo.land(i, first)?;
        let (j2, e2, bits2) = if first == last {
            (j1, e1.clone(), bits1)
        } else {
            landings_memo.land(i, last)?
        };
        let n = sf.breaks.len();
        let landing = |j: usize, bits: u32| Landing {
            step_index: j,
            from_break: texts.brk(j),
            to_break: texts.brk((j + 1) % n),
            bits,
        };
        let wraps = j1 == j2 && first != last && {
            // Both ends in one step: either in order (no wrap) or the shifted
            // run goes once round the circle (its image is every rest).
            let a = &sf.breaks[j1];
            cmp_angle(&position(&e1.hi, a, k), &position(&e2.lo, a, k))
                == std::cmp::Ordering::Greater
        };
        first = sf.steps[j1].first;
        last = if wraps {
            (first + nr - 1) % nr
        } else {
            sf.steps[j2].last
        };
        steps.push(CertStep {
            step,
            shift: Some(landings_memo.shifts[i].clone()),
            first_lands: Some(landing(j1, bits1)),
            last_lands: Some(landing(j2, bits2)),
            state_first: texts.rest_ref(first),
            state_last: texts.rest_ref(last),
            margin: None,
        });
        landings.push(Some([(j1, e1), (j2, e2)]));
    }
    Ok(Execution {
        steps,
        landings,
        first,
        last,
    })
}

/// Fill in each step's margin: the certified room between the shifted
/// set's ends and the breaks of the step they land in, measured exactly as
/// the checker measures it (so the floor written never exceeds its room).
fn fill_margins(sf: &StepFunction<Rational>, ex: &mut Execution) {
    let n = sf.breaks.len();
    let k = sf.symmetry;
    for (st, l) in ex.steps.iter_mut().zip(&ex.landings) {
        if let Some([(j1, e1), (j2, e2)]) = l {
            let room = Rational::min(
                &left_room(&sf.breaks[*j1], e1, k),
                &right_room(&sf.breaks[(*j2 + 1) % n], e2, k),
            );
            st.margin = Some(ev(&room.floor_dyadic(64)));
        }
    }
}

/// Starting rests to try, best first: the run after the largest gap (the
/// tightest arc), then the others by decreasing gap. The first action leaves
/// every rest possible; which rest the covering run starts at is only a
/// choice of representation, but the monotone (two-endpoint) execution is
/// tighter for some choices — Chen–Ierardi's Lemma 2 anchors it at the rest
/// with the longest half-step.
fn start_order(sf: &StepFunction<Rational>) -> Vec<usize> {
    let n = sf.rests.len();
    let best = after_largest_gap(sf);
    let mut v: Vec<usize> = (0..n).collect();
    v.sort_by_key(|&i| if i == best { 0 } else { 1 });
    v.truncate(if n <= 256 { n } else { 64 });
    v
}

/// Where one [`certify`] run spent its time (benches report it).
#[derive(Clone, Copy, Debug, Default)]
pub struct CertifyPhases {
    /// The exact transfer function (integer frame, `mech`).
    pub derive: Duration,
    /// Exact execution of the plan and writing the certificate.
    pub execute: Duration,
    /// The certified per-step margins.
    pub margins: Duration,
    /// The closing self-check by `check`.
    pub self_check: Duration,
}

/// Certify `angles` (world jaw directions, radians) for `action` on `part`.
/// `part_json` is the part object as given (stored in the certificate);
/// `claimed` are the plan's claimed final orientations, if any. The closing
/// self-check parses `part_json` from scratch; see [`certify_sourced`] for a
/// part already parsed from its JSON.
pub fn certify(
    part: &Part,
    part_json: Value,
    action: Action,
    angles: &[f64],
    claimed: Option<&[f64]>,
) -> Result<Certified, CertifyError> {
    certify_impl(part, part_json, None, action, angles, claimed).0
}

/// [`certify`] for a part parsed from its JSON object ([`SourcedPart`]):
/// the closing self-check (`check::with_part`) reuses that parse instead of
/// validating the same object again; the checker's own re-derivation and
/// every step test still run.
pub fn certify_sourced(
    sourced: &SourcedPart,
    action: Action,
    angles: &[f64],
    claimed: Option<&[f64]>,
) -> Result<Certified, CertifyError> {
    certify_sourced_timed(sourced, action, angles, claimed).0
}

/// [`certify_sourced`], also returning where the time went.
pub fn certify_sourced_timed(
    sourced: &SourcedPart,
    action: Action,
    angles: &[f64],
    claimed: Option<&[f64]>,
) -> (Result<Certified, CertifyError>, CertifyPhases) {
    certify_impl(
        sourced.part(),
        sourced.json().clone(),
        Some(sourced),
        action,
        angles,
        claimed,
    )
}

fn certify_impl(
    part: &Part,
    part_json: Value,
    sourced: Option<&SourcedPart>,
    action: Action,
    angles: &[f64],
    claimed: Option<&[f64]>,
) -> (Result<Certified, CertifyError>, CertifyPhases) {
    let mut phases = CertifyPhases::default();
    let r = certify_phases(
        part,
        part_json,
        sourced,
        action,
        angles,
        claimed,
        &mut phases,
    );
    (r, phases)
}

fn certify_phases(
    part: &Part,
    part_json: Value,
    sourced: Option<&SourcedPart>,
    action: Action,
    angles: &[f64],
    claimed: Option<&[f64]>,
    phases: &mut CertifyPhases,
) -> Result<Certified, CertifyError> {
    let t = Instant::now();
    if angles.is_empty() {
        return Err(CertifyError::Empty);
    }
    let limit = crate::check::MAX_ANGLE as f64;
    let exact: Vec<Rational> = angles
        .iter()
        .enumerate()
        .map(|(i, a)| {
            if a.abs() <= limit {
                Rational::from_f64(*a).ok_or(CertifyError::NonFinite(i))
            } else {
                Err(CertifyError::NonFinite(i))
            }
        })
        .collect::<Result<_, _>>()?;
    // The same transfer function on the integer grid of the part (every
    // direction is a positive multiple of the unscaled one; cheaper exact
    // arithmetic). Certificates record directions normalized, so they are
    // unchanged.
    let (hull, com) = crate::geom::integer_frame(&part.hull, &part.com)
        .unwrap_or_else(|| (part.hull.clone(), part.com.clone()));
    let tf = TransferFunction::new(action, hull, com)?;
    let sf = &tf.steps;
    let nr = sf.rests.len();
    let k = sf.symmetry;
    let texts = DirTexts::new(sf);
    phases.derive = t.elapsed();
    let t = Instant::now();
    let mut outcome: Option<Result<Execution, CertifyError>> = None;
    let mut landings_memo = Landings::new(sf, &exact);
    for start in start_order(sf) {
        let r = execute(sf, &texts, &mut landings_memo, start);
        match &r {
            Ok(ex) if ex.first == ex.last => {
                outcome = Some(r);
                break;
            }
            _ => {
                if outcome.is_none() {
                    outcome = Some(r);
                }
            }
        }
    }
    let mut ex = outcome.expect("at least one start")?;
    let (first, last) = (ex.first, ex.last);
    if first != last {
        let mut approx = Vec::new();
        let mut i = first;
        loop {
            approx.push(
                Point::new(sf.rests[i].x.to_f64(), sf.rests[i].y.to_f64())
                    .y
                    .atan2(sf.rests[i].x.to_f64()),
            );
            if i == last {
                break;
            }
            i = (i + 1) % nr;
        }
        return Err(CertifyError::NotOriented {
            steps: exact.len(),
            first,
            last,
            total: nr,
            approx,
        });
    }
    let beta = exact.last().expect("non-empty");
    let orients = orientations(beta, &sf.rests[first], k);
    if let Some(cl) = claimed {
        let exact_f: Vec<f64> = orients
            .iter()
            .map(|(lo, hi)| (lo.to_f64() + hi.to_f64()) / 2.0)
            .collect();
        for &c in cl {
            let near = exact_f.iter().any(|&e| {
                let d = (c - e).rem_euclid(std::f64::consts::TAU);
                d.min(std::f64::consts::TAU - d) <= CLAIM_TOLERANCE
            });
            if !near || cl.len() != exact_f.len() {
                return Err(CertifyError::ClaimMismatch {
                    claimed: c,
                    exact: exact_f,
                });
            }
        }
    }
    let outcome = CertOutcome {
        rest: texts.rest_ref(first),
        final_orientations: orients
            .iter()
            .map(|(lo, hi)| OrientationEnclosure {
                lo: lo.floor_dyadic(64).to_exact_string(),
                hi: hi.ceil_dyadic(64).to_exact_string(),
                approx: (lo.to_f64() + hi.to_f64()) / 2.0,
            })
            .collect(),
    };
    phases.execute = t.elapsed();
    let t = Instant::now();
    fill_margins(sf, &mut ex);
    phases.margins = t.elapsed();
    let t = Instant::now();
    let certificate = Certificate {
        format: CERTIFICATE_FORMAT.into(),
        version: CERTIFICATE_VERSION,
        kind: "perfect-part-plan".into(),
        part: part_json,
        action: action.name().into(),
        angles: exact.iter().map(ev).collect(),
        symmetry: k,
        steps: ex.steps,
        outcome,
    };
    let report = match sourced {
        Some(sp) => check_certificate_with_part(&certificate, sp),
        None => check_certificate(&certificate),
    }
    .map_err(|e| CertifyError::CheckerDisagrees(e.to_string()))?;
    phases.self_check = t.elapsed();
    if !report.is_valid() {
        let v: Vec<String> = report
            .violations
            .iter()
            .map(|v| format!("step {}: {}", v.step, v.reason))
            .collect();
        return Err(CertifyError::CheckerDisagrees(v.join("; ")));
    }
    Ok(Certified {
        certificate,
        report,
    })
}

/// Plan and certify: the fast f64 plan first; if exact execution refutes it
/// or finds it not robust, plan again on the exact transfer function (rounded
/// to f64) and certify that. Returns the plan, its certificate, and whether
/// the fallback was needed.
pub fn plan_and_certify(
    part: &Part,
    part_json: Value,
    action: Action,
    planner: crate::plan::Planner,
    opts: &crate::plan::PlanOptions,
) -> Result<(crate::plan::Plan, Certified, crate::plan::StepSource), PlanAndCertifyError> {
    use crate::plan::{StepSource, plan, plan_with};
    let fast = plan(part, action, planner, opts);
    let first_err = match &fast {
        Ok(p) => match certify(
            part,
            part_json.clone(),
            action,
            &p.angles,
            Some(&p.final_orientations),
        ) {
            Ok(c) => return Ok((p.clone(), c, StepSource::Fast)),
            Err(e) => Some(e.to_string()),
        },
        Err(e) => Some(e.to_string()),
    };
    let p = plan_with(part, action, planner, opts, StepSource::ExactGuided)
        .map_err(|e| PlanAndCertifyError::Plan(e, first_err.clone()))?;
    let c = certify(
        part,
        part_json,
        action,
        &p.angles,
        Some(&p.final_orientations),
    )
    .map_err(|e| PlanAndCertifyError::Certify(e, first_err))?;
    Ok((p, c, StepSource::ExactGuided))
}

/// Why [`plan_and_certify`] failed (both the fast and the exact-guided attempt).
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum PlanAndCertifyError {
    /// The planner found no plan.
    #[error("{0}{fast}", fast = fast_note(.1))]
    Plan(crate::plan::PlanError, Option<String>),
    /// The exact-guided plan did not certify.
    #[error("{0}{fast}", fast = fast_note(.1))]
    Certify(CertifyError, Option<String>),
}

fn fast_note(e: &Option<String>) -> String {
    e.as_ref()
        .map(|e| format!(" (fast path: {e})"))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests;
