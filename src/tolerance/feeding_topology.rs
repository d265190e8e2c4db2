//! Topological changes of the push function inside Δ(P, ε) (§3.4–§3.5).
//!
//! The push structure of a member is fixed by two signs per edge,
//! `A_k = sign(w_k·d_k)` and `B_k = sign(w_{k+1}·d_k)` (`feeding_push`).
//! Since `B_k − A_k = |d_k|² > 0`, an edge is either stable (`A < 0 < B`),
//! or both signs agree. A **topological change** (§3.4) is a flip of one of
//! these signs: an unstable edge becomes stable (a new step, splitting a
//! half-interval), or a stable edge becomes unstable (two steps merge).
//!
//! **Which vertex bounds a left half-interval.** For an edge `k` with
//! `A_k < 0 < B_k`, walk clockwise from `v_k`: vertex `v` is an equilibrium
//! vertex iff `B_{v−1} > 0` (its `A_v < 0` is implied: `A_k < 0` for `v = k`,
//! and `A_v < B_v < 0` for the vertices walked over). So `l(e_k)` runs from
//! the direction of `w_j` to `n_k`, `j` the first vertex (clockwise from
//! `k`, inclusive) with `B_{j−1} > 0`. A real convex polygon always has
//! one (its radius function has a maximum), so a walk all the way round is
//! impossible and is not enumerated.
//!
//! **Certified handling** ([`cases`]). At radius ε, a sign whose
//! branch-and-bound proof succeeds is *fixed* (every member has the nominal
//! sign); the others are *free* (either sign, nothing assumed). Every pair
//! (edge `k`, bounding vertex `j`) that some member may realise is a
//! [`Case`], with the *requirements* (closed sign conditions on free signs)
//! that define it. The plan orients every member iff, for every case, the
//! goal (`|l(e'_k)| ∈ (0, π)`, and `> ρ` for the anchor, `< ρ` otherwise)
//! holds on every configuration that satisfies the case's requirements — a
//! branch and bound whose boxes may also be closed by **exclusion** (some
//! requirement certified violated on the box); the anchor's own signs must
//! be fixed, and the number of possibly stable edges must not exceed the
//! plan's actions (each basic action eliminates one rest, §3.3). A case
//! with `j = k` whose `A_k` is free needs no `half-open` condition: when
//! `A_k < 0` the foot of the centre of mass lies beyond `w_k` on edge `k`,
//! so `|l(e'_k)| = α_{r_k} = atan(t/h) ∈ (0, π/2)` (`h` > 0 the distance of
//! the interior centre of mass to the edge line) — and it tends to 0 at the
//! case boundary `A_k = 0`, where no strict bound could be proved. Members
//! with a free sign exactly zero (a semi-stable contact, a measure-zero
//! subset of Δ(P, ε)) are covered only as limits of the two closed cases.
//!
//! **The paper's handling as printed** ([`paper_topological_eps`]): start
//! from the ε of Eqs. 2–4 ignoring topology; each sign flip has a critical
//! radius (the paper's own bound of the angle change, `atan(ε/|cv|)` for a
//! vertex ray and `atan(2ε/|e|)` for an edge normal, reaching the nominal
//! angle `α_{r_k}` or `α_{l_k}`); visiting the flips in increasing critical
//! radius below the current ε, the changed structure is evaluated with
//! Eqs. 2–4, and the first flip whose structure violates the condition
//! lowers ε to its critical radius — O(n) flips × O(n) per evaluation.

use crate::exact::Sign;
use crate::geom::QPoint;

use super::feeding_lemmas::{half_f64, printed_bounds};
use super::feeding_push::PushStructure;
use super::feeding_radius::CondKind;

/// A closed sign requirement on one edge sign: `need = +` means
/// `expr ≥ 0`, `need = −` means `expr ≤ 0`; a box is excluded from a case
/// when the expression is certified strictly of the other sign on it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Requirement {
    /// [`CondKind::EdgeA`] (`w_k·d_k`) or [`CondKind::EdgeB`] (`w_{k+1}·d_k`).
    pub kind: CondKind,
    /// Edge index.
    pub edge: usize,
    /// Required (closed) sign.
    pub need: Sign,
}

impl Requirement {
    /// Short text: `a3-`, `b5+`.
    pub fn id(&self) -> String {
        format!(
            "{}{}{}",
            if self.kind == CondKind::EdgeA {
                "a"
            } else {
                "b"
            },
            self.edge,
            if self.need == Sign::Positive {
                "+"
            } else {
                "-"
            }
        )
    }
}

/// One realisable (stable edge, bounding vertex) pair.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    /// The edge, stable in the members of this case.
    pub edge: usize,
    /// The vertex bounding its left half-interval.
    pub j: usize,
    /// Requirements on free signs defining the case (empty: every member).
    pub requires: Vec<Requirement>,
}

/// Which signs are free: `free_a[k]`, `free_b[k]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FreeSigns {
    /// `A_k` may differ from the nominal sign.
    pub a: Vec<bool>,
    /// `B_k` may differ from the nominal sign.
    pub b: Vec<bool>,
}

impl FreeSigns {
    /// No free sign (no topological change).
    pub fn none(n: usize) -> FreeSigns {
        FreeSigns {
            a: vec![false; n],
            b: vec![false; n],
        }
    }

    /// The signs that may really flip: `A_k` is implied negative when `B_k`
    /// is fixed negative, `B_k` implied positive when `A_k` is fixed
    /// positive (`B_k − A_k = |d_k|² > 0`).
    pub fn effective(&self, s: &PushStructure) -> FreeSigns {
        let n = s.a.len();
        FreeSigns {
            a: (0..n)
                .map(|k| self.a[k] && (self.b[k] || s.b[k] != Sign::Negative))
                .collect(),
            b: (0..n)
                .map(|k| self.b[k] && (self.a[k] || s.a[k] != Sign::Positive))
                .collect(),
        }
    }

    /// Number of free signs.
    pub fn count(&self) -> usize {
        self.a.iter().chain(&self.b).filter(|x| **x).count()
    }
}

/// Edges that may be stable in some member: both signs allow `A < 0 < B`.
pub fn possibly_stable(s: &PushStructure, free: &FreeSigns) -> Vec<usize> {
    let free = &free.effective(s);
    (0..s.a.len())
        .filter(|&k| {
            (free.a[k] || s.a[k] == Sign::Negative) && (free.b[k] || s.b[k] == Sign::Positive)
        })
        .collect()
}

/// Every case members of the class may realise (see the module docs).
pub fn cases(s: &PushStructure, free: &FreeSigns) -> Vec<Case> {
    let n = s.a.len();
    let free = &free.effective(s);
    let mut out = Vec::new();
    for k in possibly_stable(s, free) {
        let mut req = Vec::new();
        if free.a[k] {
            req.push(Requirement {
                kind: CondKind::EdgeA,
                edge: k,
                need: Sign::Negative,
            });
        }
        if free.b[k] {
            req.push(Requirement {
                kind: CondKind::EdgeB,
                edge: k,
                need: Sign::Positive,
            });
        }
        let mut v = k;
        for _ in 0..n {
            let e = (v + n - 1) % n;
            if e == k {
                break; // all the way round: impossible for a real polygon
            }
            if free.b[e] {
                let mut with = req.clone();
                with.push(Requirement {
                    kind: CondKind::EdgeB,
                    edge: e,
                    need: Sign::Positive,
                });
                out.push(Case {
                    edge: k,
                    j: v,
                    requires: with,
                });
                req.push(Requirement {
                    kind: CondKind::EdgeB,
                    edge: e,
                    need: Sign::Negative,
                });
            } else if s.b[e] == Sign::Positive {
                out.push(Case {
                    edge: k,
                    j: v,
                    requires: req,
                });
                break;
            }
            v = e;
        }
    }
    out
}

type F2 = (f64, f64);

fn f2(p: &QPoint) -> F2 {
    (p.x.to_f64(), p.y.to_f64())
}

/// One sign flip of the paper's §3.5 loop with its critical radius.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalChange {
    /// [`CondKind::EdgeA`] (`α_{r_k}` changes sign) or [`CondKind::EdgeB`] (`α_{l_k}`).
    pub kind: CondKind,
    /// Edge.
    pub edge: usize,
    /// Smallest ε at which the paper's bounds allow the flip (f64).
    pub eps: f64,
    /// The flipped structure violates the tolerance condition at the current ε.
    pub violates: bool,
}

/// The paper's §3.5 radius with its topological step (f64, untrusted;
/// see the module docs): `(ε, the changes visited)`. `eps0` is the ε of
/// Eqs. 2–4 before topology (`feeding_lemmas::paper_style_eps`).
pub fn paper_topological_eps(
    w: &[QPoint],
    s: &PushStructure,
    anchor: usize,
    actions: usize,
    eps0: f64,
) -> (f64, Vec<CriticalChange>) {
    let n = w.len();
    let mut changes = Vec::new();
    for k in 0..n {
        let (wk, wk1) = (f2(&w[k]), f2(&w[(k + 1) % n]));
        let e = (wk1.0 - wk.0).hypot(wk1.1 - wk.1);
        // α_{r_k} = α_{e_k} − α_{v_k} (sign −A_k), α_{l_k} = α_{v_{k+1}} − α_{e_k} (sign B_k).
        let alpha_r = half_f64(wk, wk, wk1);
        let alpha_l = -half_f64(wk1, wk, wk1);
        for (kind, alpha, v) in [
            (CondKind::EdgeA, alpha_r, wk),
            (CondKind::EdgeB, alpha_l, wk1),
        ] {
            let cv = v.0.hypot(v.1);
            let turn = |eps: f64| (eps / cv).atan() + (2.0 * eps / e).atan();
            let (mut lo, mut hi) = (0.0, cv.min(e));
            if turn(hi) < alpha.abs() {
                continue;
            }
            for _ in 0..60 {
                let mid = (lo + hi) / 2.0;
                if turn(mid) < alpha.abs() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            changes.push(CriticalChange {
                kind,
                edge: k,
                eps: hi,
                violates: false,
            });
        }
    }
    changes.sort_by(|x, y| x.eps.total_cmp(&y.eps));
    let mut eps = eps0;
    let mut visited = Vec::new();
    for mut c in changes {
        if c.eps >= eps {
            break;
        }
        let (mut a, mut b) = (s.a.clone(), s.b.clone());
        let flip = |x: Sign| {
            if x == Sign::Positive {
                Sign::Negative
            } else {
                Sign::Positive
            }
        };
        if c.kind == CondKind::EdgeA {
            a[c.edge] = flip(a[c.edge]);
        } else {
            b[c.edge] = flip(b[c.edge]);
        }
        let ok = (0..n).all(|k| a[k] != Sign::Positive || b[k] != Sign::Negative)
            && PushStructure::from_signs(a, b)
                .is_some_and(|t| condition_holds(w, &t, anchor, actions, eps));
        c.violates = !ok;
        visited.push(c.clone());
        if !ok {
            eps = c.eps;
            break;
        }
    }
    (eps, visited)
}

/// §3.4's condition with Eqs. 2–4 on a (possibly changed) structure:
/// the anchor stable, at most `actions` stable edges, printed min of the
/// anchor's half-interval above every other printed max.
fn condition_holds(
    w: &[QPoint],
    t: &PushStructure,
    anchor: usize,
    actions: usize,
    eps: f64,
) -> bool {
    let stable = t.stable_edges();
    if !stable.contains(&anchor) || stable.len() > actions {
        return false;
    }
    let Some(a) = printed_bounds(w, t, anchor, eps) else {
        return false;
    };
    stable.iter().filter(|&&k| k != anchor).all(|&k| {
        printed_bounds(w, t, k, eps)
            .is_some_and(|b| !b.max.is_nan() && !a.min.is_nan() && a.min >= b.max)
    })
}
