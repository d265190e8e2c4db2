//! The fixture frame of paper §4.1 (Chen et al., *Shape tolerance in
//! feeding and fixturing*): the origin `c` at the midpoint of the bottom edge
//! `v₁v₂`, the x-axis along `v₁ → v₂`, the part above it.
//!
//! Rotating a rational part into this frame divides by `|v₂ − v₁| = √D`
//! (`D` rational), so fixture-frame coordinates of the nominal part lie in
//! the field `ℚ(√D)`. They are held exactly as [`Surd`]s `a + b√D` and every
//! comparison is decided exactly ([`SurdField::sign`]: a sign of `a + b√D`
//! is the sign of `a² − b²D` when `a`, `b` disagree). When `D` is the square
//! of a rational the field is `ℚ` itself (`D` is replaced by 1 and every
//! `b` is 0). Members of the tolerance class are rational polygons in this
//! frame (`b = 0`).

use std::cmp::Ordering;

use crate::exact::{RInterval, Rational, Sign, enclosure};
use crate::geom::{Part, Point};

/// An element `a + b√D` of `ℚ(√D)`; `D` is held by the [`SurdField`].
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Surd {
    /// Rational part.
    pub a: Rational,
    /// Coefficient of `√D`.
    pub b: Rational,
}

impl Surd {
    /// The rational `r` (`b = 0`).
    pub fn rational(r: Rational) -> Surd {
        Surd {
            a: r,
            b: Rational::ZERO,
        }
    }

    /// `0`.
    pub fn zero() -> Surd {
        Surd::rational(Rational::ZERO)
    }

    /// The rational value when `b = 0`.
    pub fn as_rational(&self) -> Option<&Rational> {
        self.b.is_zero().then_some(&self.a)
    }
}

/// A point with [`Surd`] coordinates.
pub type SPoint = Point<Surd>;

/// The field `ℚ(√D)` for one fixture frame: `D > 0` not a rational square,
/// or `D = 1` (then every element is rational).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SurdField {
    d: Rational,
}

impl SurdField {
    /// `ℚ(√d)`; `None` unless `d > 0`. A rational square `d` gives `ℚ`
    /// (`D = 1`).
    pub fn new(d: Rational) -> Option<SurdField> {
        if d.sign() != Sign::Positive {
            return None;
        }
        let r = enclosure::sqrt(&d, 8)?;
        if r.lo == r.hi {
            return Some(SurdField { d: Rational::ONE });
        }
        Some(SurdField { d })
    }

    /// `ℚ` (`D = 1`).
    pub fn rationals() -> SurdField {
        SurdField { d: Rational::ONE }
    }

    /// `D`.
    pub fn d(&self) -> &Rational {
        &self.d
    }

    /// `x + y`.
    pub fn add(&self, x: &Surd, y: &Surd) -> Surd {
        Surd {
            a: &x.a + &y.a,
            b: &x.b + &y.b,
        }
    }

    /// `x − y`.
    pub fn sub(&self, x: &Surd, y: &Surd) -> Surd {
        Surd {
            a: &x.a - &y.a,
            b: &x.b - &y.b,
        }
    }

    /// `−x`.
    pub fn neg(&self, x: &Surd) -> Surd {
        Surd { a: -&x.a, b: -&x.b }
    }

    /// `x · y`.
    pub fn mul(&self, x: &Surd, y: &Surd) -> Surd {
        Surd {
            a: &x.a * &y.a + &(&x.b * &y.b) * &self.d,
            b: &x.a * &y.b + &x.b * &y.a,
        }
    }

    /// `x · r` for a rational `r`.
    pub fn scale(&self, x: &Surd, r: &Rational) -> Surd {
        Surd {
            a: &x.a * r,
            b: &x.b * r,
        }
    }

    /// `x / y`; `None` when `y = 0`.
    pub fn div(&self, x: &Surd, y: &Surd) -> Option<Surd> {
        // (x)(ā)/(a ā) with ā the conjugate; a ā = a² − b²D ≠ 0 for y ≠ 0
        // because D is not a rational square (or b = 0).
        let norm = y.a.square() - &(y.b.square() * &self.d);
        if norm.is_zero() {
            return None;
        }
        let conj = Surd {
            a: y.a.clone(),
            b: -&y.b,
        };
        let num = self.mul(x, &conj);
        Some(Surd {
            a: num.a / &norm,
            b: num.b / &norm,
        })
    }

    /// The exact sign of `a + b√D`.
    pub fn sign(&self, x: &Surd) -> Sign {
        let (sa, sb) = (x.a.sign(), x.b.sign());
        if sb == Sign::Zero {
            return sa;
        }
        if sa == Sign::Zero || sa == sb {
            return sb;
        }
        // Opposite signs: compare a² with b²D.
        match x.a.square().cmp(&(x.b.square() * &self.d)) {
            Ordering::Greater => sa,
            Ordering::Less => sb,
            Ordering::Equal => Sign::Zero,
        }
    }

    /// The exact order of `x` and `y`.
    pub fn cmp(&self, x: &Surd, y: &Surd) -> Ordering {
        match self.sign(&self.sub(x, y)) {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }

    /// `x < y`, exactly.
    pub fn lt(&self, x: &Surd, y: &Surd) -> bool {
        self.cmp(x, y) == Ordering::Less
    }

    /// `x ≤ y`, exactly.
    pub fn le(&self, x: &Surd, y: &Surd) -> bool {
        self.cmp(x, y) != Ordering::Greater
    }

    /// A rational enclosure of `x`, at most about `2^-bits` wide times `|b|`.
    pub fn enclosure(&self, x: &Surd, bits: u32) -> RInterval {
        if x.b.is_zero() {
            return RInterval::point(x.a.clone());
        }
        let s = enclosure::sqrt(&self.d, bits).unwrap_or_else(|| RInterval::point(Rational::ONE));
        s.scale(&x.b).add_rational(&x.a)
    }

    /// An f64 approximation (for figures and the untrusted fast path only).
    pub fn approx(&self, x: &Surd) -> f64 {
        // arch: f64-ok (approximation for the untrusted fast path and figures)
        x.a.to_f64() + x.b.to_f64() * self.d.to_f64().sqrt()
    }
}

/// A part placed in the fixture frame of one of its hull edges.
#[derive(Clone, Debug, PartialEq)]
pub struct FixtureFrame {
    /// The field of the coordinates.
    pub field: SurdField,
    /// Index (into `Part::hull`) of the bottom edge `hull[bottom] → hull[bottom+1]`.
    pub bottom_edge: usize,
    /// Hull vertices in the fixture frame, re-indexed so that vertex 0 is
    /// `v₁ = hull[bottom]`, vertex 1 is `v₂`, counter-clockwise.
    pub vertices: Vec<SPoint>,
    /// The bottom edge length `|v₂ − v₁| = √D_edge` as a surd.
    pub edge_length: Surd,
}

impl FixtureFrame {
    /// Place the hull of `part` on hull edge `bottom` (`None` when the index
    /// is out of range or the edge is degenerate).
    pub fn new(part: &Part, bottom: usize) -> Option<FixtureFrame> {
        FixtureFrame::from_hull(&part.hull, bottom)
    }

    /// Place a counter-clockwise convex polygon on its edge `bottom`.
    pub fn from_hull(hull: &[Point<Rational>], bottom: usize) -> Option<FixtureFrame> {
        let n = hull.len();
        if n < 3 || bottom >= n {
            return None;
        }
        let v1 = &hull[bottom];
        let v2 = &hull[(bottom + 1) % n];
        let d = Point::new(&v2.x - &v1.x, &v2.y - &v1.y);
        let dd = d.norm2();
        let raw = SurdField::new(dd.clone())?;
        let two = Rational::from_int(2);
        let c = Point::new((&v1.x + &v2.x) / &two, (&v1.y + &v2.y) / &two);
        // x' = X/σ and y' = Y/σ with X = d·(v−c), Y = d×(v−c), σ = √dd.
        // Non-square dd: X/σ = (X/dd)·√dd. Square dd: X/σ rational.
        let sigma_rat = if raw.d() == &Rational::ONE {
            enclosure::sqrt(&dd, 8).map(|r| r.lo)
        } else {
            None
        };
        let conv = |t: Rational| -> Surd {
            match &sigma_rat {
                Some(s) => Surd::rational(t / s),
                None => Surd {
                    a: Rational::ZERO,
                    b: t / &dd,
                },
            }
        };
        let vertices = (0..n)
            .map(|k| {
                let v = &hull[(bottom + k) % n];
                let w = Point::new(&v.x - &c.x, &v.y - &c.y);
                let x = d.dot(&w);
                let y = d.cross(&w);
                Point {
                    x: conv(x),
                    y: conv(y),
                }
            })
            .collect();
        let edge_length = match &sigma_rat {
            Some(s) => Surd::rational(s.clone()),
            None => Surd {
                a: Rational::ZERO,
                b: Rational::ONE,
            },
        };
        Some(FixtureFrame {
            field: raw,
            bottom_edge: bottom,
            vertices,
            edge_length,
        })
    }

    /// Fixture-frame index of hull index `j`.
    pub fn local_index(&self, hull_index: usize) -> usize {
        let n = self.vertices.len();
        (hull_index + n - self.bottom_edge % n) % n
    }

    /// Hull index of fixture-frame index `k`.
    pub fn hull_index(&self, local: usize) -> usize {
        let n = self.vertices.len();
        (local + self.bottom_edge) % n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Rational {
        Rational::from_int(n)
    }

    #[test]
    fn surd_sign_decides_opposite_parts_exactly() {
        let f = SurdField::new(q(2)).unwrap();
        // 1.414.. − 1.4 > 0, 1.5 − √2 > 0, 7 − 5√2 < 0 (49 < 50)
        let x = Surd {
            a: Rational::from_frac(-7, 5).unwrap(),
            b: q(1),
        };
        assert_eq!(f.sign(&x), Sign::Positive);
        let y = Surd { a: q(7), b: q(-5) };
        assert_eq!(f.sign(&y), Sign::Negative);
        let z = f.div(&y, &x).unwrap();
        assert_eq!(f.mul(&z, &x), y);
    }

    #[test]
    fn square_edge_length_gives_rationals() {
        let hull = vec![
            Point::new(q(0), q(0)),
            Point::new(q(3), q(4)),
            Point::new(q(-1), q(5)),
        ];
        let fr = FixtureFrame::from_hull(&hull, 0).unwrap();
        assert_eq!(fr.field.d(), &Rational::ONE);
        assert_eq!(
            fr.vertices[0].x,
            Surd::rational(Rational::from_frac(-5, 2).unwrap())
        );
        assert_eq!(fr.vertices[1].y, Surd::zero());
        assert_eq!(fr.field.sign(&fr.vertices[2].y), Sign::Positive);
    }
}
