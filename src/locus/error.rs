//! The error type of the centre-of-mass locus module.

use crate::geom::{ApproxPoint, EdgeRef, RegionIssue, Ring, format_issues};

/// Why a centre-of-mass locus (or one of its parts) cannot be computed.
///
/// Input problems name the region (`inner` = `P_I`, `outer` = `P_E`), the
/// ring, the vertex or edge (input indices, counting from 0) and a fix.
/// [`LocusError::Internal`] and [`LocusError::Lemma1Violated`] report a
/// failed self-check (a bug, never expected on valid input); they are typed
/// errors rather than panics.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LocusError {
    /// The inner region `P_I` is not a valid polygon region.
    #[error("the inner region P_I is invalid:\n{}", format_issues(.issues))]
    InvalidInner {
        /// Every problem validation found.
        issues: Vec<RegionIssue>,
    },
    /// The outer region `P_E` is not a valid polygon region.
    #[error("the outer region P_E is invalid:\n{}", format_issues(.issues))]
    InvalidOuter {
        /// Every problem validation found.
        issues: Vec<RegionIssue>,
    },
    /// A vertex of `P_I` lies outside `P_E` (so `P_I ⊄ P_E`).
    #[error(
        "P_I ⊄ P_E: inner {ring} vertex {vertex} at {at} lies outside the outer region; move it inside P_E (or enlarge P_E)"
    )]
    InnerVertexOutside {
        /// The ring of `P_I`.
        ring: Ring,
        /// Input index of the vertex.
        vertex: usize,
        /// Its approximate location.
        at: ApproxPoint,
    },
    /// Part of an edge of `P_I` lies outside `P_E`: the edge leaves `P_E`, or
    /// runs along the boundary of `P_E` with `P_I` on the outside of it.
    #[error(
        "P_I ⊄ P_E: inner {ring} {edge} leaves the outer region near {at}; every edge of P_I must stay inside P_E (touching its boundary from inside is allowed)"
    )]
    InnerEdgeOutside {
        /// The ring of `P_I`.
        ring: Ring,
        /// The edge (input vertex indices).
        edge: EdgeRef,
        /// Approximate midpoint of the offending part of the edge.
        at: ApproxPoint,
    },
    /// Part of the boundary of `P_E` (typically a hole) passes through the
    /// interior of `P_I`.
    #[error(
        "P_I ⊄ P_E: outer {ring} {edge} passes through the interior of the inner region near {at}; holes and edges of P_E must not cut into P_I"
    )]
    OuterBoundaryInsideInner {
        /// The ring of `P_E`.
        ring: Ring,
        /// The edge (input vertex indices).
        edge: EdgeRef,
        /// Approximate midpoint of the offending part of the edge.
        at: ApproxPoint,
    },
    /// Fewer than 3 directions: they cannot positively span the plane.
    #[error(
        "{k} direction(s) requested; at least 3 are needed to positively span the plane (use k ≥ 3)"
    )]
    TooFewDirections {
        /// The number requested.
        k: usize,
    },
    /// More directions than [`MAX_DIRECTIONS`](super::MAX_DIRECTIONS).
    #[error("{k} directions requested, over the limit of {limit}; use fewer facets")]
    TooManyDirections {
        /// The number requested.
        k: usize,
        /// The limit.
        limit: usize,
    },
    /// The given directions do not positively span the plane: in angular
    /// order, direction `after` and the next one are equal or at least π
    /// apart.
    #[error(
        "the directions do not positively span the plane: directions {after} and {next} (in angular order) are equal or at least π apart; add a direction in between"
    )]
    NotPositivelySpanning {
        /// Position (in angular order) of the direction before the gap.
        after: usize,
        /// Position of the direction after the gap.
        next: usize,
    },
    /// An f64 input (fast path) with a NaN or infinite coordinate.
    #[error("{region} {ring} vertex {vertex}: a coordinate is not finite; give finite numbers")]
    NotFinite {
        /// `"inner"` or `"outer"`.
        region: &'static str,
        /// The ring.
        ring: Ring,
        /// Input index of the vertex.
        vertex: usize,
    },
    /// An f64 input (fast path) that is degenerate (fewer than 3 vertices,
    /// zero area, zero direction).
    #[error("degenerate input to the f64 path: {what}")]
    Degenerate {
        /// What is degenerate.
        what: String,
    },
    /// A fact of Lemma 1 failed its exact check on one piece (a bug).
    #[error("internal: Lemma 1 check failed on piece {piece}: {fact}")]
    Lemma1Violated {
        /// The piece index.
        piece: usize,
        /// The fact that failed.
        fact: String,
    },
    /// An exact self-consistency check failed (a bug).
    #[error("internal consistency check failed: {what}")]
    Internal {
        /// What failed.
        what: String,
    },
}
