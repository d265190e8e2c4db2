//! Points and vectors in the plane, generic over the scalar.

use std::ops::{Add, Sub};

use crate::exact::{Dir, Rational};

use super::scalar::Scalar;

/// A point (or vector) `(x, y)`.
#[derive(Clone, Debug, PartialEq, PartialOrd)]
pub struct Point<T> {
    /// x coordinate.
    pub x: T,
    /// y coordinate.
    pub y: T,
}

/// Exact point.
pub type QPoint = Point<Rational>;

impl<T: Scalar> Point<T> {
    /// `(x, y)`.
    pub fn new(x: T, y: T) -> Self {
        Point { x, y }
    }

    /// `cross(self, other) = x₁y₂ − y₁x₂`.
    pub fn cross(&self, other: &Self) -> T {
        self.x.clone() * other.y.clone() - self.y.clone() * other.x.clone()
    }

    /// Dot product.
    pub fn dot(&self, other: &Self) -> T {
        self.x.clone() * other.x.clone() + self.y.clone() * other.y.clone()
    }

    /// `self · s`.
    pub fn scale(&self, s: &T) -> Self {
        Point {
            x: self.x.clone() * s.clone(),
            y: self.y.clone() * s.clone(),
        }
    }

    /// Rotation by +π/2.
    pub fn perp(&self) -> Self {
        Point {
            x: -self.y.clone(),
            y: self.x.clone(),
        }
    }

    /// Squared length.
    pub fn norm2(&self) -> T {
        self.dot(self)
    }

    /// f64 copy.
    pub fn approx(&self) -> Point<f64> {
        Point {
            x: self.x.approx(),
            y: self.y.approx(),
        }
    }
}

impl QPoint {
    /// Exact point from f64 coordinates (their binary values); `None` for NaN/∞.
    pub fn from_f64(x: f64, y: f64) -> Option<QPoint> {
        Some(Point {
            x: Rational::from_f64(x)?,
            y: Rational::from_f64(y)?,
        })
    }

    /// From small integers.
    pub fn from_ints(x: i64, y: i64) -> QPoint {
        Point {
            x: Rational::from_int(x),
            y: Rational::from_int(y),
        }
    }

    /// The direction of this vector; `None` for the zero vector.
    pub fn dir(&self) -> Option<Dir> {
        Dir::new(self.x.clone(), self.y.clone())
    }

    /// Exact text `["x", "y"]`.
    pub fn to_strings(&self) -> [String; 2] {
        [self.x.to_exact_string(), self.y.to_exact_string()]
    }
}

impl<T: Scalar> Add for &Point<T> {
    type Output = Point<T>;
    fn add(self, r: &Point<T>) -> Point<T> {
        Point {
            x: self.x.clone() + r.x.clone(),
            y: self.y.clone() + r.y.clone(),
        }
    }
}

impl<T: Scalar> Sub for &Point<T> {
    type Output = Point<T>;
    fn sub(self, r: &Point<T>) -> Point<T> {
        Point {
            x: self.x.clone() - r.x.clone(),
            y: self.y.clone() - r.y.clone(),
        }
    }
}
