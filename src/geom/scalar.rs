//! The number types geometry is generic over, and the predicate each one
//! chooses (like geo's `GeoNum::Ker`): `f64` uses plain floating point (the
//! untrusted fast path), [`Rational`] uses filtered exact predicates.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

use dashu::base::{BitTest, Gcd};
use dashu::integer::{IBig, UBig};

use crate::exact::{Orientation, Rational, Sign, det2_sign, dot2_sign, filtered_sign};

use super::point::Point;

/// The sign of an f64 (the untrusted fast path only; NaN counts as zero).
pub fn f64_sign(x: f64) -> Sign {
    if x > 0.0 {
        Sign::Positive
    } else if x < 0.0 {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

/// A number type for planar geometry.
pub trait Scalar:
    Clone
    + Debug
    + PartialOrd
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Additive identity.
    fn zero() -> Self;
    /// The integer `n`.
    fn from_i64(n: i64) -> Self;
    /// Sign of the value (exact for [`Rational`]).
    fn sign(&self) -> Sign;
    /// Orientation of the triple `(a, b, c)`: the sign of `cross(b − a, c − a)`.
    fn orient2d(a: &Point<Self>, b: &Point<Self>, c: &Point<Self>) -> Orientation;
    /// Approximate value, for plots and the fast path.
    fn approx(&self) -> f64;
    /// Sign of `cross(u, v)` (filtered for [`Rational`]).
    fn cross_sign(u: &Point<Self>, v: &Point<Self>) -> Sign;
    /// Sign of `dot(u, v)` (filtered for [`Rational`]).
    fn dot_sign(u: &Point<Self>, v: &Point<Self>) -> Sign;
    /// Twice the signed area of a closed ring and six times its first
    /// moment, `(Σ cross(pᵢ, pᵢ₊₁), Σ (pᵢ + pᵢ₊₁)·cross(pᵢ, pᵢ₊₁))`.
    /// [`Rational`] overrides this with integer arithmetic over a common
    /// denominator (same value, no normalisation per operation).
    fn ring_sums(ring: &[Point<Self>]) -> (Self, Point<Self>) {
        let n = ring.len();
        let (mut a, mut mx, mut my) = (Self::zero(), Self::zero(), Self::zero());
        for i in 0..n {
            let (p, q) = (&ring[i], &ring[(i + 1) % n]);
            let c = p.cross(q);
            a = a + c.clone();
            mx = mx + (p.x.clone() + q.x.clone()) * c.clone();
            my = my + (p.y.clone() + q.y.clone()) * c;
        }
        (a, Point::new(mx, my))
    }
}

/// Largest common denominator [`Rational::ring_sums`] uses integer
/// arithmetic for (bits); rings with a larger one use the generic sums.
const RING_SUMS_MAX_DENOM_BITS: usize = 512;

impl Scalar for f64 {
    fn zero() -> Self {
        0.0
    }
    fn from_i64(n: i64) -> Self {
        n as f64
    }
    fn sign(&self) -> Sign {
        f64_sign(*self)
    }
    fn orient2d(a: &Point<f64>, b: &Point<f64>, c: &Point<f64>) -> Orientation {
        let d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        f64_sign(d).into()
    }
    fn approx(&self) -> f64 {
        *self
    }
    fn cross_sign(u: &Point<f64>, v: &Point<f64>) -> Sign {
        f64_sign(u.x * v.y - u.y * v.x)
    }
    fn dot_sign(u: &Point<f64>, v: &Point<f64>) -> Sign {
        f64_sign(u.x * v.x + u.y * v.y)
    }
}

impl Scalar for Rational {
    fn zero() -> Self {
        Rational::ZERO
    }
    fn from_i64(n: i64) -> Self {
        Rational::from_int(n)
    }
    fn sign(&self) -> Sign {
        // The sign of the reduced numerator: exact, and cheaper than any
        // enclosure (the filter would only add work here).
        Rational::sign(self)
    }
    fn orient2d(a: &Point<Rational>, b: &Point<Rational>, c: &Point<Rational>) -> Orientation {
        let (ax, ay) = (a.x.enclosure(), a.y.enclosure());
        let ux = b.x.enclosure() - ax;
        let uy = b.y.enclosure() - ay;
        let vx = c.x.enclosure() - ax;
        let vy = c.y.enclosure() - ay;
        let filter = ux * vy - uy * vx;
        let s = filtered_sign(filter, || {
            let ux = &b.x - &a.x;
            let uy = &b.y - &a.y;
            let vx = &c.x - &a.x;
            let vy = &c.y - &a.y;
            ux * vy - uy * vx
        });
        s.into()
    }
    fn approx(&self) -> f64 {
        self.to_f64()
    }
    fn cross_sign(u: &Point<Rational>, v: &Point<Rational>) -> Sign {
        cross_sign(u, v)
    }
    fn ring_sums(ring: &[Point<Rational>]) -> (Rational, Point<Rational>) {
        // Common denominator L of every coordinate; X = x·L is an integer.
        let mut l = UBig::ONE;
        for p in ring {
            for v in [&p.x, &p.y] {
                let d = v.denom();
                if !(&l % d).is_zero() {
                    let g = l.clone().gcd(d);
                    l = &l / &g * d;
                    if l.bit_len() > RING_SUMS_MAX_DENOM_BITS {
                        return generic_ring_sums(ring);
                    }
                }
            }
        }
        let li = IBig::from(l.clone());
        let int = |v: &Rational| v.numer() * (&li / IBig::from(v.denom().clone()));
        let pts: Vec<(IBig, IBig)> = ring.iter().map(|p| (int(&p.x), int(&p.y))).collect();
        let n = pts.len();
        let (mut a, mut mx, mut my) = (IBig::ZERO, IBig::ZERO, IBig::ZERO);
        for i in 0..n {
            let (p, q) = (&pts[i], &pts[(i + 1) % n]);
            let c = &p.0 * &q.1 - &p.1 * &q.0;
            mx += (&p.0 + &q.0) * &c;
            my += (&p.1 + &q.1) * &c;
            a += c;
        }
        // cross scales by L², the moments by L³.
        let l2 = Rational::from_ubig(&l * &l);
        let l3 = Rational::from_ubig(&l * &l * &l);
        (
            Rational::from_ibig(a) / l2,
            Point::new(
                Rational::from_ibig(mx) / l3.clone(),
                Rational::from_ibig(my) / l3,
            ),
        )
    }
    fn dot_sign(u: &Point<Rational>, v: &Point<Rational>) -> Sign {
        dot2_sign(
            (&u.x, u.x.enclosure()),
            (&u.y, u.y.enclosure()),
            (&v.x, v.x.enclosure()),
            (&v.y, v.y.enclosure()),
        )
    }
}

/// The trait's default sums, for rings whose common denominator is too long.
fn generic_ring_sums(ring: &[Point<Rational>]) -> (Rational, Point<Rational>) {
    let n = ring.len();
    let (mut a, mut mx, mut my) = (Rational::ZERO, Rational::ZERO, Rational::ZERO);
    for i in 0..n {
        let (p, q) = (&ring[i], &ring[(i + 1) % n]);
        let c = p.cross(q);
        a = a + c.clone();
        mx = mx + (&p.x + &q.x) * c.clone();
        my = my + (&p.y + &q.y) * c;
    }
    (a, Point::new(mx, my))
}

/// Sign of `cross(u, v)` for exact vectors, filtered.
pub fn cross_sign(u: &Point<Rational>, v: &Point<Rational>) -> Sign {
    det2_sign(
        (&u.x, u.x.enclosure()),
        (&u.y, u.y.enclosure()),
        (&v.x, v.x.enclosure()),
        (&v.y, v.y.enclosure()),
    )
}

#[cfg(test)]
mod ring_sums_tests {
    use super::*;

    fn q(s: &str) -> Rational {
        Rational::parse(s).unwrap()
    }

    #[test]
    fn integer_ring_sums_equal_the_rational_sums() {
        let rings: Vec<Vec<Point<Rational>>> = vec![
            vec![
                Point::new(q("0"), q("0")),
                Point::new(q("3"), q("0")),
                Point::new(q("-3"), q("3")),
            ],
            vec![
                Point::new(q("1/3"), q("-2/7")),
                Point::new(q("5/2"), q("1/9")),
                Point::new(q("0.125"), q("17/11")),
                Point::new(q("-4/5"), q("1/3")),
            ],
            // Clockwise, with a huge denominator beyond the integer limit.
            vec![
                Point::new(q("0"), q("0")),
                Point::new(q("0"), q("1")),
                Point::new(Rational::pow2(-600), q("1")),
                Point::new(q("1"), q("-1/3")),
            ],
        ];
        for r in &rings {
            let (a, m) = Rational::ring_sums(r);
            let (ga, gm) = generic_ring_sums(r);
            assert_eq!(a, ga);
            assert_eq!(m, gm);
        }
    }
}
