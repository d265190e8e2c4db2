//! Algorithm 2's plans (`plan::variation`) on generated toleranced parts,
//! executed by the independent simulator (`tests/support/variation_sim.rs`)
//! on random instances `P_I ⊆ P ⊆ P_E` from many initial orientations: every
//! final orientation lies in the planner's `final_interval`.

#[path = "support/variation_sim.rs"]
mod variation_sim;

use pushproof::mech::variation::{GenParams, SplitMix, generate_toleranced, random_instance};
use pushproof::plan::variation::{VariationOptions, plan_variation};
use variation_sim::{Instance, in_interval};

fn check_seed(
    seed: u64,
    params: &GenParams,
    pushes: usize,
    instances: usize,
    starts: usize,
) -> usize {
    let Some(part) = generate_toleranced(seed, params) else {
        return 0;
    };
    let plan = plan_variation(
        &part,
        &VariationOptions {
            pushes,
            ..Default::default()
        },
    );
    let angles = plan.angles();
    let [lo, hi] = plan.final_interval;
    let mut rng = SplitMix(seed ^ 0xABCD);
    let mut checked = 0;
    for k in 0..instances {
        let inst = random_instance(&part, &mut rng, 2 + k % 6);
        let inst = Instance::new(inst.iter().map(|p| [p.x.to_f64(), p.y.to_f64()]).collect());
        for s in 0..starts {
            let phi0 = std::f64::consts::TAU * (s as f64 + rng.unit()) / starts as f64;
            let (phi, near) = inst.run(phi0, &angles, 1e-9);
            if near {
                continue;
            }
            checked += 1;
            assert!(
                in_interval(phi, lo, hi, 1e-7),
                "seed {seed}: instance {k} from φ0 = {phi0}: final φ = {phi} outside [{lo}, {hi}] (plan {angles:?}, lengths {:?})",
                plan.lengths
            );
        }
    }
    checked
}

#[test]
fn every_instance_ends_in_the_planned_interval() {
    let params = GenParams::default();
    let mut total = 0;
    for seed in 0..300u64 {
        total += check_seed(seed, &params, 8, 12, 24);
    }
    assert!(total > 10_000, "only {total} runs checked");
}

#[test]
fn plans_shrink_the_interval_on_generated_parts() {
    let params = GenParams::default();
    let mut shrunk = 0;
    for seed in 0..100u64 {
        let Some(part) = generate_toleranced(seed, &params) else {
            continue;
        };
        let plan = plan_variation(&part, &VariationOptions::default());
        for w in plan.lengths.windows(2) {
            assert!(w[1] <= w[0] + 1e-12, "seed {seed}: {:?}", plan.lengths);
        }
        if plan.lengths.last().copied().unwrap_or(7.0) < 3.0 {
            shrunk += 1;
        }
    }
    assert!(shrunk > 20, "only {shrunk} of 100 parts shrank below 3 rad");
}
