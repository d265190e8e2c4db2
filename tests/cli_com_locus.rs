//! `pushproof com-locus` end to end.

use std::process::Command;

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
fn com_locus_reports_nested_certified_polygons() {
    let (code, out, err) = run(&[
        "--json",
        "com-locus",
        "examples/pairs/plate_with_tolerance.json",
        "-k",
        "8",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["outer"].as_array().unwrap().len(), 8);
    assert!(!v["inner"].as_array().unwrap().is_empty());
}

#[test]
fn com_locus_rejects_an_inner_part_outside_the_outer_one() {
    let dir = std::env::temp_dir().join(format!("pushproof-locus-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad_pair.json");
    std::fs::write(&f, r#"{"outer": {"outline": [[0,0],[10,0],[10,10],[0,10]]}, "inner": {"outline": [[5,5],[15,5],[15,8],[5,8]]}}"#).unwrap();
    let (code, _, err) = run(&["com-locus", f.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("bad_pair.json"), "{err}");
    let (code, _, err) = run(&["com-locus", "examples/parts/rectangle.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("inner"), "{err}");
}
