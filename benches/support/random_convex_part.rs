//! The random convex parts of `benches/plan_certify_check.rs`, shared with
//! `examples/check_cold.rs` (which counts the instructions of the same
//! checks): `n` integer points `(round(R cos t), round(R sin t))` with
//! `R = 10^6` and deterministic random angles `t`, hull taken. The hull is
//! an integer monotone chain of its own, not the library's, so the parts do
//! not depend on the code being measured.

use pushproof::split_mix::SplitMix64;

/// Radius of the circle the points are rounded from.
pub const RADIUS: f64 = 1e6;

/// Uniform in `[0, 1)`.
fn next_f64(rng: &mut SplitMix64) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

fn cross(o: (i64, i64), a: (i64, i64), b: (i64, i64)) -> i128 {
    let (ax, ay) = ((a.0 - o.0) as i128, (a.1 - o.1) as i128);
    let (bx, by) = ((b.0 - o.0) as i128, (b.1 - o.1) as i128);
    ax * by - ay * bx
}

/// Strictly convex hull (CCW, collinear points dropped), monotone chain.
fn integer_hull(mut pts: Vec<(i64, i64)>) -> Vec<(i64, i64)> {
    pts.sort_unstable();
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut h: Vec<(i64, i64)> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &(i64, i64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], p) <= 0 {
                h.pop();
            }
            h.push(p);
        }
        h.pop();
    }
    h
}

/// Hull of `n` random integer points on the circle of radius [`RADIUS`].
pub fn random_convex(n: usize, seed: u64) -> Vec<(i64, i64)> {
    let mut rng = SplitMix64::new(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ n as u64);
    let pts = (0..n)
        .map(|_| {
            let t = next_f64(&mut rng) * std::f64::consts::TAU;
            (
                (RADIUS * t.cos()).round() as i64,
                (RADIUS * t.sin()).round() as i64,
            )
        })
        .collect();
    integer_hull(pts)
}
