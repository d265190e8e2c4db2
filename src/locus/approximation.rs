//! The k-facet outer and inner approximations of `COM(P_I, P_E)` (paper
//! §3.2), exact.
//!
//! For directions `u_1 … u_k` positively spanning the plane:
//!
//! * **Outer polygon** `O = ∩_j {p : ⟨u_j, p⟩ ≤ h_j}` with `h_j` a dyadic
//!   rational strictly above `m_j` (the upper end of a certified enclosure
//!   of the algebraic `m_j`, rounded up to a multiple of `2^-bits`, plus
//!   `2^-bits`). By Theorem 2 (proven per instance from `F(m_j) = 0`, see
//!   [`super::largest_displacement`](mod@super::largest_displacement)) every instance has `⟨u_j, c(P)⟩ ≤ m_j
//!   < h_j`, so `O ⊇ COM(P_I, P_E)`, a **true superset**; the strict
//!   rounding keeps `O` two-dimensional even when `P_I = P_E`. `O` is
//!   computed exactly by clipping a box that provably contains it (each axis
//!   direction `e` is a non-negative combination `λu_a + μu_b` of the two
//!   directions around it, so `⟨e, p⟩ ≤ λh_a + μh_b` on `O`) with the `k`
//!   half-planes, then taking the strictly convex hull.
//! * **Inner polygon** `I` = convex hull of the exact centroids of the
//!   instances `P*[x̃_j]`, `x̃_j` a rational in the enclosure of `m_j` (`m_j`
//!   itself is usually irrational). Each `P*[x̃]` is a valid instance
//!   (`P_I ⊆ P*[x̃] ⊆ P_E` for every real `x̃`, see
//!   [`minmax_instance`](super::minmax::minmax_instance)), so each vertex of `I` is a
//!   true point of `COM(P_I, P_E)`. `COM` is convex — the pairs
//!   `(area(R), ∫_R p)` over measurable `R ⊆ Q` form a convex set
//!   (Lyapunov's convexity theorem for the non-atomic vector measure
//!   `(1, p)·dp` on `Q`), and `c(P_I ∪ R) = (∫_{P_I} p + ∫_R p)/(area(P_I) +
//!   area(R))` is a linear-fractional map with positive denominator, which
//!   maps convex sets to convex sets — hence `I ⊆ COM ⊆ O`. As `x̃_j → m_j`,
//!   `⟨u_j, c(P*[x̃_j])⟩ → m_j`: the witness attains its facet up to the
//!   enclosure width (`G′(m) = 0`, so the defect is second order).
//! * **Gap**: the Hausdorff distance `d_H(I, O)`, exact as a square
//!   ([`nested_hausdorff2`]) and certified by a rational enclosure of its
//!   root; it bounds the distance of both approximations to `COM`.
//!
//! Cost: `O(k·n log n)` exact operations for the `k` directions (with
//! [`Lemma1Proof::Structural`]; integer sums on the pair's common
//! denominator, see [`super::slab`]), the witness centroids from the same
//! sums (`O(log n)` plus the edges cut by the level line, equal to
//! clipping: pinned by the tests), `O(k²)` for the outer polygon and the
//! filtered gap.

use rayon::prelude::*;

use crate::exact::{Algebraic, Dir, RInterval, Rational, Sign, enclosure};
use crate::geom::{HalfPlane, QPoint, QRegion, clip_ring, convex_hull};

use super::convex::{in_convex, nested_hausdorff2, ring_area};
use super::directions::{check_positively_spanning, spanning_directions};
use super::error::LocusError;
use super::largest_displacement::{Lemma1Proof, Lemma1Witness, largest_displacement_with};
use super::minmax::functional;
use super::pair::TolerancePair;

/// Default precision (bits) of the enclosures of `m_j` and of the outward
/// rounding.
pub const DEFAULT_BITS: u32 = 64;

/// Largest `k` for which the inner polygon's containment in the outer one is
/// re-checked vertex by vertex (`O(k²)`); it holds by Theorem 2 in any case.
pub const NESTING_CHECK_MAX_K: usize = 256;

/// Options of [`com_locus_with`].
#[derive(Clone, Debug, PartialEq)]
pub struct LocusOptions {
    /// Number of facets, used when `directions` is `None`.
    pub k: usize,
    /// Precision of the `m_j` enclosures and of the rounding (bits).
    pub bits: u32,
    /// Explicit directions (must positively span the plane); `None` uses
    /// [`spanning_directions`]`(k)`.
    pub directions: Option<Vec<Dir>>,
    /// How Lemma 1 is proven per direction (all exact; `Structural` is
    /// `O(n log n)`, `Monotone` and `Full` examine every piece).
    pub lemma1: Lemma1Proof,
}

impl LocusOptions {
    /// `k` evenly spread directions at [`DEFAULT_BITS`], Lemma 1 by
    /// [`Lemma1Proof::Structural`].
    pub fn new(k: usize) -> Self {
        LocusOptions {
            k,
            bits: DEFAULT_BITS,
            directions: None,
            lemma1: Lemma1Proof::Structural,
        }
    }
}

/// One facet of the outer polygon and its witness instance.
#[derive(Clone, Debug)]
pub struct Facet {
    /// The direction `u_j` (exact; its functional `⟨u_j, ·⟩` is used as is).
    pub dir: Dir,
    /// The largest displacement `m_j`, exactly.
    pub m: Algebraic,
    /// A rational enclosure of `m_j` at most `2^-bits` wide.
    pub m_enclosure: RInterval,
    /// The facet's bound `h_j > m_j` (dyadic).
    pub bound: Rational,
    /// The witness split value `x̃_j ∈ m_enclosure`.
    pub witness_x: Rational,
    /// The exact centroid of `P*[x̃_j]`, a point of `COM(P_I, P_E)` with
    /// `⟨u_j, c⟩ ≤ m_j` (checked exactly).
    pub witness_centroid: QPoint,
    /// The exact facts of Lemma 1 for this direction.
    pub lemma1: Lemma1Witness,
}

/// The certified approximations of `COM(P_I, P_E)`; see the [module
/// docs](self).
#[derive(Clone, Debug)]
pub struct ComLocus {
    /// Vertices of the outer polygon `O ⊇ COM`, counter-clockwise, strictly
    /// convex, exact.
    pub outer: Vec<QPoint>,
    /// Vertices of the inner polygon `I ⊆ COM` (hull of the witness
    /// centroids), counter-clockwise; 1 or 2 points when degenerate.
    pub inner: Vec<QPoint>,
    /// The directions, in the order used.
    pub directions: Vec<Dir>,
    /// Enclosures `[lo, hi]` of `m_j`, per direction.
    pub m: Vec<RInterval>,
    /// Per direction: `m_j`, the bound, the witness.
    pub facets: Vec<Facet>,
    /// Exact area of `O`.
    pub outer_area: Rational,
    /// Exact area of `I`.
    pub inner_area: Rational,
    /// `d_H(I, O)²`, exact.
    pub gap_squared: Rational,
    /// A certified enclosure of `d_H(I, O)`, at most `2^-bits` wide.
    pub gap: RInterval,
    /// The precision used.
    pub bits: u32,
}

impl ComLocus {
    /// The `com-locus --json` object of DESIGN.md: exact strings for exact
    /// values, with an f64 beside them for humans. `directions` are the exact
    /// vectors `u_j` whose functional `⟨u_j, ·⟩` the `m` enclosures are
    /// measured in (not normalized); `support` gives `m_j/|u_j|` in length
    /// units as f64, for humans.
    pub fn to_json(&self) -> serde_json::Value {
        use serde_json::json;
        let pt = |p: &QPoint| json!([p.x.to_exact_string(), p.y.to_exact_string()]);
        let num = |r: &Rational| json!({ "exact": r.to_exact_string(), "approx": r.to_f64() });
        let dirs: Vec<_> = self
            .directions
            .iter()
            .map(|u| json!([u.x().to_exact_string(), u.y().to_exact_string()]))
            .collect();
        let m: Vec<_> = self
            .m
            .iter()
            .map(|e| json!({ "lo": e.lo.to_exact_string(), "hi": e.hi.to_exact_string(), "approx": e.mid().to_f64() }))
            .collect();
        let support: Vec<f64> = self
            .directions
            .iter()
            .zip(&self.m)
            .map(|(u, e)| {
                let n = (u.x().to_f64().powi(2) + u.y().to_f64().powi(2)).sqrt();
                e.mid().to_f64() / n
            })
            .collect();
        json!({
            "outer": self.outer.iter().map(pt).collect::<Vec<_>>(),
            "inner": self.inner.iter().map(pt).collect::<Vec<_>>(),
            "directions": dirs,
            "m": m,
            "bounds": self.facets.iter().map(|f| f.bound.to_exact_string()).collect::<Vec<_>>(),
            "support": support,
            "outer_area": num(&self.outer_area),
            "inner_area": num(&self.inner_area),
            "gap": { "lo": self.gap.lo.to_exact_string(), "hi": self.gap.hi.to_exact_string(), "approx": self.gap.hi.to_f64() },
            "gap_squared": num(&self.gap_squared),
            "bits": self.bits,
        })
    }

    /// A certified rational upper bound of the Hausdorff gap.
    pub fn gap_upper(&self) -> &Rational {
        &self.gap.hi
    }

    /// `true` when `p` satisfies every facet `⟨u_j, p⟩ ≤ h_j` (exact): every
    /// centre of mass of an instance does.
    pub fn outer_contains(&self, p: &QPoint) -> bool {
        self.facets.iter().all(|f| functional(&f.dir, p) <= f.bound)
    }
}

/// [`com_locus_with`] with `k` evenly spread directions at [`DEFAULT_BITS`].
pub fn com_locus(inner: &QRegion, outer: &QRegion, k: usize) -> Result<ComLocus, LocusError> {
    com_locus_with(inner, outer, &LocusOptions::new(k))
}

/// Validate the pair (`P_I`, `P_E` valid, `P_I ⊆ P_E` exactly) and compute
/// the locus approximations.
pub fn com_locus_with(
    inner: &QRegion,
    outer: &QRegion,
    opts: &LocusOptions,
) -> Result<ComLocus, LocusError> {
    let dirs = match &opts.directions {
        Some(d) => {
            check_positively_spanning(d)?;
            d.clone()
        }
        None => spanning_directions(opts.k)?,
    };
    let pair = TolerancePair::new(inner, outer)?;
    com_locus_of_pair(&pair, &dirs, opts.bits, opts.lemma1)
}

/// The locus approximations of an already validated pair for the given
/// directions (checked to positively span the plane).
pub fn com_locus_of_pair(
    pair: &TolerancePair,
    dirs: &[Dir],
    bits: u32,
    lemma1: Lemma1Proof,
) -> Result<ComLocus, LocusError> {
    check_positively_spanning(dirs)?;
    let bits = bits.clamp(8, 4096);
    let ulp = Rational::pow2(-(bits as i32));
    // The directions are independent: computed in parallel (rayon).
    let facets: Vec<Facet> = dirs
        .par_iter()
        .map(|u| facet(pair, u, bits, &ulp, lemma1))
        .collect::<Result<Vec<Facet>, LocusError>>()?;
    let outer = outer_polygon(&facets)?;
    let centroids: Vec<QPoint> = facets.iter().map(|f| f.witness_centroid.clone()).collect();
    let inner = convex_hull(&centroids);
    if facets.len() <= NESTING_CHECK_MAX_K && !inner.iter().all(|c| in_convex(c, &outer)) {
        return Err(LocusError::Internal {
            what: "the inner polygon is not inside the outer one".into(),
        });
    }
    let gap_squared = nested_hausdorff2(&inner, &outer).ok_or_else(|| LocusError::Internal {
        what: "empty polygon in the gap computation".into(),
    })?;
    let gap = enclosure::sqrt(&gap_squared, bits).ok_or_else(|| LocusError::Internal {
        what: "negative squared gap".into(),
    })?;
    Ok(ComLocus {
        outer_area: ring_area(&outer),
        inner_area: ring_area(&inner),
        outer,
        inner,
        directions: dirs.to_vec(),
        m: facets.iter().map(|f| f.m_enclosure.clone()).collect(),
        facets,
        gap_squared,
        gap,
        bits,
    })
}

/// One facet: `m`, its enclosure, the bound and the witness.
fn facet(
    pair: &TolerancePair,
    u: &Dir,
    bits: u32,
    ulp: &Rational,
    lemma1: Lemma1Proof,
) -> Result<Facet, LocusError> {
    let d = largest_displacement_with(pair, u, lemma1)?;
    let enc = d.enclosure(bits);
    let bound = enc.hi.ceil_dyadic(bits) + ulp;
    // A short dyadic inside the enclosure (it is at most 2^-bits wide).
    let witness_x = match d.m.exact() {
        Some(r) => r.clone(),
        None => {
            let x = enc.mid().floor_dyadic(bits + 2);
            if enc.contains(&x) { x } else { enc.mid() }
        }
    };
    // The exact centroid of P*[x̃] from A, M and ∫s at x̃ (the same value
    // as clipping, `minmax_instance`; the tests pin the two together).
    let (_, witness_centroid) =
        d.eval
            .instance_at(&witness_x)
            .ok_or_else(|| LocusError::Internal {
                what: "the witness instance has no area".into(),
            })?;
    let proj = functional(u, &witness_centroid);
    if d.m.cmp_rational(&proj) == std::cmp::Ordering::Less {
        return Err(LocusError::Internal {
            what: "a witness centroid lies beyond its facet (Theorem 2)".into(),
        });
    }
    Ok(Facet {
        dir: u.clone(),
        m: d.m,
        m_enclosure: enc,
        bound,
        witness_x,
        witness_centroid,
        lemma1: d.witness,
    })
}

/// `∩_j {⟨u_j, p⟩ ≤ h_j}` exactly (see the [module docs](self)).
fn outer_polygon(facets: &[Facet]) -> Result<Vec<QPoint>, LocusError> {
    let mut order: Vec<&Facet> = facets.iter().collect();
    order.sort_by(|a, b| a.dir.cmp_angle(&b.dir));
    let k = order.len();
    let axis_bound = |ex: i64, ey: i64| -> Option<Rational> {
        let e = QPoint::from_ints(ex, ey);
        for i in 0..k {
            let (a, b) = (order.get(i)?, order.get((i + 1) % k)?);
            let ua = QPoint::new(a.dir.x().clone(), a.dir.y().clone());
            let ub = QPoint::new(b.dir.x().clone(), b.dir.y().clone());
            let det = ua.cross(&ub);
            if det.sign() != Sign::Positive {
                continue;
            }
            let lam = e.cross(&ub);
            let mu = ua.cross(&e);
            if lam.sign() == Sign::Negative || mu.sign() == Sign::Negative {
                continue;
            }
            let inv = det.recip()?;
            return Some((lam * &a.bound + mu * &b.bound) * inv);
        }
        None
    };
    let (Some(xp), Some(yp), Some(xm), Some(ym)) = (
        axis_bound(1, 0),
        axis_bound(0, 1),
        axis_bound(-1, 0),
        axis_bound(0, -1),
    ) else {
        return Err(LocusError::Internal {
            what: "no bounding box for the outer polygon".into(),
        });
    };
    let one = Rational::ONE;
    let (x0, x1, y0, y1) = (-(xm + &one), xp + &one, -(ym + &one), yp + &one);
    let mut ring = vec![
        QPoint::new(x0.clone(), y0.clone()),
        QPoint::new(x1.clone(), y0),
        QPoint::new(x1, y1.clone()),
        QPoint::new(x0, y1),
    ];
    for f in facets {
        ring = clip_ring(
            &ring,
            &HalfPlane::new(f.dir.x().clone(), f.dir.y().clone(), f.bound.clone()),
        );
        if ring.is_empty() {
            break;
        }
    }
    let hull = convex_hull(&ring);
    if hull.len() < 3 {
        return Err(LocusError::Internal {
            what: "the outer polygon is degenerate".into(),
        });
    }
    Ok(hull)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq(h: i64) -> Vec<QPoint> {
        vec![
            QPoint::from_ints(-h, -h),
            QPoint::from_ints(h, -h),
            QPoint::from_ints(h, h),
            QPoint::from_ints(-h, h),
        ]
    }

    #[test]
    fn nested_squares_locus_is_certified_and_tightens() {
        let inner = QRegion::simple(sq(1));
        let outer = QRegion::simple(sq(2));
        let mut last: Option<Rational> = None;
        for k in [4usize, 8, 16] {
            let l = com_locus(&inner, &outer, k).unwrap();
            assert_eq!(l.facets.len(), k);
            assert!(l.inner_area <= l.outer_area);
            // m along +x is (5 − 3√2)·|u| with u = (2^32, 0).
            let m0 = l.m[0].scale(&Rational::pow2(-32));
            assert_eq!(l.directions[0].x(), &Rational::pow2(32));
            assert!(
                m0.lo < Rational::from_frac(7575, 10000).unwrap()
                    && m0.hi > Rational::from_frac(7573, 10000).unwrap()
            );
            if let Some(g) = &last {
                assert!(l.gap_upper() < g, "k={k}");
            }
            last = Some(l.gap_upper().clone());
        }
    }

    #[test]
    fn rigid_pair_gives_a_tiny_outer_polygon_around_the_centroid() {
        let r = QRegion::simple(vec![
            QPoint::from_ints(0, 0),
            QPoint::from_ints(3, 0),
            QPoint::from_ints(0, 3),
        ]);
        let l = com_locus(&r, &r, 6).unwrap();
        assert_eq!(l.inner, vec![QPoint::from_ints(1, 1)]);
        assert!(l.outer_contains(&QPoint::from_ints(1, 1)));
        assert!(l.gap_upper() < &Rational::pow2(-60));
    }

    #[test]
    fn json_has_the_design_fields() {
        let l = com_locus(&QRegion::simple(sq(1)), &QRegion::simple(sq(2)), 4).unwrap();
        let j = l.to_json();
        for key in [
            "outer",
            "inner",
            "directions",
            "m",
            "outer_area",
            "inner_area",
            "gap",
        ] {
            assert!(j.get(key).is_some(), "{key}");
        }
        assert_eq!(j["m"].as_array().map(|a| a.len()), Some(4));
        let s0 = j["support"][0].as_f64().unwrap();
        assert!((s0 - (5.0 - 3.0 * 2f64.sqrt())).abs() < 1e-12);
    }

    #[test]
    fn too_few_directions() {
        let r = QRegion::simple(sq(1));
        assert_eq!(
            com_locus(&r, &r, 2).unwrap_err(),
            LocusError::TooFewDirections { k: 2 }
        );
    }
}
