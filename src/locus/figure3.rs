//! Fig. 3 of the paper: a non-convex `P_I`, `P_E` pair and the outer
//! approximations of `COM(P_I, P_E)` with 4, 8, 16 and 64 facets, exact.
//!
//! The paper does not print coordinates; [`fig3_pair`] is a pair of the
//! figure's kind (two nested L-shaped parts, the tolerance zone about one
//! unit wide, uneven on purpose). [`fig3_loci`] computes the certified outer
//! polygon and the inner polygon for each `k`; the directions for `k` are
//! among those for every multiple of `k` (see
//! [`super::directions`]), so the outer polygons are nested.
//! [`check_fig3`] decides exactly that the gap `d_H(I_k, O_k)` strictly
//! shrinks from one `k` to the next, that every outer polygon contains the
//! next finer inner one, and that the outer polygons are nested.

use crate::geom::{QPoint, QRegion};

use super::approximation::{ComLocus, com_locus};
use super::convex::in_convex;
use super::convex_body::Section4Error;

/// The facet counts of Fig. 3.
pub const FIG3_K: [usize; 4] = [4, 8, 16, 64];

fn ring(pts: &[(i64, i64)]) -> QRegion {
    QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect())
}

/// The pair `(P_I, P_E)` used for Fig. 3.
pub fn fig3_pair() -> (QRegion, QRegion) {
    let inner = ring(&[(1, 1), (9, 1), (9, 3), (5, 3), (5, 7), (1, 7)]);
    let outer = ring(&[(0, 0), (10, 0), (11, 2), (10, 4), (6, 4), (6, 8), (0, 9)]);
    (inner, outer)
}

/// The loci for `k = 4, 8, 16, 64`.
pub fn fig3_loci() -> Result<Vec<ComLocus>, Section4Error> {
    let (inner, outer) = fig3_pair();
    FIG3_K
        .iter()
        .map(|&k| com_locus(&inner, &outer, k).map_err(Section4Error::from))
        .collect()
}

/// The exact facts Fig. 3's claim rests on.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig3Facts {
    /// `d_H(I_k, O_k)²` per `k`, exact.
    pub gaps2: Vec<crate::exact::Rational>,
    /// Gaps strictly decrease.
    pub gaps_shrink: bool,
    /// `O_k ⊇ I_{k'}` for the next `k'`.
    pub outer_contains_next_inner: bool,
    /// `O_{k'} ⊆ O_k` for the next `k'`.
    pub outers_nested: bool,
}

/// Decide the facts of Fig. 3 exactly.
pub fn check_fig3(loci: &[ComLocus]) -> Fig3Facts {
    let gaps2: Vec<_> = loci.iter().map(|l| l.gap_squared.clone()).collect();
    let gaps_shrink = gaps2.windows(2).all(|w| w[1] < w[0]);
    let outer_contains_next_inner = loci
        .windows(2)
        .all(|w| w[1].inner.iter().all(|p| in_convex(p, &w[0].outer)));
    let outers_nested = loci
        .windows(2)
        .all(|w| w[1].outer.iter().all(|p| in_convex(p, &w[0].outer)));
    Fig3Facts {
        gaps2,
        gaps_shrink,
        outer_contains_next_inner,
        outers_nested,
    }
}
