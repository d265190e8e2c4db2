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
use super::fixed_sums::{Wide, sin_cos_fixed_sums_wide};
use super::{MAX_BITS, RInterval, extreme_corners, guard, half_pi_fixed, sin_cos_fixed_sums};

/// An interval `[lo, hi] / 2^W` of integers.
#[derive(Clone)]
struct Fixed {
    lo: IBig,
    hi: IBig,
}

impl Fixed {
    /// `−[lo, hi] = [−hi, −lo]` (the integers moved, signs flipped in place).
    fn neg(self) -> Fixed {
        Fixed {
            lo: -self.hi,
            hi: -self.lo,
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
    let (r, k, big_w) = reduced_argument(theta, w)?;
    let (s, c, err) = sin_cos_fixed_sums(&r, big_w);
    let err = err + IBig::from(1 + 2 * k.unsigned_abs());
    Some((s, c, err, k, big_w))
}

/// The reduction of [`reduced_fixed_sums`]: `(R, k, W)` with
/// `R = ⌊θ·2^W⌋ − k·P`, `|R| ≤ 2^W` (else `None`).
fn reduced_argument(theta: &Rational, w: u32) -> Option<(IBig, i64, u32)> {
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
    Some((r, k, big_w))
}

/// `[(v − e), (v + e)]`, intersected with `[−2^W, 2^W]` when that leaves it
/// nonempty (as [`super::clamp_unit`]).
fn clamped(v: &IBig, e: &IBig, one: &IBig) -> Fixed {
    let (lo, hi) = (v - e, v + e);
    let minus_one = -one;
    let (lo_in, hi_in) = (lo >= minus_one, &hi <= one);
    // The clamped ends `max(lo, −1)`, `min(hi, 1)` in order? (`e ≥ 0`, so
    // `lo ≤ hi`; `−1 ≤ 1`.)
    let ordered = match (lo_in, hi_in) {
        (true, true) | (false, false) => true,
        (true, false) => &lo <= one,
        (false, true) => minus_one <= hi,
    };
    if ordered {
        Fixed {
            lo: if lo_in { lo } else { minus_one },
            hi: if hi_in { hi } else { one.clone() },
        }
    } else {
        Fixed { lo, hi }
    }
}

/// The integer ends `[⌊lo / 2^s⌋, ⌈hi / 2^s⌉]` of a
/// [`RInterval::round_out`] to `b` bits of `[lo, hi] / 2^(b + s)`.
fn round_out(f: Fixed, s: usize) -> Fixed {
    Fixed {
        lo: f.lo >> s,
        hi: -((-f.hi) >> s),
    }
}

/// The rational interval `[lo, hi] / 2^b`.
fn dyadic_interval(f: Fixed, b: u32) -> RInterval {
    RInterval {
        lo: Rational::from_dyadic_ibig(f.lo, b),
        hi: Rational::from_dyadic_ibig(f.hi, b),
    }
}

/// [`super::dir_enclosure`]'s result when its first attempt succeeds on the
/// fixed-point sums, `None` otherwise (never a different value): by
/// [`dir_enclosure_small`] when its ranges hold (precisions up to 114
/// bits), else on big integers ([`dir_enclosure_fixed_big`]).
pub(super) fn dir_enclosure_fixed(theta: &Rational, bits: u32) -> Option<(Dir, Dir)> {
    dir_enclosure_small(theta, bits).or_else(|| dir_enclosure_fixed_big(theta, bits))
}

/// [`dir_enclosure_fixed`] on big integers throughout (any precision; the
/// reference for [`dir_enclosure_small`]).
fn dir_enclosure_fixed_big(theta: &Rational, bits: u32) -> Option<(Dir, Dir)> {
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
    let (s, c) = (round_out(s, shift), round_out(c, shift));
    let four = IBig::from(4u8);
    if s.width() > four || c.width() > four {
        return None;
    }
    let zero = IBig::ZERO;
    if s.lo <= zero && s.hi >= zero && c.lo <= zero && c.hi >= zero {
        return None;
    }
    extreme_corners(&dyadic_interval(c, b), &dyadic_interval(s, b))
}

/// A fixed-point value `q·2^sh + r` with `0 ≤ r < 2^sh` (`sh < 127`): the
/// integer part `q` after a floor shift by `sh` and the remainder. Every
/// operation [`dir_enclosure_small`] needs (adding or subtracting a small
/// error, comparing, negating, the floor and ceiling shifts) is exact on
/// this form, so it decides as the big-integer path does on `q·2^sh + r`.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Split {
    q: i128,
    r: u128,
}

impl Split {
    /// `x + e` for `0 ≤ e < 2^sh`.
    fn add(self, e: u128, sh: u32) -> Option<Split> {
        let r = self.r + e;
        Some(if r >> sh != 0 {
            Split {
                q: self.q.checked_add(1)?,
                r: r - (1u128 << sh),
            }
        } else {
            Split { q: self.q, r }
        })
    }
    /// `x − e` for `0 ≤ e < 2^sh`.
    fn sub(self, e: u128, sh: u32) -> Option<Split> {
        Some(if self.r >= e {
            Split {
                q: self.q,
                r: self.r - e,
            }
        } else {
            Split {
                q: self.q.checked_sub(1)?,
                r: self.r + (1u128 << sh) - e,
            }
        })
    }
    /// `−x`.
    fn neg(self, sh: u32) -> Option<Split> {
        Some(if self.r == 0 {
            Split {
                q: self.q.checked_neg()?,
                r: 0,
            }
        } else {
            Split {
                q: self.q.checked_neg()?.checked_sub(1)?,
                r: (1u128 << sh) - self.r,
            }
        })
    }
    /// `⌈x / 2^sh⌉`.
    fn ceil(self) -> Option<i128> {
        if self.r == 0 {
            Some(self.q)
        } else {
            self.q.checked_add(1)
        }
    }
}

/// Bits `at .. at + 128` of the natural number with limbs `m`.
fn bits_at(m: &[u64], at: u32) -> u128 {
    let (w, b) = ((at / 64) as usize, at % 64);
    let get = |i: usize| u128::from(m.get(i).copied().unwrap_or(0));
    let lo = get(w) | (get(w + 1) << 64);
    if b == 0 {
        lo
    } else {
        (lo >> b) | (get(w + 2) << (128 - b))
    }
}

/// The [`Split`] form of a [`Wide`] value at `sh` bits, `None` when its
/// integer part does not fit in 125 bits.
fn split(v: &Wide, sh: u32) -> Option<Split> {
    let top = v
        .mag
        .iter()
        .rposition(|&x| x != 0)
        .map_or(0, |i| 64 * i as u32 + (64 - v.mag[i].leading_zeros()));
    if top > sh + 125 {
        return None;
    }
    let q = bits_at(&v.mag, sh) as i128;
    let r = bits_at(&v.mag, 0) & ((1u128 << sh) - 1);
    Some(if !v.neg {
        Split { q, r }
    } else if r == 0 {
        Split { q: -q, r: 0 }
    } else {
        Split {
            q: -q - 1,
            r: (1u128 << sh) - r,
        }
    })
}

/// [`clamped`] on [`Split`] values: `[v − e, v + e]` intersected with
/// `[−one, one]` when that leaves it nonempty.
fn clamped_split(v: Split, e: u128, one: Split, sh: u32) -> Option<(Split, Split)> {
    let (lo, hi) = (v.sub(e, sh)?, v.add(e, sh)?);
    let minus_one = one.neg(sh)?;
    let (lo_in, hi_in) = (lo >= minus_one, hi <= one);
    let ordered = match (lo_in, hi_in) {
        (true, true) | (false, false) => true,
        (true, false) => lo <= one,
        (false, true) => minus_one <= hi,
    };
    Some(if ordered {
        (
            if lo_in { lo } else { minus_one },
            if hi_in { hi } else { one },
        )
    } else {
        (lo, hi)
    })
}

/// `−[lo, hi] = [−hi, −lo]`.
fn neg_split((lo, hi): (Split, Split), sh: u32) -> Option<(Split, Split)> {
    Some((hi.neg(sh)?, lo.neg(sh)?))
}

/// `hi − lo > 2^sh`?
fn wider_than_unit((lo, hi): (Split, Split)) -> bool {
    // hi − lo = (hi.q − lo.q)·2^sh + (hi.r − lo.r), and |hi.r − lo.r| < 2^sh.
    let dq = hi.q - lo.q;
    dq > 1 || (dq == 1 && hi.r > lo.r)
}

/// [`dir_enclosure_fixed`] with the sums kept on limbs and every step after
/// them on [`Split`] values: the same integers and decisions (each
/// operation is exact), with four small big integers at the end. `None`
/// when a value leaves the ranges this form holds (the caller then runs
/// [`dir_enclosure_fixed`]) or when [`dir_enclosure_fixed`] is `None`.
pub(super) fn dir_enclosure_small(theta: &Rational, bits: u32) -> Option<(Dir, Dir)> {
    if theta.is_zero() || bits > MAX_BITS - 8 {
        return None;
    }
    let b1 = bits + 5;
    let w = b1 + guard(b1);
    let (r, k, big_w) = reduced_argument(theta, w)?;
    let (s, c, err) = sin_cos_fixed_sums_wide(&r, big_w)?;
    let err = u128::from(err) + u128::from(1 + 2 * k.unsigned_abs());
    // The round-out shift `W − b` with `b = b1`; the width limit of
    // `certified` is `2^(W − b1)`, one unit of that shift.
    let b = b1;
    let sh = big_w - b;
    if sh >= 126 || b >= 120 || err >> sh != 0 {
        return None;
    }
    let one = Split {
        q: 1i128 << b,
        r: 0,
    };
    let (s, c) = (
        clamped_split(split(&s, sh)?, err, one, sh)?,
        clamped_split(split(&c, sh)?, err, one, sh)?,
    );
    let (s, c) = match k.rem_euclid(4) {
        0 => (s, c),
        1 => (c, neg_split(s, sh)?),
        2 => (neg_split(s, sh)?, neg_split(c, sh)?),
        _ => (neg_split(c, sh)?, s),
    };
    if wider_than_unit(s) || wider_than_unit(c) {
        return None;
    }
    let (slo, shi, clo, chi) = (s.0.q, s.1.ceil()?, c.0.q, c.1.ceil()?);
    if shi - slo > 4 || chi - clo > 4 {
        return None;
    }
    if slo <= 0 && shi >= 0 && clo <= 0 && chi >= 0 {
        return None;
    }
    let at = |v: i128| Rational::from_dyadic_ibig(IBig::from(v), b);
    extreme_corners(
        &RInterval {
            lo: at(clo),
            hi: at(chi),
        },
        &RInterval {
            lo: at(slo),
            hi: at(shi),
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Same directions, same coordinates (bit for bit).
    fn same(a: &Option<(Dir, Dir)>, b: &Option<(Dir, Dir)>) -> bool {
        match (a, b) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                a.0.x() == b.0.x() && a.0.y() == b.0.y() && a.1.x() == b.1.x() && a.1.y() == b.1.y()
            }
            _ => false,
        }
    }

    /// Angles near the quadrant boundaries `kπ/2` (sin or cos near 0 or
    /// ±1: the clamps and the quadrant map), dyadic like a plan's `Δ`.
    fn near_quadrant_ends() -> impl Strategy<Value = Rational> {
        (-40i32..40, -60i32..-1, -1000i64..1000).prop_map(|(k, e, m)| {
            let base = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let t = Rational::from_f64(base).unwrap();
            &t + &Rational::from_dyadic(m, e)
        })
    }

    fn angles() -> impl Strategy<Value = Rational> {
        prop_oneof![
            (-1_000_000i64..1_000_000, 1i64..100_000)
                .prop_map(|(n, d)| Rational::from_frac(n, d).unwrap()),
            (-7.0f64..7.0).prop_map(|a| Rational::from_f64(a).unwrap()),
            (-1e8f64..1e8).prop_map(|a| Rational::from_f64(a).unwrap()),
            (any::<i64>(), -120i32..0).prop_map(|(n, e)| Rational::from_dyadic(n, e)),
            near_quadrant_ends(),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(384))]

        /// The `i128` route gives exactly the big-integer route's enclosure
        /// whenever it answers, and the rational path's whenever the
        /// big-integer route does.
        #[test]
        fn small_route_is_the_big_integer_route(
            theta in angles(),
            bits in prop::sample::select(vec![1u32, 2, 8, 31, 64, 65, 100, 114, 115, 128]),
        ) {
            let small = dir_enclosure_small(&theta, bits);
            let big = dir_enclosure_fixed_big(&theta, bits);
            if small.is_some() {
                prop_assert!(same(&small, &big), "θ={theta:?} bits={bits}");
            }
            if big.is_some() {
                let rational = Some(super::super::dir_enclosure_rational(&theta, bits));
                prop_assert!(same(&big, &rational), "θ={theta:?} bits={bits}");
            }
            prop_assert!(same(&dir_enclosure_fixed(&theta, bits), &big));
        }
    }

    /// The `i128` route answers for the rotations a plan's landings take
    /// (64 bits, `|Δ|` up to a few turns), and declines beyond 114 bits.
    #[test]
    fn small_route_is_taken_at_the_landing_precision() {
        for (n, e) in [
            (3i64, -2),
            (-7, -1),
            (12_345_678_901, -40),
            (1, -50),
            (-25, 0),
        ] {
            let theta = Rational::from_dyadic(n, e);
            let small = dir_enclosure_small(&theta, 64);
            assert!(small.is_some(), "θ = {theta:?}");
            assert!(same(&small, &dir_enclosure_fixed_big(&theta, 64)));
            assert!(dir_enclosure_small(&theta, 128).is_none());
        }
    }
}
