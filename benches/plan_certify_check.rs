//! Plan, certify and check on random convex parts of growing size.
//!
//! Parts: `n` integer points `(round(R cos t), round(R sin t))`, `R = 10^6`,
//! with random angles `t` (deterministic seeds), hull taken (the hull may be
//! smaller than `n`: rounding makes some points non-extreme). For each size
//! the bench prints once (stderr) the hull size, the plan length, a one-shot
//! timing breakdown and the exact-fallback counters of certify and of check.
//!
//! If a generated part cannot be planned or certified (e.g. NOT ROBUST or not
//! oriented for a nearly circular part), the next seed is tried and the skip
//! is printed.
//!
//! Targets (issue): plan of a 512-gon < 20 ms, of a 4096-gon < 1 s; certify +
//! check at n ≥ 512 within 3× plan time; check growing ≲ n log n.
//!
//! Run: `cargo bench --bench plan_certify_check`. Restrict the sizes with
//! `PUSHPROOF_BENCH_N=8,64` (the default is `8,64,512,4096`).
//! `PUSHPROOF_BENCH_ACTIONS=push` (or `squeeze`) restricts the actions.
//! `PUSHPROOF_BENCH_ONESHOT=1` prints the one-shot report only (for
//! `valgrind --tool=callgrind`, whose instruction counts do not depend on
//! the machine's load: plan, certify and check each run twice, check once
//! more inside each certify).

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BatchSize, BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};
use serde_json::Value;

use pushproof::certify::{Certified, certify_sourced, certify_sourced_timed};
use pushproof::check::landing::clear_enclosure_memo;
use pushproof::check::{check_certificate, transfer_for};
use pushproof::exact::{exact_fallbacks, filtered_calls, reset_filter_counters};
use pushproof::geom::{Part, QPoint, QRegion};
use pushproof::io::{SourcedPart, parse_part_json, part_to_json};
use pushproof::mech::{Action, TransferFunction};
use pushproof::plan::{Plan, PlanOptions, Planner, plan};

#[path = "support/random_convex_part.rs"]
mod random_convex_part;
use random_convex_part::random_convex;

const SIZES: [usize; 4] = [8, 64, 512, 4096];
const SEEDS_PER_SIZE: u64 = 8;

struct Case {
    n: usize,
    seed: u64,
    action: Action,
    hull_size: usize,
    part: Part,
    /// The part object and the part parsed from it (what `pushproof
    /// certify` holds after reading a plan file).
    sourced: SourcedPart,
    plan: Plan,
    cert: Certified,
}

fn fmt_d(d: Duration) -> String {
    format!("{:.3} ms", d.as_secs_f64() * 1e3)
}

/// Find a seed whose part plans and certifies; print every skip.
fn make_case(n: usize, action: Action) -> Option<Case> {
    for seed in 0..SEEDS_PER_SIZE {
        let hull = random_convex(n, seed);
        let outline: Vec<QPoint> = hull.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        let part = match Part::new(
            QRegion::simple(outline),
            None,
            Some(format!("circle-{n}-{seed}")),
            None,
        ) {
            Ok(p) => p,
            Err(e) => {
                eprintln!("[n={n} seed={seed} {action:?}] skipped: part rejected: {e}");
                continue;
            }
        };
        let part_json: Value = part_to_json(&part);
        let sourced = match SourcedPart::parse(part_json, "bench") {
            Ok(s) => s,
            Err(e) => {
                eprintln!("[n={n} seed={seed} {action:?}] skipped: part JSON rejected: {e}");
                continue;
            }
        };
        let pl = match plan(&part, action, Planner::Goldberg, &PlanOptions::default()) {
            Ok(p) => p,
            Err(e) => {
                eprintln!("[n={n} seed={seed} {action:?}] skipped: plan failed: {e}");
                continue;
            }
        };
        match certify_sourced(&sourced, action, &pl.angles, Some(&pl.final_orientations)) {
            Ok(cert) => {
                return Some(Case {
                    n,
                    seed,
                    action,
                    hull_size: part.hull.len(),
                    part,
                    sourced,
                    plan: pl,
                    cert,
                });
            }
            Err(e) => {
                let msg = e.to_string();
                let msg = if msg.chars().count() > 300 {
                    format!("{}…", msg.chars().take(300).collect::<String>())
                } else {
                    msg
                };
                eprintln!("[n={n} seed={seed} {action:?}] skipped: certify failed: {msg}");
            }
        }
    }
    eprintln!("[n={n} {action:?}] no seed in 0..{SEEDS_PER_SIZE} certified; size skipped");
    None
}

/// One-shot report: counters and a coarse timing breakdown.
fn report(c: &Case) {
    let a = c.action;
    let t = Instant::now();
    let _ = plan(&c.part, a, Planner::Goldberg, &PlanOptions::default()).expect("planned before");
    let t_plan = t.elapsed();

    reset_filter_counters();
    let t = Instant::now();
    let (r, ph) = certify_sourced_timed(
        &c.sourced,
        a,
        &c.plan.angles,
        Some(&c.plan.final_orientations),
    );
    r.expect("certified before");
    let t_cert = t.elapsed();
    let (cf, cc) = (exact_fallbacks(), filtered_calls());

    reset_filter_counters();
    let t = Instant::now();
    let rep = check_certificate(&c.cert.certificate).expect("usable");
    let t_check = t.elapsed();
    let (kf, kc) = (exact_fallbacks(), filtered_calls());
    assert!(rep.is_valid());

    // Where check's time goes: part parsing (validation, hull, centroid),
    // the checker's transfer function, and the step verification (the rest).
    let text = c.cert.certificate.part.to_string();
    let t = Instant::now();
    let parsed = parse_part_json(&text, "bench").expect("parses");
    let t_parse = t.elapsed();
    reset_filter_counters();
    let t = Instant::now();
    let cs = transfer_for(&parsed, a.name()).expect("rederives");
    let t_rederive = t.elapsed();
    let (rf, rc) = (exact_fallbacks(), filtered_calls());
    reset_filter_counters();
    let t = Instant::now();
    let tf = TransferFunction::new(a, c.part.hull.clone(), c.part.com.clone()).expect("mech");
    let t_mech = t.elapsed();
    let (mf, mc) = (exact_fallbacks(), filtered_calls());

    eprintln!(
        "[n={} seed={} {:?}] hull={} plan_len={} symmetry={} rests(check)={} rests(mech)={}\n  \
         one-shot: plan {} | certify {} = derive {} + execute {} + margins {} + self-check {} | check {} = parse_part {} + rederive {} + steps ~{} | mech TransferFunction {}\n  \
         fallbacks/filtered: certify(incl. check) {cf}/{cc} | check {kf}/{kc} | check.rederive {rf}/{rc} | mech {mf}/{mc}",
        c.n,
        c.seed,
        a,
        c.hull_size,
        c.plan.angles.len(),
        c.plan.symmetry,
        cs.rests.len(),
        tf.steps.rests.len(),
        fmt_d(t_plan),
        fmt_d(t_cert),
        fmt_d(ph.derive),
        fmt_d(ph.execute),
        fmt_d(ph.margins),
        fmt_d(ph.self_check),
        fmt_d(t_check),
        fmt_d(t_parse),
        fmt_d(t_rederive),
        fmt_d(t_check.saturating_sub(t_parse + t_rederive)),
        fmt_d(t_mech),
    );
}

fn sizes() -> Vec<usize> {
    match std::env::var("PUSHPROOF_BENCH_N") {
        Ok(s) => s.split(',').filter_map(|t| t.trim().parse().ok()).collect(),
        Err(_) => SIZES.to_vec(),
    }
}

fn bench_case(crit: &mut Criterion, c: &Case) {
    let action = c.action;
    let mut g = crit.benchmark_group(action.name());
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(10);
    if c.n >= 512 {
        // Slow iterations: a fixed count per sample (linear sampling would
        // need 55 iterations for 10 samples).
        g.sampling_mode(SamplingMode::Flat);
    }
    let id = |what: &str| BenchmarkId::new(what, format!("n{}_h{}", c.n, c.hull_size));
    g.bench_function(id("plan"), |b| {
        b.iter(|| {
            plan(
                black_box(&c.part),
                action,
                Planner::Goldberg,
                &PlanOptions::default(),
            )
            .expect("plans")
        })
    });
    // certify and check start cold: the checker's per-thread memo of rotation
    // enclosures is emptied before every iteration (outside the timing), as in
    // a fresh `pushproof certify` / `pushproof check` process; certify's own
    // closing self-check still reuses what certify computed, as it does there.
    g.bench_function(id("certify"), |b| {
        b.iter_batched(
            clear_enclosure_memo,
            |()| {
                certify_sourced(
                    black_box(&c.sourced),
                    action,
                    &c.plan.angles,
                    Some(&c.plan.final_orientations),
                )
                .expect("certifies")
            },
            BatchSize::PerIteration,
        )
    });
    g.bench_function(id("check"), |b| {
        b.iter_batched(
            clear_enclosure_memo,
            |()| check_certificate(black_box(&c.cert.certificate)).expect("usable"),
            BatchSize::PerIteration,
        )
    });
    g.finish();
}

fn benches(crit: &mut Criterion) {
    for n in sizes() {
        let mut actions = vec![Action::Push];
        if n == 512 {
            actions.push(Action::Squeeze);
        }
        if let Ok(only) = std::env::var("PUSHPROOF_BENCH_ACTIONS") {
            actions.retain(|a| only.split(',').any(|t| t.trim() == a.name()));
        }
        for action in actions {
            let Some(case) = make_case(n, action) else {
                continue;
            };
            report(&case);
            if std::env::var_os("PUSHPROOF_BENCH_ONESHOT").is_none() {
                bench_case(crit, &case);
            }
        }
    }
}

criterion_group!(plan_certify_check, benches);
criterion_main!(plan_certify_check);
