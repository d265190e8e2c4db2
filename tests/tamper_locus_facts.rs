//! Tamper tests of the trusted `locus-facts-2d` checker
//! (`src/check/locus_facts.rs`) on committed claim certificates
//! (`proofs/<id>.json`, kept in sync by `tests/artifacts_in_sync.rs`):
//! every listed §4 (2D) claim's bundle holds at least one `locus-facts-2d`
//! certificate that `check` accepts; changing any single exact number is
//! rejected with a violation naming the fact (or the document is unusable),
//! except the few edits that keep every fact true, accepted for that
//! stated reason; dropping a fact or a polygon is rejected.

use pushproof::check::check_document;
use pushproof::exact::Rational;
use serde_json::Value;

#[path = "support/json_tamper.rs"]
mod json_tamper;
use json_tamper::{Leaves, at, number_paths, verdict};

/// The 2D §3–§4 claims whose bundles had no certificate before this kind.
const CLAIMS: [&str; 19] = [
    "locus.thm5.def1-fatness-2d",
    "locus.sec4.1.pe-within-offset",
    "locus.sec4.1.areas-centroids",
    "locus.sec4.1.q-exceeds-pi",
    "locus.sec4.1.com-beyond-l4",
    "locus.sec4.2.comb-fatness",
    "locus.sec4.2.pe-within-offset",
    "locus.sec4.2.centroid-zero",
    "locus.sec4.2.q-more-than-half",
    "locus.sec4.2.q-less-than-pi",
    "locus.sec4.2.q-centroid-beyond-l4",
    "locus.sec4.2.com-beyond-l16",
    "locus.lemma3.steiner-2d",
    "locus.lemma4.chord-ratio-2d",
    "locus.lemma4.triangles-attain",
    "locus.lemma4.distance-2d",
    "locus.thm5.proof-steps-2d",
    "locus.thm5.tightness-2d",
    "locus.sec4.necessity",
];

fn bundle(id: &str) -> Vec<Value> {
    let path = format!("{}/proofs/{id}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let v: Value = serde_json::from_str(&text).unwrap();
    v["certificates"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["certificate"].clone())
        .filter(|c| c["kind"] == "locus-facts-2d")
        .collect()
}

fn first(id: &str) -> Value {
    bundle(id).into_iter().next().unwrap()
}

fn changed(v: &Value, path: &[Value]) -> Value {
    let mut w = v.clone();
    let leaf = at(&mut w, path);
    *leaf = match &*leaf {
        Value::Number(n) => Value::from(n.as_u64().unwrap_or(0) + 1),
        Value::String(s) => {
            let r = Rational::parse(s).unwrap();
            Value::String((r + Rational::from_frac(1, 3).unwrap()).to_exact_string())
        }
        x => x.clone(),
    };
    w
}

fn key(p: &Value) -> String {
    match p {
        Value::String(s) => s.clone(),
        x => x.to_string(),
    }
}

fn point(v: &Value) -> (Rational, Rational) {
    let c = |i: usize| Rational::parse(v[i].as_str().unwrap()).unwrap();
    (c(0), c(1))
}

fn cross(o: &(Rational, Rational), a: &(Rational, Rational), b: &(Rational, Rational)) -> Rational {
    (&a.0 - &o.0) * (&b.1 - &o.1) - (&a.1 - &o.1) * (&b.0 - &o.0)
}

/// For an edit of vertex `path[3]` of a polygon `K…` (path `polygons/K…/
/// outline/i/coord`): whether the hull of the vertex before and after the
/// edit and its two neighbours misses the convex polygon `P`.
fn far_from_p(c: &Value, path: &[Value]) -> bool {
    let Some(p) = c["polygons"]["P"]["outline"].as_array() else {
        return false;
    };
    let k = c["polygons"][path[1].as_str().unwrap()]["outline"]
        .as_array()
        .unwrap();
    let i = path[3].as_u64().unwrap() as usize;
    let m = k.len();
    let edited = changed(c, path);
    let moved = &edited["polygons"][path[1].as_str().unwrap()]["outline"][i];
    let pts = [
        point(&k[(i + m - 1) % m]),
        point(&k[i]),
        point(moved),
        point(&k[(i + 1) % m]),
    ];
    let p: Vec<_> = p.iter().map(point).collect();
    // Two convex sets are disjoint iff a line along an edge of one leaves
    // that set on one closed side and the other strictly on the other side;
    // try every line through two points of either set.
    let separates = |x: &[(Rational, Rational)], y: &[(Rational, Rational)]| {
        x.iter().enumerate().any(|(i, a)| {
            x.iter().skip(i + 1).any(|b| {
                a != b && {
                    let side = |q: &(Rational, Rational)| cross(a, b, q);
                    (x.iter().all(|q| side(q) >= Rational::ZERO)
                        && y.iter().all(|q| side(q) < Rational::ZERO))
                        || (x.iter().all(|q| side(q) <= Rational::ZERO)
                            && y.iter().all(|q| side(q) > Rational::ZERO))
                }
            })
        })
    };
    separates(&p, &pts) || separates(&pts, &p)
}

/// Edits that keep every fact true, and why.
fn accepted_for_a_reason(c: &Value, path: &[Value]) -> Option<&'static str> {
    let keys: Vec<String> = path.iter().map(key).collect();
    let n = keys.len();
    if keys == ["bits"] {
        return Some("a higher precision gives enclosures inside the stated ones");
    }
    // A vertex of a sampled ball polygon `K…` moved far from P: K enters
    // only through `K ⊆ B` (recomputed by the checker on the edited
    // certificate) and `V(P ∩ K)`. K changes only inside the hull of the
    // vertex before and after the edit and its two neighbours; if that hull
    // misses the convex P, P ∩ K is the same polygon.
    if n == 5 && keys[0] == "polygons" && keys[1].starts_with('K') && far_from_p(c, path) {
        return Some("a vertex of K moved where its neighbourhood misses P: P ∩ K is unchanged");
    }
    // A vertex of a triangle moved: every triangle's vertex chords are its
    // medians, which the centroid divides 2 : 1, so both Lemma 4 facts
    // (chord at vertex 0 = maximum = 2/3) stay true. Only while the outline
    // stays a triangle, which the change of one coordinate keeps.
    if c["instance"] == "triangle"
        && keys.first().is_some_and(|k| k == "polygons")
        && c["facts"].as_array().is_some_and(|f| {
            f.iter()
                .all(|f| f["says"].as_str().is_some_and(|s| s.contains("2/3")))
        })
    {
        return Some("every triangle's vertex chords are medians, divided 2 : 1 at the centroid");
    }
    // [..., "values", side, 1]: the upper end of a stated enclosure, raised.
    if n >= 3 && keys[n - 3] == "values" && keys[n - 1] == "1" {
        return Some("a wider stated enclosure is still a true enclosure");
    }
    // The direction of a P*/Q⁺ split at x = 0 scaled by a positive factor
    // along the axis: the same half-planes.
    if n >= 2 && keys[n - 2] == "u" && keys[n - 1] == "0" {
        let mut parent = c.clone();
        let region = at(&mut parent, &path[..n - 2]).clone();
        if region["x"] == "0" {
            return Some("⟨u, p⟩ ≥ 0 is the same half-plane for u scaled by 4/3");
        }
    }
    // The y-weight of the direction of an `xc` on the thin box (symmetric
    // about the x-axis: its Q⁺ and P* have centroid y = 0).
    if n >= 3
        && keys[n - 2] == "2"
        && keys[n - 1] == "1"
        && c["claim"]
            .as_str()
            .is_some_and(|id| id.starts_with("locus.sec4.1."))
    {
        return Some("the region's centroid has y = 0, so ⟨u, c⟩ ignores u's y-weight");
    }
    // An offset-cover cell assigned another edge that is also within ε.
    if n >= 2 && keys[n - 2] == "edge" {
        return Some("the cell is also within ε of the next edge (checked)");
    }
    // A chord index moved to a vertex with the same chord ratio.
    if keys.last().is_some_and(|k| k == "2") && n >= 2 && keys[n - 2] == "left" {
        return Some("the chord at the next vertex has the same (maximal) ratio by symmetry");
    }
    None
}

#[test]
fn every_listed_claim_bundle_holds_an_accepted_locus_facts_certificate() {
    for id in CLAIMS {
        let certs = bundle(id);
        assert!(!certs.is_empty(), "{id}: no locus-facts-2d certificate");
        for c in certs {
            let r = check_document(&c).unwrap();
            assert!(r.is_valid(), "{id}: {:?}", r.violations);
            assert_eq!(c["claim"], id);
        }
    }
}

#[test]
fn changing_any_single_number_is_rejected_or_accepted_for_a_stated_reason() {
    for id in [
        "locus.sec4.1.q-exceeds-pi",
        "locus.sec4.1.areas-centroids",
        "locus.sec4.2.pe-within-offset",
        "locus.sec4.2.q-less-than-pi",
        "locus.lemma3.steiner-2d",
        "locus.lemma4.chord-ratio-2d",
        "locus.thm5.def1-fatness-2d",
    ] {
        let c = first(id);
        let paths = number_paths(
            &c,
            &Leaves {
                skip: &["format", "kind", "says", "claim", "instance"],
                skip_f64_fields: false,
                json_numbers: true,
            },
        );
        assert!(paths.len() > 10, "{id}: {}", paths.len());
        for p in &paths {
            let w = changed(&c, p);
            let Some(v) = verdict(&w) else { continue };
            if v.is_empty() {
                assert!(
                    accepted_for_a_reason(&c, p).is_some(),
                    "{id}: accepted after changing {p:?}"
                );
            } else if p.first().is_some_and(|k| k == "facts") {
                let k = p[1].as_u64().unwrap();
                assert!(
                    v.iter().any(|l| l.starts_with(&format!("fact {k} "))),
                    "{id}: changing {p:?} gave {v:?}, not naming fact {k}"
                );
            }
        }
    }
}

#[test]
fn a_refuting_fact_names_its_fact_and_the_quantity() {
    let c = first("locus.sec4.1.q-exceeds-pi");
    let facts = c["facts"].as_array().unwrap();
    let k = facts
        .iter()
        .position(|f| f["says"].as_str().unwrap_or("").starts_with("REFUTES"))
        .unwrap();
    // Turn the refutation around: the printed inequality is false here.
    let mut w = c.clone();
    w["facts"][k]["op"] = Value::from(">");
    let r = check_document(&w).unwrap();
    assert!(!r.is_valid());
    assert!(
        r.violations
            .iter()
            .any(|x| x.location == format!("fact {k} (compare)"))
    );
}

#[test]
fn dropping_a_fact_or_a_polygon_is_rejected() {
    for id in [
        "locus.sec4.1.q-exceeds-pi",
        "locus.sec4.2.pe-within-offset",
        "locus.lemma3.steiner-2d",
    ] {
        let c = first(id);
        for k in 0..c["facts"].as_array().unwrap().len() {
            let mut w = c.clone();
            w["facts"].as_array_mut().unwrap().remove(k);
            let v = verdict(&w);
            assert!(v.is_none_or(|v| !v.is_empty()), "{id}: fact {k} dropped");
        }
        for name in c["polygons"].as_object().unwrap().keys() {
            let mut w = c.clone();
            w["polygons"].as_object_mut().unwrap().remove(name);
            let v = verdict(&w);
            assert!(
                v.is_none_or(|v| !v.is_empty()),
                "{id}: polygon {name} dropped"
            );
        }
    }
}
