//! Runs every registered claim of the orienting-with-shape-variation paper
//! and pins its status (test name = claim id with `.`/`-` → `_`).

use pushproof::claims::{Evidence, all_claims, run_claim};

fn expect(id: &str, status: &str) -> Evidence {
    let (claim, ev) = match run_claim(id) {
        Ok(x) => x,
        Err(e) => panic!("{id}: {e}"),
    };
    eprintln!("{} [{}]: {}", claim.id, ev.status(), ev.detail());
    if let Some(inst) = ev.instance() {
        eprintln!("  instance: {inst}");
    }
    assert_eq!(ev.status(), status, "{id}: {}", ev.detail());
    ev
}

#[test]
fn every_orient_claim_names_a_test_here() {
    let src = include_str!("claims_orienting.rs");
    for c in all_claims().iter().filter(|c| c.id.starts_with("orient.")) {
        let name = c.test.strip_prefix("claims_orienting::").unwrap_or("");
        assert!(
            src.contains(&format!("fn {name}()")),
            "{}: missing test {}",
            c.id,
            c.test
        );
    }
}

#[test]
fn orient_lemma2_2_radius_bounds() {
    expect("orient.lemma2.2.radius-bounds", "confirmed-exact");
}

#[test]
fn orient_lemma3_1_unstable_iff() {
    expect("orient.lemma3.1.unstable-iff", "confirmed-exact");
}

#[test]
fn orient_obs3_2_unstable_rotation_sense() {
    expect("orient.obs3.2.unstable-rotation-sense", "confirmed-exact");
}

#[test]
fn orient_lemma3_4_rl_local_minimum() {
    expect("orient.lemma3.4.rl-local-minimum", "confirmed-exact");
}

#[test]
fn orient_lemma3_5_linear_critical_intervals() {
    expect(
        "orient.lemma3.5.linear-critical-intervals",
        "confirmed-exact",
    );
}

#[test]
fn orient_lemma4_1_ccw_below_delta() {
    expect("orient.lemma4.1.ccw-below-delta", "confirmed-exact");
}

#[test]
fn orient_lemma4_3_constant_radius_instance() {
    expect("orient.lemma4.3.constant-radius-instance", "not-checkable");
}

#[test]
fn orient_lemma4_4_nearest_r_type_is_re_minimum() {
    expect("orient.lemma4.4.nearest-r-type-is-re-minimum", "refuted");
}

#[test]
fn orient_lemma4_5_no_ccw_at_fixed_bound() {
    expect("orient.lemma4.5.no-ccw-at-fixed-bound", "confirmed-exact");
}

#[test]
fn orient_lemma4_6_upper_bound() {
    expect("orient.lemma4.6.upper-bound", "confirmed-certified");
}

#[test]
fn orient_lemma4_7_convexity() {
    expect("orient.lemma4.7.convexity", "not-checkable");
}

#[test]
fn orient_lemma4_7_printed_inverse() {
    expect("orient.lemma4.7.printed-inverse", "refuted");
}

#[test]
fn orient_obs5_1_p_stable_in_own_image() {
    expect("orient.obs5.1.p-stable-in-own-image", "confirmed-exact");
}

#[test]
fn orient_lemma5_2_unstable_endpoint_translates() {
    expect(
        "orient.lemma5.2.unstable-endpoint-translates",
        "confirmed-numerical",
    );
}

#[test]
fn orient_thm5_3_algorithm2_optimal() {
    expect("orient.thm5.3.algorithm2-optimal", "confirmed-numerical");
}

#[test]
fn orient_lemma5_4_repeat_is_r_type() {
    expect("orient.lemma5.4.repeat-is-r-type", "confirmed-numerical");
}

#[test]
fn orient_lemma5_5_sequence_conditions() {
    expect("orient.lemma5.5.sequence-conditions", "refuted");
}

#[test]
fn orient_fig7_endless_shrink() {
    expect("orient.fig7.endless-shrink", "confirmed-numerical");
}

/// The claims whose proof bundles carry toleranced-part certificates; each
/// certificate is re-checked here by the trusted checker (as `pushproof
/// check proofs/<id>.json` does).
const CERTIFIED_BUNDLES: [&str; 5] = [
    "orient.lemma4.6.upper-bound",
    "orient.obs5.1.p-stable-in-own-image",
    "orient.lemma5.2.unstable-endpoint-translates",
    "orient.thm5.3.algorithm2-optimal",
    "orient.lemma5.4.repeat-is-r-type",
];

#[test]
fn orient_bundles_carry_toleranced_certificates_that_check() {
    for id in CERTIFIED_BUNDLES {
        let path = format!("{}/proofs/{id}.json", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let bundle: serde_json::Value = serde_json::from_str(&text).expect("bundle JSON");
        let certs = pushproof::claims::artifacts::proof_certificates(&bundle);
        assert!(!certs.is_empty(), "{id}: no certificate in the bundle");
        for (witness, cert) in certs {
            assert_eq!(cert["kind"], "toleranced-push-plan", "{id}/{witness}");
            let report = pushproof::check::check_document(&cert).expect("checkable document");
            assert!(report.is_valid(), "{id}/{witness}: {:?}", report.violations);
        }
    }
}

#[test]
fn orient_certificate_tampered_margin_is_rejected() {
    let path = format!(
        "{}/proofs/orient.thm5.3.algorithm2-optimal.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("bundle");
    let bundle: serde_json::Value = serde_json::from_str(&text).expect("bundle JSON");
    let (_, mut cert) = pushproof::claims::artifacts::proof_certificates(&bundle)
        .into_iter()
        .next()
        .expect("a certificate");
    // A margin of 0 cannot be met by any polygon witness of an open bound.
    cert["margin"] = serde_json::json!("0");
    let report = pushproof::check::check_document(&cert).expect("checkable document");
    assert!(!report.is_valid(), "a zero margin was accepted");
}
