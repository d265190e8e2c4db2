//! Checks of the orienting-with-shape-variation claims (Panahi, Davoodi &
//! van der Stappen, `papers/orienting-parts-shape-variation.md`), on
//! generated toleranced parts (`mech::variation::generate_toleranced`,
//! seeded by the claim context).
//!
//! Exact checks use the exact classification (`ZoneExact`) and exact
//! support values of exact random instances at rational directions; `Φ_L*`
//! and `Φ_U*` at rational directions are exact lifted algebraic angles
//! (`exact_bounds`), compared exactly with exact rests, and gaps are bounded
//! with certified enclosures. The statements about Algorithm 2's runs (f64
//! sums of lifted angles) are checked numerically and say how much was
//! sampled and why they are not exact; their bundles carry toleranced-part
//! certificates (`certificates`).
//!
//! Split by concept: the shared helpers are here; the checks are in
//! `critical_intervals` (§2–§3), `push_bounds` (§4) and `algorithm2`
//! (§5).

mod algorithm2;
mod certificates;
mod critical_intervals;
mod exact_bounds;
mod push_bounds;

pub(crate) use algorithm2::*;
pub(crate) use certificates::certificates;
use certificates::certified_summary;
pub(crate) use critical_intervals::*;
use exact_bounds::*;
pub(crate) use push_bounds::*;

use std::f64::consts::TAU;

use serde_json::json;

use crate::exact::{Dir, Rational, Sign};
use crate::geom::QPoint;
use crate::io::toleranced_part::TolerancedPart;
use crate::mech::variation::{
    Bound, CriticalInstances, CriticalKind, CriticalOptions, ExactDir, GenParams, PushBoundsF64,
    SplitMix, ZoneExact, ZoneF64, exact_rest, generate_toleranced, random_instance,
};
use crate::plan::variation::{VariationOptions, best_translate, plan_with_bounds};

use super::registry::{ClaimContext, Evidence};

/// Generated parts for a claim (`count` of them, from the context seed).
pub(crate) fn parts(ctx: &ClaimContext, count: usize) -> Vec<TolerancedPart> {
    (0..count as u64)
        .filter_map(|k| generate_toleranced(ctx.seed.wrapping_add(k * 7919), &GenParams::default()))
        .collect()
}

fn support(poly: &[QPoint], d: &Dir) -> Rational {
    poly.iter()
        .map(|p| &p.x * d.x() + &p.y * d.y())
        .max()
        .unwrap_or(Rational::ZERO)
}

fn support_vertex<'a>(poly: &'a [QPoint], d: &Dir) -> &'a QPoint {
    let mut best = &poly[0];
    for p in poly {
        if &p.x * d.x() + &p.y * d.y() > &best.x * d.x() + &best.y * d.y() {
            best = p;
        }
    }
    best
}

fn random_dir(rng: &mut SplitMix) -> Option<Dir> {
    ExactDir::rational_near(rng.unit() * TAU, 20)
}

/// `δ_E(u)² ` compared with `r²` where `r = ⟨p,u⟩/‖u‖`: sign of `δ_E² − r²`.
fn delta_vs(zone: &ZoneExact, u: &Dir, r_num: &Rational) -> Sign {
    // r² = r_num² / ‖u‖²
    let n2 = u.x() * u.x() + u.y() * u.y();
    (zone.delta_sq_at(u) - &(r_num * r_num) / &n2).sign()
}

fn instance_json(
    part: &TolerancedPart,
    inst: Option<&[QPoint]>,
    extra: serde_json::Value,
) -> serde_json::Value {
    let ring = |r: &[QPoint]| -> Vec<[String; 2]> { r.iter().map(|p| p.to_strings()).collect() };
    json!({
        "part": part.to_json(),
        "instance": inst.map(ring),
        "detail": extra,
    })
}
