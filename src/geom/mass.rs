//! Area and centroid of polygon regions (outline minus holes, uniform
//! density), generic over the scalar: exact for rational vertices.

use super::point::Point;
use super::region::Region;
use super::scalar::Scalar;

/// Twice the signed area of a closed ring (positive when counter-clockwise).
pub fn twice_signed_area<T: Scalar>(ring: &[Point<T>]) -> T {
    T::ring_sums(ring).0
}

/// Area and centroid of a region. Ring orientation does not matter: the
/// outline counts positively and every hole negatively. Returns `None` when
/// the area is not positive.
pub fn area_centroid<T: Scalar>(region: &Region<T>) -> Option<(T, Point<T>)> {
    let mut a2 = T::zero();
    let mut m = Point::new(T::zero(), T::zero());
    let mut add_ring = |ring: &[Point<T>], positive: bool| {
        let (sa, mut sm) = T::ring_sums(ring);
        let mut sa_abs = sa.clone();
        if sa.sign() == crate::exact::Sign::Negative {
            sa_abs = -sa;
            sm = Point::new(-sm.x, -sm.y);
        }
        if positive {
            a2 = a2.clone() + sa_abs;
            m = &m + &sm;
        } else {
            a2 = a2.clone() - sa_abs;
            m = &m - &sm;
        }
    };
    add_ring(&region.outline, true);
    for h in &region.holes {
        add_ring(h, false);
    }
    if a2.sign() != crate::exact::Sign::Positive {
        return None;
    }
    // centroid = (Σ moment / 6) / (Σ 2A / 2) = Σ moment / (3 · Σ 2A)
    let three_a2 = a2.clone() * T::from_i64(3);
    let c = Point::new(m.x / three_a2.clone(), m.y / three_a2);
    Some((a2 / T::from_i64(2), c))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;
    use crate::geom::QPoint;

    fn sq(x0: i64, y0: i64, s: i64) -> Vec<QPoint> {
        vec![
            QPoint::from_ints(x0, y0),
            QPoint::from_ints(x0 + s, y0),
            QPoint::from_ints(x0 + s, y0 + s),
            QPoint::from_ints(x0, y0 + s),
        ]
    }

    #[test]
    fn square_with_offset_hole_has_exact_centroid() {
        // 4×4 square minus a 1×1 hole at [2,3]²: area 15,
        // centroid = (16·(2,2) − 1·(2.5,2.5)) / 15 = (59/30, 59/30).
        let mut hole = sq(2, 2, 1);
        hole.reverse();
        let r = Region {
            outline: sq(0, 0, 4),
            holes: vec![hole],
        };
        let (a, c) = area_centroid(&r).unwrap();
        assert_eq!(a, Rational::from_int(15));
        assert_eq!(c.x, Rational::from_frac(59, 30).unwrap());
        assert_eq!(c.y, Rational::from_frac(59, 30).unwrap());
    }

    #[test]
    fn orientation_of_rings_does_not_matter() {
        let mut cw = sq(0, 0, 2);
        cw.reverse();
        let r = Region {
            outline: cw,
            holes: vec![],
        };
        let (a, c) = area_centroid(&r).unwrap();
        assert_eq!(a, Rational::from_int(4));
        assert_eq!(c, QPoint::from_ints(1, 1));
    }
}
