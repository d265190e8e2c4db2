//! The common case of [`super::dir_enclosure`] in fixed-point integers.
//!
//! [`super::dir_enclosure`] computes `sin θ`, `cos θ` by
//! [`super::sin_cos_raw_fixed`] (integer sums on multiples of `2^-W`), then
//! takes them through rationals: the width test of [`super::certified`],
//! [`super::clamp_unit`], the quadrant map, [`RInterval::round_out`] and
//! the width and origin tests of `dir_enclosure`. Every one of those is an
//! exact operation on dyadic values `v / 2^W`, so here they are made on the
//! integers `v` themselves (shifts, compares, negation) and only the four
//! final corner coordinates become rationals. The values are the same
//! numbers, hence the same (canonical) rationals: [`dir_enclosure_fixed`]
//! returns bit for bit what the rational path returns, or `None` whenever
//! the rational path would not take its first attempt (then the caller runs
//! it). `tests.rs` compares the two on generated angles.

use dashu::base::PowerOfTwo;
use dashu::integer::IBig;

use super::super::dir::Dir;
use super::super::rational::Rational;
use super::{MAX_BITS, RInterval, extreme_corners, guard, half_pi_fixed, sin_cos_fixed_sums};

/// An interval `[lo, hi] / 2^W` of integers.
#[derive(Clone)]
struct Fixed {
    lo: IBig,
    hi: IBig,
}

impl Fixed {
    fn neg(&self) -> Fixed {
        Fixed {
            lo: -&self.hi,
            hi: -&self.lo,
        }
    }
    fn width(&self) -> IBig {
        &self.hi - &self.lo
    }
}

/// `⌊θ · 2^W⌋` for `θ = n/d` (the value of `(θ · 2^W).floor()`).
fn floor_scaled(theta: &Rational, big_w: u32) -> IBig {
    let (n, d) = (theta.numer(), theta.denom());
    if let Some(e) = d.trailing_zeros()
        && d.is_power_of_two()
    {
        return if (e as u64) <= u64::from(big_w) {
            n << (big_w as usize - e)
        } else {
            n >> (e - big_w as usize)
        };
    }
    let d = IBig::from(d.clone());
    let num = n << big_w as usize;
    // Floor division: IBig division truncates toward zero.
    let q = &num / &d;
    if num < IBig::ZERO && &q * &d != num {
        q - IBig::ONE
    } else {
        q
    }
}

/// The fixed-point reduction and series behind both `sin_cos_raw_fixed`
/// (the parent module) and [`dir_enclosure_fixed`] — one copy, so the two
/// stay bit for bit the same. For `0 < |θ| < 10^9` returns `(S, C, E, k, W)`
/// with `W = w + 48`, `r = θ − k·π/2`, `|r| ≤ 1` and
/// `sin r ∈ [S − E, S + E]·2^-W`, `cos r ∈ [C − E, C + E]·2^-W`.
///
/// `Θ = ⌊θ·2^W⌋` and `P` ([`half_pi_fixed`]) give
/// `r·2^W ∈ Θ − k·P + [0, 1) − k·[0, 2)` (either sign of `k`, within
/// `1 + 2|k|` units of `R = Θ − k·P`, added to `E`). Any integer `k` is a
/// valid reduction; `k` is the nearest one from an f64 estimate, so
/// `|r| ≤ π/4 + 2^-40 < 1` and the series applies (checked exactly:
/// `|R| ≤ 2^W`, else `None`). `|k| < 2^30`, so the reduction error stays
/// below `2^-(w+16)`.
pub(super) fn reduced_fixed_sums(theta: &Rational, w: u32) -> Option<(IBig, IBig, IBig, i64, u32)> {
    let tf = theta.to_f64();
    let in_range = tf.abs() < 1e9; // arch: f64-ok (domain screen; None falls back to the rational path)
    if !in_range {
        return None;
    }
    let k = (tf / std::f64::consts::FRAC_PI_2).round() as i64; // arch: f64-ok (any integer k is a valid reduction; this one keeps |r| small)
    let big_w = w + 48;
    let r = floor_scaled(theta, big_w) - IBig::from(k) * half_pi_fixed(big_w);
    let one = IBig::ONE << big_w as usize;
    if r > one || r < -&one {
        return None;
    }
    let (s, c, err) = sin_cos_fixed_sums(&r, big_w);
    let err = err + IBig::from(1 + 2 * k.unsigned_abs());
    Some((s, c, err, k, big_w))
}

/// `[(v − e), (v + e)]`, intersected with `[−2^W, 2^W]` when that leaves it
/// nonempty (as [`super::clamp_unit`]).
fn clamped(v: &IBig, e: &IBig, one: &IBig) -> Fixed {
    let (lo, hi) = (v - e, v + e);
    let minus_one = -one;
    let clo = if lo >= minus_one {
        lo.clone()
    } else {
        minus_one
    };
    let chi = if &hi <= one { hi.clone() } else { one.clone() };
    if clo <= chi {
        Fixed { lo: clo, hi: chi }
    } else {
        Fixed { lo, hi }
    }
}

/// The rational interval of `[⌊lo / 2^s⌋, ⌈hi / 2^s⌉] / 2^b` (a
/// [`RInterval::round_out`] to `b` bits of `[lo, hi] / 2^(b + s)`), with the
/// integer ends.
fn round_out(f: &Fixed, s: usize, b: u32) -> (RInterval, IBig, IBig) {
    let lo = &f.lo >> s;
    let hi = -((-&f.hi) >> s);
    let r = RInterval {
        lo: Rational::from_dyadic_ibig(lo.clone(), b),
        hi: Rational::from_dyadic_ibig(hi.clone(), b),
    };
    (r, lo, hi)
}

/// [`super::dir_enclosure`]'s result when its first attempt succeeds on the
/// fixed-point sums, `None` otherwise (never a different value).
pub(super) fn dir_enclosure_fixed(theta: &Rational, bits: u32) -> Option<(Dir, Dir)> {
    if theta.is_zero() || bits > MAX_BITS - 8 {
        return None;
    }
    // dir_enclosure's first attempt: sin_cos(θ, bits + 5), whose first
    // attempt is sin_cos_raw(θ, b1 + guard(b1)).
    let b1 = bits + 5;
    let w = b1 + guard(b1);
    // sin_cos_raw_fixed(θ, w), on integers: the same reduction and sums.
    let (s, c, err, k, big_w) = reduced_fixed_sums(theta, w)?;
    let one = IBig::ONE << big_w as usize;
    let (s, c) = (clamped(&s, &err, &one), clamped(&c, &err, &one));
    let (s, c) = match k.rem_euclid(4) {
        0 => (s, c),
        1 => (c, s.neg()),
        2 => (s.neg(), c.neg()),
        _ => (c.neg(), s),
    };
    // certified's width test: max width ≤ 2^-b1.
    let limit = IBig::ONE << (big_w - b1) as usize;
    if s.width() > limit || c.width() > limit {
        return None;
    }
    // dir_enclosure: round out to bits + 5 bits, width ≤ 2^-(bits+3).
    let b = bits + 5;
    let shift = (big_w - b) as usize;
    let (sr, slo, shi) = round_out(&s, shift, b);
    let (cr, clo, chi) = round_out(&c, shift, b);
    let four = IBig::from(4u8);
    if &shi - &slo > four || &chi - &clo > four {
        return None;
    }
    let zero = IBig::ZERO;
    if slo <= zero && shi >= zero && clo <= zero && chi >= zero {
        return None;
    }
    extreme_corners(&cr, &sr)
}
