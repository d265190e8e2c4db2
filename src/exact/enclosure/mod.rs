//! Certified enclosures of π, atan, angles, sin and cos; no libm result is
//! trusted.
//!
//! Exact path: series summed in interval arithmetic on dyadic rationals,
//! every intermediate rounded *outward* to a multiple of `2^-w`
//! ([`RInterval::round_out`]), truncation error added explicitly (integral
//! bound for atan, Lagrange bound for sin/cos). Public functions retry with
//! more guard bits until the enclosure is at most `2^-bits` wide.
//! * π: Machin, `π = 16·atan(1/5) − 4·atan(1/239)`, cached.
//! * atan: odd symmetry, `atan(x) = π/2 − atan(1/x)` for `x > 1`, halving
//!   `atan(x) = 2·atan(x / (1 + √(1+x²)))` (the map is increasing, so each end
//!   is bounded with a directed integer square root) down to `x ≤ 1/8`, Taylor.
//! * sin/cos: `θ = k·π/2 + r` (π precise enough for `k`), Taylor at the
//!   midpoint of `r` plus its radius (both functions are 1-Lipschitz).
//!
//! The f64 fast path ([`sin_cos_interval`], [`angle_interval`]) uses only
//! outward-rounded [`Interval`] operations; raw f64 comparisons there only
//! pick between formulas that are all valid, or screen input.

use std::sync::Mutex;

use dashu::base::{BitTest, SquareRoot};
use dashu::integer::{IBig, UBig};
use dashu::rational::RBig;

use super::dir::Dir;
use super::interval::Interval;
use super::predicates::Sign;
use super::rational::Rational;

/// Precision requests above this many bits are clamped to it.
pub const MAX_BITS: u32 = 1 << 20;

/// A closed interval `[lo, hi]` with exact rational ends (`lo ≤ hi`).
///
/// The fields are public for convenience; the constructors keep `lo ≤ hi`,
/// and every method stays panic-free (though meaningless) if it is broken.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RInterval {
    /// Lower end.
    pub lo: Rational,
    /// Upper end.
    pub hi: Rational,
}

/// `[lo, hi]` without a check (internal).
fn ri(lo: Rational, hi: Rational) -> RInterval {
    RInterval { lo, hi }
}

impl RInterval {
    /// `[lo, hi]`, or `None` when `lo > hi`.
    pub fn new(lo: Rational, hi: Rational) -> Option<Self> {
        (lo <= hi).then_some(RInterval { lo, hi })
    }

    /// `[x, x]`.
    pub fn point(x: Rational) -> Self {
        ri(x.clone(), x)
    }

    /// The smallest interval containing `a` and `b` (given in any order).
    pub fn spanning(a: Rational, b: Rational) -> Self {
        if a <= b { ri(a, b) } else { ri(b, a) }
    }

    /// `hi − lo`.
    pub fn width(&self) -> Rational {
        &self.hi - &self.lo
    }

    /// `lo ≤ x ≤ hi`.
    pub fn contains(&self, x: &Rational) -> bool {
        &self.lo <= x && x <= &self.hi
    }

    /// `other ⊆ self`.
    pub fn contains_interval(&self, other: &RInterval) -> bool {
        self.lo <= other.lo && other.hi <= self.hi
    }

    /// `(lo + hi) / 2`, exactly.
    pub fn mid(&self) -> Rational {
        (&self.lo + &self.hi) * half()
    }

    /// `max(|lo|, |hi|)`: an upper bound of `|x|` over the interval.
    pub fn mag(&self) -> Rational {
        Rational::max(&self.lo.abs(), &self.hi.abs())
    }

    /// The interval shifted by `r`.
    pub fn add_rational(&self, r: &Rational) -> Self {
        ri(&self.lo + r, &self.hi + r)
    }

    /// The interval multiplied by the rational `r` (ends swap when `r < 0`).
    pub fn scale(&self, r: &Rational) -> Self {
        RInterval::spanning(&self.lo * r, &self.hi * r)
    }

    /// `{a / b : a ∈ self, b ∈ divisor}` for a divisor that is certainly
    /// positive (`divisor.lo > 0`; `None` otherwise): exact, the ends are
    /// quotients of ends (`self.lo / divisor.hi` or `self.lo / divisor.lo`
    /// below, mirrored above, by the signs of `self`'s ends).
    pub fn div_positive(&self, divisor: &RInterval) -> Option<Self> {
        if divisor.lo.sign() != Sign::Positive {
            return None;
        }
        let lo_den = if self.lo.sign() == Sign::Negative {
            &divisor.lo
        } else {
            &divisor.hi
        };
        let hi_den = if self.hi.sign() == Sign::Negative {
            &divisor.hi
        } else {
            &divisor.lo
        };
        Some(ri(&self.lo / lo_den, &self.hi / hi_den))
    }

    /// `{x²}` over the interval (tight: `[0, …]` when it straddles zero).
    pub fn square(&self) -> Self {
        let a = self.lo.square();
        let b = self.hi.square();
        if self.lo.sign() != Sign::Positive && self.hi.sign() != Sign::Negative {
            ri(Rational::ZERO, Rational::max(&a, &b))
        } else {
            RInterval::spanning(a, b)
        }
    }

    /// `[lo − r, hi + r]` (for `r ≥ 0`).
    pub fn widen(&self, r: &Rational) -> Self {
        ri(&self.lo - r, &self.hi + r)
    }

    /// Convex hull.
    pub fn hull(&self, other: &RInterval) -> Self {
        ri(
            Rational::min(&self.lo, &other.lo),
            Rational::max(&self.hi, &other.hi),
        )
    }

    /// Intersection, `None` when disjoint.
    pub fn intersect(&self, other: &RInterval) -> Option<Self> {
        RInterval::new(
            Rational::max(&self.lo, &other.lo),
            Rational::min(&self.hi, &other.hi),
        )
    }

    /// The ends rounded outward to multiples of `2^-bits` (keeps the numbers
    /// small; the result contains `self`).
    pub fn round_out(&self, bits: u32) -> Self {
        let b = bits.min(MAX_BITS + 256);
        ri(self.lo.floor_dyadic(b), self.hi.ceil_dyadic(b))
    }

    /// An outward-rounded f64 pair `(lo', hi')` with `lo' ≤ lo` and `hi ≤ hi'`.
    pub fn to_f64_pair(&self) -> (f64, f64) {
        (self.lo.enclosure().lo, self.hi.enclosure().hi)
    }

    /// The outward-rounded f64 [`Interval`] containing `self`.
    pub fn to_interval(&self) -> Interval {
        let (lo, hi) = self.to_f64_pair();
        Interval::new(lo, hi).unwrap_or(Interval::ENTIRE)
    }

    /// Every point is `> 0`.
    pub fn strictly_positive(&self) -> bool {
        self.lo.sign() == Sign::Positive
    }

    /// Every point is `< 0`.
    pub fn strictly_negative(&self) -> bool {
        self.hi.sign() == Sign::Negative
    }

    /// The common sign of every point, when there is one.
    pub fn sign(&self) -> Option<Sign> {
        if self.strictly_positive() {
            Some(Sign::Positive)
        } else if self.strictly_negative() {
            Some(Sign::Negative)
        } else if self.lo.is_zero() && self.hi.is_zero() {
            Some(Sign::Zero)
        } else {
            None
        }
    }
}

impl std::ops::Add<&RInterval> for &RInterval {
    type Output = RInterval;
    fn add(self, r: &RInterval) -> RInterval {
        ri(&self.lo + &r.lo, &self.hi + &r.hi)
    }
}

impl std::ops::Sub<&RInterval> for &RInterval {
    type Output = RInterval;
    fn sub(self, r: &RInterval) -> RInterval {
        ri(&self.lo - &r.hi, &self.hi - &r.lo)
    }
}

impl std::ops::Neg for &RInterval {
    type Output = RInterval;
    fn neg(self) -> RInterval {
        ri(-&self.hi, -&self.lo)
    }
}

impl std::ops::Mul<&RInterval> for &RInterval {
    type Output = RInterval;
    fn mul(self, r: &RInterval) -> RInterval {
        let c = [
            &self.lo * &r.lo,
            &self.lo * &r.hi,
            &self.hi * &r.lo,
            &self.hi * &r.hi,
        ];
        let mut lo = c[0].clone();
        let mut hi = c[0].clone();
        for v in &c[1..] {
            lo = Rational::min(&lo, v);
            hi = Rational::max(&hi, v);
        }
        RInterval { lo, hi }
    }
}

fn half() -> Rational {
    Rational::pow2(-1)
}

/// `2^-bits` (bits already clamped).
fn ulp(bits: u32) -> Rational {
    Rational::pow2(-(bits.min(MAX_BITS + 1024) as i32))
}

/// `1/n` for `n ≥ 1`.
fn inv(n: u64) -> Rational {
    Rational(RBig::from_parts(IBig::ONE, UBig::from(n.max(1))))
}

fn from_ibig(n: IBig) -> Rational {
    Rational(RBig::from_parts(n, UBig::ONE))
}

/// Guard bits for a first attempt at `bits`.
fn guard(bits: u32) -> u32 {
    16 + 2 * (32 - bits.leading_zeros())
}

/// Runs `f(w)` with growing working precision `w` until `width` of the
/// result is at most `2^-bits` (the last attempt, still a valid enclosure, is
/// returned in any case).
fn certified<T>(bits: u32, f: impl Fn(u32) -> T, width: impl Fn(&T) -> Rational) -> T {
    let bits = bits.min(MAX_BITS + 8);
    let mut g = guard(bits);
    let mut best = f(bits + g);
    for _ in 0..6 {
        if width(&best) <= ulp(bits) {
            break;
        }
        g *= 2;
        best = f(bits + g);
    }
    best
}

/// `⌊√r · 2^w⌋ / 2^w ≤ √r` for `r ≥ 0` (0 for negative `r`).
fn sqrt_down(r: &Rational, w: u32) -> Rational {
    let s = (r * &Rational::pow2(2 * w as i32)).floor();
    if s < IBig::ZERO {
        return Rational::ZERO;
    }
    let t = UBig::try_from(s).unwrap_or(UBig::ZERO).sqrt();
    from_ibig(IBig::from(t)) * ulp(w)
}

/// An upper bound of `√r` (`r ≥ 0`), within `2^-w`.
fn sqrt_up(r: &Rational, w: u32) -> Rational {
    let c = -(-(r * &Rational::pow2(2 * w as i32))).floor();
    let c = UBig::try_from(c).unwrap_or(UBig::ZERO);
    from_ibig(IBig::from(c.sqrt() + UBig::ONE)) * ulp(w)
}

/// An enclosure of `√x` at most `2^-bits` wide (exact when `x` is the square
/// of a rational); `None` for `x < 0`.
pub fn sqrt(x: &Rational, bits: u32) -> Option<RInterval> {
    if x.sign() == Sign::Negative {
        return None;
    }
    let (n, d) = (UBig::try_from(x.numer().clone()).ok()?, x.denom().clone());
    let (rn, rd) = (n.sqrt(), d.sqrt());
    if &rn * &rn == n && &rd * &rd == d {
        return Some(RInterval::point(Rational::from_big(
            IBig::from(rn),
            IBig::from(rd),
        )?));
    }
    // Both directed roots are within 2·2^-w of √x.
    let w = bits.min(MAX_BITS) + 2;
    Some(ri(sqrt_down(x, w), sqrt_up(x, w)))
}

/// Encloses `{atan(x) : x ∈ u}` by the Taylor series, rounding to `2^-w`.
/// The remainder after `N` terms is at most `|x|^(2N+1)/(2N+1)` for every
/// real `x` (integral form), so the result is valid for any `u`; it is
/// efficient for `|u| ≤ 1/2`.
fn atan_series(u: &RInterval, w: u32) -> RInterval {
    // Round 8 bits below the stopping threshold so that rounded powers can
    // actually fall below it.
    let eps = ulp(w);
    let w = w + 8;
    let u2 = u.square().round_out(w);
    let mut p = u.round_out(w);
    let mut sum = RInterval::point(Rational::ZERO);
    let cap = 4 * u64::from(w) + 64;
    let mut k: u64 = 0;
    loop {
        let term = p.scale(&inv(2 * k + 1)).round_out(w);
        sum = if k.is_multiple_of(2) {
            &sum + &term
        } else {
            &sum - &term
        };
        p = (&p * &u2).round_out(w);
        let tail = p.mag() * inv(2 * k + 3);
        if tail <= eps || k >= cap {
            return sum.widen(&tail).round_out(w);
        }
        k += 1;
    }
}

/// Encloses `atan(x)` for `0 ≤ x ≤ 1`.
fn atan_unit(x: &Rational, w: u32) -> RInterval {
    let mut lo = Rational::max(&x.floor_dyadic(w), &Rational::ZERO);
    let mut hi = x.ceil_dyadic(w);
    let eighth = Rational::pow2(-3);
    let mut h = 0;
    // y = x / (1 + √(1 + x²)) is increasing in x and atan(x) = 2·atan(y).
    while hi > eighth && h < 4 {
        let dl = Rational::ONE + sqrt_up(&(Rational::ONE + lo.square()), w);
        let dh = Rational::ONE + sqrt_down(&(Rational::ONE + hi.square()), w);
        lo = (&lo / &dl).floor_dyadic(w);
        hi = (&hi / &dh).ceil_dyadic(w);
        h += 1;
    }
    atan_series(&RInterval { lo, hi }, w).scale(&Rational::pow2(h))
}

/// Encloses `atan(x)` for any rational `x`, precision about `2^-w`.
fn atan_raw(x: &Rational, w: u32) -> RInterval {
    match x.sign() {
        Sign::Zero => RInterval::point(Rational::ZERO),
        Sign::Negative => -&atan_raw(&-x, w),
        Sign::Positive => {
            if x <= &Rational::ONE {
                atan_unit(x, w)
            } else {
                let r = x.recip().unwrap_or(Rational::ONE);
                &pi(w).scale(&half()) - &atan_unit(&r, w)
            }
        }
    }
}

fn pi_raw(w: u32) -> RInterval {
    let a = atan_series(&RInterval::point(inv(5)).round_out(w), w);
    let b = atan_series(&RInterval::point(inv(239)).round_out(w), w);
    &a.scale(&Rational::from_int(16)) - &b.scale(&Rational::from_int(4))
}

static PI_CACHE: Mutex<Option<(u32, RInterval)>> = Mutex::new(None);

/// An enclosure of π at most `2^-bits` wide (ends are dyadic).
///
/// The most precise enclosure computed so far is cached; requests at lower
/// precision are served from it, rounded outward.
pub fn pi(bits: u32) -> RInterval {
    let bits = bits.min(MAX_BITS);
    let need = bits + 1;
    let cached = PI_CACHE.lock().ok().and_then(|g| {
        g.as_ref()
            .filter(|(b, _)| *b >= need)
            .map(|(_, v)| v.clone())
    });
    let fine = match cached {
        Some(v) => v,
        None => {
            let v = certified(need, pi_raw, RInterval::width);
            if let Ok(mut g) = PI_CACHE.lock()
                && g.as_ref().is_none_or(|(b, _)| *b < need)
            {
                *g = Some((need, v.clone()));
            }
            v
        }
    };
    // Width ≤ 2^-(bits+1) plus at most 2^-(bits+2) per end.
    fine.round_out(bits + 2)
}

/// An enclosure of `atan(x)` at most `2^-bits` wide, for any rational `x`.
/// `atan(0) = [0, 0]` exactly.
pub fn atan(x: &Rational, bits: u32) -> RInterval {
    let v = certified(bits, |w| atan_raw(x, w), RInterval::width);
    // 0 < atan(x) < x for x > 0 (odd for x < 0): valid tightening.
    match x.sign() {
        Sign::Zero => RInterval::point(Rational::ZERO),
        Sign::Positive => ri(
            Rational::max(&v.lo, &Rational::ZERO),
            Rational::min(&v.hi, x),
        ),
        Sign::Negative => ri(
            Rational::max(&v.lo, x),
            Rational::min(&v.hi, &Rational::ZERO),
        ),
    }
}

/// An enclosure, at most `2^-bits` wide, of the angle of the vector `(x, y)`
/// in `[0, 2π)`; `None` for the zero vector. On the axes the result is exact
/// (`[0, 0]`) or an enclosure of `π/2`, `π`, `3π/2`.
pub fn angle_of(x: &Rational, y: &Rational, bits: u32) -> Option<RInterval> {
    let b = bits.min(MAX_BITS) + 3;
    let quarter = |k: i64| pi(b).scale(&(Rational::from_int(k) * half()));
    let v = match (x.sign(), y.sign()) {
        (Sign::Zero, Sign::Zero) => return None,
        (Sign::Positive, Sign::Zero) => RInterval::point(Rational::ZERO),
        (Sign::Zero, Sign::Positive) => quarter(1),
        (Sign::Negative, Sign::Zero) => quarter(2),
        (Sign::Zero, Sign::Negative) => quarter(3),
        (sx, sy) => {
            // base = atan(|y|/|x|) ∈ (0, π/2); x ≠ 0 here.
            let base = atan(&(y.abs() / x.abs()), b);
            match (sx, sy) {
                (Sign::Positive, Sign::Positive) => base,
                (Sign::Negative, Sign::Positive) => &quarter(2) - &base,
                (Sign::Negative, _) => &quarter(2) + &base,
                _ => &quarter(4) - &base,
            }
        }
    };
    Some(v)
}

/// [`angle_of`] for an exact direction (never the zero vector).
pub fn angle_of_dir(d: &Dir, bits: u32) -> RInterval {
    // A `Dir` is nonzero by construction; the fallback is the whole range.
    angle_of(d.x(), d.y(), bits).unwrap_or_else(|| ri(Rational::ZERO, Rational::from_int(7)))
}

/// Fixed-point Taylor sums for `m = R/2^W` with `|R| ≤ 2^W` (so `|m| ≤ 1`):
/// integers `(S, C, E)` with `|sin m − S/2^W| ≤ E/2^W` and the same for cos.
///
/// The terms are computed on `|m|` (all non-negative, so every floor is a
/// truncation): `t₀ = 2^W`, `tₙ = ⌊⌊tₙ₋₁·|R| / 2^W⌋ / n⌋`, which equals
/// `⌊tₙ₋₁·|R| / (n·2^W)⌋`. With `τₙ = |m|ⁿ/n!·2^W` the error obeys
/// `eₙ ≤ eₙ₋₁·|m|/n + 1`, so `eₙ < 2` for all `n` (`e₀ = 0`; `eₙ₋₁ < 2`,
/// `|m| ≤ 1`, `n ≥ 2` give `eₙ < 2`). Summing `N` terms errs by less than
/// `2N` units; the Lagrange remainder of the rest is at most
/// `|m|^N/N! ≤ t_N + 2` units. `sin` is odd: its sum takes the sign of `R`.
fn sin_cos_fixed_sums(r: &IBig, big_w: u32) -> (IBig, IBig, IBig) {
    fixed_sums::sin_cos_fixed_sums_limbs(r, big_w)
        .unwrap_or_else(|| sin_cos_fixed_sums_big(r, big_w))
}

/// [`sin_cos_fixed_sums`] on big integers (any width; the reference for
/// [`fixed_sums::sin_cos_fixed_sums_limbs`]).
fn sin_cos_fixed_sums_big(r: &IBig, big_w: u32) -> (IBig, IBig, IBig) {
    let neg = *r < IBig::ZERO;
    let mag: UBig = if neg {
        (-r).try_into().unwrap_or_default()
    } else {
        r.clone().try_into().unwrap_or_default()
    };
    let (mut s, mut c) = (IBig::ZERO, IBig::ZERO);
    let mut t = UBig::ONE << big_w as usize;
    let mut n: u64 = 0;
    loop {
        match n % 4 {
            0 => c += IBig::from(t.clone()),
            1 => s += IBig::from(t.clone()),
            2 => c -= IBig::from(t.clone()),
            _ => s -= IBig::from(t.clone()),
        }
        n += 1;
        t = ((&t * &mag) >> big_w as usize) / UBig::from(n);
        if (t <= UBig::ONE && n > 2) || n > u64::from(big_w) * 4 + 64 {
            break;
        }
    }
    let err = IBig::from(2 * n + 2) + IBig::from(t);
    if neg {
        s = -s;
    }
    (s, c, err)
}

/// Taylor sums of `sin m`, `cos m` for a dyadic `|m| ≤ 1` in fixed-point
/// integer arithmetic ([`sin_cos_fixed_sums`]), or `None` when `m` is not
/// such a number.
fn sin_cos_series_fixed(m: &Rational, w: u32) -> Option<(RInterval, RInterval)> {
    if m.abs() > Rational::ONE || !m.is_dyadic() {
        return None;
    }
    let den_bits = m.denom().bit_len() as u32 - 1; // denominator = 2^den_bits
    let big_w = (w + 16).max(den_bits);
    let r = m.numer() * (IBig::ONE << (big_w - den_bits) as usize);
    let (s, c, err) = sin_cos_fixed_sums(&r, big_w);
    let at = |v: &IBig| {
        ri(
            Rational::from_dyadic_ibig(v - &err, big_w),
            Rational::from_dyadic_ibig(v + &err, big_w),
        )
    };
    Some((at(&s), at(&c)))
}

thread_local! {
    /// `(W, P)` with `π/2 · 2^W ∈ [P, P + 2)`, for the last `W` used.
    static HALF_PI_FIXED: std::cell::RefCell<Option<(u32, IBig)>> = const { std::cell::RefCell::new(None) };
}

/// `P` with `π/2 · 2^W ∈ [P, P + 2)`.
fn half_pi_fixed(big_w: u32) -> IBig {
    if let Some(p) = HALF_PI_FIXED.with(|c| {
        c.borrow()
            .as_ref()
            .filter(|(w, _)| *w == big_w)
            .map(|(_, p)| p.clone())
    }) {
        return p;
    }
    // hp = [lo, hi] with hi − lo ≤ 2^-(W+1): ⌊lo·2^W⌋ ≤ π/2·2^W < lo·2^W + 1/2 + 1.
    let hp = pi(big_w + 2).scale(&half());
    let p = (&hp.lo * &Rational::pow2(big_w as i32)).floor();
    HALF_PI_FIXED.with(|c| *c.borrow_mut() = Some((big_w, p.clone())));
    p
}

/// `sin θ`, `cos θ` entirely in fixed point for `0 < |θ| < 10^9`: the
/// reduction `r = θ − k·π/2` and the series are integer operations on
/// multiples of `2^-W` ([`dir_fixed::reduced_fixed_sums`], shared with the
/// rotation enclosure's fast path). `None` outside that range.
fn sin_cos_raw_fixed(theta: &Rational, w: u32) -> Option<(RInterval, RInterval)> {
    let (s, c, err, k, big_w) = dir_fixed::reduced_fixed_sums(theta, w)?;
    let at = |v: &IBig| {
        clamp_unit(ri(
            Rational::from_dyadic_ibig(v - &err, big_w),
            Rational::from_dyadic_ibig(v + &err, big_w),
        ))
    };
    let (s, c) = (at(&s), at(&c));
    // sin(r + qπ/2), cos(r + qπ/2).
    Some(match k.rem_euclid(4) {
        0 => (s, c),
        1 => (c, -&s),
        2 => (-&s, -&c),
        _ => (-&c, s),
    })
}

/// Taylor sums of `sin m`, `cos m` at a rational point, rounded to `2^-w`,
/// with the Lagrange remainder `|m|^n/n!` added to both.
fn sin_cos_series(m: &Rational, w: u32) -> (RInterval, RInterval) {
    if let Some(v) = sin_cos_series_fixed(m, w) {
        return v;
    }
    let zero = RInterval::point(Rational::ZERO);
    let (mut s, mut c) = (zero.clone(), zero);
    let mut t = RInterval::point(Rational::ONE);
    let eps = ulp(w);
    let w = w + 8;
    let cap = 8 * u64::from(w) + 64 + m.bit_size() as u64 * 8;
    let mut n: u64 = 0;
    loop {
        match n % 4 {
            0 => c = &c + &t,
            1 => s = &s + &t,
            2 => c = &c - &t,
            _ => s = &s - &t,
        }
        n += 1;
        t = t.scale(&(m * &inv(n))).round_out(w);
        let tail = t.mag();
        if (tail <= eps && n > 2) || n >= cap {
            return (s.widen(&tail).round_out(w), c.widen(&tail).round_out(w));
        }
    }
}

fn clamp_unit(v: RInterval) -> RInterval {
    let one = Rational::ONE;
    let lo = Rational::max(&v.lo, &-&one);
    let hi = Rational::min(&v.hi, &one);
    RInterval::new(lo, hi).unwrap_or(v)
}

fn sin_cos_raw(theta: &Rational, w: u32) -> (RInterval, RInterval) {
    if theta.is_zero() {
        return (
            RInterval::point(Rational::ZERO),
            RInterval::point(Rational::ONE),
        );
    }
    if let Some(v) = sin_cos_raw_fixed(theta, w) {
        return v;
    }
    let mag = theta.abs().floor();
    let mag_bits = UBig::try_from(mag).map(|u| u.bit_len()).unwrap_or(0) as u32;
    let hp = pi((w + mag_bits + 4).min(MAX_BITS)).scale(&half());
    // Any integer k is valid; the nearest one keeps |r| ≤ π/4 (about).
    let mid = hp.mid();
    let k = match mid.sign() {
        Sign::Positive => (theta / &mid + half()).floor(),
        _ => IBig::ZERO,
    };
    let q = i64::try_from(((&k % IBig::from(4)) + IBig::from(4)) % IBig::from(4)).unwrap_or(0);
    let r = (&RInterval::point(theta.clone()) - &hp.scale(&from_ibig(k))).round_out(w);
    let m = r.mid();
    let rad = &r.hi - &m;
    let (s, c) = sin_cos_series(&m, w);
    let (s, c) = (s.widen(&rad), c.widen(&rad));
    // sin(r + qπ/2), cos(r + qπ/2).
    let (s, c) = match q {
        0 => (s, c),
        1 => (c, -&s),
        2 => (-&s, -&c),
        _ => (-&c, s),
    };
    (clamp_unit(s), clamp_unit(c))
}

/// Enclosures `(sin θ, cos θ)`, each at most `2^-bits` wide, for any
/// rational `θ`. `θ = 0` gives the exact `([0, 0], [1, 1])`.
pub fn sin_cos(theta: &Rational, bits: u32) -> (RInterval, RInterval) {
    let width = |v: &(RInterval, RInterval)| Rational::max(&v.0.width(), &v.1.width());
    certified(bits.min(MAX_BITS), |w| sin_cos_raw(theta, w), width)
}

/// The angularly extreme corners `(clockwise-most, counter-clockwise-most)`
/// of a box `[x.lo, x.hi] × [y.lo, y.hi]` that does not contain the origin
/// and spans an angle below π/2, chosen by sign rules instead of angle
/// comparisons (the corners are far closer together than an f64 can tell
/// apart, so comparing them would always take the exact fallback).
///
/// With `φ = atan2(y, x)` taken continuously near the box, `∂φ/∂x = −y/r²`
/// and `∂φ/∂y = x/r²`. When `x` has one sign on the box, `φ` is monotone in
/// `y` (increasing for `x > 0`), which fixes the extreme `y` for every `x`;
/// at that `y` the sign of `y` fixes the extreme `x`. When `x` changes sign,
/// `y` has one sign on the box (it does not contain the origin), which fixes
/// the extreme `x` first and then, by the sign of that `x`, the extreme `y`.
/// `y = 0` at the chosen `y` makes `φ` constant in `x` (either `x` is extreme).
fn extreme_corners(x: &RInterval, y: &RInterval) -> Option<(Dir, Dir)> {
    let pos = |r: &Rational| r.sign() == Sign::Positive;
    let neg = |r: &Rational| r.sign() == Sign::Negative;
    // x for the extreme at height yv: maximise φ ⇒ small x when yv > 0.
    let x_for = |yv: &Rational, maximise: bool| -> Rational {
        let small_x = if maximise { !neg(yv) } else { neg(yv) };
        if small_x { x.lo.clone() } else { x.hi.clone() }
    };
    let y_for = |xv: &Rational, maximise: bool| -> Rational {
        let large_y = if maximise { !neg(xv) } else { neg(xv) };
        if large_y { y.hi.clone() } else { y.lo.clone() }
    };
    let corner = |maximise: bool| -> Option<Dir> {
        if pos(&x.lo) || neg(&x.hi) {
            // x of one sign: y first.
            let yv = if pos(&x.lo) == maximise {
                y.hi.clone()
            } else {
                y.lo.clone()
            };
            let xv = x_for(&yv, maximise);
            Dir::new(xv, yv)
        } else if pos(&y.lo) || neg(&y.hi) {
            // y of one sign: x first.
            let above = pos(&y.lo);
            let xv = if above == maximise {
                x.lo.clone()
            } else {
                x.hi.clone()
            };
            let yv = y_for(&xv, maximise);
            Dir::new(xv, yv)
        } else {
            None
        }
    };
    Some((corner(false)?, corner(true)?))
}

/// Two exact directions `(lo, hi)` with `angle(lo) < θ < angle(hi)` strictly
/// (counter-clockwise, modulo 2π), both within `2^-bits` rad of `θ`.
///
/// For `θ ≠ 0`, `cos θ` and `sin θ` are irrational (Lindemann), so the point
/// `(cos θ, sin θ)` lies in the interior of its rational enclosing box, whose
/// angularly extreme corners therefore bracket `θ` strictly. `θ = 0` is
/// handled separately: `lo = (1, −ε)`, `hi = (1, ε)` with `ε = 2^-(bits+1)`.
pub fn dir_enclosure(theta: &Rational, bits: u32) -> (Dir, Dir) {
    let bits = bits.min(MAX_BITS);
    if let Some(v) = dir_fixed::dir_enclosure_fixed(theta, bits) {
        return v;
    }
    dir_enclosure_rational(theta, bits)
}

/// [`dir_enclosure`] through rational intervals (every attempt; the
/// reference for [`dir_fixed::dir_enclosure_fixed`]).
fn dir_enclosure_rational(theta: &Rational, bits: u32) -> (Dir, Dir) {
    if theta.is_zero() {
        let e = ulp(bits + 1);
        let lo = Dir::new(Rational::ONE, -&e);
        let hi = Dir::new(Rational::ONE, e);
        if let (Some(lo), Some(hi)) = (lo, hi) {
            return (lo, hi);
        }
    }
    let mut extra = 3;
    for _ in 0..8 {
        // Box sides ≤ 2^-(bits+3): the corners are within (π/2)·√2·2^-(bits+3) < 2^-bits rad.
        // The box is first rounded outward to dyadics of bits + 5 bits (it
        // still contains the point, and each side grows by at most 2^-(bits+4)),
        // which keeps the corner coordinates short.
        let (s, c) = sin_cos(theta, bits + extra + 2);
        let (s, c) = (s.round_out(bits + 5), c.round_out(bits + 5));
        let small = s.width() <= ulp(bits + 3) && c.width() <= ulp(bits + 3);
        let zero = Rational::ZERO;
        if small
            && !(s.contains(&zero) && c.contains(&zero))
            && let Some((lo, hi)) = extreme_corners(&c, &s)
        {
            return (lo, hi);
        }
        extra *= 2;
    }
    // Unreachable in practice (the enclosures converge); keeps the function total.
    (Dir::zero(), Dir::zero())
}

pub use super::enclosure_f64::{angle_interval, sin_cos_interval};

pub mod angle_fixed;
mod dir_fixed;
mod fixed_sums;

#[cfg(test)]
mod tests;
