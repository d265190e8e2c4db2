//! Exact numbers in files: JSON numbers (taken as their exact binary value)
//! or exact strings (`"0.1"`, `"-3/7"`, `"2.5e-3"`), and the writing side:
//! exact strings with an f64 beside them for humans.
//!
//! JSON numbers are read by `serde_json` as `i64`/`u64` when they are
//! integers that fit, otherwise as the nearest `f64`; that value is taken
//! exactly. A value that is not a short binary fraction (`0.1`, `1/3`) or an
//! integer beyond 64 bits should be written as a string.
//!
//! Limits (checked before any big arithmetic): a string is at most
//! [`MAX_NUMBER_TEXT_LEN`] bytes, its exponent at most 6 digits, and the value
//! at most [`MAX_NUMBER_BITS`] bits ([`Rational::bit_size`]). Geometry applies
//! its own, tighter coordinate limit
//! ([`MAX_COORD_BITS`](crate::geom::MAX_COORD_BITS)).

use std::fmt;

use dashu::integer::IBig;
use serde::de::{self, Deserialize, Deserializer, Visitor};
use serde::{Serialize, Serializer};
use serde_json::Value;

use crate::exact::{ParseRationalError, Rational};
use crate::geom::QPoint;

/// Most bits ([`Rational::bit_size`]) any number read from a file may take.
pub const MAX_NUMBER_BITS: usize = 4096;

/// Longest exact-number string accepted, in bytes.
pub const MAX_NUMBER_TEXT_LEN: usize = 4096;

/// Longest exponent (digits after `e`, sign excluded) accepted in a string.
const MAX_EXPONENT_DIGITS: usize = 6;

/// A number read from a file, with how it was written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExactNumber {
    /// Written as a JSON number: its exact binary (f64 or integer) value.
    Binary(Rational),
    /// Written as a string and parsed exactly.
    Text(Rational),
}

/// Why a file value is not an acceptable number. Every variant names the
/// field path (e.g. `outline[3][1]`).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum NumberError {
    /// The value is not a number or a string.
    #[error("{path}: expected a number or an exact string like \"-3/7\", found {found}")]
    WrongType {
        /// Field path.
        path: String,
        /// What was found (`"a boolean"`, `"null"`, …).
        found: &'static str,
    },
    /// A string that is not an exact number.
    #[error("{path}: {source}")]
    Malformed {
        /// Field path.
        path: String,
        /// The parser's reason.
        source: ParseRationalError,
    },
    /// NaN or an infinity (as a string, or a float the reader produced).
    #[error("{path}: \"{text}\" is not finite; coordinates and angles must be finite numbers")]
    NotFinite {
        /// Field path.
        path: String,
        /// The text found.
        text: String,
    },
    /// A string longer than [`MAX_NUMBER_TEXT_LEN`] or with an over-long exponent.
    #[error(
        "{path}: the number text is too long ({len} bytes, or an exponent over {MAX_EXPONENT_DIGITS} digits); write it with fewer digits"
    )]
    TooLong {
        /// Field path.
        path: String,
        /// Length of the text in bytes.
        len: usize,
    },
    /// A value over [`MAX_NUMBER_BITS`].
    #[error(
        "{path}: the number needs {bits} bits (numerator + denominator), over the limit of {limit}; round it"
    )]
    TooLarge {
        /// Field path.
        path: String,
        /// Its size.
        bits: usize,
        /// The limit.
        limit: usize,
    },
    /// A point that is not a 2-element array.
    #[error("{path}: expected a point [x, y], found {found}")]
    NotAPoint {
        /// Field path.
        path: String,
        /// What was found.
        found: String,
    },
}

/// A short description of a JSON value's kind, for messages.
pub fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn check_bits(r: Rational, path: &str) -> Result<Rational, NumberError> {
    let bits = r.bit_size();
    if bits > MAX_NUMBER_BITS {
        return Err(NumberError::TooLarge {
            path: path.to_string(),
            bits,
            limit: MAX_NUMBER_BITS,
        });
    }
    Ok(r)
}

fn is_non_finite_word(t: &str) -> bool {
    let w = t.trim().trim_start_matches(['+', '-']).to_ascii_lowercase();
    matches!(w.as_str(), "inf" | "infinity" | "nan" | "∞")
}

impl ExactNumber {
    /// The exact value.
    pub fn value(&self) -> &Rational {
        match self {
            ExactNumber::Binary(r) | ExactNumber::Text(r) => r,
        }
    }

    /// The exact value, by move.
    pub fn into_rational(self) -> Rational {
        match self {
            ExactNumber::Binary(r) | ExactNumber::Text(r) => r,
        }
    }

    /// The exact value of an f64 (`path` names the field in errors).
    pub fn from_f64(x: f64, path: &str) -> Result<Self, NumberError> {
        match Rational::from_f64(x) {
            Some(r) => check_bits(r, path).map(ExactNumber::Binary),
            None => Err(NumberError::NotFinite {
                path: path.to_string(),
                text: x.to_string(),
            }),
        }
    }

    /// Parse an exact string, within the limits.
    pub fn parse(text: &str, path: &str) -> Result<Self, NumberError> {
        if text.len() > MAX_NUMBER_TEXT_LEN {
            return Err(NumberError::TooLong {
                path: path.to_string(),
                len: text.len(),
            });
        }
        if is_non_finite_word(text) {
            return Err(NumberError::NotFinite {
                path: path.to_string(),
                text: text.to_string(),
            });
        }
        // Guard the exponent before parsing (huge exponents are slow or overflow).
        for part in text.split('/') {
            if let Some(i) = part.find(['e', 'E']) {
                let exp = part[i + 1..].trim().trim_start_matches(['+', '-']);
                if exp.len() > MAX_EXPONENT_DIGITS {
                    return Err(NumberError::TooLong {
                        path: path.to_string(),
                        len: text.len(),
                    });
                }
            }
        }
        match Rational::parse(text) {
            Ok(r) => check_bits(r, path).map(ExactNumber::Text),
            Err(source) => Err(NumberError::Malformed {
                path: path.to_string(),
                source,
            }),
        }
    }

    /// Read a JSON value: a number (exact binary value) or a string.
    pub fn from_json(v: &Value, path: &str) -> Result<Self, NumberError> {
        match v {
            Value::Number(n) => {
                if let Some(i) = n.as_i64() {
                    Ok(ExactNumber::Binary(Rational::from_int(i)))
                } else if let Some(u) = n.as_u64() {
                    let r = Rational::from_big(IBig::from(u), IBig::from(1u8));
                    Ok(ExactNumber::Binary(r.unwrap_or(Rational::ZERO)))
                } else {
                    match n.as_f64() {
                        Some(x) => ExactNumber::from_f64(x, path),
                        None => Err(NumberError::NotFinite {
                            path: path.to_string(),
                            text: n.to_string(),
                        }),
                    }
                }
            }
            Value::String(s) => ExactNumber::parse(s, path),
            other => Err(NumberError::WrongType {
                path: path.to_string(),
                found: json_kind(other),
            }),
        }
    }
}

/// Read a number at `path` (see [`ExactNumber::from_json`]).
pub fn read_number(v: &Value, path: &str) -> Result<Rational, NumberError> {
    ExactNumber::from_json(v, path).map(ExactNumber::into_rational)
}

/// Read a point `[x, y]` at `path`; errors name `path[0]` / `path[1]`.
pub fn read_point(v: &Value, path: &str) -> Result<QPoint, NumberError> {
    match v {
        Value::Array(a) if a.len() == 2 => {
            let x = read_number(&a[0], &format!("{path}[0]"))?;
            let y = read_number(&a[1], &format!("{path}[1]"))?;
            Ok(QPoint::new(x, y))
        }
        Value::Array(a) => Err(NumberError::NotAPoint {
            path: path.to_string(),
            found: format!("an array of {} values", a.len()),
        }),
        other => Err(NumberError::NotAPoint {
            path: path.to_string(),
            found: json_kind(other).to_string(),
        }),
    }
}

/// The exact string of a value, as a JSON string (`"-3/7"`, `"12"`).
pub fn exact_json(r: &Rational) -> Value {
    if r.denom().is_one()
        && let Ok(n) = i64::try_from(r.numer())
    {
        return Value::String(decimal_i64(n));
    }
    Value::String(r.to_exact_string())
}

/// The decimal text of `n` (an optional `-` and its digits, no leading
/// zeros: `Rational::to_exact_string` of an integer), written without the
/// formatting machinery.
fn decimal_i64(n: i64) -> String {
    let mut buf = [0u8; 20];
    let mut i = buf.len();
    let mut m = n.unsigned_abs();
    loop {
        i -= 1;
        buf[i] = b'0' + (m % 10) as u8;
        m /= 10;
        if m == 0 {
            break;
        }
    }
    let mut s = String::with_capacity(buf.len() - i + 1);
    if n < 0 {
        s.push('-');
    }
    // Only ASCII digits were written.
    s.extend(buf[i..].iter().map(|&b| char::from(b)));
    s
}

/// The nearest f64 of a value, as a JSON number (`null` if it overflows).
pub fn approx_json(r: &Rational) -> Value {
    serde_json::Number::from_f64(nearest_f64(r))
        .map(Value::Number)
        .unwrap_or(Value::Null)
}

/// Largest integer up to which every integer is an f64 (`2^53`).
const F64_EXACT_INT: u128 = 1 << 53;

/// [`Rational::to_f64`] (nearest, ties to even), without big-number
/// arithmetic when the value is `n / d` with `n` and `d` small: an integer
/// up to 128 bits is rounded by the integer-to-float conversion (round to
/// nearest, ties to even), and a fraction whose numerator and denominator
/// are at most `2^53` by one IEEE division of the two exact f64s (correctly
/// rounded, ties to even; the quotient is at least `2^-53`, so neither
/// overflow nor subnormals). Pinned against `Rational::to_f64` by
/// `number::tests::nearest_f64_is_rational_to_f64`.
pub fn nearest_f64(r: &Rational) -> f64 {
    let (n, d) = (r.numer(), r.denom());
    if d.is_one()
        && let Ok(n) = i128::try_from(n)
    {
        return n as f64; // arch: f64-ok (output for humans)
    }
    if let (Ok(n), Ok(d)) = (i128::try_from(n), u128::try_from(d))
        && n.unsigned_abs() <= F64_EXACT_INT
        && d <= F64_EXACT_INT
    {
        return n as f64 / d as f64; // arch: f64-ok (output for humans)
    }
    r.to_f64()
}

/// `["x", "y"]` with exact strings.
pub fn point_json(p: &QPoint) -> Value {
    Value::Array(vec![exact_json(&p.x), exact_json(&p.y)])
}

/// `[x, y]` with nearest f64s.
pub fn point_approx_json(p: &QPoint) -> Value {
    Value::Array(vec![approx_json(&p.x), approx_json(&p.y)])
}

/// A ring as `[["x", "y"], …]` with exact strings.
pub fn ring_json(ring: &[QPoint]) -> Value {
    Value::Array(ring.iter().map(point_json).collect())
}

/// A ring as `[[x, y], …]` with nearest f64s.
pub fn ring_approx_json(ring: &[QPoint]) -> Value {
    Value::Array(ring.iter().map(point_approx_json).collect())
}

/// Insert `key` with the exact value and `key_f64` with the float beside it
/// (the convention for every exact value pushproof writes).
pub fn insert_exact(
    obj: &mut serde_json::Map<String, Value>,
    key: &str,
    exact: Value,
    approx: Value,
) {
    obj.insert(key.to_string(), exact);
    obj.insert(format!("{key}_f64"), approx);
}

struct ExactNumberVisitor;

impl<'de> Visitor<'de> for ExactNumberVisitor {
    type Value = ExactNumber;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a number or an exact string like \"-3/7\"")
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<ExactNumber, E> {
        Ok(ExactNumber::Binary(Rational::from_int(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<ExactNumber, E> {
        Rational::from_big(IBig::from(v), IBig::from(1u8))
            .map(ExactNumber::Binary)
            .ok_or_else(|| E::custom("bad integer"))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<ExactNumber, E> {
        ExactNumber::from_f64(v, "value").map_err(E::custom)
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<ExactNumber, E> {
        ExactNumber::parse(v, "value").map_err(E::custom)
    }
}

impl<'de> Deserialize<'de> for ExactNumber {
    /// From a JSON number or string. Serde does not know the field path, so
    /// messages say `value`; code that must name the field walks a
    /// [`Value`] with [`ExactNumber::from_json`] instead.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ExactNumberVisitor)
    }
}

impl Serialize for ExactNumber {
    /// As the exact string.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.value().to_exact_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// Values around the edges of the fast paths: `2^53 ± k`, `2^63`,
    /// `2^127`, beyond 128 bits, denominators at `2^53 ± 1`, dyadics, ties.
    fn edge_values() -> Vec<Rational> {
        let mut v = vec![Rational::ZERO, Rational::ONE, -Rational::ONE];
        for e in [52, 53, 54, 63, 64, 100, 126, 127, 128, 200] {
            for k in [-3i64, -1, 0, 1, 3] {
                let x = &Rational::pow2(e) + &Rational::from_int(k);
                v.push(-x.clone());
                v.push(x);
            }
        }
        for e in [1, 20, 52, 53, 54, 60, 300] {
            for n in [1i64, 3, (1 << 53) - 1, 1 << 53, (1 << 53) + 1] {
                v.push(&Rational::from_int(n) * &Rational::pow2(-e));
                v.push(&Rational::from_int(-n) / &(&Rational::pow2(e) + &Rational::ONE));
            }
        }
        v
    }

    #[test]
    fn exact_json_of_integers_is_the_exact_string() {
        let mut v: Vec<i64> = vec![
            0,
            1,
            -1,
            9,
            10,
            -10,
            99,
            100,
            i64::MAX,
            i64::MIN,
            i64::MIN + 1,
        ];
        v.extend((0..19).map(|e| 10i64.pow(e)));
        v.extend((0..19).map(|e| -(10i64.pow(e)) + 1));
        for n in v {
            let r = Rational::from_int(n);
            assert_eq!(exact_json(&r), Value::String(r.to_exact_string()), "{n}");
        }
        for r in edge_values() {
            assert_eq!(exact_json(&r), Value::String(r.to_exact_string()));
        }
    }

    #[test]
    fn nearest_f64_is_rational_to_f64() {
        for r in edge_values() {
            assert_eq!(
                nearest_f64(&r).to_bits(),
                r.to_f64().to_bits(),
                "{}",
                r.to_exact_string()
            );
            assert_eq!(approx_json(&r), {
                serde_json::Number::from_f64(r.to_f64())
                    .map(Value::Number)
                    .unwrap_or(Value::Null)
            });
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]
        /// Random fractions of every size up to 64-bit numerators and
        /// denominators: the fast nearest f64 is the rational's, bit for bit.
        #[test]
        fn nearest_f64_of_random_fractions(n in proptest::prelude::any::<i64>(), d in 1u64.., shift in 0u32..64) {
            let r = Rational::from_big(IBig::from(n), IBig::from(d >> shift.min(63)).max(IBig::from(1u8))).unwrap();
            proptest::prop_assert_eq!(nearest_f64(&r).to_bits(), r.to_f64().to_bits());
            proptest::prop_assert_eq!(exact_json(&r), Value::String(r.to_exact_string()));
            let i = Rational::from_int(n);
            proptest::prop_assert_eq!(exact_json(&i), Value::String(i.to_exact_string()));
        }
    }

    #[test]
    fn json_numbers_are_exact_binary_values() {
        let r = read_number(&json!(0.1), "x").unwrap();
        assert_eq!(r, Rational::from_f64(0.1).unwrap());
        assert_ne!(r, Rational::from_frac(1, 10).unwrap());
        assert_eq!(
            read_number(&json!(-7), "x").unwrap(),
            Rational::from_int(-7)
        );
        assert_eq!(
            read_number(&json!(u64::MAX), "x")
                .unwrap()
                .to_exact_string(),
            u64::MAX.to_string()
        );
        assert!(matches!(
            ExactNumber::from_json(&json!(1.5), "x"),
            Ok(ExactNumber::Binary(_))
        ));
    }

    #[test]
    fn strings_are_exact() {
        assert_eq!(
            read_number(&json!("0.1"), "x").unwrap(),
            Rational::from_frac(1, 10).unwrap()
        );
        assert_eq!(
            read_number(&json!("-3/7"), "x").unwrap(),
            Rational::from_frac(-3, 7).unwrap()
        );
        assert!(matches!(
            ExactNumber::from_json(&json!("2"), "x"),
            Ok(ExactNumber::Text(_))
        ));
    }

    #[test]
    fn errors_name_the_field() {
        let e = read_point(&json!(["1", "inf"]), "outline[3]").unwrap_err();
        assert!(matches!(e, NumberError::NotFinite { .. }));
        assert!(e.to_string().starts_with("outline[3][1]:"), "{e}");
        for bad in ["NaN", "-Infinity", "+inf"] {
            assert!(
                matches!(
                    read_number(&json!(bad), "a"),
                    Err(NumberError::NotFinite { .. })
                ),
                "{bad}"
            );
        }
        let e = read_number(&json!("abc"), "holes[0][2][0]").unwrap_err();
        assert!(
            e.to_string().contains("holes[0][2][0]") && e.to_string().contains("abc"),
            "{e}"
        );
        let e = read_number(&json!(true), "p").unwrap_err();
        assert!(e.to_string().contains("boolean"));
        let e = read_point(&json!([1, 2, 3]), "outline[0]").unwrap_err();
        assert!(
            e.to_string().contains("outline[0]") && e.to_string().contains("3 values"),
            "{e}"
        );
        assert!(read_point(&json!({"x": 1}), "c").is_err());
    }

    #[test]
    fn limits_are_enforced_without_panicking() {
        assert!(matches!(
            read_number(&json!("1e-9223372036854775808"), "a"),
            Err(NumberError::TooLong { .. })
        ));
        assert!(matches!(
            read_number(&json!("1.5e9999999"), "a"),
            Err(NumberError::TooLong { .. })
        ));
        assert!(matches!(
            read_number(&json!("1/1e-9999999"), "a"),
            Err(NumberError::TooLong { .. })
        ));
        assert!(matches!(
            read_number(&json!("1e3000"), "a"),
            Err(NumberError::TooLarge { .. })
        ));
        let long = "9".repeat(MAX_NUMBER_TEXT_LEN + 1);
        assert!(matches!(
            read_number(&json!(long), "a"),
            Err(NumberError::TooLong { .. })
        ));
        assert!(read_number(&json!(1e-300), "a").is_ok());
        assert!(read_number(&json!(1e300), "a").is_ok());
        assert!(read_number(&json!(f64::MIN_POSITIVE / 4.0), "a").is_ok());
    }

    #[test]
    fn writing_and_serde() {
        let third = Rational::from_frac(1, 3).unwrap();
        assert_eq!(exact_json(&third), json!("1/3"));
        assert_eq!(
            point_approx_json(&QPoint::new(third.clone(), Rational::ONE)),
            json!([1.0 / 3.0, 1.0])
        );
        let mut m = serde_json::Map::new();
        insert_exact(&mut m, "area", exact_json(&third), approx_json(&third));
        assert_eq!(
            Value::Object(m),
            json!({"area": "1/3", "area_f64": 1.0 / 3.0})
        );
        let v: Vec<ExactNumber> =
            serde_json::from_str(r#"[1, 0.5, "-3/7", 18446744073709551615]"#).unwrap();
        assert_eq!(v[2].value(), &Rational::from_frac(-3, 7).unwrap());
        assert_eq!(serde_json::to_string(&v[2]).unwrap(), "\"-3/7\"");
        assert!(serde_json::from_str::<ExactNumber>("\"nan\"").is_err());
        assert!(serde_json::from_str::<ExactNumber>("true").is_err());
    }
}
