//! The centre-of-mass locus of a part with shape variation in 3D (Panahi &
//! van der Stappen, §2–§3 with `d = 3`), for convex polytopes `P_I ⊆ P_E`
//! with rational vertices, exact.
//!
//! * [`pair`]: [`TolerancePair3`] (hulls, exact `P_I ⊆ P_E`);
//! * [`minmax`]: `P*[x]`, its volume and first moment at any `x` and as exact
//!   piecewise polynomials (degree ≤ 3 / ≤ 4) between vertex projections;
//! * [`displacement`]: Theorem 2's `m` as an exact algebraic number, with
//!   Lemma 1's facts checked exactly;
//! * [`directions`]: positively spanning direction sets (6, 14, 26, 98) and
//!   the exact spanning test;
//! * [`approximation`]: the certified outer polytope, the inner polytope of
//!   witness centroids, volumes and the Hausdorff gap ([`com_locus_3d`]);
//! * [`certificate`]: the `com-locus-3d-approximation` certificate, re-checked
//!   by the trusted [`crate::check::com_locus_3d`] before it is returned;
//! * [`convex_body_certificate`]: the `convex-polytope-3d` certificate of
//!   one polytope's §4.3 facts (Lemma 3, Lemma 4), re-checked by the trusted
//!   [`crate::check::convex_polytope_3d`];
//! * [`fast`]: the f64 path.
//!
//! **Exactness.** No decision of the exact path reads an f64 (the orientation
//! filter of [`crate::geom3`] decides only on outward-rounded intervals that
//! exclude zero).

pub mod approximation;
pub mod certificate;
pub mod convex_body_certificate;
pub mod directions;
pub mod displacement;
mod error;
pub mod fast;
pub mod minmax;
pub mod pair;

pub use approximation::{ComLocus3, DEFAULT_BITS_3D, Facet3, com_locus_3d, com_locus_3d_with};
pub use certificate::{LOCUS_3D_CERTIFICATE_KIND, certify_locus_3d, locus_3d_certificate};
pub use convex_body_certificate::{
    CONVEX_POLYTOPE_3D_KIND, certify_convex_polytope, convex_polytope_certificate,
};
pub use directions::{
    STANDARD_COUNTS, check_positively_spanning3, standard_count_at_most, standard_directions,
};
pub use displacement::{
    LargestDisplacement3, Lemma1Proof3, Lemma1Witness3, PieceFacts3, StrictAfterM3,
    largest_displacement3, largest_displacement3_with,
};
pub use error::Locus3dError;
pub use fast::{FastLocus3, FastPair3, com_locus_3d_f64};
pub use minmax::{MinmaxEval3, MinmaxPiece3};
pub use pair::TolerancePair3;
