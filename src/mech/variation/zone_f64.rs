//! The bounding functions of a toleranced part in f64 (paper §2.2–§2.3):
//! `r_I` and `r_E` (radius functions of `P_I`, `P_E` about the origin) and
//! `δ_E` (distance function of `P_E`), as piecewise closed forms
//!
//! * `r_X(θ) = d_i cos(θ − θ_i)` on the normal cone of vertex `i` (Lemma 4.7),
//! * `δ_E(θ) = h_j / cos(θ − θ'_j)` on the angular range of edge `j`,
//!
//! and the horizontal-visibility scans of §3.2 ("first angle after θ where
//! the graph of f reaches the level d"). Untrusted fast path: decisions here
//! use f64 with the tolerance [`ANGLE_EPS`]; the exact path is
//! [`super::critical_exact`].

use std::f64::consts::TAU;

use super::level_search::LevelTree;
use crate::io::toleranced_part::TolerancedPart;

/// Angles closer than this (radians) are treated as equal by the f64 path.
pub const ANGLE_EPS: f64 = 1e-12;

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
    by_normal: Vec<usize>,
    /// Vertex indices sorted by vertex angle.
    by_vangle: Vec<usize>,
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
    let ord: Vec<usize> = (0..n).map(|k| (s + k) % n).collect();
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

/// The pieces of one bounding function over one turn, in ccw order from the
/// smallest breakpoint in `[0, 2π)`, and the [`LevelTree`] over them.
#[derive(Clone, Debug)]
struct PieceTable {
    pieces: Vec<Piece>,
    starts: Vec<f64>,
    /// Per piece: the widened lower bound of its minimum (the tree's leaves).
    mins: Vec<f64>,
    /// Per piece: the widened upper bound of its maximum.
    maxs: Vec<f64>,
    tree: LevelTree,
}

/// Leaves a level search scans one by one before asking the tree: most
/// hits of the classification are a few pieces away, where the linear scan
/// is cheaper than a root-to-leaf descent (same predicate, same answer).
const NEAR_SCAN: usize = 12;

impl PieceTable {
    /// Radius pieces of `c` (`secant = false`) or distance pieces (`true`).
    fn new(c: &ConvexF64, secant: bool) -> PieceTable {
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
            pieces.push(if secant {
                Piece {
                    lo,
                    hi,
                    amp: c.dist[e],
                    phase: c.normal[e],
                    secant,
                }
            } else {
                let i = (e + 1) % n;
                Piece {
                    lo,
                    hi,
                    amp: c.vnorm[i],
                    phase: c.vangle[i],
                    secant,
                }
            });
        }
        let widen = |x: f64| 1e-9 * (1.0 + x.abs());
        let (mut mins, mut maxs) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for p in &pieces {
            let (a, b) = (p.value(p.lo), p.value(p.hi));
            let ph = p.phase + ((p.lo - p.phase) / TAU).ceil() * TAU;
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
            pieces,
            starts,
            mins,
            maxs,
        }
    }

    /// The leaf predicate of the [`LevelTree`]: piece `idx mod n` may reach
    /// `x` from above (`below`) or from below.
    fn may_reach(&self, idx: usize, x: f64, below: bool) -> bool {
        let k = idx % self.pieces.len();
        if below {
            self.mins[k] <= x
        } else {
            self.maxs[k] >= x
        }
    }

    /// The first leaf in `[a, b]` satisfying [`Self::may_reach`] (the
    /// [`LevelTree::first`] answer): [`NEAR_SCAN`] leaves linearly, then the tree.
    fn first_leaf(&self, a: usize, b: usize, x: f64, below: bool) -> Option<usize> {
        let near = b.min(a.saturating_add(NEAR_SCAN - 1));
        if let Some(j) = (a..=near).find(|&j| self.may_reach(j, x, below)) {
            return Some(j);
        }
        if near >= b {
            return None;
        }
        self.tree.first(near + 1, b, x, below)
    }

    /// The last leaf in `[0, b]` satisfying [`Self::may_reach`] (the
    /// [`LevelTree::last`] answer), scanning [`NEAR_SCAN`] leaves first.
    fn last_leaf(&self, b: usize, x: f64, below: bool) -> Option<usize> {
        let near = b.saturating_sub(NEAR_SCAN - 1);
        if let Some(j) = (near..=b).rev().find(|&j| self.may_reach(j, x, below)) {
            return Some(j);
        }
        if near == 0 {
            return None;
        }
        self.tree.last(0, near - 1, x, below)
    }

    /// The piece at tree index `idx` lifted by `base + 2π (⌊idx/n⌋ − 2)`.
    fn lifted(&self, idx: usize, base: f64) -> Piece {
        let n = self.pieces.len();
        let mut p = self.pieces[idx % n];
        let off = base + TAU * ((idx / n) as f64 - 2.0);
        p.lo += off;
        p.hi += off;
        p
    }
}

/// One piece of a bounding function on `[lo, hi]` (lifted angles):
/// `A cos(θ − α)` (radius) or `A / cos(θ − α)` (distance).
#[derive(Clone, Copy, Debug)]
struct Piece {
    lo: f64,
    hi: f64,
    amp: f64,
    phase: f64,
    secant: bool,
}

impl Piece {
    /// The closed form at `t`.
    fn value(&self, t: f64) -> f64 {
        if self.secant {
            self.amp / (t - self.phase).cos()
        } else {
            self.amp * (t - self.phase).cos()
        }
    }

    /// The first (forward) or last (backward) solution of `f = level` in
    /// the piece strictly beyond `θ` (by [`ANGLE_EPS`]) and within `limit`.
    fn solve(&self, theta: f64, level: f64, forward: bool, limit: f64) -> Option<f64> {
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
            *s += ((self.lo - *s) / TAU).ceil() * TAU;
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

impl ZoneF64 {
    /// From a validated toleranced part.
    pub fn new(part: &TolerancedPart) -> ZoneF64 {
        let f = |r: &[crate::geom::QPoint]| -> Vec<[f64; 2]> {
            r.iter().map(|p| [p.x.to_f64(), p.y.to_f64()]).collect()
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

    fn table(&self, f: Func) -> &PieceTable {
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
    /// `O(log n)`: after the piece containing `θ`, the sign of `f − level`
    /// at the piece end says whether the next root is in the first piece
    /// whose minimum drops to `level` or whose maximum rises to it, and the
    /// [`LevelTree`] finds that piece (see [`super::level_search`]).
    pub fn first_hit(&self, f: Func, theta: f64, level: f64, forward: bool) -> Option<f64> {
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
        let limit = TAU + 1e-9;
        let tol = 1e-9 * (1.0 + level.abs());
        let mut idx = p0 + 2 * n;
        let top = tab.tree.len() - 1;
        loop {
            let p = tab.lifted(idx, base);
            let near = if forward { p.lo - theta } else { theta - p.hi };
            if near > limit {
                return None;
            }
            if let Some(s) = p.solve(theta, level, forward, limit) {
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
                    tab.first_leaf(idx + 1, top, x, below)
                } else if idx == 0 {
                    None
                } else {
                    tab.last_leaf(idx - 1, x, below)
                }
            };
            match next {
                Some(j) if j <= top => idx = j,
                _ => return None,
            }
        }
    }

    #[cfg(test)]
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
    #[cfg(test)]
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
        out.sort_by(f64::total_cmp);
        out.dedup_by(|a, b| (*a - *b).abs() < ANGLE_EPS);
        out
    }
}

/// Lift the cyclic range `[a, b]` (ccw from `a` to `b`) so that it contains
/// `t ∈ [0, 2π)`: returns `(lo, hi)` with `lo ≤ t ≤ hi`.
#[cfg(test)]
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
