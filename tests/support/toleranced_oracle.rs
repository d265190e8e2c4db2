//! Independent brute-force simulator for pushing instances of a toleranced
//! part `S(P_I, P_E)` (every instance rotates about the origin).
//!
//! Written from the mechanics (DESIGN "Conventions"), not from `src/check`,
//! `src/mech` or `src/plan`:
//! * an instance is an exact convex polygon `P = hull(P_I ∪ S)` with `S` a
//!   random set of exact points of `P_E` (so `P_I ⊆ P ⊆ P_E` by construction);
//! * its radius function about the origin is `r(θ) = max_v v·u(θ)`; its local
//!   minima are exactly the edge normals whose foot lies strictly inside the
//!   edge (the origin is inside `P`, so there are no smooth minima);
//! * a push with contact direction `θ` rotates the part downhill
//!   (`r′(θ) = cross(u, v)` for the contact vertex `v`) to the **nearest rest
//!   in that rotation direction** — found from the sorted list of all rests,
//!   not by walking edges;
//! * the next push's contact direction is `ψ + Δ` (f64 radians). Samples whose
//!   contact direction comes within [`NEAR`] of an equilibrium are skipped
//!   and counted (a measure-zero set the f64 model cannot decide).
#![allow(dead_code)]

use pushproof::exact::Rational;
use pushproof::geom::{QPoint, convex_hull};

/// Closer than this (radians) to an equilibrium, a sample is skipped.
pub const NEAR: f64 = 1e-9;

/// A small deterministic generator (xorshift64*), no dependency.
pub struct Rng(pub u64);

impl Rng {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A rational in `[0, 1]` with denominator `2^16`.
    pub fn rational_unit(&mut self) -> Rational {
        Rational::from_frac((self.next_u64() % 65537) as i64, 65536).unwrap()
    }
}

/// A random exact instance `hull(P_I ∪ S)` with `k` points of `P_E` in `S`:
/// points on the boundary of `P_E` pulled toward the origin by a factor in
/// `[1 − pull, 1]` (`pull = 0`: on `∂P_E`). Rings counter-clockwise about the
/// origin.
pub fn random_instance(
    inner: &[QPoint],
    outer: &[QPoint],
    k: usize,
    pull: f64,
    rng: &mut Rng,
) -> Vec<QPoint> {
    let mut pts: Vec<QPoint> = inner.to_vec();
    let n = outer.len();
    for _ in 0..k {
        let i = (rng.next_u64() % n as u64) as usize;
        let a = &outer[i];
        let b = &outer[(i + 1) % n];
        let t = rng.rational_unit();
        let on = QPoint::new(&a.x + &(&t * &(&b.x - &a.x)), &a.y + &(&t * &(&b.y - &a.y)));
        let lam = Rational::ONE - &(Rational::from_f64(pull).unwrap() * &rng.rational_unit());
        pts.push(QPoint::new(&on.x * &lam, &on.y * &lam));
    }
    let mut h = convex_hull(&pts);
    if twice_area(&h) < Rational::ZERO {
        h.reverse();
    }
    h
}

fn twice_area(r: &[QPoint]) -> Rational {
    let n = r.len();
    (0..n).map(|i| r[i].cross(&r[(i + 1) % n])).sum()
}

/// One rest of an instance: the exact outward edge normal and its angle.
#[derive(Clone, Debug)]
pub struct Rest {
    /// Exact normal.
    pub normal: QPoint,
    /// Its angle in `[0, 2π)`.
    pub angle: f64,
}

fn ang(p: &QPoint) -> f64 {
    let a = p.y.to_f64().atan2(p.x.to_f64());
    if a < 0.0 {
        a + std::f64::consts::TAU
    } else {
        a
    }
}

/// Every stable rest of the counter-clockwise polygon `p` (origin inside),
/// sorted by angle.
pub fn rests(p: &[QPoint]) -> Vec<Rest> {
    let n = p.len();
    let mut out = Vec::new();
    for i in 0..n {
        let a = &p[i];
        let b = &p[(i + 1) % n];
        let e = b - a;
        let nrm = QPoint::new(e.y.clone(), -e.x.clone());
        // Foot of the origin strictly inside the edge: (0 − a)·e > 0 and (0 − b)·e < 0.
        let fa = -a.dot(&e);
        let fb = -b.dot(&e);
        if fa > Rational::ZERO && fb < Rational::ZERO {
            out.push(Rest {
                angle: ang(&nrm),
                normal: nrm,
            });
        }
    }
    out.sort_by(|x, y| x.angle.total_cmp(&y.angle));
    out
}

/// Push polygon `p` (with its `rests`) at contact angle `theta`; `None` when
/// `theta` is within [`NEAR`] of an equilibrium.
pub fn push<'a>(p: &[QPoint], rs: &'a [Rest], theta: f64) -> Option<&'a Rest> {
    let theta = theta.rem_euclid(std::f64::consts::TAU);
    let (c, s) = (theta.cos(), theta.sin());
    let mut best = f64::NEG_INFINITY;
    let mut v = (0.0, 0.0);
    for q in p {
        let (x, y) = (q.x.to_f64(), q.y.to_f64());
        let d = x * c + y * s;
        if d > best {
            best = d;
            v = (x, y);
        }
    }
    let deriv = c * v.1 - s * v.0; // cross(u, v): > 0 ⇒ r increases ccw ⇒ rotate cw
    let r = (v.0 * v.0 + v.1 * v.1).sqrt();
    if deriv.abs() < NEAR * r {
        return None;
    }
    for q in rs {
        if (q.angle - theta).abs() < NEAR {
            return None;
        }
    }
    if rs.is_empty() {
        return None;
    }
    if deriv < 0.0 {
        // ccw: the first rest with angle > theta (cyclically).
        rs.iter().find(|q| q.angle > theta).or_else(|| rs.first())
    } else {
        rs.iter()
            .rev()
            .find(|q| q.angle < theta)
            .or_else(|| rs.last())
    }
}

/// `true` when direction `x` lies on the closed counter-clockwise arc from `a`
/// to `b` (exact, by cross products; arcs of any length below 2π).
pub fn on_arc(a: &QPoint, b: &QPoint, x: &QPoint) -> bool {
    // Angle from a to t in [0, 2π), compared via half-plane + cross.
    let rel = |t: &QPoint| QPoint::new(a.dot(t), a.cross(t));
    let half = |v: &QPoint| v.y < Rational::ZERO || (v.y == Rational::ZERO && v.x < Rational::ZERO);
    let less_eq = |u: &QPoint, v: &QPoint| {
        let (hu, hv) = (half(u), half(v));
        if hu != hv {
            return !hu;
        }
        u.cross(v) >= Rational::ZERO
    };
    less_eq(&rel(x), &rel(b))
}

/// Simulate the plan (relative shifts `deltas[i] = β_{i+1} − β_i`, f64) on
/// one instance from the initial contact angle `theta0`; the final rest, or
/// `None` for a skipped (near-equilibrium) sample.
pub fn run_plan<'a>(p: &[QPoint], rs: &'a [Rest], theta0: f64, deltas: &[f64]) -> Option<&'a Rest> {
    let mut r = push(p, rs, theta0)?;
    for d in deltas {
        r = push(p, rs, r.angle + d)?;
    }
    Some(r)
}

/// The instance of Lemma 3.1 at a rational direction `phi`: `hull(P_I ∪ s)`
/// with `s` a short segment perpendicular to `phi` centred on the ray, at the
/// fraction `frac ∈ (0, 1)` of the way from the support line of `P_I` to
/// `∂P_E`. `None` when `phi` is not strictly p-stable (the segment would not
/// fit). It rests at `phi` (the foot is the segment's midpoint).
/// Also returns the half-width (radians, approximate) of the segment seen from the origin.
pub fn segment_instance(
    inner: &[QPoint],
    outer: &[QPoint],
    phi: &QPoint,
    frac: f64,
) -> Option<(Vec<QPoint>, f64)> {
    let n2 = phi.norm2();
    let t_in = inner.iter().map(|v| v.dot(phi)).max()? / n2;
    // The ray t·phi leaves P_E at the smallest c/(n·phi) over edges facing it.
    let n = outer.len();
    let mut t_out: Option<Rational> = None;
    for i in 0..n {
        let a = &outer[i];
        let e = &outer[(i + 1) % n] - a;
        let nrm = QPoint::new(e.y.clone(), -e.x.clone());
        let np = nrm.dot(phi);
        if np > Rational::ZERO {
            let t = nrm.dot(a) / np;
            t_out = Some(match t_out {
                Some(o) if o < t => o,
                _ => t,
            });
        }
    }
    let t_out = t_out?;
    if t_in >= t_out {
        return None;
    }
    let f = Rational::from_f64(frac).unwrap();
    let t = (&t_in + &(&f * &(&t_out - &t_in))).floor_dyadic(80);
    if t <= t_in {
        return None;
    }
    let m = phi.scale(&t);
    let perp = phi.perp();
    let inside = |q: &QPoint| {
        (0..n).all(|i| {
            let a = &outer[i];
            let b = &outer[(i + 1) % n];
            (b - a).cross(&(q - a)) >= Rational::ZERO
        })
    };
    let mut eps = (&t * &Rational::from_frac(1, 32).unwrap()).floor_dyadic(40);
    for _ in 0..120 {
        let qp = &m + &perp.scale(&eps);
        let qm = &m - &perp.scale(&eps);
        if inside(&qp) && inside(&qm) {
            let mut pts = inner.to_vec();
            pts.push(qp);
            pts.push(qm);
            let mut h = convex_hull(&pts);
            if twice_area(&h) < Rational::ZERO {
                h.reverse();
            }
            let half_width = (&eps / &t).to_f64();
            return Some((h, half_width));
        }
        eps = &eps * &Rational::from_frac(1, 2).unwrap();
    }
    None
}
