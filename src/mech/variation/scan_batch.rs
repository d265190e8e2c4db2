//! Many horizontal-visibility scans of one bounding function answered
//! together: each scan walks its near pieces as [`ZoneF64::first_hit_within`]
//! does; the scans that need the level tree's next piece are collected and
//! answered by one [`LevelBatch::run_resumable`] (the same leaves as the
//! tree, `batch_answers_are_the_level_trees`), whose probe walks on from
//! the reported leaf — so every scan returns exactly the online answer,
//! bit for bit (`batched_route_is_the_online_route_bit_for_bit`).
//!
//! **Cost.** A batch of `q` scans over a table of `n` pieces costs the
//! walks (the same pieces and leaf windows as online, `O(1)` per scan on
//! the classification's inputs, see `f64_work_tests.rs`) plus one run of
//! the batch per *round*, `O(n + q)` (radix sorts, `≤ 8n` deletions,
//! [`super::next_alive::NextAlive`]'s linear bound): a walk resumed inside
//! the probe that needs the next piece *at the same level and side* goes on
//! in the same sweep ([`Resume::From`]); one that changed side without a
//! root (a crossing the in-piece solve rejected: within [`ANGLE_EPS`] of
//! the start, or a rounding tie) needs the other sweep and waits for the
//! next round. Measured: one round per batch on every tested part
//! (`BATCH_RUNS`); each extra round is again `O(n + q)`.
//!
//! **Tree first, within a budget.** The far scans first ask the level tree,
//! as long as the batch's tree nodes (each query counted at its bound
//! `2 log₂ 4n + 2`) stay within [`TREE_NODES_PER_PIECE`] per piece; the
//! scans left when the budget is spent are answered offline as above. So a
//! batch costs `O(n)` in the tree plus `O(n + q)` offline, `O(n)` in all,
//! and on every measured part the whole batch fits the budget — the tree's
//! finger searches have the smaller constant (the offline route, forced,
//! costs ~37 % more instructions at n = 1 024 … 16 384), so the budget
//! keeps the faster route in practice and the offline one as the bound.
//! Because both give the same leaves, the split point changes no answer
//! (`any_tree_budget_gives_the_online_route`).
//!
//! Tables of at most [`super::piece_table::BATCH_MIN_PIECES`] pieces have no
//! batch: their scans ask the tree, `O(log n) = O(1)` for that bounded `n`.
//!
//! [`TREE_NODES_PER_PIECE`]: super::piece_table::TREE_NODES_PER_PIECE
//!
//! [`ANGLE_EPS`]: super::zone_f64::ANGLE_EPS

use super::level_batch::{BatchWork, LevelQuery, Resume};
use super::scan_walk::{ScanCtx, Walk};
use super::zone_f64::{Func, ZoneF64};

/// A batch of scans of one function of one zone (push them, then
/// [`Self::finish`]).
pub(crate) struct ScanBatch<'z> {
    zone: &'z ZoneF64,
    f: Func,
    ctxs: Vec<ScanCtx>,
    results: Vec<Option<f64>>,
    /// Scans waiting for a leaf: (scan, query).
    pending: Vec<(usize, LevelQuery)>,
}

/// What a probe found: the scan's answer, or a query for the next round.
enum Step {
    Done(Option<f64>),
    Again(LevelQuery),
}

impl<'z> ScanBatch<'z> {
    /// An empty batch of scans of `f` (room for `capacity`).
    pub(crate) fn new(zone: &'z ZoneF64, f: Func, capacity: usize) -> ScanBatch<'z> {
        ScanBatch {
            zone,
            f,
            ctxs: Vec::with_capacity(capacity),
            results: Vec::with_capacity(capacity),
            pending: Vec::new(),
        }
    }

    /// Add the scan `first_hit_within(f, θ, level, forward, limit, start)`
    /// (its near walk runs now); returns its index in [`Self::finish`]'s
    /// result.
    pub(crate) fn push(
        &mut self,
        theta: f64,
        level: f64,
        forward: bool,
        limit: f64,
        start: Option<usize>,
    ) -> usize {
        let (ctx, walk) = self
            .zone
            .scan_begin(self.f, theta, level, forward, limit, start);
        let id = self.ctxs.len();
        self.ctxs.push(ctx);
        match walk {
            Walk::Done(r) => self.results.push(r),
            Walk::Tree(q) => {
                self.results.push(None);
                self.pending.push((id, q));
            }
        }
        id
    }

    /// Every scan's answer, in push order: the same values as
    /// [`ZoneF64::first_hit_within`] one by one.
    pub(crate) fn finish(mut self) -> Vec<Option<f64>> {
        let tab = self.zone.table(self.f);
        // Whether the table may answer offline (the batch itself is only
        // built when some scan is left over for it).
        let offline_ok = tab.has_batch();
        // The tree first, within the table's node budget (counted by the
        // per-query bound); what is left when it runs out goes offline.
        // The tree and the batch give the same leaves, so the split point
        // changes no answer (`any_tree_budget_gives_the_online_route`).
        let per_query = tab.tree_query_nodes();
        let top = 4 * tab.pieces.len() - 1;
        let mut spent = 0usize;
        let mut offline = Vec::new();
        for (id, q0) in std::mem::take(&mut self.pending) {
            let mut q = q0;
            loop {
                if offline_ok && spent + per_query > tab.tree_budget {
                    offline.push((id, q));
                    break;
                }
                spent += per_query;
                match tab.tree_answer(&q) {
                    Some(j) if j <= top => match tab.walk(&self.ctxs[id], j) {
                        Walk::Done(r) => {
                            self.results[id] = r;
                            break;
                        }
                        Walk::Tree(q2) => q = q2,
                    },
                    _ => {
                        self.results[id] = None;
                        break;
                    }
                }
            }
        }
        if offline.is_empty() {
            return self.results;
        }
        let Some(batch) = tab.batch() else {
            return self.results;
        };
        self.pending = offline;
        while !self.pending.is_empty() {
            let queries: Vec<LevelQuery> = self.pending.iter().map(|p| p.1).collect();
            let (pending, ctxs) = (&self.pending, &self.ctxs);
            let mut work = BatchWork::default();
            let out = batch.run_resumable(
                &queries,
                |qi, leaf| {
                    let (id, q) = pending[qi];
                    if leaf > top {
                        return Resume::Found(Step::Done(None));
                    }
                    match tab.walk(&ctxs[id], leaf) {
                        Walk::Done(r) => Resume::Found(Step::Done(r)),
                        // The same level and side, the same end of the
                        // range: the next admitted leaf from `a` (`b`).
                        Walk::Tree(q2)
                            if q2.x.to_bits() == q.x.to_bits()
                                && q2.below == q.below
                                && q2.forward == q.forward
                                && (if q.forward { q2.b == q.b } else { q2.a == q.a }) =>
                        {
                            Resume::From(if q.forward { q2.a } else { q2.b })
                        }
                        Walk::Tree(q2) => Resume::Found(Step::Again(q2)),
                    }
                },
                &mut work,
            );
            count(&work);
            let mut next = Vec::new();
            for (qi, o) in out.into_iter().enumerate() {
                let id = self.pending[qi].0;
                match o {
                    None | Some(Step::Done(None)) => self.results[id] = None,
                    Some(Step::Done(r)) => self.results[id] = r,
                    Some(Step::Again(q2)) => next.push((id, q2)),
                }
            }
            self.pending = next;
        }
        self.results
    }
}

/// Add a run's work to the test counters.
#[cfg_attr(not(test), allow(unused_variables))]
fn count(w: &BatchWork) {
    #[cfg(test)]
    {
        use super::piece_table::work;
        work::add(work::BATCH_DELETIONS, w.deletions);
        work::add(work::BATCH_LOOKUPS, w.lookups);
        work::add(work::BATCH_HOPS, w.hops);
        work::add(work::BATCH_RUNS, 1);
    }
}
