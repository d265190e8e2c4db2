//! Angular order of vectors without trigonometry, generic over the scalar.

use std::cmp::Ordering;

use crate::exact::Sign;

use super::point::Point;
use super::scalar::Scalar;

/// `0` for angles in `[0, π)`, `1` for `[π, 2π)`.
fn half<T: Scalar>(v: &Point<T>) -> u8 {
    match v.y.sign() {
        Sign::Positive => 0,
        Sign::Negative => 1,
        Sign::Zero => {
            if v.x.sign() == Sign::Positive {
                0
            } else {
                1
            }
        }
    }
}

/// Compare the angles of two nonzero vectors on `[0, 2π)`.
pub fn cmp_angle<T: Scalar>(a: &Point<T>, b: &Point<T>) -> Ordering {
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    match T::cross_sign(a, b) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    }
}

/// `true` when the nonzero vectors point the same way.
pub fn same_direction<T: Scalar>(a: &Point<T>, b: &Point<T>) -> bool {
    T::cross_sign(a, b) == Sign::Zero && T::dot_sign(a, b) == Sign::Positive
}

/// The representative of `v` modulo rotation by `2π/k` (`k ∈ {1, 2, 4}`)
/// whose angle lies in `[0, 2π/k)`.
pub fn canonical_mod<T: Scalar>(v: &Point<T>, k: u32) -> Point<T> {
    match k {
        2 => {
            if half(v) == 1 {
                Point::new(-v.x.clone(), -v.y.clone())
            } else {
                v.clone()
            }
        }
        4 => {
            let mut w = v.clone();
            // rotate by −π/2 until the angle is in [0, π/2): x > 0 and y ≥ 0.
            for _ in 0..4 {
                if w.x.sign() == Sign::Positive && w.y.sign() != Sign::Negative {
                    break;
                }
                w = Point::new(w.y.clone(), -w.x.clone());
            }
            w
        }
        _ => v.clone(),
    }
}
