//! Issue 5 speed acceptance: critical intervals + Algorithm 2 (h = 20) for
//! toleranced parts with n = 16, 256, 4096 total vertices —
//!
//! * `f64`: the f64 classification, `Φ_L*`/`Φ_U*` (Theorem 4.8) and
//!   Algorithm 2 (target: < 5 ms at n = 4096);
//! * `exact`: the exact classification with algebraic endpoints
//!   (`ZoneExact::critical_intervals`, target: < 1 s at n = 256) plus
//!   Algorithm 2;
//! * `certified`: the whole certified pipeline — plan, build the
//!   `toleranced-push-plan` certificate and re-check it with the trusted
//!   checker (`check_document`).
//!
//! Sizes above `ORIENT_BENCH_EXACT_MAX_N` (default 4096) are skipped for
//! the exact and certified groups (set it lower to time an old build).
//!
//! `ORIENT_BENCH_ONCE=<group>:<n>` (group `certified`, `exact` or `f64`)
//! runs that pipeline once (`f64`: `ORIENT_BENCH_REPEAT` times, default 1,
//! including the exact → f64 conversion of the part) and exits, without
//! criterion: for instruction counts (`perf stat -e instructions:u`,
//! `valgrind --tool=callgrind`), which are stable on a loaded machine where
//! wall-clock medians are not.

use criterion::{Criterion, criterion_group, criterion_main};
use pushproof::certify::toleranced::certify_toleranced_plan;
use pushproof::check::check_document;
use pushproof::exact::Rational;
use pushproof::geom::QPoint;
use pushproof::io::toleranced_part::TolerancedPart;
use pushproof::mech::variation::{PushBoundsF64, ZoneExact, ZoneF64};
use pushproof::plan::variation::{VariationOptions, VariationPlan, plan_with_bounds};
use serde_json::json;
use std::hint::black_box;
use std::time::Duration;

#[path = "support/orient_rings.rs"]
mod orient_rings;

/// The bench part with `n` vertices in total ([`orient_rings`]).
fn part(n: usize) -> TolerancedPart {
    let (i, o) = orient_rings::orient_ring_coords(n);
    let ring = |r: Vec<[f64; 2]>| -> Vec<QPoint> {
        r.into_iter()
            .map(|p| {
                QPoint::new(
                    Rational::from_f64(p[0]).unwrap(),
                    Rational::from_f64(p[1]).unwrap(),
                )
            })
            .collect()
    };
    let origin = QPoint::new(Rational::from_frac(3, 10).unwrap(), Rational::ZERO);
    TolerancedPart::new(ring(i), ring(o), origin, None, "bench").expect("bench part")
}

fn alg2(pb: &PushBoundsF64) -> VariationPlan {
    plan_with_bounds(
        pb,
        &VariationOptions {
            pushes: 20,
            ..Default::default()
        },
    )
}

fn certified_once(t: &TolerancedPart) -> bool {
    let p = alg2(&PushBoundsF64::new(ZoneF64::new(t)));
    let doc = json!({
        "part": t.to_json(),
        "action": "push",
        "angles": p.angles(),
        "final_interval": p.final_interval,
    });
    certify_toleranced_plan(&doc, "bench")
        .ok()
        .and_then(|c| check_document(&c).ok().map(|r| r.is_valid()))
        .unwrap_or(false)
}

fn exact_once(t: &TolerancedPart) -> usize {
    let e = ZoneExact::new(t)
        .critical_intervals()
        .map(|c| c.intervals.len())
        .unwrap_or(0);
    e + alg2(&PushBoundsF64::new(ZoneF64::new(t))).steps.len()
}

fn bench(c: &mut Criterion) {
    if let Ok(spec) = std::env::var("ORIENT_BENCH_ONCE") {
        let (group, n) = spec.split_once(':').unwrap_or((spec.as_str(), "256"));
        let t = part(n.parse().unwrap_or(256));
        match group {
            "exact" => eprintln!("exact n = {n}: {}", black_box(exact_once(&t))),
            "f64" => {
                let k: usize = std::env::var("ORIENT_BENCH_REPEAT")
                    .ok()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(1);
                let mut pushes = 0;
                for _ in 0..k {
                    pushes = black_box(alg2(&PushBoundsF64::new(ZoneF64::new(&t))))
                        .steps
                        .len();
                }
                eprintln!("f64 n = {n} (x{k}): {pushes} pushes");
            }
            _ => eprintln!(
                "certified n = {n}: valid = {}",
                black_box(certified_once(&t))
            ),
        }
        return;
    }
    let exact_max: usize = std::env::var("ORIENT_BENCH_EXACT_MAX_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(4096);
    let mut g = c.benchmark_group("orient_variation");
    g.sample_size(10);
    g.warm_up_time(Duration::from_millis(300));
    g.measurement_time(Duration::from_secs(2));
    for n in [16usize, 256, 4096] {
        let t = part(n);
        let pb = PushBoundsF64::new(ZoneF64::new(&t));
        let plan = alg2(&pb);
        eprintln!(
            "n = {n}: |P_I| + |P_E| = {}, {} critical intervals ({} unstable), {} pushes ({:?})",
            t.n(),
            pb.critical.intervals.len(),
            pb.critical.unstable().len(),
            plan.steps.len(),
            plan.stop
        );
        g.bench_function(format!("f64 critical+alg2 h=20 n={n}"), |b| {
            b.iter(|| black_box(alg2(&PushBoundsF64::new(ZoneF64::new(&t)))))
        });
        if n > exact_max {
            continue;
        }
        g.bench_function(format!("exact critical+alg2 h=20 n={n}"), |b| {
            b.iter(|| black_box(exact_once(&t)))
        });
        g.bench_function(format!("certified plan+certify+check h=20 n={n}"), |b| {
            b.iter(|| black_box(certified_once(&t)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
