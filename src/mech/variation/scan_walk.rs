//! One horizontal-visibility scan of §3.2 as a resumable walk: the state
//! ([`ScanCtx`]) and the walk over the pieces ([`PieceTable::walk`]) that
//! [`ZoneF64::first_hit_within`] runs, stopped where it would ask the
//! level tree for the next piece that may reach the level
//! ([`Walk::Tree`]). The online route answers that query with the
//! [`super::level_search::LevelTree`] and walks on; the batched route
//! (`scan_batch.rs`) collects the queries of many scans and answers them
//! together with a [`super::level_batch::LevelBatch`] (the same answers),
//! walking on from each answer inside the batch's probe. Both run this same
//! code on the same pieces, so their results are the same bits.

use std::f64::consts::TAU;

use super::level_batch::LevelQuery;
use super::piece_table::{LeafSearch, PieceTable};
use super::zone_f64::{FULL_TURN, Func, ZoneF64, wrap};

/// What a scan needs to go on from any leaf (its start, level, direction,
/// reach and the lift of its leaves).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ScanCtx {
    pub(crate) theta: f64,
    pub(crate) level: f64,
    pub(crate) forward: bool,
    pub(crate) limit: f64,
    /// The lift of leaf `2n` (the turn of the start piece).
    pub(crate) base: f64,
    /// The side tolerance `10⁻⁹(1 + |level|)`.
    pub(crate) tol: f64,
}

/// Where a walk stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Walk {
    /// The scan's answer.
    Done(Option<f64>),
    /// The next piece is the tree's answer to this query (the walk goes on
    /// from that leaf; no answer: the scan's answer is `None`).
    Tree(LevelQuery),
}

impl ZoneF64 {
    /// Start the scan of [`Self::first_hit_within`] (same arguments): its
    /// state and the walk from its start piece.
    #[inline]
    pub(crate) fn scan_begin(
        &self,
        f: Func,
        theta: f64,
        level: f64,
        forward: bool,
        limit: f64,
        start: Option<usize>,
    ) -> (ScanCtx, Walk) {
        #[cfg(test)]
        super::piece_table::work::add(super::piece_table::work::SCANS, 1);
        let tab = self.table(f);
        let n = tab.pieces.len();
        let probe = if forward {
            theta + 1e-13
        } else {
            theta - 1e-13
        };
        let w = wrap(probe);
        let mut ctx = ScanCtx {
            theta,
            level,
            forward,
            limit,
            base: probe - w,
            tol: 1e-9 * (1.0 + level.abs()),
        };
        if n == 0 {
            return (ctx, Walk::Done(None));
        }
        let k = match start {
            Some(k) => k,
            None => tab.starts.partition_point(|&s| s <= w),
        };
        let p0 = if k == 0 {
            ctx.base -= TAU;
            n - 1
        } else {
            k - 1
        };
        let walk = tab.walk(&ctx, p0 + 2 * n);
        (ctx, walk)
    }
}

impl PieceTable {
    /// The walk of a scan from leaf `idx` (see [`ZoneF64::first_hit_within`]
    /// for why its shortcuts never change the answer): solve the piece if
    /// its range holds the level, else read the side of `f − level` at the
    /// piece end and step to the next piece (a near tie) or search the
    /// next piece that may reach the level — [`Self::first_leaf`] /
    /// [`Self::last_leaf`]'s linear window here, the rest as
    /// [`Walk::Tree`].
    #[inline]
    pub(super) fn walk(&self, c: &ScanCtx, mut idx: usize) -> Walk {
        let top = 4 * self.pieces.len() - 1;
        let (theta, level, limit) = (c.theta, c.level, c.limit);
        loop {
            #[cfg(test)]
            super::piece_table::work::add(super::piece_table::work::PIECES, 1);
            let (p, pk) = self.lifted(idx, c.base);
            let near = if c.forward {
                p.lo - theta
            } else {
                theta - p.hi
            };
            if near > limit {
                return Walk::Done(None);
            }
            if self.mins[pk] <= level
                && level <= self.maxs[pk]
                && let Some(s) = p.solve(theta, level, c.forward, limit)
            {
                return Walk::Done(Some(s));
            }
            let end = if c.forward { p.hi } else { p.lo };
            if (end - theta).abs() > limit {
                return Walk::Done(None);
            }
            let v = if c.forward {
                self.end_hi[pk]
            } else {
                self.end_lo[pk]
            } - level;
            let next = if v.abs() <= c.tol {
                if c.forward {
                    Some(idx + 1)
                } else {
                    idx.checked_sub(1)
                }
            } else {
                let below = v > 0.0;
                let x = if below { level + c.tol } else { level - c.tol };
                let stop = (limit < FULL_TURN).then_some((c.base, theta, limit));
                let s = if c.forward {
                    self.first_leaf(idx + 1, top, x, below, stop)
                } else if idx == 0 {
                    LeafSearch::Miss
                } else {
                    self.last_leaf(idx - 1, x, below, stop)
                };
                match s {
                    LeafSearch::Hit(j) => Some(j),
                    LeafSearch::Miss => None,
                    LeafSearch::Tree(q) => return Walk::Tree(q),
                }
            };
            match next {
                Some(j) if j <= top => idx = j,
                _ => return Walk::Done(None),
            }
        }
    }

    /// Finish a scan stopped at `walk` online: the tree answers each
    /// [`Walk::Tree`] query and the walk goes on from its leaf.
    #[inline]
    pub(super) fn finish_online(&self, c: &ScanCtx, mut walk: Walk) -> Option<f64> {
        let top = 4 * self.pieces.len() - 1;
        loop {
            match walk {
                Walk::Done(r) => return r,
                Walk::Tree(q) => match self.tree_answer(&q) {
                    Some(j) if j <= top => walk = self.walk(c, j),
                    _ => return None,
                },
            }
        }
    }
}
