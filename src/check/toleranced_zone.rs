//! The checker's own exact model of a toleranced part `S(P_I, P_E)`
//! (Panahi, Davoodi & van der Stappen, §2–§3): parsing and validation of
//! `inner` / `outer` / `origin`, the bound functions `r_I`, `r_E`, `δ_E` and
//! the half-supports `σ⁻`, `σ⁺` at rational directions, and exact arc tests
//! (unstable, clockwise / counter-clockwise unstable, everywhere p-stable).
//! Written independently of `mech`.
//!
//! Every value is a *height* (a distance from the origin, positive because the
//! origin is strictly inside `P_I ⊂ P_E`) and is held by its exact square, so
//! no square root is ever taken. Directions are nonzero rational vectors, not
//! necessarily unit.

use std::cmp::Ordering;

use serde_json::Value;

use crate::exact::{Interval, Rational, Sign, filtered_sign};
use crate::geom::{MAX_COORD_BITS, MAX_VERTICES, QPoint, cmp_angle, cross_sign};
use crate::io::number::read_point;

use super::landing::position;

/// Most bits a coordinate of a witness polygon may take: witnesses sit
/// within a tight bracket of algebraic endpoints, so they may need more bits
/// than a part's own vertices ([`MAX_COORD_BITS`]).
pub const WITNESS_COORD_BITS: usize = 1024;

/// Why a toleranced part is unusable (exit code 2), naming the field and vertex.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ZoneError {
    /// A field is missing or not a list of points.
    #[error("part.{field}: {reason}")]
    Field {
        /// `inner`, `outer`, `origin`, or a witness polygon path.
        field: String,
        /// What is wrong and the fix.
        reason: String,
    },
    /// A vertex violates a requirement.
    #[error("part.{field} vertex {vertex}: {reason}")]
    Vertex {
        /// The polygon.
        field: String,
        /// 0-based vertex index as given.
        vertex: usize,
        /// What is wrong and the fix.
        reason: String,
    },
}

/// A validated toleranced part, translated so that `origin` is `(0, 0)`;
/// both rings counter-clockwise and strictly convex.
#[derive(Clone, Debug)]
pub struct Zone {
    /// `P_I`, counter-clockwise, about the origin.
    pub inner: Vec<QPoint>,
    /// `P_E`, counter-clockwise, about the origin.
    pub outer: Vec<QPoint>,
    /// The origin as given (part frame).
    pub origin: QPoint,
}

/// Which side of a ray a half-support looks at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Clockwise of (or on) the ray line: `σ⁻`.
    Cw,
    /// Counter-clockwise of (or on) the ray line: `σ⁺`.
    Ccw,
}

/// What an arc test asks of every direction of the arc.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArcProperty {
    /// `δ_E < r_I` (Lemma 3.1: no instance can rest there).
    Unstable,
    /// Unstable and every instance rotates clockwise (Observation 3.2).
    CwUnstable,
    /// Unstable and every instance rotates counter-clockwise.
    CcwUnstable,
    /// `δ_E ≥ r_I` (p-stable).
    Stable,
}

/// The first direction of an arc where the property fails.
#[derive(Clone, Debug, PartialEq)]
pub struct ArcFailure {
    /// A rational direction on the offending piece (its start).
    pub at: QPoint,
    /// What fails there.
    pub reason: String,
}

fn read_ring(part: &Value, field: &str) -> Result<Vec<QPoint>, ZoneError> {
    let Some(arr) = part.get(field).and_then(Value::as_array) else {
        return Err(ZoneError::Field {
            field: field.into(),
            reason: "missing or not a list of [x, y] points".into(),
        });
    };
    read_polygon(arr, field, &QPoint::from_ints(0, 0), MAX_COORD_BITS)
}

/// Parse, translate by `-origin` and validate a convex polygon: at least 3
/// vertices, within the size limits, strictly convex; returned
/// counter-clockwise.
pub fn read_polygon(
    arr: &[Value],
    field: &str,
    origin: &QPoint,
    max_bits: usize,
) -> Result<Vec<QPoint>, ZoneError> {
    if arr.len() < 3 {
        return Err(ZoneError::Field {
            field: field.into(),
            reason: format!("{} vertices; a polygon needs at least 3", arr.len()),
        });
    }
    if arr.len() > MAX_VERTICES {
        return Err(ZoneError::Field {
            field: field.into(),
            reason: format!("{} vertices, over the limit of {MAX_VERTICES}", arr.len()),
        });
    }
    let mut ring = Vec::with_capacity(arr.len());
    for (i, v) in arr.iter().enumerate() {
        let p = read_point(v, &format!("{field}[{i}]")).map_err(|e| ZoneError::Vertex {
            field: field.into(),
            vertex: i,
            reason: e.to_string(),
        })?;
        if p.x.bit_size() > max_bits || p.y.bit_size() > max_bits {
            return Err(ZoneError::Vertex {
                field: field.into(),
                vertex: i,
                reason: format!(
                    "a coordinate needs more than {max_bits} bits; round it to fewer digits"
                ),
            });
        }
        ring.push(&p - origin);
    }
    let n = ring.len();
    let turn = |i: usize| {
        let a = &ring[(i + n - 1) % n];
        let b = &ring[i];
        let c = &ring[(i + 1) % n];
        cross_sign(&(b - a), &(c - b))
    };
    let first = turn(0);
    if first == Sign::Zero {
        return Err(ZoneError::Vertex {
            field: field.into(),
            vertex: 0,
            reason: "repeated or collinear with its neighbours; remove it (strictly convex polygon required)".into(),
        });
    }
    for i in 1..n {
        let t = turn(i);
        if t != first {
            return Err(ZoneError::Vertex {
                field: field.into(),
                vertex: i,
                reason: if t == Sign::Zero {
                    "repeated or collinear with its neighbours; remove it (strictly convex polygon required)".into()
                } else {
                    "the polygon turns the other way here: it is not convex".into()
                },
            });
        }
    }
    // A polygon turning the same way at every vertex may still wind twice;
    // a convex one has its edge directions sweeping exactly once.
    let mut sweeps = 0usize;
    for i in 0..n {
        let e = &ring[(i + 1) % n] - &ring[i];
        let f = &ring[(i + 2) % n] - &ring[(i + 1) % n];
        if (e.y.sign() == Sign::Negative
            || (e.y.sign() == Sign::Zero && e.x.sign() == Sign::Negative))
            != (f.y.sign() == Sign::Negative
                || (f.y.sign() == Sign::Zero && f.x.sign() == Sign::Negative))
        {
            sweeps += 1;
        }
    }
    if sweeps > 2 {
        return Err(ZoneError::Field {
            field: field.into(),
            reason: "the outline winds around more than once: it is not a simple convex polygon"
                .into(),
        });
    }
    if first == Sign::Negative {
        ring.reverse();
    }
    Ok(ring)
}

/// Position of `p` against a counter-clockwise convex ring: `Greater` strictly
/// inside, `Equal` on the boundary, `Less` outside; with the first edge index
/// that has `p` on or outside its line (for `Equal` at a point inside an edge
/// wedge of the fan below: the edge holding `p`, the earlier one at a vertex).
///
/// `O(log n)` exact orientation tests for the common answers: a binary
/// search over the fan of diagonals from `ring[0]` finds the wedge
/// `ring[0] ring[i] ring[i+1]` holding `p` and one test against edge `i`
/// decides. Points outside, points on the support lines of the two edges at
/// `ring[0]`, and rings of fewer than 6 vertices take the edge-by-edge scan
/// [`locate_linear`] (the definition), which also names the first violated
/// edge.
pub fn locate(ring: &[QPoint], p: &QPoint) -> (Ordering, Option<usize>) {
    let n = ring.len();
    if n < 6 {
        return locate_linear(ring, p);
    }
    let side = |i: usize| orient(&ring[0], &ring[i], p);
    let first = side(1);
    let last = side(n - 1);
    if first != Sign::Positive || last != Sign::Negative {
        return locate_linear(ring, p);
    }
    let (mut lo, mut hi) = (1usize, n - 1);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if side(mid) == Sign::Negative {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    match orient(&ring[lo], &ring[hi], p) {
        Sign::Positive => (Ordering::Greater, None),
        Sign::Zero if p == &ring[lo] => (Ordering::Equal, Some(lo - 1)),
        Sign::Zero => (Ordering::Equal, Some(lo)),
        Sign::Negative => locate_linear(ring, p),
    }
}

/// Sign of `cross(b − a, c − a)`, filtered: an interval enclosure from the
/// coordinates' f64 enclosures decides unless it contains zero (it is an
/// enclosure, so a decided sign is exact), then the exact products decide.
fn orient(a: &QPoint, b: &QPoint, c: &QPoint) -> Sign {
    let (ax, ay) = (a.x.enclosure(), a.y.enclosure());
    let (ux, uy) = (b.x.enclosure() - ax, b.y.enclosure() - ay);
    let (vx, vy) = (c.x.enclosure() - ax, c.y.enclosure() - ay);
    filtered_sign(ux * vy - uy * vx, || {
        (&b.x - &a.x) * (&c.y - &a.y) - (&b.y - &a.y) * (&c.x - &a.x)
    })
}

/// [`locate`] by the definition: `p` against every edge's line in order.
pub fn locate_linear(ring: &[QPoint], p: &QPoint) -> (Ordering, Option<usize>) {
    let n = ring.len();
    let mut on = None;
    for i in 0..n {
        let a = &ring[i];
        let b = &ring[(i + 1) % n];
        match orient(a, b, p) {
            Sign::Negative => return (Ordering::Less, Some(i)),
            Sign::Zero => on = on.or(Some(i)),
            Sign::Positive => {}
        }
    }
    match on {
        Some(i) => (Ordering::Equal, Some(i)),
        None => (Ordering::Greater, None),
    }
}

/// Parse and validate a toleranced part: `inner`, `outer` strictly convex,
/// `origin` (default `[0,0]`) strictly inside `inner`, every vertex of
/// `inner` strictly inside `outer` (so `P_I ⊂ P_E` with disjoint boundaries).
pub fn parse_zone(part: &Value) -> Result<Zone, ZoneError> {
    let origin = match part.get("origin") {
        None | Some(Value::Null) => QPoint::from_ints(0, 0),
        Some(v) => read_point(v, "origin").map_err(|e| ZoneError::Field {
            field: "origin".into(),
            reason: e.to_string(),
        })?,
    };
    let inner0 = read_ring(part, "inner")?;
    let outer0 = read_ring(part, "outer")?;
    let inner: Vec<QPoint> = inner0.iter().map(|p| p - &origin).collect();
    let outer: Vec<QPoint> = outer0.iter().map(|p| p - &origin).collect();
    let zero = QPoint::from_ints(0, 0);
    if let (o, Some(e)) = locate(&inner, &zero)
        && o != Ordering::Greater
    {
        return Err(ZoneError::Field {
            field: "origin".into(),
            reason: format!(
                "the origin is {} the inner polygon (edge {e}); every instance rotates about it, so it must lie strictly inside `inner`",
                if o == Ordering::Equal {
                    "on the boundary of"
                } else {
                    "outside"
                }
            ),
        });
    }
    for (i, v) in inner.iter().enumerate() {
        if let (o, Some(e)) = locate(&outer, v)
            && o != Ordering::Greater
        {
            return Err(ZoneError::Vertex {
                field: "inner".into(),
                vertex: i,
                reason: format!(
                    "lies {} the outer polygon (edge {e}); P_I must lie inside P_E with disjoint boundaries",
                    if o == Ordering::Equal {
                        "on the boundary of"
                    } else {
                        "outside"
                    }
                ),
            });
        }
    }
    Ok(Zone {
        inner,
        outer,
        origin,
    })
}

/// `max_v v·u` and the vertices attaining it (in index order), exactly.
///
/// Filtered: interval enclosures of every `v·u` (from the coordinates' f64
/// enclosures) discard the vertices whose upper end lies below the largest
/// lower end — none of them can attain or tie the exact maximum — and exact
/// products are taken for the rest only (usually one or two).
pub fn support(ring: &[QPoint], u: &QPoint) -> (Rational, Vec<usize>) {
    let (ux, uy) = (u.x.enclosure(), u.y.enclosure());
    let enc: Vec<Interval> = ring
        .iter()
        .map(|v| v.x.enclosure() * ux + v.y.enclosure() * uy)
        .collect();
    // The candidate filter's floor: the largest enclosure lower end.
    let floor = enc.iter().map(|e| e.lo).fold(f64::NEG_INFINITY, f64::max); // arch: f64-ok (filter only)
    let mut best: Option<Rational> = None;
    let mut at = Vec::new();
    for (i, v) in ring.iter().enumerate() {
        // An enclosure entirely below another's lower end cannot attain the
        // exact maximum; exact products decide among the rest.
        if enc[i].hi < floor {
            // arch: f64-ok (enclosure filter; exact products decide)
            continue;
        }
        let d = v.dot(u);
        match best.as_ref().map(|b| d.cmp(b)) {
            None | Some(Ordering::Greater) => {
                best = Some(d);
                at = vec![i];
            }
            Some(Ordering::Equal) => at.push(i),
            Some(Ordering::Less) => {}
        }
    }
    match best {
        Some(b) => (b, at),
        // Unreachable for a nonempty ring (the vertex with the largest lower
        // end is always kept); an empty ring has no support.
        None => (Rational::ZERO, at),
    }
}

/// The edge of a counter-clockwise ring around the origin crossed by the ray
/// in direction `u`: `(k, n, c)` with edge `ring[k] → ring[k+1]`, outward
/// normal `n` and line `n·q = c` (`c > 0`).
///
/// The edge is the one whose cone `[ring[k], ring[k+1])` (from the origin)
/// holds `u`, unique because the origin is strictly inside. The vertex
/// directions turn counter-clockwise with the index, so a binary search on
/// the counter-clockwise angle from `ring[0]` finds it in `O(log n)` exact
/// (filtered) orientation tests; the edge-by-edge scan decides when the
/// search's answer fails the cone test (a ring not around the origin).
pub fn ray_edge(ring: &[QPoint], u: &QPoint) -> (usize, QPoint, Rational) {
    let n = ring.len();
    let in_cone = |i: usize| {
        cross_sign(&ring[i], u) != Sign::Negative
            && cross_sign(u, &ring[(i + 1) % n]) == Sign::Positive
    };
    let k = match ray_edge_search(ring, u) {
        Some(k) if in_cone(k) => k,
        _ => (0..n).find(|&i| in_cone(i)).unwrap_or(0),
    };
    let a = &ring[k];
    let b = &ring[(k + 1) % n];
    let e = b - a;
    let nrm = QPoint::new(e.y.clone(), -e.x.clone());
    let c = nrm.dot(a);
    (k, nrm, c)
}

/// `[0, π)` (`false`) or `[π, 2π)` (`true`): the half of the counter-clockwise
/// angle from `base` to `x`.
fn second_half(base: &QPoint, x: &QPoint) -> bool {
    match cross_sign(base, x) {
        Sign::Positive => false,
        Sign::Negative => true,
        Sign::Zero => x.dot(base) < Rational::ZERO,
    }
}

/// `true` when the counter-clockwise angle from `base` to `x` is at most the
/// one from `base` to `y` (both in `[0, 2π)`).
fn angle_from_le(base: &QPoint, x: &QPoint, y: &QPoint) -> bool {
    match (second_half(base, x), second_half(base, y)) {
        (false, true) => true,
        (true, false) => false,
        _ => cross_sign(x, y) != Sign::Negative,
    }
}

/// The binary search of [`ray_edge`]: the last `k` whose vertex direction is
/// at most `u`'s counter-clockwise angle from `ring[0]` (`None` for rings
/// under 4 vertices).
fn ray_edge_search(ring: &[QPoint], u: &QPoint) -> Option<usize> {
    let n = ring.len();
    if n < 4 {
        return None;
    }
    let base = &ring[0];
    // angle(ring[lo]) <= angle(u) < angle(ring[hi]) (hi = n: a full turn).
    let (mut lo, mut hi) = (0usize, n);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if angle_from_le(base, &ring[mid], u) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// `r_I(u)²`.
pub fn r_inner_sq(z: &Zone, u: &QPoint) -> Rational {
    let (m, _) = support(&z.inner, u);
    m.square() / u.norm2()
}

/// `r_E(u)²`.
pub fn r_outer_sq(z: &Zone, u: &QPoint) -> Rational {
    let (m, _) = support(&z.outer, u);
    m.square() / u.norm2()
}

/// `δ_E(u)²`: the squared distance to `∂P_E` along the ray.
pub fn delta_outer_sq(z: &Zone, u: &QPoint) -> Rational {
    let (_, nrm, c) = ray_edge(&z.outer, u);
    c.square() * u.norm2() / nrm.dot(u).square()
}

/// `σ⁻(u)²` (side `Cw`) or `σ⁺(u)²` (side `Ccw`): the squared largest height
/// `q·û` over the points `q` of `P_E` on that side of (or on) the ray line.
/// It is `r_E(u)` when a support vertex of `P_E` at `u` lies on that side,
/// otherwise `δ_E(u)` (the maximum over the chord on the ray line; Lemma 4.1).
pub fn half_support_sq(z: &Zone, u: &QPoint, side: Side) -> Rational {
    let (_, at) = support(&z.outer, u);
    let on_side = at.iter().any(|&i| {
        let s = cross_sign(u, &z.outer[i]);
        match side {
            Side::Cw => s != Sign::Positive,
            Side::Ccw => s != Sign::Negative,
        }
    });
    if on_side {
        r_outer_sq(z, u)
    } else {
        delta_outer_sq(z, u)
    }
}

fn edge_normal(ring: &[QPoint], i: usize) -> QPoint {
    let e = &ring[(i + 1) % ring.len()] - &ring[i];
    QPoint::new(e.y.clone(), -e.x.clone())
}

/// `true` when `x` lies on the closed counter-clockwise arc from `a` to `b`.
pub fn on_closed_arc(a: &QPoint, b: &QPoint, x: &QPoint) -> bool {
    cmp_angle(&position(x, a, 1), &position(b, a, 1)) != Ordering::Greater
}

/// `true` when `x` lies strictly inside the counter-clockwise arc from `a` to `b`
/// (`a = b`: the circle minus `a`).
fn strictly_in_arc(a: &QPoint, b: &QPoint, x: &QPoint, full: bool) -> bool {
    let zero = QPoint::from_ints(1, 0);
    let px = position(x, a, 1);
    if cmp_angle(&px, &zero) == Ordering::Equal {
        return false;
    }
    if full {
        return true;
    }
    cmp_angle(&px, &position(b, a, 1)) == Ordering::Less
}

/// Decide `property` on every direction of the closed counter-clockwise arc
/// from `a` to `b` (`None`: the whole circle). Exact: the arc is cut at every
/// edge normal of `P_I` and `P_E`, every vertex direction of `P_E` and the
/// four axes, so on each piece `[p, q]` one vertex `v` of `P_I` supports, one
/// edge `n·x = c` of `P_E` is crossed and one vertex `w` of `P_E` supports;
/// `δ_E < r_I` there is `F(s) = c|w(s)|² − (v·w(s))(n·w(s)) < 0` for the
/// chord parametrisation `w(s) = p + s(q − p)`, `s ∈ [0, 1]`, a quadratic.
pub fn arc_has(
    z: &Zone,
    arc: Option<(&QPoint, &QPoint)>,
    property: ArcProperty,
) -> Result<(), ArcFailure> {
    let (a, b, full) = match arc {
        Some((a, b)) => (a.clone(), b.clone(), false),
        None => (QPoint::from_ints(1, 0), QPoint::from_ints(1, 0), true),
    };
    let mut cuts: Vec<QPoint> = Vec::new();
    for i in 0..z.inner.len() {
        cuts.push(edge_normal(&z.inner, i));
    }
    for i in 0..z.outer.len() {
        cuts.push(edge_normal(&z.outer, i));
        cuts.push(z.outer[i].clone());
    }
    for (x, y) in [(1, 0), (0, 1), (-1, 0), (0, -1)] {
        cuts.push(QPoint::from_ints(x, y));
    }
    let mut inside: Vec<QPoint> = cuts
        .into_iter()
        .filter(|c| strictly_in_arc(&a, &b, c, full))
        .collect();
    inside.sort_by(|x, y| cmp_angle(&position(x, &a, 1), &position(y, &a, 1)));
    inside.dedup_by(|x, y| cmp_angle(&position(x, &a, 1), &position(y, &a, 1)) == Ordering::Equal);
    let mut points = Vec::with_capacity(inside.len() + 2);
    points.push(a.clone());
    points.extend(inside);
    points.push(b.clone());
    if !full
        && points.len() == 2
        && cmp_angle(&position(&b, &a, 1), &QPoint::from_ints(1, 0)) == Ordering::Equal
    {
        // A single direction.
        return point_has(z, &a, property);
    }
    for w in points.windows(2) {
        piece_has(z, &w[0], &w[1], property)?;
    }
    Ok(())
}

fn point_has(z: &Zone, u: &QPoint, property: ArcProperty) -> Result<(), ArcFailure> {
    let ri = r_inner_sq(z, u);
    let de = delta_outer_sq(z, u);
    let unstable = de < ri;
    let fail = |reason: &str| {
        Err(ArcFailure {
            at: u.clone(),
            reason: reason.into(),
        })
    };
    match property {
        ArcProperty::Stable if unstable => fail("δ_E < r_I: unstable"),
        ArcProperty::Stable => Ok(()),
        _ if !unstable => fail("δ_E ≥ r_I: p-stable (an instance can rest here)"),
        ArcProperty::Unstable => Ok(()),
        ArcProperty::CwUnstable | ArcProperty::CcwUnstable => {
            let (_, at) = support(&z.outer, u);
            let s = cross_sign(u, &z.outer[at[0]]);
            let want = if property == ArcProperty::CwUnstable {
                Sign::Positive
            } else {
                Sign::Negative
            };
            if s == want {
                Ok(())
            } else {
                fail("instances may rotate the other way here")
            }
        }
    }
}

fn piece_has(z: &Zone, p: &QPoint, q: &QPoint, property: ArcProperty) -> Result<(), ArcFailure> {
    let mid = p + q;
    let (_, vi) = support(&z.inner, &mid);
    let v = &z.inner[vi[0]];
    let (_, nrm, c) = ray_edge(&z.outer, &mid);
    let d = q - p;
    let vp = v.dot(p);
    let vd = v.dot(&d);
    let np = nrm.dot(p);
    let nd = nrm.dot(&d);
    let qa = &c * &d.norm2() - &vd * &nd;
    let two = Rational::from_int(2);
    let qb = &two * &c * p.dot(&d) - &vp * &nd - &vd * &np;
    let qc = &c * &p.norm2() - &vp * &np;
    let f1 = &(&qa + &qb) + &qc;
    // The extremum of the quadratic, when it lies inside (0, 1).
    let vertex = if qa.is_zero() {
        None
    } else {
        let s = -(&qb / &(&two * &qa));
        (s > Rational::ZERO && s < Rational::ONE).then(|| {
            let four = Rational::from_int(4);
            &qc - &(qb.square() / (&four * &qa))
        })
    };
    let fail = |reason: String| {
        Err(ArcFailure {
            at: p.clone(),
            reason,
        })
    };
    match property {
        ArcProperty::Stable => {
            let min_ok = qc >= Rational::ZERO
                && f1 >= Rational::ZERO
                && !(qa > Rational::ZERO && vertex.as_ref().is_some_and(|m| *m < Rational::ZERO));
            if min_ok {
                Ok(())
            } else {
                fail("δ_E < r_I somewhere on this piece: unstable directions".into())
            }
        }
        _ => {
            let max_ok = qc < Rational::ZERO
                && f1 < Rational::ZERO
                && !(qa < Rational::ZERO && vertex.as_ref().is_some_and(|m| *m >= Rational::ZERO));
            if !max_ok {
                return fail("δ_E ≥ r_I somewhere on this piece: p-stable directions (an instance can rest there)".into());
            }
            if property == ArcProperty::Unstable {
                return Ok(());
            }
            let (_, wi) = support(&z.outer, &mid);
            let w = &z.outer[wi[0]];
            let want = if property == ArcProperty::CwUnstable {
                Sign::Positive
            } else {
                Sign::Negative
            };
            if cross_sign(p, w) == want && cross_sign(q, w) == want {
                Ok(())
            } else {
                fail(format!(
                    "not all instances rotate {} here (the support vertex of P_E is on the other side)",
                    if want == Sign::Positive {
                        "clockwise"
                    } else {
                        "counter-clockwise"
                    }
                ))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn zone() -> Zone {
        parse_zone(&json!({
            "inner": [[-2, -1], [2, -1], [2, 1], [-2, 1]],
            "outer": [["-3", "-3/2"], ["3", "-3/2"], ["3", "3/2"], ["-3", "3/2"]],
        }))
        .unwrap()
    }

    #[test]
    fn rectangle_zone_unstable_near_the_corners_stable_at_the_faces() {
        let z = zone();
        let face = QPoint::from_ints(1, 0);
        assert!(arc_has(&z, Some((&face, &face)), ArcProperty::Stable).is_ok());
        // Direction (1,2): r_I = 4/√5 > δ_E = 3√5/4 (the ray leaves P_E
        // through its top edge long before the inner corner's support line).
        let corner = QPoint::from_ints(1, 2);
        assert!(arc_has(&z, Some((&corner, &corner)), ArcProperty::Unstable).is_ok());
        assert!(arc_has(&z, None, ArcProperty::Stable).is_err());
    }

    #[test]
    fn origin_outside_inner_is_rejected() {
        let e = parse_zone(&json!({
            "inner": [[1, 1], [2, 1], [2, 2]],
            "outer": [[-5, -5], [5, -5], [5, 5], [-5, 5]],
        }))
        .unwrap_err();
        assert!(e.to_string().contains("origin"));
    }

    #[test]
    fn fan_locate_agrees_with_the_edge_scan_on_strictly_convex_rings() {
        // Regular-ish 40-gon (exact rational points on a parabola-closed
        // ring) and queries on every vertex, edge and fan diagonal.
        for n in [6usize, 7, 13, 40] {
            let mut pts = Vec::new();
            for i in 0..n as i64 {
                // Strictly convex: points on y = x² (lower chain) and y = 2K - x² (upper).
                pts.push(QPoint::from_ints(i, i * i));
            }
            let k = (n as i64 - 1) * (n as i64 - 1);
            for i in (1..n as i64 - 1).rev() {
                pts.push(QPoint::from_ints(i, 2 * k - i * i));
            }
            for rot in 0..pts.len() {
                let mut r = pts.clone();
                r.rotate_left(rot);
                let m = r.len();
                let mut qs = Vec::new();
                for i in 0..m {
                    let (a, b) = (&r[i], &r[(i + 1) % m]);
                    qs.push(a.clone());
                    qs.push(a + b);
                    for (num, den) in [(1, 2), (3, 2), (-1, 2), (1, 1000)] {
                        let t = Rational::from_frac(num, den).unwrap();
                        qs.push(a + &(b - a).scale(&t));
                        qs.push(&r[0] + &(a - &r[0]).scale(&t));
                    }
                }
                for x in -2..=(n as i64 + 1) {
                    for y in [-1, 0, 1, k, 2 * k - 1, 2 * k + 1] {
                        qs.push(QPoint::from_ints(x, y));
                    }
                }
                for p in &qs {
                    assert_eq!(
                        locate(&r, p),
                        locate_linear(&r, p),
                        "n {n} rot {rot} p {p:?}"
                    );
                }
            }
        }
    }
}
