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

/// SplitMix64, as in the bench.
struct SplitMix(u64);

impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn cross(o: (i64, i64), a: (i64, i64), b: (i64, i64)) -> i128 {
    let (ax, ay) = ((a.0 - o.0) as i128, (a.1 - o.1) as i128);
    let (bx, by) = ((b.0 - o.0) as i128, (b.1 - o.1) as i128);
    ax * by - ay * bx
}

fn integer_hull(mut pts: Vec<(i64, i64)>) -> Vec<(i64, i64)> {
    pts.sort_unstable();
    pts.dedup();
    let mut lower: Vec<(i64, i64)> = Vec::new();
    for &p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<(i64, i64)> = Vec::new();
    for &p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

fn random_convex(n: usize, seed: u64) -> Vec<(i64, i64)> {
    let mut rng = SplitMix(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ n as u64);
    let pts = (0..n)
        .map(|_| {
            let t = rng.next_f64() * std::f64::consts::TAU;
            (
                (1e6 * t.cos()).round() as i64,
                (1e6 * t.sin()).round() as i64,
            )
        })
        .collect();
    integer_hull(pts)
}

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
