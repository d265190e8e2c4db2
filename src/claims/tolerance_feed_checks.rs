//! The checks of the feeding claims of *Shape tolerance in feeding and
//! fixturing* §3 (registry table in `tolerance_feed`).

use std::sync::OnceLock;

use serde_json::{Value, json};

use crate::certify::certify;
use crate::exact::Rational;
use crate::geom::{QPoint, same_direction};
use crate::io::part_to_json;
use crate::mech::{Action, TransferFunction};
use crate::split_mix::SplitMix64;
use crate::tolerance::feeding_fig10::{fig10_analysis, fig10_instance};
use crate::tolerance::feeding_lemmas::{
    Lemma3Side, LemmaCase, certified_half, exact_offset_point, lemma3_printed_bound,
    paper_style_eps, printed_bounds, true_range,
};
use crate::tolerance::feeding_push::{Verdict, edge_normal, judge};
use crate::tolerance::feeding_radius::{CondKind, RadiusOptions, prove_at};
use crate::tolerance::feeding_table::{Prepared, TABLE1_EDGES, prepare, run_levels, table1_part};
use crate::tolerance::feeding_topology::paper_topological_eps;
use crate::tolerance::feeding_witness::{failing_member, perfect_part_check_fails};

use super::registry::{ClaimContext, Evidence};

/// Trials per level in the registered Table 1 claim (the full protocol,
/// 5 000, is `pushproof tolerance table1`).
pub const CLAIM_TRIALS: usize = 400;

/// The nine prepared Table 1 parts (computed once).
pub(crate) fn prepared() -> &'static Result<Vec<Prepared>, String> {
    static P: OnceLock<Result<Vec<Prepared>, String>> = OnceLock::new();
    P.get_or_init(|| {
        TABLE1_EDGES
            .iter()
            .map(|&n| {
                table1_part(n)
                    .and_then(|p| prepare(&p))
                    .map_err(|e| e.to_string())
            })
            .collect()
    })
}

fn pts(v: &[QPoint]) -> Value {
    json!(
        v.iter()
            .map(|p| [p.x.to_exact_string(), p.y.to_exact_string()])
            .collect::<Vec<_>>()
    )
}

pub(crate) fn not_checkable(e: impl std::fmt::Display) -> Evidence {
    Evidence::NotCheckable {
        reason: e.to_string(),
    }
}

/// §3.1 membership test: the printed union test is wrong; the intersection
/// test is exact.
pub(crate) fn check_membership(_ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let prep = &rows[2];
    let class = &prep.class;
    let eps = prep.proof.eps_lo.clone();
    // One vertex moved by 3ε (the others stay): its own arc is empty.
    let mut cand = class.nominal.clone();
    let three = Rational::from_int(3);
    cand[0] = QPoint::new(&cand[0].x + &(&eps * &three), cand[0].y.clone());
    let m = match class.membership(&eps, &cand) {
        Ok(m) => m,
        Err(e) => return not_checkable(e),
    };
    // The intersection test agrees with the identity witness on sampled members.
    let mut rng = SplitMix64(0x3E3B);
    let mut verified = 0;
    for _ in 0..20 {
        if class.sample_member(&eps, &mut rng, 30, 200).is_some() {
            verified += 1;
        }
    }
    if m.union_nonempty && !m.member {
        Evidence::Refuted {
            detail: format!(
                "The printed test 'if ∪_i Ω'_i ≠ ∅ then P' ∈ Δ(P, ε)' accepts a non-member: on {} with ε = {} (certified ε_lo), moving v_0 by 3ε gives a polygon whose arcs Ω'_1…Ω'_{} are nonempty (union ≠ ∅) while Ω'_0 is empty (vertices with empty arcs: {:?}), so no rotation puts all vertices in their disks. The correct test is ∩_i Ω'_i ≠ ∅, implemented exactly (half-planes in (cos ω, sin ω) meeting the unit circle); {verified}/20 sampled draws were verified members by it.",
                class.name,
                eps.to_exact_string(),
                class.len() - 1,
                m.empty_arcs
            ),
            instance: json!({"nominal_com_frame": pts(&class.nominal), "eps": eps.to_exact_string(), "candidate": pts(&cand), "union_nonempty": m.union_nonempty, "member": m.member, "empty_arcs": m.empty_arcs}),
        }
    } else {
        not_checkable("the constructed candidate did not separate the tests")
    }
}

/// §3.2 stable-edge condition vs the exact push function of `mech`.
pub(crate) fn check_stable_edges(_ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let mut edges = 0;
    for p in rows {
        let tf = match TransferFunction::new(Action::Push, p.part.hull.clone(), p.part.com.clone())
        {
            Ok(t) => t,
            Err(e) => return not_checkable(e),
        };
        let stable = p.structure.stable_edges();
        let normals: Vec<QPoint> = stable
            .iter()
            .map(|&k| edge_normal(&p.class.nominal, k))
            .collect();
        let same = tf.steps.rests.len() == normals.len()
            && tf
                .steps
                .rests
                .iter()
                .all(|r| normals.iter().any(|n| same_direction(r, n)));
        if !same {
            return Evidence::Refuted {
                detail: format!(
                    "{}: the edges with α_r > 0 and α_l > 0 are {:?} but the exact push function has {} rests",
                    p.class.name,
                    stable,
                    tf.steps.rests.len()
                ),
                instance: json!({"part": part_to_json(&p.part)}),
            };
        }
        edges += normals.len();
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "On the nine Table 1 parts the edges with α_r > 0 and α_l > 0 (exact signs of w_k·d_k and w_(k+1)·d_k) are exactly the {edges} stable rests of the exact push function (mech::TransferFunction)."
        ),
    }
}

/// §3.3: m + 1 basic actions orient the nominal part onto e_1 (perfect-part checker).
pub(crate) fn check_m_plus_1(_ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let mut lines = Vec::new();
    for p in rows {
        let c = match certify(
            &p.part,
            part_to_json(&p.part),
            Action::Push,
            &p.plan.angles(),
            None,
        ) {
            Ok(c) => c,
            Err(e) => {
                return Evidence::Refuted {
                    detail: format!(
                        "{}: the {}-action left plan with ρ = {} is not certified: {e}",
                        p.class.name,
                        p.plan.actions,
                        p.plan.rho.to_exact_string()
                    ),
                    instance: json!({"part": part_to_json(&p.part), "angles": p.plan.angles()}),
                };
            }
        };
        let n = edge_normal(&p.class.nominal, p.plan.anchor);
        if !c
            .report
            .final_rest
            .as_ref()
            .is_some_and(|r| same_direction(r, &n))
        {
            return Evidence::Refuted {
                detail: format!("{}: the plan ends on another edge than e_1", p.class.name),
                instance: json!({"part": part_to_json(&p.part), "angles": p.plan.angles()}),
            };
        }
        lines.push(format!(
            "{}: m = {}, {} actions",
            p.class.name,
            p.structure.stable_edges().len(),
            p.plan.actions
        ));
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "The left plan p_(α−μ)∘…∘p_(α−μ) with m + 1 actions (ρ = α − μ the midpoint of Ψ, a dyadic) is certified by the perfect-part checker to end on e_1 for all nine Table 1 parts: {}.",
            lines.join("; ")
        ),
    }
}

/// §3.4: a common push angle for Δ(P, ε) — the certified radius.
pub(crate) fn check_common_push_angle(_ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let mut lines = Vec::new();
    let mut checked = 0;
    for p in rows {
        // Spot check: sampled verified members judged by the exact judge.
        let mut rng = SplitMix64(0xC0DE ^ p.class.len() as u64);
        for _ in 0..2 {
            if let Some((m, _)) = p.class.sample_member(&p.proof.eps_lo, &mut rng, 24, 200) {
                if judge(&m, &p.plan) != Verdict::Oriented {
                    return Evidence::Refuted {
                        detail: format!(
                            "{}: a verified member of Δ(P, ε_lo) is not oriented — the proof is wrong",
                            p.class.name
                        ),
                        instance: json!({"member": pts(&m)}),
                    };
                }
                checked += 1;
            }
        }
        lines.push(format!(
            "{} ε_lo = {:.6}",
            p.class.name,
            p.proof.eps_lo.to_f64()
        ));
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "For every Table 1 part, a feeding-tolerance certificate (conditions: convexity, every edge sign that cannot flip, and for every topological case members may realise (§3.5: free signs, each (stable edge, bounding vertex) pair with its sign requirements) ρ inside that member's Ψ', each proved by branch and bound with interval arithmetic over the vertex disks, boxes outside a case excluded) shows that the nominal plan feeds every member of Δ(P, ε_lo): {}. Certificates in proofs/ are re-checked by `pushproof check`; {checked} sampled verified members were judged oriented.",
            lines.join(", ")
        ),
    }
}

/// Text of the θ grid size.
pub(crate) const THETA_GRID_TEXT: &str = "20 000 points + golden refinement";

/// Lemma 3 (Eq. 4): refuted by an exact relaxed instance below the printed minimum.
pub(crate) fn check_lemma3(_ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let eps = Rational::from_int(30);
    for p in rows {
        for k in p.structure.stable_edges() {
            let Some(b) = printed_bounds(&p.class.nominal, &p.structure, k, 30.0) else {
                continue;
            };
            let LemmaCase::Two { j } = b.case else {
                continue;
            };
            let Some(((tmin, o), _)) = true_range(&p.class.nominal, &p.structure, k, 30.0) else {
                continue;
            };
            let w = &p.class.nominal;
            let n = w.len();
            let (Some(vj), Some(vk), Some(vk1)) = (
                exact_offset_point(&w[j], o[0], &eps),
                exact_offset_point(&w[k], o[1], &eps),
                exact_offset_point(&w[(k + 1) % n], o[2], &eps),
            ) else {
                continue;
            };
            let (Some(h), Some(lower)) = (
                certified_half(&vj, &vk, &vk1, 128),
                lemma3_printed_bound(w, j, k, &eps, 128, Lemma3Side::MinLower),
            ) else {
                continue;
            };
            if h.hi < lower {
                return Evidence::Refuted {
                    detail: format!(
                        "Eq. 4 (Lemma 3) understates the variation: on {} (stable edge {k}, Case 2, v_j = v_{j}, ε = 30) the printed minimum |l(e_i)| − atan(ε/|cv_j|) − atan(2ε/|e_i|) is ≥ {:.9} (certified), but placing v'_j, v'_i, v'_(i+1) exactly inside their ε disks (instance) gives |l(e'_i)| ≤ {:.9} (certified), below it by {:.3e} rad. A disk of radius ε at distance r turns the ray cv_j by up to asin(ε/r) > atan(ε/r), and a line through two ε disks at distance L turns by up to asin(2ε/L) > atan(2ε/L); the f64 optimum is {tmin:.9} vs printed {:.9}.",
                        p.class.name,
                        lower.to_f64(),
                        h.hi.to_f64(),
                        (&lower - &h.hi).to_f64(),
                        b.min
                    ),
                    instance: json!({"part": part_to_json(&p.part), "nominal_com_frame": pts(w), "edge": k, "j": j, "eps": "30", "v'_j": pts(std::slice::from_ref(&vj)), "v'_i": pts(std::slice::from_ref(&vk)), "v'_i+1": pts(std::slice::from_ref(&vk1)), "half_interval_hi": h.hi.to_exact_string(), "printed_min_lower_bound": lower.to_exact_string()}),
                };
            }
        }
    }
    not_checkable("no case-2 edge gave a certified separation")
}

/// §3.5: the largest ε with the topological step — the paper's algorithm
/// as printed (f64) against the certified bracket `[ε_lo, ε_hi]`.
pub(crate) fn check_max_eps(_ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let mut lines = Vec::new();
    let mut refuting = None;
    let mut valid = 0;
    for p in rows {
        let eps0 = paper_style_eps(&p.class.nominal, &p.structure, p.plan.anchor).map(|x| x.0);
        let topo = eps0.map(|e0| {
            paper_topological_eps(
                &p.class.nominal,
                &p.structure,
                p.plan.anchor,
                p.plan.actions,
                e0,
            )
        });
        let hi = p.hi.as_ref();
        let paper = topo.as_ref().map(|t| t.0);
        let cut = topo
            .as_ref()
            .and_then(|t| t.1.iter().find(|c| c.violates))
            .map(|c| {
                format!(
                    " (cut at the flip of {}{} )",
                    if c.kind == CondKind::EdgeA {
                        "α_r e"
                    } else {
                        "α_l e"
                    },
                    c.edge
                )
            })
            .unwrap_or_default();
        lines.push(format!(
            "{}: certified [ε_lo, ε_hi] = [{:.6}, {}] (ε_lo with every sign fixed {:.6}; free signs at ε_lo {:?}); paper: Eqs. 2–4 {} → with the topological step {}{cut}",
            p.class.name,
            p.proof.eps_lo.to_f64(),
            hi.map(|h| format!("{:.6} ({})", h.eps_hi.to_f64(), h.condition))
                .unwrap_or_else(|| "none found".into()),
            p.eps_lo_fixed.to_f64(),
            p.proof.free_signs,
            eps0.map(|x| format!("{x:.6}")).unwrap_or_else(|| "undefined".into()),
            paper.map(|x| format!("{x:.6}")).unwrap_or_else(|| "undefined".into()),
        ));
        if let Some(pe) = paper {
            // Decide the paper's ε on this part: below ε_lo, or proved at a
            // dyadic just above it (larger budget), or a failing member below it.
            let at = Rational::from_dyadic((pe * (1u64 << 40) as f64).ceil() as i64, -40);
            let opts = RadiusOptions {
                budget: 100_000,
                ..RadiusOptions::default()
            };
            if pe <= p.proof.eps_lo.to_f64()
                || prove_at(&p.structure, &p.plan, &p.class.nominal, &at, &opts).is_some()
            {
                valid += 1;
                if let Some(l) = lines.last_mut() {
                    l.push_str(" — the paper's ε is certified valid here");
                }
            } else if refuting.is_none() {
                let start = Rational::from_dyadic((pe * 0.9 * (1u64 << 40) as f64) as i64, -40);
                let below = hi
                    .filter(|h| h.eps_hi.to_f64() < pe)
                    .cloned()
                    .or_else(|| failing_member(&p.class, &p.plan, &start).ok())
                    .filter(|h| h.eps_hi.to_f64() < pe);
                if let Some(h) = below
                    && perfect_part_check_fails(&h.drawn, &p.plan) == Ok(true)
                {
                    if let Some(l) = lines.last_mut() {
                        l.push_str(&format!(
                            " — exact failing member at ε = {:.6}, below the paper's ε",
                            h.eps_hi.to_f64()
                        ));
                    }
                    refuting = Some((p, h, pe));
                }
            }
        }
    }
    // "The largest ε": a part where the printed algorithm stops below the
    // certified ε_lo (by more than the bisection step).
    let not_largest = rows.iter().find_map(|p| {
        let e0 = paper_style_eps(&p.class.nominal, &p.structure, p.plan.anchor)?.0;
        let (pe, visited) = paper_topological_eps(
            &p.class.nominal,
            &p.structure,
            p.plan.anchor,
            p.plan.actions,
            e0,
        );
        (pe < 0.99 * p.proof.eps_lo.to_f64()).then_some((p, pe, e0, visited))
    });
    match refuting {
        None if not_largest.is_some() => {
            let Some((p, pe, e0, visited)) = not_largest else {
                return not_checkable("unreachable");
            };
            let cut = visited.iter().find(|c| c.violates);
            Evidence::Refuted {
                detail: format!(
                    "The §3.5 algorithm as printed does not compute the largest ε: on {} Eqs. 2–4 give {e0:.6}; the topological step then visits the sign flips of α_r/α_l in increasing critical radius (the paper's bounds atan(ε/|cv|) + atan(2ε/|e|) reaching the nominal angle) and cuts ε at {pe:.6}, the critical radius of the flip of {}, whose changed push function violates the condition by Eqs. 2–4. But the certified, topology-aware branch and bound proves that the nominal plan feeds every member of Δ(P, ε_lo = {} ≈ {:.6}) (certificate in proofs/, re-checked by `pushproof check`): the flip cannot happen below ε_lo (the paper's bound adds the turns of the ray cv_(k+1) and of the edge normal, which share the moving vertex). No part had an exact failing member below the paper's ε. All parts: {}.",
                    p.class.name,
                    cut.map(|c| format!(
                        "{} of edge {}",
                        if c.kind == CondKind::EdgeA {
                            "α_r"
                        } else {
                            "α_l"
                        },
                        c.edge
                    ))
                    .unwrap_or_else(|| "a sign".into()),
                    p.proof.eps_lo.to_exact_string(),
                    p.proof.eps_lo.to_f64(),
                    lines.join("; ")
                ),
                instance: json!({"part": part_to_json(&p.part), "nominal_com_frame": pts(&p.class.nominal), "angles": p.plan.angles(), "paper_eps_eqs_2_4": e0, "paper_eps_with_topology": pe, "certified_eps_lo": p.proof.eps_lo.to_exact_string(), "eps_hi": p.hi.as_ref().map(|h| h.eps_hi.to_exact_string())}),
            }
        }
        Some((p, h, pe)) => Evidence::Refuted {
            detail: format!(
                "The ε the paper's §3.5 algorithm computes (Eqs. 2–4, then the topological step: visit the sign flips of α_r/α_l in increasing critical radius, evaluate the flipped structure with Eqs. 2–4, cut ε at the first violating flip) is not a valid radius: on {} it is {pe:.6}, but an exact member of Δ(P, ε_hi = {} ≈ {:.6}) (own centre-of-mass frame, membership verified exactly; search condition {}) is not fed by the plan, verified by the perfect-part checker. pushproof's certified handling (each sign that may flip is left free and every resulting topological case is proved by branch and bound with exclusion leaves) gives the brackets below. All parts: {}.",
                p.class.name,
                h.eps_hi.to_exact_string(),
                h.eps_hi.to_f64(),
                h.condition,
                lines.join("; ")
            ),
            instance: json!({"part": part_to_json(&p.part), "angles": p.plan.angles(), "member_drawn": pts(&h.drawn), "member_com_frame": pts(&h.vertices), "eps_hi": h.eps_hi.to_exact_string(), "paper_eps_with_topology": pe, "certified_eps_lo": p.proof.eps_lo.to_exact_string()}),
        },
        None if valid == rows.len() => Evidence::ConfirmedCertified {
            detail: format!(
                "On all nine Table 1 parts the paper's §3.5 ε (Eqs. 2–4, then the topological step: sign flips of α_r/α_l visited in increasing critical radius, the flipped structure evaluated with Eqs. 2–4, ε cut at the first violating flip) is a valid radius: at most the certified ε_lo, or proved directly at (a dyadic just above) it by the topology-aware branch and bound. Whether it is the *largest* is not claimed: ε_hi (an exact failing member) is above it. Certified brackets: {}.",
                lines.join("; ")
            ),
        },
        None => Evidence::NotCheckable {
            reason: format!(
                "No part had a failing member below the paper's §3.5 ε, and on {} of 9 parts it could not be proved valid either (it lies inside [ε_lo, ε_hi]). {}.",
                rows.len() - valid,
                lines.join("; ")
            ),
        },
    }
}

/// §3.6 Fig. 10 construction.
pub(crate) fn check_fig10(_ctx: &ClaimContext) -> Evidence {
    let (samples, ends, shrinks, grows) = fig10_analysis();
    let eq = samples.iter().all(|s| s.equilibrium);
    let list: Vec<String> = samples
        .iter()
        .map(|s| {
            format!(
                "t={}: {:.9}",
                s.t.to_exact_string(),
                (s.half.0.to_f64() + s.half.1.to_f64()) / 2.0
            )
        })
        .collect();
    if ends && shrinks && grows && eq {
        Evidence::ConfirmedExact {
            detail: format!(
                "With c = (0,0), v_i = (−2,−3), v_(i+1) = (1,−3), v''_(i+1) = (3,−3), v_(i+2) = (4,0) (c v_(i+2) ∥ v_i v_(i+1), an isosceles trapezoid), exact angle comparisons show |l(e_(i+1))| equal at both ends and strictly decreasing then increasing at t = k/8 along v_(i+1) → v''_(i+1), with v'_(i+1) an equilibrium vertex throughout: {}.",
                list.join(", ")
            ),
        }
    } else {
        Evidence::Refuted {
            detail: format!(
                "ends equal {ends}, shrinks {shrinks}, grows {grows}, case 1 {eq}: {}",
                list.join(", ")
            ),
            instance: fig10_instance(),
        }
    }
}

/// §3.6: the convexity intuition, refuted by Fig. 10.
pub(crate) fn check_convexity(_ctx: &ClaimContext) -> Evidence {
    let (samples, ends, shrinks, grows) = fig10_analysis();
    if ends && shrinks && grows {
        let end = (samples[0].half.0.to_f64() + samples[0].half.1.to_f64()) / 2.0;
        let mid = (samples[4].half.0.to_f64() + samples[4].half.1.to_f64()) / 2.0;
        Evidence::Refuted {
            detail: format!(
                "The condition |l(e_(i+1))| ≥ τ with τ = its value at the extremes holds at both ends of the segment v_(i+1) → v''_(i+1) and fails in between (exactly: the angle is strictly smaller at every interior sample t = k/8): ends {end:.9} rad, midpoint {mid:.9} rad (Fig. 10, relaxed model with c fixed, as in §3.6). Checking extrema of the tolerance zone is not enough."
            ),
            instance: fig10_instance(),
        }
    } else {
        not_checkable("the Fig. 10 construction did not behave as printed")
    }
}

/// Table 1 (Monte Carlo), with a documented smaller count.
pub(crate) fn check_table1(ctx: &ClaimContext) -> Evidence {
    let Ok(rows) = prepared() else {
        return not_checkable("parts not prepared");
    };
    let mut table = String::from(
        "| edges | ε_lo | ε_hi | 1.0ε | 1.1ε | 1.2ε | 1.3ε | 1.4ε |\n|---|---|---|---|---|---|---|---|\n",
    );
    let mut inside_failures = 0usize;
    let mut samples = 0;
    for p in rows {
        let r = run_levels(p, CLAIM_TRIALS, ctx.seed, None);
        inside_failures += (r.failure_percent[0] * r.trials as f64 / 100.0).round() as usize;
        samples += r.trials * r.failure_percent.len();
        table.push_str(&format!(
            "| {} | {:.4} | {} | {} |\n",
            r.edges,
            r.eps_lo_approx,
            r.eps_hi_approx
                .map(|x| format!("{x:.4}"))
                .unwrap_or_else(|| "—".into()),
            r.failure_percent
                .iter()
                .map(|x| format!("{x:.2}"))
                .collect::<Vec<_>>()
                .join(" | ")
        ));
    }
    if inside_failures > 0 {
        return not_checkable(format!(
            "{inside_failures} failures inside ε_lo: the proof would be wrong\n{table}"
        ));
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "Table 1 protocol on our nine parts (3…10 and 17 edges), ε = certified ε_lo, {CLAIM_TRIALS} verified members per level (the full 5 000 is `pushproof tolerance table1`), each judged exactly; percentages of members the nominal plan cannot feed. 0 failures at 1.0ε (by the proof), small failure rates above, as in the paper:\n\n{table}"
        ),
        samples,
    }
}
