//! Algorithm 1's critical instances (`mech::variation::critical_instance`):
//! one upper + one lower instance on generated toleranced parts, and the
//! toleranced certificate of a 3-push hexagon plan (certify incl. its own
//! self-check with the trusted checker).

use criterion::{Criterion, criterion_group, criterion_main};
use pushproof::certify::toleranced::certify_toleranced_plan;
use pushproof::io::toleranced_part::load_toleranced_part;
use pushproof::mech::variation::{
    Bound, CriticalInstances, CriticalOptions, ExactDir, GenParams, generate_toleranced,
};
use pushproof::plan::variation::{VariationOptions, plan_variation};
use serde_json::json;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("critical_instance");
    g.sample_size(10);
    let part = (0u64..20)
        .find_map(|s| generate_toleranced(s, &GenParams::default()))
        .expect("a generated part");
    let ci = CriticalInstances::new(&part, CriticalOptions::default());
    let start = ExactDir::rational_near(1.0, 40).expect("start");
    g.bench_function("upper_and_lower_generated", |b| {
        b.iter(|| {
            let u = ci.instance(Bound::Upper, black_box(&start));
            let l = ci.instance(Bound::Lower, black_box(&start));
            black_box((u.is_ok(), l.is_ok()))
        })
    });
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/toleranced/hexagon.json"
    );
    let hex = load_toleranced_part(std::path::Path::new(path)).expect("hexagon");
    let plan = plan_variation(
        &hex,
        &VariationOptions {
            pushes: 3,
            ..Default::default()
        },
    );
    let doc = json!({"part": hex.to_json(), "angles": plan.angles(), "final_interval": plan.final_interval});
    g.bench_function("certify_hexagon_3_pushes_with_self_check", |b| {
        b.iter(|| black_box(certify_toleranced_plan(black_box(&doc), "hexagon").is_ok()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
