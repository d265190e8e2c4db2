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

use std::cmp::Ordering;

use crate::exact::{Orientation, Rational, Sign};
use crate::geom::{Part, QPoint, Scalar, canonical_mod, cmp_angle, same_direction};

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

/// The kind of a critical direction of a support function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// Strict local minimum.
    Stable,
    /// Semi-stable, reached by flows from the counter-clockwise side, which
    /// may stop or continue clockwise. Edge pattern `(0,+)`.
    SemiFromCcw,
    /// Semi-stable, reached by flows from the clockwise side, which may stop
    /// or continue counter-clockwise. Edge pattern `(−,0)`.
    SemiFromCw,
    /// Strict local maximum.
    Unstable,
}

impl Kind {
    fn is_rest(self) -> bool {
        !matches!(self, Kind::Unstable)
    }

    fn is_break(self) -> bool {
        !matches!(self, Kind::Stable)
    }
}

/// A critical direction (normalized vector) and its kind.
#[derive(Clone, Debug)]
struct Crit {
    v: QPoint,
    kind: Kind,
}

/// A transfer function on the full circle, in indices of `crits`.
#[derive(Clone, Debug)]
struct Circle {
    /// Critical directions sorted by angle on `[0, 2π)`.
    crits: Vec<Crit>,
    /// Indices into `crits` of the breaks (unstable and semi-stable), sorted.
    breaks: Vec<usize>,
    /// For the step after `breaks[j]`, its outcome run `(first, last)` in
    /// indices of `crits` (counter-clockwise, mod `crits.len()`).
    step_runs: Vec<(usize, usize)>,
    /// For `breaks[j]`, the outcome run of a direction exactly there.
    at_break: Vec<Option<(usize, usize)>>,
}

/// `v` divided by the larger absolute value of its components.
fn normalized(v: &QPoint) -> QPoint {
    let m = Rational::max(&v.x.abs(), &v.y.abs());
    if m.is_zero() {
        v.clone()
    } else {
        QPoint::new(&v.x / &m, &v.y / &m)
    }
}

fn neg(v: &QPoint) -> QPoint {
    QPoint::new(-&v.x, -&v.y)
}

/// `hull` must be strictly convex counter-clockwise (one turn) with `centre`
/// strictly inside.
fn validate(hull: &[QPoint], centre: &QPoint) -> Result<(), RederiveError> {
    let n = hull.len();
    if n < 3 {
        return Err(RederiveError::TooFewVertices(n));
    }
    for i in 0..n {
        let prev = &hull[(i + n - 1) % n];
        let next = &hull[(i + 1) % n];
        if Rational::orient2d(prev, &hull[i], next) != Orientation::CounterClockwise {
            return Err(RederiveError::NotStrictlyConvex(i));
        }
    }
    // All turns are left turns; the polygon turns exactly once around iff
    // the edge directions descend in angle exactly once (cyclically).
    let edges: Vec<QPoint> = (0..n).map(|i| &hull[(i + 1) % n] - &hull[i]).collect();
    let mut descents = 0usize;
    let mut at = 0usize;
    for i in 0..n {
        if cmp_angle(&edges[i], &edges[(i + 1) % n]) != Ordering::Less {
            descents += 1;
            at = (i + 1) % n;
        }
    }
    if descents != 1 {
        return Err(RederiveError::NotStrictlyConvex(at));
    }
    for i in 0..n {
        if Rational::orient2d(&hull[i], &hull[(i + 1) % n], centre) != Orientation::CounterClockwise
        {
            return Err(RederiveError::ComNotInside(i));
        }
    }
    Ok(())
}

/// `true` when `f` maps the vector set `w` (a cyclic sequence preserved in
/// order by rotations) onto itself.
fn maps_onto_itself(w: &[QPoint], f: impl Fn(&QPoint) -> QPoint) -> bool {
    let n = w.len();
    if n == 0 {
        return true;
    }
    let image0 = f(&w[0]);
    let Some(j) = w.iter().position(|p| *p == image0) else {
        return false;
    };
    (0..n).all(|i| f(&w[i]) == w[(i + j) % n])
}

/// The rotational symmetry order of `hull` about `centre`: 4, 2 or 1.
fn symmetry(hull: &[QPoint], centre: &QPoint) -> u32 {
    let w: Vec<QPoint> = hull.iter().map(|h| h - centre).collect();
    if maps_onto_itself(&w, |p| p.perp()) {
        4
    } else if maps_onto_itself(&w, neg) {
        2
    } else {
        1
    }
}

/// The critical directions of the support function of `hull` about
/// `centre`, sorted by angle on `[0, 2π)`. `hull` must be validated.
fn critical_points(hull: &[QPoint], centre: &QPoint) -> Result<Vec<Crit>, RederiveError> {
    let n = hull.len();
    let w: Vec<QPoint> = hull.iter().map(|h| h - centre).collect();
    let d: Vec<QPoint> = (0..n).map(|i| &hull[(i + 1) % n] - &hull[i]).collect();
    let mut crits = Vec::with_capacity(2 * n);
    for i in 0..n {
        let prev = &d[(i + n - 1) % n];
        if Rational::dot_sign(prev, &w[i]) == Sign::Positive
            && Rational::dot_sign(&d[i], &w[i]) == Sign::Negative
        {
            crits.push(Crit {
                v: normalized(&w[i]),
                kind: Kind::Unstable,
            });
        }
        let left = Rational::dot_sign(&d[i], &w[i]);
        let right = Rational::dot_sign(&d[i], &w[(i + 1) % n]);
        let kind = match (left, right) {
            (Sign::Negative, Sign::Positive) => Some(Kind::Stable),
            (Sign::Zero, Sign::Positive) => Some(Kind::SemiFromCcw),
            (Sign::Negative, Sign::Zero) => Some(Kind::SemiFromCw),
            _ => None,
        };
        if let Some(kind) = kind {
            let normal = QPoint::new(d[i].y.clone(), -&d[i].x);
            crits.push(Crit {
                v: normalized(&normal),
                kind,
            });
        }
    }
    crits.sort_by(|a, b| cmp_angle(&a.v, &b.v));
    for i in 1..crits.len() {
        if cmp_angle(&crits[i - 1].v, &crits[i].v) != Ordering::Less {
            return Err(RederiveError::Inconsistent(
                "two critical points in one direction",
            ));
        }
    }
    Ok(crits)
}

/// Flow on the arc after a critical point of kind `start` (`true` =
/// counter-clockwise).
fn flows_ccw_after(start: Kind) -> bool {
    matches!(start, Kind::Unstable | Kind::SemiFromCw)
}

/// Flow on the arc before a critical point of kind `end`.
fn flows_ccw_before(end: Kind) -> bool {
    matches!(end, Kind::Stable | Kind::SemiFromCw)
}

/// Derive outcomes on the full circle from the sorted critical points.
fn build_circle(crits: Vec<Crit>) -> Result<Circle, RederiveError> {
    let m = crits.len();
    if m < 2 {
        return Err(RederiveError::Inconsistent(
            "fewer than two critical points",
        ));
    }
    let kind = |i: usize| crits[i % m].kind;
    // Outcome run of each elementary arc a = (crit a, crit a+1).
    let mut arc_out = Vec::with_capacity(m);
    for a in 0..m {
        let ccw = flows_ccw_after(kind(a));
        if ccw != flows_ccw_before(kind(a + 1)) {
            return Err(RederiveError::InconsistentFlow(a));
        }
        let run = if ccw {
            let first = (a + 1) % m;
            let mut t = first;
            let mut guard = 0usize;
            while kind(t) == Kind::SemiFromCw {
                t = (t + 1) % m;
                guard += 1;
                if guard > m {
                    return Err(RederiveError::Inconsistent("endless semi-stable chain"));
                }
            }
            if kind(t) != Kind::Stable {
                return Err(RederiveError::InconsistentFlow(a));
            }
            (first, t)
        } else {
            let last = a;
            let mut t = last;
            let mut guard = 0usize;
            while kind(t) == Kind::SemiFromCcw {
                t = (t + m - 1) % m;
                guard += 1;
                if guard > m {
                    return Err(RederiveError::Inconsistent("endless semi-stable chain"));
                }
            }
            if kind(t) != Kind::Stable {
                return Err(RederiveError::InconsistentFlow(a));
            }
            (t, last)
        };
        arc_out.push(run);
    }
    let breaks: Vec<usize> = (0..m).filter(|&i| kind(i).is_break()).collect();
    let nb = breaks.len();
    if nb == 0 {
        return Err(RederiveError::Inconsistent("no breakpoint"));
    }
    let mut step_runs = Vec::with_capacity(nb);
    let mut at_break = Vec::with_capacity(nb);
    for j in 0..nb {
        let p = breaks[j];
        let q = breaks[(j + 1) % nb];
        let last_arc = (q + m - 1) % m;
        step_runs.push((arc_out[p].0, arc_out[last_arc].1));
        at_break.push(match kind(p) {
            Kind::Unstable => None,
            Kind::SemiFromCcw => Some(arc_out[p]),
            Kind::SemiFromCw => Some(arc_out[(p + m - 1) % m]),
            Kind::Stable => return Err(RederiveError::Inconsistent("a stable point as a break")),
        });
    }
    Ok(Circle {
        crits,
        breaks,
        step_runs,
        at_break,
    })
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

/// The full-circle push transfer function and its symmetry.
fn push_circle(part: &Part) -> Result<(Circle, u32), RederiveError> {
    validate(&part.hull, &part.com)?;
    let crits = critical_points(&part.hull, &part.com)?;
    Ok((build_circle(crits)?, symmetry(&part.hull, &part.com)))
}

/// The full-circle squeeze transfer function and its symmetry (≥ 2).
fn squeeze_circle(part: &Part) -> Result<(Circle, u32), RederiveError> {
    validate(&part.hull, &part.com)?;
    let q = difference_body(&part.hull);
    let origin = QPoint::new(Rational::ZERO, Rational::ZERO);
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
pub fn push_steps(part: &Part) -> Result<CheckedSteps, RederiveError> {
    let (circle, k) = push_circle(part)?;
    reduce(&circle, k)
}

/// The squeeze transfer function of `part`: the same flow on the width
/// function `d(ψ) = r(ψ) + r(ψ + π)`, the support function of the difference
/// body `P ⊕ (−P)` about the origin. Reduced modulo the difference body's own
/// symmetry (2 or 4).
pub fn squeeze_steps(part: &Part) -> Result<CheckedSteps, RederiveError> {
    let (circle, k) = squeeze_circle(part)?;
    reduce(&circle, k)
}

/// The squeeze outcome run (indices of `sc.crits`) from the direction `dir`.
fn squeeze_run_from(sc: &Circle, dir: &QPoint) -> (usize, usize) {
    let nb = sc.breaks.len();
    let pos = sc
        .breaks
        .partition_point(|&b| cmp_angle(&sc.crits[b].v, dir) == Ordering::Less);
    if pos < nb && cmp_angle(&sc.crits[sc.breaks[pos]].v, dir) == Ordering::Equal {
        match sc.at_break[pos] {
            Some(run) => run,
            // Undetermined: the union of the two neighbouring steps' runs.
            None => (sc.step_runs[(pos + nb - 1) % nb].0, sc.step_runs[pos].1),
        }
    } else {
        sc.step_runs[(pos + nb - 1) % nb]
    }
}

/// The push transfer function, the composite rests, and for each push rest
/// the image run `(first, last)` in composite rest indices.
struct Images {
    push: CheckedSteps,
    rests: Vec<QPoint>,
    img: Vec<(usize, usize)>,
}

/// Squeeze every push rest of `part` (see [`Images`]).
fn composite_images(part: &Part) -> Result<Images, RederiveError> {
    let (pc, kp) = push_circle(part)?;
    let push = reduce(&pc, kp)?;
    let (sc, _ks) = squeeze_circle(part)?;
    let m = sc.crits.len();
    // For each push rest: the reached squeeze rests, lifted to the full
    // circle (the circle itself, not a reduction, so no copy is ambiguous)
    // and then reduced modulo the push period.
    let mut per_rest: Vec<Vec<QPoint>> = Vec::with_capacity(push.rests.len());
    for rho in &push.rests {
        let (first, last) = squeeze_run_from(&sc, rho);
        let mut elems = Vec::new();
        let mut t = first;
        loop {
            let crit = &sc.crits[t];
            if !crit.kind.is_rest() {
                return Err(RederiveError::Inconsistent(
                    "a squeeze outcome is not a rest",
                ));
            }
            elems.push(canonical_mod(&crit.v, kp));
            if t == last {
                break;
            }
            t = (t + 1) % m;
            if elems.len() > m {
                return Err(RederiveError::Inconsistent("endless squeeze outcome run"));
            }
        }
        per_rest.push(elems);
    }
    let mut rests: Vec<QPoint> = per_rest.iter().flatten().cloned().collect();
    rests.sort_by(cmp_angle);
    rests.dedup_by(|a, b| cmp_angle(a, b) == Ordering::Equal);
    let mut images = Vec::with_capacity(per_rest.len());
    for elems in &per_rest {
        let (Some(f), Some(l)) = (elems.first(), elems.last()) else {
            return Err(RederiveError::Inconsistent("an empty squeeze outcome"));
        };
        images.push((index_of(&rests, f)?, index_of(&rests, l)?));
    }
    Ok(Images {
        push,
        rests,
        img: images,
    })
}

/// The push-squeeze transfer function of `part`: a push, then a squeeze
/// from the settled contact direction. Reduced modulo the push symmetry.
///
/// Its breaks are the push breaks minus those where the steps on both sides
/// and a direction exactly at the break all end at the same single rest
/// (the steps around a removed break are merged). If that would remove every
/// break, the first push break is kept, so the result always has at least one
/// break; its single step (the whole circle minus the break) then has the
/// single outcome, and so does the break.
pub fn push_squeeze_steps(part: &Part) -> Result<CheckedSteps, RederiveError> {
    let Images { push, rests, img } = composite_images(part)?;
    let n = push.breaks.len();
    let get = |i: usize| {
        img.get(i)
            .copied()
            .ok_or(RederiveError::Inconsistent("a rest index out of range"))
    };
    let mut comp = Vec::with_capacity(n);
    for &(f, l) in &push.steps {
        comp.push((get(f)?.0, get(l)?.1));
    }
    let mut at = Vec::with_capacity(n);
    for j in 0..n {
        let prev = comp[(j + n - 1) % n];
        at.push(match push.at_breaks[j] {
            Some((f, l)) => (get(f)?.0, get(l)?.1),
            None => (prev.0, comp[j].1),
        });
    }
    let single = |r: (usize, usize)| r.0 == r.1;
    let removable: Vec<bool> = (0..n)
        .map(|j| {
            let prev = comp[(j + n - 1) % n];
            single(prev) && prev == comp[j] && at[j] == prev
        })
        .collect();
    let mut kept: Vec<usize> = (0..n).filter(|&j| !removable[j]).collect();
    if kept.is_empty() {
        kept.push(0);
    }
    let nk = kept.len();
    // Merged step after kept break t: constituent push steps t … t'−1.
    let merged: Vec<(usize, usize)> = (0..nk)
        .map(|u| {
            let t = kept[u];
            let t_next = kept[(u + 1) % nk];
            (comp[t].0, comp[(t_next + n - 1) % n].1)
        })
        .collect();
    let mut breaks = Vec::with_capacity(nk);
    let mut at_breaks = Vec::with_capacity(nk);
    for (u, &t) in kept.iter().enumerate() {
        breaks.push(push.breaks[t].clone());
        at_breaks.push(match push.at_breaks[t] {
            Some(_) => Some(at[t]),
            None => {
                let union = (merged[(u + nk - 1) % nk].0, merged[u].1);
                if single(union) { Some(union) } else { None }
            }
        });
    }
    Ok(CheckedSteps {
        symmetry: push.symmetry,
        rests,
        breaks,
        steps: merged,
        at_breaks,
    })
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

/// The difference body `Q = P ⊕ (−P)` of the strictly convex
/// counter-clockwise polygon `hull` (its support function is the width
/// function of `P`): an O(n) merge of the edge sequences of `P` and `−P` by
/// angle, parallel edges merged. The result is strictly convex,
/// counter-clockwise, centrally symmetric about the origin, and starts at its
/// lowest (then leftmost) vertex. A `hull` with fewer than 3 vertices gives
/// an empty vector; for a hull that is not strictly convex the result is
/// unspecified (but nothing panics).
pub fn difference_body(hull: &[QPoint]) -> Vec<QPoint> {
    let n = hull.len();
    if n < 3 {
        return Vec::new();
    }
    // Lowest-then-leftmost vertex of P, and highest-then-rightmost (whose
    // negation is the lowest-then-leftmost vertex of −P).
    let key_low = |p: &QPoint| (p.y.clone(), p.x.clone());
    let mut start = 0usize;
    let mut top = 0usize;
    for i in 1..n {
        if key_low(&hull[i]) < key_low(&hull[start]) {
            start = i;
        }
        if key_low(&hull[i]) > key_low(&hull[top]) {
            top = i;
        }
    }
    let edge = |i: usize| &hull[(i + 1) % n] - &hull[i];
    let ep: Vec<QPoint> = (0..n).map(|t| edge((start + t) % n)).collect();
    let en: Vec<QPoint> = (0..n).map(|t| neg(&edge((top + t) % n))).collect();
    let mut cur = &hull[start] - &hull[top];
    let mut out = Vec::with_capacity(2 * n);
    let (mut i, mut j) = (0usize, 0usize);
    while i < n || j < n {
        out.push(cur.clone());
        let e = if i < n && j < n {
            match cmp_angle(&ep[i], &en[j]) {
                Ordering::Less => {
                    i += 1;
                    ep[i - 1].clone()
                }
                Ordering::Greater => {
                    j += 1;
                    en[j - 1].clone()
                }
                Ordering::Equal => {
                    i += 1;
                    j += 1;
                    &ep[i - 1] + &en[j - 1]
                }
            }
        } else if i < n {
            i += 1;
            ep[i - 1].clone()
        } else {
            j += 1;
            en[j - 1].clone()
        };
        cur = &cur + &e;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::QRegion;

    fn p(x: i64, y: i64) -> QPoint {
        QPoint::from_ints(x, y)
    }

    fn q(a: i64, b: i64) -> Rational {
        Rational::from_frac(a, b).unwrap()
    }

    fn part(v: &[(i64, i64)], com: Option<QPoint>) -> Part {
        Part::new(
            QRegion::simple(v.iter().map(|&(x, y)| p(x, y)).collect()),
            com,
            None,
            None,
        )
        .unwrap()
    }

    fn same(a: &QPoint, b: &QPoint) -> bool {
        same_direction(a, b)
    }

    /// Structural invariants every `CheckedSteps` must satisfy.
    fn check_shape(cs: &CheckedSteps) {
        assert!([1, 2, 4].contains(&cs.symmetry));
        assert!(!cs.rests.is_empty() && !cs.breaks.is_empty());
        assert_eq!(cs.steps.len(), cs.breaks.len());
        assert_eq!(cs.at_breaks.len(), cs.breaks.len());
        for list in [&cs.rests, &cs.breaks] {
            for v in list.iter() {
                assert!(in_fundamental(v, cs.symmetry), "{v:?} not canonical");
            }
            for w in list.windows(2) {
                assert_eq!(cmp_angle(&w[0], &w[1]), Ordering::Less);
            }
        }
        let nr = cs.rests.len();
        for &(f, l) in cs.steps.iter().chain(cs.at_breaks.iter().flatten()) {
            assert!(f < nr && l < nr);
        }
    }

    #[test]
    fn rectangle_push() {
        let r = part(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], None);
        let cs = push_steps(&r).unwrap();
        check_shape(&cs);
        assert_eq!(cs.symmetry, 2);
        assert_eq!(cs.rests.len(), 2);
        assert!(same(&cs.rests[0], &p(1, 0)) && same(&cs.rests[1], &p(0, 1)));
        assert_eq!(cs.breaks.len(), 2);
        assert!(same(&cs.breaks[0], &p(2, 1)) && same(&cs.breaks[1], &p(-2, 1)));
        assert_eq!(cs.steps, vec![(1, 1), (0, 0)]);
        assert_eq!(cs.at_breaks, vec![None, None]);
        // Normalized vectors.
        assert_eq!(cs.breaks[0], QPoint::new(Rational::ONE, q(1, 2)));
        // Squeeze of a rectangle: the same structure (difference body 8×4).
        let sq = squeeze_steps(&r).unwrap();
        check_shape(&sq);
        assert_eq!(sq, cs);
        // Push-squeeze: every push rest is a squeeze rest; nothing changes.
        let ps = push_squeeze_steps(&r).unwrap();
        check_shape(&ps);
        assert_eq!(ps, cs);
    }

    #[test]
    fn square_has_one_rest() {
        let s = part(&[(0, 0), (2, 0), (2, 2), (0, 2)], None);
        let cs = push_steps(&s).unwrap();
        check_shape(&cs);
        assert_eq!(cs.symmetry, 4);
        assert_eq!(cs.rests, vec![p(1, 0)]);
        assert_eq!(cs.breaks, vec![p(1, 1)]);
        assert_eq!(cs.steps, vec![(0, 0)]);
        assert_eq!(cs.at_breaks, vec![None]);
        assert_eq!(squeeze_steps(&s).unwrap(), cs);
        // Push-squeeze: every break would be removed; the first is kept and
        // the undetermined break gets the single outcome.
        let ps = push_squeeze_steps(&s).unwrap();
        check_shape(&ps);
        assert_eq!(ps.breaks, vec![p(1, 1)]);
        assert_eq!(ps.steps, vec![(0, 0)]);
        assert_eq!(ps.at_breaks, vec![Some((0, 0))]);
    }

    #[test]
    fn triangle_with_semistable_point() {
        // The foot of the perpendicular from c = (0,1) to the bottom edge is
        // the vertex (0,0): a semi-stable point at (0,−1). (The brief's
        // (0,0),(4,0),(0,4) with c = (0,1) puts c on the hull boundary, which
        // `Part::new` rejects; (−2,4) keeps c strictly inside.)
        let t = part(&[(0, 0), (4, 0), (-2, 4)], Some(p(0, 1)));
        let cs = push_steps(&t).unwrap();
        check_shape(&cs);
        assert_eq!(cs.symmetry, 1);
        // Rests: stable (4,6), stable (−4,−2), semi-stable (0,−1).
        assert_eq!(
            cs.rests,
            vec![
                QPoint::new(q(2, 3), Rational::ONE),
                QPoint::new(-Rational::ONE, q(-1, 2)),
                p(0, -1)
            ]
        );
        // Breaks: unstable (−2,3), semi-stable (0,−1), unstable (4,−1).
        assert_eq!(
            cs.breaks,
            vec![
                QPoint::new(q(-2, 3), Rational::ONE),
                p(0, -1),
                QPoint::new(Rational::ONE, q(-1, 4))
            ]
        );
        // The step counter-clockwise of the semi-stable point flows clockwise
        // into it and may stop there or continue to (−4,−2): a 2-rest run.
        assert_eq!(cs.steps, vec![(1, 1), (1, 2), (0, 0)]);
        assert_eq!(cs.at_breaks, vec![None, Some((1, 2)), None]);
        assert_eq!(locate(&cs, &p(0, -7)), Location::AtBreak(1));
        assert_eq!(locate(&cs, &p(1, -100)), Location::InStep(1));
        assert_eq!(locate(&cs, &p(-1, -100)), Location::InStep(0));
        assert_eq!(locate(&cs, &p(1, 0)), Location::InStep(2));
        assert_eq!(locate(&cs, &p(1, -1)), Location::InStep(1));
        assert_eq!(locate(&cs, &p(8, -2)), Location::AtBreak(2));
        assert_eq!(locate(&cs, &p(10, -1)), Location::InStep(2));
        assert_eq!(locate(&cs, &p(-4, 6)), Location::AtBreak(0));
    }

    #[test]
    fn mirrored_semistable_is_reached_from_the_clockwise_side() {
        // Mirror image (x ↦ −x) of the triangle above: the semi-stable point
        // at (0,−1) is now reached from the clockwise side.
        let t = part(&[(0, 0), (2, 4), (-4, 0)], Some(p(0, 1)));
        let cs = push_steps(&t).unwrap();
        check_shape(&cs);
        assert_eq!(
            cs.rests,
            vec![
                QPoint::new(q(-2, 3), Rational::ONE),
                p(0, -1),
                QPoint::new(Rational::ONE, q(-1, 2))
            ]
        );
        assert_eq!(
            cs.breaks,
            vec![
                QPoint::new(q(2, 3), Rational::ONE),
                QPoint::new(-Rational::ONE, q(-1, 4)),
                p(0, -1)
            ]
        );
        // Step 1 (from the unstable (−4,−1) to (0,−1)) flows counter-clockwise
        // into (0,−1) and may stop there or continue to (2,−1).
        assert_eq!(cs.steps, vec![(0, 0), (1, 2), (2, 2)]);
        assert_eq!(cs.at_breaks, vec![None, None, Some((1, 2))]);
    }

    #[test]
    fn semistable_run_wraps_around_zero() {
        // Rotate the first triangle by +90° (about the origin; c = (−1,0)):
        // the semi-stable point moves to (1,0) = angle 0 and the 2-rest run
        // (−4,−2)→(0,−1) becomes (2,−4)→(1,0), which wraps through 0.
        let t = part(&[(0, 0), (0, 4), (-4, -2)], Some(p(-1, 0)));
        let cs = push_steps(&t).unwrap();
        check_shape(&cs);
        assert_eq!(
            cs.rests,
            vec![
                p(1, 0),
                QPoint::new(-Rational::ONE, q(2, 3)),
                QPoint::new(q(1, 2), -Rational::ONE)
            ]
        );
        assert_eq!(
            cs.breaks,
            vec![
                p(1, 0),
                QPoint::new(q(1, 4), Rational::ONE),
                QPoint::new(-Rational::ONE, q(-2, 3))
            ]
        );
        assert_eq!(cs.steps, vec![(2, 0), (1, 1), (2, 2)]);
        assert_eq!(cs.at_breaks, vec![Some((2, 0)), None, None]);
    }

    #[test]
    fn locate_with_symmetry() {
        let r = part(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], None);
        let cs = push_steps(&r).unwrap();
        assert_eq!(locate(&cs, &p(-2, -1)), Location::AtBreak(0));
        assert_eq!(locate(&cs, &p(2, -1)), Location::AtBreak(1));
        assert_eq!(locate(&cs, &p(0, -1)), Location::InStep(0));
        assert_eq!(locate(&cs, &p(1, 0)), Location::InStep(1));
        assert_eq!(locate(&cs, &p(-1, 0)), Location::InStep(1));
        assert_eq!(locate(&cs, &p(1, -1)), Location::InStep(0));
        let empty = CheckedSteps {
            symmetry: 1,
            rests: vec![],
            breaks: vec![],
            steps: vec![],
            at_breaks: vec![],
        };
        assert_eq!(locate(&empty, &p(1, 0)), Location::InStep(0));
        let _ = locate(&cs, &p(0, 0));
    }

    fn strictly_convex_ccw(v: &[QPoint]) -> bool {
        validate(v, &QPoint::new(Rational::ZERO, Rational::ZERO)).is_ok()
    }

    #[test]
    fn difference_bodies() {
        let tri: Vec<QPoint> = vec![p(0, 0), p(7, 0), p(2, 5)];
        let q = difference_body(&tri);
        assert_eq!(q.len(), 6);
        assert!(strictly_convex_ccw(&q));
        assert_eq!(symmetry(&q, &p(0, 0)), 2);
        // The vertices are exactly the differences h_i − h_j, i ≠ j.
        for a in &tri {
            for b in &tri {
                if a != b {
                    assert!(q.contains(&(a - b)), "{:?}", a - b);
                }
            }
        }
        let rect = vec![p(0, 0), p(4, 0), p(4, 2), p(0, 2)];
        let q = difference_body(&rect);
        assert_eq!(q, vec![p(-4, -2), p(4, -2), p(4, 2), p(-4, 2)]);
        let hexish = vec![p(0, 0), p(3, -1), p(6, 0), p(7, 3), p(3, 5), p(-1, 3)];
        let q = difference_body(&hexish);
        assert!(strictly_convex_ccw(&q));
        assert!(symmetry(&q, &p(0, 0)) >= 2);
        assert!(difference_body(&tri[..2]).is_empty());
    }

    #[test]
    fn invalid_hulls_are_errors_not_panics() {
        let good = part(&[(0, 0), (4, 0), (0, 4)], None);
        let mut bad = good.clone();
        bad.hull.truncate(2);
        assert_eq!(push_steps(&bad), Err(RederiveError::TooFewVertices(2)));
        assert!(squeeze_steps(&bad).is_err() && push_squeeze_steps(&bad).is_err());
        let mut cw = good.clone();
        cw.hull.reverse();
        assert!(matches!(
            push_steps(&cw),
            Err(RederiveError::NotStrictlyConvex(_))
        ));
        let mut twice = good.clone();
        let h = twice.hull.clone();
        twice.hull.extend(h);
        assert!(matches!(
            push_steps(&twice),
            Err(RederiveError::NotStrictlyConvex(_))
        ));
        let mut out = good.clone();
        out.com = p(5, 5);
        assert!(matches!(
            push_steps(&out),
            Err(RederiveError::ComNotInside(_))
        ));
        assert!(push_squeeze_steps(&out).is_err());
    }

    // ---- independent checks by exact discrete descent ----

    /// 8N sample directions around the circle, sorted by angle.
    fn samples(n: i64) -> Vec<QPoint> {
        let mut v = Vec::new();
        for t in -n..n {
            v.push(p(n, t));
            v.push(p(-t, n));
            v.push(p(-n, -t));
            v.push(p(t, -n));
        }
        v.sort_by(cmp_angle);
        v
    }

    /// A support-type function value at `u` (not normalized by `|u|`).
    type Value = dyn Fn(&QPoint) -> Rational;

    /// `f(a)/|a| < f(b)/|b|` for positive `f`.
    fn lower(f: &Value, a: &QPoint, b: &QPoint) -> bool {
        f(a).square() * b.norm2() < f(b).square() * a.norm2()
    }

    fn radius(part: &Part) -> Box<Value> {
        let w: Vec<QPoint> = part.hull.iter().map(|h| h - &part.com).collect();
        Box::new(move |u: &QPoint| w.iter().map(|x| x.dot(u)).max().unwrap())
    }

    fn width(part: &Part) -> Box<Value> {
        let h = part.hull.clone();
        Box::new(move |u: &QPoint| {
            let vals: Vec<Rational> = h.iter().map(|x| x.dot(u)).collect();
            vals.iter().max().unwrap() - vals.iter().min().unwrap()
        })
    }

    /// All copies of `v` under rotation by `2π/k`.
    fn copies(v: &QPoint, k: u32) -> Vec<QPoint> {
        let mut out = vec![v.clone()];
        for _ in 1..k {
            let next = if k == 4 {
                out.last().unwrap().perp()
            } else {
                neg(out.last().unwrap())
            };
            out.push(next);
        }
        out
    }

    /// From every sample whose neighbours lie in the same step with a single
    /// outcome, descend on the samples; the rest must lie strictly between
    /// the neighbours of the sample where the descent stops.
    fn descent_agrees(cs: &CheckedSteps, f: &Value) -> usize {
        let s = samples(40);
        let ns = s.len();
        let mut tested = 0;
        for i in 0..ns {
            let (a, b, c) = (&s[(i + ns - 1) % ns], &s[i], &s[(i + 1) % ns]);
            let Location::InStep(j) = locate(cs, b) else {
                continue;
            };
            if locate(cs, a) != Location::InStep(j) || locate(cs, c) != Location::InStep(j) {
                continue;
            }
            let (first, last) = cs.steps[j];
            if first != last {
                continue;
            }
            let mut at = i;
            for _ in 0..ns {
                let (up, down) = ((at + 1) % ns, (at + ns - 1) % ns);
                if lower(f, &s[up], &s[at]) {
                    at = up;
                } else if lower(f, &s[down], &s[at]) {
                    at = down;
                } else {
                    break;
                }
            }
            let lo = s[(at + ns - 1) % ns].dir().unwrap();
            let hi = s[(at + 1) % ns].dir().unwrap();
            let hit = copies(&cs.rests[first], cs.symmetry)
                .iter()
                .any(|r| r.dir().unwrap().strictly_between(&lo, &hi));
            assert!(
                hit,
                "sample {:?} (step {j}) descends to {:?}, not near rest {:?}",
                s[i], s[at], cs.rests[first]
            );
            tested += 1;
        }
        tested
    }

    fn generic_parts() -> Vec<Part> {
        vec![
            part(&[(0, 0), (7, 0), (2, 5)], None),
            part(&[(0, 0), (6, 1), (7, 5), (3, 8), (-1, 4)], None),
            part(
                &[(0, 0), (10, 0), (9, 2), (1, 3)],
                Some(QPoint::new(q(7, 2), q(3, 2))),
            ),
            part(&[(0, 0), (5, 0), (8, 3), (6, 7), (1, 6), (-2, 3)], None),
            part(&[(-3, -1), (3, -1), (3, 1), (-3, 1)], None),
            part(&[(0, 0), (3, 0), (3, 3), (0, 3)], None),
            part(&[(0, 0), (1, 0), (-1, 3), (-1, 1)], None),
            part(&[(0, 0), (1, 0), (-3, 1), (-1, 0)], None),
        ]
    }

    #[test]
    fn push_outcomes_match_discrete_descent() {
        for pt in generic_parts() {
            let cs = push_steps(&pt).unwrap();
            check_shape(&cs);
            let n = descent_agrees(&cs, &*radius(&pt));
            assert!(n > 100, "only {n} samples tested");
        }
    }

    #[test]
    fn squeeze_outcomes_match_discrete_descent() {
        for pt in generic_parts() {
            let cs = squeeze_steps(&pt).unwrap();
            check_shape(&cs);
            assert!(cs.symmetry >= 2);
            let n = descent_agrees(&cs, &*width(&pt));
            assert!(n > 100, "only {n} samples tested");
        }
    }

    #[test]
    fn push_squeeze_of_scalene_triangles() {
        for pt in [
            part(&[(0, 0), (7, 0), (2, 5)], None),
            part(&[(0, 0), (9, 0), (-2, 4)], None),
            part(&[(0, 0), (6, 1), (7, 5), (3, 8), (-1, 4)], None),
        ] {
            let ps = push_squeeze_steps(&pt).unwrap();
            check_shape(&ps);
            let push = push_steps(&pt).unwrap();
            let sq = squeeze_steps(&pt).unwrap();
            assert_eq!(ps.symmetry, push.symmetry);
            // Every composite rest is a squeeze rest modulo the squeeze period.
            for r in &ps.rests {
                assert!(
                    index_of(&sq.rests, &canonical_mod(r, sq.symmetry)).is_ok(),
                    "{r:?}"
                );
            }
            // Breaks are a subset of the push breaks.
            for b in &ps.breaks {
                assert!(index_of(&push.breaks, b).is_ok());
            }
            // Monotone: going once around, the outcomes advance
            // counter-clockwise, wrapping at most once.
            let n = ps.steps.len();
            let descents = (0..n)
                .filter(|&j| ps.steps[(j + 1) % n].0 < ps.steps[j].0)
                .count();
            assert!(descents <= 1, "{ps:?}");
            for j in 0..n {
                let (f, l) = ps.steps[j];
                let (f2, _) = ps.steps[(j + 1) % n];
                // The run of step j does not pass the first outcome of step j+1.
                let nr = ps.rests.len();
                let span = (l + nr - f) % nr;
                let to_next = (f2 + nr - f) % nr;
                assert!(span <= to_next || to_next == 0, "{ps:?}");
                if let Some((a, _)) = ps.at_breaks[(j + 1) % n] {
                    assert!((a + nr - f) % nr <= to_next || to_next == 0, "{ps:?}");
                }
            }
        }
    }

    #[test]
    fn push_squeeze_lifts_go_downhill() {
        // From each push rest, the width decreases strictly along the
        // (shorter) arc to each reached, lifted squeeze rest.
        for pt in generic_parts() {
            let Images { push, rests, img } = composite_images(&pt).unwrap();
            if push.symmetry != 1 {
                continue;
            }
            let f = width(&pt);
            for (i, rho) in push.rests.iter().enumerate() {
                for &ri in &[img[i].0, img[i].1] {
                    let sigma = &rests[ri];
                    if same_direction(rho, sigma) {
                        continue;
                    }
                    assert!(!same_direction(rho, &neg(sigma)));
                    let mut prev = rho.clone();
                    for t in 1..=16 {
                        let tt = q(t, 16);
                        let u = &rho.scale(&(Rational::ONE - &tt)) + &sigma.scale(&tt);
                        assert!(
                            lower(&*f, &u, &prev),
                            "width not decreasing from {rho:?} to {sigma:?}"
                        );
                        prev = u;
                    }
                }
            }
        }
    }

    #[test]
    fn push_squeeze_removes_redundant_breaks() {
        // No kept break satisfies the removal rule (unless it is the only one).
        for pt in generic_parts() {
            let ps = push_squeeze_steps(&pt).unwrap();
            let n = ps.breaks.len();
            for j in 0..n {
                let prev = ps.steps[(j + n - 1) % n];
                let removable =
                    prev.0 == prev.1 && prev == ps.steps[j] && ps.at_breaks[j] == Some(prev);
                assert!(
                    !removable || n == 1,
                    "break {j} should have been removed: {ps:?}"
                );
            }
        }
    }

    #[test]
    fn push_squeeze_merges_steps() {
        // Push rests (−1,0) and (−1,−1) both squeeze to (−1,−2/3): the push
        // break between them disappears.
        let pt = part(&[(0, 0), (1, 0), (-1, 3), (-1, 1)], None);
        let push = push_steps(&pt).unwrap();
        assert_eq!(
            push.rests,
            vec![QPoint::new(Rational::ONE, q(2, 3)), p(-1, 0), p(-1, -1)]
        );
        assert_eq!(push.steps, vec![(1, 1), (2, 2), (0, 0)]);
        let ps = push_squeeze_steps(&pt).unwrap();
        check_shape(&ps);
        assert_eq!(
            ps.rests,
            vec![
                QPoint::new(Rational::ONE, q(2, 3)),
                QPoint::new(-Rational::ONE, q(-2, 3))
            ]
        );
        assert_eq!(
            ps.breaks,
            vec![push.breaks[0].clone(), push.breaks[2].clone()]
        );
        assert_eq!(ps.steps, vec![(1, 1), (0, 0)]);
        assert_eq!(ps.at_breaks, vec![None, None]);
        // The same across a semi-stable push break (its exact-at-break
        // outcome also squeezes to the same rest). The outline has a
        // collinear vertex; the hull is the triangle (−3,1), (−1,0), (1,0).
        let pt = part(&[(0, 0), (1, 0), (-3, 1), (-1, 0)], None);
        let push = push_steps(&pt).unwrap();
        assert_eq!(push.at_breaks, vec![None, Some((1, 2)), None]);
        let ps = push_squeeze_steps(&pt).unwrap();
        check_shape(&ps);
        assert_eq!(
            ps.rests,
            vec![
                QPoint::new(q(1, 4), Rational::ONE),
                QPoint::new(q(-1, 4), -Rational::ONE)
            ]
        );
        assert_eq!(
            ps.breaks,
            vec![push.breaks[0].clone(), push.breaks[2].clone()]
        );
        assert_eq!(ps.steps, vec![(1, 1), (0, 0)]);
        assert_eq!(ps.at_breaks, vec![None, None]);
    }
}
