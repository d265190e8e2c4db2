//! Exact 3D convex hull of rational points (incremental, with filtered
//! orientation tests), with coplanar triangles merged into polygonal faces.
//!
//! Algorithm: an initial tetrahedron of four affinely independent points,
//! then each further point is inserted: the faces it sees strictly
//! (`orient3d > 0`) are removed and the horizon is coned to the point.
//! Points on or inside the current hull are skipped, so a point is never
//! added unless it is strictly outside. Adjacent triangles whose planes
//! coincide (exact test) are merged into one convex polygonal face, and
//! vertices where a face boundary runs straight on are dropped, so the
//! result's vertices are exactly the extreme points of the input.
//! Cost `O(n·F)` filtered orientation tests (`F` = current face count).

use std::collections::{HashMap, HashSet};

use crate::exact::{Interval, Sign};

use super::error::Geom3Error;
use super::point3::{QPoint3, orient3d_filtered};

/// A hull as triangles over input indices, outward oriented (`(b − a) ×
/// (c − a)` points out).
pub(crate) struct TriangleHull {
    pub(crate) triangles: Vec<[usize; 3]>,
}

/// Incremental exact hull of `pts` (distinct points; at least 4). Errors:
/// collinear or coplanar input.
pub(crate) fn triangle_hull(pts: &[QPoint3], what: &str) -> Result<TriangleHull, Geom3Error> {
    let enc: Vec<[Interval; 3]> = pts.iter().map(QPoint3::enclosure).collect();
    let o = |a: usize, b: usize, c: usize, d: usize| {
        orient3d_filtered(
            &pts[a], &pts[b], &pts[c], &pts[d], &enc[a], &enc[b], &enc[c], &enc[d],
        )
    };
    if pts.len() < 4 {
        return Err(Geom3Error::TooFewPoints {
            what: what.to_string(),
            count: pts.len(),
        });
    }
    let a = 0;
    let b = 1;
    let ab = pts[b].sub(&pts[a]);
    let c = (2..pts.len())
        .find(|&i| !ab.cross(&pts[i].sub(&pts[a])).is_zero())
        .ok_or_else(|| Geom3Error::Collinear {
            what: what.to_string(),
        })?;
    let (d, sd) = (2..pts.len())
        .filter(|&i| i != c)
        .map(|i| (i, o(a, b, c, i)))
        .find(|(_, s)| *s != Sign::Zero)
        .ok_or_else(|| Geom3Error::Coplanar {
            what: what.to_string(),
            a,
            b,
            c,
        })?;
    // Orient so that d is below abc (inside).
    let (b, c) = if sd == Sign::Positive { (c, b) } else { (b, c) };
    let mut tris: Vec<[usize; 3]> = vec![[a, b, c], [a, d, b], [b, d, c], [c, d, a]];
    let mut alive: Vec<bool> = vec![true; 4];
    let used: HashSet<usize> = [a, b, c, d].into_iter().collect();
    for p in 0..pts.len() {
        if used.contains(&p) {
            continue;
        }
        let visible: Vec<usize> = (0..tris.len())
            .filter(|&t| alive[t] && o(tris[t][0], tris[t][1], tris[t][2], p) == Sign::Positive)
            .collect();
        if visible.is_empty() {
            continue;
        }
        let mut vis_edges: HashSet<(usize, usize)> = HashSet::new();
        for &t in &visible {
            let [x, y, z] = tris[t];
            vis_edges.extend([(x, y), (y, z), (z, x)]);
            alive[t] = false;
        }
        // The horizon in a fixed order (not the hash set's), so the
        // triangle and face order — and every certificate listing faces —
        // is the same on every run.
        let mut horizon: Vec<(usize, usize)> = vis_edges
            .iter()
            .filter(|&&(x, y)| !vis_edges.contains(&(y, x)))
            .copied()
            .collect();
        horizon.sort_unstable();
        for (x, y) in horizon {
            tris.push([x, y, p]);
            alive.push(true);
        }
    }
    let triangles = tris
        .into_iter()
        .zip(alive)
        .filter_map(|(t, a)| a.then_some(t))
        .collect();
    Ok(TriangleHull { triangles })
}

/// One merged face: its boundary cycle (input indices, counter-clockwise
/// seen from outside) and an outward normal (not normalized).
pub(crate) struct MergedFace {
    pub(crate) cycle: Vec<usize>,
    pub(crate) normal: QPoint3,
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// Merge coplanar adjacent triangles into polygonal faces and drop
/// straight-through boundary vertices.
pub(crate) fn merge_faces(
    pts: &[QPoint3],
    hull: &TriangleHull,
) -> Result<Vec<MergedFace>, Geom3Error> {
    let tris = &hull.triangles;
    let mut edge_of: HashMap<(usize, usize), usize> = HashMap::new();
    for (t, &[x, y, z]) in tris.iter().enumerate() {
        for e in [(x, y), (y, z), (z, x)] {
            edge_of.insert(e, t);
        }
    }
    let mut parent: Vec<usize> = (0..tris.len()).collect();
    for (t, &[x, y, z]) in tris.iter().enumerate() {
        for (e0, e1) in [(x, y), (y, z), (z, x)] {
            let Some(&u) = edge_of.get(&(e1, e0)) else {
                return Err(Geom3Error::Internal {
                    what: format!("hull edge ({e0}, {e1}) has no twin"),
                });
            };
            let opp = tris[u]
                .iter()
                .copied()
                .find(|&w| w != e0 && w != e1)
                .unwrap_or(e0);
            if super::point3::orient3d(&pts[x], &pts[y], &pts[z], &pts[opp]) == Sign::Zero {
                let (ra, rb) = (find(&mut parent, t), find(&mut parent, u));
                parent[ra] = rb;
            }
        }
    }
    let mut groups: HashMap<usize, Vec<usize>> = HashMap::new();
    for t in 0..tris.len() {
        let r = find(&mut parent, t);
        groups.entry(r).or_default().push(t);
    }
    let mut roots: Vec<usize> = groups.keys().copied().collect();
    roots.sort_unstable();
    let mut faces = Vec::with_capacity(roots.len());
    for r in roots {
        let g = &groups[&r];
        let mut edges: HashSet<(usize, usize)> = HashSet::new();
        for &t in g {
            let [x, y, z] = tris[t];
            edges.extend([(x, y), (y, z), (z, x)]);
        }
        let mut next: HashMap<usize, usize> = HashMap::new();
        for &(x, y) in &edges {
            if !edges.contains(&(y, x)) && next.insert(x, y).is_some() {
                return Err(Geom3Error::Internal {
                    what: "a merged face boundary is not a simple cycle".into(),
                });
            }
        }
        let Some(&start) = next.keys().min() else {
            return Err(Geom3Error::Internal {
                what: "a merged face has no boundary".into(),
            });
        };
        let mut cycle = vec![start];
        let mut cur = next[&start];
        while cur != start {
            if cycle.len() > next.len() {
                return Err(Geom3Error::Internal {
                    what: "a merged face boundary does not close".into(),
                });
            }
            cycle.push(cur);
            cur = next.get(&cur).copied().unwrap_or(start);
        }
        if cycle.len() != next.len() {
            return Err(Geom3Error::Internal {
                what: "a merged face boundary has more than one cycle".into(),
            });
        }
        // Drop vertices where the boundary runs straight on.
        let k = cycle.len();
        let straight = |i: usize| {
            let (p, v, q) = (
                &pts[cycle[(i + k - 1) % k]],
                &pts[cycle[i]],
                &pts[cycle[(i + 1) % k]],
            );
            p.sub(v).cross(&q.sub(v)).is_zero()
        };
        let keep: Vec<usize> = (0..k).filter(|&i| !straight(i)).map(|i| cycle[i]).collect();
        let [x, y, z] = tris[g[0]];
        let normal = pts[y].sub(&pts[x]).cross(&pts[z].sub(&pts[x]));
        faces.push(MergedFace {
            cycle: keep,
            normal,
        });
    }
    Ok(faces)
}
