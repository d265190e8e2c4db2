//! Certified feeding tolerance radius (`tolerance::feeding_radius`) for
//! generated convex parts with n = 4 … 64 vertices (the Table 1 generator, a finer one for n = 64):
//! the branch and bound over the vertex disks, including the doubling and
//! bisection search for ε_lo. Prints once per size the radius and the tree
//! size. Run: `cargo bench --bench tolerance_feed`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};

use pushproof::geom::{Part, QPoint, Region};
use pushproof::split_mix::SplitMix64;
use pushproof::tolerance::feeding_class::FeedingClass;
use pushproof::tolerance::feeding_push::{PushStructure, nominal_plan};
use pushproof::tolerance::feeding_radius::{RadiusOptions, certified_radius};
use pushproof::tolerance::feeding_table::table1_part;

/// For sizes the Table 1 generator does not reach: an ellipse-like polygon
/// of radius ~10^6 with a small seeded radial and angular jitter.
fn large_part(n: usize) -> Result<Part, String> {
    let mut rng = SplitMix64(0xB16 ^ n as u64);
    let pts: Vec<QPoint> = (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * (k as f64 + 0.1 * (rng.unit() - 0.5)) / n as f64;
            let r = 1.0e6 * (1.0 + 0.0004 * (rng.unit() - 0.5));
            QPoint::from_ints(
                (1.3 * r * t.cos()).round() as i64,
                (0.8 * r * t.sin()).round() as i64,
            )
        })
        .collect();
    Part::new(
        Region::simple(pts),
        None,
        Some(format!("bench-{n}-gon")),
        None,
    )
    .map_err(|e| e.to_string())
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("certified_radius");
    g.sampling_mode(SamplingMode::Flat);
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(4));
    g.warm_up_time(Duration::from_millis(200));
    for n in [4usize, 8, 16, 32, 64] {
        let Ok(part) = table1_part(n).or_else(|_| large_part(n)) else {
            eprintln!("n = {n}: no suitable part generated, skipped");
            continue;
        };
        let prepared = FeedingClass::from_part(&part).and_then(|class| {
            let s = PushStructure::of(&class.nominal)?;
            let plan = nominal_plan(&class.nominal, &s)?;
            Ok((class, plan))
        });
        let (class, plan) = match prepared {
            Ok(x) => x,
            Err(e) => {
                eprintln!("n = {n}: {e}; skipped");
                continue;
            }
        };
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
