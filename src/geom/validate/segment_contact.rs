//! Exact contact of two closed segments and exact point location relative
//! to a ring (winding number), generic over the scalar.

use crate::exact::{Orientation, Rational};
use crate::geom::point::{Point, QPoint};
use crate::geom::scalar::Scalar;

use super::region_issue::{ApproxPoint, Contact};

/// Where a point lies relative to a closed ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RingLocation {
    /// Strictly inside.
    Inside,
    /// On the boundary.
    Boundary,
    /// Strictly outside.
    Outside,
}

/// Exact point location relative to a ring (any orientation; meaningful for
/// simple rings), by the winding number.
pub fn point_in_ring<T: Scalar>(p: &Point<T>, ring: &[Point<T>]) -> RingLocation {
    let n = ring.len();
    if n == 0 {
        return RingLocation::Outside;
    }
    let mut winding: i64 = 0;
    for i in 0..n {
        let a = &ring[i];
        let b = &ring[(i + 1) % n];
        let o = T::orient2d(a, b, p);
        if o == Orientation::Collinear && within_box(a, b, p) {
            return RingLocation::Boundary;
        }
        if a.y <= p.y {
            if b.y > p.y && o == Orientation::CounterClockwise {
                winding += 1;
            }
        } else if b.y <= p.y && o == Orientation::Clockwise {
            winding -= 1;
        }
    }
    if winding != 0 {
        RingLocation::Inside
    } else {
        RingLocation::Outside
    }
}

/// How the closed segments `[a, b]` and `[c, d]` meet, exactly; `None` when
/// they are disjoint. Degenerate (zero-length) segments are treated as points.
pub fn segment_contact<T: Scalar>(
    a: &Point<T>,
    b: &Point<T>,
    c: &Point<T>,
    d: &Point<T>,
) -> Option<Contact> {
    use Orientation::Collinear as C;
    let o1 = T::orient2d(a, b, c);
    let o2 = T::orient2d(a, b, d);
    let o3 = T::orient2d(c, d, a);
    let o4 = T::orient2d(c, d, b);
    if o1 != C && o2 != C && o3 != C && o4 != C {
        return if o1 != o2 && o3 != o4 {
            Some(Contact::Cross)
        } else {
            None
        };
    }
    if o1 == C && o2 == C && o3 == C && o4 == C {
        // All four points on one line: lexicographic order is the order along it.
        let (lo1, hi1) = ordered(a, b);
        let (lo2, hi2) = ordered(c, d);
        let start = if lo1 >= lo2 { lo1 } else { lo2 };
        let end = if hi1 <= hi2 { hi1 } else { hi2 };
        return if start < end {
            Some(Contact::Overlap)
        } else if start == end {
            Some(Contact::Touch)
        } else {
            None
        };
    }
    let touches = (o1 == C && within_box(a, b, c))
        || (o2 == C && within_box(a, b, d))
        || (o3 == C && within_box(c, d, a))
        || (o4 == C && within_box(c, d, b));
    if touches { Some(Contact::Touch) } else { None }
}

fn ordered<'a, T: Scalar>(a: &'a Point<T>, b: &'a Point<T>) -> (&'a Point<T>, &'a Point<T>) {
    if a <= b { (a, b) } else { (b, a) }
}

/// `p` within the closed bounding box of `a`, `b` (for collinear `p`: on the segment).
pub(super) fn within_box<T: Scalar>(a: &Point<T>, b: &Point<T>, p: &Point<T>) -> bool {
    let in_range = |u: &T, v: &T, w: &T| (u <= w && w <= v) || (v <= w && w <= u);
    in_range(&a.x, &b.x, &p.x) && in_range(&a.y, &b.y, &p.y)
}

/// An approximate point where two segments meet (for messages).
pub(super) fn contact_point(
    a: &QPoint,
    b: &QPoint,
    c: &QPoint,
    d: &QPoint,
    contact: Contact,
) -> ApproxPoint {
    match contact {
        Contact::Cross => {
            let r = b - a;
            let s = d - c;
            let den = r.cross(&s);
            if den.is_zero() {
                return ApproxPoint::of(a);
            }
            let t = (c - a).cross(&s) / den;
            ApproxPoint::of(&(a + &r.scale(&t)))
        }
        Contact::Touch | Contact::Overlap => {
            for (p, (u, v)) in [(a, (c, d)), (b, (c, d)), (c, (a, b)), (d, (a, b))] {
                if Rational::orient2d(u, v, p) == Orientation::Collinear && within_box(u, v, p) {
                    return ApproxPoint::of(p);
                }
            }
            ApproxPoint::of(a)
        }
    }
}
