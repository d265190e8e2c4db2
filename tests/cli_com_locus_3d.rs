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
