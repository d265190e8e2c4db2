//! Equations 5–8 of paper §4.4, as printed, and the same quantities from the
//! model (an actual loaded polygon, [`super::fixture_model`]).
//!
//! Notation of Fig. 17: one endpoint of the clamp edge is fixed at
//! `(x₁, y)`, the clamp is at height `h`, both measured from the fixturing
//! segment (heights signed), `x₂` is the clamp contact, `x₃` where the normal
//! meets the segment, `θ` the orientation of the clamp edge with
//! `tan θ = t > 0` (the edge has slope `−t`). Everything here takes `t`
//! rational, so the printed formulas are evaluated exactly.
//!
//! * Eq. 5 as printed: `(y − h)/(x₂ − x₂) = (x₂ − x₃)/h = tan θ` — the first
//!   denominator is identically zero ([`eq5_printed_lhs`] is `None` always);
//!   the geometry gives `(y − h)/(x₂ − x₁)` ([`eq5_corrected_lhs`]).
//! * Eq. 6: `x₃ = x₁ + (y − h) cot θ − h tan θ` ([`eq6_x3`]).
//! * Eq. 7: `dx₃/dθ = −(y − h)/sin²θ − h/cos²θ` ([`eq7_derivative`], with
//!   `1/sin²θ = (1 + t²)/t²`, `1/cos²θ = 1 + t²`).
//! * Eq. 8: `θ = arctan √(1 − y/h)` ([`eq8_tan_squared`] gives `tan²θ`).

use crate::exact::{Rational, Sign};
use crate::geom::Point;

use super::fixture_frame::{Surd, SurdField};
use super::fixture_model::{load, normal_meets_at};

/// Eq. 5, first ratio as printed: `(y − h)/(x₂ − x₂)` — always `None`
/// (division by zero).
pub fn eq5_printed_lhs(y: &Rational, h: &Rational, x2: &Rational) -> Option<Rational> {
    // The printed denominator, literally `x₂ − x₂`.
    #[allow(clippy::eq_op)]
    let den = x2 - x2;
    (!den.is_zero()).then(|| (y - h) / den)
}

/// Eq. 5, first ratio with the evident correction `(y − h)/(x₂ − x₁)`.
pub fn eq5_corrected_lhs(
    y: &Rational,
    h: &Rational,
    x1: &Rational,
    x2: &Rational,
) -> Option<Rational> {
    let den = x2 - x1;
    (!den.is_zero()).then(|| (y - h) / den)
}

/// Eq. 5, second ratio `(x₂ − x₃)/h`.
pub fn eq5_mid(x2: &Rational, x3: &Rational, h: &Rational) -> Option<Rational> {
    (!h.is_zero()).then(|| (x2 - x3) / h)
}

/// Eq. 6: `x₃ = x₁ + (y − h)/t − h t` (`None` for `t = 0`).
pub fn eq6_x3(x1: &Rational, y: &Rational, h: &Rational, t: &Rational) -> Option<Rational> {
    if t.is_zero() {
        return None;
    }
    Some(x1 + &((y - h) / t) - &(h * t))
}

/// Eq. 7: `dx₃/dθ = −(y − h)(1 + t²)/t² − h(1 + t²)` at `tan θ = t`.
pub fn eq7_derivative(y: &Rational, h: &Rational, t: &Rational) -> Option<Rational> {
    if t.is_zero() {
        return None;
    }
    let s = Rational::ONE + t.square();
    Some(-(&(y - h) * &s) / t.square() - &(h * &s))
}

/// Eq. 8: `tan²θ = 1 − y/h`; `None` when `h = 0` or the radicand is
/// negative (no real solution).
pub fn eq8_tan_squared(y: &Rational, h: &Rational) -> Option<Rational> {
    if h.is_zero() {
        return None;
    }
    let r = Rational::ONE - y / h;
    (r.sign() != Sign::Negative).then_some(r)
}

/// One Fig. 17 configuration in absolute fixture coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig17 {
    /// Half-length of the bottom edge (`v₁ = (−a, 0)`, `v₂ = (a, 0)`).
    pub a: Rational,
    /// Height of the fixturing segment (`y_p`); `v_p = (−a − 2, y_p)`.
    pub yp: Rational,
    /// The fixed endpoint (absolute).
    pub fixed: Point<Rational>,
    /// `true` if the fixed endpoint is the lower one (`v_c1`).
    pub fixed_is_lower: bool,
    /// Clamp height (absolute).
    pub height: Rational,
    /// Distance (along x) from the fixed endpoint to the other endpoint.
    pub run: Rational,
}

impl Fig17 {
    /// The polygon `v₁, v₂, v_c1, v_c2, v_p` for `tan θ = t`.
    pub fn polygon(&self, t: &Rational) -> Vec<Point<Rational>> {
        let other = if self.fixed_is_lower {
            Point::new(&self.fixed.x - &self.run, &self.fixed.y + &(&self.run * t))
        } else {
            Point::new(&self.fixed.x + &self.run, &self.fixed.y - &(&self.run * t))
        };
        let (c1, c2) = if self.fixed_is_lower {
            (self.fixed.clone(), other)
        } else {
            (other, self.fixed.clone())
        };
        vec![
            Point::new(-&self.a, Rational::ZERO),
            Point::new(self.a.clone(), Rational::ZERO),
            c1,
            c2,
            Point::new(-&self.a - &Rational::from_int(2), self.yp.clone()),
        ]
    }

    /// `x₃` from the model: load the polygon and intersect the clamp normal
    /// with `y = y_p`. `None` if the polygon does not load with the clamp on
    /// edge `2 → 3`.
    pub fn model_x3(&self, t: &Rational) -> Option<Rational> {
        let f = SurdField::rationals();
        let v = super::fixture_model::rational_points(&self.polygon(t));
        let l = load(&f, &v, &Surd::rational(self.height.clone())).ok()?;
        if l.clamp_edge != 2 {
            return None;
        }
        normal_meets_at(&f, &l, &Surd::rational(self.yp.clone()))?
            .as_rational()
            .cloned()
    }

    /// `(y, h)` measured from the fixturing segment.
    pub fn relative(&self) -> (Rational, Rational) {
        (&self.fixed.y - &self.yp, &self.height - &self.yp)
    }
}

/// Exact fit of the model's `x₃(t)` as `c₀/t + c₁ + c₂t` from `t₀, t₁, t₂`,
/// returning `(c₀, c₁, c₂)`; `None` if a sample fails to load.
pub fn fit_model(cfg: &Fig17, ts: [&Rational; 3]) -> Option<(Rational, Rational, Rational)> {
    // g(t) = t·x₃(t) = c₀ + c₁t + c₂t²: Newton divided differences.
    let g: Vec<Rational> = ts
        .iter()
        .map(|t| cfg.model_x3(t).map(|x| *t * &x))
        .collect::<Option<_>>()?;
    let d01 = (&g[1] - &g[0]) / (ts[1] - ts[0]);
    let d12 = (&g[2] - &g[1]) / (ts[2] - ts[1]);
    let c2 = (&d12 - &d01) / (ts[2] - ts[0]);
    let c1 = &d01 - &(&c2 * &(ts[0] + ts[1]));
    let c0 = &g[0] - &(&c1 * ts[0]) - &(&c2 * &ts[0].square());
    Some((c0, c1, c2))
}
