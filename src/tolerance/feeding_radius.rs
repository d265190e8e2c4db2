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
//! **Topological changes (§3.5).** With [`RadiusOptions::topology`] (the
//! default), an edge sign whose proof fails at ε is not fatal: it becomes
//! *free*, and every (stable edge, bounding vertex) pair a member may then
//! realise is a case (`feeding_topology::cases`) whose `half-open` and
//! `half-rho` conditions are proved on the configurations satisfying the
//! case's requirements — a box may also be closed by *exclusion* (`E`: some
//! requirement certified violated on it). The anchor's two signs must stay
//! fixed and the possibly stable edges may not outnumber the actions. A
//! case condition's id lists its bounding vertex and requirements,
//! `half-rho e5 v3 if b3- b2+`; the nominal case with no requirement keeps
//! the plain id.
//!
//! Each condition is proved by branch and bound over the boxes of its
//! vertex disks, in offset coordinates `p = w + ε·(s, t)`, `(s, t) ∈ [−1, 1]²`:
//! a box missing the unit disk is pruned (exact), otherwise the condition's
//! polynomial is enclosed with outward-rounded intervals (`exact::Interval`,
//! `cos ρ`, `sin ρ` from `enclosure::sin_cos_interval`); if the sign is not
//! decided, the widest coordinate is halved. The subdivision tree is written
//! in preorder (`P` proved, `X` pruned, `E` excluded, a split of coordinate
//! `d` written as the digit `d` for `d < 10` and the letter `a + (d − 10)`
//! above; coordinates `2i`, `2i + 1` are `s`, `t` of the `i`-th listed
//! vertex) and re-verified by `check::feeding_tolerance`.

use rayon::prelude::*;
use serde_json::{Value, json};

use crate::exact::enclosure::sin_cos_interval;
use crate::exact::{Interval, Rational, Sign};
use crate::geom::QPoint;

use super::feeding_class::FeedingClass;
use super::feeding_error::FeedingError;
use super::feeding_push::{LeftPlan, PushStructure};
use super::feeding_topology::{FreeSigns, Requirement, cases, possibly_stable};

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
    /// Requirements of its topological case (empty: every member).
    pub excl: Vec<Requirement>,
}

impl Condition {
    /// Stable identifier (`"convex v3"`, `"half-rho e2"`, …).
    pub fn id(&self) -> String {
        let base = self.base_id();
        if self.excl.is_empty() {
            return base;
        }
        let reqs: Vec<String> = self.excl.iter().map(Requirement::id).collect();
        format!("{base} v{} if {}", self.j, reqs.join(" "))
    }

    fn base_id(&self) -> String {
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

/// Every condition of the proof for `plan` on the class, with no
/// topological change allowed (every edge sign fixed).
pub fn conditions(s: &PushStructure, plan: &LeftPlan) -> Vec<Condition> {
    let n = s.a.len();
    proof_conditions(s, plan, &FreeSigns::none(n)).unwrap_or_default()
}

/// The sign conditions `edge-a e_k`, `edge-b e_k` of every edge.
pub fn sign_conditions(s: &PushStructure) -> Vec<Condition> {
    let n = s.a.len();
    let mut out = Vec::new();
    for k in 0..n {
        let q = (k + 1) % n;
        for (kind, need) in [(CondKind::EdgeA, s.a[k]), (CondKind::EdgeB, s.b[k])] {
            out.push(Condition {
                kind,
                at: k,
                j: k,
                need,
                vars: vec![k, q],
                excl: Vec::new(),
            });
        }
    }
    out
}

/// Most vertices one condition may involve (36 split coordinates).
pub const MAX_VARS: usize = 18;

/// Every condition of the proof when the signs in `free` may change
/// (§3.5): convexity, the fixed signs, and the `half-open`/`half-rho` pair
/// of every case. Errors when the anchor's own sign is free, when more
/// edges may be stable than the plan has actions, or when a case involves
/// more than [`MAX_VARS`] vertices.
pub fn proof_conditions(
    s: &PushStructure,
    plan: &LeftPlan,
    free: &FreeSigns,
) -> Result<Vec<Condition>, String> {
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
            excl: Vec::new(),
        });
    }
    for c in sign_conditions(s) {
        let is_free = if c.kind == CondKind::EdgeA {
            free.a[c.at]
        } else {
            free.b[c.at]
        };
        if !is_free {
            out.push(c);
        }
    }
    if free.a[plan.anchor] || free.b[plan.anchor] {
        return Err(format!(
            "the anchor edge e{} may become unstable",
            plan.anchor
        ));
    }
    let ps = possibly_stable(s, free);
    if ps.len() > plan.actions {
        return Err(format!(
            "{} edges may be stable but the plan has {} actions",
            ps.len(),
            plan.actions
        ));
    }
    for case in cases(s, free) {
        let (k, j) = (case.edge, case.j);
        let mut v = vec![j, k, (k + 1) % n];
        for r in &case.requires {
            v.push(r.edge);
            v.push((r.edge + 1) % n);
        }
        let vars = distinct(&v);
        if vars.len() > MAX_VARS {
            return Err(format!(
                "the case of edge e{k} bounded by v{j} involves {} vertices",
                vars.len()
            ));
        }
        let eff = free.effective(s);
        for kind in [CondKind::HalfOpen, CondKind::HalfRho] {
            if kind == CondKind::HalfOpen && j == k && eff.a[k] {
                continue; // |l| = α_r ∈ (0, π/2) when A_k < 0 (feeding_topology)
            }
            let need = match kind {
                CondKind::HalfRho if k != plan.anchor => Sign::Negative,
                _ => Sign::Positive,
            };
            out.push(Condition {
                kind,
                at: k,
                j,
                need,
                vars: vars.clone(),
                excl: case.requires.clone(),
            });
        }
    }
    Ok(out)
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
    enclose_expr(c.kind, c.at, c.j, &c.vars, w, eps, sc, bx)
}

/// `true` iff some requirement of the condition's case is certified
/// violated (strictly the other sign) on the box.
pub fn excluded(c: &Condition, w: &[IvPoint], eps: Interval, bx: &OffsetBox) -> bool {
    let sc = (Interval::point(0.0), Interval::point(1.0));
    c.excl.iter().any(|r| {
        let v = enclose_expr(r.kind, r.edge, r.edge, &c.vars, w, eps, sc, bx);
        v.sign() == Some(r.need.flip())
    })
}

#[allow(clippy::too_many_arguments)]
fn enclose_expr(
    kind: CondKind,
    k: usize,
    j: usize,
    vars: &[usize],
    w: &[IvPoint],
    eps: Interval,
    sc: (Interval, Interval),
    bx: &OffsetBox,
) -> Interval {
    let n = w.len();
    let pos = |v: usize| -> IvPoint {
        let slot = vars.iter().position(|&x| x == v).unwrap_or(0);
        let b = bx[slot];
        (w[v].0 + eps * iv(b[0], b[1]), w[v].1 + eps * iv(b[2], b[3]))
    };
    let sub = |a: IvPoint, b: IvPoint| (a.0 - b.0, a.1 - b.1);
    let cross = |a: IvPoint, b: IvPoint| a.0 * b.1 - a.1 * b.0;
    let dot = |a: IvPoint, b: IvPoint| a.0 * b.0 + a.1 * b.1;
    match kind {
        CondKind::Convex => {
            let (p, q) = (pos((k + n - 1) % n), pos((k + 1) % n));
            let m = pos(k);
            cross(sub(m, p), sub(q, m))
        }
        CondKind::EdgeA | CondKind::EdgeB => {
            let (a, b) = (pos(k), pos((k + 1) % n));
            let d = sub(b, a);
            dot(if kind == CondKind::EdgeA { a } else { b }, d)
        }
        CondKind::HalfOpen | CondKind::HalfRho => {
            let d = sub(pos((k + 1) % n), pos(k));
            let nk = (d.1, -d.0);
            let u = pos(j);
            let u = if kind == CondKind::HalfRho {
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

/// The token of a split of coordinate `d` (`0`–`9`, then `a`–`z`).
pub fn split_token(d: usize) -> char {
    if d < 10 {
        char::from(b'0' + d as u8)
    } else {
        char::from(b'a' + (d - 10) as u8)
    }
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
        if excluded(self.c, self.w, self.eps, bx) {
            self.tree.push('E');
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
        self.tree.push(split_token(best.0));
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
    /// The edge signs left free at ε_lo (`a3`, `b5`): topological changes
    /// the proof allows.
    pub free_signs: Vec<String>,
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
    /// Allow topological changes of the push function (§3.5): a sign
    /// that cannot be proved fixed becomes free and its cases are proved.
    /// `false` is the conservative proof with every sign fixed.
    pub topology: bool,
}

impl Default for RadiusOptions {
    fn default() -> Self {
        RadiusOptions {
            budget: 20_000,
            bisections: 10,
            topology: true,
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

/// `(condition id, subdivision tree)` pairs.
pub type Trees = Vec<(String, String)>;

/// Prove the plan at one radius: the trees (in condition order) and the
/// free signs, or `None`.
pub fn prove_at(
    s: &PushStructure,
    plan: &LeftPlan,
    nominal: &[QPoint],
    eps: &Rational,
    opts: &RadiusOptions,
) -> Option<(Trees, Vec<String>)> {
    let n = s.a.len();
    let signs = sign_conditions(s);
    // A sign either holds with margin or flips: a smaller budget suffices.
    let sign_budget = if opts.topology {
        opts.budget / 4
    } else {
        opts.budget
    };
    let proved: Vec<Option<String>> = signs
        .par_iter()
        .map(|c| {
            prove_condition(c, nominal, eps, &plan.rho, sign_budget).or_else(|| {
                (sign_budget < opts.budget)
                    .then(|| prove_condition(c, nominal, eps, &plan.rho, opts.budget))
                    .flatten()
            })
        })
        .collect();
    let mut free = FreeSigns::none(n);
    let mut names = Vec::new();
    for (c, t) in signs.iter().zip(&proved) {
        if t.is_none() {
            if !opts.topology {
                return None;
            }
            let (slot, tag) = if c.kind == CondKind::EdgeA {
                (&mut free.a[c.at], "a")
            } else {
                (&mut free.b[c.at], "b")
            };
            *slot = true;
            names.push(format!("{tag}{}", c.at));
        }
    }
    let all = proof_conditions(s, plan, &free).ok()?;
    let rest: Vec<Condition> = all
        .iter()
        .filter(|c| !matches!(c.kind, CondKind::EdgeA | CondKind::EdgeB))
        .cloned()
        .collect();
    let mut trees = prove_all(&rest, nominal, eps, &plan.rho, opts.budget)?;
    for (c, t) in signs.iter().zip(proved) {
        if let Some(t) = t {
            trees.push((c.id(), t));
        }
    }
    let order: Vec<String> = all.iter().map(Condition::id).collect();
    trees.sort_by_key(|(id, _)| order.iter().position(|x| x == id));
    Some((trees, names))
}

/// The largest radius (on a dyadic grid) the branch and bound proves:
/// doubling from `2^-16 · min |v_i|`, then bisection.
pub fn certified_radius(
    class: &FeedingClass,
    plan: &LeftPlan,
    opts: &RadiusOptions,
) -> Result<RadiusProof, FeedingError> {
    let s = PushStructure::of(&class.nominal)?;
    let scale = class
        .nominal
        .iter()
        .map(|p| p.norm2().to_f64().sqrt())
        .fold(f64::INFINITY, f64::min);
    let grid = |x: f64| Rational::from_dyadic((x * (1u64 << 40) as f64).floor() as i64, -40);
    let attempt = |er: &Rational| prove_at(&s, plan, &class.nominal, er, opts);
    let mut good: Option<(Rational, Trees, Vec<String>)> = None;
    let mut bad: Option<f64> = None;
    let mut e = scale / 65536.0;
    for _ in 0..40 {
        let er = grid(e);
        match attempt(&er) {
            Some((t, f)) => {
                good = Some((er, t, f));
                e *= 2.0;
            }
            None => {
                bad = Some(e);
                break;
            }
        }
    }
    let (mut lo_r, mut trees, mut free) = good.ok_or(FeedingError::NotCertified {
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
            match attempt(&er) {
                Some((t, f)) => {
                    lo = mid;
                    lo_r = er;
                    trees = t;
                    free = f;
                }
                None => hi = mid,
            }
        }
    }
    Ok(RadiusProof {
        eps_lo: lo_r,
        trees,
        free_signs: free,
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
