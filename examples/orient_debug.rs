use pushproof::mech::variation::*;
use pushproof::plan::variation::*;
fn main() {
    let verbose = std::env::args().nth(1).is_some();
    for seed in 0..20u64 {
        let p = GenParams::default();
        let Some(part) = generate_toleranced(seed, &p) else {
            println!("{seed}: none");
            continue;
        };
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        if verbose {
            for iv in &b.critical.intervals {
                println!("{:.4} {:.4} {:?}", iv.lo, iv.hi, iv.kind);
            }
        }
        let plan = plan_with_bounds(
            &b,
            &VariationOptions {
                pushes: 200,
                ..Default::default()
            },
        );
        println!(
            "{seed}: n={} k={} steps={} last={:.6} {:?} {:?}",
            part.n(),
            b.critical.intervals.len(),
            plan.steps.len(),
            plan.lengths.last().unwrap(),
            plan.stop,
            plan.endless
        );
    }
}
