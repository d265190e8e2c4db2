//! Timing probe for the toleranced planner (f64 and exact classification).
use pushproof::mech::variation::*;
use pushproof::plan::variation::*;
use std::time::Instant;
fn main() {
    for n in [16usize, 256, 4096] {
        let p = GenParams {
            inner_vertices: n / 2,
            outer_vertices: n / 8,
            inner_radius: (0.999, 1.0),
            denominator: 1 << 24,
            zone: (1.0005, 1.002),
            jitter: 0.0005,
            outer_radius: (1.0, 1.001),
        };
        let part = (0..100u64)
            .find_map(|s| generate_toleranced(s, &p))
            .unwrap();
        let t = Instant::now();
        let b = PushBoundsF64::new(ZoneF64::new(&part));
        let plan = plan_with_bounds(
            &b,
            &VariationOptions {
                pushes: 20,
                ..Default::default()
            },
        );
        println!(
            "n={} f64: {:?} ({} intervals, {} steps)",
            part.n(),
            t.elapsed(),
            b.critical.intervals.len(),
            plan.steps.len()
        );
        if n <= 256 {
            let t = Instant::now();
            let e = ZoneExact::new(&part)
                .critical_intervals()
                .map(|c| c.intervals.len());
            println!("n={} exact: {:?} {:?}", part.n(), t.elapsed(), e);
        }
    }
}
