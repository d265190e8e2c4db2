//! §4.1 of the paper (Fig. 4a): the thin convex box, exactly.
//!
//! Parameters `L > ε > 0` ("`L ≫ ε`") and `0 < λ < 2ε²/(L − ε)`;
//! `P_I = [−L/2, L/2] × [−λ/2, λ/2]`,
//! `P_E = [−(L+ε)/2, (L+ε)/2] × [−(λ+ε)/2, (λ+ε)/2]`. The text asserts
//! `P_E ⊆ P_I ⊕ B(ε)`, `V(P_I) = λL`, `X_c(P_I) = 0`,
//! `V(Q⁺[L/2]) = ε(ε+λ)/2`, `X_c(Q⁺[L/2]) = L/2 + ε/4 > L/2`, that the
//! upper bound on `λ` implies `V(Q⁺[L/2]) > V(P_I)`, and that hence
//! `X_c(P*[L/2]) > L/4`.
//!
//! [`thin_box_facts`] measures every quantity on the exact polygons
//! (clipping, shoelace, the locus module's `P*[x]`), independently of the
//! closed forms, which the claims then compare.
//!
//! By hand (and confirmed by [`thin_box_boundaries`] from the geometry by
//! exact interpolation in `λ`): `V(Q⁺) > V(P_I) ⇔ λ < ε²/(2L − ε)` and
//! `X_c(P*[L/2]) > L/4 ⇔ λ < ε²(L+ε)/((2L+ε)(L−ε))`; both thresholds are
//! below the paper's `2ε²/(L − ε)` for every `L > ε`, so both assertions
//! fail on part of the stated range.

use crate::exact::{Dir, Poly, Rational, Sign};
use crate::geom::{QPoint, QRegion, area_centroid};

use super::convex_body::Section4Error;
use super::minmax::minmax_instance;
use super::pair::TolerancePair;
use super::parametric::{interpolate_checked, q_plus_x};
use super::slab::MinmaxEval;

/// The parameters of §4.1.
#[derive(Clone, Debug, PartialEq)]
pub struct ThinBox {
    /// Length `L`.
    pub l: Rational,
    /// `ε`.
    pub eps: Rational,
    /// Thickness `λ`.
    pub lambda: Rational,
}

fn rect(x0: &Rational, x1: &Rational, y0: &Rational, y1: &Rational) -> QRegion {
    QRegion::simple(vec![
        QPoint::new(x0.clone(), y0.clone()),
        QPoint::new(x1.clone(), y0.clone()),
        QPoint::new(x1.clone(), y1.clone()),
        QPoint::new(x0.clone(), y1.clone()),
    ])
}

impl ThinBox {
    /// The paper's upper bound `2ε²/(L − ε)` on `λ`.
    pub fn lambda_max(l: &Rational, eps: &Rational) -> Option<Rational> {
        Some(Rational::from_int(2) * eps.square() * (l - eps).recip()?)
    }

    /// Validate `L > ε > 0` and `0 < λ < 2ε²/(L − ε)`.
    pub fn new(l: Rational, eps: Rational, lambda: Rational) -> Result<ThinBox, Section4Error> {
        if eps.sign() != Sign::Positive {
            return Err(Section4Error::Parameter {
                name: "ε",
                value: eps.to_exact_string(),
                need: "ε > 0",
            });
        }
        if l <= eps {
            return Err(Section4Error::Parameter {
                name: "L",
                value: l.to_exact_string(),
                need: "L > ε (the paper asks L ≫ ε)",
            });
        }
        let max = Self::lambda_max(&l, &eps).unwrap_or(Rational::ZERO);
        if lambda.sign() != Sign::Positive || lambda >= max {
            return Err(Section4Error::Parameter {
                name: "λ",
                value: lambda.to_exact_string(),
                need: "0 < λ < 2ε²/(L − ε)",
            });
        }
        Ok(ThinBox { l, eps, lambda })
    }

    /// `P_I` and `P_E`.
    pub fn regions(&self) -> (QRegion, QRegion) {
        let h = Rational::pow2(-1);
        let (l, e, lam) = (&self.l, &self.eps, &self.lambda);
        let inner = rect(&-(l * &h), &(l * &h), &-(lam * &h), &(lam * &h));
        let lo = (l + e) * &h;
        let ho = (lam + e) * &h;
        let outer = rect(&-lo.clone(), &lo, &-ho.clone(), &ho);
        (inner, outer)
    }

    /// The exact instance as JSON (exact strings).
    pub fn to_json(&self) -> serde_json::Value {
        let (i, o) = self.regions();
        let ring = |r: &QRegion| -> Vec<[String; 2]> {
            r.outline.iter().map(|p| p.to_strings()).collect()
        };
        serde_json::json!({
            "L": self.l.to_exact_string(),
            "epsilon": self.eps.to_exact_string(),
            "lambda": self.lambda.to_exact_string(),
            "inner": ring(&i),
            "outer": ring(&o),
        })
    }
}

/// Every quantity §4.1 asserts, measured exactly on the polygons.
#[derive(Clone, Debug, PartialEq)]
pub struct ThinBoxFacts {
    /// `V(P_I)`.
    pub v_inner: Rational,
    /// `c(P_I)`.
    pub c_inner: QPoint,
    /// `V(Q⁺[L/2])`.
    pub v_q: Rational,
    /// `X_c(Q⁺[L/2])`.
    pub xc_q: Rational,
    /// `X_c(P*[L/2])` by clipping (`minmax_instance`).
    pub xc_pstar: Rational,
    /// `X_c(P*[L/2])` from the piecewise polynomials (`MinmaxEval`).
    pub xc_pstar_poly: Rational,
    /// `max_{v ∈ P_E} d(v, P_I)²` (the exact smallest admissible `ε²`).
    pub eps_pair2: Rational,
}

/// Measure §4.1's quantities on the exact instance.
pub fn thin_box_facts(b: &ThinBox) -> Result<ThinBoxFacts, Section4Error> {
    let (inner, outer) = b.regions();
    let pair = TolerancePair::new(&inner, &outer)?;
    let (v_inner, c_inner) =
        area_centroid(&inner).ok_or_else(|| Section4Error::Internal("empty P_I".into()))?;
    let x = &b.l * &Rational::pow2(-1);
    let (v_q, m_q) = q_plus_x(&inner, &outer, &x);
    let xc_q = &m_q * &v_q.recip().unwrap_or(Rational::ZERO);
    let u = Dir::from_ints(1, 0).ok_or_else(|| Section4Error::Internal("dir".into()))?;
    let xc_pstar = minmax_instance(&pair, &u, &x).centroid.x;
    let xc_pstar_poly = MinmaxEval::new(&pair, &u)?.centroid_projection_at(&x);
    let poly: Vec<QPoint> = inner.outline.clone();
    let eps_pair2 = outer
        .outline
        .iter()
        .map(|v| super::convex::dist2_to_convex(v, &poly).unwrap_or(Rational::ZERO))
        .fold(Rational::ZERO, |a, c| Rational::max(&a, &c));
    Ok(ThinBoxFacts {
        v_inner,
        c_inner,
        v_q,
        xc_q,
        xc_pstar,
        xc_pstar_poly,
        eps_pair2,
    })
}

/// The exact boundaries in `λ` (for fixed `L`, `ε`) of the two asserted
/// inequalities, from the geometry: `V(Q⁺) − V(P_I)` and
/// `∫_{Q⁺} x − (L/4)·(V(P_I) + V(Q⁺))` (the numerator of
/// `X_c(P*[L/2]) − L/4`) are polynomials in `λ` (interpolated exactly, see
/// [`super::parametric`]); each must be linear with a negative slope, and
/// its root is returned.
#[derive(Clone, Debug, PartialEq)]
pub struct ThinBoxBoundaries {
    /// `V(Q⁺[L/2]) − V(P_I)` as a polynomial in `λ`.
    pub volume_gap: Poly,
    /// Its root `λ*`: `V(Q⁺) > V(P_I) ⇔ λ < λ*`.
    pub lambda_volume: Rational,
    /// The numerator of `X_c(P*[L/2]) − L/4` as a polynomial in `λ`.
    pub com_gap: Poly,
    /// Its root `λ**`: `X_c(P*[L/2]) > L/4 ⇔ λ < λ**`.
    pub lambda_com: Rational,
    /// The paper's bound `2ε²/(L − ε)`.
    pub lambda_max: Rational,
}

fn linear_root(p: &Poly) -> Result<Rational, Section4Error> {
    if p.degree() != Some(1) || p.coeff(1).sign() != Sign::Negative {
        return Err(Section4Error::Internal(format!(
            "expected a decreasing linear polynomial in λ, got {p}"
        )));
    }
    Ok(-(p.coeff(0) * p.coeff(1).recip().unwrap_or(Rational::ZERO)))
}

/// [`ThinBoxBoundaries`] for `L`, `ε`.
pub fn thin_box_boundaries(
    l: &Rational,
    eps: &Rational,
) -> Result<ThinBoxBoundaries, Section4Error> {
    let lambda_max = ThinBox::lambda_max(l, eps).ok_or_else(|| Section4Error::Parameter {
        name: "L",
        value: l.to_exact_string(),
        need: "L > ε",
    })?;
    let nodes: Vec<Rational> = (1..=6)
        .map(|j| &lambda_max * &Rational::from_frac(j, 7).unwrap_or(Rational::ONE))
        .collect();
    let quarter = l * &Rational::from_frac(1, 4).unwrap_or(Rational::ZERO);
    let measure = |lam: &Rational| -> Result<(Rational, Rational, Rational), Section4Error> {
        let b = ThinBox::new(l.clone(), eps.clone(), lam.clone())?;
        let (inner, outer) = b.regions();
        let (vi, _) = area_centroid(&inner).ok_or_else(|| Section4Error::Internal("P_I".into()))?;
        let (vq, mq) = q_plus_x(&inner, &outer, &(l * &Rational::pow2(-1)));
        Ok((vi, vq, mq))
    };
    let volume_gap = interpolate_checked(&nodes, 3, |lam| {
        let (vi, vq, _) = measure(lam)?;
        Ok(vq - vi)
    })?;
    let com_gap = interpolate_checked(&nodes, 3, |lam| {
        let (vi, vq, mq) = measure(lam)?;
        Ok(mq - &quarter * &(vi + vq))
    })?;
    Ok(ThinBoxBoundaries {
        lambda_volume: linear_root(&volume_gap)?,
        lambda_com: linear_root(&com_gap)?,
        volume_gap,
        com_gap,
        lambda_max,
    })
}
