//! Checks of the orienting-with-shape-variation claims (Panahi, Davoodi &
//! van der Stappen, `papers/orienting-parts-shape-variation.md`), on
//! generated toleranced parts (`mech::variation::generate_toleranced`,
//! seeded by the claim context).
//!
//! Exact checks use the exact classification (`ZoneExact`) and exact
//! support values of exact random instances at rational directions; the
//! statements about Φ_L*, Φ_U* and Algorithm 2 (whose values are
//! transcendental) are checked numerically and say how much was sampled.
//!
//! Split by concept: the shared helpers are here; the checks are in
//! `critical_intervals` (§2–§3), `push_bounds` (§4) and `algorithm2`
//! (§5).

mod algorithm2;
mod critical_intervals;
mod push_bounds;

pub(crate) use algorithm2::*;
pub(crate) use critical_intervals::*;
pub(crate) use push_bounds::*;

use std::f64::consts::TAU;

use serde_json::json;

use crate::exact::{Dir, Rational, Sign};
use crate::geom::QPoint;
use crate::io::toleranced_part::TolerancedPart;
use crate::mech::variation::{
    CriticalKind, ExactDir, GenParams, PushBoundsF64, SplitMix, ZoneExact, ZoneF64,
    generate_toleranced, random_instance,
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

/// Rest direction (lifted, near `t`) of the polygon pushed at `t`: rotate
/// downhill on its radius function (simple f64 walk over edge normals).
fn settle(poly: &[[f64; 2]], t: f64) -> Option<f64> {
    let n = poly.len();
    let r = |psi: f64| {
        poly.iter()
            .map(|p| p[0] * psi.cos() + p[1] * psi.sin())
            .fold(f64::MIN, f64::max)
    };
    let normals: Vec<f64> = (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            (a[0] - b[0]).atan2(b[1] - a[1])
        })
        .collect();
    // Stable directions: normals that are local minima.
    let mut stable: Vec<f64> = normals
        .iter()
        .copied()
        .filter(|&a| r(a - 1e-7) > r(a) && r(a + 1e-7) > r(a))
        .collect();
    if stable.is_empty() {
        return None;
    }
    stable.sort_by(f64::total_cmp);
    // Downhill direction at t.
    let h = 1e-9;
    let down_left = r(t - h) < r(t);
    let down_right = r(t + h) < r(t);
    if down_left == down_right {
        return None; // at an equilibrium or degenerate
    }
    let lift = |a: f64, fw: bool| -> f64 {
        let mut x = a + ((t - a) / TAU).floor() * TAU;
        if fw {
            while x <= t {
                x += TAU;
            }
        } else {
            while x > t {
                x -= TAU;
            }
            while x + TAU <= t {
                x += TAU;
            }
        }
        x
    };
    if down_right {
        stable.iter().map(|&a| lift(a, true)).reduce(f64::min)
    } else {
        stable.iter().map(|&a| lift(a, false)).reduce(f64::max)
    }
}
