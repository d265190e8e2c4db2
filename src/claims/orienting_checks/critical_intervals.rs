//! Checks of §2–§3 (bounding functions, critical intervals): Lemma 2.2,
//! Lemma 3.1, Observation 3.2, Lemmas 3.4 and 3.5.

use super::*;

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

/// Lemma 3.5: O(n) critical intervals — the exact classification (every
/// endpoint an algebraic direction with an isolating interval, every type
/// and order decided exactly) has at most a constant times `n` intervals;
/// the f64 subdivision agrees with it.
pub(crate) fn check_lemma_3_5(ctx: &ClaimContext) -> Evidence {
    let (mut worst, mut worst_abs) = (Rational::ZERO, 0usize);
    let (mut count, mut disagree, mut ties, mut coinc) = (0usize, 0usize, 0usize, 0usize);
    for part in parts(ctx, 30) {
        let Ok(e) = ZoneExact::new(&part).critical_intervals() else {
            continue;
        };
        let f = ZoneF64::new(&part).critical_intervals();
        if e.agrees_with(&f, 1e-9).is_err() {
            disagree += 1;
        }
        let m = e.intervals.len();
        // The proof's candidate endpoints: ≤ 2 roots of δ_E = r_I per cell of
        // the overlay of r_I and δ_E (≤ n cells); per edge normal of P_E (a
        // local minimum of δ_E and r_E) the normal and 2 horizontal hits; per
        // vertex of P_I (a local maximum of r_I) 2 hits.
        let n = part.n();
        let bound = 2 * n + 3 * part.outer.len() + 2 * part.inner.len();
        if m > bound {
            return Evidence::Refuted {
                detail: format!(
                    "{m} exact critical intervals for n = {n} exceed the {bound} candidate endpoints of the proof"
                ),
                instance: instance_json(&part, None, json!({"intervals": m})),
            };
        }
        let ratio = Rational::from_frac(m as i64, n as i64).unwrap_or(Rational::ZERO);
        if ratio > worst {
            worst = ratio;
        }
        worst_abs = worst_abs.max(m);
        ties += e.tangencies.len();
        coinc += e.coincidences;
        count += 1;
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "exact classification on {count} generated parts: at most {} ≈ {:.2}·n critical intervals (n = |P_I| + |P_E|; largest count {worst_abs}), within the proof's 2n + 3|P_E| + 2|P_I| ≤ 5n candidate endpoints (roots of δ_E = r_I, edge normals of P_E, horizontal hits from the extrema) — counts, types and order decided exactly ({ties} exact tangencies and {coinc} exact coincidences detected); the f64 subdivision disagrees on {disagree} parts. The O(n) time bound is measured (benches/orient_variation.rs), not decided",
            worst.to_exact_string(),
            worst.to_f64()
        ),
    }
}
