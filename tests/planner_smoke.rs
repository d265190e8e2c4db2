//! Quick end-to-end expectations for the planners on hand-checkable parts.

use pushproof::certify::certify;
use pushproof::geom::{Part, QPoint, QRegion};
use pushproof::io::part_to_json;
use pushproof::mech::Action;
use pushproof::plan::{PlanOptions, Planner, plan};

fn part(pts: &[(i64, i64)]) -> Part {
    let region = QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect());
    Part::new(region, None, None, None).unwrap()
}

#[test]
fn rectangle_push_plan_orients_up_to_half_turn() {
    let p = part(&[(0, 0), (4, 0), (4, 2), (0, 2)]);
    let pl = plan(&p, Action::Push, Planner::Goldberg, &PlanOptions::default()).unwrap();
    assert_eq!(pl.symmetry, 2);
    assert_eq!(pl.final_orientations.len(), 2);
    // Two rests (long edge, short edge) each with a π/2-wide step: one push
    // leaves both; a second push rotated to centre them in one step finishes.
    assert_eq!(pl.angles.len(), 2, "{pl:?}");
}

#[test]
fn scalene_triangle_plans_with_both_planners() {
    let p = part(&[(0, 0), (10, 0), (3, 4)]);
    for planner in [Planner::Goldberg, Planner::ChenIerardi] {
        for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
            let r = plan(&p, action, planner, &PlanOptions::default());
            match (planner, action, r) {
                (_, _, Ok(pl)) => {
                    // The predicted outcome must survive exact execution.
                    let c = certify(
                        &p,
                        part_to_json(&p),
                        action,
                        &pl.angles,
                        Some(&pl.final_orientations),
                    );
                    assert!(
                        c.is_ok(),
                        "{planner:?} {action:?} {:?}: {:?}",
                        pl.angles,
                        c.err()
                    );
                }
                (Planner::ChenIerardi, Action::PushSqueeze, Err(_)) => {}
                (pl, ac, Err(e)) => panic!("{pl:?} {ac:?}: {e}"),
            }
        }
    }
}
