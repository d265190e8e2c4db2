//! Exact squared distances in ℝ³: point–segment, point–triangle (degenerate
//! triangles allowed), point–convex polytope. Every closest point is rational
//! (an orthogonal projection onto a rational line or plane), so every squared
//! distance is an exact rational.

use crate::exact::{Rational, Sign};

use super::point3::QPoint3;
use super::polytope::ConvexPolytope;

/// `dist(p, [a, b])²`.
pub fn dist2_point_segment(p: &QPoint3, a: &QPoint3, b: &QPoint3) -> Rational {
    let ab = b.sub(a);
    let l2 = ab.norm2();
    let Some(r) = l2.recip() else {
        return p.dist2(a);
    };
    let t = p.sub(a).dot(&ab) * r;
    let t = Rational::max(&Rational::ZERO, &Rational::min(&Rational::ONE, &t));
    p.dist2(&a.lerp(b, &t))
}

/// `dist(p, triangle abc)²` (the closed triangle; exact). A degenerate
/// triangle is its longest side.
pub fn dist2_point_triangle(p: &QPoint3, a: &QPoint3, b: &QPoint3, c: &QPoint3) -> Rational {
    let (e1, e2, w) = (b.sub(a), c.sub(a), p.sub(a));
    let (g11, g12, g22) = (e1.norm2(), e1.dot(&e2), e2.norm2());
    let det = &g11 * &g22 - &g12 * &g12;
    if let Some(r) = det.recip() {
        let (r1, r2) = (w.dot(&e1), w.dot(&e2));
        let s = (&g22 * &r1 - &g12 * &r2) * &r;
        let t = (&g11 * &r2 - &g12 * &r1) * &r;
        if s.sign() != Sign::Negative && t.sign() != Sign::Negative && &s + &t <= Rational::ONE {
            let q = a.add(&e1.scale(&s)).add(&e2.scale(&t));
            return p.dist2(&q);
        }
    }
    let d = [
        dist2_point_segment(p, a, b),
        dist2_point_segment(p, b, c),
        dist2_point_segment(p, c, a),
    ];
    d.into_iter().min().unwrap_or(Rational::ZERO)
}

/// `dist(p, P)²` for a convex polytope (zero inside). Outside, the closest
/// point lies on a face whose plane `p` violates (the closest point of a
/// convex set is seen across a separating supporting plane), so only those
/// faces are scanned.
pub fn dist2_point_polytope(p: &QPoint3, poly: &ConvexPolytope) -> Rational {
    let v = poly.vertices();
    let mut best: Option<Rational> = None;
    for f in poly.faces() {
        if f.normal.dot(p) <= f.offset {
            continue;
        }
        let k = f.vertices.len();
        for i in 1..k.saturating_sub(1) {
            let d = dist2_point_triangle(
                p,
                &v[f.vertices[0]],
                &v[f.vertices[i]],
                &v[f.vertices[i + 1]],
            );
            if best.as_ref().is_none_or(|b| &d < b) {
                best = Some(d);
            }
        }
    }
    best.unwrap_or(Rational::ZERO)
}

/// `dist(p, conv S)²` for a finite set `S` that may be flat (coplanar,
/// collinear or a single point), by the minimum over all triangles of three
/// points of `S` (exact when `conv S` is at most 2-dimensional, by
/// Carathéodory's theorem; an upper bound otherwise). `O(|S|³)`.
pub fn dist2_point_flat_hull(p: &QPoint3, s: &[QPoint3]) -> Option<Rational> {
    let mut best: Option<Rational> = None;
    let mut take = |d: Rational| {
        if best.as_ref().is_none_or(|b| &d < b) {
            best = Some(d);
        }
    };
    for (i, a) in s.iter().enumerate() {
        take(p.dist2(a));
        for (j, b) in s.iter().enumerate().skip(i + 1) {
            take(dist2_point_segment(p, a, b));
            for c in &s[j + 1..] {
                take(dist2_point_triangle(p, a, b, c));
            }
        }
    }
    best
}
