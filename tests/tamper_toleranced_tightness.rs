//! Tightness of `toleranced-push-plan` certificates built by the certifier
//! with Algorithm 1's critical instances as witnesses (paper §4, Lemma 4.6):
//! the certificate is accepted with a small margin, and each way of breaking
//! the tightness claim is rejected at the right location — a margin below a
//! bracket's width, a witness that rests outside its bracket, a witness
//! polygon leaving the tolerance zone, a claimed rest that is not the
//! witness's rest, an inner bracket side moved past the rest.

use pushproof::certify::toleranced::certify_toleranced_plan;
use pushproof::check::check_document;
use pushproof::io::toleranced_part::load_toleranced_part;
use pushproof::mech::variation::{GenParams, generate_toleranced};
use pushproof::plan::variation::{VariationOptions, plan_variation};
use serde_json::{Value, json};

fn plan_doc(part: &pushproof::io::toleranced_part::TolerancedPart, pushes: usize) -> Value {
    let plan = plan_variation(
        part,
        &VariationOptions {
            pushes,
            ..Default::default()
        },
    );
    json!({"part": part.to_json(), "angles": plan.angles(), "final_interval": plan.final_interval})
}

fn hexagon_cert() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/toleranced/hexagon.json"
    );
    let part = load_toleranced_part(std::path::Path::new(path)).expect("hexagon part");
    certify_toleranced_plan(&plan_doc(&part, 3), "hexagon").expect("hexagon certifies")
}

fn margin(cert: &Value) -> f64 {
    let m = cert["margin"].as_str().unwrap_or("1");
    match m.split_once('/') {
        Some((a, b)) => a.parse::<f64>().unwrap_or(1.0) / b.parse::<f64>().unwrap_or(1.0),
        None => m.parse().unwrap_or(1.0),
    }
}

fn rejected_at(cert: &Value, want: &str) -> bool {
    match check_document(cert) {
        Err(_) => true,
        Ok(r) => !r.is_valid() && r.violations.iter().any(|v| v.location.contains(want)),
    }
}

#[test]
fn critical_instance_witnesses_give_a_small_margin_on_the_hexagon() {
    let cert = hexagon_cert();
    let r = check_document(&cert).expect("usable");
    assert!(r.is_valid(), "{:?}", r.violations);
    eprintln!("hexagon: margin {:.3e} rad", margin(&cert));
    // Before critical instances the hexagon's margin was ≈ 0.516 rad.
    assert!(margin(&cert) < 0.05, "margin {}", margin(&cert));
}

#[test]
fn critical_instance_witnesses_give_small_margins_on_generated_parts() {
    let mut n = 0;
    for seed in [1u64, 2, 5] {
        let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
            continue;
        };
        let plan = plan_doc(&part, 4);
        if let Some(dir) = std::env::var_os("PUSHPROOF_DUMP_PLANS") {
            // For comparing margins with other builds of the certifier.
            let path = std::path::Path::new(&dir).join(format!("gen-{seed}.plan.json"));
            std::fs::write(path, plan.to_string()).expect("dump plan");
        }
        let Ok(cert) = certify_toleranced_plan(&plan, "gen") else {
            continue;
        };
        eprintln!("seed {seed}: margin {:.3e} rad", margin(&cert));
        assert!(check_document(&cert).is_ok_and(|r| r.is_valid()));
        assert!(
            margin(&cert) < 0.05,
            "seed {seed}: margin {}",
            margin(&cert)
        );
        n += 1;
    }
    assert!(n >= 2, "only {n} generated plans certified");
}

#[test]
fn tightness_tampering_is_rejected_at_its_location() {
    let cert = hexagon_cert();
    let steps = cert["steps"].as_array().map(Vec::len).unwrap_or(0);
    assert!(steps >= 2);
    // A margin smaller than the widest bracket.
    let mut t = cert.clone();
    t["margin"] = json!("1/1000000000000");
    assert!(rejected_at(&t, "interval"), "tiny margin accepted");
    for step in 0..steps {
        let k = step + 1;
        for (wi, end) in [(0usize, "lower"), (1, "upper")] {
            let w = &cert["steps"][step]["witnesses"][wi];
            assert_eq!(w["end"], end);
            let loc = format!("step {k} witness {end}");
            // The witness replaced by P_I itself: it settles elsewhere.
            let mut t = cert.clone();
            t["steps"][step]["witnesses"][wi]["polygon"] = cert["part"]["inner"].clone();
            assert!(rejected_at(&t, &loc), "{loc}: P_I as witness accepted");
            // A witness vertex moved far outside P_E.
            let mut t = cert.clone();
            t["steps"][step]["witnesses"][wi]["polygon"][0] = json!(["100", "100"]);
            assert!(rejected_at(&t, &loc), "{loc}: vertex outside P_E accepted");
            // The claimed rest is not where the witness settles.
            let mut t = cert.clone();
            let other = &cert["intervals"][k][end][if end == "upper" { "ccw" } else { "cw" }];
            t["steps"][step]["witnesses"][wi]["rest"] = other.clone();
            assert!(rejected_at(&t, &loc), "{loc}: wrong rest accepted");
            // The bracket's inner side moved past the rest (bracket collapsed
            // onto its outer side): the witness no longer lands in it.
            let mut t = cert.clone();
            let (inner, outer) = if end == "upper" {
                ("cw", "ccw")
            } else {
                ("ccw", "cw")
            };
            t["intervals"][k][end][inner] = cert["intervals"][k][end][outer].clone();
            assert!(rejected_at(&t, &loc), "{loc}: collapsed bracket accepted");
        }
    }
}
