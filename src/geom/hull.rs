//! Convex hull (Andrew's monotone chain), generic over the scalar, so the same
//! code gives the exact hull (filtered predicates) and the f64 one.

use crate::exact::Orientation;

use super::point::Point;
use super::scalar::{Scalar, SmallIntFrame};

/// The strictly convex hull of `points`, counter-clockwise, starting at the
/// lexicographically smallest point; collinear and repeated points removed.
/// Returns fewer than 3 points when all points are collinear.
pub fn convex_hull<T: Scalar>(points: &[Point<T>]) -> Vec<Point<T>> {
    match T::small_integer_frame(points) {
        Some(frame) => small_integer_hull(points, &frame),
        None => generic_hull(points),
    }
}

/// Andrew's chain on a small integer grid (`frame` is `L · points`, `L > 0`:
/// the same order and orientations, decided exactly in `i128`), returning
/// the original points: the same hull as [`generic_hull`].
fn small_integer_hull<T: Scalar>(points: &[Point<T>], frame: &SmallIntFrame) -> Vec<Point<T>> {
    let c = &frame.coords;
    let mut idx: Vec<usize> = (0..points.len()).collect();
    idx.sort_by_key(|&i| c[i]);
    idx.dedup_by_key(|i| c[*i]);
    if idx.len() < 3 {
        return idx.iter().map(|&i| points[i].clone()).collect();
    }
    let chain = |order: &mut dyn Iterator<Item = usize>| {
        let mut h: Vec<usize> = Vec::with_capacity(idx.len());
        for p in order {
            while h.len() >= 2
                && frame.orient2d(h[h.len() - 2], h[h.len() - 1], p)
                    != Orientation::CounterClockwise
            {
                h.pop();
            }
            h.push(p);
        }
        h.pop();
        h
    };
    let mut hull = chain(&mut idx.iter().copied());
    hull.extend(chain(&mut idx.iter().rev().copied()));
    hull.iter().map(|&i| points[i].clone()).collect()
}

/// Andrew's chain with the scalar's own predicates.
fn generic_hull<T: Scalar>(points: &[Point<T>]) -> Vec<Point<T>> {
    let mut pts: Vec<Point<T>> = points.to_vec();
    pts.sort_by(|a, b| {
        a.x.partial_cmp(&b.x)
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.y.partial_cmp(&b.y).unwrap_or(std::cmp::Ordering::Equal))
    });
    pts.dedup_by(|a, b| a.x == b.x && a.y == b.y);
    if pts.len() < 3 {
        return pts;
    }
    let mut lower: Vec<Point<T>> = Vec::with_capacity(pts.len());
    for p in &pts {
        while lower.len() >= 2
            && T::orient2d(&lower[lower.len() - 2], &lower[lower.len() - 1], p)
                != Orientation::CounterClockwise
        {
            lower.pop();
        }
        lower.push(p.clone());
    }
    let mut upper: Vec<Point<T>> = Vec::with_capacity(pts.len());
    for p in pts.iter().rev() {
        while upper.len() >= 2
            && T::orient2d(&upper[upper.len() - 2], &upper[upper.len() - 1], p)
                != Orientation::CounterClockwise
        {
            upper.pop();
        }
        upper.push(p.clone());
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::QPoint;

    #[test]
    fn hull_drops_interior_collinear_and_repeated_points() {
        let p = |x, y| QPoint::from_ints(x, y);
        let pts = vec![
            p(0, 0),
            p(2, 0),
            p(4, 0),
            p(4, 4),
            p(0, 4),
            p(2, 2),
            p(0, 4),
            p(0, 2),
        ];
        let h = convex_hull(&pts);
        assert_eq!(h, vec![p(0, 0), p(4, 0), p(4, 4), p(0, 4)]);
    }

    use crate::exact::Rational;
    use proptest::prelude::*;

    /// Points on a small grid (many collinear and repeated ones), scaled by
    /// a rational so that the fast path sees non-trivial denominators.
    fn grid_points() -> impl Strategy<Value = (Vec<(i64, i64)>, i64, i64)> {
        (
            proptest::collection::vec((-6i64..7, -6i64..7), 0..40),
            1i64..12,
            1i64..12,
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]
        /// The small-integer hull is the generic exact hull, on inputs with
        /// repeated, collinear and all-collinear points.
        #[test]
        fn small_integer_hull_is_the_generic_hull((pts, num, den) in grid_points()) {
            let s = Rational::from_frac(num, den).unwrap();
            let q: Vec<QPoint> = pts
                .iter()
                .map(|&(x, y)| {
                    crate::geom::Point::new(&Rational::from_int(x) * &s, &Rational::from_int(y) * &s)
                })
                .collect();
            let frame = Rational::small_integer_frame(&q).expect("small grid");
            prop_assert_eq!(small_integer_hull(&q, &frame), generic_hull(&q));
            prop_assert_eq!(convex_hull(&q), generic_hull(&q));
        }
    }

    #[test]
    fn coordinates_too_large_for_the_fast_path_use_the_generic_hull() {
        let p = |x: Rational, y: i64| crate::geom::Point::new(x, Rational::from_int(y));
        let big = Rational::pow2(70);
        let pts = vec![
            p(Rational::ZERO, 0),
            p(big.clone(), 0),
            p(big.clone(), 1),
            p(Rational::ZERO, 1),
            p(Rational::pow2(69), 0),
        ];
        assert!(Rational::small_integer_frame(&pts).is_none());
        assert_eq!(convex_hull(&pts).len(), 4);
    }

    #[test]
    fn collinear_input_gives_degenerate_hull() {
        let p = |x, y| QPoint::from_ints(x, y);
        let h = convex_hull(&[p(0, 0), p(1, 1), p(2, 2), p(3, 3)]);
        assert_eq!(h.len(), 2);
    }

    #[test]
    fn exact_hull_sees_what_f64_would_misjudge() {
        // Three nearly collinear points: the middle one is above the chord by 2^-60.
        let a = QPoint::from_ints(0, 0);
        let b = crate::geom::Point::new(
            crate::exact::Rational::from_int(1),
            crate::exact::Rational::pow2(-60) + crate::exact::Rational::from_int(1),
        );
        let c = QPoint::from_ints(2, 2);
        let d = QPoint::from_ints(1, -1);
        let h = convex_hull(&[a, b.clone(), c, d]);
        assert!(h.contains(&b));
    }
}
