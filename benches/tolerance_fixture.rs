//! Certified fixture tolerance radius (paper §4.4 + branch-and-bound proof)
//! for convex parts with n = 4 … 64 vertices. A quadrilateral has no valid
//! design (§4.2 needs five distinct vertices v₁, v₂, v_p, v_c1, v_c2), so
//! n = 4 measures the time to the typed refusal; n = 5, 8, 16, 32, 64
//! measure the full bracket (estimate, proof, trusted re-check, ε_hi
//! member) for the first design of the part that certifies.

use criterion::{Criterion, criterion_group, criterion_main};

use pushproof::exact::Rational;
use pushproof::geom::{Part, Point, QRegion};
use pushproof::tolerance::fixture_design::height_range;
use pushproof::tolerance::fixture_model::FixtureDesign;
use pushproof::tolerance::fixture_radius::certified_radius;

/// A convex n-gon on an ellipse-like curve with rational vertices
/// (points (x, y) = (40(1−t²)/(1+t²), 25·2t/(1+t²)), slightly skewed).
fn ngon(n: usize) -> Part {
    let mut pts = Vec::new();
    for k in 0..n {
        // t = tan(φ/2) for φ spread over the circle, as a rational.
        let phi = std::f64::consts::TAU * (k as f64 + 0.37) / n as f64;
        let t = Rational::from_f64((phi / 2.0).tan())
            .unwrap()
            .floor_dyadic(12);
        let d = Rational::ONE + t.square();
        let x = Rational::from_int(40) * (Rational::ONE - t.square()) / d.clone();
        let y = Rational::from_int(50) * t / d;
        pts.push(Point::new(
            &x + &(&y * &Rational::from_frac(1, 7).unwrap()),
            y,
        ));
    }
    Part::new(QRegion::simple(pts), None, Some(format!("{n}-gon")), None).unwrap()
}

fn design_for(part: &Part) -> Option<FixtureDesign> {
    let n = part.hull.len();
    for b in 0..n {
        for c in 0..n {
            if let Some((lo, hi)) = height_range(part, b, c) {
                let f = pushproof::tolerance::fixture_frame::FixtureFrame::new(part, b)?;
                let l = f.field.enclosure(&lo, 64).hi;
                let h = f.field.enclosure(&hi, 64).lo;
                let mid = ((&l + &h) * Rational::from_frac(1, 2).unwrap()).floor_dyadic(16);
                let d = FixtureDesign {
                    bottom_edge: b,
                    clamp_edge: c,
                    height: mid,
                };
                if certified_radius(part, &d).is_ok() {
                    return Some(d);
                }
            }
        }
    }
    None
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("fixture_certified_radius");
    g.sample_size(10);
    for n in [4usize, 5, 8, 16, 32, 64] {
        let part = ngon(n);
        let d = design_for(&part).unwrap_or(FixtureDesign {
            bottom_edge: 0,
            clamp_edge: 2,
            height: Rational::ONE,
        });
        g.bench_function(format!("n={n}"), |b| {
            b.iter(|| certified_radius(&part, &d).map(|r| r.eps_lo))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
