//! Checks of §4 (the push functions `Φ_L*`, `Φ_U*`): Lemmas 4.1, 4.4–4.7,
//! the printed Lemma 4.7 formula, and the not-checkable arc instances.

use super::*;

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
