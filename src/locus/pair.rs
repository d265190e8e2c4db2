//! A validated tolerance pair `P_I ⊆ P_E`: both regions validated, and the
//! containment decided exactly.
//!
//! # The containment test
//!
//! For regular closed regions `A = P_I`, `B = P_E` (simple rings, holes
//! strictly inside and disjoint, as [`validate_region`] guarantees),
//! `A ⊆ B ⟺ int(A) ∩ ext(B) = ∅`. Cut every edge of either region at every
//! point where the other region's boundary meets it (crossings, touching
//! vertices, ends of collinear overlaps). The test is:
//!
//! 1. every vertex of `A` is in `B` (inside or on the boundary) — only so
//!    the error can name a vertex; 2. implies it;
//! 2. for every piece of an edge `e` of `A`, the point just beside the
//!    piece's midpoint `q` on `A`'s interior side lies in `int(B)`: if `q` is
//!    strictly inside `B` that holds, if `q` is outside `B` it fails, and if
//!    `q` is on `B`'s boundary the piece overlaps exactly one edge `f` of `B`
//!    (a midpoint is no cut point, hence no vertex of `B`), and it holds iff
//!    `e` and `f` have their region interiors on the same side;
//! 3. for every piece of an edge of `B` not overlapping an edge of `A`, the
//!    midpoint is not in `int(A)` (this catches a hole of `P_E` lying in
//!    the interior of `P_I`).
//!
//! *Sufficiency.* If `C` is a component of the open set `int(A) ∩ ext(B)`,
//! its boundary consists of edge pieces; take one piece `σ` with `C` on one
//! side. If `σ` is part of an `A` edge, `C ⊆ int(A)` is on `A`'s interior
//! side, and the point beside the midpoint is in `C ⊆ ext(B)`: test 2 fails.
//! Otherwise `σ` is part of a `B` edge only, its midpoint is not on `∂A` and
//! is a limit of points of `C ⊆ int(A)`, so it is in `int(A)`: test 3 fails.
//! *Necessity.* If `A ⊆ B`, the open face beside a piece on `A`'s interior
//! side is in `int(A) ⊆ int(B)`, and no point of `∂B` is in
//! `int(A) ⊆ int(B)`. Every step is an exact rational predicate.
//!
//! The test works on the rings *as given* (repeated vertices are zero-length
//! edges and are skipped; each ring's orientation is read from the sign of
//! its area), so errors name the input indices. It costs
//! `O(n_I · n_E)` exact segment tests.

use crate::exact::{Orientation, Rational, Sign};
use crate::geom::{
    ApproxPoint, Contact, EdgeRef, Point, QPoint, QRegion, Ring, RingLocation, Scalar,
    area_centroid, segment_contact, twice_signed_area, validate_region,
};

use super::error::LocusError;
use super::integer_rings::IntegerRings;

/// A pair of validated regions with `P_I ⊆ P_E` established exactly.
///
/// The stored regions are the normalized ones returned by
/// [`validate_region`] (repeats removed, outline counter-clockwise, holes
/// clockwise), so every edge has its region's interior on its left.
#[derive(Clone, Debug, PartialEq)]
pub struct TolerancePair {
    inner: QRegion,
    outer: QRegion,
    inner_area: Rational,
    inner_centroid: QPoint,
    outer_area: Rational,
    outer_centroid: QPoint,
    /// Both regions' rings on one common denominator (integer vertices),
    /// for the exact per-direction sums.
    integer: IntegerRings,
}

impl TolerancePair {
    /// Validate both regions ([`validate_region`]) and decide `P_I ⊆ P_E`
    /// exactly (see the [module docs](self)).
    pub fn new(inner: &QRegion, outer: &QRegion) -> Result<TolerancePair, LocusError> {
        let inner_n =
            validate_region(inner).map_err(|issues| LocusError::InvalidInner { issues })?;
        let outer_n =
            validate_region(outer).map_err(|issues| LocusError::InvalidOuter { issues })?;
        check_containment(inner, outer)?;
        let (inner_area, inner_centroid) =
            area_centroid(&inner_n).ok_or_else(|| LocusError::Internal {
                what: "validated inner region has no positive area".into(),
            })?;
        let (outer_area, outer_centroid) =
            area_centroid(&outer_n).ok_or_else(|| LocusError::Internal {
                what: "validated outer region has no positive area".into(),
            })?;
        if outer_area < inner_area {
            return Err(LocusError::Internal {
                what: "area(P_E) < area(P_I) after the containment test".into(),
            });
        }
        let integer = IntegerRings::new(&inner_n, &outer_n);
        Ok(TolerancePair {
            integer,
            inner: inner_n,
            outer: outer_n,
            inner_area,
            inner_centroid,
            outer_area,
            outer_centroid,
        })
    }

    /// `P_I`, normalized.
    pub fn inner(&self) -> &QRegion {
        &self.inner
    }

    /// `P_E`, normalized.
    pub fn outer(&self) -> &QRegion {
        &self.outer
    }

    /// Exact area of `P_I`.
    pub fn inner_area(&self) -> &Rational {
        &self.inner_area
    }

    /// Exact centroid of `P_I`.
    pub fn inner_centroid(&self) -> &QPoint {
        &self.inner_centroid
    }

    /// Exact area of `P_E`.
    pub fn outer_area(&self) -> &Rational {
        &self.outer_area
    }

    /// Exact centroid of `P_E`.
    pub fn outer_centroid(&self) -> &QPoint {
        &self.outer_centroid
    }

    /// `true` when `P_I` and `P_E` are the same point set (equal areas):
    /// then every instance is `P_I` and the locus is one point.
    pub fn is_rigid(&self) -> bool {
        self.inner_area == self.outer_area
    }

    /// The rings on a common denominator (see [`IntegerRings`]).
    pub(crate) fn integer_rings(&self) -> &IntegerRings {
        &self.integer
    }

    /// Total vertex count of both regions.
    pub fn vertex_count(&self) -> usize {
        self.inner.vertex_count() + self.outer.vertex_count()
    }
}

/// A rigorous axis-aligned box around an exact segment (from the f64
/// enclosures of its coordinates), used only to skip pairs that provably
/// cannot meet.
#[derive(Clone, Copy, Debug)]
struct BBox {
    xlo: f64,
    xhi: f64,
    ylo: f64,
    yhi: f64,
}

impl BBox {
    fn of(p: &QPoint, q: &QPoint) -> BBox {
        let (px, py, qx, qy) = (
            p.x.enclosure(),
            p.y.enclosure(),
            q.x.enclosure(),
            q.y.enclosure(),
        );
        BBox {
            xlo: px.lo.min(qx.lo),
            xhi: px.hi.max(qx.hi),
            ylo: py.lo.min(qy.lo),
            yhi: py.hi.max(qy.hi),
        }
    }

    /// `true` when the boxes are provably disjoint.
    fn apart(&self, o: &BBox) -> bool {
        // arch: f64-ok (rigorous enclosures: skips only pairs that cannot meet)
        self.xhi < o.xlo || o.xhi < self.xlo || self.yhi < o.ylo || o.yhi < self.ylo
    }
}

/// One ring as given, with the side its region's interior is on and its
/// non-degenerate edges with their boxes.
struct RingView<'a> {
    ring: Ring,
    pts: &'a [QPoint],
    /// `true` when the region's interior is to the left of every edge.
    interior_left: bool,
    /// `(input index of the start, start, end, box)`.
    edges: Vec<(usize, &'a QPoint, &'a QPoint, BBox)>,
}

impl<'a> RingView<'a> {
    fn new(ring: Ring, pts: &'a [QPoint], interior_left: bool) -> Self {
        let n = pts.len();
        let edges = (0..n)
            .filter_map(|i| {
                let p = pts.get(i)?;
                let q = pts.get((i + 1) % n)?;
                (p != q).then(|| (i, p, q, BBox::of(p, q)))
            })
            .collect();
        RingView {
            ring,
            pts,
            interior_left,
            edges,
        }
    }

    fn edge_ref(&self, i: usize) -> EdgeRef {
        let n = self.pts.len().max(1);
        EdgeRef {
            from: i,
            to: (i + 1) % n,
        }
    }
}

fn views(region: &QRegion) -> Vec<RingView<'_>> {
    let mut out = Vec::with_capacity(1 + region.holes.len());
    let s = twice_signed_area(&region.outline).sign();
    out.push(RingView::new(
        Ring::Outline,
        &region.outline,
        s == Sign::Positive,
    ));
    for (k, h) in region.holes.iter().enumerate() {
        let s = twice_signed_area(h).sign();
        out.push(RingView::new(Ring::Hole(k), h, s == Sign::Negative));
    }
    out
}

/// Exact location of `p` relative to one ring by the winding number — the
/// algorithm of [`point_in_ring`](crate::geom::point_in_ring), skipping the
/// edges that provably neither contain `p` nor cross the ray to its right
/// (y-range strictly above or below `p`, or entirely to its left).
fn ring_location(p: &QPoint, v: &RingView<'_>) -> RingLocation {
    let (px, py) = (p.x.enclosure(), p.y.enclosure());
    let mut winding: i64 = 0;
    for (_, a, b, bx) in &v.edges {
        // arch: f64-ok (rigorous enclosures: the skipped edges cannot contribute)
        if py.hi < bx.ylo || py.lo > bx.yhi || bx.xhi < px.lo {
            continue;
        }
        let o = Rational::orient2d(a, b, p);
        if o == Orientation::Collinear && on_segment(a, b, p) {
            return RingLocation::Boundary;
        }
        if a.y <= p.y {
            if b.y > p.y && o == Orientation::CounterClockwise {
                winding += 1;
            }
        } else if b.y <= p.y && o == Orientation::Clockwise {
            winding -= 1;
        }
    }
    if winding != 0 {
        RingLocation::Inside
    } else {
        RingLocation::Outside
    }
}

/// Where `p` lies relative to a valid region given by its ring views.
fn location(p: &QPoint, rings: &[RingView<'_>]) -> RingLocation {
    let mut it = rings.iter();
    let Some(outline) = it.next() else {
        return RingLocation::Outside;
    };
    match ring_location(p, outline) {
        RingLocation::Inside => {}
        other => return other,
    }
    for h in it {
        match ring_location(p, h) {
            RingLocation::Inside => return RingLocation::Outside,
            RingLocation::Boundary => return RingLocation::Boundary,
            RingLocation::Outside => {}
        }
    }
    RingLocation::Inside
}

/// Where `p` lies relative to a (valid) region: inside its interior, on its
/// boundary, or outside.
pub fn region_location(p: &QPoint, region: &QRegion) -> RingLocation {
    location(p, &views(region))
}

/// `p` on the closed segment `[a, b]` (exact).
fn on_segment(a: &QPoint, b: &QPoint, p: &QPoint) -> bool {
    if Rational::orient2d(a, b, p) != Orientation::Collinear {
        return false;
    }
    let within =
        |u: &Rational, v: &Rational, w: &Rational| (u <= w && w <= v) || (v <= w && w <= u);
    within(&a.x, &b.x, &p.x) && within(&a.y, &b.y, &p.y)
}

/// Parameters in `[0, 1]` along `p → q` where the boundary of `other` meets
/// the segment (always including 0 and 1), sorted and distinct.
fn cut_parameters(p: &QPoint, q: &QPoint, bx: &BBox, other: &[RingView<'_>]) -> Vec<Rational> {
    let d = q - p;
    let len2 = d.norm2();
    let mut ts = vec![Rational::ZERO, Rational::ONE];
    let Some(inv_len2) = len2.recip() else {
        return ts;
    };
    for v in other {
        for (_, c, e, cb) in &v.edges {
            if bx.apart(cb) {
                continue;
            }
            let Some(contact) = segment_contact(p, q, *c, *e) else {
                continue;
            };
            for r in [*c, *e] {
                if on_segment(p, q, r) {
                    ts.push((r - p).dot(&d) * &inv_len2);
                }
            }
            if contact == Contact::Cross {
                let f = *e - *c;
                if let Some(inv) = d.cross(&f).recip() {
                    ts.push((*c - p).cross(&f) * inv);
                }
            }
        }
    }
    ts.sort();
    ts.dedup();
    ts
}

/// The edge of the rings containing `p` (a piece midpoint on the boundary)
/// and whether its region's interior is on its left.
fn boundary_edge_at<'a>(
    p: &QPoint,
    rings: &'a [RingView<'a>],
) -> Option<(&'a QPoint, &'a QPoint, bool)> {
    let (px, py) = (p.x.enclosure(), p.y.enclosure());
    for v in rings {
        for (_, a, b, bx) in &v.edges {
            // arch: f64-ok (rigorous enclosures: skips edges that cannot hold p)
            if px.hi < bx.xlo || px.lo > bx.xhi || py.hi < bx.ylo || py.lo > bx.yhi {
                continue;
            }
            if on_segment(a, b, p) {
                return Some((a, b, v.interior_left));
            }
        }
    }
    None
}

/// Decide `inner ⊆ outer` exactly for two valid regions (see the [module
/// docs](self)); the error names the first violation found.
pub fn check_containment(inner: &QRegion, outer: &QRegion) -> Result<(), LocusError> {
    let iv = views(inner);
    let ov = views(outer);
    // 1. vertices (for a precise message).
    for v in &iv {
        for (i, p) in v.pts.iter().enumerate() {
            if location(p, &ov) == RingLocation::Outside {
                return Err(LocusError::InnerVertexOutside {
                    ring: v.ring,
                    vertex: i,
                    at: ApproxPoint::of(p),
                });
            }
        }
    }
    let half = Rational::pow2(-1);
    // 2. pieces of inner edges: the interior side is inside P_E.
    for v in &iv {
        for (i, p, q, bx) in &v.edges {
            let ts = cut_parameters(p, q, bx, &ov);
            let d = *q - *p;
            for w in ts.windows(2) {
                let (Some(t0), Some(t1)) = (w.first(), w.get(1)) else {
                    continue;
                };
                let mid = (t0 + t1) * &half;
                let m = *p + &d.scale(&mid);
                let ok = match location(&m, &ov) {
                    RingLocation::Inside => true,
                    RingLocation::Outside => false,
                    RingLocation::Boundary => match boundary_edge_at(&m, &ov) {
                        Some((a, b, left_f)) => {
                            let f = b - a;
                            let same_dir = d.dot(&f).sign() == Sign::Positive;
                            // Same interior side iff (same direction) == (same handedness).
                            same_dir == (v.interior_left == left_f)
                        }
                        None => false,
                    },
                };
                if !ok {
                    return Err(LocusError::InnerEdgeOutside {
                        ring: v.ring,
                        edge: v.edge_ref(*i),
                        at: ApproxPoint::of(&m),
                    });
                }
            }
        }
    }
    // 3. pieces of outer edges: not in the interior of P_I.
    for v in &ov {
        for (i, p, q, bx) in &v.edges {
            let ts = cut_parameters(p, q, bx, &iv);
            let d = *q - *p;
            for w in ts.windows(2) {
                let (Some(t0), Some(t1)) = (w.first(), w.get(1)) else {
                    continue;
                };
                let mid = (t0 + t1) * &half;
                let m: Point<Rational> = *p + &d.scale(&mid);
                if location(&m, &iv) == RingLocation::Inside {
                    return Err(LocusError::OuterBoundaryInsideInner {
                        ring: v.ring,
                        edge: v.edge_ref(*i),
                        at: ApproxPoint::of(&m),
                    });
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(pts: &[(i64, i64)]) -> Vec<QPoint> {
        pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
    }

    fn sq(x0: i64, y0: i64, s: i64) -> Vec<QPoint> {
        ring(&[(x0, y0), (x0 + s, y0), (x0 + s, y0 + s), (x0, y0 + s)])
    }

    #[test]
    fn nested_squares_are_contained_even_when_touching() {
        let outer = QRegion::simple(sq(0, 0, 10));
        assert!(TolerancePair::new(&QRegion::simple(sq(2, 2, 3)), &outer).is_ok());
        // Touching along the whole bottom edge and a corner; clockwise input.
        let mut cw = sq(0, 0, 4);
        cw.reverse();
        assert!(TolerancePair::new(&QRegion::simple(cw), &outer).is_ok());
        // Equal regions.
        assert!(TolerancePair::new(&outer, &outer).unwrap().is_rigid());
    }

    #[test]
    fn vertex_outside_is_named() {
        let outer = QRegion::simple(sq(0, 0, 10));
        let inner = QRegion::simple(ring(&[(1, 1), (11, 1), (5, 5)]));
        match TolerancePair::new(&inner, &outer) {
            Err(LocusError::InnerVertexOutside {
                ring: Ring::Outline,
                vertex: 1,
                ..
            }) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn edge_across_a_notch_is_caught_although_vertices_touch() {
        // U-shaped P_E; P_I's top edge spans the notch from prong tip to prong tip.
        let outer = QRegion::simple(ring(&[
            (0, 0),
            (6, 0),
            (6, 4),
            (4, 4),
            (4, 1),
            (2, 1),
            (2, 4),
            (0, 4),
        ]));
        let inner = QRegion::simple(ring(&[(1, 1), (6, 1), (6, 4), (0, 4)]));
        // Vertices (6,4), (0,4) on the boundary; (1,1), (6,1) inside-or-on.
        match TolerancePair::new(&inner, &outer) {
            Err(LocusError::InnerEdgeOutside {
                ring: Ring::Outline,
                ..
            }) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn inner_filling_a_hole_of_the_outer_is_caught_by_side_test() {
        // P_E = square annulus; P_I = exactly the hole: boundaries coincide, interiors disjoint.
        let mut hole = sq(2, 2, 2);
        hole.reverse();
        let outer = QRegion {
            outline: sq(0, 0, 6),
            holes: vec![hole],
        };
        let inner = QRegion::simple(sq(2, 2, 2));
        assert!(matches!(
            TolerancePair::new(&inner, &outer),
            Err(LocusError::InnerEdgeOutside { .. })
        ));
    }

    #[test]
    fn hole_of_outer_inside_inner_is_caught() {
        let mut hole = sq(4, 4, 1);
        hole.reverse();
        let outer = QRegion {
            outline: sq(0, 0, 10),
            holes: vec![hole],
        };
        let inner = QRegion::simple(sq(2, 2, 6));
        match TolerancePair::new(&inner, &outer) {
            Err(LocusError::OuterBoundaryInsideInner {
                ring: Ring::Hole(0),
                ..
            }) => {}
            other => panic!("{other:?}"),
        }
        // With a matching bigger hole in P_I it is fine.
        let mut ih = sq(3, 3, 3);
        ih.reverse();
        let inner = QRegion {
            outline: sq(2, 2, 6),
            holes: vec![ih],
        };
        assert!(TolerancePair::new(&inner, &outer).is_ok());
        // Same hole in both: boundaries overlap, interiors fine.
        let mut h2 = sq(4, 4, 1);
        h2.reverse();
        let inner = QRegion {
            outline: sq(2, 2, 6),
            holes: vec![h2],
        };
        assert!(TolerancePair::new(&inner, &outer).is_ok());
    }

    #[test]
    fn invalid_regions_are_typed() {
        let outer = QRegion::simple(sq(0, 0, 10));
        let bow = QRegion::simple(ring(&[(1, 1), (3, 3), (3, 1), (1, 3)]));
        assert!(matches!(
            TolerancePair::new(&bow, &outer),
            Err(LocusError::InvalidInner { .. })
        ));
        assert!(matches!(
            TolerancePair::new(&outer, &bow),
            Err(LocusError::InvalidOuter { .. })
        ));
    }
}
