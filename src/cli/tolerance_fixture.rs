//! `pushproof tolerance fixture` (certified tolerance of one right-angle
//! fixel + clamp design, paper §4.4), `pushproof fixture-design` (every valid
//! design ranked by certified tolerance, with the ε(H) curve of the best
//! one) and `pushproof fixture-table2` (the full §4.5 Table 2 run).

use std::path::{Path, PathBuf};

use anyhow::Context;
use serde_json::json;

use pushproof::exact::Rational;
use pushproof::io::{load_part, parse_part_json};
use pushproof::tolerance::fixture_design::search;
use pushproof::tolerance::fixture_model::{FixtureDesign, FixtureError};
use pushproof::tolerance::fixture_radius::{CertifiedRadius, certified_radius};
use pushproof::tolerance::fixture_svg::tolerance_curve_svg;
use pushproof::tolerance::fixture_table2::{run_table2, table2_cases, table2_markdown};

use crate::Exit;

/// Arguments of `tolerance fixture`.
#[derive(clap::Args, Debug)]
pub struct FixtureArgs {
    /// Part file (JSON or DXF); must be convex.
    pub part: PathBuf,
    /// Hull edge on the horizontal arm (edge i = hull[i] → hull[i+1]).
    #[arg(long)]
    pub bottom_edge: usize,
    /// Hull edge the clamp touches.
    #[arg(long)]
    pub clamp_edge: usize,
    /// Clamp height above the horizontal arm (exact: "33.4", "167/5").
    #[arg(long)]
    pub height: String,
    /// Write the certificate (kind `fixture-tolerance`) here.
    #[arg(short, long)]
    pub o: Option<PathBuf>,
}

/// Arguments of `fixture-design`.
#[derive(clap::Args, Debug)]
pub struct FixtureDesignArgs {
    /// Part file (JSON or DXF); must be convex.
    pub part: PathBuf,
    /// Clamp heights sampled per design.
    #[arg(long, default_value_t = 16)]
    pub samples: usize,
    /// Write the ε(H) curve of the best design as SVG here.
    #[arg(long)]
    pub svg: Option<PathBuf>,
}

/// Arguments of `fixture-table2`.
#[derive(clap::Args, Debug)]
pub struct FixtureTable2Args {
    /// Trials per tolerance level (the paper: 5000).
    #[arg(long, default_value_t = 5000)]
    pub trials: usize,
    /// Seed.
    #[arg(long, default_value_t = 0x5EED_0001)]
    pub seed: u64,
}

fn exit_for(e: FixtureError) -> Exit {
    match e {
        FixtureError::Tolerance(_) => Exit(1, e.into()),
        other => Exit(2, other.into()),
    }
}

fn bracket_json(cr: &CertifiedRadius) -> serde_json::Value {
    json!({
        "design": {"bottom_edge": cr.placed.design.bottom_edge, "clamp_edge": cr.placed.design.clamp_edge, "height": cr.placed.design.height.to_exact_string()},
        "eps_lo": cr.eps_lo.to_exact_string(),
        "eps_lo_f64": cr.eps_lo.to_f64(),
        "eps_hi": cr.eps_hi.as_ref().map(|(e, _, _)| e.to_exact_string()),
        "eps_hi_f64": cr.eps_hi.as_ref().map(|(e, _, _)| e.to_f64()),
        "eps_hi_defeat": cr.eps_hi.as_ref().map(|(_, _, d)| format!("{d:?}")),
        "eps_hi_member": cr.eps_hi.as_ref().map(|(_, m, _)| m.iter().map(|p| [p.x.to_exact_string(), p.y.to_exact_string()]).collect::<Vec<_>>()),
        "eps_paper_f64": cr.paper.eps,
        "bound": format!("{:?}", cr.paper.bound),
    })
}

/// Run `tolerance fixture`.
pub fn run_fixture(a: &FixtureArgs, as_json: bool) -> Result<u8, Exit> {
    let part = load_part(&a.part).map_err(|e| Exit(2, e.into()))?;
    let height = Rational::parse(&a.height).map_err(|e| {
        Exit(
            2,
            anyhow::anyhow!(
                "--height {:?}: {e}; give an exact number like 33.4 or 167/5",
                a.height
            ),
        )
    })?;
    let design = FixtureDesign {
        bottom_edge: a.bottom_edge,
        clamp_edge: a.clamp_edge,
        height,
    };
    let cr = certified_radius(&part, &design)
        .with_context(|| a.part.display().to_string())
        .map_err(|e| match e.downcast::<FixtureError>() {
            Ok(fe) => exit_for(fe),
            Err(e) => Exit(2, e),
        })?;
    if let Some(o) = &a.o {
        let text = serde_json::to_string_pretty(&cr.certificate).unwrap_or_default();
        std::fs::write(o, text + "\n")
            .with_context(|| format!("writing {}", o.display()))
            .map_err(|e| Exit(2, e))?;
    }
    if as_json {
        out!("{}", bracket_json(&cr));
    } else {
        out!(
            "{}: certified ε ∈ [{:.6}, {}] (ε_lo = {} proved for every member; paper's O(1) algorithm: {:.6}, bound {:?})",
            a.part.display(),
            cr.eps_lo.to_f64(),
            cr.eps_hi
                .as_ref()
                .map(|(e, _, d)| format!("{:.6} ({d:?})", e.to_f64()))
                .unwrap_or_else(|| "?".into()),
            cr.eps_lo.to_exact_string(),
            cr.paper.eps,
            cr.paper.bound
        );
    }
    Ok(0)
}

/// Run `fixture-design`.
pub fn run_design(a: &FixtureDesignArgs, as_json: bool) -> Result<u8, Exit> {
    let part = load_part(&a.part).map_err(|e| Exit(2, e.into()))?;
    let ranked = search(&part, a.samples.max(2)).map_err(exit_for)?;
    if ranked.is_empty() {
        return Err(Exit(
            1,
            anyhow::anyhow!(
                "{}: no valid fixture design (no bottom edge / clamp edge pair immobilises the nominal part)",
                a.part.display()
            ),
        ));
    }
    if let Some(svg) = &a.svg {
        let best = &ranked[0];
        let marks: Vec<(f64, f64)> = best
            .radius
            .as_ref()
            .map(|r| vec![(best.design.height.to_f64(), r.eps_lo.to_f64())])
            .unwrap_or_default();
        let title = format!(
            "{}: ε(H), bottom edge {}, clamp edge {}",
            part.label(),
            best.design.bottom_edge,
            best.design.clamp_edge
        );
        let text =
            tolerance_curve_svg(&title, &best.curve, &marks).map_err(|e| Exit(2, e.into()))?;
        write_file(svg, &text)?;
    }
    if as_json {
        let rows: Vec<_> = ranked
            .iter()
            .map(|r| json!({
                "bottom_edge": r.design.bottom_edge,
                "clamp_edge": r.design.clamp_edge,
                "height_range": [r.range.0, r.range.1],
                "best_height": r.design.height.to_exact_string(),
                "certified": r.radius.as_ref().map(bracket_json).map_err(|e| e.to_string()).ok(),
                "not_certified": r.radius.as_ref().err().map(|e| e.to_string()),
                "curve": r.curve,
            }))
            .collect();
        out!("{}", json!({"part": part.label(), "designs": rows}));
    } else {
        out!(
            "{}: {} valid designs, ranked by certified tolerance",
            part.label(),
            ranked.len()
        );
        for r in &ranked {
            let cert = match &r.radius {
                Ok(c) => format!(
                    "ε ∈ [{:.5}, {}]",
                    c.eps_lo.to_f64(),
                    c.eps_hi
                        .as_ref()
                        .map(|(e, _, _)| format!("{:.5}", e.to_f64()))
                        .unwrap_or_else(|| "?".into())
                ),
                Err(e) => format!("not certified: {e}"),
            };
            out!(
                "  bottom {} clamp {} heights ({:.3}, {:.3}) best H = {:.4}: {cert}",
                r.design.bottom_edge,
                r.design.clamp_edge,
                r.range.0,
                r.range.1,
                r.design.height.to_f64()
            );
        }
    }
    Ok(0)
}

/// Run `fixture-table2`.
pub fn run_table2_cmd(a: &FixtureTable2Args, as_json: bool) -> Result<u8, Exit> {
    let cases: Vec<_> = table2_cases()
        .into_iter()
        .map(|(l, t, d)| parse_part_json(t, l).map(|p| (p, d)))
        .collect::<Result<_, _>>()
        .map_err(|e| Exit(2, e.into()))?;
    let rows = run_table2(&cases, a.trials.max(1), a.seed, true).map_err(exit_for)?;
    if as_json {
        out!("{}", serde_json::to_string(&rows).unwrap_or_default());
    } else {
        out!("{}", table2_markdown(&rows));
    }
    Ok(0)
}

fn write_file(path: &Path, text: &str) -> Result<(), Exit> {
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating {}", dir.display()))
            .map_err(|e| Exit(2, e))?;
    }
    std::fs::write(path, text)
        .with_context(|| format!("writing {}", path.display()))
        .map_err(|e| Exit(2, e))
}
