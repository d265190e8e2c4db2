//! The f64 path of the 3D locus: the same algorithm (sorted vertex
//! projections, binary search on the sign of `F`, then the root of the
//! piece's quartic interpolant by bisection), in `O(n log n)` per direction.
//! Untrusted: the tests compare it with the exact path.

use crate::geom3::fast3::FastPolytope;

use super::error::Locus3dError;

/// A pair of f64 polytopes.
#[derive(Clone, Debug)]
pub struct FastPair3 {
    /// `P_I`.
    pub inner: FastPolytope,
    /// `P_E`.
    pub outer: FastPolytope,
}

/// The f64 locus: per direction `m_j` and the witness centroid.
#[derive(Clone, Debug)]
pub struct FastLocus3 {
    /// `m_j`.
    pub m: Vec<f64>,
    /// Centroid of `P*[m_j]`.
    pub witness_centroids: Vec<[f64; 3]>,
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl FastPair3 {
    /// From vertex lists (hulls by `parry3d-f64`).
    pub fn new(inner: &[[f64; 3]], outer: &[[f64; 3]]) -> Result<FastPair3, Locus3dError> {
        Ok(FastPair3 {
            inner: FastPolytope::from_points(inner, "inner").map_err(Locus3dError::Inner)?,
            outer: FastPolytope::from_points(outer, "outer").map_err(Locus3dError::Outer)?,
        })
    }

    fn f(&self, u: &[f64; 3], x: f64) -> f64 {
        let (vi, mi) = self.inner.clipped(u, x, true);
        let (ve, me) = self.outer.clipped(u, x, false);
        (mi + me) - x * (vi + ve)
    }

    /// `m` in direction `u`.
    pub fn largest_displacement(&self, u: &[f64; 3]) -> Result<f64, Locus3dError> {
        let mut b: Vec<f64> = self
            .inner
            .vertices
            .iter()
            .chain(&self.outer.vertices)
            .map(|v| dot(u, v))
            .collect();
        b.sort_by(f64::total_cmp);
        b.dedup();
        if b.len() < 2 || !b.iter().all(|t| t.is_finite()) {
            return Err(Locus3dError::Internal {
                what: "f64: degenerate direction".into(),
            });
        }
        let (mut lo, mut hi) = (0usize, b.len() - 1);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.f(u, b[mid]) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (a, c) = (b[lo], b[hi]);
        let xs: Vec<f64> = (0..5).map(|i| a + (c - a) * i as f64 / 4.0).collect();
        let ys: Vec<f64> = xs.iter().map(|&x| self.f(u, x)).collect();
        let p = |x: f64| {
            let mut s = 0.0;
            for i in 0..5 {
                let mut l = ys[i];
                for j in 0..5 {
                    if j != i {
                        l *= (x - xs[j]) / (xs[i] - xs[j]);
                    }
                }
                s += l;
            }
            s
        };
        let (mut l, mut h) = (a, c);
        for _ in 0..200 {
            let mid = 0.5 * (l + h);
            if mid <= l || mid >= h {
                break;
            }
            if p(mid) > 0.0 {
                l = mid;
            } else {
                h = mid;
            }
        }
        Ok(0.5 * (l + h))
    }

    /// Centroid of `P*[x]`.
    pub fn centroid_at(&self, u: &[f64; 3], x: f64) -> [f64; 3] {
        let mut c = [0.0; 3];
        let mut vol = 0.0;
        for (k, e) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
            .iter()
            .enumerate()
        {
            // Moment along each axis of the split by u: clip along u, moment
            // along e via the same tetra sums with functional e.
            let (vi, mi) = self.inner.clipped_along(u, x, true, e);
            let (ve, me) = self.outer.clipped_along(u, x, false, e);
            c[k] = mi + me;
            vol = vi + ve;
        }
        [c[0] / vol, c[1] / vol, c[2] / vol]
    }
}

/// The f64 locus for explicit directions.
pub fn com_locus_3d_f64(pair: &FastPair3, dirs: &[[f64; 3]]) -> Result<FastLocus3, Locus3dError> {
    let mut m = Vec::with_capacity(dirs.len());
    let mut witness_centroids = Vec::with_capacity(dirs.len());
    for u in dirs {
        let mj = pair.largest_displacement(u)?;
        witness_centroids.push(pair.centroid_at(u, mj));
        m.push(mj);
    }
    Ok(FastLocus3 {
        m,
        witness_centroids,
    })
}
