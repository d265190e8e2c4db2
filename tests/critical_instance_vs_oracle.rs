//! Algorithm 1 (paper §4, Lemma 4.6) against the independent simulator of
//! `tests/support/toleranced_oracle.rs`: on generated toleranced parts, the
//! upper (lower) critical instance pushed at `θ₀` is an exact convex polygon
//! inside the tolerance zone (decided here with the test's own exact cross
//! products), the oracle's rest agrees with the constructor's exact rest, and
//! that rest comes within [`CRITICAL_MARGIN`] of `Φ_U*(θ₀)` (`Φ_L*(θ₀)`),
//! while random instances never get past the bound (soundness side).

#[path = "support/toleranced_oracle.rs"]
mod toleranced_oracle;

use std::f64::consts::TAU;

use proptest::prelude::*;
use pushproof::exact::Rational;
use pushproof::geom::QPoint;
use pushproof::mech::variation::{
    Bound, CriticalInstanceError, CriticalInstances, CriticalOptions, ExactDir, GenParams,
    generate_toleranced,
};
use toleranced_oracle::{Rng, push, random_instance, rests};

/// The stated tightness of a critical instance (radians): its rest is within
/// this of the f64 bound. The spiral that replaces Algorithm 1's arcs loses
/// about `step/2` relative radius per radian of arc (module docs of
/// `mech::variation::critical_instance`); measured gaps are far below.
const CRITICAL_MARGIN: f64 = 2e-2;

/// `true` when `p` is in the closed convex ccw polygon `poly` (own test).
fn in_closed(p: &QPoint, poly: &[QPoint]) -> bool {
    let n = poly.len();
    (0..n).all(|i| {
        let a = &poly[i];
        let b = &poly[(i + 1) % n];
        (b - a).cross(&(p - a)) >= Rational::ZERO
    })
}

fn strictly_convex_ccw(poly: &[QPoint]) -> bool {
    let n = poly.len();
    n >= 3
        && (0..n).all(|i| {
            let a = &poly[i];
            let b = &poly[(i + 1) % n];
            let c = &poly[(i + 2) % n];
            (b - a).cross(&(c - b)) > Rational::ZERO
        })
}

/// Signed rotation of a push at `theta` on polygon `p` resting at angle
/// `rest` (in `[0, 2π)`): positive when it turns counter-clockwise.
fn signed_rotation(p: &[QPoint], theta: f64, rest: f64) -> f64 {
    let (c, s) = (theta.cos(), theta.sin());
    let v = p
        .iter()
        .map(|q| (q.x.to_f64(), q.y.to_f64()))
        .max_by(|a, b| (a.0 * c + a.1 * s).total_cmp(&(b.0 * c + b.1 * s)))
        .unwrap_or((0.0, 0.0));
    let ccw = c * v.1 - s * v.0 < 0.0;
    let d = (rest - theta).rem_euclid(TAU);
    if ccw { d } else { d - TAU }
}

fn check_part(seed: u64, t: f64) -> Result<usize, TestCaseError> {
    let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
        return Ok(0);
    };
    let ci = CriticalInstances::new(&part, CriticalOptions::default());
    let Some(start) = ExactDir::rational_near(t, 40) else {
        return Ok(0);
    };
    let theta = start.angle_f64().rem_euclid(TAU);
    let mut done = 0;
    for bound in [Bound::Upper, Bound::Lower] {
        let c = match ci.instance(bound, &start) {
            Ok(c) => c,
            Err(CriticalInstanceError::Unbounded(..)) => continue,
            Err(e) => return Err(TestCaseError::fail(format!("seed {seed}: {e}"))),
        };
        prop_assert!(
            strictly_convex_ccw(&c.polygon),
            "seed {seed}: not strictly convex"
        );
        for v in &c.polygon {
            prop_assert!(in_closed(v, &part.outer), "seed {seed}: vertex outside P_E");
        }
        for v in &part.inner {
            prop_assert!(in_closed(v, &c.polygon), "seed {seed}: P_I not inside");
        }
        let rs = rests(&c.polygon);
        let Some(r) = push(&c.polygon, &rs, theta) else {
            continue; // the oracle cannot decide a near-equilibrium start
        };
        let same = r
            .normal
            .cross(&QPoint::new(c.rest.x().clone(), c.rest.y().clone()))
            == Rational::ZERO
            && r.normal.x.to_f64() * c.rest.x().to_f64()
                + r.normal.y.to_f64() * c.rest.y().to_f64()
                > 0.0;
        prop_assert!(
            same,
            "seed {seed}: oracle rest differs from the constructor's"
        );
        let rot = signed_rotation(&c.polygon, theta, r.angle);
        let (reach, bnd) = (theta + rot, c.bound - (start.angle_f64() - theta));
        // The bound and the reach are compared on the circle (the gap is
        // small; a whole turn of lifting difference is not a gap).
        let gap = match bound {
            Bound::Upper => bnd - reach,
            Bound::Lower => reach - bnd,
        };
        let gap = gap - (gap / TAU).round() * TAU;
        let bnd = reach
            + if matches!(bound, Bound::Upper) {
                gap
            } else {
                -gap
            };
        prop_assert!(
            gap > -1e-7 && gap <= CRITICAL_MARGIN,
            "seed {seed} θ₀ {theta:.6} {bound:?}: rest {reach:.9} vs bound {bnd:.9} (gap {gap:e})"
        );
        // Soundness side: random instances never pass the bound.
        let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9) | 1);
        for _ in 0..6 {
            let p = random_instance(&part.inner, &part.outer, 6, 0.05, &mut rng);
            let rs = rests(&p);
            let Some(r) = push(&p, &rs, theta) else {
                continue;
            };
            let reach = theta + signed_rotation(&p, theta, r.angle);
            match bound {
                Bound::Upper => prop_assert!(reach <= bnd + 1e-7, "seed {seed}: past Φ_U*"),
                Bound::Lower => prop_assert!(reach >= bnd - 1e-7, "seed {seed}: past Φ_L*"),
            }
        }
        done += 1;
    }
    Ok(done)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn lemma_4_6_critical_instances_attain_the_push_bounds(seed in 0u64..10_000, t in 0.0f64..TAU) {
        check_part(seed, t)?;
    }
}

#[test]
fn lemma_4_6_critical_instances_on_fixed_parts_and_starts() {
    let mut n = 0;
    for seed in 0..4u64 {
        for k in 0..6 {
            n += check_part(seed, TAU * (k as f64 + 0.13) / 6.0).unwrap_or_else(|e| panic!("{e}"));
        }
    }
    assert!(n >= 24, "only {n} critical instances checked");
}
