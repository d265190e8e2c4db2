//! Volume, first moment and centroid by signed tetrahedra (exact), and the
//! same for the part of a convex polytope on one side of a plane.
//!
//! For a closed, outward-oriented polyhedral surface and any apex `o`,
//! `V = Σ_faces Σ_fan det(a − o, b − o, c − o)/6` and
//! `∫ p dV = Σ det(…)·(o + a + b + c)/24` (each tetrahedron's volume times
//! its centroid). Clipping by `{⟨a, p⟩ ≤ b}`: the clipped solid's boundary is
//! the clipped faces plus a cap on the plane; with the apex `o` on the plane
//! the cap's cones are flat, so only the clipped faces are summed — the cap
//! is never built. Cost `O(total face size)`.

use crate::exact::{Rational, Sign};

use super::point3::QPoint3;

/// `(Σ 6V_t, Σ 6V_t·(o + a + b + c))` over the fan triangulations of the
/// polygons (apex `o`).
pub(crate) fn cone_sums<'a, I>(o: &QPoint3, polys: I) -> (Rational, QPoint3)
where
    I: IntoIterator<Item = &'a [QPoint3]>,
{
    let mut s = Rational::ZERO;
    let mut m = QPoint3::zero();
    for poly in polys {
        if poly.len() < 3 {
            continue;
        }
        let a = poly[0].sub(o);
        for w in poly[1..].windows(2) {
            let (b, c) = (w[0].sub(o), w[1].sub(o));
            let det = a.dot(&b.cross(&c));
            if det.is_zero() {
                continue;
            }
            let sum = o.scale(&Rational::from_int(4)).add(&a).add(&b).add(&c);
            m = m.add(&sum.scale(&det));
            s += &det;
        }
    }
    (s, m)
}

/// `V` from the first sum.
pub(crate) fn volume_from_sums(s6: &Rational) -> Rational {
    s6 * &Rational::from_frac(1, 6).unwrap_or(Rational::ZERO)
}

/// `∫ p dV` from the second sum.
pub(crate) fn moment_from_sums(m: &QPoint3) -> QPoint3 {
    m.scale(&Rational::from_frac(1, 24).unwrap_or(Rational::ZERO))
}

/// Volume and centroid of a closed outward-oriented polyhedral surface given
/// as polygons (exact). `None` when the volume is zero.
pub fn volume_centroid(polys: &[Vec<QPoint3>]) -> Option<(Rational, QPoint3)> {
    let o = polys.first()?.first()?.clone();
    let (s, m) = cone_sums(&o, polys.iter().map(|p| p.as_slice()));
    let v = volume_from_sums(&s);
    let c = moment_from_sums(&m).scale(&v.recip()?);
    Some((v, c))
}

/// Clip one convex polygon by `{p : ⟨a, p⟩ ≤ b}` (`keep_below`) or
/// `{⟨a, p⟩ ≥ b}` (Sutherland–Hodgman, exact).
pub fn clip_polygon(poly: &[QPoint3], a: &QPoint3, b: &Rational, keep_below: bool) -> Vec<QPoint3> {
    let k = poly.len();
    let s: Vec<Rational> = poly
        .iter()
        .map(|p| {
            let t = a.dot(p) - b;
            if keep_below { t } else { -t }
        })
        .collect();
    let mut out = Vec::with_capacity(k + 1);
    for i in 0..k {
        let j = (i + 1) % k;
        let (si, sj) = (&s[i], &s[j]);
        if si.sign() != Sign::Positive {
            out.push(poly[i].clone());
        }
        let crosses = (si.sign() == Sign::Negative && sj.sign() == Sign::Positive)
            || (si.sign() == Sign::Positive && sj.sign() == Sign::Negative);
        if crosses {
            let t = si / &(si - sj);
            out.push(poly[i].lerp(&poly[j], &t));
        }
    }
    out
}

/// `(V, ∫ p dV)` of `P ∩ {⟨a, p⟩ ≤ b}` (`keep_below`) or of
/// `P ∩ {⟨a, p⟩ ≥ b}`, for a closed convex polytope given by its face
/// polygons (exact; `a ≠ 0`).
pub fn clipped_volume_moment(
    faces: &[Vec<QPoint3>],
    a: &QPoint3,
    b: &Rational,
    keep_below: bool,
) -> (Rational, QPoint3) {
    let n2 = a.norm2();
    let o = match n2.recip() {
        Some(r) => a.scale(&(b * &r)),
        None => return (Rational::ZERO, QPoint3::zero()),
    };
    let clipped: Vec<Vec<QPoint3>> = faces
        .iter()
        .map(|f| clip_polygon(f, a, b, keep_below))
        .collect();
    let (s, m) = cone_sums(&o, clipped.iter().map(|p| p.as_slice()));
    (volume_from_sums(&s), moment_from_sums(&m))
}

/// `(V, ∫ ⟨u, p⟩ dV)` of `P ∩ {⟨u, p⟩ ≤ x}` (`keep_below`) or of
/// `P ∩ {⟨u, p⟩ ≥ x}`: [`clipped_volume_moment`] along one functional,
/// with the vertices' values `t = ⟨u, v⟩` given (`faces_t[f][i]` for
/// `faces[f][i]`), so that only volumes are multiplied out (`u·o = x` on the
/// plane and `t = x` at every new vertex). Exact.
pub fn clipped_volume_functional(
    faces: &[Vec<QPoint3>],
    faces_t: &[Vec<Rational>],
    u: &QPoint3,
    x: &Rational,
    keep_below: bool,
) -> (Rational, Rational) {
    let Some(r) = u.norm2().recip() else {
        return (Rational::ZERO, Rational::ZERO);
    };
    let o = u.scale(&(x * &r));
    let mut s = Rational::ZERO;
    let mut m = Rational::ZERO;
    let mut poly: Vec<(QPoint3, Rational)> = Vec::new();
    for (f, ft) in faces.iter().zip(faces_t) {
        let k = f.len();
        let side = |t: &Rational| {
            let d = t - x;
            if keep_below { d.sign() } else { (-d).sign() }
        };
        let sides: Vec<Sign> = ft.iter().map(side).collect();
        if sides.iter().all(|s| *s == Sign::Positive) {
            continue;
        }
        poly.clear();
        for i in 0..k {
            let j = (i + 1) % k;
            if sides[i] != Sign::Positive {
                poly.push((f[i].clone(), ft[i].clone()));
            }
            let crosses = (sides[i] == Sign::Negative && sides[j] == Sign::Positive)
                || (sides[i] == Sign::Positive && sides[j] == Sign::Negative);
            if crosses {
                let t = (x - &ft[i]) / (&ft[j] - &ft[i]);
                poly.push((f[i].lerp(&f[j], &t), x.clone()));
            }
        }
        if poly.len() < 3 {
            continue;
        }
        let a = poly[0].0.sub(&o);
        for w in poly[1..].windows(2) {
            let (b, c) = (w[0].0.sub(&o), w[1].0.sub(&o));
            let det = a.dot(&b.cross(&c));
            if det.is_zero() {
                continue;
            }
            let tsum = x + &poly[0].1 + &w[0].1 + &w[1].1;
            m += &(&det * &tsum);
            s += &det;
        }
    }
    (
        volume_from_sums(&s),
        m * Rational::from_frac(1, 24).unwrap_or(Rational::ZERO),
    )
}
