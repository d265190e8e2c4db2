//! The online route of the f64 classification (test oracle): every
//! visibility scan finished at once by [`ZoneF64::first_hit_within`] with
//! the level tree — the route the batched [`ZoneF64::critical_intervals`]
//! replaced, kept to check it bit for bit
//! (`batched_route_is_the_online_route_bit_for_bit`).

use std::f64::consts::TAU;

use super::super::sort_f64::sort_total;
use super::super::zone_f64::{ANGLE_EPS, FULL_TURN, Func, ZoneF64, wrap};
use super::{CriticalF64, CriticalKind, StartCursor, SweepCursors, merge_gaps, merge_sorted};

impl ZoneF64 {
    /// [`ZoneF64::critical_intervals`] by the online route.
    pub(crate) fn critical_intervals_online(&self) -> CriticalF64 {
        let c = self.candidate_endpoints_online();
        self.classify_sweep_online(&c)
    }

    /// [`ZoneF64::candidate_endpoints`] by the online route (each ray's scan
    /// finished at once with the level tree), the oracle of the batched
    /// route. Every candidate endpoint of Lemma 3.5, in `[0, 2π)`, sorted,
    /// deduplicated, the rays provably blocked by their own function left
    /// out.
    ///
    /// Faster route (than `candidate_endpoints_with`) to the same values: the blocking neighbour of each ray
    /// is found *before* its `δ_E` scan, and when there is one at angular
    /// distance `D` the scan is limited to `D + 2·10⁻⁹` (a hit beyond it
    /// would be pruned: `ray_blocked` drops `t` iff `D < |t − θ| − 10⁻⁹`), so
    /// a ray stopped by its neighbour costs a walk over a few pieces instead
    /// of a tree search. A limited scan returns the same first hit as the
    /// full one whenever that hit is within the limit
    /// (`ZoneF64::first_hit_within`). Only the hits are sorted (unstably:
    /// `total_cmp`-equal values are the same bits), then merged with the
    /// already sorted roots and edge normals.
    pub(crate) fn candidate_endpoints_online(&self) -> Vec<f64> {
        let roots = self.delta_equals_r_inner();
        let (o, i) = (&self.outer, &self.inner);
        let mut hits = Vec::with_capacity(2 * (o.v.len() + i.v.len()));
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
                if let Some(t) = self.unblocked_hit(f, idx, start, level, fw, hint) {
                    hits.push(wrap(t));
                }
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

    /// The first `δ_E` hit of the horizontal ray of the extremum `idx` of
    /// `f` (start `θ`, level `ℓ`), or `None` when there is none or
    /// `ray_blocked` would prune it.
    ///
    /// `hint`: the partition point of `wrap(θ ± 10⁻¹³)` among the `δ_E`
    /// piece starts (the scan's start piece).
    fn unblocked_hit(
        &self,
        f: Func,
        idx: usize,
        start: f64,
        level: f64,
        fw: bool,
        hint: usize,
    ) -> Option<f64> {
        let d = Func::DeltaOuter;
        match self.first_blocker(f, idx, fw) {
            None => self.first_hit_within(d, start, level, fw, FULL_TURN, Some(hint)),
            Some(dist) => {
                let limit = (dist + 2e-9).min(FULL_TURN);
                let t = self.first_hit_within(d, start, level, fw, limit, Some(hint))?;
                // Kept iff not `dist < reach` (the test of `ray_blocked`).
                let reach = (t - start).abs() - 1e-9;
                (dist >= reach).then_some(t)
            }
        }
    }

    /// The classification sweep by the online route (each scan finished at
    /// once with the level tree; the oracle of the batched
    /// `classify_batched`). Classify S¹ given the sorted, deduplicated
    /// candidates `c` in one sweep: the gaps in angular order, each at its midpoint `ψ` by the
    /// definitions (Lemma 3.1, Observation 3.2, §3.2) exactly as
    /// [`Self::kind_at`] — the same f64 values and comparisons, so the same
    /// type — with three savings:
    ///
    /// * the pieces of `r_I`, `r_E`, `δ_E` holding `ψ` and the start pieces
    ///   of the four scans are tracked by cursors that advance with the
    ///   sweep (the midpoints increase; a cursor that would move back
    ///   searches), not searched per gap;
    /// * a scan that cannot decide the type is skipped: no `B_U(ψ)` means
    ///   not R-type whatever `r_E` does;
    /// * the `r_E` scan only has to say whether `r_E` meets the level before
    ///   `B_U(ψ)` (R-type iff `B_U ≤` that hit), so it is limited to
    ///   `|B_U − ψ| + 10⁻⁹`: it returns the same hit when there is one that
    ///   near and otherwise `None`, and both give the same comparison.
    ///   Mirror for `B_L` and L-type.
    ///
    /// Why a per-gap scan is still needed (the monotonicity the sweep may
    /// and may not rely on, Lemmas 3.1–3.5): between consecutive gaps the
    /// level `d = δ_E(ψ)` moves up or down. If `ψ < ψ′ < B_U(ψ)` and
    /// `d′ ≥ d` then `r_I < d ≤ d′` on `(ψ′, B_U(ψ))`, so `B_U(ψ′) ≥ B_U(ψ)`,
    /// while the first `r_E`-hit moves the other way (`E_U(ψ′) ≤ E_U(ψ)`,
    /// `r_E(E_U(ψ)) = d ≤ d′`); for `d′ ≤ d` both reverse. Either way one of
    /// the two hits moves towards the other, so the type of the next gap is
    /// not implied by the previous one and each gap is decided by its own
    /// scans, started where the cursors say. (The only one-sided
    /// implication — R-type stays R-type while `d` decreases — would still
    /// need `B_U(ψ′)` for the next gap.)
    pub(crate) fn classify_sweep_online(&self, c: &[f64]) -> CriticalF64 {
        let mut cur = SweepCursors::default();
        merge_gaps(c, |t| self.kind_sweep(t, &mut cur))
    }

    /// The type of `ψ` as [`Self::kind_at`], with the sweep's cursors.
    fn kind_sweep(&self, t: f64, cur: &mut SweepCursors) -> CriticalKind {
        let w = wrap(t);
        let d = self.delta_outer_at(t, cur.delta.at(self.piece_starts(Func::DeltaOuter), w));
        if self.below_r_inner_at(d, t, cur.r_inner.at(self.piece_starts(Func::RInner), w)) {
            let k = cur.r_outer.at(self.piece_starts(Func::ROuter), w);
            return if self.r_outer_increasing_at(t, k) {
                CriticalKind::CwUnstable
            } else {
                CriticalKind::CcwUnstable
            };
        }
        let (wf, wb) = (wrap(t + 1e-13), wrap(t - 1e-13));
        let (si, so) = (
            self.piece_starts(Func::RInner),
            self.piece_starts(Func::ROuter),
        );
        let is_r = match self.first_hit_within(
            Func::RInner,
            t,
            d,
            true,
            FULL_TURN,
            Some(cur.ri_fw.at(si, wf)),
        ) {
            None => false,
            Some(b) => {
                let limit = ((b - t) + 1e-9).min(FULL_TURN);
                let k = Some(cur.ro_fw.at(so, wf));
                match self.first_hit_within(Func::ROuter, t, d, true, limit, k) {
                    Some(e) => b <= e,
                    None => true,
                }
            }
        };
        let is_l = match self.first_hit_within(
            Func::RInner,
            t,
            d,
            false,
            FULL_TURN,
            Some(cur.ri_bw.at(si, wb)),
        ) {
            None => false,
            Some(b) => {
                let limit = ((t - b) + 1e-9).min(FULL_TURN);
                let k = Some(cur.ro_bw.at(so, wb));
                match self.first_hit_within(Func::ROuter, t, d, false, limit, k) {
                    Some(e) => b >= e,
                    None => true,
                }
            }
        };
        match (is_r, is_l) {
            (true, true) => CriticalKind::RL,
            (true, false) => CriticalKind::R,
            (false, true) => CriticalKind::L,
            (false, false) => CriticalKind::N,
        }
    }
}
