//! The `pushproof` command line: parses, validates and calls the library.
//!
//! Exit codes: 0 ok / VALID; 1 INVALID, NOT ROBUST, or a plan that cannot be
//! certified; 2 unusable input (bad file, bad field, bad geometry).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use serde_json::json;

use pushproof::certify::{CertifyError, plan_and_certify};
use pushproof::check::{
    CheckReport, ViolationKind, check_certificate, check_document, parse_certificate,
};
use pushproof::io::plan_file::{PlanFile, parse_plan};
use pushproof::io::{load_part, parse_part_json, part_to_json};
use pushproof::mech::Action;
use pushproof::plan::{PlanOptions, Planner, StepSource};

#[derive(Parser)]
#[command(
    name = "pushproof",
    version,
    about = "Certified sensorless orienting plans for planar parts"
)]
struct Cli {
    /// Machine-readable JSON output.
    #[arg(long, global = true)]
    json: bool,
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Plan, certify and check every built-in example part (the main job on built-in data).
    Demo {
        /// Directory for plans, certificates and figures.
        #[arg(long, default_value = "out/demo")]
        out: PathBuf,
    },
    /// Plan an orienting action sequence for a part (JSON or DXF).
    Plan {
        /// Part file.
        part: PathBuf,
        /// push, squeeze or push-squeeze.
        #[arg(long, default_value = "push")]
        action: String,
        /// goldberg (shortest) or chen-ierardi.
        #[arg(long, default_value = "goldberg")]
        planner: String,
        /// Write the plan file here.
        #[arg(short, long)]
        o: Option<PathBuf>,
        /// Write an SVG figure (part and transfer function with the plan) here.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Toleranced parts (`inner`/`outer`): at most this many pushes (default 20).
        #[arg(long)]
        pushes: Option<usize>,
    },
    /// Certify a plan file with exact arithmetic.
    Certify {
        /// Plan file.
        plan: PathBuf,
        /// Write the certificate here.
        #[arg(short, long)]
        o: Option<PathBuf>,
    },
    /// Check a certificate (trusted, exact).
    Check {
        /// Certificate file.
        cert: PathBuf,
    },
    /// Draw a part, its radius or diameter function and its transfer function.
    Show {
        /// Part file.
        part: PathBuf,
        /// SVG output.
        #[arg(long)]
        svg: PathBuf,
        /// Action whose functions to draw.
        #[arg(long, default_value = "push")]
        action: String,
    },
    /// Certified outer and inner approximations of the centre-of-mass locus
    /// COM(P_I, P_E) of a part with shape variation (2D).
    ComLocus(cli::com_locus::ComLocusArgs),
    /// Shape tolerance: certified tolerance radii (shape-tolerance paper).
    Tolerance {
        #[command(subcommand)]
        cmd: ToleranceCmd,
    },
    /// List every valid right-angle-fixel + clamp design of a convex part,
    /// ranked by certified shape tolerance (paper §4, Fig. 19).
    FixtureDesign(cli::tolerance_fixture::FixtureDesignArgs),
    /// Run the §4.5 Table 2 Monte Carlo (paper protocol, default 5000 trials per level).
    FixtureTable2(cli::tolerance_fixture::FixtureTable2Args),
    /// Check every registered paper claim, write the report, and regenerate
    /// `proofs/`, `counterexamples/` and `docs/claims.md` under `--root`.
    Reproduce {
        /// Output directory for the report.
        #[arg(long, default_value = "out/report")]
        out: PathBuf,
        /// Repository root whose `proofs/`, `counterexamples/`, `docs/claims.md` are rewritten.
        #[arg(long, default_value = ".")]
        root: PathBuf,
    },
}

#[derive(Subcommand)]
enum ToleranceCmd {
    /// Certified feeding tolerance radius [ε_lo, ε_hi] of the nominal left
    /// Chen–Ierardi plan (§3), with a feeding-tolerance certificate.
    Feed(cli::tolerance_feed::FeedArgs),
    /// The Monte Carlo reproduction of Table 1 (§3.7) on our nine parts.
    Table1(cli::tolerance_feed::Table1Args),
    /// Certified tolerance ε of a right-angle fixel + clamp design (paper §4).
    Fixture(cli::tolerance_fixture::FixtureArgs),
}

/// The error chain as one line, leaving out a cause whose text the message
/// before it already contains (library errors print their source).
fn error_text(e: &anyhow::Error) -> String {
    let mut out = String::new();
    for cause in e.chain() {
        let t = cause.to_string();
        if !out.contains(&t) {
            if !out.is_empty() {
                out.push_str(": ");
            }
            out.push_str(&t);
        }
    }
    out
}

/// `println!` that ignores a closed stdout (e.g. piped into `head`) instead
/// of panicking.
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

// Declared after `out!` so the subcommand files can use it.
mod cli;

/// An error carrying its exit code.
#[derive(Debug)]
struct Exit(u8, anyhow::Error);

fn bad_input<E: Into<anyhow::Error>>(e: E) -> Exit {
    Exit(2, e.into())
}

fn main() -> ExitCode {
    // The DXF reader (dxf/chrono) panics on some malformed header dates;
    // `io::dxf_import` catches those panics and returns a typed error, so
    // keep their messages off the user's terminal. Every other panic is
    // reported as usual.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let third_party = info
            .location()
            .is_some_and(|l| l.file().contains("/dxf-") || l.file().contains("/chrono-"));
        if !third_party {
            default_hook(info);
        }
    }));
    let cli = Cli::parse();
    match run(&cli) {
        Ok(code) => ExitCode::from(code),
        Err(Exit(code, e)) => {
            let msg = error_text(&e);
            if cli.json {
                out!(
                    "{}",
                    json!({"status": if code == 2 {"unusable"} else {"invalid"}, "error": msg})
                );
            } else {
                eprintln!("error: {msg}");
            }
            ExitCode::from(code)
        }
    }
}

fn run(cli: &Cli) -> Result<u8, Exit> {
    match &cli.cmd {
        Cmd::Demo { out } => demo(out, cli.json).map_err(bad_input),
        Cmd::Plan {
            part,
            action,
            planner,
            o,
            svg,
            pushes,
        } => cmd_plan(
            part,
            *pushes,
            action,
            planner,
            o.as_deref(),
            svg.as_deref(),
            cli.json,
        ),
        Cmd::Certify { plan, o } => cmd_certify(plan, o.as_deref(), cli.json),
        Cmd::Check { cert } => cmd_check(cert, cli.json),
        Cmd::Show { part, svg, action } => cmd_show(part, svg, action),
        Cmd::Reproduce { out, root } => cmd_reproduce(out, root, cli.json),
        Cmd::ComLocus(args) => cli::com_locus::run(args, cli.json),
        Cmd::Tolerance { cmd } => match cmd {
            ToleranceCmd::Feed(a) => cli::tolerance_feed::run_feed(a, cli.json),
            ToleranceCmd::Table1(a) => cli::tolerance_feed::run_table1(a, cli.json),
            ToleranceCmd::Fixture(a) => cli::tolerance_fixture::run_fixture(a, cli.json),
        },
        Cmd::FixtureDesign(a) => cli::tolerance_fixture::run_design(a, cli.json),
        Cmd::FixtureTable2(a) => cli::tolerance_fixture::run_table2_cmd(a, cli.json),
    }
}

fn write(path: &Path, text: &str) -> Result<(), Exit> {
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating {}", dir.display()))
            .map_err(bad_input)?;
    }
    std::fs::write(path, text)
        .with_context(|| format!("writing {}", path.display()))
        .map_err(bad_input)
}

fn parse_action(a: &str) -> Result<Action, Exit> {
    a.parse::<Action>().map_err(bad_input)
}

fn plan_file_of(
    part: &pushproof::geom::Part,
    action: Action,
    planner: Planner,
    p: &pushproof::plan::Plan,
) -> PlanFile {
    PlanFile {
        part: part_to_json(part),
        action: action.name().into(),
        angles: p.angles.clone(),
        final_orientations: p.final_orientations.clone(),
        planner: Some(planner.name().into()),
        symmetry: Some(p.symmetry),
        margins: Some(
            p.steps
                .iter()
                .map(|s| if s.margin.is_finite() { s.margin } else { -1.0 })
                .collect(),
        ),
    }
}

/// Plan and certify (fast path, then exact-guided fallback).
fn make_plan_file(
    part: &pushproof::geom::Part,
    action: Action,
    planner: Planner,
) -> Result<
    (
        PlanFile,
        pushproof::plan::Plan,
        pushproof::certify::Certified,
        StepSource,
    ),
    Exit,
> {
    let (p, c, src) = plan_and_certify(
        part,
        part_to_json(part),
        action,
        planner,
        &PlanOptions::default(),
    )
    .map_err(|e| Exit(1, e.into()))?;
    Ok((plan_file_of(part, action, planner, &p), p, c, src))
}

/// The file's JSON when it is a toleranced part (`inner` and `outer`).
fn read_toleranced_json(path: &Path) -> Option<serde_json::Value> {
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("dxf"))
    {
        return None;
    }
    let text = std::fs::read_to_string(path).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    pushproof::io::toleranced_part::is_toleranced_json(&v).then_some(v)
}

fn cmd_plan(
    part: &Path,
    pushes: Option<usize>,
    action: &str,
    planner: &str,
    o: Option<&Path>,
    svg: Option<&Path>,
    as_json: bool,
) -> Result<u8, Exit> {
    if let Some(v) = read_toleranced_json(part) {
        return cli::orient_plan::run(&v, part, pushes, o, svg, as_json);
    }
    let part = load_part(part).map_err(bad_input)?;
    let action = parse_action(action)?;
    let planner: Planner = planner.parse().map_err(bad_input)?;
    let (pf, p, c, src) = make_plan_file(&part, action, planner)?;
    let text = serde_json::to_string_pretty(&pf).map_err(bad_input)?;
    if let Some(o) = o {
        write(o, &text)?;
    }
    if let Some(svg) = svg {
        write(svg, &plan_figure(&part, action, Some(&p)))?;
    }
    if as_json {
        out!("{text}");
    } else {
        out!(
            "{}: {} plan, {} action(s) ({}), orients up to {}-fold symmetry",
            part.label(),
            action,
            p.angles.len(),
            planner.name(),
            p.symmetry
        );
        for (i, (a, s)) in p.angles.iter().zip(&p.steps).enumerate() {
            let m = if s.margin.is_finite() {
                format!("margin ±{:.4} rad", s.margin)
            } else {
                "any angle".into()
            };
            out!(
                "  {:>2}. β = {:>8.5} rad ({:>7.2}°)  {m}",
                i + 1,
                a,
                a.to_degrees()
            );
        }
        out!(
            "  final orientation(s): {}",
            p.final_orientations
                .iter()
                .map(|f| format!("{f:.6}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let worst = c
            .report
            .margins
            .iter()
            .flatten()
            .map(|m| m.to_f64())
            .fold(f64::INFINITY, f64::min);
        out!(
            "  certified exactly{}{}",
            if worst.is_finite() {
                format!(
                    "; every jaw angle may err by ±{:.3e} rad (half the smallest certified margin)",
                    worst / 2.0
                )
            } else {
                String::new()
            },
            if src == StepSource::ExactGuided {
                "; the f64 fast path was wrong for this part, planned on the exact transfer function"
            } else {
                ""
            }
        );
        if o.is_none() {
            out!("  (use -o PLAN to save; then `pushproof certify PLAN`)");
        }
    }
    Ok(0)
}

fn certify_plan_file(pf: &PlanFile, label: &str) -> Result<pushproof::certify::Certified, Exit> {
    let part = pushproof::io::SourcedPart::parse(pf.part.clone(), &format!("{label}: part"))
        .map_err(bad_input)?;
    let action = parse_action(&pf.action)?;
    pushproof::certify::certify_sourced(&part, action, &pf.angles, Some(&pf.final_orientations))
        .map_err(|e| match e {
            CertifyError::NonFinite(_) | CertifyError::Empty => Exit(2, e.into()),
            other => Exit(1, other.into()),
        })
}

fn cmd_certify(plan: &Path, o: Option<&Path>, as_json: bool) -> Result<u8, Exit> {
    let text = std::fs::read_to_string(plan)
        .with_context(|| format!("reading {}", plan.display()))
        .map_err(bad_input)?;
    if let Ok(v) = serde_json::from_str::<serde_json::Value>(&text)
        && cli::orient_certify::is_toleranced_plan(&v)
    {
        return cli::orient_certify::run(&v, plan, o, as_json);
    }
    let pf = parse_plan(&text, &plan.display().to_string()).map_err(bad_input)?;
    let c = certify_plan_file(&pf, &plan.display().to_string())?;
    let cert_text = serde_json::to_string_pretty(&c.certificate).map_err(bad_input)?;
    if let Some(o) = o {
        write(o, &cert_text)?;
    }
    if as_json {
        out!("{}", report_json(&c.report));
    } else {
        print_report(&c.report, "CERTIFIED");
    }
    Ok(0)
}

fn cmd_check(cert: &Path, as_json: bool) -> Result<u8, Exit> {
    let text = std::fs::read_to_string(cert)
        .with_context(|| format!("reading {}", cert.display()))
        .map_err(bad_input)?;
    if let Ok(v) = serde_json::from_str::<serde_json::Value>(&text)
        && v["format"] == pushproof::claims::artifacts::PROOF_FORMAT
    {
        return check_bundle(&v, as_json);
    }
    if let Ok(v) = serde_json::from_str::<serde_json::Value>(&text)
        && v["kind"].is_string()
        && v["kind"] != "perfect-part-plan"
    {
        let r = check_document(&v)
            .with_context(|| format!("{}", cert.display()))
            .map_err(bad_input)?;
        return Ok(print_document(&r, as_json));
    }
    let c = parse_certificate(&text)
        .with_context(|| format!("{}", cert.display()))
        .map_err(bad_input)?;
    let report = check_certificate(&c)
        .with_context(|| format!("{}", cert.display()))
        .map_err(bad_input)?;
    if as_json {
        out!("{}", report_json(&report));
    } else if report.is_valid() {
        print_report(&report, "VALID");
    } else {
        for v in &report.violations {
            let tag = if v.kind == ViolationKind::Invalid {
                "INVALID"
            } else {
                "NOT ROBUST"
            };
            out!("{tag}: step {}: {}", v.step, v.reason);
        }
    }
    Ok(if report.is_valid() { 0 } else { 1 })
}

/// Check every plan certificate inside a claim proof bundle (`proofs/*.json`).
fn check_bundle(v: &serde_json::Value, as_json: bool) -> Result<u8, Exit> {
    let certs = pushproof::claims::artifacts::proof_certificates(v);
    let mut all_valid = true;
    let mut rows = Vec::new();
    for (witness, c) in &certs {
        let r = check_document(c)
            .with_context(|| format!("certificate of witness {witness}"))
            .map_err(bad_input)?;
        all_valid &= r.is_valid();
        rows.push((witness.clone(), r));
    }
    let id = v["claim"]["id"].as_str().unwrap_or("?");
    if as_json {
        let list: Vec<_> = rows
            .iter()
            .map(|(w, r)| json!({"witness": w, "report": r.to_json()}))
            .collect();
        out!(
            "{}",
            json!({"claim": id, "status": if all_valid {"valid"} else {"invalid"}, "evidence": v["evidence"]["status"], "certificates": list})
        );
    } else {
        for (w, r) in &rows {
            if r.is_valid() {
                out!("VALID: {id}: witness {w} ({})", r.kind);
            } else {
                for x in &r.violations {
                    out!("INVALID: {id}: witness {w}: {}: {}", x.location, x.reason);
                }
            }
        }
        out!(
            "{}: {} certificate(s) checked; claim evidence: {}",
            id,
            rows.len(),
            v["evidence"]["status"].as_str().unwrap_or("?")
        );
    }
    Ok(if all_valid { 0 } else { 1 })
}

/// Print a report of a non-plan certificate kind.
fn print_document(r: &pushproof::check::DocumentReport, as_json: bool) -> u8 {
    if as_json {
        out!("{}", r.to_json());
    } else if r.is_valid() {
        out!("VALID ({})", r.kind);
        for line in &r.summary {
            out!("  {line}");
        }
    } else {
        for x in &r.violations {
            let tag = match x.severity {
                pushproof::check::Severity::Invalid => "INVALID",
                _ => "NOT ROBUST",
            };
            out!("{tag}: {}: {}", x.location, x.reason);
        }
    }
    if r.is_valid() { 0 } else { 1 }
}

fn report_json(r: &CheckReport) -> serde_json::Value {
    json!({
        "status": if r.is_valid() { "valid" } else if r.has_invalid() { "invalid" } else { "not-robust" },
        "symmetry": r.symmetry,
        "final_orientations": r.final_orientations.iter().map(|(lo, hi)| json!({"lo": lo.to_exact_string(), "hi": hi.to_exact_string(), "approx": (lo.to_f64() + hi.to_f64()) / 2.0})).collect::<Vec<_>>(),
        "margins": r.margins.iter().map(|m| m.as_ref().map(|m| json!({"lower_bound": m.to_exact_string(), "approx": m.to_f64()}))).collect::<Vec<_>>(),
        "violations": r.violations.iter().map(|v| json!({"step": v.step, "kind": if v.kind == ViolationKind::Invalid {"invalid"} else {"not-robust"}, "reason": v.reason})).collect::<Vec<_>>(),
    })
}

fn print_report(r: &CheckReport, tag: &str) {
    let fin: Vec<String> = r
        .final_orientations
        .iter()
        .map(|(lo, hi)| format!("{:.9}", (lo.to_f64() + hi.to_f64()) / 2.0))
        .collect();
    out!(
        "{tag}: final orientation(s) {} rad (up to {}-fold symmetry)",
        fin.join(", "),
        r.symmetry
    );
    let ms: Vec<String> = r
        .margins
        .iter()
        .enumerate()
        .filter_map(|(i, m)| {
            m.as_ref()
                .map(|m| format!("step {}: ±{:.3e}", i + 1, m.to_f64()))
        })
        .collect();
    if !ms.is_empty() {
        out!("  certified jaw-angle margins (rad): {}", ms.join(", "));
    }
}

fn cmd_show(part: &Path, svg: &Path, action: &str) -> Result<u8, Exit> {
    let part = load_part(part).map_err(bad_input)?;
    let action = parse_action(action)?;
    write(svg, &plan_figure(&part, action, None))?;
    out!("wrote {}", svg.display());
    Ok(0)
}

fn cmd_reproduce(out: &Path, root: &Path, as_json: bool) -> Result<u8, Exit> {
    let ctx = pushproof::claims::ClaimContext::default();
    let results = pushproof::claims::run_all_with(&ctx, !as_json);
    pushproof::report::write_report(out, &results)
        .with_context(|| format!("writing the report to {}", out.display()))
        .map_err(bad_input)?;
    let files = pushproof::claims::artifacts::build_artifacts(&results, &ctx);
    pushproof::claims::artifacts::write_artifacts(root, &files)
        .with_context(|| format!("writing proofs under {}", root.display()))
        .map_err(bad_input)?;
    if as_json {
        let v: Vec<_> = results
            .iter()
            .map(|(c, e)| json!({"id": c.id, "status": e.status()}))
            .collect();
        out!("{}", serde_json::Value::Array(v));
    } else {
        for (c, e) in &results {
            out!("{:<44} {}", c.id, e.status());
        }
        out!(
            "report: {}; {} proof/counterexample files under {}",
            out.join("report.md").display(),
            files.len(),
            root.display()
        );
    }
    Ok(0)
}

/// The built-in example parts (embedded, so `demo` works from any directory).
const EXAMPLES: &[(&str, &str)] = &[
    (
        "rectangle",
        include_str!("../examples/parts/rectangle.json"),
    ),
    ("square", include_str!("../examples/parts/square.json")),
    (
        "right_triangle",
        include_str!("../examples/parts/right_triangle.json"),
    ),
    (
        "l_bracket_hole",
        include_str!("../examples/parts/l_bracket_hole.json"),
    ),
    (
        "near_symmetric_hexagon",
        include_str!("../examples/parts/near_symmetric_hexagon.json"),
    ),
    (
        "trapezoid",
        include_str!("../examples/parts/trapezoid.json"),
    ),
    (
        "thin_ngon",
        include_str!("../examples/parts/thin_ngon.json"),
    ),
    (
        "com_override",
        include_str!("../examples/parts/com_override.json"),
    ),
];

fn demo(out: &Path, as_json: bool) -> Result<u8> {
    std::fs::create_dir_all(out)?;
    let mut rows = Vec::new();
    let mut failures = 0;
    for (name, text) in EXAMPLES {
        let part = parse_part_json(text, name)?;
        for action in [Action::Push, Action::Squeeze, Action::PushSqueeze] {
            let outcome = (|| -> Result<(usize, f64, String), String> {
                let (pf, p, _, _) = make_plan_file(&part, action, Planner::Goldberg)
                    .map_err(|e| format!("{:#}", e.1))?;
                let c = certify_plan_file(&pf, name).map_err(|e| format!("{:#}", e.1))?;
                let file = |ext: &str| out.join(format!("{name}.{}.{ext}", action.name()));
                std::fs::write(
                    file("plan.json"),
                    serde_json::to_string_pretty(&pf).unwrap_or_default(),
                )
                .map_err(|e| e.to_string())?;
                std::fs::write(
                    file("cert.json"),
                    serde_json::to_string_pretty(&c.certificate).unwrap_or_default(),
                )
                .map_err(|e| e.to_string())?;
                std::fs::write(file("svg"), plan_figure(&part, action, Some(&p)))
                    .map_err(|e| e.to_string())?;
                let m = c
                    .report
                    .margins
                    .iter()
                    .flatten()
                    .map(|m| m.to_f64())
                    .fold(f64::INFINITY, f64::min);
                Ok((pf.angles.len(), m, "VALID".into()))
            })();
            match outcome {
                Ok((n, m, s)) => rows.push(json!({"part": name, "action": action.name(), "actions": n, "min_margin": if m.is_finite() {json!(m)} else {json!(null)}, "status": s})),
                Err(e) => {
                    failures += 1;
                    rows.push(json!({"part": name, "action": action.name(), "status": "FAILED", "error": e}))
                }
            }
        }
    }
    if as_json {
        out!("{}", serde_json::Value::Array(rows));
    } else {
        out!(
            "{:<24} {:<13} {:>7}  {:>12}  status",
            "part",
            "action",
            "actions",
            "min margin"
        );
        for r in &rows {
            let margin = r["min_margin"]
                .as_f64()
                .map(|m| format!("{m:.2e}"))
                .unwrap_or_else(|| "-".into());
            out!(
                "{:<24} {:<13} {:>7}  {:>12}  {}",
                r["part"].as_str().unwrap_or(""),
                r["action"].as_str().unwrap_or(""),
                r["actions"]
                    .as_u64()
                    .map(|n| n.to_string())
                    .unwrap_or_else(|| "-".into()),
                margin,
                r["status"].as_str().unwrap_or("")
            );
            if let Some(e) = r["error"].as_str() {
                out!("    {e}");
            }
        }
        out!("plans, certificates and figures in {}", out.display());
    }
    Ok(if failures == 0 { 0 } else { 1 })
}

/// One SVG with three panels: the part, its radius (or diameter) function,
/// and the transfer function with the plan's intervals.
fn plan_figure(
    part: &pushproof::geom::Part,
    action: Action,
    plan: Option<&pushproof::plan::Plan>,
) -> String {
    use pushproof::report::svg::{part_svg, radius_samples, radius_svg, transfer_svg};
    let panels: Vec<String> = (|| -> Result<Vec<String>, String> {
        let sf = pushproof::plan::f64_step_function(part, action).map_err(|e| e.to_string())?;
        let steps = pushproof::plan::AngleSteps::from_step_function(&sf);
        let samples = radius_samples(part, action, 0.0, std::f64::consts::TAU, 1440);
        let title = if action == Action::Push { "radius function r(ψ)" } else { "diameter function d(ψ)" };
        Ok(vec![
            part_svg(part, plan).map_err(|e| e.to_string())?,
            radius_svg(&steps, &samples, title, None).map_err(|e| e.to_string())?,
            transfer_svg(&steps, plan).map_err(|e| e.to_string())?,
        ])
    })()
    .unwrap_or_else(|e| vec![format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"40\"><text x=\"10\" y=\"25\">figure unavailable: {e}</text></svg>")]);
    stack_svgs(&panels)
}

/// Stack SVG documents vertically into one (each keeps its own viewport).
fn stack_svgs(panels: &[String]) -> String {
    let dims = |s: &str| -> (f64, f64) {
        let num = |key: &str| -> f64 {
            s.find(&format!("{key}=\""))
                .and_then(|i| {
                    let rest = &s[i + key.len() + 2..];
                    rest.split('"')
                        .next()
                        .and_then(|v| v.trim_end_matches("px").parse().ok())
                })
                .unwrap_or(400.0)
        };
        (num("width"), num("height"))
    };
    let mut y = 0.0;
    let mut w: f64 = 0.0;
    let mut body = String::new();
    for p in panels {
        let (pw, ph) = dims(p);
        let inner = p.find("<svg").map(|i| &p[i..]).unwrap_or(p);
        let inner = inner.replacen("<svg", &format!("<svg y=\"{y}\""), 1);
        body.push_str(&inner);
        body.push('\n');
        y += ph + 10.0;
        w = w.max(pw);
    }
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{y}\">\n{body}</svg>\n"
    )
}
