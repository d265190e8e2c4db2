//! The exact upper push function `Φ_U*` (paper §4, Lemma 4.6 read formula
//! by formula, Theorem 4.8) at rational push directions, with values as
//! exact lifted algebraic angles ([`Lifted`]):
//!
//! * `θ₀` clockwise unstable: `Φ_U*(θ₀) = L(Γ)`, the left end of the
//!   (maximal run of) clockwise-unstable interval(s) containing `θ₀`;
//! * `θ₀` R-type: `Φ_U*(θ₀) = B_U(θ₀)`, the first root of `r_I = δ_E(θ₀)`
//!   counter-clockwise of `θ₀` (`δ_E(θ₀)²` rational);
//! * otherwise `Φ_U*(θ₀) = B_U(θ_m)`, `θ_m` the left end of the next R-type
//!   interval. The level `δ_E(θ_m)²` is rational when `θ_m` is an edge
//!   normal of `P_E` (Lemma 4.4); where it is not, the value is not decided
//!   ([`PushBoundUndecided::AlgebraicLevel`]);
//! * no R-type angle: unbounded (`None`).
//!
//! `Φ_L*` is `Φ_U*` of the part reflected in the x-axis (the claim checks
//! build both that way).
//!
//! **Cost.** Construction, beyond the classification
//! ([`ZoneExact::critical_intervals`], `O(n)` exact operations outside
//! near-ties): the next R-type interval of every interval and the start of
//! every clockwise-unstable run in two passes over two turns (`O(m)`), the
//! R-type interval starts located in the cells of `r_E` (is it an edge
//! normal?) and `δ_E` by cursors (`O(n)` comparisons), and their `B_U(θ_m)`
//! scans in one round of [`super::super::level_batch::LevelBatch`] — `O(n)`
//! exact operations outside near-ties. One evaluation ([`Self::upper`]) is
//! `O(log m)` comparisons plus one [`ZoneExact::first_hit`] on R-type
//! angles; [`Self::upper_many`] evaluates `k` directions with one ordering
//! (radix + clusters), one cursor pass and one batch, `O(n + k)` exact
//! operations outside near-ties.

use crate::exact::Dir;

use super::super::exact_order::{OrderWork, stable_exact_order};
use super::batch::ExactWork;
use super::{CriticalExact, CriticalKind, ExactDir, ExactVariationError, Func, Lifted, ZoneExact};

/// Why `Φ_U*` was not decided at a direction.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PushBoundUndecided {
    /// The direction is a critical-interval end.
    #[error("start on a critical-interval end")]
    OnEndpoint,
    /// `θ_m` is not an edge normal of `P_E`: `δ_E(θ_m)²` is algebraic.
    #[error(
        "θ_m (start of the next R-type interval) is not an edge normal of P_E: δ_E(θ_m)² is algebraic (Lemma 4.4 fails there)"
    )]
    AlgebraicLevel,
    /// `r_I` does not reach the level within a turn.
    #[error("r_I never reaches the level within a turn")]
    NoHit,
    /// No critical interval at all.
    #[error("no critical interval")]
    NoIntervals,
    /// An exact step failed.
    #[error("{0}")]
    Exact(String),
}

/// `Φ_U*` of one classified zone, ready to evaluate (see the module docs).
#[derive(Clone, Debug)]
pub struct UpperBoundExact {
    /// Per interval: the next R-type interval counter-clockwise (offsets
    /// `1..=m`, the interval itself last).
    next_r: Vec<Option<usize>>,
    /// Per interval: the first interval of its maximal clockwise-unstable run.
    run_start: Vec<usize>,
    /// Per R-type interval `j`: `B_U(θ_m)` from its left end `θ_m`, relative
    /// to `θ_m` (turn 0), or why it is not decided.
    at_start: Vec<Option<Result<Lifted, PushBoundUndecided>>>,
    /// The interval with the smallest left end (the intervals' ends are in
    /// cyclic order from there).
    rot: usize,
}

impl UpperBoundExact {
    /// Prepare `Φ_U*` of `zone` with its classification `crit`.
    pub fn new(
        zone: &ZoneExact,
        crit: &CriticalExact,
    ) -> Result<UpperBoundExact, ExactVariationError> {
        Self::new_counted(zone, crit, &mut ExactWork::default())
    }

    /// [`Self::new`], counting its work.
    pub(crate) fn new_counted(
        zone: &ZoneExact,
        crit: &CriticalExact,
        work: &mut ExactWork,
    ) -> Result<UpperBoundExact, ExactVariationError> {
        let ivs = &crit.intervals;
        let m = ivs.len();
        let mut next_r = vec![None; m];
        let mut seen = None;
        for i in (0..2 * m).rev() {
            if i < m {
                next_r[i] = seen.map(|p: usize| p % m);
            }
            if ivs[i % m].kind.is_r() {
                seen = Some(i);
            }
        }
        // Walk back over runs of clockwise-unstable intervals, as the
        // definition (at most one full turn).
        let run_start = (0..m)
            .map(|k| {
                let mut j = k;
                if ivs[k].kind == CriticalKind::CwUnstable {
                    for _ in 0..m {
                        let p = (j + m - 1) % m;
                        if ivs[p].kind != CriticalKind::CwUnstable || p == k {
                            break;
                        }
                        j = p;
                    }
                }
                j
            })
            .collect();
        let rot = (0..m)
            .min_by(|&a, &b| ivs[a].lo.cmp(&ivs[b].lo))
            .unwrap_or(0);
        // θ_m of every R-type interval, in cyclic order from `rot`.
        let starts: Vec<usize> = (0..m)
            .map(|s| (rot + s) % m)
            .filter(|&j| ivs[j].kind.is_r())
            .collect();
        let dirs: Vec<ExactDir> = starts.iter().map(|&j| ivs[j].lo.clone()).collect();
        let ko = zone.locate_cyclic(Func::ROuter, &dirs, work);
        let kd = zone.locate_cyclic(Func::DeltaOuter, &dirs, work);
        let mut at_start: Vec<Option<Result<Lifted, PushBoundUndecided>>> = vec![None; m];
        let (mut scans, mut owner) = (Vec::new(), Vec::new());
        let ne = zone.outer.len();
        let ki = zone.locate_cyclic(Func::RInner, &dirs, work);
        work.comparisons += 2 * m as u64;
        for (s, &j) in starts.iter().enumerate() {
            // An edge normal of P_E starts a cell of r_E (the cell of edge
            // `feature − 1`).
            let cell = &zone.r_outer[ko[s]];
            if cell.exact_start != dirs[s] {
                at_start[j] = Some(Err(PushBoundUndecided::AlgebraicLevel));
                continue;
            }
            let nn = &zone.outer_normal[(cell.feature + ne - 1) % ne];
            let Some(d) = Dir::new(nn.x.clone(), nn.y.clone()) else {
                at_start[j] = Some(Err(PushBoundUndecided::AlgebraicLevel));
                continue;
            };
            let l2 = zone.delta_sq_with(&d, zone.delta[kd[s]].feature);
            scans.push(zone.scan(Func::RInner, &dirs[s], ki[s], l2, true));
            owner.push(j);
        }
        let hits = zone.run_scans(Func::RInner, &scans, work)?;
        for (h, j) in hits.into_iter().zip(owner) {
            at_start[j] = Some(h.ok_or(PushBoundUndecided::NoHit));
        }
        Ok(UpperBoundExact {
            next_r,
            run_start,
            at_start,
            rot,
        })
    }

    /// Index of the critical interval whose half-open `[lo, next lo)` holds
    /// `e` (binary search in the cyclic order, `O(log m)` comparisons).
    pub fn locate(&self, crit: &CriticalExact, e: &ExactDir) -> usize {
        let ivs = &crit.intervals;
        let m = ivs.len();
        // Rotated position p ↦ interval (rot + p) % m; ends increasing in p:
        // the number of ends ≤ e.
        let (mut lo, mut hi) = (0, m);
        while lo < hi {
            let mid = (lo + hi) / 2;
            if ivs[(self.rot + mid) % m].lo <= *e {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        (self.rot + lo + m.max(1) - 1) % m.max(1)
    }

    /// `Φ_U*(u)` lifted on the real line with `u ∈ [0, 2π)` at turn 0
    /// (`Ok(None)`: no R-type angle, instances turn arbitrarily close to a
    /// full turn).
    pub fn upper(
        &self,
        zone: &ZoneExact,
        crit: &CriticalExact,
        u: &Dir,
    ) -> Result<Option<Lifted>, PushBoundUndecided> {
        if crit.intervals.is_empty() {
            return Err(PushBoundUndecided::NoIntervals);
        }
        let e = ExactDir::from_dir(u);
        let k = self.locate(crit, &e);
        self.value(zone, crit, u, &e, k, &|l2| {
            zone.first_hit(Func::RInner, &e, l2, true)
                .map_err(|err| PushBoundUndecided::Exact(err.to_string()))?
                .ok_or(PushBoundUndecided::NoHit)
        })
    }

    /// `Φ_U*` at every direction of `us` (answers indexed like `us`): one
    /// ordering, one cursor pass over the intervals, and the R-type scans in
    /// one batch (module docs).
    pub fn upper_many(
        &self,
        zone: &ZoneExact,
        crit: &CriticalExact,
        us: &[Dir],
    ) -> Vec<Result<Option<Lifted>, PushBoundUndecided>> {
        let ivs = &crit.intervals;
        let m = ivs.len();
        if m == 0 {
            return us
                .iter()
                .map(|_| Err(PushBoundUndecided::NoIntervals))
                .collect();
        }
        let es: Vec<ExactDir> = us.iter().map(ExactDir::from_dir).collect();
        let refs: Vec<&ExactDir> = es.iter().collect();
        let order = stable_exact_order(&refs, &mut OrderWork::default());
        // Cursor over the rotated interval ends (the directions ascend).
        let mut ks = vec![0; us.len()];
        let mut p = 0;
        for &i in &order {
            while p < m && ivs[(self.rot + p) % m].lo <= es[i] {
                p += 1;
            }
            ks[i] = (self.rot + p + m - 1) % m;
        }
        // The R-type directions' scans, located by a cursor (ascending order).
        let r_pts: Vec<usize> = order
            .iter()
            .copied()
            .filter(|&i| ivs[ks[i]].kind.is_r() && ivs[ks[i]].lo != es[i])
            .collect();
        let mut work = ExactWork::default();
        let dirs: Vec<ExactDir> = r_pts.iter().map(|&i| es[i].clone()).collect();
        let kd = zone.locate_cyclic(Func::DeltaOuter, &dirs, &mut work);
        let ki = zone.locate_cyclic(Func::RInner, &dirs, &mut work);
        let scans: Vec<_> = r_pts
            .iter()
            .enumerate()
            .map(|(s, &i)| {
                let l2 = zone.delta_sq_with(&us[i], zone.delta[kd[s]].feature);
                zone.scan(Func::RInner, &es[i], ki[s], l2, true)
            })
            .collect();
        let mut hit: Vec<Option<Result<Lifted, PushBoundUndecided>>> = vec![None; us.len()];
        match zone.run_scans(Func::RInner, &scans, &mut work) {
            Ok(h) => {
                for (x, &i) in h.into_iter().zip(&r_pts) {
                    hit[i] = Some(x.ok_or(PushBoundUndecided::NoHit));
                }
            }
            Err(err) => {
                for &i in &r_pts {
                    hit[i] = Some(Err(PushBoundUndecided::Exact(err.to_string())));
                }
            }
        }
        (0..us.len())
            .map(|i| {
                let h = hit[i].take();
                self.value(zone, crit, &us[i], &es[i], ks[i], &|_| {
                    h.clone().unwrap_or(Err(PushBoundUndecided::NoHit))
                })
            })
            .collect()
    }

    /// The value at `u` (`e` its exact direction) in interval `k`, with
    /// `b_u(ℓ²)` giving `B_U(u)` on R-type intervals.
    fn value(
        &self,
        zone: &ZoneExact,
        crit: &CriticalExact,
        u: &Dir,
        e: &ExactDir,
        k: usize,
        b_u: &dyn Fn(&crate::exact::Rational) -> Result<Lifted, PushBoundUndecided>,
    ) -> Result<Option<Lifted>, PushBoundUndecided> {
        let ivs = &crit.intervals;
        if ivs[k].lo == *e {
            return Err(PushBoundUndecided::OnEndpoint);
        }
        let kind = ivs[k].kind;
        let lift = |d: &ExactDir, after: bool| -> Lifted {
            // after: the representative ≥ e (turn 0 or 1); else ≤ e (0 or −1).
            let turn = match (after, d >= e) {
                (true, true) | (false, false) => 0,
                (true, false) => 1,
                (false, true) => -1,
            };
            let turn = if !after && d == e { 0 } else { turn };
            Lifted {
                turn,
                dir: d.clone(),
            }
        };
        if kind == CriticalKind::CwUnstable {
            return Ok(Some(lift(&ivs[self.run_start[k]].lo, false)));
        }
        if kind.is_r() {
            return b_u(&zone.delta_sq_at(u)).map(Some);
        }
        let Some(j) = self.next_r[k] else {
            return Ok(None);
        };
        let h = self.at_start[j]
            .clone()
            .unwrap_or(Err(PushBoundUndecided::NoHit))?;
        let base = lift(&ivs[j].lo, true);
        Ok(Some(Lifted {
            turn: base.turn + h.turn,
            dir: h.dir,
        }))
    }
}
