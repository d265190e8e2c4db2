//! Certified feeding tolerance radius (`tolerance::feeding_radius`) for
//! generated convex parts with n = 4 … 64 vertices (the Table 1 generator):
//! the branch and bound over the vertex disks, including the doubling and
//! bisection search for ε_lo. Prints once per size the radius and the tree
//! size. Run: `cargo bench --bench tolerance_feed`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};

use pushproof::tolerance::feeding_class::FeedingClass;
use pushproof::tolerance::feeding_push::{PushStructure, nominal_plan};
use pushproof::tolerance::feeding_radius::{RadiusOptions, certified_radius};
use pushproof::tolerance::feeding_table::table1_part;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("certified_radius");
    g.sampling_mode(SamplingMode::Flat);
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(4));
    g.warm_up_time(Duration::from_millis(200));
    for n in [4usize, 8, 16, 32, 64] {
        let Ok(part) = table1_part(n) else {
            eprintln!("n = {n}: no suitable part generated, skipped");
            continue;
        };
        let class = FeedingClass::from_part(&part).expect("convex");
        let s = PushStructure::of(&class.nominal).expect("structure");
        let plan = nominal_plan(&class.nominal, &s).expect("plan");
        let opts = RadiusOptions::default();
        let t = Instant::now();
        match certified_radius(&class, &plan, &opts) {
            Ok(p) => eprintln!(
                "n = {n}: ε_lo = {:.6e}, {} conditions, {} tree tokens, one shot {:?}",
                p.eps_lo.to_f64(),
                p.trees.len(),
                p.nodes(),
                t.elapsed()
            ),
            Err(e) => {
                eprintln!("n = {n}: {e}");
                continue;
            }
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| black_box(certified_radius(&class, &plan, &opts).ok()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
