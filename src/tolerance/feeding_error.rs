//! Errors of the feeding-tolerance modules.

use thiserror::Error;

/// Why a feeding-tolerance computation could not be done.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum FeedingError {
    /// The nominal part is not a strictly convex polygon (the class of §3.1
    /// is defined for convex parts).
    #[error(
        "part '{part}': the outline is not strictly convex (vertex {vertex}); the feeding tolerance class Δ(P, ε) of §3.1 needs a convex polygon — use its convex hull"
    )]
    NotConvex {
        /// Part label.
        part: String,
        /// First offending outline vertex.
        vertex: usize,
    },
    /// A candidate part has a different number of vertices.
    #[error(
        "candidate has {found} vertices but the nominal part has {expected}; Δ(P, ε) keeps the vertex assignment"
    )]
    VertexCount {
        /// Nominal count.
        expected: usize,
        /// Candidate count.
        found: usize,
    },
    /// The push structure is degenerate (a centre-of-mass foot exactly at an
    /// edge end, a semi-stable point): half-intervals are undefined.
    #[error(
        "degenerate push structure at edge {edge}: the centre of mass projects exactly onto an end of the edge (semi-stable); move vertex {edge} or {next} slightly"
    )]
    Degenerate {
        /// Edge index.
        edge: usize,
        /// Its end vertex index.
        next: usize,
    },
    /// The left Chen–Ierardi plan needs a unique longest left half-interval
    /// shorter than π.
    #[error("no left Chen–Ierardi plan: {reason}")]
    NoLeftPlan {
        /// Explanation.
        reason: String,
    },
    /// ε is not positive or too large for the part.
    #[error("tolerance radius ε = {eps}: {reason}")]
    BadRadius {
        /// The radius given.
        eps: String,
        /// What is wrong.
        reason: String,
    },
    /// The certified radius search found no certifiable positive radius.
    #[error("not certified: {reason}")]
    NotCertified {
        /// Why.
        reason: String,
    },
}
