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

    /// Exact text: `"p/q"` or an integer.
    pub fn to_exact_string(&self) -> String {
        self.0.to_string()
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
mod tests {
    use super::*;

    /// The previous enclosure (dashu's correctly rounded conversions of the
    /// numerator and denominator), kept as the reference of the tests.
    fn enclosure_by_dashu_rounding(v: &Rational) -> Interval {
        let (n, d) = (v.0.numerator(), v.0.denominator());
        let part = |a: Approximation<f64, _>| match a {
            // arch: f64-ok (builds the enclosure from the rounding outcome)
            Approximation::Exact(v) => Interval::point(v),
            Approximation::Inexact(v, _) => Interval::new_unchecked(v.next_down(), v.next_up()),
        };
        let (ni, di) = (part(n.to_f64()), part(d.to_f64()));
        let finite = ni.lo.is_finite() && ni.hi.is_finite() && di.lo > 0.0 && di.hi.is_finite(); // arch: f64-ok (screens the fast path; the slow path is always valid)
        if finite {
            if d.is_one() {
                return ni;
            }
            let q = ni.div(&di);
            if q.lo.is_finite() && q.hi.is_finite() {
                // arch: f64-ok (screens the fast path)
                return q;
            }
        }
        v.enclosure_rounded()
    }

    #[test]
    fn parses_decimal_fraction_and_exponent_exactly() {
        assert_eq!(
            Rational::parse("0.1").unwrap(),
            Rational::from_frac(1, 10).unwrap()
        );
        assert_eq!(
            Rational::parse("-3/7").unwrap(),
            Rational::from_frac(-3, 7).unwrap()
        );
        assert_eq!(
            Rational::parse("2.5e-3").unwrap(),
            Rational::from_frac(1, 400).unwrap()
        );
        assert_eq!(Rational::parse("1.5/0.5").unwrap(), Rational::from_int(3));
        assert!(Rational::parse("1/0").is_err());
        assert!(Rational::parse("abc").is_err());
        assert!(Rational::parse("1e99999").is_err());
        assert!(Rational::parse(".").is_err());
        assert!(Rational::parse("--1").is_err());
        // exponent arithmetic must not overflow
        assert!(Rational::parse("1.5e-9223372036854775808").is_err());
        assert!(Rational::parse("1e9223372036854775807").is_err());
    }

    #[test]
    fn long_decimals_are_bounded_and_zeros_do_not_count() {
        // fuzz/part_json crash: a 3984-digit decimal made dashu-int panic
        // while reducing the fraction; now a typed error.
        let long = format!("17.{}528398052", "1".repeat(3970));
        assert!(matches!(
            Rational::parse(&long),
            Err(ParseRationalError::TooManyDigits { .. })
        ));
        let ok = format!("0.{}5{}", "0".repeat(1500), "0".repeat(5000));
        let tiny = Rational::parse(&ok).unwrap();
        assert_eq!(
            tiny * Rational::from_ibig(IBig::from(10u8).pow(1501)),
            Rational::from_int(5)
        );
        assert_eq!(
            Rational::parse("0.0500").unwrap(),
            Rational::from_frac(1, 20).unwrap()
        );
        assert_eq!(
            Rational::parse("-000120.250").unwrap(),
            Rational::from_frac(-481, 4).unwrap()
        );
        assert_eq!(Rational::parse("00.0").unwrap(), Rational::ZERO);
        assert_eq!(Rational::parse("1.50e2").unwrap(), Rational::from_int(150));
        let max = "7".repeat(MAX_DECIMAL_DIGITS);
        assert!(Rational::parse(&max).is_ok());
        assert!(Rational::parse(&format!("{max}7")).is_err());
    }

    #[test]
    fn f64_is_taken_as_its_binary_value() {
        let r = Rational::from_f64(0.1).unwrap();
        assert_ne!(r, Rational::from_frac(1, 10).unwrap());
        assert_eq!(r.to_f64_exact(), Some(0.1));
        assert!(r.is_dyadic());
        assert!(Rational::from_f64(f64::NAN).is_none());
    }

    /// Exact bounds check of an enclosure against the value.
    fn encloses(iv: Interval, v: &Rational) -> bool {
        (iv.lo == f64::NEG_INFINITY || Rational::from_f64(iv.lo).is_some_and(|lo| &lo <= v))
            && (iv.hi == f64::INFINITY || Rational::from_f64(iv.hi).is_some_and(|hi| v <= &hi))
    }

    #[test]
    fn word_enclosure_contains_value_and_is_tight() {
        // Integers and fractions around word boundaries, powers of two, and
        // long numbers with and without low bits below the top 128.
        let mut vals = Vec::new();
        for e in [
            0u32, 1, 52, 53, 54, 63, 64, 65, 127, 128, 129, 200, 700, 890, 1000,
        ] {
            let p = IBig::ONE << e as usize;
            for off in [-1i64, 0, 1, 12345] {
                let n = &p + IBig::from(off);
                vals.push(Rational::from_ibig(n.clone()));
                vals.push(-Rational::from_ibig(n.clone()));
                for d in [3u64, 7, 1 << 40, u64::MAX] {
                    vals.push(Rational::from_ibig(n.clone()) / Rational::from_ubig(UBig::from(d)));
                    if n != IBig::ZERO {
                        vals.push(
                            Rational::from_ubig(UBig::from(d)) / Rational::from_ibig(n.clone()),
                        );
                    }
                }
            }
        }
        vals.push(Rational::ZERO);
        for v in &vals {
            let fast = v.enclosure();
            assert!(encloses(fast, v), "{v} not in {fast:?}");
            // The old enclosure (dashu's roundings widened by one ulp) was
            // found not to contain the value for some of these inputs (a
            // conversion reported as exact or correctly rounded that is
            // not); where it does, the new one is not much wider.
            let old = enclosure_by_dashu_rounding(v);
            if !encloses(old, v) {
                continue;
            }
            if old.lo.is_finite() && old.hi.is_finite() && old.lo != 0.0 {
                let (w_new, w_old) = (fast.hi - fast.lo, old.hi - old.lo);
                assert!(
                    w_new <= 8.0 * w_old.max(old.hi.abs() * f64::EPSILON),
                    "{v}: {fast:?} vs {old:?}"
                );
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn word_enclosure_contains_random_fractions(
            a in proptest::collection::vec(proptest::num::u64::ANY, 1..6),
            b in proptest::collection::vec(proptest::num::u64::ANY, 1..6),
            neg in proptest::bool::ANY,
        ) {
            let big = |w: &[u64]| w.iter().fold(UBig::ZERO, |acc, x| (acc << 64) + UBig::from(*x));
            let (n, d) = (big(&a), big(&b));
            proptest::prop_assume!(!d.is_zero());
            let mut v = Rational::from_ubig(n) / Rational::from_ubig(d);
            if neg {
                v = -v;
            }
            proptest::prop_assert!(encloses(v.enclosure(), &v));
        }
    }

    #[test]
    fn integer_fast_path_parses_like_the_general_path() {
        for text in [
            "0",
            "-0",
            "+7",
            "-123456789012345678",
            "999999999999999999",
            "12",
            "-1e0",
            "00042",
        ] {
            let fast = Rational::parse(text).unwrap();
            let digits = text.trim_start_matches(['+', '-']).trim_end_matches("e0");
            let mut n: IBig = digits.parse().unwrap();
            if text.starts_with('-') {
                n = -n;
            }
            assert_eq!(fast, Rational::from_ibig(n), "{text}");
        }
        assert!(Rational::parse("-").is_err() && Rational::parse("1-2").is_err());
    }

    #[test]
    fn dashu_exact_claim_is_not_trusted() {
        // dashu's conversion calls 2^128 − 1 exactly 2^128; both enclosure
        // paths must still contain the value.
        let v = Rational::from_ibig((IBig::ONE << 128) - IBig::ONE);
        assert!(encloses(v.enclosure(), &v));
        assert!(encloses(v.enclosure_rounded(), &v));
        assert!(encloses((-&v).enclosure_rounded(), &-&v));
    }

    #[test]
    fn enclosure_contains_value() {
        let third = Rational::from_frac(1, 3).unwrap();
        let iv = third.enclosure();
        assert!(Rational::from_f64(iv.lo).unwrap() < third);
        assert!(Rational::from_f64(iv.hi).unwrap() > third);
    }

    /// The integer fast path of `+`, `−`, `×` (both denominators 1) gives
    /// dashu's rational results, for small, huge (near and over the
    /// 256-bit coordinate limit), zero and negative integers, and leaves
    /// mixed integer/fraction operands to the rational path.
    #[test]
    fn integer_fast_path_of_ring_operations_equals_the_rational_operations() {
        let mut vals: Vec<RBig> = Vec::new();
        let mut x = IBig::from(0x9E37_79B9_7F4A_7C15u64);
        for bits in [
            0usize, 1, 31, 63, 64, 65, 127, 128, 200, 255, 256, 300, 1000,
        ] {
            let big = (IBig::ONE << bits) - IBig::ONE;
            vals.push(RBig::from(big.clone()));
            vals.push(RBig::from(-big.clone()));
            x = (&x * IBig::from(6_364_136_223_846_793_005u64)
                + IBig::from(1_442_695_040_888_963_407u64))
                % (IBig::ONE << (bits + 1));
            vals.push(RBig::from(x.clone() - (IBig::ONE << bits)));
        }
        vals.push(RBig::ZERO);
        vals.push(RBig::from_parts(IBig::from(-7), UBig::from(3u32)));
        vals.push(RBig::from_parts(IBig::ONE << 300, UBig::from(5u32)));
        for a in &vals {
            for b in &vals {
                let (ra, rb) = (Rational(a.clone()), Rational(b.clone()));
                assert_eq!((&ra + &rb).0, a + b);
                assert_eq!((&ra - &rb).0, a - b);
                assert_eq!((&ra * &rb).0, a * b);
                assert_eq!((ra.clone() * rb.clone()).0, a * b);
                let mut m = ra.clone();
                m -= &rb;
                assert_eq!(m.0, a - b);
            }
        }
    }

    #[test]
    fn dyadic_rounding_brackets() {
        let third = Rational::from_frac(1, 3).unwrap();
        let lo = third.floor_dyadic(20);
        let hi = third.ceil_dyadic(20);
        assert!(lo < third && third < hi);
        assert_eq!(&hi - &lo, Rational::pow2(-20));
    }

    /// Dyadic rounding by the scaled floor (reference).
    fn rounded_by_scaling(v: &Rational, bits: u32, up: bool) -> Rational {
        let scaled = v * &Rational::pow2(bits as i32);
        let r = if up { scaled.0.ceil() } else { scaled.floor() };
        Rational(RBig::from_parts(r, UBig::ONE)) * Rational::pow2(-(bits as i32))
    }

    proptest::proptest! {
        #[test]
        fn dyadic_rounding_shortcut_is_the_scaled_rounding(
            num in -(1i64 << 40)..1 << 40, e in -80i32..80, den in 1i64..9, bits in 0u32..90,
        ) {
            for v in [
                &Rational::from_int(num) * &Rational::pow2(e),
                Rational::from_frac(num, den).unwrap(),
            ] {
                proptest::prop_assert_eq!(v.floor_dyadic(bits), rounded_by_scaling(&v, bits, false));
                proptest::prop_assert_eq!(v.ceil_dyadic(bits), rounded_by_scaling(&v, bits, true));
            }
        }
    }
}
