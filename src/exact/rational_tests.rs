//! Tests of [`super`]: `Rational` arithmetic, parsing and enclosures.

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
                    vals.push(Rational::from_ubig(UBig::from(d)) / Rational::from_ibig(n.clone()));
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

proptest::proptest! {
    /// The 128-bit fast path of [`Rational::to_exact_string`] writes
    /// exactly dashu's text, on both sides of the 128-bit boundaries.
    #[test]
    fn exact_string_fast_path_is_dashus_text(
        n in proptest::num::i128::ANY,
        d in 1u128..,
        shift in 0u32..140,
        neg in proptest::bool::ANY,
    ) {
        let big_n = IBig::from(n) << (shift as usize);
        let big_d = UBig::from(d) << (shift as usize / 2);
        let v = Rational(RBig::from_parts(if neg { -big_n } else { big_n }, big_d));
        proptest::prop_assert_eq!(v.to_exact_string(), v.0.to_string());
        let int = Rational(RBig::from_parts(IBig::from(n), UBig::ONE));
        proptest::prop_assert_eq!(int.to_exact_string(), int.0.to_string());
    }
}

#[test]
fn exact_string_at_the_128_bit_edges() {
    for n in [i128::MIN, i128::MIN + 1, -1, 0, 1, i128::MAX] {
        for d in [1u128, 2, 3, u128::MAX] {
            let v = Rational(RBig::from_parts(IBig::from(n), UBig::from(d)));
            assert_eq!(v.to_exact_string(), v.0.to_string(), "{n}/{d}");
        }
    }
}
