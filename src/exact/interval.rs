//! Outward-rounded f64 intervals.
//!
//! Every operation rounds its lower end down and its upper end up by one ulp
//! (`next_down` / `next_up`) after the correctly rounded IEEE operation, so the
//! result provably contains the exact result for every pair of real inputs
//! inside the operands. Only `+ − × ÷ √` are used: they are correctly rounded
//! by IEEE 754; no libm function is trusted here.

use std::ops::{Add, Mul, Neg, Sub};

use super::predicates::Sign;

/// A closed interval `[lo, hi]` of reals, `lo ≤ hi` (ends may be ±∞).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl Interval {
    /// The whole real line (used when an operation is undefined, e.g. ÷ by an
    /// interval containing zero).
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// `[x, x]`.
    pub fn point(x: f64) -> Self {
        Interval { lo: x, hi: x }
    }

    /// `[lo, hi]`; the caller guarantees `lo ≤ hi` and no NaN.
    pub fn new_unchecked(lo: f64, hi: f64) -> Self {
        debug_assert!(lo <= hi, "interval [{lo}, {hi}] is empty");
        Interval { lo, hi }
    }

    /// `[lo, hi]`, or `None` if empty or NaN.
    pub fn new(lo: f64, hi: f64) -> Option<Self> {
        (lo <= hi).then_some(Interval { lo, hi })
    }

    fn out(lo: f64, hi: f64) -> Self {
        if lo.is_nan() || hi.is_nan() {
            return Interval::ENTIRE;
        }
        Interval {
            lo: lo.next_down(),
            hi: hi.next_up(),
        }
    }

    /// The sign, when every point of the interval has the same one.
    pub fn sign(&self) -> Option<Sign> {
        if self.lo > 0.0 {
            Some(Sign::Positive)
        } else if self.hi < 0.0 {
            Some(Sign::Negative)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(Sign::Zero)
        } else {
            None
        }
    }

    /// `true` when `0 ∈ self`.
    pub fn contains_zero(&self) -> bool {
        self.lo <= 0.0 && self.hi >= 0.0
    }

    /// Width `hi − lo` (rounded up).
    pub fn width(&self) -> f64 {
        (self.hi - self.lo).next_up()
    }

    /// Midpoint (not rigorous; for display and for choosing split points).
    pub fn mid(&self) -> f64 {
        0.5 * (self.lo + self.hi)
    }

    /// Convex hull of two intervals.
    pub fn hull(&self, other: &Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// Square, tighter than `self * self` when the interval straddles zero.
    pub fn square(&self) -> Interval {
        let a = self.lo * self.lo;
        let b = self.hi * self.hi;
        if self.contains_zero() {
            Interval {
                lo: 0.0,
                hi: a.max(b).next_up(),
            }
        } else {
            Interval::out(a.min(b), a.max(b))
        }
    }

    /// Division; [`Interval::ENTIRE`] when the divisor contains zero.
    pub fn div(&self, d: &Interval) -> Interval {
        if d.contains_zero() {
            return Interval::ENTIRE;
        }
        let c = [
            self.lo / d.lo,
            self.lo / d.hi,
            self.hi / d.lo,
            self.hi / d.hi,
        ];
        Interval::out(
            c.iter().cloned().fold(f64::INFINITY, f64::min),
            c.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        )
    }

    /// Division by an interval of positive finite numbers (`0 < d.lo ≤
    /// d.hi`, the caller guarantees it): two quotients instead of four, the
    /// ends chosen by the signs of `self`'s ends, rounded outward.
    pub fn div_by_positive(&self, d: &Interval) -> Interval {
        debug_assert!(d.lo > 0.0 && d.hi.is_finite());
        let lo = if self.lo >= 0.0 {
            self.lo / d.hi
        } else {
            self.lo / d.lo
        };
        let hi = if self.hi >= 0.0 {
            self.hi / d.lo
        } else {
            self.hi / d.hi
        };
        Interval::out(lo, hi)
    }

    /// Square root of the non-negative part; `None` if entirely negative.
    pub fn sqrt(&self) -> Option<Interval> {
        if self.hi < 0.0 {
            return None;
        }
        let lo = if self.lo <= 0.0 {
            0.0
        } else {
            self.lo.sqrt().next_down().max(0.0)
        };
        Some(Interval {
            lo,
            hi: self.hi.sqrt().next_up(),
        })
    }
}

impl Add for Interval {
    type Output = Interval;
    fn add(self, r: Interval) -> Interval {
        Interval::out(self.lo + r.lo, self.hi + r.hi)
    }
}

impl Sub for Interval {
    type Output = Interval;
    fn sub(self, r: Interval) -> Interval {
        Interval::out(self.lo - r.hi, self.hi - r.lo)
    }
}

impl Neg for Interval {
    type Output = Interval;
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Mul for Interval {
    type Output = Interval;
    fn mul(self, r: Interval) -> Interval {
        let c = [
            self.lo * r.lo,
            self.lo * r.hi,
            self.hi * r.lo,
            self.hi * r.hi,
        ];
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for v in c {
            if v.is_nan() {
                // 0 · ∞: the true product set is unbounded here.
                return Interval::ENTIRE;
            }
            lo = lo.min(v);
            hi = hi.max(v);
        }
        Interval::out(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;

    #[test]
    fn sum_of_tenths_is_enclosed() {
        // 0.1 + 0.2 in exact arithmetic (of the binary values) lies inside.
        let a = Interval::point(0.1);
        let b = Interval::point(0.2);
        let s = a + b;
        let exact = Rational::from_f64(0.1).unwrap() + Rational::from_f64(0.2).unwrap();
        assert!(Rational::from_f64(s.lo).unwrap() <= exact);
        assert!(Rational::from_f64(s.hi).unwrap() >= exact);
        assert!(s.lo < s.hi);
    }

    #[test]
    fn sign_is_undecided_across_zero() {
        assert_eq!(Interval::new_unchecked(-1.0, 1.0).sign(), None);
        assert_eq!(
            Interval::new_unchecked(1e-300, 1.0).sign(),
            Some(Sign::Positive)
        );
        assert_eq!(Interval::point(0.0).sign(), Some(Sign::Zero));
    }

    #[test]
    fn division_by_interval_with_zero_is_entire() {
        assert_eq!(
            Interval::point(1.0).div(&Interval::new_unchecked(-1.0, 1.0)),
            Interval::ENTIRE
        );
    }

    proptest::proptest! {
        #[test]
        fn division_by_positive_intervals_matches_the_general_division(
            a in -1e6f64..1e6, b in -1e6f64..1e6, c in 1e-3f64..1e6, d in 1e-3f64..1e6,
        ) {
            let x = Interval::new_unchecked(a.min(b), a.max(b));
            let y = Interval::new_unchecked(c.min(d), c.max(d));
            let (fast, general) = (x.div_by_positive(&y), x.div(&y));
            // Both are valid enclosures from the same rounded quotients.
            proptest::prop_assert_eq!(fast, general);
            // And they contain the exact quotient of the corner values.
            for (p, q) in [(x.lo, y.lo), (x.lo, y.hi), (x.hi, y.lo), (x.hi, y.hi)] {
                let exact = Rational::from_f64(p).unwrap() / Rational::from_f64(q).unwrap();
                proptest::prop_assert!(Rational::from_f64(fast.lo).unwrap() <= exact);
                proptest::prop_assert!(exact <= Rational::from_f64(fast.hi).unwrap());
            }
        }
    }
}
