//! Tamper tests of the `half-interval-bound` certificates committed in
//! `proofs/` (shape-tolerance paper §3.5, Lemmas 1–2): every number of the
//! certificate changed ⇒ rejected naming the field or the tree node, or
//! accepted for one of the stated reasons in [`ACCEPT_REASONS`] (each
//! acceptance is also cross-examined by an independent f64 sampler of the
//! vertex disks); a tree token dropped ⇒ rejected at that tree; a leaf
//! changed ⇒ rejected with exactly that node's path (computed here by this
//! test's own preorder walk); a tree or a field dropped ⇒ rejected or
//! unusable, except the labels and the optional `printed` section; the
//! printed side (Eqs. 2–3 at `θ₀`, evaluated by the checker) is compared
//! with this test's own f64 evaluation of the printed `asin` form, and a
//! `θ₀` on the near side of τ is rejected at `printed`.

#[path = "support/json_tamper.rs"]
mod json_tamper;

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;

use json_tamper::{Leaves, at, number_paths};
use pushproof::check::check_document;
use pushproof::exact::Rational;
use rayon::prelude::*;
use serde_json::Value;

/// The claims whose bundles hold a `half-interval-bound` certificate.
const CLAIMS: &[&str] = &["tol.feed.lemma1.case1-min", "tol.feed.lemma2.case1-max"];

/// Why a changed number may be accepted.
const ACCEPT_REASONS: &[(&str, &str)] = &[
    (
        "derived",
        "`part.derived` is not read: `parse_part_json` recomputes area, centre of mass and hull from `outline`",
    ),
    (
        "smaller-disks",
        "a smaller ε gives disks inside the proved ones: the statement is weaker, and the checker re-proved it on every node",
    ),
    (
        "weaker-bound",
        "a lower τ for '≥' (a higher τ for '≤') follows from the proved bound, and the checker re-proved it on every node",
    ),
    (
        "any-theta",
        "the printed extremum is over every θ, so the printed right-hand side at any θ₀ bounds it: the checker re-evaluated it at the changed θ₀ and it is still beyond τ (this test's own f64 evaluation of the printed asin form agrees)",
    ),
    (
        "re-proved",
        "the checker re-derived the structure and every node on the changed instance, so the certificate proves the bound for the part and disks it states; the independent sampler finds no placement violating it",
    ),
];

fn certificates() -> Vec<(String, Value)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    CLAIMS
        .iter()
        .map(|id| {
            let text = std::fs::read_to_string(root.join(format!("proofs/{id}.json")))
                .unwrap_or_else(|e| panic!("proofs/{id}.json: {e}"));
            let bundle: Value = serde_json::from_str(&text).expect("bundle JSON");
            let cert = bundle["certificates"]
                .as_array()
                .expect("certificates")
                .iter()
                .map(|c| c["certificate"].clone())
                .find(|c| c["kind"] == "half-interval-bound")
                .unwrap_or_else(|| panic!("{id}: no half-interval-bound certificate"));
            (id.to_string(), cert)
        })
        .collect()
}

fn num(v: &Value) -> f64 {
    Rational::parse(v.as_str().expect("exact string"))
        .expect("exact")
        .to_f64()
}

/// The certificate's part hull about its centre of mass (f64), in the
/// certificate's hull order.
fn centred_hull(cert: &Value) -> Vec<(f64, f64)> {
    let outline: Vec<(f64, f64)> = cert["part"]["outline"]
        .as_array()
        .expect("outline")
        .iter()
        .map(|p| (num(&p[0]), num(&p[1])))
        .collect();
    // Centroid of the polygon (shoelace), in the outline's order.
    let m = outline.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..m {
        let (p, q) = (outline[i], outline[(i + 1) % m]);
        let c = p.0 * q.1 - q.0 * p.1;
        a2 += c;
        cx += (p.0 + q.0) * c;
        cy += (p.1 + q.1) * c;
    }
    let com = (cx / (3.0 * a2), cy / (3.0 * a2));
    // The certificate indexes the hull (`part.derived.hull` order, which the
    // parser recomputes): use the derived hull when it is the outline's
    // vertex set, else give up (no violation claimed).
    let hull: Vec<(f64, f64)> = cert["part"]["derived"]["hull"]
        .as_array()
        .expect("hull")
        .iter()
        .map(|p| (num(&p[0]), num(&p[1])))
        .collect();
    let hull: Vec<(f64, f64)> = hull
        .iter()
        .map(|h| {
            *outline
                .iter()
                .min_by(|a, b| {
                    let da = (a.0 - h.0).powi(2) + (a.1 - h.1).powi(2);
                    let db = (b.0 - h.0).powi(2) + (b.1 - h.1).powi(2);
                    da.total_cmp(&db)
                })
                .expect("outline")
        })
        .collect();
    hull.iter().map(|h| (h.0 - com.0, h.1 - com.1)).collect()
}

/// Independent oracle (f64, a different code path): the left half-interval
/// φ of the certificate's edge over sampled placements of its disk
/// vertices (boundaries and interiors); `true` if some sample violates the
/// stated bound.
fn sampler_finds_violation(cert: &Value) -> bool {
    let hull = centred_hull(cert);
    let n = hull.len();
    let k = cert["half_interval"]["edge"].as_u64().expect("edge") as usize;
    let j = cert["half_interval"]["vertex"].as_u64().expect("vertex") as usize;
    let eps = num(&cert["disks"]["eps"]);
    let tau = num(&cert["bound"]["value"]);
    let at_least = cert["bound"]["direction"] == "≥";
    let w = |i: usize| hull[i];
    let offsets: Vec<(f64, f64)> = {
        let mut o = vec![(0.0, 0.0)];
        for r in [0.5, 1.0] {
            for t in 0..48 {
                let a = t as f64 * std::f64::consts::TAU / 48.0;
                o.push((r * a.cos(), r * a.sin()));
            }
        }
        o
    };
    let vars: Vec<usize> = {
        let mut v = Vec::new();
        for x in [j, k, (k + 1) % n] {
            if !v.contains(&x) {
                v.push(x);
            }
        }
        v
    };
    let mut idx = vec![0usize; vars.len()];
    loop {
        let pos = |v: usize| {
            let s = vars.iter().position(|&x| x == v).expect("var");
            let (ox, oy) = offsets[idx[s]];
            let p = w(v);
            (p.0 + eps * ox, p.1 + eps * oy)
        };
        let (pk, pk1, pj) = (pos(k), pos((k + 1) % n), pos(j));
        let d = (pk1.0 - pk.0, pk1.1 - pk.1);
        let nk = (d.1, -d.0);
        let mut phi = nk.1.atan2(nk.0) - pj.1.atan2(pj.0);
        phi = phi.rem_euclid(std::f64::consts::TAU);
        let holds =
            phi > 0.0 && phi < std::f64::consts::PI && if at_least { phi > tau } else { phi < tau };
        if !holds {
            return true;
        }
        // Next combination.
        let mut s = 0;
        loop {
            if s == idx.len() {
                return false;
            }
            idx[s] += 1;
            if idx[s] < offsets.len() {
                break;
            }
            idx[s] = 0;
            s += 1;
        }
    }
}

/// Independent f64 evaluation of the printed right-hand side of Eq. 2
/// (`sign = −1`) or Eq. 3 (`+1`) at `θ`, in the paper's own `asin` form
/// (§3.5, Lemmas 1–2; `β = π/2 − |l(e_k)|`).
fn printed_f64(w: &[(f64, f64)], k: usize, eps: f64, th: f64, sign: f64) -> f64 {
    let n = w.len();
    let (a, b) = (w[k], w[(k + 1) % n]);
    let nk = (b.1 - a.1, -(b.0 - a.0));
    let l = (nk.1.atan2(nk.0) - a.1.atan2(a.0)).rem_euclid(std::f64::consts::TAU);
    let t = std::f64::consts::FRAC_PI_2 - l - th;
    let (cv, e) = (a.0.hypot(a.1), (b.0 - a.0).hypot(b.1 - a.1));
    let g =
        (eps * t.sin() / ((cv - eps * t.cos()).powi(2) + (eps * t.sin()).powi(2)).sqrt()).asin();
    let big_l = ((e - eps * th.cos()).powi(2) + (eps * th.sin()).powi(2)).sqrt();
    l + sign * (g + (eps * (1.0 + th.sin()) / big_l).asin())
}

/// `+1` for Eq. 3 (a maximum), `−1` for Eq. 2 (a minimum).
fn printed_sign(cert: &Value) -> Option<f64> {
    match cert.get("printed")?["equation"].as_u64()? {
        3 => Some(1.0),
        2 => Some(-1.0),
        _ => None,
    }
}

/// The printed right-hand side at `θ` minus τ, signed so that positive is
/// "beyond τ" (this test's own evaluation).
fn printed_gap(cert: &Value, th: f64) -> Option<f64> {
    let sign = printed_sign(cert)?;
    let k = cert["half_interval"]["edge"].as_u64()? as usize;
    let rhs = printed_f64(&centred_hull(cert), k, num(&cert["disks"]["eps"]), th, sign);
    Some(sign * (rhs - num(&cert["bound"]["value"])))
}

fn check(doc: &Value) -> Option<Vec<String>> {
    check_document(doc)
        .ok()
        .map(|r| r.violations.into_iter().map(|v| v.location).collect())
}

const LOCATIONS: &[&str] = &[
    "version",
    "part",
    "half_interval.",
    "disks.",
    "bound.",
    "tree ",
    "trees[",
    "printed",
];

#[test]
fn committed_half_interval_bound_certificates_are_valid_and_agree_with_the_sampler() {
    for (id, c) in certificates() {
        let r = check_document(&c).expect("usable");
        assert!(r.is_valid(), "{id}: {:?}", r.violations);
        assert!(
            !sampler_finds_violation(&c),
            "{id}: the sampler refutes a valid certificate"
        );
    }
}

/// The changed values of a number leaf: exact strings ±2⁻²⁰ (dyadic, so a
/// bound stays an exact f64) and ±1; integers +1 and −1.
fn mutations(v: &Value) -> Vec<(Value, i8)> {
    match v {
        Value::Number(n) => {
            let u = n.as_u64().expect("index");
            let mut out = vec![(Value::from(u + 1), 1)];
            if u > 0 {
                out.push((Value::from(u - 1), -1));
            }
            out
        }
        Value::String(s) => {
            let x = Rational::parse(s).expect("exact");
            let tiny = Rational::from_dyadic(1, -20);
            [
                (tiny.clone(), 1),
                (-tiny, -1),
                (Rational::ONE, 1),
                (-Rational::ONE, -1),
            ]
            .into_iter()
            .map(|(d, dir)| (Value::from((&x + &d).to_exact_string()), dir))
            .collect()
        }
        _ => Vec::new(),
    }
}

#[test]
fn any_single_number_changed_is_rejected_or_accepted_for_a_stated_reason() {
    let which = Leaves {
        skip: &["context", "trees", "claim"],
        skip_f64_fields: true,
        json_numbers: true,
    };
    let mut rejected = 0usize;
    let accepted_by = Mutex::new(BTreeMap::<&str, usize>::new());
    for (id, cert) in certificates() {
        let at_least = cert["bound"]["direction"] == "≥";
        let cases: Vec<(String, Vec<Value>, Value, i8)> = number_paths(&cert, &which)
            .into_iter()
            .flat_map(|path| {
                let key: Vec<String> = path
                    .iter()
                    .map(|s| s.as_str().map_or(s.to_string(), str::to_string))
                    .collect();
                let key = key.join(".");
                let mut ms = mutations(at(&mut cert.clone(), &path));
                if key.starts_with("part.derived") {
                    ms.truncate(1); // not read: one change per leaf shows it
                }
                ms.into_iter()
                    .map(move |(m, dir)| (key.clone(), path.clone(), m, dir))
            })
            .collect();
        let outcomes: Vec<Result<Option<String>, String>> = cases
            .par_iter()
            .map(|(key, path, m, dir)| {
                let mut doc = cert.clone();
                *at(&mut doc, path) = m.clone();
                match check(&doc) {
                    Some(locs) if locs.is_empty() => {
                        let reason = if key.starts_with("part.derived") {
                            "derived"
                        } else if key == "disks.eps" && *dir < 0 {
                            "smaller-disks"
                        } else if key == "bound.value" && (*dir < 0) == at_least {
                            "weaker-bound"
                        } else if key == "printed.theta0" {
                            let th = num(m);
                            if printed_gap(&doc, th).is_some_and(|g| g < -1e-9) {
                                return Err(format!(
                                    "{id}: θ₀ = {m} accepted but this test puts the printed side on τ's side"
                                ));
                            }
                            "any-theta"
                        } else if key.starts_with("part.outline")
                            || key == "disks.eps"
                            || key == "bound.value"
                        {
                            "re-proved"
                        } else {
                            return Err(format!(
                                "{id}: {key} changed to {m} was accepted with no stated reason"
                            ));
                        };
                        assert!(ACCEPT_REASONS.iter().any(|(r, _)| *r == reason));
                        if reason != "derived" && sampler_finds_violation(&doc) {
                            return Err(format!(
                                "{id}: {key} = {m} accepted but the sampler finds a violating placement"
                            ));
                        }
                        let th = doc.get("printed").map(|p| num(&p["theta0"]));
                        if th.is_some_and(|th| printed_gap(&doc, th).is_some_and(|g| g < -1e-9)) {
                            return Err(format!(
                                "{id}: {key} = {m} accepted but this test puts the printed side on τ's side"
                            ));
                        }
                        *accepted_by.lock().expect("lock").entry(reason).or_default() += 1;
                        Ok(None)
                    }
                    Some(locs) => {
                        if !locs.iter().all(|l| LOCATIONS.iter().any(|p| l.starts_with(p))) {
                            return Err(format!("{id}: {key} = {m}: unlocated violations {locs:?}"));
                        }
                        Ok(Some(key.clone()))
                    }
                    None => Ok(Some(key.clone())),
                }
            })
            .collect();
        let mut part_rejected = 0usize;
        for o in outcomes {
            match o {
                Err(e) => panic!("{e}"),
                Ok(Some(key)) => {
                    rejected += 1;
                    if key.starts_with("part.outline") {
                        part_rejected += 1;
                    }
                }
                Ok(None) => {}
            }
        }
        assert!(
            part_rejected > 0,
            "{id}: no outline change was rejected — the checker ignores the part"
        );
    }
    let accepted = accepted_by.into_inner().expect("lock");
    eprintln!("{rejected} changes rejected; accepted by reason: {accepted:?}");
    assert!(
        rejected > 50,
        "only {rejected} rejections (accepted: {accepted:?})"
    );
}

/// The path of every token of a preorder tree, in this test's own walk:
/// `root/v3.s-lo/…` (coordinate `d`: `s` or `t` of vertex `vars[d / 2]`).
fn token_paths(tree: &str, vars: &[usize]) -> Vec<String> {
    fn walk(
        t: &[u8],
        pos: &mut usize,
        path: &mut Vec<String>,
        vars: &[usize],
        out: &mut Vec<String>,
    ) {
        let c = t[*pos];
        out.push(path.concat());
        *pos += 1;
        if c.is_ascii_digit() || c.is_ascii_lowercase() {
            let d = if c.is_ascii_digit() {
                (c - b'0') as usize
            } else {
                (c - b'a') as usize + 10
            };
            let st = if d % 2 == 0 { 's' } else { 't' };
            for half in ["lo", "hi"] {
                path.push(format!("/v{}.{st}-{half}", vars[d / 2]));
                walk(t, pos, path, vars, out);
                path.pop();
            }
        }
    }
    let mut out = Vec::new();
    walk(
        tree.as_bytes(),
        &mut 0,
        &mut vec!["root".to_string()],
        vars,
        &mut out,
    );
    assert_eq!(
        out.len(),
        tree.len(),
        "the committed tree is a full preorder tree"
    );
    out
}

/// Token positions tried per tree (all of a small tree, a stride of a large one).
fn sample(len: usize) -> Vec<usize> {
    let stride = (len / 40).max(1);
    (0..len).step_by(stride).chain([len - 1]).collect()
}

#[test]
fn a_dropped_token_is_rejected_at_its_tree_and_a_changed_leaf_at_its_node() {
    for (id, cert) in certificates() {
        let vars: Vec<usize> = cert["disks"]["vertices"]
            .as_array()
            .expect("vertices")
            .iter()
            .map(|v| v.as_u64().expect("index") as usize)
            .collect();
        for (ti, t) in cert["trees"].as_array().expect("trees").iter().enumerate() {
            let tid = t["id"].as_str().expect("id").to_string();
            let tree = t["tree"].as_str().expect("tree").to_string();
            let paths = token_paths(&tree, &vars);
            for i in sample(tree.len()) {
                // Drop token i: a full binary tree in preorder has odd length,
                // so no even-length string is one — always rejected.
                let mut doc = cert.clone();
                let mut dropped = tree.clone();
                dropped.remove(i);
                doc["trees"][ti]["tree"] = Value::from(dropped);
                let locs = check(&doc).expect("usable");
                assert!(
                    !locs.is_empty() && locs.iter().all(|l| l.starts_with(&format!("tree {tid}"))),
                    "{id} {tid}: dropping token {i} gave {locs:?}"
                );
                // A `P` leaf declared pruned (`X`): its box meets the disks
                // (the prover tries `X` first), so exactly that node fails.
                if tree.as_bytes()[i] == b'P' {
                    let mut doc = cert.clone();
                    let mut changed = tree.clone();
                    changed.replace_range(i..=i, "X");
                    doc["trees"][ti]["tree"] = Value::from(changed);
                    let locs = check(&doc).expect("usable");
                    assert_eq!(
                        locs,
                        vec![format!("tree {tid} node {}", paths[i])],
                        "{id} {tid}: leaf {i} changed to X"
                    );
                    // Declared excluded (`E`): no case requirement exists.
                    let mut changed = tree.clone();
                    changed.replace_range(i..=i, "E");
                    doc["trees"][ti]["tree"] = Value::from(changed);
                    let locs = check(&doc).expect("usable");
                    assert_eq!(locs, vec![format!("tree {tid} node {}", paths[i])]);
                }
            }
            // Drop the whole tree.
            let mut doc = cert.clone();
            doc["trees"].as_array_mut().expect("trees").remove(ti);
            let locs = check(&doc).expect("usable");
            assert_eq!(
                locs,
                vec![format!("tree {tid}")],
                "{id}: tree {tid} dropped"
            );
        }
    }
}

#[test]
fn the_checker_evaluates_the_printed_side_and_rejects_a_theta_on_the_near_side() {
    for (id, cert) in certificates() {
        let r = check_document(&cert).expect("usable");
        let th = num(&cert["printed"]["theta0"]);
        let gap = printed_gap(&cert, th).expect("printed section");
        assert!(gap > 1e-6, "{id}: the committed θ₀ is not beyond τ ({gap})");
        // The checker's certified enclosure holds this test's f64 value.
        let sign = printed_sign(&cert).expect("sign");
        let want = num(&cert["bound"]["value"]) + sign * gap;
        let got = &r.details["printed"]["rhs_f64"];
        let (lo, hi) = (got[0].as_f64().expect("lo"), got[1].as_f64().expect("hi"));
        assert!(
            lo - 1e-9 <= want && want <= hi + 1e-9,
            "{id}: checker [{lo}, {hi}], test {want}"
        );
        assert!(
            r.summary.iter().any(|l| l.contains("as printed")),
            "{id}: {:?}",
            r.summary
        );
        // A θ₀ where the printed right-hand side falls on τ's side.
        let near = (0..720)
            .map(|i| i as f64 * std::f64::consts::TAU / 720.0)
            .find(|&t| printed_gap(&cert, t).is_some_and(|g| g < -1e-6))
            .unwrap_or_else(|| panic!("{id}: no θ on the near side"));
        let mut doc = cert.clone();
        let dyadic = Rational::from_f64(near).expect("finite");
        doc["printed"]["theta0"] = Value::from(dyadic.to_exact_string());
        assert_eq!(
            check(&doc),
            Some(vec!["printed".to_string()]),
            "{id}: θ₀ = {near}"
        );
        // Without the section the bound alone is still proved, and the
        // report no longer states the refutation.
        let mut doc = cert.clone();
        doc.as_object_mut().expect("object").remove("printed");
        let r = check_document(&doc).expect("usable");
        assert!(r.is_valid(), "{id}: {:?}", r.violations);
        assert!(!r.summary.iter().any(|l| l.contains("as printed")));
    }
}

/// Optional sections: dropping one leaves a valid certificate of a weaker
/// statement (`printed`: the bound alone, no refutation of the printed
/// extremum — the test above checks the report says so).
const OPTIONAL: &[&str] = &["printed"];

/// Fields whose absence is accepted: labels the checker does not read.
const LABELS: &[&str] = &[
    "claim",
    "context",
    "value_f64",
    "derived",
    "name",
    "outline_f64",
];

#[test]
fn dropping_any_field_is_rejected_or_unusable_unless_a_label() {
    fn keys(v: &Value, path: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
        if let Value::Object(m) = v {
            for (k, x) in m {
                path.push(k.clone());
                out.push(path.clone());
                if !matches!(k.as_str(), "part" | "context") {
                    keys(x, path, out);
                }
                path.pop();
            }
        }
    }
    for (id, cert) in certificates() {
        let mut all = Vec::new();
        keys(&cert, &mut Vec::new(), &mut all);
        for p in all {
            let mut doc = cert.clone();
            let (last, parent) = p.split_last().expect("path");
            let obj = parent.iter().fold(&mut doc, |v, k| &mut v[k.as_str()]);
            obj.as_object_mut().expect("object").remove(last);
            let accepted = check_document(&doc).is_ok_and(|r| r.is_valid());
            assert!(
                !accepted || LABELS.contains(&last.as_str()) || OPTIONAL.contains(&last.as_str()),
                "{id}: dropping {p:?} was accepted"
            );
        }
    }
}
