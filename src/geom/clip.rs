//! Clipping a polygon by a closed half-plane `{p : a·x + b·y ≤ c}`
//! (Sutherland–Hodgman for one plane), generic over the scalar: exact for
//! [`Rational`](crate::exact::Rational) vertices.
//!
//! For a convex ring the result is the convex intersection. For a non-convex
//! ring the result is the correct region, but pieces cut apart by the line
//! may be joined by zero-width "bridges" along the line (a weakly simple
//! ring); area and centroid ([`area_centroid`](super::area_centroid)) are
//! still exact.

use crate::exact::Sign;

use super::point::Point;
use super::region::Region;
use super::scalar::Scalar;

/// The closed half-plane `{(x, y) : a·x + b·y ≤ c}`.
#[derive(Clone, Debug, PartialEq)]
pub struct HalfPlane<T> {
    /// Coefficient of x.
    pub a: T,
    /// Coefficient of y.
    pub b: T,
    /// Bound.
    pub c: T,
}

impl<T: Scalar> HalfPlane<T> {
    /// `{a·x + b·y ≤ c}`. With `a = b = 0` it is the whole plane when
    /// `c ≥ 0` and empty otherwise.
    pub fn new(a: T, b: T, c: T) -> Self {
        HalfPlane { a, b, c }
    }

    /// The closed half-plane to the left of the directed line `p → q` (the
    /// whole plane, as the degenerate case, when `p == q`).
    pub fn left_of(p: &Point<T>, q: &Point<T>) -> Self {
        // Left of p→q: cross(q − p, x − p) ≥ 0
        //   ⇔ (q.y − p.y)·x − (q.x − p.x)·y ≤ (q.y − p.y)·p.x − (q.x − p.x)·p.y.
        let dx = q.x.clone() - p.x.clone();
        let dy = q.y.clone() - p.y.clone();
        let c = dy.clone() * p.x.clone() - dx.clone() * p.y.clone();
        HalfPlane { a: dy, b: -dx, c }
    }

    /// `a·x + b·y − c`: negative inside, zero on the line, positive outside.
    pub fn excess(&self, p: &Point<T>) -> T {
        self.a.clone() * p.x.clone() + self.b.clone() * p.y.clone() - self.c.clone()
    }

    /// `true` when `p` is in the closed half-plane.
    pub fn contains(&self, p: &Point<T>) -> bool {
        self.excess(p).sign() != Sign::Positive
    }
}

/// Clip a closed ring (either orientation; the last vertex joins the first)
/// to the half-plane, keeping the orientation. Vertices on the line are
/// kept; new vertices are the exact crossing points of edges with the line.
/// Returns an empty ring when fewer than 3 vertices remain (the
/// intersection is empty, a point or a segment).
pub fn clip_ring<T: Scalar>(ring: &[Point<T>], hp: &HalfPlane<T>) -> Vec<Point<T>> {
    let n = ring.len();
    if n == 0 {
        return Vec::new();
    }
    let excess: Vec<T> = ring.iter().map(|p| hp.excess(p)).collect();
    let signs: Vec<Sign> = excess.iter().map(|e| e.sign()).collect();
    if signs.iter().all(|s| *s != Sign::Positive) {
        return if n >= 3 { ring.to_vec() } else { Vec::new() };
    }
    let mut out: Vec<Point<T>> = Vec::with_capacity(n + 2);
    for i in 0..n {
        let j = (i + 1) % n;
        let (p, q) = (&ring[i], &ring[j]);
        if signs[i] != Sign::Positive {
            push_distinct(&mut out, p.clone());
        }
        let crosses = matches!(
            (signs[i], signs[j]),
            (Sign::Negative, Sign::Positive) | (Sign::Positive, Sign::Negative)
        );
        if crosses {
            // t = e_p / (e_p − e_q) ∈ (0, 1); the denominator is nonzero
            // because the signs are strictly opposite.
            let den = excess[i].clone() - excess[j].clone();
            let t = excess[i].clone() / den;
            let d = q - p;
            push_distinct(&mut out, p + &d.scale(&t));
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    if out.len() < 3 { Vec::new() } else { out }
}

fn push_distinct<T: Scalar>(out: &mut Vec<Point<T>>, p: Point<T>) {
    if out.last() != Some(&p) {
        out.push(p);
    }
}

/// Clip every ring of a region to the half-plane; holes that vanish are
/// dropped, and an empty outline gives an empty region. Because the
/// half-plane is convex, `(outline ∖ holes) ∩ H = (outline ∩ H) ∖ (holes ∩ H)`,
/// so area and centroid of the result are those of the clipped region.
pub fn clip_region<T: Scalar>(region: &Region<T>, hp: &HalfPlane<T>) -> Region<T> {
    let outline = clip_ring(&region.outline, hp);
    if outline.is_empty() {
        return Region {
            outline,
            holes: Vec::new(),
        };
    }
    let holes = region
        .holes
        .iter()
        .map(|h| clip_ring(h, hp))
        .filter(|h| !h.is_empty())
        .collect();
    Region { outline, holes }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;
    use crate::geom::{QPoint, area_centroid, twice_signed_area};

    fn q(n: i64, d: i64) -> Rational {
        Rational::from_frac(n, d).unwrap()
    }

    fn square() -> Vec<QPoint> {
        vec![
            QPoint::from_ints(0, 0),
            QPoint::from_ints(4, 0),
            QPoint::from_ints(4, 4),
            QPoint::from_ints(0, 4),
        ]
    }

    #[test]
    fn diagonal_cut_of_square_gives_exact_triangle() {
        // x + y ≤ 4 keeps the lower-left triangle, area 8, centroid (4/3, 4/3).
        let hp = HalfPlane::new(Rational::ONE, Rational::ONE, Rational::from_int(4));
        let r = clip_ring(&square(), &hp);
        assert_eq!(r.len(), 3);
        let (a, c) = area_centroid(&Region::simple(r)).unwrap();
        assert_eq!(a, Rational::from_int(8));
        assert_eq!(c, QPoint::new(q(4, 3), q(4, 3)));
    }

    #[test]
    fn oblique_cut_has_rational_crossings() {
        // 3x + y ≤ 5 on the 4×4 square: crosses y=0 at x=5/3 and y=4 at x=1/3.
        // Kept trapezoid: (0,0), (5/3,0), (1/3,4), (0,4): area = 4·(5/3 + 1/3)/2 = 4.
        let hp = HalfPlane::new(Rational::from_int(3), Rational::ONE, Rational::from_int(5));
        let r = clip_ring(&square(), &hp);
        assert!(r.contains(&QPoint::new(q(5, 3), Rational::ZERO)));
        assert!(r.contains(&QPoint::new(q(1, 3), Rational::from_int(4))));
        let a2 = twice_signed_area(&r);
        assert_eq!(a2, Rational::from_int(8));
        // Orientation kept (counter-clockwise input → positive area).
        let mut cw = square();
        cw.reverse();
        assert_eq!(
            twice_signed_area(&clip_ring(&cw, &hp)),
            Rational::from_int(-8)
        );
    }

    #[test]
    fn all_inside_all_outside_and_touching() {
        let all = HalfPlane::new(Rational::ONE, Rational::ZERO, Rational::from_int(10));
        assert_eq!(clip_ring(&square(), &all), square());
        let none = HalfPlane::new(Rational::ONE, Rational::ZERO, Rational::from_int(-1));
        assert!(clip_ring(&square(), &none).is_empty());
        // x ≤ 0 touches the left edge only: a segment, so empty.
        let edge = HalfPlane::new(Rational::ONE, Rational::ZERO, Rational::ZERO);
        assert!(clip_ring(&square(), &edge).is_empty());
        // −x − y ≤ 0 … through the corner (0,0) and keeping everything.
        let corner = HalfPlane::new(-Rational::ONE, -Rational::ONE, Rational::ZERO);
        assert_eq!(
            twice_signed_area(&clip_ring(&square(), &corner)),
            Rational::from_int(32)
        );
        // Degenerate plane 0 ≤ c.
        let whole = HalfPlane::new(Rational::ZERO, Rational::ZERO, Rational::ZERO);
        assert_eq!(clip_ring(&square(), &whole), square());
        let empty = HalfPlane::new(Rational::ZERO, Rational::ZERO, -Rational::ONE);
        assert!(clip_ring(&square(), &empty).is_empty());
        assert!(clip_ring::<Rational>(&[], &whole).is_empty());
    }

    #[test]
    fn vertex_on_the_line_is_kept_once() {
        // y ≤ 2 on a diamond with vertices (2,0),(4,2),(2,4),(0,2): two vertices on the line.
        let d = vec![
            QPoint::from_ints(2, 0),
            QPoint::from_ints(4, 2),
            QPoint::from_ints(2, 4),
            QPoint::from_ints(0, 2),
        ];
        let hp = HalfPlane::new(Rational::ZERO, Rational::ONE, Rational::from_int(2));
        let r = clip_ring(&d, &hp);
        assert_eq!(
            r,
            vec![
                QPoint::from_ints(2, 0),
                QPoint::from_ints(4, 2),
                QPoint::from_ints(0, 2)
            ]
        );
        assert_eq!(twice_signed_area(&r), Rational::from_int(8));
    }

    #[test]
    fn left_of_keeps_the_left_side() {
        // Left of (0,1)→(4,3) on the square: area above the line y = 1 + x/2:
        // total 16 − below (trapezoid with heights 1 and 3 over width 4 = 8) = 8.
        let hp = HalfPlane::left_of(&QPoint::from_ints(0, 1), &QPoint::from_ints(4, 3));
        assert!(hp.contains(&QPoint::from_ints(0, 4)));
        assert!(!hp.contains(&QPoint::from_ints(4, 0)));
        assert_eq!(
            twice_signed_area(&clip_ring(&square(), &hp)),
            Rational::from_int(16)
        );
    }

    #[test]
    fn non_convex_ring_and_region_with_hole() {
        // U shape: x ∈ [0,6], y ∈ [0,4] minus the notch [2,4]×[1,4]; area 24 − 6 = 18.
        let u: Vec<QPoint> = [
            (0, 0),
            (6, 0),
            (6, 4),
            (4, 4),
            (4, 1),
            (2, 1),
            (2, 4),
            (0, 4),
        ]
        .iter()
        .map(|&(x, y)| QPoint::from_ints(x, y))
        .collect();
        // y ≥ 2 (−y ≤ −2): two prongs [0,2]×[2,4] and [4,6]×[2,4], area 8, bridged along y = 2.
        let hp = HalfPlane::new(Rational::ZERO, -Rational::ONE, Rational::from_int(-2));
        let r = clip_ring(&u, &hp);
        assert_eq!(twice_signed_area(&r), Rational::from_int(16));
        let (_, c) = area_centroid(&Region::simple(r)).unwrap();
        assert_eq!(c, QPoint::new(Rational::from_int(3), Rational::from_int(3)));

        // Square 4×4 with hole [1,2]², clipped to x ≤ 3/2: 6 − 1/2 = 11/2.
        let mut hole = vec![
            QPoint::from_ints(1, 1),
            QPoint::from_ints(2, 1),
            QPoint::from_ints(2, 2),
            QPoint::from_ints(1, 2),
        ];
        hole.reverse();
        let reg = Region {
            outline: square(),
            holes: vec![hole],
        };
        let hp = HalfPlane::new(Rational::ONE, Rational::ZERO, q(3, 2));
        let cr = clip_region(&reg, &hp);
        assert_eq!(cr.holes.len(), 1);
        let (a, _) = area_centroid(&cr).unwrap();
        assert_eq!(a, q(11, 2));
        let away = HalfPlane::new(Rational::ONE, Rational::ZERO, Rational::from_int(-5));
        assert!(clip_region(&reg, &away).outline.is_empty());
    }

    #[test]
    fn f64_clipping_agrees_approximately() {
        let sq: Vec<Point<f64>> = square().iter().map(|p| p.approx()).collect();
        let hp = HalfPlane::new(3.0, 1.0, 5.0);
        let r = clip_ring(&sq, &hp);
        assert!((twice_signed_area(&r) - 8.0).abs() < 1e-12);
    }
}
