//! The f64 fast path of the certified enclosures: rigorous f64 intervals
//! for sin/cos of an f64 angle ([`sin_cos_interval`]) and for the angle of a
//! box ([`angle_interval`]), using only outward-rounded [`Interval`]
//! operations; raw f64 comparisons here only pick between formulas that are
//! all valid, or screen input. The exact series live in
//! [`super::enclosure`], which re-exports these two functions.

use std::sync::OnceLock;

use super::enclosure::pi;
use super::interval::Interval;
use super::predicates::Sign;
use super::rational::Rational;

struct FastConsts {
    pi: Interval,
    half_pi: Interval,
    quarter_pi: Interval,
    /// π/2 truncated to 30 significant bits (exact as an f64).
    p1: f64,
    /// An enclosure of π/2 − p1.
    p2: Interval,
}

fn fast() -> Option<&'static FastConsts> {
    static C: OnceLock<Option<FastConsts>> = OnceLock::new();
    C.get_or_init(|| {
        let p = pi(140);
        let hp = p.scale(&Rational::pow2(-1));
        let p1r = hp.lo.floor_dyadic(29);
        let p1 = p1r.to_f64_exact()?;
        Some(FastConsts {
            pi: p.to_interval(),
            half_pi: hp.to_interval(),
            quarter_pi: p.scale(&Rational::pow2(-2)).to_interval(),
            p1,
            p2: hp.add_rational(&-&p1r).to_interval(),
        })
    })
    .as_ref()
}

fn ipt(x: f64) -> Interval {
    Interval::point(x)
}

fn imag(v: &Interval) -> f64 {
    v.lo.abs().max(v.hi.abs()) // arch: f64-ok (an upper bound of |v| over an enclosure, not a decision)
}

fn iclamp_unit(v: Interval) -> Interval {
    Interval::new(v.lo.max(-1.0), v.hi.min(1.0)).unwrap_or(v) // arch: f64-ok (intersects an enclosure with [-1, 1], which holds every sin/cos value)
}

/// Rigorous f64 enclosures `(sin θ, cos θ)` for finite `|θ| ≤ 10^6`
/// (`None` otherwise), using only outward-rounded `+ − × ÷`.
///
/// Reduction `r = θ − k·p1 − k·p2` where `p1` has 30 significant bits (so
/// `k·p1` is exact for `|k| < 2^21`) and `p2` encloses `π/2 − p1`; then the
/// Taylor series to degree 21 with the Lagrange remainder.
pub fn sin_cos_interval(theta: f64) -> Option<(Interval, Interval)> {
    let outside = !theta.is_finite() || theta.abs() > 1e6; // arch: f64-ok (domain screen; None is always valid)
    if outside {
        return None;
    }
    let c = fast()?;
    let k = (theta / std::f64::consts::FRAC_PI_2).round(); // arch: f64-ok (any integer k is a valid reduction; this one keeps |r| small)
    let r = (ipt(theta) - ipt(k * c.p1)) - ipt(k) * c.p2;
    let (mut s, mut co) = (ipt(0.0), ipt(0.0));
    let mut t = ipt(1.0);
    for n in 0..22u32 {
        match n % 4 {
            0 => co = co + t,
            1 => s = s + t,
            2 => co = co - t,
            _ => s = s - t,
        }
        t = (t * r).div(&ipt(f64::from(n + 1)));
    }
    let tail = imag(&t).next_up();
    let e = Interval::new(-tail, tail)?;
    let (s, co) = (s + e, co + e);
    let (s, co) = match (k as i64).rem_euclid(4) {
        0 => (s, co),
        1 => (co, -s),
        2 => (-s, -co),
        _ => (-co, s),
    };
    Some((iclamp_unit(s), iclamp_unit(co)))
}

/// Encloses `atan` over an interval by Taylor (24 terms) plus the bound
/// `|u|^(2N+1)/(2N+1)` (valid for every real `u`).
fn atan_series_iv(u: Interval) -> Interval {
    let u2 = u.square();
    let mut p = u;
    let mut sum = ipt(0.0);
    for k in 0..24u32 {
        let term = p.div(&ipt(f64::from(2 * k + 1)));
        sum = if k.is_multiple_of(2) {
            sum + term
        } else {
            sum - term
        };
        p = p * u2;
    }
    let tail = imag(&p.div(&ipt(49.0))).next_up();
    match Interval::new(-tail, tail) {
        Some(e) => sum + e,
        None => Interval::ENTIRE,
    }
}

/// `atan` over `t ⊆ [0, ~1]`: for larger `t`, `π/4 + atan((t−1)/(t+1))`.
fn atan_unit_iv(t: Interval, c: &FastConsts) -> Interval {
    let large = t.hi > 0.4; // arch: f64-ok (picks one of two valid formulas)
    if large {
        c.quarter_pi + atan_series_iv((t - ipt(1.0)).div(&(t + ipt(1.0))))
    } else {
        atan_series_iv(t)
    }
}

/// The angle in `[0, 2π)` of the exact f64 point `(a, b)`.
fn corner_angle(a: f64, b: f64, c: &FastConsts) -> Option<Interval> {
    let (sa, sb) = (ipt(a).sign()?, ipt(b).sign()?);
    let v = match (sa, sb) {
        (Sign::Zero, Sign::Zero) => return None,
        (Sign::Positive, Sign::Zero) => ipt(0.0),
        (Sign::Zero, Sign::Positive) => c.half_pi,
        (Sign::Negative, Sign::Zero) => c.pi,
        (Sign::Zero, Sign::Negative) => c.pi + c.half_pi,
        _ => {
            let (ax, by) = (ipt(a.abs()), ipt(b.abs()));
            // Either formula is valid; pick the one with the ratio ≤ 1.
            let flat = b.abs() <= a.abs(); // arch: f64-ok (picks one of two valid formulas)
            let base = if flat {
                atan_unit_iv(by.div(&ax), c)
            } else {
                c.half_pi - atan_unit_iv(ax.div(&by), c)
            };
            match (sa, sb) {
                (Sign::Positive, Sign::Positive) => base,
                (Sign::Negative, Sign::Positive) => c.pi - base,
                (Sign::Negative, _) => c.pi + base,
                _ => (c.pi + c.pi) - base,
            }
        }
    };
    Some(v)
}

/// A rigorous enclosure of the angles in `[0, 2π)` of all points of the box
/// `x × y`. `None` when an end is not finite, when the box contains the
/// origin, or when it meets the positive x-axis from below (the angle set
/// would wrap around 0).
pub fn angle_interval(x: Interval, y: Interval) -> Option<Interval> {
    let finite = [x.lo, x.hi, y.lo, y.hi].iter().all(|v| v.is_finite()); // arch: f64-ok (input screen; None is valid)
    let ordered = x.lo <= x.hi && y.lo <= y.hi; // arch: f64-ok (input screen; None is valid)
    if !finite || !ordered {
        return None;
    }
    if x.contains_zero() && y.contains_zero() {
        return None;
    }
    let wraps = y.lo < 0.0 && y.hi >= 0.0 && x.hi > 0.0; // arch: f64-ok (refuses wrapping boxes; None is valid)
    if wraps {
        return None;
    }
    let c = fast()?;
    // The box is convex, misses the origin and the branch cut: the extreme
    // angles are attained at corners.
    // A degenerate side (a point) repeats corners: each distinct corner is
    // evaluated once (the hull of a value with itself is that value).
    let same_x = x.lo.to_bits() == x.hi.to_bits(); // arch: f64-ok (identical bits only skip a repeated corner: same result)
    let same_y = y.lo.to_bits() == y.hi.to_bits(); // arch: f64-ok (identical bits only skip a repeated corner: same result)
    let mut acc: Option<Interval> = None;
    for (i, (a, b)) in [(x.lo, y.lo), (x.lo, y.hi), (x.hi, y.lo), (x.hi, y.hi)]
        .into_iter()
        .enumerate()
    {
        if (same_y && i % 2 == 1) || (same_x && i >= 2) {
            continue;
        }
        let v = corner_angle(a, b, c)?;
        acc = Some(match acc {
            Some(h) => h.hull(&v),
            None => v,
        });
    }
    acc
}
