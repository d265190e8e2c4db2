//! The Steiner formula for a convex polytope in ℝ³ (paper Lemma 3, `d = 3`):
//!
//! ```text
//! V(P ⊕ B(ε)) = V + S·ε + M·ε² + (4π/3)·ε³,
//! ```
//!
//! with `S` the surface area and `M` the integral of mean curvature, for a
//! polytope `M = ½ Σ_edges ℓ_e·θ_e` (`θ_e` the exterior dihedral angle, the
//! angle between the outward normals of the two faces at `e`). The paper
//! writes the quadratic coefficient as `2π·w` with `w` the mean width; for a
//! convex body `w = M/(2π)` (Minkowski), so the two agree.
//!
//! Here `S` and `M` are certified rational enclosures: face areas
//! `|N_f|/2` with `N_f` the exact fan sum of cross products (`√` enclosed),
//! `θ_e = atan2(|n_f × n_g|, ⟨n_f, n_g⟩)` enclosed from the exact normals.
//! The independent decomposition of the parallel body is in
//! [`super::parallel_body`].

use crate::exact::{RInterval, Rational, enclosure};

use super::polytope::ConvexPolytope;

/// Certified enclosures of the quermass coefficients of a polytope.
#[derive(Clone, Debug, PartialEq)]
pub struct SteinerCoefficients {
    /// Volume (exact).
    pub volume: Rational,
    /// Surface area `S`.
    pub surface: RInterval,
    /// Integral of mean curvature `M = ½ Σ ℓ_e θ_e` (`= 2π·w`).
    pub mean_curvature: RInterval,
    /// Mean width `w = M/(2π)`.
    pub mean_width: RInterval,
}

/// `√x` enclosure (`x ≥ 0`), or `[0, 0]` on a negative input (never for the
/// squared lengths used here).
pub(crate) fn sqrt_enc(x: &Rational, bits: u32) -> RInterval {
    enclosure::sqrt(x, bits).unwrap_or_else(|| RInterval::point(Rational::ZERO))
}

/// An enclosure of `atan2(y, x) ∈ [0, π]` for `y ∈ [ylo, yhi]`, `ylo ≥ 0`:
/// the angle is monotone in `y` for fixed `x`, so the hull of the two ends
/// encloses it.
pub(crate) fn angle_enc(x: &Rational, y: &RInterval, bits: u32) -> RInterval {
    let one = |yv: &Rational| {
        enclosure::angle_of(x, yv, bits).unwrap_or_else(|| RInterval::point(Rational::ZERO))
    };
    one(&y.lo).hull(&one(&y.hi))
}

/// Interval quotient `a / b` for `b > 0` (both ends positive).
pub(crate) fn div_pos(a: &RInterval, b: &RInterval) -> RInterval {
    let r = |x: &Rational, y: &Rational| x / y;
    let c = [
        r(&a.lo, &b.lo),
        r(&a.lo, &b.hi),
        r(&a.hi, &b.lo),
        r(&a.hi, &b.hi),
    ];
    let lo = c.iter().min().cloned().unwrap_or(Rational::ZERO);
    let hi = c.iter().max().cloned().unwrap_or(Rational::ZERO);
    RInterval { lo, hi }
}

/// The Steiner coefficients of `P`, enclosed at about `2^-bits` per term.
pub fn steiner_coefficients(p: &ConvexPolytope, bits: u32) -> SteinerCoefficients {
    let v = p.vertices();
    let mut surface = RInterval::point(Rational::ZERO);
    for f in p.faces() {
        let o = &v[f.vertices[0]];
        let mut n = super::QPoint3::zero();
        for w in f.vertices[1..].windows(2) {
            n = n.add(&v[w[0]].sub(o).cross(&v[w[1]].sub(o)));
        }
        let a =
            sqrt_enc(&n.norm2(), bits).scale(&Rational::from_frac(1, 2).unwrap_or(Rational::ZERO));
        surface = &surface + &a;
    }
    let mut m = RInterval::point(Rational::ZERO);
    for (a, b, f, g) in p.edges() {
        let (nf, ng) = (&p.faces()[f].normal, &p.faces()[g].normal);
        let theta = angle_enc(&nf.dot(ng), &sqrt_enc(&nf.cross(ng).norm2(), bits), bits);
        let len = sqrt_enc(&v[a].dist2(&v[b]), bits);
        m = &m + &(&len * &theta);
    }
    let mean_curvature = m.scale(&Rational::from_frac(1, 2).unwrap_or(Rational::ZERO));
    let two_pi = enclosure::pi(bits).scale(&Rational::from_int(2));
    let mean_width = div_pos(&mean_curvature, &two_pi);
    SteinerCoefficients {
        volume: p.volume().clone(),
        surface,
        mean_curvature,
        mean_width,
    }
}

/// `V + S ε + M ε² + (4π/3) ε³` (`ε ≥ 0`), enclosed.
pub fn steiner_volume(c: &SteinerCoefficients, eps: &Rational, bits: u32) -> RInterval {
    let e2 = eps * eps;
    let e3 = &e2 * eps;
    let ball =
        enclosure::pi(bits).scale(&(Rational::from_frac(4, 3).unwrap_or(Rational::ZERO) * e3));
    let s = &c.surface.scale(eps) + &c.mean_curvature.scale(&e2);
    (&s + &ball).add_rational(&c.volume)
}
