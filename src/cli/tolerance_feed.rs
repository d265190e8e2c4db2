//! `pushproof tolerance feed PART` and `pushproof tolerance table1`: the
//! certified feeding tolerance radius of a part (shape-tolerance paper §3)
//! and the Monte Carlo reproduction of its Table 1.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::anyhow;
use plotters::prelude::*;
use serde_json::json;

use pushproof::check::check_document;
use pushproof::io::{load_part, part_to_json};
use pushproof::tolerance::feeding_error::FeedingError;
use pushproof::tolerance::feeding_lemmas::paper_style_eps;
use pushproof::tolerance::feeding_push::pushing_angle_set;
use pushproof::tolerance::feeding_radius::certificate;
use pushproof::tolerance::feeding_table::{
    Prepared, TABLE1_LEVELS, prepare, run_levels, table1_parts,
};
use pushproof::tolerance::feeding_witness::perfect_part_check_fails;

use crate::Exit;

/// Arguments of `tolerance feed`.
#[derive(clap::Args)]
pub struct FeedArgs {
    /// Part file (JSON or DXF) of a convex part.
    pub part: PathBuf,
    /// Write an SVG of the part, its ε_lo and ε_hi disks and the failing member.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Write the `feeding-tolerance` certificate here.
    #[arg(long)]
    pub cert: Option<PathBuf>,
}

/// Arguments of `tolerance table1`.
#[derive(clap::Args)]
pub struct Table1Args {
    /// Verified members per part and radius (the paper: 5000).
    #[arg(long, default_value_t = 5000)]
    pub trials: usize,
    /// Seed of the sampler.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Also write the §3.6 Fig. 10 figure (the convexity counterexample) here.
    #[arg(long)]
    pub fig10_svg: Option<PathBuf>,
}

fn feeding_exit(e: FeedingError) -> Exit {
    match e {
        FeedingError::NotCertified { .. } | FeedingError::NoLeftPlan { .. } => Exit(1, e.into()),
        other => Exit(2, other.into()),
    }
}

/// Run `tolerance feed`.
pub fn run_feed(args: &FeedArgs, as_json: bool) -> Result<u8, Exit> {
    let part = load_part(&args.part).map_err(|e| Exit(2, e.into()))?;
    let p = prepare(&part).map_err(feeding_exit)?;
    let cert = certificate(part_to_json(&part), &p.plan, &p.proof);
    let report = check_document(&cert).map_err(|e| Exit(1, e.into()))?;
    if !report.is_valid() {
        return Err(Exit(
            1,
            anyhow!(
                "the checker rejected the radius proof: {:?}",
                report.violations
            ),
        ));
    }
    if let Some(path) = &args.cert {
        std::fs::write(
            path,
            serde_json::to_string_pretty(&cert).unwrap_or_default(),
        )
        .map_err(|e| Exit(2, e.into()))?;
    }
    let (_, alpha, second) =
        pushing_angle_set(&p.class.nominal, &p.structure).map_err(feeding_exit)?;
    let paper = paper_style_eps(&p.class.nominal, &p.structure, p.plan.anchor);
    let hi_checked =
        p.hi.as_ref()
            .map(|h| perfect_part_check_fails(&h.drawn, &p.plan));
    if let Some(path) = &args.svg {
        std::fs::write(path, feed_svg(&p).map_err(|e| Exit(2, anyhow!(e)))?)
            .map_err(|e| Exit(2, e.into()))?;
    }
    if as_json {
        out!(
            "{}",
            json!({
                "part": p.class.name,
                "vertices": p.class.len(),
                "stable_edges": p.structure.stable_edges(),
                "anchor_edge": p.plan.anchor,
                "psi": [second.hi.to_f64(), alpha.lo.to_f64()],
                "rho": p.plan.rho.to_exact_string(),
                "angles": p.plan.angles(),
                "eps_lo": p.proof.eps_lo.to_exact_string(),
                "eps_lo_approx": p.proof.eps_lo.to_f64(),
                "eps_hi": p.hi.as_ref().map(|h| h.eps_hi.to_exact_string()),
                "eps_hi_approx": p.hi.as_ref().map(|h| h.eps_hi.to_f64()),
                "eps_hi_condition": p.hi.as_ref().map(|h| h.condition.clone()),
                "eps_hi_fails_perfect_part_checker": hi_checked.clone().and_then(|r| r.ok()),
                "paper_style_eps": paper.map(|x| x.0),
                "certificate": report.to_json(),
            })
        );
    } else {
        out!(
            "{}: {} vertices, stable edges {:?}; e_1 = edge {} (unique longest left half-interval)",
            p.class.name,
            p.class.len(),
            p.structure.stable_edges(),
            p.plan.anchor
        );
        out!(
            "  Ψ = ({:.9}, {:.9}) rad; plan: {} pushes, jaw rotated by −ρ = −{:.9} rad each",
            second.hi.to_f64(),
            alpha.lo.to_f64(),
            p.plan.actions,
            p.plan.rho.to_f64()
        );
        out!(
            "  certified ε_lo = {:.9} (exact {}) — VALID feeding-tolerance certificate ({} conditions)",
            p.proof.eps_lo.to_f64(),
            p.proof.eps_lo.to_exact_string(),
            p.proof.trees.len()
        );
        match (&p.hi, &hi_checked) {
            (Some(h), Some(Ok(true))) => out!(
                "  ε_hi = {:.9}: an exact member of Δ(P, ε_hi) that the plan does not feed (violates {}; verified by the perfect-part checker)",
                h.eps_hi.to_f64(),
                h.condition
            ),
            _ => out!("  ε_hi: no failing member found (the bracket is open above)"),
        }
        out!(
            "  paper-style ε (Eqs. 2–4, before topological changes): {}",
            paper
                .map(|x| format!("{:.9}", x.0))
                .unwrap_or_else(|| "undefined".into())
        );
    }
    Ok(0)
}

/// Run `tolerance table1`.
pub fn run_table1(args: &Table1Args, as_json: bool) -> Result<u8, Exit> {
    if let Some(path) = &args.fig10_svg {
        let svg =
            pushproof::tolerance::feeding_fig10::fig10_svg().map_err(|e| Exit(2, anyhow!(e)))?;
        std::fs::write(path, svg).map_err(|e| Exit(2, e.into()))?;
    }
    let t0 = Instant::now();
    let parts = table1_parts().map_err(feeding_exit)?;
    let prepared: Vec<Prepared> = parts
        .iter()
        .map(prepare)
        .collect::<Result<_, _>>()
        .map_err(feeding_exit)?;
    let total = (prepared.len() * TABLE1_LEVELS.len() * args.trials) as u64;
    let bar = indicatif::ProgressBar::new(total);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} trials {eta}")
    {
        bar.set_style(style);
    }
    let rows: Vec<_> = prepared
        .iter()
        .map(|p| run_levels(p, args.trials, args.seed, Some(&bar)))
        .collect();
    bar.finish_and_clear();
    let secs = t0.elapsed().as_secs_f64();
    if as_json {
        out!(
            "{}",
            json!({"trials": args.trials, "seconds": secs, "rows": rows})
        );
        return Ok(0);
    }
    out!(
        "Table 1 (our nine parts, {} verified members per radius; % not fed by the nominal plan)",
        args.trials
    );
    out!("| edges | ε_lo | ε_hi | 1.0ε | 1.1ε | 1.2ε | 1.3ε | 1.4ε |");
    out!("|---|---|---|---|---|---|---|---|");
    for r in &rows {
        out!(
            "| {} | {:.4} | {} | {} |",
            r.edges,
            r.eps_lo_approx,
            r.eps_hi_approx
                .map(|x| format!("{x:.4}"))
                .unwrap_or_else(|| "—".into()),
            r.failure_percent
                .iter()
                .map(|x| format!("{x:.2}"))
                .collect::<Vec<_>>()
                .join(" | ")
        );
    }
    let undecided: usize = rows.iter().flat_map(|r| r.undecided.iter()).sum();
    out!("{:.1} s; {undecided} undecided trials", secs);
    Ok(0)
}

fn feed_svg(p: &Prepared) -> Result<String, String> {
    let e = |x: &dyn std::fmt::Display| x.to_string();
    let w: Vec<(f64, f64)> = p
        .class
        .nominal
        .iter()
        .map(|q| (q.x.to_f64(), q.y.to_f64()))
        .collect();
    let (x0, x1, y0, y1) = w.iter().fold(
        (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ),
        |a, q| (a.0.min(q.0), a.1.max(q.0), a.2.min(q.1), a.3.max(q.1)),
    );
    let pad = 0.1 * (x1 - x0).max(y1 - y0);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (720, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let side = (x1 - x0).max(y1 - y0) / 2.0 + pad;
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let mut ch = ChartBuilder::on(&root)
            .caption(
                format!("{}: ε_lo (blue), ε_hi member (red)", p.class.name),
                ("sans-serif", 16),
            )
            .margin(20)
            .build_cartesian_2d((cx - side)..(cx + side), (cy - side)..(cy + side))
            .map_err(|x| e(&x))?;
        let mut ring = w.clone();
        ring.push(w[0]);
        ch.draw_series(std::iter::once(PathElement::new(
            ring,
            BLACK.stroke_width(2),
        )))
        .map_err(|x| e(&x))?;
        let circle = |c: (f64, f64), r: f64| -> Vec<(f64, f64)> {
            (0..=64)
                .map(|i| {
                    let t = std::f64::consts::TAU * i as f64 / 64.0;
                    (c.0 + r * t.cos(), c.1 + r * t.sin())
                })
                .collect()
        };
        let lo = p.proof.eps_lo.to_f64();
        for &c in &w {
            ch.draw_series(std::iter::once(PathElement::new(
                circle(c, lo),
                BLUE.stroke_width(1),
            )))
            .map_err(|x| e(&x))?;
        }
        if let Some(h) = &p.hi {
            let hi = h.eps_hi.to_f64();
            for &c in &w {
                ch.draw_series(std::iter::once(PathElement::new(
                    circle(c, hi),
                    RED.mix(0.4).stroke_width(1),
                )))
                .map_err(|x| e(&x))?;
            }
            let mut m: Vec<(f64, f64)> = h
                .vertices
                .iter()
                .map(|q| (q.x.to_f64(), q.y.to_f64()))
                .collect();
            m.push(m[0]);
            ch.draw_series(std::iter::once(PathElement::new(m, RED.stroke_width(1))))
                .map_err(|x| e(&x))?;
        }
        ch.draw_series(std::iter::once(
            EmptyElement::at((0.0, 0.0))
                + Circle::new((0, 0), 3, BLACK.filled())
                + Text::new("c", (5, -12), ("sans-serif", 12)),
        ))
        .map_err(|x| e(&x))?;
        root.present().map_err(|x| e(&x))?;
    }
    Ok(buf)
}
