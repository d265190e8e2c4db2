//! Every plan of every planner and action, on thousands of generated parts
//! (convex, non-convex, with holes, near-degenerate), is (1) certified by
//! `certify`, (2) accepted by `check`, and (3) executed by the independent
//! event-driven oracle (`tests/support/oracle.rs`, written from the
//! mechanics, not from `mech`) from many initial orientations: every final
//! orientation must be one the plan predicts.
//!
//! Outcomes that are allowed to differ from "planned, certified, oriented"
//! are listed in [`KNOWN_LIMITS`] with their reason; anything else fails.

#[path = "support/oracle.rs"]
mod oracle;

use proptest::prelude::*;
use pushproof::certify::{CertifyError, certify};
use pushproof::check::check_certificate;
use pushproof::exact::Rational;
use pushproof::geom::{Part, QPoint, QRegion};
use pushproof::io::part_to_json;
use pushproof::mech::Action;
use pushproof::plan::{PlanError, PlanOptions, Planner, plan};

/// Documented, expected non-successes (checked by `allowed`).
const KNOWN_LIMITS: &[&str] = &[
    "near-symmetric parts: Goldberg's search may prove that no push sequence orients the part beyond its near symmetry (PlanError::NoPlan); the test then confirms with a randomized plan search that no short plan exists",
    "chen-ierardi + push-squeeze: the composite's outcomes need not lie in their own steps, so half-steps are undefined (PlanError::Unsupported)",
    "chen-ierardi on a part with a semi-stable point: half-steps are undefined at the set-valued step (PlanError::Unsupported)",
    "near-degenerate parts: certify may report NOT ROBUST when a planned set lands within 2^-512 rad of a break (CertifyError::NotRobust)",
    "near-degenerate parts: the f64 planner may return a plan that exact execution refutes (CertifyError::NotOriented / ClaimMismatch) — the float failure the certifier exists to catch; the test asserts certify rejects it rather than accepting",
    "chen-ierardi: when the longest half-step is tied (e.g. the push-squeeze function of the mirror-symmetric kite (-1000,0), (-141,-990), (1000,0), (-141,990), whose rests come in pairs half a turn apart) basic actions fix both ends of the arc of possible orientations and the planner needs a stretching action (Chen-Ierardi Lemma 2.5, proved for push functions only); where none shortens the arc it returns PlanError::Unsupported naming `--planner goldberg` (checked below), never NoPlan",
];

/// Oracle samples per plan.
const SAMPLES: usize = 24;
/// Agreement tolerance between the oracle's f64 outcome and the prediction (rad).
const TOL: f64 = 1e-7;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Family {
    Convex,
    Star,
    StarWithHole,
    NearDegenerate,
}

fn ipts(v: &[(i64, i64)]) -> Vec<QPoint> {
    v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
}

/// Star-shaped polygon: vertices at sorted angles with random radii.
fn star(radii: &[i64], jitter: &[i64]) -> Vec<(i64, i64)> {
    let n = radii.len();
    (0..n)
        .map(|i| {
            let t = (i as f64 + 0.3 * (jitter[i] as f64 / 10.0)) / n as f64 * std::f64::consts::TAU;
            let r = radii[i] as f64;
            ((r * t.cos()).round() as i64, (r * t.sin()).round() as i64)
        })
        .collect()
}

/// A generated part with its f64 outline and holes for the oracle.
type Built = (Part, Vec<(f64, f64)>, Vec<Vec<(f64, f64)>>);

fn build(family: Family, radii: &[i64], jitter: &[i64], eps_exp: u32) -> Option<Built> {
    let (outline, holes): (Vec<QPoint>, Vec<Vec<QPoint>>) = match family {
        Family::Convex => {
            let pts = star(&radii.iter().map(|_| 1000).collect::<Vec<_>>(), jitter);
            let q = ipts(&pts);
            (pushproof::geom::convex_hull(&q), vec![])
        }
        Family::Star => (ipts(&star(radii, jitter)), vec![]),
        Family::StarWithHole => {
            let r: Vec<i64> = radii.iter().map(|r| r.max(&400).to_owned()).collect();
            let hole = ipts(&[(-60, -50), (-60, 70), (80, 70), (80, -50)]);
            (ipts(&star(&r, jitter)), vec![hole])
        }
        Family::NearDegenerate => {
            // A rectangle whose corner is moved by 2^-eps_exp: near-symmetric,
            // and an extra vertex 2^-eps_exp off the middle of an edge (nearly collinear).
            let e = Rational::pow2(-(eps_exp as i32));
            let q = |x: i64, y: i64| QPoint::from_ints(x, y);
            let moved = QPoint::new(Rational::from_int(600) + e.clone(), Rational::from_int(300));
            let mid = QPoint::new(Rational::from_int(300), -e);
            (vec![q(0, 0), mid, q(600, 0), moved, q(0, 300)], vec![])
        }
    };
    let region = QRegion {
        outline: outline.clone(),
        holes: holes.clone(),
    };
    let part = Part::new(region, None, None, None).ok()?;
    let f = |ring: &[QPoint]| {
        ring.iter()
            .map(|p| (p.x.to_f64(), p.y.to_f64()))
            .collect::<Vec<_>>()
    };
    Some((
        part.clone(),
        f(&part.region.outline),
        part.region.holes.iter().map(|h| f(h)).collect(),
    ))
}

fn oracle_action(a: Action) -> oracle::Action {
    match a {
        Action::Push => oracle::Action::Push,
        Action::Squeeze => oracle::Action::Squeeze,
        Action::PushSqueeze => oracle::Action::PushSqueeze,
    }
}

/// Plan, certify, check and simulate one part; returns the number of oracle
/// samples compared.
fn exercise(
    part: &Part,
    outline: Vec<(f64, f64)>,
    holes: Vec<Vec<(f64, f64)>>,
    family: Family,
) -> Result<usize, String> {
    let oracle_part = oracle::OraclePart::new(outline, holes, None)
        .map_err(|e| format!("oracle rejects part: {}", e.0))?;
    let mut compared = 0;
    for planner in [Planner::Goldberg, Planner::ChenIerardi] {
        for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
            let pl = match plan(part, action, planner, &PlanOptions::default()) {
                Ok(p) => p,
                Err(PlanError::Unsupported { reason }) if planner == Planner::ChenIerardi => {
                    // KNOWN_LIMITS[1], [2], [5]: typed, and the user is sent to Goldberg
                    // (which orients the same part: it ran first in this loop).
                    if !reason.contains("--planner goldberg") {
                        return Err(format!(
                            "{action:?}: Unsupported without the Goldberg hint: {reason}"
                        ));
                    }
                    continue;
                }
                Err(PlanError::NoPlan { .. }) if family == Family::NearDegenerate => {
                    // KNOWN_LIMITS[0]: confirm no short plan exists.
                    if let Some(found) = random_plan_search(part, action) {
                        return Err(format!(
                            "{planner:?} {action:?}: planner says no plan, but shifts {found:?} orient the part"
                        ));
                    }
                    continue;
                }
                Err(e) => {
                    return Err(format!(
                        "{planner:?} {action:?}: plan failed: {e} on {:?}",
                        part.region.outline
                    ));
                }
            };
            let cert = match certify(
                part,
                part_to_json(part),
                action,
                &pl.angles,
                Some(&pl.final_orientations),
            ) {
                Ok(c) => c,
                Err(CertifyError::NotRobust { .. }) if family == Family::NearDegenerate => continue, // KNOWN_LIMITS[3]
                Err(CertifyError::NotOriented { .. } | CertifyError::ClaimMismatch { .. })
                    if family == Family::NearDegenerate =>
                {
                    continue;
                } // KNOWN_LIMITS[4]
                Err(e) => {
                    return Err(format!(
                        "{planner:?} {action:?} {:?} on {:?}: certify failed: {e}",
                        pl.angles, part.region.outline
                    ));
                }
            };
            let rep = check_certificate(&cert.certificate).map_err(|e| e.to_string())?;
            if !rep.is_valid() {
                return Err(format!(
                    "{planner:?} {action:?}: check rejects certify's certificate: {:?}",
                    rep.violations
                ));
            }
            for (phi0, phi, degenerate) in
                oracle::sample_outcomes(&oracle_part, oracle_action(action), &pl.angles, SAMPLES)
            {
                if degenerate {
                    continue;
                }
                compared += 1;
                if !oracle::matches_any(phi, &pl.final_orientations, TOL) {
                    return Err(format!(
                        "{planner:?} {action:?} plan {:?}: from φ₀ = {phi0} the oracle ends at {phi}, predicted {:?}",
                        pl.angles, pl.final_orientations
                    ));
                }
            }
        }
    }
    Ok(compared)
}

/// Random relative shifts (up to 6 actions, 3000 tries) executed on the f64
/// step function; returns a sequence that reduces every rest to one, if any.
fn random_plan_search(part: &Part, action: Action) -> Option<Vec<f64>> {
    let sf = pushproof::plan::f64_step_function(part, action).ok()?;
    let a = pushproof::plan::AngleSteps::from_step_function(&sf);
    let mut seed = 0x9E3779B97F4A7C15u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..3000 {
        let (mut lo, mut span) = a.all_rests_arc();
        let mut shifts = Vec::new();
        for _ in 0..6 {
            let sh = rnd() * a.period;
            shifts.push(sh);
            match a.image(lo + sh, span, 1e-12) {
                Some((l, s)) => {
                    lo = l;
                    span = s;
                }
                None => break,
            }
            if span == 0.0 {
                return Some(shifts);
            }
        }
    }
    None
}

fn family() -> impl Strategy<Value = Family> {
    prop_oneof![
        Just(Family::Convex),
        Just(Family::Star),
        Just(Family::StarWithHole),
        Just(Family::NearDegenerate)
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1200, max_shrink_iters: 200, .. ProptestConfig::default() })]

    #[test]
    fn every_plan_is_certified_checked_and_confirmed_by_the_oracle(
        fam in family(),
        n in 3usize..14,
        radii in prop::collection::vec(200i64..1000, 14),
        jitter in prop::collection::vec(-10i64..10, 14),
        eps in 20u32..60,
    ) {
        let radii = &radii[..n];
        let jitter = &jitter[..n];
        if let Some((part, outline, holes)) = build(fam, radii, jitter, eps) {
            let r = exercise(&part, outline, holes, fam);
            prop_assert!(r.is_ok(), "{:?}: {}", fam, r.unwrap_err());
        }
    }
}

/// The instance behind KNOWN_LIMITS[5]: four tied longest half-steps. Basic
/// actions alone stall on the arc between the two rests π apart; with the
/// stretching action and re-anchoring the basic-action planner orients it,
/// and the plan is certified, checked and confirmed by the oracle.
#[test]
fn chen_ierardi_push_squeeze_orients_the_mirror_symmetric_kite() {
    let pts = [(-1000, 0), (-141, -990), (1000, 0), (-141, 990)];
    let part = Part::new(QRegion::simple(ipts(&pts)), None, None, None).unwrap();
    let pl = plan(
        &part,
        Action::PushSqueeze,
        Planner::ChenIerardi,
        &PlanOptions::default(),
    )
    .expect("Chen–Ierardi orients the kite by push-squeeze");
    // Within Chen–Ierardi's 2n − 1 (n = 4), as Goldberg's shortest plan (5 actions).
    let bound = 2 * pts.len() - 1;
    assert!(pl.angles.len() <= bound, "{:?}", pl.angles);
    let f: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| (x as f64, y as f64)).collect();
    let n = exercise(&part, f, vec![], Family::Convex).unwrap();
    assert!(n >= 3 * SAMPLES, "only {n} oracle comparisons");
}

/// A mirror-symmetric polygon (about the x-axis): the upper half from `ys`
/// at the x-coordinates `xs` (distinct, sorted), mirrored.
fn mirrored(xs: &[i64], ys: &[i64]) -> Vec<(i64, i64)> {
    let mut up: Vec<(i64, i64)> = xs.iter().zip(ys).map(|(&x, &y)| (x, y)).collect();
    up.sort();
    up.dedup_by_key(|p| p.0);
    let (l, r) = (-1000, 1000);
    let mut v = vec![(r, 0)];
    v.extend(up.iter().rev().copied());
    v.push((l, 0));
    v.extend(up.iter().map(|&(x, y)| (x, -y)));
    v
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, max_shrink_iters: 100, .. ProptestConfig::default() })]

    /// Mirror-symmetric parts tie their longest half-steps, the case that
    /// needs Chen–Ierardi's stretching action (KNOWN_LIMITS[5]).
    #[test]
    fn mirror_symmetric_parts_are_planned_certified_and_confirmed(
        n in 1usize..5,
        xs in prop::collection::vec(-990i64..990, 5),
        ys in prop::collection::vec(100i64..1000, 5),
    ) {
        let pts = mirrored(&xs[..n], &ys[..n]);
        if let Ok(part) = Part::new(QRegion::simple(ipts(&pts)), None, None, None) {
            let f: Vec<(f64, f64)> = part
                .region
                .outline
                .iter()
                .map(|p| (p.x.to_f64(), p.y.to_f64()))
                .collect();
            let r = exercise(&part, f, vec![], Family::Star);
            prop_assert!(r.is_ok(), "{:?}: {}", pts, r.unwrap_err());
        }
    }
}

#[test]
fn known_limits_are_documented() {
    assert_eq!(KNOWN_LIMITS.len(), 6);
    assert!(KNOWN_LIMITS.iter().all(|s| s.contains(':')));
}

#[test]
fn oracle_comparisons_actually_happen() {
    // Guard against a test that passes by skipping: a plain rectangle and an
    // L-bracket must yield oracle comparisons for every action.
    for pts in [
        vec![(0, 0), (600, 0), (600, 300), (0, 300)],
        vec![
            (0, 0),
            (800, 0),
            (800, 200),
            (200, 200),
            (200, 600),
            (0, 600),
        ],
    ] {
        let part = Part::new(QRegion::simple(ipts(&pts)), None, None, None).unwrap();
        let f: Vec<(f64, f64)> = part
            .region
            .outline
            .iter()
            .map(|p| (p.x.to_f64(), p.y.to_f64()))
            .collect();
        let n = exercise(&part, f, vec![], Family::Star).unwrap();
        assert!(n >= 3 * SAMPLES, "only {n} oracle comparisons");
    }
}
