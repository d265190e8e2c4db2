//! Lemma 3 (the Steiner formula) in 2D, checked per instance with certified
//! bounds against two computations of `A(P ⊕ B(ε))` that do not use it.
//!
//! **Lemma 3 (d = 2).** For a convex `P`, `A(P ⊕ B(ε)) = A(P) + p·ε + π·ε²`
//! with `p` the perimeter.
//!
//! For a convex polygon `P` with rational vertices and rational `ε > 0`:
//!
//! * **Formula** `F = A + L·ε + π·ε²`: `A` exact, `L = Σ |e_i|` a sum of
//!   certified square roots, `π` certified.
//! * **Decomposition** `D`: the nearest-point map onto `P` splits
//!   `(P ⊕ B(ε)) − P` into one rectangle `e_i × [0, ε]` per edge (points whose
//!   nearest point is inside edge `e_i`, swept along its outward normal) and
//!   one circular sector per vertex `v_i` (nearest point `v_i`: the sector of
//!   radius `ε` between the outward normals of the two edges at `v_i`, whose
//!   angle is the exterior angle `θ_i`). These pieces have disjoint
//!   interiors and cover the offset, so
//!   `A(P ⊕ B(ε)) = A + Σ |e_i|·ε + Σ θ_i·ε²/2`. Each `θ_i` is enclosed from
//!   the exact edge vectors `d_{i−1}, d_i` as the angle of the vector
//!   `(⟨d_{i−1}, d_i⟩, d_{i−1} × d_i)` (a certified `atan`), **not** from
//!   `Σ θ_i = 2π`; the agreement of `D` with `F` is the check of that
//!   identity.
//! * **Exact bracket** `[A_in, A_out]` with no `π` at all: `K_in ⊆ B(ε) ⊆
//!   K_out` for the rational polygon `K_in` with vertices `ε·q_j` on the
//!   circle (`q_j = ((1−t²)/(1+t²), 2t/(1+t²))`, `t = j/M`, rotated through
//!   the four quadrants) and `K_out` the polygon of tangent lines at the
//!   same points (consecutive tangents meet at `ε(q_j + q_{j+1})/(1 +
//!   ⟨q_j, q_{j+1}⟩)`, rational). Then `P ⊕ K_in ⊆ P ⊕ B(ε) ⊆ P ⊕ K_out`,
//!   and both Minkowski sums are exact convex polygons (hull of vertex
//!   sums), so `A_in ≤ A(P ⊕ B(ε)) ≤ A_out` exactly.
//!
//! The lemma is confirmed on an instance when the enclosure of `F` lies in
//! `[A_in, A_out]` and meets the enclosure of `D`.

use crate::exact::{RInterval, Rational, enclosure};
use crate::geom::{QPoint, convex_hull};

use super::convex::ring_area;
use super::convex_body::{ConvexPolygon, Section4Error};

/// The rational points `q_j` on the unit circle, counter-clockwise, `4·m`
/// of them (`m ≥ 1` per quadrant, angles `2·atan(j/m)` in the first
/// quadrant, rotated by quarter turns).
pub fn unit_circle_points(m: usize) -> Vec<QPoint> {
    let m = m.max(1);
    let mut first = Vec::with_capacity(m);
    for j in 0..m {
        let t = Rational::from_frac(j as i64, m as i64).unwrap_or(Rational::ZERO);
        let t2 = t.square();
        let den = &Rational::ONE + &t2;
        let inv = den.recip().unwrap_or(Rational::ONE);
        let x = (&Rational::ONE - &t2) * &inv;
        let y = Rational::from_int(2) * &t * &inv;
        first.push(QPoint::new(x, y));
    }
    let mut out = Vec::with_capacity(4 * m);
    let mut quad = first;
    for _ in 0..4 {
        out.extend(quad.iter().cloned());
        quad = quad.iter().map(|p| p.perp()).collect();
    }
    out
}

/// A rational polygon inside `B(c, r)` with its vertices on the circle
/// (`4·m` vertices, counter-clockwise).
pub fn inscribed_disk(c: &QPoint, r: &Rational, m: usize) -> Vec<QPoint> {
    unit_circle_points(m)
        .iter()
        .map(|q| c + &q.scale(r))
        .collect()
}

/// A rational polygon containing `B(c, r)`, its edges tangent to the circle
/// at the vertices of [`inscribed_disk`] (`4·m` vertices).
pub fn circumscribed_disk(c: &QPoint, r: &Rational, m: usize) -> Vec<QPoint> {
    let q = unit_circle_points(m);
    let n = q.len();
    (0..n)
        .map(|j| {
            let (a, b) = (&q[j], &q[(j + 1) % n]);
            let s = (&Rational::ONE + &a.dot(b))
                .recip()
                .unwrap_or(Rational::ONE);
            c + &(a + b).scale(&(&s * r))
        })
        .collect()
}

/// The Minkowski sum of two convex polygons, exactly (hull of the vertex
/// sums).
pub fn minkowski_sum(a: &[QPoint], b: &[QPoint]) -> Vec<QPoint> {
    let mut sums = Vec::with_capacity(a.len() * b.len());
    for p in a {
        for q in b {
            sums.push(p + q);
        }
    }
    convex_hull(&sums)
}

/// The per-instance evidence of Lemma 3 (see the [module docs](self)).
#[derive(Clone, Debug)]
pub struct SteinerCheck {
    /// `ε`.
    pub eps: Rational,
    /// `A(P)`, exact.
    pub area: Rational,
    /// Enclosure of the perimeter `p`.
    pub perimeter: RInterval,
    /// Enclosure of `A + p·ε + π·ε²`.
    pub formula: RInterval,
    /// Enclosure of the decomposition `A + Σ|e_i|ε + Σθ_iε²/2`.
    pub decomposition: RInterval,
    /// Enclosure of `Σ θ_i` (the exterior angles).
    pub turning: RInterval,
    /// `A(P ⊕ K_in)`, exact, a lower bound of `A(P ⊕ B(ε))`.
    pub lower: Rational,
    /// `A(P ⊕ K_out)`, exact, an upper bound.
    pub upper: Rational,
}

impl SteinerCheck {
    /// `true` when the formula's enclosure is inside the exact bracket and
    /// meets the decomposition's enclosure.
    pub fn holds(&self) -> bool {
        self.lower <= self.formula.lo
            && self.formula.hi <= self.upper
            && self.formula.intersect(&self.decomposition).is_some()
    }
}

/// Check Lemma 3 on `poly` for `ε > 0` at `bits` of precision, with a
/// `4·m`-gon bracket of the disk.
pub fn steiner_check(
    poly: &ConvexPolygon,
    eps: &Rational,
    bits: u32,
    m: usize,
) -> Result<SteinerCheck, Section4Error> {
    if eps.sign() != crate::exact::Sign::Positive {
        return Err(Section4Error::Parameter {
            name: "ε",
            value: eps.to_exact_string(),
            need: "ε > 0",
        });
    }
    let n = poly.len();
    let w = bits + 16;
    let perimeter = poly.perimeter(w);
    let pi = enclosure::pi(w);
    let area = poly.area().clone();
    let e2 = eps.square();
    let formula = (&perimeter.scale(eps) + &pi.scale(&e2)).add_rational(&area);
    let v = poly.vertices();
    let mut turning = RInterval::point(Rational::ZERO);
    for i in 0..n {
        let d_prev = &v[i] - &v[(i + n - 1) % n];
        let d_next = &v[(i + 1) % n] - &v[i];
        let theta = enclosure::angle_of(&d_prev.dot(&d_next), &d_prev.cross(&d_next), w)
            .ok_or_else(|| Section4Error::Internal("zero edge vector".into()))?;
        turning = &turning + &theta;
    }
    let half = Rational::pow2(-1);
    let decomposition =
        (&perimeter.scale(eps) + &turning.scale(&(&e2 * &half))).add_rational(&area);
    let origin = QPoint::from_ints(0, 0);
    let lower = ring_area(&minkowski_sum(v, &inscribed_disk(&origin, eps, m)));
    let upper = ring_area(&minkowski_sum(v, &circumscribed_disk(&origin, eps, m)));
    Ok(SteinerCheck {
        eps: eps.clone(),
        area,
        perimeter,
        formula,
        decomposition,
        turning,
        lower,
        upper,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(x: i64, y: i64) -> QPoint {
        QPoint::from_ints(x, y)
    }

    #[test]
    fn circle_points_are_on_the_circle_and_bracket_the_disk() {
        let pts = unit_circle_points(8);
        assert_eq!(pts.len(), 32);
        assert!(pts.iter().all(|p| p.norm2() == Rational::ONE));
        let c = q(0, 0);
        let r = Rational::from_int(3);
        let a_in = ring_area(&inscribed_disk(&c, &r, 8));
        let a_out = ring_area(&circumscribed_disk(&c, &r, 8));
        let pi9 = enclosure::pi(60).scale(&Rational::from_int(9));
        assert!(a_in < pi9.lo && pi9.hi < a_out);
    }

    #[test]
    fn lemma_3_square_steiner_formula_exact_bracket() {
        let sq = ConvexPolygon::new(&[q(0, 0), q(2, 0), q(2, 2), q(0, 2)], "sq").unwrap();
        let c = steiner_check(&sq, &Rational::from_frac(1, 3).unwrap(), 80, 16).unwrap();
        assert!(c.holds(), "{c:?}");
        assert_eq!(c.perimeter, RInterval::point(Rational::from_int(8)));
        let two_pi = enclosure::pi(60).scale(&Rational::from_int(2));
        assert!(c.turning.intersect(&two_pi).is_some());
    }
}
