//! The toleranced bench part of issue 5 (`benches/orient_variation.rs`,
//! `benches/orient_f64_fast.rs`), shared with the f64 oracle tests of
//! `src/mech/variation/f64_oracle_tests.rs` (included there with
//! `#[path]`, so this file uses `std` only).
//!
//! A near-regular polygon pair with `n` vertices in total: `P_I` has `n/2`
//! vertices on the unit circle, `P_E` the same scaled up and rotated by half
//! a step, both with a 3-lobed radial bump (`1 + 0.02 cos 3a`) so the radius
//! functions are not all alike, shifted by `+0.05` in x and rounded to
//! `2^-24`. The part's origin is `(0.3, 0)`, `0.25` off the centre, so that
//! `δ_E < r_I` near `±π/2` (Lemma 3.1): the part has unstable intervals and
//! Algorithm 2 really pushes.

use std::f64::consts::{PI, TAU};

/// The rings as dyadic coordinates (multiples of `2^-24`) in the frame of
/// the drawing, before moving the origin `(0.3, 0)` to `(0, 0)`: exact as
/// rationals (`Rational::from_f64`).
#[allow(dead_code)]
pub fn orient_ring_coords(n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let k = n / 2;
    let q = |x: f64| (x * 16_777_216.0).round() / 16_777_216.0;
    let ring = |scale: f64, phase: f64| -> Vec<[f64; 2]> {
        (0..k)
            .map(|i| {
                let a = TAU * (i as f64 + phase) / k as f64;
                let r = scale * (1.0 + 0.02 * (3.0 * a).cos());
                [q(r * a.cos() + 0.05), q(r * a.sin())]
            })
            .collect()
    };
    let out = (1.004 + 0.1 / k as f64) / (PI / k as f64).cos();
    (ring(1.0, 0.0), ring(out, 0.5))
}

/// The rings about the part's origin (`x − 0.3`, in f64): the input of
/// `ZoneF64::from_rings`.
#[allow(dead_code)]
pub fn orient_rings(n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let (i, o) = orient_ring_coords(n);
    let shift = |r: Vec<[f64; 2]>| r.into_iter().map(|p| [p[0] - 0.3, p[1]]).collect();
    (shift(i), shift(o))
}
