//! A certified bound on one left half-interval over the vertex disks: the
//! universal statement "`φ > τ`" (or "`< τ`") for every placement of
//! `v'_j, v'_k, v'_{k+1}` in their ε disks around the nominal vertices, the
//! centre of mass fixed at the origin — the setting of Lemmas 1–3 of the
//! shape-tolerance paper's §3.5 (Eqs. 2–4). `φ` is the angle from the ray
//! `c→v'_j` to the normal of `e'_k`, which is `|l(e'_k)|` wherever `v'_j`
//! bounds the half-interval (the nominal case persists); that the case
//! persists over the disks is not part of the statement.
//!
//! It is the feeding branch and bound ([`super::feeding_radius`]) on two
//! conditions: `half-open e_k` (`w'_j × n'_k > 0`: the half-interval is in
//! `(0, π)`) and `half-rho e_k` at `ρ = τ` (`R(τ)w'_j × n'_k` positive for a
//! lower bound, negative for an upper one). The trees go into a
//! `half-interval-bound` certificate ([`certificate`]) that
//! `check::half_interval_bound` re-verifies with its own replay.

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::QPoint;

use super::feeding_push::PushStructure;
use super::feeding_radius::{CondKind, Condition, prove_condition};

/// Which side of the half-interval the bound is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundDirection {
    /// `|l(e'_k)| > τ` on every placement (a lower bound).
    AtLeast,
    /// `|l(e'_k)| < τ` on every placement (an upper bound).
    AtMost,
}

impl BoundDirection {
    /// The certificate's `bound.direction` (`"≥"` or `"≤"`).
    pub fn symbol(self) -> &'static str {
        match self {
            BoundDirection::AtLeast => "≥",
            BoundDirection::AtMost => "≤",
        }
    }
}

/// A proved bound on the left half-interval of one stable edge.
#[derive(Clone, Debug, PartialEq)]
pub struct HalfBoundProof {
    /// The stable edge `k`.
    pub edge: usize,
    /// The vertex `j` bounding its left half-interval.
    pub vertex: usize,
    /// The disks' vertices `j, k, k + 1` (distinct, in box order).
    pub disks: Vec<usize>,
    /// The disk radius.
    pub eps: Rational,
    /// The bound τ (a dyadic, exact in `f64`).
    pub bound: Rational,
    /// Lower or upper bound.
    pub direction: BoundDirection,
    /// Subdivision tree of `half-open e_k`.
    pub open_tree: String,
    /// Subdivision tree of `half-rho e_k` at `ρ = τ`.
    pub rho_tree: String,
}

/// The two conditions (`half-open e_k`, `half-rho e_k`) of a bound on the
/// left half-interval of stable edge `k`; `None` if `k` is not stable.
pub fn half_bound_conditions(
    s: &PushStructure,
    k: usize,
    direction: BoundDirection,
) -> Option<(Condition, Condition)> {
    let n = s.a.len();
    let j = (*s.left_vertex.get(k)?)?;
    let mut vars = Vec::new();
    for v in [j, k, (k + 1) % n] {
        if !vars.contains(&v) {
            vars.push(v);
        }
    }
    let open = Condition {
        kind: CondKind::HalfOpen,
        at: k,
        j,
        need: Sign::Positive,
        vars: vars.clone(),
        excl: Vec::new(),
    };
    let need = match direction {
        BoundDirection::AtLeast => Sign::Positive,
        BoundDirection::AtMost => Sign::Negative,
    };
    let rho = Condition {
        kind: CondKind::HalfRho,
        at: k,
        j,
        need,
        vars,
        excl: Vec::new(),
    };
    Some((open, rho))
}

/// Prove `|l(e'_k)| > τ` ([`BoundDirection::AtLeast`]) or `< τ` on the
/// product of the ε disks of `v_j, v_k, v_{k+1}` (`nominal` in its
/// centre-of-mass frame), with `budget` split nodes per condition. `None`
/// when `k` is not stable, τ is not an exact `f64` in `(0, 3)`, or the
/// branch and bound does not close within the budget.
pub fn prove_half_bound(
    nominal: &[QPoint],
    s: &PushStructure,
    k: usize,
    eps: &Rational,
    bound: &Rational,
    direction: BoundDirection,
    budget: usize,
) -> Option<HalfBoundProof> {
    bound.to_f64_exact()?;
    if bound.sign() != Sign::Positive || *bound >= Rational::from_int(3) {
        return None;
    }
    let (open, rho) = half_bound_conditions(s, k, direction)?;
    let open_tree = prove_condition(&open, nominal, eps, bound, budget)?;
    let rho_tree = prove_condition(&rho, nominal, eps, bound, budget)?;
    Some(HalfBoundProof {
        edge: k,
        vertex: open.j,
        disks: open.vars.clone(),
        eps: eps.clone(),
        bound: bound.clone(),
        direction,
        open_tree,
        rho_tree,
    })
}

/// The `half-interval-bound` certificate of a proof: `claim` names what it
/// supports (a label), `part_json` is the part, `context` is free text for
/// people (not read by the checker).
pub fn certificate(claim: &str, part_json: Value, p: &HalfBoundProof, context: Value) -> Value {
    json!({
        "format": crate::io::certificate_file::CERTIFICATE_FORMAT,
        "version": 1,
        "kind": "half-interval-bound",
        "claim": claim,
        "part": part_json,
        "half_interval": {
            "edge": p.edge,
            "vertex": p.vertex,
            "case": if p.vertex == p.edge { 1 } else { 2 },
        },
        "disks": {"vertices": p.disks, "eps": p.eps.to_exact_string()},
        "bound": {
            "value": p.bound.to_exact_string(),
            "value_f64": p.bound.to_f64(),
            "direction": p.direction.symbol(),
        },
        "trees": [
            {"id": format!("half-open e{}", p.edge), "tree": p.open_tree},
            {"id": format!("half-rho e{}", p.edge), "tree": p.rho_tree},
        ],
        "context": context,
    })
}
