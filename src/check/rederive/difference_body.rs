//! The difference body `P ⊕ (−P)` of a strictly convex polygon, whose
//! support function is the width function (the checker's own merge).

use std::cmp::Ordering;

use crate::exact::Rational;
use crate::geom::{QPoint, cmp_angle};

use super::circle::{diff, neg};

/// The difference body `Q = P ⊕ (−P)` of the strictly convex
/// counter-clockwise polygon `hull` (its support function is the width
/// function of `P`): an O(n) merge of the edge sequences of `P` and `−P` by
/// angle, parallel edges merged. The result is strictly convex,
/// counter-clockwise, centrally symmetric about the origin, and starts at its
/// lowest (then leftmost) vertex. A `hull` with fewer than 3 vertices gives
/// an empty vector; for a hull that is not strictly convex the result is
/// unspecified (but nothing panics).
pub fn difference_body(hull: &[QPoint]) -> Vec<QPoint> {
    let n = hull.len();
    if n < 3 {
        return Vec::new();
    }
    // Lowest-then-leftmost vertex of P, and highest-then-rightmost (whose
    // negation is the lowest-then-leftmost vertex of −P).
    fn key_low(p: &QPoint) -> (&Rational, &Rational) {
        (&p.y, &p.x)
    }
    let mut start = 0usize;
    let mut top = 0usize;
    for i in 1..n {
        if key_low(&hull[i]) < key_low(&hull[start]) {
            start = i;
        }
        if key_low(&hull[i]) > key_low(&hull[top]) {
            top = i;
        }
    }
    let edge = |i: usize| diff(&hull[(i + 1) % n], &hull[i]);
    let ep: Vec<QPoint> = (0..n).map(|t| edge((start + t) % n)).collect();
    let en: Vec<QPoint> = (0..n).map(|t| neg(&edge((top + t) % n))).collect();
    let mut cur = diff(&hull[start], &hull[top]);
    let mut out = Vec::with_capacity(2 * n);
    let (mut i, mut j) = (0usize, 0usize);
    while i < n || j < n {
        out.push(cur.clone());
        let e = if i < n && j < n {
            match cmp_angle(&ep[i], &en[j]) {
                Ordering::Less => {
                    i += 1;
                    ep[i - 1].clone()
                }
                Ordering::Greater => {
                    j += 1;
                    en[j - 1].clone()
                }
                Ordering::Equal => {
                    i += 1;
                    j += 1;
                    &ep[i - 1] + &en[j - 1]
                }
            }
        } else if i < n {
            i += 1;
            ep[i - 1].clone()
        } else {
            j += 1;
            en[j - 1].clone()
        };
        cur = QPoint::new(&cur.x + &e.x, &cur.y + &e.y);
    }
    out
}
