//! §4 (2D) of the centre-of-mass locus paper: the per-instance checks.
//!
//! * `steiner/n`: Lemma 3 check (formula, decomposition, exact 96-gon
//!   bracket) on a rational `4·n/4`-gon, ε = 1/3, 128 bits;
//! * `hammer/n`: exact maximal chord ratio (vertex chords, `O(n²)`) of the
//!   same polygon;
//! * `theorem5/16-gon`: Theorem 5 with every proof step, 16 directions;
//! * `thin-box`, `comb/N`: §4.1 / §4.2 quantities of one instance.
//!
//! Run: `cargo bench --bench locus_section4` (small sample counts, < 2 min).

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};

use pushproof::exact::Rational;
use pushproof::geom::{QPoint, QRegion};
use pushproof::locus::comb::{Comb, comb_facts};
use pushproof::locus::convex_body::ConvexPolygon;
use pushproof::locus::fat_convex_bound::theorem5_check;
use pushproof::locus::hammer::max_chord_ratio;
use pushproof::locus::steiner::{inscribed_disk, minkowski_sum, steiner_check};
use pushproof::locus::thin_box::{ThinBox, thin_box_facts};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("locus_section4");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    let o = QPoint::from_ints(0, 0);
    for n in [16usize, 64] {
        let p = ConvexPolygon::new(&inscribed_disk(&o, &Rational::from_int(10), n / 4), "disk")
            .expect("rational polygon");
        g.bench_function(format!("steiner/{n}"), |b| {
            b.iter(|| black_box(steiner_check(&p, &q(1, 3), 128, 24).map(|c| c.holds())))
        });
        g.bench_function(format!("hammer/{n}"), |b| {
            b.iter(|| black_box(max_chord_ratio(&p)))
        });
    }
    let disk = inscribed_disk(&o, &Rational::from_int(10), 4);
    let inner = ConvexPolygon::new(&disk, "disk").expect("rational polygon");
    let outer = QRegion::simple(minkowski_sum(&disk, &inscribed_disk(&o, &Rational::ONE, 2)));
    g.bench_function("theorem5/16-gon", |b| {
        b.iter(|| black_box(theorem5_check(&inner, &outer, 16, 64).map(|c| c.holds())))
    });
    let tb = ThinBox::new(q(10, 1), q(1, 1), q(1, 9)).expect("admissible");
    g.bench_function("thin-box", |b| {
        b.iter(|| black_box(thin_box_facts(&tb).is_ok()))
    });
    for n in [5usize, 41] {
        let cb = Comb::new(n, q(1, 1), q(200, 99 * n as i64)).expect("admissible");
        g.bench_function(format!("comb/{n}"), |b| {
            b.iter(|| black_box(comb_facts(&cb).is_ok()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
