//! Exact directions: a nonzero rational vector standing for its angle.
//!
//! No trigonometry is used: two directions are ordered by angle on `[0, 2π)`
//! with sign tests of cross and dot products (filtered), and rotating a
//! direction by another is complex multiplication. The angle in radians is
//! only ever *enclosed* (see [`super::enclosure`]).

use std::cmp::Ordering;
use std::fmt;

use super::interval::Interval;
use super::predicates::{Orientation, Sign, det2_sign, dot2_sign, filtered_sign};
use super::rational::Rational;

/// A direction in the plane, held as a nonzero rational vector `(x, y)`.
/// Two `Dir`s are equal when they point the same way (positive multiples).
#[derive(Clone)]
pub struct Dir {
    x: Rational,
    y: Rational,
    ix: Interval,
    iy: Interval,
}

/// Which half of the circle a direction lies in: `Upper` = angle in `[0, π)`,
/// `Lower` = angle in `[π, 2π)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Half {
    Upper,
    Lower,
}

impl Dir {
    /// The direction of `(x, y)`; `None` for the zero vector.
    pub fn new(x: Rational, y: Rational) -> Option<Dir> {
        if x.is_zero() && y.is_zero() {
            return None;
        }
        let ix = x.enclosure();
        let iy = y.enclosure();
        Some(Dir { x, y, ix, iy })
    }

    /// From small integers (tests, constants).
    pub fn from_ints(x: i64, y: i64) -> Option<Dir> {
        Dir::new(Rational::from_int(x), Rational::from_int(y))
    }

    /// Angle 0 (the +x axis).
    pub fn zero() -> Dir {
        Dir::from_ints(1, 0).expect("nonzero")
    }

    /// x component of the representing vector.
    pub fn x(&self) -> &Rational {
        &self.x
    }

    /// y component of the representing vector.
    pub fn y(&self) -> &Rational {
        &self.y
    }

    /// Enclosures of the components.
    pub fn approx(&self) -> (Interval, Interval) {
        (self.ix, self.iy)
    }

    fn half(&self) -> Half {
        let sy = filtered_sign(self.iy, || self.y.clone());
        match sy {
            Sign::Positive => Half::Upper,
            Sign::Negative => Half::Lower,
            Sign::Zero => {
                if filtered_sign(self.ix, || self.x.clone()) == Sign::Positive {
                    Half::Upper
                } else {
                    Half::Lower
                }
            }
        }
    }

    /// Sign of `cross(self, other)`: positive when `other` is counter-clockwise
    /// of `self` by less than π.
    pub fn cross_sign(&self, other: &Dir) -> Sign {
        det2_sign(
            (&self.x, self.ix),
            (&self.y, self.iy),
            (&other.x, other.ix),
            (&other.y, other.iy),
        )
    }

    /// Sign of `dot(self, other)`.
    pub fn dot_sign(&self, other: &Dir) -> Sign {
        dot2_sign(
            (&self.x, self.ix),
            (&self.y, self.iy),
            (&other.x, other.ix),
            (&other.y, other.iy),
        )
    }

    /// Orientation of the pair (`CounterClockwise` when `other` is within
    /// `(0, π)` counter-clockwise of `self`).
    pub fn orientation(&self, other: &Dir) -> Orientation {
        self.cross_sign(other).into()
    }

    /// Angular order on `[0, 2π)` measured from the +x axis.
    pub fn cmp_angle(&self, other: &Dir) -> Ordering {
        let (ha, hb) = (self.half(), other.half());
        if ha != hb {
            return ha.cmp(&hb);
        }
        match self.cross_sign(other) {
            Sign::Positive => Ordering::Less,
            Sign::Negative => Ordering::Greater,
            Sign::Zero => Ordering::Equal,
        }
    }

    /// Same direction (positive multiple).
    pub fn same(&self, other: &Dir) -> bool {
        self.cross_sign(other) == Sign::Zero && self.dot_sign(other) == Sign::Positive
    }

    /// Order of `self` and `other` measured counter-clockwise from `base`:
    /// angles in `[0, 2π)` after subtracting `base`'s angle.
    pub fn cmp_from(&self, other: &Dir, base: &Dir) -> Ordering {
        let a = self.div(base);
        let b = other.div(base);
        a.cmp_angle(&b)
    }

    /// `true` when `self` lies strictly inside the counter-clockwise open arc
    /// from `a` to `b` (the full circle minus `a` when `a == b`).
    pub fn strictly_between(&self, a: &Dir, b: &Dir) -> bool {
        let s = self.div(a);
        if s.cmp_angle(&Dir::zero()) == Ordering::Equal {
            return false;
        }
        let e = b.div(a);
        if e.cmp_angle(&Dir::zero()) == Ordering::Equal {
            return true;
        }
        s.cmp_angle(&e) == Ordering::Less
    }

    /// Rotation by `other` (complex product): angle(self) + angle(other).
    pub fn rotate(&self, other: &Dir) -> Dir {
        let x = &self.x * &other.x - &self.y * &other.y;
        let y = &self.x * &other.y + &self.y * &other.x;
        Dir::new(x, y).expect("product of nonzero complex numbers is nonzero")
    }

    /// angle(self) − angle(other): product with the conjugate of `other`.
    pub fn div(&self, other: &Dir) -> Dir {
        let x = &self.x * &other.x + &self.y * &other.y;
        let y = &self.y * &other.x - &self.x * &other.y;
        Dir::new(x, y).expect("product of nonzero complex numbers is nonzero")
    }

    /// Rotation by π.
    pub fn opposite(&self) -> Dir {
        Dir {
            x: -&self.x,
            y: -&self.y,
            ix: -self.ix,
            iy: -self.iy,
        }
    }

    /// Rotation by +π/2.
    pub fn perp(&self) -> Dir {
        Dir {
            x: -&self.y,
            y: self.x.clone(),
            ix: -self.iy,
            iy: self.ix,
        }
    }

    /// Rotation by −π/2.
    pub fn perp_cw(&self) -> Dir {
        Dir {
            x: self.y.clone(),
            y: -&self.x,
            ix: self.iy,
            iy: -self.ix,
        }
    }

    /// A canonical representative: the vector divided by its largest absolute
    /// component, so equal directions print equally.
    pub fn normalized(&self) -> Dir {
        let (ax, ay) = (self.x.abs(), self.y.abs());
        // The larger component divided by its own magnitude is its sign:
        // that one needs no division (the same value, the same rational).
        let unit =
            |v: &Rational| Rational::from_int(if v.sign() == Sign::Negative { -1 } else { 1 });
        let (x, y) = if ax >= ay {
            (unit(&self.x), &self.y / &ax)
        } else {
            (&self.x / &ay, unit(&self.y))
        };
        Dir::new(x, y).expect("nonzero")
    }

    /// Approximate angle in `[0, 2π)` (for humans and plots only).
    pub fn angle_f64(&self) -> f64 {
        self.y
            .to_f64()
            .atan2(self.x.to_f64())
            .rem_euclid(std::f64::consts::TAU)
    }

    /// Exact text `"x,y"` of the normalized vector.
    pub fn to_exact_string(&self) -> String {
        let n = self.normalized();
        format!("{},{}", n.x, n.y)
    }

    /// Parse the text written by [`Dir::to_exact_string`].
    pub fn parse(text: &str) -> Option<Dir> {
        let (a, b) = text.split_once(',')?;
        Dir::new(Rational::parse(a).ok()?, Rational::parse(b).ok()?)
    }
}

impl PartialEq for Dir {
    fn eq(&self, other: &Dir) -> bool {
        self.same(other)
    }
}

impl Eq for Dir {}

impl PartialOrd for Dir {
    fn partial_cmp(&self, other: &Dir) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Dir {
    fn cmp(&self, other: &Dir) -> Ordering {
        self.cmp_angle(other)
    }
}

impl fmt::Debug for Dir {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Dir({}, {} ≈ {:.6} rad)",
            self.x,
            self.y,
            self.angle_f64()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(x: i64, y: i64) -> Dir {
        Dir::from_ints(x, y).unwrap()
    }

    #[test]
    fn angular_order_is_total_on_the_circle() {
        let mut v = [
            d(1, -1),
            d(0, 1),
            d(-1, 0),
            d(1, 0),
            d(-1, -1),
            d(1, 1),
            d(0, -1),
            d(-1, 1),
        ];
        v.sort();
        let want = [
            d(1, 0),
            d(1, 1),
            d(0, 1),
            d(-1, 1),
            d(-1, 0),
            d(-1, -1),
            d(0, -1),
            d(1, -1),
        ];
        for (a, b) in v.iter().zip(want.iter()) {
            assert!(a.same(b), "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn equal_means_same_direction_not_same_vector() {
        assert_eq!(d(2, 4), d(1, 2));
        assert_ne!(d(1, 2), d(-1, -2));
    }

    #[test]
    fn rotation_composes_angles() {
        let r = d(1, 1).rotate(&d(1, 1));
        assert!(r.same(&d(0, 1)));
        let q = d(0, 1).div(&d(1, 1));
        assert!(q.same(&d(1, 1)));
        assert!(
            d(3, 4)
                .rotate(&d(3, 4).div(&d(5, -2)))
                .same(&d(3, 4).rotate(&d(3, 4)).div(&d(5, -2)))
        );
    }

    proptest::proptest! {
        /// `normalized` is the vector divided by its larger magnitude,
        /// coordinate for coordinate, including ties `|x| = |y|` and axes.
        #[test]
        fn normalized_is_division_by_the_larger_magnitude(
            a in -30i64..30, b in 1i64..20, c in -30i64..30, e in 1i64..20,
        ) {
            let (x, y) = (Rational::from_frac(a, b).unwrap(), Rational::from_frac(c, e).unwrap());
            if let Some(v) = Dir::new(x.clone(), y.clone()) {
                let m = Rational::max(&x.abs(), &y.abs());
                let n = v.normalized();
                proptest::prop_assert!(n.x() == &(&x / &m) && n.y() == &(&y / &m));
            }
        }
    }

    #[test]
    fn strictly_between_handles_wraparound() {
        assert!(d(1, 0).strictly_between(&d(1, -1), &d(1, 1)));
        assert!(!d(-1, 0).strictly_between(&d(1, -1), &d(1, 1)));
        assert!(d(-1, 0).strictly_between(&d(1, 1), &d(1, -1)));
        assert!(!d(1, 1).strictly_between(&d(1, 1), &d(1, -1)));
        assert!(d(0, 1).strictly_between(&d(1, 0), &d(1, 0)));
    }
}
