//! Test oracles of the exact classification: the route before the batches
//! — a comparison sort of the candidates, one [`ZoneExact::first_hit`] tree
//! search per scan (or the linear walk [`ZoneExact::first_hit_linear`]),
//! and the sorted roots of `δ_E = r_I` — kept verbatim so the batched
//! [`ZoneExact::critical_intervals`] can be compared with it exactly
//! (`critical_exact_batch_tests.rs`).

use std::cmp::Ordering;

use crate::exact::{Dir, Rational};

use super::{
    CriticalExact, CriticalIntervalExact, ExactDir, ExactHitFn, ExactVariationError, Func, Lifted,
    ZoneExact, dir_of,
};

impl ZoneExact {
    /// The pre-tree scan (every cell from `θ`, `O(n)` exact tests per
    /// query), kept as the test oracle of [`Self::first_hit`].
    pub(crate) fn first_hit_linear(
        &self,
        f: Func,
        from: &ExactDir,
        l2: &Rational,
        forward: bool,
    ) -> Result<Option<Lifted>, ExactVariationError> {
        let n = self.table(f).len();
        let k0 = self.cell_index(f, from);
        for step in 0..=n {
            let k = if forward {
                (k0 + step) % n
            } else {
                (k0 + n * 2 - step) % n
            };
            if let Some(h) = self.hit_in_step(f, k, l2, from, forward, step, n)? {
                return Ok(Some(h));
            }
        }
        Ok(None)
    }

    /// Every root of `δ_E = r_I` as the comparison sorts found them (the
    /// oracle of [`ZoneExact::delta_equals_r_inner`]).
    pub(crate) fn delta_equals_r_inner_sorted(
        &self,
    ) -> Result<Vec<(ExactDir, bool)>, ExactVariationError> {
        let mut br: Vec<Dir> = self.r_inner.iter().map(|c| c.start.clone()).collect();
        br.extend(self.delta.iter().map(|c| c.start.clone()));
        br.sort_by(|a, b| a.cmp_angle(b));
        br.dedup_by(|a, b| a.cmp_angle(b) == Ordering::Equal);
        let m = br.len();
        let mut out = Vec::new();
        for k in 0..m {
            let (s, t) = (&br[k], &br[(k + 1) % m]);
            let mid = Dir::new(
                s.normalized().x() + t.normalized().x(),
                s.normalized().y() + t.normalized().y(),
            )
            .unwrap_or_else(|| s.perp());
            let v = &self.inner[self.feature_at(Func::RInner, &mid)];
            let j = self.feature_at(Func::DeltaOuter, &mid);
            let nn = &self.outer_normal[j];
            let c = &self.outer_c[j];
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
            for r in roots {
                if r.in_arc(s, t) {
                    out.push((r, disc.is_zero()));
                }
            }
        }
        out.sort_by(|a, b| a.0.cmp(&b.0));
        out.dedup_by(|a, b| a.0 == b.0);
        Ok(out)
    }

    /// The per-gap route with the scans of [`ZoneExact::first_hit`] (one
    /// tree search per scan, comparison sorts): the oracle of the batched
    /// [`ZoneExact::critical_intervals`].
    pub(crate) fn critical_intervals_per_gap(&self) -> Result<CriticalExact, ExactVariationError> {
        self.critical_intervals_with(&|f, e, l, fw| self.first_hit(f, e, l, fw))
    }

    /// The pre-batch classification, verbatim, with the visibility scans
    /// done by `hit`.
    pub(crate) fn critical_intervals_with(
        &self,
        hit: ExactHitFn<'_>,
    ) -> Result<CriticalExact, ExactVariationError> {
        let roots = self.delta_equals_r_inner_sorted()?;
        let tangencies: Vec<ExactDir> = roots.iter().filter(|r| r.1).map(|r| r.0.clone()).collect();
        let mut c: Vec<ExactDir> = roots.into_iter().map(|r| r.0).collect();
        let ne = self.outer.len();
        for j in 0..ne {
            let nd = dir_of(&self.outer_normal[j]);
            let e = ExactDir::from_dir(&nd);
            let c2 = &self.outer_c[j] * &self.outer_c[j];
            let n2 = self.outer_normal[j].norm2();
            let l2 = c2 / &n2;
            for fw in [true, false] {
                if let Some(h) = hit(Func::DeltaOuter, &e, &l2, fw)? {
                    c.push(h.dir);
                }
            }
            c.push(e);
        }
        for v in &self.inner {
            let e = ExactDir::from_dir(&dir_of(v));
            let l2 = v.norm2();
            for fw in [true, false] {
                if let Some(h) = hit(Func::DeltaOuter, &e, &l2, fw)? {
                    c.push(h.dir);
                }
            }
        }
        c.sort();
        let before = c.len();
        c.dedup();
        let coincidences = before - c.len();
        let m = c.len();
        let mut intervals: Vec<CriticalIntervalExact> = Vec::new();
        for k in 0..m {
            let (lo, hi) = (&c[k], &c[(k + 1) % m]);
            let wraps = k + 1 == m;
            let probe = lo
                .rational_between(hi, wraps)
                .ok_or(ExactVariationError::GapTooNarrow { after: lo.to_f64() })?;
            let kind = self.kind_at_with(&probe, hit)?;
            match intervals.last_mut() {
                Some(last) if last.kind == kind => {
                    last.hi = Lifted {
                        turn: i32::from(wraps),
                        dir: hi.clone(),
                    }
                }
                _ => intervals.push(CriticalIntervalExact {
                    lo: lo.clone(),
                    hi: Lifted {
                        turn: i32::from(wraps),
                        dir: hi.clone(),
                    },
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
        Ok(CriticalExact {
            intervals,
            tangencies,
            coincidences,
        })
    }
}
#[cfg(test)]
mod tests {
    use super::super::*;
    use crate::mech::variation::{GenParams, ZoneF64, generate_toleranced};

    #[test]
    fn exact_and_f64_classifications_agree_on_generated_parts() {
        let mut compared = 0;
        for seed in 0..40u64 {
            let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
                continue;
            };
            let f = ZoneF64::new(&part).critical_intervals();
            let e = ZoneExact::new(&part).critical_intervals().expect("exact");
            e.agrees_with(&f, 1e-9)
                .unwrap_or_else(|m| panic!("seed {seed}: {m}"));
            compared += 1;
        }
        assert!(compared >= 30);
    }

    #[test]
    fn tree_first_hit_matches_the_linear_scan_exactly() {
        use crate::mech::variation::SplitMix;
        let tau = std::f64::consts::TAU;
        let mut compared = 0;
        for seed in 0..30u64 {
            let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
                continue;
            };
            let z = ZoneExact::new(&part);
            let mut rng = SplitMix(seed);
            for _ in 0..10 {
                let e = ExactDir::from_dir(&ExactDir::rational_near(rng.unit() * tau, 20).unwrap());
                let at = ExactDir::rational_near(rng.unit() * tau, 16).unwrap();
                let levels = [
                    z.delta_sq_at(&at),
                    z.inner[rng.next_u64() as usize % z.inner.len()].norm2(),
                ];
                for l2 in &levels {
                    for f in [Func::RInner, Func::ROuter, Func::DeltaOuter] {
                        for fw in [true, false] {
                            let a = z.first_hit(f, &e, l2, fw).unwrap();
                            let b = z.first_hit_linear(f, &e, l2, fw).unwrap();
                            assert_eq!(a, b, "seed {seed} {f:?} fw {fw}");
                            compared += 1;
                        }
                    }
                }
            }
        }
        assert!(compared > 2000);
    }

    #[test]
    fn tree_classification_matches_the_linear_oracle_exactly() {
        for seed in 0..12u64 {
            let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
                continue;
            };
            let z = ZoneExact::new(&part);
            let a = z.critical_intervals_per_gap().unwrap();
            let b = z
                .critical_intervals_with(&|f, e, l, fw| z.first_hit_linear(f, e, l, fw))
                .unwrap();
            assert_eq!(a.intervals.len(), b.intervals.len(), "seed {seed}");
            for (x, y) in a.intervals.iter().zip(&b.intervals) {
                assert!(
                    x.kind == y.kind && x.lo == y.lo && x.hi == y.hi,
                    "seed {seed}"
                );
            }
            assert_eq!(a.tangencies, b.tangencies);
            assert_eq!(a.coincidences, b.coincidences);
        }
    }
}
