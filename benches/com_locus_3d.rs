//! The 3D centre-of-mass locus: exact (14 directions: hull + Theorem 2 per
//! direction + certified outer/inner polytopes + gap) and the f64 path (14
//! directions), for n = 100 and 1 000 total vertices (P_E = a random hull on
//! a 1/64 grid, P_I = P_E scaled by 7/10 about the origin). The exact
//! n = 1000 case runs with `PUSHPROOF_BENCH_FULL=1`.

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};

use pushproof::exact::Rational;
use pushproof::geom3::{ConvexPolytope, QPoint3};
use pushproof::locus3d::{
    FastPair3, TolerancePair3, com_locus_3d, com_locus_3d_f64, standard_directions,
};
use pushproof::split_mix::SplitMix64;

/// Points on a 1/64 grid in a thin shell (almost all extreme).
fn shell(n: usize, seed: u64) -> Vec<QPoint3> {
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::new();
    while out.len() < n {
        let c: Vec<i64> = (0..3).map(|_| rng.int(-256, 256)).collect();
        let r2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if (58_000..=65_536).contains(&r2) {
            let q = |v: i64| Rational::from_frac(v, 64).unwrap_or(Rational::ZERO);
            out.push(QPoint3::new(q(c[0]), q(c[1]), q(c[2])));
        }
    }
    out
}

/// A pair with about `total` hull vertices in all.
fn pair(total: usize) -> (Vec<QPoint3>, Vec<QPoint3>) {
    let mut n = total / 2;
    loop {
        let outer = shell(n, 42);
        let pe = ConvexPolytope::from_points(&outer, "outer").expect("hull");
        let s = Rational::from_frac(7, 10).unwrap_or(Rational::ONE);
        let inner: Vec<QPoint3> = pe.vertices().iter().map(|v| v.scale(&s)).collect();
        if pe.vertices().len() * 2 >= total || n > 4 * total {
            return (inner, pe.vertices().to_vec());
        }
        n += n / 4 + 1;
    }
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("com_locus_3d");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .sample_size(10)
        .sampling_mode(SamplingMode::Flat);
    let dirs = standard_directions(14).expect("directions");
    let fd: Vec<[f64; 3]> = dirs.iter().map(QPoint3::to_f64).collect();
    for total in [100usize, 1000] {
        let (inner, outer) = pair(total);
        let f = |v: &[QPoint3]| v.iter().map(QPoint3::to_f64).collect::<Vec<_>>();
        let (fi, fo) = (f(&inner), f(&outer));
        g.bench_with_input(BenchmarkId::new("f64_k14", total), &total, |b, _| {
            b.iter(|| {
                let p = FastPair3::new(&fi, &fo).expect("pair");
                com_locus_3d_f64(&p, &fd).expect("locus")
            })
        });
        // The exact run at n = 1000 takes ~25 s per iteration (10 samples
        // minimum): only with PUSHPROOF_BENCH_FULL=1, to keep the default
        // bench under 2 minutes.
        if total <= 100 || std::env::var_os("PUSHPROOF_BENCH_FULL").is_some() {
            g.bench_with_input(BenchmarkId::new("exact_k14", total), &total, |b, _| {
                b.iter(|| {
                    let p = TolerancePair3::from_points(&inner, &outer).expect("pair");
                    com_locus_3d(&p, 14).expect("locus")
                })
            });
        }
    }
    g.finish();
}

criterion_group!(com_locus_3d_bench, benches);
criterion_main!(com_locus_3d_bench);
