//! The shortcuts of `certify`'s exact execution against the direct
//! computations they replace: [`land`] locates one end of the enclosure
//! where the reference locates both, and [`Landings`] reuses a landing
//! across starting rests. Parts: squares, rectangles (parallel edges),
//! regular-ish polygons, a triangle whose COM foot is at a vertex
//! (semi-stable break), random convex polygons, and each of them scaled by
//! `2^-70` (big denominators).

use super::landings::{StepGuide, land};
use super::*;
use crate::check::landing::{Verdict, lands, rotate_enclosed};
use crate::geom::{QPoint, convex_hull};
use crate::mech::Location;
use proptest::prelude::*;

/// The landing as `certify` made it before: both ends located, the same step
/// required, then [`lands`].
fn land_both_ends(
    sf: &StepFunction<Rational>,
    from: &QPoint,
    delta: &Rational,
) -> Result<(usize, Enclosed, u32), &'static str> {
    let n = sf.breaks.len();
    for bits in PRECISIONS {
        let Some(e) = rotate_enclosed(from, delta, bits) else {
            break;
        };
        match (sf.locate(&e.lo), sf.locate(&e.hi)) {
            (Location::InStep(a), Location::InStep(b)) if a == b => {
                let (from_b, to_b) = (&sf.breaks[a], &sf.breaks[(a + 1) % n]);
                if lands(from_b, to_b, &e, sf.symmetry) == Verdict::Inside {
                    return Ok((a, e, bits));
                }
            }
            (Location::AtBreak(j), Location::AtBreak(j2)) if j == j2 && delta.is_zero() => {
                return Err("on break");
            }
            _ => {}
        }
    }
    Err("not robust")
}

/// [`land`] with the rotation by `rotate_enclosed` itself.
fn land_direct(
    sf: &StepFunction<Rational>,
    from: &QPoint,
    delta: &Rational,
    guide: Option<&StepGuide>,
) -> Result<(usize, Enclosed, u32), CertifyError> {
    land(sf, 2, from, delta, guide, &mut |bits| {
        rotate_enclosed(from, delta, bits)
    })
}

fn kind(e: &CertifyError) -> &'static str {
    match e {
        CertifyError::OnBreak { .. } => "on break",
        CertifyError::NotRobust { .. } => "not robust",
        _ => "other",
    }
}

fn scaled(pts: &[QPoint], s: &Rational) -> Vec<QPoint> {
    pts.iter()
        .map(|p| QPoint::new(&p.x * s, &p.y * s))
        .collect()
}

/// Transfer functions of every action for the hull of `pts` about `com`,
/// unscaled and scaled by `2^-70`.
fn transfer_functions(pts: &[(i64, i64)], com: QPoint) -> Vec<StepFunction<Rational>> {
    let hull = convex_hull(
        &pts.iter()
            .map(|&(x, y)| QPoint::from_ints(x, y))
            .collect::<Vec<_>>(),
    );
    let s = Rational::pow2(-70);
    let mut out = Vec::new();
    for (h, c) in [
        (hull.clone(), com.clone()),
        (
            scaled(&hull, &s),
            scaled(std::slice::from_ref(&com), &s).remove(0),
        ),
    ] {
        for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
            if let Ok(tf) = TransferFunction::new(action, h.clone(), c.clone()) {
                out.push(tf.steps);
            }
        }
    }
    out
}

fn deltas() -> Vec<Rational> {
    let mut v = vec![Rational::ZERO];
    for x in [
        1e-9,
        -1e-9,
        0.3,
        -0.7,
        std::f64::consts::FRAC_PI_2,
        std::f64::consts::PI,
        -2.5,
        6.0,
        1e-17,
    ] {
        v.push(Rational::from_f64(x).unwrap());
    }
    v
}

/// `guided`: 0 no guide, 1 the f64 guide, 2 a guide off by one radian (its
/// proposals mostly wrong: the exact search must take over unchanged).
fn same_landings(sf: &StepFunction<Rational>, ds: &[Rational], guided: u8) -> Result<(), String> {
    let guide = match guided {
        0 => None,
        1 => StepGuide::new(sf),
        _ => StepGuide::new(sf).map(|g| StepGuide {
            breaks: g
                .breaks
                .iter()
                .map(|b| (b + 1.0).rem_euclid(g.period))
                .collect(),
            period: g.period,
        }),
    };
    for (r, rest) in sf.rests.iter().enumerate() {
        for d in ds {
            let fast = land_direct(sf, rest, d, guide.as_ref());
            let slow = land_both_ends(sf, rest, d);
            match (&fast, &slow) {
                (Ok((a, e, b)), Ok((a2, e2, b2))) => {
                    if a != a2 || b != b2 || e.lo != e2.lo || e.hi != e2.hi {
                        return Err(format!("rest {r} Δ={d:?}: {a}/{b} vs {a2}/{b2}"));
                    }
                }
                (Err(e), Err(k)) if kind(e) == *k => {}
                _ => {
                    return Err(format!(
                        "rest {r} Δ={d:?}: {:?} vs {:?}",
                        fast.as_ref().map(|x| x.0).map_err(kind),
                        slow.as_ref().map(|x| x.0)
                    ));
                }
            }
        }
    }
    // A rest exactly on a break (Δ = 0 from a break direction).
    for brk in &sf.breaks {
        let fast = land_direct(sf, brk, &Rational::ZERO, guide.as_ref())
            .map(|x| x.0)
            .map_err(|e| kind(&e));
        let slow = land_both_ends(sf, brk, &Rational::ZERO).map(|x| x.0);
        if fast != slow {
            return Err(format!("break {brk:?}: {fast:?} vs {slow:?}"));
        }
    }
    Ok(())
}

#[test]
fn one_end_landing_is_the_two_end_landing_on_degenerate_parts() {
    let cases: Vec<(Vec<(i64, i64)>, QPoint)> = vec![
        // square (fourfold), rectangle (parallel edges, twofold)
        (
            vec![(-1, -1), (1, -1), (1, 1), (-1, 1)],
            QPoint::from_ints(0, 0),
        ),
        (
            vec![(-2, -1), (2, -1), (2, 1), (-2, 1)],
            QPoint::from_ints(0, 0),
        ),
        // COM foot exactly at a vertex: a semi-stable break
        (vec![(0, 0), (4, 0), (0, 4)], QPoint::from_ints(0, 1)),
        // a regular-ish octagon and an asymmetric quadrilateral
        (
            vec![
                (5, 0),
                (4, 4),
                (0, 5),
                (-4, 4),
                (-5, 0),
                (-4, -4),
                (0, -5),
                (4, -4),
            ],
            QPoint::from_ints(0, 0),
        ),
        (
            vec![(0, 0), (10, 0), (7, 3), (2, 5)],
            QPoint::new(
                Rational::from_frac(9, 2).unwrap(),
                Rational::from_frac(5, 3).unwrap(),
            ),
        ),
    ];
    let ds = deltas();
    for (pts, com) in cases {
        for sf in transfer_functions(&pts, com.clone()) {
            for g in 0..3 {
                same_landings(&sf, &ds, g).unwrap();
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn one_end_landing_is_the_two_end_landing_on_random_parts(
        pts in proptest::collection::vec((-40i64..40, -40i64..40), 3..14),
        angles in proptest::collection::vec(-7.0f64..7.0, 1..5),
    ) {
        let hull = convex_hull(&pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect::<Vec<_>>());
        prop_assume!(hull.len() >= 3);
        let n = Rational::from_int(hull.len() as i64);
        let sx = hull.iter().fold(Rational::ZERO, |a, p| &a + &p.x);
        let sy = hull.iter().fold(Rational::ZERO, |a, p| &a + &p.y);
        let com = QPoint::new(&sx / &n, &sy / &n);
        let mut ds = vec![Rational::ZERO];
        ds.extend(angles.iter().map(|&a| Rational::from_f64(a).unwrap()));
        for sf in transfer_functions(&pts, com) {
            for g in 0..3 {
                same_landings(&sf, &ds, g).map_err(TestCaseError::fail)?;
            }
        }
    }
}

/// The memo of landings, with its rotations by integer products of the
/// enclosures of `Δ` taken once, returns what the two-end landing by
/// `rotate_enclosed` computes, for every step and rest asked, in any order
/// and repeatedly (also on the parts scaled by `2^-70` and at `Δ = 0`).
#[test]
fn shared_landings_are_the_computed_landings() {
    let pts = [(0, 0), (10, 0), (7, 3), (2, 5)];
    let com = QPoint::new(
        Rational::from_frac(9, 2).unwrap(),
        Rational::from_frac(5, 3).unwrap(),
    );
    let angles: Vec<Rational> = [0.1, 1.3, -0.4, 2.9, 2.9, 1e-12]
        .iter()
        .map(|&a| Rational::from_f64(a).unwrap())
        .collect();
    for sf in transfer_functions(&pts, com) {
        let mut memo = Landings::new(&sf, &angles);
        for round in 0..2 {
            for i in (1..angles.len()).rev() {
                for r in 0..sf.rests.len() {
                    let d = &angles[i] - &angles[i - 1];
                    let want =
                        land_both_ends(&sf, &sf.rests[r], &d).map(|x| (x.0, x.1.lo, x.1.hi, x.2));
                    let got = memo.land(i, r).map(|x| (x.0, x.1.lo, x.1.hi, x.2));
                    match (want, got) {
                        (Ok(a), Ok(b)) => assert_eq!(a, b, "round {round} step {i} rest {r}"),
                        (Err(a), Err(b)) => assert_eq!(a, kind(&b)),
                        (a, b) => panic!("{:?} vs {:?}", a.map(|x| x.0), b.map(|x| x.0)),
                    }
                }
            }
        }
        assert_eq!(
            memo.shifts[1].exact,
            (&angles[1] - &angles[0]).to_exact_string()
        );
    }
}

/// Every written margin is the checker's own room (a multiple of `2^-64`,
/// the same bound from `mech`'s vectors as from the checker's): one unit
/// more is rejected at that step, and moving either end of a final
/// orientation enclosure inwards by one unit is rejected.
#[test]
fn written_margins_and_orientations_are_the_checkers_own_bounds() {
    use crate::check::{ViolationKind, check_certificate};
    use crate::geom::QRegion;
    use crate::io::part_to_json;
    use crate::plan::{PlanOptions, Planner, plan};
    let unit = Rational::pow2(-64);
    let parts: [&[(i64, i64)]; 2] = [
        &[
            (0, 0),
            (10, 1),
            (17, 6),
            (15, 14),
            (7, 17),
            (-2, 12),
            (-3, 4),
        ],
        &[(0, 0), (9, 0), (2, 5)],
    ];
    let mut margins_seen = 0;
    for pts in parts {
        let outline: Vec<QPoint> = pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        let part = Part::new(QRegion::simple(outline), None, None, None).expect("valid part");
        for action in [Action::Push, Action::Squeeze] {
            let Ok(pl) = plan(&part, action, Planner::Goldberg, &PlanOptions::default()) else {
                continue;
            };
            let c =
                certify(&part, part_to_json(&part), action, &pl.angles, None).expect("certifies");
            let rejects_at = |cert: &Certificate, step: usize| {
                let r = check_certificate(cert).expect("usable");
                r.violations
                    .iter()
                    .any(|v| v.step == step && v.kind == ViolationKind::Invalid)
            };
            for (i, st) in c.certificate.steps.iter().enumerate() {
                let Some(m) = &st.margin else { continue };
                let m = Rational::parse(&m.exact).expect("exact");
                assert_eq!(Some(&m), c.report.margins[i].as_ref(), "step {}", i + 1);
                assert!(m.is_dyadic() && (&m * &Rational::pow2(64)).denom().is_one());
                let mut up = c.certificate.clone();
                up.steps[i].margin = Some(ev(&(&m + &unit)));
                assert!(rejects_at(&up, i + 1), "margin + 2^-64 at step {}", i + 1);
                margins_seen += 1;
            }
            for q in 0..c.certificate.outcome.final_orientations.len() {
                let enc = &c.certificate.outcome.final_orientations[q];
                let (lo, hi) = (
                    Rational::parse(&enc.lo).expect("lo"),
                    Rational::parse(&enc.hi).expect("hi"),
                );
                let mut t = c.certificate.clone();
                t.outcome.final_orientations[q].lo = (&lo + &unit).to_exact_string();
                assert!(rejects_at(&t, 0), "lo + 2^-64");
                let mut t = c.certificate.clone();
                t.outcome.final_orientations[q].hi = (&hi - &unit).to_exact_string();
                assert!(rejects_at(&t, 0), "hi - 2^-64");
            }
        }
    }
    assert!(margins_seen > 0, "some plan has a second action");
}
