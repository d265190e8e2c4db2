//! 64-facet approximations of `COM(P_I, P_E)` for n = 100, 1 000, 10 000
//! total vertices (half on `P_E`, half on `P_I`), on the f64 path
//! (`locus::fast`) and the exact path (`locus::com_locus`, Lemma 1 by the
//! `O(n log n)` structural proof, 64-bit enclosures). Targets (issue 3):
//! f64 under 10 ms at n = 10 000, exact under 1 s at n = 1 000.
//!
//! `cargo bench --bench com_locus` (small sample counts; < 2 min).

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};

use pushproof::exact::Rational;
use pushproof::geom::{QPoint, QRegion, Region};
use pushproof::locus::{com_locus, com_locus_f64};

/// A star-shaped `P_E` with `half` vertices (smoothly varying radius about
/// 10⁶, integer coordinates) and `P_I = (9/10)·P_E`.
fn pair(n: usize) -> (QRegion, QRegion) {
    let half = n / 2;
    let pts: Vec<QPoint> = (0..half)
        .map(|i| {
            let th = 2.0 * std::f64::consts::PI * i as f64 / half as f64;
            let r = 1.0e6 * (1.0 + 0.25 * (3.0 * th).sin() + 0.1 * (7.0 * th).cos());
            QPoint::from_ints((r * th.cos()).round() as i64, (r * th.sin()).round() as i64)
        })
        .collect();
    let lam = Rational::from_frac(9, 10).unwrap();
    let inner: Vec<QPoint> = pts.iter().map(|p| p.scale(&lam)).collect();
    (QRegion::simple(inner), QRegion::simple(pts))
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("com_locus_64");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .sample_size(10);
    for n in [100usize, 1_000, 10_000] {
        let (qi, qo) = pair(n);
        let (fi, fo): (Region<f64>, Region<f64>) = (qi.approx(), qo.approx());
        g.sampling_mode(SamplingMode::Auto);
        g.bench_with_input(BenchmarkId::new("f64", n), &n, |b, _| {
            b.iter(|| com_locus_f64(black_box(&fi), black_box(&fo), 64).unwrap())
        });
        // The exact path: flat sampling (one iteration per sample), and at
        // n = 10 000 criterion's minimum of ten samples with a one-iteration
        // warm-up, so the whole bench stays near its two-minute budget.
        g.sampling_mode(SamplingMode::Flat);
        if n == 10_000 {
            g.warm_up_time(Duration::from_millis(1))
                .measurement_time(Duration::from_secs(1));
        }
        g.bench_with_input(BenchmarkId::new("exact", n), &n, |b, _| {
            b.iter(|| com_locus(black_box(&qi), black_box(&qo), 64).unwrap())
        });
    }
    g.finish();
}

criterion_group!(com_locus_bench, benches);
criterion_main!(com_locus_bench);
