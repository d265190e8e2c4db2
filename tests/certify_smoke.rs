//! certify → check on hand-checkable parts.

use pushproof::certify::certify;
use pushproof::geom::{Part, QPoint, QRegion};
use pushproof::io::part_to_json;
use pushproof::mech::Action;
use pushproof::plan::{PlanOptions, Planner, plan};

fn part(pts: &[(i64, i64)]) -> Part {
    Part::new(
        QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()),
        None,
        None,
        None,
    )
    .unwrap()
}

#[test]
fn planned_rectangle_and_triangle_certify_for_every_action() {
    for pts in [
        vec![(0, 0), (4, 0), (4, 2), (0, 2)],
        vec![(0, 0), (10, 0), (3, 4)],
        vec![(0, 0), (8, 0), (8, 2), (2, 2), (2, 6), (0, 6)],
    ] {
        let p = part(&pts);
        for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
            let pl = plan(&p, action, Planner::Goldberg, &PlanOptions::default()).unwrap();
            let c = certify(
                &p,
                part_to_json(&p),
                action,
                &pl.angles,
                Some(&pl.final_orientations),
            );
            let c = c.unwrap_or_else(|e| panic!("{pts:?} {action:?} {:?}: {e}", pl.angles));
            assert!(c.report.is_valid());
            assert_eq!(
                c.report.final_orientations.len(),
                pl.final_orientations.len()
            );
        }
    }
}
