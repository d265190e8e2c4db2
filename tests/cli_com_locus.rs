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

#[test]
fn com_locus_exact_prints_each_m_as_a_polynomial_root() {
    let (code, out, err) = run(&[
        "com-locus",
        "examples/pairs/plate_with_tolerance.json",
        "-k",
        "4",
        "--exact",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.matches("root of").count(), 4, "{out}");
    let (code, out, err) = run(&[
        "--json",
        "com-locus",
        "examples/pairs/plate_with_tolerance.json",
        "-k",
        "4",
        "--exact",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v["m_exact"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for r in rows {
        assert!(r["poly"].as_str().unwrap().contains('x'));
        assert_eq!(r["isolating_interval"].as_array().unwrap().len(), 2);
    }
}

#[test]
fn com_locus_certificate_is_written_and_checked() {
    let dir = std::env::temp_dir().join(format!("pushproof-locus-cert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cert = dir.join("locus.cert.json");
    let (code, out, err) = run(&[
        "com-locus",
        "examples/pairs/plate_with_tolerance.json",
        "-k",
        "8",
        "-o",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("certificate"), "{out}");
    let (code, out, err) = run(&["check", cert.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let (code, out, _) = run(&["--json", "check", cert.to_str().unwrap()]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "valid");
    // Move one facet bound below its enclosure: INVALID, naming the direction.
    let mut doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
    let lo = doc["facets"][3]["lo"].clone();
    doc["facets"][3]["bound"] = lo;
    let bad = dir.join("locus.bad.json");
    std::fs::write(&bad, doc.to_string()).unwrap();
    let (code, out, err) = run(&["check", bad.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.contains("direction 3"), "{out}");
}
