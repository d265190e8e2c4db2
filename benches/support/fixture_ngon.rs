//! The convex n-gons of `benches/tolerance_fixture.rs`, shared with
//! `tests/claims_tolerance_fixture.rs` (which pins their certified radii):
//! rational points `(40(1−t²)/(1+t²), 50t/(1+t²))` with `t = tan(φ/2)`
//! rounded to 12 binary digits, `φ` spread over the circle, sheared by
//! `x += y/7`.

use pushproof::exact::Rational;
use pushproof::geom::{Part, Point, QRegion};

/// The `n`-gon (named `"{n}-gon"`).
pub fn fixture_ngon(n: usize) -> Part {
    let pts = (0..n)
        .map(|k| {
            // t = tan(φ/2) for φ spread over the circle, as a rational.
            let phi = std::f64::consts::TAU * (k as f64 + 0.37) / n as f64;
            let t = Rational::from_f64((phi / 2.0).tan())
                .unwrap()
                .floor_dyadic(12);
            let d = Rational::ONE + t.square();
            let x = Rational::from_int(40) * (Rational::ONE - t.square()) / d.clone();
            let y = Rational::from_int(50) * t / d;
            Point::new(&x + &(&y * &Rational::from_frac(1, 7).unwrap()), y)
        })
        .collect();
    Part::new(QRegion::simple(pts), None, Some(format!("{n}-gon")), None).unwrap()
}
