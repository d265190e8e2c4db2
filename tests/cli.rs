//! End-to-end tests of the `pushproof` command line (the built binary):
//! plan → certify → check, tampered and garbage certificates, `--json`
//! output, a hand-written plan, every example part with every action,
//! `show`, `demo`, and bad input (exit 2 with a message naming the problem).
//! `reproduce` is not run here (slow).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

use serde_json::Value;

const ACTIONS: [&str; 3] = ["push", "squeeze", "push-squeeze"];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh, unique temporary directory (removed when dropped).
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        static N: AtomicUsize = AtomicUsize::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0);
        let dir = std::env::temp_dir().join(format!(
            "pushproof-cli-{name}-{}-{}-{nanos}",
            std::process::id(),
            N.fetch_add(1, Ordering::SeqCst)
        ));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
    fn path(&self, file: &str) -> PathBuf {
        self.0.join(file)
    }
    fn write(&self, file: &str, text: &str) -> PathBuf {
        let p = self.path(file);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

struct Run {
    code: i32,
    stdout: String,
    stderr: String,
    cmd: String,
}

impl Run {
    fn all(&self) -> String {
        format!("{}{}", self.stdout, self.stderr)
    }
    fn expect(&self, code: i32) -> &Run {
        assert_eq!(
            self.code, code,
            "`{}` exited {} (want {code})\nstdout:\n{}\nstderr:\n{}",
            self.cmd, self.code, self.stdout, self.stderr
        );
        self
    }
    fn json(&self) -> Value {
        serde_json::from_str(self.stdout.trim()).unwrap_or_else(|e| {
            panic!("`{}`: stdout is not JSON ({e}):\n{}", self.cmd, self.stdout)
        })
    }
}

/// Run the binary from the crate root (so `examples/parts/...` resolves).
fn run<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> Run {
    let out: Output = Command::new(env!("CARGO_BIN_EXE_pushproof"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run pushproof");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        cmd: format!(
            "pushproof {}",
            args.iter()
                .map(|a| a.as_ref().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join(" ")
        ),
    }
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// `plan -o PLAN`, `certify PLAN -o CERT`: returns the certificate path.
fn plan_and_certify(dir: &TempDir, part: &str, action: &str, stem: &str) -> PathBuf {
    let plan = dir.path(&format!("{stem}.plan.json"));
    let cert = dir.path(&format!("{stem}.cert.json"));
    run(&["plan", part, "--action", action, "-o", p(&plan)]).expect(0);
    assert!(plan.exists(), "plan -o did not write {}", plan.display());
    let c = run(&["certify", p(&plan), "-o", p(&cert)]);
    c.expect(0);
    assert!(c.stdout.contains("CERTIFIED"), "{}", c.stdout);
    assert!(cert.exists());
    cert
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn write_json(dir: &TempDir, file: &str, v: &Value) -> PathBuf {
    dir.write(file, &serde_json::to_string_pretty(v).unwrap())
}

// ------------------------------------------------------------ the main path

#[test]
fn plan_certify_check_a_rectangle() {
    let dir = TempDir::new("roundtrip");
    let cert = plan_and_certify(&dir, "examples/parts/rectangle.json", "push", "rect");
    let c = run(&["check", p(&cert)]);
    c.expect(0);
    assert!(c.stdout.starts_with("VALID"), "{}", c.stdout);
    assert!(c.stdout.contains("final orientation"), "{}", c.stdout);

    // --json: every report has a status.
    let j = run(&["--json", "check", p(&cert)]);
    j.expect(0);
    let v = j.json();
    assert_eq!(v["status"], "valid", "{v}");
    assert_eq!(v["symmetry"], 2, "{v}");
    assert_eq!(
        v["final_orientations"].as_array().map(Vec::len),
        Some(2),
        "{v}"
    );
    assert!(v["violations"].as_array().is_some_and(Vec::is_empty), "{v}");

    let plan = dir.path("rect.plan.json");
    let j = run(&["--json", "certify", p(&plan)]);
    j.expect(0);
    assert_eq!(j.json()["status"], "valid");

    // `plan --json` prints the plan file itself.
    let j = run(&["--json", "plan", "examples/parts/rectangle.json"]);
    j.expect(0);
    let v = j.json();
    assert_eq!(v["action"], "push");
    assert!(v["angles"].as_array().is_some_and(|a| !a.is_empty()), "{v}");
}

// ------------------------------------------------------------------ tamper

#[test]
fn a_tampered_certificate_is_invalid_with_the_step() {
    let dir = TempDir::new("tamper");
    let cert = plan_and_certify(&dir, "examples/parts/rectangle.json", "push", "rect");
    let orig = read_json(&cert);
    assert!(orig["steps"].as_array().unwrap().len() >= 2);

    // (a) the claimed state after step 2 names the other rest.
    let mut v = orig.clone();
    let i = v["steps"][1]["state_first"]["index"].as_u64().unwrap();
    v["steps"][1]["state_first"]["index"] = Value::from(1 - i);
    let t = write_json(&dir, "t_index.json", &v);
    let r = run(&["check", p(&t)]);
    r.expect(1);
    assert!(r.stdout.contains("INVALID: step 2"), "{}", r.stdout);

    // (b) the second jaw angle moved to 1/10 rad (shift updated too): both
    // rests now land in other steps than the hints say.
    let mut v = orig.clone();
    assert_eq!(v["angles"][0]["exact"], "0");
    v["angles"][1]["exact"] = Value::from("1/10");
    v["angles"][1]["approx"] = Value::from(0.1);
    v["steps"][1]["shift"]["exact"] = Value::from("1/10");
    let t = write_json(&dir, "t_angle.json", &v);
    let r = run(&["check", p(&t)]);
    r.expect(1);
    assert!(r.stdout.contains("INVALID: step 2"), "{}", r.stdout);
    assert!(r.stdout.contains("lands"), "{}", r.stdout);

    // (c) the angle alone changed: the shift hint no longer matches.
    let mut v = orig.clone();
    v["angles"][1]["exact"] = Value::from("1/10");
    let t = write_json(&dir, "t_angle_only.json", &v);
    let r = run(&["check", p(&t)]);
    r.expect(1);
    assert!(r.stdout.contains("INVALID: step 2: shift"), "{}", r.stdout);

    // --json on an invalid certificate.
    let j = run(&["--json", "check", p(&t)]);
    j.expect(1);
    let v = j.json();
    assert_eq!(v["status"], "invalid", "{v}");
    let vs = v["violations"].as_array().unwrap();
    assert!(
        vs.iter().any(|x| x["step"] == 2 && x["kind"] == "invalid"),
        "{v}"
    );
}

#[test]
fn garbage_certificates_are_unusable() {
    let dir = TempDir::new("garbage");
    for (name, text) in [
        ("garbage.json", "this is not json"),
        ("empty.json", ""),
        ("object.json", "{}"),
        ("array.json", "[1, 2, 3]"),
        (
            "wrong_format.json",
            r#"{"format": "x", "version": 1, "kind": "perfect-part-plan", "part": {}, "action": "push", "angles": [], "symmetry": 1, "steps": [], "outcome": {"rest": {"index": 0, "dir": "1,0"}, "final_orientations": []}}"#,
        ),
    ] {
        let f = dir.write(name, text);
        let r = run(&["check", p(&f)]);
        r.expect(2);
        assert!(!r.stderr.is_empty(), "{name}: no message");
        let j = run(&["--json", "check", p(&f)]);
        j.expect(2);
        let v = j.json();
        assert_eq!(v["status"], "unusable", "{name}: {v}");
        assert!(v["error"].as_str().is_some_and(|e| !e.is_empty()), "{v}");
    }
    // A certificate whose part is broken (bow-tie outline): unusable, not invalid.
    let cert = plan_and_certify(&dir, "examples/parts/rectangle.json", "push", "rect");
    let mut v = read_json(&cert);
    v["part"]["outline"] = serde_json::json!([[0, 0], [10, 10], [10, 0], [0, 10]]);
    let f = write_json(&dir, "bad_part.json", &v);
    let r = run(&["check", p(&f)]);
    r.expect(2);
    assert!(r.stderr.contains("not simple"), "{}", r.stderr);
}

// ------------------------------------------------------ hand-written plans

/// The 60 × 30 rectangle, COM (30, 15), pushed: rests at the edge normals
/// ψ ∈ {0, π/2, π, 3π/2}; breaks at the vertex directions from the COM,
/// ±atan(1/2) and π ± atan(1/2). Push-symmetry 2 (period π).
///
/// β₁ = 0: every rest possible, φ = β₁ − ψ* ∈ {0, −π/2} (mod π).
/// β₂ = π/4: ψ = β₂ − φ ∈ {π/4, 3π/4}, both strictly inside the step
/// (atan(1/2), π − atan(1/2)) ≈ (0.4636, 2.6779), whose rest is ψ* = π/2.
/// So φ_final = π/4 − π/2 = −π/4, i.e. 7π/4 and (symmetric copy) 3π/4.
fn hand_plan(finals: &[f64]) -> Value {
    let part: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("examples/parts/rectangle.json")).unwrap(),
    )
    .unwrap();
    serde_json::json!({
        "part": part,
        "action": "push",
        "angles": [0.0, std::f64::consts::FRAC_PI_4],
        "final_orientations": finals,
        "note": "written by hand (extra fields are allowed)"
    })
}

#[test]
fn a_hand_written_plan_certifies_and_a_wrong_claim_is_rejected() {
    let dir = TempDir::new("hand");
    let three_pi_4 = 3.0 * std::f64::consts::FRAC_PI_4;
    let seven_pi_4 = 7.0 * std::f64::consts::FRAC_PI_4;
    let plan = write_json(
        &dir,
        "hand.plan.json",
        &hand_plan(&[three_pi_4, seven_pi_4]),
    );
    let cert = dir.path("hand.cert.json");
    let r = run(&["certify", p(&plan), "-o", p(&cert)]);
    r.expect(0);
    assert!(r.stdout.contains("CERTIFIED"), "{}", r.stdout);
    assert!(
        r.stdout.contains("2.356194490") && r.stdout.contains("5.497787144"),
        "{}",
        r.stdout
    );
    let c = run(&["check", p(&cert)]);
    c.expect(0);
    assert!(c.stdout.starts_with("VALID"), "{}", c.stdout);
    // The certified enclosures contain 3π/4 and 7π/4.
    let j = run(&["--json", "check", p(&cert)]).json();
    let mut got: Vec<f64> = j["final_orientations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o["approx"].as_f64().unwrap())
        .collect();
    got.sort_by(f64::total_cmp);
    assert!(
        (got[0] - three_pi_4).abs() < 1e-12 && (got[1] - seven_pi_4).abs() < 1e-12,
        "{got:?}"
    );

    // A wrong claim (the orientation of β₂ = 7π/4 instead, π/4 and 5π/4): exit 1.
    for wrong in [
        vec![
            std::f64::consts::FRAC_PI_4,
            5.0 * std::f64::consts::FRAC_PI_4,
        ],
        vec![three_pi_4],
        vec![three_pi_4, 5.4],
    ] {
        let plan = write_json(&dir, "wrong.plan.json", &hand_plan(&wrong));
        let r = run(&["certify", p(&plan)]);
        r.expect(1);
        assert!(
            r.stderr.contains("claims final orientation"),
            "{wrong:?}: {}",
            r.stderr
        );
        let j = run(&["--json", "certify", p(&plan)]);
        j.expect(1);
        assert_eq!(j.json()["status"], "invalid");
    }
    // A plan that does not orient (one push leaves two rests): exit 1.
    let mut v = hand_plan(&[0.0]);
    v["angles"] = serde_json::json!([0.0]);
    let plan = write_json(&dir, "one.plan.json", &v);
    let r = run(&["certify", p(&plan)]);
    r.expect(1);
    assert!(r.stderr.contains("does not orient"), "{}", r.stderr);
    // An empty plan, and a plan with an unknown action: exit 2.
    let mut v = hand_plan(&[]);
    v["angles"] = serde_json::json!([]);
    let plan = write_json(&dir, "empty.plan.json", &v);
    run(&["certify", p(&plan)]).expect(2);
    let mut v = hand_plan(&[three_pi_4, seven_pi_4]);
    v["action"] = Value::from("shove");
    let plan = write_json(&dir, "shove.plan.json", &v);
    let r = run(&["certify", p(&plan)]);
    r.expect(2);
    assert!(r.stderr.contains("unknown action 'shove'"), "{}", r.stderr);
}

// ----------------------------------------------------- every example part

#[test]
fn every_example_part_plans_certifies_and_checks_for_every_action() {
    let dir = TempDir::new("examples");
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("examples/parts"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("json" | "dxf")))
        .collect();
    files.sort();
    assert!(
        files.iter().any(|f| f.ends_with("bracket.dxf")),
        "{files:?}"
    );
    assert!(files.len() >= 9, "{files:?}");
    for f in &files {
        let rel = f.strip_prefix(root()).unwrap();
        let stem = f.file_name().unwrap().to_str().unwrap().replace('.', "_");
        for action in ACTIONS {
            let cert = plan_and_certify(&dir, p(rel), action, &format!("{stem}.{action}"));
            let c = run(&["check", p(&cert)]);
            c.expect(0);
            assert!(
                c.stdout.starts_with("VALID"),
                "{}: {action}: {}",
                rel.display(),
                c.stdout
            );
        }
    }
}

#[test]
fn show_writes_an_svg() {
    let dir = TempDir::new("show");
    for (part, action) in [
        ("examples/parts/rectangle.json", "push"),
        ("examples/parts/l_bracket_hole.json", "squeeze"),
        ("examples/parts/bracket.dxf", "push-squeeze"),
    ] {
        let svg = dir.path("fig.svg");
        run(&["show", part, "--svg", p(&svg), "--action", action]).expect(0);
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(
            text.starts_with("<svg"),
            "{part}: {}",
            &text[..text.len().min(80)]
        );
        assert!(text.trim_end().ends_with("</svg>"));
    }
    // plan --svg too.
    let svg = dir.path("plan.svg");
    run(&["plan", "examples/parts/rectangle.json", "--svg", p(&svg)]).expect(0);
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

#[test]
fn demo_plans_certifies_and_checks_every_built_in_part() {
    let dir = TempDir::new("demo");
    let out = dir.path("demo");
    let r = run(&["demo", "--out", p(&out)]);
    r.expect(0);
    let valid = r
        .stdout
        .lines()
        .filter(|l| l.trim_end().ends_with("VALID"))
        .count();
    assert!(valid >= 24, "{valid} VALID rows:\n{}", r.stdout);
    assert!(!r.stdout.contains("FAILED"), "{}", r.stdout);
    let certs = demo_certificates(&out);
    assert!(certs.len() >= 8, "{certs:?}");
    // The certificates demo writes are checked again, independently.
    for c in &certs {
        run(&["check", p(c)]).expect(0);
    }
    let j = run(&["--json", "demo", "--out", p(&out)]);
    j.expect(0);
    let rows = j.json();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), valid);
    assert!(rows.iter().all(|r| r["status"] == "VALID"), "{rows:?}");
}

fn demo_certificates(out: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_str().is_some_and(|s| s.ends_with(".cert.json")))
        .collect();
    v.sort();
    v
}

// -------------------------------------------------------------- bad input

/// `plan FILE` exits 2 and the message names the file and each `needle`.
fn bad_part(dir: &TempDir, file: &str, text: Option<&str>, needles: &[&str]) {
    let path = match text {
        Some(t) => dir.write(file, t),
        None => dir.path(file),
    };
    let r = run(&["plan", p(&path)]);
    r.expect(2);
    assert!(
        r.stderr.contains(file),
        "message does not name the file {file}: {}",
        r.stderr
    );
    for n in needles {
        assert!(
            r.stderr.contains(n),
            "{file}: message lacks {n:?}: {}",
            r.stderr
        );
    }
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    let j = run(&["--json", "plan", p(&path)]);
    j.expect(2);
    assert_eq!(j.json()["status"], "unusable", "{}", j.stdout);
}

#[test]
fn bad_input_exits_2_with_a_message_naming_the_problem() {
    let dir = TempDir::new("bad");
    bad_part(&dir, "nonexistent.json", None, &["cannot read"]);
    bad_part(
        &dir,
        "malformed.json",
        Some(r#"{"outline": [[0, 0], [10, 0],"#),
        &["malformed JSON"],
    );
    bad_part(
        &dir,
        "bowtie.json",
        Some(r#"{"outline": [[0, 0], [10, 10], [10, 0], [0, 10]]}"#),
        &["not simple", "crosses"],
    );
    bad_part(
        &dir,
        "hole_outside.json",
        Some(
            r#"{"outline": [[0, 0], [10, 0], [10, 10], [0, 10]], "holes": [[[20, 20], [21, 20], [21, 21]]]}"#,
        ),
        &["hole 0", "outside the outline"],
    );
    bad_part(
        &dir,
        "com_outside.json",
        Some(r#"{"outline": [[0, 0], [10, 0], [10, 10], [0, 10]], "center_of_mass": [20, 5]}"#),
        &["center_of_mass", "outside the convex hull"],
    );
    bad_part(
        &dir,
        "nan.json",
        Some(r#"{"outline": [[0, 0], ["NaN", 0], [10, 10], [0, 10]]}"#),
        &["outline[1][0]", "not finite"],
    );
    bad_part(
        &dir,
        "part.txt",
        Some("0 0\n1 0\n0 1\n"),
        &["unknown part file type"],
    );
    bad_part(&dir, "bad.dxf", Some("0\nSECTION\n2\nENTITIES\n"), &[]);

    // Unknown action name.
    let r = run(&["plan", "examples/parts/rectangle.json", "--action", "shove"]);
    r.expect(2);
    assert!(
        r.stderr.contains("unknown action 'shove'") && r.stderr.contains("push-squeeze"),
        "{}",
        r.stderr
    );
    let r = run(&[
        "show",
        "examples/parts/rectangle.json",
        "--svg",
        p(&dir.path("x.svg")),
        "--action",
        "shove",
    ]);
    r.expect(2);
    assert!(r.stderr.contains("unknown action"), "{}", r.stderr);
    // Unknown planner.
    let r = run(&[
        "plan",
        "examples/parts/rectangle.json",
        "--planner",
        "magic",
    ]);
    r.expect(2);
    assert!(r.stderr.contains("unknown planner 'magic'"), "{}", r.stderr);
    // Nonexistent plan and certificate files.
    let r = run(&["certify", p(&dir.path("no_plan.json"))]);
    r.expect(2);
    assert!(r.stderr.contains("no_plan.json"), "{}", r.stderr);
    let r = run(&["check", p(&dir.path("no_cert.json"))]);
    r.expect(2);
    assert!(r.stderr.contains("no_cert.json"), "{}", r.stderr);
    // A plan file with a NaN angle (as a string: not a number at all) and a
    // plan whose part has a NaN coordinate.
    let mut v = hand_plan(&[0.0]);
    v["angles"] = serde_json::json!([0.0, "NaN"]);
    let f = write_json(&dir, "nan_angle.plan.json", &v);
    run(&["certify", p(&f)]).expect(2);
    let mut v = hand_plan(&[0.0]);
    v["part"]["outline"][1][0] = Value::from("NaN");
    let f = write_json(&dir, "nan_part.plan.json", &v);
    let r = run(&["certify", p(&f)]);
    r.expect(2);
    assert!(r.stderr.contains("not finite"), "{}", r.stderr);
}

// -------------------------------------------- bugs found (reported; ignored)

/// BUG: a certificate with no actions (`"angles": []`, `"steps": []`) is
/// reported `VALID: final orientation(s)  rad` with exit 0.
#[test]
fn check_rejects_a_certificate_with_no_actions() {
    let dir = TempDir::new("bug-empty");
    let cert = plan_and_certify(&dir, "examples/parts/rectangle.json", "push", "rect");
    let mut v = read_json(&cert);
    v["angles"] = serde_json::json!([]);
    v["steps"] = serde_json::json!([]);
    let f = write_json(&dir, "empty.cert.json", &v);
    let r = run(&["check", p(&f)]);
    assert_ne!(r.code, 0, "an empty plan is VALID: {}", r.stdout);
}

/// BUG: an exact angle of 1e4000 rad panics the checker (exit 101, a dashu
/// "internal error: not enough memory allocated" from `enclosure::pi` at
/// ≳ 10^4 bits). Over-limit numbers should give exit 2 with a clear message.
#[test]
fn check_gives_a_clear_error_for_a_huge_angle() {
    let dir = TempDir::new("bug-huge");
    let cert = plan_and_certify(&dir, "examples/parts/rectangle.json", "push", "rect");
    let mut v = read_json(&cert);
    v["angles"][1]["exact"] = Value::from("1e4000");
    v["steps"][1]["shift"]["exact"] = Value::from("1e4000");
    let f = write_json(&dir, "huge.cert.json", &v);
    let r = run(&["check", p(&f)]);
    assert!(
        !r.stderr.contains("panicked"),
        "check panicked: {}",
        r.stderr
    );
    assert!(r.code == 1 || r.code == 2, "exit {}: {}", r.code, r.all());
}

/// BUG: `demo` writes `{name}.plan.json`, `{name}.cert.json`, `{name}.svg`
/// for every action to the same three files (`out.join("{name}.{action}")
/// .with_extension("plan.json")` replaces the `.{action}` "extension"), so
/// only the last action's (push-squeeze) files survive: 8 certificates for
/// 24 rows.
#[test]
fn demo_writes_one_certificate_per_part_and_action() {
    let dir = TempDir::new("bug-demo");
    let out = dir.path("demo");
    let r = run(&["--json", "demo", "--out", p(&out)]);
    r.expect(0);
    let rows = r.json().as_array().unwrap().len();
    let certs = demo_certificates(&out);
    assert_eq!(
        certs.len(),
        rows,
        "{} certificates for {rows} rows: {certs:?}",
        certs.len()
    );
    let actions: std::collections::BTreeSet<String> = certs
        .iter()
        .map(|c| read_json(c)["action"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(actions.len(), 3, "{actions:?}");
}

/// BUG: `check` on a file that is not a certificate says "not a pushproof
/// certificate: …" without naming the file (DESIGN.md: every input problem
/// names the file).
#[test]
fn check_names_the_unusable_certificate_file() {
    let dir = TempDir::new("bug-name");
    let f = dir.write("garbage.cert.json", "garbage");
    let r = run(&["check", p(&f)]);
    r.expect(2);
    assert!(r.stderr.contains("garbage.cert.json"), "{}", r.stderr);
}

/// BUG: part-file errors that wrap a source print it twice (`{file}:
/// {source}` plus anyhow's `{:#}` chain), e.g. "nonexistent.json: cannot read
/// the file: No such file or directory (os error 2): No such file or
/// directory (os error 2)", and the center-of-mass message repeated whole.
#[test]
fn error_messages_are_not_repeated() {
    let dir = TempDir::new("bug-dup");
    let com = dir.write(
        "com_outside.json",
        r#"{"outline": [[0, 0], [10, 0], [10, 10], [0, 10]], "center_of_mass": [20, 5]}"#,
    );
    for f in [dir.path("nonexistent.json"), com] {
        let r = run(&["plan", p(&f)]);
        r.expect(2);
        let msg = r.stderr.trim().trim_start_matches("error: ");
        let parts: Vec<&str> = msg.split(": ").collect();
        assert!(!has_repeated_clause(&parts), "repeated message: {msg}");
    }
}

/// `true` when a long clause of the message occurs twice (the source
/// printed by both Display and the anyhow chain).
fn has_repeated_clause(parts: &[&str]) -> bool {
    parts
        .iter()
        .enumerate()
        .any(|(i, a)| a.len() > 20 && parts[i + 1..].contains(a))
}
