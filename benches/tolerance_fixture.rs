//! Certified fixture tolerance radius (paper §4.4 + branch-and-bound proof)
//! for convex parts with n = 4 … 64 vertices. A quadrilateral has no valid
//! design (§4.2 needs five distinct vertices v₁, v₂, v_p, v_c1, v_c2), so
//! n = 4 measures the time to the typed refusal; n = 5, 8, 16, 32, 64
//! measure the full bracket (estimate, proof, trusted re-check, ε_hi
//! member) for the first design of the part that certifies.

use criterion::{Criterion, criterion_group, criterion_main};

use pushproof::exact::Rational;
use pushproof::geom::Part;
use pushproof::tolerance::fixture_design::height_range;
use pushproof::tolerance::fixture_model::FixtureDesign;
use pushproof::tolerance::fixture_radius::certified_radius;

#[path = "support/fixture_ngon.rs"]
mod fixture_ngon;
use fixture_ngon::fixture_ngon;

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
        let part = fixture_ngon(n);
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
