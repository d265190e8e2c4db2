//! Certified bounds on the fatness of a convex polytope (De Berg et al.,
//! paper Definition 1): `β(P) = inf V(P ∩ B)/V(B)` over balls `B` centred in
//! `P` whose boundary meets `P`.
//!
//! * **Upper bound** `β ≤ V(P)/((4/3)π δ³)`: the ball of radius `δ` (the
//!   diameter) centred at one end of a diametral pair has the other end on
//!   its boundary and contains `P`.
//! * **Lower bound** `β ≥ (ρ/δ)³` for any ball `B(q, ρ) ⊆ P`: for a ball
//!   `B(c′, r)` of `U(P)`, let `D = |c′ − q| + ρ ≤ δ` and
//!   `t = min(1, r/D)`; the homothety about `c′` with ratio `t` maps
//!   `B(q, ρ)` into `P ∩ B(c′, r)` (convexity), so
//!   `V(P ∩ B)/V(B) ≥ t³ρ³/r³ ≥ ρ³/max(D, r)³ ≥ (ρ/δ)³` (`r ≤ δ` because
//!   `∂B` meets `P`). Here `q` is the centroid and `ρ` its distance to the
//!   nearest face plane (exact as a square).

use crate::exact::{RInterval, Rational, enclosure};

use super::polytope::ConvexPolytope;
use super::steiner::{div_pos, sqrt_enc};

/// Certified fatness bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct FatnessBounds {
    /// `δ²`, exact.
    pub diameter2: Rational,
    /// `ρ²` of the inscribed ball about the centroid, exact.
    pub inradius2: Rational,
    /// Enclosure of the lower bound `(ρ/δ)³`.
    pub lower: RInterval,
    /// Enclosure of the upper bound `V/((4/3)π δ³)`.
    pub upper: RInterval,
}

/// The bounds for `p`.
pub fn fatness_bounds(p: &ConvexPolytope, bits: u32) -> FatnessBounds {
    let diameter2 = p.diameter2();
    let c = p.centroid();
    let inradius2 = p
        .faces()
        .iter()
        .map(|f| {
            let s = &f.offset - &f.normal.dot(c);
            &s * &s / f.normal.norm2()
        })
        .min()
        .unwrap_or(Rational::ZERO);
    let r = &inradius2 / &diameter2;
    let lower = sqrt_enc(&r, bits).scale(&r);
    let delta = sqrt_enc(&diameter2, bits);
    let delta3 = delta.scale(&diameter2);
    let ball =
        &enclosure::pi(bits).scale(&Rational::from_frac(4, 3).unwrap_or(Rational::ZERO)) * &delta3;
    let upper = div_pos(&RInterval::point(p.volume().clone()), &ball);
    FatnessBounds {
        diameter2,
        inradius2,
        lower,
        upper,
    }
}
