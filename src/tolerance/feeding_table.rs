//! The Monte Carlo reproduction of Table 1 (§3.7) on our own nominal parts.
//!
//! Protocol (as printed): for each nominal part and each radius
//! `s·ε, s ∈ {1.0, 1.1, 1.2, 1.3, 1.4}`, draw random variations with every
//! vertex uniform in its tolerance disk, and count the percentage the
//! nominal plan cannot feed. Here `ε` is the **certified** radius ε_lo
//! (`feeding_radius`), every draw is moved into its own centre-of-mass
//! frame and kept only if the exact membership test accepts it at `s·ε`
//! (a verified member), and every trial is judged by the exact judge
//! (`feeding_push::judge`). The 1.0ε column is 0 by the proof, not by luck.
//!
//! The paper's nine parts are only in missing figures; [`table1_parts`]
//! builds nine of our own (3, 4, 5, 6, 7, 8, 9, 10 and 17 edges),
//! deterministic, with small integer coordinates.

use rayon::prelude::*;
use serde::Serialize;

use crate::exact::{Interval, Rational};
use crate::geom::{Part, QPoint, Region};

use super::feeding_class::{FeedingClass, own_frame};
use super::feeding_error::FeedingError;
use super::feeding_fast::{certified_member, judge_iv};
use super::feeding_push::{LeftPlan, PushStructure, Verdict, judge, nominal_plan};
use super::feeding_radius::{RadiusOptions, certified_radius};
use crate::split_mix::SplitMix64;

use super::feeding_witness::failing_member;

/// Edge counts of the paper's Table 1.
pub const TABLE1_EDGES: [usize; 9] = [3, 4, 5, 6, 7, 8, 9, 10, 17];
/// Radius factors of the paper's Table 1.
pub const TABLE1_LEVELS: [f64; 5] = [1.0, 1.1, 1.2, 1.3, 1.4];

/// A deterministic convex nominal part with `n` edges: vertices on an
/// ellipse-like curve with a seeded radial wobble, rounded to integers
/// (coordinates of size ~1000), chosen so that the longest left
/// half-interval is unique and the structure is not degenerate.
pub fn table1_part(n: usize) -> Result<Part, FeedingError> {
    let mut rng = SplitMix64(0x7AB1_E001 ^ (n as u64) << 8);
    for _ in 0..200 {
        let phase = rng.unit();
        let pts: Vec<QPoint> = (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * (k as f64 + 0.3 * (rng.unit() - 0.5) + phase)
                    / n as f64;
                let wobble = 0.25 * (6.0 / n as f64).min(1.0);
                let r = 1000.0 * (1.0 + wobble * (rng.unit() - 0.5));
                QPoint::from_ints(
                    (1.3 * r * t.cos()).round() as i64,
                    (0.8 * r * t.sin()).round() as i64,
                )
            })
            .collect();
        let Ok(part) = Part::new(
            Region::simple(pts),
            None,
            Some(format!("table1-{n}-gon")),
            None,
        ) else {
            continue;
        };
        let Ok(class) = FeedingClass::from_part(&part) else {
            continue;
        };
        let Ok(s) = PushStructure::of(&class.nominal) else {
            continue;
        };
        if s.stable_edges().len() >= 2 && nominal_plan(&class.nominal, &s).is_ok() {
            return Ok(part);
        }
    }
    Err(FeedingError::NoLeftPlan {
        reason: format!("no suitable {n}-gon found by the generator"),
    })
}

/// The nine nominal parts of our Table 1.
pub fn table1_parts() -> Result<Vec<Part>, FeedingError> {
    TABLE1_EDGES.iter().map(|&n| table1_part(n)).collect()
}

/// One row of Table 1.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table1Row {
    /// Part name.
    pub part: String,
    /// Number of edges.
    pub edges: usize,
    /// Certified ε_lo (exact).
    pub eps_lo: String,
    /// ε_lo ≈.
    pub eps_lo_approx: f64,
    /// Radius of the exact failing member (exact), if found.
    pub eps_hi: Option<String>,
    /// ε_hi ≈.
    pub eps_hi_approx: Option<f64>,
    /// Failure percentage per level.
    pub failure_percent: Vec<f64>,
    /// Trials per level.
    pub trials: usize,
    /// Draws needed per level (rejection of non-members).
    pub draws: Vec<usize>,
    /// Trials the judge could not decide, per level.
    pub undecided: Vec<usize>,
}

/// A nominal part with its plan, certified radius and failing member.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The part.
    pub part: Part,
    /// Its class.
    pub class: FeedingClass,
    /// Its push structure.
    pub structure: PushStructure,
    /// The nominal left Chen–Ierardi plan.
    pub plan: LeftPlan,
    /// The certified radius.
    pub proof: super::feeding_radius::RadiusProof,
    /// The failing member just outside, when found.
    pub hi: Option<super::feeding_witness::FailingMember>,
    /// The certified radius with every edge sign fixed (no topological
    /// change allowed): the conservative proof, for comparison.
    pub eps_lo_fixed: Rational,
}

/// Plan, certify the radius and search the failing member.
pub fn prepare(part: &Part) -> Result<Prepared, FeedingError> {
    let class = FeedingClass::from_part(part)?;
    let structure = PushStructure::of(&class.nominal)?;
    let plan: LeftPlan = nominal_plan(&class.nominal, &structure)?;
    let proof = certified_radius(&class, &plan, &RadiusOptions::default())?;
    let fixed = RadiusOptions {
        topology: false,
        ..RadiusOptions::default()
    };
    let eps_lo_fixed = certified_radius(&class, &plan, &fixed)
        .map(|p| p.eps_lo)
        .unwrap_or(Rational::ZERO);
    let hi = failing_member(&class, &plan, &proof.eps_lo).ok();
    Ok(Prepared {
        part: part.clone(),
        class,
        structure,
        plan,
        proof,
        hi,
        eps_lo_fixed,
    })
}

/// Run the protocol on one part: `trials` verified members per level.
pub fn table1_row(
    part: &Part,
    trials: usize,
    seed: u64,
    progress: Option<&indicatif::ProgressBar>,
) -> Result<Table1Row, FeedingError> {
    Ok(run_levels(&prepare(part)?, trials, seed, progress))
}

/// Run the protocol on a prepared part.
pub fn run_levels(
    prep: &Prepared,
    trials: usize,
    seed: u64,
    progress: Option<&indicatif::ProgressBar>,
) -> Table1Row {
    let (class, plan, proof, hi) = (&prep.class, &prep.plan, &prep.proof, &prep.hi);
    let wenc: Vec<(Interval, Interval)> = class
        .nominal
        .iter()
        .map(|p| (p.x.enclosure(), p.y.enclosure()))
        .collect();
    let mut pct = Vec::new();
    let mut draws = Vec::new();
    let mut undecided = Vec::new();
    for (li, &level) in TABLE1_LEVELS.iter().enumerate() {
        let eps = &proof.eps_lo * &Rational::from_dyadic((level * 1024.0).round() as i64, -10);
        let results: Vec<(bool, bool, usize)> = (0..trials)
            .into_par_iter()
            .map(|t| {
                let mut rng =
                    SplitMix64(seed ^ ((li as u64) << 40) ^ (t as u64).wrapping_mul(0x9E37_79B9));
                let r = trial(class, &wenc, &eps, plan, &mut rng);
                if let Some(b) = progress {
                    b.inc(1);
                }
                r
            })
            .collect();
        let fails = results.iter().filter(|r| r.0).count();
        pct.push(100.0 * fails as f64 / trials.max(1) as f64);
        draws.push(results.iter().map(|r| r.2).sum());
        undecided.push(results.iter().filter(|r| r.1).count());
    }
    Table1Row {
        part: class.name.clone(),
        edges: class.len(),
        eps_lo: proof.eps_lo.to_exact_string(),
        eps_lo_approx: proof.eps_lo.to_f64(),
        eps_hi: hi.as_ref().map(|h| h.eps_hi.to_exact_string()),
        eps_hi_approx: hi.as_ref().map(|h| h.eps_hi.to_f64()),
        failure_percent: pct,
        trials,
        draws,
        undecided,
    }
}

/// Largest number of draws per trial before the trial counts as undecided.
pub const MAX_DRAWS: usize = 1000;

/// One trial: draw until a certified member, judge it. Returns
/// `(fails, undecided, draws)`.
fn trial(
    class: &FeedingClass,
    wenc: &[(Interval, Interval)],
    eps: &Rational,
    plan: &LeftPlan,
    rng: &mut SplitMix64,
) -> (bool, bool, usize) {
    let ef = eps.to_f64();
    let grid = (1u64 << 36) as f64;
    for draw in 1..=MAX_DRAWS {
        let q: Vec<(f64, f64)> = wenc
            .iter()
            .map(|w| {
                let (dx, dy) = rng.in_unit_disk();
                (
                    ((w.0.mid() + ef * dx) * grid).round() / grid,
                    ((w.1.mid() + ef * dy) * grid).round() / grid,
                )
            })
            .collect();
        let Some(u) = certified_member(wenc, eps, &q) else {
            continue;
        };
        let verdict = judge_iv(&u, plan).unwrap_or_else(|| {
            let exact: Vec<QPoint> = q
                .iter()
                .filter_map(|&(x, y)| QPoint::from_f64(x, y))
                .collect();
            match own_frame(&exact) {
                Some(m) => judge(&m, plan),
                None => Verdict::Undecided {
                    reason: "zero area".into(),
                },
            }
        });
        return match verdict {
            Verdict::Oriented => (false, false, draw),
            Verdict::Fails { .. } => (true, false, draw),
            Verdict::Undecided { .. } => (false, true, draw),
        };
    }
    let _ = class;
    (false, true, MAX_DRAWS)
}
