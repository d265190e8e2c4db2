//! Trusted checker of `convex-polytope-3d` certificates: facts about one
//! exact convex polytope `P ⊂ ℝ³` that Panahi & van der Stappen §4.3 state
//! for every convex body — Lemma 3 (the Steiner formula, `d = 3`), the chord
//! ratio of the proof of Lemma 4 (`≤ 3/4` through the centroid) and Lemma 4
//! itself (no point farther than `3δ/4` from the centroid). Written with the
//! checker's own code: it imports only `exact` and `io`, never `geom3` or
//! `locus3d` (the producer is `locus3d::convex_body_certificate`).
//!
//! # Document
//!
//! `claim` (one of [`CLAIM_SECTIONS`]; it names the section that must be
//! present), `bits` (precision of the stated enclosures, `32 ≤ bits ≤ 512`),
//! `polytope` = `{name, vertices: [[x, y, z]…], faces: [{vertices: [i…],
//! normal: [a, b, c], offset}…], volume, centroid: [x, y, z]}` and the
//! sections `steiner`, `chord`, `distance` (any of them may be present; each
//! present one is checked in full). Every number is exact; an enclosure is
//! `[lo, hi]`.
//!
//! # What is verified, and why it suffices
//!
//! * **The polytope** (local, no hull search): each face is a strictly convex
//!   polygon on its plane `⟨n, p⟩ = h`, counter-clockwise seen from outside
//!   (for every edge `a b` of the face and every other face vertex `s`,
//!   `⟨n, (b − a) × (s − a)⟩ > 0`); every vertex of `P` satisfies `⟨n, p⟩ ≤ h`
//!   (each face plane supports `conv V`); every directed edge occurs once and
//!   its reverse once (a closed oriented surface); two faces sharing an edge
//!   are not coplanar; every vertex lies on a face; the faces are connected
//!   and `V − E + F = 2`. Then the faces are on `∂ conv V`, and a connected
//!   closed surface with Euler characteristic 2 mapped face-by-face into the
//!   sphere `∂ conv V` is all of it, once: the faces are exactly the boundary
//!   of `P = conv V`.
//! * **Volume and centroid**: signed tetrahedra over the face fans from
//!   vertex 0, `6V = Σ det(a − o, b − o, c − o)`, exact; equal to the stated.
//! * **Steiner (Lemma 3)**: `S = Σ_F |N_F|/2`, `M = ½ Σ_e ℓ_e θ_e` (`θ_e` the
//!   angle between the outward normals), `w = M/(2π)`, and per stated `ε > 0`
//!   the formula `V + Sε + Mε² + (4π/3)ε³` and the independent decomposition
//!   of `P ⊕ B(ε)` (face prisms, edge wedges `ℓ_e(π − α_e)ε²/2` with the
//!   interior dihedral angle `α_e` from in-face perpendiculars, vertex sectors
//!   `Ω_v ε³/3` with `Ω_v = 2π − Σ β` by Girard) are recomputed as certified
//!   enclosures at `bits + 24` bits (at least [`MIN_STEINER_EPS`] distinct
//!   `ε`: both sides are cubics in `ε` with the same constant term); every stated enclosure must contain the
//!   recomputed one and be at most `2^(16 − bits)·(1 + |value|)` wide. The
//!   claim holds: the two recomputed enclosures overlap, and exactly, the
//!   vertex terms sum to `4π` because `Σ_v Σ β = π Σ_F (k_F − 2) = 2π(E − F)`
//!   and `V − E + F = 2` (checked above); `π − α_e = θ_e` edge by edge.
//! * **Chord (Lemma 4 proof)**: the stated direction `d`'s exits `ρ(±d)` from
//!   the recomputed centroid `c` (`c + ρ d ∈ ∂P`) and their ratio
//!   `ρ(d)/(ρ(d) + ρ(−d))` equal the stated ones; the stated ratio is the
//!   maximum over every candidate extreme ray (`±(v − c)` and `±N₁ × N₂` for
//!   the planes through `c` and two edges; the ratio is quasi-linear on each
//!   cell of fixed exit faces, so its maximum is on such a ray), `O(E²F)`;
//!   the claim: maximum `≤ 3/4`, and `attains_bound` says whether `= 3/4`;
//!   the chord length `(ρ(d) + ρ(−d))·|d|` is a stated enclosure.
//! * **Distance (Lemma 4)**: `δ² = max |v_i − v_j|²` (the stated pair attains
//!   it), the farthest point from `c` is a vertex (`|· − c|²` is convex) and
//!   the stated one attains `max |v − c|²`; `ratio2 = max/δ²` exactly, the
//!   claim `ratio2 ≤ 9/16`, and `|v − c|/δ = √ratio2` as a stated enclosure.
//!
//! Every violation is reported with its location (`polytope.faces[3]`,
//! `steiner.cases[1].formula`, `chord.max_ratio`…). No decision reads an f64.

use std::collections::{HashMap, VecDeque};

use serde_json::{Value, json};

use crate::exact::{RInterval, Rational, Sign, enclosure};
use crate::io::number::exact_json;

use super::convex_polytope_3d_lemma4::{check_chord, check_distance};
use super::convex_polytope_3d_steiner::{SteinerRecomputed, recompute_steiner};
use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::point3::{self, Reader};
// The sections (`convex_polytope_3d_lemma4`, `_steiner`) take the vector
// maths from here.
use super::point3::{P3, cross, dot, is_zero, sub, text as pt};

/// The certificate kind this module checks.
pub const KIND: &str = "convex-polytope-3d";

/// The claims a certificate of this kind may carry, with the section each
/// requires.
pub const CLAIM_SECTIONS: &[(&str, &str)] = &[
    ("locus.lemma3.steiner-3d", "steiner"),
    ("locus.lemma4.chord-ratio-3d", "chord"),
    ("locus.lemma4.centroid-distance-3d", "distance"),
];

/// Largest number of vertices (the chord check is `O(E²F)`).
pub const MAX_VERTICES_CONVEX_3D: usize = 128;

/// Largest number of `ε` cases of the Steiner section.
pub const MAX_STEINER_CASES: usize = 64;

/// Fewest distinct `ε` of the Steiner section.
pub const MIN_STEINER_EPS: usize = 3;

/// Smallest and largest stated precision.
pub const BITS_RANGE: (u64, u64) = (32, 512);

/// Guard bits of the checker's own enclosures above the stated `bits`.
pub const GUARD_BITS: u32 = 24;

/// Reads this kind's exact numbers and points.
const READ: Reader = Reader::new(KIND);

/// One face as stated.
pub(super) struct StatedFace {
    pub(super) cycle: Vec<usize>,
    pub(super) normal: P3,
    pub(super) offset: Rational,
}

/// The polytope as stated (validated by [`structure_violations`]).
pub(super) struct Body {
    pub(super) vertices: Vec<P3>,
    pub(super) faces: Vec<StatedFace>,
    /// Undirected edges `(a, b, f, g)`: `a → b` in face `f`, `b → a` in `g`.
    pub(super) edges: Vec<(usize, usize, usize, usize)>,
}

pub(super) fn malformed(reason: impl Into<String>) -> DocumentError {
    READ.malformed(reason)
}

pub(super) fn num(v: &Value, path: &str) -> Result<Rational, DocumentError> {
    READ.num(v, path)
}

pub(super) fn point(v: &Value, path: &str) -> Result<P3, DocumentError> {
    READ.point(v, path)
}

pub(super) fn interval(v: &Value, path: &str) -> Result<RInterval, DocumentError> {
    match v.as_array().map(Vec::as_slice) {
        Some([lo, hi]) => {
            let (lo, hi) = (
                num(lo, &format!("{path}[0]"))?,
                num(hi, &format!("{path}[1]"))?,
            );
            RInterval::new(lo, hi)
                .ok_or_else(|| malformed(format!("field `{path}`: expected lo ≤ hi")))
        }
        _ => Err(malformed(format!(
            "field `{path}`: expected an enclosure [lo, hi]"
        ))),
    }
}

pub(super) fn index(v: &Value, path: &str) -> Result<usize, DocumentError> {
    v.as_u64()
        .and_then(|i| usize::try_from(i).ok())
        .ok_or_else(|| malformed(format!("field `{path}`: expected a vertex index")))
}

pub(super) fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, DocumentError> {
    v.as_array()
        .ok_or_else(|| malformed(format!("field `{path}`: expected an array")))
}

pub(super) fn violation(
    location: impl Into<String>,
    reason: impl Into<String>,
) -> DocumentViolation {
    DocumentViolation {
        location: location.into(),
        severity: Severity::Invalid,
        reason: reason.into(),
    }
}

fn not_robust(location: impl Into<String>, reason: impl Into<String>) -> DocumentViolation {
    DocumentViolation {
        location: location.into(),
        severity: Severity::NotRobust,
        reason: reason.into(),
    }
}

fn parse_body(v: &Value) -> Result<Body, DocumentError> {
    let vs = array(&v["vertices"], "polytope.vertices")?;
    if vs.len() > MAX_VERTICES_CONVEX_3D {
        return Err(malformed(format!(
            "field `polytope.vertices`: {} vertices exceed the limit {MAX_VERTICES_CONVEX_3D}",
            vs.len()
        )));
    }
    let vertices = vs
        .iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("polytope.vertices[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    let fs = array(&v["faces"], "polytope.faces")?;
    if fs.len() > 2 * MAX_VERTICES_CONVEX_3D {
        return Err(malformed("field `polytope.faces`: too many faces"));
    }
    let mut faces = Vec::with_capacity(fs.len());
    for (i, f) in fs.iter().enumerate() {
        let p = format!("polytope.faces[{i}]");
        let cyc = array(&f["vertices"], &format!("{p}.vertices"))?;
        faces.push(StatedFace {
            cycle: cyc
                .iter()
                .enumerate()
                .map(|(k, x)| index(x, &format!("{p}.vertices[{k}]")))
                .collect::<Result<_, _>>()?,
            normal: point(&f["normal"], &format!("{p}.normal"))?,
            offset: num(&f["offset"], &format!("{p}.offset"))?,
        });
    }
    Ok(Body {
        vertices,
        faces,
        edges: Vec::new(),
    })
}

/// Every violation of "the stated faces are exactly the boundary of the
/// convex polytope `conv V`" (see the [module docs](self)); fills
/// `body.edges` when the surface is closed.
fn structure_violations(body: &mut Body) -> Vec<DocumentViolation> {
    let mut out = Vec::new();
    let nv = body.vertices.len();
    if nv < 4 {
        out.push(violation(
            "polytope.vertices",
            format!("{nv} vertices: a polytope with volume has at least 4"),
        ));
        return out;
    }
    let vx = &body.vertices;
    let mut on_face = vec![false; nv];
    let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
    for (fi, f) in body.faces.iter().enumerate() {
        let loc = format!("polytope.faces[{fi}]");
        let k = f.cycle.len();
        if k < 3 {
            out.push(violation(
                &loc,
                format!("{k} vertices: a face has at least 3"),
            ));
            continue;
        }
        if let Some(&bad) = f.cycle.iter().find(|&&i| i >= nv) {
            out.push(violation(
                format!("{loc}.vertices"),
                format!("vertex index {bad} out of range (the polytope has {nv} vertices)"),
            ));
            continue;
        }
        let mut seen = f.cycle.clone();
        seen.sort_unstable();
        if seen.windows(2).any(|w| w[0] == w[1]) {
            out.push(violation(
                format!("{loc}.vertices"),
                "a vertex repeats in the face's cycle",
            ));
            continue;
        }
        if is_zero(&f.normal) {
            out.push(violation(format!("{loc}.normal"), "the zero vector"));
            continue;
        }
        for &i in &f.cycle {
            on_face[i] = true;
            if dot(&f.normal, &vx[i]) != f.offset {
                out.push(violation(
                    format!("{loc}.offset"),
                    format!(
                        "vertex {i} {} is not on the plane ⟨n, p⟩ = {} (⟨n, v⟩ = {})",
                        pt(&vx[i]),
                        f.offset.to_exact_string(),
                        dot(&f.normal, &vx[i]).to_exact_string()
                    ),
                ));
                break;
            }
        }
        'convex: for t in 0..k {
            let (a, b) = (f.cycle[t], f.cycle[(t + 1) % k]);
            let e = sub(&vx[b], &vx[a]);
            for s in 0..k {
                if s == t || s == (t + 1) % k {
                    continue;
                }
                let o = dot(&f.normal, &cross(&e, &sub(&vx[f.cycle[s]], &vx[a])));
                if o.sign() != Sign::Positive {
                    out.push(violation(
                        format!("{loc}.vertices"),
                        format!(
                            "not a strictly convex counter-clockwise polygon seen from outside: vertex {} is not strictly left of the edge {a} → {b}",
                            f.cycle[s]
                        ),
                    ));
                    break 'convex;
                }
            }
        }
        if let Some(w) = (0..nv).find(|&w| dot(&f.normal, &vx[w]) > f.offset) {
            out.push(violation(
                &loc,
                format!(
                    "vertex {w} {} lies outside the face's plane: it does not support the polytope",
                    pt(&vx[w])
                ),
            ));
        }
        for t in 0..k {
            let e = (f.cycle[t], f.cycle[(t + 1) % k]);
            if directed.insert(e, fi).is_some() {
                out.push(violation(
                    format!("{loc}.vertices"),
                    format!("the directed edge {} → {} occurs in two faces", e.0, e.1),
                ));
            }
        }
    }
    if let Some(i) = on_face.iter().position(|x| !x) {
        out.push(violation(
            format!("polytope.vertices[{i}]"),
            "the vertex lies on no face: list only the polytope's extreme points",
        ));
    }
    let mut edges = Vec::new();
    for (&(a, b), &f) in &directed {
        match directed.get(&(b, a)) {
            None => out.push(violation(
                format!("polytope.faces[{f}].vertices"),
                format!(
                    "the edge {a} → {b} has no reverse edge {b} → {a}: the surface is not closed"
                ),
            )),
            Some(&g) if a < b => {
                if is_zero(&cross(&body.faces[f].normal, &body.faces[g].normal)) {
                    out.push(violation(
                        format!("polytope.faces[{f}]"),
                        format!(
                            "faces {f} and {g} share the edge {a}–{b} and are coplanar: merge them"
                        ),
                    ));
                }
                edges.push((a, b, f, g));
            }
            Some(_) => {}
        }
    }
    edges.sort_unstable();
    if !out.is_empty() {
        return out;
    }
    // Connected, and Euler characteristic 2.
    let nf = body.faces.len();
    let mut adj = vec![Vec::new(); nf];
    for &(_, _, f, g) in &edges {
        adj[f].push(g);
        adj[g].push(f);
    }
    let mut seen = vec![false; nf];
    let mut queue = VecDeque::from([0usize]);
    seen[0] = true;
    while let Some(f) = queue.pop_front() {
        for &g in &adj[f] {
            if !seen[g] {
                seen[g] = true;
                queue.push_back(g);
            }
        }
    }
    if let Some(f) = seen.iter().position(|x| !x) {
        out.push(violation(
            format!("polytope.faces[{f}]"),
            "the face is not connected to face 0 across edges",
        ));
    }
    let chi = nv as i64 - edges.len() as i64 + nf as i64;
    if chi != 2 {
        out.push(violation(
            "polytope.faces",
            format!(
                "V − E + F = {nv} − {} + {nf} = {chi} ≠ 2: not the boundary of a convex polytope",
                edges.len()
            ),
        ));
    }
    body.edges = edges;
    out
}

/// `(6V, 24 ∫ p)` by signed tetrahedra from vertex 0 (exact).
fn mass(body: &Body) -> (Rational, P3) {
    let o = &body.vertices[0];
    let mut v6 = Rational::ZERO;
    let mut m = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for f in &body.faces {
        let a = sub(&body.vertices[f.cycle[0]], o);
        for w in f.cycle[1..].windows(2) {
            let (b, c) = (sub(&body.vertices[w[0]], o), sub(&body.vertices[w[1]], o));
            let det = dot(&a, &cross(&b, &c));
            for k in 0..3 {
                m[k] += &(&(&(&a[k] + &b[k]) + &c[k]) * &det);
            }
            v6 += &det;
        }
    }
    (v6, m)
}

/// Violations of "`stated` is a true, tight enclosure": it must contain the
/// checker's own enclosure `own` and be at most `2^(16 − bits)·(1 + |·|)`
/// wide.
pub(super) fn enclosure_violations(
    loc: &str,
    stated: &RInterval,
    own: &RInterval,
    bits: u32,
) -> Vec<DocumentViolation> {
    let mut out = Vec::new();
    let show = |r: &RInterval| format!("[{}, {}]", r.lo.to_exact_string(), r.hi.to_exact_string());
    if !stated.contains_interval(own) {
        if stated.intersect(own).is_none() {
            out.push(violation(
                loc,
                format!(
                    "the stated enclosure {} excludes the recomputed {}",
                    show(stated),
                    show(own)
                ),
            ));
        } else {
            out.push(not_robust(
                loc,
                format!(
                    "the stated enclosure {} does not contain the recomputed {} (at {} bits)",
                    show(stated),
                    show(own),
                    bits + GUARD_BITS
                ),
            ));
        }
    }
    let tol = Rational::pow2(16 - bits as i32) * (Rational::ONE + stated.mag());
    if stated.width() > tol {
        out.push(violation(
            loc,
            format!(
                "the stated enclosure {} is wider than 2^(16 − bits)·(1 + |·|) = {:.3e}",
                show(stated),
                tol.to_f64()
            ),
        ));
    }
    out
}

/// The parsed certificate: precision, body, stated mass.
struct Parsed {
    claim: String,
    bits: u32,
    name: String,
    body: Body,
    volume: Rational,
    centroid: P3,
}

fn parse(v: &Value) -> Result<Parsed, DocumentError> {
    let claim = v["claim"]
        .as_str()
        .ok_or_else(|| malformed("field `claim`: expected a claim id"))?
        .to_string();
    if !CLAIM_SECTIONS.iter().any(|(c, _)| *c == claim) {
        return Err(malformed(format!(
            "field `claim`: {claim} is not one of {}",
            CLAIM_SECTIONS
                .iter()
                .map(|(c, _)| *c)
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let bits = v["bits"]
        .as_u64()
        .filter(|b| (BITS_RANGE.0..=BITS_RANGE.1).contains(b))
        .ok_or_else(|| {
            malformed(format!(
                "field `bits`: expected an integer in [{}, {}]",
                BITS_RANGE.0, BITS_RANGE.1
            ))
        })? as u32;
    let p = &v["polytope"];
    Ok(Parsed {
        claim,
        bits,
        name: p["name"].as_str().unwrap_or("").to_string(),
        body: parse_body(p)?,
        volume: num(&p["volume"], "polytope.volume")?,
        centroid: point(&p["centroid"], "polytope.centroid")?,
    })
}

/// What the check of one section (`steiner`, `chord`, `distance`) reads —
/// the stated polytope, its recomputed volume and centroid, the stated
/// precision — and where it writes its violations and summary lines.
pub(super) struct Section<'a> {
    pub(super) body: &'a Body,
    pub(super) volume: &'a Rational,
    pub(super) centroid: &'a P3,
    pub(super) bits: u32,
    pub(super) out: &'a mut Vec<DocumentViolation>,
    pub(super) summary: &'a mut Vec<String>,
}

/// The section's reads and writes without the volume (the Lemma 4
/// sections, about the centroid): the polytope, the centroid, the stated
/// precision, the violations and the summary lines.
pub(super) type AboutCentroid<'a> = (
    &'a Body,
    &'a P3,
    u32,
    &'a mut Vec<DocumentViolation>,
    &'a mut Vec<String>,
);

impl<'a> Section<'a> {
    /// See [`AboutCentroid`].
    pub(super) fn about_centroid(self) -> AboutCentroid<'a> {
        (self.body, self.centroid, self.bits, self.out, self.summary)
    }
}

fn check_steiner(s: &Value, at: Section<'_>) -> Result<Value, DocumentError> {
    let Section {
        body,
        volume,
        bits,
        out,
        summary,
        ..
    } = at;
    let surface = interval(&s["surface"], "steiner.surface")?;
    let mc = interval(&s["mean_curvature"], "steiner.mean_curvature")?;
    let mw = interval(&s["mean_width"], "steiner.mean_width")?;
    let cases = array(&s["cases"], "steiner.cases")?;
    if cases.is_empty() || cases.len() > MAX_STEINER_CASES {
        return Err(malformed(format!(
            "field `steiner.cases`: expected 1 to {MAX_STEINER_CASES} cases"
        )));
    }
    let mut parsed = Vec::with_capacity(cases.len());
    for (i, c) in cases.iter().enumerate() {
        let p = format!("steiner.cases[{i}]");
        parsed.push((
            num(&c["eps"], &format!("{p}.eps"))?,
            interval(&c["formula"], &format!("{p}.formula"))?,
            interval(&c["decomposition"], &format!("{p}.decomposition"))?,
        ));
    }
    let eps: Vec<Rational> = parsed.iter().map(|(e, _, _)| e.clone()).collect();
    let mut distinct = eps.clone();
    distinct.sort();
    distinct.dedup();
    if distinct.len() < MIN_STEINER_EPS {
        out.push(violation(
            "steiner.cases",
            format!(
                "{} distinct ε: give at least {MIN_STEINER_EPS} (both sides are cubics in ε with the same constant term V; three values of ε determine the other three coefficients)",
                distinct.len()
            ),
        ));
    }
    if let Some(i) = eps.iter().position(|e| e.sign() != Sign::Positive) {
        out.push(violation(
            format!("steiner.cases[{i}].eps"),
            "ε must be positive",
        ));
        return Ok(Value::Null);
    }
    let own: SteinerRecomputed = match recompute_steiner(body, volume, &eps, bits + GUARD_BITS) {
        Ok(x) => x,
        Err(e) => {
            out.push(not_robust("steiner", e));
            return Ok(Value::Null);
        }
    };
    out.extend(enclosure_violations(
        "steiner.surface",
        &surface,
        &own.surface,
        bits,
    ));
    out.extend(enclosure_violations(
        "steiner.mean_curvature",
        &mc,
        &own.mean_curvature,
        bits,
    ));
    out.extend(enclosure_violations(
        "steiner.mean_width",
        &mw,
        &own.mean_width,
        bits,
    ));
    let four_pi = enclosure::pi(bits + GUARD_BITS).scale(&Rational::from_int(4));
    if own.total_solid_angle.intersect(&four_pi).is_none() {
        out.push(violation(
            "steiner",
            "the vertex solid angles do not sum to 4π",
        ));
    }
    for (i, ((e, f, d), (of, od))) in parsed.iter().zip(&own.cases).enumerate() {
        let p = format!("steiner.cases[{i}]");
        out.extend(enclosure_violations(&format!("{p}.formula"), f, of, bits));
        out.extend(enclosure_violations(
            &format!("{p}.decomposition"),
            d,
            od,
            bits,
        ));
        if of.intersect(od).is_none() {
            out.push(violation(
                &p,
                format!(
                    "Lemma 3 fails at ε = {}: the formula [{:.15}, {:.15}] and the decomposition [{:.15}, {:.15}] of V(P ⊕ B(ε)) are disjoint",
                    e.to_exact_string(),
                    of.lo.to_f64(),
                    of.hi.to_f64(),
                    od.lo.to_f64(),
                    od.hi.to_f64()
                ),
            ));
        }
    }
    summary.push(format!(
        "Steiner (Lemma 3): S ≈ {:.9}, M = 2πw ≈ {:.9}, w ≈ {:.9}; formula and decomposition of V(P ⊕ B(ε)) agree for ε ∈ {{{}}}; Σ Ω_v = 4π exactly (V − E + F = 2)",
        own.surface.mid().to_f64(),
        own.mean_curvature.mid().to_f64(),
        own.mean_width.mid().to_f64(),
        eps.iter()
            .map(Rational::to_exact_string)
            .collect::<Vec<_>>()
            .join(", ")
    ));
    Ok(json!({
        "surface": [exact_json(&own.surface.lo), exact_json(&own.surface.hi)],
        "mean_curvature": [exact_json(&own.mean_curvature.lo), exact_json(&own.mean_curvature.hi)],
    }))
}

/// Check a `convex-polytope-3d` certificate (see the [module docs](self)).
pub fn check_convex_polytope_3d(v: &Value) -> Result<DocumentReport, DocumentError> {
    if v["version"] != 1 {
        return Err(malformed(format!(
            "field `version`: expected 1, found {}",
            v["version"]
        )));
    }
    let mut p = parse(v)?;
    let mut out = structure_violations(&mut p.body);
    let mut summary = Vec::new();
    if !out.is_empty() {
        return Ok(DocumentReport::new(KIND, out, summary, Value::Null));
    }
    let (v6, m24) = mass(&p.body);
    if v6.sign() != Sign::Positive {
        out.push(violation(
            "polytope",
            "the faces enclose no positive volume",
        ));
        return Ok(DocumentReport::new(KIND, out, summary, Value::Null));
    }
    let volume = &v6 / &Rational::from_int(6);
    let inv = (&v6 * &Rational::from_int(4))
        .recip()
        .unwrap_or(Rational::ZERO);
    let c = {
        let o = &p.body.vertices[0];
        point3::add(o, &point3::scale(&m24, &inv))
    };
    if volume != p.volume {
        out.push(violation(
            "polytope.volume",
            format!(
                "the volume is {}, not {}",
                volume.to_exact_string(),
                p.volume.to_exact_string()
            ),
        ));
    }
    if c != p.centroid {
        out.push(violation(
            "polytope.centroid",
            format!("the centroid is {}, not {}", pt(&c), pt(&p.centroid)),
        ));
    }
    summary.push(format!(
        "polytope {}: {} vertices, {} edges, {} faces; volume {} , centroid {}",
        p.name,
        p.body.vertices.len(),
        p.body.edges.len(),
        p.body.faces.len(),
        volume.to_exact_string(),
        pt(&c)
    ));
    let required = CLAIM_SECTIONS
        .iter()
        .find(|(id, _)| *id == p.claim)
        .map(|(_, s)| *s)
        .unwrap_or("");
    let mut details = json!({
        "claim": p.claim,
        "volume": exact_json(&volume),
        "centroid": [exact_json(&c[0]), exact_json(&c[1]), exact_json(&c[2])],
    });
    for (_, section) in CLAIM_SECTIONS {
        let s = &v[*section];
        if s.is_null() {
            if *section == required {
                out.push(violation(
                    *section,
                    format!("the claim {} needs the `{section}` section", p.claim),
                ));
            }
            continue;
        }
        let at = Section {
            body: &p.body,
            volume: &volume,
            centroid: &c,
            bits: p.bits,
            out: &mut out,
            summary: &mut summary,
        };
        let d = match *section {
            "steiner" => check_steiner(s, at)?,
            "chord" => check_chord(s, at)?,
            _ => check_distance(s, at)?,
        };
        details[*section] = d;
    }
    Ok(DocumentReport::new(KIND, out, summary, details))
}
