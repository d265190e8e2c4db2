//! Theorem 5 in 2D, per instance, with every inequality of its proof that
//! an instance can evaluate.
//!
//! **Theorem 5 (d = 2).** For a bounded convex `β`-fat `P_I` and
//! `P_I ⊆ P_E ⊆ P_I ⊕ B(ε)`, `diam COM(P_I, P_E) ≤ (5/2)·β⁻¹·ε`; the proof
//! shows `COM ⊆ B(c(P_I), (5/4)·β⁻¹·ε)`.
//!
//! On an instance ([`theorem5_check`]):
//!
//! * `ε` is the **exact** smallest admissible value: `d(·, P_I)` is convex,
//!   so its maximum over `P_E` (inside the hull of `P_E`'s vertices) is at a
//!   vertex of `P_E`; `ε² = max_v d(v, P_I)²` is rational
//!   ([`dist2_to_convex`](super::convex::dist2_to_convex)).
//! * `β` is the exact fatness `A/(πδ²)` ([`super::fatness`]), enclosed.
//! * For each of `k` directions `u_j`, Theorem 2's `m_j` (algebraic) and the
//!   polynomials `A`, `M` of its piece give certified enclosures of
//!   `X_c(P*[m])`, `V(Q⁺[m]) = A(m) − A(P_I)` and `X_c(Q⁺[m])` (distances
//!   from `c(P_I)` along the unit vector of `u_j`), and the proof's chain is
//!   checked step by step ([`ProofStep`]): Lemma 4's `P_I ⊆ B(2δ/3)`,
//!   `P_E ⊆ B(2δ/3 + ε)`, `X_c(P*[m]), X_c(Q⁺[m]) ≤ 2δ/3 + ε`, the case
//!   split at `ε = δ/6`, in case `ε ≥ δ/6`: `2δ/3 + ε ≤ 5ε`, `β ≤ 1/4`; in
//!   case `ε ≤ δ/6`: `V(P_I) ≥ βπδ²`, `V(Q⁺[m]) ≤ V(P_I ⊕ B(ε)) − V(P_I) =
//!   pε + πε²` (Lemma 3), `p ≤ 4πδ/3`, `X_c(P*[m]) ≤ (2δ/3 + ε)(4πδε/3 +
//!   πε²)/(βπδ²)`, the identity of that bound with `β⁻¹ε(8/9 + 2t + t²)`
//!   (`t = ε/δ`, exact polynomial identity) and `8/9 + 2t + t² ≤ 5/4`; then
//!   `X_c(P*[m]) ≤ (5/4)β⁻¹ε` for every direction and, from the certified
//!   outer polygon `O ⊇ COM`, `diam O ≤ (5/2)β⁻¹ε` (exact squared diameter
//!   of `O` against the certified bound).
//! * Tightness: `diam I / bound` (a certified lower end, `I` the inner
//!   polygon of true centroids) and `diam O / bound` (upper end).

use crate::exact::{Dir, Poly, RInterval, Rational, Sign, enclosure};
use crate::geom::{QPoint, QRegion};

use super::approximation::{ComLocus, com_locus_of_pair};
use super::convex_body::{ConvexPolygon, Section4Error, recip_positive, sqrt_enc};
use super::directions::spanning_directions;
use super::fatness::{Fatness, convex_fatness};
use super::largest_displacement::Lemma1Proof;
use super::minmax::functional;
use super::pair::TolerancePair;
use super::slab::MinmaxEval;

/// One evaluated inequality of the proof.
#[derive(Clone, Debug, PartialEq)]
pub struct ProofStep {
    /// The step as printed (short).
    pub step: String,
    /// `true` when certified on the instance.
    pub holds: bool,
}

/// The per-instance evidence of Theorem 5.
#[derive(Clone, Debug)]
pub struct Theorem5Check {
    /// `ε²`, exact (largest squared distance from `P_E` to `P_I`).
    pub eps2: Rational,
    /// `δ²` of `P_I`, exact.
    pub delta2: Rational,
    /// The fatness of `P_I`.
    pub fatness: Fatness,
    /// `true` for the case `ε ≥ δ/6` of the proof.
    pub large_eps: bool,
    /// Enclosure of the bound `(5/2)β⁻¹ε`.
    pub bound: RInterval,
    /// Exact `(diam O)²` of the outer polygon.
    pub outer_diam2: Rational,
    /// Exact `(diam I)²` of the inner polygon.
    pub inner_diam2: Rational,
    /// Enclosure of `diam I / bound` (how tight the theorem is; a lower end
    /// of `diam COM / bound`).
    pub tightness_lower: RInterval,
    /// Enclosure of `diam O / bound` (an upper end of `diam COM / bound`).
    pub tightness_upper: RInterval,
    /// Every evaluated step (all directions).
    pub steps: Vec<ProofStep>,
    /// The locus approximation used.
    pub locus: ComLocus,
}

impl Theorem5Check {
    /// `true` when every step holds.
    pub fn holds(&self) -> bool {
        self.steps.iter().all(|s| s.holds)
    }

    /// The first failing step, if any.
    pub fn first_failure(&self) -> Option<&ProofStep> {
        self.steps.iter().find(|s| !s.holds)
    }
}

fn max_pair_dist2(pts: &[QPoint]) -> Rational {
    let mut best = Rational::ZERO;
    for (i, p) in pts.iter().enumerate() {
        for q in &pts[i + 1..] {
            best = Rational::max(&best, &(p - q).norm2());
        }
    }
    best
}

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

/// `a ≤ b` certified (upper end of `a` below lower end of `b`).
fn le(a: &RInterval, b: &RInterval) -> bool {
    a.hi <= b.lo
}

/// Check Theorem 5 on `P_I` (convex) and `P_E` with `k` directions at
/// `bits` of precision (see the [module docs](self)).
pub fn theorem5_check(
    inner: &ConvexPolygon,
    outer: &QRegion,
    k: usize,
    bits: u32,
) -> Result<Theorem5Check, Section4Error> {
    let pair = TolerancePair::new(&inner.region(), outer)?;
    let dirs = spanning_directions(k)?;
    let locus = com_locus_of_pair(&pair, &dirs, bits, Lemma1Proof::Structural)?;
    let w = bits + 16;
    let pi = enclosure::pi(w);
    let c = inner.centroid().clone();
    let a_i = inner.area().clone();
    let outer_pts: Vec<QPoint> = outer
        .outline
        .iter()
        .chain(outer.holes.iter().flatten())
        .cloned()
        .collect();
    let eps2 = outer_pts
        .iter()
        .map(|v| inner.dist2(v))
        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b));
    let eps = sqrt_enc(&eps2, w);
    let delta2 = inner.diameter2();
    let delta = sqrt_enc(&delta2, w);
    let fatness = convex_fatness(inner, w);
    let beta_inv = recip_positive(&fatness.beta)
        .ok_or_else(|| Section4Error::Internal("β enclosure not positive".into()))?;
    let radius_bound = (&beta_inv * &eps).scale(&q(5, 4));
    let bound = radius_bound.scale(&Rational::from_int(2));
    let mut steps = Vec::new();
    let mut push = |step: String, holds: bool| steps.push(ProofStep { step, holds });

    // Lemma 4: P_I ⊆ B(c, 2δ/3); P_E ⊆ B(c, 2δ/3 + ε).
    let r_i2 = inner
        .vertices()
        .iter()
        .map(|v| (v - &c).norm2())
        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b));
    push(
        "Lemma 4: P_I ⊆ B(c(P_I), 2δ/3)".into(),
        &r_i2 * &Rational::from_int(9) <= &delta2 * &Rational::from_int(4),
    );
    let two_thirds_delta = delta.scale(&q(2, 3));
    let reach = &two_thirds_delta + &eps;
    let r_e2 = outer_pts
        .iter()
        .map(|v| (v - &c).norm2())
        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b));
    push(
        "P*[m] ⊆ P_E ⊆ B(c(P_I), 2δ/3 + ε)".into(),
        le(&sqrt_enc(&r_e2, w), &reach),
    );
    let large_eps = &eps2 * &Rational::from_int(36) >= delta2;
    let a_d2 = fatness.area_over_diameter2.clone();
    let perimeter = inner.perimeter(w);
    // β ≤ 1/4 ⇔ A/δ² ≤ π/4.
    let beta_quarter = a_d2 <= pi.lo.clone() * q(1, 4);
    if large_eps {
        push(
            "case ε ≥ δ/6: 2δ/3 + ε ≤ 5ε".into(),
            le(&reach, &eps.scale(&Rational::from_int(5))),
        );
        push("case ε ≥ δ/6: β ≤ 1/4 (bounded P)".into(), beta_quarter);
    } else {
        // V(P_I) ≥ βπδ² holds with equality for β = A/(πδ²) (exact: A = (A/δ²)·δ²).
        push("case ε ≤ δ/6: V(P_I) ≥ βπδ²".into(), &a_d2 * &delta2 <= a_i);
        let steiner = &(&perimeter * &eps) + &pi.scale(&eps2);
        let va_q = pair.outer_area() - pair.inner_area();
        push(
            "V(Q) ≤ V(P_I ⊕ B(ε)) − V(P_I) = pε + πε² (Lemma 3)".into(),
            va_q <= steiner.lo,
        );
        let four_thirds_pi_delta = (&pi * &delta).scale(&q(4, 3));
        push("p ≤ 4πδ/3".into(), le(&perimeter, &four_thirds_pi_delta));
        // The algebra: (2/3 + t)(4/3 + t) = 8/9 + 2t + t².
        let lhs =
            &Poly::new(vec![q(2, 3), Rational::ONE]) * &Poly::new(vec![q(4, 3), Rational::ONE]);
        let rhs = Poly::new(vec![q(8, 9), Rational::from_int(2), Rational::ONE]);
        push(
            "(2δ/3+ε)(4πδε/3+πε²)/(βπδ²) = β⁻¹ε(8/9 + 2t + t²), t = ε/δ".into(),
            lhs == rhs,
        );
        // 8/9 + 2t + t² is increasing for t ≥ 0 and equals 5/4 at t = 1/6;
        // t ≤ 1/6 is the case condition (exact).
        push(
            "8/9 + 2t + t² ≤ 5/4 for t = ε/δ ≤ 1/6".into(),
            rhs.eval(&q(1, 6)) == q(5, 4) && &eps2 * &Rational::from_int(36) <= delta2,
        );
    }
    let t_bound = {
        // β⁻¹ε(8/9 + 2t + t²) with t = ε/δ.
        let t = &eps * &recip_positive(&delta).unwrap_or(RInterval::point(Rational::ZERO));
        let poly = &(&t.square() + &t.scale(&Rational::from_int(2))).add_rational(&q(8, 9));
        &(&beta_inv * &eps) * poly
    };
    for (j, u) in locus.directions.iter().enumerate() {
        let f = locus
            .facets
            .get(j)
            .ok_or_else(|| Section4Error::Internal("facet missing".into()))?;
        let name = format!("direction {j}");
        let unorm = sqrt_enc(&(u.x().square() + u.y().square()), w);
        let inv_u = recip_positive(&unorm)
            .ok_or_else(|| Section4Error::Internal("zero direction".into()))?;
        let tc = functional(u, &c);
        let xm = f.m_enclosure.add_rational(&-&tc);
        let x_m = &xm * &inv_u;
        let (vq, x_q) = q_plus(&pair, u, &f.m_enclosure, &tc, &a_i)?;
        let x_q = &x_q * &inv_u;
        push(format!("{name}: X_c(P*[m]) ≤ 2δ/3 + ε"), le(&x_m, &reach));
        push(
            format!("{name}: X_c(Q⁺[m]) ≤ 2δ/3 + ε"),
            vq.lo.is_zero() && vq.hi.is_zero() || le(&x_q, &reach),
        );
        if large_eps {
            push(
                format!("{name}: X_c(P*[m]) ≤ 5ε ≤ (5/4)β⁻¹ε"),
                le(&x_m, &eps.scale(&Rational::from_int(5))) && beta_quarter,
            );
        } else {
            let steiner = &(&perimeter * &eps) + &pi.scale(&eps2);
            push(format!("{name}: V(Q⁺[m]) ≤ pε + πε²"), le(&vq, &steiner));
            push(
                format!("{name}: X_c(P*[m]) ≤ β⁻¹ε(8/9 + 2t + t²)"),
                le(&x_m, &t_bound),
            );
        }
        push(
            format!("{name}: X_c(P*[m]) ≤ (5/4)β⁻¹ε"),
            le(&x_m, &radius_bound),
        );
    }
    let outer_diam2 = max_pair_dist2(&locus.outer);
    let inner_diam2 = max_pair_dist2(&locus.inner);
    let od = sqrt_enc(&outer_diam2, w);
    push("diam COM ≤ diam O ≤ (5/2)β⁻¹ε".into(), le(&od, &bound));
    let inv_bound = recip_positive(&bound).unwrap_or(RInterval::point(Rational::ZERO));
    let tightness_lower = &sqrt_enc(&inner_diam2, w) * &inv_bound;
    let tightness_upper = &od * &inv_bound;
    Ok(Theorem5Check {
        eps2,
        delta2,
        fatness,
        large_eps,
        bound,
        outer_diam2,
        inner_diam2,
        tightness_lower,
        tightness_upper,
        steps,
        locus,
    })
}

/// Enclosures of `V(Q⁺[m])` and of `X_c(Q⁺[m]) − t(c)` (in units of the
/// functional) for `m` in `m_enc`, from the polynomials of `m`'s piece.
fn q_plus(
    pair: &TolerancePair,
    u: &Dir,
    m_enc: &RInterval,
    tc: &Rational,
    a_i: &Rational,
) -> Result<(RInterval, RInterval), Section4Error> {
    let eval = MinmaxEval::new(pair, u)?;
    let internal = |s: &str| Section4Error::Internal(s.into());
    let (j, _, _) = eval.root_piece().ok_or_else(|| internal("no root piece"))?;
    let piece = eval.piece(j).ok_or_else(|| internal("piece missing"))?;
    let span = RInterval::new(piece.lo.clone(), piece.hi.clone())
        .ok_or_else(|| internal("empty piece"))?;
    let m = m_enc
        .intersect(&span)
        .ok_or_else(|| internal("m outside its piece"))?;
    let area = piece.area.eval_interval(&m);
    let moment = piece.moment.eval_interval(&m);
    let vq = area.add_rational(&-a_i);
    let mq = moment.add_rational(&-eval.inner_moment());
    if vq.lo.sign() != Sign::Positive {
        // V(Q⁺[m]) may be 0 (m at the far end): X_c(Q⁺) is then undefined.
        return Ok((vq, RInterval::point(Rational::ZERO)));
    }
    let inv = recip_positive(&vq).ok_or_else(|| internal("V(Q⁺) enclosure"))?;
    let x_q = (&mq * &inv).add_rational(&-tc);
    Ok((vq, x_q))
}
