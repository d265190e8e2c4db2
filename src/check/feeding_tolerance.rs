//! Trusted checker of `feeding-tolerance` certificates: "the left
//! Chen–Ierardi plan with basic rotation ρ orients every member of
//! Δ(P, ε)" (shape-tolerance paper, §3.1 and §3.3–§3.5).
//!
//! The checker re-derives everything from the part itself with its own
//! code: the centre-of-mass frame, the exact signs `a_k = sign(w_k·d_k)` and
//! `b_k = sign(w_{k+1}·d_k)` that fix the push structure (stable edges
//! `a_k < 0 < b_k`, equilibrium vertices `b_{k−1} > 0 > a_k`, the vertex
//! `v_j` bounding each left half-interval), and the list of conditions that
//! imply the claim (convexity at every vertex, every sign unchanged, every
//! left half-interval in `(0, π)`, `|l(e'_1)| > ρ` and `|l(e'_k)| < ρ` for
//! the other stable edges). For each condition it replays the certificate's
//! subdivision tree over the product of the condition's vertex disks in
//! offset coordinates `w + ε·(s, t)`: a leaf `X` must have a box missing the
//! unit disk (decided exactly on the dyadic box), a leaf `P` must have the
//! condition's sign decided by outward-rounded interval arithmetic, a digit
//! halves that coordinate. A tree that is malformed, ends early or has
//! trailing tokens is rejected. Conditions in the proof are relaxed (the
//! vertices range independently, origin fixed), so the claim covers every
//! member, whose own centre of mass is the origin.
//!
//! **Topological changes (§3.5).** An edge-sign condition (`edge-a e_k`,
//! `edge-b e_k`) without a tree is *free*: members may have either sign.
//! The checker then enumerates, with its own walk, every (stable edge `k`,
//! bounding vertex `j`) a member may realise — `k` with both signs allowing
//! `A_k < 0 < B_k`, `j` the first vertex clockwise from `k` with
//! `B_{j−1} > 0` (`A_j < 0` is implied since `B − A = |d|² > 0`) — with the
//! closed requirements on free signs defining the case, and requires the
//! `half-open` and `half-rho` trees of every case (id `half-rho e5 v3 if
//! b3- b2+`; the requirement-free nominal case keeps the plain id). A leaf
//! `E` must have some requirement certified violated (strict opposite
//! sign) on its box. A case with `j = k` and `A_k` free has no `half-open`
//! condition: when `A_k < 0` the interior centre of mass projects beyond
//! `w_k`, so `|l(e'_k)| = α_{r_k} ∈ (0, π/2)`. Signs implied by a fixed
//! partner (`A_k < B_k`) are not free. The anchor's signs must not be free, and the number of
//! possibly stable edges must not exceed the actions. A walk all the way
//! round is impossible for a real convex polygon (its radius function has a
//! maximum) and is not enumerated; members with a free sign exactly zero
//! (semi-stable contact, measure zero) are covered only as limits.
//!
//! Split tokens: coordinate `d` is the digit `d` (`d < 10`) or the letter
//! `a + (d − 10)`; coordinates `2i`, `2i + 1` are `s`, `t` of vertex `i` of
//! the condition's variable list (case conditions list `j, k, k+1`, then
//! both ends of each requirement's edge, first occurrences only).
//!
//! With the structure unchanged and ρ strictly inside every member's
//! pushing-angle set, the basic action fixes the rest of `e_1` and moves
//! every other rest to an earlier step without passing `e_1`'s step, so
//! `m` actions (`m` stable edges) orient the part: the checker requires the
//! plan to have at least `m` actions, its angles `β_t = −t·ρ`.

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::{Part, QPoint};
use crate::io::parse_part_json;

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::half_rho_replay::{
    Cond, Kind, Req, TreeSetting, distinct, edge_signs, replay_trees, strictly_convex,
};
pub use super::half_rho_replay::{MAX_TREE_DEPTH, MAX_TREE_TOKENS};

const KIND: &str = "feeding-tolerance";

fn malformed(reason: String) -> DocumentError {
    DocumentError::Malformed {
        kind: KIND.into(),
        reason,
    }
}

fn req_id(r: &Req) -> String {
    let tag = if r.0 == Kind::EdgeA { "a" } else { "b" };
    let sg = if r.2 == Sign::Positive { "+" } else { "-" };
    format!("{tag}{}{sg}", r.1)
}

/// Check a `feeding-tolerance` certificate.
pub fn check_feeding_tolerance(v: &Value) -> Result<DocumentReport, DocumentError> {
    let text = serde_json::to_string(&v["part"]).map_err(|e| malformed(e.to_string()))?;
    let part: Part = parse_part_json(&text, "certificate field `part`")
        .map_err(|e| malformed(format!("field `part`: {e}")))?;
    let claim = &v["claim"];
    let rat = |key: &str| -> Result<Rational, DocumentError> {
        claim[key]
            .as_str()
            .and_then(|s| Rational::parse(s).ok())
            .ok_or_else(|| {
                malformed(format!(
                    "field `claim.{key}`: expected an exact number string"
                ))
            })
    };
    let int = |key: &str| -> Result<usize, DocumentError> {
        claim[key].as_u64().map(|x| x as usize).ok_or_else(|| {
            malformed(format!(
                "field `claim.{key}`: expected a nonnegative integer"
            ))
        })
    };
    let (eps, rho) = (rat("eps")?, rat("rho")?);
    let (anchor, actions) = (int("anchor_edge")?, int("actions")?);
    let trees = v["conditions"]
        .as_array()
        .ok_or_else(|| malformed("field `conditions`: expected an array".into()))?;
    let mut viol = Vec::new();
    let mut bad = |location: &str, reason: String| {
        viol.push(DocumentViolation {
            location: location.into(),
            severity: Severity::Invalid,
            reason,
        })
    };
    let w: Vec<QPoint> = part.hull.iter().map(|p| p - &part.com).collect();
    let n = w.len();
    if part.hull.len() != part.region.outline.len()
        || !part.region.holes.is_empty()
        || !strictly_convex(&w)
    {
        bad("part", "the part is not a strictly convex polygon".into());
        return Ok(report(viol, json!({})));
    }
    if eps.sign() != Sign::Positive {
        bad("claim.eps", "ε must be positive".into());
    }
    let rho_f = rho.to_f64_exact();
    if rho.sign() != Sign::Positive || rho >= Rational::from_int(3) || rho_f.is_none() {
        bad("claim.rho", "ρ must be an exact f64 value in (0, 3)".into());
    }
    let (a, b) = edge_signs(&w);
    if let Some(k) = (0..n).find(|&k| a[k] == Sign::Zero || b[k] == Sign::Zero) {
        bad(
            &format!("edge {k}"),
            "semi-stable (degenerate) push structure".into(),
        );
        return Ok(report(viol, json!({})));
    }
    let stable: Vec<usize> = (0..n)
        .filter(|&k| a[k] == Sign::Negative && b[k] == Sign::Positive)
        .collect();
    if !stable.contains(&anchor) {
        bad(
            "claim.anchor_edge",
            format!("edge {anchor} is not a stable edge of the part"),
        );
    }
    if actions < stable.len() {
        bad(
            "claim.actions",
            format!(
                "{actions} actions cannot orient {} stable edges",
                stable.len()
            ),
        );
    }
    if let Some(angles) = claim["angles"].as_array() {
        if angles.len() != actions {
            bad(
                "claim.angles",
                format!("{} angles for {actions} actions", angles.len()),
            );
        }
        for (t, x) in angles.iter().enumerate() {
            let exact = x.as_str().and_then(|t| Rational::parse(t).ok());
            if exact != Some(-(&rho * &Rational::from_int(t as i64))) {
                bad(
                    &format!("claim.angles[{t}]"),
                    "expected exactly −t·ρ".into(),
                );
            }
        }
    }
    let has_tree = |id: &str| trees.iter().any(|t| t["id"].as_str() == Some(id));
    let mut conds = Vec::new();
    for k in 0..n {
        let (p, q) = ((k + n - 1) % n, (k + 1) % n);
        conds.push(Cond {
            id: format!("convex v{k}"),
            kind: Kind::Convex,
            at: k,
            j: k,
            need: Sign::Positive,
            vars: distinct(&[p, k, q]),
            excl: Vec::new(),
        });
    }
    // Sign conditions with a tree are fixed (and checked); without, free.
    let (mut free_a, mut free_b) = (vec![false; n], vec![false; n]);
    for k in 0..n {
        let q = (k + 1) % n;
        for (kind, tag, need) in [(Kind::EdgeA, "a", a[k]), (Kind::EdgeB, "b", b[k])] {
            let id = format!("edge-{tag} e{k}");
            if has_tree(&id) {
                conds.push(Cond {
                    id,
                    kind,
                    at: k,
                    j: k,
                    need,
                    vars: vec![k, q],
                    excl: Vec::new(),
                });
            } else if kind == Kind::EdgeA {
                free_a[k] = true;
            } else {
                free_b[k] = true;
            }
        }
    }
    let free_names: Vec<String> = (0..n)
        .flat_map(|k| {
            [(free_a[k], "a"), (free_b[k], "b")]
                .into_iter()
                .filter(|x| x.0)
                .map(move |x| format!("{}{k}", x.1))
        })
        .collect();
    if anchor < n && (free_a[anchor] || free_b[anchor]) {
        bad(
            &format!("condition edge-a/edge-b e{anchor}"),
            "the anchor edge's signs must be proved fixed (no tree given)".into(),
        );
    }
    // Signs implied by a fixed partner (B_k − A_k = |d_k|² > 0) are not free.
    let (free_a, free_b): (Vec<bool>, Vec<bool>) = (
        (0..n)
            .map(|k| free_a[k] && (free_b[k] || b[k] != Sign::Negative))
            .collect(),
        (0..n)
            .map(|k| free_b[k] && (free_a[k] || a[k] != Sign::Positive))
            .collect(),
    );
    let maybe_stable: Vec<usize> = (0..n)
        .filter(|&k| (free_a[k] || a[k] == Sign::Negative) && (free_b[k] || b[k] == Sign::Positive))
        .collect();
    if maybe_stable.len() > actions {
        bad(
            "claim.actions",
            format!(
                "{} edges may be stable with the free signs {free_names:?}, more than the {actions} actions",
                maybe_stable.len()
            ),
        );
    }
    for &k in &maybe_stable {
        let mut req: Vec<(Kind, usize, Sign)> = Vec::new();
        if free_a[k] {
            req.push((Kind::EdgeA, k, Sign::Negative));
        }
        if free_b[k] {
            req.push((Kind::EdgeB, k, Sign::Positive));
        }
        // Walk clockwise from v_k: the first vertex v with B_{v−1} > 0 bounds l(e_k).
        let mut found: Vec<(usize, Vec<Req>)> = Vec::new();
        let mut v = k;
        for _ in 0..n {
            let e = (v + n - 1) % n;
            if e == k {
                break;
            }
            if free_b[e] {
                let mut with = req.clone();
                with.push((Kind::EdgeB, e, Sign::Positive));
                found.push((v, with));
                req.push((Kind::EdgeB, e, Sign::Negative));
            } else if b[e] == Sign::Positive {
                found.push((v, req.clone()));
                break;
            }
            v = e;
        }
        for (j, excl) in found {
            let mut vs = vec![j, k, (k + 1) % n];
            for r in &excl {
                vs.push(r.1);
                vs.push((r.1 + 1) % n);
            }
            let vars = distinct(&vs);
            let suffix = if excl.is_empty() {
                String::new()
            } else {
                let r: Vec<String> = excl.iter().map(req_id).collect();
                format!(" v{j} if {}", r.join(" "))
            };
            for (kind, name) in [(Kind::HalfOpen, "half-open"), (Kind::HalfRho, "half-rho")] {
                // Case 1 with A_k free: |l| = α_r ∈ (0, π/2) whenever A_k < 0
                // (the interior centre of mass projects beyond w_k).
                if kind == Kind::HalfOpen && j == k && free_a[k] {
                    continue;
                }
                let need = if kind == Kind::HalfRho && k != anchor {
                    Sign::Negative
                } else {
                    Sign::Positive
                };
                conds.push(Cond {
                    id: format!("{name} e{k}{suffix}"),
                    kind,
                    at: k,
                    j,
                    need,
                    vars: vars.clone(),
                    excl: excl.clone(),
                });
            }
        }
    }
    let done = replay_trees(
        &conds,
        trees,
        &TreeSetting {
            w: &w,
            eps: &eps,
            angle: rho_f,
            angle_name: "ρ",
            replay: true,
        },
        &|id| format!("condition {id}"),
        &|_, id| {
            (
                format!("condition {id}"),
                "not a condition of this part and plan".into(),
            )
        },
    );
    for (l, reason) in done.violations {
        bad(&l, reason);
    }
    let tokens_total = done.tokens;
    let details = json!({
        "eps": eps.to_exact_string(),
        "rho": rho.to_exact_string(),
        "anchor_edge": anchor,
        "actions": actions,
        "stable_edges": stable,
        "conditions": conds.len(),
        "tree_tokens": tokens_total,
        "free_signs": free_names,
    });
    let mut rep = report(viol, details);
    if rep.is_valid() {
        rep.summary.push(format!(
            "every member of Δ(P, ε = {} ≈ {:.6e}) is fed onto edge {anchor} by the {actions}-action left plan with ρ = {} ≈ {:.9} rad ({} conditions, {} tree tokens)",
            eps.to_exact_string(), eps.to_f64(), rho.to_exact_string(), rho.to_f64(), conds.len(), tokens_total
        ));
        if !free_names.is_empty() {
            rep.summary.push(format!(
                "topological changes allowed (free edge signs {free_names:?}): every case proved; members with a free sign exactly zero (semi-stable, measure zero) are covered as limits"
            ));
        }
    }
    Ok(rep)
}

fn report(violations: Vec<DocumentViolation>, details: Value) -> DocumentReport {
    DocumentReport::new(KIND, violations, Vec::new(), details)
}
