//! The search structure behind every horizontal-visibility query of §3.2
//! ("the first angle after `θ` where the graph of `f` reaches the level
//! `ℓ`"): a segment tree over the pieces of a piecewise bounding function
//! (`r_I`, `r_E` or `δ_E`, one piece per vertex or edge), repeated over four
//! turns so that a query from any piece sees one full turn in either
//! direction, holding a lower bound of each piece's minimum and an upper
//! bound of its maximum.
//!
//! A query starts where the sign of `f − ℓ` is known: if `f > ℓ` there, the
//! first root lies in the first later piece whose minimum is `≤ ℓ` (by
//! continuity every piece in between stays above `ℓ`); if `f < ℓ`, in the
//! first piece whose maximum is `≥ ℓ`. [`LevelTree::first`] /
//! [`LevelTree::last`] find that piece by a finger search in `O(log d)` for
//! a piece `d` leaves away (`O(log n)` at worst), so a single visibility
//! scan costs `O(log d)` instead of a walk over `d` pieces.
//!
//! **Who asks the tree.** Single evaluations (`ZoneF64::first_hit`,
//! `kind_at`, `visibility`, `PushBoundsF64::upper` / `lower` on R-/L-type
//! intervals): `O(log n)` each, online. The f64 classification and the
//! construction of `Φ_L*`, `Φ_U*` ask it only within a node budget (they
//! were `O(n + Σ log dᵢ)` with it): their scans come in batches that spend
//! at most [`super::piece_table::TREE_NODES_PER_PIECE`] tree nodes per
//! piece and answer the rest offline, with the same leaves, by
//! [`super::level_batch::LevelBatch`] in `O(n + q)` (word-RAM), so they are
//! `O(n)`; tables of at most [`super::piece_table::BATCH_MIN_PIECES`]
//! pieces always ask this tree (a bounded size: `O(1)` per query).
//!
//! The stored bounds only need to be *conservative* (never above the true
//! minimum, never below the true maximum): a piece that is reported but
//! holds no root costs one more query, a piece that is skipped provably holds
//! none. The exact path stores rigorous f64 enclosures of exact rationals;
//! the f64 path widens by its tolerance.

/// Min/max segment tree over `4n` leaves (piece `i mod n`).
#[derive(Clone, Debug)]
pub(crate) struct LevelTree {
    /// Pieces per turn.
    n: usize,
    /// Leaves in the tree (a power of two ≥ 4n).
    size: usize,
    /// Lower bounds of the minima (node-wise minimum).
    min: Vec<f64>,
    /// Upper bounds of the maxima (node-wise maximum).
    max: Vec<f64>,
}

impl LevelTree {
    /// From per-piece bounds (`mins[i] ≤ min f` and `maxs[i] ≥ max f` on piece `i`).
    pub(crate) fn new(mins: &[f64], maxs: &[f64]) -> LevelTree {
        let n = mins.len().min(maxs.len());
        let size = (4 * n).max(1).next_power_of_two();
        let mut min = vec![f64::INFINITY; 2 * size];
        let mut max = vec![f64::NEG_INFINITY; 2 * size];
        for t in 0..4 {
            let at = size + t * n;
            min[at..at + n].copy_from_slice(&mins[..n]);
            max[at..at + n].copy_from_slice(&maxs[..n]);
        }
        // Plain comparisons (the bounds are never NaN; any pick between
        // equal values is the same bound).
        for v in (1..size).rev() {
            let (a, b) = (min[2 * v], min[2 * v + 1]);
            min[v] = if b < a { b } else { a };
            let (a, b) = (max[2 * v], max[2 * v + 1]);
            max[v] = if b > a { b } else { a };
        }
        LevelTree { n, size, min, max }
    }

    /// Number of leaves that are real pieces (`4n`).
    pub(crate) fn len(&self) -> usize {
        4 * self.n
    }

    /// Most nodes one [`Self::first`] / [`Self::last`] tests: the start
    /// leaf, at most `log₂ size + 1` siblings on the way up (each after a
    /// climb of at least one level but the first) and `log₂ size` on the
    /// way down.
    pub(crate) fn max_nodes(&self) -> usize {
        2 * self.size.trailing_zeros() as usize + 2
    }

    fn sat(&self, v: usize, x: f64, below: bool) -> bool {
        #[cfg(test)]
        super::piece_table::work::add(super::piece_table::work::TREE_NODES, 1);
        if below {
            self.min[v] <= x
        } else {
            self.max[v] >= x
        }
    }

    /// The first leaf in `[a, b]` whose minimum may be `≤ x` (`below`) or
    /// whose maximum may be `≥ x` (`!below`).
    ///
    /// Bottom-up finger search from leaf `a`: climb while the current node
    /// is a right child, step to the right sibling, stop at the first
    /// sibling whose bound admits `x`, then descend to its leftmost
    /// admitting leaf. `O(log d)` for a hit `d` leaves away (the
    /// classification's hits are mostly near), `O(log n)` at worst.
    pub(crate) fn first(&self, a: usize, b: usize, x: f64, below: bool) -> Option<usize> {
        if a > b || a >= self.len() {
            return None;
        }
        let b = b.min(self.len() - 1);
        let mut v = self.size + a;
        if !self.sat(v, x, below) {
            loop {
                while v > 1 && v & 1 == 1 {
                    v >>= 1;
                }
                if v <= 1 {
                    return None;
                }
                v += 1;
                if self.sat(v, x, below) {
                    break;
                }
            }
            while v < self.size {
                v *= 2;
                if !self.sat(v, x, below) {
                    v += 1;
                }
            }
        }
        let leaf = v - self.size;
        (leaf <= b).then_some(leaf)
    }

    /// The last leaf in `[a, b]` with the same property (the mirror finger
    /// search from leaf `b`).
    pub(crate) fn last(&self, a: usize, b: usize, x: f64, below: bool) -> Option<usize> {
        if a > b || a >= self.len() {
            return None;
        }
        let b = b.min(self.len() - 1);
        let mut v = self.size + b;
        if !self.sat(v, x, below) {
            loop {
                while v > 1 && v & 1 == 0 {
                    v >>= 1;
                }
                if v <= 1 {
                    return None;
                }
                v -= 1;
                if self.sat(v, x, below) {
                    break;
                }
            }
            while v < self.size {
                v = 2 * v + 1;
                if !self.sat(v, x, below) {
                    v -= 1;
                }
            }
        }
        let leaf = v - self.size;
        (leaf >= a).then_some(leaf)
    }

    /// The top-down range search the finger search replaced (test oracle).
    #[cfg(test)]
    fn first_top_down(&self, a: usize, b: usize, x: f64, below: bool) -> Option<usize> {
        if a > b || a >= self.len() {
            return None;
        }
        let b = b.min(self.len() - 1);
        self.first_in(1, 0, self.size - 1, a, b, x, below)
    }

    /// The top-down mirror (test oracle).
    #[cfg(test)]
    fn last_top_down(&self, a: usize, b: usize, x: f64, below: bool) -> Option<usize> {
        if a > b || a >= self.len() {
            return None;
        }
        let b = b.min(self.len() - 1);
        self.last_in(1, 0, self.size - 1, a, b, x, below)
    }

    #[cfg(test)]
    #[allow(clippy::too_many_arguments)]
    fn first_in(
        &self,
        v: usize,
        lo: usize,
        hi: usize,
        a: usize,
        b: usize,
        x: f64,
        below: bool,
    ) -> Option<usize> {
        if hi < a || lo > b || !self.sat(v, x, below) {
            return None;
        }
        if lo == hi {
            return Some(lo);
        }
        let mid = (lo + hi) / 2;
        self.first_in(2 * v, lo, mid, a, b, x, below)
            .or_else(|| self.first_in(2 * v + 1, mid + 1, hi, a, b, x, below))
    }

    #[cfg(test)]
    #[allow(clippy::too_many_arguments)]
    fn last_in(
        &self,
        v: usize,
        lo: usize,
        hi: usize,
        a: usize,
        b: usize,
        x: f64,
        below: bool,
    ) -> Option<usize> {
        if hi < a || lo > b || !self.sat(v, x, below) {
            return None;
        }
        if lo == hi {
            return Some(lo);
        }
        let mid = (lo + hi) / 2;
        self.last_in(2 * v + 1, mid + 1, hi, a, b, x, below)
            .or_else(|| self.last_in(2 * v, lo, mid, a, b, x, below))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn level_tree_first_and_last_match_a_linear_scan(
            vals in proptest::collection::vec((0.0f64..10.0, 0.0f64..10.0), 1..40),
            a in 0usize..170, len in 0usize..170, x in 0.0f64..10.0, below: bool,
        ) {
            let mins: Vec<f64> = vals.iter().map(|v| v.0.min(v.1)).collect();
            let maxs: Vec<f64> = vals.iter().map(|v| v.0.max(v.1)).collect();
            let t = LevelTree::new(&mins, &maxs);
            let n = mins.len();
            let b = a + len;
            let ok = |i: usize| if below { mins[i % n] <= x } else { maxs[i % n] >= x };
            let top = b.min(4 * n - 1);
            let lin_first = (a..=top).find(|&i| ok(i));
            let lin_last = (a..=top).rev().find(|&i| ok(i));
            prop_assert_eq!(t.first(a, b, x, below), lin_first);
            prop_assert_eq!(t.last(a, b, x, below), lin_last);
            prop_assert_eq!(t.first_top_down(a, b, x, below), lin_first);
            prop_assert_eq!(t.last_top_down(a, b, x, below), lin_last);
        }
    }
}
