//! Independent oracle for frictionless pushing / squeezing of planar parts.
//!
//! Written from the mechanics only (quasi-static, frictionless jaws; see
//! `DESIGN.md` "Conventions"), **not** from `src/mech` or `src/plan`.
//! Include it from an integration test with
//!
//! ```ignore
//! #[path = "support/oracle.rs"]
//! mod oracle;
//! ```
//!
//! # Model
//!
//! * `c` is the exact centroid of the region (outline minus holes, uniform
//!   density), computed with `dashu` rationals from the exact binary values
//!   of the `f64` vertices, unless overridden. The jaws touch the convex hull
//!   of the outline only (hull computed here, exact orientation predicate).
//! * For a contact direction `ψ` the jaw's support is
//!   `r(ψ) = max_v <v − c, u(ψ)>`, `u(ψ) = (cos ψ, sin ψ)`. Between two
//!   consecutive hull edge normals ("events") the contact vertex `v` is fixed
//!   and `r(ψ) = |w| cos(ψ − ω)` with `w = v − c`, `ω = atan2(w)`;
//!   `r'(ψ) = cross(u, w)`. For a squeeze the same holds for
//!   `d(ψ) = <v₁ − v₂, u>` with `w = v₁ − v₂` (`v₁` touched by the first jaw,
//!   `v₂` by the opposite jaw); its events are the edge normals of either
//!   jaw, merged in exact angular order (a parallel edge pair is one event).
//! * Simulation (event driven, no step function is built): from `ψ₀` the part
//!   rotates in the direction that decreases the function, and moves from
//!   event to event. At an event the one-sided derivative beyond it is an
//!   **exact** rational sign (`sign cross(N, w)` with the unnormalised edge
//!   normal `N`): positive → strict local minimum → stop; negative → pass;
//!   zero (semi-stable: the COM foot is exactly at an edge endpoint) →
//!   **pass through** (treated as not stable) and the result is flagged.
//!   Inside a vertex cone the only stop is a smooth minimum at `ω + π`
//!   (reachable only if the COM lies outside the hull); the maximum at `ω` is an
//!   unstable equilibrium, returned only when `ψ₀` is exactly on it.
//! * `degenerate_touch` is set when the swept arc `[ψ₀, ψ*]` passes within
//!   [`DEGENERATE_TOL`] (1e-9 rad) of a *critical angle*: an `ω` lying within
//!   that tolerance of its own cone (unstable equilibria, semi-stable and
//!   nearly semi-stable edge ends), the angle of an exactly semi-stable event,
//!   or a cone whose `w` is exactly zero (COM on a hull vertex: `r` constant,
//!   the walk stops there). It is also set if the walk fails to terminate in
//!   `4·#events + 8` steps (never observed) or if the input angle is not finite.
//!
//! # Accuracy
//!
//! Every settled `ψ*` is one event angle, i.e. a single f64 `atan2` (then
//! reduced to `[0, 2π)`) of an edge normal `±N` whose components are the
//! correctly rounded exact differences of hull vertices (or `ω + π`, `ω` from
//! the correctly rounded exact `v − c`, in the exotic COM-outside-hull case).
//! Nothing accumulates along the walk, so `ψ*` is within about one ulp of
//! `2π` (≤ 9e-16 rad) of the exact contact direction. The self-test
//! measures this against 200-bit `dashu` arithmetic: max 8.8e-16 rad over
//! 2400 push/squeeze outcomes. All discrete decisions (hull, stability,
//! pass-through, squeeze event merging) are exact rational tests. The only
//! f64 decisions are where `ψ₀` lies and the initial direction inside a cone,
//! which can go wrong only within ~1e-15 of an event or an `ω` (the flag
//! covers this where it matters).
//! `execute_plan` adds one rounding per subtraction and per reduction mod 2π
//! (2π carried as a double-double): about 1e-15 rad per step.
#![allow(dead_code)]

use dashu::rational::RBig;
use std::cmp::Ordering;
use std::f64::consts::{PI, TAU};

/// Angular tolerance for the `degenerate_touch` flag.
pub const DEGENERATE_TOL: f64 = 1e-9;

/// `2π − TAU` (low part of 2π as a double-double).
const TAU_LO: f64 = 2.449_293_598_294_706_4e-16;

/// The three actions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Push,
    Squeeze,
    PushSqueeze,
}

/// Result of one settling simulation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settled {
    /// Settled contact direction (part frame), in `[0, 2π)`. For a squeeze,
    /// the direction of the first jaw.
    pub psi_star: f64,
    /// The trajectory passed within [`DEGENERATE_TOL`] of an unstable or
    /// (nearly) semi-stable point; the sample should be skipped with reason.
    pub degenerate_touch: bool,
    /// Signed angle swept by the contact direction (CCW positive).
    pub swept: f64,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OracleError(pub String);

impl std::fmt::Display for OracleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "oracle: {}", self.0)
    }
}

impl std::error::Error for OracleError {}

/// A planar part: outline, optional holes (assumed simple, holes inside the
/// outline and disjoint; either orientation), optional COM override.
#[derive(Clone, Debug)]
pub struct OraclePart {
    outline: Vec<(f64, f64)>,
    holes: Vec<Vec<(f64, f64)>>,
    com: Option<(f64, f64)>,
    // derived
    c: (f64, f64),
    centroid: (f64, f64),
    hull: Vec<(f64, f64)>,
    push: Model,
    squeeze: Model,
}

// ---------------------------------------------------------------------------
// angles

/// Reduce to `[0, 2π)`.
pub fn wrap(x: f64) -> f64 {
    if !x.is_finite() {
        return f64::NAN;
    }
    if (0.0..TAU).contains(&x) {
        return x;
    }
    let k = (x / TAU).floor();
    let mut y = (-k).mul_add(TAU, x) - k * TAU_LO;
    if y < 0.0 {
        y += TAU;
    }
    if y >= TAU {
        y -= TAU;
    }
    if !(0.0..TAU).contains(&y) {
        y = 0.0;
    }
    y
}

/// Reduce to `(−π, π]`.
pub fn wrap_pm(x: f64) -> f64 {
    let y = wrap(x);
    if y > PI { y - TAU } else { y }
}

/// Circular distance in `[0, π]`.
pub fn angle_dist(a: f64, b: f64) -> f64 {
    let d = wrap(a - b);
    d.min(TAU - d)
}

/// Whether `phi` is within `tol` (circularly) of an element of `set`.
pub fn matches_any(phi: f64, set: &[f64], tol: f64) -> bool {
    set.iter().any(|&s| angle_dist(phi, s) <= tol)
}

/// Distance from angle `a` to the closed CCW arc `[lo, lo + len]`.
fn dist_to_arc(a: f64, lo: f64, len: f64) -> f64 {
    if len >= TAU {
        return 0.0;
    }
    let off = wrap(a - lo);
    if off <= len {
        0.0
    } else {
        (off - len).min(TAU - off)
    }
}

/// Distance between two closed CCW arcs.
fn arc_arc_dist(a0: f64, la: f64, b0: f64, lb: f64) -> f64 {
    if la >= TAU || lb >= TAU || wrap(b0 - a0) <= la || wrap(a0 - b0) <= lb {
        return 0.0;
    }
    wrap(b0 - (a0 + la)).min(wrap(a0 - (b0 + lb)))
}

fn angle_of(x: f64, y: f64) -> f64 {
    wrap(y.atan2(x))
}

// ---------------------------------------------------------------------------
// exact helpers

type Q = RBig;
type QP = (Q, Q);

fn q(x: f64) -> Q {
    Q::try_from(x).unwrap_or(Q::ZERO)
}

fn qp(p: (f64, f64)) -> QP {
    (q(p.0), q(p.1))
}

fn f(x: &Q) -> f64 {
    x.to_f64().value()
}

fn sub(a: &QP, b: &QP) -> QP {
    (&a.0 - &b.0, &a.1 - &b.1)
}

fn cross(a: &QP, b: &QP) -> Q {
    &a.0 * &b.1 - &a.1 * &b.0
}

fn sign(x: &Q) -> Ordering {
    x.cmp(&Q::ZERO)
}

/// Exact orientation of (a, b, c): Greater = CCW. f64 filter (Shewchuk's
/// error bound A) with exact fallback.
fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> Ordering {
    let dl = (a.0 - c.0) * (b.1 - c.1);
    let dr = (a.1 - c.1) * (b.0 - c.0);
    let det = dl - dr;
    let sum = dl.abs() + dr.abs();
    let bound = 3.330_669_073_875_471_6e-16 * sum;
    if det.is_finite() && sum.is_finite() && sum > 1e-250 && det.abs() > bound {
        return det.partial_cmp(&0.0).unwrap_or(Ordering::Equal);
    }
    let (qa, qb, qc) = (qp(a), qp(b), qp(c));
    sign(&cross(&sub(&qb, &qa), &sub(&qc, &qa)))
}

/// Exact angular order of nonzero vectors on `[0, 2π)`.
fn dir_cmp(a: &QP, b: &QP) -> Ordering {
    let half = |v: &QP| -> u8 {
        let sy = sign(&v.1);
        if sy == Ordering::Greater || (sy == Ordering::Equal && sign(&v.0) == Ordering::Greater) {
            0
        } else {
            1
        }
    };
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    // same half: a before b iff cross(a, b) > 0
    sign(&cross(a, b)).reverse()
}

/// Strictly convex hull, CCW, starting at the lexicographically smallest point.
fn convex_hull(pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = pts.to_vec();
    p.sort_by(|a, b| {
        a.0.partial_cmp(&b.0)
            .unwrap_or(Ordering::Equal)
            .then(a.1.partial_cmp(&b.1).unwrap_or(Ordering::Equal))
    });
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let mut lower: Vec<(f64, f64)> = Vec::new();
    for &x in &p {
        while lower.len() >= 2
            && orient(lower[lower.len() - 2], lower[lower.len() - 1], x) != Ordering::Greater
        {
            lower.pop();
        }
        lower.push(x);
    }
    let mut upper: Vec<(f64, f64)> = Vec::new();
    for &x in p.iter().rev() {
        while upper.len() >= 2
            && orient(upper[upper.len() - 2], upper[upper.len() - 1], x) != Ordering::Greater
        {
            upper.pop();
        }
        upper.push(x);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Exact (2·signed area, 6·first moment x, 6·first moment y) of a ring.
fn ring_moments(ring: &[(f64, f64)]) -> (Q, Q, Q) {
    let pts: Vec<QP> = ring.iter().map(|&p| qp(p)).collect();
    let mut a2 = Q::ZERO;
    let mut mx = Q::ZERO;
    let mut my = Q::ZERO;
    let n = pts.len();
    for i in 0..n {
        let p = &pts[i];
        let r = &pts[(i + 1) % n];
        let cr = &p.0 * &r.1 - &r.0 * &p.1;
        mx += (&p.0 + &r.0) * &cr;
        my += (&p.1 + &r.1) * &cr;
        a2 += cr;
    }
    (a2, mx, my)
}

// ---------------------------------------------------------------------------
// piecewise-cosine model shared by push and squeeze

#[derive(Clone, Debug)]
struct Event {
    /// f64 angle of the event direction, in `[0, 2π)`.
    angle: f64,
    /// Exact sign of the one-sided derivative just before (CW side of) the event.
    left: Ordering,
    /// Exact sign of the one-sided derivative just after (CCW side of) it.
    right: Ordering,
}

#[derive(Clone, Debug)]
struct Gap {
    /// Angle of `w` (the function is `|w| cos(ψ − ω)` on this gap).
    omega: f64,
    /// `w == 0` exactly: the function is constant (0) on the gap.
    ramp: bool,
    /// CCW length from its start event to its end event.
    len: f64,
}

/// Gap `g` runs from event `g` to event `g + 1` (cyclically).
#[derive(Clone, Debug)]
struct Model {
    events: Vec<Event>,
    gaps: Vec<Gap>,
    critical: Vec<f64>,
    ramps: Vec<(f64, f64)>,
}

enum Loc {
    Event(usize),
    Gap(usize),
}

impl Model {
    /// `dirs[e]` exact event direction (angularly sorted, distinct),
    /// `angles[e]` its f64 angle, `w[g]` exact vector of gap `g`.
    fn build(dirs: &[QP], angles: &[f64], w: &[QP]) -> Model {
        let n = dirs.len();
        let mut events = Vec::with_capacity(n);
        let mut gaps = Vec::with_capacity(n);
        for e in 0..n {
            let prev = (e + n - 1) % n;
            events.push(Event {
                angle: angles[e],
                left: sign(&cross(&dirs[e], &w[prev])),
                right: sign(&cross(&dirs[e], &w[e])),
            });
        }
        for g in 0..n {
            let ramp = sign(&w[g].0) == Ordering::Equal && sign(&w[g].1) == Ordering::Equal;
            let omega = if ramp {
                0.0
            } else {
                angle_of(f(&w[g].0), f(&w[g].1))
            };
            let mut len = wrap(angles[(g + 1) % n] - angles[g]);
            if len > PI {
                len = 0.0; // out of order by rounding only
            }
            gaps.push(Gap { omega, ramp, len });
        }
        let mut critical = Vec::new();
        let mut ramps = Vec::new();
        for (g, gap) in gaps.iter().enumerate() {
            if gap.ramp {
                ramps.push((events[g].angle, gap.len));
            } else if dist_to_arc(gap.omega, events[g].angle, gap.len) <= DEGENERATE_TOL {
                critical.push(gap.omega);
            }
        }
        for ev in &events {
            if ev.left == Ordering::Equal || ev.right == Ordering::Equal {
                critical.push(ev.angle);
            }
        }
        Model {
            events,
            gaps,
            critical,
            ramps,
        }
    }

    fn locate(&self, psi: f64) -> Loc {
        let n = self.events.len();
        let mut best = 0;
        let mut best_excess = f64::INFINITY;
        for g in 0..n {
            let off = wrap(psi - self.events[g].angle);
            if off == 0.0 {
                return Loc::Event(g);
            }
            if off < self.gaps[g].len {
                return Loc::Gap(g);
            }
            let excess = off - self.gaps[g].len;
            if excess < best_excess {
                best_excess = excess;
                best = g;
            }
        }
        Loc::Gap(best)
    }

    fn finish(&self, psi0: f64, psi_star: f64, swept: f64, forced: bool) -> Settled {
        let (lo, len) = if swept >= 0.0 {
            (psi0, swept.min(TAU))
        } else {
            (wrap(psi0 + swept), (-swept).min(TAU))
        };
        let near = self
            .critical
            .iter()
            .any(|&a| dist_to_arc(a, lo, len) <= DEGENERATE_TOL)
            || self
                .ramps
                .iter()
                .any(|&(b0, lb)| arc_arc_dist(lo, len, b0, lb) <= DEGENERATE_TOL);
        Settled {
            psi_star: wrap(psi_star),
            degenerate_touch: forced || near,
            swept,
        }
    }

    /// Event-driven descent from `psi0`.
    fn settle(&self, psi0: f64) -> Settled {
        if !psi0.is_finite() || self.events.is_empty() {
            return Settled {
                psi_star: f64::NAN,
                degenerate_touch: true,
                swept: 0.0,
            };
        }
        let psi0 = wrap(psi0);
        let n = self.events.len();
        let next = |e: usize| (e + 1) % n;
        let prev = |e: usize| (e + n - 1) % n;
        use Ordering::*;

        // initial direction s and the gap we move in
        let (mut g, s): (usize, f64) = match self.locate(psi0) {
            Loc::Event(e) => {
                let ev = &self.events[e];
                match (ev.left, ev.right) {
                    (Less, Greater) => return self.finish(psi0, ev.angle, 0.0, false),
                    (_, Less) | (Less, Equal) => (e, 1.0),
                    (Greater, _) | (Equal, Greater) => (prev(e), -1.0),
                    // both zero: impossible for a proper polygon
                    _ => return self.finish(psi0, ev.angle, 0.0, true),
                }
            }
            Loc::Gap(g) => {
                let gap = &self.gaps[g];
                if gap.ramp {
                    return self.finish(psi0, psi0, 0.0, true);
                }
                let delta = wrap_pm(psi0 - gap.omega);
                if delta == 0.0 {
                    // exactly on a local maximum: unstable equilibrium
                    return self.finish(psi0, psi0, 0.0, true);
                }
                if delta >= PI {
                    // smooth local minimum (COM outside the hull)
                    return self.finish(psi0, psi0, 0.0, false);
                }
                (g, if delta > 0.0 { 1.0 } else { -1.0 })
            }
        };

        let mut psi = psi0;
        let mut swept = 0.0f64;
        for _ in 0..(4 * n + 8) {
            let gap = &self.gaps[g];
            if gap.ramp {
                return self.finish(psi0, psi, swept, true);
            }
            let clamp = |x: f64| if x > PI { 0.0 } else { x };
            let m = gap.omega + PI;
            let (d_end, d_min) = if s > 0.0 {
                (clamp(wrap(self.events[next(g)].angle - psi)), wrap(m - psi))
            } else {
                (clamp(wrap(psi - self.events[g].angle)), wrap(psi - m))
            };
            if d_min < d_end {
                swept += s * d_min;
                return self.finish(psi0, m, swept, false);
            }
            swept += s * d_end;
            if s > 0.0 {
                let e = next(g);
                psi = self.events[e].angle;
                if self.events[e].right == Greater {
                    return self.finish(psi0, psi, swept, false);
                }
                g = e;
            } else {
                let e = g;
                psi = self.events[e].angle;
                if self.events[e].left == Less {
                    return self.finish(psi0, psi, swept, false);
                }
                g = prev(e);
            }
        }
        self.finish(psi0, psi, swept, true)
    }
}

// ---------------------------------------------------------------------------
// part

impl OraclePart {
    /// Build the part and its (exact) derived geometry.
    pub fn new(
        outline: Vec<(f64, f64)>,
        holes: Vec<Vec<(f64, f64)>>,
        com: Option<(f64, f64)>,
    ) -> Result<OraclePart, OracleError> {
        let err = |s: &str| Err(OracleError(s.to_string()));
        if outline.len() < 3 {
            return err("outline needs at least 3 vertices");
        }
        let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        if !outline.iter().all(finite) || !holes.iter().flatten().all(finite) {
            return err("non-finite coordinate");
        }
        if holes.iter().any(|h| h.len() < 3) {
            return err("a hole needs at least 3 vertices");
        }
        if com.is_some_and(|c| !finite(&c)) {
            return err("non-finite centre of mass");
        }
        // exact region centroid
        let (a2o, mxo, myo) = ring_moments(&outline);
        let so = sign(&a2o);
        if so == Ordering::Equal {
            return err("outline has zero area");
        }
        let signed = |x: Q, s: Ordering| if s == Ordering::Less { -x } else { x };
        let mut a2 = signed(a2o, so);
        let mut mx = signed(mxo, so);
        let mut my = signed(myo, so);
        for h in &holes {
            let (a2h, mxh, myh) = ring_moments(h);
            let sh = sign(&a2h);
            a2 -= signed(a2h, sh);
            mx -= signed(mxh, sh);
            my -= signed(myh, sh);
        }
        if sign(&a2) != Ordering::Greater {
            return err("region has non-positive area");
        }
        let three_a2 = Q::from(3) * &a2;
        let cen: QP = (&mx / &three_a2, &my / &three_a2);
        let centroid = (f(&cen.0), f(&cen.1));
        let c_exact: QP = match com {
            Some(p) => qp(p),
            None => cen,
        };
        let c = (f(&c_exact.0), f(&c_exact.1));

        let hull = convex_hull(&outline);
        let k = hull.len();
        if k < 3 {
            return err("degenerate (collinear) hull");
        }
        let h: Vec<QP> = hull.iter().map(|&p| qp(p)).collect();
        // edge i: h[i] -> h[i+1]; outward normal N = (t.y, -t.x)
        let normals: Vec<QP> = (0..k)
            .map(|i| {
                let t = sub(&h[(i + 1) % k], &h[i]);
                (t.1, -t.0)
            })
            .collect();
        let nangle = |v: &QP| angle_of(f(&v.0), f(&v.1));
        let normal_angles: Vec<f64> = normals.iter().map(nangle).collect();

        // push: gap i (normal i -> normal i+1) is the cone of vertex i+1
        let push_w: Vec<QP> = (0..k).map(|i| sub(&h[(i + 1) % k], &c_exact)).collect();
        let push = Model::build(&normals, &normal_angles, &push_w);

        // squeeze: merge jaw-1 normals N_i and jaw-2 directions -N_j
        let neg: Vec<QP> = normals
            .iter()
            .map(|v| (-v.0.clone(), -v.1.clone()))
            .collect();
        let start_of = |list: &[QP]| -> usize {
            let mut best = 0;
            for i in 1..list.len() {
                if dir_cmp(&list[i], &list[best]) == Ordering::Less {
                    best = i;
                }
            }
            best
        };
        let s1 = start_of(&normals);
        let s2 = start_of(&neg);
        // merged items: (dir, angle, jaw-1 edge, jaw-2 edge)
        let mut merged: Vec<(QP, f64, Option<usize>, Option<usize>)> = Vec::with_capacity(2 * k);
        let (mut i, mut j) = (0usize, 0usize);
        while i < k || j < k {
            let a = (s1 + i) % k;
            let b = (s2 + j) % k;
            let ord = if i >= k {
                Ordering::Greater
            } else if j >= k {
                Ordering::Less
            } else {
                dir_cmp(&normals[a], &neg[b])
            };
            match ord {
                Ordering::Less => {
                    merged.push((normals[a].clone(), normal_angles[a], Some(a), None));
                    i += 1;
                }
                Ordering::Greater => {
                    let ang = nangle(&neg[b]);
                    merged.push((neg[b].clone(), ang, None, Some(b)));
                    j += 1;
                }
                Ordering::Equal => {
                    merged.push((normals[a].clone(), normal_angles[a], Some(a), Some(b)));
                    i += 1;
                    j += 1;
                }
            }
        }
        let m = merged.len();
        // contact vertices after each event
        let last1 = merged.iter().rev().find_map(|x| x.2).unwrap_or(0);
        let last2 = merged.iter().rev().find_map(|x| x.3).unwrap_or(0);
        let (mut v1, mut v2) = ((last1 + 1) % k, (last2 + 1) % k);
        let mut sq_w: Vec<QP> = Vec::with_capacity(m);
        for x in &merged {
            if let Some(e) = x.2 {
                v1 = (e + 1) % k;
            }
            if let Some(e) = x.3 {
                v2 = (e + 1) % k;
            }
            sq_w.push(sub(&h[v1], &h[v2]));
        }
        let sq_dirs: Vec<QP> = merged.iter().map(|x| x.0.clone()).collect();
        let sq_angles: Vec<f64> = merged.iter().map(|x| x.1).collect();
        let squeeze = Model::build(&sq_dirs, &sq_angles, &sq_w);

        Ok(OraclePart {
            outline,
            holes,
            com,
            c,
            centroid,
            hull,
            push,
            squeeze,
        })
    }

    /// Simple polygon without holes, COM = centroid.
    pub fn polygon(outline: Vec<(f64, f64)>) -> Result<OraclePart, OracleError> {
        OraclePart::new(outline, Vec::new(), None)
    }

    pub fn outline(&self) -> &[(f64, f64)] {
        &self.outline
    }
    pub fn holes(&self) -> &[Vec<(f64, f64)>] {
        &self.holes
    }
    pub fn com_override(&self) -> Option<(f64, f64)> {
        self.com
    }
    /// The centre of mass used (override or region centroid), rounded to f64.
    pub fn com(&self) -> (f64, f64) {
        self.c
    }
    /// Region centroid (outline minus holes), rounded to f64 from the exact value.
    pub fn centroid(&self) -> (f64, f64) {
        self.centroid
    }
    /// Strictly convex hull of the outline, CCW.
    pub fn hull(&self) -> &[(f64, f64)] {
        &self.hull
    }
    /// Outward edge-normal angles of the hull edges (edge i: hull[i] → hull[i+1]).
    pub fn hull_edge_normals(&self) -> Vec<f64> {
        self.push.events.iter().map(|e| e.angle).collect()
    }
    /// `r(ψ)` in f64 (max over hull vertices).
    pub fn radius(&self, psi: f64) -> f64 {
        let (cs, sn) = (psi.cos(), psi.sin());
        self.hull
            .iter()
            .map(|&(x, y)| (x - self.c.0) * cs + (y - self.c.1) * sn)
            .fold(f64::NEG_INFINITY, f64::max)
    }
    /// `d(ψ) = r(ψ) + r(ψ + π)` in f64.
    pub fn diameter(&self, psi: f64) -> f64 {
        let (cs, sn) = (psi.cos(), psi.sin());
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in &self.hull {
            let p = x * cs + y * sn;
            lo = lo.min(p);
            hi = hi.max(p);
        }
        hi - lo
    }
}

// ---------------------------------------------------------------------------
// public simulation API

/// Push by one frictionless jaw with initial contact direction `psi`.
pub fn settle_push(part: &OraclePart, psi: f64) -> Settled {
    part.push.settle(psi)
}

/// Squeeze by two frictionless parallel jaws; `psi` is the first jaw's
/// contact direction (the other at `psi + π`); result is the first jaw's.
pub fn settle_squeeze(part: &OraclePart, psi: f64) -> Settled {
    part.squeeze.settle(psi)
}

/// Push until settled, then squeeze from that contact direction (the pushing
/// jaw is the squeeze's first jaw). `swept` is the total signed sweep.
pub fn settle_push_squeeze(part: &OraclePart, psi: f64) -> Settled {
    let p = settle_push(part, psi);
    let s = settle_squeeze(part, p.psi_star);
    Settled {
        psi_star: s.psi_star,
        degenerate_touch: p.degenerate_touch || s.degenerate_touch,
        swept: p.swept + s.swept,
    }
}

pub fn settle(part: &OraclePart, action: Action, psi: f64) -> Settled {
    match action {
        Action::Push => settle_push(part, psi),
        Action::Squeeze => settle_squeeze(part, psi),
        Action::PushSqueeze => settle_push_squeeze(part, psi),
    }
}

/// Execute a plan of world jaw directions on a part in orientation `phi0`.
/// Returns the final orientation in `[0, 2π)` and whether any step touched
/// a degenerate point.
pub fn execute_plan(part: &OraclePart, action: Action, betas: &[f64], phi0: f64) -> (f64, bool) {
    let mut phi = wrap(phi0);
    let mut degenerate = !phi0.is_finite();
    for &beta in betas {
        let s = settle(part, action, wrap(beta - phi));
        degenerate |= s.degenerate_touch;
        phi = wrap(beta - s.psi_star);
    }
    (phi, degenerate)
}

/// Initial orientations `φ₀ = 2π (i + j) / samples`, `j = 0.381966…` (fixed
/// jitter), with their final orientations and degeneracy flags.
pub fn sample_outcomes(
    part: &OraclePart,
    action: Action,
    betas: &[f64],
    samples: usize,
) -> Vec<(f64, f64, bool)> {
    const JITTER: f64 = 0.381_966_011_250_105_1;
    (0..samples)
        .map(|i| {
            let phi0 = wrap(TAU * (i as f64 + JITTER) / samples as f64);
            let (phi, d) = execute_plan(part, action, betas, phi0);
            (phi0, phi, d)
        })
        .collect()
}
