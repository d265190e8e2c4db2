//! Trusted checker for `fixture-tolerance` certificates: "every member of
//! the §4.1 box class `Δ(P, ε)` (Chen et al., *Shape tolerance in feeding
//! and fixturing*) is immobilised by the right-angle fixel + clamp design,
//! with the clamp on the design's edge and the same contact vertex `v_p`".
//!
//! Imports only `exact`, `geom` (exact part) and `io`; no search, no f64.
//!
//! What is verified, all exactly:
//!
//! 1. The part is strictly convex with ≥ 5 hull vertices; the design's
//!    indices are in range. The fixture frame of the bottom edge is derived
//!    here: with `d = v₂ − v₁`, `D = |d|²`, `c` the edge midpoint, vertex `v`
//!    has fixture coordinates `(d·(v − c), d×(v − c))/√D`; `√D` is enclosed by
//!    `exact::enclosure::sqrt(D, enclosure_bits)` and every coordinate by the
//!    product. The box of a vertex is widened to
//!    `[enc.lo − ε, enc.hi + ε]` (a superset of the true square).
//! 2. Designations: `v_p` is the unique leftmost vertex (order decided on
//!    the exact numerators `d·(v − c)`), not `v₁`/`v₂`; the clamp edge's
//!    endpoints are distinct from `v₁, v₂, v_p`.
//! 3. Restrictions over the widened boxes: `u = x_c1 − x_c2 > 0`,
//!    `w = y_c2 − y_c1 > 0` (outward normal `(w, u)` in the open first
//!    quadrant), `y_c1 < H < y_c2`, `y_p > 0`, `a − ε > 0`, and every other
//!    vertex strictly right of every possible `v_p'`. So for every convex
//!    member the clamp touches the same edge and `v_p` is the contact.
//! 4. With those, the design immobilises a member iff `G₊ > 0` and `G₋ > 0`
//!    (the normal meets the open fixturing segment; see
//!    `tolerance::fixture_model` for the derivation from the contact
//!    wrenches), where `G_σ = uw(a' + σp) − σ(H − q)u² − σ(H − y_p')w²`.
//!    `G_σ` increases in `a'` (coefficient `uw > 0`) and is monotone in
//!    `y_p'` with sign `σ`, so the worst members have `a' = a − ε` and
//!    `y_p' = y_p ∓ ε` (taken at the enclosure ends).
//! 5. Each cover tree (preorder: `L` leaf, `0`–`3` midpoint split of
//!    `p, q, r, s`) tiles the widened `(v_c1, v_c2)` box by construction; at
//!    every leaf one of two bounds must prove the margin positive on the
//!    leaf box:
//!    * the **line bound** (exact): `x₃ = p − A/k − c·k` with `k = w/u`,
//!      `A = H − q`, `c = H − y_p'`. Where the interval signs of
//!      `(s − H)u² + c·w³` (= sign of `∂x₃/∂p`) and `(s − H)u² + c·w²`
//!      (= sign of `∂x₃/∂q`) are definite, `p` and `q` are fixed at the
//!      end extremising `x₃`; the `(r, s)` box then maps onto the interval
//!      `k ∈ [(s_lo − q)/(p − r_lo), (s_hi − q)/(p − r_hi)]` (`k` increases
//!      in `r` and `s`), on which `φ(k) = p − A/k − c·k` is concave: its
//!      minimum is at an end, its maximum at an end or, if `A − c·k²`
//!      changes sign inside, `p − 2√(Ac)` (decided as `a' > p` or
//!      `4Ac > (p − a')²`). The leaf is accepted iff `min x₃ > −a'`
//!      (`σ = +1`) or `max x₃ < a'` (`σ = −1`) exactly;
//!    * else the **monotone interval bound**: fix each variable whose partial
//!      derivative of `G_σ` has a definite sign at its minimising end, then
//!      exact rational interval evaluation must be `> 0`.

use serde_json::{Value, json};

use crate::exact::{RInterval, Rational, enclosure};
use crate::geom::Point;
use crate::io::parse_part_json;

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};

const KIND: &str = "fixture-tolerance";
/// Largest `enclosure_bits` accepted.
pub const MAX_FIXTURE_BITS: u64 = 1024;
/// Largest cover tree accepted (characters).
pub const MAX_TREE: usize = 2_000_000;

fn malformed(reason: impl Into<String>) -> DocumentError {
    DocumentError::Malformed {
        kind: KIND.into(),
        reason: reason.into(),
    }
}

fn rational_field(v: &Value, key: &str) -> Result<Rational, DocumentError> {
    let s = v[key]
        .as_str()
        .ok_or_else(|| malformed(format!("field `{key}`: expected an exact number string")))?;
    Rational::parse(s).map_err(|e| malformed(format!("field `{key}`: {e}")))
}

fn index_field(v: &Value, key: &str) -> Result<usize, DocumentError> {
    v[key].as_u64().map(|x| x as usize).ok_or_else(|| {
        malformed(format!(
            "field `design.{key}`: expected a non-negative integer"
        ))
    })
}

fn pt(x: &Rational) -> RInterval {
    RInterval::point(x.clone())
}

/// One margin `G_σ` (the checker's own implementation).
struct G {
    sigma: i8,
    a: Rational,
    c: Rational,
    h: Rational,
}

impl G {
    fn s(&self, x: RInterval) -> RInterval {
        if self.sigma >= 0 { x } else { -&x }
    }

    fn value(&self, b: &[RInterval; 4]) -> RInterval {
        let u = &b[0] - &b[2];
        let w = &b[3] - &b[1];
        let hq = &pt(&self.h) - &b[1];
        let first = &(&u * &w) * &self.s(b[0].clone()).add_rational(&self.a);
        let second = self.s(&hq * &(&u * &u));
        let third = self.s((&w * &w).scale(&self.c));
        &(&first - &second) - &third
    }

    fn partials(&self, b: &[RInterval; 4]) -> [RInterval; 4] {
        let u = &b[0] - &b[2];
        let w = &b[3] - &b[1];
        let hq = &pt(&self.h) - &b[1];
        let ap = self.s(b[0].clone()).add_rational(&self.a);
        let two = Rational::from_int(2);
        let dp = &(&(&w * &ap) + &self.s(&u * &w)) - &self.s((&hq * &u).scale(&two));
        let dq = &(&(-&(&u * &ap)) + &self.s(&u * &u)) + &self.s(w.scale(&(&self.c * &two)));
        let dr = &(-&(&w * &ap)) + &self.s((&hq * &u).scale(&two));
        let ds = &(&u * &ap) - &self.s(w.scale(&(&self.c * &two)));
        [dp, dq, dr, ds]
    }

    fn bound(&self, b: &[RInterval; 4]) -> Rational {
        let d = self.partials(b);
        let mut r = b.clone();
        for k in 0..4 {
            if d[k].strictly_positive() {
                r[k] = pt(&b[k].lo);
            } else if d[k].strictly_negative() {
                r[k] = pt(&b[k].hi);
            }
        }
        self.value(&r).lo
    }
}

impl G {
    /// The exact line bound (module docs, item 5); `false` when it does
    /// not apply or does not prove the leaf.
    fn line_proves(&self, b: &[RInterval; 4]) -> bool {
        let (p, q, r, s) = (&b[0], &b[1], &b[2], &b[3]);
        let u = p - r;
        let w = s - q;
        let above = s - &pt(&self.h);
        let q_below = &pt(&self.h) - q;
        if !u.strictly_positive()
            || !w.strictly_positive()
            || !above.strictly_positive()
            || !q_below.strictly_positive()
        {
            return false;
        }
        let base = &above * &(&u * &u);
        let sign_p = &base + &(&(&w * &w) * &w).scale(&self.c);
        let sign_q = &base + &(&w * &w).scale(&self.c);
        // End of a variable at which x₃ is smallest (σ = +1) / largest.
        let end = |d: &RInterval, x: &RInterval| -> Option<Rational> {
            let increasing = if d.strictly_positive() {
                true
            } else if d.strictly_negative() {
                false
            } else {
                return None;
            };
            Some(if increasing == (self.sigma >= 0) {
                x.lo.clone()
            } else {
                x.hi.clone()
            })
        };
        let (Some(p0), Some(q0)) = (end(&sign_p, p), end(&sign_q, q)) else {
            return false;
        };
        let a_coef = &self.h - &q0;
        let k1 = &(&s.lo - &q0) / &(&p0 - &r.lo);
        let k2 = &(&s.hi - &q0) / &(&p0 - &r.hi);
        let x3 = |k: &Rational| &p0 - &(&(&a_coef / k) + &(&self.c * k));
        let (x1, x2) = (x3(&k1), x3(&k2));
        if self.sigma >= 0 {
            let lowest = if x1 <= x2 { x1 } else { x2 };
            return &lowest + &self.a > Rational::ZERO;
        }
        let grows = |k: &Rational| &a_coef - &(&self.c * &(k * k));
        let highest_end = if grows(&k2) >= Rational::ZERO {
            Some(x2)
        } else if grows(&k1) <= Rational::ZERO {
            Some(x1)
        } else {
            None
        };
        match highest_end {
            Some(x) => &self.a - &x > Rational::ZERO,
            None => {
                // max x₃ = p0 − 2√(A c); need a − p0 + 2√(A c) > 0.
                let d = &p0 - &self.a;
                d < Rational::ZERO || &Rational::from_int(4) * &(&a_coef * &self.c) > &d * &d
            }
        }
    }
}

/// Walk a preorder cover tree; returns (leaves, failures) or a parse error.
fn walk(
    g: &G,
    tree: &str,
    domain: &[RInterval; 4],
    name: &str,
    out: &mut Vec<DocumentViolation>,
) -> Result<usize, String> {
    let bytes = tree.as_bytes();
    let mut pos = 0usize;
    let mut leaves = 0usize;
    let mut stack = vec![(domain.clone(), 0u32)];
    while let Some((b, depth)) = stack.pop() {
        let Some(&c) = bytes.get(pos) else {
            return Err(format!("{name}: tree ends early at node {pos}"));
        };
        pos += 1;
        match c {
            b'L' => {
                if g.line_proves(&b) {
                    leaves += 1;
                    continue;
                }
                let lb = g.bound(&b);
                if lb <= Rational::ZERO {
                    out.push(DocumentViolation {
                        location: format!("{name} leaf {leaves} (node {})", pos - 1),
                        severity: Severity::Invalid,
                        reason: format!(
                            "neither the line bound nor the interval bound (lower bound {}) proves the margin positive on box p∈[{}, {}], q∈[{}, {}], r∈[{}, {}], s∈[{}, {}]",
                            lb.to_exact_string(),
                            b[0].lo, b[0].hi, b[1].lo, b[1].hi, b[2].lo, b[2].hi, b[3].lo, b[3].hi
                        ),
                    });
                }
                leaves += 1;
            }
            b'0'..=b'3' => {
                if depth >= 200 {
                    return Err(format!("{name}: tree deeper than 200 at node {}", pos - 1));
                }
                let k = (c - b'0') as usize;
                let m = b[k].mid();
                let mut lo = b.clone();
                let mut hi = b;
                lo[k] = RInterval::spanning(lo[k].lo.clone(), m.clone());
                hi[k] = RInterval::spanning(m, hi[k].hi.clone());
                // Preorder: lower half first, so push it last.
                stack.push((hi, depth + 1));
                stack.push((lo, depth + 1));
            }
            other => {
                return Err(format!(
                    "{name}: unexpected character {:?} at node {}",
                    other as char,
                    pos - 1
                ));
            }
        }
    }
    if pos != bytes.len() {
        return Err(format!(
            "{name}: {} characters after the end of the tree",
            bytes.len() - pos
        ));
    }
    Ok(leaves)
}

/// Check a `fixture-tolerance` certificate.
pub fn check_fixture_tolerance(v: &Value) -> Result<DocumentReport, DocumentError> {
    let part_text = serde_json::to_string(&v["part"]).map_err(|e| malformed(e.to_string()))?;
    if !v["part"].is_object() {
        return Err(malformed("field `part`: expected a part object"));
    }
    let part = parse_part_json(&part_text, "certificate part")
        .map_err(|e| malformed(format!("field `part`: {e}")))?;
    let design = &v["design"];
    let bottom = index_field(design, "bottom_edge")?;
    let clamp = index_field(design, "clamp_edge")?;
    let h = rational_field(design, "height")?;
    let eps = rational_field(v, "epsilon")?;
    let bits = v["enclosure_bits"]
        .as_u64()
        .filter(|b| (8..=MAX_FIXTURE_BITS).contains(b))
        .ok_or_else(|| {
            malformed(format!(
                "field `enclosure_bits`: expected an integer in 8…{MAX_FIXTURE_BITS}"
            ))
        })? as u32;
    let trees: Vec<(&str, &str, i8)> = [("cover_x3_above_f1", 1i8), ("cover_x3_below_f2", -1i8)]
        .iter()
        .map(|(k, s)| {
            v[*k]
                .as_str()
                .filter(|t| t.len() <= MAX_TREE)
                .map(|t| (*k, t, *s))
                .ok_or_else(|| malformed(format!("field `{k}`: expected a cover tree string")))
        })
        .collect::<Result<_, _>>()?;

    let mut viol = Vec::new();
    let hull = &part.hull;
    let n = hull.len();
    if part.region.outline.len() != n {
        bad(
            &mut viol,
            "part",
            "the outline is not strictly convex".into(),
        );
    }
    if n < 5 {
        bad(
            &mut viol,
            "part",
            format!("{n} hull vertices; five distinct contact vertices are needed"),
        );
    }
    if eps <= Rational::ZERO {
        bad(&mut viol, "epsilon", "must be positive".into());
    }
    if bottom >= n || clamp >= n || !viol.is_empty() {
        if bottom >= n || clamp >= n {
            bad(
                &mut viol,
                "design",
                format!("edge index out of range (the part has {n} edges)"),
            );
        }
        return Ok(report(viol, &eps, 0));
    }
    // 1. Fixture frame (own derivation).
    let v1 = &hull[bottom];
    let v2 = &hull[(bottom + 1) % n];
    let d = Point::new(&v2.x - &v1.x, &v2.y - &v1.y);
    let dd = d.dot(&d);
    let Some(sq) = enclosure::sqrt(&dd, bits) else {
        bad(&mut viol, "design.bottom_edge", "degenerate edge".into());
        return Ok(report(viol, &eps, 0));
    };
    let two = Rational::from_int(2);
    let c = Point::new((&v1.x + &v2.x) / &two, (&v1.y + &v2.y) / &two);
    let local: Vec<Point<Rational>> = (0..n)
        .map(|k| {
            let p = &hull[(bottom + k) % n];
            let w = Point::new(&p.x - &c.x, &p.y - &c.y);
            Point::new(d.dot(&w), d.cross(&w))
        })
        .collect();
    let coord = |num: &Rational| sq.scale(&(num / &dd));
    let widened = |num: &Rational| {
        let e = coord(num);
        RInterval::spanning(&e.lo - &eps, &e.hi + &eps)
    };
    // 2. Designations.
    let mut vp = 0;
    for k in 1..n {
        if local[k].x < local[vp].x {
            vp = k;
        }
    }
    if (0..n).any(|k| k != vp && local[k].x == local[vp].x) || vp < 2 {
        bad(
            &mut viol,
            "part",
            "no unique contact vertex v_p above the bottom edge".into(),
        );
        return Ok(report(viol, &eps, 0));
    }
    let c1 = (clamp + n - bottom) % n;
    let c2 = (c1 + 1) % n;
    if [0, 1, vp].contains(&c1) || [0, 1, vp].contains(&c2) {
        bad(
            &mut viol,
            "design.clamp_edge",
            "shares a vertex with v1, v2 or v_p".into(),
        );
        return Ok(report(viol, &eps, 0));
    }
    // 3. Restrictions over the widened boxes.
    let domain = [
        widened(&local[c1].x),
        widened(&local[c1].y),
        widened(&local[c2].x),
        widened(&local[c2].y),
    ];
    if &domain[0].lo - &domain[2].hi <= Rational::ZERO {
        bad(
            &mut viol,
            "restriction",
            "x_c1 − x_c2 may vanish: the clamp normal may leave the first quadrant".into(),
        );
    }
    if &domain[3].lo - &domain[1].hi <= Rational::ZERO {
        bad(&mut viol, "restriction", "y_c2 − y_c1 may vanish".into());
    }
    if !(domain[1].hi < h && h < domain[3].lo) {
        bad(
            &mut viol,
            "restriction",
            "the clamp height may leave the clamp edge's height range".into(),
        );
    }
    let ypw = widened(&local[vp].y);
    if ypw.lo <= Rational::ZERO {
        bad(
            &mut viol,
            "restriction",
            "v_p may reach the bottom arm".into(),
        );
    }
    let a_lo = &coord(&local[1].x).lo - &eps;
    if a_lo <= Rational::ZERO {
        bad(
            &mut viol,
            "restriction",
            "the bottom edge may vanish".into(),
        );
    }
    let vpx = widened(&local[vp].x);
    for (k, p) in local.iter().enumerate() {
        if k != vp && widened(&p.x).lo <= vpx.hi {
            bad(
                &mut viol,
                &format!("vertex {k}"),
                "may become leftmost instead of v_p".into(),
            );
        }
    }
    if !viol.is_empty() {
        return Ok(report(viol, &eps, 0));
    }
    // 4–5. Margins and covers.
    let mut leaves = 0;
    for (name, tree, sigma) in trees {
        let yp_worst = if sigma > 0 {
            ypw.lo.clone()
        } else {
            ypw.hi.clone()
        };
        let g = G {
            sigma,
            a: a_lo.clone(),
            c: &h - &yp_worst,
            h: h.clone(),
        };
        let mut local_viol = Vec::new();
        match walk(&g, tree, &domain, name, &mut local_viol) {
            Ok(l) => leaves += l,
            Err(e) => local_viol.push(DocumentViolation {
                location: name.into(),
                severity: Severity::Invalid,
                reason: e,
            }),
        }
        viol.extend(local_viol);
    }
    Ok(report(viol, &eps, leaves))
}

fn bad(viol: &mut Vec<DocumentViolation>, loc: &str, reason: String) {
    viol.push(DocumentViolation {
        location: loc.into(),
        severity: Severity::Invalid,
        reason,
    });
}

fn report(violations: Vec<DocumentViolation>, eps: &Rational, leaves: usize) -> DocumentReport {
    let summary = vec![format!(
        "every member of the box class with ε = {} ({:.6e}) is immobilised by the design ({} cover leaves)",
        eps.to_exact_string(),
        eps.to_f64(), // arch: f64-ok (display only)
        leaves
    )];
    let details = json!({"epsilon": eps.to_exact_string(), "leaves": leaves});
    DocumentReport::new(KIND, violations, summary, details)
}
