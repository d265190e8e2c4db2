//! The integer route to mech's exact transfer functions: the same
//! [`StepFunction<Rational>`] as the rational derivation in
//! `step_function.rs` / `support_polygon.rs` / `critical_points.rs`, with
//! every decision taken on machine integers.
//!
//! # Why the result is identical
//!
//! The rational derivation only asks sign questions — signs of dot and
//! cross products of vertex and edge vectors, the angular order of
//! directions, equality of vertices under a quarter or half turn — and each
//! answer is unchanged when every point is multiplied by one positive
//! number. So the hull (and, for pushing, the centre of mass) is multiplied
//! by the least common multiple `L` of its coordinates' denominators; the
//! points become integer vectors below [`MAGNITUDE_LIMIT`] and the questions
//! are answered on `i128` with exact 256-bit products
//! (`wide_product.rs`). The directions the derivation outputs are the
//! centred vertices `hᵢ − c` and the edge normals `(dy, −dx)`: here
//! `L·(hᵢ − c)` and `L·(dy, −dx)`, divided by `L` at the end — the same
//! rational values, and a reduced rational has one representation, so the
//! step function is the same coordinate for coordinate.
//!
//! Only the critical directions are turned back into rationals; the
//! centring, the difference body (Goldberg 1993: `P ⊕ (−P)`, whose support
//! function is the diameter function), the classification of the critical
//! points (table in `critical_points.rs`) and their angular sort never build
//! a rational.
//!
//! # When it gives up
//!
//! `None` (the caller then runs the rational derivation, which returns its
//! own result or error) when: the hull has fewer than 3 vertices; a
//! denominator or the common multiple `L` reaches `2^124`; a scaled
//! coordinate reaches `2^124` in magnitude; the merged difference-body ring
//! is not verified strictly convex (collinear or repeated hull points — the
//! rational route then takes a convex hull); there are no critical points;
//! or the shared back half (`from_sorted_critical`, composition) reports an
//! error.

use std::cmp::Ordering;

use dashu::integer::IBig;

use crate::exact::{Rational, Sign};
use crate::geom::{Point, QPoint};

use super::critical_points::{CriticalKind, edge_normal_kind};
use super::step_function::StepFunction;
use super::transfer::Action;
use super::wide_product::{cross_sign, dot_sign};

/// Exclusive bound on `L` and on every scaled coordinate. Centred vertices
/// and difference-body vertices then stay below `2^125` and edge vectors
/// below `2^126`, so their sums, differences and negations never overflow
/// an `i128`, and their products are compared exactly by `wide_product`.
const MAGNITUDE_LIMIT: u128 = 1 << 124;

/// A point of the scaled integer lattice.
type Lattice = (i128, i128);

/// The step function of `action` for the hull `hull` (counter-clockwise,
/// strictly convex) with centre of mass `com`, or `None` (see the module
/// notes) when the integer route does not apply.
pub(super) fn integer_step_function(
    action: Action,
    hull: &[QPoint],
    com: &QPoint,
) -> Option<StepFunction<Rational>> {
    if hull.len() < 3 {
        return None;
    }
    let push = || -> Option<StepFunction<Rational>> {
        let l = common_multiple(hull.iter().chain(std::iter::once(com)))?;
        let c = onto_lattice(com, l)?;
        let centred = hull
            .iter()
            .map(|h| onto_lattice(h, l).map(|p| (p.0 - c.0, p.1 - c.1)))
            .collect::<Option<Vec<_>>>()?;
        radius_steps(&centred, l, false)
    };
    let body = || -> Option<(Vec<Lattice>, u128)> {
        let l = common_multiple(hull.iter())?;
        let points = hull
            .iter()
            .map(|h| onto_lattice(h, l))
            .collect::<Option<Vec<_>>>()?;
        Some((difference_body(&points)?, l))
    };
    match action {
        Action::Push => push(),
        Action::Squeeze => {
            let (b, l) = body()?;
            radius_steps(&b, l, false)
        }
        Action::PushSqueeze => {
            let p = push()?;
            let (b, l) = body()?;
            let s = radius_steps(&b, l, true)?;
            StepFunction::compose_with_squeeze(&p, &s).ok()
        }
    }
}

/// The least common multiple of the coordinates' denominators, when below
/// [`MAGNITUDE_LIMIT`].
fn common_multiple<'a>(points: impl Iterator<Item = &'a QPoint>) -> Option<u128> {
    let mut l: u128 = 1;
    for p in points {
        for v in [&p.x, &p.y] {
            let d = v.denom();
            if d.is_one() {
                continue;
            }
            let d = u128::try_from(d).ok()?;
            if !l.is_multiple_of(d) {
                l = (l / euclid(l, d)).checked_mul(d)?;
            }
            if l >= MAGNITUDE_LIMIT {
                return None;
            }
        }
    }
    Some(l)
}

/// Greatest common divisor (`euclid(0, b) = b`).
fn euclid(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// `l·p` as an integer vector (`l` a multiple of both denominators), when
/// both coordinates stay below [`MAGNITUDE_LIMIT`] in magnitude.
fn onto_lattice(p: &QPoint, l: u128) -> Option<Lattice> {
    let one = |v: &Rational| -> Option<i128> {
        let n = i128::try_from(v.numer()).ok()?;
        let factor = if v.denom().is_one() {
            l
        } else {
            l / u128::try_from(v.denom()).ok()?
        };
        let x = n.checked_mul(i128::try_from(factor).ok()?)?;
        (x.unsigned_abs() < MAGNITUDE_LIMIT).then_some(x)
    };
    Some((one(&p.x)?, one(&p.y)?))
}

/// `n / l` as a reduced rational.
fn off_lattice(n: i128, l: u128) -> Rational {
    if l == 1 {
        return Rational::from_ibig(IBig::from(n));
    }
    let g = euclid(n.unsigned_abs(), l);
    // `g ≤ l < 2^124`, so the quotients and `g` fit the signed type.
    let (n, l) = (n / g as i128, l / g);
    Rational::from_big(IBig::from(n), IBig::from(l)).unwrap_or(Rational::ZERO)
}

/// `0` on the half-turn `[0, π)`, `1` on `[π, 2π)` (the convention of
/// `geom::cmp_angle`: the positive x axis starts the first half).
fn half_turn(v: Lattice) -> u8 {
    if v.1 > 0 || (v.1 == 0 && v.0 > 0) {
        0
    } else {
        1
    }
}

/// The order of the angles in `[0, 2π)` of two nonzero lattice vectors.
fn angle_order(a: Lattice, b: Lattice) -> Ordering {
    half_turn(a)
        .cmp(&half_turn(b))
        .then_with(|| match cross_sign(a, b) {
            Sign::Positive => Ordering::Less,
            Sign::Negative => Ordering::Greater,
            Sign::Zero => Ordering::Equal,
        })
}

/// The representative of `v` modulo a rotation by `2π/k` with angle in
/// `[0, 2π/k)` (the quarter-turn representative has `x > 0`, `y ≥ 0`).
fn into_period(v: Lattice, k: u32) -> Lattice {
    match k {
        2 if half_turn(v) == 1 => (-v.0, -v.1),
        4 => {
            let mut w = v;
            let mut turns = 0;
            while !(w.0 > 0 && w.1 >= 0) && turns < 4 {
                w = (w.1, -w.0);
                turns += 1;
            }
            w
        }
        _ => v,
    }
}

/// Rotational symmetry order 4, 2 or 1 of the centred ring `v` (vertex
/// `i` turned by a quarter or half turn is vertex `i + n/4` or `i + n/2`).
fn rotation_order(v: &[Lattice]) -> u32 {
    let n = v.len();
    let maps = |shift: usize, turn: fn(Lattice) -> Lattice| {
        (0..n).all(|i| turn(v[i]) == v[(i + shift) % n])
    };
    if n.is_multiple_of(4) && maps(n / 4, |p| (-p.1, p.0)) {
        4
    } else if n.is_multiple_of(2) && maps(n / 2, |p| (-p.0, -p.1)) {
        2
    } else {
        1
    }
}

/// The vertices of `P ⊕ (−P)` for the lattice polygon `p`: the two edge
/// sequences, each started where its edge angles start at `0`, merged by
/// angle (parallel edges summed). The ring is returned (counter-clockwise
/// from its lexicographically smallest vertex, as the convex hull orders
/// it) only when every turn is verified strictly counter-clockwise with
/// strictly increasing edge angles; `None` otherwise.
fn difference_body(p: &[Lattice]) -> Option<Vec<Lattice>> {
    let n = p.len();
    let key = |i: usize| (p[i].1, p[i].0);
    let low = (0..n).min_by_key(|&i| key(i))?;
    let high = (0..n).max_by_key(|&i| key(i))?;
    // `min_by_key` keeps the first of equal keys and `max_by_key` the last;
    // keys are distinct for distinct points, and repeated points fail the
    // convexity test below.
    let edge = |i: usize| {
        let (a, b) = (p[i % n], p[(i + 1) % n]);
        (b.0 - a.0, b.1 - a.1)
    };
    let mut ring: Vec<Lattice> = Vec::with_capacity(2 * n);
    let mut at = (p[low].0 - p[high].0, p[low].1 - p[high].1);
    let (mut taken_p, mut taken_q) = (0usize, 0usize);
    let mut first_step: Option<Lattice> = None;
    let mut last_step: Option<Lattice> = None;
    while taken_p < n || taken_q < n {
        let from_p = edge(low + taken_p);
        let from_q = {
            let e = edge(high + taken_q);
            (-e.0, -e.1)
        };
        let order = match (taken_p < n, taken_q < n) {
            (true, true) => angle_order(from_p, from_q),
            (true, false) => Ordering::Less,
            _ => Ordering::Greater,
        };
        let step = match order {
            Ordering::Less => {
                taken_p += 1;
                from_p
            }
            Ordering::Greater => {
                taken_q += 1;
                from_q
            }
            Ordering::Equal => {
                taken_p += 1;
                taken_q += 1;
                (from_p.0 + from_q.0, from_p.1 + from_q.1)
            }
        };
        if let Some(prev) = last_step
            && (cross_sign(prev, step) != Sign::Positive
                || angle_order(prev, step) != Ordering::Less)
        {
            return None;
        }
        first_step.get_or_insert(step);
        last_step = Some(step);
        ring.push(at);
        at = (at.0.checked_add(step.0)?, at.1.checked_add(step.1)?);
    }
    let closing = cross_sign(last_step?, first_step?);
    if ring.len() < 3 || closing != Sign::Positive || at != ring[0] {
        return None;
    }
    let start = (0..ring.len()).min_by_key(|&i| ring[i])?;
    ring.rotate_left(start);
    Some(ring)
}

/// Critical points of the radius function of the centred lattice ring `v`
/// in the sectors of vertices `0..count` (vertex directions that are strict
/// maxima, edge normals that are minima or one-sided flat points; the table
/// in `critical_points.rs`), each reduced into `[0, 2π/k)`.
fn critical_directions(v: &[Lattice], count: usize, k: u32) -> Vec<(Lattice, CriticalKind)> {
    let n = v.len();
    let diff = |a: Lattice, b: Lattice| (a.0 - b.0, a.1 - b.1);
    let mut found = Vec::with_capacity(2 * count);
    let mut incoming = diff(v[0], v[n - 1]);
    for i in 0..count.min(n) {
        let here = v[i];
        let there = v[(i + 1) % n];
        let outgoing = diff(there, here);
        let before = dot_sign(outgoing, here);
        if dot_sign(incoming, here) == Sign::Positive && before == Sign::Negative {
            found.push((into_period(here, k), CriticalKind::Unstable));
        }
        if let Some(kind) = edge_normal_kind(before, dot_sign(outgoing, there)) {
            found.push((into_period((outgoing.1, -outgoing.0), k), kind));
        }
        incoming = outgoing;
    }
    found
}

/// The critical points sorted by angle, repeated directions dropped (the
/// first kept), as the rational route's stable sort and dedup leave them.
/// Found sector by sector they are already a rotation of the sorted list;
/// that is verified in one pass, with a full sort as the fallback.
fn angle_sorted(mut cr: Vec<(Lattice, CriticalKind)>) -> Vec<(Lattice, CriticalKind)> {
    let m = cr.len();
    let wrap = (1..m)
        .find(|&i| angle_order(cr[i - 1].0, cr[i].0) != Ordering::Less)
        .unwrap_or(0);
    cr.rotate_left(wrap);
    let increasing = cr
        .windows(2)
        .all(|w| angle_order(w[0].0, w[1].0) == Ordering::Less);
    if !increasing {
        cr.rotate_right(wrap);
        cr.sort_by(|a, b| angle_order(a.0, b.0));
        cr.dedup_by(|a, b| angle_order(a.0, b.0) == Ordering::Equal);
    }
    cr
}

/// The step function of the radius function of the centred lattice ring
/// `v` (scale `l`): over the full circle when `full_circle`, else reduced by
/// the ring's rotational symmetry (one sector orbit examined).
fn radius_steps(v: &[Lattice], l: u128, full_circle: bool) -> Option<StepFunction<Rational>> {
    let n = v.len();
    if n < 3 {
        return None;
    }
    let (k, count) = if full_circle {
        (1, n)
    } else {
        let k = rotation_order(v);
        (k, n / k as usize)
    };
    let sorted = angle_sorted(critical_directions(v, count, k));
    if sorted.is_empty() {
        return None;
    }
    let cr = sorted
        .into_iter()
        .map(|(d, kind)| (Point::new(off_lattice(d.0, l), off_lattice(d.1, l)), kind))
        .collect();
    StepFunction::from_sorted_critical(k, cr).ok()
}

#[cfg(test)]
#[path = "integer_transfer_tests.rs"]
mod tests;
