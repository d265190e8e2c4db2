//! The shortcuts `mech`'s exact path takes for speed give exactly what the
//! plain definitions give, on generated polygons:
//!
//! - the difference body (linear merge of edge sequences, each edge made
//!   once) is the convex hull of every pairwise difference `pᵢ − pⱼ`
//!   (brute force, O(n²) points), vertex for vertex and in the same order;
//! - the symmetry order (centred vertices made on demand) is the order
//!   found by testing every rotation of every centred vertex;
//! - a step function built from one orbit of sectors (`n/k` vertices, the
//!   symmetry verified on the vertices) is identical, field by field, to
//!   the one built from every sector with the same symmetry order.
//!
//! A wrong shortcut (a missed orbit, a reversed edge, a dropped vertex)
//! changes at least one of these on some generated polygon.

use proptest::prelude::*;
use pushproof::exact::Rational;
use pushproof::geom::{QPoint, convex_hull};
use pushproof::mech::{StepFunction, SupportPolygon};

fn pt(x: i64, y: i64) -> QPoint {
    QPoint::from_ints(x, y)
}

/// Strictly convex CCW hull of integer points (exact).
fn hull_of(pts: &[(i64, i64)]) -> Vec<QPoint> {
    let q: Vec<QPoint> = pts.iter().map(|&(x, y)| pt(x, y)).collect();
    convex_hull(&q)
}

/// The brute-force difference body: hull of all `pᵢ − pⱼ`.
fn brute_difference_body(p: &[QPoint]) -> Vec<QPoint> {
    let mut all = Vec::with_capacity(p.len() * p.len());
    for a in p {
        for b in p {
            all.push(a - b);
        }
    }
    convex_hull(&all)
}

/// Brute-force symmetry order about `c`: the largest `k ∈ {4, 2}` such that
/// the centred vertex set is closed under rotation by `2π/k`, else 1.
fn brute_symmetry(v: &[QPoint], c: &QPoint) -> u32 {
    let cen: Vec<QPoint> = v.iter().map(|p| p - c).collect();
    let closed = |f: &dyn Fn(&QPoint) -> QPoint| {
        cen.iter().all(|p| {
            let w = f(p);
            cen.iter().any(|q| q.x == w.x && q.y == w.y)
        })
    };
    if closed(&|p: &QPoint| p.perp()) {
        4
    } else if closed(&|p: &QPoint| QPoint::new(-p.x.clone(), -p.y.clone())) {
        2
    } else {
        1
    }
}

fn same_step_function(
    a: &StepFunction<Rational>,
    b: &StepFunction<Rational>,
) -> Result<(), String> {
    let eq = |x: &[QPoint], y: &[QPoint]| {
        x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.x == q.x && p.y == q.y)
    };
    if a.symmetry != b.symmetry {
        return Err(format!("symmetry {} vs {}", a.symmetry, b.symmetry));
    }
    if !eq(&a.rests, &b.rests) {
        return Err(format!("rests {:?} vs {:?}", a.rests, b.rests));
    }
    if !eq(&a.breaks, &b.breaks) {
        return Err(format!("breaks {:?} vs {:?}", a.breaks, b.breaks));
    }
    if a.rest_kinds != b.rest_kinds || a.break_kinds != b.break_kinds {
        return Err("kinds differ".into());
    }
    if a.steps != b.steps || a.at_breaks != b.at_breaks {
        return Err(format!(
            "steps {:?} / {:?} vs {:?} / {:?}",
            a.steps, a.at_breaks, b.steps, b.at_breaks
        ));
    }
    if a.degeneracies != b.degeneracies {
        return Err(format!("{:?} vs {:?}", a.degeneracies, b.degeneracies));
    }
    Ok(())
}

/// Full-sector build with the same symmetry order (no orbit shortcut).
fn full_sectors(poly: &SupportPolygon<Rational>) -> StepFunction<Rational> {
    StepFunction::from_radius_with_symmetry(poly, Some(poly.symmetry_order())).expect("builds")
}

fn check_polygon(hull: Vec<QPoint>, com: QPoint) -> Result<(), String> {
    if hull.len() < 3 {
        return Ok(());
    }
    let poly = SupportPolygon {
        vertices: hull.clone(),
        center: com.clone(),
    };
    let want = brute_symmetry(&hull, &com);
    if poly.symmetry_order() != want {
        return Err(format!(
            "symmetry {} vs brute {want}",
            poly.symmetry_order()
        ));
    }
    let body = poly.difference_body();
    let brute = brute_difference_body(&hull);
    let eq = body.vertices.len() == brute.len()
        && body
            .vertices
            .iter()
            .zip(&brute)
            .all(|(p, q)| p.x == q.x && p.y == q.y);
    if !eq {
        return Err(format!(
            "difference body {:?} vs brute {:?}",
            body.vertices, brute
        ));
    }
    let origin = QPoint::from_ints(0, 0);
    if body.symmetry_order() != brute_symmetry(&body.vertices, &origin) {
        return Err("difference body symmetry differs from brute force".into());
    }
    for p in [&poly, &body] {
        let fast = StepFunction::from_radius(p).map_err(|e| e.to_string())?;
        same_step_function(&fast, &full_sectors(p))?;
    }
    Ok(())
}

/// Rotate a chain of points by 0, π/2, π, 3π/2 about the origin: a polygon
/// with fourfold symmetry after the hull.
fn fourfold(pts: &[(i64, i64)]) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    for &(x, y) in pts {
        out.extend([(x, y), (-y, x), (-x, -y), (y, -x)]);
    }
    out
}

fn twofold(pts: &[(i64, i64)]) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    for &(x, y) in pts {
        out.extend([(x, y), (-x, -y)]);
    }
    out
}

#[test]
fn shortcuts_agree_on_rectangle_square_and_triangle() {
    for (pts, c) in [
        (vec![(-2, -1), (2, -1), (2, 1), (-2, 1)], (0, 0)),
        (vec![(-1, -1), (1, -1), (1, 1), (-1, 1)], (0, 0)),
        (vec![(0, 0), (4, 0), (0, 4)], (0, 1)),
        (vec![(0, 0), (10, 0), (3, 4)], (4, 1)),
    ] {
        check_polygon(hull_of(&pts), pt(c.0, c.1)).unwrap();
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn shortcuts_agree_on_random_convex_polygons(
        pts in proptest::collection::vec((-60i64..60, -60i64..60), 3..24),
        cx in -3i64..3, cy in -3i64..3, den in 1i64..4,
    ) {
        let hull = hull_of(&pts);
        prop_assume!(hull.len() >= 3);
        // A centre near the middle (rational), inside the hull or not:
        // classification and symmetry must agree either way.
        let n = hull.len() as i64;
        let sx = hull.iter().fold(Rational::ZERO, |a, p| &a + &p.x);
        let sy = hull.iter().fold(Rational::ZERO, |a, p| &a + &p.y);
        let com = QPoint::new(
            &(&sx / &Rational::from_int(n)) + &Rational::from_frac(cx, den).unwrap(),
            &(&sy / &Rational::from_int(n)) + &Rational::from_frac(cy, den).unwrap(),
        );
        check_polygon(hull, com).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn shortcuts_agree_on_symmetric_polygons(
        pts in proptest::collection::vec((-60i64..60, -60i64..60), 2..10),
        four in any::<bool>(),
    ) {
        let all = if four { fourfold(&pts) } else { twofold(&pts) };
        let hull = hull_of(&all);
        prop_assume!(hull.len() >= 3);
        check_polygon(hull, pt(0, 0)).map_err(TestCaseError::fail)?;
    }
}
