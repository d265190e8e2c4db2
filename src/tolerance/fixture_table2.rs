//! Table 2 of paper §4.5 by Monte Carlo: for each nominal part and design,
//! polygons with every vertex uniform in its square of half-side
//! `k·ε` (`k = 1.0, 1.1, …, 1.4`, `ε` = the certified `ε_lo`), each verified
//! an exact member of `Δ(P, kε)` and judged by the exact immobilisation
//! test; the table lists the percentage the design does not hold (not
//! immobilised, clamp on another edge, or contact vertex changed). The
//! `1.0ε` column is 0 by the proof. Trials run in parallel (rayon) with a
//! progress bar on stderr (hidden when stderr is not a terminal); each trial
//! has its own seed, so the table is deterministic.

use std::io::IsTerminal;

use rayon::prelude::*;
use serde::Serialize;

use crate::exact::Rational;
use crate::geom::Part;

use super::fixture_class::FixtureClass;
use super::fixture_model::{FixtureDesign, FixtureError};
use super::fixture_radius::{certified_radius, defeat_of};
use crate::split_mix::SplitMix64;

/// The zone multipliers of the paper's columns, as exact tenths.
pub const LEVELS: [i64; 5] = [10, 11, 12, 13, 14];

/// One row of the table.
#[derive(Clone, Debug, Serialize)]
pub struct Table2Row {
    /// Part name.
    pub part: String,
    /// Design (hull edge indices and height).
    pub bottom_edge: usize,
    /// Clamp edge.
    pub clamp_edge: usize,
    /// Clamp height (exact).
    pub height: String,
    /// Certified ε_lo (exact) and f64.
    pub eps_lo: String,
    /// f64 of `eps_lo`.
    pub eps_lo_f64: f64,
    /// ε_hi (f64), if found.
    pub eps_hi_f64: Option<f64>,
    /// Paper-style ε (f64).
    pub eps_paper: f64,
    /// Trials per level.
    pub trials: usize,
    /// Failures per level.
    pub failures: Vec<usize>,
    /// Draws that were not verified members (must be 0).
    pub unverified: usize,
}

impl Table2Row {
    /// Failure percentage at level `i`.
    pub fn percent(&self, i: usize) -> f64 {
        100.0 * self.failures[i] as f64 / self.trials.max(1) as f64
    }
}

/// Run the table for `(part, design)` pairs with `trials` per level.
pub fn run_table2(
    cases: &[(Part, FixtureDesign)],
    trials: usize,
    seed: u64,
    progress: bool,
) -> Result<Vec<Table2Row>, FixtureError> {
    let total = (cases.len() * LEVELS.len() * trials) as u64;
    let bar = (progress && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(total);
        if let Ok(s) = indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} trials {msg}")
        {
            b.set_style(s);
        }
        b
    });
    let mut rows = Vec::new();
    for (ci, (part, design)) in cases.iter().enumerate() {
        let cr = certified_radius(part, design)?;
        let pd = &cr.placed;
        let mut failures = Vec::new();
        let mut unverified = 0;
        for (li, k) in LEVELS.iter().enumerate() {
            let scale = Rational::from_frac(*k, 10).unwrap_or(Rational::ONE);
            let base = FixtureClass::new(pd, cr.eps_lo.clone())
                .ok_or_else(|| FixtureError::Tolerance("ε_lo is not positive".into()))?;
            let zone = FixtureClass::new(pd, &cr.eps_lo * &scale)
                .ok_or_else(|| FixtureError::Tolerance("ε is not positive".into()))?;
            let results: Vec<(bool, bool)> = (0..trials)
                .into_par_iter()
                .map(|t| {
                    let mut rng = SplitMix64::new(
                        seed ^ ((ci as u64) << 48) ^ ((li as u64) << 40) ^ t as u64,
                    );
                    let out = match base.sample(&scale, &mut rng) {
                        Some(m) if zone.member(&m).is_ok() => (true, defeat_of(pd, &m).is_some()),
                        _ => (false, false),
                    };
                    if let Some(b) = &bar {
                        b.inc(1);
                    }
                    out
                })
                .collect();
            unverified += results.iter().filter(|r| !r.0).count();
            failures.push(results.iter().filter(|r| r.0 && r.1).count());
        }
        rows.push(Table2Row {
            part: part.label().to_string(),
            bottom_edge: design.bottom_edge,
            clamp_edge: design.clamp_edge,
            height: design.height.to_exact_string(),
            eps_lo: cr.eps_lo.to_exact_string(),
            eps_lo_f64: cr.eps_lo.to_f64(),
            eps_hi_f64: cr.eps_hi.as_ref().map(|(e, _, _)| e.to_f64()),
            eps_paper: cr.paper.eps,
            trials,
            failures,
            unverified,
        });
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(rows)
}

/// The table as Markdown, in the paper's layout plus the bracket columns.
pub fn table2_markdown(rows: &[Table2Row]) -> String {
    let mut s = String::from(
        "| Polygon | design (bottom, clamp, H) | ε_lo (certified) | ε_hi | ε (paper alg.) | 1.0ε | 1.1ε | 1.2ε | 1.3ε | 1.4ε |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | ({}, {}, {}) | {:.6} | {} | {:.6} |",
            r.part,
            r.bottom_edge,
            r.clamp_edge,
            r.height,
            r.eps_lo_f64,
            r.eps_hi_f64
                .map(|e| format!("{e:.6}"))
                .unwrap_or_else(|| "—".into()),
            r.eps_paper
        ));
        for i in 0..r.failures.len() {
            s.push_str(&format!(" {:.1} |", r.percent(i)));
        }
        s.push('\n');
    }
    s
}

/// The four nominal parts and designs of our Table 2 (files in
/// `examples/parts/`, designs chosen from `fixture-design` rankings).
pub fn table2_cases() -> Vec<(&'static str, &'static str, FixtureDesign)> {
    let d = |b, c, h: &str| FixtureDesign {
        bottom_edge: b,
        clamp_edge: c,
        height: Rational::parse(h).unwrap_or(Rational::ONE),
    };
    vec![
        (
            "a",
            include_str!("../../examples/parts/fixture_pentagon.json"),
            d(1, 3, "33.4"),
        ),
        (
            "b",
            include_str!("../../examples/parts/fixture_hexagon.json"),
            d(4, 0, "41.9"),
        ),
        (
            "c",
            include_str!("../../examples/parts/fixture_tilted_heptagon.json"),
            d(0, 3, "50.6"),
        ),
        (
            "d",
            include_str!("../../examples/parts/fixture_tilted_hexagon.json"),
            d(5, 1, "36.2"),
        ),
    ]
}
