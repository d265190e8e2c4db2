//! The checker's critical directions of a support function and the flow
//! between them on the full circle `[0, 2π)` (see the method in
//! [`super`]): hull validation, exact symmetry order, the sign tests that
//! classify edges and vertices, and the outcome run of every arc.

use std::cmp::Ordering;

use crate::exact::{Orientation, Rational, Sign};
use crate::geom::{QPoint, Scalar, cmp_angle};

use super::RederiveError;

/// The kind of a critical direction of a support function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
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
    pub(super) fn is_rest(self) -> bool {
        !matches!(self, Kind::Unstable)
    }

    pub(super) fn is_break(self) -> bool {
        !matches!(self, Kind::Stable)
    }
}

/// A critical direction (normalized vector) and its kind.
#[derive(Clone, Debug)]
pub(super) struct Crit {
    pub(super) v: QPoint,
    pub(super) kind: Kind,
}

/// A transfer function on the full circle, in indices of `crits`.
#[derive(Clone, Debug)]
pub(super) struct Circle {
    /// Critical directions sorted by angle on `[0, 2π)`.
    pub(super) crits: Vec<Crit>,
    /// Indices into `crits` of the breaks (unstable and semi-stable), sorted.
    pub(super) breaks: Vec<usize>,
    /// For the step after `breaks[j]`, its outcome run `(first, last)` in
    /// indices of `crits` (counter-clockwise, mod `crits.len()`).
    pub(super) step_runs: Vec<(usize, usize)>,
    /// For `breaks[j]`, the outcome run of a direction exactly there.
    pub(super) at_break: Vec<Option<(usize, usize)>>,
}

/// `v` divided by the larger absolute value of its components.
pub(super) fn normalized(v: &QPoint) -> QPoint {
    let (ax, ay) = (v.x.abs(), v.y.abs());
    // The larger component divided by its own magnitude is its sign (no
    // division: the same value, the same rational).
    let unit = |c: &Rational| Rational::from_int(if c.sign() == Sign::Negative { -1 } else { 1 });
    if ax.is_zero() && ay.is_zero() {
        v.clone()
    } else if ax >= ay {
        QPoint::new(unit(&v.x), &v.y / &ax)
    } else {
        QPoint::new(&v.x / &ay, unit(&v.y))
    }
}

/// `a − b` on borrowed coordinates (no copies of the operands).
pub(super) fn diff(a: &QPoint, b: &QPoint) -> QPoint {
    QPoint::new(&a.x - &b.x, &a.y - &b.y)
}

pub(super) fn neg(v: &QPoint) -> QPoint {
    QPoint::new(-&v.x, -&v.y)
}

/// `hull` must be strictly convex counter-clockwise (one turn) with `centre`
/// strictly inside.
pub(super) fn validate(hull: &[QPoint], centre: &QPoint) -> Result<(), RederiveError> {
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
    let edges: Vec<QPoint> = (0..n).map(|i| diff(&hull[(i + 1) % n], &hull[i])).collect();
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
pub(super) fn maps_onto_itself(w: &[QPoint], f: impl Fn(&QPoint) -> QPoint) -> bool {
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
pub(super) fn symmetry(hull: &[QPoint], centre: &QPoint) -> u32 {
    let w: Vec<QPoint> = hull.iter().map(|h| diff(h, centre)).collect();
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
pub(super) fn critical_points(
    hull: &[QPoint],
    centre: &QPoint,
) -> Result<Vec<Crit>, RederiveError> {
    let n = hull.len();
    let w: Vec<QPoint> = hull.iter().map(|h| diff(h, centre)).collect();
    let d: Vec<QPoint> = (0..n).map(|i| diff(&hull[(i + 1) % n], &hull[i])).collect();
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
pub(super) fn flows_ccw_after(start: Kind) -> bool {
    matches!(start, Kind::Unstable | Kind::SemiFromCw)
}

/// Flow on the arc before a critical point of kind `end`.
pub(super) fn flows_ccw_before(end: Kind) -> bool {
    matches!(end, Kind::Stable | Kind::SemiFromCw)
}

/// Derive outcomes on the full circle from the sorted critical points.
pub(super) fn build_circle(crits: Vec<Crit>) -> Result<Circle, RederiveError> {
    let kinds: Vec<Kind> = crits.iter().map(|c| c.kind).collect();
    let runs = build_runs(&kinds)?;
    Ok(Circle {
        crits,
        breaks: runs.breaks,
        step_runs: runs.step_runs,
        at_break: runs.at_break,
    })
}

/// The breaks and outcome runs of a [`Circle`], in indices of its critical
/// points (which only their kinds, in angular order, determine).
pub(super) struct Runs {
    /// See [`Circle::breaks`].
    pub(super) breaks: Vec<usize>,
    /// See [`Circle::step_runs`].
    pub(super) step_runs: Vec<(usize, usize)>,
    /// See [`Circle::at_break`].
    pub(super) at_break: Vec<Option<(usize, usize)>>,
}

/// [`build_circle`] on the kinds of the sorted critical points alone.
pub(super) fn build_runs(kinds: &[Kind]) -> Result<Runs, RederiveError> {
    let m = kinds.len();
    if m < 2 {
        return Err(RederiveError::Inconsistent(
            "fewer than two critical points",
        ));
    }
    let kind = |i: usize| kinds[i % m];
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
    Ok(Runs {
        breaks,
        step_runs,
        at_break,
    })
}
