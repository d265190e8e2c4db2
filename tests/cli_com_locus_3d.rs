//! `pushproof com-locus` on 3D part pairs (vertex lists): success with JSON
//! output, typed errors with exit code 2 for bad input.

use std::process::Command;

fn run(json: &str, extra: &[&str]) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!("pushproof-cli3d-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("pair{}.json", json.len()));
    std::fs::write(&path, json).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .arg("com-locus")
        .arg(&path)
        .args(extra)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const CUBES: &str = r#"{"inner": [[-1,-1,-1],[1,-1,-1],[-1,1,-1],[1,1,-1],[-1,-1,1],[1,-1,1],[-1,1,1],[1,1,1],[0,0,0]],
 "outer": [["-5/4",-1,-1],[1,-1,-1],[-1,1,-1],[1,1,-1],[-1,-1,1],[1,-1,1],[-1,1,1],[1,1,"3/2"]]}"#;

#[test]
fn com_locus_3d_pair_prints_exact_json_and_warns_on_non_extreme_vertices() {
    let (code, out, err) = run(CUBES, &["-k", "6", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["directions"].as_array().unwrap().len(), 6);
    assert_eq!(v["inner"].as_array().unwrap().len(), 6);
    assert!(v["outer"]["vertices"].as_array().unwrap().len() >= 4);
    assert!(err.contains("inner[8] is not an extreme vertex"), "{err}");
}

#[test]
fn com_locus_3d_uses_the_largest_standard_set_and_says_so() {
    let (code, out, err) = run(CUBES, &["-k", "20"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("using 14 directions"), "{err}");
    assert!(out.contains("14 facets"), "{out}");
}

#[test]
fn com_locus_3d_rejects_inner_outside_outer_with_exit_2() {
    let bad = r#"{"inner": [[0,0,0],[3,0,0],[0,1,0],[0,0,1]], "outer": [[0,0,0],[2,0,0],[0,2,0],[0,0,2]]}"#;
    let (code, _, err) = run(bad, &["-k", "6"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("P_I ⊄ P_E") && err.contains("inner vertex 1"),
        "{err}"
    );
}

#[test]
fn com_locus_3d_rejects_flat_and_malformed_input_with_exit_2() {
    let flat = r#"{"inner": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]], "outer": [[0,0,0],[2,0,0],[0,2,0],[0,0,2]]}"#;
    let (code, _, err) = run(flat, &["-k", "6"]);
    assert_eq!(code, 2);
    assert!(err.contains("coplanar"), "{err}");
    let bad = r#"{"inner": [[0,0,0],[1,0,"x"],[0,1,0],[0,0,1]], "outer": [[0,0,0],[2,0,0],[0,2,0],[0,0,2]]}"#;
    let (code, _, err) = run(bad, &["-k", "6"]);
    assert_eq!(code, 2);
    assert!(err.contains("inner[1][2]"), "{err}");
}

fn check(path: &std::path::Path) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .arg("check")
        .arg(path)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr),
    )
}

#[test]
fn com_locus_3d_writes_a_certificate_that_check_accepts_and_rejects_when_tampered() {
    let dir = std::env::temp_dir().join(format!("pushproof-cli3d-cert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cert = dir.join("locus3d.json");
    let (code, out, err) = run(CUBES, &["-k", "6", "-o", cert.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("com-locus-3d-approximation"), "{out}");
    let (code, text) = check(&cert);
    assert_eq!(code, 0, "{text}");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
    assert_eq!(v["kind"], "com-locus-3d-approximation");
    v["facets"][1]["bound"] = serde_json::Value::String("-100".into());
    let bad = dir.join("tampered.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let (code, text) = check(&bad);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("direction 1"), "{text}");
    v["facets"][1].as_object_mut().unwrap().remove("sign_f_lo");
    std::fs::write(&bad, v.to_string()).unwrap();
    let (code, text) = check(&bad);
    assert_eq!(code, 2, "{text}");
    assert!(text.contains("facets[1].sign_f_lo"), "{text}");
}
