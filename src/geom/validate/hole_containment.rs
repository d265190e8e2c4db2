//! Hole placement: every simple hole inside the outline, and no simple
//! hole inside another (rings already reported in contact are skipped).

use crate::exact::Rational;
use crate::geom::point::QPoint;

use super::region_issue::{ApproxPoint, RegionIssue};
use super::segment_contact::{RingLocation, point_in_ring};
use super::{Issues, Prepared};

/// Report holes outside the outline and holes nested in other holes.
pub(super) fn check_containment(prepared: &[Prepared], issues: &mut Issues) {
    let Some(outline) = prepared.first() else {
        return;
    };
    let contact_rings = ring_contacts(issues);
    let holes = &prepared[1..];
    if outline.simple {
        for (k, h) in holes.iter().enumerate() {
            if !h.simple || contact_rings.contains(&(0, k + 1)) {
                continue;
            }
            if point_in_ring(&h.pts[0], &outline.pts) == RingLocation::Outside {
                issues.push(RegionIssue::HoleOutsideOutline {
                    hole: k,
                    vertex: h.orig[0],
                    at: ApproxPoint::of(&h.pts[0]),
                });
            }
        }
    }
    let boxes: Vec<Option<[Rational; 4]>> = holes
        .iter()
        .map(|h| if h.simple { Some(bbox(&h.pts)) } else { None })
        .collect();
    for a in 0..holes.len() {
        for b in a + 1..holes.len() {
            let (Some(ba), Some(bb)) = (&boxes[a], &boxes[b]) else {
                continue;
            };
            if contact_rings.contains(&(a + 1, b + 1)) {
                continue;
            }
            if box_inside(ba, bb)
                && point_in_ring(&holes[a].pts[0], &holes[b].pts) == RingLocation::Inside
            {
                issues.push(RegionIssue::HoleInsideHole { inner: a, outer: b });
            } else if box_inside(bb, ba)
                && point_in_ring(&holes[b].pts[0], &holes[a].pts) == RingLocation::Inside
            {
                issues.push(RegionIssue::HoleInsideHole { inner: b, outer: a });
            }
        }
    }
}

/// Ring pairs (0 = outline, k + 1 = hole k) already reported in contact.
fn ring_contacts(issues: &Issues) -> Vec<(usize, usize)> {
    issues
        .list
        .iter()
        .filter_map(|i| match i {
            RegionIssue::HoleTouchesOutline { hole, .. } => Some((0, hole + 1)),
            RegionIssue::HolesIntersect { hole_a, hole_b, .. } => Some((hole_a + 1, hole_b + 1)),
            _ => None,
        })
        .collect()
}

/// `[xmin, ymin, xmax, ymax]` of a nonempty ring.
fn bbox(pts: &[QPoint]) -> [Rational; 4] {
    let mut b = [
        Rational::ZERO,
        Rational::ZERO,
        Rational::ZERO,
        Rational::ZERO,
    ];
    if let Some(p) = pts.first() {
        b = [p.x.clone(), p.y.clone(), p.x.clone(), p.y.clone()];
    }
    for p in pts {
        if p.x < b[0] {
            b[0] = p.x.clone();
        }
        if p.y < b[1] {
            b[1] = p.y.clone();
        }
        if p.x > b[2] {
            b[2] = p.x.clone();
        }
        if p.y > b[3] {
            b[3] = p.y.clone();
        }
    }
    b
}

fn box_inside(inner: &[Rational; 4], outer: &[Rational; 4]) -> bool {
    inner[0] >= outer[0] && inner[1] >= outer[1] && inner[2] <= outer[2] && inner[3] <= outer[3]
}
