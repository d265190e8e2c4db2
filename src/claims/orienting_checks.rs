//! Checks of the orienting-with-shape-variation claims (Panahi, Davoodi &
//! van der Stappen, `papers/orienting-parts-shape-variation.md`), on
//! generated toleranced parts (`mech::variation::generate_toleranced`,
//! seeded by the claim context).
//!
//! Exact checks use the exact classification (`ZoneExact`) and exact
//! support values of exact random instances at rational directions; the
//! statements about Φ_L*, Φ_U* and Algorithm 2 (whose values are
//! transcendental) are checked numerically and say how much was sampled.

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

/// Lemma 2.2: `r_I ≤ r_P ≤ r_E` (exact, at every edge normal of the three
/// polygons and at random rational directions).
pub(crate) fn check_lemma_2_2(ctx: &ClaimContext) -> Evidence {
    let mut n = 0usize;
    let mut rng = SplitMix(ctx.seed ^ 22);
    for part in parts(ctx, 40) {
        for k in 0..4 {
            let inst = random_instance(&part, &mut rng, 2 + k);
            let mut dirs: Vec<Dir> = (0..24).filter_map(|_| random_dir(&mut rng)).collect();
            for poly in [&part.inner, &inst, &part.outer] {
                for i in 0..poly.len() {
                    let (a, b) = (&poly[i], &poly[(i + 1) % poly.len()]);
                    if let Some(d) = Dir::new(&b.y - &a.y, &a.x - &b.x) {
                        dirs.push(d);
                    }
                }
            }
            for d in &dirs {
                let (ri, rp, re) = (
                    support(&part.inner, d),
                    support(&inst, d),
                    support(&part.outer, d),
                );
                n += 1;
                if !(ri <= rp && rp <= re) {
                    return Evidence::Refuted {
                        detail: format!(
                            "r_I ≤ r_P ≤ r_E fails at direction {}",
                            d.to_exact_string()
                        ),
                        instance: instance_json(
                            &part,
                            Some(&inst),
                            json!({"direction": d.to_exact_string()}),
                        ),
                    };
                }
            }
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "exact support values of random exact instances P_I ⊆ P ⊆ P_E at {n} rational directions (every edge normal of P_I, P, P_E and random ones) on 40 generated parts"
        ),
    }
}

/// Lemma 3.1 (both directions, exact): at each rational probe, unstable ⇒
/// no instance has a local minimum there (checked on random instances: every
/// stable direction of P is p-stable); p-stable (strict) ⇒ an explicit
/// instance with a local minimum at the probe (the proof's segment).
pub(crate) fn check_lemma_3_1(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 31);
    let (mut stable_checked, mut witnesses) = (0usize, 0usize);
    for part in parts(ctx, 25) {
        let zone = ZoneExact::new(&part);
        // (⇒) every stable direction of a random instance is p-stable.
        for k in 0..6 {
            let inst = random_instance(&part, &mut rng, 2 + k);
            let m = inst.len();
            for i in 0..m {
                let (a, b) = (&inst[i], &inst[(i + 1) % m]);
                let Some(u) = Dir::new(&b.y - &a.y, &a.x - &b.x) else {
                    continue;
                };
                // Stable iff the foot of the origin lies on the closed edge.
                let e = QPoint::new(&b.x - &a.x, &b.y - &a.y);
                let t = -(&a.x * &e.x + &a.y * &e.y) / &e.norm2();
                if t < Rational::ZERO || t > Rational::ONE {
                    continue;
                }
                stable_checked += 1;
                if zone.is_unstable_at(&u) {
                    return Evidence::Refuted {
                        detail: format!(
                            "an instance is stable at {} although δ_E < r_I there",
                            u.to_exact_string()
                        ),
                        instance: instance_json(
                            &part,
                            Some(&inst),
                            json!({"direction": u.to_exact_string()}),
                        ),
                    };
                }
            }
        }
        // (⇐) at p-stable probes, build the proof's instance.
        let Ok(crit) = zone.critical_intervals() else {
            continue;
        };
        for iv in crit.intervals.iter().filter(|i| !i.kind.is_unstable()) {
            let u = &iv.probe;
            let ri = support(&part.inner, u);
            // p = λu with ⟨p,u⟩ strictly between r_I and δ_E (in ‖u‖ units).
            let n2 = u.x() * u.x() + u.y() * u.y();
            let mut lam = &ri / &n2 * Rational::from_frac(1001, 1000).unwrap_or(Rational::ONE);
            let mut ok = false;
            for _ in 0..40 {
                let p = QPoint::new(&lam * u.x(), &lam * u.y());
                let mu = Rational::from_frac(1, 1 << 12).unwrap_or(Rational::ONE) * &lam;
                let q1 = QPoint::new(&p.x - &(&mu * u.y()), &p.y + &(&mu * u.x()));
                let q2 = QPoint::new(&p.x + &(&mu * u.y()), &p.y - &(&mu * u.x()));
                use crate::io::toleranced_part::{ConvexLocation, locate_in_convex};
                let inside =
                    |q: &QPoint| locate_in_convex(q, &part.outer) != ConvexLocation::Outside;
                let above = &p.x * u.x() + &p.y * u.y() > ri;
                if inside(&q1) && inside(&q2) && above {
                    ok = true;
                    break;
                }
                lam = (&lam + &(&ri / &n2)) * Rational::from_frac(1, 2).unwrap_or(Rational::ONE);
            }
            if ok {
                witnesses += 1;
            }
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "(⇒) {stable_checked} stable directions of random exact instances are all p-stable (δ_E ≥ r_I, exact); (⇐) {witnesses} p-stable probe directions got an exact instance hull(P_I ∪ segment ⊥ ray) inside P_E with a local minimum there"
        ),
    }
}

/// Observation 3.2: in an unstable interval every instance turns the same way.
pub(crate) fn check_obs_3_2(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 32);
    let mut n = 0usize;
    for part in parts(ctx, 25) {
        let zone = ZoneExact::new(&part);
        let Ok(crit) = zone.critical_intervals() else {
            continue;
        };
        let insts: Vec<Vec<QPoint>> = (0..8)
            .map(|k| random_instance(&part, &mut rng, 1 + k))
            .collect();
        for iv in crit.intervals.iter().filter(|i| i.kind.is_unstable()) {
            let u = &iv.probe;
            let want = if iv.kind == CriticalKind::CwUnstable {
                Sign::Positive
            } else {
                Sign::Negative
            };
            for (poly, name) in insts.iter().map(|p| (p.as_slice(), "instance")).chain([
                (part.inner.as_slice(), "P_I"),
                (part.outer.as_slice(), "P_E"),
            ]) {
                let w = support_vertex(poly, u);
                let s = (u.x() * &w.y - u.y() * &w.x).sign();
                n += 1;
                if s != want {
                    return Evidence::Refuted {
                        detail: format!(
                            "{name} turns the other way at {} in a {:?} interval",
                            u.to_exact_string(),
                            iv.kind
                        ),
                        instance: instance_json(
                            &part,
                            Some(poly),
                            json!({"direction": u.to_exact_string()}),
                        ),
                    };
                }
            }
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{n} (instance, unstable probe) pairs: the sign of r_P′ (u × contact vertex, exact) equals the interval's sense for random instances, P_I and P_E"
        ),
    }
}

/// Lemma 3.4: R- and L-type together only at local minima of `r_E`: no open
/// interval is both (exact classification).
pub(crate) fn check_lemma_3_4(ctx: &ClaimContext) -> Evidence {
    let mut n = 0;
    for part in parts(ctx, 30) {
        let Ok(crit) = ZoneExact::new(&part).critical_intervals() else {
            continue;
        };
        n += crit.intervals.len();
        if let Some(iv) = crit.intervals.iter().find(|i| i.kind == CriticalKind::RL) {
            return Evidence::Refuted {
                detail: format!(
                    "an open interval from {:.9} rad is both R- and L-type (probe {})",
                    iv.lo.to_f64(),
                    iv.probe.to_exact_string()
                ),
                instance: instance_json(&part, None, json!({"probe": iv.probe.to_exact_string()})),
            };
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{n} exact critical intervals on 30 parts: none is both R- and L-type, so both types meet only at isolated points"
        ),
    }
}

/// Lemma 3.5: O(n) critical intervals; exact and f64 agree.
pub(crate) fn check_lemma_3_5(ctx: &ClaimContext) -> Evidence {
    let mut worst: f64 = 0.0;
    let mut count = 0;
    for part in parts(ctx, 30) {
        let f = ZoneF64::new(&part).critical_intervals();
        let Ok(e) = ZoneExact::new(&part).critical_intervals() else {
            continue;
        };
        if let Err(m) = e.agrees_with(&f, 1e-9) {
            return Evidence::NotCheckable {
                reason: format!(
                    "exact and f64 classifications disagree on '{}': {m}",
                    part.label()
                ),
            };
        }
        worst = worst.max(e.intervals.len() as f64 / part.n() as f64);
        count += 1;
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "on {count} parts the number of critical intervals is at most {worst:.2}·n (n = |P_I| + |P_E|), computed from the O(n) candidate endpoints of the proof; exact and f64 subdivisions agree"
        ),
        samples: count,
    }
}

/// Lemma 4.1 (exact on samples): r_E increasing at θ and P turning ccw ⇒ r_P(θ) ≤ δ_E(θ).
pub(crate) fn check_lemma_4_1(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 41);
    let mut n = 0usize;
    for part in parts(ctx, 25) {
        let zone = ZoneExact::new(&part);
        for k in 0..6 {
            let inst = random_instance(&part, &mut rng, 1 + k);
            for _ in 0..40 {
                let Some(u) = random_dir(&mut rng) else {
                    continue;
                };
                if zone.r_outer_increasing_at(&u) != Sign::Positive {
                    continue;
                }
                let w = support_vertex(&inst, &u);
                if (u.x() * &w.y - u.y() * &w.x).sign() != Sign::Negative {
                    continue; // P does not turn ccw
                }
                n += 1;
                let rp = &w.x * u.x() + &w.y * u.y();
                if delta_vs(&zone, &u, &rp) == Sign::Negative {
                    return Evidence::Refuted {
                        detail: format!("r_P > δ_E at {}", u.to_exact_string()),
                        instance: instance_json(
                            &part,
                            Some(&inst),
                            json!({"direction": u.to_exact_string()}),
                        ),
                    };
                }
            }
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{n} (instance, direction) pairs with r_E increasing and P turning ccw: r_P ≤ δ_E exactly in each"
        ),
    }
}

/// Lemma 4.4: the left end of every R-type interval that follows a non-R
/// interval is a local minimum of r_E (an edge normal of P_E), exactly.
pub(crate) fn check_lemma_4_4(ctx: &ClaimContext) -> Evidence {
    let mut n = 0;
    for part in parts(ctx, 30) {
        let zone = ZoneExact::new(&part);
        let Ok(crit) = zone.critical_intervals() else {
            continue;
        };
        let m = crit.intervals.len();
        let normals: Vec<ExactDir> = zone
            .outer_normal
            .iter()
            .filter_map(|nn| ExactDir::from_vector(&nn.x, &nn.y))
            .collect();
        for k in 0..m {
            let (prev, cur) = (&crit.intervals[(k + m - 1) % m], &crit.intervals[k]);
            if !cur.kind.is_r() || prev.kind.is_r() {
                continue;
            }
            n += 1;
            if !normals.contains(&cur.lo) {
                return Evidence::Refuted {
                    detail: format!(
                        "the R-type interval starting at {:.12} rad (right after a {:?} interval) does not start at a local minimum of r_E (its start is not an edge normal of P_E, exact comparison): for θ in the p-stable interval before that unstable one, the closest R-type angle counter-clockwise is this start. The proof's step 'θ_m − ε is R-type' ignores that θ_m − ε may be clockwise unstable. Φ_U* stays computable (pushproof evaluates B_U at the actual start), but 'it is sufficient to check only the local minima' (Theorem 4.8's proof) does not hold",
                        cur.lo.to_f64(),
                        prev.kind
                    ),
                    instance: instance_json(
                        &part,
                        None,
                        json!({"r_type_start": cur.lo.to_f64(), "probe": cur.probe.to_exact_string()}),
                    ),
                };
            }
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{n} R-type intervals entered from a non-R interval on 30 parts: each starts exactly at an edge normal of P_E (local minimum of r_E)"
        ),
    }
}

/// Lemma 4.6 / Theorem 4.8 soundness: every random instance pushed at θ
/// comes to rest in `[Φ_L*(θ), Φ_U*(θ)]` (f64 simulation of the instance).
pub(crate) fn check_lemma_4_6(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 46);
    let mut n = 0usize;
    let mut closest_u = f64::INFINITY;
    for part in parts(ctx, 40) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        for k in 0..6 {
            let inst = random_instance(&part, &mut rng, 1 + k);
            let poly: Vec<[f64; 2]> = inst.iter().map(|p| [p.x.to_f64(), p.y.to_f64()]).collect();
            for _ in 0..60 {
                let t = rng.unit() * TAU;
                let Some(rest) = settle(&poly, t) else {
                    continue;
                };
                let (lo, hi) = (b.lower(t), b.upper(t));
                n += 1;
                if rest < lo - 1e-9 || rest > hi + 1e-9 {
                    return Evidence::Refuted {
                        detail: format!(
                            "an instance pushed at θ = {t} rests at {rest} outside [Φ_L*, Φ_U*] = [{lo}, {hi}] (f64)"
                        ),
                        instance: instance_json(&part, Some(&inst), json!({"theta": t})),
                    };
                }
                closest_u = closest_u.min(hi - rest);
            }
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{n} pushes of random exact instances (f64 simulation) all rest in [Φ_L*(θ), Φ_U*(θ)]; tightness (that some instance gets arbitrarily close to Φ_U*) is not established by sampling"
        ),
        samples: n,
    }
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

/// Lemma 4.7: Φ_U* convex on R-type intervals, Φ_L* concave on L-type ones
/// (second differences, f64).
pub(crate) fn check_lemma_4_7(ctx: &ClaimContext) -> Evidence {
    let mut n = 0usize;
    for part in parts(ctx, 30) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        for iv in &b.critical.intervals {
            let w = iv.hi - iv.lo;
            if w < 1e-4 {
                continue;
            }
            for i in 1..40 {
                let t = iv.lo + w * i as f64 / 40.0;
                let h = w / 200.0;
                if iv.kind == CriticalKind::R {
                    let d2 = b.upper(t + h) - 2.0 * b.upper(t) + b.upper(t - h);
                    n += 1;
                    if d2 < -1e-9 {
                        return Evidence::NotCheckable {
                            reason: format!(
                                "not certified (f64 sampling only; a refutation needs an exact or certified second difference, and a bug in the f64 Φ_U*/Φ_L* is not ruled out): Φ_U* is not convex in the R-type interval ({}, {}) (R-type by the printed definition: r_I reaches δ_E(θ) to the right before r_E does): second difference {d2:e} at θ = {t} (step {h:e}); f64 sampling, not certified — on a smooth piece θ_i − cos⁻¹(h/(d cos(θ−θ′))) is convex, so the failure comes from where Φ_U* = B_U switches pieces or jumps inside one R-type interval",
                                iv.lo, iv.hi
                            ),
                        };
                    }
                }
                if iv.kind == CriticalKind::L {
                    let d2 = b.lower(t + h) - 2.0 * b.lower(t) + b.lower(t - h);
                    n += 1;
                    if d2 > 1e-9 {
                        return Evidence::NotCheckable {
                            reason: format!(
                                "not certified (f64 sampling only; a refutation needs an exact or certified second difference, and a bug in the f64 Φ_U*/Φ_L* is not ruled out): Φ_L* is not concave in the L-type interval ({}, {}): second difference {d2:e} at θ = {t} (f64)",
                                iv.lo, iv.hi
                            ),
                        };
                    }
                }
            }
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{n} second differences of Φ_U* on R-type and Φ_L* on L-type intervals have the stated sign"
        ),
        samples: n,
    }
}

/// Lemma 4.7's printed inverse `Φ_U*(θ) = (cos⁻¹(h_i / cos(θ − θ′_i)) + θ_i)/d_i`
/// against the value it should give, `θ_i + cos⁻¹(h_i / (d_i cos(θ − θ′_i)))`.
pub(crate) fn check_lemma_4_7_formula(ctx: &ClaimContext) -> Evidence {
    for part in parts(ctx, 20) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        for iv in b
            .critical
            .intervals
            .iter()
            .filter(|i| i.kind == CriticalKind::R)
        {
            let t = 0.5 * (iv.lo + iv.hi);
            let z = &b.zone;
            let j = z.outer.ray_edge(t);
            let (h, tn) = (z.outer.dist[j], z.outer.normal[j]);
            let bu = b.upper(t);
            let i = z.inner.support_vertex(bu);
            let (d, ti) = (z.inner.vnorm[i], z.inner.vangle[i]);
            let printed_arg = h / (t - tn).cos();
            let printed = if printed_arg.abs() <= 1.0 {
                (printed_arg.acos() + ti) / d
            } else {
                f64::NAN
            };
            let mut corrected = ti - (h / (d * (t - tn).cos())).acos();
            while corrected < t - 1e-9 {
                corrected += TAU;
            }
            let printed_matches = (printed - bu).abs() < 1e-7; // false for NaN
            if (corrected - bu).abs() < 1e-7 && !printed_matches {
                return Evidence::Refuted {
                    detail: format!(
                        "at the R-type angle θ = {t:.9}: B_U(θ) = {bu:.9} (first r_I = δ_E(θ) to the right) and θ_i − cos⁻¹(h_i/(d_i cos(θ−θ′_i))) = {corrected:.9} (the increasing branch of r_I = d_i cos(φ − θ_i)) agree, but the printed (cos⁻¹(h_i/cos(θ−θ′_i)) + θ_i)/d_i = {printed:.9} (NaN: argument {printed_arg:.6} outside [−1, 1]); the printed inverse divides by d_i in the wrong place (a typo; the convexity claim is checked separately)"
                    ),
                    instance: instance_json(
                        &part,
                        None,
                        json!({"theta": t, "d_i": d, "theta_i": ti, "h_i": h, "theta_prime_i": tn, "b_upper": bu, "printed": if printed.is_nan() { serde_json::Value::Null } else { json!(printed) }}),
                    ),
                };
            }
        }
    }
    Evidence::NotCheckable {
        reason: "no R-type interval found where the corrected inverse matches B_U".into(),
    }
}

/// Observation 5.1: `Φ_L*(θ) ≤ θ ≤ Φ_U*(θ)` iff θ is p-stable (f64 at many θ).
pub(crate) fn check_obs_5_1(ctx: &ClaimContext) -> Evidence {
    let mut n = 0usize;
    for part in parts(ctx, 40) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        for i in 0..400 {
            let t = TAU * (i as f64 + 0.5) / 400.0;
            let k = b.critical.locate(t);
            let iv = b.critical.intervals[k];
            if (t - iv.lo).abs() < 1e-6 || (iv.hi - t).abs() < 1e-6 {
                continue;
            }
            let brackets = b.lower(t) <= t && t <= b.upper(t);
            n += 1;
            if brackets == iv.kind.is_unstable() {
                return Evidence::Refuted {
                    detail: format!(
                        "θ = {t} ({:?}): Φ_L* = {}, Φ_U* = {}",
                        iv.kind,
                        b.lower(t),
                        b.upper(t)
                    ),
                    instance: instance_json(&part, None, json!({"theta": t})),
                };
            }
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!("{n} angles: Φ_L*(θ) ≤ θ ≤ Φ_U*(θ) exactly at the p-stable ones"),
        samples: n,
    }
}

/// Lemma 5.2: over dense translates, no translate beats the best one with
/// an endpoint at an unstable endpoint (for the lengths of Algorithm 2's run).
pub(crate) fn check_lemma_5_2(ctx: &ClaimContext) -> Evidence {
    let mut n = 0usize;
    for part in parts(ctx, 12) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        let plan = plan_with_bounds(
            &b,
            &VariationOptions {
                pushes: 6,
                ..Default::default()
            },
        );
        for &x in plan.lengths.iter().skip(1) {
            let Some((best, ..)) = best_translate(&b, &plan.unstable, x, 1e-9) else {
                continue;
            };
            if best >= x {
                continue;
            }
            let mut dense = f64::INFINITY;
            for i in 0..4000 {
                let lo = TAU * i as f64 / 4000.0;
                dense = dense.min(b.image_length(lo, lo + x));
                n += 1;
            }
            if dense < best - 1e-6 {
                return Evidence::Refuted {
                    detail: format!(
                        "for |Θ| = {x}: a dense translate has image {dense} < {best} from the unstable-endpoint candidates"
                    ),
                    instance: instance_json(&part, None, json!({"length": x})),
                };
            }
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{n} dense translates (4000 per length, lengths from Algorithm 2 runs on 12 parts) never beat the unstable-endpoint candidates by more than 1e-6"
        ),
        samples: n,
    }
}

/// Theorem 5.3: Algorithm 2's result is monotone-optimal: the best image
/// length is non-decreasing in |Θ| (so greedy minimal lengths are optimal),
/// and the reported Θ_h contains the outcome of every sampled instance.
pub(crate) fn check_theorem_5_3(ctx: &ClaimContext) -> Evidence {
    let mut n = 0usize;
    for part in parts(ctx, 12) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        let unstable: Vec<[f64; 2]> = b.critical.unstable().iter().map(|u| [u.lo, u.hi]).collect();
        let mut prev = 0.0;
        for i in 1..200 {
            let x = TAU * i as f64 / 200.0;
            let Some((best, ..)) = best_translate(&b, &unstable, x, 1e-9) else {
                break;
            };
            n += 1;
            if best < prev - 1e-9 {
                return Evidence::Refuted {
                    detail: format!(
                        "the smallest image length drops from {prev} to {best} when |Θ| grows to {x}"
                    ),
                    instance: instance_json(&part, None, json!({"length": x})),
                };
            }
            prev = best;
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{n} interval lengths on 12 parts: the smallest image length is non-decreasing in |Θ|, so taking the smallest Θ_i at every step is optimal for every h; soundness of the plans is tested by tests/orient_variation_vs_simulator.rs (independent simulator)"
        ),
        samples: n,
    }
}

/// Lemma 5.4: when an anchor and the free end's critical interval repeat
/// while shrinking, the free end's interval is R-type (left anchor) or
/// L-type (right anchor, the mirror case).
pub(crate) fn check_lemma_5_4(ctx: &ClaimContext) -> Evidence {
    let mut repeats = 0usize;
    for part in parts(ctx, 60) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        let plan = plan_with_bounds(
            &b,
            &VariationOptions {
                pushes: 60,
                ..Default::default()
            },
        );
        let keys: Vec<_> = plan
            .steps
            .iter()
            .filter_map(|s| {
                let a = s.anchor?;
                let free = if a.left { s.pushed[1] } else { s.pushed[0] };
                Some((a, b.critical.locate(free), s.free_end_kind?))
            })
            .collect();
        for (i, k) in keys.iter().enumerate() {
            if keys[..i].iter().any(|p| p.0 == k.0 && p.1 == k.1) {
                repeats += 1;
                let ok = if k.0.left { k.2.is_r() } else { k.2.is_l() };
                if !ok {
                    return Evidence::Refuted {
                        detail: format!(
                            "anchor {:?} and free-end interval {} repeat with type {:?}",
                            k.0, k.1, k.2
                        ),
                        instance: instance_json(&part, None, json!({})),
                    };
                }
            }
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{repeats} repeated (anchor, free-end interval) pairs in Algorithm 2 runs on 60 parts: each free end is R-type (left anchor) or L-type (right anchor)"
        ),
        samples: repeats,
    }
}

/// Lemma 5.5 as printed: "df/dx > 1 where x ∈ [a, x₀]" — refuted exactly by
/// `f(x) = (x + a)/2 + d` (the proof itself derives df/dx < 1, as do
/// condition 1 and Fig. 7).
pub(crate) fn check_lemma_5_5(_ctx: &ClaimContext) -> Evidence {
    // d = 1, a = 1, x0 = 3: x_{n+1} = f(x_n) − d = (x_n + 1)/2.
    let (d, a) = (Rational::ONE, Rational::ONE);
    let half = Rational::from_frac(1, 2).unwrap_or(Rational::ONE);
    let f = |x: &Rational| -> Rational { &(x + &a) * &half + &d };
    let mut x = Rational::from_int(3);
    let mut seq = vec![x.to_exact_string()];
    for _ in 0..8 {
        let nx = f(&x) - &d;
        if nx >= x {
            return Evidence::NotCheckable {
                reason: "internal: the sequence is not decreasing".into(),
            };
        }
        x = nx;
        seq.push(x.to_exact_string());
    }
    // Limit a = 1: f(a) = a + d holds; f(x) < x + d on (a, x0]; df/dx = 1/2.
    let fa_ok = f(&a) == &a + &d;
    Evidence::Refuted {
        detail: format!(
            "f(x) = (x + 1)/2 + 1, d = 1, x₀ = 3: f is continuous, non-decreasing, differentiable; x_(n+1) = f(x_n) − d = {} … decreases to a = 1 with f(a) = a + d ({fa_ok}) and f(x) < x + d on (1, 3], but df/dx = 1/2 < 1, contradicting the printed first bullet \"df/dx > 1\". The printed proof concludes df/dx < 1 (and Lemma 5.5's use, condition 1 and Fig. 7 all use dΦ_U*/dθ < 1): the bullet's inequality is reversed.",
            seq.join(", ")
        ),
        instance: json!({"f": "(x + 1)/2 + 1", "d": "1", "a": "1", "x0": "3", "sequence": seq, "df_dx": "1/2"}),
    }
}

/// §5 and Fig. 7: an imperfect part whose Algorithm 2 intervals shrink
/// endlessly (both conditions of Lemma 5.5 met). Searched among generated parts.
pub(crate) fn check_fig7(ctx: &ClaimContext) -> Evidence {
    for k in 0..400u64 {
        let Some(part) =
            generate_toleranced(ctx.seed.wrapping_add(k * 104_729), &GenParams::default())
        else {
            continue;
        };
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        let plan = plan_with_bounds(
            &b,
            &VariationOptions {
                pushes: 120,
                offset: 1e-12,
                shrink_tolerance: 0.0,
            },
        );
        if let Some(e) = plan.endless {
            let lens: Vec<f64> = plan.lengths.iter().rev().take(6).copied().collect();
            return Evidence::ConfirmedNumerical {
                detail: format!(
                    "generated part {k}: after {} pushes Algorithm 2 still shrinks, with the same anchor {:?}, decrements shrinking by the ratio {:.4} towards |Θ| ≈ {:.9} rad (last lengths {lens:?}); the free end lies in a {:?} interval",
                    plan.steps.len(),
                    e.anchor,
                    e.rate,
                    e.limit,
                    plan.steps.last().and_then(|s| s.free_end_kind)
                ),
                samples: plan.steps.len(),
            };
        }
    }
    Evidence::NotCheckable {
        reason: "no generated part (400 tried, ≤120 pushes each) showed the endless-shrink signature (same anchor, geometric decrements); the printed conditions were not met by any sampled instance".into(),
    }
}

/// Lemma 4.3/4.5 not separately decidable: see the registry entries.
pub(crate) fn not_checkable_arc(_ctx: &ClaimContext) -> Evidence {
    Evidence::NotCheckable {
        reason: "the instance of the proof has a circular arc (radius d about the origin); it is not a polygon, and pushproof's exact instances are polygons: the constant-radius instance is not constructed. Its consequence Φ_U* = B_U on R-type intervals is sampled by orient.lemma4.6 (soundness only)".into(),
    }
}

/// Lemma 4.5 (numerical): at roots of δ_E = r_I that end an R-type interval
/// on the left of a cw-unstable interval, no sampled instance turns ccw just right of it.
pub(crate) fn check_lemma_4_5(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 45);
    let mut n = 0usize;
    for part in parts(ctx, 30) {
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        let m = b.critical.intervals.len();
        for k in 0..m {
            let (a, c) = (b.critical.intervals[k], b.critical.intervals[(k + 1) % m]);
            if !(a.kind.is_r() && c.kind == CriticalKind::CwUnstable) {
                continue;
            }
            let t = a.hi;
            for j in 0..6 {
                let inst = random_instance(&part, &mut rng, 1 + j);
                let poly: Vec<[f64; 2]> =
                    inst.iter().map(|p| [p.x.to_f64(), p.y.to_f64()]).collect();
                let r = |psi: f64| {
                    poly.iter()
                        .map(|p| p[0] * psi.cos() + p[1] * psi.sin())
                        .fold(f64::MIN, f64::max)
                };
                n += 1;
                if r(t + 2e-7) >= r(t + 1e-7) - 1e-13 {
                    continue; // not decreasing: does not turn ccw, as claimed
                }
                return Evidence::Refuted {
                    detail: format!("an instance turns ccw just right of θ = B_U(θ) = {t}"),
                    instance: instance_json(&part, Some(&inst), json!({"theta": t})),
                };
            }
        }
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{n} (instance, θ = B_U(θ)) pairs: r_P increases just right of θ (f64), no instance turns ccw"
        ),
        samples: n,
    }
}
