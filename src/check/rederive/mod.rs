//! The checker's own, independent re-derivation of the exact transfer
//! functions (push, squeeze, push-squeeze) of a part.
//!
//! This file deliberately shares no code with `mech` or `plan`: it works from
//! the part's exact hull and center of mass only, with exact sign tests
//! (filtered, never deciding on a floating-point value), and a differential
//! test compares its output with `mech`'s.
//!
//! # Method
//!
//! For a strictly convex counter-clockwise hull `h_0 … h_{n−1}` seen from a
//! centre `c` (the center of mass for a push, the origin of the difference
//! body `Q = P ⊕ (−P)` for a squeeze), with edges `d_i = h_{i+1} − h_i`,
//! outward normals `n_i = (d_i.y, −d_i.x)` and `w_i = h_i − c`:
//!
//! * edge `i` with `(sign⟨d_i, w_i⟩, sign⟨d_i, w_{i+1}⟩)` equal to `(−,+)` is
//!   a **stable** direction `n_i`; `(0,+)` is **semi-stable reached from the
//!   counter-clockwise side** (flows arriving from larger angles may stop or
//!   continue clockwise); `(−,0)` is **semi-stable reached from the clockwise
//!   side** (continuing counter-clockwise); otherwise the normal is not
//!   critical;
//! * vertex `i` is **unstable** at direction `w_i` iff
//!   `⟨d_{i−1}, w_i⟩ > 0 > ⟨d_i, w_i⟩`.
//!
//! Between consecutive critical directions the radius function is strictly
//! monotone; the flow on each arc is read from the critical point at its
//! clockwise end and cross-checked against the one at its counter-clockwise
//! end ([`RederiveError::InconsistentFlow`] if they disagree, which exact
//! input cannot produce). Outcomes follow the flow, continuing through
//! semi-stable points reached from their accepting side.
//!
//! Everything is first derived on the full circle `[0, 2π)` and then reduced
//! modulo the symmetry `2π/k` of the hull about `c`. Every direction vector in
//! the output is normalized (divided by the larger absolute value of its
//! components), so equal directions are equal vectors; still, compare
//! directions with [`same_direction`] or [`cmp_angle`].

mod circle;
mod difference_body;
mod integer_path;
mod push_squeeze;

use std::borrow::Cow;
use std::cmp::Ordering;

use crate::exact::Rational;
use crate::geom::{Part, QPoint, canonical_mod, cmp_angle, same_direction};

use circle::{Circle, build_circle, critical_points, symmetry, validate};
pub use difference_body::difference_body;
pub use push_squeeze::push_squeeze_steps;

/// An exact transfer function reduced modulo the part's symmetry: rest
/// directions, breakpoints, and for each step (open arc between consecutive
/// breakpoints) the contiguous counter-clockwise run of rests it may end at.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckedSteps {
    /// The symmetry order `k ∈ {1, 2, 4}`: the transfer function commutes
    /// with rotation by `2π/k`, and every direction below is the
    /// representative in `[0, 2π/k)`.
    pub symmetry: u32,
    /// Rest directions (contact directions where a part may settle):
    /// canonical representatives in `[0, 2π/k)`, sorted by angle, distinct.
    pub rests: Vec<QPoint>,
    /// Breakpoints: canonical representatives in `[0, 2π/k)`, sorted by
    /// angle, distinct. Step `j` is the open counter-clockwise arc from
    /// `breaks[j]` to `breaks[(j + 1) % n]` (the last step wraps through
    /// `2π/k ≡ 0`; with a single break it is the whole circle minus it).
    pub breaks: Vec<QPoint>,
    /// For each step `j`, `(first, last)`: indices into `rests` of the
    /// contiguous counter-clockwise run `first, first+1, …, last` (mod the
    /// number of rests) of the possible outcomes of a contact direction
    /// strictly inside step `j`.
    pub steps: Vec<(usize, usize)>,
    /// For each break `j`, the outcome run of a contact direction exactly at
    /// `breaks[j]`, or `None` when it is undetermined (an unstable
    /// equilibrium: the part may go either way).
    pub at_breaks: Vec<Option<(usize, usize)>>,
}

/// Where a direction lies relative to the breaks of a [`CheckedSteps`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside step `j`.
    InStep(usize),
    /// Exactly at break `j`.
    AtBreak(usize),
}

/// Why the transfer function cannot be re-derived.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum RederiveError {
    /// The hull has fewer than 3 vertices.
    #[error("the convex hull has {0} vertices; at least 3 are needed")]
    TooFewVertices(usize),
    /// The hull is not strictly convex and counter-clockwise.
    #[error("the convex hull is not strictly convex and counter-clockwise (at vertex {0})")]
    NotStrictlyConvex(usize),
    /// The center of mass is not strictly inside the hull.
    #[error("the center of mass is not strictly inside the convex hull (hull edge {0})")]
    ComNotInside(usize),
    /// The flow on an arc read from its two ends disagrees (impossible for
    /// exact input; a bug if it happens).
    #[error("inconsistent flow on the arc after critical direction {0}")]
    InconsistentFlow(usize),
    /// Any other internal inconsistency (impossible for exact input).
    #[error("internal inconsistency in the re-derivation: {0}")]
    Inconsistent(&'static str),
}

/// `true` when `v`'s angle lies in `[0, 2π/k)`.
fn in_fundamental(v: &QPoint, k: u32) -> bool {
    let c = canonical_mod(v, k);
    // Identical coordinates are the same direction (no predicate needed).
    c == *v || same_direction(&c, v)
}

/// Index of the direction `v` in the angle-sorted `list`.
fn index_of(list: &[QPoint], v: &QPoint) -> Result<usize, RederiveError> {
    // Identical coordinates compare equal without a (zero-sign, hence
    // exact-fallback) angle predicate.
    list.binary_search_by(|p| {
        if p == v {
            std::cmp::Ordering::Equal
        } else {
            cmp_angle(p, v)
        }
    })
    .map_err(|_| RederiveError::Inconsistent("a direction is missing from its list"))
}

/// Reduce a full-circle transfer function modulo rotation by `2π/k`.
fn reduce(circle: &Circle, k: u32) -> Result<CheckedSteps, RederiveError> {
    let rests: Vec<QPoint> = circle
        .crits
        .iter()
        .filter(|c| c.kind.is_rest() && in_fundamental(&c.v, k))
        .map(|c| c.v.clone())
        .collect();
    if rests.is_empty() {
        return Err(RederiveError::Inconsistent("no rest direction"));
    }
    // Rest directions by their exact coordinates: the reduced image of a
    // rest is usually coordinate-for-coordinate one of them (rotations by
    // multiples of π/2 and negation keep the normalisation), so a hash
    // lookup replaces the angular binary search; any miss still searches.
    let by_coords: std::collections::HashMap<(&Rational, &Rational), usize> = rests
        .iter()
        .enumerate()
        .map(|(i, p)| ((&p.x, &p.y), i))
        .collect();
    let rest_index = |ci: usize| -> Result<usize, RederiveError> {
        let crit = &circle.crits[ci];
        if !crit.kind.is_rest() {
            return Err(RederiveError::Inconsistent("an outcome is not a rest"));
        }
        let c = canonical_mod(&crit.v, k);
        match by_coords.get(&(&c.x, &c.y)) {
            Some(&i) => Ok(i),
            None => index_of(&rests, &c),
        }
    };
    let map_run = |(f, l): (usize, usize)| -> Result<(usize, usize), RederiveError> {
        Ok((rest_index(f)?, rest_index(l)?))
    };
    let mut breaks = Vec::new();
    let mut steps = Vec::new();
    let mut at_breaks = Vec::new();
    for (j, &ci) in circle.breaks.iter().enumerate() {
        let v = &circle.crits[ci].v;
        if !in_fundamental(v, k) {
            continue;
        }
        breaks.push(v.clone());
        steps.push(map_run(circle.step_runs[j])?);
        at_breaks.push(match circle.at_break[j] {
            Some(run) => Some(map_run(run)?),
            None => None,
        });
    }
    if breaks.is_empty() {
        return Err(RederiveError::Inconsistent(
            "no breakpoint in the fundamental domain",
        ));
    }
    Ok(CheckedSteps {
        symmetry: k,
        rests,
        breaks,
        steps,
        at_breaks,
    })
}

/// The part's hull and centre of mass on an integer grid
/// ([`crate::geom::integer_frame`]; the same results, cheaper), or as given.
fn frame<'a>(hull: &'a [QPoint], centre: &'a QPoint) -> (Cow<'a, [QPoint]>, Cow<'a, QPoint>) {
    match crate::geom::integer_frame(hull, centre) {
        Some((h, c)) => (Cow::Owned(h), Cow::Owned(c)),
        None => (Cow::Borrowed(hull), Cow::Borrowed(centre)),
    }
}

/// The full-circle push transfer function and its symmetry.
fn push_circle(part: &Part) -> Result<(Circle, u32), RederiveError> {
    let (hull, com) = frame(&part.hull, &part.com);
    validate(&hull, &com)?;
    let crits = critical_points(&hull, &com)?;
    Ok((build_circle(crits)?, symmetry(&hull, &com)))
}

/// The full-circle squeeze transfer function and its symmetry (≥ 2).
fn squeeze_circle(part: &Part) -> Result<(Circle, u32), RederiveError> {
    let (hull, com) = frame(&part.hull, &part.com);
    validate(&hull, &com)?;
    let origin = QPoint::new(Rational::ZERO, Rational::ZERO);
    // The difference body only needs the hull's own denominators.
    let (hull, _) = frame(&part.hull, &origin);
    let q = difference_body(&hull);
    validate(&q, &origin)
        .map_err(|_| RederiveError::Inconsistent("the difference body is not strictly convex"))?;
    let k = symmetry(&q, &origin);
    if k < 2 {
        return Err(RederiveError::Inconsistent(
            "the difference body is not centrally symmetric",
        ));
    }
    let crits = critical_points(&q, &origin)?;
    Ok((build_circle(crits)?, k))
}

/// The push transfer function of `part`: the contact direction moves so that
/// the radius function `r` decreases and settles at the first strict local
/// minimum (or a semi-stable point reached from its accepting side).
/// Reduced modulo the symmetry of the hull about the center of mass.
///
/// Computed on the integers first ([`integer_path`]: the same result, much
/// cheaper); whatever that path cannot decide is derived on the rationals.
pub fn push_steps(part: &Part) -> Result<CheckedSteps, RederiveError> {
    match integer_path::push_steps(part) {
        Some(cs) => Ok(cs),
        None => push_steps_rational(part),
    }
}

/// [`push_steps`] on the rationals alone (the reference the integer path is
/// pinned against, and its fallback).
fn push_steps_rational(part: &Part) -> Result<CheckedSteps, RederiveError> {
    let (circle, k) = push_circle(part)?;
    reduce(&circle, k)
}

/// The squeeze transfer function of `part`: the same flow on the width
/// function `d(ψ) = r(ψ) + r(ψ + π)`, the support function of the difference
/// body `P ⊕ (−P)` about the origin. Reduced modulo the difference body's own
/// symmetry (2 or 4).
///
/// Computed on the integers first ([`integer_path`]), else on the rationals.
pub fn squeeze_steps(part: &Part) -> Result<CheckedSteps, RederiveError> {
    match integer_path::squeeze_steps(part) {
        Some(cs) => Ok(cs),
        None => squeeze_steps_rational(part),
    }
}

/// [`squeeze_steps`] on the rationals alone (reference and fallback).
fn squeeze_steps_rational(part: &Part) -> Result<CheckedSteps, RederiveError> {
    let (circle, k) = squeeze_circle(part)?;
    reduce(&circle, k)
}

/// Where `dir` (a nonzero vector, any angle) lies among the breaks of `cs`:
/// it is first reduced to its representative modulo `2π/cs.symmetry`, then
/// found by binary search with exact angle comparisons. A `cs` without
/// breaks gives `InStep(0)`; the zero vector is not a direction (the answer
/// is then meaningless, but nothing panics).
pub fn locate(cs: &CheckedSteps, dir: &QPoint) -> Location {
    let n = cs.breaks.len();
    if n == 0 {
        return Location::InStep(0);
    }
    let c = canonical_mod(dir, cs.symmetry);
    let pos = cs
        .breaks
        .partition_point(|b| cmp_angle(b, &c) == Ordering::Less);
    if pos < n && cmp_angle(&cs.breaks[pos], &c) == Ordering::Equal {
        Location::AtBreak(pos)
    } else {
        Location::InStep((pos + n - 1) % n)
    }
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_integer_path;
