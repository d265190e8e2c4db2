//! The angle of an exact vector, enclosed in 64-bit fixed point: the
//! cheap certified route of the checker's reported numbers (per-step
//! margins and final orientations), replacing the exact rational series of
//! [`super::angle_of`] there.
//!
//! Every quantity below is an integer multiple of `2^-64` and is carried as
//! a pair of integers `(lo, hi)` with `lo·2^-64 ≤ true value ≤ hi·2^-64`:
//! a product or quotient of non-negative bounds is rounded down for `lo`
//! and up for `hi`, so each pair encloses its true value by construction.
//!
//! **Route.** For a nonzero vector `(x, y)` (rational coordinates; only the
//! ratio `t = min(|x|,|y|) / max(|x|,|y|) ∈ [0, 1]` and the signs matter):
//! 1. `T = ⌊t·2^64⌋` by one exact integer division, so `t ∈ [T, T+1]·2^-64`
//!    (a point when the division is exact). `T` depends on the direction
//!    only, not on the vector representing it: every caller holding the
//!    same direction (certify with `mech`'s vectors, check with its own)
//!    gets the same enclosure, bit for bit.
//! 2. `atan t`: for `t ≤ 2/5` (`T ≤ ⌊2^64·2/5⌋`) the Taylor series at `u = t`;
//!    otherwise `atan t = π/4 − atan u` with `u = (1−t)/(1+t) < 3/7`
//!    (decreasing in `t`, so its bounds come from the other ends of `t`'s).
//! 3. The series `Σ (−1)^k u^(2k+1)/(2k+1)` for `0 ≤ u < 3/7 < 1`: the
//!    powers `u^(2k+1)` are bounded by the recurrences
//!    `P_lo ← ⌊P_lo·U2_lo / 2^64⌋`, `P_hi ← ⌈P_hi·U2_hi / 2^64⌉` from
//!    `U2_lo = ⌊U_lo²/2^64⌋`, `U2_hi = ⌈U_hi²/2^64⌉`; each term is
//!    `[⌊P_lo/(2k+1)⌋, ⌈P_hi/(2k+1)⌉]`, added with its sign (the upper bound of
//!    a subtracted term goes into the lower sum). The series alternates with
//!    decreasing terms (`0 ≤ u ≤ 1`), so after the term `k` the remainder is
//!    at most `u^(2k+3)/(2k+3) ≤ ⌈P_hi/(2k+3)⌉` (with `P_hi` already
//!    advanced) in magnitude; the loop stops once that bound is at most one
//!    unit and adds it on both sides.
//! 4. Octant and quadrant: `a = atan t` (or `π/2 − atan t` when `|y| > |x|`)
//!    is the angle of `(|x|, |y|)` in `[0, π/2]`; the angle of `(x, y)` is
//!    `a`, `π − a`, `π + a` or `2π − a` (each sign case exactly once), with
//!    `π` enclosed as `[Π_lo, Π_hi]`, in practice `[⌊π·2^64⌋, ⌊π·2^64⌋ + 1]` (from the cached rational
//!    [`super::pi`]) and `m·π/4` as `[⌊m·Π_lo/4⌋, ⌈m·Π_hi/4⌉]`.
//!
//! **Width.** The powers' bounds stay within a few units of each other
//! (each step multiplies the previous spread by `u² < 1/5` and adds at most
//! two units), each term adds at most a few units, at most 27 terms run,
//! and `π` contributes at most 8 units: the enclosure is at most
//! [`WIDTH_LOG2`] wide (`2^-52`; the tests check it against the rational
//! route, which is also the oracle for containment).
//!
//! On the positive x-axis the result is exactly `[0, 0]`.

use std::sync::OnceLock;

use dashu::base::{DivRem, UnsignedAbs};
use dashu::integer::{IBig, UBig};

use super::{RInterval, pi};
use crate::exact::Rational;

/// Fraction bits of the fixed point.
pub const FRAC_BITS: u32 = 64;

/// Every enclosure made here is at most `2^WIDTH_LOG2` wide (radians).
pub const WIDTH_LOG2: i32 = -52;

const ONE: u128 = 1 << FRAC_BITS;

/// `⌊2^64 · 2/5⌋`: the largest `T` summed directly.
const DIRECT_MAX: u128 = (ONE * 2) / 5;

/// `⌈a / d⌉` for `d > 0`.
fn div_ceil(a: u128, d: u128) -> u128 {
    a.div_ceil(d)
}

/// `[⌊π·2^64⌋, ⌊π·2^64⌋ + 1]` (computed once from the rational enclosure).
fn pi_fixed() -> (u128, u128) {
    static PI: OnceLock<(u128, u128)> = OnceLock::new();
    *PI.get_or_init(|| {
        let p = pi(FRAC_BITS + 8);
        let scale = Rational::pow2(FRAC_BITS as i32);
        // π·2^64 < 2^66: both ends fit; `lo` rounded down, `hi` up.
        let lo = (&p.lo * &scale).floor();
        let hi = -(-&(&p.hi * &scale)).floor();
        // (Both conversions succeed; the fallbacks 0 and 4·2^64 are still
        // bounds of π·2^64.)
        let lo = u128::try_from(lo.unsigned_abs()).unwrap_or(0);
        let hi = u128::try_from(hi.unsigned_abs()).unwrap_or(4 * ONE);
        // At 72 bits `hi ≤ lo + 1`, so [lo, lo + 1] still contains π·2^64.
        (lo, hi.max(lo + 1))
    })
}

/// Bounds `(lo, hi)` of `m·π/4 · 2^64`.
fn pi_quarters(m: u128) -> (i128, i128) {
    let (lo, hi) = pi_fixed();
    ((m * lo / 4) as i128, div_ceil(m * hi, 4) as i128)
}

/// Bounds of `atan(u)·2^64` over `u ∈ [ulo, uhi]·2^-64`, `0 ≤ ulo ≤ uhi`,
/// `uhi·2^-64 < 1/2` (see the module doc, step 3).
fn atan_series(ulo: u128, uhi: u128) -> (i128, i128) {
    let (u2lo, u2hi) = ((ulo * ulo) >> FRAC_BITS, div_ceil(uhi * uhi, ONE));
    let (mut plo, mut phi) = (ulo, uhi);
    let (mut slo, mut shi) = (0i128, 0i128);
    let mut k: u128 = 0;
    loop {
        let d = 2 * k + 1;
        let (tlo, thi) = ((plo / d) as i128, div_ceil(phi, d) as i128);
        if k.is_multiple_of(2) {
            slo += tlo;
            shi += thi;
        } else {
            slo -= thi;
            shi -= tlo;
        }
        plo = (plo * u2lo) >> FRAC_BITS;
        phi = div_ceil(phi * u2hi, ONE);
        let r = div_ceil(phi, d + 2) as i128;
        if r <= 1 {
            return (slo - r, shi + r);
        }
        k += 1;
    }
}

/// Bounds of `atan(t)·2^64` for `t ∈ [T, T + exact?0:1]·2^-64 ⊆ [0, 1]`.
fn atan_unit(t: u128, exact: bool) -> (i128, i128) {
    let t_hi = if exact { t } else { t + 1 };
    if t <= DIRECT_MAX {
        return atan_series(t, t_hi);
    }
    // u = (1 − t)/(1 + t), decreasing in t: its lower bound from t_hi.
    let ulo = ((ONE - t_hi.min(ONE)) << FRAC_BITS) / (ONE + t_hi);
    let uhi = div_ceil((ONE - t) << FRAC_BITS, ONE + t);
    let (alo, ahi) = atan_series(ulo, uhi);
    let (qlo, qhi) = pi_quarters(1);
    (qlo - ahi, qhi - alo)
}

/// `⌊min·2^64 / max⌋` and whether the division is exact, for `min ≤ max`,
/// `max > 0`.
fn ratio_fixed(min: &UBig, max: &UBig) -> (u128, bool) {
    if let (Ok(a), Ok(b)) = (u64::try_from(min), u64::try_from(max)) {
        let n = u128::from(a) << FRAC_BITS;
        let (q, r) = (n / u128::from(b), n % u128::from(b));
        return (q, r == 0);
    }
    let (q, r) = (min << FRAC_BITS as usize).div_rem(max);
    // q ≤ 2^64 since min ≤ max.
    (u128::try_from(&q).unwrap_or(ONE), r.is_zero())
}

/// Bounds `(lo, hi)` of the angle in `[0, 2π)` of the integer vector
/// `(x, y)`, in units of `2^-64`; `None` for the zero vector.
pub fn angle_fixed_integer(x: &IBig, y: &IBig) -> Option<(i128, i128)> {
    let (ax, ay) = (x.unsigned_abs(), y.unsigned_abs());
    if ax.is_zero() && ay.is_zero() {
        return None;
    }
    let steep = ay > ax;
    let (t, exact) = if steep {
        ratio_fixed(&ax, &ay)
    } else {
        ratio_fixed(&ay, &ax)
    };
    let (blo, bhi) = atan_unit(t, exact);
    // a: the angle of (|x|, |y|) in [0, π/2].
    let (alo, ahi) = if steep {
        let (qlo, qhi) = pi_quarters(2);
        (qlo - bhi, qhi - blo)
    } else {
        (blo, bhi)
    };
    let (alo, ahi) = (alo.max(0), ahi.max(0));
    let (xpos, xneg) = (*x > IBig::ZERO, *x < IBig::ZERO);
    let (ypos, yneg) = (*y > IBig::ZERO, *y < IBig::ZERO);
    Some(if xpos && !yneg {
        (alo, ahi)
    } else if !xpos && ypos {
        let (plo, phi) = pi_quarters(4);
        (plo - ahi, phi - alo)
    } else if xneg && !ypos {
        let (plo, phi) = pi_quarters(4);
        (plo + alo, phi + ahi)
    } else {
        let (plo, phi) = pi_quarters(8);
        (plo - ahi, phi - alo)
    })
}

/// `f` of the integer vector `(X, Y)`, a positive multiple of the rational
/// vector `(x, y)` (the numerators over a shared denominator, else each
/// coordinate times the other's denominator).
fn with_integer_vector<R>(x: &Rational, y: &Rational, f: impl FnOnce(&IBig, &IBig) -> R) -> R {
    let (dx, dy) = (x.denom(), y.denom());
    if dx == dy {
        f(x.numer(), y.numer())
    } else {
        f(
            &(x.numer() * IBig::from(dy.clone())),
            &(y.numer() * IBig::from(dx.clone())),
        )
    }
}

/// `v·2^-64` as a rational.
fn fixed_to_rational(v: i128) -> Rational {
    Rational::from_big(IBig::from(v), IBig::from(ONE)).unwrap_or(Rational::ZERO)
}

/// A certified enclosure (ends multiples of `2^-64`, width at most
/// `2^WIDTH_LOG2`) of the angle in `[0, 2π)` of the vector `(x, y)`;
/// `None` for the zero vector. A function of the direction only.
pub fn angle_fixed(x: &Rational, y: &Rational) -> Option<RInterval> {
    let (lo, hi) = with_integer_vector(x, y, angle_fixed_integer)?;
    Some(RInterval {
        lo: fixed_to_rational(lo),
        hi: fixed_to_rational(hi),
    })
}

/// A certified lower bound, in `[0, 2π)` and a multiple of `2^-64`, on the
/// angle of the vector `(x, y)`; `0` for the zero vector. A function of the
/// direction only.
pub fn angle_lower_fixed(x: &Rational, y: &Rational) -> Rational {
    match with_integer_vector(x, y, angle_fixed_integer) {
        Some((lo, _)) if lo > 0 => fixed_to_rational(lo),
        _ => Rational::ZERO,
    }
}

/// `π` enclosed as `[⌊π·2^64⌋, ⌊π·2^64⌋ + 1]·2^-64` (the `π` of
/// [`angle_fixed`]).
pub fn pi_fixed_interval() -> RInterval {
    let (lo, hi) = pi_fixed();
    RInterval {
        lo: fixed_to_rational(lo as i128),
        hi: fixed_to_rational(hi as i128),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::enclosure::angle_of;
    use proptest::prelude::*;

    /// The rational route (oracle) at 160 bits inside the fixed enclosure,
    /// which is at most `2^WIDTH_LOG2` wide.
    fn contains_oracle(x: &Rational, y: &Rational) -> Result<(), TestCaseError> {
        let fixed = angle_fixed(x, y).expect("nonzero");
        let oracle = angle_of(x, y, 160).expect("nonzero");
        prop_assert!(
            fixed.lo <= oracle.lo && oracle.hi <= fixed.hi,
            "({x}, {y}): fixed [{}, {}] vs oracle [{}, {}]",
            fixed.lo.to_f64(),
            fixed.hi.to_f64(),
            oracle.lo.to_f64(),
            oracle.hi.to_f64()
        );
        prop_assert!(
            &fixed.hi - &fixed.lo <= Rational::pow2(WIDTH_LOG2),
            "({x}, {y}): width {}",
            (&fixed.hi - &fixed.lo).to_f64()
        );
        let lower = angle_lower_fixed(x, y);
        prop_assert!(lower <= oracle.lo && lower >= Rational::ZERO);
        Ok(())
    }

    fn big(m: i64, shift: u32) -> Rational {
        &Rational::from_int(m) * &Rational::pow2(shift as i32)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        #[test]
        fn fixed_angle_encloses_the_rational_route_small_vectors(
            x in -1000i64..1000, y in -1000i64..1000, dx in 1i64..50, dy in 1i64..50,
        ) {
            prop_assume!(x != 0 || y != 0);
            let (x, y) = (Rational::from_frac(x, dx).unwrap(), Rational::from_frac(y, dy).unwrap());
            contains_oracle(&x, &y)?;
        }

        #[test]
        fn fixed_angle_encloses_the_rational_route_big_vectors(
            x in proptest::num::i64::ANY, y in proptest::num::i64::ANY,
            sx in 0u32..160, sy in 0u32..160,
        ) {
            prop_assume!(x != 0 || y != 0);
            contains_oracle(&big(x, sx), &big(y, sy))?;
        }

        #[test]
        fn fixed_angle_is_a_function_of_the_direction(
            x in -100_000i64..100_000, y in -100_000i64..100_000, s in 1i64..1_000_000, d in 1i64..1000,
        ) {
            prop_assume!(x != 0 || y != 0);
            let (x, y) = (Rational::from_int(x), Rational::from_int(y));
            let f = Rational::from_frac(s, d).unwrap();
            prop_assert_eq!(angle_fixed(&x, &y), angle_fixed(&(&x * &f), &(&y * &f)));
        }
    }

    /// Axes, diagonals, the branch point `t = 2/5`, near-axis vectors on
    /// both sides of every axis.
    #[test]
    fn fixed_angle_on_axes_diagonals_and_branch_points() {
        let r = Rational::from_int;
        assert_eq!(
            angle_fixed(&r(5), &r(0)),
            Some(RInterval::point(Rational::ZERO))
        );
        assert_eq!(angle_fixed(&r(0), &r(0)), None);
        assert_eq!(angle_lower_fixed(&r(0), &r(0)), Rational::ZERO);
        let tiny = Rational::pow2(-200);
        let one = r(1);
        let m1 = r(-1);
        for (x, y) in [
            (r(0), r(3)),
            (r(-2), r(0)),
            (r(0), r(-7)),
            (r(1), r(1)),
            (r(-1), r(1)),
            (r(-1), r(-1)),
            (r(1), r(-1)),
            (r(5), r(2)),
            (r(-5), r(2)),
            (r(2), r(5)),
            (one.clone(), tiny.clone()),
            (one.clone(), -&tiny),
            (m1.clone(), tiny.clone()),
            (m1.clone(), -&tiny),
            (tiny.clone(), one.clone()),
            (-&tiny, one.clone()),
            (tiny.clone(), m1.clone()),
            (-&tiny, m1.clone()),
        ] {
            contains_oracle(&x, &y).unwrap();
        }
        let p = pi_fixed_interval();
        let o = pi(128);
        assert!(p.lo <= o.lo && o.hi <= p.hi);
    }
}
