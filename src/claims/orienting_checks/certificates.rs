//! Toleranced-part certificates (`toleranced-push-plan`, checked by
//! `check::toleranced`) in the proof bundles of the orienting claims whose
//! statements they witness: per push, soundness (`Θ_i ⊇ Φ(Θ_{i−1} + Δ_i)` for
//! every instance, Lemma 4.6 / Theorem 4.8) and tightness within the stated
//! margin (exact witness instances inside the zone, Algorithm 1's critical
//! instances among them). `pushproof check proofs/<id>.json` re-verifies them.

use std::sync::Mutex;

use serde_json::json;

use crate::certify::toleranced::certify_toleranced_plan;
use crate::plan::variation::{VariationOptions, plan_variation};

use super::super::artifacts::FamilyCertificate;
use super::super::registry::{Claim, ClaimContext};
use super::parts;

/// Claims whose bundles carry the certificates.
const WITH_CERTIFICATES: [&str; 5] = [
    "orient.lemma4.6.",
    "orient.obs5.1.",
    "orient.lemma5.2.",
    "orient.thm5.3.",
    "orient.lemma5.4.",
];

/// Pushes per certified plan and plans per bundle (keeps `proofs/` small).
pub(crate) const PUSHES: usize = 3;
const PLANS: usize = 2;

/// Built once per seed (the same plans go into every bundle).
static CACHE: Mutex<Option<(u64, Vec<FamilyCertificate>)>> = Mutex::new(None);

/// Certified Algorithm 2 plans on the first generated parts that certify.
fn build(ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let mut out = Vec::new();
    for (k, part) in parts(ctx, 8).into_iter().enumerate() {
        if out.len() >= PLANS {
            break;
        }
        let plan = plan_variation(
            &part,
            &VariationOptions {
                pushes: PUSHES,
                ..Default::default()
            },
        );
        let doc = json!({"part": part.to_json(), "angles": plan.angles(), "final_interval": plan.final_interval});
        let name = format!("generated-toleranced-{k}");
        if let Ok(certificate) = certify_toleranced_plan(&doc, &name) {
            out.push(FamilyCertificate {
                witness: name,
                producer: "panahi-algorithm-2".into(),
                certificate,
            });
        }
    }
    out
}

/// The certificates of an orienting claim's bundle (empty for the claims
/// they do not witness).
pub(crate) fn certificates(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    if !WITH_CERTIFICATES.iter().any(|p| claim.id.starts_with(p)) {
        return Vec::new();
    }
    cached(ctx)
}

/// The plans of [`build`], computed once per seed.
fn cached(ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let mut guard = match CACHE.lock() {
        Ok(g) => g,
        Err(poisoned) => poisoned.into_inner(),
    };
    if let Some((seed, certs)) = guard.as_ref()
        && *seed == ctx.seed
    {
        return certs.clone();
    }
    let certs = build(ctx);
    *guard = Some((ctx.seed, certs.clone()));
    certs
}

/// How many certified plans the bundles carry, and their largest margin
/// (radians, the certificates' exact `margin` read back as f64 for the text).
pub(crate) fn certified_summary(ctx: &ClaimContext) -> (usize, f64) {
    let certs = cached(ctx);
    let margin = certs
        .iter()
        .filter_map(|c| c.certificate["margin"].as_str())
        .filter_map(|m| crate::exact::Rational::parse(m).ok())
        .map(|m| m.to_f64())
        .fold(0.0, f64::max);
    (certs.len(), margin)
}
