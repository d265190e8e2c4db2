//! Certificates for toleranced push plans, in the format of
//! `docs/toleranced-certificate.md` (kind `toleranced-push-plan`; the trusted
//! checker is `check::toleranced`).
//!
//! From a plan file (`part` with `inner`/`outer`, `angles`,
//! `final_interval`) this re-executes the plan on the f64 push bounds
//! (`Φ_L*`, `Φ_U*`, Theorem 4.8) and writes, per step: the soundness proof
//! (`complement` for step 1 — `Θ_1 = S¹ − Π_max`; `pivots` afterwards, with
//! the pivot chosen by the type of the shifted end, Lemma 4.6), rational
//! brackets around each end whose outer side clears the f64 value by
//! [`OUTER_SLACK`], and **witness instances** for tightness: the critical
//! instances of Algorithm 1 and its mirror
//! (`mech::variation::critical_instance`; Lemma 3.1's segment instance next
//! to an unstable end), with the older hulls of `P_I` and vertices of `P_E`
//! as a fallback, pushed from a rational start inside the shifted interval;
//! the exact rest is the inner side of the bracket. The `margin` is the
//! widest bracket (measured, ≈ 1e-4…1e-2 rad with critical instances).
//!
//! What is certified (by the checker, exactly): every `Θ_i` contains the
//! image of `Θ_{i−1}` under the push for **every** instance (soundness), and
//! each end is attained within `margin` by an exact instance (tightness).
//! What is *not* certified: that Algorithm 2's choice of push directions is
//! optimal (Theorem 5.3) — the angles are the f64 planner's.
//!
//! Nothing here is trusted, but nothing unchecked leaves:
//! [`certify_toleranced_plan`] runs `check::check_document` on the document
//! and returns [`TolerancedCertifyError::Rejected`] instead of a document the
//! checker rejects.

use std::f64::consts::TAU;

use serde_json::{Value, json};

use crate::exact::{Dir, Rational};
use crate::geom::{QPoint, convex_hull};
use crate::io::toleranced_part::{TolerancedPart, toleranced_part_from_json};
pub use crate::mech::variation::exact_rest;
use crate::mech::variation::{
    Bound, CriticalInstance, CriticalInstances, CriticalKind, CriticalOptions, ExactDir,
    PushBoundsF64, RestPolygon, ZoneF64, wrap,
};

/// Why a toleranced plan cannot be certified.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TolerancedCertifyError {
    /// The plan file is not a toleranced plan.
    #[error("{file}: {problem}")]
    BadPlan {
        /// File label.
        file: String,
        /// What is wrong.
        problem: String,
    },
    /// The part is invalid.
    #[error(transparent)]
    Part(#[from] crate::io::toleranced_part::TolerancedPartError),
    /// The document built was rejected by the trusted checker
    /// (`check::check_document`); it is never returned.
    #[error("not certified: the checker rejects the certificate built: {}", violations.join("; "))]
    Rejected {
        /// Every violation the checker reported (`location: reason`).
        violations: Vec<String>,
    },
    /// A step cannot be proved or witnessed.
    #[error("not certified: step {step}: {reason}")]
    NotCertified {
        /// Step (from 1).
        step: usize,
        /// Why.
        reason: String,
    },
}

/// Slack (radians) between an f64 end and the outer side of its bracket.
pub const OUTER_SLACK: f64 = 1e-7;

fn dir_str(d: &Dir) -> String {
    format!("{},{}", d.x().to_exact_string(), d.y().to_exact_string())
}

fn rdir(t: f64) -> Option<Dir> {
    ExactDir::rational_near(t, 48)
}

/// Candidate instances: `P_I`, `P_E`, and `P_I` plus one or two consecutive
/// vertices of `P_E` (prepared for many exact rests).
fn candidates(part: &TolerancedPart) -> Vec<RestPolygon> {
    let mut out = vec![
        RestPolygon::new(part.inner.clone()),
        RestPolygon::new(part.outer.clone()),
    ];
    let m = part.outer.len();
    for k in 0..m {
        for extra in [vec![k], vec![k, (k + 1) % m]] {
            let mut pts = part.inner.clone();
            pts.extend(extra.iter().map(|&j| part.outer[j].clone()));
            let h = convex_hull(&pts);
            if h.len() >= 3 {
                out.push(RestPolygon::new(h));
            }
        }
    }
    out
}

/// Lift `x` to the representative nearest `near`.
fn lift_near(x: f64, near: f64) -> f64 {
    x + ((near - x) / TAU).round() * TAU
}

fn back(part: &TolerancedPart, p: &QPoint) -> QPoint {
    QPoint::new(&p.x + &part.origin.x, &p.y + &part.origin.y)
}

/// Build the certificate document for a toleranced plan file and check it
/// with the trusted checker (`check::check_document`): a document the
/// checker rejects is never returned ([`TolerancedCertifyError::Rejected`]).
pub fn certify_toleranced_plan(plan: &Value, file: &str) -> Result<Value, TolerancedCertifyError> {
    let doc = build_certificate(plan, file)?;
    let rejected = |violations| TolerancedCertifyError::Rejected { violations };
    match crate::check::check_document(&doc) {
        Ok(r) if r.is_valid() => Ok(doc),
        Ok(r) => Err(rejected(
            r.violations
                .iter()
                .map(|v| format!("{}: {}", v.location, v.reason))
                .collect(),
        )),
        Err(e) => Err(rejected(vec![e.to_string()])),
    }
}

/// A witness for one end: polygon (origin frame), start, exact rest and its
/// distance (f64) to the end it witnesses.
struct Pick {
    dist: f64,
    poly: Vec<QPoint>,
    start: Dir,
    rest: Dir,
}

/// Keep the closer of `best` and the critical instance `c` (if it rests on
/// the inner side of `target`).
fn consider(best: &mut Option<Pick>, c: CriticalInstance, target: f64, upper: bool) {
    let ra = lift_near(c.rest.angle_f64(), target);
    let inside = if upper {
        ra <= target + 1e-12
    } else {
        ra >= target - 1e-12
    };
    let dist = (ra - target).abs();
    if inside && best.as_ref().is_none_or(|b| dist < b.dist) {
        *best = Some(Pick {
            dist,
            poly: c.polygon,
            start: c.start,
            rest: c.rest,
        });
    }
}

fn witness_json(part: &TolerancedPart, end: &str, w: &Pick) -> Value {
    json!({"end": end, "polygon": w.poly.iter().map(|p| back(part, p).to_strings()).collect::<Vec<_>>(), "start": dir_str(&w.start), "rest": dir_str(&w.rest)})
}

/// The certificate document for a toleranced plan file (not yet checked).
fn build_certificate(plan: &Value, file: &str) -> Result<Value, TolerancedCertifyError> {
    let bad = |p: &str| TolerancedCertifyError::BadPlan {
        file: file.into(),
        problem: p.into(),
    };
    let part = toleranced_part_from_json(plan.get("part").ok_or_else(|| bad("no `part`"))?, file)?;
    let angles: Vec<f64> = plan
        .get("angles")
        .and_then(Value::as_array)
        .ok_or_else(|| bad("no `angles` array"))?
        .iter()
        .map(|a| a.as_f64().filter(|x| x.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| bad("`angles` must be finite numbers"))?;
    if angles.is_empty() {
        return Err(bad("`angles` is empty"));
    }
    let b = PushBoundsF64::new(ZoneF64::new(&part));
    let ci = CriticalInstances::new(&part, CriticalOptions::default());
    let unstable = b.critical.unstable();
    let cands = candidates(&part);
    let mut intervals = vec![json!({"index": 0, "full": true})];
    let mut steps = Vec::new();
    let mut margin: f64 = 0.0;
    if unstable.is_empty() {
        return Err(TolerancedCertifyError::NotCertified {
            step: 1,
            reason: "no unstable interval: every Θ_i is S¹ (write full intervals; not implemented)"
                .into(),
        });
    }
    // Step 1: Θ_1 = S¹ − Π_max.
    let pmax = unstable
        .iter()
        .copied()
        .max_by(|x, y| (x.hi - x.lo).total_cmp(&(y.hi - y.lo)))
        .ok_or_else(|| bad("no unstable interval"))?;
    let w1 = (1e-9f64).min((pmax.hi - pmax.lo) / 4.0);
    // cur = [lo, hi] lifted f64, brackets as (cw, ccw) f64.
    let cur = [pmax.hi, pmax.lo + TAU];
    let mut brackets = [
        (pmax.hi - w1, pmax.hi + w1),
        (pmax.lo + TAU - w1, pmax.lo + TAU + w1),
    ];
    let mut inner_sides: [Option<Dir>; 2] = [None, None];
    let mut wit = Vec::new();
    for (end, target) in [("lower", cur[0]), ("upper", cur[1])] {
        // Any start. The critical instance of Lemma 3.1 just outside Π_max
        // (critical_instance.rs); the hulls of P_I with P_E vertices as a fallback.
        let upper = end == "upper";
        let mut best: Option<Pick> = None;
        let (bound, phi) = if upper {
            (Bound::Upper, pmax.lo)
        } else {
            (Bound::Lower, pmax.hi)
        };
        if let Ok(c) = ci.resting_near(bound, phi) {
            consider(&mut best, c, target, upper);
        }
        for poly in &cands {
            for k in 0..48 {
                let t = TAU * (k as f64 + 0.37) / 48.0;
                let Some(s) = rdir(t) else { continue };
                let Some(r) = poly.rest(&s) else {
                    continue;
                };
                let ra = lift_near(r.angle_f64(), target);
                let inside = if upper {
                    ra <= target + 1e-12
                } else {
                    ra >= target - 1e-12
                };
                let dist = (ra - target).abs();
                if inside && best.as_ref().is_none_or(|b| dist < b.dist) {
                    best = Some(Pick {
                        dist,
                        poly: poly.polygon().to_vec(),
                        start: s,
                        rest: r,
                    });
                }
            }
        }
        let w = best.ok_or(TolerancedCertifyError::NotCertified {
            step: 1,
            reason: format!("no instance rests inside Θ_1 near its {end} end"),
        })?;
        margin = margin.max(w.dist + w1);
        let ra = lift_near(w.rest.angle_f64(), target);
        if upper {
            brackets[1].0 = ra;
            inner_sides[1] = Some(w.rest.clone());
        } else {
            brackets[0].1 = ra;
            inner_sides[0] = Some(w.rest.clone());
        }
        wit.push(witness_json(&part, end, &w));
    }
    intervals.push(bracket_json(1, &brackets, &inner_sides)?);
    steps.push(json!({"step": 1, "proof": "complement", "witnesses": wit}));
    let mut prev_br = brackets;
    for (i, w) in angles.windows(2).enumerate() {
        let step = i + 2;
        let delta_q = Rational::from_f64(w[1]).unwrap_or(Rational::ZERO)
            - &Rational::from_f64(w[0]).unwrap_or(Rational::ZERO);
        let delta = delta_q.to_f64();
        let (a_lo, a_hi) = (prev_br[0].0 + delta, prev_br[1].1 + delta);
        let nc = |s: &str| TolerancedCertifyError::NotCertified {
            step,
            reason: s.into(),
        };
        // Upper end: pivot by the type of U(A).
        let ku = b.critical.intervals[b.critical.locate(a_hi)];
        let (upper_pivot, x) = match ku.kind {
            k if k.is_r() => (
                json!({"pivot": "start"}),
                b.upper(a_hi + 1e-12) + OUTER_SLACK,
            ),
            CriticalKind::CwUnstable => {
                let l = lift_near(ku.lo, a_hi);
                let l = if l > a_hi { l - TAU } else { l };
                (
                    json!({"pivot": "end", "cw_run": true}),
                    l + (1e-9f64).min((a_hi - l) / 2.0),
                )
            }
            _ => {
                let v = b.upper(a_hi);
                // θ_m: the start of the next R-type interval; a rational direction just inside it.
                let mut tm = None;
                let m = b.critical.intervals.len();
                let k0 = b.critical.locate(a_hi);
                for s in 1..=m {
                    let j = b.critical.intervals[(k0 + s) % m];
                    if j.kind.is_r() {
                        tm = Some(
                            lift_near(j.lo, a_hi + 0.5 * (j.lo - a_hi).rem_euclid(TAU))
                                + (1e-9f64).min((j.hi - j.lo) / 4.0),
                        );
                        break;
                    }
                }
                let tm = tm.ok_or_else(|| {
                    nc("no R-type angle counter-clockwise (unbounded ccw rotation)")
                })?;
                let d = rdir(tm).ok_or_else(|| nc("pivot direction"))?;
                (
                    json!({"pivot": dir_str(&d)}),
                    b.upper(tm).max(v) + OUTER_SLACK,
                )
            }
        };
        let kl = b.critical.intervals[b.critical.locate(a_lo)];
        let (lower_pivot, y) = match kl.kind {
            k if k.is_l() => (
                json!({"pivot": "start"}),
                b.lower(a_lo - 1e-12) - OUTER_SLACK,
            ),
            CriticalKind::CcwUnstable => {
                let u = lift_near(kl.hi, a_lo);
                let u = if u < a_lo { u + TAU } else { u };
                (
                    json!({"pivot": "end", "ccw_run": true}),
                    u - (1e-9f64).min((u - a_lo) / 2.0),
                )
            }
            _ => {
                let v = b.lower(a_lo);
                let mut tm = None;
                let m = b.critical.intervals.len();
                let k0 = b.critical.locate(a_lo);
                for s in 1..=m {
                    let j = b.critical.intervals[(k0 + m * 2 - s) % m];
                    if j.kind.is_l() {
                        tm = Some(
                            lift_near(j.hi, a_lo - 0.5 * (a_lo - j.hi).rem_euclid(TAU))
                                - (1e-9f64).min((j.hi - j.lo) / 4.0),
                        );
                        break;
                    }
                }
                let tm = tm.ok_or_else(|| nc("no L-type angle clockwise"))?;
                let d = rdir(tm).ok_or_else(|| nc("pivot direction"))?;
                (
                    json!({"pivot": dir_str(&d)}),
                    b.lower(tm).min(v) - OUTER_SLACK,
                )
            }
        };
        let mut br = [(y, y), (x, x)];
        let mut sides: [Option<Dir>; 2] = [None, None];
        let mut wit = Vec::new();
        for (end, target) in [("lower", y), ("upper", x)] {
            let start_t = if end == "upper" {
                a_hi - 1e-6 * (a_hi - a_lo)
            } else {
                a_lo + 1e-6 * (a_hi - a_lo)
            };
            let s = rdir(start_t).ok_or_else(|| nc("start direction"))?;
            let upper = end == "upper";
            let mut best: Option<Pick> = None;
            // Algorithm 1's critical instance (or its mirror) at the start.
            let bound = if upper { Bound::Upper } else { Bound::Lower };
            if let Ok(c) = ci.instance(bound, &s) {
                consider(&mut best, c, target, upper);
            }
            for poly in &cands {
                let Some(r) = poly.rest(&s) else {
                    continue;
                };
                let ra = lift_near(r.angle_f64(), target);
                let inside = if upper { ra <= target } else { ra >= target };
                let dist = (ra - target).abs();
                if inside && best.as_ref().is_none_or(|b| dist < b.dist) {
                    best = Some(Pick {
                        dist,
                        poly: poly.polygon().to_vec(),
                        start: s.clone(),
                        rest: r,
                    });
                }
            }
            let w = best.ok_or_else(|| {
                nc(&format!(
                    "no instance rests inside the bracket of the {end} end"
                ))
            })?;
            margin = margin.max(w.dist);
            let ra = lift_near(w.rest.angle_f64(), target);
            if upper {
                br[1].0 = ra;
                sides[1] = Some(w.rest.clone());
            } else {
                br[0].1 = ra;
                sides[0] = Some(w.rest.clone());
            }
            wit.push(witness_json(&part, end, &w));
        }
        if br[0].1 > br[1].0 {
            return Err(nc(
                "the witnesses' rests are out of order (lower rest after upper rest)",
            ));
        }
        intervals.push(bracket_json(step, &br, &sides)?);
        steps.push(json!({
            "step": step,
            "shift": {"exact": delta_q.to_exact_string(), "approx": delta},
            "bits": 128,
            "proof": "pivots",
            "upper": upper_pivot,
            "lower": lower_pivot,
            "witnesses": wit,
        }));
        prev_br = br;
    }
    let beta = *angles.last().unwrap_or(&0.0);
    let lo = beta - prev_br[1].1 - 1e-9;
    let hi = beta - prev_br[0].0 + 1e-9;
    let lo_w = wrap(lo);
    let hi_w = lo_w + (hi - lo);
    let margin_q = Rational::from_f64(((margin * 1.25 + 1e-12) * 2f64.powi(40)).ceil())
        .unwrap_or(Rational::ONE)
        * Rational::pow2(-40);
    Ok(json!({
        "format": "pushproof-certificate",
        "version": 1,
        "kind": "toleranced-push-plan",
        "part": part.to_json(),
        "action": "push",
        "angles": angles.iter().map(|a| json!({"exact": Rational::from_f64(*a).unwrap_or(Rational::ZERO).to_exact_string(), "approx": a})).collect::<Vec<_>>(),
        "margin": margin_q.to_exact_string(),
        "intervals": intervals,
        "steps": steps,
        "final_interval": {
            "lo": Rational::from_f64(lo_w).unwrap_or(Rational::ZERO).to_exact_string(),
            "hi": Rational::from_f64(hi_w).unwrap_or(Rational::ZERO).to_exact_string(),
            "approx": [lo_w, hi_w],
        },
    }))
}

/// Brackets: the outer sides from f64 (with slack), the inner sides the
/// exact witness rests (`sides[0]`: lower end's ccw side, `sides[1]`: upper
/// end's cw side).
fn bracket_json(
    index: usize,
    br: &[(f64, f64); 2],
    sides: &[Option<Dir>; 2],
) -> Result<Value, TolerancedCertifyError> {
    let one = |(cw, ccw): (f64, f64),
               inner: Option<&Dir>,
               upper: bool|
     -> Result<Value, TolerancedCertifyError> {
        if ccw - cw >= std::f64::consts::FRAC_PI_2 {
            return Err(TolerancedCertifyError::NotCertified {
                step: index,
                reason: format!(
                    "a bracket is {:.4} rad wide (≥ π/2): no witness comes close enough to the end",
                    ccw - cw
                ),
            });
        }
        let (a, b) = match (inner, upper) {
            (Some(d), true) => (Some(d.clone()), rdir(ccw)),
            (Some(d), false) => (rdir(cw), Some(d.clone())),
            (None, _) => (rdir(cw), rdir(ccw)),
        };
        let (Some(a), Some(b)) = (a, b) else {
            return Err(TolerancedCertifyError::NotCertified {
                step: index,
                reason: "bracket direction".into(),
            });
        };
        Ok(json!({"cw": dir_str(&a), "ccw": dir_str(&b), "approx": 0.5 * (cw + ccw)}))
    };
    Ok(
        json!({"index": index, "lower": one(br[0], sides[0].as_ref(), false)?, "upper": one(br[1], sides[1].as_ref(), true)?}),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mech::variation::{GenParams, generate_toleranced};
    use crate::plan::variation::{VariationOptions, plan_variation};

    #[test]
    fn certificates_have_one_interval_and_step_per_push_with_witnesses_in_the_zone() {
        let mut ok = 0;
        for seed in 0..12u64 {
            let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
                continue;
            };
            let plan = plan_variation(
                &part,
                &VariationOptions {
                    pushes: 6,
                    ..Default::default()
                },
            );
            let doc = json!({"part": part.to_json(), "angles": plan.angles(), "final_interval": plan.final_interval});
            let Ok(cert) = certify_toleranced_plan(&doc, "gen") else {
                continue;
            };
            ok += 1;
            let h = plan.angles().len();
            assert_eq!(cert["intervals"].as_array().map(Vec::len), Some(h + 1));
            assert_eq!(cert["steps"].as_array().map(Vec::len), Some(h));
            for st in cert["steps"].as_array().into_iter().flatten() {
                for w in st["witnesses"].as_array().into_iter().flatten() {
                    let poly: Vec<QPoint> = w["polygon"]
                        .as_array()
                        .into_iter()
                        .flatten()
                        .map(|p| crate::io::number::read_point(p, "p").unwrap())
                        .collect();
                    for v in &part.inner {
                        let v = back(&part, v);
                        assert!(
                            crate::io::toleranced_part::locate_in_convex(&v, &poly)
                                != crate::io::toleranced_part::ConvexLocation::Outside
                        );
                    }
                }
            }
        }
        assert!(ok >= 4, "only {ok} of 12 plans certified");
    }
}
