//! Runs every registered claim of the eccentricity paper and pins its
//! status, so a regression (in the checks or in the code they exercise)
//! fails here. Each test's name is the claim id with `.` and `-` replaced
//! by `_`; the registry's `test` field names it, and
//! `every_claim_names_an_existing_test` keeps the two in step.

use std::path::Path;

use pushproof::claims::all_claims;

#[path = "support/claim_status.rs"]
mod claim_status;
use claim_status::expect;

#[test]
fn ecc_def1_eccentricity() {
    expect("ecc.def1.eccentricity", "confirmed-exact");
}

#[test]
fn ecc_fig5_example_eccentricity() {
    let ev = expect("ecc.fig5.example-eccentricity", "confirmed-exact");
    assert!(ev.detail().contains("69/37"));
}

#[test]
fn ecc_push_function_monotone_step() {
    expect("ecc.push-function.monotone-step", "confirmed-exact");
}

#[test]
fn ecc_sec2_settles_at_local_minimum() {
    let ev = expect("ecc.sec2.settles-at-local-minimum", "refuted");
    assert!(
        ev.instance()
            .is_some_and(|i| i["contact_direction"] == "0,-1")
    );
}

#[test]
fn ecc_chen_ierardi_m_plus_1() {
    expect("ecc.chen-ierardi.m-plus-1", "confirmed-certified");
}

#[test]
fn ecc_chen_ierardi_m_half_plus_1() {
    expect("ecc.chen-ierardi.m-half-plus-1", "confirmed-certified");
}

#[test]
fn ecc_lemma2_unique_alpha() {
    expect("ecc.lemma2.unique-alpha", "confirmed-certified");
}

#[test]
fn ecc_lemma2_proof_ceiling_step() {
    expect("ecc.lemma2.proof-ceiling-step", "refuted");
}

#[test]
fn ecc_thm3_plan_length_bound() {
    expect("ecc.thm3.plan-length-bound", "confirmed-certified");
}

#[test]
fn ecc_fig6_thin_ngon_equilibria() {
    expect("ecc.fig6.thin-ngon-equilibria", "confirmed-exact");
}

#[test]
fn ecc_fig6_min_radius_value() {
    expect("ecc.fig6.min-radius-value", "confirmed-certified");
}

/// Every claim names a test `<file>::<function>` that exists in `tests/`.
#[test]
fn every_claim_names_an_existing_test() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    for c in all_claims() {
        assert!(!c.test.is_empty(), "{}: empty test name", c.id);
        let Some((file, func)) = c.test.split_once("::") else {
            panic!("{}: test '{}' is not <file>::<function>", c.id, c.test);
        };
        let path = dir.join(format!("{file}.rs"));
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: cannot read {}: {e}", c.id, path.display()));
        assert!(
            text.contains(&format!("fn {func}()")),
            "{}: no `fn {func}()` in {}",
            c.id,
            path.display()
        );
    }
}

/// Every eccentricity claim has a test here.
#[test]
fn every_eccentricity_claim_is_pinned_in_this_file() {
    for c in all_claims()
        .iter()
        .filter(|c| c.paper == "eccentricity-manipulation-plans.md")
    {
        assert!(
            c.test.starts_with("claims_eccentricity::"),
            "{}: {}",
            c.id,
            c.test
        );
        assert_eq!(
            c.test.trim_start_matches("claims_eccentricity::"),
            c.id.replace(['.', '-'], "_"),
            "{}",
            c.id
        );
    }
}
