//! Exact `Φ_U*` and `Φ_L*` at rational push directions (Lemma 4.6 read
//! formula by formula, Theorem 4.8), for the claim checks: values are
//! exact lifted algebraic angles ([`Lifted`]) built from the exact
//! classification ([`ZoneExact`], [`CriticalExact`]); every comparison with
//! an instance's exact rest is exact, and gaps are bounded with certified
//! angle enclosures (`exact::enclosure`).
//!
//! * `θ₀` clockwise unstable: `Φ_U*(θ₀) = L(Γ)`, the left end of the
//!   (maximal run of) clockwise-unstable interval(s) containing `θ₀`;
//! * `θ₀` R-type: `Φ_U*(θ₀) = B_U(θ₀)`, the first root of `r_I = δ_E(θ₀)`
//!   counter-clockwise of `θ₀` (`δ_E(θ₀)²` rational);
//! * otherwise `Φ_U*(θ₀) = B_U(θ_m)`, `θ_m` the left end of the next R-type
//!   interval. The level `δ_E(θ_m)²` is rational when `θ_m` is an edge
//!   normal of `P_E` (Lemma 4.4); where it is not (Lemma 4.4 fails there,
//!   `orient.lemma4.4`) the value is *not decided* and the sample is counted
//!   as such;
//! * no R-type angle: unbounded (`None`).
//!
//! `Φ_L*` is `Φ_U*` of the part reflected in the x-axis. The values come
//! from [`UpperBoundExact`] (`O(n)` exact operations to prepare outside
//! near-ties, `O(log m)` plus one scan per value).

use crate::exact::enclosure::{angle_of_dir, pi};
use crate::exact::{Dir, Rational, Sign};
use crate::geom::QPoint;
use crate::io::toleranced_part::{ConvexLocation, TolerancedPart, locate_in_convex};
use crate::mech::variation::{
    CriticalExact, ExactDir, Lifted, UpperBoundExact, ZoneExact, exact_rest,
};

/// Exact `Φ_U*` of one toleranced part: the mech-level
/// [`UpperBoundExact`] (prepared in `O(n)` exact operations outside
/// near-ties), with the type at every start re-derived from the definitions
/// ([`ZoneExact::kind_at`]) and checked against its interval's.
pub(crate) struct ExactUpper {
    /// The exact zone.
    pub zone: ZoneExact,
    /// Its exact critical intervals.
    pub crit: CriticalExact,
    /// `Φ_U*` ready to evaluate.
    bound: UpperBoundExact,
}

/// Why an exact value was not decided.
pub(crate) type Undecided = String;

impl ExactUpper {
    /// Classify `part` exactly.
    pub fn new(part: &TolerancedPart) -> Result<ExactUpper, Undecided> {
        let zone = ZoneExact::new(part);
        let crit = zone.critical_intervals().map_err(|e| e.to_string())?;
        let bound = UpperBoundExact::new(&zone, &crit).map_err(|e| e.to_string())?;
        Ok(ExactUpper { zone, crit, bound })
    }

    /// Index of the critical interval whose half-open `[lo, hi)` holds `e`.
    pub fn locate(&self, e: &ExactDir) -> usize {
        self.bound.locate(&self.crit, e)
    }

    /// `Φ_U*(u)` lifted on the real line with `u ∈ [0, 2π)` at turn 0
    /// (`Ok(None)`: no R-type angle, instances turn arbitrarily close to a
    /// full turn). `Err` when `u` lies on a critical-interval end (the
    /// sample is skipped) or the level is algebraic (see the module docs).
    pub fn upper(&self, u: &Dir) -> Result<Option<Lifted>, Undecided> {
        let e = ExactDir::from_dir(u);
        let ivs = &self.crit.intervals;
        if ivs.is_empty() {
            return Err("no critical interval".into());
        }
        let k = self.locate(&e);
        if ivs[k].lo == e {
            return Err("start on a critical-interval end".into());
        }
        let kind = self.zone.kind_at(u).map_err(|err| err.to_string())?;
        if kind != ivs[k].kind {
            return Err(format!(
                "type at the start ({kind:?}) differs from its interval's ({:?})",
                ivs[k].kind
            ));
        }
        self.bound
            .upper(&self.zone, &self.crit, u)
            .map_err(|err| err.to_string())
    }
}

/// Reflect a ring in the x-axis (keeping counter-clockwise order).
pub(crate) fn mirror_ring(p: &[QPoint]) -> Vec<QPoint> {
    p.iter()
        .rev()
        .map(|q| QPoint::new(q.x.clone(), -q.y.clone()))
        .collect()
}

/// Reflect a direction in the x-axis.
pub(crate) fn mirror_dir(d: &Dir) -> Dir {
    Dir::new(d.x().clone(), -d.y().clone()).unwrap_or_else(Dir::zero)
}

/// The part reflected in the x-axis (origin stays at `(0, 0)`).
pub(crate) fn mirror_part(part: &TolerancedPart) -> TolerancedPart {
    TolerancedPart {
        name: part.name.clone(),
        inner: mirror_ring(&part.inner),
        outer: mirror_ring(&part.outer),
        origin: QPoint::new(part.origin.x.clone(), -part.origin.y.clone()),
        notes: Vec::new(),
    }
}

/// Exact `Φ_U*` and (through the mirror) `Φ_L*` of one part.
pub(crate) struct ExactBounds {
    /// `Φ_U*` of the part.
    pub up: ExactUpper,
    /// `Φ_U*` of the mirrored part (`Φ_L*(θ) = −Φ_U^mirror(−θ)`).
    pub down: ExactUpper,
}

impl ExactBounds {
    /// Classify the part and its mirror exactly.
    pub fn new(part: &TolerancedPart) -> Result<ExactBounds, Undecided> {
        Ok(ExactBounds {
            up: ExactUpper::new(part)?,
            down: ExactUpper::new(&mirror_part(part))?,
        })
    }
}

/// Exact push of a convex ccw polygon (about the origin) at `u`: the rest,
/// lifted next to `u` (`u ∈ [0, 2π)` at turn 0) by the sense of rotation.
/// `None` for an equilibrium start, a tied contact or a semi-stable foot.
pub(crate) fn lifted_rest(poly: &[QPoint], u: &Dir) -> Option<Lifted> {
    let rest = exact_rest(poly, u)?;
    let dot = |p: &QPoint| u.x() * &p.x + u.y() * &p.y;
    let w = poly.iter().max_by(|a, b| dot(a).cmp(&dot(b)))?;
    let sense = (u.x() * &w.y - u.y() * &w.x).sign();
    let (e, r) = (ExactDir::from_dir(u), ExactDir::from_dir(&rest));
    let turn = match sense {
        Sign::Negative => i32::from(r < e),  // ccw: rest after u
        Sign::Positive => -i32::from(r > e), // cw: rest before u
        Sign::Zero => return None,
    };
    Some(Lifted { turn, dir: r })
}

/// `P_I ⊆ W ⊆ P_E`, exactly (vertex tests on convex rings).
pub(crate) fn in_zone(part: &TolerancedPart, w: &[QPoint]) -> bool {
    w.len() >= 3
        && w.iter()
            .all(|p| locate_in_convex(p, &part.outer) != ConvexLocation::Outside)
        && part
            .inner
            .iter()
            .all(|p| locate_in_convex(p, w) != ConvexLocation::Outside)
}

/// A certified upper bound (radians, rational) on `bound − rest` for exact
/// lifted angles with `rest ≤ bound`: a rational direction `q` at or past
/// `bound` is found from f64 and confirmed exactly, then
/// `angle(q) − angle(rest)` is bounded with certified enclosures of the two
/// angles and of π. `None` if no such `q` was confirmed.
pub(crate) fn certified_gap(rest: &Lifted, rest_dir: &Dir, bound: &Lifted) -> Option<Rational> {
    const BITS: u32 = 96;
    let b = bound.to_f64();
    for off in [1e-13, 1e-11, 1e-9, 1e-7] {
        let t = b + off;
        let q = ExactDir::rational_near(t, 52)?;
        let qe = ExactDir::from_dir(&q);
        let turn = (t / std::f64::consts::TAU).floor() as i32;
        // The representative of q at turn `turn` must be ≥ bound.
        let ql = Lifted { turn, dir: qe };
        if ql < *bound {
            continue;
        }
        let two_pi = pi(BITS);
        let dt = ql.turn - rest.turn;
        let turns = Rational::from_int(2 * i64::from(dt));
        let tp = if dt >= 0 {
            &two_pi.hi * &turns
        } else {
            &two_pi.lo * &turns
        };
        let gap = &angle_of_dir(&q, BITS).hi - &angle_of_dir(rest_dir, BITS).lo + tp;
        return Some(gap);
    }
    None
}
