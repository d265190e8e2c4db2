//! Tamper tests of the trusted `com-locus-approximation` checker: a
//! certificate from the exact locus is accepted; changing any single exact
//! number, dropping any facet, vertex or hole is rejected (with the
//! location), and the few edits that keep the statement true are accepted
//! for that reason.

use pushproof::check::check_document;
use pushproof::exact::Rational;
use pushproof::geom::{QPoint, QRegion};
use pushproof::locus::{com_locus, locus_certificate};
use serde_json::Value;

#[path = "support/json_tamper.rs"]
mod json_tamper;
use json_tamper::{Leaves, at, number_paths, verdict};

fn square(cx: i64, cy: i64, h: i64) -> Vec<QPoint> {
    vec![
        QPoint::from_ints(cx - h, cy - h),
        QPoint::from_ints(cx + h, cy - h),
        QPoint::from_ints(cx + h, cy + h),
        QPoint::from_ints(cx - h, cy + h),
    ]
}

/// A non-convex pair with a hole in each region.
fn pair() -> (QRegion, QRegion) {
    (
        QRegion {
            outline: square(0, 0, 8),
            holes: vec![square(1, 0, 5)],
        },
        QRegion {
            outline: square(0, 0, 10),
            holes: vec![square(1, 0, 3)],
        },
    )
}

fn certificate(k: usize) -> Value {
    let (i, o) = pair();
    let l = com_locus(&i, &o, k).unwrap();
    locus_certificate(&i, &o, &l)
}

fn shifted(v: &Value, path: &[Value], by: &Rational) -> Value {
    let mut w = v.clone();
    let leaf = at(&mut w, path);
    let r = Rational::parse(leaf.as_str().unwrap()).unwrap();
    *leaf = Value::String((r + by).to_exact_string());
    w
}

#[test]
fn the_exact_locus_certificate_is_accepted() {
    for k in [3usize, 4, 6, 16] {
        let c = certificate(k);
        let r = check_document(&c).unwrap();
        assert!(r.is_valid(), "k={k}: {:?}", r.violations);
    }
}

#[test]
fn changing_any_single_exact_number_is_rejected() {
    let c = certificate(6);
    let paths = number_paths(
        &c,
        &Leaves {
            skip: &["format", "kind"],
            skip_f64_fields: true,
            json_numbers: false,
        },
    );
    assert!(paths.len() > 100, "{}", paths.len());
    let third = Rational::from_frac(1, 3).unwrap();
    for p in &paths {
        let w = shifted(&c, p, &third);
        if let Some(v) = verdict(&w) {
            assert!(!v.is_empty(), "accepted after changing {p:?}");
        }
    }
}

#[test]
fn violations_name_their_direction_and_vertex() {
    let c = certificate(6);
    let one = Rational::ONE;
    let v = verdict(&shifted(
        &c,
        &["facets".into(), 2.into(), "lo".into()],
        &one,
    ))
    .unwrap();
    assert!(v.contains(&"direction 2".to_string()), "{v:?}");
    let v = verdict(&shifted(
        &c,
        &["facets".into(), 4.into(), "hi".into()],
        &-one.clone(),
    ))
    .unwrap();
    assert!(v.contains(&"direction 4".to_string()), "{v:?}");
    let v = verdict(&shifted(&c, &["outer".into(), 1.into(), 0.into()], &one)).unwrap();
    assert!(v.iter().any(|l| l.starts_with("outer ")), "{v:?}");
    let v = verdict(&shifted(&c, &["inner".into(), 3.into(), 1.into()], &one)).unwrap();
    assert!(v.iter().any(|l| l.starts_with("inner")), "{v:?}");
    let v = verdict(&shifted(
        &c,
        &[
            "facets".into(),
            0.into(),
            "witness_centroid".into(),
            0.into(),
        ],
        &one,
    ))
    .unwrap();
    assert!(v.contains(&"direction 0".to_string()), "{v:?}");
}

#[test]
fn dropping_a_facet_vertex_or_hole_is_rejected() {
    let c = certificate(6);
    for j in 0..6 {
        let mut w = c.clone();
        w["facets"].as_array_mut().unwrap().remove(j);
        w["directions"].as_array_mut().unwrap().remove(j);
        let v = verdict(&w).unwrap();
        assert!(!v.is_empty(), "facet {j} dropped");
    }
    for key in ["outer", "inner"] {
        for i in 0..c[key].as_array().unwrap().len() {
            let mut w = c.clone();
            w[key].as_array_mut().unwrap().remove(i);
            let v = verdict(&w).unwrap();
            assert!(!v.is_empty(), "{key} vertex {i} dropped");
        }
    }
    for r in ["inner", "outer"] {
        let mut w = c.clone();
        w["pair"][r]["holes"] = Value::Array(vec![]);
        assert!(!verdict(&w).unwrap().is_empty(), "{r} hole dropped");
    }
    // Only one facet's data dropped: unusable (counts differ).
    let mut w = c.clone();
    w["facets"].as_array_mut().unwrap().pop();
    assert!(verdict(&w).is_none());
}

#[test]
fn loosening_edits_are_accepted_for_the_right_reason() {
    let c = certificate(6);
    // A lower lo is still a lower bound of m_j (F(lo) > 0 still holds).
    let third = Rational::from_frac(1, 3).unwrap();
    for j in 0..6 {
        let w = shifted(
            &c,
            &["facets".into(), j.into(), "lo".into()],
            &-third.clone(),
        );
        assert_eq!(verdict(&w).unwrap(), Vec::<String>::new());
    }
    // Human-only fields are not part of the statement.
    let mut w = c.clone();
    w["facets"][0]["m_f64"] = Value::from(123.0);
    w["outer_area_f64"] = Value::from(-1.0);
    assert_eq!(verdict(&w).unwrap(), Vec::<String>::new());
}

#[test]
fn containment_is_decided_by_the_checker() {
    // A hole in P_E strictly inside P_I (P_I ⊄ P_E): named by its ring edge.
    let c = certificate(4);
    let mut w = c.clone();
    w["pair"]["outer"]["holes"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!([
            ["-7", "-7"],
            ["-7", "-6"],
            ["-6", "-6"],
            ["-6", "-7"]
        ]));
    let v = verdict(&w).unwrap();
    assert!(
        v.iter().any(|l| l.starts_with("pair.outer.holes[1] edge")),
        "{v:?}"
    );
    // An inner vertex pushed outside P_E.
    let mut w = c.clone();
    w["pair"]["inner"]["outline"][2] = serde_json::json!(["11", "8"]);
    let v = verdict(&w).unwrap();
    assert!(
        v.iter().any(|l| l.starts_with("pair.inner.outline edge")),
        "{v:?}"
    );
}

#[test]
fn directions_must_positively_span() {
    let c = certificate(4);
    // Directions 0 and 1 replaced by direction 2's opposite... drop to a half-plane set.
    let mut w = c.clone();
    for j in 0..4 {
        let d = w["directions"][j].clone();
        let y = Rational::parse(d[1].as_str().unwrap()).unwrap();
        let x = Rational::parse(d[0].as_str().unwrap()).unwrap();
        // Fold every direction into the upper half plane y ≥ 0.
        w["directions"][j] = serde_json::json!([x.to_exact_string(), y.abs().to_exact_string()]);
    }
    let v = verdict(&w).unwrap();
    assert!(v.iter().any(|l| l.starts_with("direction")), "{v:?}");
}
