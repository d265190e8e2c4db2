//! Exact tools for the parametrised constructions of §4.1 and §4.2: the
//! right part `Q⁺[x]` of the tolerance zone measured by clipping, and exact
//! polynomial interpolation of a quantity in one parameter.
//!
//! **Why interpolation is exact here.** When every vertex of `P_I` and `P_E`
//! is an affine function of a parameter `s` (and the combinatorics does not
//! change), the shoelace formula makes every area a polynomial of degree
//! `≤ 2` in `s` and every first moment one of degree `≤ 3`. A quantity
//! built from them linearly (e.g. `V(Q⁺) − V(P_I)`, or
//! `M_Q − (L/4)·(V(P_I) + V(Q⁺))`) is therefore a polynomial of degree
//! `≤ 3`; interpolating it
//! through `deg + 1` exact values gives the polynomial itself, and
//! [`interpolate_checked`] additionally re-evaluates it at extra points
//! (a consistency check of the degree bound). Its real roots, isolated by
//! Sturm sequences ([`Poly::isolate_real_roots`]), are the exact boundaries
//! of the parameter range where the inequality holds.

use crate::exact::{Algebraic, Poly, Rational, Sign};
use crate::geom::{HalfPlane, QRegion, area_centroid, clip_region};

use super::convex_body::Section4Error;

/// Area and first x-moment (`∫ x dA`) of a region (0 for an empty one).
pub fn area_moment_x(region: &QRegion) -> (Rational, Rational) {
    if region.outline.len() < 3 {
        return (Rational::ZERO, Rational::ZERO);
    }
    match area_centroid(region) {
        Some((a, c)) => {
            let m = &a * &c.x;
            (a, m)
        }
        None => (Rational::ZERO, Rational::ZERO),
    }
}

/// `V(Q⁺[x])` and `∫_{Q⁺[x]} x dA` for `Q = P_E − int P_I` and the
/// direction `+x`, by exact clipping: `Q⁺[x] = P_E⁺[x] − P_I⁺[x]` up to a
/// null set (`P_I ⊆ P_E`).
pub fn q_plus_x(inner: &QRegion, outer: &QRegion, x: &Rational) -> (Rational, Rational) {
    let right = HalfPlane::new(Rational::from_int(-1), Rational::ZERO, -x);
    let (ae, me) = area_moment_x(&clip_region(outer, &right));
    let (ai, mi) = area_moment_x(&clip_region(inner, &right));
    (ae - ai, me - mi)
}

/// The Lagrange polynomial through `(xs[i], ys[i])` (distinct `xs`).
pub fn interpolate(xs: &[Rational], ys: &[Rational]) -> Option<Poly> {
    let mut acc = Poly::zero();
    for (i, (xi, yi)) in xs.iter().zip(ys).enumerate() {
        let mut basis = Poly::constant(yi.clone());
        for (j, xj) in xs.iter().enumerate() {
            if i == j {
                continue;
            }
            let den = (xi - xj).recip()?;
            basis = &basis * &Poly::new(vec![-(xj * &den), den]);
        }
        acc = &acc + &basis;
    }
    Some(acc)
}

/// Interpolate `f` of degree `≤ degree` at `degree + 1` of `points` and
/// check the result at all the others; an error names the first mismatch.
pub fn interpolate_checked(
    points: &[Rational],
    degree: usize,
    f: impl Fn(&Rational) -> Result<Rational, Section4Error>,
) -> Result<Poly, Section4Error> {
    if points.len() < degree + 2 {
        return Err(Section4Error::Internal(
            "interpolation needs at least degree + 2 points".into(),
        ));
    }
    let values: Vec<Rational> = points.iter().map(&f).collect::<Result<_, _>>()?;
    let p = interpolate(&points[..=degree], &values[..=degree])
        .ok_or_else(|| Section4Error::Internal("repeated interpolation node".into()))?;
    for (x, y) in points.iter().zip(&values).skip(degree + 1) {
        if &p.eval(x) != y {
            return Err(Section4Error::Internal(format!(
                "the quantity is not a polynomial of degree ≤ {degree} (mismatch at {})",
                x.to_exact_string()
            )));
        }
    }
    Ok(p)
}

/// The real roots of `p` strictly inside `(lo, hi)`, exactly (as algebraic
/// numbers), increasing.
pub fn roots_in(p: &Poly, lo: &Rational, hi: &Rational) -> Vec<Algebraic> {
    p.isolate_real_roots()
        .into_iter()
        .filter(|a| {
            a.cmp_rational(lo) == std::cmp::Ordering::Greater
                && a.cmp_rational(hi) == std::cmp::Ordering::Less
        })
        .collect()
}

/// The exact value of an algebraic number of degree 1 (a rational).
pub fn rational_value(a: &Algebraic) -> Option<Rational> {
    if let Some(r) = a.exact() {
        return Some(r.clone());
    }
    let p = a.poly();
    (p.degree() == Some(1)).then(|| -(p.coeff(0) * p.coeff(1).recip().unwrap_or(Rational::ZERO)))
}

/// `Sign` of `p` at `x`.
pub fn sign_at(p: &Poly, x: &Rational) -> Sign {
    p.sign_at(x)
}

/// An exact string for an algebraic number: the rational itself, or
/// `root of <poly> in [lo, hi]` with a 64-bit enclosure.
pub fn algebraic_string(a: &Algebraic) -> String {
    match rational_value(a) {
        Some(r) => r.to_exact_string(),
        None => {
            let e = a.enclosure(64);
            format!(
                "the root of {} in [{}, {}] (≈ {:.12})",
                a.poly(),
                e.lo.to_exact_string(),
                e.hi.to_exact_string(),
                a.to_f64()
            )
        }
    }
}
