//! Exact helpers on convex polygons: point location, squared distances and
//! the Hausdorff distance between nested convex polygons.
//!
//! # Hausdorff distance of nested convex polygons
//!
//! For compact convex `I ⊆ O`, `d_H(I, O) = max(sup_{o∈O} d(o, I),
//! sup_{i∈I} d(i, O)) = sup_{o∈O} d(o, I)`, since `d(i, O) = 0` on `I`. The
//! distance to a convex set is a convex function, and a convex function on
//! a polygon attains its maximum at a vertex, so
//! `d_H(I, O) = max over the vertices v of O of d(v, I)`. For `v ∉ I`,
//! `d(v, I)` is the smallest distance from `v` to an edge of `I` (the nearest
//! point of `I` is on its boundary); squared distances from a rational point
//! to a rational segment are rational, so `d_H²` is computed **exactly**
//! and `d_H` is enclosed by a certified square root. If `I ⊆ C ⊆ O` (the
//! centre-of-mass locus between its inner and outer approximations), then
//! `d_H(C, O) ≤ d_H(I, O)` and `d_H(I, C) ≤ d_H(I, O)`.
//!
//! To keep this cheap, each vertex's edge distances are first enclosed in
//! outward-rounded [`Interval`] arithmetic; only the edges whose lower bound
//! does not exceed the smallest upper bound (usually one or two) are
//! evaluated exactly, and only the vertices that can attain the maximum.
//! The filter discards only candidates that provably cannot be the minimum
//! (maximum), so the result is the exact value.

use crate::exact::{Interval, Orientation, Rational};
use crate::geom::{QPoint, Scalar};

/// Squared distance from `p` to the closed segment `[a, b]` (exact).
pub fn dist2_point_segment(p: &QPoint, a: &QPoint, b: &QPoint) -> Rational {
    let d = b - a;
    let len2 = d.norm2();
    let Some(inv) = len2.recip() else {
        return (p - a).norm2();
    };
    let t = (p - a).dot(&d) * inv;
    let t = if t < Rational::ZERO {
        Rational::ZERO
    } else if t > Rational::ONE {
        Rational::ONE
    } else {
        t
    };
    let foot = a + &d.scale(&t);
    (p - &foot).norm2()
}

/// `true` when `p` lies in the closed convex polygon `poly`
/// (counter-clockwise, as [`convex_hull`](crate::geom::convex_hull) returns;
/// 1 or 2 vertices stand for a point or a segment).
pub fn in_convex(p: &QPoint, poly: &[QPoint]) -> bool {
    match poly.len() {
        0 => false,
        1 => poly.first() == Some(p),
        2 => match (poly.first(), poly.get(1)) {
            (Some(a), Some(b)) => dist2_point_segment(p, a, b).is_zero(),
            _ => false,
        },
        n => (0..n).all(|i| match (poly.get(i), poly.get((i + 1) % n)) {
            (Some(a), Some(b)) => Rational::orient2d(a, b, p) != Orientation::Clockwise,
            _ => false,
        }),
    }
}

/// Squared distance from `p` to the closed convex polygon `poly` (0 inside);
/// `None` for an empty polygon.
pub fn dist2_to_convex(p: &QPoint, poly: &[QPoint]) -> Option<Rational> {
    if poly.is_empty() {
        return None;
    }
    if in_convex(p, poly) {
        return Some(Rational::ZERO);
    }
    let n = poly.len();
    let mut best: Option<Rational> = None;
    for i in 0..n {
        let (Some(a), Some(b)) = (poly.get(i), poly.get((i + 1) % n)) else {
            continue;
        };
        let d = dist2_point_segment(p, a, b);
        if best.as_ref().is_none_or(|x| &d < x) {
            best = Some(d);
        }
    }
    best
}

/// The edges of a convex polygon as segments (a point or a segment for 1 or
/// 2 vertices).
fn segments(poly: &[QPoint]) -> Vec<(&QPoint, &QPoint)> {
    let n = poly.len();
    match n {
        0 => Vec::new(),
        1 => poly.first().map(|a| vec![(a, a)]).unwrap_or_default(),
        2 => match (poly.first(), poly.get(1)) {
            (Some(a), Some(b)) => vec![(a, b)],
            _ => Vec::new(),
        },
        _ => (0..n)
            .filter_map(|i| Some((poly.get(i)?, poly.get((i + 1) % n)?)))
            .collect(),
    }
}

type IPoint = (Interval, Interval);

fn ipoint(p: &QPoint) -> IPoint {
    (p.x.enclosure(), p.y.enclosure())
}

/// An interval enclosing the squared distance from `p` to `[a, b]`.
fn dist2_interval(p: IPoint, a: IPoint, b: IPoint) -> Interval {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (wx, wy) = (p.0 - a.0, p.1 - a.1);
    let len2 = dx.square() + dy.square();
    let t = (wx * dx + wy * dy).div(&len2);
    // Clamp to [0, 1] (monotone, so the clamped true value stays inside).
    let clamp = |v: f64| v.clamp(0.0, 1.0); // arch: f64-ok (clamps an enclosure end; monotone map keeps the enclosure valid)
    let t = Interval::new(clamp(t.lo), clamp(t.hi)).unwrap_or(Interval { lo: 0.0, hi: 1.0 });
    let fx = wx - dx * t;
    let fy = wy - dy * t;
    fx.square() + fy.square()
}

/// Exact squared Hausdorff distance `d_H(I, O)²` between a convex polygon
/// `inner` and a convex polygon `outer ⊇ inner` (see the [module
/// docs](self)); `None` when either is empty.
pub fn nested_hausdorff2(inner: &[QPoint], outer: &[QPoint]) -> Option<Rational> {
    if outer.is_empty() || inner.is_empty() {
        return None;
    }
    let segs = segments(inner);
    let isegs: Vec<(IPoint, IPoint)> = segs.iter().map(|(a, b)| (ipoint(a), ipoint(b))).collect();
    // Per outer vertex: an enclosure [lo, hi] of its distance² to `inner`.
    let mut per_vertex: Vec<(usize, f64, f64)> = Vec::with_capacity(outer.len());
    for (vi, v) in outer.iter().enumerate() {
        if in_convex(v, inner) {
            per_vertex.push((vi, 0.0, 0.0));
            continue;
        }
        let pv = ipoint(v);
        let mut lo = f64::INFINITY;
        let mut hi = f64::INFINITY;
        for (a, b) in &isegs {
            let d = dist2_interval(pv, *a, *b);
            lo = lo.min(d.lo); // arch: f64-ok (rigorous enclosure of a minimum)
            hi = hi.min(d.hi); // arch: f64-ok (rigorous enclosure of a minimum)
        }
        per_vertex.push((vi, lo, hi));
    }
    let best_lo = per_vertex.iter().map(|x| x.1).fold(0.0, f64::max); // arch: f64-ok (rigorous lower bound of the maximum)
    let mut worst = Rational::ZERO;
    for &(vi, _, vhi) in &per_vertex {
        // arch: f64-ok (skips only vertices whose distance provably is below the maximum)
        if vhi < best_lo || vhi == 0.0 {
            continue;
        }
        let Some(v) = outer.get(vi) else { continue };
        let pv = ipoint(v);
        let ds: Vec<Interval> = isegs
            .iter()
            .map(|(a, b)| dist2_interval(pv, *a, *b))
            .collect();
        let ub = ds.iter().map(|d| d.hi).fold(f64::INFINITY, f64::min); // arch: f64-ok (rigorous upper bound of the minimum)
        let mut best: Option<Rational> = None;
        for (d, (a, b)) in ds.iter().zip(&segs) {
            // arch: f64-ok (skips only edges that provably are not the nearest)
            if d.lo > ub {
                continue;
            }
            let e = dist2_point_segment(v, a, b);
            if best.as_ref().is_none_or(|x| &e < x) {
                best = Some(e);
            }
        }
        if let Some(b) = best
            && b > worst
        {
            worst = b;
        }
    }
    Some(worst)
}

/// Exact squared Hausdorff distance by brute force (every vertex, every
/// edge); the reference for [`nested_hausdorff2`].
pub fn nested_hausdorff2_brute(inner: &[QPoint], outer: &[QPoint]) -> Option<Rational> {
    if outer.is_empty() {
        return None;
    }
    let mut worst = Rational::ZERO;
    for v in outer {
        let d = dist2_to_convex(v, inner)?;
        if d > worst {
            worst = d;
        }
    }
    Some(worst)
}

/// Exact area of a polygon ring (absolute value; 0 for fewer than 3
/// vertices).
pub fn ring_area(poly: &[QPoint]) -> Rational {
    if poly.len() < 3 {
        return Rational::ZERO;
    }
    let n = poly.len();
    let terms: Vec<Rational> = (0..n)
        .filter_map(|i| Some(poly.get(i)?.cross(poly.get((i + 1) % n)?)))
        .collect();
    (balanced_sum(terms) * Rational::pow2(-1)).abs()
}

/// `Σ terms`, added pairwise in a balanced tree: the vertices of the
/// locus polygons have large, mostly distinct denominators, and a running
/// sum would carry an ever larger common denominator through every step.
pub(crate) fn balanced_sum(mut terms: Vec<Rational>) -> Rational {
    while terms.len() > 1 {
        let mut next = Vec::with_capacity(terms.len().div_ceil(2));
        let mut it = terms.into_iter();
        while let Some(a) = it.next() {
            next.push(match it.next() {
                Some(b) => a + b,
                None => a,
            });
        }
        terms = next;
    }
    terms.pop().unwrap_or(Rational::ZERO)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64) -> QPoint {
        QPoint::from_ints(x, y)
    }

    #[test]
    fn distances_and_hausdorff_of_nested_squares() {
        let outer = vec![p(-2, -2), p(2, -2), p(2, 2), p(-2, 2)];
        let inner = vec![p(-1, -1), p(1, -1), p(1, 1), p(-1, 1)];
        assert_eq!(
            dist2_point_segment(&p(3, 0), &p(0, -1), &p(0, 1)),
            Rational::from_int(9)
        );
        assert_eq!(
            dist2_point_segment(&p(0, 3), &p(0, -1), &p(0, 1)),
            Rational::from_int(4)
        );
        assert!(in_convex(&p(1, 0), &inner));
        assert!(!in_convex(&p(2, 0), &inner));
        // Corner (2,2) is at distance √2 from (1,1).
        assert_eq!(
            nested_hausdorff2(&inner, &outer),
            Some(Rational::from_int(2))
        );
        // A point inner polygon.
        assert_eq!(
            nested_hausdorff2(&[p(0, 0)], &outer),
            Some(Rational::from_int(8))
        );
        assert_eq!(ring_area(&outer), Rational::from_int(16));
        // Filtered = brute force on an irregular pair.
        let inner2 = vec![p(0, 0), p(3, 1), p(2, 5), p(-1, 2)];
        let outer2 = vec![p(-3, -2), p(6, -1), p(5, 8), p(-4, 5)];
        assert_eq!(
            nested_hausdorff2(&inner2, &outer2),
            nested_hausdorff2_brute(&inner2, &outer2)
        );
        assert_eq!(
            nested_hausdorff2(&inner2[..2], &outer2),
            nested_hausdorff2_brute(&inner2[..2], &outer2)
        );
    }
}
