//! The issues and notes of region validation: which ring, edge and vertex,
//! how two edges meet, and the fix each message names.

use std::fmt;

use crate::geom::point::QPoint;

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
    /// More vertices than [`MAX_VERTICES`](super::MAX_VERTICES); nothing else was checked.
    #[error(
        "the region has {count} vertices, over the limit of {limit}; simplify the outline (e.g. import with a coarser chord tolerance)"
    )]
    TooManyVertices {
        /// Vertices in all rings.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A coordinate with more than [`MAX_COORD_BITS`](super::MAX_COORD_BITS) bits.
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
    /// The list was cut at [`MAX_REPORTED_ISSUES`](super::MAX_REPORTED_ISSUES).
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
