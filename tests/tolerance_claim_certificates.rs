//! Issue 4 acceptance: every §3–§4 claim of *Shape tolerance in feeding and
//! fixturing* has, in its committed `proofs/<id>.json` bundle, at least one
//! certificate that `pushproof check` accepts — or a documented entry in
//! [`KNOWN_WITHOUT_EXACT_CERTIFICATE`] saying why none is possible yet.

use std::path::Path;

use pushproof::check::check_document;
use serde_json::Value;

/// Claims without a re-verifiable certificate, and why (`(claim id,
/// reason)`). Empty: the last entry, `tol.feed.lemma1.case1-min` (a
/// universal bound on |l(e'_i)| over the vertex disks), now carries a
/// `half-interval-bound` certificate (`check::half_interval_bound`). A
/// claim whose evidence no certificate kind can re-check goes here, with
/// the reason and the follow-up.
const KNOWN_WITHOUT_EXACT_CERTIFICATE: &[(&str, &str)] = &[];

/// Every §3–§4 claim of the paper that the registry holds.
const CLAIMS: &[&str] = &[
    "tol.feed.sec3-1.membership-test",
    "tol.feed.sec3-2.stable-edge",
    "tol.feed.sec3-3.m-plus-1-plan",
    "tol.feed.sec3-4.common-push-angle",
    "tol.feed.lemma1.case1-min",
    "tol.feed.lemma2.case1-max",
    "tol.feed.lemma3.case2-bounds",
    "tol.feed.sec3-5.max-eps",
    "tol.feed.fig10.construction",
    "tol.feed.sec3-6.convexity-intuition",
    "tol.feed.table1",
    "tol.fixture.model",
    "tol.fixture.class",
    "tol.fixture.eq5",
    "tol.fixture.eq6",
    "tol.fixture.eq7",
    "tol.fixture.eq8",
    "tol.fixture.max-eps",
    "tol.fixture.fig15-convexity",
    "tol.fixture.table2",
    "tol.fixture.fig19",
];

fn bundle(id: &str) -> Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("proofs/{id}.json"));
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).expect("bundle JSON")
}

#[test]
fn every_tolerance_claim_has_a_certificate_check_accepts_or_a_known_reason() {
    for id in CLAIMS {
        let b = bundle(id);
        let certs = b["certificates"].as_array().cloned().unwrap_or_default();
        let accepted = certs
            .iter()
            .filter(|c| check_document(&c["certificate"]).is_ok_and(|r| r.is_valid()))
            .count();
        let known = KNOWN_WITHOUT_EXACT_CERTIFICATE.iter().any(|(k, _)| k == id);
        assert_eq!(
            accepted,
            certs.len(),
            "{id}: {} of {} certificates rejected",
            certs.len() - accepted,
            certs.len()
        );
        assert!(
            accepted >= 1 || known,
            "{id}: no accepted certificate and no documented reason"
        );
        assert!(
            !(known && accepted >= 1),
            "{id}: has a certificate now; remove it from KNOWN_WITHOUT_EXACT_CERTIFICATE"
        );
    }
}

#[test]
fn tolerance_fact_certificates_name_their_claim() {
    for id in CLAIMS {
        for c in bundle(id)["certificates"].as_array().into_iter().flatten() {
            let cert = &c["certificate"];
            if cert["kind"] == "tolerance-claim-facts" {
                assert_eq!(cert["claim"], *id, "{id}: certificate names another claim");
            }
        }
    }
}

/// Lemmas 1 and 2 (Eqs. 2–3) are refuted by a universal bound over the
/// vertex disks: their bundles carry the `half-interval-bound` certificate
/// of that bound, in the direction that separates it from the printed value.
#[test]
fn lemma_1_and_2_bundles_carry_their_half_interval_bound() {
    for (id, dir) in [
        ("tol.feed.lemma1.case1-min", "≥"),
        ("tol.feed.lemma2.case1-max", "≤"),
    ] {
        let b = bundle(id);
        let c = b["certificates"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|c| &c["certificate"])
            .find(|c| c["kind"] == "half-interval-bound")
            .unwrap_or_else(|| panic!("{id}: no half-interval-bound certificate"));
        assert_eq!(c["bound"]["direction"], dir, "{id}");
        assert_eq!(c["half_interval"]["case"], 1, "{id}: Lemmas 1-2 are Case 1");
        assert_eq!(
            c["bound"]["value"], b["evidence"]["instance"]["threshold"],
            "{id}: the certificate's bound is the refutation's threshold"
        );
        let r = check_document(c).expect("usable");
        assert!(r.is_valid(), "{id}: {:?}", r.violations);
    }
}

/// Fig. 19: the bundle holds the exact ε_hi member at clamp height (a),
/// verified by the fixture facts checker, defeating the design at that same
/// height (it does not load: the clamp misses it).
#[test]
fn fig19_bundle_holds_the_exact_eps_hi_member_at_height_a() {
    let b = bundle("tol.fixture.fig19");
    let certs = b["certificates"].as_array().expect("certificates");
    let a = certs
        .iter()
        .find(|c| {
            c["witness"]
                .as_str()
                .is_some_and(|w| w.starts_with("fig19-(a) H = "))
        })
        .expect("the fixture-tolerance certificate at (a)");
    let member = certs
        .iter()
        .find(|c| c["witness"] == "fig19-(a) ε_hi member")
        .expect("the ε_hi member at (a)");
    let fact = &member["certificate"]["facts"][0];
    assert_eq!(
        a["witness"].as_str().expect("witness"),
        format!(
            "fig19-(a) H = {}",
            fact["clamp_height"].as_str().expect("H")
        )
    );
    assert_eq!(fact["defeats_design"], true);
    assert_eq!(fact["load_failure"], "clamp-misses");
    let r = check_document(&member["certificate"]).expect("usable");
    assert!(r.is_valid(), "{:?}", r.violations);
}

/// A `load_failure` fact states that the polygon does not load, so it has no
/// clamp edge, arm contact or verdict: adding one beside it contradicts the
/// fact and must be rejected, not ignored (review finding on the Fig. 19
/// ε_hi member at height (a)).
#[test]
fn load_failure_fact_rejects_contradicting_load_fields() {
    let b = bundle("tol.fixture.fig19");
    let certs = b["certificates"].as_array().cloned().unwrap_or_default();
    let mut cert = certs
        .iter()
        .map(|c| c["certificate"].clone())
        .find(|c| c["facts"][0]["load_failure"].is_string())
        .expect("the Fig. 19 bundle holds the ε_hi member at (a) as a load-failure fact");
    assert!(check_document(&cert).is_ok_and(|r| r.is_valid()));
    for (field, value) in [
        ("clamp_edge", serde_json::json!(2)),
        ("contact_vertex", serde_json::json!(4)),
        ("immobilised", serde_json::json!(false)),
    ] {
        let mut t = cert.clone();
        t["facts"][0][field] = value;
        let rep = check_document(&t).expect("usable document");
        assert!(!rep.is_valid(), "{field} beside load_failure was accepted");
        let text = format!("{:?}", rep.violations);
        assert!(
            text.contains(field),
            "{field}: violation does not name it: {text}"
        );
    }
    // The stated failure must be the one the checker re-derives.
    cert["facts"][0]["load_failure"] = serde_json::json!("clamp-at-vertex");
    assert!(!check_document(&cert).expect("usable").is_valid());
}
