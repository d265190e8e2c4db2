//! Tamper tests for `toleranced-push-plan` certificates (DESIGN.md,
//! "Certificates"): change any single number or drop any hint and the checker
//! must reject — or, when the change keeps the claim true, still accept for
//! the right reason.
//!
//! Valid one- and two-push certificates come from the test-side builder.
//! Every leaf of the JSON is mutated one at a time (a number or each
//! component of a direction `"x,y"`: nudged by a relative 2⁻²⁰ and shifted by
//! 1; an integer: +1; a boolean: flipped; a keyword: replaced), every object
//! key dropped and every array element removed. Each result must be:
//! * rejected — unusable (exit 2) or a report with violations; for a field of
//!   step `k` / interval `k` at least one violation must name step `k`,
//!   `k + 1` or interval `k` (the location is right);
//! * or accepted for the right reason — an `approx` field (never read) must
//!   be accepted; any other accepted mutation must still be a true claim:
//!   the independent simulator finds no final orientation outside the
//!   mutated `Θ_h`, and the field is not one whose change can never keep the
//!   certificate right (a witness `rest`, an `index`/`step` number, the
//!   format fields).

#[path = "support/json_tamper.rs"]
mod json_tamper;
#[path = "support/toleranced_builder.rs"]
mod toleranced_builder;
#[path = "support/toleranced_oracle.rs"]
mod toleranced_oracle;

use json_tamper::{leaf_paths, node_paths, pointer};
use pushproof::check::check_document;
use pushproof::check::toleranced_zone::parse_zone;
use pushproof::exact::Rational;
use pushproof::geom::QPoint;
use serde_json::Value;
use toleranced_builder::{one_push, part_json, two_pushes};
use toleranced_oracle::{Rng, on_arc, random_instance, rests, run_plan};

fn parts() -> Vec<Value> {
    vec![
        part_json(
            &[(-2.0, -1.0), (2.0, -1.0), (2.0, 1.0), (-2.0, 1.0)],
            &[(-3.0, -1.5), (3.0, -1.5), (3.0, 1.5), (-3.0, 1.5)],
        ),
        part_json(
            &[
                (1.59375, 1.046875),
                (-1.25, -0.09375),
                (0.671875, -1.421875),
            ],
            &[(1.953125, 1.25), (-1.53125, -0.09375), (0.796875, -1.75)],
        ),
    ]
}

fn nudge(r: &Rational, big: bool) -> Rational {
    if big {
        r + &Rational::ONE
    } else if r.is_zero() {
        Rational::pow2(-20)
    } else {
        r + &(r * &Rational::pow2(-20))
    }
}

/// The mutations of one leaf.
fn mutations(v: &Value) -> Vec<Value> {
    match v {
        Value::Bool(b) => vec![Value::Bool(!b)],
        Value::Number(n) => {
            if let Some(i) = n.as_u64() {
                vec![Value::from(i + 1)]
            } else {
                let f = n.as_f64().unwrap();
                vec![Value::from(f * (1.0 + 1e-6) + 1e-9), Value::from(f + 1.0)]
            }
        }
        Value::String(s) => {
            if let Some((a, b)) = s.split_once(',')
                && let (Ok(x), Ok(y)) = (Rational::parse(a), Rational::parse(b))
            {
                let mut out = Vec::new();
                for big in [false, true] {
                    out.push(Value::from(format!(
                        "{},{}",
                        nudge(&x, big).to_exact_string(),
                        y.to_exact_string()
                    )));
                    out.push(Value::from(format!(
                        "{},{}",
                        x.to_exact_string(),
                        nudge(&y, big).to_exact_string()
                    )));
                }
                out
            } else if let Ok(r) = Rational::parse(s) {
                vec![
                    Value::from(nudge(&r, false).to_exact_string()),
                    Value::from(nudge(&r, true).to_exact_string()),
                ]
            } else {
                vec![Value::from(format!("{s}x"))]
            }
        }
        _ => vec![],
    }
}

fn dir(s: &str) -> Option<QPoint> {
    pushproof::check::parse_dir(s)
}

/// The simulator's verdict on a (mutated) certificate's claimed Θ_h: `true`
/// when no simulated final orientation falls outside it.
fn claim_still_true(cert: &Value) -> bool {
    let Ok(z) = parse_zone(&cert["part"]) else {
        return false;
    };
    let Some(angles) = cert["angles"].as_array() else {
        return false;
    };
    let angles: Vec<f64> = angles
        .iter()
        .filter_map(|a| {
            a["exact"]
                .as_str()
                .and_then(|s| Rational::parse(s).ok())
                .map(|r| r.to_f64())
        })
        .collect();
    let deltas: Vec<f64> = angles.windows(2).map(|w| w[1] - w[0]).collect();
    let Some(last) = cert["intervals"].as_array().and_then(|a| a.last()) else {
        return false;
    };
    if last["full"] == true {
        return true;
    }
    let (Some(lo), Some(hi)) = (
        last["lower"]["cw"].as_str().and_then(dir),
        last["upper"]["ccw"].as_str().and_then(dir),
    ) else {
        return false;
    };
    let mut rng = Rng(3);
    for i in 0..60 {
        let p = random_instance(
            &z.inner,
            &z.outer,
            3 + i % 9,
            if i % 2 == 0 { 0.0 } else { 0.2 },
            &mut rng,
        );
        let rs = rests(&p);
        for _ in 0..10 {
            let t0 = rng.unit() * std::f64::consts::TAU;
            if let Some(r) = run_plan(&p, &rs, t0, &deltas)
                && !on_arc(&lo, &hi, &r.normal)
            {
                return false;
            }
        }
    }
    true
}

fn set(v: &mut Value, path: &str, x: Value) {
    let p = v.pointer_mut(path).unwrap();
    *p = x;
}

/// The step or interval number a path is about, if any.
fn located(path: &str) -> Option<(&'static str, usize)> {
    let parts: Vec<&str> = path.split('/').collect();
    match parts.get(1) {
        Some(&"steps") => parts.get(2)?.parse::<usize>().ok().map(|i| ("step", i + 1)),
        Some(&"intervals") => parts.get(2)?.parse::<usize>().ok().map(|i| ("interval", i)),
        _ => None,
    }
}

fn names_location(r: &pushproof::check::DocumentReport, path: &str) -> bool {
    match located(path) {
        None => true,
        Some(("step", k)) => r
            .violations
            .iter()
            .any(|v| v.location.starts_with(&format!("step {k}"))),
        Some((_, k)) => r.violations.iter().any(|v| {
            v.location.starts_with(&format!("interval {k}"))
                || v.location.starts_with(&format!("step {k}"))
                || v.location.starts_with(&format!("step {}", k + 1))
                || v.location == "final_interval"
        }),
    }
}

fn never_right(path: &str) -> bool {
    path.ends_with("/rest")
        || path.ends_with("/index")
        || path.ends_with("/step")
        || path == "/version"
        || path == "/format"
        || path == "/kind"
        || path == "/action"
}

fn tamper(cert: &Value) -> (usize, usize) {
    assert!(check_document(cert).unwrap().is_valid());
    let paths: Vec<String> = leaf_paths(cert).iter().map(|p| pointer(p)).collect();
    let (mut rejected, mut accepted) = (0, 0);
    for path in &paths {
        let original = cert.pointer(path).unwrap().clone();
        for m in mutations(&original) {
            let mut c = cert.clone();
            set(&mut c, path, m.clone());
            let verdict = check_document(&c);
            let valid = matches!(&verdict, Ok(r) if r.is_valid());
            if path.contains("approx") {
                assert!(
                    valid,
                    "{path} = {m}: an approx field is never read, the certificate must stay valid: {verdict:?}"
                );
                accepted += 1;
                continue;
            }
            if valid {
                assert!(
                    !never_right(path),
                    "{path} = {m}: accepted, but this field can never change with the claim kept true"
                );
                assert!(
                    claim_still_true(&c),
                    "{path} = {m}: accepted, but the simulator finds orientations outside the claimed Θ_h"
                );
                accepted += 1;
            } else {
                if let Ok(r) = &verdict {
                    assert!(
                        names_location(r, path),
                        "{path} = {m}: rejected but no violation names its step/interval: {:#?}",
                        r.violations
                    );
                }
                rejected += 1;
            }
        }
    }
    (rejected, accepted)
}

#[test]
fn every_single_number_change_is_rejected_or_keeps_a_true_claim() {
    let mut total = 0;
    for part in parts() {
        for cert in [one_push(&part, 0.25), two_pushes(&part)]
            .into_iter()
            .flatten()
        {
            let (rej, acc) = tamper(&cert);
            assert!(
                rej > 3 * acc.max(1) / 2,
                "suspiciously many accepted mutations: {rej} rejected, {acc} accepted"
            );
            total += rej;
        }
    }
    assert!(total > 100);
}

#[test]
fn dropping_any_hint_or_element_is_rejected() {
    for part in parts() {
        for cert in [one_push(&part, 0.25), two_pushes(&part)]
            .into_iter()
            .flatten()
        {
            for path in node_paths(&cert) {
                let (last, up) = path.split_last().expect("a node below the root");
                let (parent, key) = (
                    pointer(up),
                    last.as_str().map_or(last.to_string(), str::to_string),
                );
                if key == "approx" || parent.ends_with("/approx") {
                    continue;
                }
                let mut c = cert.clone();
                match c.pointer_mut(&parent).unwrap() {
                    Value::Object(m) => {
                        m.remove(&key);
                    }
                    Value::Array(a) => {
                        a.remove(key.parse::<usize>().unwrap());
                    }
                    _ => unreachable!(),
                }
                let verdict = check_document(&c);
                let valid = matches!(&verdict, Ok(r) if r.is_valid());
                // Dropping the origin keeps the default [0, 0], which is the
                // origin these parts give: the same certificate.
                if key == "origin" {
                    assert!(
                        valid,
                        "dropping origin [0,0] keeps the default: {verdict:?}"
                    );
                    continue;
                }
                // `cw_run: false` / `ccw_run: false` are the defaults.
                if (key == "cw_run" || key == "ccw_run")
                    && cert.pointer(&format!("{parent}/{key}")) == Some(&Value::Bool(false))
                {
                    continue;
                }
                assert!(!valid, "dropping {parent}/{key} was accepted");
            }
        }
    }
}
