//! The lower and upper push functions `Φ_L*`, `Φ_U*` (paper §4, Lemma 4.6,
//! Theorem 4.8), f64 fast path.
//!
//! * `θ` clockwise unstable: `Φ_U*(θ) = L(Π)` of its unstable interval;
//! * `θ` R-type: `Φ_U*(θ) = B_U(θ)`;
//! * otherwise `Φ_U*(θ) = B_U(θ_m)`, `θ_m` the closest R-type angle
//!   counter-clockwise (the left end of the next R-type interval, a local
//!   minimum of `r_E` by Lemma 4.4); no R-type angle at all: `θ + 2π`
//!   (Lemma 4.6, "arbitrarily close to 2π").
//!
//! `Φ_L*` is the mirror image (ccw unstable → `U(Π)`, L-type → `B_L(θ)`,
//! otherwise `B_L` of the closest L-type angle clockwise). Values are
//! **lifted**: `Φ_U*(θ)` is a real number near `θ` (in `[θ − 2π, θ + 2π]`),
//! so `|Φ(Θ)| = Φ_U*(U(Θ)) − Φ_L*(L(Θ))` needs no wrap-around case.

use std::f64::consts::TAU;

use super::critical_f64::{CriticalF64, CriticalKind};
use super::zone_f64::{Func, ZoneF64};

/// `Φ_L*` and `Φ_U*` of a toleranced part, ready to evaluate (f64).
#[derive(Clone, Debug)]
pub struct PushBoundsF64 {
    /// The bounding functions.
    pub zone: ZoneF64,
    /// The critical intervals.
    pub critical: CriticalF64,
    /// Per interval: the constant `Φ_U*` value for the types where it is
    /// constant, relative to the interval's `lo` (lifted), or `None` for R-type.
    upper_const: Vec<Option<f64>>,
    /// Per interval: the constant `Φ_L*` value relative to the interval's `lo`.
    lower_const: Vec<Option<f64>>,
}

impl PushBoundsF64 {
    /// Build from the zone (computes the critical intervals; Theorem 4.8).
    ///
    /// Work beyond the classification: the nearest R-type interval ccw and
    /// L-type interval cw of every interval in two passes over two turns
    /// (`O(m)`, `m = O(n)` intervals, Lemma 3.5), and `B_U(θ_m)` / `B_L(θ_m)`
    /// once per R-/L-type interval and lift (an interval before and after
    /// the wrap sees `θ_m` one turn apart: at most two scans per R-type
    /// interval, memoised — the value is the same f64 the per-interval scan
    /// gave, so `Φ_U*`, `Φ_L*` are unchanged bit for bit). So `O(m)` scans,
    /// each one [`ZoneF64::first_hit`] (`O(log d)` tree finger search for a
    /// hit `d` pieces away: `O(n log n)` at worst, linear when the hits are
    /// near — the remaining log factor of Theorem 4.8's `O(n)`, see
    /// [`ZoneF64::critical_intervals`]). An evaluation [`Self::upper`] /
    /// [`Self::lower`] is `O(log m)` (locating `θ`) plus one scan on R-/L-type
    /// intervals.
    pub fn new(zone: ZoneF64) -> PushBoundsF64 {
        let critical = zone.critical_intervals();
        let ivs = &critical.intervals;
        let m = ivs.len();
        // Nearest R-type interval ccw of each interval (offset 1..=m) and
        // nearest L-type interval cw, in one pass each over two turns.
        let mut next_r: Vec<Option<usize>> = vec![None; m];
        let mut seen: Option<usize> = None;
        for i in (0..2 * m).rev() {
            if i < m {
                next_r[i] = seen.map(|p| p % m);
            }
            if ivs[i % m].kind.is_r() {
                seen = Some(i);
            }
        }
        let mut prev_l: Vec<Option<usize>> = vec![None; m];
        let mut seen: Option<usize> = None;
        for i in 0..2 * m {
            if i >= m {
                prev_l[i - m] = seen.map(|p| p % m);
            }
            if ivs[i % m].kind.is_l() {
                seen = Some(i);
            }
        }
        let mut upper_const = vec![None; m];
        let mut lower_const = vec![None; m];
        // B_U(θ_m) / B_L(θ_m) per (interval, lifted θ_m bits): the lifts of
        // one θ_m differ by whole turns (at most two per interval here).
        let mut memo_u: Vec<Vec<(u64, f64)>> = vec![Vec::new(); m];
        let mut memo_l: Vec<Vec<(u64, f64)>> = vec![Vec::new(); m];
        let memo = |tab: &mut Vec<Vec<(u64, f64)>>, j: usize, tm: f64, fw: bool| -> f64 {
            if let Some(&(_, v)) = tab[j].iter().find(|e| e.0 == tm.to_bits()) {
                return v;
            }
            let d = zone.delta_outer(tm);
            let v = zone.first_hit(Func::RInner, tm, d, fw).unwrap_or(if fw {
                tm + TAU
            } else {
                tm - TAU
            });
            tab[j].push((tm.to_bits(), v));
            v
        };
        for k in 0..m {
            let iv = ivs[k];
            upper_const[k] = match iv.kind {
                CriticalKind::CwUnstable => Some(iv.lo),
                k2 if k2.is_r() => None,
                _ => Some(match next_r[k] {
                    Some(j) => {
                        let mut tm = ivs[j].lo;
                        while tm < iv.hi - 1e-9 {
                            tm += TAU;
                        }
                        memo(&mut memo_u, j, tm, true)
                    }
                    None => f64::INFINITY,
                }),
            };
            lower_const[k] = match iv.kind {
                CriticalKind::CcwUnstable => Some(iv.hi),
                k2 if k2.is_l() => None,
                _ => Some(match prev_l[k] {
                    Some(j) => {
                        let mut tm = ivs[j].hi;
                        while tm > iv.lo + 1e-9 {
                            tm -= TAU;
                        }
                        memo(&mut memo_l, j, tm, false)
                    }
                    None => f64::NEG_INFINITY,
                }),
            };
        }
        PushBoundsF64 {
            zone,
            critical,
            upper_const,
            lower_const,
        }
    }

    /// Lift `θ` into interval `k`: the representative `θ + 2πj` in `[lo, hi)`.
    fn lift(&self, k: usize, theta: f64) -> f64 {
        let iv = self.critical.intervals[k];
        let mut t = theta + ((iv.lo - theta) / TAU).ceil() * TAU;
        if t >= iv.hi {
            t -= TAU;
        }
        if t < iv.lo {
            t += TAU;
        }
        t
    }

    /// `Φ_U*(θ)`, lifted so that it is comparable with `θ` (the result minus
    /// `θ` is the signed rotation bound). `+∞` when no R-type angle exists.
    pub fn upper(&self, theta: f64) -> f64 {
        let k = self.critical.locate(theta);
        let t = self.lift(k, theta);
        let v = match self.upper_const[k] {
            Some(v) => v,
            None => {
                let d = self.zone.delta_outer(t);
                self.zone
                    .first_hit(Func::RInner, t, d, true)
                    .unwrap_or(t + TAU)
            }
        };
        v + (theta - t)
    }

    /// `Φ_L*(θ)`, lifted like [`Self::upper`]. `−∞` when no L-type angle exists.
    pub fn lower(&self, theta: f64) -> f64 {
        let k = self.critical.locate(theta);
        let t = self.lift(k, theta);
        let v = match self.lower_const[k] {
            Some(v) => v,
            None => {
                let d = self.zone.delta_outer(t);
                self.zone
                    .first_hit(Func::RInner, t, d, false)
                    .unwrap_or(t - TAU)
            }
        };
        v + (theta - t)
    }

    /// `|Φ(Θ)|` for `Θ = [lo, hi]` (lifted, `hi ≥ lo`).
    pub fn image_length(&self, lo: f64, hi: f64) -> f64 {
        self.upper(hi) - self.lower(lo)
    }
}
