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

/// P_I has the vertices v = (±1, 3/4)/k and P_E the edge y = 1/k: the
/// equation ⟨v,u⟩⟨N,u⟩ = c‖u‖² is −(1 ∓ s/2)² = 0 in the slope s, a double
/// root at u = (±1, 2): δ_E touches r_I there without crossing (two exact
/// tangencies).
fn tangent_part(k: i64) -> TolerancedPart {
    let inner = vec![
        pt(q(-1, k), q(-1, k)),
        pt(q(1, k), q(-1, k)),
        pt(q(1, k), q(3, 4 * k)),
        pt(q(-1, k), q(3, 4 * k)),
    ];
    let outer = vec![
        pt(q(-3, 2 * k), q(-3, 2 * k)),
        pt(q(3, 2 * k), q(-3, 2 * k)),
        pt(q(3, 2 * k), q(1, k)),
        pt(q(-3, 2 * k), q(1, k)),
    ];
    TolerancedPart::new(inner, outer, pt(q(0, 1), q(0, 1)), None, "tangent").unwrap()
}

const SCALES: [i64; 10] = [1, 3, 5, 7, 9, 11, 13, 17, 19, 23];

#[test]
fn exact_path_reports_the_tangencies_of_delta_e_and_r_i() {
    for k in SCALES {
        let e = ZoneExact::new(&tangent_part(k))
            .critical_intervals()
            .unwrap();
        let mut t: Vec<f64> = e.tangencies.iter().map(|d| d.to_f64()).collect();
        t.sort_by(f64::total_cmp);
        assert_eq!(t.len(), 2, "k = {k}: {:?}", e.tangencies);
        assert!((t[0] - 2f64.atan2(1.0)).abs() < 1e-12 && (t[1] - 2f64.atan2(-1.0)).abs() < 1e-12);
        // No unstable interval contains a tangency or ends at it.
        for iv in e.intervals.iter().filter(|i| i.kind.is_unstable()) {
            for &x in &t {
                assert!(
                    !(iv.lo.to_f64() - 1e-9 < x && x < iv.hi.to_f64() + 1e-9),
                    "k = {k}: {iv:?}"
                );
            }
        }
    }
}

#[test]
fn f64_path_misses_some_of_the_exact_tangencies() {
    // The f64 roots of δ_E = r_I near a tangency come from acos of a value
    // within rounding of 1: no root, or two roots ~1e-8 apart with a sliver
    // between them, or (by luck) one root; and f64 never knows it is a
    // double root. Over the scaled copies at least one tangency is
    // mis-resolved by f64, while the exact path gets every one (test above).
    let mut wrong = Vec::new();
    for k in SCALES {
        let roots = ZoneF64::new(&tangent_part(k)).delta_equals_r_inner();
        for t in [2f64.atan2(1.0), 2f64.atan2(-1.0)] {
            let near = roots.iter().filter(|r| (*r - t).abs() < 1e-6).count();
            if near != 1 {
                wrong.push((k, t, near));
            }
        }
    }
    eprintln!("f64 mis-resolved tangencies (scale, angle, roots found): {wrong:?}");
    assert!(!wrong.is_empty(), "f64 resolved every tangency to one root");
}

/// Documented differences from the perfect-part planner in the thin-zone limit.
const KNOWN_DIFFERENCES: &[&str] = &[
    "Algorithm 2 may need one push more than Goldberg's plan to reach a single orientation: the toleranced planner pushes closed translates offset by ε into the unstable intervals, while Goldberg's steps are half-open arcs that can be aligned exactly with a basin (measured on the hexagon below: 7 vs 6 pushes)",
];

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
            // KNOWN_DIFFERENCES[0]: Goldberg's length or one more.
            let g = pp.angles.len();
            assert!(
                k == Some(g) || k == Some(g + 1),
                "ε = {eps}: {k:?} vs {g} ({})",
                KNOWN_DIFFERENCES[0]
            );
        }
        widths.push(pl.final_interval[1] - pl.final_interval[0]);
    }
    assert!(widths[2] < widths[1] && widths[1] < widths[0], "{widths:?}");
    assert!(widths[2] < 1e-4, "{widths:?}");
}
