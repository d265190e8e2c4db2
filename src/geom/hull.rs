//! Convex hull (Andrew's monotone chain), generic over the scalar, so the same
//! code gives the exact hull (filtered predicates) and the f64 one.

use crate::exact::Orientation;

use super::point::Point;
use super::scalar::Scalar;

/// The strictly convex hull of `points`, counter-clockwise, starting at the
/// lexicographically smallest point; collinear and repeated points removed.
/// Returns fewer than 3 points when all points are collinear.
pub fn convex_hull<T: Scalar>(points: &[Point<T>]) -> Vec<Point<T>> {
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
