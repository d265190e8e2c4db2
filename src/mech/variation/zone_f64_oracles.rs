//! Test oracles of [`super::ZoneF64::first_hit`]: the tree walk as it was
//! before the shortcuts of `first_hit_within` (every visited piece solved,
//! the piece-end side from `cos` at the lifted end, `f64::ceil`) and the
//! piece-by-piece walk that predates the tree.

use std::f64::consts::TAU;

use super::{FULL_TURN, Func, Piece, ZoneF64, wrap};

impl ZoneF64 {
    /// The tree walk as it was before the shortcuts of
    /// [`Self::first_hit_within`] (every visited piece solved, the piece-end
    /// sign from `cos` at the lifted end): the bit-for-bit test oracle.
    pub(crate) fn first_hit_reference(
        &self,
        f: Func,
        theta: f64,
        level: f64,
        forward: bool,
    ) -> Option<f64> {
        let tab = self.table(f);
        let n = tab.pieces.len();
        if n == 0 {
            return None;
        }
        let probe = if forward {
            theta + 1e-13
        } else {
            theta - 1e-13
        };
        let w = wrap(probe);
        let mut base = probe - w;
        let k = tab.starts.partition_point(|&s| s <= w);
        let p0 = if k == 0 {
            base -= TAU;
            n - 1
        } else {
            k - 1
        };
        let limit = FULL_TURN;
        let tol = 1e-9 * (1.0 + level.abs());
        let mut idx = p0 + 2 * n;
        let top = tab.tree.len() - 1;
        loop {
            let (p, _) = tab.lifted(idx, base);
            let near = if forward { p.lo - theta } else { theta - p.hi };
            if near > limit {
                return None;
            }
            if let Some(s) = p.solve_reference(theta, level, forward, limit) {
                return Some(s);
            }
            let end = if forward { p.hi } else { p.lo };
            if (end - theta).abs() > limit {
                return None;
            }
            let v = p.value(end) - level;
            let next = if v.abs() <= tol {
                if forward {
                    Some(idx + 1)
                } else {
                    idx.checked_sub(1)
                }
            } else {
                let below = v > 0.0;
                let x = if below { level + tol } else { level - tol };
                if forward {
                    tab.leaf_online(tab.first_leaf(idx + 1, top, x, below, None))
                } else if idx == 0 {
                    None
                } else {
                    tab.leaf_online(tab.last_leaf(idx - 1, x, below, None))
                }
            };
            match next {
                Some(j) if j <= top => idx = j,
                _ => return None,
            }
        }
    }

    fn piece_at(&self, f: Func, t: f64, forward: bool) -> Piece {
        // The piece containing t (for forward scans the one starting at or
        // before t; for backward the one ending at or after t).
        let probe = if forward { t + 1e-13 } else { t - 1e-13 };
        let base = probe - wrap(probe);
        match f {
            Func::RInner | Func::ROuter => {
                let c = if f == Func::RInner {
                    &self.inner
                } else {
                    &self.outer
                };
                let i = c.support_vertex(probe);
                let n = c.v.len();
                let (a, b) = (c.normal[(i + n - 1) % n], c.normal[i]);
                let (lo, hi) = lift_range(a, b, wrap(probe));
                Piece {
                    lo: lo + base,
                    hi: hi + base,
                    amp: c.vnorm[i],
                    phase: c.vangle[i],
                    secant: false,
                }
            }
            Func::DeltaOuter => {
                let c = &self.outer;
                let j = c.ray_edge(probe);
                let n = c.v.len();
                let (a, b) = (c.vangle[j], c.vangle[(j + 1) % n]);
                let (lo, hi) = lift_range(a, b, wrap(probe));
                Piece {
                    lo: lo + base,
                    hi: hi + base,
                    amp: c.dist[j],
                    phase: c.normal[j],
                    secant: true,
                }
            }
        }
    }

    /// The pre-tree scan (walks every piece from `θ`; `O(n)` per query),
    /// kept as the test oracle of [`Self::first_hit`].
    pub(crate) fn first_hit_linear(
        &self,
        f: Func,
        theta: f64,
        level: f64,
        forward: bool,
    ) -> Option<f64> {
        let mut t = theta;
        let limit = TAU + 1e-9;
        for _ in 0..(self.inner.v.len() + self.outer.v.len() + 4) {
            let p = self.piece_at(f, t, forward);
            // The same per-piece solver as the tree scan: the oracle checks
            // the walk over pieces, not the closed form.
            if let Some(s) = p.solve(theta, level, forward, limit) {
                return Some(s);
            }
            t = if forward { p.hi } else { p.lo };
            if (t - theta).abs() > limit {
                return None;
            }
        }
        None
    }
}

/// Lift the cyclic range `[a, b]` (ccw from `a` to `b`) so that it contains
/// `t ∈ [0, 2π)`: returns `(lo, hi)` with `lo ≤ t ≤ hi`.
fn lift_range(a: f64, b: f64, t: f64) -> (f64, f64) {
    let mut lo = a;
    let mut hi = b;
    if hi <= lo {
        hi += TAU;
    }
    if t < lo {
        lo -= TAU;
        hi -= TAU;
    }
    if t > hi {
        lo += TAU;
        hi += TAU;
    }
    (lo, hi)
}
