//! The error type of the 3D centre-of-mass locus.

use crate::geom3::Geom3Error;

/// Why a 3D centre-of-mass locus (or a part of it) cannot be computed.
/// Vertices are input indices (from 0); faces are indices into the hull's
/// faces of `P_E`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Locus3dError {
    /// `P_I` is not a usable polytope.
    #[error("the inner polytope P_I: {0}")]
    Inner(Geom3Error),
    /// `P_E` is not a usable polytope.
    #[error("the outer polytope P_E: {0}")]
    Outer(Geom3Error),
    /// A vertex of `P_I` lies outside `P_E` (so `P_I ⊄ P_E`).
    #[error(
        "P_I ⊄ P_E: inner vertex {vertex} at ({:.6}, {:.6}, {:.6}) lies outside the plane of outer face {face}; move it inside P_E (or enlarge P_E)",
        at[0], at[1], at[2]
    )]
    InnerVertexOutside {
        /// Input index of the vertex of `P_I`.
        vertex: usize,
        /// The face of `P_E` whose plane it violates.
        face: usize,
        /// Its approximate location.
        at: [f64; 3],
    },
    /// A direction count without a standard set.
    #[error("{k} directions requested; the standard 3D direction sets have {allowed:?} directions")]
    UnsupportedDirectionCount {
        /// Requested.
        k: usize,
        /// The counts available.
        allowed: &'static [usize],
    },
    /// The given directions do not positively span ℝ³ (the origin is not in
    /// the interior of their convex hull).
    #[error(
        "the directions do not positively span ℝ³ ({reason}); add directions on the missing side"
    )]
    NotPositivelySpanning {
        /// Why.
        reason: String,
    },
    /// A fact of Lemma 1 failed its exact check (a bug).
    #[error("internal: Lemma 1 check failed on piece {piece}: {fact}")]
    Lemma1Violated {
        /// Piece index.
        piece: usize,
        /// The fact.
        fact: String,
    },
    /// An exact self-consistency check failed (a bug).
    #[error("internal consistency check failed: {what}")]
    Internal {
        /// What.
        what: String,
    },
    /// A polytope operation failed.
    #[error(transparent)]
    Geom(#[from] Geom3Error),
}
