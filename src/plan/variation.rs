//! Algorithm 2 of Panahi, Davoodi & van der Stappen (§5, Theorem 5.3): the
//! smallest interval `Θ_i` of possible orientations of a toleranced part
//! after `i ≤ h` pushes, and the push directions achieving it (f64 fast
//! path; untrusted).
//!
//! State: `Θ_i` is the set of contact directions (part frame) measured
//! relative to the last jaw. A push at world direction `β_{i+1}` translates
//! it by `Δ = β_{i+1} − β_i` (DESIGN.md: `ψ = β − φ`), and the part settles
//! in `Φ(Θ_i + Δ) = [Φ_L*(L), Φ_U*(U)]`.
//!
//! Lemma 5.2: a translate with an endpoint at an unstable-interval endpoint
//! suffices. The printed candidates `[L(Π_j), L(Π_j) + X_i]` and
//! `[U(Π_j) − X_i, U(Π_j)]` put the *unstable* end just inside `Π_j`
//! (where `Φ_L*`, `Φ_U*` are constant): the planner uses `L(Π_j) + ε` and
//! `U(Π_j) − ε` with `ε` = [`VariationOptions::offset`] (capped at a third
//! of `|Π_j|`), and reports the image of the translate it actually pushes,
//! so every reported `Θ_i` is an outer bound of the real outcome set.

use std::f64::consts::TAU;

use crate::io::toleranced_part::TolerancedPart;
use crate::mech::variation::{CriticalKind, PushBoundsF64, ZoneF64, wrap};

/// Options of [`plan_variation`].
#[derive(Clone, Copy, Debug)]
pub struct VariationOptions {
    /// Maximum number of pushes `h` (≥ 1).
    pub pushes: usize,
    /// Distance (radians) the unstable end of a translate is put inside its
    /// unstable interval (the paper's limit ε → 0; a positive value leaves
    /// room for the certificate's robustness margin).
    pub offset: f64,
    /// A push is only taken if it shrinks the interval by more than this (radians).
    pub shrink_tolerance: f64,
}

impl Default for VariationOptions {
    fn default() -> Self {
        VariationOptions {
            pushes: 20,
            offset: 1e-6,
            shrink_tolerance: 1e-12,
        }
    }
}

/// Which end of which unstable interval a translate is aligned with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Anchor {
    /// Index into [`VariationPlan::unstable`].
    pub unstable: usize,
    /// `true`: left end of `Θ` at `L(Π_j) + ε`; `false`: right end at `U(Π_j) − ε`.
    pub left: bool,
}

/// One push of the plan.
#[derive(Clone, Debug, serde::Serialize)]
pub struct VariationStep {
    /// World jaw direction β (radians).
    pub beta: f64,
    /// The translate of `Θ_{i−1}` that is pushed (part frame, lifted).
    pub pushed: [f64; 2],
    /// `Θ_i = Φ(pushed)` (part frame relative to this jaw, lifted).
    pub interval: [f64; 2],
    /// The anchor (None for the first push, which acts on all of S¹).
    pub anchor: Option<Anchor>,
    /// Type of the critical interval holding the free end of the translate.
    pub free_end_kind: Option<CriticalKind>,
}

/// Lemma 5.5: the intervals keep shrinking towards a positive limit.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct EndlessShrink {
    /// Estimated limit of `|Θ_i|` (Aitken Δ² of the last three lengths).
    pub limit: f64,
    /// Ratio of successive decrements (`(X_{i+1} − X_i) / (X_i − X_{i−1})`).
    pub rate: f64,
    /// The anchor that keeps repeating.
    pub anchor: Anchor,
}

/// Why the planner stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum StopReason {
    /// No translate shrinks the interval (Algorithm 2, line 13).
    NoFurtherShrink,
    /// `h` pushes done.
    PushLimit,
    /// No unstable interval: pushing cannot reduce S¹.
    NoUnstableInterval,
}

/// The planner's result.
#[derive(Clone, Debug, serde::Serialize)]
pub struct VariationPlan {
    /// Unstable intervals `Π_j` (lo, hi lifted), as used for anchors.
    pub unstable: Vec<[f64; 2]>,
    /// The pushes.
    pub steps: Vec<VariationStep>,
    /// `|Θ_i|` for `i = 0..=steps.len()` (`|Θ_0| = 2π`).
    pub lengths: Vec<f64>,
    /// Final world orientations `[lo, hi]` (ccw from lo), `lo ∈ [0, 2π)`.
    pub final_interval: [f64; 2],
    /// Why the loop ended.
    pub stop: StopReason,
    /// Lemma 5.5 detection, when the last pushes shrink geometrically with
    /// the same anchor.
    pub endless: Option<EndlessShrink>,
}

impl VariationPlan {
    /// World jaw directions.
    pub fn angles(&self) -> Vec<f64> {
        self.steps.iter().map(|s| s.beta).collect()
    }
}

/// Run Algorithm 2 on a toleranced part (builds the f64 push bounds).
pub fn plan_variation(part: &TolerancedPart, opt: &VariationOptions) -> VariationPlan {
    let b = PushBoundsF64::new(ZoneF64::new(part));
    plan_with_bounds(&b, opt)
}

/// The best translate of an interval of length `x` (Algorithm 2 lines 5–8):
/// `(image length, pushed [lo, hi], image [lo, hi], anchor)`.
pub fn best_translate(
    b: &PushBoundsF64,
    unstable: &[[f64; 2]],
    x: f64,
    offset: f64,
) -> Option<(f64, [f64; 2], [f64; 2], Anchor)> {
    let mut best: Option<(f64, [f64; 2], [f64; 2], Anchor)> = None;
    for (j, u) in unstable.iter().enumerate() {
        let eps = offset.min((u[1] - u[0]) / 3.0);
        for left in [true, false] {
            let (lo, hi) = if left {
                (u[0] + eps, u[0] + eps + x)
            } else {
                (u[1] - eps - x, u[1] - eps)
            };
            let (il, iu) = (b.lower(lo), b.upper(hi));
            let len = iu - il;
            if !len.is_finite() {
                continue;
            }
            if best.as_ref().is_none_or(|(bl, ..)| len < *bl) {
                best = Some((len, [lo, hi], [il, iu], Anchor { unstable: j, left }));
            }
        }
    }
    best
}

/// Algorithm 2 with precomputed push bounds.
pub fn plan_with_bounds(b: &PushBoundsF64, opt: &VariationOptions) -> VariationPlan {
    let unstable: Vec<[f64; 2]> = b.critical.unstable().iter().map(|u| [u.lo, u.hi]).collect();
    let mut steps = Vec::new();
    let mut lengths = vec![TAU];
    if unstable.is_empty() {
        return VariationPlan {
            unstable,
            steps: vec![VariationStep {
                beta: 0.0,
                pushed: [0.0, TAU],
                interval: [0.0, TAU],
                anchor: None,
                free_end_kind: None,
            }],
            lengths: vec![TAU, TAU],
            final_interval: [0.0, TAU],
            stop: StopReason::NoUnstableInterval,
            endless: None,
        };
    }
    // First push (β₁ = 0): Θ₁ = S¹ minus the largest unstable interval.
    let (jmax, umax) = unstable
        .iter()
        .enumerate()
        .max_by(|a, c| (a.1[1] - a.1[0]).total_cmp(&(c.1[1] - c.1[0])))
        .map(|(j, u)| (j, *u))
        .unwrap_or((0, [0.0, 0.0]));
    let _ = jmax;
    let mut cur = [umax[1], umax[0] + TAU];
    let mut beta = 0.0;
    steps.push(VariationStep {
        beta,
        pushed: [0.0, TAU],
        interval: cur,
        anchor: None,
        free_end_kind: None,
    });
    lengths.push(cur[1] - cur[0]);
    let mut stop = StopReason::PushLimit;
    let mut anchors: Vec<Anchor> = Vec::new();
    while steps.len() < opt.pushes.max(1) {
        let x = cur[1] - cur[0];
        let Some((len, pushed, image, anchor)) = best_translate(b, &unstable, x, opt.offset) else {
            stop = StopReason::NoFurtherShrink;
            break;
        };
        if len >= x - opt.shrink_tolerance {
            stop = StopReason::NoFurtherShrink;
            break;
        }
        let delta = pushed[0] - cur[0];
        beta += delta;
        let free = if anchor.left { pushed[1] } else { pushed[0] };
        let k = b.critical.locate(free);
        steps.push(VariationStep {
            beta: wrap(beta),
            pushed,
            interval: image,
            anchor: Some(anchor),
            free_end_kind: Some(b.critical.intervals[k].kind),
        });
        beta = wrap(beta);
        anchors.push(anchor);
        cur = image;
        lengths.push(len);
    }
    let endless = detect_endless(&lengths, &anchors, stop);
    let (lo, hi) = (beta - cur[1], beta - cur[0]);
    VariationPlan {
        unstable,
        steps,
        lengths,
        final_interval: [wrap(lo), wrap(lo) + (hi - lo)],
        stop,
        endless,
    }
}

/// Lemma 5.5 signature: the last six pushes share the anchor and their
/// decrements shrink geometrically (successive ratios in (0, 1) and within
/// 25% of each other) — whether the run then hit the push limit or stopped
/// because f64 could no longer resolve the shrink.
fn detect_endless(lengths: &[f64], anchors: &[Anchor], _stop: StopReason) -> Option<EndlessShrink> {
    const TAIL: usize = 6;
    if anchors.len() < TAIL || lengths.len() < TAIL + 2 {
        return None;
    }
    let a = anchors[anchors.len() - 1];
    if anchors[anchors.len() - TAIL..].iter().any(|x| *x != a) {
        return None;
    }
    let n = lengths.len();
    let d: Vec<f64> = (n - TAIL..n).map(|i| lengths[i] - lengths[i - 1]).collect();
    if d.iter().any(|x| x.is_nan() || *x >= 0.0) {
        return None;
    }
    let ratios: Vec<f64> = d.windows(2).map(|w| w[1] / w[0]).collect();
    if ratios.iter().any(|r| !in_open_unit(*r)) {
        return None;
    }
    let (r1, r2) = (ratios[ratios.len() - 2], ratios[ratios.len() - 1]);
    if (r1 - r2).abs() > 0.25 * r1.max(r2) {
        return None;
    }
    let (x2, d2) = (lengths[n - 1], d[d.len() - 1]);
    let limit = x2 + d2 * r2 / (1.0 - r2);
    Some(EndlessShrink {
        limit,
        rate: r2,
        anchor: a,
    })
}

fn in_open_unit(r: f64) -> bool {
    r > 0.0 && r < 1.0
}
