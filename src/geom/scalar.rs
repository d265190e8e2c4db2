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
    /// The points scaled by the least common denominator `L > 0` of their
    /// coordinates, as integers of magnitude below 2^62, with `L`; `None`
    /// when that is not possible (or for `f64`). Orientation signs and the
    /// lexicographic order are unchanged by the scaling, and the fast
    /// integer paths of the hull and the ring sums use it.
    fn small_integer_frame(_points: &[Point<Self>]) -> Option<SmallIntFrame> {
        None
    }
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

/// Points on an integer grid: `coords[i] = L · points[i]` exactly, every
/// coordinate of magnitude below [`SMALL_INT_LIMIT`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SmallIntFrame {
    /// The scaled coordinates, in the input order.
    pub coords: Vec<(i64, i64)>,
    /// The scale `L` (the least common denominator, at most 2^62).
    pub scale: u64,
}

/// Bound (exclusive) on the magnitude of a [`SmallIntFrame`] coordinate:
/// differences then fit an `i64` and a 2×2 determinant of differences an
/// `i128` without overflow.
pub const SMALL_INT_LIMIT: i64 = 1 << 62;

impl SmallIntFrame {
    /// The exact orientation of the scaled points `a, b, c` (indices).
    pub fn orient2d(&self, a: usize, b: usize, c: usize) -> Orientation {
        let (a, b, c) = (self.coords[a], self.coords[b], self.coords[c]);
        let ux = i128::from(b.0 - a.0);
        let uy = i128::from(b.1 - a.1);
        let vx = i128::from(c.0 - a.0);
        let vy = i128::from(c.1 - a.1);
        let d = ux * vy - uy * vx;
        match d.cmp(&0) {
            std::cmp::Ordering::Greater => Orientation::CounterClockwise,
            std::cmp::Ordering::Less => Orientation::Clockwise,
            std::cmp::Ordering::Equal => Orientation::Collinear,
        }
    }

    /// Twice the signed area and six times the first moment of the scaled
    /// ring (integers, so `L²` and `L³` times the unscaled sums), or `None`
    /// on `i128` overflow.
    fn ring_sums(&self) -> Option<(i128, i128, i128)> {
        let p = &self.coords;
        let n = p.len();
        let (mut a, mut mx, mut my) = (0i128, 0i128, 0i128);
        for i in 0..n {
            let (u, v) = (p[i], p[(i + 1) % n]);
            let c = i128::from(u.0)
                .checked_mul(i128::from(v.1))?
                .checked_sub(i128::from(u.1).checked_mul(i128::from(v.0))?)?;
            a = a.checked_add(c)?;
            mx = mx.checked_add((i128::from(u.0) + i128::from(v.0)).checked_mul(c)?)?;
            my = my.checked_add((i128::from(u.1) + i128::from(v.1)).checked_mul(c)?)?;
        }
        Some((a, mx, my))
    }

    /// The exact [`Scalar::ring_sums`] of the ring these are the scaled
    /// points of (the `i128` sums divided by `L²` and `L³`), or `None` on
    /// `i128` overflow.
    pub fn exact_ring_sums(&self) -> Option<(Rational, Point<Rational>)> {
        let (a, mx, my) = self.ring_sums()?;
        let l = UBig::from(self.scale);
        let big = |v: i128| Rational::from_ibig(IBig::from(v));
        if self.scale == 1 {
            return Some((big(a), Point::new(big(mx), big(my))));
        }
        let l2 = Rational::from_ubig(&l * &l);
        let l3 = Rational::from_ubig(&l * &l * &l);
        Some((big(a) / l2, Point::new(big(mx) / l3.clone(), big(my) / l3)))
    }
}

/// [`Scalar::small_integer_frame`] for exact points.
fn rational_small_integer_frame(points: &[Point<Rational>]) -> Option<SmallIntFrame> {
    let mut l = UBig::ONE;
    for p in points {
        for v in [&p.x, &p.y] {
            let d = v.denom();
            if !d.is_one() && !(&l % d).is_zero() {
                let g = l.clone().gcd(d);
                l = &l / &g * d;
                if l.bit_len() > 62 {
                    return None;
                }
            }
        }
    }
    let scale = u64::try_from(&l).ok()?;
    let li = IBig::from(l);
    let int = |v: &Rational| -> Option<i64> {
        if scale == 1 {
            // Integers (every denominator is 1): the numerator as it is.
            let x = i64::try_from(v.numer()).ok()?;
            return (x > -SMALL_INT_LIMIT && x < SMALL_INT_LIMIT).then_some(x);
        }
        let x = if v.denom().is_one() {
            if scale == 1 {
                v.numer().clone()
            } else {
                v.numer() * &li
            }
        } else {
            v.numer() * (&li / IBig::from(v.denom().clone()))
        };
        let x = i64::try_from(&x).ok()?;
        (x > -SMALL_INT_LIMIT && x < SMALL_INT_LIMIT).then_some(x)
    };
    let mut coords = Vec::with_capacity(points.len());
    for p in points {
        coords.push((int(&p.x)?, int(&p.y)?));
    }
    Some(SmallIntFrame { coords, scale })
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
    fn small_integer_frame(points: &[Point<Rational>]) -> Option<SmallIntFrame> {
        rational_small_integer_frame(points)
    }
    fn ring_sums(ring: &[Point<Rational>]) -> (Rational, Point<Rational>) {
        // Small integer grid: machine integers, one division each at the end.
        if let Some(sums) = rational_small_integer_frame(ring).and_then(|f| f.exact_ring_sums()) {
            return sums;
        }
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

    /// Coordinates near the small-integer limit: the i128 sums overflow
    /// and the big-integer path gives the generic sums.
    #[test]
    fn ring_sums_near_the_small_integer_limit_fall_back_exactly() {
        let b = Rational::from_int(SMALL_INT_LIMIT - 1);
        let r = vec![
            Point::new(-b.clone(), -b.clone()),
            Point::new(b.clone(), -b.clone()),
            Point::new(b.clone(), b.clone()),
            Point::new(-b.clone(), q("1/3")),
        ];
        let f = rational_small_integer_frame(&r[..3]).unwrap();
        assert!(f.ring_sums().is_none());
        assert_eq!(Rational::ring_sums(&r), generic_ring_sums(&r));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        /// The small-integer ring sums equal the generic rational sums, on
        /// rings with repeated and collinear vertices, self-intersections and
        /// either orientation, scaled by a rational.
        #[test]
        fn small_integer_ring_sums_are_the_generic_sums(
            pts in proptest::collection::vec((-50i64..51, -50i64..51), 0..30),
            num in -9i64..10,
            den in 1i64..16,
        ) {
            let s = Rational::from_frac(num, den).unwrap();
            let r: Vec<Point<Rational>> = pts
                .iter()
                .map(|&(x, y)| Point::new(&Rational::from_int(x) * &s, &Rational::from_int(y) * &s))
                .collect();
            proptest::prop_assert!(rational_small_integer_frame(&r).is_some());
            proptest::prop_assert_eq!(Rational::ring_sums(&r), generic_ring_sums(&r));
        }
    }
}
