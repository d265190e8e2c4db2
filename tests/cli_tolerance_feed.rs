//! `pushproof tolerance feed`: exit codes and output on good and bad parts.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .args(args)
        .output()
        .expect("runs");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

#[test]
fn tolerance_feed_certifies_a_convex_part_and_writes_a_checkable_certificate() {
    let dir = std::env::temp_dir().join(format!("pushproof-tolfeed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let part = dir.join("hex.json");
    std::fs::write(
        &part,
        r#"{"name": "hexagon", "outline": [[0,0],[40,-5],[70,20],[60,55],[20,60],[-10,30]]}"#,
    )
    .unwrap();
    let cert = dir.join("hex.cert.json");
    let svg = dir.join("hex.svg");
    let (code, out, err) = run(&[
        "tolerance",
        "feed",
        part.to_str().unwrap(),
        "--cert",
        cert.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("certified ε_lo"), "{out}");
    assert!(out.contains("perfect-part checker"), "{out}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let (code, out, _) = run(&["check", cert.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("VALID (feeding-tolerance)"), "{out}");
    let (code, out, _) = run(&["--json", "tolerance", "feed", part.to_str().unwrap()]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["eps_lo_approx"].as_f64().unwrap() > 0.0);
}

#[test]
fn tolerance_feed_rejects_non_convex_and_tied_parts() {
    let root = env!("CARGO_MANIFEST_DIR");
    let (code, _, err) = run(&[
        "tolerance",
        "feed",
        &format!("{root}/examples/parts/l_bracket_hole.json"),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not strictly convex"), "{err}");
    let (code, _, err) = run(&[
        "tolerance",
        "feed",
        &format!("{root}/examples/parts/square.json"),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("not certified unique"), "{err}");
}
