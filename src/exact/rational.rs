//! Exact rational numbers: a newtype over `dashu`'s `RBig`.
//!
//! Every decision in `certify` and `check` is made on these (or on an
//! [`Interval`](super::Interval) that provably encloses them). Parsing accepts
//! the exact strings of the file formats (`"0.1"`, `"-3/7"`, `"1e-3"`) and
//! f64 values are converted by their exact binary value.

use dashu::base::{Approximation, BitTest, PowerOfTwo, Sign as DSign, UnsignedAbs};
use dashu::integer::{IBig, UBig};
use dashu::rational::RBig;
use std::fmt;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

use super::interval::Interval;
use super::predicates::Sign;

/// An exact rational number.
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Rational(pub(crate) RBig);

/// Why a string is not an exact number.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ParseRationalError {
    /// The text is empty.
    #[error("empty number")]
    Empty,
    /// The text is not a decimal, a fraction `p/q`, or a number in exponent notation.
    #[error("'{0}' is not an exact number (write e.g. \"0.1\", \"-3/7\", \"2.5e-3\")")]
    Malformed(String),
    /// A fraction with zero denominator.
    #[error("'{0}' has a zero denominator")]
    ZeroDenominator(String),
    /// The exponent is too large to represent sensibly.
    #[error("'{0}' has an exponent outside ±4000")]
    ExponentTooLarge(String),
    /// More significant decimal digits than [`MAX_DECIMAL_DIGITS`].
    #[error(
        "'{text}…' has {digits} significant digits; at most {limit} are accepted (about 4096 bits; write the number as an exact fraction p/q)"
    )]
    TooManyDigits {
        /// The start of the text.
        text: String,
        /// Its significant digits.
        digits: usize,
        /// [`MAX_DECIMAL_DIGITS`].
        limit: usize,
    },
}

/// Most significant decimal digits [`Rational::parse`] accepts in one decimal
/// (leading zeros of the integer part and trailing zeros of the fraction do
/// not count): 1240 digits ≈ 4119 bits, just over the crate's largest number
/// limit (`io::number::MAX_NUMBER_BITS` = 4096). The bound also keeps the
/// reduction of the parsed fraction away from dashu-int 0.4.3's
/// divide-and-conquer division, which panics ("not enough memory allocated")
/// on some gcds of ~13 000-bit operands (found by `fuzz/part_json`).
pub const MAX_DECIMAL_DIGITS: usize = 1240;

impl Rational {
    /// Zero.
    pub const ZERO: Rational = Rational(RBig::ZERO);
    /// One.
    pub const ONE: Rational = Rational(RBig::ONE);

    /// The integer `n`.
    pub fn from_ibig(n: IBig) -> Self {
        Rational(RBig::from(n))
    }

    /// The natural number `n`.
    pub fn from_ubig(n: UBig) -> Self {
        Rational(RBig::from(IBig::from(n)))
    }

    /// The integer `n`.
    pub fn from_int(n: i64) -> Self {
        Rational(RBig::from(n))
    }

    /// `p / q`; `None` when `q == 0`.
    pub fn from_frac(p: i64, q: i64) -> Option<Self> {
        if q == 0 {
            return None;
        }
        Some(Rational(RBig::from_parts_signed(
            IBig::from(p),
            IBig::from(q),
        )))
    }

    /// The exact binary value of a finite f64; `None` for NaN or ±∞.
    pub fn from_f64(x: f64) -> Option<Self> {
        RBig::try_from(x).ok().map(Rational)
    }

    /// Build from big-integer parts (`den != 0`).
    pub fn from_big(num: IBig, den: IBig) -> Option<Self> {
        if den == IBig::ZERO {
            return None;
        }
        Some(Rational(RBig::from_parts_signed(num, den)))
    }

    /// `n · 2^e` exactly.
    pub fn from_dyadic(n: i64, e: i32) -> Self {
        let two = UBig::from(1u8) << (e.unsigned_abs() as usize);
        if e >= 0 {
            Rational(RBig::from_parts(IBig::from(n) * IBig::from(two), UBig::ONE))
        } else {
            Rational(RBig::from_parts(IBig::from(n), two))
        }
    }

    /// The inner `RBig`.
    pub fn as_rbig(&self) -> &RBig {
        &self.0
    }

    /// The reduced numerator.
    pub fn numer(&self) -> &IBig {
        self.0.numerator()
    }

    /// The reduced (positive) denominator.
    pub fn denom(&self) -> &UBig {
        self.0.denominator()
    }

    /// Sign of the value.
    pub fn sign(&self) -> Sign {
        if self.0.is_zero() {
            Sign::Zero
        } else if self.0.sign() == DSign::Negative {
            Sign::Negative
        } else {
            Sign::Positive
        }
    }

    /// `true` when the value is zero.
    pub fn is_zero(&self) -> bool {
        self.0.is_zero()
    }

    /// Absolute value.
    pub fn abs(&self) -> Self {
        if self.sign() == Sign::Negative {
            -self.clone()
        } else {
            self.clone()
        }
    }

    /// Largest integer `≤ self`.
    pub fn floor(&self) -> IBig {
        self.0.floor()
    }

    /// The bit length of numerator plus denominator, the size measure the
    /// input limits use.
    pub fn bit_size(&self) -> usize {
        self.0.numerator().clone().unsigned_abs().bit_len() + self.0.denominator().bit_len()
    }

    /// Nearest f64 (ties to even). For humans and for the fast path only.
    pub fn to_f64(&self) -> f64 {
        match self.0.to_f64() {
            // arch: f64-ok (matches on exactness of the conversion, not on a value)
            Approximation::Exact(v) => v,
            Approximation::Inexact(v, _) => v,
        }
    }

    /// `Some(v)` when the value is exactly the f64 `v`.
    pub fn to_f64_exact(&self) -> Option<f64> {
        match self.0.to_f64() {
            // arch: f64-ok (matches on exactness of the conversion, not on a value)
            Approximation::Exact(v) => Some(v),
            Approximation::Inexact(..) => None,
        }
    }

    /// A rigorous f64 enclosure of the value.
    ///
    /// Fast path: the numerator and the denominator are each rounded to f64
    /// (cheap: only their top bits are read) and divided with outward
    /// rounding, a few ulps wide. When either part overflows f64, the
    /// correctly rounded quotient (a long division) is used instead.
    pub fn enclosure(&self) -> Interval {
        let (n, d) = (self.0.numerator(), self.0.denominator());
        let (sign, nw) = n.as_sign_words();
        if let Some((nlo, nhi)) = magnitude_bounds(nw) {
            let ni = match sign {
                DSign::Positive => Interval::new_unchecked(nlo, nhi),
                DSign::Negative => Interval::new_unchecked(-nhi, -nlo),
            };
            if d.is_one() {
                return ni;
            }
            if let Some((dlo, dhi)) = magnitude_bounds(d.as_words()) {
                // A denominator is at least 1, so its bounds are positive.
                let q = ni.div_by_positive(&Interval::new_unchecked(dlo, dhi));
                if q.lo.is_finite() && q.hi.is_finite() {
                    // arch: f64-ok (screens the fast path)
                    return q;
                }
            }
        }
        self.enclosure_rounded()
    }

    /// The enclosure from the correctly rounded quotient (one ulp each side).
    ///
    /// The conversion's `Exact` claim is not trusted: dashu 0.4.3 reports
    /// `2^128 − 1` as exactly `2^128` (see the test
    /// `dashu_exact_claim_is_not_trusted`), so the result is always widened.
    fn enclosure_rounded(&self) -> Interval {
        let v = match self.0.to_f64() {
            // arch: f64-ok (takes the rounded value; always widened below)
            Approximation::Exact(v) | Approximation::Inexact(v, _) => v,
        };
        // Round-to-nearest: the true value is within one ulp of `v`.
        Interval::new_unchecked(v.next_down(), v.next_up())
    }

    /// `self²`.
    pub fn square(&self) -> Self {
        self * self
    }

    /// Reciprocal; `None` for zero.
    pub fn recip(&self) -> Option<Self> {
        if self.is_zero() {
            None
        } else {
            Some(Rational(RBig::ONE / &self.0))
        }
    }

    /// The smaller of two values.
    pub fn min(a: &Self, b: &Self) -> Self {
        if a <= b { a.clone() } else { b.clone() }
    }

    /// The larger of two values.
    pub fn max(a: &Self, b: &Self) -> Self {
        if a >= b { a.clone() } else { b.clone() }
    }

    /// `n / 2^bits`.
    pub fn from_dyadic_ibig(n: IBig, bits: u32) -> Self {
        Rational(RBig::from_parts(n, UBig::ONE << bits as usize))
    }

    /// `2^e` for any integer `e`.
    pub fn pow2(e: i32) -> Self {
        Self::from_dyadic(1, e)
    }

    /// Integer power (`e ≥ 0`).
    pub fn powi(&self, e: u32) -> Self {
        let mut acc = Rational::ONE;
        for _ in 0..e {
            acc = &acc * self;
        }
        acc
    }

    /// Round down to a multiple of `2^-bits` (a dyadic lower bound).
    pub fn floor_dyadic(&self, bits: u32) -> Self {
        if self.is_multiple_of_pow2(bits) {
            return self.clone();
        }
        let scaled = self * &Rational::pow2(bits as i32);
        Rational(RBig::from_parts(scaled.floor(), UBig::ONE)) * Rational::pow2(-(bits as i32))
    }

    /// Round up to a multiple of `2^-bits` (a dyadic upper bound).
    pub fn ceil_dyadic(&self, bits: u32) -> Self {
        if self.is_multiple_of_pow2(bits) {
            return self.clone();
        }
        let scaled = self * &Rational::pow2(bits as i32);
        Rational(RBig::from_parts(scaled.0.ceil(), UBig::ONE)) * Rational::pow2(-(bits as i32))
    }

    /// A multiple of `2^-bits` (denominator `2^e`, `e ≤ bits`): rounds to itself.
    fn is_multiple_of_pow2(&self, bits: u32) -> bool {
        let d = self.0.denominator();
        d.is_power_of_two() && d.trailing_zeros().is_some_and(|e| e <= bits as usize)
    }

    /// `true` when the denominator is a power of two.
    pub fn is_dyadic(&self) -> bool {
        self.0.denominator().is_power_of_two()
    }

    /// Parse an exact number: integer, decimal, exponent notation, or `p/q`
    /// (each part an integer or decimal).
    pub fn parse(text: &str) -> Result<Self, ParseRationalError> {
        let t = text.trim();
        if t.is_empty() {
            return Err(ParseRationalError::Empty);
        }
        if let Some((p, q)) = t.split_once('/') {
            // Two integers of at most 38 digits (an f64's exact value
            // `n/2^k` is usually written so): one reduction of `p/q`
            // instead of two parses and a division (the same value).
            if let (Some(pi), Some(qi)) = (small_integer(p.trim()), small_integer(q.trim())) {
                if qi == 0 {
                    return Err(ParseRationalError::ZeroDenominator(text.to_string()));
                }
                return Ok(
                    Rational::from_big(IBig::from(pi), IBig::from(qi)).unwrap_or(Rational::ZERO)
                );
            }
            let p = parse_decimal(p.trim(), text)?;
            let q = parse_decimal(q.trim(), text)?;
            if q.is_zero() {
                return Err(ParseRationalError::ZeroDenominator(text.to_string()));
            }
            return Ok(&p / &q);
        }
        parse_decimal(t, text)
    }

    /// Exact text: `"p/q"` or an integer (dashu's `Display` of the reduced
    /// fraction; numerators and denominators that fit 128 bits are written
    /// by `core`'s integer formatting, several times faster and the same
    /// text — `exact::rational::tests::exact_string_fast_path_is_dashus_text`).
    pub fn to_exact_string(&self) -> String {
        let (n, d) = (self.0.numerator(), self.0.denominator());
        match (i128::try_from(n), u128::try_from(d)) {
            (Ok(n), Ok(1)) => n.to_string(),
            (Ok(n), Ok(d)) => format!("{n}/{d}"),
            _ => self.0.to_string(),
        }
    }
}

/// `t` as an `i128` when it is an optional `-` or `+` and 1 to 38 decimal
/// digits (no other form: those take [`parse_decimal`]).
fn small_integer(t: &str) -> Option<i128> {
    let (neg, digits) = match t.as_bytes().first()? {
        b'-' => (true, &t[1..]),
        b'+' => (false, &t[1..]),
        _ => (false, t),
    };
    if digits.is_empty() || digits.len() > 38 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let mut v: i128 = 0;
    for b in digits.bytes() {
        v = v * 10 + i128::from(b - b'0');
    }
    Some(if neg { -v } else { v })
}

fn parse_decimal(t: &str, whole: &str) -> Result<Rational, ParseRationalError> {
    let bad = || ParseRationalError::Malformed(whole.to_string());
    if t.is_empty() {
        return Err(bad());
    }
    let (mantissa, exp) = match t.find(['e', 'E']) {
        Some(i) => {
            let e: i64 = t[i + 1..].parse().map_err(|_| bad())?;
            (&t[..i], e)
        }
        None => (t, 0),
    };
    let (neg, digits) = match mantissa.as_bytes().first() {
        Some(b'-') => (true, &mantissa[1..]),
        Some(b'+') => (false, &mantissa[1..]),
        _ => (false, mantissa),
    };
    let (int_part, frac_part) = match digits.split_once('.') {
        Some((a, b)) => (a, b),
        None => (digits, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return Err(bad());
    }
    if !int_part.bytes().all(|b| b.is_ascii_digit())
        || !frac_part.bytes().all(|b| b.is_ascii_digit())
    {
        return Err(bad());
    }
    if exp.unsigned_abs() > 100_000 || frac_part.len() > 100_000 {
        return Err(ParseRationalError::ExponentTooLarge(whole.to_string()));
    }
    // Trailing zeros of the fraction only scale the value: drop them so they
    // neither count as digits nor build a needlessly large power of ten.
    let frac_part = frac_part.trim_end_matches('0');
    let int_sig = int_part.trim_start_matches('0');
    let digits = if int_sig.is_empty() {
        frac_part.trim_start_matches('0').len()
    } else {
        int_sig.len() + frac_part.len()
    };
    if digits > MAX_DECIMAL_DIGITS {
        return Err(ParseRationalError::TooManyDigits {
            text: whole.chars().take(24).collect(),
            digits,
            limit: MAX_DECIMAL_DIGITS,
        });
    }
    // Leading zeros of the fraction stay: they fix the scale.
    let int_part = if int_sig.is_empty() { "0" } else { int_sig };
    let scale = exp - frac_part.len() as i64;
    if scale.abs() > 4000 {
        return Err(ParseRationalError::ExponentTooLarge(whole.to_string()));
    }
    if scale == 0 && !int_part.is_empty() && int_part.len() <= 18 {
        // A plain integer of at most 18 digits fits an i64 exactly.
        let v: i64 = int_part.parse().map_err(|_| bad())?;
        return Ok(Rational::from_int(if neg { -v } else { v }));
    }
    let all = format!("{int_part}{frac_part}");
    let all = if all.is_empty() { "0".to_string() } else { all };
    let n: IBig = all.parse().map_err(|_| bad())?;
    let n = if neg { -n } else { n };
    let ten = UBig::from(10u8).pow(scale.unsigned_abs() as usize);
    let value = if scale >= 0 {
        RBig::from_parts(n * IBig::from(ten), UBig::ONE)
    } else {
        RBig::from_parts(n, ten)
    };
    Ok(Rational(value))
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0)
    }
}

impl From<i64> for Rational {
    fn from(n: i64) -> Self {
        Rational::from_int(n)
    }
}

impl From<i32> for Rational {
    fn from(n: i32) -> Self {
        Rational::from_int(n as i64)
    }
}

/// `+`, `−`, `×` of two integers (denominators 1) on their numerators:
/// the same value as the rational operation, without its gcds (the result
/// of an integer operation is an integer, already reduced).
macro_rules! binop {
    ($tr:ident, $m:ident, $op:tt) => {
        impl $tr<&Rational> for &Rational {
            type Output = Rational;
            fn $m(self, rhs: &Rational) -> Rational {
                if self.0.denominator().is_one() && rhs.0.denominator().is_one() {
                    return Rational(RBig::from(self.0.numerator() $op rhs.0.numerator()));
                }
                Rational(&self.0 $op &rhs.0)
            }
        }
        impl $tr<Rational> for Rational {
            type Output = Rational;
            fn $m(self, rhs: Rational) -> Rational {
                &self $op &rhs
            }
        }
        impl $tr<&Rational> for Rational {
            type Output = Rational;
            fn $m(self, rhs: &Rational) -> Rational {
                &self $op rhs
            }
        }
        impl $tr<Rational> for &Rational {
            type Output = Rational;
            fn $m(self, rhs: Rational) -> Rational {
                self $op &rhs
            }
        }
    };
}
binop!(Add, add, +);
binop!(Sub, sub, -);
binop!(Mul, mul, *);

impl Div<&Rational> for &Rational {
    type Output = Rational;
    /// Panics on division by zero; callers check [`Rational::is_zero`] first.
    fn div(self, rhs: &Rational) -> Rational {
        assert!(
            !rhs.is_zero(),
            "Rational division by zero (caller must check)"
        );
        Rational(&self.0 / &rhs.0)
    }
}
impl Div<Rational> for Rational {
    type Output = Rational;
    fn div(self, rhs: Rational) -> Rational {
        &self / &rhs
    }
}
impl Div<&Rational> for Rational {
    type Output = Rational;
    fn div(self, rhs: &Rational) -> Rational {
        &self / rhs
    }
}

impl Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        Rational(-self.0)
    }
}
impl Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        Rational(-self.0.clone())
    }
}
impl AddAssign<&Rational> for Rational {
    fn add_assign(&mut self, rhs: &Rational) {
        *self = &*self + rhs;
    }
}
impl SubAssign<&Rational> for Rational {
    fn sub_assign(&mut self, rhs: &Rational) {
        *self = &*self - rhs;
    }
}
impl MulAssign<&Rational> for Rational {
    fn mul_assign(&mut self, rhs: &Rational) {
        *self = &*self * rhs;
    }
}

impl std::iter::Sum for Rational {
    fn sum<I: Iterator<Item = Rational>>(iter: I) -> Rational {
        iter.fold(Rational::ZERO, |a, b| a + b)
    }
}

/// Rigorous bounds `lo ≤ m ≤ hi` in f64 of the magnitude `m` given by its
/// little-endian words, read from its top bits only (no allocation, no long
/// shift): `None` when `m` may be beyond the f64 range.
///
/// One word `w`: `w as f64` is exact for `w ≤ 2^53`, else within half an ulp
/// and widened by one ulp each side. More words: `t` = the top 64 significant
/// bits (`2^63 ≤ t < 2^64`) and `s` the number of bits below them, so
/// `t·2^s ≤ m < (t + 1)·2^s`; `f = t as f64` is within half an ulp (`2^10`)
/// of `t`, so `[next_down(f), next_up(f)]` covers `[t, t + 1]`. Scaling by
/// `2^s` (an exact power of two built from its bits) is exact while the
/// result stays finite (checked; `s ≤ 896`).
// `Word` is `u64` on 64-bit targets (the conversions are then no-ops) and
// narrower elsewhere.
#[allow(clippy::useless_conversion)]
fn magnitude_bounds(words: &[dashu::integer::Word]) -> Option<(f64, f64)> {
    const WB: u32 = dashu::integer::Word::BITS;
    let len = words.len();
    match len {
        0 => return Some((0.0, 0.0)),
        1 => {
            let w = u64::from(words[0]);
            let f = w as f64; // arch: f64-ok (rounded, then widened below)
            return Some(if w <= 1 << 53 {
                (f, f)
            } else {
                (f.next_down(), f.next_up())
            });
        }
        _ => {}
    }
    // The top 64 significant bits from (up to) the top 128 bits.
    let take = (128 / WB) as usize;
    let k = len.min(take);
    let mut top: u128 = 0;
    for w in words[len - k..].iter().rev() {
        top = (top << WB) | u128::from(*w);
    }
    let below_top128 = (len - k) as u64 * u64::from(WB);
    let lz = top.leading_zeros();
    let avail = 128 - lz; // significant bits in `top` (> 64 when len ≥ 2 and WB = 64)
    let (t, shift) = if avail > 64 {
        (
            (top >> (avail - 64)) as u64,
            below_top128 + u64::from(avail - 64),
        )
    } else {
        (top as u64, below_top128)
    };
    if shift > 896 {
        return None;
    }
    let f = t as f64; // arch: f64-ok (rounded, then widened below)
    let scale = f64::from_bits((1023 + shift) << 52); // arch: f64-ok (the exact power 2^shift, no decision)
    let (lo, hi) = (f.next_down() * scale, f.next_up() * scale);
    hi.is_finite().then_some((lo, hi)) // arch: f64-ok (screens the fast path)
}

#[cfg(test)]
#[path = "rational_tests.rs"]
mod tests;
