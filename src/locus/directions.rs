//! Exact rational directions that positively span the plane.
//!
//! Direction `j` of `k` is an exact **integer** vector near the angle
//! `2πj/k`: with `f = j/k` (reduced), quadrant `q = ⌊4f⌋` and residual
//! angle `ψ = (4f − q)·π/2 ∈ [0, π/2)`, take `τ = p/2^b ≈ tan(ψ/2) ∈ [0, 1)`
//! (`b =` [`DIRECTION_BITS`], from certified enclosures of π, sin and cos)
//! and the Pythagorean vector `u = (2^{2b} − p², 2p·2^b)`, rotated by `q`
//! quarter turns (exact). Its length `|u| = 2^{2b} + p²` is an integer, so
//! Euclidean support values are `m/|u|` exactly; the functional `⟨u, ·⟩`
//! itself is used unnormalized (integer vectors keep the exact arithmetic
//! cheap). The angle error is below `2^-(b−1)` rad; it does not matter for
//! correctness (any rational directions give a valid outer polygon), only
//! for how evenly the facets are spread. The construction depends only on
//! the reduced fraction `j/k`, so the directions for `k` are among those for
//! every multiple of `k`: the outer polygons for `k = 4, 8, 16, 64` are
//! nested and the inner ones grow.
//!
//! Positive spanning is checked exactly ([`check_positively_spanning`]):
//! sorted by angle, every consecutive pair (cyclically) turns strictly
//! counter-clockwise by less than π. For `k ≥ 3` directions that is
//! equivalent to every gap being `< π`, i.e. to positive spanning.

use crate::exact::{Dir, Rational, Sign, enclosure};

use super::error::LocusError;

/// Most directions [`spanning_directions`] and the locus accept.
pub const MAX_DIRECTIONS: usize = 4096;

/// Bits `b` of the dyadic half-angle tangent of each generated direction
/// (components have at most `2b + 1` bits).
pub const DIRECTION_BITS: u32 = 16;

fn gcd(mut a: usize, mut b: usize) -> usize {
    while b != 0 {
        let r = a % b;
        a = b;
        b = r;
    }
    a
}

/// The exact integer direction near angle `2π·num/den` (`0 ≤ num < den`).
fn direction_near(num: usize, den: usize) -> Option<Dir> {
    let g = gcd(num, den).max(1);
    let (num, den) = ((num / g) as i64, (den / g).max(1) as i64);
    let f4 = Rational::from_frac(4 * num, den)?;
    let q_small: i64 = i64::try_from(f4.floor()).ok()?;
    let r = &f4 - &Rational::from_int(q_small);
    // ψ/2 = r·π/4.
    let pi = enclosure::pi(64).mid();
    let half_psi = &r * &pi * Rational::from_frac(1, 4)?;
    let scale = Rational::pow2(DIRECTION_BITS as i32);
    // p = round(τ·2^b), an integer in [0, 2^b].
    let p = if half_psi.is_zero() {
        Rational::ZERO
    } else {
        let (s, c) = enclosure::sin_cos(&half_psi, 40);
        let t = s.mid() * c.mid().recip()?;
        Rational::from_big(
            (t * &scale + Rational::pow2(-1)).floor(),
            dashu::integer::IBig::ONE,
        )?
    };
    let (mut x, mut y) = (
        scale.square() - p.square(),
        Rational::from_int(2) * &p * &scale,
    );
    for _ in 0..q_small.rem_euclid(4) {
        (x, y) = (-y, x);
    }
    Dir::new(x, y)
}

/// `k` exact integer directions near the angles `2πj/k`,
/// `j = 0 … k−1`, in increasing angle, checked to positively span the plane.
pub fn spanning_directions(k: usize) -> Result<Vec<Dir>, LocusError> {
    if k < 3 {
        return Err(LocusError::TooFewDirections { k });
    }
    if k > MAX_DIRECTIONS {
        return Err(LocusError::TooManyDirections {
            k,
            limit: MAX_DIRECTIONS,
        });
    }
    let dirs: Option<Vec<Dir>> = (0..k).map(|j| direction_near(j, k)).collect();
    let dirs = dirs.ok_or_else(|| LocusError::Internal {
        what: "a direction could not be constructed".into(),
    })?;
    check_positively_spanning(&dirs)?;
    Ok(dirs)
}

/// Check exactly that `dirs` positively span the plane; the error names the
/// first gap (in angular order) that is `≥ π` or zero.
pub fn check_positively_spanning(dirs: &[Dir]) -> Result<(), LocusError> {
    let k = dirs.len();
    if k < 3 {
        return Err(LocusError::TooFewDirections { k });
    }
    if k > MAX_DIRECTIONS {
        return Err(LocusError::TooManyDirections {
            k,
            limit: MAX_DIRECTIONS,
        });
    }
    let mut sorted: Vec<&Dir> = dirs.iter().collect();
    sorted.sort_by(|a, b| a.cmp_angle(b));
    for i in 0..k {
        let (Some(a), Some(b)) = (sorted.get(i), sorted.get((i + 1) % k)) else {
            continue;
        };
        if a.cross_sign(b) != Sign::Positive {
            return Err(LocusError::NotPositivelySpanning {
                after: i,
                next: (i + 1) % k,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pushproof_sqrt(x: &Rational) -> crate::exact::RInterval {
        enclosure::sqrt(x, 8).unwrap()
    }

    #[test]
    fn directions_are_integer_ordered_and_nested() {
        for k in [3usize, 4, 7, 16, 64] {
            let d = spanning_directions(k).unwrap();
            assert_eq!(d.len(), k);
            for (j, u) in d.iter().enumerate() {
                let n2 = u.x().square() + u.y().square();
                let r = pushproof_sqrt(&n2);
                assert_eq!(r.lo, r.hi, "|u| is an integer");
                let want = 2.0 * std::f64::consts::PI * j as f64 / k as f64;
                let got = u.angle_f64();
                assert!((got - want).abs() < 1e-4, "k={k} j={j}: {got} vs {want}");
            }
            for w in d.windows(2) {
                assert_eq!(w[0].cmp_angle(&w[1]), std::cmp::Ordering::Less);
            }
        }
        let d4 = spanning_directions(4).unwrap();
        let d64 = spanning_directions(64).unwrap();
        for (j, u) in d4.iter().enumerate() {
            let v = &d64[16 * j];
            assert!(u.x() == v.x() && u.y() == v.y());
        }
        assert_eq!(d4[1].x(), &Rational::ZERO);
    }

    #[test]
    fn too_few_and_non_spanning_are_typed() {
        assert_eq!(
            spanning_directions(2),
            Err(LocusError::TooFewDirections { k: 2 })
        );
        assert!(matches!(
            spanning_directions(MAX_DIRECTIONS + 1),
            Err(LocusError::TooManyDirections { .. })
        ));
        let half_plane = [
            Dir::from_ints(1, 0).unwrap(),
            Dir::from_ints(0, 1).unwrap(),
            Dir::from_ints(-1, 0).unwrap(),
        ];
        assert!(matches!(
            check_positively_spanning(&half_plane),
            Err(LocusError::NotPositivelySpanning { .. })
        ));
        let ok = [
            Dir::from_ints(1, 0).unwrap(),
            Dir::from_ints(-1, 1).unwrap(),
            Dir::from_ints(-1, -1).unwrap(),
        ];
        assert!(check_positively_spanning(&ok).is_ok());
    }
}
