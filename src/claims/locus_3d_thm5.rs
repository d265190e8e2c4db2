//! Theorem 5 with `d = 3` (diam `COM(P_I, P_E)` ≤ 3β⁻¹ε for convex β-fat
//! `P_I` and `P_I ⊆ P_E ⊆ P_I ⊕ B(ε)`), checked on exact instances with
//! every intermediate inequality of the printed proof evaluated.
//!
//! Per instance: `δ²` (exact), the exact `ε² = max_{v ∈ vert P_E} dist(v,
//! P_I)²` (the distance to a convex set is convex, so its maximum over `P_E`
//! is at a vertex), certified fatness bounds `β_lo ≤ β ≤ β_hi`
//! ([`fatness_bounds`]), the certified outer polytope of
//! [`com_locus_3d`] (its diameter bounds diam COM from above) and the witness
//! centroids (their diameter bounds it from below). The theorem is confirmed
//! on an instance when `diam(O) ≤ 3ε/β_hi` (`≤ 3ε/β` for the true fatness);
//! it would be refuted when `diam(I) > 3ε/β_lo`.
//!
//! The proof's steps only use `V(P_I) ≥ β·V(B(p_1, δ))`, which holds with
//! equality for `β_hi = V(P_I)/V(B(δ))`, so each step is evaluated with
//! `β_hi` (the strongest value for which the proof applies).

use serde_json::json;

use crate::exact::{RInterval, Rational, enclosure};
use crate::geom3::distance3::dist2_point_polytope;
use crate::geom3::fatness3::fatness_bounds;
use crate::geom3::steiner::{div_pos, sqrt_enc, steiner_coefficients, steiner_volume};
use crate::locus3d::com_locus_3d;

use super::locus_3d::{pairs, poly_json, q};
use super::registry::{ClaimContext, Evidence};

const BITS: u32 = 80;

/// `a ≤ b` certified for enclosures.
fn le(a: &RInterval, b: &RInterval) -> bool {
    a.hi <= b.lo
}

pub(crate) fn check_thm5_3d(ctx: &ClaimContext) -> Evidence {
    let pi = enclosure::pi(BITS);
    let mut rows = Vec::new();
    let mut confirmed = 0usize;
    let mut open = Vec::new();
    let mut tight = 0.0f64;
    for (name, pair) in pairs(ctx.seed, 3) {
        let (pin, pex) = (pair.inner(), pair.outer());
        let inst = || json!({"inner": poly_json(pin), "outer": poly_json(pex)});
        let fail = |step: &str| Evidence::Refuted {
            detail: format!("{name}: proof step fails: {step}"),
            instance: inst(),
        };
        let d2 = pin.diameter2();
        let delta = sqrt_enc(&d2, BITS);
        let c = pin.centroid();
        let eps2 = pex
            .vertices()
            .iter()
            .map(|v| dist2_point_polytope(v, pin))
            .max()
            .unwrap_or(Rational::ZERO);
        if eps2.is_zero() {
            continue;
        }
        let eps = sqrt_enc(&eps2, BITS);
        let fat = fatness_bounds(pin, BITS);
        let locus = match com_locus_3d(&pair, 14) {
            Ok(l) => l,
            Err(e) => {
                return Evidence::NotCheckable {
                    reason: format!("{name}: {e}"),
                };
            }
        };
        // Lemma 4: P_I ⊆ B(c, 3δ/4), exactly on squares.
        let far2 = pin
            .vertices()
            .iter()
            .map(|v| v.dist2(c))
            .max()
            .unwrap_or(Rational::ZERO);
        if far2 > &q(9, 16) * &d2 {
            return fail("P_I ⊆ B(c(P_I), 3δ/4)");
        }
        // P*[m] ⊆ B(c, 3δ/4 + ε): every vertex of P_E.
        let r34 = &delta.scale(&q(3, 4)) + &eps;
        let pe_far2 = pex
            .vertices()
            .iter()
            .map(|v| v.dist2(c))
            .max()
            .unwrap_or(Rational::ZERO);
        if !le(&sqrt_enc(&pe_far2, BITS), &r34) {
            return fail("P*[m] ⊆ B(3δ/4 + ε)");
        }
        // X_c(P*[m_j]) − X_c(P_I) ≤ 3δ/4 + ε along each unit direction.
        let mut disp_max = RInterval::point(Rational::ZERO);
        for f in &locus.facets {
            let nu = sqrt_enc(&f.dir.norm2(), BITS);
            let d = div_pos(
                &RInterval::point(&f.m_enclosure.hi - &f.dir.dot(c))
                    .hull(&RInterval::point(Rational::ZERO)),
                &nu,
            );
            if !le(&d, &r34) {
                return fail("X_c(P*[m]) ≤ 3δ/4 + ε");
            }
            if d.hi > disp_max.hi {
                disp_max = d;
            }
        }
        // Lemma 3 bound on the zone: V(P_E) − V(P_I) ≤ V(P_I ⊕ B(ε)) − V(P_I).
        let st = steiner_coefficients(pin, BITS);
        let grown = steiner_volume(&st, &eps.hi, BITS);
        if pex.volume() > &grown.lo {
            return fail("V(Q) ≤ V(P_I ⊕ B(ε)) − V(P_I)");
        }
        // a ≤ 9πδ²/4 and 2πw ≤ 2πδ.
        if !le(&st.surface, &pi.scale(&(q(9, 4) * &d2))) {
            return fail("a ≤ 9πδ²/4");
        }
        if !le(&st.mean_width, &delta) {
            return fail("w ≤ δ");
        }
        // V(P_I) ≥ β·(4/3)πδ³ (β_lo: certified; β_hi: equality by definition).
        let ball = &pi.scale(&q(4, 3)) * &delta.scale(&d2);
        if !le(
            &(&fat.lower * &ball),
            &RInterval::point(pin.volume().clone()),
        ) {
            return fail("V(P_I) ≥ β(4/3)πδ³");
        }
        let beta = &fat.upper;
        // Case split at ε = 3δ/44, decided exactly on squares.
        let t2 = &eps2 / &d2;
        let radius_bound = div_pos(&eps.scale(&q(3, 2)), beta);
        let case = if t2 >= q(9, 1936) {
            // 3δ/4 + ε ≤ 12ε ⇔ 9δ² ≤ 1936ε²; then β ≤ 1/8.
            if &d2 * &Rational::from_int(9) > &eps2 * &Rational::from_int(1936) || beta.hi > q(1, 8)
            {
                return fail("case ε ≥ 3δ/44: 3δ/4 + ε ≤ 12ε ≤ (3/2)β⁻¹ε");
            }
            "ε ≥ 3δ/44".to_string()
        } else {
            let t = div_pos(&eps, &delta);
            let t2i = &t * &t;
            let t3i = &t2i * &t;
            let poly =
                (&(&t.scale(&q(45, 16)) + &t2i.scale(&q(9, 4))) + &t3i).add_rational(&q(81, 64));
            if poly.hi >= q(3, 2) {
                return fail("81/64 + 45/16 t + 9/4 t² + t³ < 3/2 for t ≤ 3/44");
            }
            // The displayed bound (3δ/4 + ε)(9/4πδ²ε + 2πδε² + 4/3πε³)/(4/3βπδ³).
            let chain = &pi.scale(&(q(9, 4) * &d2)) * &eps;
            let chain = &chain
                + &(&(&pi.scale(&Rational::from_int(2)) * &delta)
                    * &RInterval::point(eps2.clone()));
            let chain = &chain + &(&pi.scale(&q(4, 3)) * &eps.scale(&eps2));
            let bound = div_pos(&(&r34 * &chain), &(&ball * beta));
            if !le(&disp_max, &bound) {
                return fail("X_c(P*[m]) ≤ (3δ/4 + ε)(9/4πδ²ε + 2πδε² + 4/3πε³)/((4/3)βπδ³)");
            }
            if !le(&bound, &radius_bound) {
                return fail("(displayed bound) < (3/2)β⁻¹ε");
            }
            format!("ε < 3δ/44, p(t) ≤ {:.4}", poly.hi.to_f64())
        };
        // COM ⊆ B(c(P_I), (3/2)β⁻¹ε): every vertex of the outer polytope.
        let out_far2 = locus
            .outer
            .vertices()
            .iter()
            .map(|v| v.dist2(c))
            .max()
            .unwrap_or(Rational::ZERO);
        let diam_hi = sqrt_enc(&locus.outer_diameter2(), BITS);
        let diam_lo = sqrt_enc(&locus.inner_diameter2(), BITS);
        let bound_hi_beta = div_pos(&eps.scale(&Rational::from_int(3)), beta);
        let bound_lo_beta = div_pos(&eps.scale(&Rational::from_int(3)), &fat.lower);
        if diam_lo.lo > bound_lo_beta.hi {
            return Evidence::Refuted {
                detail: format!(
                    "{name}: diam COM ≥ {:.6} > 3ε/β_lo ≥ 3ε/β = {:.6}",
                    diam_lo.lo.to_f64(),
                    bound_lo_beta.hi.to_f64()
                ),
                instance: inst(),
            };
        }
        let in_ball = le(&sqrt_enc(&out_far2, BITS), &radius_bound);
        if le(&diam_hi, &bound_hi_beta) && in_ball {
            confirmed += 1;
        } else {
            open.push(name.clone());
        }
        let ratio = diam_lo.mid().to_f64() / bound_hi_beta.mid().to_f64();
        tight = tight.max(ratio);
        rows.push(format!(
            "{name}: δ ≈ {:.4}, ε ≈ {:.4} (ε² = {}), β ∈ [{:.3e}, {:.3e}], diam COM ∈ [{:.4e}, {:.4e}] vs 3ε/β_hi ≈ {:.4e} (ratio ≥ {:.2e}); {case}",
            delta.mid().to_f64(),
            eps.mid().to_f64(),
            eps2,
            fat.lower.lo.to_f64(),
            fat.upper.hi.to_f64(),
            diam_lo.lo.to_f64(),
            diam_hi.hi.to_f64(),
            bound_hi_beta.mid().to_f64(),
            ratio
        ));
    }
    if !open.is_empty() {
        return Evidence::NotCheckable {
            reason: format!(
                "the certified outer diameter did not fall below 3ε/β_hi on {} (fatness is only bounded, not computed): {}",
                open.join(", "),
                rows.join("; ")
            ),
        };
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "{confirmed} exact pairs (P_E = hull of P_I with vertices pushed by grid offsets ≤ 1/8): ε exact (as ε²), β bounded by certified (ρ/δ)³ ≤ β ≤ V(P_I)/((4/3)πδ³), diam COM bounded above by the 14-facet certified outer polytope; diam COM ≤ 3ε/β_hi ≤ 3β⁻¹ε and COM ⊆ B(c(P_I), (3/2)β⁻¹ε) on each. Every proof step was evaluated: P_I ⊆ B(3δ/4) (exact), P*[m] ⊆ B(3δ/4 + ε), each X_c(P*[m_j]) ≤ 3δ/4 + ε, V(Q) ≤ V(P_I ⊕ B(ε)) − V(P_I) (Lemma 3), a ≤ 9πδ²/4, w ≤ δ, V(P_I) ≥ β(4/3)πδ³, the case split at 3δ/44 (exact on ε²/δ²), the displayed bound and 81/64 + 45/16t + 9/4t² + t³ < 3/2. Tightness: diam(inner)/(3ε/β_hi) ≤ {tight:.2e} — the bound is loose by orders of magnitude on these fat instances. Misprint: the proof writes V(B(p_1, δ)) = 4βπδ³; it is (4/3)βπδ³ (the next display uses 4/3, so the result is unaffected). {}",
            rows.join("; ")
        ),
    }
}
