//! Checks of §5 (Algorithm 2): Observation 5.1, Lemma 5.2, Theorem 5.3,
//! Lemmas 5.4–5.5 and the endless-shrink instance of Fig. 7.

use super::*;

/// Observation 5.1 (exact): at rational θ, `Φ_L*(θ) ≤ θ ≤ Φ_U*(θ)` with
/// the exact lifted algebraic bounds of Lemma 4.6 (`exact_bounds`) iff θ
/// is p-stable (`δ_E(θ) ≥ r_I(θ)`, exact).
pub(crate) fn check_obs_5_1(ctx: &ClaimContext) -> Evidence {
    let (mut n, mut undecided, mut n_parts, mut stable) = (0usize, 0usize, 0usize, 0usize);
    for part in parts(ctx, 30) {
        let Ok(eb) = ExactBounds::new(&part) else {
            continue;
        };
        n_parts += 1;
        for i in 0..64 {
            let t = TAU * (i as f64 + 0.5) / 64.0;
            let Some(u) = ExactDir::rational_near(t, 20) else {
                continue;
            };
            let um = mirror_dir(&u);
            let (Ok(bu), Ok(bl)) = (eb.up.upper(&u), eb.down.upper(&um)) else {
                undecided += 1;
                continue;
            };
            let at = |d: &Dir| crate::mech::variation::Lifted {
                turn: 0,
                dir: ExactDir::from_dir(d),
            };
            let upper_ok = bu.as_ref().is_none_or(|b| at(&u) <= *b);
            let lower_ok = bl.as_ref().is_none_or(|b| at(&um) <= *b);
            let brackets = upper_ok && lower_ok;
            let unstable = eb.up.zone.is_unstable_at(&u);
            n += 1;
            stable += usize::from(!unstable);
            if brackets == unstable {
                return Evidence::Refuted {
                    detail: format!(
                        "θ = {} ({}): Φ_L*(θ) ≤ θ is {lower_ok}, θ ≤ Φ_U*(θ) is {upper_ok} (exact)",
                        u.to_exact_string(),
                        if unstable { "unstable" } else { "p-stable" }
                    ),
                    instance: instance_json(&part, None, json!({"theta": u.to_exact_string()})),
                };
            }
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{n} rational angles on {n_parts} generated parts ({stable} p-stable): Φ_L*(θ) ≤ θ ≤ Φ_U*(θ) holds exactly at the p-stable ones and fails at the unstable ones; Φ_L*, Φ_U* are the exact lifted algebraic values of Lemma 4.6 and p-stability is δ_E ≥ r_I, all compared exactly; {undecided} angles not decided (on an interval end or algebraic level δ_E(θ_m)², where Lemma 4.4 fails)"
        ),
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
            "{n} dense translates (4000 per length, lengths from Algorithm 2 runs on 12 parts) never beat the unstable-endpoint candidates by more than 1e-6 (f64). Not exact: the statement ranges over all translates of a given length, and |Φ(Θ)| = Φ_U*(U(Θ)) − Φ_L*(L(Θ)) of a translate is a difference of algebraic angles shifted by a real length; pushproof has no exact minimisation over translates (the exact Φ of orient.lemma4.6 is at rational directions only). The bundle's toleranced-push-plan certificates certify the images of the chosen translates (soundness, tightness within margin)"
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
    let (certified, margin) = certified_summary(ctx);
    Evidence::ConfirmedNumerical {
        detail: format!(
            "{n} interval lengths on 12 parts: the smallest image length is non-decreasing in |Θ| (f64), so taking the smallest Θ_i at every step is optimal for every h. Certified part: this bundle carries {certified} toleranced-push-plan certificates (Algorithm 2, {} pushes, generated parts) that `pushproof check` re-verifies exactly — every Θ_i ⊇ Φ(Θ_(i−1) + Δ_i) for every instance (soundness) and each end of each Θ_i attained by an exact witness instance in the zone within margin ≤ {margin:.2e} rad (tightness). Optimality over all push sequences stays numerical: it needs the best-translate search of Algorithm 2 (Lemma 5.2) and the monotonicity above decided on sums of algebraic angles, which pushproof evaluates in f64 only (no exact Algorithm 2). Soundness of plans is also tested by tests/orient_variation_vs_simulator.rs (independent simulator)",
            certificates::PUSHES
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
            "{repeats} repeated (anchor, free-end interval) pairs in Algorithm 2 runs on 60 parts: each free end is R-type (left anchor) or L-type (right anchor). Not exact: the repetition is a property of Algorithm 2's f64 run (the free ends are f64 sums of lifted angles, located in f64 critical intervals); the types themselves agree with the exact classification (orient.lemma3.5), but which interval holds a free end is not decided exactly"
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
                    "generated part {k}: after {} pushes Algorithm 2 still shrinks, with the same anchor {:?}, decrements shrinking by the ratio {:.4} towards |Θ| ≈ {:.9} rad (last lengths {lens:?}); the free end lies in a {:?} interval. Numerical by nature: endless shrinking is a statement about the limit of an infinite sequence of f64 Algorithm 2 steps (decrements geometric in f64); no finite exact computation decides it",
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
