//! The fatness `β` of a convex polygon (Definition 1 of the paper, after
//! De Berg et al.), certified.
//!
//! **Definition 1.** `U(P)` is the set of balls centred in `P` whose
//! boundary meets `P`; `P` is `β`-fat if `V(P ∩ B) ≥ β·V(B)` for all
//! `B ∈ U(P)`, and the fatness is the largest such `β`.
//!
//! # For convex `P` the fatness is exactly `A(P)/(π δ²)` (proof)
//!
//! Fix a centre `p ∈ P`. The circle `∂B(p, r)` meets `P` iff
//! `r ≤ R(p) = max_{q∈P} |q − p|` (`P` is connected and contains `p`). In
//! polar coordinates about `p`, with `ρ(θ)` the distance to `∂P` in
//! direction `θ` (convexity: `P` is star-shaped about `p`),
//! `V(P ∩ B(p, r)) / (π r²) = (1/2π) ∫ min(ρ(θ)/r, 1)² dθ`, which is
//! non-increasing in `r`. So the infimum over the balls centred at `p` is
//! at `r = R(p) ≤ δ`, and is `≥` its value at `r = δ`, where
//! `P ⊆ B(p, δ)` gives `A(P)/(π δ²)`. For `p` an endpoint of a diameter,
//! `R(p) = δ` and the value `A(P)/(π δ²)` is attained. Hence
//! `β(P) = A(P)/(π δ²)`, which this module encloses with a certified `π`
//! ([`convex_fatness`]); the lower end is the certified lower bound on the
//! fatness that Theorem 5 uses. (Also `β ≤ 1/4` for every bounded convex
//! set, by the isodiametric inequality `A ≤ π δ²/4`, as the paper states.)
//!
//! [`fatness_sample_check`] is an independent sanity check of the
//! definition on sampled balls: with a rational polygon `K ⊆ B(p, r)`
//! ([`inscribed_disk`]), `A(P ∩ K)·δ² ≥ A(P)·r²` proves
//! `V(P ∩ B) ≥ β·V(B)` for that ball exactly (π cancels).

use crate::exact::{RInterval, Rational, enclosure};
use crate::geom::{HalfPlane, QPoint, clip_ring};

use super::convex::ring_area;
use super::convex_body::{ConvexPolygon, recip_positive};
use super::steiner::inscribed_disk;

/// The fatness of a convex polygon.
#[derive(Clone, Debug, PartialEq)]
pub struct Fatness {
    /// `A(P)`.
    pub area: Rational,
    /// `δ²`.
    pub diameter2: Rational,
    /// `A/δ²` (exact); `β = (A/δ²)/π`.
    pub area_over_diameter2: Rational,
    /// Certified enclosure of `β = A/(π δ²)`.
    pub beta: RInterval,
}

/// `β(P) = A(P)/(π δ²)` enclosed at `bits` (see the [module docs](self)).
pub fn convex_fatness(poly: &ConvexPolygon, bits: u32) -> Fatness {
    let area = poly.area().clone();
    let diameter2 = poly.diameter2();
    let a_d2 = &area * &diameter2.recip().unwrap_or(Rational::ZERO);
    let inv_pi =
        recip_positive(&enclosure::pi(bits + 8)).unwrap_or(RInterval::point(Rational::ZERO));
    Fatness {
        area,
        diameter2,
        beta: inv_pi.scale(&a_d2),
        area_over_diameter2: a_d2,
    }
}

/// `P ∩ K` for convex rings (clipping `P` by every edge of `K`).
pub fn convex_intersection(p: &[QPoint], k: &[QPoint]) -> Vec<QPoint> {
    let mut ring = p.to_vec();
    for i in 0..k.len() {
        if ring.len() < 3 {
            break;
        }
        let hp = HalfPlane::left_of(&k[i], &k[(i + 1) % k.len()]);
        ring = clip_ring(&ring, &hp);
    }
    ring
}

/// Result of [`fatness_sample_check`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FatnessSamples {
    /// Balls for which `V(P ∩ B) ≥ β·V(B)` was proven exactly.
    pub proven: usize,
    /// Balls too close to equality for the `4m`-gon lower bound.
    pub undecided: usize,
}

/// Check Definition 1 with `β = A/(πδ²)` on sampled balls of `U(P)`:
/// centres at the vertices, edge midpoints and the centroid, radii
/// `j/4 · r₀(p)` (`j = 1…4`, `r₀(p) ≤ R(p)` a rational lower bound of the
/// largest admissible radius).
pub fn fatness_sample_check(poly: &ConvexPolygon, m: usize) -> FatnessSamples {
    let v = poly.vertices();
    let mut centres: Vec<QPoint> = v.to_vec();
    let half = Rational::pow2(-1);
    for i in 0..poly.len() {
        let (a, b) = poly.edge(i);
        centres.push((a + b).scale(&half));
    }
    centres.push(poly.centroid().clone());
    let d2 = poly.diameter2();
    let a = poly.area();
    let mut out = FatnessSamples {
        proven: 0,
        undecided: 0,
    };
    for p in &centres {
        let r2 = v
            .iter()
            .map(|q| (q - p).norm2())
            .fold(Rational::ZERO, |x, y| Rational::max(&x, &y));
        let r0 = enclosure::sqrt(&r2, 32)
            .map(|e| e.lo)
            .unwrap_or(Rational::ZERO);
        for j in 1..=4 {
            let r = &r0 * &Rational::from_frac(j, 4).unwrap_or(Rational::ONE);
            if r.is_zero() {
                continue;
            }
            let k = inscribed_disk(p, &r, m);
            let inside = ring_area(&convex_intersection(v, &k));
            if &inside * &d2 >= a * &r.square() {
                out.proven += 1;
            } else {
                out.undecided += 1;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convex_fatness_of_a_square_is_one_over_two_pi() {
        let pts: Vec<QPoint> = [(0, 0), (1, 0), (1, 1), (0, 1)]
            .iter()
            .map(|&(x, y)| QPoint::from_ints(x, y))
            .collect();
        let sq = ConvexPolygon::new(&pts, "sq").unwrap();
        let f = convex_fatness(&sq, 60);
        assert_eq!(f.area_over_diameter2, Rational::from_frac(1, 2).unwrap());
        let expect = 1.0 / (2.0 * std::f64::consts::PI);
        assert!(f.beta.lo.to_f64() <= expect && expect <= f.beta.hi.to_f64());
        let s = fatness_sample_check(&sq, 16);
        assert!(s.proven > 0);
    }
}
