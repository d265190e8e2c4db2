//! Offline level searches: a whole batch of the queries
//! [`super::level_search::LevelTree`] answers one by one — "the first (or
//! last) leaf in `[a, b]` whose minimum may be `≤ x` / whose maximum may be
//! `≥ x`" — answered together in `O(n + q + s)` for `n` pieces, `q` queries
//! and `s` skipped leaves (word-RAM), instead of `O(log d)` per query.
//!
//! Same leaves as the tree (`4n`, leaf `l` is piece `l mod n`: a query from
//! any piece sees a full turn either way) and **the same answers**: both
//! return the unique first / last satisfying leaf of the range, so a caller
//! may swap one for the other without any change in its results
//! (`batch_answers_are_the_level_trees`).
//!
//! **Algorithm.** For the `max ≥ x` queries, sort the pieces by their
//! maximum and the queries by `x`, both ascending (radix sorts,
//! [`super::sort_f64::order_total`]); sweep the queries in that order,
//! first deleting from a [`NextAlive`] over the leaves every piece whose
//! maximum is `< x` (a piece is deleted once: its four leaves), then asking
//! the structure for the first alive leaf `≥ a` (or last `≤ b`): exactly
//! the first leaf the tree's predicate admits. The `min ≤ x` queries are
//! the mirror (descending, delete `min > x`). Deletions are monotone in the
//! level, so one structure serves every query of a sweep: `4n` deletions
//! and `q` queries, `O(n + q)` by [`NextAlive`]'s bound.
//!
//! **Probes.** A reported leaf may hold no root (the bounds are only
//! conservative): the caller's `probe` says so with [`Probe::Skip`], and the
//! search goes on from the next leaf at the same level, with the same
//! deletions — one more `O(1)` step, as the tree's "one more query".

use super::next_alive::NextAlive;
use super::sort_f64::order_total;

/// One level search: the first (`forward`) or last leaf in `[a, b]` with
/// `min ≤ x` (`below`) or `max ≥ x` (`!below`), as
/// [`super::level_search::LevelTree::first`] / `last`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LevelQuery {
    /// First leaf of the range.
    pub(crate) a: usize,
    /// Last leaf of the range (clamped to the last leaf).
    pub(crate) b: usize,
    /// The level.
    pub(crate) x: f64,
    /// `min ≤ x` (the function starts above the level) or `max ≥ x`.
    pub(crate) below: bool,
    /// First leaf of the range (`true`) or last.
    pub(crate) forward: bool,
}

/// What the caller found on a reported leaf.
// `run` / `Probe` serve callers that need no resumption (the tests here;
// the exact path's batches).
#[cfg_attr(not(test), allow(dead_code))]
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Probe<T> {
    /// The answer of this query.
    Found(T),
    /// No root on this leaf: go on to the next admitted leaf.
    Skip,
}

/// What the caller of [`LevelBatch::run_resumable`] found on a reported
/// leaf: [`Probe`] plus a resumption from another leaf.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Resume<T> {
    /// The answer of this query.
    Found(T),
    /// No root on this leaf: go on to the next admitted leaf.
    #[cfg_attr(not(test), allow(dead_code))]
    Skip,
    /// Go on to the first admitted leaf `≥ l` (forward; the last `≤ l`
    /// backward) of the query's range, at the same level — the query
    /// `first(l, b, x, below)` / `last(a, l, x, below)` answered with the
    /// same deletions. `l` must lie beyond the reported leaf in search order
    /// (it is moved there if not, so the search always progresses).
    From(usize),
}

/// The pieces' bounds, sorted once, ready for any number of batches.
#[derive(Clone, Debug)]
pub(crate) struct LevelBatch {
    mins: Vec<f64>,
    maxs: Vec<f64>,
    /// Pieces by maximum, ascending (`total_cmp`).
    by_max: Vec<u32>,
    /// Pieces by minimum, descending (`total_cmp`).
    by_min_desc: Vec<u32>,
}

/// Work done by [`LevelBatch::run`]: deletions, structure queries and
/// forest hops (for the linearity tests).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct BatchWork {
    /// Leaves deleted.
    pub(crate) deletions: u64,
    /// `next` / `prev` calls (one per query plus one per skipped leaf).
    pub(crate) lookups: u64,
    /// Union–find hops inside [`NextAlive`].
    pub(crate) hops: u64,
}

impl LevelBatch {
    /// From per-piece bounds (`mins[i] ≤ min f`, `maxs[i] ≥ max f` on piece
    /// `i`; the shorter slice sets `n`), as [`super::level_search::LevelTree::new`].
    pub(crate) fn new(mins: &[f64], maxs: &[f64]) -> LevelBatch {
        let n = mins.len().min(maxs.len());
        let (mins, maxs) = (mins[..n].to_vec(), maxs[..n].to_vec());
        let by_max = order_total(&maxs);
        let mut by_min_desc = order_total(&mins);
        by_min_desc.reverse();
        LevelBatch {
            mins,
            maxs,
            by_max,
            by_min_desc,
        }
    }

    /// Pieces per turn.
    pub(crate) fn pieces(&self) -> usize {
        self.maxs.len()
    }

    /// Number of leaves (`4n`, as the tree).
    pub(crate) fn len(&self) -> usize {
        4 * self.pieces()
    }

    /// Answer every query; `probe(q, leaf)` is called on each admitted leaf
    /// of query `q` in search order until it returns [`Probe::Found`]. The
    /// result is indexed like `queries` (`None`: no admitted leaf left in
    /// the range). Queries are visited in level order, not input order.
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) fn run<T>(
        &self,
        queries: &[LevelQuery],
        mut probe: impl FnMut(usize, usize) -> Probe<T>,
        work: &mut BatchWork,
    ) -> Vec<Option<T>> {
        self.run_resumable(
            queries,
            |q, leaf| match probe(q, leaf) {
                Probe::Found(t) => Resume::Found(t),
                Probe::Skip => Resume::Skip,
            },
            work,
        )
    }

    /// [`Self::run`] with [`Resume::From`]: a probe may continue its query
    /// from a later leaf (a visibility walk that stepped over a few pieces
    /// on its own before it needs the next admitted one). Same cost
    /// argument: each resumption is one more `O(1)` lookup.
    pub(crate) fn run_resumable<T>(
        &self,
        queries: &[LevelQuery],
        mut probe: impl FnMut(usize, usize) -> Resume<T>,
        work: &mut BatchWork,
    ) -> Vec<Option<T>> {
        let mut out: Vec<Option<T>> = (0..queries.len()).map(|_| None).collect();
        for below in [false, true] {
            self.sweep(queries, below, &mut probe, &mut out, work);
        }
        out
    }

    /// One sweep: the queries with this `below`, in level order.
    fn sweep<T>(
        &self,
        queries: &[LevelQuery],
        below: bool,
        probe: &mut impl FnMut(usize, usize) -> Resume<T>,
        out: &mut [Option<T>],
        work: &mut BatchWork,
    ) {
        let n = self.pieces();
        let len = self.len();
        let mine: Vec<usize> = (0..queries.len())
            .filter(|&i| queries[i].below == below)
            .collect();
        if mine.is_empty() || n == 0 {
            return;
        }
        let levels: Vec<f64> = mine.iter().map(|&i| queries[i].x).collect();
        let mut order = order_total(&levels);
        if below {
            order.reverse();
        }
        let mut alive = NextAlive::new(len);
        let delete = |p: usize, alive: &mut NextAlive, work: &mut BatchWork| {
            for t in 0..4 {
                alive.delete(p + t * n);
            }
            work.deletions += 4;
        };
        // A NaN bound admits no level (the tree's comparisons are false).
        let bounds = if below { &self.mins } else { &self.maxs };
        for (p, v) in bounds.iter().enumerate() {
            if v.is_nan() {
                delete(p, &mut alive, work);
            }
        }
        let sorted = if below {
            &self.by_min_desc
        } else {
            &self.by_max
        };
        let mut next_piece = 0;
        for &k in &order {
            let qi = mine[k as usize];
            let q = queries[qi];
            if q.x.is_nan() || q.a > q.b || q.a >= len {
                continue;
            }
            // Delete every piece the level excludes (`max < x`, `min > x`).
            while let Some(&p) = sorted.get(next_piece) {
                let v = bounds[p as usize];
                let excluded = if below { v > q.x } else { v < q.x };
                if !excluded {
                    break;
                }
                if !v.is_nan() {
                    delete(p as usize, &mut alive, work);
                }
                next_piece += 1;
            }
            let b = q.b.min(len - 1);
            let mut at = if q.forward { Some(q.a) } else { Some(b) };
            while let Some(from) = at {
                work.lookups += 1;
                let leaf = if q.forward {
                    alive.next(from).filter(|&l| l <= b)
                } else {
                    alive.prev(from).filter(|&l| l >= q.a)
                };
                let Some(leaf) = leaf else { break };
                match probe(qi, leaf) {
                    Resume::Found(t) => {
                        out[qi] = Some(t);
                        break;
                    }
                    Resume::Skip => {
                        at = if q.forward {
                            Some(leaf + 1)
                        } else {
                            leaf.checked_sub(1)
                        };
                    }
                    Resume::From(l) => {
                        at = if q.forward {
                            Some(l.max(leaf + 1))
                        } else if leaf == 0 {
                            None
                        } else {
                            Some(l.min(leaf - 1))
                        };
                    }
                }
            }
        }
        work.hops += alive.steps();
    }
}

#[cfg(test)]
mod tests {
    use super::super::level_search::LevelTree;
    use super::*;
    use proptest::prelude::*;

    /// Piece bounds with many repeated values (ties are where a sweep's
    /// strict/non-strict comparisons would show).
    fn bounds() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
        proptest::collection::vec((0u8..12, 0u8..6), 1..150).prop_map(|v| {
            let mins = v.iter().map(|&(a, _)| a as f64 * 0.5).collect();
            let maxs = v.iter().map(|&(a, d)| (a + d) as f64 * 0.5).collect();
            (mins, maxs)
        })
    }

    fn query(len: usize) -> impl Strategy<Value = LevelQuery> {
        (
            0..len + 2,
            0..len + 2,
            0u8..20,
            any::<bool>(),
            any::<bool>(),
        )
            .prop_map(|(a, b, x, below, forward)| LevelQuery {
                a,
                b,
                x: x as f64 * 0.5 - 0.75,
                below,
                forward,
            })
    }

    /// Brute force: the admitted leaves of `q` in search order.
    fn admitted(mins: &[f64], maxs: &[f64], q: &LevelQuery) -> Vec<usize> {
        let n = mins.len();
        let len = 4 * n;
        if q.a > q.b || q.a >= len {
            return vec![];
        }
        let b = q.b.min(len - 1);
        let ok = |l: usize| {
            if q.below {
                mins[l % n] <= q.x
            } else {
                maxs[l % n] >= q.x
            }
        };
        let mut v: Vec<usize> = (q.a..=b).filter(|&l| ok(l)).collect();
        if !q.forward {
            v.reverse();
        }
        v
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// With no skips, each answer is the level tree's `first` / `last`.
        #[test]
        fn batch_answers_are_the_level_trees(
            ((mins, maxs), qs) in bounds().prop_flat_map(|b| {
                let len = 4 * b.0.len();
                (Just(b), proptest::collection::vec(query(len), 0..60))
            })
        ) {
            let tree = LevelTree::new(&mins, &maxs);
            let batch = LevelBatch::new(&mins, &maxs);
            let mut w = BatchWork::default();
            let got = batch.run(&qs, |_, leaf| Probe::Found(leaf), &mut w);
            for (q, g) in qs.iter().zip(&got) {
                let want = if q.forward {
                    tree.first(q.a, q.b, q.x, q.below)
                } else {
                    tree.last(q.a, q.b, q.x, q.below)
                };
                prop_assert_eq!(*g, want, "{:?}", q);
            }
        }

        /// Resumptions: a probe that answers `From(l)` continues as the tree
        /// query `first(max(l, leaf + 1), b)` / `last(a, min(l, leaf − 1))`
        /// at the same level (the chain of tree answers is the oracle).
        #[test]
        fn resumed_searches_are_the_level_trees_from_the_new_leaf(
            ((mins, maxs), qs, ks) in bounds().prop_flat_map(|b| {
                let len = 4 * b.0.len();
                (Just(b), proptest::collection::vec(query(len), 1..40),
                 proptest::collection::vec((0usize..4, 0usize..5), 40))
            })
        ) {
            let tree = LevelTree::new(&mins, &maxs);
            let batch = LevelBatch::new(&mins, &maxs);
            let mut seen: Vec<Vec<usize>> = vec![vec![]; qs.len()];
            let mut w = BatchWork::default();
            let got = batch.run_resumable(&qs, |qi, leaf| {
                seen[qi].push(leaf);
                let (hops, jump) = ks[qi];
                if seen[qi].len() > hops {
                    Resume::Found(leaf)
                } else if qs[qi].forward {
                    Resume::From(leaf + jump)
                } else {
                    Resume::From(leaf.saturating_sub(jump))
                }
            }, &mut w);
            for (i, q) in qs.iter().enumerate() {
                let (hops, jump) = ks[i];
                let mut chain = vec![];
                let mut at = if q.forward {
                    tree.first(q.a, q.b, q.x, q.below)
                } else {
                    tree.last(q.a, q.b, q.x, q.below)
                };
                while let Some(l) = at {
                    chain.push(l);
                    if chain.len() > hops {
                        break;
                    }
                    at = if q.forward {
                        tree.first((l + jump).max(l + 1), q.b, q.x, q.below)
                    } else if l == 0 {
                        None
                    } else {
                        tree.last(q.a, l.saturating_sub(jump).min(l - 1), q.x, q.below)
                    };
                }
                prop_assert_eq!(&seen[i], &chain, "{:?}", q);
                let want = if chain.len() > hops { chain.last().copied() } else { None };
                prop_assert_eq!(got[i], want, "{:?}", q);
            }
        }

        /// Skips walk the admitted leaves in order: the `k`-th admitted leaf
        /// is found after `k` skips, and every probe is an admitted leaf.
        #[test]
        fn skipped_leaves_continue_in_search_order(
            ((mins, maxs), qs, ks) in bounds().prop_flat_map(|b| {
                let len = 4 * b.0.len();
                (Just(b), proptest::collection::vec(query(len), 1..40),
                 proptest::collection::vec(0usize..6, 40))
            })
        ) {
            let batch = LevelBatch::new(&mins, &maxs);
            let mut seen: Vec<Vec<usize>> = vec![vec![]; qs.len()];
            let mut w = BatchWork::default();
            let got = batch.run(&qs, |qi, leaf| {
                seen[qi].push(leaf);
                if seen[qi].len() > ks[qi] { Probe::Found(leaf) } else { Probe::Skip }
            }, &mut w);
            for (i, q) in qs.iter().enumerate() {
                let all = admitted(&mins, &maxs, q);
                let k = ks[i];
                prop_assert_eq!(got[i], all.get(k).copied(), "{:?}", q);
                let probed = all.len().min(k + 1);
                prop_assert_eq!(&seen[i][..], &all[..probed]);
            }
        }
    }

    #[test]
    fn nan_bounds_and_levels_admit_nothing() {
        let batch = LevelBatch::new(&[0.0, f64::NAN, 1.0], &[2.0, f64::NAN, 3.0]);
        let q = |x: f64, below| LevelQuery {
            a: 0,
            b: 11,
            x,
            below,
            forward: true,
        };
        let qs = [
            q(2.5, false),
            q(f64::NAN, false),
            q(0.5, true),
            q(f64::NAN, true),
        ];
        let mut w = BatchWork::default();
        let got = batch.run(&qs, |_, l| Probe::<usize>::Found(l), &mut w);
        assert_eq!(got, vec![Some(2), None, Some(0), None]);
    }

    /// `O(n + q)`: many far queries over a long flat stretch cost a bounded
    /// number of structure steps per query and per leaf.
    #[test]
    fn batch_work_is_linear_in_pieces_and_queries() {
        for n in [1usize << 10, 1 << 14] {
            let mut maxs = vec![0.0; n];
            maxs[n - 1] = 1.0;
            let mins = maxs.clone();
            let batch = LevelBatch::new(&mins, &maxs);
            let qs: Vec<LevelQuery> = (0..n)
                .map(|a| LevelQuery {
                    a,
                    b: 4 * n - 1,
                    x: 0.5 + (a % 7) as f64 * 0.01,
                    below: false,
                    forward: true,
                })
                .collect();
            let mut w = BatchWork::default();
            let got = batch.run(&qs, |_, l| Probe::Found(l), &mut w);
            assert!(got.iter().all(|g| *g == Some(n - 1)));
            let total = w.deletions + w.lookups + w.hops;
            assert!(total <= 16 * n as u64, "n = {n}: {w:?}");
        }
    }
}
