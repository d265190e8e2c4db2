//! Critical intervals + Algorithm 2 (h = 20) for toleranced parts with
//! n = 16, 256, 4096 total vertices: the f64 path (classification, push
//! bounds, Algorithm 2) and the exact ("certified") classification with
//! algebraic endpoints.

use criterion::{Criterion, criterion_group, criterion_main};
use pushproof::mech::variation::{
    GenParams, PushBoundsF64, ZoneExact, ZoneF64, generate_toleranced,
};
use pushproof::plan::variation::{VariationOptions, plan_with_bounds};
use std::hint::black_box;

fn part(n: usize) -> pushproof::io::toleranced_part::TolerancedPart {
    let p = GenParams {
        inner_vertices: n / 2,
        outer_vertices: n / 8,
        inner_radius: (0.999, 1.0),
        denominator: 1 << 24,
        zone: (1.0005, 1.002),
        jitter: 0.0005,
        outer_radius: (1.0, 1.001),
    };
    (0..100u64)
        .find_map(|s| generate_toleranced(s, &p))
        .expect("generated part")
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
        if n <= 256 {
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
