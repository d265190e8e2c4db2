//! The committed artifacts of the claims: `proofs/<id>.json` (one per claim:
//! the evidence plus plan certificates for its witness parts, re-checked by
//! `pushproof check`), `counterexamples/<id>.json` and `.md` (the exact
//! instance of every refuted claim), and `docs/claims.md` (the claims table:
//! claim → paper section → status → test → certificate).
//!
//! `pushproof reproduce` regenerates all of them byte-for-byte;
//! `tests/artifacts_in_sync.rs` fails when the committed files differ.

use std::collections::BTreeMap;
use std::io;
use std::path::Path;

use serde_json::{Value, json};

use crate::certify::plan_and_certify;
use crate::geom::Part;
use crate::io::certificate_file::Certificate;
use crate::io::part_to_json;
use crate::mech::Action;
use crate::plan::{PlanOptions, Planner};

use super::generate::{ThinCom, generate_parts, thin_ngon, thin_ngon_part};
use super::registry::{Claim, ClaimContext, Evidence};

/// Format tag of a claim proof bundle.
pub const PROOF_FORMAT: &str = "pushproof-claim-proof";

/// Relative path → file contents.
pub type Artifacts = BTreeMap<String, String>;

/// Which perfect-part plan witnesses accompany an eccentricity-paper claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PlanWitnesses {
    /// The Fig. 6 thin n-gons (n = 5, 8) and three generated parts with
    /// Chen–Ierardi push, Goldberg squeeze and Goldberg push plans.
    Plans,
    /// The Fig. 6 thin n-gons only (Goldberg push plans).
    ThinNgons,
    /// Goldberg push plans of three generated parts.
    Pushes,
}

/// The claims with perfect-part plan witnesses, by exact claim id (every
/// other claim, of any paper, has none).
const PLAN_WITNESSES: [(&str, PlanWitnesses); 9] = [
    ("ecc.push-function.monotone-step", PlanWitnesses::Pushes),
    ("ecc.sec2.settles-at-local-minimum", PlanWitnesses::Pushes),
    ("ecc.chen-ierardi.m-plus-1", PlanWitnesses::Plans),
    ("ecc.chen-ierardi.m-half-plus-1", PlanWitnesses::Plans),
    ("ecc.lemma2.unique-alpha", PlanWitnesses::Plans),
    ("ecc.lemma2.proof-ceiling-step", PlanWitnesses::Plans),
    ("ecc.thm3.plan-length-bound", PlanWitnesses::Plans),
    ("ecc.fig6.thin-ngon-equilibria", PlanWitnesses::ThinNgons),
    ("ecc.fig6.min-radius-value", PlanWitnesses::ThinNgons),
];

/// Witness parts whose certified plans accompany a claim (looked up by the
/// claim's exact id in [`PLAN_WITNESSES`]).
fn witnesses(claim: &Claim, ctx: &ClaimContext) -> Vec<(String, Part, Action, Planner)> {
    let mut out = Vec::new();
    let Some(&(_, set)) = PLAN_WITNESSES.iter().find(|(id, _)| *id == claim.id) else {
        return out;
    };
    let plan_claim = set == PlanWitnesses::Plans;
    if set == PlanWitnesses::ThinNgons || plan_claim {
        for n in [5usize, 8] {
            if let Ok(ng) = thin_ngon(n)
                && let Ok(p) = thin_ngon_part(&ng, ThinCom::ArcCentreOverride)
            {
                out.push((
                    format!("fig6-thin-{n}-gon"),
                    p,
                    Action::Push,
                    Planner::Goldberg,
                ));
            }
        }
    }
    if plan_claim || set == PlanWitnesses::Pushes {
        for g in generate_parts(ctx.seed, 3) {
            let name = format!("generated-{}", g.index);
            if plan_claim {
                out.push((
                    name.clone(),
                    g.part.clone(),
                    Action::Push,
                    Planner::ChenIerardi,
                ));
                out.push((
                    name.clone(),
                    g.part.clone(),
                    Action::Squeeze,
                    Planner::Goldberg,
                ));
            }
            out.push((name, g.part, Action::Push, Planner::Goldberg));
        }
    }
    out
}

/// A certificate of any kind (checked by [`crate::check::check_document`])
/// accompanying a claim.
#[derive(Clone, Debug)]
pub struct FamilyCertificate {
    /// Name of the witness instance.
    pub witness: String,
    /// What produced the certificate (a planner, an approximation, a proof search).
    pub producer: String,
    /// The certificate document (`format` = `pushproof-certificate`, with a `kind`).
    pub certificate: Value,
}

/// Certificates of the claim families other than the eccentricity paper's
/// (whose perfect-part plan witnesses come from [`witnesses`]). Each family
/// adds one arm, keyed on its claim-id prefix.
fn family_certificates(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    if claim.id.starts_with("tol.feed.") {
        return super::tolerance_feed::certificates(claim, ctx);
    }
    if claim.id.starts_with("tol.fixture.") {
        return super::tolerance_fixture::certificates(claim, ctx);
    }
    #[allow(clippy::match_single_binding)] // one arm per family is added here
    match claim.id.split('.').next() {
        Some("locus") => [
            super::locus_section3::certificates(claim, ctx),
            super::locus_section4::certificates(claim),
            super::locus_3d::certificates(claim, ctx),
        ]
        .concat(),
        Some("orient") => super::orienting_checks::certificates(claim, ctx),
        _ => Vec::new(),
    }
}

fn certified(part: &Part, action: Action, planner: Planner) -> Option<Certificate> {
    plan_and_certify(
        part,
        part_to_json(part),
        action,
        planner,
        &PlanOptions::default(),
    )
    .ok()
    .map(|(_, c, _)| c.certificate)
}

fn pretty(v: &Value) -> String {
    let mut s = serde_json::to_string_pretty(v).unwrap_or_default();
    s.push('\n');
    s
}

/// Build every artifact from the claim results.
pub fn build_artifacts(results: &[(Claim, Evidence)], ctx: &ClaimContext) -> Artifacts {
    let mut files = Artifacts::new();
    let mut table = String::from(
        "# Claims\n\nGenerated by `pushproof reproduce` (do not edit; `tests/artifacts_in_sync.rs` checks it).\n\n\
         | claim | paper | section | kind | status | test | certificate |\n|---|---|---|---|---|---|---|\n",
    );
    for (claim, ev) in results {
        let mut certs = Vec::new();
        for (name, part, action, planner) in witnesses(claim, ctx) {
            if let Some(c) = certified(&part, action, planner) {
                certs.push(json!({"witness": name, "planner": planner.name(), "certificate": c}));
            }
        }
        for w in family_certificates(claim, ctx) {
            certs.push(
                json!({"witness": w.witness, "planner": w.producer, "certificate": w.certificate}),
            );
        }
        let evidence = serde_json::to_value(ev).unwrap_or(Value::Null);
        let proof = json!({
            "format": PROOF_FORMAT,
            "version": 1,
            "claim": {"id": claim.id, "paper": claim.paper, "section": claim.section, "kind": claim.kind.name(), "statement": claim.statement, "test": claim.test},
            "evidence": evidence,
            "certificates": certs,
        });
        let proof_path = format!("proofs/{}.json", claim.id);
        files.insert(proof_path.clone(), pretty(&proof));
        let mut cert_cell = format!("[{0}](../{0}) ({1} certificates)", proof_path, certs.len());
        if let Evidence::Refuted { detail, instance } = ev {
            let json_path = format!("counterexamples/{}.json", claim.id);
            files.insert(json_path.clone(), pretty(&json!({"claim": claim.id, "paper": claim.paper, "section": claim.section, "instance": instance})));
            files.insert(
                format!("counterexamples/{}.md", claim.id),
                format!(
                    "# Counterexample: `{}`\n\n* Claim ({}, {}): {}\n* Status: **refuted** by `pushproof reproduce` (test `{}`).\n* Instance: [`{}.json`]({}.json) (exact numbers).\n\n## What fails, with the measured numbers\n\n{}\n",
                    claim.id, claim.paper, claim.section, claim.statement, claim.test, claim.id, claim.id, detail
                ),
            );
            cert_cell.push_str(&format!(
                "; [counterexample](../counterexamples/{}.md)",
                claim.id
            ));
        }
        table.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | `{}` | {} |\n",
            claim.id,
            claim.paper,
            claim.section,
            claim.kind.name(),
            ev.status(),
            claim.test,
            cert_cell
        ));
    }
    files.insert("docs/claims.md".into(), table);
    files
}

/// Write the artifacts under `root`, removing stale `proofs/*.json` and
/// `counterexamples/*` files that are no longer generated.
pub fn write_artifacts(root: &Path, files: &Artifacts) -> io::Result<()> {
    for dir in ["proofs", "counterexamples"] {
        let d = root.join(dir);
        if d.is_dir() {
            for e in std::fs::read_dir(&d)? {
                let p = e?.path();
                let rel = format!(
                    "{dir}/{}",
                    p.file_name().and_then(|n| n.to_str()).unwrap_or("")
                );
                if p.is_file() && !files.contains_key(&rel) && !rel.ends_with("README.md") {
                    std::fs::remove_file(&p)?;
                }
            }
        }
    }
    for (rel, text) in files {
        let p = root.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(&p, text)?;
    }
    Ok(())
}

/// Every certificate inside a claim proof bundle (for `check`).
pub fn proof_certificates(bundle: &Value) -> Vec<(String, Value)> {
    bundle["certificates"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|c| {
                    (
                        c["witness"].as_str().unwrap_or("?").to_string(),
                        c["certificate"].clone(),
                    )
                })
                .collect()
        })
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::claims::registry::all_claims;

    /// Every id of the witness table is a registered claim of the
    /// eccentricity paper, and no claim of another paper gets its plan
    /// witnesses (the ids were once matched by substring, so
    /// `tol.feed.lemma2.*` and `orient.lemma2.*` received them).
    #[test]
    fn plan_witnesses_go_only_to_the_claims_named_in_the_table() {
        let claims = all_claims();
        let ecc_paper = claims
            .iter()
            .find(|c| c.id.starts_with("ecc."))
            .map(|c| c.paper)
            .expect("the eccentricity claims are registered");
        for (id, _) in PLAN_WITNESSES {
            let c = claims.iter().find(|c| c.id == id);
            assert!(
                c.is_some_and(|c| c.paper == ecc_paper),
                "{id} is not a claim of {ecc_paper}"
            );
        }
        let ctx = ClaimContext::default();
        for c in &claims {
            let n = witnesses(c, &ctx).len();
            let listed = PLAN_WITNESSES.iter().any(|(id, _)| *id == c.id);
            assert_eq!(n > 0, listed, "{}: {n} plan witnesses", c.id);
        }
    }
}
