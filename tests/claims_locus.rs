//! Runs every registered §3 claim of the centre-of-mass locus paper
//! (`locus.lemma1.*`, `locus.thm2.*`, `locus.sec3.2.*`) and pins its
//! status. Each test's name is the claim id with `.` and `-` replaced by
//! `_`; the registry's `test` field names it.

use pushproof::check::check_document;
use pushproof::claims::artifacts::{build_artifacts, proof_certificates};
use pushproof::claims::{ClaimContext, Evidence, find_claim};

#[path = "support/claim_status.rs"]
mod claim_status;
use claim_status::expect;

/// The claim's proof bundle holds certificates the trusted checker accepts.
fn certificates_verify(id: &str, ev: &Evidence) {
    let claim = find_claim(id).expect("registered");
    let files = build_artifacts(&[(claim, ev.clone())], &ClaimContext::default());
    let bundle: serde_json::Value =
        serde_json::from_str(&files[&format!("proofs/{id}.json")]).unwrap();
    let certs = proof_certificates(&bundle);
    assert!(!certs.is_empty(), "{id}: no certificate");
    for (w, c) in certs {
        let r = check_document(&c).unwrap();
        assert_eq!(c["kind"], "com-locus-approximation");
        assert!(r.is_valid(), "{id}/{w}: {:?}", r.violations);
    }
}

#[test]
fn locus_lemma1_a_unique_fixed_point() {
    let ev = expect("locus.lemma1.a-unique-fixed-point", "confirmed-exact");
    certificates_verify("locus.lemma1.a-unique-fixed-point", &ev);
}

#[test]
fn locus_lemma1_b_left_of_m() {
    expect("locus.lemma1.b-left-of-m", "confirmed-exact");
}

#[test]
fn locus_lemma1_c_right_of_m() {
    let ev = expect("locus.lemma1.c-right-of-m", "refuted");
    let inst = ev.instance().unwrap();
    assert_eq!(inst["m"], "10");
    assert_eq!(inst["fails_for_x_in"], serde_json::json!(["10", "18"]));
    assert_eq!(inst["xc_of_pstar_at"]["14"], "10");
    assert_eq!(inst["paper_frame"]["m"], "9/19");
    assert!(ev.detail().contains("fails iff a > 10"));
    certificates_verify("locus.lemma1.c-right-of-m", &ev);
}

#[test]
fn locus_thm2_largest_displacement() {
    expect("locus.thm2.largest-displacement", "confirmed-exact");
}

#[test]
fn locus_sec3_2_outer_encloses() {
    let ev = expect("locus.sec3.2.outer-encloses", "confirmed-exact");
    certificates_verify("locus.sec3.2.outer-encloses", &ev);
}

#[test]
fn locus_sec3_2_facet_holds_a_com() {
    expect("locus.sec3.2.facet-holds-a-com", "confirmed-certified");
}

#[test]
fn locus_sec3_2_resembles() {
    let ev = expect("locus.sec3.2.resembles", "confirmed-certified");
    assert!(ev.detail().contains("k = 64"));
}
