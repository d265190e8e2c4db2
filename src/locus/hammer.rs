//! Lemma 4 in 2D (Hammer's centroid theorem) for convex polygons, exact.
//!
//! **Lemma 4.** For a convex `P ⊂ ℝ²` with diameter `δ`, no point of `P` is
//! farther than `2δ/3` from the centre of mass `c`; the proof uses Hammer's
//! result that `c` divides every chord through it in a ratio `≤ 2/3` (the
//! longer part is at most `2/3` of the chord).
//!
//! # Where the maximal chord ratio is attained (proof)
//!
//! Let `ρ(θ)` be the distance from `c` (an interior point) to `∂P` in
//! direction `u(θ) = (cos θ, sin θ)`; the chord in direction `θ` has parts
//! `ρ(θ)` and `ρ(θ+π)`, and its ratio is `g(max(f, 1/f))` with
//! `f(θ) = ρ(θ)/ρ(θ+π)` and `g(x) = x/(1+x)` increasing; as
//! `f(θ+π) = 1/f(θ)`, the largest chord ratio is `g(max_θ f(θ))`. On an
//! open interval of directions on which the ray `c + t·u` leaves `P` through
//! the interior of one edge `e₁` (outward normal `n₁`, `⟨n₁, p − c⟩ = h₁ > 0`
//! on its line) and the opposite ray through the interior of one edge `e₂`,
//! `ρ(θ) = h₁/⟨n₁, u⟩` and `ρ(θ+π) = h₂/⟨−n₂, u⟩`, so
//! `f(θ) = (h₁/h₂)·⟨a, u⟩/⟨b, u⟩` with `a = −n₂`, `b = n₁`. Differentiating,
//! with `u′ = u⊥`:
//!
//! ```text
//! d/dθ ⟨a,u⟩/⟨b,u⟩ = (⟨a,u⊥⟩⟨b,u⟩ − ⟨a,u⟩⟨b,u⊥⟩) / ⟨b,u⟩² = (a₂b₁ − a₁b₂) / ⟨b,u⟩²,
//! ```
//!
//! whose sign is constant on the interval. So `f` is monotone between
//! consecutive *events* — directions in which one of the two rays passes
//! through a vertex — and, being continuous on the circle (`ρ` is
//! continuous for a convex body around an interior point), attains its
//! maximum at an event. **The maximal chord ratio is attained on a chord
//! through `c` with an endpoint at a vertex of `P`.** For a vertex `v`, the
//! chord is `v, c, w` with `w = c − s·(v − c)` on `∂P`, `s > 0` rational
//! (rational vertices), and its ratio is `max(1, s)/(1 + s)`, **rational**.
//! So the maximal chord ratio is the exact rational
//! `max_v max(1, s_v)/(1 + s_v)` ([`max_chord_ratio`]), computed by
//! segment intersection; [`chord_ratio_in_direction`] is an independent
//! brute force (ray exits by half-plane constraints) for any rational
//! direction.
//!
//! **Who attains 2/3.** For a triangle, the chord through `c` and a vertex
//! is a median, which `c` divides 2 : 1 — ratio exactly `2/3`. The equality
//! case of the Minkowski–Radon inequality (cones; in the plane, triangles)
//! says no other convex body attains it; the claims check it on instances.
//!
//! **Distance.** `|p − c|` is convex in `p`, so its maximum over `P` is at a
//! vertex; `max_v |v − c|² ≤ (4/9)·δ²` is an exact rational comparison. It
//! is never attained (a median is shorter than the longest side), but
//! approached by thin isosceles triangles.

use crate::exact::{Rational, Sign};
use crate::geom::QPoint;

use super::convex_body::ConvexPolygon;

/// The exact maximal chord ratio and where it is attained.
#[derive(Clone, Debug, PartialEq)]
pub struct ChordRatio {
    /// `max(long part)/(chord length)` over all chords through `c`.
    pub ratio: Rational,
    /// The vertex whose chord attains it.
    pub vertex: usize,
    /// The other endpoint of that chord.
    pub other_end: QPoint,
    /// `s` with `other_end = c − s·(v − c)`.
    pub s: Rational,
}

/// `max(1, s)/(1 + s)`.
fn ratio_of(s: &Rational) -> Rational {
    let long = Rational::max(&Rational::ONE, s);
    let total = &Rational::ONE + s;
    &long * &total.recip().unwrap_or(Rational::ONE)
}

/// The exact maximal chord ratio of `poly` through its centroid, from the
/// vertex chords (see the [module docs](self) for why that suffices).
pub fn max_chord_ratio(poly: &ConvexPolygon) -> ChordRatio {
    let c = poly.centroid();
    let v = poly.vertices();
    let n = v.len();
    let mut best: Option<ChordRatio> = None;
    for (i, vi) in v.iter().enumerate() {
        let d = vi - c;
        // The opposite end: the edge [a, b] met by the line c + t·d at some
        // t < 0: w = a + λ(b − a), cross(d, w − c) = 0, λ ∈ [0, 1].
        let mut s_best: Option<Rational> = None;
        for j in 0..n {
            let (a, b) = (&v[j], &v[(j + 1) % n]);
            let e = b - a;
            let den = d.cross(&e);
            if den.is_zero() {
                continue;
            }
            let lambda = d.cross(&(c - a)) * den.recip().unwrap_or(Rational::ZERO);
            if lambda < Rational::ZERO || lambda > Rational::ONE {
                continue;
            }
            let w = a + &e.scale(&lambda);
            let t = (&w - c).dot(&d) * d.norm2().recip().unwrap_or(Rational::ZERO);
            if t.sign() == Sign::Negative {
                let s = -t;
                if s_best.as_ref().is_none_or(|x| &s < x) {
                    s_best = Some(s);
                }
            }
        }
        let Some(s) = s_best else { continue };
        let r = ratio_of(&s);
        if best.as_ref().is_none_or(|b| r > b.ratio) {
            best = Some(ChordRatio {
                ratio: r,
                vertex: i,
                other_end: c - &d.scale(&s),
                s,
            });
        }
    }
    best.unwrap_or(ChordRatio {
        ratio: Rational::ZERO,
        vertex: 0,
        other_end: c.clone(),
        s: Rational::ZERO,
    })
}

/// Exit parameter `t > 0` of the ray `c + t·u` from the convex polygon,
/// by the half-plane constraints of the edges (brute force).
fn exit_parameter(poly: &ConvexPolygon, u: &QPoint) -> Option<Rational> {
    let c = poly.centroid();
    let mut best: Option<Rational> = None;
    for i in 0..poly.len() {
        let (a, b) = poly.edge(i);
        let e = b - a;
        let normal = QPoint::new(e.y.clone(), -e.x.clone());
        let nu = normal.dot(u);
        if nu.sign() != Sign::Positive {
            continue;
        }
        let t = normal.dot(&(a - c)) * nu.recip()?;
        if best.as_ref().is_none_or(|x| &t < x) {
            best = Some(t);
        }
    }
    best
}

/// The ratio in which `c` divides the chord in direction `u` (any nonzero
/// rational vector), by brute force; `None` for `u = 0`.
pub fn chord_ratio_in_direction(poly: &ConvexPolygon, u: &QPoint) -> Option<Rational> {
    if u.norm2().is_zero() {
        return None;
    }
    let fwd = exit_parameter(poly, u)?;
    let back = exit_parameter(poly, &QPoint::new(-u.x.clone(), -u.y.clone()))?;
    let total = &fwd + &back;
    Some(Rational::max(&fwd, &back) * total.recip()?)
}

/// The brute-force maximum over all integer directions `(i, j)` with
/// `|i|, |j| ≤ k`, with the direction attaining it.
pub fn brute_force_max_ratio(poly: &ConvexPolygon, k: i64) -> (Rational, QPoint) {
    let mut best = (Rational::ZERO, QPoint::from_ints(1, 0));
    for i in -k..=k {
        for j in -k..=k {
            let u = QPoint::from_ints(i, j);
            if let Some(r) = chord_ratio_in_direction(poly, &u)
                && r > best.0
            {
                best = (r, u);
            }
        }
    }
    best
}

/// Lemma 4's distance statement for one polygon, exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct HammerDistance {
    /// `max_v |v − c|²`.
    pub max_dist2: Rational,
    /// `δ²`.
    pub diameter2: Rational,
    /// `max_v |v − c|² / δ²` (the bound says `≤ 4/9`).
    pub ratio2: Rational,
}

impl HammerDistance {
    /// `max |v − c| ≤ 2δ/3`, exactly.
    pub fn holds(&self) -> bool {
        self.ratio2 <= Rational::from_frac(4, 9).unwrap_or(Rational::ZERO)
    }
}

/// The exact data of Lemma 4's distance bound for `poly`.
pub fn hammer_distance(poly: &ConvexPolygon) -> HammerDistance {
    let c = poly.centroid();
    let max_dist2 = poly
        .vertices()
        .iter()
        .map(|v| (v - c).norm2())
        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b));
    let diameter2 = poly.diameter2();
    let ratio2 = &max_dist2 * &diameter2.recip().unwrap_or(Rational::ZERO);
    HammerDistance {
        max_dist2,
        diameter2,
        ratio2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(x: i64, y: i64) -> QPoint {
        QPoint::from_ints(x, y)
    }

    #[test]
    fn lemma_4_triangle_has_ratio_two_thirds() {
        let t = ConvexPolygon::new(&[q(0, 0), q(7, 1), q(2, 5)], "t").unwrap();
        let r = max_chord_ratio(&t);
        assert_eq!(r.ratio, Rational::from_frac(2, 3).unwrap());
        let (b, _) = brute_force_max_ratio(&t, 6);
        assert!(b <= r.ratio);
    }

    #[test]
    fn lemma_4_square_has_ratio_one_half_and_vertex_chord_agrees_with_brute_force() {
        let s = ConvexPolygon::new(&[q(0, 0), q(2, 0), q(2, 2), q(0, 2)], "s").unwrap();
        let r = max_chord_ratio(&s);
        assert_eq!(r.ratio, Rational::from_frac(1, 2).unwrap());
        let p = ConvexPolygon::new(&[q(0, 0), q(6, 0), q(5, 3), q(1, 4)], "p").unwrap();
        let r = max_chord_ratio(&p);
        let dir = &p.vertices()[r.vertex] - p.centroid();
        assert_eq!(chord_ratio_in_direction(&p, &dir), Some(r.ratio.clone()));
        assert!(brute_force_max_ratio(&p, 8).0 <= r.ratio);
        assert!(r.ratio < Rational::from_frac(2, 3).unwrap());
        assert!(hammer_distance(&p).holds());
    }
}
