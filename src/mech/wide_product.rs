//! Exact signs of `a·b − c·d` for `i128` factors: the 2×2 determinants and
//! dot products of mech's integer transfer-function path
//! (`integer_transfer.rs`), whose factors can exceed 64 bits (hull
//! coordinates scaled by a common denominator of the centre of mass), so a
//! product is taken as a 256-bit magnitude and a sign.

use std::cmp::Ordering;

use crate::exact::Sign;

/// `|x|·|y|` as four 64-bit limbs, least significant first (schoolbook
/// multiplication of two-limb numbers; every partial sum stays below
/// `2^128`).
fn limbs_of_product(x: u128, y: u128) -> [u64; 4] {
    let xs = [x as u64, (x >> 64) as u64];
    let ys = [y as u64, (y >> 64) as u64];
    let mut acc = [0u64; 4];
    for (i, &xi) in xs.iter().enumerate() {
        let mut carry = 0u128;
        for (j, &yj) in ys.iter().enumerate() {
            let t = u128::from(xi) * u128::from(yj) + u128::from(acc[i + j]) + carry;
            acc[i + j] = t as u64;
            carry = t >> 64;
        }
        acc[i + ys.len()] = carry as u64;
    }
    acc
}

/// The order of two magnitudes given as limbs (most significant first wins).
fn cmp_limbs(l: &[u64; 4], r: &[u64; 4]) -> Ordering {
    l.iter().rev().cmp(r.iter().rev())
}

/// The order of `a·b` against `c·d`, exactly (any `i128` values): in
/// `i128` when both products fit, else by sign and 256-bit magnitude.
pub(super) fn cmp_products(a: i128, b: i128, c: i128, d: i128) -> Ordering {
    // Factors of at most 64 bits (the common case: integer hulls): their
    // products are below 2^126 and need no overflow test.
    let narrow = |v: i128| i128::from(v as i64) == v;
    if narrow(a) && narrow(b) && narrow(c) && narrow(d) {
        return (a * b).cmp(&(c * d));
    }
    if let (Some(l), Some(r)) = (a.checked_mul(b), c.checked_mul(d)) {
        return l.cmp(&r);
    }
    // Signs as −1, 0, +1; equal signs compare by magnitude.
    let ls = a.signum() * b.signum();
    let rs = c.signum() * d.signum();
    if ls != rs {
        return ls.cmp(&rs);
    }
    let lm = limbs_of_product(a.unsigned_abs(), b.unsigned_abs());
    let rm = limbs_of_product(c.unsigned_abs(), d.unsigned_abs());
    let by_magnitude = cmp_limbs(&lm, &rm);
    if ls < 0 {
        by_magnitude.reverse()
    } else {
        by_magnitude
    }
}

/// The sign of an order against zero.
fn sign_of(o: Ordering) -> Sign {
    match o {
        Ordering::Greater => Sign::Positive,
        Ordering::Less => Sign::Negative,
        Ordering::Equal => Sign::Zero,
    }
}

/// Sign of `cross(u, v) = u.x·v.y − u.y·v.x`.
pub(super) fn cross_sign(u: (i128, i128), v: (i128, i128)) -> Sign {
    sign_of(cmp_products(u.0, v.1, u.1, v.0))
}

/// Sign of `dot(u, v) = u.x·v.x + u.y·v.y` (`−u.y` must not overflow:
/// every mech integer coordinate is far inside the `i128` range).
pub(super) fn dot_sign(u: (i128, i128), v: (i128, i128)) -> Sign {
    sign_of(cmp_products(u.0, v.0, -u.1, v.1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use dashu::integer::IBig;

    fn big_cmp(a: i128, b: i128, c: i128, d: i128) -> Ordering {
        (IBig::from(a) * IBig::from(b)).cmp(&(IBig::from(c) * IBig::from(d)))
    }

    #[test]
    fn products_at_the_edges_of_the_range_compare_exactly() {
        let edge = [
            0,
            1,
            -1,
            i128::from(i64::MAX),
            i128::from(i64::MIN),
            i128::from(i64::MAX) + 1,
            (1 << 100) + 3,
            -(1 << 120) - 7,
            i128::MAX,
            i128::MIN + 1,
        ];
        for &a in &edge {
            for &b in &edge {
                for &c in &edge {
                    for &d in &edge {
                        assert_eq!(cmp_products(a, b, c, d), big_cmp(a, b, c, d));
                    }
                }
            }
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(400))]

        /// The 256-bit comparison agrees with big-integer products.
        #[test]
        fn wide_product_order_is_the_big_integer_order(
            a in proptest::prelude::any::<i128>(),
            b in proptest::prelude::any::<i128>(),
            c in proptest::prelude::any::<i128>(),
            d in proptest::prelude::any::<i128>(),
            shift in 0u32..127,
        ) {
            proptest::prop_assert_eq!(cmp_products(a, b, c, d), big_cmp(a, b, c, d));
            // Near-ties: equal products shifted against each other.
            let (x, y) = (a >> shift, b >> shift);
            proptest::prop_assert_eq!(cmp_products(x, y, y, x), Ordering::Equal);
            proptest::prop_assert_eq!(cmp_products(x, y, x, y), Ordering::Equal);
            proptest::prop_assert_eq!(cmp_products(x, y, c >> shift, d), big_cmp(x, y, c >> shift, d));
        }
    }
}
