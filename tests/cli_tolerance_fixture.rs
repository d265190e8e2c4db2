//! CLI tests of `pushproof tolerance fixture`, `pushproof fixture-design`
//! and their bad-input errors (typed, exit code 2).

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .args(args)
        .output()
        .expect("runs");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

const PENTAGON: &str = "examples/parts/fixture_pentagon.json";

/// The arguments of `tolerance fixture PART --bottom-edge B --clamp-edge C --height H`.
fn fixture<'a>(part: &'a str, bottom: &'a str, clamp: &'a str, height: &'a str) -> Vec<&'a str> {
    vec![
        "tolerance",
        "fixture",
        part,
        "--bottom-edge",
        bottom,
        "--clamp-edge",
        clamp,
        "--height",
        height,
    ]
}

#[test]
fn tolerance_fixture_certifies_and_the_certificate_checks() {
    let dir = std::env::temp_dir().join(format!("pushproof-cli-fixture-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cert = dir.join("cert.json");
    let c = cert.to_str().unwrap();
    let mut args = vec!["--json"];
    args.extend(fixture(PENTAGON, "1", "3", "33.4"));
    args.extend(["-o", c]);
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let lo = v["eps_lo_f64"].as_f64().unwrap();
    let hi = v["eps_hi_f64"].as_f64().unwrap();
    assert!(lo > 4.0 && lo < hi && hi < 4.2, "{out}");
    let (code, out, err) = run(&["check", c]);
    assert_eq!(code, 0, "{out}{err}");
}

#[test]
fn fixture_design_lists_and_draws() {
    let dir = std::env::temp_dir().join(format!("pushproof-cli-design-{}", std::process::id()));
    let svg = dir.join("curve.svg");
    let (code, out, err) = run(&[
        "fixture-design",
        PENTAGON,
        "--samples",
        "8",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("valid designs"), "{out}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("<svg") && text.contains("clamp height"));
}

#[test]
fn bad_edge_index_is_a_typed_error() {
    let (code, _, err) = run(&fixture(PENTAGON, "9", "3", "30"));
    assert_eq!(code, 2);
    assert!(
        err.contains("bottom_edge = 9 is out of range") && err.contains("5 hull edges"),
        "{err}"
    );
}

#[test]
fn height_outside_the_clamp_edge_is_a_typed_error() {
    let (code, _, err) = run(&fixture(PENTAGON, "1", "3", "80"));
    assert_eq!(code, 2);
    assert!(err.contains("height = 80 is outside clamp edge 3"), "{err}");
}

#[test]
fn bad_height_number_is_a_typed_error() {
    let (code, _, err) = run(&fixture(PENTAGON, "1", "3", "abc"));
    assert_eq!(code, 2);
    assert!(err.contains("--height"), "{err}");
}

#[test]
fn clamp_edge_sharing_a_vertex_is_a_typed_error() {
    // Edge 2 of the pentagon's hull shares a vertex with v_p (§4.2 needs five distinct vertices).
    let (code, _, err) = run(&fixture(PENTAGON, "1", "2", "10"));
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("clamp edge 2 shares a vertex"), "{err}");
}

#[test]
fn non_convex_part_is_a_typed_error() {
    for args in [
        fixture("examples/parts/l_bracket_hole.json", "0", "2", "5"),
        vec!["fixture-design", "examples/parts/l_bracket_hole.json"],
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2);
        assert!(err.contains("not strictly convex"), "{err}");
    }
}

#[test]
fn too_few_vertices_is_a_typed_error() {
    let (code, _, err) = run(&["fixture-design", "examples/parts/square.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("at least 5 distinct vertices"), "{err}");
}
