//! A cold `check` of a perfect-part certificate, for instruction counts:
//! the same random convex parts as `benches/plan_certify_check.rs`
//! (`n` integer points on a circle of radius 10^6, hull taken), planned and
//! certified, then certified again inside [`cold_certify`] and checked
//! inside [`cold_check`], each with an empty rotation-enclosure memo (as a
//! separate `pushproof certify` / `pushproof check` process would).
//!
//! ```text
//! cargo build --release --example check_cold
//! valgrind --tool=callgrind --toggle-collect='*cold_check*' \
//!     target/release/examples/check_cold 512 push
//! ```
//!
//! (`--toggle-collect='*cold_certify*'` for the certify.)

use std::hint::black_box;

use pushproof::certify::certify;
use pushproof::check::landing::clear_enclosure_memo;
use pushproof::check::{CheckReport, check_certificate};
use pushproof::geom::{Part, QPoint, QRegion};
use pushproof::io::certificate_file::Certificate;
use pushproof::io::part_to_json;
use pushproof::mech::Action;
use pushproof::plan::{PlanOptions, Planner, plan};

#[path = "../benches/support/random_convex_part.rs"]
mod random_convex_part;
use random_convex_part::random_convex;

/// One certify with an empty enclosure memo (its closing self-check included).
#[inline(never)]
fn cold_certify(part: &Part, action: Action, angles: &[f64], finals: &[f64]) -> Certificate {
    clear_enclosure_memo();
    certify(
        black_box(part),
        part_to_json(part),
        action,
        angles,
        Some(finals),
    )
    .expect("certified before")
    .certificate
}

/// The measured call: one check with an empty enclosure memo.
#[inline(never)]
fn cold_check(cert: &Certificate) -> CheckReport {
    clear_enclosure_memo();
    check_certificate(black_box(cert)).expect("usable")
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(512);
    let action = match args.get(2).map(String::as_str) {
        Some("squeeze") => Action::Squeeze,
        Some("push-squeeze") => Action::PushSqueeze,
        _ => Action::Push,
    };
    for seed in 0..8u64 {
        let outline: Vec<QPoint> = random_convex(n, seed)
            .iter()
            .map(|&(x, y)| QPoint::from_ints(x, y))
            .collect();
        let Ok(part) = Part::new(QRegion::simple(outline), None, None, None) else {
            continue;
        };
        let Ok(pl) = plan(&part, action, Planner::Goldberg, &PlanOptions::default()) else {
            continue;
        };
        let Ok(c) = certify(
            &part,
            part_to_json(&part),
            action,
            &pl.angles,
            Some(&pl.final_orientations),
        ) else {
            continue;
        };
        let again = cold_certify(&part, action, &pl.angles, &pl.final_orientations);
        assert_eq!(again, c.certificate);
        let rep = cold_check(&c.certificate);
        assert!(rep.is_valid());
        println!(
            "n={n} seed={seed} {action:?}: hull {} plan length {} valid",
            part.hull.len(),
            pl.angles.len()
        );
        return;
    }
    println!("n={n} {action:?}: no seed certified");
}
