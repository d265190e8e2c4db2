//! Tamper tests of the `tolerance-claim-facts` certificates committed in
//! `proofs/` (shape-tolerance paper §3–§4): every asserted number, flag or
//! relation changed ⇒ rejected, naming the fact; every field dropped ⇒
//! rejected or unusable, except the documented optional ones; instance
//! numbers changed ⇒ rejected naming the fact, or accepted for one of the
//! stated reasons in [`INSTANCE_ACCEPT_REASONS`].

use std::path::Path;

use pushproof::check::check_document;
use pushproof::exact::Rational;
use serde_json::Value;

#[path = "support/json_tamper.rs"]
mod json_tamper;
use json_tamper::{at, leaf_paths};

/// The claims whose bundles hold `tolerance-claim-facts` certificates.
const CLAIMS: &[&str] = &[
    "tol.feed.sec3-1.membership-test",
    "tol.feed.sec3-2.stable-edge",
    "tol.feed.lemma3.case2-bounds",
    "tol.feed.fig10.construction",
    "tol.feed.sec3-6.convexity-intuition",
    "tol.fixture.model",
    "tol.fixture.eq5",
    "tol.fixture.eq6",
    "tol.fixture.eq7",
    "tol.fixture.eq8",
    "tol.fixture.fig15-convexity",
    "tol.fixture.fig19",
];

/// Keys whose values are *asserted* quantities (recomputed by the checker):
/// any change must be rejected, except a widening of a bound in the stated
/// direction ([`WIDENING`]).
const ASSERTED: &[&str] = &[
    "empty_arcs",
    "union_nonempty",
    "member",
    "stable",
    "j",
    "k",
    "half_interval_hi",
    "printed_min_lower_bound",
    "half_lo",
    "half_hi",
    "relations",
    "ends",
    "interior_below_ends",
    "clamp_edge",
    "contact_vertex",
    "x3",
    "printed_condition",
    "immobilised",
    "load_failure",
    "defeats_design",
    "x3_monotone",
    "eq5_printed_denominator",
    "eq5_corrected",
    "eq6_x3",
    "eq7_printed",
    "eq8",
];

/// `(key, direction)`: moving this asserted bound in this direction keeps
/// it true (a wider enclosure is still an enclosure; a larger upper bound on
/// the member's half-interval, or a smaller lower bound on the printed
/// minimum, is still a valid bound), so acceptance is correct *if the
/// contradiction survives*; rejection is equally fine.
const WIDENING: &[(&str, i8)] = &[
    ("half_lo", -1),
    ("half_hi", 1),
    ("half_interval_hi", 1),
    ("printed_min_lower_bound", -1),
];

/// Why a changed *instance* number (a coordinate, ε, t, λ, a height) may be
/// accepted: the changed instance still satisfies what the certificate
/// asserts, so it is still a valid certificate of the claim.
const INSTANCE_ACCEPT_REASONS: &[(&str, &str)] = &[
    (
        "membership-arcs",
        "a slightly moved candidate vertex or ε keeps every arc's emptiness: still a non-member the printed test accepts",
    ),
    (
        "stable-edges",
        "the §3.2 identity holds for every part: a moved outline vertex that keeps the stable set is still an instance",
    ),
    (
        "lemma3-instance",
        "a slightly moved member point that stays in its disk still has its half-interval below the printed minimum",
    ),
    (
        "half-interval-path",
        "a t moved inside (0, 1) keeps the order of the samples",
    ),
    (
        "fixture-immobilisation",
        "a vertex that touches no contact (or the design / box class slack) leaves every asserted quantity unchanged",
    ),
    (
        "fixture-segment",
        "a base vertex that touches no contact leaves every sample's x₃ and verdict unchanged",
    ),
    (
        "fig17-equations",
        "v₁.x, v₂.x and v_p.x do not enter x₃ or Eqs. 5–8",
    ),
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn facts_certificates() -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for id in CLAIMS {
        let text = std::fs::read_to_string(root().join(format!("proofs/{id}.json")))
            .unwrap_or_else(|e| panic!("proofs/{id}.json: {e}"));
        let bundle: Value = serde_json::from_str(&text).expect("bundle JSON");
        let certs: Vec<Value> = bundle["certificates"]
            .as_array()
            .expect("certificates")
            .iter()
            .map(|c| c["certificate"].clone())
            .filter(|c| c["kind"] == "tolerance-claim-facts")
            .collect();
        assert!(
            !certs.is_empty(),
            "{id}: no tolerance-claim-facts certificate"
        );
        out.extend(certs.into_iter().map(|c| (id.to_string(), c)));
    }
    out
}

/// `Some(true)` valid, `Some(false)` invalid naming `fact {i}`, `None` unusable.
fn verdict(doc: &Value, fact: usize) -> Option<bool> {
    let r = check_document(doc).ok()?;
    if r.is_valid() {
        return Some(true);
    }
    let tag = format!("fact {fact} ");
    assert!(
        r.violations.iter().all(|v| v.location.starts_with(&tag)),
        "violations must name fact {fact}: {:?}",
        r.violations
    );
    Some(false)
}

/// Every leaf path under a fact outside its `fact` tag and `null`s, with
/// its top-level key.
fn leaves(fact: &Value) -> Vec<(Vec<Value>, String)> {
    leaf_paths(fact)
        .into_iter()
        .filter_map(|p| {
            let top = p[0].as_str()?.to_string();
            let null = at(&mut fact.clone(), &p).is_null();
            (top != "fact" && !null).then_some((p, top))
        })
        .collect()
}

/// The changed values of a leaf, each with its direction (+1 / −1 / 0).
fn mutations(v: &Value) -> Vec<(Value, i8)> {
    let d = Rational::from_frac(1, 1000).expect("1/1000");
    match v {
        Value::Bool(b) => vec![(Value::Bool(!b), 0)],
        Value::Number(n) => n
            .as_u64()
            .map(|u| vec![(Value::from(u + 1), 1)])
            .unwrap_or_default(),
        Value::String(s) => match s.as_str() {
            "<" => vec![(">".into(), 0), ("=".into(), 0)],
            ">" => vec![("<".into(), 0), ("=".into(), 0)],
            "=" => vec![("<".into(), 0)],
            _ => match Rational::parse(s) {
                Ok(x) => vec![
                    ((&x + &d).to_exact_string().into(), 1),
                    ((&x - &d).to_exact_string().into(), -1),
                ],
                Err(_) => Vec::new(),
            },
        },
        _ => Vec::new(),
    }
}

#[test]
fn committed_tolerance_claim_facts_certificates_are_valid() {
    for (id, c) in facts_certificates() {
        let r = check_document(&c).expect("usable");
        assert!(r.is_valid(), "{id}: {:?}", r.violations);
    }
}

#[test]
fn tolerance_claim_facts_any_single_change_is_rejected_or_accepted_for_a_stated_reason() {
    let mut rejected = 0usize;
    let mut accepted_instance = 0usize;
    for (id, cert) in facts_certificates() {
        let facts = cert["facts"].as_array().expect("facts").clone();
        // Large fact lists (nine parts) are sampled: every 5th leaf.
        for (fi, fact) in facts.iter().enumerate() {
            let tag = fact["fact"].as_str().expect("tag").to_string();
            let ls = leaves(fact);
            let stride = if tag == "stable-edges" { 7 } else { 1 };
            let mut instance_rejected = 0usize;
            for (path, top) in ls.iter().step_by(stride) {
                let original = at(&mut fact.clone(), path).clone();
                for (m, dir) in mutations(&original) {
                    let mut doc = cert.clone();
                    let mut p = vec![Value::from("facts"), Value::from(fi)];
                    p.extend(path.iter().cloned());
                    *at(&mut doc, &p) = m.clone();
                    let v = verdict(&doc, fi);
                    let asserted = ASSERTED.contains(&top.as_str());
                    match v {
                        Some(true) if asserted => assert!(
                            WIDENING.contains(&(top.as_str(), dir)),
                            "{id} fact {fi} ({tag}): asserted {path:?} changed to {m} was accepted"
                        ),
                        Some(true) => {
                            assert!(
                                INSTANCE_ACCEPT_REASONS.iter().any(|(t, _)| *t == tag),
                                "{id} fact {fi}: no stated reason for accepting {path:?} = {m}"
                            );
                            accepted_instance += 1;
                        }
                        _ => {
                            rejected += 1;
                            if !asserted {
                                instance_rejected += 1;
                            }
                        }
                    }
                }
            }
            // `stable-edges` is an identity true for every part: a moved
            // outline vertex may keep the stable set (see the reasons).
            assert!(
                instance_rejected > 0 || tag == "stable-edges",
                "{id} fact {fi} ({tag}): no instance change was rejected — the checker ignores the instance"
            );
        }
    }
    assert!(
        rejected > 100,
        "only {rejected} rejections ({accepted_instance} accepted)"
    );
}

/// Fields whose absence is accepted: optional assertions / annotations.
const OPTIONAL: &[&str] = &[
    "interior_below_ends",
    "printed_condition",
    "design",
    "nominal",
];

#[test]
fn tolerance_claim_facts_dropping_a_field_is_rejected_unless_optional() {
    for (id, cert) in facts_certificates() {
        let facts = cert["facts"].as_array().expect("facts").clone();
        for (fi, fact) in facts.iter().enumerate() {
            for key in fact.as_object().expect("object").keys() {
                let mut doc = cert.clone();
                doc["facts"][fi]
                    .as_object_mut()
                    .expect("object")
                    .remove(key);
                let v = verdict(&doc, fi);
                if v == Some(true) {
                    assert!(
                        OPTIONAL.contains(&key.as_str()),
                        "{id} fact {fi}: dropping `{key}` was accepted"
                    );
                }
            }
        }
    }
}
