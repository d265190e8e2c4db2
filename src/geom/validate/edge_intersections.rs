//! Simplicity and ring contacts: the edge pairs whose rigorous f64
//! bounding boxes overlap (a sweep in x) are decided exactly; an improper
//! meeting of two edges of one ring is a self-intersection or a spike, a
//! meeting of two rings is a hole touching the outline or two holes meeting.

use std::collections::BTreeMap;

use crate::exact::{Orientation, Sign};

use super::region_issue::{ApproxPoint, Contact, EdgeRef, RegionIssue};
use super::segment_contact::{contact_point, segment_contact};
use super::{Issues, Prepared};

/// An edge in the sweep, with a rigorous f64 bounding box.
struct SweepEdge {
    ring: usize,
    index: usize,
    xlo: f64,
    xhi: f64,
    ylo: f64,
    yhi: f64,
}

/// First contact found between two rings, and how many edge pairs touch.
struct RingContact {
    edge_a: EdgeRef,
    edge_b: EdgeRef,
    contact: Contact,
    at: ApproxPoint,
    pairs: usize,
}

/// Test every candidate edge pair of the usable rings; mark rings that are
/// not simple and report every improper meeting.
pub(super) fn check_intersections(prepared: &mut [Prepared], issues: &mut Issues) {
    let mut edges: Vec<SweepEdge> = Vec::new();
    for (r, p) in prepared.iter().enumerate() {
        if !p.usable {
            continue;
        }
        let encl: Vec<_> = p
            .pts
            .iter()
            .map(|q| (q.x.enclosure(), q.y.enclosure()))
            .collect();
        let n = encl.len();
        for i in 0..n {
            let (ax, ay) = encl[i];
            let (bx, by) = encl[(i + 1) % n];
            edges.push(SweepEdge {
                ring: r,
                index: i,
                xlo: ax.lo.min(bx.lo),
                xhi: ax.hi.max(bx.hi),
                ylo: ay.lo.min(by.lo),
                yhi: ay.hi.max(by.hi),
            });
        }
    }
    edges.sort_by(|a, b| a.xlo.total_cmp(&b.xlo));

    let mut between: BTreeMap<(usize, usize), RingContact> = BTreeMap::new();
    let mut not_simple = vec![false; prepared.len()];
    'outer: for i in 0..edges.len() {
        let e = &edges[i];
        for f in &edges[i + 1..] {
            if f.xlo > e.xhi {
                break;
            }
            if f.ylo > e.yhi || e.ylo > f.yhi {
                continue;
            }
            if issues.full {
                break 'outer;
            }
            let (e, f) = if (e.ring, e.index) <= (f.ring, f.index) {
                (e, f)
            } else {
                (f, e)
            };
            if e.ring == f.ring {
                if same_ring_pair(&prepared[e.ring], e.index, f.index, issues) {
                    not_simple[e.ring] = true;
                }
            } else {
                let (pa, pb) = (&prepared[e.ring], &prepared[f.ring]);
                let na = pa.pts.len();
                let nb = pb.pts.len();
                let (a, b) = (&pa.pts[e.index], &pa.pts[(e.index + 1) % na]);
                let (c, d) = (&pb.pts[f.index], &pb.pts[(f.index + 1) % nb]);
                if let Some(contact) = segment_contact(a, b, c, d) {
                    between
                        .entry((e.ring, f.ring))
                        .and_modify(|rc| rc.pairs += 1)
                        .or_insert_with(|| RingContact {
                            edge_a: pa.edge(e.index),
                            edge_b: pb.edge(f.index),
                            contact,
                            at: contact_point(a, b, c, d, contact),
                            pairs: 1,
                        });
                }
            }
        }
    }
    for (r, bad) in not_simple.into_iter().enumerate() {
        if bad {
            prepared[r].simple = false;
        }
    }
    for ((ra, rb), rc) in between {
        // Ring index 0 is the outline; ring r ≥ 1 is hole r − 1.
        let issue = if ra == 0 {
            RegionIssue::HoleTouchesOutline {
                hole: rb - 1,
                hole_edge: rc.edge_b,
                outline_edge: rc.edge_a,
                contact: rc.contact,
                at: rc.at,
                pairs: rc.pairs,
            }
        } else {
            RegionIssue::HolesIntersect {
                hole_a: ra - 1,
                hole_b: rb - 1,
                edge_a: rc.edge_a,
                edge_b: rc.edge_b,
                contact: rc.contact,
                at: rc.at,
                pairs: rc.pairs,
            }
        };
        issues.push(issue);
    }
}

/// Test edges `i < j` of one ring; `true` when they meet improperly.
fn same_ring_pair(p: &Prepared, i: usize, j: usize, issues: &mut Issues) -> bool {
    let n = p.pts.len();
    let seg = |k: usize| (&p.pts[k], &p.pts[(k + 1) % n]);
    let (a, b) = seg(i);
    let (c, d) = seg(j);
    let shared = if j == i + 1 {
        Some((i + 1) % n)
    } else if i == 0 && j == n - 1 {
        Some(0)
    } else {
        None
    };
    match shared {
        Some(v) => {
            // Consecutive edges share vertex v; improper only when they overlap.
            let prev = &p.pts[(v + n - 1) % n];
            let here = &p.pts[v];
            let next = &p.pts[(v + 1) % n];
            if p.orient((v + n - 1) % n, v, (v + 1) % n) == Orientation::Collinear
                && (prev - here).dot(&(next - here)).sign() == Sign::Positive
            {
                issues.push(RegionIssue::Spike {
                    ring: p.ring,
                    vertex: p.orig[v],
                    at: ApproxPoint::of(here),
                });
                return true;
            }
            false
        }
        None => match segment_contact(a, b, c, d) {
            Some(contact) => {
                issues.push(RegionIssue::SelfIntersection {
                    ring: p.ring,
                    edge_a: p.edge(i),
                    edge_b: p.edge(j),
                    contact,
                    at: contact_point(a, b, c, d, contact),
                });
                true
            }
            None => false,
        },
    }
}
