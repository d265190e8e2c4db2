//! Degenerate inputs are classified exactly (DESIGN: "where float planners
//! fail silently"): semi-stable points, parallel edges, collinear vertices,
//! symmetric parts, push rests exactly on squeeze equilibria.

use pushproof::certify::plan_and_certify;
use pushproof::exact::Rational;
use pushproof::geom::{Part, QPoint, QRegion, same_direction};
use pushproof::io::part_to_json;
use pushproof::mech::{Action, Degeneracy, TransferFunction};
use pushproof::plan::{PlanOptions, Planner};

fn part(pts: &[(i64, i64)], com: Option<(i64, i64)>) -> Part {
    let region = QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect());
    Part::new(
        region,
        com.map(|(x, y)| QPoint::from_ints(x, y)),
        None,
        None,
    )
    .unwrap()
}

fn tf(p: &Part, a: Action) -> TransferFunction<Rational> {
    TransferFunction::new(a, p.hull.clone(), p.com.clone()).unwrap()
}

#[test]
fn collinear_vertices_do_not_change_the_transfer_function() {
    let plain = part(&[(0, 0), (6, 0), (6, 2), (0, 2)], None);
    let extra = part(
        &[
            (0, 0),
            (2, 0),
            (3, 0),
            (6, 0),
            (6, 1),
            (6, 2),
            (3, 2),
            (0, 2),
            (0, 1),
        ],
        None,
    );
    for a in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
        let (x, y) = (tf(&plain, a).steps, tf(&extra, a).steps);
        assert_eq!(x.breaks.len(), y.breaks.len());
        assert!(
            x.breaks
                .iter()
                .zip(&y.breaks)
                .all(|(p, q)| same_direction(p, q))
        );
        assert!(
            x.rests
                .iter()
                .zip(&y.rests)
                .all(|(p, q)| same_direction(p, q))
        );
        assert_eq!(x.steps, y.steps);
    }
}

#[test]
fn parallel_edges_merge_in_the_diameter_function() {
    // Parallelogram: its difference body is the doubled parallelogram (4
    // vertices, not 8), so the squeeze has 2 rests per half-turn at most.
    let p = part(&[(0, 0), (4, 0), (5, 2), (1, 2)], None);
    let s = tf(&p, Action::Squeeze).steps;
    assert_eq!(s.symmetry, 2);
    assert!(s.rests.len() <= 2, "{:?}", s.rests);
    assert!(
        s.rests
            .iter()
            .any(|r| same_direction(r, &QPoint::from_ints(0, 1))),
        "the long sides' normal is a squeeze rest: {:?}",
        s.rests
    );
}

#[test]
fn com_foot_exactly_at_a_vertex_is_semi_stable_and_plans_still_certify() {
    let p = part(&[(0, 0), (4, 0), (-1, 4)], Some((0, 1)));
    let push = tf(&p, Action::Push).steps;
    assert!(
        push.degeneracies
            .iter()
            .any(|d| matches!(d, Degeneracy::SemiStablePoint { .. }))
    );
    assert!(
        push.steps.iter().any(|o| !o.is_single()),
        "a step with two possible outcomes"
    );
    for a in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
        let r = plan_and_certify(
            &p,
            part_to_json(&p),
            a,
            Planner::Goldberg,
            &PlanOptions::default(),
        );
        assert!(r.is_ok(), "{a:?}: {:?}", r.err());
    }
}

#[test]
fn symmetric_parts_are_oriented_up_to_their_symmetry() {
    for (pts, k) in [
        (vec![(-1, -1), (1, -1), (1, 1), (-1, 1)], 4u32),
        (vec![(0, 0), (6, 0), (6, 2), (0, 2)], 2),
        (vec![(0, 0), (6, 0), (7, 2), (1, 2)], 2),
    ] {
        let p = part(&pts, None);
        let (pl, c, _) = plan_and_certify(
            &p,
            part_to_json(&p),
            Action::Push,
            Planner::Goldberg,
            &PlanOptions::default(),
        )
        .unwrap();
        assert_eq!(pl.symmetry, k);
        assert_eq!(c.report.final_orientations.len(), k as usize);
    }
}

#[test]
fn push_rest_exactly_on_a_squeeze_break_carries_the_squeeze_run() {
    // A push rest is an edge normal of P, hence of the difference body, so it
    // can never be a smooth maximum of d (an unstable squeeze equilibrium);
    // it can be a semi-stable squeeze point, where the squeeze may stop or
    // roll on. Search small integer triangles for that coincidence.
    use pushproof::mech::{Location, StepFunction, SupportPolygon};
    let mut found = 0;
    for x in -6..9i64 {
        for y in 1..9i64 {
            for w in 2..9i64 {
                let pts = [(0, 0), (w, 0), (x, y)];
                let Ok(p) = Part::new(
                    QRegion::simple(pts.iter().map(|&(a, b)| QPoint::from_ints(a, b)).collect()),
                    None,
                    None,
                    None,
                ) else {
                    continue;
                };
                let sp = SupportPolygon {
                    vertices: p.hull.clone(),
                    center: p.com.clone(),
                };
                let push = StepFunction::from_radius(&sp).unwrap();
                let sq = StepFunction::from_radius(&sp.difference_body()).unwrap();
                for r in &push.rests {
                    if let Location::AtBreak(j) = sq.locate(r) {
                        assert!(
                            sq.at_breaks[j].is_some(),
                            "{pts:?}: a push rest on an unstable squeeze break is impossible"
                        );
                        let ps = tf(&p, Action::PushSqueeze).steps;
                        assert!(!ps.steps.is_empty());
                        let res = plan_and_certify(
                            &p,
                            part_to_json(&p),
                            Action::PushSqueeze,
                            Planner::Goldberg,
                            &PlanOptions::default(),
                        );
                        assert!(res.is_ok(), "{pts:?}: {:?}", res.err());
                        found += 1;
                    }
                }
            }
        }
    }
    eprintln!("{found} push rests exactly on semi-stable squeeze points");
    assert!(found > 0, "the search range should contain such a triangle");
}
