//! The exact classification detects coincidences the f64 path cannot, and
//! the toleranced planner agrees with the perfect-part planner as the zone
//! width goes to 0.

use pushproof::exact::Rational;
use pushproof::geom::QPoint;
use pushproof::io::toleranced_part::TolerancedPart;
use pushproof::mech::variation::{PushBoundsF64, ZoneExact, ZoneF64, thin_zone};
use pushproof::plan::variation::{VariationOptions, plan_with_bounds};

fn q(p: i64, d: i64) -> Rational {
    Rational::from_frac(p, d).unwrap()
}

fn pt(x: Rational, y: Rational) -> QPoint {
    QPoint::new(x, y)
}

/// P_I has the vertex v = (1, 3/4) and P_E the edge y = 1: the equation
/// ⟨v,u⟩⟨N,u⟩ = c‖u‖² is −(1 − s/2)² = 0 in the slope s, a double root at
/// u = (1, 2): δ_E touches r_I there without crossing (an exact tangency).
fn tangent_part() -> TolerancedPart {
    let inner = vec![
        pt(q(-1, 1), q(-1, 1)),
        pt(q(1, 1), q(-1, 1)),
        pt(q(1, 1), q(3, 4)),
        pt(q(-1, 1), q(3, 4)),
    ];
    let outer = vec![
        pt(q(-3, 2), q(-3, 2)),
        pt(q(3, 2), q(-3, 2)),
        pt(q(3, 2), q(1, 1)),
        pt(q(-3, 2), q(1, 1)),
    ];
    TolerancedPart::new(inner, outer, pt(q(0, 1), q(0, 1)), None, "tangent").unwrap()
}

#[test]
fn exact_path_reports_the_tangency_of_delta_e_and_r_i() {
    let part = tangent_part();
    let e = ZoneExact::new(&part).critical_intervals().unwrap();
    assert_eq!(e.tangencies.len(), 1, "{:?}", e.tangencies);
    let t = e.tangencies[0].to_f64();
    assert!((t - 2f64.atan2(1.0)).abs() < 1e-12);
    // No unstable interval has the tangency inside or as an end.
    for iv in &e.intervals {
        if iv.kind.is_unstable() {
            assert!(
                !(iv.lo.to_f64() - 1e-9 < t && t < iv.hi.to_f64() + 1e-9),
                "{iv:?}"
            );
        }
    }
}

#[test]
fn f64_path_cannot_resolve_the_tangency() {
    // The f64 roots of δ_E = r_I near the tangency: acos of a value within
    // rounding of 1 gives either no root or two roots ~1e-8 apart, with a
    // spurious (possibly unstable) sliver between them; the exact path has one
    // double root and no sliver. Pin what the f64 path does so a change is seen.
    let part = tangent_part();
    let roots = ZoneF64::new(&part).delta_equals_r_inner();
    let t = 2f64.atan2(1.0);
    let near: Vec<f64> = roots
        .iter()
        .copied()
        .filter(|r| (r - t).abs() < 1e-6)
        .collect();
    assert_ne!(
        near.len(),
        1,
        "f64 found exactly one root {near:?}; the exact double root is one point"
    );
}

#[test]
fn thin_zone_agrees_with_the_perfect_part_planner() {
    use pushproof::geom::{Part, QRegion};
    use pushproof::mech::Action;
    use pushproof::plan::{PlanOptions, Planner, plan};
    // A generic convex part, translated so its centroid is the origin.
    let raw = [
        (40i64, 3i64),
        (25, 31),
        (-22, 27),
        (-41, -2),
        (-15, -33),
        (30, -28),
    ];
    let mut pts: Vec<QPoint> = raw.iter().map(|&(x, y)| pt(q(x, 1), q(y, 1))).collect();
    let part0 = Part::new(QRegion::simple(pts.clone()), None, None, None).unwrap();
    let c = part0.com.clone();
    for p in &mut pts {
        *p = pt(&p.x - &c.x, &p.y - &c.y);
    }
    let perfect = Part::new(QRegion::simple(pts.clone()), None, None, None).unwrap();
    let pp = plan(
        &perfect,
        Action::Push,
        Planner::Goldberg,
        &PlanOptions::default(),
    )
    .unwrap();
    assert_eq!(pp.final_orientations.len(), 1);
    let mut widths = Vec::new();
    for eps in [q(1, 1000), q(1, 100_000), q(1, 10_000_000)] {
        let t = thin_zone(&pts, &eps).unwrap();
        let b = PushBoundsF64::new(ZoneF64::new(&t));
        let pl = plan_with_bounds(
            &b,
            &VariationOptions {
                pushes: 30,
                ..Default::default()
            },
        );
        // Pushes until the interval is below 1e-2 rad: Algorithm 2 and
        // Goldberg's planner are both greedy on interval lengths, so in the
        // limit they need the same number of pushes.
        let k = pl.lengths.iter().position(|&x| x < 1e-2);
        eprintln!(
            "ε = {eps}: lengths {:?}, Goldberg plan length {}",
            pl.lengths,
            pp.angles.len()
        );
        if eps != q(1, 1000) {
            assert_eq!(k, Some(pp.angles.len()), "ε = {eps}");
        }
        widths.push(pl.final_interval[1] - pl.final_interval[0]);
    }
    assert!(widths[2] < widths[1] && widths[1] < widths[0], "{widths:?}");
    assert!(widths[2] < 1e-4, "{widths:?}");
}
