//! The exact classification (Lemma 3.5) with its visibility scans answered
//! in **rounds of offline batches** ([`LevelBatch`]) instead of one tree
//! search each, its candidates ordered by a **radix sort of rigorous
//! enclosures** with exact comparisons only inside clusters of overlapping
//! enclosures ([`super::super::exact_order`]), and every "which cell holds
//! this direction" answered by a **cursor** over directions that arrive in
//! cyclic order — the same [`CriticalExact`] as the per-gap route, endpoint
//! for endpoint, type for type, with the same tangencies and coincidence
//! count (`critical_exact_batch_tests.rs`).
//!
//! **A scan as a state machine.** [`ZoneExact::first_hit`] tests the cell
//! of `θ` exactly, then repeats: read the exact sign of `f − ℓ` at the cell
//! end; a zero steps to the next cell, a sign asks the level tree for the
//! first cell whose bound admits `ℓ` (`min f² ≤ ℓ²` if `f > ℓ`, else
//! `max f² ≥ ℓ²`), and that cell is tested exactly. Here the tree question
//! becomes a [`LevelQuery`] with the same range and level, and the exact
//! test of the reported cell is the batch's probe: a root → found; no root
//! and the same sign at its end → [`Probe::Skip`], which continues the
//! search from the next cell at the same level, exactly the tree query the
//! walk would ask next; anything else (a zero or changed sign at the end —
//! degenerate) ends the probe and the scan goes on in the next round.
//! Since a batch answers each query as the tree does, every scan ends on
//! the walk's answer.
//!
//! **Rounds.** The ray scans of `δ_E` (two per edge normal of `P_E` and per
//! vertex of `P_I`) are one batch; then the four scans of every stable gap
//! (`r_I` and `r_E` at the level `δ_E(m)²`, right and left) are one batch
//! per function. A round is repeated only for the scans that left their
//! probe on a degenerate cell end.
//!
//! **Complexity** (exact operations: signs of rational forms at
//! [`ExactDir`]s, comparisons of directions, `O(1)` each — their bit cost
//! grows with the coordinates): the `O(n)` candidates (roots of
//! `δ_E = r_I` per merged breakpoint arc, edge normals, ray hits) cost
//! `O(n)` exact operations to produce; ordering them is `O(n)` word
//! operations plus `Σ cᵢ log cᵢ` exact comparisons over clusters of sizes
//! `cᵢ ≥ 2` (near-ties and exact ties; none on generic parts, and on the
//! bench rings every cluster is a pair of exactly coincident candidates —
//! `batched_classification_work_is_linear` prints them); locating the probes and
//! ray sources in the cells is `O(n)` comparisons (cursors, one binary
//! search per list); each batch is `O(n + q + s)` word operations for `q`
//! scans and `s` skipped cells ([`LevelBatch`], Gabow–Tarjan), and the
//! exact tests are `O(1)` per scan plus one per skipped cell. Skips happen
//! only where a cell's enclosure of its extreme value and the enclosure of
//! `ℓ²` overlap without a root (a near-tie within a few ulps); rounds
//! after the first only for scans meeting an exactly zero cell end without
//! a root there (degenerate). So **`O(n)` exact operations outside
//! near-ties**, `O(n + Σ cᵢ log cᵢ + s)` in all. What is not linear in the
//! worst case, and why: a cluster of `c` directions whose enclosures
//! overlap needs exact comparisons (`c log c`, or `c²` exact tests of a
//! cluster of equal directions' neighbours: none here); the bit length of
//! the exact numbers (probe denominators up to `2⁶⁰`, slopes of degree 2)
//! is not constant, so the word cost of one exact operation grows with the
//! input's coordinates — the bound counts operations, not bits.

use std::cmp::Ordering;

use crate::exact::{Dir, Interval, Rational, Sign};

use super::super::exact_order::{OrderWork, stable_exact_order};
use super::super::level_batch::{BatchWork, LevelQuery, Probe};
use super::{
    CriticalExact, CriticalKind, ExactDir, ExactVariationError, Func, LevelBatch, Lifted,
    ZoneExact, assemble, dir_of, gap_probes, kind_from_hits,
};

/// Work of one classification (always counted: a few additions per exact
/// operation), for the linearity tests.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct ExactWork {
    /// Exact cell tests (one [`ZoneExact::hits_in_cell`] each).
    pub(crate) cell_tests: u64,
    /// Exact signs of `f − ℓ` at a cell end.
    pub(crate) end_signs: u64,
    /// Exact direction comparisons outside the ordering (cursors, merges,
    /// binary searches counted as `⌈log₂ n⌉ + 1`, deduplication).
    pub(crate) comparisons: u64,
    /// Scans started.
    pub(crate) scans: u64,
    /// [`LevelBatch::run`] calls.
    pub(crate) batch_runs: u64,
    /// Deletions + lookups + forest hops of the batches.
    pub(crate) batch_steps: u64,
    /// Cells a batch reported that held no root ([`Probe::Skip`]).
    pub(crate) skips: u64,
    /// The candidate orderings (clusters, exact comparisons).
    pub(crate) order: OrderWork,
}

impl ExactWork {
    /// Exact operations in all (cell tests, end signs, comparisons).
    #[cfg(test)]
    pub(crate) fn exact_ops(&self) -> u64 {
        self.cell_tests + self.end_signs + self.comparisons + self.order.comparisons
    }
}

/// One visibility scan `first_hit(f, from, ℓ², forward)` of a batch.
pub(super) struct Scan {
    from: ExactDir,
    l2: Rational,
    lenc: Interval,
    forward: bool,
    /// The cell of `from`, lifted to the third turn (`k₀ + 2n`), as
    /// [`ZoneExact::first_hit`]'s leaf indices.
    start: usize,
}

/// Where a scan stands.
enum Step {
    /// Finished with this answer.
    Done(Option<Lifted>),
    /// Cell `idx` (lifted) was tested without a hit and `f − ℓ` has the
    /// sign `below` (`f > ℓ`) at its far end: the next root is in the first
    /// later cell whose bound admits `ℓ`.
    Query { idx: usize, below: bool },
}

impl ZoneExact {
    /// The critical intervals with exact endpoints (Lemma 3.5), by the
    /// batched route of the module docs: `O(n)` exact operations outside
    /// near-ties (the complexity statement there). Same result as the
    /// per-gap route it replaced, which is kept as the test oracle.
    pub fn critical_intervals(&self) -> Result<CriticalExact, ExactVariationError> {
        self.critical_intervals_counted(&mut ExactWork::default())
    }

    /// [`Self::critical_intervals`], counting its work.
    pub(crate) fn critical_intervals_counted(
        &self,
        work: &mut ExactWork,
    ) -> Result<CriticalExact, ExactVariationError> {
        let roots = self.delta_equals_r_inner_counted(work)?;
        let tangencies: Vec<ExactDir> = roots.iter().filter(|r| r.1).map(|r| r.0.clone()).collect();
        // The rays of δ_E from every local minimum of r_E (edge normals of
        // P_E, level h_j) and every local maximum of r_I (vertices of P_I).
        let ne = self.outer.len();
        let normals: Vec<ExactDir> = (0..ne)
            .map(|j| ExactDir::from_dir(&dir_of(&self.outer_normal[j])))
            .collect();
        let vertices: Vec<ExactDir> = self
            .inner
            .iter()
            .map(|v| ExactDir::from_dir(&dir_of(v)))
            .collect();
        let kn = self.locate_cyclic(Func::DeltaOuter, &normals, work);
        let kv = self.locate_cyclic(Func::DeltaOuter, &vertices, work);
        let mut scans = Vec::with_capacity(2 * (ne + vertices.len()));
        for j in 0..ne {
            let l2 = &self.outer_c[j] * &self.outer_c[j] / &self.outer_normal[j].norm2();
            for fw in [true, false] {
                scans.push(self.scan(Func::DeltaOuter, &normals[j], kn[j], l2.clone(), fw));
            }
        }
        for (i, v) in self.inner.iter().enumerate() {
            for fw in [true, false] {
                scans.push(self.scan(Func::DeltaOuter, &vertices[i], kv[i], v.norm2(), fw));
            }
        }
        let mut hits = self.run_scans(Func::DeltaOuter, &scans, work)?.into_iter();
        // The per-gap route's candidate order (its sort is stable): roots,
        // then per normal its two hits and itself, then per vertex its hits.
        let mut c: Vec<ExactDir> = roots.into_iter().map(|r| r.0).collect();
        for e in normals {
            c.extend(hits.next().flatten().map(|h| h.dir));
            c.extend(hits.next().flatten().map(|h| h.dir));
            c.push(e);
        }
        c.extend(hits.flatten().map(|h| h.dir));
        let before = c.len();
        let c = self.sorted_unique(c, work);
        let coincidences = before - c.len();
        let probes = gap_probes(&c)?;
        let kinds = self.gap_kinds(&probes, work)?;
        Ok(assemble(
            &c,
            probes.into_iter().zip(kinds).collect(),
            tangencies,
            coincidences,
        ))
    }

    /// The types at the gap probes (in gap order, hence cyclic order):
    /// every probe located by cursors, the unstable ones decided at once
    /// (Lemma 3.1, Observation 3.2), the others from four scans each, run
    /// as one batch per function.
    fn gap_kinds(
        &self,
        probes: &[Dir],
        work: &mut ExactWork,
    ) -> Result<Vec<CriticalKind>, ExactVariationError> {
        let e: Vec<ExactDir> = probes.iter().map(ExactDir::from_dir).collect();
        let ki = self.locate_cyclic(Func::RInner, &e, work);
        let kd = self.locate_cyclic(Func::DeltaOuter, &e, work);
        let ko = self.locate_cyclic(Func::ROuter, &e, work);
        let mut kinds: Vec<Option<CriticalKind>> = vec![None; probes.len()];
        let (mut inner_scans, mut outer_scans, mut stable) = (Vec::new(), Vec::new(), Vec::new());
        for (g, m) in probes.iter().enumerate() {
            let (vi, j) = (self.r_inner[ki[g]].feature, self.delta[kd[g]].feature);
            if self.is_unstable_with(m, vi, j) {
                kinds[g] = Some(self.unstable_kind(m, self.r_outer[ko[g]].feature));
                continue;
            }
            let l2 = self.delta_sq_with(m, j);
            for fw in [true, false] {
                inner_scans.push(self.scan(Func::RInner, &e[g], ki[g], l2.clone(), fw));
                outer_scans.push(self.scan(Func::ROuter, &e[g], ko[g], l2.clone(), fw));
            }
            stable.push(g);
        }
        let bi = self.run_scans(Func::RInner, &inner_scans, work)?;
        let bo = self.run_scans(Func::ROuter, &outer_scans, work)?;
        for (s, &g) in stable.iter().enumerate() {
            let (bu, bl) = (&bi[2 * s], &bi[2 * s + 1]);
            let (eu, el) = (&bo[2 * s], &bo[2 * s + 1]);
            kinds[g] = Some(kind_from_hits([bu, eu, bl, el]));
        }
        Ok(kinds.into_iter().flatten().collect())
    }

    /// Every root of `δ_E = r_I` on S¹ (Lemma 3.1 endpoints), with a flag
    /// `true` for tangencies (double roots: no sign change), in angular
    /// order. The breakpoints of `r_I` and `δ_E` are merged (both tables
    /// are sorted), each arc between consecutive breakpoints is located by
    /// cursors and solved exactly, and the roots are ordered by
    /// [`stable_exact_order`]: `O(n)` exact operations outside near-ties.
    pub fn delta_equals_r_inner(&self) -> Result<Vec<(ExactDir, bool)>, ExactVariationError> {
        self.delta_equals_r_inner_counted(&mut ExactWork::default())
    }

    fn delta_equals_r_inner_counted(
        &self,
        work: &mut ExactWork,
    ) -> Result<Vec<(ExactDir, bool)>, ExactVariationError> {
        // The stable sort of (r_I starts, δ_E starts) is their merge with
        // r_I first on ties; the deduplication keeps the first of a run.
        let (a, b) = (&self.r_inner, &self.delta);
        let (mut i, mut j) = (0, 0);
        let mut br: Vec<Dir> = Vec::with_capacity(a.len() + b.len());
        while i < a.len() || j < b.len() {
            let take_a = j == b.len()
                || (i < a.len() && {
                    work.comparisons += 1;
                    a[i].start.cmp_angle(&b[j].start) != Ordering::Greater
                });
            let d = if take_a {
                i += 1;
                &a[i - 1].start
            } else {
                j += 1;
                &b[j - 1].start
            };
            work.comparisons += u64::from(!br.is_empty());
            if br.last().is_none_or(|p| p.cmp_angle(d) != Ordering::Equal) {
                br.push(d.clone());
            }
        }
        let m = br.len();
        let mids: Vec<Dir> = (0..m)
            .map(|k| {
                let (s, t) = (&br[k], &br[(k + 1) % m]);
                Dir::new(
                    s.normalized().x() + t.normalized().x(),
                    s.normalized().y() + t.normalized().y(),
                )
                .unwrap_or_else(|| s.perp())
            })
            .collect();
        let em: Vec<ExactDir> = mids.iter().map(ExactDir::from_dir).collect();
        let ki = self.locate_cyclic(Func::RInner, &em, work);
        let kd = self.locate_cyclic(Func::DeltaOuter, &em, work);
        let mut out = Vec::new();
        for k in 0..m {
            let (s, t) = (&br[k], &br[(k + 1) % m]);
            let v = &self.inner[self.r_inner[ki[k]].feature];
            let jj = self.delta[kd[k]].feature;
            let nn = &self.outer_normal[jj];
            let c = &self.outer_c[jj];
            // ⟨v,u⟩⟨N,u⟩ − c‖u‖²
            let a = &v.x * &nn.x - c;
            let b = &v.x * &nn.y + &v.y * &nn.x;
            let cc = &v.y * &nn.y - c;
            let disc = &b * &b - Rational::from_int(4) * &a * &cc;
            let roots = ExactDir::roots_of_form(&a, &b, &cc).ok_or_else(|| {
                ExactVariationError::DegenerateForm {
                    what: format!("δ_E = r_I on cell {k}"),
                }
            })?;
            work.cell_tests += 1;
            for r in roots {
                if r.in_arc(s, t) {
                    out.push((r, disc.is_zero()));
                }
            }
        }
        let refs: Vec<&ExactDir> = out.iter().map(|r| &r.0).collect();
        let order = stable_exact_order(&refs, &mut work.order);
        let mut sorted: Vec<(ExactDir, bool)> = Vec::with_capacity(out.len());
        let mut slots: Vec<Option<(ExactDir, bool)>> = out.into_iter().map(Some).collect();
        for k in order {
            let Some(r) = slots[k].take() else { continue };
            work.comparisons += u64::from(!sorted.is_empty());
            if sorted.last().is_none_or(|p: &(ExactDir, bool)| p.0 != r.0) {
                sorted.push(r);
            }
        }
        Ok(sorted)
    }

    /// `c` in the order of a stable sort, exact duplicates dropped (the
    /// first of each run kept), by [`stable_exact_order`].
    fn sorted_unique(&self, c: Vec<ExactDir>, work: &mut ExactWork) -> Vec<ExactDir> {
        let refs: Vec<&ExactDir> = c.iter().collect();
        let order = stable_exact_order(&refs, &mut work.order);
        let mut slots: Vec<Option<ExactDir>> = c.into_iter().map(Some).collect();
        let mut out: Vec<ExactDir> = Vec::with_capacity(slots.len());
        for k in order {
            let Some(d) = slots[k].take() else { continue };
            work.comparisons += u64::from(!out.is_empty());
            if out.last() != Some(&d) {
                out.push(d);
            }
        }
        out
    }

    /// The cells of `f` holding each of `dirs` ([`Self::cell_index`]'s
    /// answers). `dirs` in cyclic ccw order (as every caller's are): one
    /// binary search, then a cursor that moves forward, `O(n + |dirs|)`
    /// exact comparisons in all; past that budget (input not cyclic) the
    /// remaining directions are located by binary search, so the answers
    /// are the same on any input.
    pub(super) fn locate_cyclic(
        &self,
        f: Func,
        dirs: &[ExactDir],
        work: &mut ExactWork,
    ) -> Vec<usize> {
        let t = self.table(f);
        let n = t.len();
        let log = u64::from(usize::BITS - n.leading_zeros()) + 1;
        let Some(first) = dirs.first() else {
            return Vec::new();
        };
        let mut k = self.cell_index(f, first);
        work.comparisons += log;
        let mut budget = 2 * n + 2 * dirs.len() + 4;
        let mut out = Vec::with_capacity(dirs.len());
        out.push(k);
        for e in &dirs[1..] {
            loop {
                work.comparisons += 2;
                let inside = if k + 1 < n {
                    t[k].exact_start <= *e && *e < t[k + 1].exact_start
                } else {
                    *e >= t[n - 1].exact_start || *e < t[0].exact_start
                };
                if inside {
                    break;
                }
                if budget == 0 {
                    k = self.cell_index(f, e);
                    work.comparisons += log;
                    break;
                }
                budget -= 1;
                k = (k + 1) % n;
            }
            out.push(k);
        }
        out
    }

    /// A scan from `from` (in cell `k0` of `f`) at the level `ℓ² = l2`.
    pub(super) fn scan(
        &self,
        f: Func,
        from: &ExactDir,
        k0: usize,
        l2: Rational,
        forward: bool,
    ) -> Scan {
        Scan {
            from: from.clone(),
            lenc: l2.enclosure(),
            l2,
            forward,
            start: k0 + 2 * self.table(f).len(),
        }
    }

    /// [`Self::first_hit`] for every scan, in rounds of one
    /// [`LevelBatch::run`] each (see the module docs); answers indexed like
    /// `scans`.
    pub(super) fn run_scans(
        &self,
        f: Func,
        scans: &[Scan],
        work: &mut ExactWork,
    ) -> Result<Vec<Option<Lifted>>, ExactVariationError> {
        let n = self.table(f).len();
        let mut out: Vec<Option<Lifted>> = vec![None; scans.len()];
        let mut pending: Vec<(usize, usize, bool)> = Vec::new();
        for (i, s) in scans.iter().enumerate() {
            work.scans += 1;
            work.cell_tests += 1;
            let first = self.hit_in_step(f, s.start % n, &s.l2, &s.from, s.forward, 0, n)?;
            let step = match first {
                Some(h) => Step::Done(Some(h)),
                None => self.scan_after(f, s, s.start, work)?,
            };
            match step {
                Step::Done(h) => out[i] = h,
                Step::Query { idx, below } => pending.push((i, idx, below)),
            }
        }
        let batch: &LevelBatch = self.batch(f);
        while !pending.is_empty() {
            let queries: Vec<LevelQuery> = pending
                .iter()
                .map(|&(i, idx, below)| {
                    let s = &scans[i];
                    let x = if below { s.lenc.hi } else { s.lenc.lo };
                    let (a, b) = if s.forward {
                        (idx + 1, s.start + n)
                    } else {
                        (s.start - n, idx - 1)
                    };
                    LevelQuery {
                        a,
                        b,
                        x,
                        below,
                        forward: s.forward,
                    }
                })
                .collect();
            let mut bw = BatchWork::default();
            let mut skips = 0u64;
            let answers = batch.run(
                &queries,
                |q, leaf| {
                    let (i, _, below) = pending[q];
                    match self.probe_leaf(f, &scans[i], leaf, below, work) {
                        Ok(None) => {
                            skips += 1;
                            Probe::Skip
                        }
                        Ok(Some(step)) => Probe::Found(Ok(step)),
                        Err(e) => Probe::Found(Err(e)),
                    }
                },
                &mut bw,
            );
            work.batch_runs += 1;
            work.batch_steps += bw.deletions + bw.lookups + bw.hops;
            work.skips += skips;
            let mut next = Vec::new();
            for (q, a) in answers.into_iter().enumerate() {
                let i = pending[q].0;
                match a.transpose()? {
                    None | Some(Step::Done(None)) => out[i] = None,
                    Some(Step::Done(Some(h))) => out[i] = Some(h),
                    Some(Step::Query { idx, below }) => next.push((i, idx, below)),
                }
            }
            pending = next;
        }
        Ok(out)
    }

    /// The exact test of the cell a batch reported for scan `s` (searching
    /// with sign `below`): `None` (skip) when it holds no root and the sign
    /// at its far end is unchanged, the scan's next step otherwise.
    fn probe_leaf(
        &self,
        f: Func,
        s: &Scan,
        leaf: usize,
        below: bool,
        work: &mut ExactWork,
    ) -> Result<Option<Step>, ExactVariationError> {
        let n = self.table(f).len();
        let step = leaf.abs_diff(s.start);
        work.cell_tests += 1;
        if let Some(h) = self.hit_in_step(f, leaf % n, &s.l2, &s.from, s.forward, step, n)? {
            return Ok(Some(Step::Done(Some(h))));
        }
        Ok(match self.scan_after(f, s, leaf, work)? {
            Step::Query { idx, below: b } if idx == leaf && b == below => None,
            other => Some(other),
        })
    }

    /// After cell `idx` (lifted) was tested without a hit: the walk of
    /// [`Self::first_hit`] up to its next tree question, or its answer.
    fn scan_after(
        &self,
        f: Func,
        s: &Scan,
        mut idx: usize,
        work: &mut ExactWork,
    ) -> Result<Step, ExactVariationError> {
        let t = self.table(f);
        let n = t.len();
        loop {
            if idx.abs_diff(s.start) >= n {
                return Ok(Step::Done(None));
            }
            let c = &t[idx % n];
            let form = self.level_form(f, c.feature, &s.l2);
            let end = if s.forward { &c.end } else { &c.start };
            work.end_signs += 1;
            match Self::form_sign(&form, end) {
                Sign::Zero => {
                    idx = if s.forward { idx + 1 } else { idx - 1 };
                    let step = idx.abs_diff(s.start);
                    if step > n {
                        return Ok(Step::Done(None));
                    }
                    work.cell_tests += 1;
                    if let Some(h) =
                        self.hit_in_step(f, idx % n, &s.l2, &s.from, s.forward, step, n)?
                    {
                        return Ok(Step::Done(Some(h)));
                    }
                }
                sg => {
                    return Ok(Step::Query {
                        idx,
                        below: sg == Sign::Positive,
                    });
                }
            }
        }
    }
}
