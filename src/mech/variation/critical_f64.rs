//! The subdivision of S¹ into critical intervals (paper §3, Lemmas 3.1–3.5,
//! Observation 3.2), f64 fast path.
//!
//! Candidate endpoints (Lemma 3.5's walk): the roots of `δ_E = r_I`
//! (Lemma 3.1), the local minima of `r_E` (edge normals of `P_E`), and the
//! first horizontal hits of `δ_E` to the left and right of every local
//! maximum of `r_I` (level `|v|`) and every local minimum of `r_E` (level
//! `h_j`). Between consecutive candidates the type is constant; each gap is
//! classified at its midpoint from the definitions of §3 (Lemma 3.1 for
//! unstable, the sign of `r_E′` for the rotation sense of Observation 3.2,
//! the R/L definitions of §3.2 with `B_U`, `B_L`).
//!
//! Fast route ([`ZoneF64::critical_intervals`], `O(n)`): a ray's blocking
//! neighbour is found before its scan (a blocked ray costs a few pieces),
//! the gaps are classified in angular order with the pieces under the
//! midpoint tracked by cursors and the `r_E` scans limited to the `r_I` hit
//! they are compared with, and the scans run in three batches whose far
//! queries are answered offline (`scan_batch.rs`). It gives the per-gap
//! route's subdivision bit for bit (`critical_intervals_per_gap`) and the
//! online route's (`critical_intervals_online`, one tree search per far
//! scan), the proptests in `f64_oracle_tests.rs`.

use std::f64::consts::TAU;

use super::scan_batch::ScanBatch;
use super::sort_f64::sort_total;
use super::zone_f64::{ANGLE_EPS, FULL_TURN, Func, ZoneF64, wrap};

#[cfg(test)]
#[path = "critical_f64_online.rs"]
mod online;
#[cfg(test)]
#[path = "critical_f64_per_gap.rs"]
mod per_gap;

/// The five types of §3 (plus "both R and L", which Lemma 3.4 says occurs
/// only at isolated local minima of `r_E`; a whole interval of it would be a
/// counterexample and is reported as such).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum CriticalKind {
    /// Clockwise unstable: every instance rotates clockwise (r increasing).
    CwUnstable,
    /// Counter-clockwise unstable: every instance rotates counter-clockwise.
    CcwUnstable,
    /// R-type (horizontal visibility of `r_I` to the right).
    R,
    /// L-type (horizontal visibility of `r_I` to the left).
    L,
    /// Both R- and L-type.
    RL,
    /// N-type (p-stable, neither R nor L).
    N,
}

impl CriticalKind {
    /// Unstable (either sense).
    pub fn is_unstable(self) -> bool {
        matches!(self, CriticalKind::CwUnstable | CriticalKind::CcwUnstable)
    }

    /// R-type (incl. both).
    pub fn is_r(self) -> bool {
        matches!(self, CriticalKind::R | CriticalKind::RL)
    }

    /// L-type (incl. both).
    pub fn is_l(self) -> bool {
        matches!(self, CriticalKind::L | CriticalKind::RL)
    }

    /// Short label for figures and files.
    pub fn label(self) -> &'static str {
        match self {
            CriticalKind::CwUnstable => "cw",
            CriticalKind::CcwUnstable => "ccw",
            CriticalKind::R => "R",
            CriticalKind::L => "L",
            CriticalKind::RL => "RL",
            CriticalKind::N => "N",
        }
    }
}

/// One critical interval `(lo, hi)`, `lo ∈ [0, 2π)`, `lo < hi ≤ lo + 2π`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CriticalIntervalF64 {
    /// Left end (radians).
    pub lo: f64,
    /// Right end (lifted, `> lo`).
    pub hi: f64,
    /// Type.
    pub kind: CriticalKind,
}

/// The subdivision of S¹ (f64), intervals in ccw order starting at the one
/// containing the smallest endpoint, covering exactly one turn.
#[derive(Clone, Debug)]
pub struct CriticalF64 {
    /// The intervals.
    pub intervals: Vec<CriticalIntervalF64>,
}

/// Where a p-stable angle's horizontal rays at level `δ_E(θ)` end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Visibility {
    /// `B_U(θ)`: first `θ' > θ` with `r_I(θ') = δ_E(θ)` (None: no such
    /// angle within a turn).
    pub b_upper: Option<f64>,
    /// First `ξ > θ` with `r_E(ξ) = δ_E(θ)`.
    pub e_upper: Option<f64>,
    /// `B_L(θ)`: last `θ' < θ` with `r_I(θ') = δ_E(θ)`.
    pub b_lower: Option<f64>,
    /// Last `ξ < θ` with `r_E(ξ) = δ_E(θ)`.
    pub e_lower: Option<f64>,
}

impl Visibility {
    /// R-type by the definition of §3.2: `B_U` exists and no `r_E = d` in
    /// `(θ, B_U)`.
    pub fn is_r(&self) -> bool {
        match (self.b_upper, self.e_upper) {
            (Some(b), Some(e)) => b <= e,
            (Some(_), None) => true,
            _ => false,
        }
    }

    /// L-type by the definition of §3.2.
    pub fn is_l(&self) -> bool {
        match (self.b_lower, self.e_lower) {
            (Some(b), Some(e)) => b >= e,
            (Some(_), None) => true,
            _ => false,
        }
    }
}

/// A horizontal-visibility scan `(f, θ, level, forward) ↦ first hit`
/// ([`ZoneF64::first_hit`], or the linear oracle in tests).
pub(crate) type HitFn<'a> = &'a dyn Fn(Func, f64, f64, bool) -> Option<f64>;

/// Neighbouring extrema the blocking test of Lemma 3.5's rays looks at
/// (`first_blocker`, `ray_blocked`).
const BLOCK_SCAN: usize = 8;

impl ZoneF64 {
    /// The horizontal visibility at level `δ_E(θ)` from `θ`.
    pub fn visibility(&self, theta: f64) -> Visibility {
        self.visibility_with(theta, &|f, t, l, fw| self.first_hit(f, t, l, fw))
    }

    fn visibility_with(&self, theta: f64, hit: HitFn<'_>) -> Visibility {
        self.visibility_at(theta, self.delta_outer(theta), hit)
    }

    /// The visibility from `θ` at the level `d = δ_E(θ)` (already known).
    fn visibility_at(&self, theta: f64, d: f64, hit: HitFn<'_>) -> Visibility {
        Visibility {
            b_upper: hit(Func::RInner, theta, d, true),
            e_upper: hit(Func::ROuter, theta, d, true),
            b_lower: hit(Func::RInner, theta, d, false),
            e_lower: hit(Func::ROuter, theta, d, false),
        }
    }

    /// The type of `θ` from the definitions (Lemma 3.1, Observation 3.2, §3.2).
    pub fn kind_at(&self, theta: f64) -> CriticalKind {
        self.kind_at_with(theta, &|f, t, l, fw| self.first_hit(f, t, l, fw))
    }

    fn kind_at_with(&self, theta: f64, hit: HitFn<'_>) -> CriticalKind {
        let d = self.delta_outer(theta);
        if d < self.r_inner(theta) {
            return if self.r_outer_increasing(theta) {
                CriticalKind::CwUnstable
            } else {
                CriticalKind::CcwUnstable
            };
        }
        let v = self.visibility_at(theta, d, hit);
        match (v.is_r(), v.is_l()) {
            (true, true) => CriticalKind::RL,
            (true, false) => CriticalKind::R,
            (false, true) => CriticalKind::L,
            (false, false) => CriticalKind::N,
        }
    }

    /// Every candidate endpoint of Lemma 3.5, in `[0, 2π)`, sorted,
    /// deduplicated, the rays provably blocked by their own function left
    /// out (the set and the argument are on `candidate_endpoints_with`, the
    /// per-ray route kept as the test oracle; this is the same set, bit for
    /// bit).
    ///
    /// The rays' scans, one batch: the blocking neighbour of each ray is
    /// found *before* its `δ_E` scan, and when there is one at angular
    /// distance `D` the scan is limited to `D + 2·10⁻⁹` (a hit beyond it
    /// would be pruned: `ray_blocked` drops `t` iff `D < |t − θ| − 10⁻⁹`),
    /// so a ray stopped by its neighbour costs a walk over a few pieces. A
    /// limited scan returns the same first hit as the full one whenever
    /// that hit is within the limit (`ZoneF64::first_hit_within`). The
    /// scans that go farther than their near walk are answered together
    /// ([`ScanBatch`]: one offline level search, the online answers bit for
    /// bit). Only the hits are sorted (radix, `total_cmp`-equal values are
    /// the same bits), then merged with the already sorted roots and edge
    /// normals.
    pub fn candidate_endpoints(&self) -> Vec<f64> {
        let roots = self.delta_equals_r_inner();
        let (o, i) = (&self.outer, &self.inner);
        let rays_n = 2 * (o.v.len() + i.v.len());
        let mut batch = ScanBatch::new(self, Func::DeltaOuter, rays_n);
        // Per scan: its start and the distance to the blocking neighbour.
        let mut meta: Vec<(f64, Option<f64>)> = Vec::with_capacity(rays_n);
        // The rays start at the edge normals of P_E, then at the vertex
        // directions of P_I, each in ring order (cyclically increasing): a
        // cursor per direction gives each scan its start piece.
        let starts = self.piece_starts(Func::DeltaOuter);
        let mut cursors = [StartCursor::default(), StartCursor::default()];
        let rays = (0..o.v.len())
            .map(|j| (Func::ROuter, j, o.normal[j], o.dist[j]))
            .chain((0..i.v.len()).map(|k| (Func::RInner, k, i.vangle[k], i.vnorm[k])));
        for (f, idx, start, level) in rays {
            for (fw, cur) in [true, false].into_iter().zip(cursors.iter_mut()) {
                let probe = if fw { start + 1e-13 } else { start - 1e-13 };
                let hint = cur.at(starts, wrap(probe));
                let blocker = self.first_blocker(f, idx, fw);
                let limit = match blocker {
                    None => FULL_TURN,
                    Some(dist) => (dist + 2e-9).min(FULL_TURN),
                };
                batch.push(start, level, fw, limit, Some(hint));
                meta.push((start, blocker));
            }
        }
        let mut hits = Vec::with_capacity(rays_n);
        for ((start, blocker), t) in meta.into_iter().zip(batch.finish()) {
            // Kept iff not `dist < reach` (the test of `ray_blocked`).
            let t = match blocker {
                None => t,
                Some(dist) => t.filter(|&t| dist >= (t - start).abs() - 1e-9),
            };
            if let Some(t) = t {
                hits.push(wrap(t));
            }
        }
        sort_total(&mut hits);
        // The roots come sorted and the edge normals of `P_E` are the
        // (sorted) piece starts of `r_E`: a merge gives the sorted union.
        let mut c = merge_sorted(
            &merge_sorted(&roots, self.piece_starts(Func::ROuter)),
            &hits,
        );
        c.dedup_by(|a, b| (*a - *b).abs() < ANGLE_EPS);
        if c.len() > 1 && (c[0] + TAU - c[c.len() - 1]) < ANGLE_EPS {
            c.pop();
        }
        c
    }

    /// The angular distance from extremum `idx` of `f` to the first of its
    /// [`BLOCK_SCAN`] neighbours (in the ray's direction, beyond `10⁻⁹`) that
    /// blocks its horizontal ray in the sense of `ray_blocked`, if any.
    fn first_blocker(&self, f: Func, idx: usize, forward: bool) -> Option<f64> {
        let (angles, levels, above) = match f {
            Func::RInner => (&self.inner.vangle, &self.inner.vnorm, true),
            _ => (&self.outer.normal, &self.outer.dist, false),
        };
        let n = angles.len();
        let (start, level) = (angles[idx], levels[idx]);
        let margin = 1e-9 * (1.0 + level.abs());
        let mut travelled = 0.0;
        let mut prev = start;
        let mut k = idx;
        for _ in 1..=BLOCK_SCAN.min(n.saturating_sub(1)) {
            // k = idx ± s (mod n), stepped.
            k = if forward {
                if k + 1 == n { 0 } else { k + 1 }
            } else if k == 0 {
                n - 1
            } else {
                k - 1
            };
            // `rem_euclid(2π)` of a difference of two angles in [0, 2π)
            // (the same value: `x % 2π = x` on (−2π, 2π)).
            let step = if forward {
                turn_positive(angles[k] - prev)
            } else {
                turn_positive(prev - angles[k])
            };
            travelled += step;
            prev = angles[k];
            let blocks = if above {
                levels[k] > level + margin
            } else {
                levels[k] < level - margin
            };
            if blocks && travelled > 1e-9 {
                return Some(travelled);
            }
        }
        None
    }

    /// The critical intervals (Lemma 3.5), f64: the candidates of
    /// [`Self::candidate_endpoints`], then the gaps classified in angular
    /// order (`classify_batched`).
    ///
    /// **Complexity: `O(n)`** (word-RAM: radix sorts and
    /// [`super::next_alive::NextAlive`]'s union–find on 64-bit blocks). The
    /// roots of `δ_E = r_I` by a merge sweep; the `≤ 4n` candidate rays and
    /// the `≤ 4` scans of each of the `m = O(n)` gaps each start on a piece
    /// found by a cursor, solve `O(1)` pieces and step `≤ 12` leaves
    /// linearly; the hits are ordered by an `O(n)` radix sort
    /// (`sort_f64.rs`); merging and the gap bookkeeping are linear. A scan
    /// whose next root is farther than its near walk is not answered by an
    /// unbounded number of tree searches (`O(log d)` each, the old
    /// `O(n + Σ log dᵢ)`): the scans are done in three batches — the rays'
    /// `δ_E` scans, the gaps' `r_I` scans (`B_U`, `B_L`), then the `r_E`
    /// scans of the gaps that have a `B_U` / `B_L` — and each batch asks the
    /// tree only within a budget of
    /// [`super::piece_table::TREE_NODES_PER_PIECE`] nodes per piece, then
    /// answers the rest of its far queries offline in `O(n + q)`
    /// ([`super::level_batch::LevelBatch`]: pieces and queries radix-sorted
    /// by level, one sweep with deletions; `scan_batch.rs`). Both give the
    /// same leaves, so the same subdivision bit for bit (the online route
    /// `critical_intervals_online` is the test oracle, for any budget). The
    /// work counters (`f64_work_tests.rs`) pin every term at `≤ c·n` on both
    /// routes (the offline one forced) and the tree's nodes within the
    /// budget; tables of at most [`super::piece_table::BATCH_MIN_PIECES`]
    /// pieces always ask the tree (`O(1)` each at that size).
    /// Single evaluations ([`Self::kind_at`], [`Self::visibility`],
    /// `PushBoundsF64::upper` / `lower` on R-/L-type intervals) still scan
    /// online, `O(log n)` each.
    ///
    /// **Why not an all-nearest-smaller-values stack (Lemma 3.5's "simple
    /// walk").** A monotone stack answers "the next piece of `f` after `p`
    /// reaching level `x`" in amortised `O(1)` when `x` is the level of the
    /// element being pushed (the same function): every entry a query skips
    /// is shadowed by it and popped. The scans here are across functions at
    /// levels the stack does not hold: a gap at `ψ` asks where `r_I` and
    /// `r_E` reach `δ_E(ψ)`, a ray from a maximum of `r_I` asks where `δ_E`
    /// reaches `|v|`. A skipped entry is not shadowed for the next query (a
    /// later ray from a higher maximum passes over the lower one and may
    /// stop at an entry the lower ray skipped), and `B_U(ψ)` can move to
    /// another `r_I` piece inside a gap without any candidate there (when
    /// `δ_E` dips below the level in between, the gap is not R-type either
    /// way), so each gap's `B_U` is a search of `δ_E(ψ)` among the levels of
    /// `r_I`'s visible staircase — `Ω(log n)` comparisons per gap *online*.
    /// Offline the order of the queries is free: sorted by level, the
    /// pieces a level excludes are deleted once for all later queries, and
    /// each query is one successor lookup — linear in total. The paper's
    /// linear walk derives the types from the candidate events instead
    /// (which ray produced each endpoint) and never computes a per-gap
    /// `B_U`; this path keeps the per-gap derivation from the definitions
    /// because its bit-for-bit oracles (`critical_intervals_per_gap`) and
    /// the exact path's agreement tests rest on it, and an event-typed route
    /// would need its own near-tie rules (candidates closer than
    /// [`ANGLE_EPS`] merge).
    pub fn critical_intervals(&self) -> CriticalF64 {
        let c = self.candidate_endpoints();
        self.classify_batched(&c)
    }

    /// Classify S¹ given the sorted, deduplicated candidates `c`: the gaps
    /// in angular order, each at its midpoint `ψ` by the definitions
    /// (Lemma 3.1, Observation 3.2, §3.2) exactly as [`Self::kind_at`] — the
    /// same f64 values and comparisons, so the same type — with these
    /// savings:
    ///
    /// * the pieces of `r_I`, `r_E`, `δ_E` holding `ψ` and the start pieces
    ///   of the four scans are tracked by cursors that advance with the
    ///   midpoints (a cursor that would move back searches), not searched
    ///   per gap;
    /// * the scans are batched: first `B_U(ψ)`, `B_L(ψ)` of every p-stable
    ///   gap (one [`ScanBatch`] of `r_I`), then the `r_E` scans (one batch);
    /// * a scan that cannot decide the type is skipped: no `B_U(ψ)` means
    ///   not R-type whatever `r_E` does;
    /// * the `r_E` scan only has to say whether `r_E` meets the level before
    ///   `B_U(ψ)` (R-type iff `B_U ≤` that hit), so it is limited to
    ///   `|B_U − ψ| + 10⁻⁹`: it returns the same hit when there is one that
    ///   near and otherwise `None`, and both give the same comparison
    ///   (`None` means the first hit `e`, if any, is beyond `B_U + 10⁻⁹`,
    ///   where `B_U ≤ e` holds). Mirror for `B_L` and L-type.
    ///
    /// Why a per-gap scan is still needed (the monotonicity the sweep may
    /// and may not rely on, Lemmas 3.1–3.5): between consecutive gaps the
    /// level `d = δ_E(ψ)` moves up or down. If `ψ < ψ′ < B_U(ψ)` and
    /// `d′ ≥ d` then `r_I < d ≤ d′` on `(ψ′, B_U(ψ))`, so `B_U(ψ′) ≥ B_U(ψ)`,
    /// while the first `r_E`-hit moves the other way (`E_U(ψ′) ≤ E_U(ψ)`,
    /// `r_E(E_U(ψ)) = d ≤ d′`); for `d′ ≤ d` both reverse. Either way one of
    /// the two hits moves towards the other, so the type of the next gap is
    /// not implied by the previous one and each gap is decided by its own
    /// scans.
    fn classify_batched(&self, c: &[f64]) -> CriticalF64 {
        let mids = gap_midpoints(c);
        let mut cur = SweepCursors::default();
        let mut kinds: Vec<CriticalKind> = Vec::with_capacity(mids.len());
        let (si, so) = (
            self.piece_starts(Func::RInner),
            self.piece_starts(Func::ROuter),
        );
        // The p-stable gaps: (gap, ψ, d, wrap(ψ + 10⁻¹³), wrap(ψ − 10⁻¹³)).
        let mut stable: Vec<(usize, f64, f64, f64, f64)> = Vec::new();
        let mut ri = ScanBatch::new(self, Func::RInner, 2 * mids.len());
        for (g, &t) in mids.iter().enumerate() {
            let w = wrap(t);
            let d = self.delta_outer_at(t, cur.delta.at(self.piece_starts(Func::DeltaOuter), w));
            if self.below_r_inner_at(d, t, cur.r_inner.at(si, w)) {
                let k = cur.r_outer.at(so, w);
                kinds.push(if self.r_outer_increasing_at(t, k) {
                    CriticalKind::CwUnstable
                } else {
                    CriticalKind::CcwUnstable
                });
                continue;
            }
            kinds.push(CriticalKind::N);
            let (wf, wb) = (wrap(t + 1e-13), wrap(t - 1e-13));
            ri.push(t, d, true, FULL_TURN, Some(cur.ri_fw.at(si, wf)));
            ri.push(t, d, false, FULL_TURN, Some(cur.ri_bw.at(si, wb)));
            stable.push((g, t, d, wf, wb));
        }
        let b = ri.finish();
        let mut ro = ScanBatch::new(self, Func::ROuter, 2 * stable.len());
        // Per p-stable gap: the r_E scans' indices (when B_U / B_L exist).
        let mut slots: Vec<(Option<usize>, Option<usize>)> = Vec::with_capacity(stable.len());
        for (s, &(_, t, d, wf, wb)) in stable.iter().enumerate() {
            let up = b[2 * s].map(|bu| {
                let limit = ((bu - t) + 1e-9).min(FULL_TURN);
                ro.push(t, d, true, limit, Some(cur.ro_fw.at(so, wf)))
            });
            let lo = b[2 * s + 1].map(|bl| {
                let limit = ((t - bl) + 1e-9).min(FULL_TURN);
                ro.push(t, d, false, limit, Some(cur.ro_bw.at(so, wb)))
            });
            slots.push((up, lo));
        }
        let e = ro.finish();
        for (s, &(g, ..)) in stable.iter().enumerate() {
            let (up, lo) = slots[s];
            let is_r = match (b[2 * s], up) {
                (Some(bu), Some(k)) => e[k].is_none_or(|e| bu <= e),
                _ => false,
            };
            let is_l = match (b[2 * s + 1], lo) {
                (Some(bl), Some(k)) => e[k].is_none_or(|e| bl >= e),
                _ => false,
            };
            kinds[g] = match (is_r, is_l) {
                (true, true) => CriticalKind::RL,
                (true, false) => CriticalKind::R,
                (false, true) => CriticalKind::L,
                (false, false) => CriticalKind::N,
            };
        }
        let mut it = kinds.into_iter();
        merge_gaps(c, |_| it.next().unwrap_or(CriticalKind::N))
    }
}

/// The midpoints [`merge_gaps`] classifies, in its order: `0` when there is
/// no candidate, else `(c[k] + c[k+1]) / 2` and the wrapping gap last.
fn gap_midpoints(c: &[f64]) -> Vec<f64> {
    let m = c.len();
    if m == 0 {
        return vec![0.0];
    }
    (0..m)
        .map(|k| {
            let hi = if k + 1 < m { c[k + 1] } else { c[0] + TAU };
            0.5 * (c[k] + hi)
        })
        .collect()
}

/// Partition points of the sweep's midpoints (and of the scans' probes
/// `ψ ± 10⁻¹³`) among the piece starts of `r_I`, `r_E`, `δ_E`.
#[derive(Default)]
struct SweepCursors {
    delta: StartCursor,
    r_inner: StartCursor,
    r_outer: StartCursor,
    ri_fw: StartCursor,
    ri_bw: StartCursor,
    ro_fw: StartCursor,
    ro_bw: StartCursor,
}

/// `starts.partition_point(|s| s ≤ w)` for a sequence of queries `w`:
/// advanced from the last answer while `w` does not decrease (amortised
/// `O(1)` over a sweep), searched afresh when it does.
struct StartCursor {
    k: usize,
    last: f64,
}

impl Default for StartCursor {
    fn default() -> Self {
        StartCursor {
            k: 0,
            last: f64::NEG_INFINITY,
        }
    }
}

impl StartCursor {
    fn at(&mut self, starts: &[f64], w: f64) -> usize {
        if w >= self.last {
            while self.k < starts.len() && starts[self.k] <= w {
                self.k += 1;
            }
        } else {
            self.k = starts.partition_point(|&s| s <= w);
        }
        self.last = w;
        self.k
    }
}

/// The `total_cmp`-sorted union (with repeats) of two sorted slices: the
/// same sequence as sorting their concatenation (`total_cmp`-equal values
/// are the same bits).
fn merge_sorted(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        if a[i].total_cmp(&b[j]).is_le() {
            out.push(a[i]);
            i += 1;
        } else {
            out.push(b[j]);
            j += 1;
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

/// `x.rem_euclid(2π)` for `x ∈ (−2π, 2π)` (same value, no `fmod`).
fn turn_positive(x: f64) -> f64 {
    if x < 0.0 { x + TAU } else { x }
}

/// The subdivision from the sorted candidates `c` and the type of each gap
/// at its midpoint (`kind`, called in angular order): equal neighbours
/// merged, the wrapping interval last, one interval of one type over the
/// whole turn when there is no candidate.
fn merge_gaps(c: &[f64], mut kind: impl FnMut(f64) -> CriticalKind) -> CriticalF64 {
    if c.is_empty() {
        return CriticalF64 {
            intervals: vec![CriticalIntervalF64 {
                lo: 0.0,
                hi: TAU,
                kind: kind(0.0),
            }],
        };
    }
    let mut gaps: Vec<CriticalIntervalF64> = Vec::with_capacity(c.len());
    let m = c.len();
    for k in 0..m {
        let lo = c[k];
        let hi = if k + 1 < m { c[k + 1] } else { c[0] + TAU };
        let kd = kind(0.5 * (lo + hi));
        match gaps.last_mut() {
            Some(g) if g.kind == kd => g.hi = hi,
            _ => gaps.push(CriticalIntervalF64 { lo, hi, kind: kd }),
        }
    }
    if gaps.len() > 1 && gaps[0].kind == gaps[gaps.len() - 1].kind {
        let last = gaps.pop().unwrap_or(gaps[0]);
        // Keep lo in [0, 2π): the merged interval goes last.
        let first = gaps.remove(0);
        gaps.push(CriticalIntervalF64 {
            lo: last.lo,
            hi: first.hi + TAU,
            kind: first.kind,
        });
    }
    if gaps.len() == 1 {
        gaps[0].hi = gaps[0].lo + TAU;
    }
    CriticalF64 { intervals: gaps }
}

impl CriticalF64 {
    /// Index of the interval containing `θ` (ties go to the interval on the
    /// right). Binary search on the left ends (ascending; the last interval
    /// may wrap past `2π`), `O(log m)`.
    pub fn locate(&self, theta: f64) -> usize {
        let t = wrap(theta);
        let m = self.intervals.len();
        let k = self.intervals.partition_point(|iv| iv.lo <= t);
        let cand = if k == 0 { m.saturating_sub(1) } else { k - 1 };
        if let Some(iv) = self.intervals.get(cand)
            && [t, t + TAU].iter().any(|&s| s >= iv.lo && s < iv.hi)
        {
            return cand;
        }
        self.locate_linear(theta)
    }

    /// The linear scan behind [`Self::locate`] (fallback and test oracle).
    pub(crate) fn locate_linear(&self, theta: f64) -> usize {
        let t = wrap(theta);
        for (k, iv) in self.intervals.iter().enumerate() {
            for s in [t, t + TAU] {
                if s >= iv.lo && s < iv.hi {
                    return k;
                }
            }
        }
        0
    }

    /// The unstable intervals, as `(lo, hi, kind)`.
    pub fn unstable(&self) -> Vec<CriticalIntervalF64> {
        self.intervals
            .iter()
            .copied()
            .filter(|i| i.kind.is_unstable())
            .collect()
    }
}
