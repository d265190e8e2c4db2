//! `Rational::parse` of `"p/q"` with two small integers (the fast path that
//! reduces the fraction once) gives exactly the value and the errors of the
//! general path: each side parsed on its own, then divided.

use proptest::prelude::*;
use pushproof::exact::Rational;

fn general(p: &str, q: &str) -> Option<Rational> {
    let (p, q) = (Rational::parse(p).ok()?, Rational::parse(q).ok()?);
    if q.is_zero() {
        return None;
    }
    Some(&p / &q)
}

proptest! {
    #[test]
    fn small_fractions_parse_to_the_divided_value(
        p in any::<i128>(), q in any::<i128>(), digits in 1u32..41, plus in any::<bool>(), pad in 0usize..3,
    ) {
        let m = 10i128.pow(digits.min(38));
        let (p, q) = (p % m, q % m);
        let ps = if plus && p >= 0 { format!("+{p}") } else { p.to_string() };
        let qs = format!("{}{}", "0".repeat(pad), q);
        let text = format!("{ps} / {qs}");
        match general(&ps, &qs) {
            Some(v) => prop_assert_eq!(Rational::parse(&text).unwrap(), v),
            None => prop_assert!(Rational::parse(&text).is_err()),
        }
    }
}

#[test]
fn fraction_edge_cases_match_the_general_path() {
    for (p, q) in [
        ("87493074395429", "17592186044416"),
        ("-3", "7"),
        ("3", "-7"),
        ("0", "5"),
        ("999999999999999999", "1"),
        ("1000000000000000000", "3"),
        ("99999999999999999999999999999999999999", "-7"),
        ("100000000000000000000000000000000000000", "3"),
        ("-170141183460469231731687303715884105727", "2"),
        ("-", "3"),
        ("1.5", "3"),
        ("2", "0"),
        ("2", "-0"),
        ("1e3", "7"),
    ] {
        let text = format!("{p}/{q}");
        let got = Rational::parse(&text);
        match general(p, q) {
            Some(v) => assert_eq!(got.unwrap(), v, "{text}"),
            None => assert!(got.is_err(), "{text}"),
        }
    }
    assert!(matches!(
        Rational::parse("2/0"),
        Err(pushproof::exact::ParseRationalError::ZeroDenominator(_))
    ));
}
