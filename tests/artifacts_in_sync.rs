//! `proofs/`, `counterexamples/` and `docs/claims.md` are exactly what
//! `pushproof reproduce` generates, and every certificate in `proofs/` is
//! accepted by the checker.

use std::path::Path;

use pushproof::check::check_document;
use pushproof::claims::artifacts::{build_artifacts, proof_certificates};
use pushproof::claims::{ClaimContext, run_all_with};

#[test]
fn committed_artifacts_match_regeneration_byte_for_byte() {
    let ctx = ClaimContext::default();
    let results = run_all_with(&ctx, false);
    let files = build_artifacts(&results, &ctx);
    let mut stale = Vec::new();
    for (rel, text) in &files {
        match std::fs::read_to_string(rel) {
            Ok(committed) if &committed == text => {}
            Ok(_) => stale.push(format!("{rel} differs")),
            Err(_) => stale.push(format!("{rel} is missing")),
        }
    }
    for dir in ["proofs", "counterexamples"] {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let rel = format!("{dir}/{}", p.file_name().unwrap().to_str().unwrap());
            if !files.contains_key(&rel) && !rel.ends_with("README.md") {
                stale.push(format!("{rel} is not generated any more"));
            }
        }
    }
    assert!(
        stale.is_empty(),
        "run `cargo run --release -- reproduce` and commit:\n{}",
        stale.join("\n")
    );
}

#[test]
fn every_certificate_in_proofs_is_valid() {
    let mut n = 0;
    for e in std::fs::read_dir(Path::new("proofs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "json") {
            let v: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
            for (witness, c) in proof_certificates(&v) {
                let r = check_document(&c).unwrap();
                assert!(
                    r.is_valid(),
                    "{}: witness {witness}: {:?}",
                    p.display(),
                    r.violations
                );
                n += 1;
            }
        }
    }
    assert!(n >= 20, "only {n} certificates in proofs/");
}

/// The perfect-part plan witnesses of the eccentricity paper (Goldberg and
/// Chen–Ierardi plans of the Fig. 6 thin n-gons and of generated parts) sit
/// only in that paper's bundles: they were once attached to any claim whose
/// id merely contained `lemma2` (`tol.feed.lemma2.*`, `orient.lemma2.*`).
#[test]
fn every_bundle_holds_only_its_own_claims_witnesses() {
    const ECC_PAPER: &str = "eccentricity-manipulation-plans.md";
    let mut foreign = Vec::new();
    let mut n_plans = 0;
    for e in std::fs::read_dir(Path::new("proofs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "json") {
            continue;
        }
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
        let id = v["claim"]["id"].as_str().unwrap();
        let paper = v["claim"]["paper"].as_str().unwrap();
        assert_eq!(
            p.file_stem().and_then(|s| s.to_str()),
            Some(id),
            "{}: bundle of another claim",
            p.display()
        );
        for c in v["certificates"].as_array().unwrap() {
            let producer = c["planner"].as_str().unwrap_or("");
            if matches!(producer, "goldberg" | "chen-ierardi") {
                n_plans += 1;
                if paper != ECC_PAPER || !id.starts_with("ecc.") {
                    foreign.push(format!("{id}: {} ({producer})", c["witness"]));
                }
            }
        }
    }
    assert!(n_plans > 0, "no eccentricity plan witnesses in proofs/");
    assert!(
        foreign.is_empty(),
        "witnesses of other claims:\n{}",
        foreign.join("\n")
    );
}
