//! The §4.3 / Fig. 15 counterexample to "convexity", built exactly.
//!
//! The clamp edge's lower vertex `v_c1` is fixed; `v_c2` moves along the
//! segment `v_c2 v_c2''`. By Eq. 6 with `v_c1` fixed, `x₃(t) = x₁ + (y − h)/t
//! − h t` (`t = tan θ`), which for `y < h` has a maximum at Eq. 8's `t*` and
//! takes every lower value twice. We pick `t = 1/2` and `t = 1`, both with
//! `x₃ = 0` (their normals meet at `Q = (0, y_p)`): with `y_p = 10`,
//! `v_c1 = (6, 12)`, `H = 14` (`y = 2`, `h = 4`), `v_c2 = (−2, 16)` (slope
//! `−1/2`) and `v_c2'' = (0, 18)` (slope `−1`). A bottom edge
//! `(−1/5, 0)–(1/5, 0)` makes the fixturing segment `[−1/5, 1/5]` contain
//! `Q` but not the value `x₃ = 12/35` of the midpoint `v_c2' = (−1, 17)`:
//! both end polygons are immobilised, the middle one is not.

use serde_json::{Value, json};

use crate::exact::Rational;
use crate::geom::Point;

use super::fixture_frame::{Surd, SurdField};
use super::fixture_model::{immobilised, normal_meets_at, rational_points};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

/// The Fig. 15 configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig15 {
    /// Polygon with `v_c2` (vertex 3) at `λ = 0`.
    pub base: Vec<Point<Rational>>,
    /// `v_c2`.
    pub from: Point<Rational>,
    /// `v_c2''`.
    pub to: Point<Rational>,
    /// Clamp height.
    pub height: Rational,
    /// `y_p`.
    pub yp: Rational,
}

/// The exact configuration.
pub fn fig15() -> Fig15 {
    let p = |x: Rational, y: Rational| Point::new(x, y);
    let base = vec![
        p(q(-1, 5), q(0, 1)),
        p(q(1, 5), q(0, 1)),
        p(q(6, 1), q(12, 1)),
        p(q(-2, 1), q(16, 1)),
        p(q(-6, 1), q(10, 1)),
    ];
    Fig15 {
        from: base[3].clone(),
        to: p(q(0, 1), q(18, 1)),
        base,
        height: q(14, 1),
        yp: q(10, 1),
    }
}

/// One sample along the segment.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig15Sample {
    /// `λ ∈ [0, 1]`.
    pub lambda: Rational,
    /// The polygon.
    pub polygon: Vec<Point<Rational>>,
    /// Exact `x₃`.
    pub x3: Rational,
    /// Exact immobilisation verdict.
    pub immobilised: bool,
}

impl Fig15 {
    /// The polygon with `v_c2' = (1 − λ) v_c2 + λ v_c2''`.
    pub fn at(&self, lambda: &Rational) -> Vec<Point<Rational>> {
        let mut v = self.base.clone();
        let one = Rational::ONE - lambda;
        v[3] = Point::new(
            &self.from.x * &one + &self.to.x * lambda,
            &self.from.y * &one + &self.to.y * lambda,
        );
        v
    }

    /// Samples at `λ = k/steps`, `k = 0…steps`, each judged exactly.
    pub fn samples(&self, steps: i64) -> Option<Vec<Fig15Sample>> {
        let f = SurdField::rationals();
        let h = Surd::rational(self.height.clone());
        (0..=steps)
            .map(|k| {
                let lambda = q(k, steps);
                let polygon = self.at(&lambda);
                let v = rational_points(&polygon);
                let (ok, l) = immobilised(&f, &v, &h).ok()?;
                if l.clamp_edge != 2 {
                    return None;
                }
                let x3 = normal_meets_at(&f, &l, &Surd::rational(self.yp.clone()))?
                    .as_rational()?
                    .clone();
                Some(Fig15Sample {
                    lambda,
                    polygon,
                    x3,
                    immobilised: ok,
                })
            })
            .collect()
    }

    /// The instance as exact JSON.
    pub fn to_json(&self, samples: &[Fig15Sample]) -> Value {
        let pts = |v: &[Point<Rational>]| -> Vec<[String; 2]> {
            v.iter()
                .map(|p| [p.x.to_exact_string(), p.y.to_exact_string()])
                .collect()
        };
        json!({
            "frame": "fixture frame: bottom edge v1 v2 on y = 0, midpoint at the origin",
            "polygon_P": pts(&self.base),
            "polygon_P2": pts(&self.at(&Rational::ONE)),
            "moving_vertex": 3,
            "v_c2": [self.from.x.to_exact_string(), self.from.y.to_exact_string()],
            "v_c2_pp": [self.to.x.to_exact_string(), self.to.y.to_exact_string()],
            "clamp_height": self.height.to_exact_string(),
            "fixturing_segment": {"x1": self.base[0].x.to_exact_string(), "x2": self.base[1].x.to_exact_string(), "y": self.yp.to_exact_string()},
            "samples": samples.iter().map(|s| json!({
                "lambda": s.lambda.to_exact_string(),
                "x3": s.x3.to_exact_string(),
                "immobilised": s.immobilised,
            })).collect::<Vec<_>>(),
        })
    }
}
