//! Checks of §4.1 (thin convex box, Fig. 4a) and §4.2 (fat non-convex comb,
//! Fig. 4b) of the centre-of-mass locus paper, over the stated parameter
//! ranges: rational grids plus points next to the range ends, every asserted
//! quantity measured exactly on the polygons, and the exact boundary of the
//! parameter range where an asserted inequality holds.

use std::sync::OnceLock;

use serde_json::json;

use crate::exact::{Rational, Sign};
use crate::locus::comb::{
    Comb, CombFacts, comb_facts, comb_fatness_samples, comb_offset_cover, comb_volume_boundary,
};
use crate::locus::parametric::algebraic_string;
use crate::locus::thin_box::{ThinBox, ThinBoxFacts, thin_box_boundaries, thin_box_facts};

use super::locus_section4::{not_checkable, q};
use super::registry::{ClaimContext, Evidence};

// ------------------------------------------------------------ §4.1 thin box

/// `L/ε` ratios swept ("`L ≫ ε`"; the range end `L → ε⁺` included).
fn box_ratios() -> Vec<Rational> {
    vec![
        &Rational::ONE + &Rational::pow2(-10),
        q(3, 2),
        q(2, 1),
        q(5, 1),
        q(10, 1),
        q(100, 1),
        q(1000, 1),
    ]
}

/// `λ/λ_max` fractions swept (both open range ends approached).
fn lambda_fractions() -> Vec<Rational> {
    let mut f = vec![Rational::pow2(-20)];
    f.extend((1..8).map(|j| q(j, 8)));
    f.push(&Rational::ONE - &Rational::pow2(-20));
    f
}

type BoxRow = (ThinBox, ThinBoxFacts);

fn box_sweep() -> &'static Result<Vec<BoxRow>, String> {
    static CACHE: OnceLock<Result<Vec<BoxRow>, String>> = OnceLock::new();
    CACHE.get_or_init(|| {
        let mut out = Vec::new();
        for eps in [Rational::ONE, q(1, 10)] {
            for r in box_ratios() {
                let l = &r * &eps;
                let max = ThinBox::lambda_max(&l, &eps).ok_or("L = ε")?;
                for f in lambda_fractions() {
                    let b = ThinBox::new(l.clone(), eps.clone(), &max * &f)
                        .map_err(|e| e.to_string())?;
                    let facts = thin_box_facts(&b).map_err(|e| e.to_string())?;
                    out.push((b, facts));
                }
            }
        }
        Ok(out)
    })
}

fn sweep_text(n: usize) -> String {
    format!(
        "{n} instances: ε ∈ {{1, 1/10}}, L/ε ∈ {{1 + 2^-10, 3/2, 2, 5, 10, 100, 1000}}, λ/λ_max ∈ {{2^-20, 1/8, …, 7/8, 1 − 2^-20}} with λ_max = 2ε²/(L − ε)"
    )
}

pub(crate) fn check_box_offset(_ctx: &ClaimContext) -> Evidence {
    let rows = match box_sweep() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    for (b, f) in rows {
        if f.eps_pair2 > b.eps.square() {
            return Evidence::Refuted {
                detail: format!(
                    "max distance² from P_E to P_I is {} > ε²",
                    f.eps_pair2.to_exact_string()
                ),
                instance: b.to_json(),
            };
        }
        if f.eps_pair2 != &b.eps.square() * &q(1, 2) {
            return not_checkable("unexpected offset distance (expected ε²/2 at the corners)");
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{}: P_I convex, so max over P_E of d(·, P_I) is at a vertex of P_E; it is exactly ε/√2 (squared: ε²/2 ≤ ε², at the corners) on every instance",
            sweep_text(rows.len())
        ),
    }
}

pub(crate) fn check_box_quantities(_ctx: &ClaimContext) -> Evidence {
    let rows = match box_sweep() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let half = Rational::pow2(-1);
    for (b, f) in rows {
        let v_q = &(&b.eps * &(&b.eps + &b.lambda)) * &half;
        let xc_q = &(&b.l * &half) + &(&b.eps * &q(1, 4));
        let checks = [
            ("V(P_I) = λL", f.v_inner == &b.lambda * &b.l),
            ("X_c(P_I) = 0", f.c_inner.x.is_zero()),
            ("V(Q⁺[L/2]) = ε(ε+λ)/2", f.v_q == v_q),
            ("X_c(Q⁺[L/2]) = L/2 + ε/4", f.xc_q == xc_q),
            ("X_c(Q⁺[L/2]) > L/2", f.xc_q > &b.l * &half),
            (
                "X_c(P*[L/2]) by clipping = by the minmax polynomials",
                f.xc_pstar == f.xc_pstar_poly,
            ),
        ];
        if let Some((what, _)) = checks.iter().find(|(_, ok)| !ok) {
            return Evidence::Refuted {
                detail: format!(
                    "{what} fails: measured V(P_I) = {}, V(Q⁺) = {}, X_c(Q⁺) = {}",
                    f.v_inner.to_exact_string(),
                    f.v_q.to_exact_string(),
                    f.xc_q.to_exact_string()
                ),
                instance: b.to_json(),
            };
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{}: V(P_I), X_c(P_I), V(Q⁺[L/2]) and X_c(Q⁺[L/2]) measured on the exact polygons (clipping at x = L/2, shoelace) equal λL, 0, ε(ε+λ)/2 and L/2 + ε/4 > L/2 exactly; X_c(P*[L/2]) by clipping equals the locus module's piecewise-polynomial value",
            sweep_text(rows.len())
        ),
    }
}

/// The refuted-instance JSON with the measured numbers.
fn box_instance(b: &ThinBox, f: &ThinBoxFacts, extra: serde_json::Value) -> serde_json::Value {
    let mut j = b.to_json();
    if let Some(o) = j.as_object_mut() {
        o.insert("V(P_I)".into(), json!(f.v_inner.to_exact_string()));
        o.insert("V(Q+[L/2])".into(), json!(f.v_q.to_exact_string()));
        o.insert("X_c(Q+[L/2])".into(), json!(f.xc_q.to_exact_string()));
        o.insert("X_c(P*[L/2])".into(), json!(f.xc_pstar.to_exact_string()));
        o.insert("boundary".into(), extra);
    }
    j
}

/// Shared body of the two refutable §4.1 inequalities.
fn box_inequality(
    holds: impl Fn(&ThinBox, &ThinBoxFacts) -> bool,
    what: &str,
    closed: impl Fn(&Rational, &Rational) -> Rational,
    closed_text: &str,
    pick: impl Fn(&crate::locus::thin_box::ThinBoxBoundaries) -> Rational,
) -> Evidence {
    let rows = match box_sweep() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let fails: Vec<&BoxRow> = rows.iter().filter(|(b, f)| !holds(b, f)).collect();
    // Boundaries from the geometry, compared with the closed form.
    let mut fractions = Vec::new();
    for eps in [Rational::ONE, q(1, 10)] {
        for r in box_ratios() {
            let l = &r * &eps;
            let bd = match thin_box_boundaries(&l, &eps) {
                Ok(b) => b,
                Err(e) => return not_checkable(e),
            };
            let star = pick(&bd);
            if star != closed(&l, &eps) {
                return not_checkable(format!(
                    "internal: boundary {} from the geometry differs from the closed form {closed_text}",
                    star.to_exact_string()
                ));
            }
            fractions.push((r, &star * &bd.lambda_max.recip().unwrap_or(Rational::ZERO)));
        }
    }
    let Some((b, f)) = fails
        .iter()
        .find(|(b, _)| b.l == q(10, 1) && b.eps == Rational::ONE && b.lambda == q(1, 9))
        .or(fails.first())
        .map(|(b, f)| (b, f))
    else {
        return Evidence::ConfirmedExact {
            detail: format!("{what} holds on all {} instances", rows.len()),
        };
    };
    let star = closed(&b.l, &b.eps);
    let frac_text: Vec<String> = fractions
        .iter()
        .take(box_ratios().len())
        .map(|(r, fr)| {
            format!(
                "L/ε = {:.6}: λ*/λ_max = {}",
                r.to_f64(),
                fr.to_exact_string()
            )
        })
        .collect();
    Evidence::Refuted {
        detail: format!(
            "{what} fails for λ the paper allows: on {} of the {} swept instances. Instance L = {}, ε = {}, λ = {} (< 2ε²/(L − ε) = {}): V(P_I) = {}, V(Q⁺[L/2]) = {}, X_c(P*[L/2]) = {} (L/4 = {}). Exact boundary (linear in λ; interpolated exactly from the geometry and equal to the closed form): the inequality holds iff λ < λ* = {closed_text} = {} here, which is below the paper's bound 2ε²/(L − ε) for every L > ε ({})",
            fails.len(),
            rows.len(),
            b.l.to_exact_string(),
            b.eps.to_exact_string(),
            b.lambda.to_exact_string(),
            ThinBox::lambda_max(&b.l, &b.eps)
                .unwrap_or(Rational::ZERO)
                .to_exact_string(),
            f.v_inner.to_exact_string(),
            f.v_q.to_exact_string(),
            f.xc_pstar.to_exact_string(),
            (&b.l * &q(1, 4)).to_exact_string(),
            star.to_exact_string(),
            frac_text.join(", ")
        ),
        instance: box_instance(
            b,
            f,
            json!({"lambda_star": star.to_exact_string(), "formula": closed_text}),
        ),
    }
}

pub(crate) fn check_box_volume(_ctx: &ClaimContext) -> Evidence {
    box_inequality(
        |_, f| f.v_q > f.v_inner,
        "V(Q⁺[L/2]) > V(P_I)",
        |l, e| {
            e.square()
                * (&(l * &Rational::from_int(2)) - e)
                    .recip()
                    .unwrap_or(Rational::ZERO)
        },
        "ε²/(2L − ε)",
        |bd| bd.lambda_volume.clone(),
    )
}

pub(crate) fn check_box_com(_ctx: &ClaimContext) -> Evidence {
    box_inequality(
        |b, f| f.xc_pstar > &b.l * &q(1, 4),
        "X_c(P*[L/2]) > L/4",
        |l, e| {
            let den = (&(l * &Rational::from_int(2)) + e) * (l - e);
            e.square() * (l + e) * den.recip().unwrap_or(Rational::ZERO)
        },
        "ε²(L + ε)/((2L + ε)(L − ε))",
        |bd| bd.lambda_com.clone(),
    )
}

// ---------------------------------------------------------------- §4.2 comb

const COMB_N: [usize; 7] = [5, 7, 9, 11, 13, 21, 41];

/// `ρ = w/(ε/2)` values swept ("just smaller than ε/2" is `ρ → 1⁻`; the
/// only stated condition is `ρ < 1`).
fn rhos() -> Vec<Rational> {
    vec![
        Rational::pow2(-10),
        q(1, 8),
        q(1, 4),
        q(1, 2),
        q(3, 4),
        q(9, 10),
        q(99, 100),
        &Rational::ONE - &Rational::pow2(-20),
    ]
}

type CombRow = (Comb, Rational, CombFacts);

fn comb_sweep() -> &'static Result<Vec<CombRow>, String> {
    static CACHE: OnceLock<Result<Vec<CombRow>, String>> = OnceLock::new();
    CACHE.get_or_init(|| {
        let mut out = Vec::new();
        for n in COMB_N {
            for l in [Rational::ONE, q(7, 3)] {
                for rho in rhos() {
                    let w = &l * &q(1, n as i64);
                    let eps = &(&w * &Rational::from_int(2)) * &rho.recip().ok_or("ρ = 0")?;
                    let c = Comb::new(n, l.clone(), eps).map_err(|e| e.to_string())?;
                    let f = comb_facts(&c).map_err(|e| e.to_string())?;
                    out.push((c, rho, f));
                }
            }
        }
        Ok(out)
    })
}

fn comb_text(n: usize) -> String {
    format!(
        "{n} instances: N ∈ {{5, 7, 9, 11, 13, 21, 41}}, L ∈ {{1, 7/3}}, w/(ε/2) ∈ {{2^-10, 1/8, 1/4, 1/2, 3/4, 9/10, 99/100, 1 − 2^-20}} (w = L/N)"
    )
}

fn comb_instance(c: &Comb, f: &CombFacts) -> serde_json::Value {
    let mut j = c.to_json();
    if let Some(o) = j.as_object_mut() {
        o.insert("V(P_I)".into(), json!(f.v_inner.to_exact_string()));
        o.insert("V(Q+[0])".into(), json!(f.v_q.to_exact_string()));
        o.insert("X_c(Q+[0])".into(), json!(f.xc_q.to_exact_string()));
        o.insert("X_c(P*[0])".into(), json!(f.xc_pstar.to_exact_string()));
    }
    j
}

fn comb_all(holds: impl Fn(&Comb, &CombFacts) -> bool, what: &str, how: &str) -> Evidence {
    let rows = match comb_sweep() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    for (c, _, f) in rows {
        if !holds(c, f) {
            return Evidence::Refuted {
                detail: format!(
                    "{what} fails (N = {}, L = {}, ε = {})",
                    c.n,
                    c.l.to_exact_string(),
                    c.eps.to_exact_string()
                ),
                instance: comb_instance(c, f),
            };
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{what} holds exactly on all {}; {how}",
            comb_text(rows.len())
        ),
    }
}

pub(crate) fn check_comb_offset(_ctx: &ClaimContext) -> Evidence {
    let rows = match comb_sweep() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let mut cells = 0;
    for (c, _, f) in rows {
        let cover = comb_offset_cover(c);
        if !cover.uncovered.is_empty() {
            return Evidence::Refuted {
                detail: format!(
                    "{} grid cells of P_E are not within ε of a single rectangle of P_I (first at {:?})",
                    cover.uncovered.len(),
                    cover.uncovered.first().map(|p| p.to_strings())
                ),
                instance: comb_instance(c, f),
            };
        }
        cells += cover.cells;
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{}: P_E is cut into {cells} axis-parallel cells (grid of all strip coordinates); each cell has all four corners within ε of one rectangle of P_I (a tooth or the bottom strip), so it lies in that rectangle ⊕ B(ε) (convex) — an exact proof of P_E ⊆ P_I ⊕ B(ε)",
            comb_text(rows.len())
        ),
    }
}

pub(crate) fn check_comb_centroid(_ctx: &ClaimContext) -> Evidence {
    comb_all(
        |_, f| f.c_inner.x.is_zero(),
        "X_c(P_I) = 0",
        "the centroid is computed by the exact shoelace formula (for N ≡ 1 mod 4 the middle strip is a tooth, for N ≡ 3 mod 4 a gap; symmetric either way)",
    )
}

pub(crate) fn check_comb_q_half(_ctx: &ClaimContext) -> Evidence {
    comb_all(
        |_, f| &f.v_q * &Rational::from_int(2) > f.v_inner,
        "V(Q⁺[0]) > V(P_I)/2",
        "V(Q⁺[0]) measured by clipping P_E and P_I at x = 0 (it also follows by hand: 2V(Q⁺[0]) − V(P_I) = (L + ε)² − 2V(P_I) > L²((1 + 2/N)² − 1 − 2/N + 1/N²) > 0)",
    )
}

pub(crate) fn check_comb_q_less(_ctx: &ClaimContext) -> Evidence {
    let rows = match comb_sweep() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let fails: Vec<&CombRow> = rows.iter().filter(|(_, _, f)| f.v_q >= f.v_inner).collect();
    let mut bounds = Vec::new();
    for n in COMB_N {
        let bd = match comb_volume_boundary(n, &Rational::ONE) {
            Ok(b) => b,
            Err(e) => return not_checkable(e),
        };
        if bd.sign_at_start != Sign::Negative || bd.roots.len() != 1 {
            return not_checkable(format!(
                "N = {n}: unexpected shape of V(Q⁺[0]) − V(P_I) = {} in ε",
                bd.gap
            ));
        }
        let root = &bd.roots[0];
        // ρ* = (2L/N)/ε*.
        let e = root.enclosure(40);
        let w2 = 2.0 / n as f64;
        bounds.push(format!(
            "N = {n}: ε* = {} (ρ* ≈ {:.6})",
            algebraic_string(root),
            w2 / e.mid().to_f64()
        ));
    }
    let Some((c, _, f)) = fails
        .iter()
        .find(|(c, rho, _)| c.n == 5 && c.l == Rational::ONE && rho == &q(1, 2))
        .or(fails.first())
        .map(|r| (&r.0, &r.1, &r.2))
    else {
        return Evidence::ConfirmedExact {
            detail: format!("V(Q⁺[0]) < V(P_I) on all {}", comb_text(rows.len())),
        };
    };
    let ok_near_half = rows
        .iter()
        .filter(|(_, rho, _)| rho >= &q(99, 100))
        .all(|(_, _, f)| f.v_q < f.v_inner);
    Evidence::Refuted {
        detail: format!(
            "V(Q⁺[0]) < V(P_I) fails on {} of the {} swept instances with strip width w < ε/2 (the only quantitative condition printed; \"just smaller\" is not quantified). Instance N = {}, L = {}, ε = {} (w = {}, w/(ε/2) = 1/2): V(P_I) = {}, V(Q⁺[0]) = {}. Exact boundary (L = 1; the statement is scale-invariant): V(Q⁺[0]) − V(P_I) = ((L + ε)² − 3V(P_I))/2 is a quadratic in ε (interpolated exactly from the geometry), negative at ε = 2L/N, with one root ε* above it; the inequality holds iff ε < ε*, i.e. iff w/(ε/2) > ρ* = 2L/(Nε*): {}. It holds on every swept instance with w/(ε/2) ≥ 99/100 ({}), so the text is right when \"just smaller\" means within these bounds; the conclusion X_c(P*[0]) > L/16 does not need it (see locus.sec4.2.com-beyond-l16)",
            fails.len(),
            rows.len(),
            c.n,
            c.l.to_exact_string(),
            c.eps.to_exact_string(),
            c.width().to_exact_string(),
            f.v_inner.to_exact_string(),
            f.v_q.to_exact_string(),
            bounds.join("; "),
            if ok_near_half {
                "checked"
            } else {
                "NOT everywhere"
            }
        ),
        instance: comb_instance(c, f),
    }
}

pub(crate) fn check_comb_q_centroid(_ctx: &ClaimContext) -> Evidence {
    comb_all(
        |c, f| f.xc_q > &c.l * &q(1, 4),
        "X_c(Q⁺[0]) > L/4",
        "X_c(Q⁺[0]) from the exact first moments of P_E and P_I clipped at x = 0",
    )
}

pub(crate) fn check_comb_com(_ctx: &ClaimContext) -> Evidence {
    comb_all(
        |c, f| f.xc_pstar > &c.l * &q(1, 16) && f.xc_pstar == f.xc_pstar_poly,
        "X_c(P*[0]) > L/16",
        "X_c(P*[0]) by clipping equals the locus module's piecewise-polynomial value; it even exceeds L/12 there since V(Q⁺[0]) > V(P_I)/2 and X_c(Q⁺[0]) > L/4 give X_c(P*[0]) > (L/4)·(1/3)",
    )
}

pub(crate) fn check_comb_fatness(_ctx: &ClaimContext) -> Evidence {
    let mut proven = 0;
    let mut parts = Vec::new();
    for n in [5usize, 7, 9] {
        let l = Rational::ONE;
        let eps = &l * &q(4, n as i64);
        let c = match Comb::new(n, l, eps) {
            Ok(c) => c,
            Err(e) => return not_checkable(e),
        };
        let s = comb_fatness_samples(&c, 8);
        if s.undecided > 0 || !s.corner_ok {
            return not_checkable(format!(
                "N = {n}: {} sampled balls not decided by the rational lower bound (corner ball ok: {})",
                s.undecided, s.corner_ok
            ));
        }
        proven += s.proven;
        parts.push(format!(
            "N = {n}: fatness ≤ V(P_I)/(2πL²) = {}/π ≈ {:.5}",
            s.corner_ratio_times_pi.to_exact_string(),
            s.corner_ratio_times_pi.to_f64() / std::f64::consts::PI
        ));
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "Definition 1 with β = 1/(4π) checked on {proven} sampled balls of U(P_I) for N = 5, 7, 9 (centres at every vertex of the comb and the centre of every tooth, 4 radii up to the largest admissible one): V(P_I ∩ B) ≥ r²/4 = V(B)/(4π) proven exactly on each with a rational 32-gon inside B; the ball at a top corner with radius δ = L√2 contains P_I and shows the fatness is at most V(P_I)/(2πL²) = (N² + 2N − 1)/(4πN²) → 1/(4π), so the constant is nearly tight ({}). Fatness of a non-convex polygon is an infimum over all balls; only samples are checked",
            parts.join("; ")
        ),
        samples: proven,
    }
}

pub(crate) fn check_necessity(_ctx: &ClaimContext) -> Evidence {
    // Thin box: λ = λ**/2 (below the corrected boundary), ε = 1, growing L.
    let mut box_vals = Vec::new();
    for l in [10i64, 100, 1000] {
        let (l, eps) = (Rational::from_int(l), Rational::ONE);
        let bd = match thin_box_boundaries(&l, &eps) {
            Ok(b) => b,
            Err(e) => return not_checkable(e),
        };
        let lam = &bd.lambda_com * &Rational::pow2(-1);
        let b = match ThinBox::new(l.clone(), eps.clone(), lam) {
            Ok(b) => b,
            Err(e) => return not_checkable(e),
        };
        let f = match thin_box_facts(&b) {
            Ok(f) => f,
            Err(e) => return not_checkable(e),
        };
        if f.xc_pstar <= &l * &q(1, 4) {
            return not_checkable("thin box below the corrected bound has X_c(P*[L/2]) ≤ L/4");
        }
        box_vals.push(format!(
            "L/ε = {}: X_c(P*[L/2])/ε ≈ {:.2}",
            l.to_exact_string(),
            f.xc_pstar.to_f64()
        ));
    }
    let mut comb_vals = Vec::new();
    for n in [5usize, 13, 41] {
        let l = Rational::ONE;
        let eps = &l * &q(200, 99 * n as i64);
        let c = match Comb::new(n, l, eps.clone()) {
            Ok(c) => c,
            Err(e) => return not_checkable(e),
        };
        let f = match comb_facts(&c) {
            Ok(f) => f,
            Err(e) => return not_checkable(e),
        };
        let ratio = &f.xc_pstar * &eps.recip().unwrap_or(Rational::ZERO);
        comb_vals.push(format!("N = {n}: X_c(P*[0])/ε ≈ {:.3}", ratio.to_f64()));
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "the displacement of the centre of mass is not O(ε) in either family (exact values): thin convex box (fatness λL/(π(L² + λ²)) → 0), ε = 1, λ at half the corrected bound ε²(L+ε)/((2L+ε)(L−ε)): {}; fat non-convex comb (fatness ≥ 1/(4π) on samples), L = 1, w = 0.99·ε/2: {} — it grows like N/32 with the number of strips",
            box_vals.join(", "),
            comb_vals.join(", ")
        ),
    }
}
