//! Tests of the checker's re-derivation (exact cases, discrete descent).

// The whole file is the `#[cfg(test)]` module of its parent; the marker
// below also tells `tests/architecture.rs` where test code starts.
#[cfg(test)]
use super::circle::neg;
use super::push_squeeze::{Images, composite_images};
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
