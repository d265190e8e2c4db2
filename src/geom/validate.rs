//! Validation of exact polygon regions, listing every problem found.
//!
//! [`validate_region`] checks an outline-with-holes region against the input
//! contract of DESIGN.md ("Errors and bad input") and returns the normalized
//! region (outline counter-clockwise, holes clockwise) or the list of every
//! [`RegionIssue`] found. Each issue names its ring (`outline` or `hole k`),
//! the vertex or edge indices (counting from 0, as the positions in the
//! file's arrays) and a fix.
//!
//! **Repeated consecutive vertices** (including a ring whose last vertex
//! repeats its first, as CAD exports often write) are *not* errors: the
//! region they describe is the same point set. Validation removes them and
//! records each removal as a [`RegionNote`], available from
//! [`validate_region_with_notes`]; callers that want to warn the user print
//! the notes. Non-consecutive repeats (a boundary visiting a point twice) are
//! self-intersections and are reported as issues.
//!
//! Checks, in order:
//! 1. size limits: at most [`MAX_VERTICES`] vertices in all; every coordinate
//!    at most [`MAX_COORD_BITS`] bits ([`Rational::bit_size`]). Over-limit
//!    vertex counts stop validation at once; over-limit coordinates skip the
//!    geometric checks (they would be slow) but the ring-structure checks
//!    still run.
//! 2. per ring: at least 3 distinct vertices; not all collinear; signed area
//!    not zero.
//! 3. simplicity: no two edges of a ring meet except consecutive edges at
//!    their shared vertex; no spikes (the boundary doubling back on itself).
//! 4. holes: every hole strictly inside the outline (no boundary contact);
//!    holes pairwise disjoint (no boundary contact, no nesting).
//!
//! Edge intersection tests are exact ([`Scalar::orient2d`] on rationals).
//! Candidate edge pairs come from a sweep over bounding boxes built from
//! rigorous f64 enclosures of the coordinates: boxes that provably do not
//! overlap are skipped, every other pair is decided exactly. At most
//! [`MAX_REPORTED_ISSUES`] issues are listed; when more exist the list ends
//! with [`RegionIssue::TooManyIssues`].
//!
//! Files: the issue and note types (`validate/region_issue.rs`), exact segment contact
//! and point location (`segment_contact.rs`), the edge-pair sweep for
//! self-intersections and ring contacts (`edge_intersections.rs`), hole
//! placement (`hole_containment.rs`); this file holds the entry points and the
//! per-ring checks.

use dashu::base::BitTest;

use crate::exact::{Orientation, Rational, Sign};

#[cfg(test)]
use super::mass::{area_centroid, twice_signed_area};
use super::point::QPoint;
use super::region::QRegion;
use super::scalar::{Scalar, SmallIntFrame};

mod edge_intersections;
mod hole_containment;
mod region_issue;
mod segment_contact;

use edge_intersections::check_intersections;
use hole_containment::check_containment;
pub use region_issue::{
    ApproxPoint, Contact, EdgeRef, RegionIssue, RegionNote, Ring, format_issues,
};
pub use segment_contact::{RingLocation, point_in_ring, segment_contact};

/// Most vertices (outline plus all holes) a region may have.
pub const MAX_VERTICES: usize = 20_000;

/// Most bits a coordinate may take ([`Rational::bit_size`]: numerator plus
/// denominator).
pub const MAX_COORD_BITS: usize = 256;

/// Most issues listed by one validation; further ones are summarized by
/// [`RegionIssue::TooManyIssues`].
pub const MAX_REPORTED_ISSUES: usize = 100;

/// A validated region with the notes on what validation repaired.
#[derive(Clone, Debug, PartialEq)]
pub struct Validated {
    /// The normalized region: repeats removed, outline counter-clockwise,
    /// holes clockwise.
    pub region: QRegion,
    /// Repairs made.
    pub notes: Vec<RegionNote>,
    /// The region's area and centroid (the value of
    /// [`area_centroid`](super::area_centroid), computed from the sums
    /// validation already made).
    pub area_centroid: (Rational, QPoint),
    /// The convex hull of the outline when validation found the outline
    /// strictly convex (then the hull is the normalized outline itself,
    /// started at its lexicographically smallest vertex: the value of
    /// [`convex_hull`](super::convex_hull)); `None` otherwise.
    pub outline_hull: Option<Vec<QPoint>>,
}

/// Validate and normalize a region; see the module documentation for the
/// checks. Notes on repairs are dropped; use [`validate_region_with_notes`]
/// to keep them.
pub fn validate_region(region: &QRegion) -> Result<QRegion, Vec<RegionIssue>> {
    validate_region_with_notes(region).map(|v| v.region)
}

/// Collects issues up to the cap.
struct Issues {
    list: Vec<RegionIssue>,
    full: bool,
}

impl Issues {
    fn push(&mut self, issue: RegionIssue) {
        if self.full {
            return;
        }
        if self.list.len() >= MAX_REPORTED_ISSUES {
            self.list.push(RegionIssue::TooManyIssues {
                shown: self.list.len(),
            });
            self.full = true;
            return;
        }
        self.list.push(issue);
    }
}

/// A ring after removing repeats: kept points and their input indices.
struct Prepared {
    ring: Ring,
    pts: Vec<QPoint>,
    orig: Vec<usize>,
    /// Passed the per-ring checks, so its edges take part in the sweep.
    usable: bool,
    /// Usable and no self-intersection or spike found.
    simple: bool,
    /// [`Scalar::ring_sums`] of `pts`, once the per-ring checks reached them.
    sums: Option<(Rational, QPoint)>,
    /// `pts` on a small integer grid, when they fit one (exact machine
    /// integer orientations and order; see [`Scalar::small_integer_frame`]).
    frame: Option<SmallIntFrame>,
    /// The turn of every vertex when the ring is strictly convex (see
    /// [`convex_turn`]); `None` otherwise or when not examined.
    convex: Option<Orientation>,
}

impl Prepared {
    fn edge(&self, i: usize) -> EdgeRef {
        let n = self.orig.len();
        EdgeRef {
            from: self.orig[i],
            to: self.orig[(i + 1) % n],
        }
    }
}

/// The last per-ring step of a ring that passed the vertex checks: its
/// exact area and moment sums (zero area reported), and the ring marked
/// usable and simple.
fn finish_ring_sums(p: &mut Prepared, issues: &mut Issues) {
    let sums = p
        .frame
        .as_ref()
        .and_then(SmallIntFrame::exact_ring_sums)
        .unwrap_or_else(|| Rational::ring_sums(&p.pts));
    if sums.0.is_zero() {
        issues.push(RegionIssue::ZeroArea { ring: p.ring });
    }
    p.sums = Some(sums);
    p.usable = true;
    p.simple = true;
}

fn prepare(ring: Ring, input: Vec<QPoint>, notes: &mut Vec<RegionNote>) -> Prepared {
    let mut pts: Vec<QPoint> = Vec::with_capacity(input.len());
    let mut orig: Vec<usize> = Vec::with_capacity(input.len());
    for (i, p) in input.into_iter().enumerate() {
        if let (Some(last), Some(&last_i)) = (pts.last(), orig.last())
            && *last == p
        {
            notes.push(RegionNote::RepeatedVertexRemoved {
                ring,
                vertex: i,
                same_as: last_i,
            });
            continue;
        }
        pts.push(p);
        orig.push(i);
    }
    while pts.len() > 1 && pts.last() == pts.first() {
        pts.pop();
        if let Some(i) = orig.pop() {
            notes.push(RegionNote::RepeatedVertexRemoved {
                ring,
                vertex: i,
                same_as: orig[0],
            });
        }
    }
    Prepared {
        ring,
        pts,
        orig,
        usable: false,
        simple: false,
        sums: None,
        frame: None,
        convex: None,
    }
}

impl Prepared {
    /// Orientation of the triple of vertices `(a, b, c)` (indices), exact.
    fn orient(&self, a: usize, b: usize, c: usize) -> Orientation {
        match &self.frame {
            Some(f) => f.orient2d(a, b, c),
            None => Rational::orient2d(&self.pts[a], &self.pts[b], &self.pts[c]),
        }
    }

    /// The number of distinct vertices.
    fn distinct_count(&self) -> usize {
        match &self.frame {
            // Scaling by L > 0 is injective: equal scaled points are equal.
            Some(f) => {
                let mut v = f.coords.clone();
                v.sort_unstable();
                v.dedup();
                v.len()
            }
            None => distinct_count(&self.pts),
        }
    }
}

fn distinct_count(pts: &[QPoint]) -> usize {
    let mut v: Vec<&QPoint> = pts.iter().collect();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    v.dedup();
    v.len()
}

/// `(0, 0)` edge vectors do not occur (repeats are removed first); `0` for
/// angles in `[0, π)`, `1` for `[π, 2π)`.
fn half(v: (i64, i64)) -> u8 {
    match v.1.cmp(&0) {
        std::cmp::Ordering::Greater => 0,
        std::cmp::Ordering::Less => 1,
        std::cmp::Ordering::Equal => u8::from(v.0 <= 0),
    }
}

/// The common turn of a strictly convex ring on a small integer grid, in
/// linear time: `Some(o)` when every vertex turns strictly the same way `o`
/// (no zero edge, no collinear or reflex vertex) and the edge directions
/// wind exactly once round — together the characterisation of a strictly
/// convex polygon (a locally convex closed polygon of total turning ±2π),
/// which is simple and has distinct vertices. `None` otherwise (the ring
/// may still be valid; the general checks decide).
///
/// Exact: coordinates are below 2^62, so edge vectors fit an `i64` and
/// their cross products an `i128`. The winding number is the count of the
/// turns that carry the edge direction across angle 0 (each turn is less
/// than π): from the lower half-plane `[π, 2π)` to the upper `[0, π)` when
/// turning left, the reverse when turning right.
fn convex_turn(c: &[(i64, i64)]) -> Option<Orientation> {
    let n = c.len();
    if n < 3 {
        return None;
    }
    let edge = |i: usize| {
        let (a, b) = (c[i], c[if i + 1 == n { 0 } else { i + 1 }]);
        (b.0 - a.0, b.1 - a.1)
    };
    let cross = |u: (i64, i64), v: (i64, i64)| {
        i128::from(u.0) * i128::from(v.1) - i128::from(u.1) * i128::from(v.0)
    };
    let mut prev = edge(n - 1);
    let left = match cross(prev, edge(0)).cmp(&0) {
        std::cmp::Ordering::Greater => true,
        std::cmp::Ordering::Less => false,
        std::cmp::Ordering::Equal => return None,
    };
    let mut wraps = 0usize;
    for i in 0..n {
        let e = edge(i);
        let x = cross(prev, e);
        if x == 0 || (x > 0) != left {
            return None;
        }
        let (hp, he) = (half(prev), half(e));
        if (left && hp == 1 && he == 0) || (!left && hp == 0 && he == 1) {
            wraps += 1;
        }
        prev = e;
    }
    (wraps == 1).then_some(if left {
        Orientation::CounterClockwise
    } else {
        Orientation::Clockwise
    })
}

/// Validate and normalize a region, keeping the notes on repairs.
pub fn validate_region_with_notes(region: &QRegion) -> Result<Validated, Vec<RegionIssue>> {
    validate(region.clone(), true)
}

/// [`validate_region_with_notes`] of a region given by value (its points
/// are moved into the result, not copied).
pub fn validate_owned_region_with_notes(region: QRegion) -> Result<Validated, Vec<RegionIssue>> {
    validate(region, true)
}

/// The bits of `r` as [`Rational::bit_size`] counts them (numerator
/// magnitude plus denominator), without copying the numerator.
fn bit_size(r: &Rational) -> usize {
    r.numer().bit_len() + r.denom().bit_len()
}

/// [`validate_region_with_notes`]; `convex_fast_path = false` runs every
/// general check even on strictly convex rings (the reference the linear
/// convex path is tested against).
fn validate(region: QRegion, convex_fast_path: bool) -> Result<Validated, Vec<RegionIssue>> {
    let mut issues = Issues {
        list: Vec::new(),
        full: false,
    };
    let count = region.vertex_count();
    if count > MAX_VERTICES {
        return Err(vec![RegionIssue::TooManyVertices {
            count,
            limit: MAX_VERTICES,
        }]);
    }
    let rings: Vec<(Ring, &Vec<QPoint>)> = std::iter::once((Ring::Outline, &region.outline))
        .chain(
            region
                .holes
                .iter()
                .enumerate()
                .map(|(k, h)| (Ring::Hole(k), h)),
        )
        .collect();

    let mut too_large = false;
    for (ring, pts) in &rings {
        for (vertex, p) in pts.iter().enumerate() {
            let bits = bit_size(&p.x).max(bit_size(&p.y));
            if bits > MAX_COORD_BITS {
                too_large = true;
                issues.push(RegionIssue::CoordinateTooLarge {
                    ring: *ring,
                    vertex,
                    bits,
                    limit: MAX_COORD_BITS,
                });
            }
        }
    }

    let rings: Vec<Ring> = rings.into_iter().map(|(ring, _)| ring).collect();
    let mut notes = Vec::new();
    let QRegion { outline, holes } = region;
    let mut prepared: Vec<Prepared> = Vec::with_capacity(rings.len());
    for (ring, pts) in rings.into_iter().zip(std::iter::once(outline).chain(holes)) {
        prepared.push(prepare(ring, pts, &mut notes));
    }

    for p in prepared.iter_mut() {
        if !too_large {
            p.frame = Rational::small_integer_frame(&p.pts);
            if convex_fast_path && let Some(f) = &p.frame {
                p.convex = convex_turn(&f.coords);
            }
        }
        if p.convex.is_some() {
            // Strictly convex: distinct vertices (at least 3), not all
            // collinear; only the sums remain of the per-ring checks.
            finish_ring_sums(p, &mut issues);
            continue;
        }
        let distinct = if p.pts.len() < 3 {
            p.pts.len()
        } else {
            p.distinct_count()
        };
        if distinct < 3 {
            issues.push(RegionIssue::TooFewVertices {
                ring: p.ring,
                distinct,
            });
            continue;
        }
        if too_large {
            continue;
        }
        if (2..p.pts.len()).all(|c| p.orient(0, 1, c) == Orientation::Collinear) {
            issues.push(RegionIssue::Collinear { ring: p.ring });
            continue;
        }
        finish_ring_sums(p, &mut issues);
    }
    if too_large {
        return Err(issues.list);
    }

    // A lone strictly convex outline is simple: no edge pair to sweep, no
    // hole to place.
    if !(prepared.len() == 1 && prepared[0].convex.is_some()) {
        check_intersections(&mut prepared, &mut issues);
        check_containment(&prepared, &mut issues);
    }

    if !issues.list.is_empty() {
        return Err(issues.list);
    }
    // Each ring's sums were computed once above (every ring passed the
    // per-ring checks, or an issue was reported); they decide the
    // orientation and give the area and centroid.
    let sums: Vec<(Rational, QPoint)> = prepared
        .iter_mut()
        .map(|p| p.sums.take().unwrap_or_else(|| Rational::ring_sums(&p.pts)))
        .collect();
    // The hull of a strictly convex outline: the outline from its
    // lexicographically smallest vertex (found on the integer grid, whose
    // order is the rationals'), counter-clockwise.
    let hull_start = prepared.first().and_then(|p| {
        p.convex?;
        let c = &p.frame.as_ref()?.coords;
        (0..c.len()).min_by_key(|&i| c[i])
    });
    let mut rings_out = prepared.into_iter().map(|p| p.pts).zip(&sums);
    let mut outline = Vec::new();
    let mut outline_hull = None;
    if let Some((mut o, (a2, _))) = rings_out.next() {
        let mut start = hull_start;
        if a2.sign() == Sign::Negative {
            o.reverse();
            start = start.map(|i| o.len() - 1 - i);
        }
        outline_hull = start.map(|i| {
            let mut h = Vec::with_capacity(o.len());
            h.extend_from_slice(&o[i..]);
            h.extend_from_slice(&o[..i]);
            h
        });
        outline = o;
    }
    let holes: Vec<Vec<QPoint>> = rings_out
        .map(|(mut h, (a2, _))| {
            if a2.sign() == Sign::Positive {
                h.reverse();
            }
            h
        })
        .collect();
    let region = QRegion { outline, holes };
    match area_centroid_from_sums(&sums) {
        Some((a, c)) if a.sign() == Sign::Positive => Ok(Validated {
            region,
            notes,
            area_centroid: (a, c),
            outline_hull,
        }),
        _ => Err(vec![RegionIssue::EmptyRegion]),
    }
}

/// [`area_centroid`] of a region from the [`Scalar::ring_sums`] of its
/// rings (outline first): the outline counts positively and every hole
/// negatively, whatever their orientation. The same exact value as
/// `area_centroid` (exact arithmetic, the same formula).
fn area_centroid_from_sums(sums: &[(Rational, QPoint)]) -> Option<(Rational, QPoint)> {
    let mut a2 = Rational::ZERO;
    let (mut mx, mut my) = (Rational::ZERO, Rational::ZERO);
    for (i, (sa, sm)) in sums.iter().enumerate() {
        // Outline: +|2A| and its moment oriented counter-clockwise; holes: −.
        let hole = i > 0;
        if hole {
            a2 -= &sa.abs();
        } else {
            a2 += &sa.abs();
        }
        if (sa.sign() == Sign::Negative) != hole {
            mx -= &sm.x;
            my -= &sm.y;
        } else {
            mx += &sm.x;
            my += &sm.y;
        }
    }
    if a2.sign() != Sign::Positive {
        return None;
    }
    let three_a2 = &a2 * &Rational::from_int(3);
    let c = QPoint::new(&mx / &three_a2, &my / &three_a2);
    Some((&a2 / &Rational::from_int(2), c))
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_convex;
