//! The per-gap route of the f64 classification, kept as the test oracle
//! of the one-sweep classification in [`super`]: every gap classified at
//! its midpoint by fresh visibility scans, and every candidate ray scanned
//! from scratch (the route before the sweep; the tests in
//! `f64_oracle_tests.rs` compare the two bit for bit).

use super::*;

impl ZoneF64 {
    /// The candidates; with `prune`, the horizontal hits whose ray is
    /// provably blocked (see [`Self::ray_blocked`]) are left out.
    ///
    /// **Only the first `δ_E` hit of each horizontal ray is taken (Lemma 3.5),
    /// and that suffices.** The type of `ψ` changes only where `B_U`, `B_L`
    /// or the first `r_E`-hits at level `ℓ = δ_E(ψ)` jump, i.e. where `ℓ`
    /// passes the level of a local maximum of `r_I` (vertex `v`, angle
    /// `θ_v`) or a local minimum of `r_E` (edge `j`, angle `θ_j`) that the
    /// ray reaches unobstructed. Let `φ` be a *later* hit: `δ_E(φ) = |v|`,
    /// `φ` beyond the first hit `θ₁` (say left of `θ_v`; right is the mirror),
    /// with `r_I < |v|` on `(φ, θ_v)` (else `B_U` does not jump at `φ`).
    ///
    /// * `r_I` maximum. `δ_E(θ₁) = δ_E(φ) = |v|`. If `δ_E < |v|` somewhere in
    ///   `(φ, θ₁)`, `δ_E` has a local minimum `m` there below `|v|`, which is
    ///   a local minimum of `r_E` with `r_E(m) = δ_E(m) < |v|`
    ///   (Observation 2.1). For `ψ` near `φ` on either side the right ray at
    ///   `ℓ ≈ |v|` starts with `r_E(ψ) ≥ δ_E(ψ) = ℓ` and meets `r_E = ℓ`
    ///   before `m` — while `r_I < ℓ` on `[ψ, m]` (its maximum there is
    ///   `< |v|`), so before `B_U(ψ)`: `ψ` is not R-type on either side and
    ///   the jump of `B_U` at `φ` changes no type. (The left ray, hence
    ///   L-ness, does not see `θ_v`.) Otherwise `δ_E ≥ |v|` on `[φ, θ₁]`
    ///   with equality at `θ₁`, so `θ₁` is itself a local minimum of `δ_E`,
    ///   hence of `r_E`, at level `h_j = |v|` (a tie); its own leftward ray
    ///   at the same level hits `φ` first (or an earlier touching minimum,
    ///   whose ray continues the chain), so `φ` is a candidate anyway.
    /// * `r_E` minimum (level `h_j`, ray to the right from `θ_j`, first hit
    ///   `θ'`, later hit `φ`). The left `r_E`-hit of `ψ ≈ φ` jumps across
    ///   `θ_j` only if `r_E > h_j` on `(θ_j, φ)`. Then `δ_E ≥ h_j` on
    ///   `[θ', φ]` (a dip below would be a local minimum of `r_E` below
    ///   `h_j`), and with `δ_E > h_j` on `(θ_j, θ')` the point `θ'` is a
    ///   local minimum of `δ_E`, so of `r_E`, with value `h_j` inside
    ///   `(θ_j, φ)` — contradicting `r_E > h_j` there. So nothing jumps at
    ///   `φ`, except in the tie `r_E(θ') = h_j`, where `θ'`'s own ray
    ///   supplies the next hit as above.
    ///
    /// The test `lemma_3_5_first_hit_suffices_all_hits_classify_alike`
    /// (f64_oracle_tests.rs) checks this against every hit on generated,
    /// thin-zone and near-tie parts.
    pub(super) fn candidate_endpoints_with(&self, hit: HitFn<'_>, prune: bool) -> Vec<f64> {
        let mut c = self.delta_equals_r_inner();
        let o = &self.outer;
        for j in 0..o.v.len() {
            c.push(o.normal[j]);
            for fw in [true, false] {
                if let Some(t) = hit(Func::DeltaOuter, o.normal[j], o.dist[j], fw)
                    && !(prune && self.ray_blocked(Func::ROuter, j, t, fw))
                {
                    c.push(wrap(t));
                }
            }
        }
        let i = &self.inner;
        for k in 0..i.v.len() {
            for fw in [true, false] {
                if let Some(t) = hit(Func::DeltaOuter, i.vangle[k], i.vnorm[k], fw)
                    && !(prune && self.ray_blocked(Func::RInner, k, t, fw))
                {
                    c.push(wrap(t));
                }
            }
        }
        c.sort_by(f64::total_cmp);
        c.dedup_by(|a, b| (*a - *b).abs() < ANGLE_EPS);
        if c.len() > 1 && (c[0] + TAU - c[c.len() - 1]) < ANGLE_EPS {
            c.pop();
        }
        c
    }

    /// `true` when the horizontal ray of Lemma 3.5 from a local extremum to
    /// its first `δ_E` hit `t` (lifted) provably crosses its own function
    /// first, so `t` is no endpoint ("otherwise, θ cannot make any
    /// endpoint"):
    ///
    /// * `Func::RInner`, vertex `k` (level `|v_k|`): `B_U`/`B_L` only jump at
    ///   `t` if `r_I < |v_k|` on the open ray; a vertex `v'` with
    ///   `|v'| > |v_k|` in direction strictly between gives
    ///   `r_I(∠v') ≥ |v'| > |v_k|`;
    /// * `Func::ROuter`, edge `j` (level `h_j`): the `r_E` hits only jump if
    ///   `r_E > h_j` on the ray; an edge `j'` with `h_{j'} < h_j` and normal
    ///   strictly between gives `r_E(θ_{j'}) = h_{j'} < h_j`.
    ///
    /// Only the [`BLOCK_SCAN`] neighbours are looked at, with margins, so a
    /// `false` only means "not shown blocked" (the candidate is kept).
    pub(super) fn ray_blocked(&self, f: Func, idx: usize, t: f64, forward: bool) -> bool {
        let (angles, levels, above) = match f {
            Func::RInner => (&self.inner.vangle, &self.inner.vnorm, true),
            _ => (&self.outer.normal, &self.outer.dist, false),
        };
        let n = angles.len();
        let (start, level) = (angles[idx], levels[idx]);
        let margin = 1e-9 * (1.0 + level.abs());
        let reach = (t - start).abs() - 1e-9;
        let mut travelled = 0.0;
        let mut prev = start;
        for s in 1..=BLOCK_SCAN.min(n.saturating_sub(1)) {
            let k = if forward {
                (idx + s) % n
            } else {
                (idx + n - s) % n
            };
            let step = if forward {
                (angles[k] - prev).rem_euclid(TAU)
            } else {
                (prev - angles[k]).rem_euclid(TAU)
            };
            travelled += step;
            prev = angles[k];
            if travelled >= reach {
                return false;
            }
            let blocks = if above {
                levels[k] > level + margin
            } else {
                levels[k] < level - margin
            };
            if blocks && travelled > 1e-9 {
                return true;
            }
        }
        false
    }

    /// The route the sweep replaced — per-ray candidates pruned after their
    /// scan, a stable sort, each gap classified by [`Self::kind_at`]'s
    /// definitions with four full scans — on the pre-shortcut scan
    /// (`first_hit_reference`): the bit-for-bit oracle of
    /// [`Self::critical_intervals`].
    pub(crate) fn critical_intervals_per_gap(&self) -> CriticalF64 {
        let hit: HitFn<'_> = &|f, t, l, fw| self.first_hit_reference(f, t, l, fw);
        self.classify_gaps(hit, true)
    }

    /// The candidates by the per-ray route (scan, then prune; stable
    /// sort) on the pre-shortcut scan: the oracle of [`Self::candidate_endpoints`].
    pub(crate) fn candidate_endpoints_per_ray(&self) -> Vec<f64> {
        self.candidate_endpoints_with(&|f, t, l, fw| self.first_hit_reference(f, t, l, fw), true)
    }

    /// The unpruned classification with the visibility scans done by `hit`
    /// (the test oracle: every candidate of Lemma 3.5 is kept).
    pub(crate) fn critical_intervals_with(&self, hit: HitFn<'_>) -> CriticalF64 {
        self.classify_gaps(hit, false)
    }

    pub(super) fn classify_gaps(&self, hit: HitFn<'_>, prune: bool) -> CriticalF64 {
        let c = self.candidate_endpoints_with(hit, prune);
        self.classify_candidates(&c, hit)
    }

    /// The Lemma 3.5 oracle without the "first hit" restriction: every
    /// angle where the horizontal ray from a local maximum of `r_I` or a
    /// local minimum of `r_E` meets `δ_E` within a turn, in both directions,
    /// is a candidate (plus the roots of `δ_E = r_I` and the minima of
    /// `r_E`); the gaps are classified as in [`Self::critical_intervals`].
    /// See [`Self::candidate_endpoints_with`] for why the first hit suffices.
    pub(crate) fn critical_intervals_all_hits(&self) -> CriticalF64 {
        let hit: HitFn<'_> = &|f, t, l, fw| self.first_hit(f, t, l, fw);
        let mut c = self.delta_equals_r_inner();
        let mut rays: Vec<(f64, f64)> = Vec::new();
        let o = &self.outer;
        for j in 0..o.v.len() {
            c.push(o.normal[j]);
            rays.push((o.normal[j], o.dist[j]));
        }
        let i = &self.inner;
        for k in 0..i.v.len() {
            rays.push((i.vangle[k], i.vnorm[k]));
        }
        let cap = 4 * (o.v.len() + i.v.len()) + 8;
        for (start, level) in rays {
            for fw in [true, false] {
                let mut t = start;
                for _ in 0..cap {
                    let Some(nx) = hit(Func::DeltaOuter, t, level, fw) else {
                        break;
                    };
                    if (nx - start).abs() > TAU - ANGLE_EPS {
                        break;
                    }
                    c.push(wrap(nx));
                    t = nx;
                }
            }
        }
        c.sort_by(f64::total_cmp);
        c.dedup_by(|a, b| (*a - *b).abs() < ANGLE_EPS);
        if c.len() > 1 && (c[0] + TAU - c[c.len() - 1]) < ANGLE_EPS {
            c.pop();
        }
        self.classify_candidates(&c, hit)
    }

    /// Classify S¹ given the sorted, deduplicated candidate endpoints `c`:
    /// each gap at its midpoint with [`Self::kind_at`]'s definitions and
    /// the scans of `hit` (the per-gap route, kept for the test oracles).
    pub(super) fn classify_candidates(&self, c: &[f64], hit: HitFn<'_>) -> CriticalF64 {
        merge_gaps(c, |t| self.kind_at_with(t, hit))
    }
}
