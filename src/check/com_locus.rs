//! Trusted checker of `com-locus-approximation` certificates: certified
//! outer and inner approximations of the centre-of-mass locus
//! `COM(P_I, P_E)` (Panahi & van der Stappen, §3.1 Lemma 1 / Theorem 2,
//! §3.2), re-verified with its own exact code (it imports only `exact`,
//! the exact part of `geom` and `io`; never `locus`).
//!
//! # What is verified, and why it suffices
//!
//! For a direction `u` (a rational vector; the functional `t = ⟨u, p⟩` is
//! used as is, not normalised) and a value `x` let
//!
//! ```text
//! F(x) = ∫_{P*[x]} (t − x) dp,   P*[x] = P_I⁻[x] ∪ P_E⁺[x]
//!      = A_I⁻(x)·(t(c_I⁻(x)) − x) + A_E⁺(x)·(t(c_E⁺(x)) − x),
//! ```
//!
//! computed here exactly by clipping `P_I` to `{t ≤ x}` and `P_E` to
//! `{t ≥ x}` (the common line has measure zero). `F = A·(X_c(P*[x]) − x)`
//! with `A = area(P*[x]) > 0`, so `sign F(x) = sign(X_c(P*[x]) − x)`; `F`
//! is the function to look at because it is monotone where `X_c(P*[x]) − x`
//! need not be: by Leibniz's rule (the integrand vanishes on the moving line
//! `t = x`) `F′(x) = −A_I⁻(x) − A_E⁺(x) = −area(P*[x]) < 0`, so `F` is
//! continuous and strictly decreasing and has exactly one root `m`.
//!
//! * **Bracket.** `F(lo_j) ≥ 0 ≥ F(hi_j)` ⇒ `m_j ∈ [lo_j, hi_j]`.
//! * **Outer polygon ⊇ COM.** For any instance `P_I ⊆ P ⊆ P_E` and any `h`,
//!   `∫_P (t − h) ≤ ∫_{P_I ∩ {t ≤ h}} (t − h) + ∫_{P_E ∩ {t ≥ h}} (t − h) =
//!   F(h)` (drop the part of `P` below `h` that `P_I` does not force, add
//!   the part of `P_E` above `h`). With the facet bound `h_j ≥ hi_j`,
//!   `F(h_j) ≤ F(hi_j) ≤ 0`, so `⟨u_j, c(P)⟩ ≤ h_j` for every instance. The
//!   claimed vertex list is verified to be exactly `∩_j {⟨u_j, ·⟩ ≤ h_j}`:
//!   every vertex satisfies every facet, the polygon is strictly convex and
//!   counter-clockwise (left turns, one revolution of edge directions), and
//!   every edge lies on some facet line with `u_j` its outward normal, so
//!   the polygon is the intersection of its edge half-planes ⊇ `∩_j`.
//! * **Inner polygon ⊆ COM.** `P_I ⊆ P_E` is decided exactly (below); then
//!   every `P*[x]` is a valid instance, so the recomputed exact centroid of
//!   `P*[x_j]` is a true point of `COM`, and `COM` is convex, so the hull of
//!   these points is inside it. The claimed inner vertices must be exactly
//!   the convex hull of the recomputed witness centroids, and each
//!   `x_j ∈ [lo_j, hi_j]`.
//! * **Directions** positively span the plane: sorted by angle, every gap
//!   between consecutive directions is in `(0, π)` (cross product `> 0`).
//!
//! **Containment `P_I ⊆ P_E`** (both regions validated by
//! [`crate::io::parse_part_json`]: simple rings, outline counter-clockwise,
//! holes clockwise, so the interior is left of every directed edge): every
//! edge of `∂P_I` is cut at its contacts with `∂P_E`; the midpoint of every
//! piece must be inside `P_E`, or on `∂P_E` on an edge running the same way
//! (same interior side); every piece of `∂P_E` cut at `∂P_I` must not have
//! its midpoint in the interior of `P_I`. If `P_I ⊄ P_E`, a component `C`
//! of `int P_I ∖ P_E` has its boundary in `∂P_I ∪ ∂P_E`: a piece of `∂P_E`
//! inside `int P_I`, or else pieces of `∂P_I` with `C` on their interior
//! side and outside `P_E`, which the tests detect.
//!
//! No decision reads an f64; f64 appear only in the human summary.

use std::cmp::Ordering;

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::{
    HalfPlane, QPoint, QRegion, RingLocation, area_centroid, clip_region, cmp_angle, convex_hull,
    point_in_ring,
};
use crate::io::number::{read_number, read_point};
use crate::io::parse_part_json;

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};

/// The certificate kind this module checks.
pub const KIND: &str = "com-locus-approximation";

/// Largest number of directions a certificate may hold.
pub const MAX_FACETS: usize = 4096;

fn malformed(reason: impl Into<String>) -> DocumentError {
    DocumentError::Malformed {
        kind: KIND.into(),
        reason: reason.into(),
    }
}

/// One facet of the certificate.
struct ClaimedFacet {
    u: QPoint,
    lo: Rational,
    hi: Rational,
    bound: Rational,
    witness_x: Rational,
    witness_centroid: QPoint,
}

fn num(v: &Value, path: &str) -> Result<Rational, DocumentError> {
    read_number(v, path).map_err(|e| malformed(e.to_string()))
}

fn point(v: &Value, path: &str) -> Result<QPoint, DocumentError> {
    read_point(v, path).map_err(|e| malformed(e.to_string()))
}

fn points(v: &Value, path: &str) -> Result<Vec<QPoint>, DocumentError> {
    let a = v
        .as_array()
        .ok_or_else(|| malformed(format!("field `{path}`: expected an array of points")))?;
    a.iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("{path}[{i}]")))
        .collect()
}

fn region(v: &Value, key: &str) -> Result<QRegion, DocumentError> {
    let obj = v
        .get(key)
        .ok_or_else(|| malformed(format!("field `pair.{key}` is missing")))?;
    parse_part_json(&obj.to_string(), &format!("pair.{key}"))
        .map(|p| p.region)
        .map_err(|e| malformed(e.to_string()))
}

fn facets(v: &Value) -> Result<Vec<ClaimedFacet>, DocumentError> {
    let dirs = v["directions"]
        .as_array()
        .ok_or_else(|| malformed("field `directions`: expected an array of [ux, uy]"))?;
    let fs = v["facets"]
        .as_array()
        .ok_or_else(|| malformed("field `facets`: expected an array of facet objects"))?;
    if dirs.len() != fs.len() {
        return Err(malformed(format!(
            "`directions` has {} entries but `facets` has {}; give one facet per direction",
            dirs.len(),
            fs.len()
        )));
    }
    if dirs.len() > MAX_FACETS {
        return Err(malformed(format!(
            "{} directions exceed the limit {MAX_FACETS}",
            dirs.len()
        )));
    }
    let mut out = Vec::with_capacity(fs.len());
    for (j, (d, f)) in dirs.iter().zip(fs).enumerate() {
        let p = |k: &str| format!("facets[{j}].{k}");
        out.push(ClaimedFacet {
            u: point(d, &format!("directions[{j}]"))?,
            lo: num(&f["lo"], &p("lo"))?,
            hi: num(&f["hi"], &p("hi"))?,
            bound: num(&f["bound"], &p("bound"))?,
            witness_x: num(&f["witness_x"], &p("witness_x"))?,
            witness_centroid: point(&f["witness_centroid"], &p("witness_centroid"))?,
        });
    }
    Ok(out)
}

fn functional(u: &QPoint, p: &QPoint) -> Rational {
    u.dot(p)
}

/// `(area, first moment)` of `r ∩ {⟨s·u, p⟩ ≤ s·x}` (`s = ±1`).
fn clipped_mass(r: &QRegion, u: &QPoint, x: &Rational, below: bool) -> (Rational, QPoint) {
    let hp = if below {
        HalfPlane::new(u.x.clone(), u.y.clone(), x.clone())
    } else {
        HalfPlane::new(-u.x.clone(), -u.y.clone(), -x.clone())
    };
    let c = clip_region(r, &hp);
    if c.outline.is_empty() {
        return (Rational::ZERO, QPoint::from_ints(0, 0));
    }
    match area_centroid(&c) {
        Some((a, cen)) => {
            let m = cen.scale(&a);
            (a, m)
        }
        None => (Rational::ZERO, QPoint::from_ints(0, 0)),
    }
}

/// Area and first moment of `P*[x]` in direction `u`.
fn minmax_mass(inner: &QRegion, outer: &QRegion, u: &QPoint, x: &Rational) -> (Rational, QPoint) {
    let (a1, m1) = clipped_mass(inner, u, x, true);
    let (a2, m2) = clipped_mass(outer, u, x, false);
    (a1 + a2, &m1 + &m2)
}

/// `F(x) = ∫_{P*[x]} (⟨u, p⟩ − x) dp` exactly (see the [module docs](self)).
fn f_value(inner: &QRegion, outer: &QRegion, u: &QPoint, x: &Rational) -> Rational {
    let (a, m) = minmax_mass(inner, outer, u, x);
    functional(u, &m) - x * &a
}

/// The exact centroid of `P*[x]` (`None` if its area is zero).
fn minmax_centroid(inner: &QRegion, outer: &QRegion, u: &QPoint, x: &Rational) -> Option<QPoint> {
    let (a, m) = minmax_mass(inner, outer, u, x);
    let inv = a.recip()?;
    Some(m.scale(&inv))
}

fn rings(r: &QRegion) -> Vec<&[QPoint]> {
    std::iter::once(r.outline.as_slice())
        .chain(r.holes.iter().map(Vec::as_slice))
        .collect()
}

fn ring_name(k: usize) -> String {
    if k == 0 {
        "outline".into()
    } else {
        format!("holes[{}]", k - 1)
    }
}

/// Location of `p` relative to the closed region (validated rings).
fn locate(p: &QPoint, r: &QRegion) -> RingLocation {
    let mut inside = false;
    for (k, ring) in rings(r).into_iter().enumerate() {
        match point_in_ring(p, ring) {
            RingLocation::Boundary => return RingLocation::Boundary,
            RingLocation::Inside => {
                if k == 0 {
                    inside = true;
                } else {
                    return RingLocation::Outside;
                }
            }
            RingLocation::Outside => {
                if k == 0 {
                    return RingLocation::Outside;
                }
            }
        }
    }
    if inside {
        RingLocation::Inside
    } else {
        RingLocation::Outside
    }
}

fn edges(r: &QRegion) -> Vec<(usize, usize, &QPoint, &QPoint)> {
    let mut out = Vec::new();
    for (k, ring) in rings(r).into_iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            if let (Some(a), Some(b)) = (ring.get(i), ring.get((i + 1) % n)) {
                out.push((k, i, a, b));
            }
        }
    }
    out
}

fn in_unit(t: &Rational) -> bool {
    t.sign() != Sign::Negative && *t <= Rational::ONE
}

/// `(min, max)` of two rationals.
fn span<'a>(u: &'a Rational, v: &'a Rational) -> (&'a Rational, &'a Rational) {
    if u <= v { (u, v) } else { (v, u) }
}

/// The closed bounding boxes of the segments `[p, q]` and `[a, b]` are disjoint.
fn bbox_disjoint(p: &QPoint, q: &QPoint, a: &QPoint, b: &QPoint) -> bool {
    let (pxl, pxh) = span(&p.x, &q.x);
    let (pyl, pyh) = span(&p.y, &q.y);
    let (axl, axh) = span(&a.x, &b.x);
    let (ayl, ayh) = span(&a.y, &b.y);
    pxh < axl || axh < pxl || pyh < ayl || ayh < pyl
}

/// Parameters in `[0, 1]` along `p → q` where it meets the boundary of
/// `other` (crossings, touchings and the ends of collinear overlaps), with
/// `0` and `1`, sorted and deduplicated.
fn cut_parameters(p: &QPoint, q: &QPoint, other: &QRegion) -> Vec<Rational> {
    let d = q - p;
    let dd = d.dot(&d);
    let mut ts = vec![Rational::ZERO, Rational::ONE];
    for (_, _, a, b) in edges(other) {
        if bbox_disjoint(p, q, a, b) {
            continue;
        }
        let e = b - a;
        let ap = a - p;
        let den = d.cross(&e);
        if let Some(inv) = den.recip() {
            let t = ap.cross(&e) * &inv;
            let s = ap.cross(&d) * &inv;
            if in_unit(&t) && in_unit(&s) {
                ts.push(t);
            }
        } else if ap.cross(&d).is_zero()
            && let Some(inv) = dd.recip()
        {
            for r in [a, b] {
                let t = (r - p).dot(&d) * &inv;
                if in_unit(&t) {
                    ts.push(t);
                }
            }
        }
    }
    ts.sort();
    ts.dedup();
    ts
}

/// The first edge of `r` whose closed segment holds `m`.
fn edge_holding<'a>(m: &QPoint, r: &'a QRegion) -> Option<(&'a QPoint, &'a QPoint)> {
    edges(r).into_iter().find_map(|(_, _, a, b)| {
        let (ab, am) = (b - a, m - a);
        let on = ab.cross(&am).is_zero()
            && am.dot(&ab).sign() != Sign::Negative
            && am.dot(&ab) <= ab.dot(&ab);
        on.then_some((a, b))
    })
}

/// Decide `inner ⊆ outer` exactly (see the [module docs](self)); every
/// violating boundary piece is reported.
fn containment_violations(inner: &QRegion, outer: &QRegion) -> Vec<DocumentViolation> {
    let half = Rational::pow2(-1);
    let mut out = Vec::new();
    let mut bad = |location: String, reason: String| {
        out.push(DocumentViolation {
            location,
            severity: Severity::Invalid,
            reason,
        });
    };
    for (k, i, p, q) in edges(inner) {
        let d = q - p;
        let ts = cut_parameters(p, q, outer);
        for w in ts.windows(2) {
            let (Some(t0), Some(t1)) = (w.first(), w.get(1)) else {
                continue;
            };
            let m = p + &d.scale(&((t0 + t1) * &half));
            let ok = match locate(&m, outer) {
                RingLocation::Inside => true,
                RingLocation::Outside => false,
                RingLocation::Boundary => edge_holding(&m, outer)
                    .is_some_and(|(a, b)| d.dot(&(b - a)).sign() == Sign::Positive),
            };
            if !ok {
                bad(
                    format!("pair.inner.{} edge {i}", ring_name(k)),
                    format!(
                        "P_I ⊄ P_E: the point ({}, {}) of this edge has P_I's interior outside P_E",
                        m.x.to_exact_string(),
                        m.y.to_exact_string()
                    ),
                );
                break;
            }
        }
    }
    for (k, i, p, q) in edges(outer) {
        let d = q - p;
        let ts = cut_parameters(p, q, inner);
        for w in ts.windows(2) {
            let (Some(t0), Some(t1)) = (w.first(), w.get(1)) else {
                continue;
            };
            let m = p + &d.scale(&((t0 + t1) * &half));
            if locate(&m, inner) == RingLocation::Inside {
                bad(
                    format!("pair.outer.{} edge {i}", ring_name(k)),
                    format!(
                        "P_I ⊄ P_E: the boundary point ({}, {}) of P_E is interior to P_I",
                        m.x.to_exact_string(),
                        m.y.to_exact_string()
                    ),
                );
                break;
            }
        }
    }
    out
}

/// Violations of "the directions positively span the plane".
fn spanning_violations(dirs: &[QPoint]) -> Vec<DocumentViolation> {
    let mut out = Vec::new();
    let mut order: Vec<usize> = (0..dirs.len()).collect();
    for (j, u) in dirs.iter().enumerate() {
        if u.x.is_zero() && u.y.is_zero() {
            out.push(DocumentViolation {
                location: format!("direction {j}"),
                severity: Severity::Invalid,
                reason: "the zero vector is not a direction".into(),
            });
        }
    }
    if !out.is_empty() {
        return out;
    }
    if dirs.len() < 3 {
        out.push(DocumentViolation {
            location: "directions".into(),
            severity: Severity::Invalid,
            reason: format!(
                "{} directions cannot positively span the plane (need ≥ 3)",
                dirs.len()
            ),
        });
        return out;
    }
    order.sort_by(|&a, &b| match (dirs.get(a), dirs.get(b)) {
        (Some(p), Some(q)) => cmp_angle(p, q),
        _ => Ordering::Equal,
    });
    let k = order.len();
    for i in 0..k {
        let (Some(&a), Some(&b)) = (order.get(i), order.get((i + 1) % k)) else {
            continue;
        };
        let (Some(ua), Some(ub)) = (dirs.get(a), dirs.get(b)) else {
            continue;
        };
        if ua.cross(ub).sign() != Sign::Positive {
            out.push(DocumentViolation {
                location: format!("direction {a}"),
                severity: Severity::Invalid,
                reason: format!(
                    "the angular gap from direction {a} to the next one (direction {b}) is not in (0, π): the directions do not positively span the plane"
                ),
            });
        }
    }
    out
}

/// Violations of "`outer` is exactly `∩_j {⟨u_j, ·⟩ ≤ h_j}`".
fn outer_violations(outer: &[QPoint], facets: &[ClaimedFacet]) -> Vec<DocumentViolation> {
    let mut out = Vec::new();
    let mut bad = |location: String, reason: String| {
        out.push(DocumentViolation {
            location,
            severity: Severity::Invalid,
            reason,
        });
    };
    let n = outer.len();
    if n < 3 {
        bad(
            "outer".into(),
            format!("the outer polygon has {n} vertices (need ≥ 3)"),
        );
        return out;
    }
    for (i, v) in outer.iter().enumerate() {
        for (j, f) in facets.iter().enumerate() {
            if functional(&f.u, v) > f.bound {
                bad(
                    format!("outer vertex {i}"),
                    format!(
                        "outside facet of direction {j}: ⟨u_{j}, v⟩ − h_{j} = {}",
                        (functional(&f.u, v) - &f.bound).to_exact_string()
                    ),
                );
            }
        }
    }
    let mut wraps = 0usize;
    for i in 0..n {
        let (Some(a), Some(b), Some(c), Some(d)) = (
            outer.get(i),
            outer.get((i + 1) % n),
            outer.get((i + 2) % n),
            outer.get((i + 3) % n),
        ) else {
            continue;
        };
        let (e0, e1, e2) = (b - a, c - b, d - c);
        if e0.cross(&e1).sign() != Sign::Positive {
            bad(
                format!("outer vertex {}", (i + 1) % n),
                "the outer polygon does not turn strictly left here (not strictly convex counter-clockwise)".into(),
            );
        }
        if cmp_angle(&e1, &e2) != Ordering::Less {
            wraps += 1;
        }
        let on_facet = facets.iter().any(|f| {
            functional(&f.u, a) == f.bound
                && functional(&f.u, b) == f.bound
                && e0.cross(&f.u).sign() == Sign::Negative
        });
        if !on_facet {
            bad(
                format!("outer edge {i}"),
                "this edge lies on no facet line ⟨u_j, p⟩ = h_j with u_j its outward normal, so the polygon is not the intersection of the facet half-planes".into(),
            );
        }
    }
    if wraps != 1 {
        bad(
            "outer".into(),
            format!(
                "the edge directions make {wraps} revolutions (a convex polygon makes exactly one)"
            ),
        );
    }
    out
}

fn same_cycle(a: &[QPoint], b: &[QPoint]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    if a.is_empty() {
        return true;
    }
    let Some(start) = b.iter().position(|p| Some(p) == a.first()) else {
        return false;
    };
    a.iter()
        .enumerate()
        .all(|(i, p)| b.get((start + i) % b.len()) == Some(p))
}

fn ring_area(poly: &[QPoint]) -> Rational {
    let n = poly.len();
    if n < 3 {
        return Rational::ZERO;
    }
    let mut s = Rational::ZERO;
    for i in 0..n {
        if let (Some(p), Some(q)) = (poly.get(i), poly.get((i + 1) % n)) {
            s += &p.cross(q);
        }
    }
    (s * Rational::pow2(-1)).abs()
}

/// Check a `com-locus-approximation` certificate (see the [module
/// docs](self)); every violation is reported with its location
/// (`direction j`, `outer vertex i`, `outer edge i`, `inner vertex i`, or a
/// ring edge of the pair).
pub fn check_com_locus(v: &Value) -> Result<DocumentReport, DocumentError> {
    let pair = &v["pair"];
    if !pair.is_object() {
        return Err(malformed(
            "field `pair` is missing (an object with `inner` and `outer` parts)",
        ));
    }
    let inner = region(pair, "inner")?;
    let outer = region(pair, "outer")?;
    let facets = facets(v)?;
    let outer_poly = points(&v["outer"], "outer")?;
    let inner_poly = points(&v["inner"], "inner")?;
    let mut violations = containment_violations(&inner, &outer);
    let containment_ok = violations.is_empty();
    let dirs: Vec<QPoint> = facets.iter().map(|f| f.u.clone()).collect();
    violations.extend(spanning_violations(&dirs));
    if violations.iter().any(|x| x.reason.contains("zero vector")) {
        return Ok(report(violations, Vec::new(), json!({})));
    }
    let bad = |violations: &mut Vec<DocumentViolation>, j: usize, reason: String| {
        violations.push(DocumentViolation {
            location: format!("direction {j}"),
            severity: Severity::Invalid,
            reason,
        });
    };
    let mut centroids = Vec::with_capacity(facets.len());
    let mut defects = Vec::with_capacity(facets.len());
    for (j, f) in facets.iter().enumerate() {
        if f.lo > f.hi {
            bad(&mut violations, j, "lo > hi".into());
        }
        let f_lo = f_value(&inner, &outer, &f.u, &f.lo);
        if f_lo.sign() == Sign::Negative {
            bad(
                &mut violations,
                j,
                format!(
                    "F(lo) = {} < 0, i.e. X_c(P*[lo]) < lo: the largest displacement m_{j} is below lo",
                    f_lo.to_exact_string()
                ),
            );
        }
        let f_hi = f_value(&inner, &outer, &f.u, &f.hi);
        if f_hi.sign() == Sign::Positive {
            bad(
                &mut violations,
                j,
                format!(
                    "F(hi) = {} > 0, i.e. X_c(P*[hi]) > hi: the largest displacement m_{j} is above hi",
                    f_hi.to_exact_string()
                ),
            );
        }
        if f.bound < f.hi {
            bad(
                &mut violations,
                j,
                "the facet bound h is below hi: the half-plane may cut off true centres of mass"
                    .into(),
            );
        }
        if f.witness_x < f.lo || f.witness_x > f.hi {
            bad(
                &mut violations,
                j,
                "the witness split value is outside [lo, hi]".into(),
            );
        }
        match minmax_centroid(&inner, &outer, &f.u, &f.witness_x) {
            Some(c) => {
                if c != f.witness_centroid {
                    bad(
                        &mut violations,
                        j,
                        format!(
                            "the witness centroid is not the centroid of P*[x_{j}], which is ({}, {})",
                            c.x.to_exact_string(),
                            c.y.to_exact_string()
                        ),
                    );
                }
                let proj = functional(&f.u, &c);
                if proj > f.hi {
                    bad(
                        &mut violations,
                        j,
                        "the witness centroid lies beyond hi (contradicts Theorem 2)".into(),
                    );
                }
                defects.push((&f.bound - &proj, f.u.clone()));
                centroids.push(c);
            }
            None => bad(&mut violations, j, "P*[x_j] has zero area".into()),
        }
    }
    violations.extend(outer_violations(&outer_poly, &facets));
    let hull = convex_hull(&centroids);
    if centroids.len() == facets.len() && !same_cycle(&inner_poly, &hull) {
        for (i, p) in inner_poly.iter().enumerate() {
            if !hull.contains(p) {
                violations.push(DocumentViolation {
                    location: format!("inner vertex {i}"),
                    severity: Severity::Invalid,
                    reason: "not a vertex of the convex hull of the recomputed witness centroids"
                        .into(),
                });
            }
        }
        violations.push(DocumentViolation {
            location: "inner".into(),
            severity: Severity::Invalid,
            reason: format!(
                "the inner polygon ({} vertices) is not the convex hull of the witness centroids ({} vertices, counter-clockwise)",
                inner_poly.len(),
                hull.len()
            ),
        });
    }
    for (i, p) in inner_poly.iter().enumerate() {
        for (j, f) in facets.iter().enumerate() {
            if functional(&f.u, p) > f.bound {
                violations.push(DocumentViolation {
                    location: format!("inner vertex {i}"),
                    severity: Severity::Invalid,
                    reason: format!("outside the facet of direction {j}"),
                });
            }
        }
    }
    let outer_area = ring_area(&outer_poly);
    let inner_area = ring_area(&inner_poly);
    for (key, area) in [("outer_area", &outer_area), ("inner_area", &inner_area)] {
        if let Some(claimed) = v.get(key) {
            let c = num(claimed, key)?;
            if &c != area {
                violations.push(DocumentViolation {
                    location: key.into(),
                    severity: Severity::Invalid,
                    reason: format!(
                        "claimed {} but the polygon's exact area is {}",
                        c.to_exact_string(),
                        area.to_exact_string()
                    ),
                });
            }
        }
    }
    // For humans only: the largest facet defect in length units.
    // arch: f64-ok (human summary, after every decision)
    let worst = defects
        .iter()
        .map(|(d, u)| d.to_f64() / (u.x.to_f64().hypot(u.y.to_f64())))
        .fold(0.0f64, f64::max);
    let summary = vec![
        format!(
            "COM(P_I, P_E) ⊆ outer polygon ({} vertices, {} facets, area ≈ {:.6e}); every m_j bracketed by F(lo) ≥ 0 ≥ F(hi)",
            outer_poly.len(),
            facets.len(),
            outer_area.to_f64()
        ),
        format!(
            "inner polygon ({} vertices, area ≈ {:.6e}) of exact witness centroids ⊆ COM; P_I ⊆ P_E {}",
            inner_poly.len(),
            inner_area.to_f64(),
            if containment_ok {
                "decided exactly"
            } else {
                "FAILS"
            }
        ),
        format!("every facet is within {worst:.3e} (length units) of a true centre of mass"),
    ];
    let details = json!({
        "facets": facets.len(),
        "outer_vertices": outer_poly.len(),
        "inner_vertices": inner_poly.len(),
        // arch: f64-ok (human-readable details, after every decision)
        "outer_area_f64": outer_area.to_f64(),
        // arch: f64-ok (human-readable details, after every decision)
        "inner_area_f64": inner_area.to_f64(),
        "containment": containment_ok,
    });
    Ok(report(violations, summary, details))
}

fn report(
    violations: Vec<DocumentViolation>,
    summary: Vec<String>,
    details: Value,
) -> DocumentReport {
    DocumentReport::new(KIND, violations, summary, details)
}
