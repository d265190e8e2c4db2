//! Transfer functions as exact step functions on the circle `ℝ / (2π/k)`.
//!
//! A transfer function (push `p`, squeeze `s`, push-squeeze `s∘p`) is a
//! monotone step function: the circle of contact directions is cut at
//! *breaks* (unstable or semi-stable equilibria) into open *steps*, and every
//! contact direction in a step settles at one rest orientation — or, at an
//! exact degeneracy, at one of a short run of consecutive rests. `k` is the
//! order of rotational symmetry: the function commutes with rotation by
//! `2π/k`, and directions are held by their representative in `[0, 2π/k)`.
//!
//! Generic over the scalar: `StepFunction<Rational>` is exact (every order
//! and classification decided by filtered exact predicates),
//! `StepFunction<f64>` is the planner's fast path from the same code.

use std::cmp::Ordering;

use thiserror::Error;

use crate::geom::{Point, Scalar, canonical_mod, cmp_angle, same_direction};

use super::critical_points::{Approach, CriticalKind, critical_points_of_first};
use super::support_polygon::SupportPolygon;

/// A run of consecutive rest orientations `first, first+1, …, last`
/// (indices into [`StepFunction::rests`], cyclic). `first == last` for an
/// ordinary step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Outcome {
    /// First rest (clockwise-most).
    pub first: usize,
    /// Last rest (counter-clockwise-most).
    pub last: usize,
}

impl Outcome {
    /// A single rest.
    pub fn single(i: usize) -> Outcome {
        Outcome { first: i, last: i }
    }

    /// `true` when the outcome is one rest orientation.
    pub fn is_single(&self) -> bool {
        self.first == self.last
    }
}

/// What a break is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BreakKind {
    /// A strict local maximum of the radius (or diameter) function.
    Unstable,
    /// A one-sided flat point (COM foot exactly at an edge end).
    SemiStable(Approach),
    /// A boundary of the composite push-squeeze function.
    Composite,
}

/// What a rest orientation is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RestKind {
    /// A strict local minimum.
    Stable,
    /// A semi-stable point: a flow may stop here or pass.
    SemiStable,
}

/// A degeneracy found while building a transfer function (each is decided
/// exactly for rational input).
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Degeneracy {
    /// The COM foot lies exactly at an end of a hull edge (`r′ = 0` on one side).
    SemiStablePoint {
        /// Index of the break in [`StepFunction::breaks`].
        break_index: usize,
    },
    /// A push rest orientation is exactly an unstable squeeze equilibrium: the
    /// squeeze may tip either way.
    PushRestOnSqueezeBreak {
        /// Index of the push-squeeze step affected.
        step: usize,
    },
}

/// Why a transfer function could not be built.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum StepFunctionError {
    /// The support polygon has fewer than 3 vertices.
    #[error("the hull has {0} vertices; a transfer function needs a polygon with positive area")]
    Degenerate(usize),
    /// The classified critical points are not consistent (only possible for
    /// the f64 path on nearly degenerate input).
    #[error(
        "critical points are inconsistent near critical point {0} (floating-point classification of a nearly degenerate part; use the exact path)"
    )]
    Inconsistent(usize),
}

/// A transfer function as a step function on `ℝ / (2π/k)`.
#[derive(Clone, Debug)]
pub struct StepFunction<T> {
    /// Symmetry order `k ∈ {1, 2, 4}`; the period is `2π/k`.
    pub symmetry: u32,
    /// Rest orientations, representatives in `[0, 2π/k)`, sorted by angle.
    pub rests: Vec<Point<T>>,
    /// Kind of each rest.
    pub rest_kinds: Vec<RestKind>,
    /// Breaks, representatives in `[0, 2π/k)`, sorted by angle.
    pub breaks: Vec<Point<T>>,
    /// Kind of each break.
    pub break_kinds: Vec<BreakKind>,
    /// `steps[j]`: outcome of the open arc from `breaks[j]` to `breaks[j+1]` (cyclic).
    pub steps: Vec<Outcome>,
    /// Outcome for a direction exactly at `breaks[j]`; `None` when it is not
    /// determined (an unstable equilibrium: the part may tip either way).
    pub at_breaks: Vec<Option<Outcome>>,
    /// Degeneracies found.
    pub degeneracies: Vec<Degeneracy>,
}

/// Where a direction falls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside step `j`.
    InStep(usize),
    /// Exactly at break `j`.
    AtBreak(usize),
}

fn sort_dedup<T: Scalar, K: Copy>(items: &mut Vec<(Point<T>, K)>) {
    items.sort_by(|a, b| cmp_angle(&a.0, &b.0));
    items.dedup_by(|a, b| same_direction(&a.0, &b.0));
}

impl<T: Scalar> StepFunction<T> {
    /// The transfer function of pushing (or, for the difference body,
    /// squeezing) built from the radius function of `poly`, reduced by the
    /// polygon's rotational symmetry about its centre.
    pub fn from_radius(poly: &SupportPolygon<T>) -> Result<StepFunction<T>, StepFunctionError> {
        Self::from_radius_with_symmetry(poly, None)
    }

    /// As [`StepFunction::from_radius`], with the symmetry order given (the
    /// f64 path takes it from the exact part, since rounding breaks exact
    /// symmetry tests); `None` computes it.
    pub fn from_radius_with_symmetry(
        poly: &SupportPolygon<T>,
        symmetry: Option<u32>,
    ) -> Result<StepFunction<T>, StepFunctionError> {
        if poly.vertices.len() < 3 {
            return Err(StepFunctionError::Degenerate(poly.vertices.len()));
        }
        // With the symmetry verified here (exact vertex equalities), only
        // the first `n/k` sectors are examined: the critical points of the
        // others are their exact rotations by multiples of `2π/k`, which
        // reduce to the same representatives (and were dropped as
        // duplicates). A symmetry order given by the caller is not verified
        // on these vertices (the f64 path), so then every sector is examined.
        let (k, sectors) = match symmetry {
            Some(k) => (k, poly.vertices.len()),
            None => {
                let k = poly.symmetry_order();
                (k, poly.vertices.len() / k as usize)
            }
        };
        let mut cr: Vec<(Point<T>, CriticalKind)> = critical_points_of_first(poly, sectors)
            .into_iter()
            .map(|c| (canonical_mod(&c.dir, k), c.kind))
            .collect();
        sort_dedup(&mut cr);
        Self::from_sorted_critical(k, cr)
    }

    /// The step function of symmetry order `k` from the critical points of
    /// one period, reduced to representatives in `[0, 2π/k)`, sorted by
    /// angle and without repeated directions (the shared back half of the
    /// rational and the integer derivation).
    pub(super) fn from_sorted_critical(
        k: u32,
        cr: Vec<(Point<T>, CriticalKind)>,
    ) -> Result<StepFunction<T>, StepFunctionError> {
        let m = cr.len();
        // Flow on elementary arc i (from cr[i] to cr[i+1]): clockwise (toward
        // cr[i]) or counter-clockwise (toward cr[i+1]), fixed by cr[i]'s kind.
        let flows_ccw = |i: usize| -> bool {
            matches!(
                cr[i].1,
                CriticalKind::Unstable | CriticalKind::SemiStable(Approach::FromClockwise)
            )
        };
        // Consistency: a flow must arrive at a stable point or at a semi-stable
        // point that accepts it from that side.
        for i in 0..m {
            let j = (i + 1) % m;
            let ok = if flows_ccw(i) {
                matches!(
                    cr[j].1,
                    CriticalKind::Stable | CriticalKind::SemiStable(Approach::FromClockwise)
                )
            } else {
                matches!(
                    cr[j].1,
                    CriticalKind::Unstable
                        | CriticalKind::SemiStable(Approach::FromCounterClockwise)
                )
            };
            if !ok {
                return Err(StepFunctionError::Inconsistent(i));
            }
        }
        // Rest list and index map.
        let mut rest_of = vec![usize::MAX; m];
        let mut rests = Vec::new();
        let mut rest_kinds = Vec::new();
        for (i, (d, kind)) in cr.iter().enumerate() {
            match kind {
                CriticalKind::Stable => {
                    rest_of[i] = rests.len();
                    rests.push(d.clone());
                    rest_kinds.push(RestKind::Stable);
                }
                CriticalKind::SemiStable(_) => {
                    rest_of[i] = rests.len();
                    rests.push(d.clone());
                    rest_kinds.push(RestKind::SemiStable);
                }
                CriticalKind::Unstable => {}
            }
        }
        // Outcome of the flow on elementary arc i.
        let arc_outcome = |i: usize| -> Outcome {
            if flows_ccw(i) {
                // Arrive at cr[i+1]; pass semi-stable points counter-clockwise.
                let start = (i + 1) % m;
                let mut j = start;
                while matches!(cr[j].1, CriticalKind::SemiStable(_)) {
                    j = (j + 1) % m;
                }
                Outcome {
                    first: rest_of[start],
                    last: rest_of[j],
                }
            } else {
                let start = i;
                let mut j = start;
                while matches!(cr[j].1, CriticalKind::SemiStable(_)) {
                    j = (j + m - 1) % m;
                }
                Outcome {
                    first: rest_of[j],
                    last: rest_of[start],
                }
            }
        };
        let is_break = |i: usize| !matches!(cr[i].1, CriticalKind::Stable);
        let break_idx: Vec<usize> = (0..m).filter(|&i| is_break(i)).collect();
        let nb = break_idx.len();
        let mut breaks = Vec::with_capacity(nb);
        let mut break_kinds = Vec::with_capacity(nb);
        let mut steps = Vec::with_capacity(nb);
        let mut at_breaks = Vec::with_capacity(nb);
        let mut degeneracies = Vec::new();
        for (b, &i) in break_idx.iter().enumerate() {
            breaks.push(cr[i].0.clone());
            let next = break_idx[(b + 1) % nb];
            // Elementary arcs i, i+1, …, next−1 form step b.
            let first_arc = i;
            let last_arc = (next + m - 1) % m;
            let o1 = arc_outcome(first_arc);
            let o2 = arc_outcome(last_arc);
            steps.push(Outcome {
                first: o1.first,
                last: o2.last,
            });
            match cr[i].1 {
                CriticalKind::Unstable => {
                    break_kinds.push(BreakKind::Unstable);
                    at_breaks.push(None);
                }
                CriticalKind::SemiStable(a) => {
                    break_kinds.push(BreakKind::SemiStable(a));
                    degeneracies.push(Degeneracy::SemiStablePoint { break_index: b });
                    // Sitting exactly there: stay, or fall the way the flow passes.
                    let o = match a {
                        Approach::FromCounterClockwise => arc_outcome(i),
                        Approach::FromClockwise => arc_outcome((i + m - 1) % m),
                    };
                    at_breaks.push(Some(o));
                }
                CriticalKind::Stable => unreachable!("stable points are not breaks"),
            }
        }
        Ok(StepFunction {
            symmetry: k,
            rests,
            rest_kinds,
            breaks,
            break_kinds,
            steps,
            at_breaks,
            degeneracies,
        })
    }

    /// Number of steps (= number of breaks).
    pub fn len(&self) -> usize {
        self.breaks.len()
    }

    /// `true` when there are no steps (never for a valid part).
    pub fn is_empty(&self) -> bool {
        self.breaks.is_empty()
    }

    /// Locate a direction (any representative) by binary search.
    pub fn locate(&self, dir: &Point<T>) -> Location {
        let d = canonical_mod(dir, self.symmetry);
        // first break with angle > d
        let idx = self
            .breaks
            .partition_point(|b| cmp_angle(b, &d) != Ordering::Greater);
        if idx > 0 && same_direction(&self.breaks[idx - 1], &d) {
            return Location::AtBreak(idx - 1);
        }
        let n = self.breaks.len();
        Location::InStep((idx + n - 1) % n)
    }

    /// Outcome for a direction; `None` at an unstable break.
    pub fn evaluate(&self, dir: &Point<T>) -> Option<Outcome> {
        match self.locate(dir) {
            Location::InStep(j) => Some(self.steps[j]),
            Location::AtBreak(j) => self.at_breaks[j],
        }
    }

    /// `true` when every step's outcome lies inside that step (push and
    /// squeeze functions; the fixed points are then the rests, and half-steps
    /// `l(v)`, `r(v)` are defined).
    pub fn rests_inside_steps(&self) -> bool {
        let n = self.breaks.len();
        (0..n).all(|j| {
            let (a, b) = (&self.breaks[j], &self.breaks[(j + 1) % n]);
            let o = self.steps[j];
            let inside =
                |p: &Point<T>| arc_contains(a, b, p, self.symmetry) || same_direction(a, p);
            inside(&self.rests[o.first]) && inside(&self.rests[o.last])
        })
    }

    /// The push-squeeze function `s∘p` from the push function `p` and the
    /// difference body `body` of the same part (whose radius function is the
    /// diameter function). Consecutive push steps with the same single image merge;
    /// a push rest lying exactly on an unstable squeeze equilibrium maps to the
    /// rests on both sides (recorded as a [`Degeneracy`]).
    pub fn compose_push_squeeze(
        p: &StepFunction<T>,
        body: &SupportPolygon<T>,
    ) -> Result<StepFunction<T>, StepFunctionError> {
        // The squeeze function on the full circle (no symmetry reduction): a
        // run of squeeze outcomes (through semi-stable points) can cross the
        // squeeze period, so reduced representatives would need lifting; on
        // the full circle every reached rest is the actual direction.
        let s = StepFunction::from_radius_with_symmetry(body, Some(1))?;
        Self::compose_with_squeeze(p, &s)
    }

    /// The push-squeeze function from the push function `p` and the squeeze
    /// function `s` on the full circle (symmetry order 1).
    pub(super) fn compose_with_squeeze(
        p: &StepFunction<T>,
        s: &StepFunction<T>,
    ) -> Result<StepFunction<T>, StepFunctionError> {
        let k = p.symmetry;
        let ns = s.breaks.len();
        let mut degeneracies = Vec::new();
        // Squeeze images of a push rest (actual directions on the full
        // circle), in counter-clockwise order.
        let images_of = |rest: &Point<T>| -> Vec<Point<T>> {
            let runs: Vec<Outcome> = match s.locate(rest) {
                Location::InStep(j) => vec![s.steps[j]],
                Location::AtBreak(j) => match s.at_breaks[j] {
                    Some(o) => vec![o],
                    None => vec![s.steps[(j + ns - 1) % ns], s.steps[j]],
                },
            };
            let mut out = Vec::new();
            for oc in runs {
                let mut i = oc.first;
                loop {
                    out.push(s.rests[i].clone());
                    if i == oc.last {
                        break;
                    }
                    i = (i + 1) % s.rests.len();
                }
            }
            out
        };
        let push_rest_images: Vec<Vec<Point<T>>> = p.rests.iter().map(&images_of).collect();
        let mut all: Vec<(Point<T>, ())> = push_rest_images
            .iter()
            .flatten()
            .map(|q| (canonical_mod(q, k), ()))
            .collect();
        sort_dedup(&mut all);
        let rests: Vec<Point<T>> = all.into_iter().map(|x| x.0).collect();
        let index_of = |q: &Point<T>| -> usize {
            let c = canonical_mod(q, k);
            rests.partition_point(|r| cmp_angle(r, &c) == Ordering::Less)
        };
        let image_of = |o: &Outcome| -> Outcome {
            let first = push_rest_images[o.first]
                .first()
                .map(&index_of)
                .unwrap_or(0);
            let last = push_rest_images[o.last].last().map(&index_of).unwrap_or(0);
            Outcome { first, last }
        };
        let n = p.breaks.len();
        let step_images: Vec<Outcome> = p.steps.iter().map(&image_of).collect();
        for (j, o) in p.steps.iter().enumerate() {
            let touches = |r: usize| {
                push_rest_images[r].len() > 1
                    && matches!(s.locate(&p.rests[r]), Location::AtBreak(b) if s.at_breaks[b].is_none())
            };
            if touches(o.first) || touches(o.last) {
                degeneracies.push(Degeneracy::PushRestOnSqueezeBreak { step: j });
            }
        }
        // Image of a direction exactly at push break j.
        let at_image = |j: usize| -> Outcome {
            match p.at_breaks[j] {
                Some(o) => image_of(&o),
                None => {
                    let prev = step_images[(j + n - 1) % n];
                    let here = step_images[j];
                    Outcome {
                        first: prev.first,
                        last: here.last,
                    }
                }
            }
        };
        let removable = |j: usize| -> bool {
            let prev = step_images[(j + n - 1) % n];
            let here = step_images[j];
            prev == here && here.is_single() && at_image(j) == here
        };
        let kept: Vec<usize> = (0..n).filter(|&j| !removable(j)).collect();
        let mut breaks = Vec::new();
        let mut break_kinds = Vec::new();
        let mut steps = Vec::new();
        let mut at_breaks = Vec::new();
        if kept.is_empty() {
            breaks.push(p.breaks[0].clone());
            break_kinds.push(BreakKind::Composite);
            steps.push(step_images[0]);
            at_breaks.push(Some(step_images[0]));
        } else {
            for (i, &j) in kept.iter().enumerate() {
                let next = kept[(i + 1) % kept.len()];
                let last_step = (next + n - 1) % n;
                breaks.push(p.breaks[j].clone());
                break_kinds.push(BreakKind::Composite);
                steps.push(Outcome {
                    first: step_images[j].first,
                    last: step_images[last_step].last,
                });
                at_breaks.push(
                    Some(at_image(j))
                        .filter(|_| p.at_breaks[j].is_some() || at_image(j).is_single()),
                );
            }
        }
        let rest_kinds = vec![RestKind::Stable; rests.len()];
        Ok(StepFunction {
            symmetry: k,
            rests,
            rest_kinds,
            breaks,
            break_kinds,
            steps,
            at_breaks,
            degeneracies,
        })
    }
}

/// `true` when `p` lies strictly inside the counter-clockwise open arc from
/// `a` to `b` on `ℝ / (2π/k)` (all arguments representatives in `[0, 2π/k)`;
/// `a == b` means the whole circle minus `a`).
pub fn arc_contains<T: Scalar>(a: &Point<T>, b: &Point<T>, p: &Point<T>, k: u32) -> bool {
    let (a, b, p) = (
        canonical_mod(a, k),
        canonical_mod(b, k),
        canonical_mod(p, k),
    );
    let ap = cmp_angle(&a, &p);
    let pb = cmp_angle(&p, &b);
    match cmp_angle(&a, &b) {
        Ordering::Less => ap == Ordering::Less && pb == Ordering::Less,
        Ordering::Greater => ap == Ordering::Less || pb == Ordering::Less,
        Ordering::Equal => ap != Ordering::Equal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;
    use crate::geom::QPoint;

    fn poly(pts: &[(i64, i64)], c: (i64, i64)) -> SupportPolygon<Rational> {
        SupportPolygon {
            vertices: pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect(),
            center: QPoint::from_ints(c.0, c.1),
        }
    }

    #[test]
    fn rectangle_push_function_has_period_pi_and_two_steps() {
        let sf = StepFunction::from_radius(&poly(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], (0, 0)))
            .unwrap();
        assert_eq!(sf.symmetry, 2);
        assert_eq!(sf.breaks.len(), 2);
        assert_eq!(sf.rests.len(), 2);
        assert!(sf.steps.iter().all(|o| o.is_single()));
        assert!(sf.rests_inside_steps());
        // rest 0 is the +x edge normal (angle 0), rest 1 the +y normal.
        assert!(same_direction(&sf.rests[0], &QPoint::from_ints(1, 0)));
        assert!(same_direction(&sf.rests[1], &QPoint::from_ints(0, 1)));
        // a direction just off +x settles at +x.
        let o = sf.evaluate(&QPoint::from_ints(10, 1)).unwrap();
        assert_eq!(o, Outcome::single(0));
        // the diagonal of the 4×2 rectangle is an unstable break.
        assert_eq!(sf.locate(&QPoint::from_ints(2, 1)), Location::AtBreak(0));
        assert_eq!(sf.evaluate(&QPoint::from_ints(2, 1)), None);
    }

    #[test]
    fn square_push_function_reduces_to_quarter_period() {
        let sf = StepFunction::from_radius(&poly(&[(-1, -1), (1, -1), (1, 1), (-1, 1)], (0, 0)))
            .unwrap();
        assert_eq!(sf.symmetry, 4);
        assert_eq!(sf.breaks.len(), 1);
        assert_eq!(sf.rests.len(), 1);
    }

    #[test]
    fn semi_stable_point_gives_two_possible_outcomes_on_one_side() {
        // Triangle with COM foot exactly at vertex (0,0) on the bottom edge.
        let sf = StepFunction::from_radius(&poly(&[(0, 0), (4, 0), (0, 4)], (0, 1))).unwrap();
        assert_eq!(sf.degeneracies.len(), 1);
        let multi: Vec<_> = sf.steps.iter().filter(|o| !o.is_single()).collect();
        assert_eq!(multi.len(), 1, "{:?}", sf.steps);
        // Coming from just counter-clockwise of straight down (0,−1), i.e. the
        // direction (1, −10), the part rolls to (0,−1) and may stop there or
        // continue to the left edge normal (−1, 0).
        let o = sf.evaluate(&QPoint::from_ints(1, -10)).unwrap();
        let firsts = &sf.rests[o.first];
        let lasts = &sf.rests[o.last];
        assert!(same_direction(firsts, &QPoint::from_ints(-1, 0)));
        assert!(same_direction(lasts, &QPoint::from_ints(0, -1)));
        // From just clockwise of (0,−1) it falls to (−1, 0) only.
        let o2 = sf.evaluate(&QPoint::from_ints(-1, -10)).unwrap();
        assert!(o2.is_single() && same_direction(&sf.rests[o2.first], &QPoint::from_ints(-1, 0)));
    }

    #[test]
    fn squeeze_of_rectangle_via_difference_body() {
        let p = poly(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], (0, 0));
        let s = StepFunction::from_radius(&p.difference_body()).unwrap();
        assert_eq!(s.symmetry, 2);
        assert_eq!(s.rests.len(), 2);
    }

    #[test]
    fn push_squeeze_of_asymmetric_triangle_is_monotone_and_has_period_two_pi() {
        let p = SupportPolygon {
            vertices: vec![
                QPoint::from_ints(0, 0),
                QPoint::from_ints(10, 0),
                QPoint::from_ints(3, 4),
            ],
            center: QPoint::new(
                Rational::from_frac(13, 3).unwrap(),
                Rational::from_frac(4, 3).unwrap(),
            ),
        };
        let pf = StepFunction::from_radius(&p).unwrap();
        let sf = StepFunction::from_radius(&p.difference_body()).unwrap();
        let ps = StepFunction::compose_push_squeeze(&pf, &p.difference_body()).unwrap();
        assert_eq!(ps.symmetry, 1);
        assert!(!ps.steps.is_empty());
        // every composite rest is a squeeze rest (mod π)
        for r in &ps.rests {
            assert!(
                sf.rests
                    .iter()
                    .any(|q| same_direction(&canonical_mod(r, 2), q)),
                "{r:?}"
            );
        }
        // outcomes advance monotonically around the circle exactly once
        let n = ps.steps.len();
        let mut turns = 0usize;
        for j in 0..n {
            let a = ps.steps[j].last;
            let b = ps.steps[(j + 1) % n].first;
            if b < a {
                turns += 1;
            }
        }
        assert!(turns <= 1, "{:?}", ps.steps);
    }
}
