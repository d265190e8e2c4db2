//! Tamper tests of the trusted `com-locus-3d-approximation` checker: the
//! certificate of the exact 3D locus is accepted; changing any single exact
//! number or dropping any hint is rejected (naming the direction and field,
//! or the pair vertex), and the few edits that keep the statement true are
//! accepted for that reason.

use pushproof::check::check_document;
use pushproof::exact::Rational;
use pushproof::geom3::QPoint3;
use pushproof::locus3d::{TolerancePair3, com_locus_3d, locus_3d_certificate};
use serde_json::Value;

#[path = "support/json_tamper.rs"]
mod json_tamper;
use json_tamper::{Leaves, at, number_paths, verdict};

fn pts(v: &[[i64; 3]]) -> Vec<QPoint3> {
    v.iter()
        .map(|p| QPoint3::from_ints(p[0], p[1], p[2]))
        .collect()
}

/// An asymmetric pair: a cube inside a skewed box with one datum face.
fn pair() -> TolerancePair3 {
    let inner = pts(&[
        [-2, -2, -2],
        [2, -2, -2],
        [-2, 2, -2],
        [2, 2, -2],
        [-2, -2, 2],
        [2, -2, 2],
        [-2, 2, 2],
        [2, 2, 2],
    ]);
    let outer = pts(&[
        [-2, -3, -3],
        [4, -3, -3],
        [-2, 3, -3],
        [3, 3, -3],
        [-2, -3, 3],
        [3, -3, 4],
        [-2, 3, 3],
        [3, 4, 3],
    ]);
    TolerancePair3::from_points(&inner, &outer).unwrap()
}

fn certificate(k: usize) -> Value {
    let p = pair();
    let l = com_locus_3d(&p, k).unwrap();
    locus_3d_certificate(&p, &l).unwrap()
}

fn shifted(v: &Value, path: &[Value], by: &Rational) -> Value {
    let mut w = v.clone();
    let leaf = at(&mut w, path);
    let r = Rational::parse(leaf.as_str().unwrap()).unwrap();
    *leaf = Value::String((r + by).to_exact_string());
    w
}

fn facet_path(j: usize, field: &str) -> Vec<Value> {
    vec!["facets".into(), j.into(), field.into()]
}

#[test]
fn the_exact_3d_locus_certificate_is_accepted() {
    for k in [6usize, 14] {
        let c = certificate(k);
        let r = check_document(&c).unwrap();
        assert!(r.is_valid(), "k={k}: {:?}", r.violations);
        assert_eq!(r.kind, "com-locus-3d-approximation");
    }
}

#[test]
fn changing_any_single_exact_number_is_rejected() {
    let c = certificate(6);
    let paths = number_paths(
        &c,
        &Leaves {
            skip: &["format", "kind"],
            skip_f64_fields: false,
            json_numbers: false,
        },
    );
    assert!(paths.len() > 80, "{}", paths.len());
    for by in [
        Rational::from_frac(1, 3).unwrap(),
        Rational::from_frac(-1, 1 << 20).unwrap(),
    ] {
        for p in &paths {
            let w = shifted(&c, p, &by);
            let loosened = p.first() == Some(&Value::from("facet_slack"))
                && by.sign() == pushproof::exact::Sign::Positive;
            if loosened {
                // A larger stated slack is still a true statement.
                assert_eq!(verdict(&w).unwrap(), Vec::<String>::new());
                continue;
            }
            let v = verdict(&w).expect("still well-formed");
            assert!(!v.is_empty(), "accepted after changing {p:?} by {by}");
        }
    }
}

#[test]
fn violations_name_their_direction_field_and_vertex() {
    let c = certificate(6);
    let one = Rational::ONE;
    let cases: [(&str, usize, Rational, &str); 6] = [
        ("lo", 2, one.clone(), "direction 2 (facets[2].lo)"),
        ("hi", 4, -one.clone(), "direction 4 (facets[4].hi)"),
        ("bound", 1, -one.clone(), "direction 1 (facets[1].bound)"),
        ("bound", 3, one.clone(), "direction 3 (facets[3].bound)"),
        (
            "witness_x",
            5,
            one.clone(),
            "direction 5 (facets[5].witness_x)",
        ),
        ("lo", 0, -one.clone(), "direction 0 (facets[0].hi)"),
    ];
    for (field, j, by, want) in cases {
        let v = verdict(&shifted(&c, &facet_path(j, field), &by)).unwrap();
        assert!(v.contains(&want.to_string()), "{field} {j}: {v:?}");
    }
    let mut p = facet_path(0, "witness_centroid");
    p.push(1.into());
    let v = verdict(&shifted(&c, &p, &one)).unwrap();
    assert!(
        v.contains(&"direction 0 (facets[0].witness_centroid)".to_string()),
        "{v:?}"
    );
    // A wrong stated sign is named as such.
    let mut w = c.clone();
    w["facets"][3]["sign_f_hi"] = "positive".into();
    let v = verdict(&w).unwrap();
    assert_eq!(v, vec!["direction 3 (facets[3].sign_f_hi)".to_string()]);
}

#[test]
fn dropping_any_hint_or_facet_is_rejected() {
    let c = certificate(6);
    for j in 0..6 {
        for field in [
            "lo",
            "hi",
            "sign_f_lo",
            "sign_f_hi",
            "bound",
            "witness_x",
            "witness_centroid",
        ] {
            let mut w = c.clone();
            w["facets"][j].as_object_mut().unwrap().remove(field);
            assert!(verdict(&w).is_none(), "facet {j}: {field} dropped");
        }
    }
    for key in ["bits", "facet_slack", "directions", "facets", "pair"] {
        let mut w = c.clone();
        w.as_object_mut().unwrap().remove(key);
        assert!(verdict(&w).is_none(), "{key} dropped");
    }
    // Dropping a direction with its facet: the rest no longer positively spans.
    for j in 0..6 {
        let mut w = c.clone();
        w["facets"].as_array_mut().unwrap().remove(j);
        w["directions"].as_array_mut().unwrap().remove(j);
        let v = verdict(&w).unwrap();
        assert!(
            v.contains(&"directions".to_string()),
            "facet {j} dropped: {v:?}"
        );
    }
    // Dropping an extreme vertex of either polytope changes every witness.
    for key in ["inner", "outer"] {
        for i in 0..c["pair"][key].as_array().unwrap().len() {
            let mut w = c.clone();
            w["pair"][key].as_array_mut().unwrap().remove(i);
            let v = verdict(&w).unwrap();
            assert!(!v.is_empty(), "{key} vertex {i} dropped");
        }
    }
}

#[test]
fn loosening_edits_are_accepted_for_the_right_reason() {
    let c = certificate(6);
    // A lower bits (a coarser stated precision) is still true.
    let mut w = c.clone();
    w["bits"] = Value::from(c["bits"].as_u64().unwrap() - 1);
    assert_eq!(verdict(&w).unwrap(), Vec::<String>::new());
    // A non-extreme vertex added to P_E (its centroid) changes nothing.
    let mut w = c.clone();
    let pe = pair().outer().centroid().clone();
    w["pair"]["outer"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!([
            pe.x.to_exact_string(),
            pe.y.to_exact_string(),
            pe.z.to_exact_string()
        ]));
    assert_eq!(verdict(&w).unwrap(), Vec::<String>::new());
}

#[test]
fn containment_and_spanning_are_decided_by_the_checker() {
    let c = certificate(6);
    let mut w = c.clone();
    w["pair"]["inner"][0] = serde_json::json!(["-9", "-2", "-2"]);
    let v = verdict(&w).unwrap();
    assert!(v.contains(&"pair.inner vertex 0".to_string()), "{v:?}");
    // Fold every direction into the half-space z ≥ 0.
    let mut w = c.clone();
    for j in 0..6 {
        let z = Rational::parse(w["directions"][j][2].as_str().unwrap()).unwrap();
        w["directions"][j][2] = z.abs().to_exact_string().into();
    }
    let v = verdict(&w).unwrap();
    assert!(v.contains(&"directions".to_string()), "{v:?}");
    // A zero direction.
    let mut w = c.clone();
    w["directions"][2] = serde_json::json!(["0", "0", "0"]);
    let v = verdict(&w).unwrap();
    assert!(
        v.contains(&"direction 2 (directions[2])".to_string()),
        "{v:?}"
    );
    // A flat outer polytope.
    let mut w = c.clone();
    w["pair"]["outer"] = serde_json::json!([
        ["0", "0", "0"],
        ["1", "0", "0"],
        ["0", "1", "0"],
        ["1", "1", "0"]
    ]);
    let v = verdict(&w).unwrap();
    assert_eq!(v, vec!["pair.outer".to_string()]);
}
