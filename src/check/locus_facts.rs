//! Trusted checker of `locus-facts-2d` certificates: the exact planar
//! instances the §4 (2D) claims of the centre-of-mass locus paper (Panahi &
//! van der Stappen, `papers/com-locus-shape-variation.md`) are decided on,
//! and the facts asserted about them, every one recomputed here from the
//! instance with the exact kernel (shoelace, exact clipping, exact
//! comparisons; certified enclosures for π and square roots). It imports
//! only `exact`, the exact part of `geom` and `io` — never `locus`.
//!
//! # Document
//!
//! ```json
//! { "format": "pushproof-certificate", "version": 1, "kind": "locus-facts-2d",
//!   "claim": "locus.sec4.1.q-exceeds-pi", "instance": "…", "bits": 64,
//!   "parameters": [["L", "10"], ["eps", "1"], ["lambda", "1/9"], ["lmax", ["/", …]]],
//!   "polygons": { "P_I": {"outline": [[x, y], …], "holes": [[…]]}, … },
//!   "facts": [ { "fact": "compare", "says": "…", "left": E, "op": "<=", "right": E,
//!                "values": [V, V] }, … ] }
//! ```
//!
//! `parameters` are evaluated in order (an entry may use the earlier ones);
//! expressions and region expressions are those of
//! [`super::locus_facts_eval`]. Polygons are validated like part files
//! (simple rings, outline counter-clockwise, holes clockwise).
//!
//! # Facts
//!
//! * `compare` — `left op right` with `op ∈ {<, <=, =, >=, >}`. Both sides
//!   are recomputed; `values` states them: an exact string for an exact
//!   value (must be equal), or `[lo, hi]` for an enclosure (must contain
//!   the recomputed enclosure). The comparison is decided exactly when both
//!   sides are exact, else by the enclosures; an enclosure overlap that
//!   cannot decide it is reported `not-robust`, never guessed.
//! * `polygon-is` — ring `ring` of `polygon` has exactly the vertices
//!   `vertices` (expressions, same order and start): ties the instance to
//!   the paper's parameters.
//! * `contains` — `inner ⊆ outer`. If `outer` is strictly convex: every
//!   vertex of `inner` satisfies every edge half-plane of `outer`. Else
//!   `inner` must be strictly convex: no piece of an edge of `outer`
//!   (clipped to `inner`) has its midpoint in the interior of `inner`, and
//!   the centroid of `inner` is in `outer`. Then `∂outer ∩ int inner = ∅`,
//!   so the connected `int inner` lies in `int outer` or outside `outer`;
//!   the centroid (interior, not on `∂outer`) decides, and closure gives
//!   `inner ⊆ outer`. (A piece `[t₀, t₁]` of a segment in the closed convex
//!   `inner` with an interior point has its midpoint interior.)
//! * `offset-cover` — `outer ⊆ inner ⊕ B(ε)` for a non-convex `inner`:
//!   `cells` are strictly convex polygons, each inside the strictly convex
//!   `outer`, pairwise interior-disjoint (an edge line of one separates
//!   them), with total area `V(outer)` — so they cover `outer` (the union
//!   is closed and has full measure in the closure of an open set); each
//!   cell names an edge `[ring, i]` of `inner` (a segment `⊆ inner`) with
//!   all cell corners within `ε` of it, so the cell lies in the convex
//!   `segment ⊕ B(ε) ⊆ inner ⊕ B(ε)`.
//!
//! `fact_count` must equal the number of facts (a dropped fact is
//! reported).
//!
//! Every violation is reported with its location: `fact k (…)`, the
//! polygon, the vertex or cell.

use std::collections::BTreeMap;

use serde_json::{Value, json};

use crate::exact::{RInterval, Sign};
use crate::geom::{HalfPlane, QPoint, QRegion, RingLocation, point_in_ring};
use crate::io::number::read_number;
use crate::io::parse_part_json;

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::locus_facts_eval::{Ctx, Val, convex_ring, mass, seg_dist2};

/// The certificate kind this module checks.
pub const KIND: &str = "locus-facts-2d";

/// Largest precision (bits) a certificate may ask for.
pub const MAX_BITS: u32 = 1024;

/// Largest number of facts, polygons or cover cells in one certificate.
pub const MAX_ITEMS: usize = 20_000;

fn malformed(reason: impl Into<String>) -> DocumentError {
    DocumentError::Malformed {
        kind: KIND.into(),
        reason: reason.into(),
    }
}

fn invalid(location: String, reason: String) -> DocumentViolation {
    DocumentViolation {
        location,
        severity: Severity::Invalid,
        reason,
    }
}

fn read_val(v: &Value) -> Option<Val> {
    if let Some(a) = v.as_array() {
        if a.len() != 2 {
            return None;
        }
        let lo = read_number(&a[0], "lo").ok()?;
        let hi = read_number(&a[1], "hi").ok()?;
        return RInterval::new(lo, hi).map(Val::Enc);
    }
    read_number(v, "value").ok().map(Val::Exact)
}

/// `Some(true/false)` when decided, `None` when the enclosures overlap.
fn decide(l: &Val, op: &str, r: &Val) -> Result<Option<bool>, String> {
    if let (Val::Exact(a), Val::Exact(b)) = (l, r) {
        return Ok(Some(match op {
            "<" => a < b,
            "<=" => a <= b,
            "=" => a == b,
            ">=" => a >= b,
            ">" => a > b,
            _ => return Err(format!("unknown comparison `{op}`")),
        }));
    }
    let (a, b) = (l.enc(), r.enc());
    let lt = |x: &RInterval, y: &RInterval| {
        if x.hi < y.lo {
            Some(true)
        } else if x.lo >= y.hi {
            Some(false)
        } else {
            None
        }
    };
    let le = |x: &RInterval, y: &RInterval| {
        if x.hi <= y.lo {
            Some(true)
        } else if x.lo > y.hi {
            Some(false)
        } else {
            None
        }
    };
    Ok(match op {
        "<" => lt(&a, &b),
        "<=" => le(&a, &b),
        ">" => lt(&b, &a),
        ">=" => le(&b, &a),
        "=" => (a.hi < b.lo || b.hi < a.lo).then_some(false),
        _ => return Err(format!("unknown comparison `{op}`")),
    })
}

/// The stated value must match the recomputed one.
fn stated_ok(stated: &Val, got: &Val) -> bool {
    match (stated, got) {
        (Val::Exact(a), Val::Exact(b)) => a == b,
        (Val::Enc(s), Val::Enc(g)) => s.contains_interval(g),
        _ => false,
    }
}

fn check_compare(ctx: &Ctx, f: &Value, loc: &str, out: &mut Vec<DocumentViolation>) {
    let op = f["op"].as_str().unwrap_or("?");
    let sides = [&f["left"], &f["right"]];
    let mut vals = Vec::new();
    for (k, side) in sides.iter().enumerate() {
        let name = ["left", "right"][k];
        match ctx.eval(side) {
            Ok(v) => {
                match f["values"].get(k).and_then(read_val) {
                    Some(s) if stated_ok(&s, &v) => {}
                    Some(s) => out.push(invalid(
                        format!("{loc}, {name}"),
                        format!("stated value {} but the {name} side recomputes to {}", s.text(), v.text()),
                    )),
                    None => out.push(invalid(
                        format!("{loc}, {name}"),
                        format!("`values[{k}]` is missing or not a number / [lo, hi]; the {name} side is {}", v.text()),
                    )),
                }
                vals.push(v);
            }
            Err(e) => out.push(invalid(format!("{loc}, {name}"), e)),
        }
    }
    let [l, r] = &vals[..] else { return };
    match decide(l, op, r) {
        Ok(Some(true)) => {}
        Ok(Some(false)) => out.push(invalid(
            loc.to_string(),
            format!("{} {op} {} is false", l.text(), r.text()),
        )),
        Ok(None) => out.push(DocumentViolation {
            location: loc.to_string(),
            severity: Severity::NotRobust,
            reason: format!(
                "{} {op} {} is not decided at {} bits",
                l.text(),
                r.text(),
                ctx.bits
            ),
        }),
        Err(e) => out.push(invalid(loc.to_string(), e)),
    }
}

fn check_polygon_is(ctx: &Ctx, f: &Value, loc: &str, out: &mut Vec<DocumentViolation>) {
    let name = f["polygon"].as_str().unwrap_or("");
    let poly = match ctx.poly(name) {
        Ok(p) => p,
        Err(e) => return out.push(invalid(loc.into(), e)),
    };
    let ring_k = f["ring"].as_u64().unwrap_or(0) as usize;
    let ring = if ring_k == 0 {
        Some(&poly.outline)
    } else {
        poly.holes.get(ring_k - 1)
    };
    let (Some(ring), Some(want)) = (ring, f["vertices"].as_array()) else {
        return out.push(invalid(
            loc.into(),
            format!("polygon `{name}` has no ring {ring_k}, or `vertices` is missing"),
        ));
    };
    if ring.len() != want.len() {
        out.push(invalid(
            format!("{loc}, polygon {name}"),
            format!(
                "ring {ring_k} has {} vertices, the construction {}",
                ring.len(),
                want.len()
            ),
        ));
    }
    for (i, (v, w)) in ring.iter().zip(want).enumerate() {
        let p = w
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| "expected [E, E]".to_string())
            .and_then(|a| Ok((ctx.exact(&a[0])?, ctx.exact(&a[1])?)));
        match p {
            Ok((x, y)) if x == v.x && y == v.y => {}
            Ok((x, y)) => out.push(invalid(
                format!("{loc}, polygon {name}, vertex {i}"),
                format!(
                    "vertex is ({}, {}) but the construction gives ({}, {})",
                    v.x.to_exact_string(),
                    v.y.to_exact_string(),
                    x.to_exact_string(),
                    y.to_exact_string()
                ),
            )),
            Err(e) => out.push(invalid(format!("{loc}, polygon {name}, vertex {i}"), e)),
        }
    }
}

fn edge_half(v: &[QPoint], i: usize) -> HalfPlane<crate::exact::Rational> {
    HalfPlane::left_of(&v[i], &v[(i + 1) % v.len()])
}

fn check_contains(ctx: &mut Ctx, f: &Value, loc: &str, out: &mut Vec<DocumentViolation>) {
    let (i, e) = (
        f["inner"].as_str().unwrap_or(""),
        f["outer"].as_str().unwrap_or(""),
    );
    let (pi, pe) = match (ctx.poly(i), ctx.poly(e)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(x), _) | (_, Err(x)) => return out.push(invalid(loc.into(), x)),
    };
    let before = out.len();
    if let Ok(ev) = convex_ring(pe, e) {
        for (k, v) in pi
            .outline
            .iter()
            .chain(pi.holes.iter().flatten())
            .enumerate()
        {
            if let Some(j) = (0..ev.len()).find(|&j| !edge_half(ev, j).contains(v)) {
                out.push(invalid(
                    format!("{loc}, polygon {i}, vertex {k}"),
                    format!("outside edge {j} of the convex {e}"),
                ));
            }
        }
    } else {
        let iv = match convex_ring(pi, i) {
            Ok(v) => v,
            Err(x) => {
                return out.push(invalid(
                    loc.into(),
                    format!("containment needs a convex outer or a convex inner polygon: {x}"),
                ));
            }
        };
        for (ri, ring) in std::iter::once(&pe.outline).chain(&pe.holes).enumerate() {
            for k in 0..ring.len() {
                let (a, b) = (&ring[k], &ring[(k + 1) % ring.len()]);
                if let Some(m) = interior_piece(iv, a, b) {
                    out.push(invalid(
                        format!("{loc}, polygon {e}, ring {ri}, edge {k}"),
                        format!(
                            "passes through the interior of {i} at ({}, {})",
                            m.x.to_exact_string(),
                            m.y.to_exact_string()
                        ),
                    ));
                }
            }
        }
        let (a, mx, my) = mass(&vec![(true, QRegion::simple(iv.to_vec()))]);
        if let Some(inv) = a.recip() {
            let c = QPoint::new(&mx * &inv, &my * &inv);
            let in_outline = point_in_ring(&c, &pe.outline) != RingLocation::Outside;
            let in_hole = pe
                .holes
                .iter()
                .any(|h| point_in_ring(&c, h) == RingLocation::Inside);
            if !in_outline || in_hole {
                out.push(invalid(
                    format!("{loc}, polygon {i}"),
                    format!("its centroid is outside {e}"),
                ));
            }
        }
    }
    if out.len() == before {
        ctx.contained.insert((i.to_string(), e.to_string()));
    }
}

/// The midpoint of the piece of segment `a b` inside the convex `iv`, when
/// it is in the interior of `iv`.
fn interior_piece(iv: &[QPoint], a: &QPoint, b: &QPoint) -> Option<QPoint> {
    use crate::exact::Rational;
    let d = b - a;
    let (mut t0, mut t1) = (Rational::ZERO, Rational::ONE);
    for j in 0..iv.len() {
        let hp = edge_half(iv, j);
        // excess(a + t d) = excess(a) + t·rate ≤ 0
        let e0 = hp.excess(a);
        let rate = &(&hp.a * &d.x) + &(&hp.b * &d.y);
        match rate.sign() {
            Sign::Zero => {
                if e0.sign() == Sign::Positive {
                    return None;
                }
            }
            s => {
                let t = &(-e0) * &rate.recip()?;
                if s == Sign::Positive {
                    t1 = Rational::min(&t1, &t);
                } else {
                    t0 = Rational::max(&t0, &t);
                }
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let tm = &(&t0 + &t1) * &Rational::pow2(-1);
    let m = a + &d.scale(&tm);
    (0..iv.len())
        .all(|j| edge_half(iv, j).excess(&m).sign() == Sign::Negative)
        .then_some(m)
}

fn separated(a: &[QPoint], b: &[QPoint]) -> bool {
    let side = |p: &[QPoint], q: &[QPoint]| {
        (0..p.len()).any(|j| {
            let hp = edge_half(p, j);
            q.iter().all(|v| hp.excess(v).sign() != Sign::Negative)
        })
    };
    side(a, b) || side(b, a)
}

fn check_cover(ctx: &Ctx, f: &Value, loc: &str, out: &mut Vec<DocumentViolation>) {
    let (i, e) = (
        f["inner"].as_str().unwrap_or(""),
        f["outer"].as_str().unwrap_or(""),
    );
    let (pi, pe) = match (ctx.poly(i), ctx.poly(e)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(x), _) | (_, Err(x)) => return out.push(invalid(loc.into(), x)),
    };
    let ev = match convex_ring(pe, e) {
        Ok(v) => v,
        Err(x) => return out.push(invalid(loc.into(), x)),
    };
    let eps2 = match f
        .get("eps")
        .ok_or("missing `eps`".to_string())
        .and_then(|x| ctx.exact(x))
    {
        Ok(x) => x.square(),
        Err(x) => return out.push(invalid(loc.into(), x)),
    };
    let Some(cells) = f["cells"].as_array().filter(|c| c.len() <= MAX_ITEMS) else {
        return out.push(invalid(
            loc.into(),
            "`cells` must be an array of at most 20000 cells".into(),
        ));
    };
    let mut rings: Vec<Vec<QPoint>> = Vec::new();
    let mut total = crate::exact::Rational::ZERO;
    for (ci, c) in cells.iter().enumerate() {
        let cl = format!("{loc}, cell {ci}");
        let pts: Result<Vec<QPoint>, String> = c["cell"]
            .as_array()
            .ok_or("`cell` must be an array of points".to_string())
            .and_then(|a| {
                a.iter()
                    .map(|p| crate::io::number::read_point(p, "cell").map_err(|e| e.to_string()))
                    .collect()
            });
        let pts = match pts {
            Ok(p) if p.len() >= 3 => p,
            Ok(_) => {
                out.push(invalid(cl, "a cell needs 3 or more vertices".into()));
                continue;
            }
            Err(x) => {
                out.push(invalid(cl, x));
                continue;
            }
        };
        let reg = QRegion::simple(pts.clone());
        if let Err(x) = convex_ring(&reg, "cell") {
            out.push(invalid(cl, x));
            continue;
        }
        for (k, v) in pts.iter().enumerate() {
            if (0..ev.len()).any(|j| !edge_half(ev, j).contains(v)) {
                out.push(invalid(format!("{cl}, vertex {k}"), format!("outside {e}")));
            }
        }
        let edge = c["edge"]
            .as_array()
            .filter(|a| a.len() == 2)
            .and_then(|a| Some((a[0].as_u64()? as usize, a[1].as_u64()? as usize)));
        let ring = edge.and_then(|(r, _)| {
            if r == 0 {
                Some(&pi.outline)
            } else {
                pi.holes.get(r - 1)
            }
        });
        match (edge, ring) {
            (Some((_, k)), Some(ring)) if k < ring.len() => {
                let (a, b) = (&ring[k], &ring[(k + 1) % ring.len()]);
                for (vi, v) in pts.iter().enumerate() {
                    let d2 = seg_dist2(v, a, b);
                    if d2 > eps2 {
                        out.push(invalid(
                            format!("{cl}, vertex {vi}"),
                            format!(
                                "squared distance {} to the named edge of {i} exceeds ε² = {}",
                                d2.to_exact_string(),
                                eps2.to_exact_string()
                            ),
                        ));
                    }
                }
            }
            _ => out.push(invalid(
                cl,
                format!("`edge` must name an edge [ring, i] of {i}"),
            )),
        }
        total = &total + &mass(&vec![(true, reg)]).0;
        rings.push(pts);
    }
    for a in 0..rings.len() {
        for b in a + 1..rings.len() {
            if !separated(&rings[a], &rings[b]) {
                out.push(invalid(
                    format!("{loc}, cells {a} and {b}"),
                    "the cells overlap".into(),
                ));
            }
        }
    }
    let want = mass(&vec![(true, pe.clone())]).0;
    if total != want {
        out.push(invalid(
            loc.into(),
            format!(
                "the cells' total area {} differs from V({e}) = {}; they do not cover it",
                total.to_exact_string(),
                want.to_exact_string()
            ),
        ));
    }
}

fn parse(v: &Value) -> Result<(Ctx, &Vec<Value>), DocumentError> {
    let bits = v["bits"]
        .as_u64()
        .filter(|b| (16..=MAX_BITS as u64).contains(b))
        .ok_or_else(|| malformed(format!("field `bits`: an integer in 16..={MAX_BITS}")))?
        as u32;
    let mut ctx = Ctx {
        bits,
        params: BTreeMap::new(),
        polys: BTreeMap::new(),
        contained: Default::default(),
    };
    let polys = v["polygons"]
        .as_object()
        .ok_or_else(|| malformed("field `polygons`: an object of named polygons"))?;
    if polys.len() > MAX_ITEMS {
        return Err(malformed("field `polygons`: too many polygons"));
    }
    for (name, p) in polys {
        let part = parse_part_json(&p.to_string(), &format!("polygons.{name}"))
            .map_err(|e| malformed(e.to_string()))?;
        ctx.polys.insert(name.clone(), part.region);
    }
    let params = v["parameters"]
        .as_array()
        .ok_or_else(|| malformed("field `parameters`: an array of [name, expression]"))?;
    for (k, p) in params.iter().enumerate() {
        let (Some(name), Some(e)) = (p.get(0).and_then(Value::as_str), p.get(1)) else {
            return Err(malformed(format!(
                "`parameters[{k}]`: expected [name, expression]"
            )));
        };
        let val = ctx
            .eval(e)
            .map_err(|x| malformed(format!("`parameters[{k}]` ({name}): {x}")))?;
        ctx.params.insert(name.to_string(), val);
    }
    let facts = v["facts"]
        .as_array()
        .filter(|f| !f.is_empty() && f.len() <= MAX_ITEMS)
        .ok_or_else(|| malformed("field `facts`: a non-empty array of facts"))?;
    Ok((ctx, facts))
}

/// Check a `locus-facts-2d` certificate (see the [module docs](self)).
pub fn check_locus_facts(v: &Value) -> Result<DocumentReport, DocumentError> {
    if v["version"] != 1 {
        return Err(malformed(format!(
            "field `version`: expected 1, found {}",
            v["version"]
        )));
    }
    let (mut ctx, facts) = parse(v)?;
    let mut out = Vec::new();
    if v["fact_count"].as_u64() != Some(facts.len() as u64) {
        out.push(invalid(
            "fact_count".into(),
            format!(
                "the certificate states {} facts but holds {}; a fact was dropped or added",
                v["fact_count"],
                facts.len()
            ),
        ));
    }
    let mut kinds: BTreeMap<String, usize> = BTreeMap::new();
    for (k, f) in facts.iter().enumerate() {
        let kind = f["fact"].as_str().unwrap_or("");
        let loc = format!("fact {k} ({kind})");
        *kinds.entry(kind.to_string()).or_default() += 1;
        match kind {
            "compare" => check_compare(&ctx, f, &loc, &mut out),
            "polygon-is" => check_polygon_is(&ctx, f, &loc, &mut out),
            "contains" => check_contains(&mut ctx, f, &loc, &mut out),
            "offset-cover" => check_cover(&ctx, f, &loc, &mut out),
            _ => out.push(invalid(
                loc,
                format!(
                    "unknown fact kind `{kind}`; known: compare, polygon-is, contains, offset-cover"
                ),
            )),
        }
    }
    let claim = v["claim"].as_str().unwrap_or("?");
    let instance = v["instance"].as_str().unwrap_or("?");
    let summary = vec![format!(
        "{claim} on {instance}: {} facts re-verified exactly ({} polygons)",
        facts.len(),
        ctx.polys.len()
    )];
    Ok(DocumentReport::new(
        KIND,
        out,
        summary,
        json!({"claim": claim, "instance": instance, "facts": kinds}),
    ))
}

/// Fill in `values` of every `compare` fact and `fact_count` with what this
/// checker recomputes (the producer's convenience: it states the facts and
/// the instance, the checker evaluates them; the producer compares its own
/// values with these and [`check_locus_facts`] decides every fact).
pub fn fill_locus_facts(v: &mut Value) -> Result<(), DocumentError> {
    let (mut ctx, facts) = parse(v)?;
    let mut filled = Vec::with_capacity(facts.len());
    for (k, f) in facts.iter().enumerate() {
        let mut f = f.clone();
        match f["fact"].as_str() {
            Some("contains") => {
                let mut out = Vec::new();
                check_contains(&mut ctx, &f, &format!("fact {k}"), &mut out);
            }
            Some("compare") => {
                let l = ctx
                    .eval(&f["left"])
                    .map_err(|e| malformed(format!("fact {k}, left: {e}")))?;
                let r = ctx
                    .eval(&f["right"])
                    .map_err(|e| malformed(format!("fact {k}, right: {e}")))?;
                f["values"] = json!([val_json(&l), val_json(&r)]);
            }
            _ => {}
        }
        filled.push(f);
    }
    v["fact_count"] = json!(filled.len());
    v["facts"] = Value::Array(filled);
    Ok(())
}

fn val_json(v: &Val) -> Value {
    match v {
        Val::Exact(r) => json!(r.to_exact_string()),
        Val::Enc(i) => json!([i.lo.to_exact_string(), i.hi.to_exact_string()]),
    }
}
