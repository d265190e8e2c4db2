//! Direction sets positively spanning ℝ³ (paper §3.2: "k different directions
//! that positively span the d-dimensional space").
//!
//! A finite set positively spans ℝ³ iff the origin lies in the interior of its
//! convex hull; [`check_positively_spanning3`] decides that exactly. The
//! standard sets are centrally symmetric lattice directions: the 6 axis
//! directions; plus the 8 cube diagonals (14); all of `{−1, 0, 1}³ ∖ 0` (26);
//! the primitive vectors of `{−2, …, 2}³` (98).

use crate::exact::Sign;
use crate::geom3::{ConvexPolytope, QPoint3};

use super::error::Locus3dError;

/// The sizes of the standard direction sets.
pub const STANDARD_COUNTS: &[usize] = &[6, 14, 26, 98];

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a.abs() } else { gcd(b, a % b) }
}

/// The standard set with `k` directions (`k` ∈ [`STANDARD_COUNTS`]).
pub fn standard_directions(k: usize) -> Result<Vec<QPoint3>, Locus3dError> {
    let r = match k {
        6 | 14 | 26 => 1,
        98 => 2,
        _ => {
            return Err(Locus3dError::UnsupportedDirectionCount {
                k,
                allowed: STANDARD_COUNTS,
            });
        }
    };
    let mut out = Vec::new();
    for x in -r..=r {
        for y in -r..=r {
            for z in -r..=r {
                let zeros = [x, y, z].iter().filter(|c| **c == 0).count();
                if zeros == 3 || gcd(gcd(x, y), z) != 1 {
                    continue;
                }
                let keep = match k {
                    6 => zeros == 2,
                    14 => zeros == 2 || zeros == 0,
                    _ => true,
                };
                if keep {
                    out.push(QPoint3::from_ints(x, y, z));
                }
            }
        }
    }
    // Axis directions first (the outer box is clipped by them first).
    out.sort_by_key(|p| {
        let c = p.to_f64();
        (c.iter().filter(|v| **v != 0.0).count(), c.map(|v| v as i64))
    });
    Ok(out)
}

/// The largest standard count `≤ k` (at least 6).
pub fn standard_count_at_most(k: usize) -> usize {
    STANDARD_COUNTS
        .iter()
        .copied()
        .filter(|&c| c <= k)
        .max()
        .unwrap_or(6)
}

/// Exact test that `dirs` positively span ℝ³: their hull is a polytope with
/// the origin strictly inside every face.
pub fn check_positively_spanning3(dirs: &[QPoint3]) -> Result<(), Locus3dError> {
    let hull = ConvexPolytope::from_points(dirs, "directions").map_err(|e| {
        Locus3dError::NotPositivelySpanning {
            reason: e.to_string(),
        }
    })?;
    let o = QPoint3::zero();
    match hull
        .faces()
        .iter()
        .position(|f| (&f.offset - &f.normal.dot(&o)).sign() != Sign::Positive)
    {
        None => Ok(()),
        Some(f) => Err(Locus3dError::NotPositivelySpanning {
            reason: format!("the origin is not inside face {f} of the directions' hull"),
        }),
    }
}
