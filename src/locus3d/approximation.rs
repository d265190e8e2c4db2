//! The k-facet outer and inner approximations of `COM(P_I, P_E)` in 3D
//! (paper §3.2 with `d = 3`), exact.
//!
//! For directions `u_1 … u_k` positively spanning ℝ³:
//!
//! * **Outer polytope** `O = B ∩ ⋂_j {⟨u_j, p⟩ ≤ h_j}`, `h_j` a dyadic
//!   rational strictly above `m_j` (the upper end of a `2^-bits` enclosure of
//!   the algebraic `m_j`, rounded up to a multiple of `2^-bits`, plus
//!   `2^-bits`), and `B` the bounding box of `P_E` widened by 1 (it contains
//!   `P_E ⊇ COM`). By Theorem 2 (from `F(m_j) = 0`) every instance has
//!   `⟨u_j, c(P)⟩ ≤ m_j < h_j`: `O ⊇ COM(P_I, P_E)`, a **true superset**,
//!   built by exact half-space clipping.
//! * **Inner polytope** `I` = hull of the exact centroids of the instances
//!   `P*[x̃_j]` (`x̃_j` a short dyadic rational in the enclosure of `m_j`): each
//!   `P*[x̃]` is a valid instance, so each is a true point of `COM`, and
//!   `COM` is convex (Lyapunov, as in 2D), so `I ⊆ COM ⊆ O`. `I` may be flat
//!   or a point (e.g. `P_I = P_E`); then its volume is 0.
//! * **Gap** `d_H(I, O)² = max_{v ∈ vert O} dist(v, I)²` (exact: `I ⊆ O`
//!   convex, and `dist(·, I)` is convex so its maximum over `O` is at a
//!   vertex), with a certified enclosure of the root.

use crate::exact::{Algebraic, RInterval, Rational, Sign, enclosure};
use crate::geom3::distance3::{dist2_point_flat_hull, dist2_point_polytope};
use crate::geom3::{ConvexPolytope, Geom3Error, QPoint3, clip_halfspace};

use super::directions::{check_positively_spanning3, standard_directions};
use super::displacement::{Lemma1Proof3, Lemma1Witness3, largest_displacement3_with};
use super::error::Locus3dError;
use super::minmax::MinmaxEval3;
use super::pair::TolerancePair3;

/// Default precision (bits) of the enclosures and of the outward rounding.
pub const DEFAULT_BITS_3D: u32 = 64;

/// One facet and its witness.
#[derive(Clone, Debug)]
pub struct Facet3 {
    /// The direction `u_j` (its functional `⟨u_j, ·⟩` is used as is).
    pub dir: QPoint3,
    /// `m_j`, exactly.
    pub m: Algebraic,
    /// Enclosure of `m_j`, at most `2^-bits` wide.
    pub m_enclosure: RInterval,
    /// The facet bound `h_j > m_j`.
    pub bound: Rational,
    /// The witness split `x̃_j`.
    pub witness_x: Rational,
    /// The exact centroid of `P*[x̃_j]` (a point of `COM`).
    pub witness_centroid: QPoint3,
    /// Lemma 1's facts for `u_j`.
    pub lemma1: Lemma1Witness3,
}

/// The certified approximations of `COM(P_I, P_E)` in 3D.
#[derive(Clone, Debug)]
pub struct ComLocus3 {
    /// The outer polytope `O ⊇ COM`.
    pub outer: ConvexPolytope,
    /// The witness centroids (true points of `COM`), one per direction.
    pub inner_points: Vec<QPoint3>,
    /// Their hull, when it has positive volume.
    pub inner: Option<ConvexPolytope>,
    /// Per direction.
    pub facets: Vec<Facet3>,
    /// `V(O)`, exact.
    pub outer_volume: Rational,
    /// `V(I)`, exact (0 when flat).
    pub inner_volume: Rational,
    /// `d_H(I, O)²`, exact.
    pub gap_squared: Rational,
    /// Enclosure of `d_H(I, O)`.
    pub gap: RInterval,
    /// Precision used.
    pub bits: u32,
}

fn rj(r: &Rational) -> serde_json::Value {
    serde_json::json!({"exact": r.to_exact_string(), "approx": r.to_f64()})
}

fn pj(p: &QPoint3) -> serde_json::Value {
    serde_json::json!([
        p.x.to_exact_string(),
        p.y.to_exact_string(),
        p.z.to_exact_string()
    ])
}

impl ComLocus3 {
    /// The `com-locus --json` object for a 3D pair (exact strings, f64 beside
    /// them): `outer` (vertices and faces as planes), `inner` (witness
    /// centroids), `directions`, `m` (enclosures), volumes and the gap.
    pub fn to_json(&self) -> serde_json::Value {
        let faces: Vec<serde_json::Value> = self
            .outer
            .faces()
            .iter()
            .map(|f| {
                serde_json::json!({
                    "normal": pj(&f.normal), "offset": f.offset.to_exact_string(),
                    "vertices": f.vertices,
                })
            })
            .collect();
        serde_json::json!({
            "dimension": 3,
            "outer": {
                "vertices": self.outer.vertices().iter().map(pj).collect::<Vec<_>>(),
                "faces": faces,
            },
            "inner": self.inner_points.iter().map(pj).collect::<Vec<_>>(),
            "directions": self.facets.iter().map(|f| pj(&f.dir)).collect::<Vec<_>>(),
            "m": self.facets.iter().map(|f| serde_json::json!([
                f.m_enclosure.lo.to_exact_string(), f.m_enclosure.hi.to_exact_string()
            ])).collect::<Vec<_>>(),
            "bounds": self.facets.iter().map(|f| f.bound.to_exact_string()).collect::<Vec<_>>(),
            "outer_volume": rj(&self.outer_volume),
            "inner_volume": rj(&self.inner_volume),
            "gap_squared": rj(&self.gap_squared),
            "gap": [self.gap.lo.to_exact_string(), self.gap.hi.to_exact_string()],
            "gap_upper_approx": self.gap.hi.to_f64(),
            "bits": self.bits,
            "lemma1_holds_as_stated": self.facets.iter().all(|f| f.lemma1.holds_as_stated()),
        })
    }

    /// `true` when `p` satisfies every facet inequality (exact).
    pub fn outer_contains(&self, p: &QPoint3) -> bool {
        self.outer.contains(p)
    }

    /// `diam(O)²`, exact: a certified upper bound on `diam COM²`.
    pub fn outer_diameter2(&self) -> Rational {
        self.outer.diameter2()
    }

    /// `diam(I)²` over the witness centroids: a lower bound on `diam COM²`.
    pub fn inner_diameter2(&self) -> Rational {
        let mut best = Rational::ZERO;
        for (i, a) in self.inner_points.iter().enumerate() {
            for b in &self.inner_points[i + 1..] {
                best = Rational::max(&best, &a.dist2(b));
            }
        }
        best
    }
}

/// The approximations for the standard set of `k` directions.
pub fn com_locus_3d(pair: &TolerancePair3, k: usize) -> Result<ComLocus3, Locus3dError> {
    let dirs = standard_directions(k)?;
    com_locus_3d_with(pair, &dirs, DEFAULT_BITS_3D, Lemma1Proof3::Structural)
}

/// The approximations for explicit directions (checked to positively span
/// ℝ³), precision and Lemma 1 mode.
pub fn com_locus_3d_with(
    pair: &TolerancePair3,
    dirs: &[QPoint3],
    bits: u32,
    proof: Lemma1Proof3,
) -> Result<ComLocus3, Locus3dError> {
    use rayon::prelude::*;
    check_positively_spanning3(dirs)?;
    let ulp = Rational::pow2(-(bits as i32));
    let facets: Vec<Facet3> = dirs
        .par_iter()
        .map(|u| -> Result<Facet3, Locus3dError> {
            let ld = largest_displacement3_with(pair, u, proof)?;
            let enc = ld.enclosure(bits);
            let bound = enc.hi.ceil_dyadic(bits) + &ulp;
            // A short rational inside the enclosure (any x gives a valid
            // instance; short numbers keep the centroid small).
            let short = enc.lo.ceil_dyadic(bits + 2);
            let witness_x = if short <= enc.hi {
                short
            } else {
                enc.lo.clone()
            };
            let ev = MinmaxEval3::new(pair, u)?;
            let witness_centroid =
                ev.centroid_at(&witness_x)
                    .ok_or_else(|| Locus3dError::Internal {
                        what: "witness instance has no volume".into(),
                    })?;
            // Theorem 2 on the witness, exactly: <u, c> <= m.
            let t = u.dot(&witness_centroid);
            if ld.m.cmp_rational(&t) == std::cmp::Ordering::Less {
                return Err(Locus3dError::Internal {
                    what: "a witness centroid lies beyond its facet".into(),
                });
            }
            Ok(Facet3 {
                dir: u.clone(),
                m: ld.m,
                m_enclosure: enc,
                bound,
                witness_x,
                witness_centroid,
                lemma1: ld.witness,
            })
        })
        .collect::<Result<_, _>>()?;
    let (lo, hi) = pair.outer().bounding_box();
    let one = QPoint3::from_ints(1, 1, 1);
    let mut outer = ConvexPolytope::cuboid(&lo.sub(&one), &hi.add(&one))?;
    for f in &facets {
        outer = clip_halfspace(&outer, &f.dir, &f.bound)?;
    }
    let inner_points: Vec<QPoint3> = facets.iter().map(|f| f.witness_centroid.clone()).collect();
    if let Some(p) = inner_points.iter().find(|p| !outer.contains(p)) {
        return Err(Locus3dError::Internal {
            what: format!(
                "witness centroid {:?} is outside the outer polytope",
                p.to_f64()
            ),
        });
    }
    let inner =
        match ConvexPolytope::from_points_limited(&inner_points, "inner approximation", usize::MAX)
        {
            Ok(p) => Some(p),
            Err(
                Geom3Error::TooFewPoints { .. }
                | Geom3Error::Collinear { .. }
                | Geom3Error::Coplanar { .. },
            ) => None,
            Err(e) => return Err(e.into()),
        };
    let inner_volume = inner
        .as_ref()
        .map_or(Rational::ZERO, |p| p.volume().clone());
    let mut gap_squared = Rational::ZERO;
    for v in outer.vertices() {
        let d = match &inner {
            Some(ip) => dist2_point_polytope(v, ip),
            None => dist2_point_flat_hull(v, &inner_points).unwrap_or(Rational::ZERO),
        };
        if d > gap_squared {
            gap_squared = d;
        }
    }
    let gap =
        enclosure::sqrt(&gap_squared, bits).unwrap_or_else(|| RInterval::point(Rational::ZERO));
    let outer_volume = outer.volume().clone();
    if outer_volume.sign() != Sign::Positive || inner_volume > outer_volume {
        return Err(Locus3dError::Internal {
            what: "volumes of the approximations are inconsistent".into(),
        });
    }
    Ok(ComLocus3 {
        outer,
        inner_points,
        inner,
        facets,
        outer_volume,
        inner_volume,
        gap_squared,
        gap,
        bits,
    })
}
