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
use super::scan_batch::ScanBatch;
use super::zone_f64::{FULL_TURN, Func, ZoneF64};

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
    /// **`O(n)`** (word-RAM; [`ZoneF64::critical_intervals`] for the
    /// classification). Beyond it: the nearest R-type interval ccw and
    /// L-type interval cw of every interval in two passes over two turns
    /// (`O(m)`, `m = O(n)` intervals, Lemma 3.5), and `B_U(θ_m)` / `B_L(θ_m)`
    /// once per R-/L-type interval and lift (an interval before and after
    /// the wrap sees `θ_m` one turn apart: at most two scans per R-type
    /// interval, memoised by the lift's bits), all `O(m)` scans in one
    /// batch of `r_I` scans, `O(n + m)`: the tree within the batch's node
    /// budget, the rest offline ([`super::scan_batch`]; the same values as
    /// one [`ZoneF64::first_hit`] each, so `Φ_U*`, `Φ_L*` are unchanged bit
    /// for bit — the online route is the test oracle). An evaluation [`Self::upper`] /
    /// [`Self::lower`] is `O(log m)` (locating `θ`) plus, on R-/L-type
    /// intervals, one online scan (`O(log n)`).
    pub fn new(zone: ZoneF64) -> PushBoundsF64 {
        let critical = zone.critical_intervals();
        Self::with_critical(zone, critical, Route::Batched)
    }

    /// [`Self::new`] by the online route (every scan finished at once with
    /// the level tree): the test oracle of the batched route.
    #[cfg(test)]
    pub(crate) fn new_online(zone: ZoneF64) -> PushBoundsF64 {
        let critical = zone.critical_intervals_online();
        Self::with_critical(zone, critical, Route::Online)
    }

    /// The push bounds from the zone's critical intervals, their constants
    /// scanned by `route`.
    fn with_critical(zone: ZoneF64, critical: CriticalF64, route: Route) -> PushBoundsF64 {
        let (upper_const, lower_const) = constants(&zone, &critical, route);
        PushBoundsF64 {
            zone,
            critical,
            upper_const,
            lower_const,
        }
    }

    /// The per-interval constants (`upper_const`, `lower_const`), for the tests.
    #[cfg(test)]
    pub(crate) fn constants(&self) -> (&[Option<f64>], &[Option<f64>]) {
        (&self.upper_const, &self.lower_const)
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

/// How the `B_U(θ_m)` / `B_L(θ_m)` scans are done.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Route {
    /// One [`ScanBatch`] (the construction).
    Batched,
    /// One [`ZoneF64::first_hit`] each (the test oracle).
    #[cfg(test)]
    Online,
}

/// Per critical interval: the constant `Φ_U*` / `Φ_L*` values (`None` on
/// R- / L-type intervals), see [`PushBoundsF64::new`].
fn constants(
    zone: &ZoneF64,
    critical: &CriticalF64,
    route: Route,
) -> (Vec<Option<f64>>, Vec<Option<f64>>) {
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
    // The scans B_U(θ_m) / B_L(θ_m), one per (interval, direction, lifted
    // θ_m bits): the lifts of one θ_m differ by whole turns (at most two
    // per interval here). `Need::Scan(s)`: the value is scan `s`'s.
    let mut batch = ScanBatch::new(zone, Func::RInner, 2 * m);
    let mut scans: Vec<(f64, bool)> = Vec::new();
    let mut online: Vec<Option<f64>> = Vec::new();
    let mut memo: [Vec<Vec<(u64, usize)>>; 2] = [vec![Vec::new(); m], vec![Vec::new(); m]];
    let mut scan = |j: usize, tm: f64, fw: bool| -> Need {
        let tab = &mut memo[usize::from(fw)][j];
        if let Some(&(_, s)) = tab.iter().find(|e| e.0 == tm.to_bits()) {
            return Need::Scan(s);
        }
        let d = zone.delta_outer(tm);
        let s = scans.len();
        scans.push((tm, fw));
        match route {
            Route::Batched => {
                batch.push(tm, d, fw, FULL_TURN, None);
            }
            #[cfg(test)]
            Route::Online => online.push(zone.first_hit(Func::RInner, tm, d, fw)),
        }
        tab.push((tm.to_bits(), s));
        Need::Scan(s)
    };
    let mut upper: Vec<Need> = Vec::with_capacity(m);
    let mut lower: Vec<Need> = Vec::with_capacity(m);
    for k in 0..m {
        let iv = ivs[k];
        upper.push(match iv.kind {
            CriticalKind::CwUnstable => Need::Value(Some(iv.lo)),
            k2 if k2.is_r() => Need::Value(None),
            _ => match next_r[k] {
                Some(j) => {
                    let mut tm = ivs[j].lo;
                    while tm < iv.hi - 1e-9 {
                        tm += TAU;
                    }
                    scan(j, tm, true)
                }
                None => Need::Value(Some(f64::INFINITY)),
            },
        });
        lower.push(match iv.kind {
            CriticalKind::CcwUnstable => Need::Value(Some(iv.hi)),
            k2 if k2.is_l() => Need::Value(None),
            _ => match prev_l[k] {
                Some(j) => {
                    let mut tm = ivs[j].hi;
                    while tm > iv.lo + 1e-9 {
                        tm -= TAU;
                    }
                    scan(j, tm, false)
                }
                None => Need::Value(Some(f64::NEG_INFINITY)),
            },
        });
    }
    if route == Route::Batched {
        online = batch.finish();
    }
    let value = |n: Need| match n {
        Need::Value(v) => v,
        Need::Scan(s) => {
            let (tm, fw) = scans[s];
            Some(online[s].unwrap_or(if fw { tm + TAU } else { tm - TAU }))
        }
    };
    (
        upper.into_iter().map(value).collect(),
        lower.into_iter().map(value).collect(),
    )
}

/// A constant of [`constants`]: known, or the value of a scan.
#[derive(Clone, Copy)]
enum Need {
    Value(Option<f64>),
    Scan(usize),
}
