//! Lemmas 1–3 of §3.5 (Eqs. 2–4) as printed, the paper-style ε, and the
//! truth they are compared with.
//!
//! All three lemmas are stated "when we only consider points on the ε
//! ball": the vertices of the half-interval's edge and of its bounding
//! vertex move independently in their disks with the centre of mass fixed
//! at the origin (the *relaxed* model). In that model:
//!
//! * Case 1 (`v_i` an equilibrium vertex, `|l(e_i)| = π/2 − β_i` with
//!   `β_i = ∠(c, v_i, v_{i+1})`): Lemma 1 (Eq. 2) prints
//!   `min |l(e'_i)| = |l(e_i)| − max_θ [γ(θ) + asin(ε(1+sin θ)/L(θ))]`,
//!   Lemma 2 (Eq. 3) the same with `+` and the maximising θ;
//! * Case 2 (`v_j ≠ v_i`): Lemma 3 (Eq. 4) prints
//!   `|l(e_i)| ∓ (atan(ε/|cv_j|) + atan(2ε/|e_i|))`. The proof bounds the
//!   turn of `cv'_j` by `atan(ε/|cv_j|)` and the turn of the edge by
//!   `atan(2ε/|e_i|)`, but a disk of radius ε at distance `r` subtends
//!   `asin(ε/r) > atan(ε/r)`, and a line through two disks of radius ε at
//!   distance `L` turns by up to `asin(2ε/L) > atan(2ε/L)`: the printed
//!   bounds are not attained-or-exceeded, they are **exceeded** (claim
//!   `tol.feed.lemma3.case2-bounds`, refuted with an exact instance).
//!
//! [`true_range`] optimises `|l(e'_i)|` over the disks directly (f64, untrusted;
//! used to compare and to find witnesses); [`certified_half`] encloses the
//! half-interval of an exact instance.

use crate::exact::enclosure::{angle_of_dir, atan, sqrt};
use crate::exact::{RInterval, Rational};
use crate::geom::QPoint;

use super::feeding_push::{PushStructure, edge_normal};
use crate::split_mix::SplitMix64;

type F2 = (f64, f64);

fn f2(p: &QPoint) -> F2 {
    (p.x.to_f64(), p.y.to_f64())
}

fn ang(u: F2, n: F2) -> f64 {
    (u.0 * n.1 - u.1 * n.0).atan2(u.0 * n.0 + u.1 * n.1)
}

/// The f64 half-interval angle from `u` (vertex `v_j`) to the outward normal of `a → b`.
pub fn half_f64(u: F2, a: F2, b: F2) -> f64 {
    let d = (b.0 - a.0, b.1 - a.1);
    ang(u, (d.1, -d.0))
}

/// Which case of §3.5 a stable edge is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LemmaCase {
    /// `v_i` is an equilibrium vertex (Lemmas 1, 2).
    One,
    /// `l(e_i)` is bounded by another vertex `v_j` (Lemma 3).
    Two {
        /// The bounding vertex.
        j: usize,
    },
}

/// The printed bounds of one stable edge at one ε (f64; `NaN` where the
/// printed formula is undefined, e.g. an `asin` argument above 1).
#[derive(Clone, Debug, PartialEq)]
pub struct PrintedBounds {
    /// Edge.
    pub edge: usize,
    /// Case.
    pub case: LemmaCase,
    /// `|l(e_i)|` of the nominal part.
    pub nominal: f64,
    /// Printed minimum (Eq. 2 or 4).
    pub min: f64,
    /// Printed maximum (Eq. 3 or 4).
    pub max: f64,
}

/// Grid size of the θ maximisation in Eqs. 2–3.
pub const THETA_GRID: usize = 20_000;

fn eq23_deviation(cv: f64, e: f64, beta: f64, eps: f64, sign: f64) -> f64 {
    let term = |th: f64| {
        let a = beta - th;
        let g = (eps * a.sin() / ((cv - eps * a.cos()).powi(2) + (eps * a.sin()).powi(2)).sqrt())
            .asin();
        let l = ((e - eps * th.cos()).powi(2) + (eps * th.sin()).powi(2)).sqrt();
        g + (eps * (1.0 + th.sin()) / l).asin()
    };
    let mut best = f64::NEG_INFINITY;
    let mut arg = 0.0;
    for i in 0..THETA_GRID {
        let th = std::f64::consts::TAU * i as f64 / THETA_GRID as f64;
        let v = sign * term(th);
        if v.is_nan() {
            return f64::NAN;
        }
        if v > best {
            best = v;
            arg = th;
        }
    }
    let (mut lo, mut hi) = (arg - 1e-3, arg + 1e-3);
    for _ in 0..60 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if sign * term(m1) < sign * term(m2) {
            lo = m1;
        } else {
            hi = m2;
        }
    }
    sign * best.max(sign * term((lo + hi) / 2.0))
}

/// Eqs. 2–4 as printed for stable edge `k` of the nominal `w` at radius `eps`.
pub fn printed_bounds(
    w: &[QPoint],
    s: &PushStructure,
    k: usize,
    eps: f64,
) -> Option<PrintedBounds> {
    let n = w.len();
    let j = s.left_vertex[k]?;
    let (wj, wk, wk1) = (f2(&w[j]), f2(&w[k]), f2(&w[(k + 1) % n]));
    let nominal = half_f64(wj, wk, wk1);
    let e = ((wk1.0 - wk.0).powi(2) + (wk1.1 - wk.1).powi(2)).sqrt();
    if j == k {
        let cv = wk.0.hypot(wk.1);
        let beta = std::f64::consts::FRAC_PI_2 - nominal;
        // Eq. 2 subtracts the θ-maximum of γ + asin(…); Eq. 3 adds the θ-maximum.
        let dev = eq23_deviation(cv, e, beta, eps, 1.0);
        Some(PrintedBounds {
            edge: k,
            case: LemmaCase::One,
            nominal,
            min: nominal - dev,
            max: nominal + dev,
        })
    } else {
        let cv = wj.0.hypot(wj.1);
        let dev = (eps / cv).atan() + (2.0 * eps / e).atan();
        Some(PrintedBounds {
            edge: k,
            case: LemmaCase::Two { j },
            nominal,
            min: nominal - dev,
            max: nominal + dev,
        })
    }
}

/// The true range of `|l(e'_k)|` in the relaxed model (f64 optimisation:
/// random starts on the disk boundaries, then coordinate descent), with the
/// minimising and maximising offsets (unit-disk coordinates of `v_j`,
/// `v_k`, `v_{k+1}` in that order).
#[allow(clippy::type_complexity)]
pub fn true_range(
    w: &[QPoint],
    s: &PushStructure,
    k: usize,
    eps: f64,
) -> Option<((f64, [F2; 3]), (f64, [F2; 3]))> {
    let n = w.len();
    let j = s.left_vertex[k]?;
    let (wj, wk, wk1) = (f2(&w[j]), f2(&w[k]), f2(&w[(k + 1) % n]));
    let f = |o: &[F2; 3]| {
        let mv = |p: F2, q: F2| (p.0 + eps * q.0, p.1 + eps * q.1);
        let (a, b) = (mv(wk, o[1]), mv(wk1, o[2]));
        // Case 1: v_j is v_k itself, so it moves with it.
        let u = if j == k { a } else { mv(wj, o[0]) };
        half_f64(u, a, b)
    };
    let mut rng = SplitMix64(0x1E44A ^ k as u64);
    let mut out = Vec::new();
    for sign in [1.0, -1.0] {
        let mut best_o = [(0.0, 0.0); 3];
        let mut best = sign * f(&best_o);
        for _ in 0..400 {
            let mut o = [(0.0, 0.0); 3];
            for x in o.iter_mut() {
                let t = std::f64::consts::TAU * rng.unit();
                *x = (t.cos(), t.sin());
            }
            let v = sign * f(&o);
            if v < best {
                best = v;
                best_o = o;
            }
        }
        let mut step = 0.25;
        while step > 1e-7 {
            let mut improved = false;
            for i in 0..3 {
                for (dx, dy) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
                    let mut o = best_o;
                    let p = (o[i].0 + dx, o[i].1 + dy);
                    let r = p.0.hypot(p.1);
                    o[i] = if r > 1.0 { (p.0 / r, p.1 / r) } else { p };
                    let v = sign * f(&o);
                    if v < best {
                        best = v;
                        best_o = o;
                        improved = true;
                    }
                }
            }
            if !improved {
                step /= 2.0;
            }
        }
        out.push((sign * best, best_o));
    }
    Some((out[0], out[1]))
}

/// Certified enclosure of the half-interval angle from `u` to the outward
/// normal of `a → b` (exact points).
pub fn certified_half(u: &QPoint, a: &QPoint, b: &QPoint, bits: u32) -> Option<RInterval> {
    let nk = edge_normal(&[a.clone(), b.clone()], 0);
    Some(angle_of_dir(&nk.dir()?.div(&u.dir()?), bits))
}

/// Which side of Lemma 3's printed pair (Eq. 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lemma3Side {
    /// A certified lower bound of the printed minimum
    /// `|l(e_k)| − atan(ε/|cv_j|) − atan(2ε/|e_k|)`.
    MinLower,
    /// A certified upper bound of the printed maximum
    /// `|l(e_k)| + atan(ε/|cv_j|) + atan(2ε/|e_k|)`.
    MaxUpper,
}

/// A certified bound of one side of Lemma 3's printed pair (exact
/// nominal, rational ε): the printed deviation `atan(ε/|cv_j|) +
/// atan(2ε/|e_k|)` is bounded above (atan is increasing, so the lower
/// enclosures of the lengths give it), then subtracted from the lower end
/// of `|l(e_k)|` or added to its upper end.
pub fn lemma3_printed_bound(
    w: &[QPoint],
    j: usize,
    k: usize,
    eps: &Rational,
    bits: u32,
    side: Lemma3Side,
) -> Option<Rational> {
    let n = w.len();
    let l = certified_half(&w[j], &w[k], &w[(k + 1) % n], bits)?;
    let cv = sqrt(&w[j].norm2(), bits)?;
    let e = sqrt(&(&w[(k + 1) % n] - &w[k]).norm2(), bits)?;
    let t1 = atan(&(eps / &cv.lo), bits);
    let t2 = atan(&(&(eps * &Rational::from_int(2)) / &e.lo), bits);
    let dev = &t1.hi + &t2.hi;
    Some(match side {
        Lemma3Side::MinLower => &l.lo - &dev,
        Lemma3Side::MaxUpper => &l.hi + &dev,
    })
}

/// Round unit-disk offsets to an exact point inside the closed disk of radius
/// `eps` about `w` (shrunk by 2^-30 and re-checked exactly).
pub fn exact_offset_point(w: &QPoint, o: F2, eps: &Rational) -> Option<QPoint> {
    let s = 1.0 - 1.0 / (1u64 << 30) as f64;
    let g = |v: f64| Rational::from_dyadic((v * s * (1u64 << 40) as f64).round() as i64, -40);
    let p = QPoint::new(&w.x + &(eps * &g(o.0)), &w.y + &(eps * &g(o.1)));
    ((&p - w).norm2() <= eps.square()).then_some(p)
}

/// The paper-style radius of §3.5: the largest ε (bisection, f64) with
/// Eq. 2/4's `min |l(e'_1)|` ≥ every other stable edge's Eq. 3/4 maximum,
/// ignoring topological changes (the paper handles them afterwards), and
/// the common push angle there. `None` if no such ε > 0 exists.
pub fn paper_style_eps(w: &[QPoint], s: &PushStructure, anchor: usize) -> Option<(f64, f64)> {
    let scale = w
        .iter()
        .map(|p| f2(p).0.hypot(f2(p).1))
        .fold(f64::INFINITY, f64::min);
    let ok = |eps: f64| -> Option<(bool, f64)> {
        let a = printed_bounds(w, s, anchor, eps)?;
        let mut other = f64::NEG_INFINITY;
        for k in s.stable_edges() {
            if k != anchor {
                let b = printed_bounds(w, s, k, eps)?;
                other = other.max(b.max);
            }
        }
        if a.min.is_nan() || other.is_nan() {
            return Some((false, 0.0));
        }
        Some((a.min >= other, (a.min + other.max(0.0)) / 2.0))
    };
    let (mut lo, mut hi) = (0.0, scale);
    if !ok(scale * 1e-9)?.0 {
        return None;
    }
    for _ in 0..60 {
        let mid = (lo + hi) / 2.0;
        if ok(mid)?.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((lo, ok(lo)?.1))
}

fn asin_bounds(x: &Rational, bits: u32) -> Option<(Rational, Rational)> {
    if x.sign() == crate::exact::Sign::Negative {
        let (lo, hi) = asin_bounds(&-x, bits)?;
        return Some((-hi, -lo));
    }
    if x.is_zero() {
        return Some((Rational::ZERO, Rational::ZERO));
    }
    let one_minus = &Rational::ONE - &x.square();
    if one_minus.sign() != crate::exact::Sign::Positive {
        return None;
    }
    let r = sqrt(&one_minus, bits)?;
    let lo = atan(&(x / &r.hi), bits).lo;
    let hi = atan(&(x / &r.lo), bits).hi;
    Some((lo, hi))
}

/// A certified enclosure of the printed Eq. 2–3 term
/// `γ(θ₀) + asin(ε(1 + sin θ₀)/L(θ₀))` for case-1 edge `k` of the exact
/// nominal `w`, at a rational `θ₀` and rational ε (every operation is
/// outward-rounded rational interval arithmetic; `asin` via `atan`).
pub fn eq23_term_enclosure(
    w: &[QPoint],
    k: usize,
    eps: &Rational,
    theta0: &Rational,
    bits: u32,
) -> Option<RInterval> {
    use crate::exact::enclosure::sin_cos;
    let n = w.len();
    let (wk, wk1) = (&w[k], &w[(k + 1) % n]);
    let nk = edge_normal(&[wk.clone(), wk1.clone()], 0);
    let d = nk.dir()?.div(&wk.dir()?);
    let dn = sqrt(&(&d.x().square() + &d.y().square()), bits)?;
    let (cl, sl) = (
        RInterval::point(d.x().clone()).div_positive(&dn)?,
        RInterval::point(d.y().clone()).div_positive(&dn)?,
    );
    let (st, ct) = sin_cos(theta0, bits);
    // β − θ₀ = π/2 − (|l| + θ₀): sin(β−θ₀) = cos(|l|+θ₀), cos(β−θ₀) = sin(|l|+θ₀).
    let sin_bt = &(&cl * &ct) - &(&sl * &st);
    let cos_bt = &(&sl * &ct) + &(&cl * &st);
    let e = RInterval::point(eps.clone());
    let cv = sqrt(&wk.norm2(), bits)?;
    let el = sqrt(&(wk1 - wk).norm2(), bits)?;
    let sq = |x: &RInterval| x.square();
    let den1 = &sq(&(&cv - &(&e * &cos_bt))) + &sq(&(&e * &sin_bt));
    let den1 = RInterval::new(sqrt(&den1.lo, bits)?.lo, sqrt(&den1.hi, bits)?.hi)?;
    let x1 = (&e * &sin_bt).div_positive(&den1)?;
    let den2 = &sq(&(&el - &(&e * &ct))) + &sq(&(&e * &st));
    let den2 = RInterval::new(sqrt(&den2.lo, bits)?.lo, sqrt(&den2.hi, bits)?.hi)?;
    let x2 = (&e * &(&RInterval::point(Rational::ONE) + &st)).div_positive(&den2)?;
    let (a_lo, _) = asin_bounds(&x1.lo, bits)?;
    let (_, a_hi) = asin_bounds(&x1.hi, bits)?;
    let (b_lo, _) = asin_bounds(&x2.lo, bits)?;
    let (_, b_hi) = asin_bounds(&x2.hi, bits)?;
    RInterval::new(&a_lo + &b_lo, &a_hi + &b_hi)
}

/// The θ maximising the printed Eq. 2–3 term (f64, untrusted), for a
/// certified evaluation at a nearby rational θ₀.
pub fn eq23_argmax(w: &[QPoint], s: &PushStructure, k: usize, eps: f64) -> Option<f64> {
    let n = w.len();
    let j = s.left_vertex[k]?;
    if j != k {
        return None;
    }
    let (wk, wk1) = (f2(&w[k]), f2(&w[(k + 1) % n]));
    let nominal = half_f64(wk, wk, wk1);
    let e = ((wk1.0 - wk.0).powi(2) + (wk1.1 - wk.1).powi(2)).sqrt();
    let (cv, beta) = (wk.0.hypot(wk.1), std::f64::consts::FRAC_PI_2 - nominal);
    let term = |th: f64| {
        let a = beta - th;
        let g = (eps * a.sin() / ((cv - eps * a.cos()).powi(2) + (eps * a.sin()).powi(2)).sqrt())
            .asin();
        let l = ((e - eps * th.cos()).powi(2) + (eps * th.sin()).powi(2)).sqrt();
        g + (eps * (1.0 + th.sin()) / l).asin()
    };
    (0..THETA_GRID)
        .map(|i| std::f64::consts::TAU * i as f64 / THETA_GRID as f64)
        .max_by(|a, b| term(*a).total_cmp(&term(*b)))
}
