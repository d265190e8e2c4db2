//! The trusted checker on `toleranced-push-plan` certificates from the real
//! pipeline (Algorithm 2 with h = 20, `certify::toleranced`) for generated
//! parts with n = 16 and 64 total vertices (`check_document`, exact).

use criterion::{Criterion, criterion_group, criterion_main};
use pushproof::certify::toleranced::certify_toleranced_plan;
use pushproof::check::check_document;
use pushproof::mech::variation::{GenParams, PushBoundsF64, ZoneF64, generate_toleranced};
use pushproof::plan::variation::{VariationOptions, plan_with_bounds};
use std::hint::black_box;

fn certificate(n: usize) -> Option<serde_json::Value> {
    let p = GenParams {
        inner_vertices: n * 3 / 4,
        outer_vertices: n / 4,
        ..GenParams::default()
    };
    (0..200u64).find_map(|s| {
        let part = generate_toleranced(s, &p)?;
        let bounds = PushBoundsF64::new(ZoneF64::new(&part));
        let plan = plan_with_bounds(
            &bounds,
            &VariationOptions {
                pushes: 20,
                ..Default::default()
            },
        );
        let v = serde_json::json!({
            "part": part.to_json(), "action": "push",
            "angles": plan.angles(), "final_interval": plan.final_interval,
        });
        let c = certify_toleranced_plan(&v, "bench").ok()?;
        check_document(&c).ok()?.is_valid().then_some(c)
    })
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("check_toleranced");
    g.sample_size(10);
    for n in [16usize, 64] {
        let Some(cert) = certificate(n) else {
            eprintln!("no certified part with n = {n}");
            continue;
        };
        let h = cert["angles"].as_array().map_or(0, |a| a.len());
        g.bench_function(format!("check n={n} h={h}"), |b| {
            b.iter(|| black_box(check_document(black_box(&cert)).unwrap().is_valid()))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
