//! The certified tolerance radius for feeding: a proof that the nominal left
//! Chen–Ierardi plan orients **every** member of Δ(P, ε_lo).
//!
//! The frame of a member is its own centre of mass, so every condition the
//! plan needs involves only a handful of vertex disks (two or three), with
//! the origin fixed. Relaxing the centre-of-mass constraint (letting the
//! vertices range independently over their disks with the origin fixed)
//! only enlarges the set, so a proof over the product of disks covers
//! Δ(P, ε_lo). The conditions (`feeding_push` explains the signs):
//!
//! * `convex v_k`: `(w_k − w_{k−1}) × (w_{k+1} − w_k) > 0` (hull topology);
//! * `edge-a e_k`, `edge-b e_k`: the signs of `w_k·d_k` and `w_{k+1}·d_k`
//!   stay those of `P` — so the stable edges, equilibrium vertices and the
//!   vertex `v_j` bounding each left half-interval are those of `P`: no
//!   topological change of the push function (§3.4);
//! * `half-open e_k` (each stable edge): `w_j × n_k > 0`, so `|l(e'_k)| ∈ (0, π)`;
//! * `half-rho e_k`: `R(ρ)w_j × n_k > 0` for `e_1` (`|l(e'_1)| > ρ`) and
//!   `< 0` for every other stable edge (`|l(e'_k)| < ρ`): ρ lies in every
//!   member's pushing-angle set Ψ' (§3.4's two conditions).
//!
//! Together they give the Chen–Ierardi argument on every member: the rest
//! of `e_1` is fixed by the basic action, every other rest moves to an
//! earlier step without passing `e_1`'s step, so `m` actions (the plan has
//! `m + 1`) leave only `e_1`.
//!
//! Each condition is proved by branch and bound over the boxes of its
//! vertex disks, in offset coordinates `p = w + ε·(s, t)`, `(s, t) ∈ [−1, 1]²`:
//! a box missing the unit disk is pruned (exact), otherwise the condition's
//! polynomial is enclosed with outward-rounded intervals (`exact::Interval`,
//! `cos ρ`, `sin ρ` from `enclosure::sin_cos_interval`); if the sign is not
//! decided, the widest coordinate is halved. The subdivision tree is written
//! in preorder (`P` proved, `X` pruned, a digit = split that coordinate) and
//! re-verified by `check::feeding_tolerance`.

use rayon::prelude::*;
use serde_json::{Value, json};

use crate::exact::enclosure::sin_cos_interval;
use crate::exact::{Interval, Rational, Sign};
use crate::geom::QPoint;

use super::feeding_class::FeedingClass;
use super::feeding_error::FeedingError;
use super::feeding_push::{LeftPlan, PushStructure};

/// What a condition says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CondKind {
    /// Strict convexity at a vertex.
    Convex,
    /// Sign of `w_k·d_k`.
    EdgeA,
    /// Sign of `w_{k+1}·d_k`.
    EdgeB,
    /// `w_j × n_k > 0`.
    HalfOpen,
    /// Sign of `R(ρ)w_j × n_k`.
    HalfRho,
}

/// One condition of the proof.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Condition {
    /// Kind.
    pub kind: CondKind,
    /// Vertex (for [`CondKind::Convex`]) or edge index.
    pub at: usize,
    /// The vertex `j` of a half-interval condition.
    pub j: usize,
    /// The sign the expression must have on the whole product of disks.
    pub need: Sign,
    /// The vertices it involves (distinct, in the order the boxes are listed).
    pub vars: Vec<usize>,
}

impl Condition {
    /// Stable identifier (`"convex v3"`, `"half-rho e2"`, …).
    pub fn id(&self) -> String {
        match self.kind {
            CondKind::Convex => format!("convex v{}", self.at),
            CondKind::EdgeA => format!("edge-a e{}", self.at),
            CondKind::EdgeB => format!("edge-b e{}", self.at),
            CondKind::HalfOpen => format!("half-open e{}", self.at),
            CondKind::HalfRho => format!("half-rho e{}", self.at),
        }
    }
}

fn distinct(v: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    for &x in v {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

/// Every condition of the proof for `plan` on the class.
pub fn conditions(s: &PushStructure, plan: &LeftPlan) -> Vec<Condition> {
    let n = s.a.len();
    let mut out = Vec::new();
    for k in 0..n {
        let (p, q) = ((k + n - 1) % n, (k + 1) % n);
        out.push(Condition {
            kind: CondKind::Convex,
            at: k,
            j: k,
            need: Sign::Positive,
            vars: distinct(&[p, k, q]),
        });
    }
    for k in 0..n {
        let q = (k + 1) % n;
        out.push(Condition {
            kind: CondKind::EdgeA,
            at: k,
            j: k,
            need: s.a[k],
            vars: vec![k, q],
        });
        out.push(Condition {
            kind: CondKind::EdgeB,
            at: k,
            j: k,
            need: s.b[k],
            vars: vec![k, q],
        });
    }
    for k in s.stable_edges() {
        let Some(j) = s.left_vertex[k] else { continue };
        let vars = distinct(&[j, k, (k + 1) % n]);
        out.push(Condition {
            kind: CondKind::HalfOpen,
            at: k,
            j,
            need: Sign::Positive,
            vars: vars.clone(),
        });
        out.push(Condition {
            kind: CondKind::HalfRho,
            at: k,
            j,
            need: if k == plan.anchor {
                Sign::Positive
            } else {
                Sign::Negative
            },
            vars,
        });
    }
    out
}

/// A box in offset coordinates: per variable `[s_lo, s_hi, t_lo, t_hi]`
/// (dyadic f64 values, exact).
pub type OffsetBox = Vec<[f64; 4]>;

type IvPoint = (Interval, Interval);

fn iv(lo: f64, hi: f64) -> Interval {
    Interval::new_unchecked(lo, hi)
}

/// The interval enclosure of a condition's expression over a box.
pub fn enclose(
    c: &Condition,
    w: &[IvPoint],
    eps: Interval,
    sc: (Interval, Interval),
    bx: &OffsetBox,
) -> Interval {
    let n = w.len();
    let pos = |v: usize| -> IvPoint {
        let slot = c.vars.iter().position(|&x| x == v).unwrap_or(0);
        let b = bx[slot];
        (w[v].0 + eps * iv(b[0], b[1]), w[v].1 + eps * iv(b[2], b[3]))
    };
    let sub = |a: IvPoint, b: IvPoint| (a.0 - b.0, a.1 - b.1);
    let cross = |a: IvPoint, b: IvPoint| a.0 * b.1 - a.1 * b.0;
    let dot = |a: IvPoint, b: IvPoint| a.0 * b.0 + a.1 * b.1;
    let k = c.at;
    match c.kind {
        CondKind::Convex => {
            let (p, q) = (pos((k + n - 1) % n), pos((k + 1) % n));
            let m = pos(k);
            cross(sub(m, p), sub(q, m))
        }
        CondKind::EdgeA | CondKind::EdgeB => {
            let (a, b) = (pos(k), pos((k + 1) % n));
            let d = sub(b, a);
            dot(if c.kind == CondKind::EdgeA { a } else { b }, d)
        }
        CondKind::HalfOpen | CondKind::HalfRho => {
            let d = sub(pos((k + 1) % n), pos(k));
            let nk = (d.1, -d.0);
            let u = pos(c.j);
            let u = if c.kind == CondKind::HalfRho {
                let (s, co) = sc;
                (co * u.0 - s * u.1, s * u.0 + co * u.1)
            } else {
                u
            };
            cross(u, nk)
        }
    }
}

/// `true` iff some variable's box misses the closed unit disk (sound: the
/// minimum of `s² + t²` over the box is enclosed and its lower end is > 1).
pub fn misses_disk(bx: &OffsetBox) -> bool {
    bx.iter().any(|b| {
        let m = |lo: f64, hi: f64| {
            if lo > 0.0 {
                lo
            } else if hi < 0.0 {
                -hi
            } else {
                0.0
            }
        };
        let (a, b2) = (
            Interval::point(m(b[0], b[1])),
            Interval::point(m(b[2], b[3])),
        );
        (a.square() + b2.square()).lo > 1.0
    })
}

/// Deepest subdivision the prover tries.
pub const MAX_DEPTH: usize = 60;

struct Prover<'a> {
    c: &'a Condition,
    w: &'a [IvPoint],
    eps: Interval,
    sc: (Interval, Interval),
    budget: usize,
    tree: String,
}

impl Prover<'_> {
    fn prove(&mut self, bx: &mut OffsetBox, depth: usize) -> bool {
        if misses_disk(bx) {
            self.tree.push('X');
            return true;
        }
        if enclose(self.c, self.w, self.eps, self.sc, bx).sign() == Some(self.c.need) {
            self.tree.push('P');
            return true;
        }
        if depth >= MAX_DEPTH || self.budget == 0 {
            return false;
        }
        self.budget -= 1;
        let mut best = (0usize, -1.0);
        for (slot, b) in bx.iter().enumerate() {
            for (half, (lo, hi)) in [(b[0], b[1]), (b[2], b[3])].into_iter().enumerate() {
                if hi - lo > best.1 {
                    best = (2 * slot + half, hi - lo);
                }
            }
        }
        let (slot, half) = (best.0 / 2, best.0 % 2);
        self.tree.push(char::from(b'0' + best.0 as u8));
        let (lo, hi) = (bx[slot][2 * half], bx[slot][2 * half + 1]);
        let mid = (lo + hi) / 2.0;
        bx[slot][2 * half + 1] = mid;
        let ok = self.prove(bx, depth + 1);
        bx[slot][2 * half + 1] = hi;
        if !ok {
            return false;
        }
        bx[slot][2 * half] = mid;
        let ok = self.prove(bx, depth + 1);
        bx[slot][2 * half] = lo;
        ok
    }
}

/// Prove one condition at radius `eps`: the subdivision tree, or `None`
/// when the budget (split nodes) runs out.
pub fn prove_condition(
    c: &Condition,
    nominal: &[QPoint],
    eps: &Rational,
    rho: &Rational,
    budget: usize,
) -> Option<String> {
    let w: Vec<IvPoint> = nominal
        .iter()
        .map(|p| (p.x.enclosure(), p.y.enclosure()))
        .collect();
    let sc = sin_cos_interval(rho.to_f64())?;
    let mut p = Prover {
        c,
        w: &w,
        eps: eps.enclosure(),
        sc,
        budget,
        tree: String::new(),
    };
    let mut bx: OffsetBox = vec![[-1.0, 1.0, -1.0, 1.0]; c.vars.len()];
    p.prove(&mut bx, 0).then_some(p.tree)
}

/// A proof that `plan` orients every member of Δ(P, ε_lo).
#[derive(Clone, Debug, PartialEq)]
pub struct RadiusProof {
    /// The certified radius.
    pub eps_lo: Rational,
    /// `(condition id, subdivision tree)` for every condition.
    pub trees: Vec<(String, String)>,
}

impl RadiusProof {
    /// Total number of tree nodes.
    pub fn nodes(&self) -> usize {
        self.trees.iter().map(|t| t.1.len()).sum()
    }
}

/// Options of the radius search.
#[derive(Clone, Debug)]
pub struct RadiusOptions {
    /// Split nodes allowed per condition and radius.
    pub budget: usize,
    /// Bisection steps after the doubling phase.
    pub bisections: usize,
}

impl Default for RadiusOptions {
    fn default() -> Self {
        RadiusOptions {
            budget: 20_000,
            bisections: 10,
        }
    }
}

/// Prove every condition at `eps` (in parallel); `None` if one fails.
pub fn prove_all(
    conds: &[Condition],
    nominal: &[QPoint],
    eps: &Rational,
    rho: &Rational,
    budget: usize,
) -> Option<Vec<(String, String)>> {
    conds
        .par_iter()
        .map(|c| prove_condition(c, nominal, eps, rho, budget).map(|t| (c.id(), t)))
        .collect()
}

/// The largest radius (on a dyadic grid) the branch and bound proves:
/// doubling from `2^-16 · min |v_i|`, then bisection.
pub fn certified_radius(
    class: &FeedingClass,
    plan: &LeftPlan,
    opts: &RadiusOptions,
) -> Result<RadiusProof, FeedingError> {
    let s = PushStructure::of(&class.nominal)?;
    let mut conds = conditions(&s, plan);
    // Tight conditions first, so failing radii fail fast.
    conds.sort_by_key(|c| c.kind != CondKind::HalfRho);
    let scale = class
        .nominal
        .iter()
        .map(|p| p.norm2().to_f64().sqrt())
        .fold(f64::INFINITY, f64::min);
    let grid = |x: f64| Rational::from_dyadic((x * (1u64 << 40) as f64).floor() as i64, -40);
    let mut good: Option<(Rational, Vec<(String, String)>)> = None;
    let mut bad: Option<f64> = None;
    let mut e = scale / 65536.0;
    for _ in 0..40 {
        let er = grid(e);
        match prove_all(&conds, &class.nominal, &er, &plan.rho, opts.budget) {
            Some(t) => {
                good = Some((er, t));
                e *= 2.0;
            }
            None => {
                bad = Some(e);
                break;
            }
        }
    }
    let (mut lo_r, mut trees) = good.ok_or(FeedingError::NotCertified {
        reason: format!(
            "no radius ≥ {:.3e} could be proved; the plan's conditions are (nearly) tight on the nominal part",
            scale / 65536.0
        ),
    })?;
    if let Some(mut hi) = bad {
        let mut lo = lo_r.to_f64();
        for _ in 0..opts.bisections {
            let mid = (lo + hi) / 2.0;
            let er = grid(mid);
            match prove_all(&conds, &class.nominal, &er, &plan.rho, opts.budget) {
                Some(t) => {
                    lo = mid;
                    lo_r = er;
                    trees = t;
                }
                None => hi = mid,
            }
        }
    }
    let order: Vec<String> = conditions(&s, plan).iter().map(|c| c.id()).collect();
    trees.sort_by_key(|(id, _)| order.iter().position(|x| x == id));
    Ok(RadiusProof {
        eps_lo: lo_r,
        trees,
    })
}

/// The `feeding-tolerance` certificate of a proof.
pub fn certificate(part_json: Value, plan: &LeftPlan, proof: &RadiusProof) -> Value {
    json!({
        "format": crate::io::certificate_file::CERTIFICATE_FORMAT,
        "version": 1,
        "kind": "feeding-tolerance",
        "part": part_json,
        "claim": {
            "eps": proof.eps_lo.to_exact_string(),
            "eps_approx": proof.eps_lo.to_f64(),
            "rho": plan.rho.to_exact_string(),
            "rho_approx": plan.rho.to_f64(),
            "anchor_edge": plan.anchor,
            "actions": plan.actions,
            "angles": plan
                .angles()
                .iter()
                .filter_map(|a| Rational::from_f64(*a).map(|r| r.to_exact_string()))
                .collect::<Vec<_>>(),
            "angles_approx": plan.angles(),
        },
        "conditions": proof.trees.iter().map(|(id, t)| json!({"id": id, "tree": t})).collect::<Vec<_>>(),
    })
}
