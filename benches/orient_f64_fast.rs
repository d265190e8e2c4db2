//! The f64 path of issue 5 alone (critical intervals, `Φ_L*`/`Φ_U*`,
//! Algorithm 2 with h = 20) on the geometry of `benches/orient_variation.rs`
//! built directly in f64 ([`ZoneF64::from_rings`]), so that the exact
//! `O(n²)` validation of the bench part does not dominate a profile.
//!
//! * `cargo bench --bench orient_f64_fast`: criterion medians;
//! * `ORIENT_F64_COUNT=K target/release/deps/orient_f64_fast-*`: run the
//!   n = 4096 pipeline `K` times and exit (for `valgrind --tool=callgrind`
//!   instruction counts; `ORIENT_F64_N` picks another size). The scaling
//!   measurement of issue 5 (one process per size, so each total is one
//!   pipeline plus a fixed ~0.4 M start-up):
//!
//!   ```text
//!   B=$(ls -t target/release/deps/orient_f64_fast-* | grep -v '\.d$' | head -1)
//!   for n in 256 1024 4096 16384; do
//!     ORIENT_F64_COUNT=1 ORIENT_F64_N=$n valgrind --tool=callgrind \
//!       --callgrind-out-file=/dev/null $B 2>&1 | grep refs
//!   done
//!   ```
//!
//!   Measured (total instructions for n = 256, 1024, 4096, 16384, ratio per
//!   4× n): with the comparison sort of the hits 1.89 M, 5.86 M (3.10),
//!   23.7 M (4.04), 99.4 M (4.20); with the radix sort 1.91 M, 5.87 M
//!   (3.07), 23.5 M (4.01), 98.4 M (4.18) — the sort fell from 12.5 M to
//!   2.7 M at n = 16384, and the rest stayed super-linear: the level
//!   tree's `O(log d)` finger searches (hits a fixed angle, so `Θ(n)`
//!   pieces, away; `src/mech/variation/f64_work_tests.rs`).
//!
//!   With the scans batched and answered offline (`scan_batch.rs`,
//!   `LevelBatch`: `O(n)`, no tree search above 256 pieces per table; the
//!   tree below): n = 16, 256, 1024, 4096, 16384 — before 0.714 M, 1.92 M,
//!   5.88 M, 23.5 M, 98.4 M; after 0.743 M, 2.10 M, 7.98 M (3.80), 32.2 M
//!   (4.03), 135.6 M (4.21). The linear route costs more instructions than
//!   the finger searches it replaced at every measured size: at n = 4096
//!   the batches' radix sorts of the piece bounds (2.7 M, in
//!   `ZoneF64::from_rings`), the queries' sorts and the deletion sweeps
//!   (`≈ 8` leaf deletions per vertex) total ~9 M against ~1.7 M of tree
//!   searches (`log₂ 4n ≈ 13` levels is below the batch's constant), and
//!   the ratio per 4× n is the same ~4.0–4.2 (the remaining growth is the
//!   leaf-window share of the walks, bounded per piece, and memory).

use criterion::{Criterion, criterion_group};
use pushproof::mech::variation::{PushBoundsF64, ZoneF64};
use pushproof::plan::variation::{VariationOptions, VariationPlan, plan_with_bounds};
use std::hint::black_box;
use std::time::Duration;

#[path = "support/orient_rings.rs"]
mod orient_rings;
use orient_rings::orient_rings as rings;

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
