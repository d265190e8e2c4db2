//! The piece tables behind the f64 bounding functions of
//! [`super::zone_f64`]: each of `r_I`, `r_E`, `δ_E` as `n` closed-form pieces
//! over one turn (`A cos(θ − α)` or `A / cos(θ − α)`), with conservative
//! per-piece bounds, the stored piece-end values, the [`LevelTree`] over
//! the bounds, and the per-piece solver of `f = level` that every
//! horizontal-visibility scan ends in.

use std::f64::consts::TAU;

use super::level_batch::{LevelBatch, LevelQuery};
use super::level_search::LevelTree;
use super::zone_f64::{ANGLE_EPS, ConvexF64};

/// Work counters of the f64 scans, test builds only (per thread, so
/// parallel tests do not mix): the deterministic operation counts the
/// linear-work tests bound by `c·n` (`f64_work_tests.rs`). Release
/// builds compile no counting.
#[cfg(test)]
pub(crate) mod work {
    use std::cell::Cell;

    /// [`super::Piece::solve`] calls (one `acos` each).
    pub(crate) const SOLVES: usize = 0;
    /// Visibility scans started (`ZoneF64::first_hit_within` calls).
    pub(crate) const SCANS: usize = 1;
    /// Pieces a scan's walk stood on (its loop iterations).
    pub(crate) const PIECES: usize = 2;
    /// Leaves tested one by one by the linear part of a leaf search.
    pub(crate) const LEAF_STEPS: usize = 3;
    /// Leaf searches handed to the [`super::LevelTree`].
    pub(crate) const TREE_QUERIES: usize = 4;
    /// Nodes the tree's finger searches climbed to or descended into:
    /// `O(log d)` per query (single evaluations, the small-`n` path, and the
    /// batched scans within their budget ask the tree).
    pub(crate) const TREE_NODES: usize = 5;
    /// Leaves deleted by the offline level searches
    /// ([`super::super::level_batch::BatchWork::deletions`]).
    pub(crate) const BATCH_DELETIONS: usize = 6;
    /// Successor / predecessor lookups of the offline level searches.
    pub(crate) const BATCH_LOOKUPS: usize = 7;
    /// Union–find hops of the offline level searches.
    pub(crate) const BATCH_HOPS: usize = 8;
    /// [`super::super::level_batch::LevelBatch`] runs (one per batch round).
    pub(crate) const BATCH_RUNS: usize = 9;
    /// Number of counters.
    pub(crate) const N: usize = 10;

    thread_local! {
        static COUNTS: Cell<[u64; N]> = const { Cell::new([0; N]) };
    }

    /// Add `k` to counter `i`.
    pub(crate) fn add(i: usize, k: u64) {
        COUNTS.with(|c| {
            let mut a = c.get();
            a[i] += k;
            c.set(a);
        });
    }

    /// The counts since the last call, reset.
    pub(crate) fn take() -> [u64; N] {
        COUNTS.with(|c| c.replace([0; N]))
    }
}

/// The pieces of one bounding function over one turn, in ccw order from the
/// smallest breakpoint in `[0, 2π)`, and the [`LevelTree`] over them.
#[derive(Clone, Debug)]
pub(super) struct PieceTable {
    pub(super) pieces: Vec<Piece>,
    pub(super) starts: Vec<f64>,
    /// Per piece: the widened lower bound of its minimum (the tree's leaves).
    pub(super) mins: Vec<f64>,
    /// Per piece: the widened upper bound of its maximum.
    pub(super) maxs: Vec<f64>,
    /// Per piece: the closed form at its (unlifted) start and end, computed
    /// once here; the scan reads them to pick the side of the next root
    /// instead of a `cos` per visited piece (see [`super::zone_f64::ZoneF64::first_hit`]).
    pub(super) end_lo: Vec<f64>,
    pub(super) end_hi: Vec<f64>,
    pub(super) tree: LevelTree,
    /// The same leaves answered offline for whole batches of scans
    /// (`scan_batch.rs`), built on first use; never for tables of at most
    /// [`BATCH_MIN_PIECES`] pieces, where the batched scans ask the tree (a
    /// bounded size: `O(1)` per query).
    batch: std::sync::OnceLock<LevelBatch>,
    /// Whether [`Self::batch`] may be used (`n > BATCH_MIN_PIECES`, or forced).
    batch_enabled: bool,
    /// Tree nodes one batch of scans may spend before its remaining scans
    /// go to the offline batch ([`TREE_NODES_PER_PIECE`] per piece; `0`
    /// when forced, so every far scan is answered offline).
    pub(super) tree_budget: usize,
}

/// The tree's share of a batch of scans, in finger-search nodes per piece
/// of the table (`scan_batch.rs`). A batch asks the tree while its nodes
/// (counted by the per-query bound [`LevelTree::max_nodes`]) stay within
/// this many per piece, then answers the rest offline: the tree part is
/// `O(n)` by the budget, the offline part `O(n + q)`, so every batch is
/// `O(n)` however far its hits are. Measured (callgrind, bench rings,
/// n = 1 024 … 16 384): the offline answer costs ~37 % more instructions
/// than the tree's finger searches it replaces (its radix sorts and
/// deletion sweeps have a larger constant than `log₂ 4n ≤ 16` steps), so
/// the budget is set where every measured batch fits: ≈ 2 far scans per
/// piece × `2 log₂ 4n + 2 ≤ 64` nodes each, the tree route up to
/// ~2²⁹ pieces.
pub(super) const TREE_NODES_PER_PIECE: usize = 128;

/// Tables of at most this many pieces answer batched scans with the tree
/// (a bounded size — `≤ 1024` leaves, a finger search of `≤ 20` nodes — so
/// `O(1)` per query). Measured (callgrind, bench rings): at 128 pieces per
/// table the batch's radix sorts and deletion sweeps cost ~30 % more
/// instructions than the tree searches they replace, so the cut keeps the
/// small and mid-size parts on the tree.
pub(super) const BATCH_MIN_PIECES: usize = 256;

/// What the linear part of a leaf search found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum LeafSearch {
    /// The leaf (the [`LevelTree`] answer).
    Hit(usize),
    /// No admitted leaf (or the scan's limit reached first).
    Miss,
    /// The answer is the tree's (or the batch's) answer to this query.
    Tree(LevelQuery),
}

/// Leaves a level search scans one by one before asking the tree: most
/// hits of the classification are a few pieces away, where the linear scan
/// is cheaper than a root-to-leaf descent (same predicate, same answer).
const NEAR_SCAN: usize = 12;

impl PieceTable {
    /// Radius pieces of `c` (`secant = false`) or distance pieces (`true`).
    pub(super) fn new(c: &ConvexF64, secant: bool) -> PieceTable {
        let n = c.v.len();
        let order = if secant { &c.by_vangle } else { &c.by_normal };
        let brk = |k: usize| {
            if secant {
                c.vangle[order[k]]
            } else {
                c.normal[order[k]]
            }
        };
        let mut pieces = Vec::with_capacity(n);
        for (p, &e) in order.iter().enumerate() {
            let lo = brk(p);
            let hi = if p + 1 < n { brk(p + 1) } else { brk(0) + TAU };
            // A distance piece is edge `e`'s secant; a radius piece is the
            // vertex after edge `e` in the normal order.
            let (amp, phase) = if secant {
                (c.dist[e], c.normal[e])
            } else {
                let i = (e + 1) % n;
                (c.vnorm[i], c.vangle[i])
            };
            pieces.push(Piece {
                lo,
                hi,
                amp,
                phase,
                secant,
            });
        }
        let widen = |x: f64| 1e-9 * (1.0 + x.abs());
        let (mut mins, mut maxs) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let (mut end_lo, mut end_hi) = (Vec::with_capacity(n), Vec::with_capacity(n));
        // At a breakpoint the closed form is a per-edge / per-vertex number:
        // `r(θ_e) = h_e` at the normal of edge `e`, `δ(∠v_i) = |v_i|` at the
        // direction of vertex `i` (the two neighbouring pieces agree there).
        // They stand in for `cos` evaluations when the order is the ring's
        // own rotation (a valid convex ring): the values only feed the
        // conservative bounds (widened by 10⁻⁹, vs ~10⁻¹⁶ between the two
        // evaluations) and the side the scan looks on, which steer the
        // visibility scans but never change their answer
        // ([`ZoneF64::first_hit_within`]).
        let cyclic = (0..n).all(|p| order[(p + 1) % n] == (order[p] + 1) % n);
        for (k, p) in pieces.iter().enumerate() {
            let (a, b) = if cyclic {
                let (e0, e1) = (order[k], order[(k + 1) % n]);
                if secant {
                    (c.vnorm[e0], c.vnorm[e1])
                } else {
                    (c.dist[e0], c.dist[e1])
                }
            } else {
                (p.value(p.lo), p.value(p.hi))
            };
            end_lo.push(a);
            end_hi.push(b);
            let ph = p.phase + ceil_fast((p.lo - p.phase) / TAU) * TAU;
            let inside = ph <= p.hi;
            let (mut lo, mut hi) = (a.min(b), a.max(b));
            if inside {
                if secant {
                    lo = lo.min(p.amp);
                } else {
                    hi = hi.max(p.amp);
                }
            }
            mins.push(lo - widen(lo));
            maxs.push(hi + widen(hi));
        }
        let starts = pieces.iter().map(|p| p.lo).collect();
        PieceTable {
            tree: LevelTree::new(&mins, &maxs),
            batch: std::sync::OnceLock::new(),
            batch_enabled: n > BATCH_MIN_PIECES,
            tree_budget: TREE_NODES_PER_PIECE * n,
            pieces,
            starts,
            mins,
            maxs,
            end_lo,
            end_hi,
        }
    }

    /// The leaf predicate of the [`LevelTree`] on piece `k < n`: it may
    /// reach `x` from above (`below`) or from below.
    #[inline]
    fn may_reach(&self, k: usize, x: f64, below: bool) -> bool {
        if below {
            self.mins[k] <= x
        } else {
            self.maxs[k] >= x
        }
    }

    /// The first leaf in `[a, b]` satisfying [`Self::may_reach`] (the
    /// [`LevelTree::first`] answer): [`NEAR_SCAN`] leaves linearly (the
    /// piece index stepped, one division per call), then the query for the
    /// tree (or the batch) on the rest of the range. With
    /// `stop = (base, θ, limit)` the linear part gives up (`None`) at the
    /// first leaf whose lifted start is farther than `limit` from `θ` — the
    /// scan's own stopping test, so no later leaf could be within it either.
    #[inline]
    pub(super) fn first_leaf(
        &self,
        a: usize,
        b: usize,
        x: f64,
        below: bool,
        stop: Option<(f64, f64, f64)>,
    ) -> LeafSearch {
        let n = self.pieces.len();
        let near = b.min(a.saturating_add(NEAR_SCAN - 1));
        let (mut turn, mut k) = (a / n, a % n);
        for j in a..=near {
            #[cfg(test)]
            work::add(work::LEAF_STEPS, 1);
            if let Some((base, theta, limit)) = stop
                && self.pieces[k].lo + (base + TAU * (turn as f64 - 2.0)) - theta > limit
            {
                return LeafSearch::Miss;
            }
            if self.may_reach(k, x, below) {
                return LeafSearch::Hit(j);
            }
            k += 1;
            if k == n {
                k = 0;
                turn += 1;
            }
        }
        if near >= b {
            return LeafSearch::Miss;
        }
        LeafSearch::Tree(LevelQuery {
            a: near + 1,
            b,
            x,
            below,
            forward: true,
        })
    }

    /// The last leaf in `[0, b]` satisfying [`Self::may_reach`] (the
    /// [`LevelTree::last`] answer), scanning [`NEAR_SCAN`] leaves first and
    /// then handing the rest of the range over as a query
    /// (with `stop`, giving up at the first leaf whose lifted end is farther
    /// than `limit` below `θ`).
    #[inline]
    pub(super) fn last_leaf(
        &self,
        b: usize,
        x: f64,
        below: bool,
        stop: Option<(f64, f64, f64)>,
    ) -> LeafSearch {
        let n = self.pieces.len();
        let near = b.saturating_sub(NEAR_SCAN - 1);
        let (mut turn, mut k) = (b / n, b % n);
        for j in (near..=b).rev() {
            #[cfg(test)]
            work::add(work::LEAF_STEPS, 1);
            if let Some((base, theta, limit)) = stop
                && theta - (self.pieces[k].hi + (base + TAU * (turn as f64 - 2.0))) > limit
            {
                return LeafSearch::Miss;
            }
            if self.may_reach(k, x, below) {
                return LeafSearch::Hit(j);
            }
            if k == 0 {
                k = n - 1;
                turn = turn.wrapping_sub(1);
            } else {
                k -= 1;
            }
        }
        if near == 0 {
            return LeafSearch::Miss;
        }
        LeafSearch::Tree(LevelQuery {
            a: 0,
            b: near - 1,
            x,
            below,
            forward: false,
        })
    }

    /// Give the table a batch whatever its size (tests: the batched route
    /// on small parts).
    #[cfg(test)]
    pub(super) fn force_batch(&mut self) {
        self.batch_enabled = true;
        self.tree_budget = 0;
    }

    /// The table with this tree budget (tests: every split of a batch
    /// between the tree and the offline answer gives the same scans).
    #[cfg(test)]
    pub(super) fn set_tree_budget(&mut self, nodes: usize) {
        self.tree_budget = nodes;
    }

    /// The offline batch over this table's leaves (built on first use), or
    /// `None` for tables up to [`BATCH_MIN_PIECES`] pieces.
    pub(super) fn batch(&self) -> Option<&LevelBatch> {
        self.batch_enabled.then(|| {
            self.batch
                .get_or_init(|| LevelBatch::new(&self.mins, &self.maxs))
        })
    }

    /// Whether [`Self::batch`] is available (without building it).
    pub(super) fn has_batch(&self) -> bool {
        self.batch_enabled
    }

    /// Upper bound on the tree nodes of one [`Self::tree_answer`].
    pub(super) fn tree_query_nodes(&self) -> usize {
        self.tree.max_nodes()
    }

    /// A leaf search finished by the tree (the test oracles' route).
    #[cfg(test)]
    pub(super) fn leaf_online(&self, s: LeafSearch) -> Option<usize> {
        match s {
            LeafSearch::Hit(j) => Some(j),
            LeafSearch::Miss => None,
            LeafSearch::Tree(q) => self.tree_answer(&q),
        }
    }

    /// The tree's answer to a leaf query of [`Self::first_leaf`] /
    /// [`Self::last_leaf`] (`O(log d)`: the online route).
    #[inline]
    pub(super) fn tree_answer(&self, q: &LevelQuery) -> Option<usize> {
        #[cfg(test)]
        work::add(work::TREE_QUERIES, 1);
        if q.forward {
            self.tree.first(q.a, q.b, q.x, q.below)
        } else {
            self.tree.last(q.a, q.b, q.x, q.below)
        }
    }

    /// The piece at tree index `idx` lifted by `base + 2π (⌊idx/n⌋ − 2)`,
    /// and `idx mod n`.
    #[inline]
    pub(super) fn lifted(&self, idx: usize, base: f64) -> (Piece, usize) {
        let n = self.pieces.len();
        let turn = idx / n;
        let k = idx - turn * n;
        let mut p = self.pieces[k];
        let off = base + TAU * (turn as f64 - 2.0);
        p.lo += off;
        p.hi += off;
        (p, k)
    }
}

/// `q.ceil()` without the libm call (baseline x86-64 has no `roundsd`):
/// the same value, signed zero included, for `|q| < 2^52`; otherwise (and
/// for NaN) `f64::ceil` itself.
#[inline]
fn ceil_fast(q: f64) -> f64 {
    if q.is_nan() || q.abs() >= 4.0e15 {
        return q.ceil();
    }
    // Truncation toward zero is exact on this range.
    let t = q as i64 as f64;
    if t < q {
        t + 1.0
    } else if t == 0.0 && q.is_sign_negative() {
        -0.0
    } else {
        t
    }
}

/// One piece of a bounding function on `[lo, hi]` (lifted angles):
/// `A cos(θ − α)` (radius) or `A / cos(θ − α)` (distance).
#[derive(Clone, Copy, Debug)]
pub(super) struct Piece {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) amp: f64,
    pub(super) phase: f64,
    pub(super) secant: bool,
}

impl Piece {
    /// The closed form at `t`.
    #[inline]
    pub(super) fn value(&self, t: f64) -> f64 {
        if self.secant {
            self.amp / (t - self.phase).cos()
        } else {
            self.amp * (t - self.phase).cos()
        }
    }

    /// The first (forward) or last (backward) solution of `f = level` in
    /// the piece strictly beyond `θ` (by [`ANGLE_EPS`]) and within `limit`.
    #[inline]
    pub(super) fn solve(&self, theta: f64, level: f64, forward: bool, limit: f64) -> Option<f64> {
        #[cfg(test)]
        work::add(work::SOLVES, 1);
        self.solve_with(theta, level, forward, limit, ceil_fast)
    }

    /// [`Self::solve`] lifting with `f64::ceil` (the oracle of [`ceil_fast`]).
    #[cfg(test)]
    pub(super) fn solve_reference(
        &self,
        theta: f64,
        level: f64,
        forward: bool,
        limit: f64,
    ) -> Option<f64> {
        self.solve_with(theta, level, forward, limit, f64::ceil)
    }

    #[inline(always)]
    fn solve_with<C: Fn(f64) -> f64>(
        &self,
        theta: f64,
        level: f64,
        forward: bool,
        limit: f64,
        ceil: C,
    ) -> Option<f64> {
        // Solutions of amp cos(x − phase) = level or amp / cos = level.
        let c = if self.secant {
            self.amp / level
        } else {
            level / self.amp
        };
        if c > 1.0 {
            return None;
        }
        let w = c.max(-1.0).acos();
        let mut sols = [self.phase - w, self.phase + w];
        for s in &mut sols {
            // Lift into the piece.
            *s += ceil((self.lo - *s) / TAU) * TAU;
        }
        let mut best: Option<f64> = None;
        for s in sols {
            for s in [s, s + TAU, s - TAU] {
                if s < self.lo - 1e-15 || s > self.hi + 1e-15 {
                    continue;
                }
                let ok = if forward {
                    s > theta + ANGLE_EPS
                } else {
                    s < theta - ANGLE_EPS
                };
                if ok && (s - theta).abs() <= limit {
                    best = Some(match best {
                        None => s,
                        Some(b) if forward => b.min(s),
                        Some(b) => b.max(s),
                    });
                }
            }
        }
        best
    }
}
