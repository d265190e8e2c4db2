//! Trusted checker of `tolerance-claim-facts` certificates: the exact
//! instances on which the claims of Chen et al., *Shape tolerance in feeding
//! and fixturing* §3–§4 are decided (the ones whose content is not a
//! certified radius), each with the asserted exact quantities. The checker
//! **recomputes every quantity from the instance** with its own code and the
//! exact kernel, compares it with the asserted value, and reports every
//! difference with its location (`fact i`, plus the vertex or sample).
//!
//! Document: `{"format": "pushproof-certificate", "version": 1, "kind":
//! "tolerance-claim-facts", "claim": "<claim id>", "facts": [...]}`; each
//! fact has a `"fact"` tag:
//!
//! * `membership-arcs` (§3.1): nominal vertices in their centre-of-mass
//!   frame, ε, a candidate polygon (any frame; moved here into its own
//!   centre-of-mass frame). The arc `Ω'_i` of rotations putting `v'_i` into
//!   the ε-disk of `v_i` is empty iff `||v'_i| − |v_i|| > ε`, decided
//!   exactly on squares (`A + B − ε² > 0` and `(A + B − ε²)² > 4AB`). The
//!   asserted empty arcs, `union_nonempty` (the printed test's verdict) and
//!   `member: false` (implied by any empty arc) are compared.
//! * `stable-edges` (§3.2): a part; the edges with `α_r > 0` and `α_l > 0`
//!   (exact signs `w_k·d_k < 0 < w_{k+1}·d_k`) must equal the asserted list
//!   **and** the rests of the push function re-derived by
//!   [`super::rederive::push_steps`] (an independent implementation).
//! * `lemma3-instance` (§3.5, Eq. 4): nominal (COM frame), ε, stable edge
//!   `k` in Case 2 with bounding vertex `j` (both re-derived), exact points
//!   `v'_j, v'_k, v'_{k+1}` inside their closed ε-disks; the certified
//!   half-interval of the moved points must be at most the asserted
//!   `half_interval_hi`, which must be below the asserted
//!   `printed_min_lower_bound`, which must be at most the checker's own
//!   certified lower bound of Eq. 4's printed minimum.
//! * `half-interval-path` (§3.6, Fig. 10): the construction's points (its
//!   parallelism and equal-length conditions checked exactly), parameters
//!   `t` of the moving vertex `v_{i+1} + t(v''_{i+1} − v_{i+1})`, each an
//!   equilibrium vertex; the asserted order relations between consecutive
//!   half-intervals and between the ends are decided exactly on directions
//!   (`Dir::cmp_angle`), and each asserted enclosure must contain the
//!   checker's own.
//! * `fixture-immobilisation`, `fixture-segment`, `fig17-equations` (§4): see
//!   `tolerance_claim_facts_fixture`.
//!
//! Imports only `exact`, the exact part of `geom` and `io`; no search, no
//! f64 in any decision.

use std::cmp::Ordering;

use serde_json::{Value, json};

use crate::exact::enclosure::{angle_of_dir, atan, sqrt};
use crate::exact::{Dir, RInterval, Rational, Sign};
use crate::geom::{QPoint, canonical_mod, same_direction};
use crate::io::parse_part_json;

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::tolerance_claim_facts_fixture as fixture;

/// The certificate kind.
pub const KIND: &str = "tolerance-claim-facts";
/// Largest number of facts accepted.
pub const MAX_FACTS: usize = 512;
/// Largest number of vertices or samples in one fact.
pub const MAX_ITEMS: usize = 4096;
/// Precision (bits) of the checker's own enclosures of angles, √ and atan.
pub const FACT_BITS: u32 = 128;

pub(super) fn malformed(reason: impl Into<String>) -> DocumentError {
    DocumentError::Malformed {
        kind: KIND.into(),
        reason: reason.into(),
    }
}

/// The violations and summary lines of one fact.
#[derive(Default)]
pub(super) struct FactOut {
    pub violations: Vec<(String, String)>,
    pub summary: Vec<String>,
}

impl FactOut {
    pub fn bad(&mut self, location: impl Into<String>, reason: impl Into<String>) {
        self.violations.push((location.into(), reason.into()));
    }
}

/// An exact number: a string (`"-3/7"`, `"0.1"`) or a JSON integer.
pub(super) fn num(v: &Value, path: &str) -> Result<Rational, DocumentError> {
    if let Some(i) = v.as_i64() {
        return Ok(Rational::from_int(i));
    }
    let s = v
        .as_str()
        .ok_or_else(|| malformed(format!("{path}: expected an exact number string")))?;
    Rational::parse(s).map_err(|e| malformed(format!("{path}: {e}")))
}

/// An optional exact number (`null` → `None`).
pub(super) fn opt_num(v: &Value, path: &str) -> Result<Option<Rational>, DocumentError> {
    if v.is_null() {
        Ok(None)
    } else {
        num(v, path).map(Some)
    }
}

pub(super) fn point(v: &Value, path: &str) -> Result<QPoint, DocumentError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| malformed(format!("{path}: expected [x, y]")))?;
    Ok(QPoint::new(
        num(&a[0], &format!("{path}[0]"))?,
        num(&a[1], &format!("{path}[1]"))?,
    ))
}

pub(super) fn points(v: &Value, path: &str) -> Result<Vec<QPoint>, DocumentError> {
    let a = v
        .as_array()
        .ok_or_else(|| malformed(format!("{path}: expected an array of points")))?;
    if a.len() > MAX_ITEMS {
        return Err(malformed(format!("{path}: more than {MAX_ITEMS} points")));
    }
    a.iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("{path}[{i}]")))
        .collect()
}

pub(super) fn boolean(v: &Value, path: &str) -> Result<bool, DocumentError> {
    v.as_bool()
        .ok_or_else(|| malformed(format!("{path}: expected true or false")))
}

pub(super) fn index(v: &Value, path: &str) -> Result<usize, DocumentError> {
    v.as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| malformed(format!("{path}: expected a non-negative integer")))
}

pub(super) fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, DocumentError> {
    let a = v
        .as_array()
        .ok_or_else(|| malformed(format!("{path}: expected an array")))?;
    if a.len() > MAX_ITEMS {
        return Err(malformed(format!("{path}: more than {MAX_ITEMS} entries")));
    }
    Ok(a)
}

/// The fields of one fact object, each read with its path `<loc>.<key>` in
/// the error message.
#[derive(Clone, Copy)]
pub(super) struct Fields<'a> {
    /// The fact object.
    pub f: &'a Value,
    /// Its location in the certificate.
    pub loc: &'a str,
}

impl<'a> Fields<'a> {
    fn path(&self, key: &str) -> String {
        format!("{}.{key}", self.loc)
    }

    /// [`num`] of field `key`.
    pub fn num(&self, key: &str) -> Result<Rational, DocumentError> {
        num(&self.f[key], &self.path(key))
    }

    /// [`point`] of field `key`.
    pub fn point(&self, key: &str) -> Result<QPoint, DocumentError> {
        point(&self.f[key], &self.path(key))
    }

    /// [`points`] of field `key`.
    pub fn points(&self, key: &str) -> Result<Vec<QPoint>, DocumentError> {
        points(&self.f[key], &self.path(key))
    }

    /// [`boolean`] of field `key`.
    pub fn boolean(&self, key: &str) -> Result<bool, DocumentError> {
        boolean(&self.f[key], &self.path(key))
    }

    /// [`index`] of field `key`.
    pub fn index(&self, key: &str) -> Result<usize, DocumentError> {
        index(&self.f[key], &self.path(key))
    }

    /// [`array`] of field `key`.
    pub fn array(&self, key: &str) -> Result<&'a Vec<Value>, DocumentError> {
        array(&self.f[key], &self.path(key))
    }
}

pub(super) fn qs(x: &Rational) -> String {
    x.to_exact_string()
}

/// Exact centroid of a simple polygon (shoelace), `None` for zero area.
fn centroid(p: &[QPoint]) -> Option<QPoint> {
    let n = p.len();
    let (mut a2, mut cx, mut cy) = (Rational::ZERO, Rational::ZERO, Rational::ZERO);
    for i in 0..n {
        let (a, b) = (&p[i], &p[(i + 1) % n]);
        let c = a.cross(b);
        cx = &cx + &(&(&a.x + &b.x) * &c);
        cy = &cy + &(&(&a.y + &b.y) * &c);
        a2 = &a2 + &c;
    }
    if a2.is_zero() {
        return None;
    }
    let d = &a2 * &Rational::from_int(3);
    Some(QPoint::new(&cx / &d, &cy / &d))
}

fn com_frame_violation(out: &mut FactOut, loc: &str, w: &[QPoint]) {
    match centroid(w) {
        Some(c) if c.x.is_zero() && c.y.is_zero() => {}
        Some(c) => out.bad(
            format!("{loc} nominal"),
            format!(
                "the nominal polygon is not in its centre-of-mass frame: centroid ({}, {})",
                qs(&c.x),
                qs(&c.y)
            ),
        ),
        None => out.bad(
            format!("{loc} nominal"),
            "the nominal polygon has zero area",
        ),
    }
}

/// `Ω'` of a vertex at `a` for nominal `b` is empty iff `||a| − |b|| > ε`.
fn arc_empty(a: &QPoint, b: &QPoint, eps: &Rational) -> bool {
    let (aa, bb) = (a.norm2(), b.norm2());
    let s = &(&aa + &bb) - &eps.square();
    s.sign() == Sign::Positive && s.square() > &(&aa * &bb) * &Rational::from_int(4)
}

fn membership_arcs(f: &Value, loc: &str, out: &mut FactOut) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let w = fields.points("nominal")?;
    let eps = fields.num("eps")?;
    let cand = fields.points("candidate")?;
    let claimed: Vec<usize> = fields
        .array("empty_arcs")?
        .iter()
        .enumerate()
        .map(|(i, x)| index(x, &format!("{loc}.empty_arcs[{i}]")))
        .collect::<Result<_, _>>()?;
    let union = fields.boolean("union_nonempty")?;
    let member = fields.boolean("member")?;
    if eps.sign() != Sign::Positive {
        out.bad(loc, "ε must be positive");
    }
    com_frame_violation(out, loc, &w);
    if cand.len() != w.len() {
        out.bad(
            loc,
            format!(
                "the candidate has {} vertices, the nominal {}",
                cand.len(),
                w.len()
            ),
        );
        return Ok(());
    }
    let Some(c) = centroid(&cand) else {
        out.bad(format!("{loc} candidate"), "the candidate has zero area");
        return Ok(());
    };
    let own: Vec<QPoint> = cand.iter().map(|p| p - &c).collect();
    let empty: Vec<usize> = (0..w.len())
        .filter(|&i| arc_empty(&own[i], &w[i], &eps))
        .collect();
    for i in 0..w.len() {
        if empty.contains(&i) != claimed.contains(&i) {
            out.bad(
                format!("{loc} vertex {i}"),
                format!(
                    "the arc Ω'_{i} is {} (|v'|² = {}, |v|² = {}, ε = {}), the certificate says {}",
                    if empty.contains(&i) {
                        "empty"
                    } else {
                        "nonempty"
                    },
                    qs(&own[i].norm2()),
                    qs(&w[i].norm2()),
                    qs(&eps),
                    if claimed.contains(&i) {
                        "empty"
                    } else {
                        "nonempty"
                    }
                ),
            );
        }
    }
    let real_union = empty.len() < w.len();
    if union != real_union {
        out.bad(
            loc,
            format!(
                "union_nonempty is {real_union} (the printed test), the certificate says {union}"
            ),
        );
    }
    if member {
        out.bad(
            loc,
            "member: true cannot be certified by this fact (it decides non-membership by an empty arc only)",
        );
    } else if empty.is_empty() {
        out.bad(
            loc,
            "member: false but every arc is nonempty: non-membership is not shown by an empty arc",
        );
    }
    if real_union && !empty.is_empty() && !member {
        out.summary.push(format!(
            "{loc}: the printed test ∪Ω'_i ≠ ∅ accepts the candidate, but Ω'_i is empty for vertices {empty:?} (own centre-of-mass frame, ε = {}), so no rotation puts every vertex in its disk: the printed union test is wrong (∩ is needed)",
            qs(&eps)
        ));
    }
    Ok(())
}

/// Exact signs `a_k = sign(w_k·d_k)`, `b_k = sign(w_{k+1}·d_k)`.
fn edge_signs(w: &[QPoint]) -> (Vec<Sign>, Vec<Sign>) {
    let n = w.len();
    (0..n)
        .map(|k| {
            let d = &w[(k + 1) % n] - &w[k];
            (w[k].dot(&d).sign(), w[(k + 1) % n].dot(&d).sign())
        })
        .unzip()
}

fn stable_list(a: &[Sign], b: &[Sign]) -> Vec<usize> {
    (0..a.len())
        .filter(|&k| a[k] == Sign::Negative && b[k] == Sign::Positive)
        .collect()
}

fn outward_normal(a: &QPoint, b: &QPoint) -> QPoint {
    let d = b - a;
    QPoint::new(d.y.clone(), -&d.x)
}

fn stable_edges(f: &Value, loc: &str, out: &mut FactOut) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let part = parse_part_json(&f["part"].to_string(), &format!("{loc}.part"))
        .map_err(|e| malformed(format!("{loc}.part: {e}")))?;
    let claimed: Vec<usize> = fields
        .array("stable")?
        .iter()
        .enumerate()
        .map(|(i, x)| index(x, &format!("{loc}.stable[{i}]")))
        .collect::<Result<_, _>>()?;
    let w: Vec<QPoint> = part.hull.iter().map(|p| p - &part.com).collect();
    let n = w.len();
    let (a, b) = edge_signs(&w);
    let stable = stable_list(&a, &b);
    if stable != claimed {
        out.bad(
            loc,
            format!("the edges with α_r > 0 and α_l > 0 are {stable:?}, the certificate says {claimed:?}"),
        );
    }
    let steps = match super::rederive::push_steps(&part) {
        Ok(s) => s,
        Err(e) => {
            out.bad(loc, format!("the push function cannot be re-derived: {e}"));
            return Ok(());
        }
    };
    let k = steps.symmetry;
    for &e in &stable {
        let nrm = canonical_mod(&outward_normal(&w[e], &w[(e + 1) % n]), k);
        if !steps.rests.iter().any(|r| same_direction(r, &nrm)) {
            out.bad(
                format!("{loc} edge {e}"),
                "α_r > 0 and α_l > 0 but its normal is not a rest of the re-derived push function",
            );
        }
    }
    let rests = steps.rests.len() * k as usize;
    if rests != stable.len() {
        out.bad(
            loc,
            format!(
                "the re-derived push function has {rests} rests, the α condition gives {} stable edges",
                stable.len()
            ),
        );
    } else {
        out.summary.push(format!(
            "{loc}: edges with α_r > 0 and α_l > 0 = {stable:?} = the {rests} rests of the re-derived push function"
        ));
    }
    Ok(())
}

/// The certified half-interval angle from `u` to the outward normal of `a → b`.
fn half(u: &QPoint, a: &QPoint, b: &QPoint) -> Option<RInterval> {
    let d = outward_normal(a, b).dir()?.div(&u.dir()?);
    Some(angle_of_dir(&d, FACT_BITS))
}

fn half_dir(u: &QPoint, a: &QPoint, b: &QPoint) -> Option<Dir> {
    Some(outward_normal(a, b).dir()?.div(&u.dir()?))
}

/// The bounding vertex of stable edge `k`: the first `j` clockwise from `k`
/// (`k, k−1, …`) with `b_{j−1} > 0`.
fn bounding_vertex(b: &[Sign], k: usize) -> Option<usize> {
    let n = b.len();
    (0..n)
        .map(|s| (k + n - s) % n)
        .find(|&j| b[(j + n - 1) % n] == Sign::Positive)
}

fn lemma3_instance(f: &Value, loc: &str, out: &mut FactOut) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let w = fields.points("nominal")?;
    let eps = fields.num("eps")?;
    let j = fields.index("j")?;
    let k = fields.index("k")?;
    let mj = fields.point("moved_j")?;
    let mk = fields.point("moved_k")?;
    let mk1 = fields.point("moved_k1")?;
    let hi = fields.num("half_interval_hi")?;
    let lower = fields.num("printed_min_lower_bound")?;
    let n = w.len();
    if n < 3 || j >= n || k >= n {
        out.bad(
            loc,
            format!("indices j = {j}, k = {k} out of range (n = {n})"),
        );
        return Ok(());
    }
    if eps.sign() != Sign::Positive {
        out.bad(loc, "ε must be positive");
    }
    com_frame_violation(out, loc, &w);
    let (a, b) = edge_signs(&w);
    if !stable_list(&a, &b).contains(&k) {
        out.bad(
            format!("{loc} edge {k}"),
            "edge k is not a stable edge of the nominal part",
        );
    }
    match bounding_vertex(&b, k) {
        Some(jj) if jj == j && j != k => {}
        Some(jj) => out.bad(
            format!("{loc} vertex {j}"),
            format!("the bounding vertex of edge {k} is v_{jj}, the certificate says v_{j} (Case 2 needs j ≠ k)"),
        ),
        None => out.bad(loc, "no bounding vertex"),
    }
    let k1 = (k + 1) % n;
    for (name, m, i) in [
        ("moved_j", &mj, j),
        ("moved_k", &mk, k),
        ("moved_k1", &mk1, k1),
    ] {
        if (m - &w[i]).norm2() > eps.square() {
            out.bad(
                format!("{loc} vertex {i}"),
                format!("{name} is outside the closed ε-disk of v_{i}"),
            );
        }
    }
    let Some(h) = half(&mj, &mk, &mk1) else {
        out.bad(loc, "degenerate moved points (zero vector)");
        return Ok(());
    };
    if h.hi > hi {
        out.bad(
            loc,
            format!(
                "the half-interval of the moved points is up to {} (certified), above the asserted half_interval_hi {}",
                qs(&h.hi),
                qs(&hi)
            ),
        );
    }
    // Eq. 4's printed minimum |l(e_k)| − atan(ε/|cv_j|) − atan(2ε/|e_k|), bounded below.
    let own_lower = (|| {
        let l = half(&w[j], &w[k], &w[k1])?;
        let cv = sqrt(&w[j].norm2(), FACT_BITS)?;
        let e = sqrt(&(&w[k1] - &w[k]).norm2(), FACT_BITS)?;
        if cv.lo.sign() != Sign::Positive || e.lo.sign() != Sign::Positive {
            return None;
        }
        let t1 = atan(&(&eps / &cv.lo), FACT_BITS);
        let t2 = atan(&(&(&eps * &Rational::from_int(2)) / &e.lo), FACT_BITS);
        Some(&l.lo - &(&t1.hi + &t2.hi))
    })();
    match own_lower {
        Some(ol) if lower > ol => out.bad(
            loc,
            format!(
                "the asserted printed_min_lower_bound {} exceeds the checker's certified lower bound {} of Eq. 4's printed minimum",
                qs(&lower),
                qs(&ol)
            ),
        ),
        Some(_) => {}
        None => out.bad(loc, "Eq. 4's printed minimum could not be enclosed"),
    }
    if hi >= lower {
        out.bad(
            loc,
            format!(
                "half_interval_hi {} is not below printed_min_lower_bound {}: no contradiction",
                qs(&hi),
                qs(&lower)
            ),
        );
    }
    out.summary.push(format!(
        "{loc}: exact member points in the ε-disks (ε = {}) give |l(e'_{k})| ≤ {} < {} ≤ Eq. 4's printed minimum (Case 2, v_j = v_{j}): Lemma 3's minimum is not a lower bound",
        qs(&eps),
        qs(&hi),
        qs(&lower)
    ));
    Ok(())
}

fn relation(o: Ordering) -> &'static str {
    match o {
        Ordering::Less => "<",
        Ordering::Equal => "=",
        Ordering::Greater => ">",
    }
}

fn half_interval_path(f: &Value, loc: &str, out: &mut FactOut) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let c = fields.point("c")?;
    let vi = fields.point("v_i")?;
    let v1 = fields.point("v_i1")?;
    let vpp = fields.point("v_i1_pp")?;
    let v2 = fields.point("v_i2")?;
    let samples = fields.array("samples")?;
    let rels = fields.array("relations")?;
    let ends = f["ends"].as_str().unwrap_or("");
    // The construction, exactly.
    let checks = [
        (
            (&v2 - &c).cross(&(&v1 - &vi)).is_zero(),
            "c v_(i+2) is not parallel to v_i v_(i+1)",
        ),
        (
            (&v1 - &vi).cross(&(&vpp - &vi)).is_zero(),
            "v''_(i+1) is not on the line v_i v_(i+1)",
        ),
        (
            (&vpp - &c).norm2() == (&v2 - &v1).norm2(),
            "|c v''_(i+1)| ≠ |v_(i+1) v_(i+2)|",
        ),
        (
            (&v1 - &c).norm2() == (&v2 - &vpp).norm2(),
            "|c v_(i+1)| ≠ |v''_(i+1) v_(i+2)|",
        ),
        (
            (&v2 - &v1).norm2() > (&v1 - &c).norm2(),
            "|v_(i+1) v_(i+2)| is not larger than |c v_(i+1)|",
        ),
    ];
    for (ok, why) in checks {
        if !ok {
            out.bad(format!("{loc} construction"), why);
        }
    }
    let mut dirs = Vec::new();
    for (s, x) in samples.iter().enumerate() {
        let sl = format!("{loc} sample {s}");
        let t = num(&x["t"], &format!("{loc}.samples[{s}].t"))?;
        let lo = num(&x["half_lo"], &format!("{loc}.samples[{s}].half_lo"))?;
        let hi = num(&x["half_hi"], &format!("{loc}.samples[{s}].half_hi"))?;
        if t.sign() == Sign::Negative || t > Rational::ONE {
            out.bad(sl.as_str(), "t outside [0, 1]");
        }
        let p = &v1 + &QPoint::new(&t * &(&vpp.x - &v1.x), &t * &(&vpp.y - &v1.y));
        let u = &p - &c;
        if u.dot(&(&p - &vi)).sign() != Sign::Positive
            || u.dot(&(&p - &v2)).sign() != Sign::Positive
        {
            out.bad(
                sl.as_str(),
                "v'_(i+1) is not an equilibrium vertex (Case 1 fails)",
            );
        }
        let (Some(d), Some(h)) = (half_dir(&u, &p, &v2), half(&u, &p, &v2)) else {
            out.bad(sl.as_str(), "degenerate point");
            continue;
        };
        if h.lo < lo || h.hi > hi {
            out.bad(
                sl.as_str(),
                format!(
                    "the asserted enclosure [{}, {}] does not contain the certified [{}, {}]",
                    qs(&lo),
                    qs(&hi),
                    qs(&h.lo),
                    qs(&h.hi)
                ),
            );
        }
        dirs.push(d);
    }
    if dirs.len() != samples.len() || dirs.len() < 3 {
        out.bad(loc, "need at least 3 valid samples");
        return Ok(());
    }
    if rels.len() + 1 != dirs.len() {
        out.bad(
            loc,
            format!("{} relations for {} samples", rels.len(), dirs.len()),
        );
        return Ok(());
    }
    let mut seen = Vec::new();
    for (s, r) in rels.iter().enumerate() {
        let real = relation(dirs[s + 1].cmp_angle(&dirs[s]));
        seen.push(real);
        if r.as_str() != Some(real) {
            out.bad(
                format!("{loc} relation {s}"),
                format!(
                    "|l| at sample {} {real} |l| at sample {s}, the certificate says {r}",
                    s + 1
                ),
            );
        }
    }
    let last = dirs.len() - 1;
    let end_rel = relation(dirs[last].cmp_angle(&dirs[0]));
    if ends != end_rel {
        out.bad(
            format!("{loc} ends"),
            format!("last {end_rel} first, the certificate says {ends:?}"),
        );
    }
    let dips = (1..last).all(|s| dirs[s].cmp_angle(&dirs[0]) == Ordering::Less);
    if let Some(said) = f["interior_below_ends"].as_bool()
        && said != dips
    {
        out.bad(
            loc,
            format!("every interior sample strictly below the first: {dips}, the certificate says {said}"),
        );
    }
    out.summary.push(format!(
        "{loc}: construction holds exactly; |l(e'_(i+1))| along the segment: {} (ends {end_rel}){}",
        seen.join(" "),
        if dips && end_rel == "=" {
            "; every interior sample is strictly below the equal ends"
        } else {
            ""
        }
    ));
    Ok(())
}

/// Check a `tolerance-claim-facts` certificate.
pub fn check_tolerance_claim_facts(v: &Value) -> Result<DocumentReport, DocumentError> {
    if v["version"].as_u64() != Some(1) {
        return Err(malformed(format!(
            "field `version`: expected 1, found {}",
            v["version"]
        )));
    }
    let claim = v["claim"]
        .as_str()
        .ok_or_else(|| malformed("field `claim`: expected the claim id"))?;
    let facts = v["facts"]
        .as_array()
        .ok_or_else(|| malformed("field `facts`: expected an array"))?;
    if facts.is_empty() || facts.len() > MAX_FACTS {
        return Err(malformed(format!(
            "field `facts`: expected 1…{MAX_FACTS} facts, found {}",
            facts.len()
        )));
    }
    let mut violations = Vec::new();
    let mut summary = vec![format!("claim {claim}: {} fact(s) re-derived", facts.len())];
    let mut tags = Vec::new();
    for (i, f) in facts.iter().enumerate() {
        let tag = f["fact"].as_str().unwrap_or("");
        let loc = format!("fact {i} ({tag})");
        let mut out = FactOut::default();
        match tag {
            "membership-arcs" => membership_arcs(f, &loc, &mut out)?,
            "stable-edges" => stable_edges(f, &loc, &mut out)?,
            "lemma3-instance" => lemma3_instance(f, &loc, &mut out)?,
            "half-interval-path" => half_interval_path(f, &loc, &mut out)?,
            "fixture-immobilisation" => fixture::immobilisation(f, &loc, &mut out)?,
            "fixture-segment" => fixture::segment(f, &loc, &mut out)?,
            "fig17-equations" => fixture::fig17_equations(f, &loc, &mut out)?,
            _ => {
                return Err(malformed(format!(
                    "facts[{i}].fact: unknown fact {tag:?}; known: membership-arcs, stable-edges, lemma3-instance, half-interval-path, fixture-immobilisation, fixture-segment, fig17-equations"
                )));
            }
        }
        tags.push(tag.to_string());
        violations.extend(
            out.violations
                .into_iter()
                .map(|(location, reason)| DocumentViolation {
                    location,
                    severity: Severity::Invalid,
                    reason,
                }),
        );
        summary.extend(out.summary);
    }
    Ok(DocumentReport::new(
        KIND,
        violations,
        summary,
        json!({"claim": claim, "facts": tags}),
    ))
}
