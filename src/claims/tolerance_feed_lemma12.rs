//! Lemmas 1 and 2 of *Shape tolerance in feeding and fixturing* §3.5
//! (Eqs. 2–3, Case 1): the printed extremum of `|l(e'_i)|` over the two
//! vertex disks against the certified truth, and the `half-interval-bound`
//! certificate of the bound that decides the claim (computed once).
//!
//! On the Table 1 part and Case-1 edge where the printed value is farthest
//! from the optimised truth (ε = 30), the printed right-hand side is
//! enclosed at one θ with rational interval arithmetic, and the feeding
//! branch and bound proves `φ > τ` (Lemma 1) or `φ < τ` (Lemma 2) for
//! every placement of `v'_i, v'_{i+1}` in their disks, where `φ` is the
//! angle from the normal of `e'_i` to the ray `c→v'_j` — which is
//! `|l(e'_i)|` in every placement where `v'_j` bounds the half-interval
//! (Case 1, the lemmas' case) — with τ halfway between the printed value and
//! the truth: over the Case-1 members the printed formula is not the
//! extremum it states. The certificate does not prove that Case 1 persists
//! over the whole disks (it need not: the lemma's extremum is over Case-1
//! members). The printed side (`printed ≤ printed_cert < τ`, or `≥ … > τ`)
//! is certified here by rational interval arithmetic, and the certificate's
//! `printed` section (`equation`, `θ₀`) has `pushproof check` evaluate the
//! printed right-hand side at `θ₀` itself (`check::printed_eq23`, its own
//! code) and confirm it is on the far side of τ — so the checker re-verifies
//! both sides of the refutation.

use std::sync::OnceLock;

use serde_json::json;

use crate::exact::Rational;
use crate::io::part_to_json;
use crate::tolerance::feeding_half_bound::{
    BoundDirection, HalfBoundProof, certificate, prove_half_bound,
};
use crate::tolerance::feeding_lemmas::{
    certified_half, eq23_argmax, eq23_term_enclosure, printed_bounds, true_range,
};
use crate::tolerance::feeding_push::dyadic_near;
use crate::tolerance::feeding_table::Prepared;

use super::artifacts::FamilyCertificate;
use super::registry::Evidence;
use super::tolerance_feed_checks::{THETA_GRID_TEXT, not_checkable, prepared};

/// Split nodes per condition of the threshold proof.
const BUDGET: usize = 200_000;

/// The case-1 edge (positive half-interval at ε = 30) where the printed
/// bound is farthest from the optimised truth.
fn case1_edge(rows: &[Prepared], lemma2: bool) -> Option<(&Prepared, usize)> {
    let mut best: Option<(&Prepared, usize, f64)> = None;
    for p in rows {
        for k in p.structure.stable_edges() {
            if p.structure.left_vertex[k] != Some(k) {
                continue;
            }
            let (Some(b), Some((tmin, tmax))) = (
                printed_bounds(&p.class.nominal, &p.structure, k, 30.0),
                true_range(&p.class.nominal, &p.structure, k, 30.0),
            ) else {
                continue;
            };
            if b.min <= 0.05 || tmin.0 <= 0.05 {
                continue;
            }
            let gap = if lemma2 {
                b.max - tmax.0
            } else {
                tmin.0 - b.min
            };
            if best.is_none_or(|x| gap > x.2) {
                best = Some((p, k, gap));
            }
        }
    }
    best.map(|(p, k, _)| (p, k))
}

/// The decided claim and, when refuted, its certificate.
struct Lemma12 {
    evidence: Evidence,
    certificate: Option<FamilyCertificate>,
}

fn lemma12(lemma2: bool) -> &'static Lemma12 {
    static CELLS: [OnceLock<Lemma12>; 2] = [OnceLock::new(), OnceLock::new()];
    CELLS[usize::from(lemma2)].get_or_init(|| match decide(lemma2) {
        Ok((evidence, certificate)) => Lemma12 {
            evidence,
            certificate,
        },
        Err(reason) => Lemma12 {
            evidence: not_checkable(reason),
            certificate: None,
        },
    })
}

/// Lemmas 1 and 2 (Eqs. 2–3) against the certified truth.
pub(crate) fn check_lemma12(lemma2: bool) -> Evidence {
    lemma12(lemma2).evidence.clone()
}

/// The `half-interval-bound` certificate of the refuting bound.
pub(crate) fn lemma12_certificates(lemma2: bool) -> Vec<FamilyCertificate> {
    lemma12(lemma2).certificate.iter().cloned().collect()
}

type Decided = (Evidence, Option<FamilyCertificate>);

fn decide(lemma2: bool) -> Result<Decided, String> {
    let rows = prepared().as_ref().map_err(|_| "parts not prepared")?;
    let (p, k) = case1_edge(rows, lemma2).ok_or("no case-1 edge")?;
    let ef = 30.0;
    let eps = Rational::from_int(30);
    let b = printed_bounds(&p.class.nominal, &p.structure, k, ef).ok_or("no bounds")?;
    let (tmin, tmax) = true_range(&p.class.nominal, &p.structure, k, ef).ok_or("no range")?;
    let th = eq23_argmax(&p.class.nominal, &p.structure, k, ef).ok_or("no θ")?;
    let theta0 = dyadic_near(th);
    let term = eq23_term_enclosure(&p.class.nominal, k, &eps, &theta0, 128)
        .ok_or("term enclosure failed")?;
    let n = p.class.len();
    let l = certified_half(
        &p.class.nominal[k],
        &p.class.nominal[k],
        &p.class.nominal[(k + 1) % n],
        128,
    )
    .ok_or("no half")?;
    let (printed, truth) = if lemma2 {
        (b.max, tmax.0)
    } else {
        (b.min, tmin.0)
    };
    // Certified: printed max ≥ |l| + term(θ0) ≥ bound_lo; printed min ≤ |l| − term(θ0) ≤ bound_hi.
    let printed_cert = if lemma2 {
        &l.lo + &term.lo
    } else {
        &l.hi - &term.lo
    };
    let pc = printed_cert.to_f64();
    let tau = dyadic_near((pc + truth) / 2.0);
    let (direction, separated) = if lemma2 {
        (BoundDirection::AtMost, tau < printed_cert)
    } else {
        (BoundDirection::AtLeast, tau > printed_cert)
    };
    let proof: Option<HalfBoundProof> = separated
        .then(|| {
            prove_half_bound(
                &p.class.nominal,
                &p.structure,
                k,
                &eps,
                &tau,
                direction,
                BUDGET,
            )
        })
        .flatten();
    let what = if lemma2 { "max" } else { "min" };
    let id = if lemma2 {
        "tol.feed.lemma2.case1-max"
    } else {
        "tol.feed.lemma1.case1-min"
    };
    let Some(proof) = proof else {
        return Ok((
            not_checkable(format!(
                "printed {what} {printed:.9} vs true {truth:.9}: the difference could not be certified"
            )),
            None,
        ));
    };
    let instance = json!({"part": part_to_json(&p.part), "edge": k, "eps": "30", "theta0": theta0.to_exact_string(), "printed_f64": printed, "true_f64": truth, "threshold": tau.to_exact_string()});
    let evidence = Evidence::Refuted {
        detail: format!(
            "Eq. {} is not the {what} of |l(e'_i)|: on {} (edge {k}, Case 1, ε = 30), the printed {what} over θ is {printed:.9} (f64, θ grid {}), certified {} {:.9} by evaluating the printed right-hand side at θ₀ = {} with rational interval arithmetic; branch and bound proves φ {} τ = {:.9} for every placement of v'_i, v'_(i+1) in their disks, where φ is the angle from the normal of e'_i to the ray c→v'_j, i.e. |l(e'_i)| wherever v'_j bounds it (Case 1) (the half-interval-bound certificate in proofs/ re-verifies both sides with `pushproof check`: the τ bound by replaying the branch and bound, and the printed right-hand side at θ₀ by its own evaluation), and the true {what} found by optimisation is {truth:.9}. The printed formula is conservative by {:.2e} rad (it combines δ + λ into asin(ε(1 + sin θ)/L), and the proof's figure fixes the edge tangent to one disk) — a valid bound here, but not the value the lemma states.",
            if lemma2 { 3 } else { 2 },
            p.class.name,
            THETA_GRID_TEXT,
            if lemma2 { "≥" } else { "≤" },
            pc,
            theta0.to_exact_string(),
            if lemma2 { "<" } else { ">" },
            tau.to_f64(),
            (printed - truth).abs()
        ),
        instance,
    };
    let context = json!({
        "statement": format!(
            "Eq. {} (Lemma {}) prints the {what} {printed:.9}; the certified bound τ is on the other side of it",
            if lemma2 { 3 } else { 2 },
            if lemma2 { 2 } else { 1 }
        ),
        "printed_certified": format!("{} {}", if lemma2 { "≥" } else { "≤" }, printed_cert.to_exact_string()),
        "theta0": theta0.to_exact_string(),
        "true_f64": truth,
    });
    let cert = FamilyCertificate {
        witness: format!("{} edge {k} (Case 1, ε = 30)", p.class.name),
        producer: "tolerance::feeding_half_bound (branch and bound)".into(),
        certificate: {
            let mut c = certificate(id, part_to_json(&p.part), &proof, context);
            c["printed"] = json!({
                "equation": if lemma2 { 3 } else { 2 },
                "theta0": theta0.to_exact_string(),
            });
            c
        },
    };
    Ok((evidence, Some(cert)))
}
