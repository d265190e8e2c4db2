//! The `convex-polytope-3d` checker's own certified Steiner quantities of a
//! validated polytope (paper Lemma 3, `d = 3`): the coefficients of the
//! formula `V + Sε + Mε² + (4π/3)ε³` and, independently, the decomposition
//! of `P ⊕ B(ε)` into `P`, face prisms, edge wedges and vertex sectors.
//!
//! * `S = Σ_F |N_F|/2`, `N_F` the exact fan sum of cross products of the
//!   face (its squared length is rational, `√` enclosed).
//! * `M = ½ Σ_e ℓ_e θ_e`, `θ_e = atan2(|n_f × n_g|, ⟨n_f, n_g⟩)` from the two
//!   outward normals; `w = M/(2π)`.
//! * Wedges: `Σ_e ℓ_e (π − α_e) ε²/2` with the interior dihedral angle
//!   `α_e` between the in-face perpendiculars of the edge (not the normals).
//! * Sectors: `Σ_v Ω_v ε³/3`, `Ω_v = 2π − Σ β` (Girard: the normal cone's
//!   spherical polygon has angles `π − β_i`), `β` the face angles at `v`.
//!
//! Every enclosure is built from [`enclosure::sqrt`], [`enclosure::angle_of`]
//! and [`enclosure::pi`] with exact rational interval arithmetic.

use crate::exact::{RInterval, Rational, enclosure};

use super::convex_polytope_3d::Body;
use super::point3::{P3, cross, dot, sub};

/// The checker's enclosures.
pub(super) struct SteinerRecomputed {
    pub(super) surface: RInterval,
    pub(super) mean_curvature: RInterval,
    pub(super) mean_width: RInterval,
    pub(super) total_solid_angle: RInterval,
    /// Per `ε`: (formula, decomposition).
    pub(super) cases: Vec<(RInterval, RInterval)>,
}

fn sqrt(x: &Rational, bits: u32) -> Result<RInterval, String> {
    enclosure::sqrt(x, bits).ok_or_else(|| "square root of a negative number".to_string())
}

/// `atan2(|a × b|, ⟨a, b⟩) ∈ [0, π]`, enclosed (the angle is monotone in the
/// first argument for a fixed second one, so the hull of the two ends of
/// the `|a × b|` enclosure encloses it).
fn angle_between(a: &P3, b: &P3, bits: u32) -> Result<RInterval, String> {
    let x = dot(a, b);
    let c = cross(a, b);
    let y = sqrt(&dot(&c, &c), bits)?;
    let one = |yv: &Rational| {
        enclosure::angle_of(&x, yv, bits)
            .ok_or_else(|| "the angle of a zero vector (degenerate edge or face)".to_string())
    };
    Ok(one(&y.lo)?.hull(&one(&y.hi)?))
}

fn div_pos(a: &RInterval, b: &RInterval) -> RInterval {
    let c = [&a.lo / &b.lo, &a.lo / &b.hi, &a.hi / &b.lo, &a.hi / &b.hi];
    let lo = c.iter().min().cloned().unwrap_or(Rational::ZERO);
    let hi = c.iter().max().cloned().unwrap_or(Rational::ZERO);
    RInterval { lo, hi }
}

fn zero() -> RInterval {
    RInterval::point(Rational::ZERO)
}

fn frac(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

/// The Steiner coefficients and both evaluations at each `ε`, at `bits`.
pub(super) fn recompute_steiner(
    body: &Body,
    volume: &Rational,
    eps: &[Rational],
    bits: u32,
) -> Result<SteinerRecomputed, String> {
    let v = &body.vertices;
    let mut surface = zero();
    for f in &body.faces {
        let o = &v[f.cycle[0]];
        let mut n = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
        for w in f.cycle[1..].windows(2) {
            let c = cross(&sub(&v[w[0]], o), &sub(&v[w[1]], o));
            for k in 0..3 {
                n[k] += &c[k];
            }
        }
        surface = &surface + &sqrt(&dot(&n, &n), bits)?.scale(&frac(1, 2));
    }
    let pi = enclosure::pi(bits);
    let mut theta_sum = zero();
    let mut wedge_sum = zero();
    for &(a, b, f, g) in &body.edges {
        let d = sub(&v[b], &v[a]);
        let d2 = dot(&d, &d);
        let len = sqrt(&d2, bits)?;
        let theta = angle_between(&body.faces[f].normal, &body.faces[g].normal, bits)?;
        theta_sum = &theta_sum + &(&len * &theta);
        let perp = |fi: usize| -> Result<P3, String> {
            let w = body.faces[fi]
                .cycle
                .iter()
                .find(|&&i| i != a && i != b)
                .ok_or_else(|| "a face with two vertices".to_string())?;
            let c = sub(&v[*w], &v[a]);
            let t = dot(&c, &d) / &d2;
            Ok([
                &c[0] - &(&d[0] * &t),
                &c[1] - &(&d[1] * &t),
                &c[2] - &(&d[2] * &t),
            ])
        };
        let alpha = angle_between(&perp(f)?, &perp(g)?, bits)?;
        wedge_sum = &wedge_sum + &(&len * &(&pi - &alpha));
    }
    let mean_curvature = theta_sum.scale(&frac(1, 2));
    let mean_width = div_pos(&mean_curvature, &pi.scale(&Rational::from_int(2)));
    let mut beta = vec![zero(); v.len()];
    for f in &body.faces {
        let k = f.cycle.len();
        for t in 0..k {
            let (p, c, n) = (f.cycle[(t + k - 1) % k], f.cycle[t], f.cycle[(t + 1) % k]);
            let b = angle_between(&sub(&v[p], &v[c]), &sub(&v[n], &v[c]), bits)?;
            beta[c] = &beta[c] + &b;
        }
    }
    let two_pi = pi.scale(&Rational::from_int(2));
    let mut omega = zero();
    for s in &beta {
        omega = &omega + &(&two_pi - s);
    }
    let cases = eps
        .iter()
        .map(|e| {
            let e2 = e * e;
            let e3 = &e2 * e;
            let ball = pi.scale(&(frac(4, 3) * &e3));
            let formula =
                (&(&surface.scale(e) + &mean_curvature.scale(&e2)) + &ball).add_rational(volume);
            let decomposition = (&(&surface.scale(e) + &wedge_sum.scale(&(&e2 * &frac(1, 2))))
                + &omega.scale(&(&e3 * &frac(1, 3))))
                .add_rational(volume);
            (formula, decomposition)
        })
        .collect();
    Ok(SteinerRecomputed {
        surface,
        mean_curvature,
        mean_width,
        total_solid_angle: omega,
        cases,
    })
}
