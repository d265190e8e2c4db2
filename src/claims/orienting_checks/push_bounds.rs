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

/// Lemma 4.6 / Theorem 4.8, exact soundness and certified tightness.
///
/// Soundness: random exact instances pushed at rational directions come to
/// rest (exact downhill walk) inside `[Φ_L*(θ), Φ_U*(θ)]`, with `Φ_U*`,
/// `Φ_L*` the exact lifted algebraic values of Lemma 4.6 (`exact_bounds`);
/// every comparison is exact. Tightness: the critical instances of
/// Algorithm 1 and its mirror are checked exactly to lie in the zone, their
/// exact rests to lie on the inner side of the exact bound, and the gap is
/// bounded above with certified angle enclosures.
pub(crate) fn check_lemma_4_6(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 46);
    let (mut n, mut undecided, mut unbounded, mut n_parts) = (0usize, 0usize, 0usize, 0usize);
    let (mut tight, mut tight_a, mut strict, mut no_witness) = (0usize, 0usize, 0usize, 0usize);
    let mut worst_gap = Rational::ZERO;
    let mut worst_f64: f64 = 0.0;
    let wrapped = |x: f64| (x + std::f64::consts::PI).rem_euclid(TAU) - std::f64::consts::PI;
    for part in parts(ctx, 10) {
        let Ok(eb) = ExactBounds::new(&part) else {
            undecided += 1;
            continue;
        };
        n_parts += 1;
        let fb = PushBoundsF64::new(ZoneF64::new(&part));
        let ci = CriticalInstances::new(&part, CriticalOptions::default());
        let insts: Vec<Vec<QPoint>> = (0..3)
            .map(|k| random_instance(&part, &mut rng, 1 + k))
            .collect();
        for s in 0..24 {
            let Some(u) = random_dir(&mut rng) else {
                continue;
            };
            let um = mirror_dir(&u);
            let (bu, bl) = (eb.up.upper(&u), eb.down.upper(&um));
            let t = u.angle_f64().rem_euclid(TAU);
            if let Ok(Some(b)) = &bu {
                worst_f64 = worst_f64.max(wrapped(b.to_f64() - fb.upper(t)).abs());
            }
            if let Ok(Some(b)) = &bl {
                worst_f64 = worst_f64.max(wrapped(-b.to_f64() - fb.lower(t)).abs());
            }
            // Soundness on random instances (both bounds).
            for inst in &insts {
                let im = mirror_ring(inst);
                for (bound, poly, start, which) in
                    [(&bu, inst, &u, "Φ_U*"), (&bl, &im, &um, "Φ_L*")]
                {
                    let b = match bound {
                        Err(_) => {
                            undecided += 1;
                            continue;
                        }
                        Ok(None) => {
                            unbounded += 1;
                            continue;
                        }
                        Ok(Some(b)) => b,
                    };
                    let Some(rest) = lifted_rest(poly, start) else {
                        continue;
                    };
                    n += 1;
                    if rest > *b {
                        return Evidence::Refuted {
                            detail: format!(
                                "an exact instance pushed at θ = {} rests beyond {which}(θ) ≈ {:.12} (exact rest ≈ {:.12}; exact comparison, {} frame)",
                                u.to_exact_string(),
                                b.to_f64(),
                                rest.to_f64(),
                                if which == "Φ_U*" { "part" } else { "mirrored" }
                            ),
                            instance: instance_json(
                                &part,
                                Some(inst),
                                json!({"direction": u.to_exact_string()}),
                            ),
                        };
                    }
                }
            }
            // Tightness: Algorithm 1's instance (upper) and its mirror (lower), 4 starts per part.
            if s >= 4 {
                continue;
            }
            for (which, bound) in [(Bound::Upper, &bu), (Bound::Lower, &bl)] {
                let Ok(Some(b)) = bound else {
                    continue;
                };
                let Ok(w) = ci.instance(which, &u) else {
                    no_witness += 1;
                    continue;
                };
                if !in_zone(&part, &w.polygon) {
                    return Evidence::NotCheckable {
                        reason: format!(
                            "internal: the {which:?} critical instance at {} is not inside the zone (exact test); tightness not decided",
                            u.to_exact_string()
                        ),
                    };
                }
                let (poly, start) = match which {
                    Bound::Upper => (w.polygon.clone(), u.clone()),
                    Bound::Lower => (mirror_ring(&w.polygon), um.clone()),
                };
                let (Some(rest), Some(rd)) =
                    (lifted_rest(&poly, &start), exact_rest(&poly, &start))
                else {
                    no_witness += 1;
                    continue;
                };
                if rest > *b {
                    return Evidence::Refuted {
                        detail: format!(
                            "the {which:?} critical instance pushed at θ = {} rests beyond the exact bound (exact comparison)",
                            u.to_exact_string()
                        ),
                        instance: instance_json(
                            &part,
                            Some(&w.polygon),
                            json!({"direction": u.to_exact_string()}),
                        ),
                    };
                }
                let Some(gap) = certified_gap(&rest, &rd, b) else {
                    no_witness += 1;
                    continue;
                };
                tight += 1;
                let frame = if which == Bound::Upper {
                    &eb.up
                } else {
                    &eb.down
                };
                if frame.zone.kind_at(&start).ok() == Some(CriticalKind::CwUnstable) {
                    tight_a += 1;
                }
                if rest < *b {
                    strict += 1;
                }
                if gap > worst_gap {
                    worst_gap = gap;
                }
            }
        }
    }
    if tight == 0 || n == 0 {
        return Evidence::NotCheckable {
            reason: format!(
                "nothing decided: {n} soundness samples, {tight} tightness witnesses ({undecided} undecided, {no_witness} without witness)"
            ),
        };
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "{n_parts} generated parts. Soundness (exact): {n} pushes of random exact instances at rational θ all rest (exact downhill walk) inside [Φ_L*(θ), Φ_U*(θ)], the bounds being the exact lifted algebraic angles of Lemma 4.6 (L(Γ) in a cw-unstable run, B_U(θ) for R-type θ, B_U(θ_m) otherwise; Φ_L* by reflection) — every comparison exact; {unbounded} (instance, bound) pairs had no R-/L-type angle (no finite bound), {undecided} were not decided (start on an interval end or algebraic level δ_E(θ_m)², Lemma 4.4 failing there). Tightness (certified): {tight} critical instances (Algorithm 1 and its mirror; {tight_a} at a cw-unstable start, Lemma 4.6 (a)) are exact polygons inside the zone (exact containment) whose exact rests lie on the inner side of the exact bound ({strict} strictly: the bound is open in case (b), and in case (a) the algebraic L(Γ) is not a rest of any of these polygons) within a certified gap ≤ {:.3e} rad ({no_witness} starts without witness). Tightness as a supremum (gap → 0) is the construction's limit (spiral step → 0) and is not itself certified. The f64 Φ_L*/Φ_U* agree with the exact values within {worst_f64:.1e} rad. Theorem 4.8's O(n) is measured by benches/orient_variation.rs, not decided",
            worst_gap.to_f64()
        ),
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

/// Lemma 4.7's printed inverse `Φ_U*(θ) = (cos⁻¹(h_i / cos(θ − θ′_i)) + θ_i)/d_i`,
/// decided exactly: `h_i / cos(θ − θ′_i)` is `δ_E(θ)` (the ray `θ` meets
/// the `P_E` edge at distance `h_i` with normal `θ′_i`), so at an R-type
/// rational `θ` with `δ_E(θ)² > 1` (exact) the printed cos⁻¹ is undefined
/// for every branch, while `Φ_U*(θ) = B_U(θ)` exists (an exact algebraic
/// root of `r_I = δ_E(θ)`). Generated parts are tried as generated, then
/// scaled by 2 (exactly; every statement of the paper is scale-free, the
/// printed formula is not).
pub(crate) fn check_lemma_4_7_formula(ctx: &ClaimContext) -> Evidence {
    for scale in [1i64, 2] {
        let k = Rational::from_int(scale);
        for part in parts(ctx, 20) {
            let sc = |r: &[QPoint]| -> Vec<QPoint> {
                r.iter()
                    .map(|p| QPoint::new(&p.x * &k, &p.y * &k))
                    .collect()
            };
            let Ok(part) = TolerancedPart::new(
                sc(&part.inner),
                sc(&part.outer),
                QPoint::new(Rational::ZERO, Rational::ZERO),
                part.name.clone(),
                "scaled",
            ) else {
                continue;
            };
            let zone = ZoneExact::new(&part);
            let Ok(crit) = zone.critical_intervals() else {
                continue;
            };
            for iv in crit.intervals.iter().filter(|i| i.kind == CriticalKind::R) {
                let u = &iv.probe;
                let l2 = zone.delta_sq_at(u);
                if l2 <= Rational::ONE {
                    continue;
                }
                let Ok(Some(bu)) = zone.first_hit(
                    crate::mech::variation::Func::RInner,
                    &ExactDir::from_dir(u),
                    &l2,
                    true,
                ) else {
                    continue;
                };
                let j = zone.feature_at(crate::mech::variation::Func::DeltaOuter, u);
                let nn = &zone.outer_normal[j];
                let h2 = &zone.outer_c[j] * &zone.outer_c[j] / &(&nn.x * &nn.x + &nn.y * &nn.y);
                return Evidence::Refuted {
                    detail: format!(
                        "part '{}'{}: at the R-type rational direction θ = {} (type decided exactly), the ray meets the P_E edge {j} with h_i² = {} and δ_E(θ)² = (h_i/cos(θ − θ′_i))² = {} > 1 (exact), so the printed cos⁻¹(h_i/cos(θ − θ′_i)) is undefined for every branch; yet Φ_U*(θ) = B_U(θ) exists: the exact algebraic root of r_I = δ_E(θ) at ≈ {:.12} rad (kernel root isolation). The printed inverse drops d_i from the argument (r_I = d_i cos(φ − θ_i) inverts to θ_i ± cos⁻¹(δ_E(θ)/d_i)); it is also not scale-invariant while Φ_U* is. The convexity claim itself is orient.lemma4.7.convexity",
                        part.label(),
                        if scale == 1 {
                            String::new()
                        } else {
                            format!(" scaled by {scale} (exact)")
                        },
                        u.to_exact_string(),
                        h2.to_exact_string(),
                        l2.to_exact_string(),
                        bu.to_f64()
                    ),
                    instance: instance_json(
                        &part,
                        None,
                        json!({"theta": u.to_exact_string(), "delta_e_sq": l2.to_exact_string(), "h_i_sq": h2.to_exact_string(), "outer_edge": j, "b_upper_approx": bu.to_f64(), "scale": scale}),
                    ),
                };
            }
        }
    }
    Evidence::NotCheckable {
        reason: "no R-type rational probe with δ_E² > 1 on 20 generated parts (also scaled by 2): the printed formula was not decided exactly".into(),
    }
}

/// Lemma 4.3/4.5 not separately decidable: see the registry entries.
pub(crate) fn not_checkable_arc(_ctx: &ClaimContext) -> Evidence {
    Evidence::NotCheckable {
        reason: "the instance of the proof has a circular arc (radius d about the origin); it is not a polygon, and pushproof's exact instances are polygons: the constant-radius instance is not constructed. Its consequence Φ_U* = B_U on R-type intervals is sampled by orient.lemma4.6 (soundness only)".into(),
    }
}

/// Lemma 4.5 (exact): at every exact right end `θ` of an R-type interval
/// followed by a clockwise-unstable one (`δ_E(θ) = r_I(θ)`, so
/// `θ = B_U(θ)`; an algebraic direction), the rotation sense of random exact
/// instances, `P_I` and `P_E` pushed at `θ` — the sign of `θ × w` for the
/// contact vertex `w`, decided exactly at the algebraic direction — is
/// never counter-clockwise.
pub(crate) fn check_lemma_4_5(ctx: &ClaimContext) -> Evidence {
    let mut rng = SplitMix(ctx.seed ^ 45);
    let (mut n, mut ends, mut ties, mut n_parts) = (0usize, 0usize, 0usize, 0usize);
    for part in parts(ctx, 30) {
        let zone = ZoneExact::new(&part);
        let Ok(crit) = zone.critical_intervals() else {
            continue;
        };
        n_parts += 1;
        let ivs = &crit.intervals;
        let m = ivs.len();
        let mut polys: Vec<Vec<QPoint>> = (0..6)
            .map(|j| random_instance(&part, &mut rng, 1 + j))
            .collect();
        polys.push(part.inner.clone());
        polys.push(part.outer.clone());
        for k in 0..m {
            let (a, c) = (&ivs[k], &ivs[(k + 1) % m]);
            if !(a.kind.is_r() && c.kind == CriticalKind::CwUnstable) {
                continue;
            }
            ends += 1;
            let t = &c.lo;
            for poly in &polys {
                // Unique contact vertex at the algebraic direction t (exact).
                let mut w = &poly[0];
                for p in &poly[1..] {
                    if t.sign_linear(&(&p.x - &w.x), &(&p.y - &w.y)) == Sign::Positive {
                        w = p;
                    }
                }
                if poly.iter().any(|p| {
                    !std::ptr::eq(p, w)
                        && t.sign_linear(&(&p.x - &w.x), &(&p.y - &w.y)) == Sign::Zero
                }) {
                    ties += 1;
                    continue;
                }
                n += 1;
                // θ × w < 0: r_P decreasing to the right, P turns ccw.
                if t.sign_linear(&w.y, &-w.x.clone()) == Sign::Negative {
                    return Evidence::Refuted {
                        detail: format!(
                            "an exact instance turns counter-clockwise when pushed at θ = B_U(θ) ≈ {:.12} rad (exact sign at the algebraic direction)",
                            t.to_f64()
                        ),
                        instance: instance_json(
                            &part,
                            Some(poly),
                            json!({"theta_approx": t.to_f64()}),
                        ),
                    };
                }
            }
        }
    }
    if n == 0 {
        return Evidence::NotCheckable {
            reason: format!("no R-type interval followed by a cw-unstable one on {n_parts} parts"),
        };
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{ends} exact angles θ = B_U(θ) (right end of an R-type interval next to a cw-unstable one, an algebraic root of δ_E = r_I) on {n_parts} generated parts; {n} (instance, θ) pairs (6 random exact instances, P_I and P_E per part): the rotation sense at θ (sign of θ × contact vertex, exact at the algebraic direction) is never counter-clockwise; {ties} pairs with a tied contact skipped"
        ),
    }
}
