//! The centre-of-mass locus of a part with shape variation (Panahi & van der
//! Stappen, "Bounding the locus of the center of mass for a part with shape
//! variation", §2–§3), exact, in 2D.
//!
//! A manufactured part is any shape `P` with `P_I ⊆ P ⊆ P_E`; its centroid
//! lies in `COM(P_I, P_E)`. This module computes, on the exact kernel:
//!
//! * [`pair`]: validation of `P_I`, `P_E` and the exact test `P_I ⊆ P_E`
//!   ([`TolerancePair`]);
//! * [`minmax`]: the minmax objects `P*[x] = P_I⁻[x] ∪ P_E⁺[x]` and their
//!   area and first moment as exact piecewise polynomials in `x` by one
//!   sweep over all pieces ([`MinmaxPieces`]), plus the objects themselves
//!   by clipping ([`minmax_instance`]);
//! * [`slab`]: the same quantities evaluated directly at any `x` or on one
//!   piece after one sort ([`MinmaxEval`]), on integers (the pair's
//!   vertices on one common denominator) except for the few edges a level
//!   line cuts; also the exact centroid of `P*[x]` from `A`, `M` and `∫s`;
//! * [`largest_displacement`](mod@largest_displacement): Theorem 2's `m` as
//!   an exact [`Algebraic`](crate::exact::Algebraic), with Lemma 1 checked
//!   exactly per instance ([`Lemma1Witness`], three proof modes
//!   [`Lemma1Proof`]);
//! * [`approximation`]: the k-facet outer polygon (a certified superset),
//!   the inner polygon of witness centroids (true points), their areas and
//!   the certified Hausdorff gap ([`com_locus`], [`ComLocus`]);
//! * [`certificate`]: the `com-locus-approximation` certificate of a locus,
//!   re-verified by the trusted checker ([`certify_locus`]);
//! * [`fast`]: the same algorithm in f64, `O(n log n)` per direction
//!   (untrusted; compared with the exact path by the tests).
//!
//! **Exactness.** The exact path makes no decision on an f64. f64 values
//! appear in error messages ([`ApproxPoint`](crate::geom::ApproxPoint)), in
//! the [`fast`] module, and in rigorous filters built from outward-rounded
//! enclosures that only skip work whose outcome they prove (bounding boxes
//! in the containment test, candidate edges in the Hausdorff gap; marked
//! `arch: f64-ok`), as the filtered predicates of the kernel do.
//!
//! # Example
//!
//! ```
//! use pushproof::geom::{QPoint, QRegion};
//! use pushproof::locus::com_locus;
//! let sq = |h: i64| QRegion::simple(vec![
//!     QPoint::from_ints(-h, -h), QPoint::from_ints(h, -h),
//!     QPoint::from_ints(h, h), QPoint::from_ints(-h, h)]);
//! let locus = com_locus(&sq(1), &sq(2), 8).unwrap();
//! assert_eq!(locus.outer.len(), 8);
//! assert!(locus.inner_area <= locus.outer_area);
//! ```

pub mod approximation;
pub mod certificate;
pub mod comb;
pub mod convex;
pub mod convex_body;
pub mod directions;
mod error;
pub mod fast;
pub mod fat_convex_bound;
pub mod fatness;
pub mod figure3;
pub mod hammer;
mod integer_rings;
pub mod largest_displacement;
pub mod minmax;
pub mod pair;
pub mod parametric;
pub mod slab;
pub mod steiner;
pub mod thin_box;

pub use approximation::{
    ComLocus, DEFAULT_BITS, Facet, LocusOptions, com_locus, com_locus_of_pair, com_locus_with,
};
pub use certificate::{LOCUS_CERTIFICATE_KIND, certify_locus, locus_certificate};
pub use directions::{
    DIRECTION_BITS, MAX_DIRECTIONS, check_positively_spanning, spanning_directions,
};
pub use error::LocusError;
pub use fast::{FastLocus, com_locus_f64, largest_displacement_f64};
pub use largest_displacement::{
    LargestDisplacement, Lemma1Proof, Lemma1Witness, PieceFacts, StrictAfterM,
    largest_displacement, largest_displacement_with,
};
pub use minmax::{
    MinmaxInstance, MinmaxPiece, MinmaxPieces, MinmaxTotals, Position, functional, minmax_instance,
};
pub use pair::{TolerancePair, check_containment, region_location};
pub use slab::MinmaxEval;
