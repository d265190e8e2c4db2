//! The bounding functions of a toleranced part in f64 (paper §2.2–§2.3):
//! `r_I` and `r_E` (radius functions of `P_I`, `P_E` about the origin) and
//! `δ_E` (distance function of `P_E`), as piecewise closed forms
//!
//! * `r_X(θ) = d_i cos(θ − θ_i)` on the normal cone of vertex `i` (Lemma 4.7),
//! * `δ_E(θ) = h_j / cos(θ − θ'_j)` on the angular range of edge `j`,
//!
//! and the horizontal-visibility scans of §3.2 ("first angle after θ where
//! the graph of f reaches the level d"): one at a time in `O(log n)`
//! ([`ZoneF64::first_hit`], the level tree), or in batches in `O(n + q)`
//! for `q` scans (`scan_batch.rs`, the offline level searches; the same
//! answers). Untrusted fast path: decisions here
//! use f64 with the tolerance [`ANGLE_EPS`]; the exact path is
//! [`super::critical_exact`].

use std::f64::consts::TAU;

#[cfg(test)]
use super::piece_table::Piece;
use super::piece_table::PieceTable;
use super::sort_f64::sort_total;

/// The pre-shortcut scans kept as test oracles.
#[cfg(test)]
#[path = "zone_f64_oracles.rs"]
mod oracles;
use crate::exact::Rational;
use crate::io::toleranced_part::TolerancedPart;

/// Angles closer than this (radians) are treated as equal by the f64 path.
pub const ANGLE_EPS: f64 = 1e-12;

/// The reach of an unrestricted visibility scan: one turn and a margin.
pub(crate) const FULL_TURN: f64 = TAU + 1e-9;

/// `x` reduced to `[0, 2π)`.
pub fn wrap(x: f64) -> f64 {
    // Fast paths with the same result as `rem_euclid` (which calls fmod):
    // on [0, 2π) it is `x`; on [2π, 4π) the exact remainder is `x − 2π`,
    // exact by Sterbenz's lemma; on [−2π, 0) `rem_euclid` returns the
    // rounded `x + 2π` (−2π itself goes to fmod: it gives −0).
    let r = if (0.0..TAU).contains(&x) {
        x
    } else if (TAU..2.0 * TAU).contains(&x) {
        x - TAU
    } else if x > -TAU && x < 0.0 {
        x + TAU
    } else {
        x.rem_euclid(TAU)
    };
    if r >= TAU { 0.0 } else { r }
}

/// Which bounding function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Func {
    /// `r_I`.
    RInner,
    /// `r_E`.
    ROuter,
    /// `δ_E`.
    DeltaOuter,
}

/// A convex polygon about the origin with its normal-cone table (f64).
#[derive(Clone, Debug)]
pub struct ConvexF64 {
    /// Vertices, counter-clockwise.
    pub v: Vec<[f64; 2]>,
    /// `normal[i]`: outward normal angle of edge `v[i] → v[i+1]`, in `[0, 2π)`.
    pub normal: Vec<f64>,
    /// `dist[i]`: distance from the origin to the line of edge `i`.
    pub dist: Vec<f64>,
    /// `vangle[i]`: direction of vertex `i` from the origin, in `[0, 2π)`.
    pub vangle: Vec<f64>,
    /// `vnorm[i]`: `|v[i]|`.
    pub vnorm: Vec<f64>,
    /// Edge indices sorted by normal angle.
    pub(super) by_normal: Vec<usize>,
    /// Vertex indices sorted by vertex angle.
    pub(super) by_vangle: Vec<usize>,
}

impl ConvexF64 {
    /// From counter-clockwise vertices with the origin strictly inside.
    pub fn new(v: Vec<[f64; 2]>) -> ConvexF64 {
        let n = v.len();
        let mut normal = Vec::with_capacity(n);
        let mut dist = Vec::with_capacity(n);
        for i in 0..n {
            let (a, b) = (v[i], v[(i + 1) % n]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let (nx, ny) = (ey, -ex);
            let l = nx.hypot(ny);
            normal.push(wrap(ny.atan2(nx)));
            dist.push((nx * a[0] + ny * a[1]) / l);
        }
        let vangle: Vec<f64> = v.iter().map(|p| wrap(p[1].atan2(p[0]))).collect();
        let vnorm: Vec<f64> = v.iter().map(|p| p[0].hypot(p[1])).collect();
        let by_normal = cyclic_order(&normal);
        let by_vangle = cyclic_order(&vangle);
        ConvexF64 {
            v,
            normal,
            dist,
            vangle,
            vnorm,
            by_normal,
            by_vangle,
        }
    }

    /// The vertex whose normal cone contains `θ` (the contact vertex of the
    /// supporting line with normal `θ`).
    pub fn support_vertex(&self, theta: f64) -> usize {
        let t = wrap(theta);
        let n = self.v.len();
        // Last edge (by normal) with normal ≤ t: its end vertex is active.
        let k = self.by_normal.partition_point(|&e| self.normal[e] <= t);
        let e = self.by_normal[(k + n - 1) % n];
        (e + 1) % n
    }

    /// The edge hit by the ray from the origin at direction `θ`.
    pub fn ray_edge(&self, theta: f64) -> usize {
        let t = wrap(theta);
        let n = self.v.len();
        let k = self.by_vangle.partition_point(|&i| self.vangle[i] <= t);
        self.by_vangle[(k + n - 1) % n]
    }

    /// Radius function (support function) at `θ`.
    pub fn radius(&self, theta: f64) -> f64 {
        let i = self.support_vertex(theta);
        self.vnorm[i] * (theta - self.vangle[i]).cos()
    }

    /// Distance function at `θ`.
    pub fn distance(&self, theta: f64) -> f64 {
        let j = self.ray_edge(theta);
        self.dist[j] / (theta - self.normal[j]).cos()
    }

    /// [`Self::support_vertex`] given the partition point `k` of
    /// `wrap(θ)` among the sorted edge normals.
    fn support_vertex_at(&self, k: usize) -> usize {
        let n = self.v.len();
        (self.by_normal[(k + n - 1) % n] + 1) % n
    }

    /// [`Self::ray_edge`] given the partition point `k` of `wrap(θ)` among
    /// the sorted vertex directions.
    fn ray_edge_at(&self, k: usize) -> usize {
        let n = self.v.len();
        self.by_vangle[(k + n - 1) % n]
    }

    /// Breakpoints of the radius function (edge normals), sorted.
    pub fn radius_breaks(&self) -> Vec<f64> {
        self.by_normal.iter().map(|&e| self.normal[e]).collect()
    }

    /// Breakpoints of the distance function (vertex directions), sorted.
    pub fn distance_breaks(&self) -> Vec<f64> {
        self.by_vangle.iter().map(|&i| self.vangle[i]).collect()
    }
}

/// The indices of `vals` sorted by value (`total_cmp`, ties in index
/// order). For a convex polygon about an interior origin the edge normals
/// and vertex directions are cyclically increasing, so the order is the
/// rotation starting at the first minimum — checked in `O(n)`; anything
/// else (an unvalidated ring) falls back to the sort, same result.
fn cyclic_order(vals: &[f64]) -> Vec<usize> {
    let n = vals.len();
    let Some(s) = (0..n).min_by(|&a, &b| vals[a].total_cmp(&vals[b])) else {
        return Vec::new();
    };
    let ord: Vec<usize> = (s..n).chain(0..s).collect();
    if ord
        .windows(2)
        .all(|w| vals[w[0]].total_cmp(&vals[w[1]]).is_lt())
    {
        return ord;
    }
    let mut o: Vec<usize> = (0..n).collect();
    o.sort_by(|&a, &b| vals[a].total_cmp(&vals[b]));
    o
}

/// `x` rounded to the nearest f64, as [`Rational::to_f64`] (dashu's
/// correctly rounded conversion, ties to even) — bit for bit: when the
/// reduced numerator and denominator are both at most `2^53` in magnitude
/// they are exact f64 values and one IEEE division rounds their exact
/// quotient to nearest (no subnormal: the quotient is `0` or `≥ 2^-53`);
/// anything larger goes through `to_f64`. Part coordinates on a `2^-k`
/// grid or with small denominators (every generated and parsed part here)
/// take the division, a few instructions instead of a big-integer
/// conversion per coordinate.
pub(crate) fn coord_f64(x: &Rational) -> f64 {
    const EXACT: u64 = 1 << 53;
    if let (Ok(n), Ok(d)) = (i64::try_from(x.numer()), u64::try_from(x.denom()))
        && n.unsigned_abs() <= EXACT
        && d <= EXACT
    {
        return n as f64 / d as f64;
    }
    x.to_f64()
}

/// `r_I`, `r_E`, `δ_E` of a toleranced part (f64).
#[derive(Clone, Debug)]
pub struct ZoneF64 {
    /// `P_I`.
    pub inner: ConvexF64,
    /// `P_E`.
    pub outer: ConvexF64,
    /// Piece tables of `r_I`, `r_E`, `δ_E` (in [`Func`] order) with their
    /// level-search trees.
    tables: [PieceTable; 3],
}

impl ZoneF64 {
    /// From a validated toleranced part.
    pub fn new(part: &TolerancedPart) -> ZoneF64 {
        let f = |r: &[crate::geom::QPoint]| -> Vec<[f64; 2]> {
            r.iter()
                .map(|p| [coord_f64(&p.x), coord_f64(&p.y)])
                .collect()
        };
        ZoneF64::from_rings(f(&part.inner), f(&part.outer))
    }

    /// From f64 vertex rings (counter-clockwise, origin strictly inside
    /// `inner ⊂ outer`; not validated — for benchmarks and tests that skip
    /// the exact validation of [`TolerancedPart::new`]).
    pub fn from_rings(inner: Vec<[f64; 2]>, outer: Vec<[f64; 2]>) -> ZoneF64 {
        let inner = ConvexF64::new(inner);
        let outer = ConvexF64::new(outer);
        let tables = [
            PieceTable::new(&inner, false),
            PieceTable::new(&outer, false),
            PieceTable::new(&outer, true),
        ];
        ZoneF64 {
            inner,
            outer,
            tables,
        }
    }

    /// The zone with an offline level batch on every table, whatever its
    /// size (tests: the batched route on parts below the small-`n` cut).
    #[cfg(test)]
    pub(crate) fn with_forced_batches(mut self) -> ZoneF64 {
        for t in &mut self.tables {
            t.force_batch();
        }
        self
    }

    /// The zone with every table's batch enabled and this tree budget per
    /// batch (tests: any split between the tree and the offline answer).
    #[cfg(test)]
    pub(crate) fn with_tree_budget(mut self, nodes: usize) -> ZoneF64 {
        for t in &mut self.tables {
            t.force_batch();
            t.set_tree_budget(nodes);
        }
        self
    }

    pub(super) fn table(&self, f: Func) -> &PieceTable {
        match f {
            Func::RInner => &self.tables[0],
            Func::ROuter => &self.tables[1],
            Func::DeltaOuter => &self.tables[2],
        }
    }

    /// `r_I(θ)`.
    pub fn r_inner(&self, t: f64) -> f64 {
        self.inner.radius(t)
    }

    /// `r_E(θ)`.
    pub fn r_outer(&self, t: f64) -> f64 {
        self.outer.radius(t)
    }

    /// `δ_E(θ)`.
    pub fn delta_outer(&self, t: f64) -> f64 {
        self.outer.distance(t)
    }

    /// Evaluate `f` at `θ`.
    pub fn eval(&self, f: Func, t: f64) -> f64 {
        match f {
            Func::RInner => self.r_inner(t),
            Func::ROuter => self.r_outer(t),
            Func::DeltaOuter => self.delta_outer(t),
        }
    }

    /// `r_I(θ)` given the partition point `k` of `wrap(θ)` in
    /// [`Self::piece_starts`]`(Func::RInner)` (the same value as [`Self::r_inner`]).
    pub(crate) fn r_inner_at(&self, t: f64, k: usize) -> f64 {
        let i = self.inner.support_vertex_at(k);
        self.inner.vnorm[i] * (t - self.inner.vangle[i]).cos()
    }

    /// `δ_E(θ)` given the partition point `k` of `wrap(θ)` in
    /// [`Self::piece_starts`]`(Func::DeltaOuter)` (the same value as [`Self::delta_outer`]).
    pub(crate) fn delta_outer_at(&self, t: f64, k: usize) -> f64 {
        let j = self.outer.ray_edge_at(k);
        self.outer.dist[j] / (t - self.outer.normal[j]).cos()
    }

    /// `δ < r_I(θ)` given the partition point `k` of `wrap(θ)` in
    /// [`Self::piece_starts`]`(Func::RInner)` — the same answer as comparing
    /// with [`Self::r_inner_at`], without its `cos` when `δ` is outside the
    /// piece's stored bounds (they enclose every value the closed form takes
    /// on the piece, with a `10⁻⁹` margin over its rounding).
    pub(crate) fn below_r_inner_at(&self, delta: f64, t: f64, k: usize) -> bool {
        let tab = &self.tables[0];
        let n = tab.pieces.len();
        let piece = (k + n - 1) % n;
        if delta < tab.mins[piece] {
            return true;
        }
        if delta > tab.maxs[piece] {
            return false;
        }
        delta < self.r_inner_at(t, k)
    }

    /// [`Self::r_outer_increasing`] given the partition point `k` of
    /// `wrap(θ)` in [`Self::piece_starts`]`(Func::ROuter)`.
    ///
    /// The test is the sign of `cos θ·p_y − sin θ·p_x = |p| sin(∠p − θ)` for
    /// the contact vertex `p`: when the stored direction `∠p` is more than
    /// `10⁻⁹` away from `θ` and from `θ + π` the sign is that of the sine
    /// (both sides are within ~`10⁻¹⁵|p|` of the exact value), so the
    /// products are only evaluated — as in [`Self::r_outer_increasing`] —
    /// near those two directions.
    pub(crate) fn r_outer_increasing_at(&self, t: f64, k: usize) -> bool {
        let i = self.outer.support_vertex_at(k);
        let dl = wrap(self.outer.vangle[i] - t);
        let half = std::f64::consts::PI;
        if dl > 1e-9 && dl < half - 1e-9 {
            return true;
        }
        if dl > half + 1e-9 && dl < TAU - 1e-9 {
            return false;
        }
        let p = self.outer.v[i];
        t.cos() * p[1] - t.sin() * p[0] > 0.0
    }

    /// `true` when `r_E` is increasing at `θ` (the contact vertex of `P_E`
    /// lies counter-clockwise of the ray).
    pub fn r_outer_increasing(&self, t: f64) -> bool {
        let i = self.outer.support_vertex(t);
        let p = self.outer.v[i];
        t.cos() * p[1] - t.sin() * p[0] > 0.0
    }

    /// The first angle `θ' > θ` (`forward`) or `θ' < θ` (backward), within
    /// one full turn, where `f(θ') = level`; `None` if there is none.
    /// Angles are lifted (returned relative to `θ`, not reduced).
    ///
    /// `O(log n)` (a single evaluation, online): after the piece containing
    /// `θ`, the sign of `f − level` at the piece end says whether the next
    /// root is in the first piece whose minimum drops to `level` or whose
    /// maximum rises to it, and the [`super::level_search::LevelTree`] finds that piece (see
    /// [`super::level_search`]). Many scans at once (the classification,
    /// the push bounds) go through `scan_batch.rs` instead: the same walk
    /// ([`Self::scan_begin`] / `PieceTable::walk`), the tree's queries
    /// answered offline for the whole batch, `O(n + q)` in total.
    pub fn first_hit(&self, f: Func, theta: f64, level: f64, forward: bool) -> Option<f64> {
        self.first_hit_within(f, theta, level, forward, FULL_TURN, None)
    }

    /// [`Self::first_hit`] restricted to hits at most `limit` from `θ`
    /// (`None` if the first hit is farther), optionally told the
    /// partition point `start` of `wrap(θ ± 10⁻¹³)` among the piece starts
    /// (a sweep over increasing `θ` tracks it instead of searching).
    ///
    /// **The answer is the solution [`Piece::solve`] returns on the first
    /// piece, in walk order from the piece containing `θ`, on which it
    /// returns one** (or `None` past `limit`). Whatever route the walk takes
    /// it never passes over such a piece: a piece holding a root of
    /// `f = level` has `min ≤ level ≤ max`, so it satisfies both leaf tests
    /// of the [`super::level_search::LevelTree`] (whichever side the piece-end sign picks) and
    /// the range pre-test below (the stored bounds are conservative and
    /// widened by `10⁻⁹(1 + |x|)`, far above the `10⁻¹⁵` slack of `solve`).
    /// So the shortcuts — no `solve` (no `acos`) on a piece whose range
    /// misses `level`, the piece-end sign read from the values computed once
    /// in the table (not a `cos` of the lifted end), stopping before the
    /// tree search when the next piece already starts beyond `limit` — change
    /// the work, never the result: bit for bit the walk that solves every
    /// visited piece (`first_hit_reference`, the test oracle).
    pub(crate) fn first_hit_within(
        &self,
        f: Func,
        theta: f64,
        level: f64,
        forward: bool,
        limit: f64,
        start: Option<usize>,
    ) -> Option<f64> {
        let (ctx, walk) = self.scan_begin(f, theta, level, forward, limit, start);
        self.table(f).finish_online(&ctx, walk)
    }

    /// The starts of `f`'s pieces, ascending: the partition point of
    /// `wrap(θ ± 10⁻¹³)` in them is the `start` of [`Self::first_hit_within`]
    /// (a sweep advances a cursor over them instead of searching).
    pub(crate) fn piece_starts(&self, f: Func) -> &[f64] {
        &self.table(f).starts
    }

    /// Every angle in `[0, 2π)` where `δ_E = r_I` (the unstable-interval
    /// endpoints of Lemma 3.1), sorted.
    ///
    /// One sweep: the breakpoints of `r_I` (edge normals of `P_I`) and of
    /// `δ_E` (vertex directions of `P_E`), each already in angular order, are
    /// merged (not sorted), and the pieces active on each gap are tracked by
    /// two pointers advancing with the sweep (not searched per gap); only
    /// the wrapping last gap uses the `O(log n)` lookups. `O(n)`.
    pub fn delta_equals_r_inner(&self) -> Vec<f64> {
        let (ci, co) = (&self.inner, &self.outer);
        let (ni, no) = (ci.by_normal.len(), co.by_vangle.len());
        let rb = |a: usize| ci.normal[ci.by_normal[a]];
        let db = |b: usize| co.vangle[co.by_vangle[b]];
        let mut breaks: Vec<f64> = Vec::with_capacity(ni + no);
        let (mut a, mut b) = (0, 0);
        while a < ni || b < no {
            if b >= no || (a < ni && rb(a).total_cmp(&db(b)).is_le()) {
                breaks.push(rb(a));
                a += 1;
            } else {
                breaks.push(db(b));
                b += 1;
            }
        }
        breaks.dedup_by(|a, b| (*a - *b).abs() < ANGLE_EPS);
        let mut out = Vec::new();
        let m = breaks.len();
        // Sweep pointers: entries of by_normal / by_vangle that are ≤ mid.
        let (mut ka, mut kb) = (0usize, 0usize);
        for k in 0..m {
            let lo = breaks[k];
            let hi = if k + 1 < m {
                breaks[k + 1]
            } else {
                breaks[0] + TAU
            };
            let mid = 0.5 * (lo + hi);
            let (i, j) = if k + 1 < m && ni > 0 && no > 0 {
                // mid ∈ [0, 2π): the same partition points as
                // support_vertex / ray_edge, found by advancing.
                while ka < ni && rb(ka) <= mid {
                    ka += 1;
                }
                while kb < no && db(kb) <= mid {
                    kb += 1;
                }
                (
                    (ci.by_normal[(ka + ni - 1) % ni] + 1) % ni,
                    co.by_vangle[(kb + no - 1) % no],
                )
            } else {
                (ci.support_vertex(mid), co.ray_edge(mid))
            };
            let (a, ta) = (self.inner.vnorm[i], self.inner.vangle[i]);
            let (h, tn) = (self.outer.dist[j], self.outer.normal[j]);
            // a cos(θ−ta) cos(θ−tn) = h  ⇔  cos(2θ − ta − tn) = 2h/a − cos(tn − ta)
            let c = 2.0 * h / a - (tn - ta).cos();
            if c.abs() > 1.0 {
                continue;
            }
            let w = c.acos();
            for s in [(ta + tn + w) * 0.5, (ta + tn - w) * 0.5] {
                for k2 in -3..=3 {
                    let s = s + f64::from(k2) * std::f64::consts::PI;
                    if s >= lo - 1e-15 && s < hi - 1e-15 {
                        out.push(wrap(s));
                    }
                }
            }
        }
        sort_total(&mut out);
        out.dedup_by(|a, b| (*a - *b).abs() < ANGLE_EPS);
        out
    }
}
