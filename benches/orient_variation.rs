//! Critical intervals + Algorithm 2 (h = 20) for toleranced parts with
//! n = 16, 256, 4096 total vertices: the f64 path (classification, push
//! bounds, Algorithm 2) and the exact ("certified") classification with
//! algebraic endpoints (n = 16 only in the bench: at n ≈ 200 one exact run
//! takes seconds, see the final report; `examples/orient_debug.rs` times it once).

use criterion::{Criterion, criterion_group, criterion_main};
use pushproof::exact::Rational;
use pushproof::geom::QPoint;
use pushproof::io::toleranced_part::TolerancedPart;
use pushproof::mech::variation::{PushBoundsF64, ZoneExact, ZoneF64};
use pushproof::plan::variation::{VariationOptions, plan_with_bounds};
use std::f64::consts::TAU;
use std::hint::black_box;

/// A near-regular toleranced polygon pair with `n` vertices in total
/// (`P_I`: n/2 vertices on the unit circle rounded to 2^-24; `P_E`: the same
/// scaled up and rotated by half a step), with a 3-lobed radial bump so
/// the radius functions are not all alike.
fn part(n: usize) -> TolerancedPart {
    let k = n / 2;
    let q = |x: f64| Rational::from_f64((x * 16_777_216.0).round() / 16_777_216.0).unwrap();
    let ring = |scale: f64, phase: f64| -> Vec<QPoint> {
        (0..k)
            .map(|i| {
                let a = TAU * (i as f64 + phase) / k as f64;
                let r = scale * (1.0 + 0.02 * (3.0 * a).cos());
                QPoint::new(q(r * a.cos() + 0.05), q(r * a.sin()))
            })
            .collect()
    };
    let origin = QPoint::new(Rational::from_frac(1, 20).unwrap(), Rational::ZERO);
    let out = (1.004 + 0.1 / k as f64) / (std::f64::consts::PI / k as f64).cos();
    TolerancedPart::new(ring(1.0, 0.0), ring(out, 0.5), origin, None, "bench").expect("bench part")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("orient_variation");
    g.sample_size(10);
    for n in [16usize, 256, 4096] {
        let t = part(n);
        eprintln!("n = {n}: |P_I| + |P_E| = {}", t.n());
        g.bench_function(format!("f64 critical+alg2 h=20 n={n}"), |b| {
            b.iter(|| {
                let pb = PushBoundsF64::new(ZoneF64::new(&t));
                black_box(plan_with_bounds(
                    &pb,
                    &VariationOptions {
                        pushes: 20,
                        ..Default::default()
                    },
                ))
            })
        });
        if n <= 16 {
            g.bench_function(format!("exact critical intervals n={n}"), |b| {
                b.iter(|| {
                    black_box(
                        ZoneExact::new(&t)
                            .critical_intervals()
                            .map(|c| c.intervals.len()),
                    )
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
