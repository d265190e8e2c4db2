//! The number types geometry is generic over, and the predicate each one
//! chooses (like geo's `GeoNum::Ker`): `f64` uses plain floating point (the
//! untrusted fast path), [`Rational`] uses filtered exact predicates.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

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
}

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
        filtered_sign(self.enclosure(), || self.clone())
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
    fn dot_sign(u: &Point<Rational>, v: &Point<Rational>) -> Sign {
        dot2_sign(
            (&u.x, u.x.enclosure()),
            (&u.y, u.y.enclosure()),
            (&v.x, v.x.enclosure()),
            (&v.y, v.y.enclosure()),
        )
    }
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
