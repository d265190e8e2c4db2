//! The checker's own transfer functions (`check::rederive`, written without
//! reading `mech`) agree with `mech`'s exact ones on generated parts: same
//! symmetry, rests, breaks, step outcomes and at-break outcomes.

use proptest::prelude::*;
use pushproof::check::rederive::{CheckedSteps, push_squeeze_steps, push_steps, squeeze_steps};
use pushproof::exact::Rational;
use pushproof::geom::{Part, QPoint, QRegion, same_direction};
use pushproof::mech::{Action, StepFunction, TransferFunction};

fn agree(a: &StepFunction<Rational>, b: &CheckedSteps) -> Result<(), String> {
    if a.symmetry != b.symmetry {
        return Err(format!("symmetry {} vs {}", a.symmetry, b.symmetry));
    }
    let same = |x: &[QPoint], y: &[QPoint]| {
        x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same_direction(p, q))
    };
    if !same(&a.rests, &b.rests) {
        return Err(format!("rests {:?} vs {:?}", a.rests, b.rests));
    }
    if !same(&a.breaks, &b.breaks) {
        return Err(format!("breaks {:?} vs {:?}", a.breaks, b.breaks));
    }
    for (j, (o, p)) in a.steps.iter().zip(&b.steps).enumerate() {
        if (o.first, o.last) != *p {
            return Err(format!("step {j}: {o:?} vs {p:?}"));
        }
    }
    for (j, (o, p)) in a.at_breaks.iter().zip(&b.at_breaks).enumerate() {
        if o.map(|o| (o.first, o.last)) != *p {
            return Err(format!("at break {j}: {o:?} vs {p:?}"));
        }
    }
    Ok(())
}

pub fn compare(part: &Part) -> Result<(), String> {
    for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
        let m = TransferFunction::new(action, part.hull.clone(), part.com.clone())
            .map_err(|e| e.to_string())?;
        let c = match action {
            Action::Push => push_steps(part),
            Action::Squeeze => squeeze_steps(part),
            Action::PushSqueeze => push_squeeze_steps(part),
        }
        .map_err(|e| e.to_string())?;
        agree(&m.steps, &c).map_err(|e| format!("{action:?}: {e}"))?;
    }
    Ok(())
}

fn part_from(pts: &[(i64, i64)], com: Option<(i64, i64)>) -> Option<Part> {
    let region = QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect());
    Part::new(
        region,
        com.map(|(x, y)| QPoint::from_ints(x, y)),
        None,
        None,
    )
    .ok()
}

#[test]
fn agree_on_hand_made_degenerate_parts() {
    type Case = (Vec<(i64, i64)>, Option<(i64, i64)>);
    let cases: Vec<Case> = vec![
        (vec![(0, 0), (4, 0), (4, 2), (0, 2)], None),
        (vec![(-1, -1), (1, -1), (1, 1), (-1, 1)], None),
        (vec![(0, 0), (4, 0), (-1, 4)], Some((0, 1))),
        (vec![(0, 0), (10, 0), (3, 4)], None),
        (vec![(0, 0), (8, 0), (8, 2), (2, 2), (2, 6), (0, 6)], None),
        (vec![(0, 0), (200, 0), (100, 173)], None),
    ];
    for (pts, com) in cases {
        let p = part_from(&pts, com).unwrap();
        compare(&p).unwrap_or_else(|e| panic!("{pts:?}: {e}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]
    #[test]
    fn agree_on_random_convex_parts(pts in prop::collection::vec((-50i64..50, -50i64..50), 3..12)) {
        let q: Vec<QPoint> = pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        let hull = pushproof::geom::convex_hull(&q);
        if hull.len() >= 3
            && let Ok(p) = Part::new(QRegion::simple(hull), None, None, None)
        {
            let r = compare(&p);
            prop_assert!(r.is_ok(), "{:?}", r);
        }
    }
}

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

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]
    #[test]
    fn agree_on_near_regular_and_star_parts(n in 3usize..10, radii in prop::collection::vec(200i64..1000, 10), jitter in prop::collection::vec(-10i64..10, 10), regular in any::<bool>()) {
        let r: Vec<i64> = if regular { vec![1000; n] } else { radii[..n].to_vec() };
        let pts = star(&r, &jitter[..n]);
        if let Some(p) = part_from(&pts, None) {
            let res = compare(&p);
            prop_assert!(res.is_ok(), "{:?}: {:?}", pts, res);
        }
    }
}

#[test]
fn agree_on_all_jittered_triangles() {
    for a in -10..10 {
        for b in -10..10 {
            for c in [-10, -3, 0, 1, 7] {
                let pts = star(&[1000, 1000, 1000], &[a, b, c]);
                if let Some(p) = part_from(&pts, None) {
                    compare(&p).unwrap_or_else(|e| panic!("{pts:?}: {e}"));
                }
            }
        }
    }
}
