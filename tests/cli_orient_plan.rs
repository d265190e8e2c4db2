//! `pushproof plan TOLERANCED_PART`: routes toleranced part files to
//! Algorithm 2, writes a plan with `final_interval`, and rejects bad input
//! with exit code 2.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pushproof"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("pushproof-orient-plan-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

#[test]
fn plan_writes_final_interval_and_figure() {
    let plan = tmp("plan.json");
    let svg = tmp("fig.svg");
    let out = bin()
        .args([
            "plan",
            "examples/toleranced/hexagon.json",
            "--pushes",
            "5",
            "-o",
        ])
        .arg(&plan)
        .arg("--svg")
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&plan).unwrap()).unwrap();
    let fi = v["final_interval"].as_array().unwrap();
    assert_eq!(fi.len(), 2);
    assert!(fi[1].as_f64().unwrap() > fi[0].as_f64().unwrap());
    assert!(!v["angles"].as_array().unwrap().is_empty());
    assert!(v["part"]["inner"].is_array());
    let fig = std::fs::read_to_string(&svg).unwrap();
    assert!(fig.contains("<svg") && fig.contains("Fig. 2"));
}

#[test]
fn bad_toleranced_parts_exit_2_with_the_reason() {
    let cases = [
        (
            r#"{"inner": [[-3,-3],[3,-3],[3,3],[-3,3]], "outer": [[-2,-2],[2,-2],[2,2],[-2,2]]}"#,
            "not contained",
        ),
        (
            r#"{"inner": [[-1,-1],[2,-1],[0,1]], "outer": [[-2,-2],[2,-2],[2,2],[-2,2]]}"#,
            "touch",
        ),
        (
            r#"{"inner": [[-1,-1],[1,-1],[1,1],[-1,1]], "outer": [[-3,-3],[3,-3],[0,0],[3,3],[-3,3]]}"#,
            "not convex",
        ),
        (
            r#"{"inner": [[-1,-1],[1,-1],[1,1],[-1,1]], "outer": [[-3,-3],[3,-3],[3,3],[-3,3]], "origin": [2, 0]}"#,
            "outside P_I",
        ),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let f = tmp(&format!("bad{i}.json"));
        std::fs::write(&f, text).unwrap();
        let out = bin().arg("plan").arg(&f).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "case {i}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "case {i}: {err}");
    }
}
