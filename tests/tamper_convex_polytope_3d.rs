//! Tamper tests of the trusted `convex-polytope-3d` checker (Lemma 3 and
//! Lemma 4 with `d = 3`, paper §4.3): the certificates of the cube, the
//! square pyramid (the cone attaining the chord bound 3/4) and a random hull
//! are accepted; changing any single number or dropping any field is
//! rejected, naming its location; the few edits that keep every fact true
//! (another diametral pair or farthest vertex of a symmetric polytope, a
//! neighbouring precision, the polytope's label) are accepted for that
//! reason.

use pushproof::check::check_document;
use pushproof::exact::Rational;
use pushproof::geom3::chord::{max_chord_ratio, ray_exit};
use pushproof::geom3::{ConvexPolytope, QPoint3};
use pushproof::locus3d::convex_polytope_certificate;
use serde_json::Value;

#[path = "support/json_tamper.rs"]
mod json_tamper;
use json_tamper::{Leaves, at, node_paths, number_paths, verdict};

const LEMMA3: &str = "locus.lemma3.steiner-3d";
const CHORD: &str = "locus.lemma4.chord-ratio-3d";
const DISTANCE: &str = "locus.lemma4.centroid-distance-3d";

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap()
}

fn poly(v: &[[i64; 3]]) -> ConvexPolytope {
    let pts: Vec<QPoint3> = v
        .iter()
        .map(|p| QPoint3::from_ints(p[0], p[1], p[2]))
        .collect();
    ConvexPolytope::from_points(&pts, "test").unwrap()
}

fn cube() -> ConvexPolytope {
    poly(&[
        [-1, -1, -1],
        [1, -1, -1],
        [-1, 1, -1],
        [1, 1, -1],
        [-1, -1, 1],
        [1, -1, 1],
        [-1, 1, 1],
        [1, 1, 1],
    ])
}

fn pyramid() -> ConvexPolytope {
    poly(&[[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [0, 0, 2]])
}

/// An asymmetric hull (7 vertices, no symmetry).
fn skew() -> ConvexPolytope {
    poly(&[
        [0, 0, 0],
        [5, 1, 0],
        [1, 4, 1],
        [2, 1, 6],
        [4, 4, 3],
        [-1, 2, 3],
        [3, -2, 2],
    ])
}

fn cert(p: &ConvexPolytope, claim: &str) -> Value {
    let eps = [q(1, 10), q(1, 2), q(2, 1)];
    convex_polytope_certificate(p, "p", claim, &eps, 80).unwrap()
}

fn all_certs() -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for (name, p) in [("cube", cube()), ("pyramid", pyramid()), ("skew", skew())] {
        for claim in [LEMMA3, CHORD, DISTANCE] {
            out.push((format!("{name} / {claim}"), cert(&p, claim)));
        }
    }
    out
}

fn rejected(v: &Value) -> bool {
    verdict(v).is_none_or(|l| !l.is_empty())
}

fn text(path: &[Value]) -> String {
    path.iter()
        .map(|k| match k {
            Value::String(s) => s.clone(),
            other => other.to_string(),
        })
        .collect::<Vec<_>>()
        .join(".")
}

fn rational_at(v: &Value, path: &[Value]) -> Rational {
    let mut v = v.clone();
    Rational::parse(at(&mut v, path).as_str().unwrap()).unwrap()
}

fn vertex(v: &Value, i: usize) -> [Rational; 3] {
    let p = &v["polytope"]["vertices"][i];
    [0, 1, 2].map(|k| Rational::parse(p[k].as_str().unwrap()).unwrap())
}

fn d2(a: &[Rational; 3], b: &[Rational; 3]) -> Rational {
    (0..3).fold(Rational::ZERO, |s, k| {
        let d = &a[k] - &b[k];
        s + &d * &d
    })
}

/// A face's plane `(normal, offset)` edited into a positive multiple of
/// itself (e.g. the normal's only nonzero component scaled when the offset
/// is 0): the same plane and the same half-space, so every fact is unchanged.
fn same_plane(orig: &Value, edited: &Value, path: &[Value]) -> bool {
    let p = text(path);
    let Some(rest) = p.strip_prefix("polytope.faces.") else {
        return false;
    };
    let Some(f) = rest.split('.').next().and_then(|x| x.parse::<usize>().ok()) else {
        return false;
    };
    let plane = |v: &Value| -> Vec<Rational> {
        let face = &v["polytope"]["faces"][f];
        let mut out: Vec<Rational> = (0..3)
            .map(|k| Rational::parse(face["normal"][k].as_str().unwrap()).unwrap())
            .collect();
        out.push(Rational::parse(face["offset"].as_str().unwrap()).unwrap());
        out
    };
    let (a, b) = (plane(orig), plane(edited));
    let Some(k) = a
        .iter()
        .zip(&b)
        .find(|(x, _)| !x.is_zero())
        .map(|(x, y)| y / x)
    else {
        return false;
    };
    k > Rational::ZERO && a.iter().zip(&b).all(|(x, y)| &(x * &k) == y)
}

/// An integer edit that keeps every fact true, with the reason; `None` if
/// the edit must be rejected.
fn integer_edit_keeps_facts(orig: &Value, edited: &Value, path: &[Value]) -> Option<&'static str> {
    let p = text(path);
    if p == "bits" {
        // A precision label: accepted only while every stated enclosure is
        // within the tolerance 2^(16 − bits)(1 + |·|) of the new precision.
        let b = edited["bits"].as_u64()?;
        let tol = Rational::pow2(16 - b as i32);
        let mut ok = (32..=512).contains(&b);
        let mut stack = vec![orig.clone()];
        while let Some(v) = stack.pop() {
            match v {
                Value::Array(a)
                    if a.len() == 2 && a.iter().all(Value::is_string) && !a.is_empty() =>
                {
                    let lo = Rational::parse(a[0].as_str()?).ok()?;
                    let hi = Rational::parse(a[1].as_str()?).ok()?;
                    let mag = Rational::max(&lo.abs(), &hi.abs());
                    ok &= &hi - &lo <= &tol * &(Rational::ONE + mag);
                }
                Value::Array(a) => stack.extend(a),
                Value::Object(m) => stack.extend(m.into_iter().map(|(_, x)| x)),
                _ => {}
            }
        }
        return ok.then_some(
            "a precision label: the stated enclosures still contain the recomputed ones and are within 2^(16 − bits)(1 + |·|)",
        );
    }
    let n = orig["polytope"]["vertices"].as_array()?.len();
    let c: [Rational; 3] = [0, 1, 2]
        .map(|k| Rational::parse(orig["polytope"]["centroid"][k].as_str().unwrap()).unwrap());
    if p == "distance.farthest_vertex" {
        let k = edited["distance"]["farthest_vertex"].as_u64()? as usize;
        let max = rational_at(orig, &[Value::from("distance"), Value::from("max_dist2")]);
        return (k < n && d2(&vertex(orig, k), &c) == max)
            .then_some("another vertex at the same (maximal) distance from the centroid");
    }
    if p.starts_with("distance.diameter_pair") {
        let pair = &edited["distance"]["diameter_pair"];
        let (i, j) = (pair[0].as_u64()? as usize, pair[1].as_u64()? as usize);
        let delta = rational_at(orig, &[Value::from("distance"), Value::from("diameter2")]);
        return (i < n && j < n && d2(&vertex(orig, i), &vertex(orig, j)) == delta)
            .then_some("another diametral pair");
    }
    None
}

#[test]
fn the_certificates_of_lemma3_and_lemma4_are_accepted() {
    for (name, c) in all_certs() {
        let r = check_document(&c).unwrap();
        assert!(r.is_valid(), "{name}: {:?}", r.violations);
        assert!(!r.summary.is_empty());
    }
}

#[test]
fn the_pyramid_attains_the_chord_bound_and_the_cube_does_not() {
    let p = cert(&pyramid(), CHORD);
    assert_eq!(p["chord"]["max_ratio"], "3/4");
    assert_eq!(p["chord"]["attains_bound"], true);
    let c = cert(&cube(), CHORD);
    assert_eq!(c["chord"]["max_ratio"], "1/2");
    assert_eq!(c["chord"]["attains_bound"], false);
}

#[test]
fn changing_any_single_number_is_rejected_or_accepted_for_a_stated_reason() {
    for (name, c) in all_certs() {
        let paths = number_paths(
            &c,
            &Leaves {
                skip: &["format", "kind", "version"],
                skip_f64_fields: false,
                json_numbers: true,
            },
        );
        assert!(paths.len() > 20, "{name}: too few numbers");
        for path in &paths {
            let mut probe = c.clone();
            match at(&mut probe, path).clone() {
                Value::String(s) => {
                    let x = Rational::parse(&s).unwrap();
                    let d = (Rational::ONE + x.abs()) * q(1, 1000);
                    for y in [&x + &d, &x - &d] {
                        let mut t = c.clone();
                        *at(&mut t, path) = Value::String(y.to_exact_string());
                        assert!(
                            rejected(&t) || same_plane(&c, &t, path),
                            "{name}: {} {s} → {y} accepted",
                            text(path)
                        );
                    }
                }
                Value::Number(n) => {
                    let x = n.as_u64().unwrap();
                    for y in [x + 1, x.saturating_sub(1), x + 7] {
                        if y == x {
                            continue;
                        }
                        let mut t = c.clone();
                        *at(&mut t, path) = Value::from(y);
                        if rejected(&t) {
                            continue;
                        }
                        assert!(
                            integer_edit_keeps_facts(&c, &t, path).is_some(),
                            "{name}: {} {x} → {y} accepted",
                            text(path)
                        );
                    }
                }
                _ => unreachable!(),
            }
        }
    }
}

#[test]
fn far_precisions_are_rejected() {
    let c = cert(&skew(), LEMMA3);
    for bits in [8u64, 31, 200, 513] {
        let mut t = c.clone();
        t["bits"] = Value::from(bits);
        assert!(rejected(&t), "bits = {bits} accepted");
    }
}

#[test]
fn dropping_any_field_or_element_is_rejected() {
    for (name, c) in all_certs() {
        for path in &node_paths(&c) {
            let (last, parent) = path.split_last().unwrap();
            let mut t = c.clone();
            let p = at(&mut t, parent);
            match last {
                Value::String(k) => {
                    p.as_object_mut().unwrap().remove(k);
                }
                Value::Number(i) => {
                    p.as_array_mut()
                        .unwrap()
                        .remove(i.as_u64().unwrap() as usize);
                }
                _ => unreachable!(),
            }
            // The polytope's name is a label, not a fact.
            if text(path) == "polytope.name" {
                assert!(!rejected(&t), "{name}: dropping the label rejected");
                continue;
            }
            assert!(rejected(&t), "{name}: dropping {} accepted", text(path));
        }
    }
}

#[test]
fn violations_name_their_location() {
    let c = cert(&skew(), LEMMA3);
    let cases = [
        (vec!["polytope", "volume"], "polytope.volume"),
        (
            vec!["polytope", "faces", "2", "offset"],
            "polytope.faces[2].offset",
        ),
        (vec!["steiner", "surface", "1"], "steiner.surface"),
        (
            vec!["steiner", "cases", "1", "formula", "1"],
            "steiner.cases[1].formula",
        ),
    ];
    for (path, loc) in cases {
        let path: Vec<Value> = path
            .iter()
            .map(|s| match s.parse::<u64>() {
                Ok(i) => Value::from(i),
                Err(_) => Value::from(*s),
            })
            .collect();
        let x = rational_at(&c, &path);
        let mut t = c.clone();
        *at(&mut t, &path) = Value::String((&x + &Rational::ONE).to_exact_string());
        let l = verdict(&t).unwrap();
        assert!(l.iter().any(|x| x == loc), "{loc} not in {l:?}");
    }
    let d = cert(&skew(), DISTANCE);
    let mut t = d.clone();
    t["distance"]["ratio2"] = Value::from("9/16");
    assert!(
        verdict(&t)
            .unwrap()
            .contains(&"distance.ratio2".to_string())
    );
}

#[test]
fn a_consistent_but_non_maximal_chord_is_rejected_as_not_the_maximum() {
    let p = skew();
    let mut c = cert(&p, CHORD);
    let d = QPoint3::from_ints(1, 0, 0);
    let cen = p.centroid();
    let a = ray_exit(&p, cen, &d).unwrap();
    let b = ray_exit(&p, cen, &d.neg()).unwrap();
    let r = &a / &(&a + &b);
    assert!(r < max_chord_ratio(&p).ratio);
    c["chord"]["direction"] = serde_json::json!(["1", "0", "0"]);
    c["chord"]["rho_plus"] = Value::from(a.to_exact_string());
    c["chord"]["rho_minus"] = Value::from(b.to_exact_string());
    c["chord"]["max_ratio"] = Value::from(r.to_exact_string());
    let rep = check_document(&c).unwrap();
    assert!(
        rep.violations
            .iter()
            .any(|v| v.location == "chord.max_ratio" && v.reason.contains("not the maximum")),
        "{:?}",
        rep.violations
    );
}

#[test]
fn a_non_convex_or_open_surface_is_rejected() {
    // A vertex pushed outside a face plane: the face no longer supports.
    let mut c = cert(&cube(), DISTANCE);
    c["polytope"]["vertices"][7] = serde_json::json!(["2", "1", "1"]);
    assert!(rejected(&c));
    // Reversing one face's cycle: its edges no longer pair up.
    let mut c = cert(&cube(), DISTANCE);
    let f = c["polytope"]["faces"][0]["vertices"]
        .as_array_mut()
        .unwrap();
    f.reverse();
    let l = verdict(&c).unwrap();
    assert!(l.iter().any(|x| x.starts_with("polytope.faces")), "{l:?}");
}

#[test]
fn the_stated_maximal_chord_ratio_bounds_sampled_chords() {
    // Oracle: the ratio along 300 seeded rational directions (ray casting)
    // never exceeds the certified maximum.
    let p = skew();
    let c = cert(&p, CHORD);
    let max = Rational::parse(c["chord"]["max_ratio"].as_str().unwrap()).unwrap();
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s % 201) as i64 - 100
    };
    let cen = p.centroid();
    for _ in 0..300 {
        let d = QPoint3::from_ints(next(), next(), next());
        if d.is_zero() {
            continue;
        }
        let a = ray_exit(&p, cen, &d).unwrap();
        let b = ray_exit(&p, cen, &d.neg()).unwrap();
        assert!(&a / &(&a + &b) <= max);
    }
}
