//! The exact push structure of a convex polygon about its centre of mass
//! (§3.2), the left Chen–Ierardi plan (§3.3) and an exact judge of that plan.
//!
//! Vertices `w_0 … w_{n−1}` are in the centre-of-mass frame (origin = COM),
//! counter-clockwise; edge `k` runs from `w_k` to `w_{k+1}` with direction
//! `d_k` and outward normal `n_k = (d_k.y, −d_k.x)`. Two exact signs per edge
//! fix the whole structure:
//!
//! * `a_k = sign(w_k · d_k)`, `b_k = sign(w_{k+1} · d_k)`;
//! * edge `k` is **stable** (a local minimum of the radius function, the
//!   foot of the COM strictly inside the edge: `α_{r_k} > 0`, `α_{l_k} > 0`)
//!   iff `a_k < 0 < b_k`;
//! * vertex `k` is an **equilibrium vertex** (a local maximum: the
//!   direction of `w_k` inside its normal cone) iff `b_{k−1} > 0 > a_k`.
//!
//! A zero sign is a semi-stable point and is reported as
//! [`FeedingError::Degenerate`]. The **left half-interval** `l(e_k)` of a
//! stable edge is the open arc from the direction of `w_j` to `n_k`
//! (counter-clockwise), where `v_j` is the first equilibrium vertex met going
//! clockwise from `v_k` (inclusive): `|l(e_k)| = α_{e_k} − α_{v_j}` (§3.2,
//! §3.5 Case 2; Case 1 is `j = k`). (The paper writes `l(e_i) = α_{l_i}` for
//! Case 1, but with its own definitions `α_{l_i} = α_{v_{i+1}} − α_{e_i}` is
//! the *right* part of the step; the left one is `α_{r_i} = α_{e_i} − α_{v_i}`,
//! which is what Lemma 1's figure and formula use.)
//!
//! Plans follow `DESIGN.md`: world jaw directions `β_0 … β_m`; a rest contact
//! direction `ψ*` becomes `ψ* + (β_{t+1} − β_t)` at the next action. The left
//! basic action rotates the jaw by `−ρ` with `ρ ∈ Ψ = (max_{i≠1} |l(e_i)|,
//! |l(e_1)|)`: the rest of `e_1` stays, every other rest moves to an earlier
//! step, so the arc of possible rests loses its last element each time.

use crate::exact::enclosure::{angle_of_dir, dir_enclosure, sin_cos_interval};
use crate::exact::{Dir, Interval, RInterval, Rational, Sign};
use crate::geom::QPoint;

use super::feeding_error::FeedingError;

/// Sign of `p · q`: interval filter, exact fallback.
pub fn dot_sign(p: &QPoint, q: &QPoint) -> Sign {
    let v = p.x.enclosure() * q.x.enclosure() + p.y.enclosure() * q.y.enclosure();
    v.sign().unwrap_or_else(|| p.dot(q).sign())
}

/// Sign of `p × q`: interval filter, exact fallback.
pub fn cross_sign(p: &QPoint, q: &QPoint) -> Sign {
    let v = p.x.enclosure() * q.y.enclosure() - p.y.enclosure() * q.x.enclosure();
    v.sign().unwrap_or_else(|| p.cross(q).sign())
}

/// The combinatorial push structure of a convex polygon about the origin.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PushStructure {
    /// `a_k = sign(w_k · d_k)` per edge.
    pub a: Vec<Sign>,
    /// `b_k = sign(w_{k+1} · d_k)` per edge.
    pub b: Vec<Sign>,
    /// Stable edges.
    pub stable: Vec<bool>,
    /// Equilibrium vertices.
    pub equilibrium: Vec<bool>,
    /// For each stable edge `k`, the vertex `j` bounding `l(e_k)` on the left.
    pub left_vertex: Vec<Option<usize>>,
}

/// Outward normal of edge `k`.
pub fn edge_normal(w: &[QPoint], k: usize) -> QPoint {
    let d = &w[(k + 1) % w.len()] - &w[k];
    QPoint::new(d.y.clone(), -d.x)
}

impl PushStructure {
    /// Classify exactly. Errors on a zero sign (semi-stable point).
    pub fn of(w: &[QPoint]) -> Result<PushStructure, FeedingError> {
        let n = w.len();
        let mut a = Vec::with_capacity(n);
        let mut b = Vec::with_capacity(n);
        for k in 0..n {
            let next = (k + 1) % n;
            let d = &w[next] - &w[k];
            let (sa, sb) = (dot_sign(&w[k], &d), dot_sign(&w[next], &d));
            if sa == Sign::Zero || sb == Sign::Zero {
                return Err(FeedingError::Degenerate { edge: k, next });
            }
            a.push(sa);
            b.push(sb);
        }
        PushStructure::from_signs(a, b).ok_or(FeedingError::Degenerate {
            edge: 0,
            next: 1 % n,
        })
    }

    /// The structure of given nonzero signs (`None` if a sign is zero).
    pub fn from_signs(a: Vec<Sign>, b: Vec<Sign>) -> Option<PushStructure> {
        let n = a.len();
        if b.len() != n || a.contains(&Sign::Zero) || b.contains(&Sign::Zero) {
            return None;
        }
        let stable: Vec<bool> = (0..n)
            .map(|k| a[k] == Sign::Negative && b[k] == Sign::Positive)
            .collect();
        let equilibrium: Vec<bool> = (0..n)
            .map(|k| b[(k + n - 1) % n] == Sign::Positive && a[k] == Sign::Negative)
            .collect();
        let left_vertex = (0..n)
            .map(|k| {
                if !stable[k] {
                    return None;
                }
                (0..n).map(|s| (k + n - s) % n).find(|&j| equilibrium[j])
            })
            .collect();
        Some(PushStructure {
            a,
            b,
            stable,
            equilibrium,
            left_vertex,
        })
    }

    /// Stable edges in counter-clockwise (index) order.
    pub fn stable_edges(&self) -> Vec<usize> {
        (0..self.stable.len()).filter(|&k| self.stable[k]).collect()
    }

    /// Equilibrium vertices in counter-clockwise (index) order.
    pub fn equilibrium_vertices(&self) -> Vec<usize> {
        (0..self.equilibrium.len())
            .filter(|&k| self.equilibrium[k])
            .collect()
    }
}

/// `|l(e_k)|` enclosed (radians) at `bits` of precision.
pub fn left_half_enclosure(
    w: &[QPoint],
    s: &PushStructure,
    k: usize,
    bits: u32,
) -> Option<RInterval> {
    let j = s.left_vertex[k]?;
    let u = w[j].dir()?;
    let nk = edge_normal(w, k).dir()?;
    Some(angle_of_dir(&nk.div(&u), bits))
}

/// The left Chen–Ierardi plan of §3.3.
#[derive(Clone, Debug, PartialEq)]
pub struct LeftPlan {
    /// Edge index of `e_1`, the stable edge with the unique longest left half-interval.
    pub anchor: usize,
    /// The basic rotation `ρ = α − μ` (radians, a dyadic rational exactly
    /// representable as an f64).
    pub rho: Rational,
    /// Number of actions (`m + 1` for `m` stable edges, §3.3).
    pub actions: usize,
}

impl LeftPlan {
    /// World jaw directions `β_t = −t·ρ` (exact f64 values).
    pub fn angles(&self) -> Vec<f64> {
        let r = self.rho.to_f64();
        (0..self.actions).map(|t| -(t as f64) * r).collect()
    }
}

/// The nominal half-intervals: `(edge, enclosure of |l(e_k)|)` per stable edge.
pub fn left_halves(w: &[QPoint], s: &PushStructure, bits: u32) -> Vec<(usize, RInterval)> {
    s.stable_edges()
        .into_iter()
        .filter_map(|k| left_half_enclosure(w, s, k, bits).map(|e| (k, e)))
        .collect()
}

/// `e_1` and the pushing-angle set `Ψ = (second, α)` of the nominal part,
/// as certified enclosures: `(anchor, α enclosure, second enclosure)`.
/// Errors when the longest left half-interval is not unique (at 200 bits) or
/// not shorter than π.
pub fn pushing_angle_set(
    w: &[QPoint],
    s: &PushStructure,
) -> Result<(usize, RInterval, RInterval), FeedingError> {
    let halves = left_halves(w, s, 200);
    let (anchor, alpha) = halves
        .iter()
        .max_by(|x, y| x.1.lo.cmp(&y.1.lo))
        .cloned()
        .ok_or(FeedingError::NoLeftPlan {
            reason: "no stable edge".into(),
        })?;
    let second = halves
        .iter()
        .filter(|(k, _)| *k != anchor)
        .max_by(|x, y| x.1.lo.cmp(&y.1.lo))
        .map(|x| x.1.clone())
        .unwrap_or_else(|| RInterval::point(Rational::ZERO));
    if second.hi >= alpha.lo {
        return Err(FeedingError::NoLeftPlan {
            reason: format!(
                "the longest left half-interval (edge {anchor}) is not certified unique; the paper only treats a unique e_1 (§3.3)"
            ),
        });
    }
    let three = Rational::from_int(3);
    if alpha.hi >= three {
        return Err(FeedingError::NoLeftPlan {
            reason: format!(
                "the left half-interval of edge {anchor} is ≥ 3 rad; only half-intervals below π are handled"
            ),
        });
    }
    Ok((anchor, alpha, second))
}

/// A dyadic rational (multiple of 2^-30) near `x`.
pub fn dyadic_near(x: f64) -> Rational {
    Rational::from_dyadic((x * (1u64 << 30) as f64).round() as i64, -30)
}

/// The nominal left Chen–Ierardi plan: `ρ` the midpoint of Ψ (μ half the gap,
/// as `plan::basic_rotation` chooses it), `m + 1` actions.
pub fn nominal_plan(w: &[QPoint], s: &PushStructure) -> Result<LeftPlan, FeedingError> {
    let (anchor, alpha, second) = pushing_angle_set(w, s)?;
    let mid = (alpha.lo.to_f64() + second.hi.to_f64()) / 2.0;
    Ok(LeftPlan {
        anchor,
        rho: dyadic_near(mid),
        actions: s.stable_edges().len() + 1,
    })
}

/// What the plan does to a member.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every initial orientation ends on the rest of the anchor edge.
    Oriented,
    /// The plan ends with several possible rests, or on another edge.
    Fails {
        /// Possible final rests (edge indices).
        rests: Vec<usize>,
    },
    /// A landing could not be decided at 512 bits, or the structure is degenerate.
    Undecided {
        /// Why.
        reason: String,
    },
}

/// Where `ψ` lies among the arcs `(u_{E[t]}, u_{E[t+1]})`: the index `t`,
/// decided by intervals; `None` if a sign is open.
fn locate_iv(psi: (Interval, Interval), breaks: &[(Interval, Interval)]) -> Option<usize> {
    let cross = |a: (Interval, Interval), b: (Interval, Interval)| (a.0 * b.1 - a.1 * b.0).sign();
    let m = breaks.len();
    for t in 0..m {
        let (a, b) = (breaks[t], breaks[(t + 1) % m]);
        let ab = cross(a, b)?;
        let inside = match ab {
            Sign::Positive => cross(a, psi)? == Sign::Positive && cross(psi, b)? == Sign::Positive,
            Sign::Negative => {
                !(cross(b, psi)? != Sign::Negative && cross(psi, a)? != Sign::Negative)
            }
            Sign::Zero => cross(a, psi)? == Sign::Positive,
        };
        if inside {
            return Some(t);
        }
    }
    None
}

/// Exact location of the rotation of `n` by `−ρ` among the arcs.
fn locate_exact(n: &Dir, rho: &Rational, breaks: &[Dir]) -> Option<usize> {
    let m = breaks.len();
    for bits in [64u32, 128, 256, 512] {
        let (lo, hi) = dir_enclosure(&-rho, bits);
        let (plo, phi) = (n.rotate(&lo), n.rotate(&hi));
        for t in 0..m {
            let (a, b) = (&breaks[t], &breaks[(t + 1) % m]);
            if plo.strictly_between(a, b)
                && phi.strictly_between(a, b)
                && !a.strictly_between(&plo, &phi)
            {
                return Some(t);
            }
        }
    }
    None
}

/// Judge `plan` on the polygon `w` (vertices in its own centre-of-mass frame,
/// same vertex assignment as the nominal part): exact set-valued execution
/// on the exact push structure; landings decided by outward-rounded interval
/// enclosures of `cos ρ`, `sin ρ` with an exact rational-direction fallback.
pub fn judge(w: &[QPoint], plan: &LeftPlan) -> Verdict {
    let s = match PushStructure::of(w) {
        Ok(s) => s,
        Err(e) => {
            return Verdict::Undecided {
                reason: e.to_string(),
            };
        }
    };
    let rests = s.stable_edges();
    let eq = s.equilibrium_vertices();
    if rests.len() == 1 {
        return if rests[0] == plan.anchor {
            Verdict::Oriented
        } else {
            Verdict::Fails { rests }
        };
    }
    let rho_f = plan.rho.to_f64();
    let Some((sn, cs)) = sin_cos_interval(-rho_f) else {
        return Verdict::Undecided {
            reason: "ρ out of range".into(),
        };
    };
    let enc = |p: &QPoint| (p.x.enclosure(), p.y.enclosure());
    let breaks_iv: Vec<(Interval, Interval)> = eq.iter().map(|&j| enc(&w[j])).collect();
    let mut breaks_exact: Option<Vec<Dir>> = None;
    // The rest of each arc t: the unique stable edge between E[t] and E[t+1].
    let rest_of_arc: Vec<usize> = (0..eq.len())
        .map(|t| {
            rests
                .iter()
                .copied()
                .find(|&k| s.left_vertex[k] == Some(eq[t]))
                .unwrap_or(usize::MAX)
        })
        .collect();
    let mut land = vec![usize::MAX; w.len()];
    for &k in &rests {
        let nk = edge_normal(w, k);
        let (x, y) = enc(&nk);
        let psi = (cs * x - sn * y, sn * x + cs * y);
        let t = match locate_iv(psi, &breaks_iv) {
            Some(t) => t,
            None => {
                let be = breaks_exact
                    .get_or_insert_with(|| eq.iter().filter_map(|&j| w[j].dir()).collect());
                match nk.dir().and_then(|d| locate_exact(&d, &plan.rho, be)) {
                    Some(t) => t,
                    None => {
                        return Verdict::Undecided {
                            reason: format!("the landing of rest {k} is not decided at 512 bits"),
                        };
                    }
                }
            }
        };
        land[k] = rest_of_arc[t];
    }
    let mut state: Vec<usize> = rests.clone();
    for _ in 1..plan.actions {
        let mut next: Vec<usize> = state.iter().map(|&k| land[k]).collect();
        next.sort_unstable();
        next.dedup();
        state = next;
    }
    if state == [plan.anchor] {
        Verdict::Oriented
    } else {
        Verdict::Fails { rests: state }
    }
}
