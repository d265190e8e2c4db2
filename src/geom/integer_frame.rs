//! The hull and the centre scaled by the common denominator `L` of all their
//! coordinates, so that every coordinate is an integer (a rational with
//! denominator 1).
//!
//! Every test a transfer-function derivation makes is invariant under the
//! uniform scaling `p ↦ L·p` with `L > 0`: orientations, signs of dot and
//! cross products of differences, exact equality of difference vectors (a
//! symmetry test), and the directions it outputs (positive multiples of the
//! unscaled ones). So a derivation on the scaled points has the same result,
//! while its differences and products are integer operations without any
//! gcd. Used by the checker's re-derivation and by `certify` (each on its
//! own derivation).

use dashu::base::{BitTest, Gcd};
use dashu::integer::{IBig, UBig};

use super::QPoint;
use crate::exact::Rational;

/// Largest common denominator (bits) that is scaled away; beyond it the
/// rational coordinates are used as given (same results, slower).
const MAX_COMMON_DENOMINATOR_BITS: usize = 2048;

/// `(L·hull, L·centre)` with `L` the least common denominator of every
/// coordinate, or `None` when `L` has more than
/// [`MAX_COMMON_DENOMINATOR_BITS`] bits (or is already 1).
pub fn integer_frame(hull: &[QPoint], centre: &QPoint) -> Option<(Vec<QPoint>, QPoint)> {
    let mut l = UBig::ONE;
    for p in hull.iter().chain(std::iter::once(centre)) {
        for v in [&p.x, &p.y] {
            let d = v.denom();
            if !(&l % d).is_zero() {
                let g = l.clone().gcd(d);
                l = &l / &g * d;
                if l.bit_len() > MAX_COMMON_DENOMINATOR_BITS {
                    return None;
                }
            }
        }
    }
    if l.is_one() {
        return None;
    }
    let li = IBig::from(l);
    let scale = |v: &Rational| {
        let d = v.denom();
        let factor = if d.is_one() {
            li.clone()
        } else {
            &li / IBig::from(d.clone())
        };
        Rational::from_ibig(v.numer() * factor)
    };
    let pt = |p: &QPoint| QPoint::new(scale(&p.x), scale(&p.y));
    Some((hull.iter().map(pt).collect(), pt(centre)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::same_direction;

    fn q(s: &str) -> Rational {
        Rational::parse(s).unwrap()
    }

    #[test]
    fn scaled_points_are_integer_multiples_by_one_positive_factor() {
        let hull = vec![
            QPoint::new(q("1/3"), q("-2/7")),
            QPoint::new(q("5/2"), q("1/9")),
            QPoint::new(q("-4/5"), q("3")),
        ];
        let c = QPoint::new(q("1/11"), q("1/6"));
        let (h, s) = integer_frame(&hull, &c).unwrap();
        let factor = &h[0].x / &hull[0].x;
        assert_eq!(
            factor,
            Rational::from_int(3 * 7 * 2 * 9 * 5 * 11 * 2 / 2 / 3)
        );
        for (a, b) in hull.iter().zip(&h).chain([(&c, &s)]) {
            assert!(b.x.denom().is_one() && b.y.denom().is_one());
            assert_eq!(&a.x * &factor, b.x);
            assert_eq!(&a.y * &factor, b.y);
            assert!(same_direction(a, b) || a.x.is_zero() && a.y.is_zero());
        }
        // Already integral: nothing to do.
        let ints = vec![QPoint::from_ints(0, 0), QPoint::from_ints(3, 1)];
        assert!(integer_frame(&ints, &QPoint::from_ints(1, 1)).is_none());
        // A denominator beyond the limit: the rational points are kept.
        let huge = QPoint::new(Rational::pow2(-3000), q("1"));
        assert!(integer_frame(&ints, &huge).is_none());
    }
}
