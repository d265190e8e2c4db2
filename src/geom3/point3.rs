//! Exact points and vectors of ℝ³ with rational coordinates.

use crate::exact::{Interval, Rational, Sign};

/// A point (or vector) of ℝ³ with exact rational coordinates.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct QPoint3 {
    /// x coordinate.
    pub x: Rational,
    /// y coordinate.
    pub y: Rational,
    /// z coordinate.
    pub z: Rational,
}

impl QPoint3 {
    /// `(x, y, z)`.
    pub fn new(x: Rational, y: Rational, z: Rational) -> Self {
        QPoint3 { x, y, z }
    }

    /// `(x, y, z)` from integers.
    pub fn from_ints(x: i64, y: i64, z: i64) -> Self {
        QPoint3::new(x.into(), y.into(), z.into())
    }

    /// The origin.
    pub fn zero() -> Self {
        QPoint3::from_ints(0, 0, 0)
    }

    /// `self + o`.
    pub fn add(&self, o: &QPoint3) -> QPoint3 {
        QPoint3::new(&self.x + &o.x, &self.y + &o.y, &self.z + &o.z)
    }

    /// `self − o`.
    pub fn sub(&self, o: &QPoint3) -> QPoint3 {
        QPoint3::new(&self.x - &o.x, &self.y - &o.y, &self.z - &o.z)
    }

    /// `k · self`.
    pub fn scale(&self, k: &Rational) -> QPoint3 {
        QPoint3::new(&self.x * k, &self.y * k, &self.z * k)
    }

    /// `−self`.
    pub fn neg(&self) -> QPoint3 {
        QPoint3::new(-&self.x, -&self.y, -&self.z)
    }

    /// Dot product.
    pub fn dot(&self, o: &QPoint3) -> Rational {
        &self.x * &o.x + &self.y * &o.y + &self.z * &o.z
    }

    /// Cross product.
    pub fn cross(&self, o: &QPoint3) -> QPoint3 {
        QPoint3::new(
            &self.y * &o.z - &self.z * &o.y,
            &self.z * &o.x - &self.x * &o.z,
            &self.x * &o.y - &self.y * &o.x,
        )
    }

    /// `|self|²`.
    pub fn norm2(&self) -> Rational {
        self.dot(self)
    }

    /// `|self − o|²`.
    pub fn dist2(&self, o: &QPoint3) -> Rational {
        self.sub(o).norm2()
    }

    /// `true` for the zero vector.
    pub fn is_zero(&self) -> bool {
        self.x.is_zero() && self.y.is_zero() && self.z.is_zero()
    }

    /// `self + t (o − self)`.
    pub fn lerp(&self, o: &QPoint3, t: &Rational) -> QPoint3 {
        self.add(&o.sub(self).scale(t))
    }

    /// Nearest f64 coordinates (for display and the f64 path only).
    pub fn to_f64(&self) -> [f64; 3] {
        [self.x.to_f64(), self.y.to_f64(), self.z.to_f64()]
    }

    /// Outward-rounded enclosures of the coordinates (for filters).
    pub fn enclosure(&self) -> [Interval; 3] {
        [self.x.enclosure(), self.y.enclosure(), self.z.enclosure()]
    }

    /// Largest bit size of a coordinate.
    pub fn bit_size(&self) -> usize {
        self.x
            .bit_size()
            .max(self.y.bit_size())
            .max(self.z.bit_size())
    }
}

/// The sign of `det[b − a, c − a, d − a]`: positive when `d` lies on the
/// side of the plane `abc` that `(b − a) × (c − a)` points to. Filtered:
/// outward-rounded intervals first, the exact determinant when they do not
/// decide.
pub fn orient3d(a: &QPoint3, b: &QPoint3, c: &QPoint3, d: &QPoint3) -> Sign {
    orient3d_filtered(
        a,
        b,
        c,
        d,
        &a.enclosure(),
        &b.enclosure(),
        &c.enclosure(),
        &d.enclosure(),
    )
}

/// [`orient3d`] with precomputed coordinate enclosures (the caller's
/// enclosures must contain the exact coordinates).
#[allow(clippy::too_many_arguments)]
pub(crate) fn orient3d_filtered(
    a: &QPoint3,
    b: &QPoint3,
    c: &QPoint3,
    d: &QPoint3,
    ia: &[Interval; 3],
    ib: &[Interval; 3],
    ic: &[Interval; 3],
    id: &[Interval; 3],
) -> Sign {
    let u = [ib[0] - ia[0], ib[1] - ia[1], ib[2] - ia[2]];
    let v = [ic[0] - ia[0], ic[1] - ia[1], ic[2] - ia[2]];
    let w = [id[0] - ia[0], id[1] - ia[1], id[2] - ia[2]];
    let det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
        + u[2] * (v[0] * w[1] - v[1] * w[0]);
    if let Some(s) = det.sign()
        && s != Sign::Zero
    {
        return s;
    }
    let n = b.sub(a).cross(&c.sub(a));
    n.dot(&d.sub(a)).sign()
}
