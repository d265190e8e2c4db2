//! The integer route against the rational derivation (its oracle): the
//! same breaks, rests, kinds, outcomes, symmetry and degeneracies, over
//! generated hulls at several scales, with symmetric parts, centre-of-mass
//! overrides and the centre's foot exactly at a vertex; and each fallback.

use super::*;
use crate::geom::{QRegion, area_centroid, convex_hull};
use crate::mech::step_function::StepFunctionError;
use crate::mech::support_polygon::SupportPolygon;
use crate::mech::transfer::{TransferFunction, generic_steps};

const ACTIONS: [Action; 3] = [Action::Push, Action::Squeeze, Action::PushSqueeze];

/// Every field of two exact step functions, equal.
fn same_steps(a: &StepFunction<Rational>, b: &StepFunction<Rational>) -> Result<(), String> {
    let diff = |what: &str| Err(format!("{what} differ: {a:?}\nvs\n{b:?}"));
    if a.symmetry != b.symmetry {
        return diff("symmetry orders");
    }
    if a.rests != b.rests || a.rest_kinds != b.rest_kinds {
        return diff("rests");
    }
    if a.breaks != b.breaks || a.break_kinds != b.break_kinds {
        return diff("breaks");
    }
    if a.steps != b.steps || a.at_breaks != b.at_breaks {
        return diff("outcomes");
    }
    if a.degeneracies != b.degeneracies {
        return diff("degeneracies");
    }
    Ok(())
}

/// The rational derivation's result.
fn oracle(
    action: Action,
    hull: &[QPoint],
    com: &QPoint,
) -> Result<StepFunction<Rational>, StepFunctionError> {
    let sp = SupportPolygon {
        vertices: hull.to_vec(),
        center: com.clone(),
    };
    generic_steps(action, &sp)
}

/// The integer route, when it applies, is the oracle; and
/// [`TransferFunction::new`] is the oracle in every case. Returns whether
/// the integer route applied.
fn agrees(action: Action, hull: &[QPoint], com: &QPoint) -> Result<bool, String> {
    let want = oracle(action, hull, com);
    let got = integer_step_function(action, hull, com);
    let tf = TransferFunction::new(action, hull.to_vec(), com.clone());
    match (&want, &tf) {
        (Ok(w), Ok(t)) => same_steps(&t.steps, w)?,
        (Err(w), Err(t)) if w == t => {}
        _ => return Err(format!("{action}: new {tf:?} vs oracle {want:?}")),
    }
    match (got, want) {
        (None, _) => Ok(false),
        (Some(g), Ok(w)) => same_steps(&g, &w).map(|()| true),
        (Some(g), Err(e)) => Err(format!("{action}: integer route {g:?}, oracle error {e}")),
    }
}

fn q(x: i64, y: i64) -> QPoint {
    QPoint::from_ints(x, y)
}

fn frac(p: i64, d: i64) -> Rational {
    Rational::from_frac(p, d).expect("nonzero denominator")
}

/// The hull of `pts` scaled by `s`, completed by a half or quarter turn
/// about the origin when `sym` is 2 or 4.
fn hull_of(pts: &[(i64, i64)], sym: u32, s: &Rational) -> Vec<QPoint> {
    let mut all: Vec<(i64, i64)> = pts.to_vec();
    for &(x, y) in pts {
        match sym {
            2 => all.push((-x, -y)),
            4 => all.extend([(-y, x), (-x, -y), (y, -x)]),
            _ => {}
        }
    }
    let scaled: Vec<QPoint> = all
        .iter()
        .map(|&(x, y)| QPoint::new(&Rational::from_int(x) * s, &Rational::from_int(y) * s))
        .collect();
    convex_hull(&scaled)
}

/// The centre of mass by `mode`: 0 the hull's centroid, 1 an override
/// `(a/b, c/b)·s`, 2 a point whose foot on edge `e` is exactly vertex `e`
/// (`h_e + t·(−d_y, d_x)` with `t = 1/7`).
fn com_of(hull: &[QPoint], mode: u8, over: (i64, i64, i64), e: usize, s: &Rational) -> QPoint {
    match mode {
        0 => {
            area_centroid(&QRegion::simple(hull.to_vec()))
                .expect("positive area")
                .1
        }
        1 => QPoint::new(&frac(over.0, over.2) * s, &frac(over.1, over.2) * s),
        _ => {
            let n = hull.len();
            let (a, b) = (&hull[e % n], &hull[(e + 1) % n]);
            let d = b - a;
            let t = frac(1, 7);
            QPoint::new(&a.x - &(&d.y * &t), &a.y + &(&d.x * &t))
        }
    }
}

fn scale_of(i: u8) -> Rational {
    match i {
        0 => Rational::ONE,
        1 => Rational::pow2(40),
        2 => Rational::pow2(-70),
        _ => Rational::pow2(100),
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(160))]

    /// Push, squeeze and push-squeeze by the integer route are the rational
    /// derivation's, field for field, at scales 1, 2^40, 2^-70 and 2^100,
    /// for asymmetric, centrally symmetric and four-fold symmetric hulls,
    /// with the centroid, an override, or a centre whose foot is a vertex;
    /// and at scales 1, 2^40, 2^-70 the integer route applies whenever the
    /// derivation succeeds.
    #[test]
    fn integer_route_is_the_rational_derivation(
        pts in proptest::collection::vec((-60i64..60, -60i64..60), 3..24),
        sym in proptest::sample::select(vec![1u32, 2, 4]),
        scale in 0u8..4,
        mode in 0u8..3,
        over in (-90i64..90, -90i64..90, 1i64..40),
        e in 0usize..64,
    ) {
        let s = scale_of(scale);
        let hull = hull_of(&pts, sym, &s);
        proptest::prop_assume!(hull.len() >= 3);
        let com = com_of(&hull, mode, over, e, &s);
        for action in ACTIONS {
            let applied = agrees(action, &hull, &com).map_err(proptest::test_runner::TestCaseError::fail)?;
            // An override far outside the hull can make the derivation itself
            // fail; the integer route then declines and the caller gets the
            // derivation's own error (`agrees` checked both agree).
            let derivable = oracle(action, &hull, &com).is_ok();
            proptest::prop_assert!(
                applied || scale == 3 || !derivable,
                "{action} fell back at scale {scale}"
            );
        }
    }

    /// Regular-ish polygons on an integer circle (many vertices, several
    /// near-ties of angles and dot products) with the centroid.
    #[test]
    fn integer_route_matches_on_many_vertex_circle_hulls(
        n in 8usize..90,
        r in 1_000i64..1_000_000,
        turn in 0u32..3,
    ) {
        let pts: Vec<(i64, i64)> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64 + f64::from(turn) * 0.1;
                ((r as f64 * a.cos()).round() as i64, (r as f64 * a.sin()).round() as i64)
            })
            .collect();
        let hull = hull_of(&pts, 1, &Rational::ONE);
        proptest::prop_assume!(hull.len() >= 3);
        let com = com_of(&hull, 0, (0, 0, 1), 0, &Rational::ONE);
        for action in ACTIONS {
            let applied = agrees(action, &hull, &com).map_err(proptest::test_runner::TestCaseError::fail)?;
            proptest::prop_assert!(applied);
        }
    }
}

#[test]
fn square_rectangle_and_octagon_keep_their_symmetry_orders() {
    let square = vec![q(-1, -1), q(1, -1), q(1, 1), q(-1, 1)];
    let rect = vec![q(-2, -1), q(2, -1), q(2, 1), q(-2, 1)];
    let octagon = vec![
        q(2, -1),
        q(2, 1),
        q(1, 2),
        q(-1, 2),
        q(-2, 1),
        q(-2, -1),
        q(-1, -2),
        q(1, -2),
    ];
    for (hull, k) in [(square, 4), (rect, 2), (octagon, 4)] {
        for action in ACTIONS {
            assert_eq!(agrees(action, &hull, &q(0, 0)), Ok(true), "{hull:?}");
        }
        let sf = integer_step_function(Action::Push, &hull, &q(0, 0)).expect("applies");
        assert_eq!(sf.symmetry, k);
        let off = integer_step_function(Action::Push, &hull, &q(1, 0)).expect("applies");
        assert_eq!(off.symmetry, 1, "an off-centre COM breaks the symmetry");
    }
}

#[test]
fn foot_exactly_at_a_vertex_is_the_same_semi_stable_point() {
    let hull = vec![q(0, 0), q(4, 0), q(0, 4)];
    let com = q(0, 1);
    for action in ACTIONS {
        assert_eq!(agrees(action, &hull, &com), Ok(true));
    }
    let sf = integer_step_function(Action::Push, &hull, &com).expect("applies");
    assert_eq!(sf.degeneracies.len(), 1);
}

#[test]
fn parallel_edges_merge_in_the_integer_difference_body() {
    // A trapezoid: two parallel edges of different lengths.
    let hull = vec![q(0, 0), q(6, 0), q(4, 3), q(1, 3)];
    assert_eq!(
        difference_body(&[(0, 0), (6, 0), (4, 3), (1, 3)]).map(|b| b.len()),
        Some(6)
    );
    for action in ACTIONS {
        assert_eq!(agrees(action, &hull, &q(2, 1)), Ok(true));
    }
}

#[test]
fn fallback_fewer_than_three_vertices() {
    let hull = vec![q(0, 0), q(1, 0)];
    for action in ACTIONS {
        assert!(integer_step_function(action, &hull, &q(0, 0)).is_none());
        assert_eq!(agrees(action, &hull, &q(0, 0)), Ok(false));
    }
}

#[test]
fn fallback_coordinate_beyond_the_lattice_limit() {
    // At 2^125 the route gives up; just below the limit it applies (with
    // 256-bit products).
    for (exponent, applies) in [(125, false), (122, true)] {
        let big = Rational::pow2(exponent);
        let hull = vec![
            q(0, 0),
            QPoint::new(big.clone(), Rational::ZERO),
            QPoint::new(Rational::ZERO, big),
        ];
        for action in ACTIONS {
            assert_eq!(agrees(action, &hull, &q(1, 1)), Ok(applies), "2^{exponent}");
        }
    }
}

#[test]
fn fallback_denominator_beyond_the_lattice_limit() {
    let hull = vec![q(0, 0), q(3, 0), q(0, 2)];
    let tiny = Rational::pow2(-130);
    let com = QPoint::new(Rational::ONE + tiny, frac(1, 2));
    assert!(integer_step_function(Action::Push, &hull, &com).is_none());
    // The squeeze does not depend on the centre: the hull alone applies.
    assert!(integer_step_function(Action::Squeeze, &hull, &com).is_some());
    for action in ACTIONS {
        agrees(action, &hull, &com).expect("same as the oracle");
    }
}

#[test]
fn fallback_collinear_hull_points_in_the_difference_body() {
    // A midpoint on the bottom edge: the merged ring has a straight turn,
    // so the integer difference body gives up and the rational route takes
    // its convex hull; the push function (no body) still applies.
    let hull = vec![q(0, 0), q(2, 0), q(4, 0), q(4, 3), q(0, 3)];
    assert!(difference_body(&[(0, 0), (2, 0), (4, 0), (4, 3), (0, 3)]).is_none());
    assert_eq!(agrees(Action::Squeeze, &hull, &q(1, 1)), Ok(false));
    assert_eq!(agrees(Action::PushSqueeze, &hull, &q(1, 1)), Ok(false));
    assert_eq!(agrees(Action::Push, &hull, &q(1, 1)), Ok(true));
}

#[test]
fn unsorted_critical_lists_are_sorted_like_the_rational_route() {
    // Not a rotation of a sorted list, and a repeated direction (the first
    // kept): the fallback sort.
    let cr = vec![
        ((1, 1), CriticalKind::Stable),
        ((1, 0), CriticalKind::Unstable),
        ((-1, 1), CriticalKind::Stable),
        ((2, 2), CriticalKind::Unstable),
        ((0, -1), CriticalKind::Unstable),
    ];
    let got = angle_sorted(cr);
    let dirs: Vec<Lattice> = got.iter().map(|c| c.0).collect();
    assert_eq!(dirs, vec![(1, 0), (1, 1), (-1, 1), (0, -1)]);
    assert_eq!(got[1].1, CriticalKind::Stable);
    // A rotation of a sorted list is rotated into place.
    let cr = vec![
        ((0, -1), CriticalKind::Stable),
        ((1, 0), CriticalKind::Unstable),
        ((0, 1), CriticalKind::Stable),
    ];
    let dirs: Vec<Lattice> = angle_sorted(cr).iter().map(|c| c.0).collect();
    assert_eq!(dirs, vec![(1, 0), (0, 1), (0, -1)]);
}

#[test]
fn lattice_values_reduce_to_the_rational_ones() {
    assert_eq!(off_lattice(6, 4), frac(3, 2));
    assert_eq!(off_lattice(-6, 4), frac(-3, 2));
    assert_eq!(off_lattice(0, 9), Rational::ZERO);
    assert_eq!(off_lattice(7, 1), Rational::from_int(7));
    let p = QPoint::new(frac(1, 6), frac(-3, 4));
    let l = common_multiple([&p].into_iter()).expect("small");
    assert_eq!(l, 12);
    assert_eq!(onto_lattice(&p, l), Some((2, -9)));
}
