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

use std::collections::BTreeMap;
use std::fmt;

use crate::exact::{Orientation, Rational, Sign};

#[cfg(test)]
use super::mass::{area_centroid, twice_signed_area};
use super::point::{Point, QPoint};
use super::region::QRegion;
use super::scalar::{Scalar, SmallIntFrame};

/// Most vertices (outline plus all holes) a region may have.
pub const MAX_VERTICES: usize = 20_000;

/// Most bits a coordinate may take ([`Rational::bit_size`]: numerator plus
/// denominator).
pub const MAX_COORD_BITS: usize = 256;

/// Most issues listed by one validation; further ones are summarized by
/// [`RegionIssue::TooManyIssues`].
pub const MAX_REPORTED_ISSUES: usize = 100;

/// Which ring of a region an issue is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Ring {
    /// The outer boundary.
    Outline,
    /// Hole number `k` (from 0, in file order).
    Hole(usize),
}

impl fmt::Display for Ring {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ring::Outline => write!(f, "outline"),
            Ring::Hole(k) => write!(f, "hole {k}"),
        }
    }
}

/// An edge of a ring, named by the input indices of its two endpoints
/// (`from` → `to`; `to` is usually `from + 1`, or 0 for the closing edge,
/// and skips vertices removed as repeats).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct EdgeRef {
    /// Index of the first endpoint in the input ring.
    pub from: usize,
    /// Index of the second endpoint in the input ring.
    pub to: usize,
}

impl fmt::Display for EdgeRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "edge {}->{}", self.from, self.to)
    }
}

/// How two closed segments meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Contact {
    /// They cross at a single point interior to both.
    Cross,
    /// They share exactly one point, an endpoint of at least one of them.
    Touch,
    /// They are collinear and share a piece of positive length.
    Overlap,
}

impl Contact {
    /// The verb for messages ("crosses", "touches", "overlaps").
    pub fn verb(self) -> &'static str {
        match self {
            Contact::Cross => "crosses",
            Contact::Touch => "touches",
            Contact::Overlap => "overlaps",
        }
    }
}

/// An approximate location, for messages only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ApproxPoint {
    /// x (nearest f64).
    pub x: f64,
    /// y (nearest f64).
    pub y: f64,
}

impl ApproxPoint {
    /// The nearest f64 point of an exact point.
    pub fn of(p: &QPoint) -> Self {
        ApproxPoint {
            x: p.x.to_f64(),
            y: p.y.to_f64(),
        }
    }
}

impl fmt::Display for ApproxPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}, {})", self.x, self.y)
    }
}

/// One violation of the region contract. Indices count from 0.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RegionIssue {
    /// More vertices than [`MAX_VERTICES`]; nothing else was checked.
    #[error(
        "the region has {count} vertices, over the limit of {limit}; simplify the outline (e.g. import with a coarser chord tolerance)"
    )]
    TooManyVertices {
        /// Vertices in all rings.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A coordinate with more than [`MAX_COORD_BITS`] bits.
    #[error(
        "{ring} vertex {vertex}: a coordinate needs {bits} bits (numerator + denominator), over the limit of {limit}; round it to fewer digits"
    )]
    CoordinateTooLarge {
        /// The ring.
        ring: Ring,
        /// Input index of the vertex.
        vertex: usize,
        /// Bits of the larger coordinate.
        bits: usize,
        /// The limit.
        limit: usize,
    },
    /// A coordinate that is NaN or infinite (reported by parsers that see
    /// floating-point input; exact regions cannot hold such values).
    #[error(
        "{ring} vertex {vertex}: a coordinate is not finite (NaN or infinity); give finite numbers"
    )]
    NotFinite {
        /// The ring.
        ring: Ring,
        /// Input index of the vertex.
        vertex: usize,
    },
    /// Fewer than 3 distinct vertices.
    #[error("{ring} has only {distinct} distinct vertices; a polygon needs at least 3")]
    TooFewVertices {
        /// The ring.
        ring: Ring,
        /// Number of distinct points.
        distinct: usize,
    },
    /// All vertices on one line: the ring encloses no area.
    #[error(
        "{ring}: all vertices are collinear, so it encloses zero area; give a polygon with positive area"
    )]
    Collinear {
        /// The ring.
        ring: Ring,
    },
    /// The signed area is exactly zero although the vertices are not
    /// collinear (the boundary cancels itself; a self-intersection is also
    /// reported).
    #[error(
        "{ring}: the signed area is exactly zero (the boundary cancels itself out); give a simple polygon with positive area"
    )]
    ZeroArea {
        /// The ring.
        ring: Ring,
    },
    /// Two non-consecutive edges of one ring meet.
    #[error(
        "{ring} is not simple: {edge_a} {} {edge_b} near {at}; reorder or move vertices so that edges meet only where consecutive edges share a vertex",
        contact.verb()
    )]
    SelfIntersection {
        /// The ring.
        ring: Ring,
        /// One edge.
        edge_a: EdgeRef,
        /// The other edge.
        edge_b: EdgeRef,
        /// How they meet.
        contact: Contact,
        /// Approximate location of (the start of) the contact.
        at: ApproxPoint,
    },
    /// The boundary doubles back at a vertex: the edges before and after it
    /// are collinear and overlap.
    #[error(
        "{ring} vertex {vertex} at {at}: the boundary doubles back on itself (the edges before and after overlap); remove vertex {vertex}"
    )]
    Spike {
        /// The ring.
        ring: Ring,
        /// Input index of the vertex where the boundary turns back.
        vertex: usize,
        /// Its approximate location.
        at: ApproxPoint,
    },
    /// A hole whose boundary meets the outline's boundary.
    #[error(
        "hole {hole} {} the outline: hole {hole_edge} {} outline {outline_edge} near {at} ({pairs} edge pair(s) in contact); holes must lie strictly inside the outline without touching it",
        contact.verb(), contact.verb()
    )]
    HoleTouchesOutline {
        /// The hole.
        hole: usize,
        /// First hole edge found in contact.
        hole_edge: EdgeRef,
        /// The outline edge it meets.
        outline_edge: EdgeRef,
        /// How they meet.
        contact: Contact,
        /// Approximate location.
        at: ApproxPoint,
        /// Edge pairs found in contact (at least 1).
        pairs: usize,
    },
    /// A hole lying outside the outline (boundaries disjoint).
    #[error(
        "hole {hole} lies outside the outline (its vertex {vertex} at {at} is outside); holes must lie strictly inside the outline"
    )]
    HoleOutsideOutline {
        /// The hole.
        hole: usize,
        /// Input index of the vertex tested.
        vertex: usize,
        /// Its approximate location.
        at: ApproxPoint,
    },
    /// Two holes whose boundaries meet.
    #[error(
        "holes {hole_a} and {hole_b} overlap: hole {hole_a} {edge_a} {} hole {hole_b} {edge_b} near {at} ({pairs} edge pair(s) in contact); holes must be disjoint, merge or separate them",
        contact.verb()
    )]
    HolesIntersect {
        /// The first hole.
        hole_a: usize,
        /// The second hole.
        hole_b: usize,
        /// First edge of `hole_a` found in contact.
        edge_a: EdgeRef,
        /// The edge of `hole_b` it meets.
        edge_b: EdgeRef,
        /// How they meet.
        contact: Contact,
        /// Approximate location.
        at: ApproxPoint,
        /// Edge pairs found in contact (at least 1).
        pairs: usize,
    },
    /// A hole nested inside another hole (boundaries disjoint).
    #[error(
        "holes {inner} and {outer} overlap: hole {inner} lies inside hole {outer}; holes must be disjoint, remove hole {inner}"
    )]
    HoleInsideHole {
        /// The nested hole.
        inner: usize,
        /// The hole containing it.
        outer: usize,
    },
    /// The region (outline minus holes) has no positive area.
    #[error(
        "the region (outline minus holes) has zero area; give an outline with positive area and holes strictly inside it"
    )]
    EmptyRegion,
    /// The list was cut at [`MAX_REPORTED_ISSUES`].
    #[error("more issues not listed (first {shown} shown); fix these and validate again")]
    TooManyIssues {
        /// How many issues precede this one.
        shown: usize,
    },
}

/// A repair validation made silently (the region is unchanged as a point set).
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum RegionNote {
    /// A vertex equal to the one before it (cyclically) was removed.
    RepeatedVertexRemoved {
        /// The ring.
        ring: Ring,
        /// Input index of the removed vertex.
        vertex: usize,
        /// Input index of the kept vertex it repeats.
        same_as: usize,
    },
}

impl fmt::Display for RegionNote {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RegionNote::RepeatedVertexRemoved {
                ring,
                vertex,
                same_as,
            } => {
                write!(
                    f,
                    "{ring} vertex {vertex} repeats vertex {same_as} and was removed"
                )
            }
        }
    }
}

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
}

/// Where a point lies relative to a closed ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RingLocation {
    /// Strictly inside.
    Inside,
    /// On the boundary.
    Boundary,
    /// Strictly outside.
    Outside,
}

/// Every issue, one per line (each line starts with `  - `).
pub fn format_issues(issues: &[RegionIssue]) -> String {
    let mut s = String::new();
    for (i, issue) in issues.iter().enumerate() {
        if i > 0 {
            s.push('\n');
        }
        s.push_str("  - ");
        s.push_str(&issue.to_string());
    }
    s
}

/// Validate and normalize a region; see the module documentation for the
/// checks. Notes on repairs are dropped; use [`validate_region_with_notes`]
/// to keep them.
pub fn validate_region(region: &QRegion) -> Result<QRegion, Vec<RegionIssue>> {
    validate_region_with_notes(region).map(|v| v.region)
}

/// Exact point location relative to a ring (any orientation; meaningful for
/// simple rings), by the winding number.
pub fn point_in_ring<T: Scalar>(p: &Point<T>, ring: &[Point<T>]) -> RingLocation {
    let n = ring.len();
    if n == 0 {
        return RingLocation::Outside;
    }
    let mut winding: i64 = 0;
    for i in 0..n {
        let a = &ring[i];
        let b = &ring[(i + 1) % n];
        let o = T::orient2d(a, b, p);
        if o == Orientation::Collinear && within_box(a, b, p) {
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

/// How the closed segments `[a, b]` and `[c, d]` meet, exactly; `None` when
/// they are disjoint. Degenerate (zero-length) segments are treated as points.
pub fn segment_contact<T: Scalar>(
    a: &Point<T>,
    b: &Point<T>,
    c: &Point<T>,
    d: &Point<T>,
) -> Option<Contact> {
    use Orientation::Collinear as C;
    let o1 = T::orient2d(a, b, c);
    let o2 = T::orient2d(a, b, d);
    let o3 = T::orient2d(c, d, a);
    let o4 = T::orient2d(c, d, b);
    if o1 != C && o2 != C && o3 != C && o4 != C {
        return if o1 != o2 && o3 != o4 {
            Some(Contact::Cross)
        } else {
            None
        };
    }
    if o1 == C && o2 == C && o3 == C && o4 == C {
        // All four points on one line: lexicographic order is the order along it.
        let (lo1, hi1) = ordered(a, b);
        let (lo2, hi2) = ordered(c, d);
        let start = if lo1 >= lo2 { lo1 } else { lo2 };
        let end = if hi1 <= hi2 { hi1 } else { hi2 };
        return if start < end {
            Some(Contact::Overlap)
        } else if start == end {
            Some(Contact::Touch)
        } else {
            None
        };
    }
    let touches = (o1 == C && within_box(a, b, c))
        || (o2 == C && within_box(a, b, d))
        || (o3 == C && within_box(c, d, a))
        || (o4 == C && within_box(c, d, b));
    if touches { Some(Contact::Touch) } else { None }
}

fn ordered<'a, T: Scalar>(a: &'a Point<T>, b: &'a Point<T>) -> (&'a Point<T>, &'a Point<T>) {
    if a <= b { (a, b) } else { (b, a) }
}

/// `p` within the closed bounding box of `a`, `b` (for collinear `p`: on the segment).
fn within_box<T: Scalar>(a: &Point<T>, b: &Point<T>, p: &Point<T>) -> bool {
    let in_range = |u: &T, v: &T, w: &T| (u <= w && w <= v) || (v <= w && w <= u);
    in_range(&a.x, &b.x, &p.x) && in_range(&a.y, &b.y, &p.y)
}

/// An approximate point where two segments meet (for messages).
fn contact_point(a: &QPoint, b: &QPoint, c: &QPoint, d: &QPoint, contact: Contact) -> ApproxPoint {
    match contact {
        Contact::Cross => {
            let r = b - a;
            let s = d - c;
            let den = r.cross(&s);
            if den.is_zero() {
                return ApproxPoint::of(a);
            }
            let t = (c - a).cross(&s) / den;
            ApproxPoint::of(&(a + &r.scale(&t)))
        }
        Contact::Touch | Contact::Overlap => {
            for (p, (u, v)) in [(a, (c, d)), (b, (c, d)), (c, (a, b)), (d, (a, b))] {
                if Rational::orient2d(u, v, p) == Orientation::Collinear && within_box(u, v, p) {
                    return ApproxPoint::of(p);
                }
            }
            ApproxPoint::of(a)
        }
    }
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

fn prepare(ring: Ring, input: &[QPoint], notes: &mut Vec<RegionNote>) -> Prepared {
    let mut pts: Vec<QPoint> = Vec::with_capacity(input.len());
    let mut orig: Vec<usize> = Vec::with_capacity(input.len());
    for (i, p) in input.iter().enumerate() {
        if let (Some(last), Some(&last_i)) = (pts.last(), orig.last())
            && last == p
        {
            notes.push(RegionNote::RepeatedVertexRemoved {
                ring,
                vertex: i,
                same_as: last_i,
            });
            continue;
        }
        pts.push(p.clone());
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

/// Validate and normalize a region, keeping the notes on repairs.
pub fn validate_region_with_notes(region: &QRegion) -> Result<Validated, Vec<RegionIssue>> {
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
            let bits = p.x.bit_size().max(p.y.bit_size());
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

    let mut notes = Vec::new();
    let mut prepared: Vec<Prepared> = rings
        .iter()
        .map(|(ring, pts)| prepare(*ring, pts, &mut notes))
        .collect();

    for p in prepared.iter_mut() {
        if !too_large {
            p.frame = Rational::small_integer_frame(&p.pts);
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
        let sums = Rational::ring_sums(&p.pts);
        if sums.0.is_zero() {
            issues.push(RegionIssue::ZeroArea { ring: p.ring });
        }
        p.sums = Some(sums);
        p.usable = true;
        p.simple = true;
    }
    if too_large {
        return Err(issues.list);
    }

    check_intersections(&mut prepared, &mut issues);
    check_containment(&prepared, &mut issues);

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
    let mut rings_out = prepared.into_iter().map(|p| p.pts).zip(&sums);
    let mut outline = Vec::new();
    if let Some((mut o, (a2, _))) = rings_out.next() {
        if a2.sign() == Sign::Negative {
            o.reverse();
        }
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

fn check_intersections(prepared: &mut [Prepared], issues: &mut Issues) {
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

fn check_containment(prepared: &[Prepared], issues: &mut Issues) {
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

#[cfg(test)]
mod tests;
