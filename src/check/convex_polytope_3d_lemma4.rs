//! The `convex-polytope-3d` checker's Lemma 4 sections (paper §4.3, `d = 3`):
//! the exact maximal chord ratio through the centroid (`chord`) and the
//! farthest point from the centroid against the diameter (`distance`); see
//! [`super::convex_polytope_3d`] for what is verified and why it suffices.

use serde_json::{Value, json};

use crate::exact::{RInterval, Rational, Sign, enclosure};
use crate::io::number::exact_json;

use super::convex_polytope_3d::{
    Body, GUARD_BITS, Section, array, enclosure_violations, index, interval, malformed, num, point,
    violation,
};
use super::document::DocumentError;
use super::point3::{P3, cross, dot, is_zero, neg, sub, text as pt};

/// Lemma 4 proof: the chord ratio bound `d/(d + 1)` for `d = 3`.
fn chord_bound() -> Rational {
    Rational::from_frac(3, 4).unwrap_or(Rational::ONE)
}

/// Lemma 4: `(d/(d + 1))²` for `d = 3`.
fn distance_bound2() -> Rational {
    Rational::from_frac(9, 16).unwrap_or(Rational::ONE)
}

/// `ρ(d)` with `p + ρ d` on the boundary (`p` interior, `d ≠ 0`).
fn ray_exit(body: &Body, p: &P3, d: &P3) -> Option<Rational> {
    let mut best: Option<Rational> = None;
    for f in &body.faces {
        let nd = dot(&f.normal, d);
        if nd.sign() != Sign::Positive {
            continue;
        }
        let t = (&f.offset - &dot(&f.normal, p)) / &nd;
        if best.as_ref().is_none_or(|b| &t < b) {
            best = Some(t);
        }
    }
    best
}

fn ratio_at(body: &Body, c: &P3, d: &P3) -> Option<(Rational, Rational, Rational)> {
    let a = ray_exit(body, c, d)?;
    let b = ray_exit(body, c, &neg(d))?;
    let r = &a / &(&a + &b);
    Some((r, a, b))
}

/// The exact maximal chord ratio through `c` and a direction attaining it.
fn max_chord_ratio(body: &Body, c: &P3) -> (Rational, P3) {
    let vx = &body.vertices;
    let mut cands: Vec<P3> = vx.iter().map(|v| sub(v, c)).collect();
    let planes: Vec<P3> = body
        .edges
        .iter()
        .map(|&(a, b, _, _)| cross(&sub(&vx[a], c), &sub(&vx[b], c)))
        .collect();
    for (i, n1) in planes.iter().enumerate() {
        for n2 in &planes[i + 1..] {
            let d = cross(n1, n2);
            if !is_zero(&d) {
                cands.push(d);
            }
        }
    }
    let mut best = (
        Rational::ZERO,
        [Rational::ONE, Rational::ZERO, Rational::ZERO],
    );
    for d in cands {
        for dd in [neg(&d), d] {
            if let Some((r, _, _)) = ratio_at(body, c, &dd)
                && r > best.0
            {
                best = (r, dd);
            }
        }
    }
    best
}

pub(super) fn check_chord(s: &Value, at: Section<'_>) -> Result<Value, DocumentError> {
    let (body, c, bits, out, summary) = at.about_centroid();
    let stated_max = num(&s["max_ratio"], "chord.max_ratio")?;
    let d = point(&s["direction"], "chord.direction")?;
    let rho_p = num(&s["rho_plus"], "chord.rho_plus")?;
    let rho_m = num(&s["rho_minus"], "chord.rho_minus")?;
    let length = interval(&s["length"], "chord.length")?;
    let attains = s["attains_bound"]
        .as_bool()
        .ok_or_else(|| malformed("field `chord.attains_bound`: expected true or false"))?;
    if is_zero(&d) {
        out.push(violation("chord.direction", "the zero vector"));
        return Ok(Value::Null);
    }
    let Some((r, a, b)) = ratio_at(body, c, &d) else {
        out.push(violation(
            "chord.direction",
            "the ray from the centroid does not leave the polytope (centroid not interior)",
        ));
        return Ok(Value::Null);
    };
    if a != rho_p {
        out.push(violation(
            "chord.rho_plus",
            format!(
                "ρ(d) = {}, not {}",
                a.to_exact_string(),
                rho_p.to_exact_string()
            ),
        ));
    }
    if b != rho_m {
        out.push(violation(
            "chord.rho_minus",
            format!(
                "ρ(−d) = {}, not {}",
                b.to_exact_string(),
                rho_m.to_exact_string()
            ),
        ));
    }
    if r != stated_max {
        out.push(violation(
            "chord.max_ratio",
            format!(
                "the chord along the stated direction has ratio {}, not {}",
                r.to_exact_string(),
                stated_max.to_exact_string()
            ),
        ));
    }
    let (best, dir) = max_chord_ratio(body, c);
    if best > r {
        out.push(violation(
            "chord.max_ratio",
            format!(
                "not the maximum: the direction {} has chord ratio {} > {}",
                pt(&dir),
                best.to_exact_string(),
                r.to_exact_string()
            ),
        ));
    }
    let bound = chord_bound();
    if best > bound {
        out.push(violation(
            "chord.max_ratio",
            format!(
                "Lemma 4 (proof) fails: the centroid divides the chord along {} in ratio {} > 3/4",
                pt(&dir),
                best.to_exact_string()
            ),
        ));
    }
    if attains != (best == bound) {
        out.push(violation(
            "chord.attains_bound",
            format!(
                "stated {attains}, but the maximal ratio {} {} 3/4",
                best.to_exact_string(),
                if best == bound { "=" } else { "≠" }
            ),
        ));
    }
    let own_len = enclosure::sqrt(&dot(&d, &d), bits + GUARD_BITS)
        .map(|n| n.scale(&(&a + &b)))
        .unwrap_or_else(|| RInterval::point(Rational::ZERO));
    out.extend(enclosure_violations(
        "chord.length",
        &length,
        &own_len,
        bits,
    ));
    summary.push(format!(
        "maximal chord ratio through the centroid {} ({}) ≤ 3/4{}",
        best.to_exact_string(),
        best.to_f64(),
        if best == bound { ", attained" } else { "" }
    ));
    Ok(
        json!({"max_ratio": exact_json(&best), "direction": [exact_json(&dir[0]), exact_json(&dir[1]), exact_json(&dir[2])]}),
    )
}

pub(super) fn check_distance(s: &Value, at: Section<'_>) -> Result<Value, DocumentError> {
    let (body, c, bits, out, summary) = at.about_centroid();
    let d2 = num(&s["diameter2"], "distance.diameter2")?;
    let pair = array(&s["diameter_pair"], "distance.diameter_pair")?;
    let (i, j) = match pair.as_slice() {
        [i, j] => (
            index(i, "distance.diameter_pair[0]")?,
            index(j, "distance.diameter_pair[1]")?,
        ),
        _ => return Err(malformed("field `distance.diameter_pair`: expected [i, j]")),
    };
    let k = index(&s["farthest_vertex"], "distance.farthest_vertex")?;
    let far2 = num(&s["max_dist2"], "distance.max_dist2")?;
    let ratio2 = num(&s["ratio2"], "distance.ratio2")?;
    let ratio = interval(&s["ratio"], "distance.ratio")?;
    let vx = &body.vertices;
    let n = vx.len();
    for (loc, x) in [
        ("distance.diameter_pair[0]", i),
        ("distance.diameter_pair[1]", j),
        ("distance.farthest_vertex", k),
    ] {
        if x >= n {
            out.push(violation(loc, format!("vertex index {x} out of range")));
            return Ok(Value::Null);
        }
    }
    let dist2 = |a: &P3, b: &P3| {
        let e = sub(a, b);
        dot(&e, &e)
    };
    let pij = dist2(&vx[i], &vx[j]);
    if pij != d2 {
        out.push(violation(
            "distance.diameter_pair",
            format!(
                "|v_{i} − v_{j}|² = {}, not the stated δ² = {}",
                pij.to_exact_string(),
                d2.to_exact_string()
            ),
        ));
    }
    let mut delta2 = Rational::ZERO;
    for (a, p) in vx.iter().enumerate() {
        for q in &vx[a + 1..] {
            delta2 = Rational::max(&delta2, &dist2(p, q));
        }
    }
    if delta2 != d2 {
        out.push(violation(
            "distance.diameter2",
            format!(
                "the diameter² is {}, not {}",
                delta2.to_exact_string(),
                d2.to_exact_string()
            ),
        ));
    }
    let pk = dist2(&vx[k], c);
    if pk != far2 {
        out.push(violation(
            "distance.farthest_vertex",
            format!(
                "|v_{k} − c|² = {}, not the stated {}",
                pk.to_exact_string(),
                far2.to_exact_string()
            ),
        ));
    }
    let own_far2 = vx
        .iter()
        .map(|v| dist2(v, c))
        .max()
        .unwrap_or(Rational::ZERO);
    if own_far2 != far2 {
        out.push(violation(
            "distance.max_dist2",
            format!(
                "max |v − c|² is {}, not {}",
                own_far2.to_exact_string(),
                far2.to_exact_string()
            ),
        ));
    }
    let Some(inv) = delta2.recip() else {
        out.push(violation("distance.diameter2", "zero diameter"));
        return Ok(Value::Null);
    };
    let own_ratio2 = &own_far2 * &inv;
    if own_ratio2 != ratio2 {
        out.push(violation(
            "distance.ratio2",
            format!(
                "max |v − c|²/δ² = {}, not {}",
                own_ratio2.to_exact_string(),
                ratio2.to_exact_string()
            ),
        ));
    }
    if own_ratio2 > distance_bound2() {
        out.push(violation(
            "distance.ratio2",
            format!(
                "Lemma 4 fails: a vertex is at distance² {} > (3δ/4)² from the centroid",
                own_far2.to_exact_string()
            ),
        ));
    }
    let own = enclosure::sqrt(&own_ratio2, bits + GUARD_BITS)
        .unwrap_or_else(|| RInterval::point(Rational::ZERO));
    out.extend(enclosure_violations("distance.ratio", &ratio, &own, bits));
    summary.push(format!(
        "farthest point from the centroid at |v − c|/δ = √({}) ≈ {:.6} ≤ 3/4",
        own_ratio2.to_exact_string(),
        own.mid().to_f64()
    ));
    Ok(
        json!({"diameter2": exact_json(&delta2), "max_dist2": exact_json(&own_far2), "ratio2": exact_json(&own_ratio2)}),
    )
}
