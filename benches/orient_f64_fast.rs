//! The f64 path of issue 5 alone (critical intervals, `Φ_L*`/`Φ_U*`,
//! Algorithm 2 with h = 20) on the geometry of `benches/orient_variation.rs`
//! built directly in f64 ([`ZoneF64::from_rings`]), so that the exact
//! `O(n²)` validation of the bench part does not dominate a profile.
//!
//! * `cargo bench --bench orient_f64_fast`: criterion medians;
//! * `ORIENT_F64_COUNT=K target/release/deps/orient_f64_fast-*`: run the
//!   n = 4096 pipeline `K` times and exit (for `valgrind --tool=callgrind`
//!   instruction counts; `ORIENT_F64_N` picks another size).

use criterion::{Criterion, criterion_group};
use pushproof::mech::variation::{PushBoundsF64, ZoneF64};
use pushproof::plan::variation::{VariationOptions, VariationPlan, plan_with_bounds};
use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Duration;

/// The rings of `orient_variation::part(n)` (same formula, translated by
/// the origin `(0.3, 0)` in f64).
fn rings(n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let k = n / 2;
    let q = |x: f64| (x * 16_777_216.0).round() / 16_777_216.0;
    let ring = |scale: f64, phase: f64| -> Vec<[f64; 2]> {
        (0..k)
            .map(|i| {
                let a = TAU * (i as f64 + phase) / k as f64;
                let r = scale * (1.0 + 0.02 * (3.0 * a).cos());
                [q(r * a.cos() + 0.05) - 0.3, q(r * a.sin())]
            })
            .collect()
    };
    let out = (1.004 + 0.1 / k as f64) / (std::f64::consts::PI / k as f64).cos();
    (ring(1.0, 0.0), ring(out, 0.5))
}

fn pipeline(inner: &[[f64; 2]], outer: &[[f64; 2]]) -> VariationPlan {
    let pb = PushBoundsF64::new(ZoneF64::from_rings(inner.to_vec(), outer.to_vec()));
    plan_with_bounds(
        &pb,
        &VariationOptions {
            pushes: 20,
            ..Default::default()
        },
    )
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("orient_f64_fast");
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_secs(2));
    for n in [16usize, 256, 4096] {
        let (i, o) = rings(n);
        g.bench_function(format!("f64 critical+alg2 h=20 n={n}"), |b| {
            b.iter(|| black_box(pipeline(&i, &o)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);

fn main() {
    if let Some(k) = std::env::var("ORIENT_F64_COUNT")
        .ok()
        .and_then(|s| s.parse::<usize>().ok())
    {
        let n = std::env::var("ORIENT_F64_N")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(4096);
        let (i, o) = rings(n);
        for _ in 0..k {
            let p = black_box(pipeline(&i, &o));
            if k == 1 {
                eprintln!(
                    "n = {n}: {} pushes, stop {:?}, final {:?}",
                    p.steps.len(),
                    p.stop,
                    p.final_interval
                );
            }
        }
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
