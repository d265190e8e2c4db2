//! CLI for toleranced certificates: `pushproof check` on `toleranced-push-plan`
//! certificates (exit 0 valid, 1 invalid, 2 unusable) and `pushproof certify`
//! on a toleranced plan file.

#[path = "support/toleranced_builder.rs"]
mod toleranced_builder;
#[path = "support/toleranced_oracle.rs"]
mod toleranced_oracle;

use std::path::PathBuf;
use std::process::Command;

use serde_json::{Value, json};
use toleranced_builder::{part_json, two_pushes};

fn part() -> Value {
    part_json(
        &[
            (1.59375, 1.046875),
            (-1.25, -0.09375),
            (0.671875, -1.421875),
        ],
        &[(1.953125, 1.25), (-1.53125, -0.09375), (0.796875, -1.75)],
    )
}

fn file(name: &str, v: &Value) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&p, serde_json::to_string_pretty(v).unwrap()).unwrap();
    p
}

fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

#[test]
fn check_accepts_a_valid_toleranced_certificate_with_exit_0() {
    let cert = two_pushes(&part()).unwrap();
    let p = file("tol_valid.json", &cert);
    let (code, out, err) = run(&["check", p.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("VALID (toleranced-push-plan)"), "{out}");
    assert!(out.contains("Θ_2"), "{out}");
    let (code, out, _) = run(&["--json", "check", p.to_str().unwrap()]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "valid");
}

#[test]
fn check_rejects_a_tampered_toleranced_certificate_with_exit_1_naming_the_step() {
    let mut cert = two_pushes(&part()).unwrap();
    // Move the claimed upper end of Θ_2 onto its inner bracket end's
    // clockwise side: the witness and the soundness proof both fail.
    let ucw = cert["intervals"][2]["upper"]["cw"].clone();
    cert["intervals"][2]["upper"]["ccw"] = ucw;
    let p = file("tol_tampered.json", &cert);
    let (code, out, _) = run(&["check", p.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("INVALID: step 2"), "{out}");
}

#[test]
fn check_reports_an_unusable_toleranced_certificate_with_exit_2() {
    let mut cert = two_pushes(&part()).unwrap();
    cert["part"]["inner"][0] = json!(["5", "5"]);
    let p = file("tol_bad_part.json", &cert);
    let (code, out, err) = run(&["check", p.to_str().unwrap()]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(err.contains("inner vertex 0"), "{err}");
    let mut cert = two_pushes(&part()).unwrap();
    cert.as_object_mut().unwrap().remove("steps");
    let p = file("tol_no_steps.json", &cert);
    let (code, _, err) = run(&["check", p.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("steps"), "{err}");
}

#[test]
fn certify_recognises_a_toleranced_plan_file() {
    let plan = json!({
        "part": part(),
        "action": "push",
        "angles": [0.0, 0.5],
        "final_interval": [0.1, 2.0],
    });
    let p = file("tol_plan.json", &plan);
    let (code, out, err) = run(&["certify", p.to_str().unwrap()]);
    // Not a perfect-part plan: it must not be parsed as one (no
    // "final_orientations" complaint); the toleranced path answers.
    assert!(!err.contains("final_orientations"), "{err}");
    assert_ne!(code, 0, "{out}{err}");
}

#[test]
fn plan_certify_check_end_to_end_for_a_toleranced_part() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let part_f = file("tol_e2e_part.json", &part());
    let plan_f = dir.join("tol_e2e_plan.json");
    let cert_f = dir.join("tol_e2e_cert.json");
    let (code, out, err) = run(&[
        "plan",
        part_f.to_str().unwrap(),
        "--pushes",
        "5",
        "-o",
        plan_f.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    let (code, out, err) = run(&[
        "certify",
        plan_f.to_str().unwrap(),
        "-o",
        cert_f.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("CERTIFIED (toleranced-push-plan)"), "{out}");
    let (code, out, err) = run(&["check", cert_f.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("VALID (toleranced-push-plan)"), "{out}");
    // A plan whose claimed final interval is far too small is not certified.
    let mut plan: Value = serde_json::from_str(&std::fs::read_to_string(&plan_f).unwrap()).unwrap();
    let lo = plan["final_interval"][0].as_f64().unwrap();
    plan["final_interval"] = json!([lo + 0.05, lo + 0.06]);
    let small = file("tol_e2e_small_plan.json", &plan);
    let (code, out, err) = run(&["certify", small.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.contains("NOT CERTIFIED"), "{out}");
}
