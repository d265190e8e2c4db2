//! Toleranced certificates against the independent simulator: a certificate
//! the checker accepts has every simulated final orientation of random exact
//! instances inside its `Θ_h`; shrinking a claimed interval is rejected and
//! the simulator finds an instance outside the shrunk interval.

#[path = "support/toleranced_builder.rs"]
mod toleranced_builder;
#[path = "support/toleranced_oracle.rs"]
mod toleranced_oracle;

use pushproof::check::check_document;
use pushproof::check::toleranced_zone::parse_zone;
use pushproof::geom::QPoint;
use serde_json::Value;
use toleranced_builder::{one_push, part_json, two_pushes};
use toleranced_oracle::{Rng, on_arc, random_instance, rests, run_plan, segment_instance};

pub fn parts() -> Vec<Value> {
    vec![
        part_json(
            &[(-2.0, -1.0), (2.0, -1.0), (2.0, 1.0), (-2.0, 1.0)],
            &[(-3.0, -1.5), (3.0, -1.5), (3.0, 1.5), (-3.0, 1.5)],
        ),
        part_json(
            &[
                (-2.0, -1.0),
                (1.5, -1.25),
                (2.5, 0.5),
                (0.0, 1.5),
                (-2.0, 0.75),
            ],
            &[
                (-2.75, -1.5),
                (2.0, -1.75),
                (3.0, 0.5),
                (0.25, 2.0),
                (-2.5, 1.25),
            ],
        ),
        // Found by a random search: both ends of the shifted Θ_1 can land in
        // unstable runs (lower counter-clockwise, upper clockwise).
        part_json(
            &[
                (-0.484375, 1.5625),
                (-1.640625, -0.03125),
                (-1.015625, -1.234375),
                (1.765625, -0.921875),
            ],
            &[
                (-0.65625, 1.890625),
                (-2.015625, -0.109375),
                (-1.203125, -1.5625),
                (2.203125, -1.0625),
            ],
        ),
        part_json(
            &[
                (1.59375, 1.046875),
                (-1.25, -0.09375),
                (0.671875, -1.421875),
            ],
            &[(1.953125, 1.25), (-1.53125, -0.09375), (0.796875, -1.75)],
        ),
    ]
}

fn dir(s: &str) -> QPoint {
    pushproof::check::parse_dir(s).unwrap()
}

/// Simulate random instances along the certificate's plan; count samples
/// outside the claimed Θ_h.
fn outside(cert: &Value, instances: usize, starts: usize, seed: u64) -> (usize, usize) {
    let z = parse_zone(&cert["part"]).unwrap();
    let angles: Vec<f64> = cert["angles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a["approx"].as_f64().unwrap())
        .collect();
    let deltas: Vec<f64> = angles.windows(2).map(|w| w[1] - w[0]).collect();
    let last = cert["intervals"].as_array().unwrap().last().unwrap();
    let lo = dir(last["lower"]["cw"].as_str().unwrap());
    let hi = dir(last["upper"]["ccw"].as_str().unwrap());
    let mut rng = Rng(seed);
    let (mut bad, mut ran) = (0, 0);
    for i in 0..instances {
        let pull = if i % 3 == 0 { 0.0 } else { 0.2 };
        // Half of the instances are random hulls of P_I and points of P_E;
        // the other half are Lemma 3.1 segment instances resting at a random
        // direction near one end of the claimed Θ_h (where tightness lives).
        let mut focus = None;
        let p = if i % 2 == 0 {
            random_instance(&z.inner, &z.outer, 3 + i % 12, pull, &mut rng)
        } else {
            let end = if i % 4 == 1 { &hi } else { &lo };
            let phi = toleranced_builder::dir_at(
                toleranced_builder::ang(end) + 0.05 * (2.0 * rng.unit() - 1.0),
            );
            match segment_instance(&z.inner, &z.outer, &phi, 0.1 + 0.8 * rng.unit()) {
                Some((p, w)) => {
                    focus = Some((toleranced_builder::ang(&phi), w));
                    p
                }
                None => continue,
            }
        };
        let rs = rests(&p);
        for j in 0..starts {
            // Uniform starts, and for segment instances also starts next to
            // their rest (its basin is narrow).
            let t0 = match focus {
                Some((f, w)) if j % 2 == 1 => f + w * (rng.unit() - 0.5),
                _ => rng.unit() * std::f64::consts::TAU,
            };
            if let Some(r) = run_plan(&p, &rs, t0, &deltas) {
                ran += 1;
                if !on_arc(&lo, &hi, &r.normal) {
                    bad += 1;
                }
            }
        }
    }
    (bad, ran)
}

#[test]
fn one_push_certificate_is_valid_and_contains_every_simulated_rest() {
    for part in parts() {
        let cert = one_push(&part, 0.25).expect("builder");
        let r = check_document(&cert).unwrap();
        assert!(r.is_valid(), "{:#?}", r.violations);
        let (bad, ran) = outside(&cert, 200, 20, 7);
        assert!(ran > 2000, "only {ran} samples");
        assert_eq!(
            bad, 0,
            "{bad} of {ran} simulated final orientations outside Θ_1"
        );
    }
}

#[test]
fn two_push_certificate_is_valid_and_contains_every_simulated_rest() {
    let mut built = 0;
    for part in parts() {
        let Some(cert) = two_pushes(&part) else {
            continue;
        };
        built += 1;
        let r = check_document(&cert).unwrap();
        assert!(r.is_valid(), "{:#?}", r.violations);
        let (bad, ran) = outside(&cert, 200, 20, 11);
        assert!(ran > 2000, "only {ran} samples");
        assert_eq!(
            bad, 0,
            "{bad} of {ran} simulated final orientations outside Θ_2"
        );
    }
    assert!(built > 0, "no two-push scenario found for any test part");
}

/// Replace the upper bracket of the last interval by one `by` radians
/// clockwise of its inner end.
pub fn shrink_upper(cert: &Value, by: f64) -> Value {
    let mut c = cert.clone();
    let last = c["intervals"].as_array_mut().unwrap().last_mut().unwrap();
    let a = toleranced_builder::ang(&dir(last["upper"]["cw"].as_str().unwrap())) - by;
    last["upper"]["cw"] = Value::from(toleranced_builder::dtext(&toleranced_builder::dir_at(
        a - 1e-9,
    )));
    last["upper"]["ccw"] = Value::from(toleranced_builder::dtext(&toleranced_builder::dir_at(a)));
    c
}

#[test]
fn a_too_small_final_interval_is_rejected_and_the_simulator_finds_orientations_outside_it() {
    for part in parts() {
        for cert in [one_push(&part, 0.25), two_pushes(&part)]
            .into_iter()
            .flatten()
        {
            let small = shrink_upper(&cert, 0.02);
            let r = check_document(&small).unwrap();
            assert_eq!(r.status(), "invalid", "{:#?}", r.violations);
            assert!(
                r.violations
                    .iter()
                    .any(|v| v.location.contains("step") && !v.location.contains("witness")),
                "soundness must fail, not only tightness: {:#?}",
                r.violations
            );
            let steps = small["steps"].as_array().unwrap();
            let last = small["intervals"].as_array().unwrap().last().unwrap();
            let lo = dir(last["lower"]["cw"].as_str().unwrap());
            let hi = dir(last["upper"]["ccw"].as_str().unwrap());
            if steps.len() == 1 {
                let (bad, ran) = outside(&small, 150, 20, 5);
                assert!(
                    bad > 0,
                    "the simulator found no orientation outside the shrunk interval in {ran} samples"
                );
            } else {
                // Step-local tightness: the last step's upper witness, pushed
                // by the simulator from its start (a direction of Θ_1 + Δ),
                // settles outside the shrunk interval.
                let z = parse_zone(&small["part"]).unwrap();
                let w = steps.last().unwrap()["witnesses"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|w| w["end"] == "upper")
                    .unwrap();
                let poly: Vec<QPoint> = w["polygon"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|p| &pushproof::io::number::read_point(p, "w").unwrap() - &z.origin)
                    .collect();
                let rs = rests(&poly);
                let start = toleranced_builder::ang(&dir(w["start"].as_str().unwrap()));
                let rest =
                    toleranced_oracle::push(&poly, &rs, start).expect("witness start is generic");
                assert!(
                    !on_arc(&lo, &hi, &rest.normal),
                    "the witness rests inside the shrunk interval"
                );
            }
        }
    }
}

/// The real pipeline: Algorithm 2 (`plan::variation`), the certifier
/// (`certify::toleranced`), the trusted checker, then the simulator on the
/// certified `Θ_h`.
#[test]
fn planner_certificates_are_accepted_and_contain_every_simulated_rest() {
    use pushproof::certify::toleranced::certify_toleranced_plan;
    use pushproof::io::toleranced_part::toleranced_part_from_json;
    use pushproof::mech::variation::{PushBoundsF64, ZoneF64};
    use pushproof::plan::variation::{VariationOptions, plan_with_bounds};
    let mut checked = 0;
    for part_v in parts() {
        let part = toleranced_part_from_json(&part_v, "test").unwrap();
        let bounds = PushBoundsF64::new(ZoneF64::new(&part));
        for pushes in [1, 3, 6] {
            let plan = plan_with_bounds(
                &bounds,
                &VariationOptions {
                    pushes,
                    ..Default::default()
                },
            );
            let plan_v = serde_json::json!({
                "part": part.to_json(), "action": "push",
                "angles": plan.angles(), "final_interval": plan.final_interval,
            });
            let cert = match certify_toleranced_plan(&plan_v, "test") {
                Ok(c) => c,
                Err(e) => panic!("certifier failed on a planner plan ({pushes} pushes): {e}"),
            };
            let r = check_document(&cert).unwrap();
            assert!(r.is_valid(), "{pushes} pushes: {:#?}", r.violations);
            let (bad, ran) = outside(&cert, 80, 20, 13);
            assert!(ran > 500, "only {ran} samples");
            assert_eq!(
                bad, 0,
                "{bad} of {ran} simulated final orientations outside the certified Θ_h"
            );
            checked += 1;
        }
    }
    assert!(checked >= 8);
}

/// Generated toleranced parts (the planner branch's generator, thin zones):
/// plan h = 4, certify, check, simulate. A certifier failure is reported
/// with the seed; every accepted certificate must survive the simulator.
#[test]
fn generated_parts_planned_certified_checked_and_simulated() {
    use pushproof::certify::toleranced::certify_toleranced_plan;
    use pushproof::mech::variation::{GenParams, generate_toleranced};
    use pushproof::mech::variation::{PushBoundsF64, ZoneF64};
    use pushproof::plan::variation::{VariationOptions, plan_with_bounds};
    let (mut valid, mut refused) = (0, Vec::new());
    for seed in 0..24u64 {
        let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
            continue;
        };
        let bounds = PushBoundsF64::new(ZoneF64::new(&part));
        let plan = plan_with_bounds(
            &bounds,
            &VariationOptions {
                pushes: 4,
                ..Default::default()
            },
        );
        let plan_v = serde_json::json!({
            "part": part.to_json(), "action": "push",
            "angles": plan.angles(), "final_interval": plan.final_interval,
        });
        let cert = match certify_toleranced_plan(&plan_v, "generated") {
            Ok(c) => c,
            Err(e) => {
                refused.push(format!("seed {seed}: {e}"));
                continue;
            }
        };
        let r = check_document(&cert).unwrap();
        assert!(r.is_valid(), "seed {seed}: {:#?}", r.violations);
        let (bad, ran) = outside(&cert, 40, 15, seed);
        assert_eq!(
            bad, 0,
            "seed {seed}: {bad} of {ran} simulated final orientations outside Θ_h"
        );
        valid += 1;
    }
    eprintln!("{valid} certified; certifier refused: {refused:#?}");
    assert!(
        valid >= 12,
        "only {valid} generated parts certified; refused: {refused:#?}"
    );
}
