//! The exact path: bounding functions at rational directions, horizontal
//! visibility with exact algebraic hits, and the critical intervals of §3
//! with algebraic endpoints ([`ExactDir`]). Every type and every order is
//! decided exactly; coincident candidate endpoints are merged by exact
//! equality and tangencies of `δ_E` and `r_I` (a double root: `δ_E` touches
//! `r_I` without crossing) are reported, never guessed.
//!
//! Same candidates and same per-gap classification as the f64 path
//! ([`super::critical_f64`]), with these exact primitives:
//!
//! * `r_X(u) = ⟨v,u⟩/‖u‖` in the normal cone of vertex `v`;
//! * `δ_E(u) = c‖u‖/⟨N,u⟩` on the ray range of edge `⟨N,x⟩ = c`;
//! * levels `ℓ` enter only squared (`ℓ²` rational: `|v|²`, `c²/|N|²`, and
//!   `δ_E(m)²` at a rational direction `m`).
//!
//! Files: this one holds the zone, the exact cell tests and the one-query
//! scan [`ZoneExact::first_hit`]; `critical_exact_batch.rs` the
//! classification ([`ZoneExact::critical_intervals`], its complexity
//! statement) with every scan of a round answered offline;
//! `critical_exact_oracle.rs` (tests) the per-gap route it replaced, kept
//! as its oracle.

use std::cmp::Ordering;

use crate::exact::{Dir, Rational, Sign};
use crate::geom::QPoint;
use crate::io::toleranced_part::TolerancedPart;

use super::critical_f64::{CriticalF64, CriticalKind};
use super::exact_dir::{ExactDir, Lifted};
use super::exact_order::sort_cyclic_by_angle;
use super::level_batch::LevelBatch;
use super::level_search::LevelTree;
use super::zone_f64::Func;

#[path = "critical_exact_batch.rs"]
mod batch;
#[cfg(test)]
#[path = "critical_exact_batch_tests.rs"]
mod batch_tests;
#[cfg(test)]
#[path = "critical_exact_oracle.rs"]
mod oracle;
#[cfg(test)]
pub(crate) use batch::ExactWork;
#[path = "push_bounds_exact.rs"]
mod push_bounds;
#[cfg(test)]
#[path = "push_bounds_exact_tests.rs"]
mod push_bounds_tests;
pub use push_bounds::{PushBoundUndecided, UpperBoundExact};

/// Why the exact path cannot decide.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExactVariationError {
    /// A gap between two exact endpoints is too narrow for a rational probe.
    #[error(
        "not certified: the critical interval after {after:.17} rad is narrower than 2^-60 rad; no rational probe direction was found inside it"
    )]
    GapTooNarrow {
        /// Approximate left end.
        after: f64,
    },
    /// A quadratic form vanished identically (a circular arc of P_E/P_I
    /// coincides with a level set), which a polygon cannot produce.
    #[error("not certified: degenerate level set ({what})")]
    DegenerateForm {
        /// Where.
        what: String,
    },
}

/// One piece of a bounding function: `[start, next start)` of the sorted
/// breakpoints, with the active feature (vertex for `r`, edge for `δ`).
#[derive(Clone, Debug)]
struct Cell {
    start: Dir,
    end: Dir,
    exact_start: ExactDir,
    feature: usize,
}

/// `P_I`, `P_E` with exact piece tables.
#[derive(Clone, Debug)]
pub struct ZoneExact {
    /// `P_I` vertices (origin at 0, ccw).
    pub inner: Vec<QPoint>,
    /// `P_E` vertices.
    pub outer: Vec<QPoint>,
    /// Outward (non-unit) normal of `P_E` edge `j` (`v_j → v_{j+1}`).
    pub outer_normal: Vec<QPoint>,
    /// `c_j = ⟨N_j, v_j⟩ > 0`.
    pub outer_c: Vec<Rational>,
    r_inner: Vec<Cell>,
    r_outer: Vec<Cell>,
    delta: Vec<Cell>,
    /// Level-search trees of `r_I`, `r_E`, `δ_E` (in [`Func`] order) over
    /// rigorous f64 enclosures of each cell's exact `min f²` / `max f²`.
    trees: [LevelTree; 3],
    /// The same bounds, sorted for offline batches of level searches
    /// ([`LevelBatch`]: the trees' answers for a whole round of scans).
    batches: [LevelBatch; 3],
}

fn dot(a: &QPoint, x: &Rational, y: &Rational) -> Rational {
    &a.x * x + &a.y * y
}

fn normal_of(a: &QPoint, b: &QPoint) -> QPoint {
    QPoint::new(&b.y - &a.y, &a.x - &b.x)
}

/// Sorted cells from (breakpoint direction, feature active after it).
/// The breakpoints of a convex ring come in cyclic order: a rotation,
/// `O(n)` comparisons (the stable sort's result; a sort otherwise).
fn cells(mut items: Vec<(Dir, usize)>) -> Vec<Cell> {
    sort_cyclic_by_angle(&mut items, |t| &t.0);
    let n = items.len();
    (0..n)
        .map(|k| Cell {
            start: items[k].0.clone(),
            end: items[(k + 1) % n].0.clone(),
            exact_start: ExactDir::from_dir(&items[k].0),
            feature: items[k].1,
        })
        .collect()
}

/// Position of `f` in the per-function arrays.
fn func_index(f: Func) -> usize {
    match f {
        Func::RInner => 0,
        Func::ROuter => 1,
        Func::DeltaOuter => 2,
    }
}

fn dir_of(p: &QPoint) -> Dir {
    Dir::new(p.x.clone(), p.y.clone())
        .unwrap_or_else(|| Dir::from_ints(1, 0).unwrap_or_else(Dir::zero))
}

impl ZoneExact {
    /// From a validated toleranced part.
    pub fn new(part: &TolerancedPart) -> ZoneExact {
        let (pi, pe) = (&part.inner, &part.outer);
        let (ni, ne) = (pi.len(), pe.len());
        let r_inner = cells(
            (0..ni)
                .map(|i| (dir_of(&normal_of(&pi[i], &pi[(i + 1) % ni])), (i + 1) % ni))
                .collect(),
        );
        let outer_normal: Vec<QPoint> = (0..ne)
            .map(|j| normal_of(&pe[j], &pe[(j + 1) % ne]))
            .collect();
        let outer_c: Vec<Rational> = (0..ne)
            .map(|j| dot(&outer_normal[j], &pe[j].x, &pe[j].y))
            .collect();
        let r_outer = cells(
            (0..ne)
                .map(|j| (dir_of(&outer_normal[j]), (j + 1) % ne))
                .collect(),
        );
        let delta = cells((0..ne).map(|j| (dir_of(&pe[j]), j)).collect());
        let mut z = ZoneExact {
            inner: pi.clone(),
            outer: pe.clone(),
            outer_normal,
            outer_c,
            r_inner,
            r_outer,
            delta,
            trees: [
                LevelTree::new(&[], &[]),
                LevelTree::new(&[], &[]),
                LevelTree::new(&[], &[]),
            ],
            batches: [
                LevelBatch::new(&[], &[]),
                LevelBatch::new(&[], &[]),
                LevelBatch::new(&[], &[]),
            ],
        };
        for (i, f) in [Func::RInner, Func::ROuter, Func::DeltaOuter]
            .into_iter()
            .enumerate()
        {
            let (mins, maxs) = z.level_bounds(f);
            z.trees[i] = LevelTree::new(&mins, &maxs);
            z.batches[i] = LevelBatch::new(&mins, &maxs);
        }
        z
    }

    /// `f(d)²` at the rational direction `d` on cell feature `k` (exact).
    fn value_sq(&self, f: Func, k: usize, d: &Dir) -> Rational {
        let n2 = d.x() * d.x() + d.y() * d.y();
        match f {
            Func::RInner | Func::ROuter => {
                let v = if f == Func::RInner {
                    &self.inner[k]
                } else {
                    &self.outer[k]
                };
                let p = dot(v, d.x(), d.y());
                &p * &p / &n2
            }
            Func::DeltaOuter => {
                let nd = dot(&self.outer_normal[k], d.x(), d.y());
                let c = &self.outer_c[k];
                c * c * n2 / &(&nd * &nd)
            }
        }
    }

    /// The bounds over `f`'s cells: `min f²` (lower end of a rigorous f64
    /// enclosure of the exact rational) and `max f²` (upper end) per cell —
    /// at the cell ends, or at the extremum (vertex direction for `r`, edge
    /// normal for `δ`) when it lies in the cell.
    fn level_bounds(&self, f: Func) -> (Vec<f64>, Vec<f64>) {
        let t = self.table(f);
        let (mut mins, mut maxs) = (Vec::with_capacity(t.len()), Vec::with_capacity(t.len()));
        for c in t {
            let a = self.value_sq(f, c.feature, &c.start).enclosure();
            let b = self.value_sq(f, c.feature, &c.end).enclosure();
            let (mut lo, mut hi) = (a.lo.min(b.lo), a.hi.max(b.hi));
            let (extremum, ext_sq) = match f {
                Func::DeltaOuter => {
                    let nn = &self.outer_normal[c.feature];
                    let c2 = &self.outer_c[c.feature] * &self.outer_c[c.feature];
                    (dir_of(nn), c2 / &nn.norm2())
                }
                Func::RInner => (
                    dir_of(&self.inner[c.feature]),
                    self.inner[c.feature].norm2(),
                ),
                Func::ROuter => (
                    dir_of(&self.outer[c.feature]),
                    self.outer[c.feature].norm2(),
                ),
            };
            if ExactDir::from_dir(&extremum).in_arc(&c.start, &c.end) {
                let e = ext_sq.enclosure();
                if f == Func::DeltaOuter {
                    lo = lo.min(e.lo);
                } else {
                    hi = hi.max(e.hi);
                }
            }
            mins.push(lo);
            maxs.push(hi);
        }
        (mins, maxs)
    }

    fn tree(&self, f: Func) -> &LevelTree {
        &self.trees[func_index(f)]
    }

    fn batch(&self, f: Func) -> &LevelBatch {
        &self.batches[func_index(f)]
    }

    fn table(&self, f: Func) -> &[Cell] {
        match f {
            Func::RInner => &self.r_inner,
            Func::ROuter => &self.r_outer,
            Func::DeltaOuter => &self.delta,
        }
    }

    /// Index of the cell containing the exact direction `e` (half-open `[start, end)`).
    fn cell_index(&self, f: Func, e: &ExactDir) -> usize {
        let t = self.table(f);
        let k = t.partition_point(|c| c.exact_start <= *e);
        (k + t.len() - 1) % t.len()
    }

    /// The feature active at rational direction `d` (vertex of `P_I`/`P_E` or edge of `P_E`).
    pub fn feature_at(&self, f: Func, d: &Dir) -> usize {
        self.table(f)[self.cell_index(f, &ExactDir::from_dir(d))].feature
    }

    /// `δ_E(m) < r_I(m)` at the rational direction `m` (Lemma 3.1: unstable).
    pub fn is_unstable_at(&self, m: &Dir) -> bool {
        let vi = self.feature_at(Func::RInner, m);
        let j = self.feature_at(Func::DeltaOuter, m);
        self.is_unstable_with(m, vi, j)
    }

    /// [`Self::is_unstable_at`] with the contact vertex `vi` of `P_I` and
    /// the edge `j` of `P_E` under `m` already located.
    fn is_unstable_with(&self, m: &Dir, vi: usize, j: usize) -> bool {
        let v = &self.inner[vi];
        let n2 = m.x() * m.x() + m.y() * m.y();
        let lhs = &self.outer_c[j] * &n2;
        let rhs = dot(v, m.x(), m.y()) * dot(&self.outer_normal[j], m.x(), m.y());
        lhs < rhs
    }

    /// `r_E` increasing at `m` (the contact vertex of `P_E` is ccw of the ray).
    pub fn r_outer_increasing_at(&self, m: &Dir) -> Sign {
        let w = &self.outer[self.feature_at(Func::ROuter, m)];
        (m.x() * &w.y - m.y() * &w.x).sign()
    }

    /// `δ_E(m)²` at a rational direction (exact rational).
    pub fn delta_sq_at(&self, m: &Dir) -> Rational {
        self.delta_sq_with(m, self.feature_at(Func::DeltaOuter, m))
    }

    /// `δ_E(m)²` on edge `j` of `P_E`.
    pub(super) fn delta_sq_with(&self, m: &Dir, j: usize) -> Rational {
        let n2 = m.x() * m.x() + m.y() * m.y();
        let nd = dot(&self.outer_normal[j], m.x(), m.y());
        let c = &self.outer_c[j];
        c * c * n2 / &(&nd * &nd)
    }

    /// Quadratic form `(a, b, c)` of `f = ℓ` on cell feature `k` (`ℓ²` = `l2`).
    fn level_form(&self, f: Func, k: usize, l2: &Rational) -> (Rational, Rational, Rational) {
        match f {
            Func::RInner | Func::ROuter => {
                let v = if f == Func::RInner {
                    &self.inner[k]
                } else {
                    &self.outer[k]
                };
                // ⟨v,u⟩² − ℓ²‖u‖²
                (
                    &v.x * &v.x - l2,
                    Rational::from_int(2) * &v.x * &v.y,
                    &v.y * &v.y - l2,
                )
            }
            Func::DeltaOuter => {
                let (nx, ny) = (&self.outer_normal[k].x, &self.outer_normal[k].y);
                let c2 = &self.outer_c[k] * &self.outer_c[k];
                // c²‖u‖² − ℓ²⟨N,u⟩²
                (
                    &c2 - &(l2 * &(nx * nx)),
                    -(Rational::from_int(2) * l2 * nx * ny),
                    &c2 - &(l2 * &(ny * ny)),
                )
            }
        }
    }

    /// Sign of `form` at a rational direction.
    fn form_sign(form: &(Rational, Rational, Rational), d: &Dir) -> Sign {
        let (x, y) = (d.x(), d.y());
        (&form.0 * &(x * x) + &form.1 * &(x * y) + &form.2 * &(y * y)).sign()
    }

    /// The hits of `f = ℓ` inside cell `k` (closed arc), sorted. Cheap
    /// exact pre-test: a cell has a hit only if the form changes sign at its
    /// ends or its extremum (vertex direction for `r`, normal for `δ`) lies
    /// inside and crosses the level.
    fn hits_in_cell(
        &self,
        f: Func,
        k: usize,
        l2: &Rational,
    ) -> Result<Vec<ExactDir>, ExactVariationError> {
        let c = &self.table(f)[k];
        let form = self.level_form(f, c.feature, l2);
        let (s0, s1) = (
            Self::form_sign(&form, &c.start),
            Self::form_sign(&form, &c.end),
        );
        let extremum = match f {
            Func::DeltaOuter => dir_of(&self.outer_normal[c.feature]),
            Func::RInner => dir_of(&self.inner[c.feature]),
            Func::ROuter => dir_of(&self.outer[c.feature]),
        };
        let inside = ExactDir::from_dir(&extremum).in_arc(&c.start, &c.end);
        let se = Self::form_sign(&form, &extremum);
        let maybe = s0 == Sign::Zero
            || s1 == Sign::Zero
            || s0 != s1
            || (inside && (se == Sign::Zero || se != s0));
        if !maybe {
            return Ok(Vec::new());
        }
        let roots = ExactDir::roots_of_form(&form.0, &form.1, &form.2).ok_or_else(|| {
            ExactVariationError::DegenerateForm {
                what: format!("{f:?} cell {k}"),
            }
        })?;
        let mut out: Vec<ExactDir> = roots
            .into_iter()
            .filter(|r| r.in_arc(&c.start, &c.end))
            .collect();
        let st = &c.exact_start;
        out.sort_by(|a, b| cyc_cmp(a, b, st));
        Ok(out)
    }

    /// The hits of `f = ℓ` in cell `k` visited `step` cells after the cell
    /// of `from` (step 0: only after `from`; step `n`: the same cell one
    /// turn on, only before `from`), nearest first.
    #[allow(clippy::too_many_arguments)]
    fn hit_in_step(
        &self,
        f: Func,
        k: usize,
        l2: &Rational,
        from: &ExactDir,
        forward: bool,
        step: usize,
        n: usize,
    ) -> Result<Option<Lifted>, ExactVariationError> {
        let hits = self.hits_in_cell(f, k, l2)?;
        let st = &self.table(f)[k].exact_start;
        let ordered: Box<dyn Iterator<Item = &ExactDir>> = if forward {
            Box::new(hits.iter())
        } else {
            Box::new(hits.iter().rev())
        };
        for h in ordered {
            let ok = if step == 0 || step == n {
                let want = if forward == (step == 0) {
                    Ordering::Greater
                } else {
                    Ordering::Less
                };
                cyc_cmp(h, from, st) == want
            } else {
                true
            };
            if ok {
                let turn = if forward {
                    i32::from(*h <= *from)
                } else {
                    -i32::from(*h >= *from)
                };
                return Ok(Some(Lifted {
                    turn,
                    dir: h.clone(),
                }));
            }
        }
        Ok(None)
    }

    /// First `θ' > θ` (forward) or last `θ' < θ` (backward), within one
    /// turn, with `f(θ') = ℓ` (`ℓ²` = `l2`); lifted relative to `θ` (turn 0).
    ///
    /// `O(log n)` cells are examined exactly: after the cell of `θ`, the
    /// exact sign of `f − ℓ` at the cell end says whether the next root lies
    /// in the first cell with `min f² ≤ ℓ²` or with `max f² ≥ ℓ²`; the
    /// [`LevelTree`] (rigorous enclosures, so it never skips a cell holding a
    /// root) finds it, and an exact test confirms it or the search resumes.
    pub fn first_hit(
        &self,
        f: Func,
        from: &ExactDir,
        l2: &Rational,
        forward: bool,
    ) -> Result<Option<Lifted>, ExactVariationError> {
        let t = self.table(f);
        let n = t.len();
        let tree = self.tree(f);
        let k0 = self.cell_index(f, from);
        let lenc = l2.enclosure();
        let start = k0 + 2 * n;
        let mut idx = start;
        loop {
            let step = idx.abs_diff(start);
            if step > n {
                return Ok(None);
            }
            let k = idx % n;
            if let Some(h) = self.hit_in_step(f, k, l2, from, forward, step, n)? {
                return Ok(Some(h));
            }
            if step == n {
                return Ok(None);
            }
            let c = &t[k];
            let form = self.level_form(f, c.feature, l2);
            let end = if forward { &c.end } else { &c.start };
            let next = match Self::form_sign(&form, end) {
                Sign::Zero => Some(if forward { idx + 1 } else { idx - 1 }),
                sg => {
                    let below = sg == Sign::Positive;
                    let x = if below { lenc.hi } else { lenc.lo };
                    if forward {
                        tree.first(idx + 1, start + n, x, below)
                    } else {
                        tree.last(start - n, idx - 1, x, below)
                    }
                }
            };
            match next {
                Some(j) => idx = j,
                None => return Ok(None),
            }
        }
    }

    /// The type of the rational direction `m` (Lemma 3.1, Observation 3.2, §3.2).
    pub fn kind_at(&self, m: &Dir) -> Result<CriticalKind, ExactVariationError> {
        self.kind_at_with(m, &|f, e, l, fw| self.first_hit(f, e, l, fw))
    }

    fn kind_at_with(
        &self,
        m: &Dir,
        hit: ExactHitFn<'_>,
    ) -> Result<CriticalKind, ExactVariationError> {
        let vi = self.feature_at(Func::RInner, m);
        let j = self.feature_at(Func::DeltaOuter, m);
        if self.is_unstable_with(m, vi, j) {
            let w = self.feature_at(Func::ROuter, m);
            return Ok(self.unstable_kind(m, w));
        }
        let l2 = self.delta_sq_with(m, j);
        let e = ExactDir::from_dir(m);
        let bu = hit(Func::RInner, &e, &l2, true)?;
        let eu = hit(Func::ROuter, &e, &l2, true)?;
        let bl = hit(Func::RInner, &e, &l2, false)?;
        let el = hit(Func::ROuter, &e, &l2, false)?;
        Ok(kind_from_hits([&bu, &eu, &bl, &el]))
    }

    /// Clockwise or counter-clockwise unstable at `m` by the sign of `r_E′`
    /// (Observation 3.2), `w` the contact vertex of `P_E` at `m`.
    fn unstable_kind(&self, m: &Dir, w: usize) -> CriticalKind {
        let w = &self.outer[w];
        if (m.x() * &w.y - m.y() * &w.x).sign() == Sign::Positive {
            CriticalKind::CwUnstable
        } else {
            CriticalKind::CcwUnstable
        }
    }
}

/// The R/L/RL/N type from the first hits of `r_I` and `r_E` at the level
/// `δ_E(m)` right (`bu`, `eu`) and left (`bl`, `el`) of `m` (§3.2).
fn kind_from_hits([bu, eu, bl, el]: [&Option<Lifted>; 4]) -> CriticalKind {
    let r = match (bu, eu) {
        (Some(b), Some(x)) => b <= x,
        (Some(_), None) => true,
        _ => false,
    };
    let l = match (bl, el) {
        (Some(b), Some(x)) => b >= x,
        (Some(_), None) => true,
        _ => false,
    };
    match (r, l) {
        (true, true) => CriticalKind::RL,
        (true, false) => CriticalKind::R,
        (false, true) => CriticalKind::L,
        (false, false) => CriticalKind::N,
    }
}

/// The subdivision from the sorted, deduplicated candidates `c`, one probe
/// and its type per gap `(c[k], c[k+1])`: consecutive gaps of one type are
/// merged, and the first and last interval when they meet across the turn.
fn assemble(
    c: &[ExactDir],
    gaps: Vec<(Dir, CriticalKind)>,
    tangencies: Vec<ExactDir>,
    coincidences: usize,
) -> CriticalExact {
    let m = c.len();
    let mut intervals: Vec<CriticalIntervalExact> = Vec::new();
    for (k, (probe, kind)) in gaps.into_iter().enumerate() {
        let (lo, hi) = (&c[k], &c[(k + 1) % m]);
        let wraps = k + 1 == m;
        let hi = Lifted {
            turn: i32::from(wraps),
            dir: hi.clone(),
        };
        match intervals.last_mut() {
            Some(last) if last.kind == kind => last.hi = hi,
            _ => intervals.push(CriticalIntervalExact {
                lo: lo.clone(),
                hi,
                kind,
                probe,
            }),
        }
    }
    if intervals.len() > 1 && intervals[0].kind == intervals[intervals.len() - 1].kind {
        let first = intervals.remove(0);
        if let Some(last) = intervals.last_mut() {
            last.hi = Lifted {
                turn: 1,
                dir: first.hi.dir,
            };
        }
    }
    CriticalExact {
        intervals,
        tangencies,
        coincidences,
    }
}

/// A rational probe strictly inside each gap `(c[k], c[k+1])` of the sorted
/// candidates (the last gap wraps), in gap order.
fn gap_probes(c: &[ExactDir]) -> Result<Vec<Dir>, ExactVariationError> {
    let m = c.len();
    (0..m)
        .map(|k| {
            c[k].rational_between(&c[(k + 1) % m], k + 1 == m).ok_or(
                ExactVariationError::GapTooNarrow {
                    after: c[k].to_f64(),
                },
            )
        })
        .collect()
}

/// Cyclic order of `a` and `b` counted from the start `st` of their cell
/// (directions before `st` come after the turn).
fn cyc_cmp(a: &ExactDir, b: &ExactDir, st: &ExactDir) -> Ordering {
    (a < st).cmp(&(b < st)).then_with(|| a.cmp(b))
}

/// A visibility scan `(f, from, ℓ², forward) ↦ first hit` ([`ZoneExact::first_hit`]
/// or the linear oracle in tests).
pub(crate) type ExactHitFn<'a> =
    &'a dyn Fn(Func, &ExactDir, &Rational, bool) -> Result<Option<Lifted>, ExactVariationError>;

/// One exact critical interval `(lo, hi)`; `hi` lifted (turn 1 if it wraps).
#[derive(Clone, Debug)]
pub struct CriticalIntervalExact {
    /// Left end (in `[0, 2π)`).
    pub lo: ExactDir,
    /// Right end, lifted relative to `lo`'s turn.
    pub hi: Lifted,
    /// Type (decided at `probe`).
    pub kind: CriticalKind,
    /// A rational direction strictly inside the first gap of the interval,
    /// where the type was decided.
    pub probe: Dir,
}

/// The exact subdivision of S¹.
#[derive(Clone, Debug)]
pub struct CriticalExact {
    /// Intervals in ccw order.
    pub intervals: Vec<CriticalIntervalExact>,
    /// Directions where `δ_E` touches `r_I` without crossing (exact double roots).
    pub tangencies: Vec<ExactDir>,
    /// How many candidate endpoints coincided exactly with another.
    pub coincidences: usize,
}

impl CriticalExact {
    /// Compare with the f64 classification: same number of intervals, same
    /// types in the same order, endpoints within `tol` radians. Returns the
    /// first disagreement.
    pub fn agrees_with(&self, f: &CriticalF64, tol: f64) -> Result<(), String> {
        if self.intervals.len() != f.intervals.len() {
            return Err(format!(
                "exact has {} intervals, f64 has {}",
                self.intervals.len(),
                f.intervals.len()
            ));
        }
        // Align: find the f64 interval whose lo matches the first exact lo.
        let lo0 = self.intervals[0].lo.to_f64();
        let n = self.intervals.len();
        let off = (0..n)
            .find(|&k| ang_close(f.intervals[k].lo, lo0, tol))
            .ok_or_else(|| format!("no f64 interval starts at {lo0}"))?;
        for k in 0..n {
            let (e, g) = (&self.intervals[k], &f.intervals[(k + off) % n]);
            if e.kind != g.kind || !ang_close(e.lo.to_f64(), g.lo, tol) {
                return Err(format!(
                    "interval {k}: exact {:?} from {} vs f64 {:?} from {}",
                    e.kind,
                    e.lo.to_f64(),
                    g.kind,
                    g.lo
                ));
            }
        }
        Ok(())
    }
}

fn ang_close(a: f64, b: f64, tol: f64) -> bool {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d < tol || std::f64::consts::TAU - d < tol
}
