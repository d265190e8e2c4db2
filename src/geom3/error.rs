//! The error type of the 3D polytope module.

/// Why a set of points is not usable as a convex polytope, or a polytope
/// operation failed. Vertices are named by input index (from 0).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Geom3Error {
    /// Fewer than 4 distinct points.
    #[error(
        "{what}: only {count} distinct point(s); a 3D polytope needs at least 4 affinely independent vertices"
    )]
    TooFewPoints {
        /// Which object (`"inner"`, `"outer"`, …).
        what: String,
        /// Distinct points found.
        count: usize,
    },
    /// All points lie on one line.
    #[error(
        "{what}: all vertices are collinear; a 3D polytope needs 4 affinely independent vertices"
    )]
    Collinear {
        /// Which object.
        what: String,
    },
    /// All points lie in one plane (zero volume).
    #[error(
        "{what}: all vertices are coplanar (zero volume); give at least one vertex off the plane of vertices {a}, {b}, {c}"
    )]
    Coplanar {
        /// Which object.
        what: String,
        /// Input index of a spanning vertex.
        a: usize,
        /// Input index of a spanning vertex.
        b: usize,
        /// Input index of a spanning vertex.
        c: usize,
    },
    /// More vertices than [`MAX_VERTICES_3D`](super::MAX_VERTICES_3D).
    #[error("{what}: {count} vertices, over the limit of {limit}; simplify the polytope")]
    TooManyVertices {
        /// Which object.
        what: String,
        /// Count given.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A coordinate over [`MAX_COORD_BITS_3D`](super::MAX_COORD_BITS_3D).
    #[error(
        "{what}: vertex {vertex} has a coordinate of {bits} bits (numerator + denominator), over the limit of {limit}; round it"
    )]
    CoordinateTooLarge {
        /// Which object.
        what: String,
        /// Input index.
        vertex: usize,
        /// Bits.
        bits: usize,
        /// The limit.
        limit: usize,
    },
    /// An f64 coordinate that is NaN or infinite.
    #[error("{what}: vertex {vertex} has a coordinate that is not finite; give finite numbers")]
    NotFinite {
        /// Which object.
        what: String,
        /// Input index.
        vertex: usize,
    },
    /// A clip or intersection left nothing of positive volume.
    #[error("{what}: the result has no interior (empty or flat)")]
    Empty {
        /// What was computed.
        what: String,
    },
    /// An exact self-check failed (a bug, never expected).
    #[error("internal consistency check failed: {what}")]
    Internal {
        /// What failed.
        what: String,
    },
}
