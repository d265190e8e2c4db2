//! The expression language of `locus-facts-2d` certificates
//! ([`super::locus_facts`]) and its exact evaluator.
//!
//! A **scalar expression** is a JSON string (an exact number `"-3/7"`,
//! `"0.1"`, or the name of a parameter), a JSON number (its exact binary
//! value), or an array `[op, args…]`:
//!
//! | op | value |
//! |---|---|
//! | `+`, `*` (any arity), `-`, `/` (binary), `neg`, `sq` | exact arithmetic; `/` by an enclosure containing 0 is an error |
//! | `sqrt` | exact when the argument is the square of a rational, else a certified enclosure |
//! | `pi` | a certified enclosure of π |
//! | `area R`, `moment R u`, `xc R u`, `cx R`, `cy R` | `V(R)`, `∫_R ⟨u, p⟩`, `∫_R ⟨u, p⟩ / V(R)`, the centroid's coordinates (shoelace on the exact rings) |
//! | `diam2 P` | the squared diameter of polygon `P` (largest squared distance between two vertices; the diameter of a polygon is attained at vertices) |
//! | `perimeter P` | `Σ √|e|²` over every edge of every ring (enclosure) |
//! | `maxdist2 P p` | `max_v |v − p|²` over the vertices of `P` (= `max_{q ∈ P} |q − p|²`, `|· − p|²` being convex) |
//! | `offset2 E I` | `max_v d(v, I)²` over the vertices `v` of `E`, `I` strictly convex: the exact `ε²` with `E ⊆ I ⊕ B(ε)` (`I ⊕ B(ε)` is convex, so it contains `E` iff it contains `E`'s vertices) |
//! | `chord P i`, `maxchord P` | for a strictly convex `P` with centroid `c`: the chord `v_i, c, w` with `w = c − s(v_i − c)` on `∂P` divides at `c` in ratio `max(1, s)/(1 + s)`; `maxchord` is the largest over the vertices |
//! | `minkowski-area P K` | `V(P ⊕ K) = V(P) + Σ_i h_K(ν_i) + V(K)` for strictly convex `P`, `K` (`ν_i` the outward normal of edge `i` of `P` scaled to its length, `h_K` the support function; the sum is twice the mixed area) |
//! | `inradius2 K p` | `min_i d(p, line_i)²` over the edge lines of strictly convex `K`, `p` strictly inside (so `B(p, r) ⊆ K` iff `r² ≤` this) |
//! | `vx P ring i`, `vy P ring i` | a vertex coordinate (ring 0 = outline, `k` = hole `k`) |
//!
//! A **region expression** `R` is a polygon name, or an object
//! `{"clip": R, "u": [E, E], "x": E, "side": "<=" | ">="}` (`R ∩ {⟨u, p⟩ ≤ x}`
//! or `≥`), `{"pstar": [I, E], "u", "x"}` (`P*[x] = (I ∩ {⟨u,p⟩ ≤ x}) ∪
//! (E ∩ {⟨u,p⟩ ≥ x})`, a union of sets on either side of a line, so its
//! area and moment are the sums), `{"qplus": [I, E], "u", "x"}` (`Q⁺[x] =
//! (E ∖ I) ∩ {⟨u,p⟩ ≥ x}`; area and moment are the differences, valid only
//! when `I ⊆ E` has been proved by an earlier `contains` fact of the same
//! certificate) or `{"cap": R, "by": K}` (`R ∩ K`, `K` strictly convex,
//! clipped by each edge half-plane).
//!
//! Every clip is exact ([`crate::geom::clip_region`]); no value is ever an
//! f64.

use std::collections::{BTreeMap, BTreeSet};

use serde_json::Value;

use crate::exact::{RInterval, Rational, Sign, enclosure};
use crate::geom::{HalfPlane, QPoint, QRegion, clip_region};
use crate::io::number::read_number;

/// A value: exact, or a certified enclosure.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Val {
    /// An exact rational.
    Exact(Rational),
    /// A certified enclosure.
    Enc(RInterval),
}

impl Val {
    pub(super) fn enc(&self) -> RInterval {
        match self {
            Val::Exact(r) => RInterval::point(r.clone()),
            Val::Enc(i) => i.clone(),
        }
    }

    fn exact(&self) -> Option<&Rational> {
        match self {
            Val::Exact(r) => Some(r),
            Val::Enc(_) => None,
        }
    }

    fn add(&self, o: &Val) -> Val {
        match (self, o) {
            (Val::Exact(a), Val::Exact(b)) => Val::Exact(a + b),
            _ => Val::Enc(&self.enc() + &o.enc()),
        }
    }

    fn sub(&self, o: &Val) -> Val {
        match (self, o) {
            (Val::Exact(a), Val::Exact(b)) => Val::Exact(a - b),
            _ => Val::Enc(&self.enc() - &o.enc()),
        }
    }

    fn mul(&self, o: &Val) -> Val {
        match (self, o) {
            (Val::Exact(a), Val::Exact(b)) => Val::Exact(a * b),
            _ => Val::Enc(&self.enc() * &o.enc()),
        }
    }

    fn div(&self, o: &Val) -> Result<Val, String> {
        match (self, o) {
            (Val::Exact(a), Val::Exact(b)) => b
                .recip()
                .map(|r| Val::Exact(a * &r))
                .ok_or_else(|| "division by zero".to_string()),
            _ => {
                let d = o.enc();
                if d.sign().is_none_or(|s| s == Sign::Zero) {
                    return Err("division by an enclosure that contains 0".into());
                }
                let (Some(a), Some(b)) = (d.hi.recip(), d.lo.recip()) else {
                    return Err("division by zero".into());
                };
                Ok(Val::Enc(&self.enc() * &RInterval::spanning(a, b)))
            }
        }
    }

    /// The value as text: the exact string, or `[lo, hi]`.
    pub(super) fn text(&self) -> String {
        match self {
            Val::Exact(r) => r.to_exact_string(),
            Val::Enc(i) => format!("[{}, {}]", i.lo.to_exact_string(), i.hi.to_exact_string()),
        }
    }
}

/// A region as a signed union of exact regions (`true` = added).
pub(super) type Signed = Vec<(bool, QRegion)>;

/// The evaluation context: parameters, polygons, proved containments.
pub(super) struct Ctx {
    /// Precision of every enclosure (bits).
    pub bits: u32,
    /// Named parameters.
    pub params: BTreeMap<String, Val>,
    /// Named polygons (validated).
    pub polys: BTreeMap<String, QRegion>,
    /// Pairs `(inner, outer)` with `inner ⊆ outer` proved by a fact.
    pub contained: BTreeSet<(String, String)>,
}

fn ring_sums(ring: &[QPoint]) -> (Rational, Rational, Rational) {
    let (mut a2, mut mx6, mut my6) = (Rational::ZERO, Rational::ZERO, Rational::ZERO);
    let n = ring.len();
    for i in 0..n {
        let (p, q) = (&ring[i], &ring[(i + 1) % n]);
        let c = p.cross(q);
        mx6 = &mx6 + &(&(&p.x + &q.x) * &c);
        my6 = &my6 + &(&(&p.y + &q.y) * &c);
        a2 = &a2 + &c;
    }
    (a2, mx6, my6)
}

/// Area and first moments `(A, ∫x, ∫y)` of a signed union (shoelace; holes
/// are clockwise, so they subtract by themselves).
pub(super) fn mass(s: &Signed) -> (Rational, Rational, Rational) {
    let (mut a, mut mx, mut my) = (Rational::ZERO, Rational::ZERO, Rational::ZERO);
    let (half, sixth) = (
        Rational::pow2(-1),
        Rational::from_frac(1, 6).unwrap_or(Rational::ZERO),
    );
    for (plus, r) in s {
        for ring in std::iter::once(&r.outline).chain(&r.holes) {
            let (a2, mx6, my6) = ring_sums(ring);
            let (da, dx, dy) = (&a2 * &half, &mx6 * &sixth, &my6 * &sixth);
            if *plus {
                a = &a + &da;
                mx = &mx + &dx;
                my = &my + &dy;
            } else {
                a = &a - &da;
                mx = &mx - &dx;
                my = &my - &dy;
            }
        }
    }
    (a, mx, my)
}

/// The vertices of a strictly convex counter-clockwise polygon without
/// holes, or why not.
pub(super) fn convex_ring<'a>(r: &'a QRegion, name: &str) -> Result<&'a [QPoint], String> {
    if !r.holes.is_empty() {
        return Err(format!("polygon `{name}` must be convex (it has holes)"));
    }
    let v = &r.outline;
    let n = v.len();
    for i in 0..n {
        let (a, b, c) = (&v[i], &v[(i + 1) % n], &v[(i + 2) % n]);
        if (b - a).cross(&(c - b)).sign() != Sign::Positive {
            return Err(format!(
                "polygon `{name}` is not strictly convex counter-clockwise at vertex {}",
                (i + 1) % n
            ));
        }
    }
    Ok(v)
}

/// The closed half-plane left of edge `i` of a ccw ring.
fn edge_half(v: &[QPoint], i: usize) -> HalfPlane<Rational> {
    HalfPlane::left_of(&v[i], &v[(i + 1) % v.len()])
}

/// Squared distance from `p` to the segment `a b`.
pub(super) fn seg_dist2(p: &QPoint, a: &QPoint, b: &QPoint) -> Rational {
    let d = b - a;
    let l2 = d.norm2();
    let t = (p - a).dot(&d);
    if l2.is_zero() || t.sign() != Sign::Positive {
        return (p - a).norm2();
    }
    if t >= l2 {
        return (p - b).norm2();
    }
    // |p − a|² − t²/|d|²
    &(p - a).norm2() - &(&t.square() * &l2.recip().unwrap_or(Rational::ZERO))
}

/// Squared distance from `p` to a strictly convex ccw polygon (0 inside).
fn convex_dist2(p: &QPoint, v: &[QPoint]) -> Rational {
    let n = v.len();
    if (0..n).all(|i| edge_half(v, i).contains(p)) {
        return Rational::ZERO;
    }
    (0..n)
        .map(|i| seg_dist2(p, &v[i], &v[(i + 1) % n]))
        .reduce(|a, b| Rational::min(&a, &b))
        .unwrap_or(Rational::ZERO)
}

fn all_vertices(r: &QRegion) -> impl Iterator<Item = &QPoint> {
    r.outline.iter().chain(r.holes.iter().flatten())
}

fn centroid_of(v: &[QPoint]) -> Option<QPoint> {
    let (a, mx, my) = mass(&vec![(true, QRegion::simple(v.to_vec()))]);
    let inv = a.recip()?;
    Some(QPoint::new(&mx * &inv, &my * &inv))
}

/// The vertex chord ratio at vertex `i` of a strictly convex ccw polygon.
pub(super) fn chord_ratio(v: &[QPoint], i: usize) -> Result<Rational, String> {
    let c = centroid_of(v).ok_or("zero area")?;
    let d = &c - &v[i];
    // Largest t with c + t·d in P: for each edge half-plane a·x + b·y ≤ h,
    // a·(c + t d) ≤ h; the bound binds where ⟨(a, b), d⟩ > 0.
    let mut best: Option<Rational> = None;
    for j in 0..v.len() {
        let hp = edge_half(v, j);
        let rate = &(&hp.a * &d.x) + &(&hp.b * &d.y);
        if rate.sign() == Sign::Positive {
            let slack = -hp.excess(&c);
            let t = &slack * &rate.recip().unwrap_or(Rational::ZERO);
            best = Some(match best {
                Some(b) => Rational::min(&b, &t),
                None => t,
            });
        }
    }
    let s = best.ok_or("the centroid ray never leaves the polygon")?;
    let long = Rational::max(&Rational::ONE, &s);
    Ok(&long * &(&Rational::ONE + &s).recip().unwrap_or(Rational::ZERO))
}

fn str_arg<'a>(a: &'a [Value], k: usize, op: &str) -> Result<&'a str, String> {
    a.get(k)
        .and_then(Value::as_str)
        .ok_or_else(|| format!("`{op}`: argument {k} must be a polygon name"))
}

impl Ctx {
    /// A named polygon.
    pub(super) fn poly(&self, name: &str) -> Result<&QRegion, String> {
        self.polys
            .get(name)
            .ok_or_else(|| format!("unknown polygon `{name}`"))
    }

    fn point(&self, v: &Value) -> Result<QPoint, String> {
        let a = v
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or("expected a point [E, E]")?;
        Ok(QPoint::new(self.exact(&a[0])?, self.exact(&a[1])?))
    }

    /// An expression that must be exact.
    pub(super) fn exact(&self, v: &Value) -> Result<Rational, String> {
        match self.eval(v)? {
            Val::Exact(r) => Ok(r),
            Val::Enc(_) => Err(format!("{v} must be exact (it is an enclosure)")),
        }
    }

    fn half(
        &self,
        o: &serde_json::Map<String, Value>,
        ge: bool,
    ) -> Result<HalfPlane<Rational>, String> {
        let u = self.point(o.get("u").ok_or("missing `u`")?)?;
        let x = self.exact(o.get("x").ok_or("missing `x`")?)?;
        Ok(if ge {
            HalfPlane::new(-u.x, -u.y, -x)
        } else {
            HalfPlane::new(u.x, u.y, x)
        })
    }

    fn pair<'a>(
        &self,
        o: &'a serde_json::Map<String, Value>,
        key: &str,
    ) -> Result<(&'a str, &'a str), String> {
        let a = o
            .get(key)
            .and_then(Value::as_array)
            .filter(|a| a.len() == 2);
        match a.map(|a| (a[0].as_str(), a[1].as_str())) {
            Some((Some(i), Some(e))) => Ok((i, e)),
            _ => Err(format!("`{key}`: expected [inner, outer] polygon names")),
        }
    }

    /// Evaluate a region expression.
    pub(super) fn region(&self, v: &Value) -> Result<Signed, String> {
        if let Some(name) = v.as_str() {
            return Ok(vec![(true, self.poly(name)?.clone())]);
        }
        let o = v
            .as_object()
            .ok_or("a region is a polygon name or an object")?;
        if let Some(inner) = o.get("clip") {
            let ge = match o.get("side").and_then(Value::as_str) {
                Some("<=") => false,
                Some(">=") => true,
                _ => return Err("`clip`: `side` must be \"<=\" or \">=\"".into()),
            };
            let hp = self.half(o, ge)?;
            return Ok(self
                .region(inner)?
                .into_iter()
                .map(|(s, r)| (s, clip_region(&r, &hp)))
                .collect());
        }
        if o.contains_key("pstar") || o.contains_key("qplus") {
            let star = o.contains_key("pstar");
            let (i, e) = self.pair(o, if star { "pstar" } else { "qplus" })?;
            if !star && !self.contained.contains(&(i.to_string(), e.to_string())) {
                return Err(format!(
                    "`qplus` of ({i}, {e}) needs {i} ⊆ {e} proved by an earlier `contains` fact"
                ));
            }
            let (pi, pe) = (self.poly(i)?, self.poly(e)?);
            let up = clip_region(pe, &self.half(o, true)?);
            return Ok(if star {
                vec![(true, clip_region(pi, &self.half(o, false)?)), (true, up)]
            } else {
                vec![(true, up), (false, clip_region(pi, &self.half(o, true)?))]
            });
        }
        if let Some(inner) = o.get("cap") {
            let k = o
                .get("by")
                .and_then(Value::as_str)
                .ok_or("`cap`: `by` must name a convex polygon")?;
            let kv = convex_ring(self.poly(k)?, k)?;
            let mut out = self.region(inner)?;
            for j in 0..kv.len() {
                let hp = edge_half(kv, j);
                out = out
                    .into_iter()
                    .map(|(s, r)| (s, clip_region(&r, &hp)))
                    .collect();
            }
            return Ok(out);
        }
        Err(format!("unknown region expression {v}"))
    }

    /// Evaluate a scalar expression.
    pub(super) fn eval(&self, v: &Value) -> Result<Val, String> {
        match v {
            Value::String(s) => {
                if let Some(p) = self.params.get(s) {
                    return Ok(p.clone());
                }
                read_number(v, "expression")
                    .map(Val::Exact)
                    .map_err(|_| format!("`{s}` is neither a number nor a parameter"))
            }
            Value::Number(_) => read_number(v, "expression")
                .map(Val::Exact)
                .map_err(|e| e.to_string()),
            Value::Array(a) => self.op(a),
            _ => Err(format!("not an expression: {v}")),
        }
    }

    fn arg(&self, a: &[Value], k: usize, op: &str) -> Result<Val, String> {
        self.eval(
            a.get(k)
                .ok_or_else(|| format!("`{op}`: missing argument {k}"))?,
        )
    }

    fn op(&self, a: &[Value]) -> Result<Val, String> {
        let op = a
            .first()
            .and_then(Value::as_str)
            .ok_or("an array expression starts with its operator")?;
        let rest = &a[1..];
        let bits = self.bits;
        match op {
            "+" | "*" => {
                let mut acc = Val::Exact(if op == "+" {
                    Rational::ZERO
                } else {
                    Rational::ONE
                });
                for x in rest {
                    let y = self.eval(x)?;
                    acc = if op == "+" { acc.add(&y) } else { acc.mul(&y) };
                }
                Ok(acc)
            }
            "-" => Ok(self.arg(rest, 0, op)?.sub(&self.arg(rest, 1, op)?)),
            "/" => self.arg(rest, 0, op)?.div(&self.arg(rest, 1, op)?),
            "neg" => Ok(Val::Exact(Rational::ZERO).sub(&self.arg(rest, 0, op)?)),
            "sq" => {
                let x = self.arg(rest, 0, op)?;
                Ok(match x {
                    Val::Exact(r) => Val::Exact(r.square()),
                    Val::Enc(i) => Val::Enc(i.square()),
                })
            }
            "sqrt" => {
                let x = self.arg(rest, 0, op)?;
                let i = x.enc();
                let (Some(lo), Some(hi)) =
                    (enclosure::sqrt(&i.lo, bits), enclosure::sqrt(&i.hi, bits))
                else {
                    return Err("`sqrt` of a negative number".into());
                };
                if x.exact().is_some() && lo.lo == lo.hi {
                    return Ok(Val::Exact(lo.lo));
                }
                Ok(Val::Enc(RInterval::spanning(lo.lo, hi.hi)))
            }
            "pi" => Ok(Val::Enc(enclosure::pi(bits))),
            "area" | "cx" | "cy" | "moment" | "xc" => {
                let r = self.region(rest.first().ok_or("missing region")?)?;
                let (area, mx, my) = mass(&r);
                let m = if op == "moment" || op == "xc" {
                    let u = self.point(rest.get(1).ok_or("missing direction u")?)?;
                    &(&u.x * &mx) + &(&u.y * &my)
                } else if op == "cx" {
                    mx
                } else {
                    my
                };
                if op == "area" {
                    return Ok(Val::Exact(area));
                }
                if op == "moment" {
                    return Ok(Val::Exact(m));
                }
                let inv = area.recip().ok_or("centroid of a region of area 0")?;
                Ok(Val::Exact(&m * &inv))
            }
            "diam2" => {
                let p = self.poly(str_arg(rest, 0, op)?)?;
                let v: Vec<&QPoint> = all_vertices(p).collect();
                let mut best = Rational::ZERO;
                for (i, x) in v.iter().enumerate() {
                    for y in &v[i + 1..] {
                        best = Rational::max(&best, &(*x - *y).norm2());
                    }
                }
                Ok(Val::Exact(best))
            }
            "perimeter" => {
                let p = self.poly(str_arg(rest, 0, op)?)?;
                let mut acc = RInterval::point(Rational::ZERO);
                for ring in std::iter::once(&p.outline).chain(&p.holes) {
                    for i in 0..ring.len() {
                        let e = (&ring[(i + 1) % ring.len()] - &ring[i]).norm2();
                        let s = enclosure::sqrt(&e, bits).ok_or("negative length")?;
                        acc = &acc + &s;
                    }
                }
                Ok(Val::Enc(acc))
            }
            "maxdist2" => {
                let p = self.poly(str_arg(rest, 0, op)?)?;
                let c = self.point(rest.get(1).ok_or("missing point")?)?;
                Ok(Val::Exact(
                    all_vertices(p)
                        .map(|v| (v - &c).norm2())
                        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b)),
                ))
            }
            "offset2" => {
                let (e, i) = (str_arg(rest, 0, op)?, str_arg(rest, 1, op)?);
                let iv = convex_ring(self.poly(i)?, i)?;
                Ok(Val::Exact(
                    all_vertices(self.poly(e)?)
                        .map(|v| convex_dist2(v, iv))
                        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b)),
                ))
            }
            "chord" | "maxchord" => {
                let name = str_arg(rest, 0, op)?;
                let v = convex_ring(self.poly(name)?, name)?;
                if op == "chord" {
                    let i = rest
                        .get(1)
                        .and_then(Value::as_u64)
                        .ok_or("`chord`: vertex index")? as usize;
                    if i >= v.len() {
                        return Err(format!("`chord`: polygon `{name}` has no vertex {i}"));
                    }
                    return chord_ratio(v, i).map(Val::Exact);
                }
                let mut best = Rational::ZERO;
                for i in 0..v.len() {
                    best = Rational::max(&best, &chord_ratio(v, i)?);
                }
                Ok(Val::Exact(best))
            }
            "minkowski-area" => {
                let (pn, kn) = (str_arg(rest, 0, op)?, str_arg(rest, 1, op)?);
                let pv = convex_ring(self.poly(pn)?, pn)?;
                let kv = convex_ring(self.poly(kn)?, kn)?;
                let area = |v: &[QPoint]| mass(&vec![(true, QRegion::simple(v.to_vec()))]).0;
                let mut mixed2 = Rational::ZERO;
                for i in 0..pv.len() {
                    let e = &pv[(i + 1) % pv.len()] - &pv[i];
                    let nu = QPoint::new(e.y.clone(), -e.x.clone());
                    let h = kv
                        .iter()
                        .map(|k| k.dot(&nu))
                        .reduce(|a, b| Rational::max(&a, &b))
                        .unwrap_or(Rational::ZERO);
                    mixed2 = &mixed2 + &h;
                }
                Ok(Val::Exact(&(&area(pv) + &mixed2) + &area(kv)))
            }
            "inradius2" => {
                let kn = str_arg(rest, 0, op)?;
                let kv = convex_ring(self.poly(kn)?, kn)?;
                let p = self.point(rest.get(1).ok_or("missing point")?)?;
                let mut best: Option<Rational> = None;
                for j in 0..kv.len() {
                    let hp = edge_half(kv, j);
                    let ex = hp.excess(&p);
                    if ex.sign() != Sign::Negative {
                        return Err(format!(
                            "`inradius2`: the point is not strictly inside `{kn}` (edge {j})"
                        ));
                    }
                    let n2 = &hp.a.square() + &hp.b.square();
                    let d2 = &ex.square() * &n2.recip().unwrap_or(Rational::ZERO);
                    best = Some(match best {
                        Some(b) => Rational::min(&b, &d2),
                        None => d2,
                    });
                }
                best.map(Val::Exact).ok_or_else(|| "empty polygon".into())
            }
            "vx" | "vy" => {
                let p = self.poly(str_arg(rest, 0, op)?)?;
                let ring = rest.get(1).and_then(Value::as_u64).ok_or("ring index")? as usize;
                let i = rest.get(2).and_then(Value::as_u64).ok_or("vertex index")? as usize;
                let r = if ring == 0 {
                    Some(&p.outline)
                } else {
                    p.holes.get(ring - 1)
                };
                let v = r.and_then(|r| r.get(i)).ok_or("no such vertex")?;
                Ok(Val::Exact(if op == "vx" {
                    v.x.clone()
                } else {
                    v.y.clone()
                }))
            }
            _ => Err(format!("unknown operator `{op}`")),
        }
    }
}
