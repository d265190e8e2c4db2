//! The §4 (fixturing) facts of `tolerance-claim-facts` certificates, with
//! the checker's own loading and immobilisation test (rational fixture
//! frame: bottom edge `v₀v₁` on `y = 0`).
//!
//! Loading: the polygon must be strictly convex counter-clockwise with
//! `v₀ = (x₁, 0)`, `v₁ = (x₂, 0)`, `x₁ < x₂`, every other vertex above; the
//! vertical arm touches the unique leftmost vertex `v_p` (a vertical left
//! edge is reported, not handled); the clamp at height `H` (strictly between
//! 0 and the top, at no vertex) touches the edge `k → k+1` crossing `y = H`
//! upwards, at `x_c`; its outward normal is `n = (d_y, −d_x)`; `x₃` is where
//! the normal line meets `y = y_p`; the printed condition (Fig. 13) is
//! `x₁ ≤ x₃ ≤ x₂`.
//!
//! Immobilisation (frictionless, first order): the four contact wrenches
//! `(0,1)` at `v₀`, `v₁`, `(1,0)` at `v_p`, `−n` at the clamp point
//! positively span ℝ³ iff the null vector of the 3×4 wrench matrix given by
//! its signed 3×3 minors `λ_i = (−1)^i det(W without column i)` has four
//! nonzero entries of one sign (written independently of
//! `tolerance::fixture_model`, which uses a polar test).
//!
//! Facts:
//! * `fixture-immobilisation`: one polygon, clamp height; asserted clamp
//!   edge, contact vertex, `x₃`, printed condition, verdict; optionally a
//!   `design` (clamp edge, contact vertex) the polygon defeats or not, and a
//!   box class (`nominal`, `eps`: every vertex within `ε` in x and y). A
//!   polygon that does not load is asserted with `load_failure`
//!   (`"clamp-misses"`: the clamp height is at or above the part's top;
//!   `"clamp-at-vertex"`) instead of the contact fields; with a `design` it
//!   defeats it (`defeats_design: true`).
//! * `fixture-segment` (Fig. 15): a base polygon whose vertex `m` moves to
//!   `to`; samples `λ` with asserted `x₃` and verdict, and whether `x₃` is
//!   monotone along the segment.
//! * `fig17-equations` (Eqs. 5–8): Fig. 17 polygons for several `tan θ = t`
//!   sharing the fixed clamp-edge endpoint; per sample the model `x₃`, the
//!   clamp contact `x₂`, Eq. 5 (printed denominator `x₂ − x₂`, corrected
//!   ratios), Eq. 6 and Eq. 7 as printed; the model's `x₃(t)` is fitted as
//!   `c₀/t + c₁ + c₂t` from the first three samples and must reproduce all
//!   others, its derivative `(1 + t²)(c₂ − c₀/t²)` must equal Eq. 7 and its
//!   critical point `t² = c₀/c₂` Eq. 8's `1 − y/h`.

use serde_json::Value;

use crate::exact::{Rational, Sign};
use crate::geom::QPoint;

use super::document::DocumentError;
use super::tolerance_claim_facts::{
    FactOut, Fields, array, boolean, index, malformed, num, opt_num, points, qs,
};

/// The loaded configuration.
struct Loaded {
    contact: usize,
    clamp_edge: usize,
    clamp: QPoint,
    normal: QPoint,
    x3: Option<Rational>,
    printed: bool,
    immobilised: bool,
}

fn det3(a: [&[Rational; 3]; 3]) -> Rational {
    let m = |i: usize, j: usize| &a[i][j];
    let t1 = m(0, 0) * &(&(m(1, 1) * m(2, 2)) - &(m(1, 2) * m(2, 1)));
    let t2 = m(0, 1) * &(&(m(1, 0) * m(2, 2)) - &(m(1, 2) * m(2, 0)));
    let t3 = m(0, 2) * &(&(m(1, 0) * m(2, 1)) - &(m(1, 1) * m(2, 0)));
    &(&t1 - &t2) + &t3
}

fn wrench(p: &QPoint, n: &QPoint) -> [Rational; 3] {
    [n.x.clone(), n.y.clone(), &(&p.x * &n.y) - &(&p.y * &n.x)]
}

/// Why a polygon does not load.
enum LoadError {
    /// Not a valid fixtured polygon (the fact is unusable as an instance).
    Invalid(String),
    /// The clamp height is at or above the top of the part: the clamp
    /// touches no edge (`load_failure: "clamp-misses"`).
    ClampMisses,
    /// The clamp touches vertex `i` (`load_failure: "clamp-at-vertex"`).
    ClampAtVertex(usize),
}

impl LoadError {
    /// The `load_failure` tag of a design defeat (`None`: invalid polygon).
    fn tag(&self) -> Option<&'static str> {
        match self {
            LoadError::Invalid(_) => None,
            LoadError::ClampMisses => Some("clamp-misses"),
            LoadError::ClampAtVertex(_) => Some("clamp-at-vertex"),
        }
    }

    fn text(&self) -> String {
        match self {
            LoadError::Invalid(e) => e.clone(),
            LoadError::ClampMisses => "the clamp misses the part".into(),
            LoadError::ClampAtVertex(i) => format!("the clamp touches vertex {i}"),
        }
    }
}

impl From<String> for LoadError {
    fn from(e: String) -> Self {
        LoadError::Invalid(e)
    }
}

impl From<&str> for LoadError {
    fn from(e: &str) -> Self {
        LoadError::Invalid(e.into())
    }
}

/// Load `v` with the clamp at `h`, or say why it does not load.
fn load(v: &[QPoint], h: &Rational) -> Result<Loaded, LoadError> {
    let n = v.len();
    if n < 4 {
        return Err(format!("{n} vertices: a fixtured polygon needs at least 4").into());
    }
    if !v[0].y.is_zero() || !v[1].y.is_zero() || v[0].x >= v[1].x {
        return Err("v₀v₁ is not the bottom edge on y = 0 from left to right".into());
    }
    if let Some(i) = (2..n).find(|&i| v[i].y.sign() != Sign::Positive) {
        return Err(format!("vertex {i} is not above the bottom edge").into());
    }
    for k in 0..n {
        let (a, b, c) = (&v[k], &v[(k + 1) % n], &v[(k + 2) % n]);
        if (b - a).cross(&(c - b)).sign() != Sign::Positive {
            return Err(format!(
                "not strictly convex counter-clockwise at vertex {}",
                (k + 1) % n
            )
            .into());
        }
    }
    if h.sign() != Sign::Positive {
        return Err("clamp height not positive".into());
    }
    if let Some(i) = (0..n).find(|&i| &v[i].y == h) {
        return Err(LoadError::ClampAtVertex(i));
    }
    let mut p = 0;
    for i in 1..n {
        if v[i].x < v[p].x {
            p = i;
        }
    }
    if (0..n).any(|i| i != p && v[i].x == v[p].x) {
        return Err("a vertical left edge touches the arm (not handled by this fact)".into());
    }
    let k = (0..n)
        .find(|&k| &v[k].y < h && h < &v[(k + 1) % n].y)
        .ok_or(LoadError::ClampMisses)?;
    let (a, b) = (&v[k], &v[(k + 1) % n]);
    let d = b - a;
    let xc = &a.x + &(&(&(h - &a.y) / &d.y) * &d.x);
    let clamp = QPoint::new(xc, h.clone());
    let normal = QPoint::new(d.y.clone(), -&d.x);
    let yp = &v[p].y;
    let x3 =
        (!normal.y.is_zero()).then(|| &clamp.x - &(&(&(&clamp.y - yp) / &normal.y) * &normal.x));
    let printed = match &x3 {
        Some(x) => &v[0].x <= x && x <= &v[1].x,
        None => h == yp,
    };
    let up = QPoint::from_ints(0, 1);
    let right = QPoint::from_ints(1, 0);
    let inward = QPoint::new(-&normal.x, -&normal.y);
    let w = [
        wrench(&v[0], &up),
        wrench(&v[1], &up),
        wrench(&v[p], &right),
        wrench(&clamp, &inward),
    ];
    // λ_i = (−1)^i det of the other three (rows as wrenches): Σ λ_i w_i = 0.
    let lam: Vec<Rational> = (0..4)
        .map(|i| {
            let o: Vec<&[Rational; 3]> = (0..4).filter(|&j| j != i).map(|j| &w[j]).collect();
            let d = det3([o[0], o[1], o[2]]);
            if i % 2 == 1 { -d } else { d }
        })
        .collect();
    let s0 = lam[0].sign();
    let immobilised = s0 != Sign::Zero && lam.iter().all(|l| l.sign() == s0);
    Ok(Loaded {
        contact: p,
        clamp_edge: k,
        clamp,
        normal,
        x3,
        printed,
        immobilised,
    })
}

fn opt_text(x: &Option<Rational>) -> String {
    x.as_ref().map(qs).unwrap_or_else(|| "none".into())
}

/// Compare a loaded configuration with the asserted fields of `f`.
fn compare(
    f: &Value,
    path: &str,
    sl: &str,
    l: &Loaded,
    out: &mut FactOut,
) -> Result<(), DocumentError> {
    let x3 = opt_num(&f["x3"], &format!("{path}.x3"))?;
    if x3 != l.x3 {
        out.bad(
            sl,
            format!(
                "x₃ is {}, the certificate says {}",
                opt_text(&l.x3),
                opt_text(&x3)
            ),
        );
    }
    let imm = boolean(&f["immobilised"], &format!("{path}.immobilised"))?;
    if imm != l.immobilised {
        out.bad(
            sl,
            format!(
                "the exact wrench test says immobilised = {}, the certificate says {imm}",
                l.immobilised
            ),
        );
    }
    if !f["printed_condition"].is_null() {
        let pc = boolean(
            &f["printed_condition"],
            &format!("{path}.printed_condition"),
        )?;
        if pc != l.printed {
            out.bad(
                sl,
                format!(
                    "the printed condition x₁ ≤ x₃ ≤ x₂ is {}, the certificate says {pc}",
                    l.printed
                ),
            );
        }
    }
    Ok(())
}

pub(super) fn immobilisation(f: &Value, loc: &str, out: &mut FactOut) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let v = fields.points("polygon")?;
    let h = fields.num("clamp_height")?;
    if !f["load_failure"].is_null() {
        return load_failure(f, loc, &v, &h, out);
    }
    let edge = fields.index("clamp_edge")?;
    let contact = fields.index("contact_vertex")?;
    let l = match load(&v, &h) {
        Ok(l) => l,
        Err(e) => {
            out.bad(loc, format!("the polygon does not load: {}", e.text()));
            return Ok(());
        }
    };
    if edge != l.clamp_edge || contact != l.contact {
        out.bad(loc, format!("the clamp touches edge {} and the arm vertex {}, the certificate says edge {edge}, vertex {contact}", l.clamp_edge, l.contact));
    }
    compare(f, loc, loc, &l, out)?;
    let mut line = format!(
        "{loc}: clamp on edge {} at ({}, {}), normal ({}, {}), x₃ = {} vs segment [{}, {}] at y = {}: printed condition {}, immobilised {}",
        l.clamp_edge,
        qs(&l.clamp.x),
        qs(&l.clamp.y),
        qs(&l.normal.x),
        qs(&l.normal.y),
        opt_text(&l.x3),
        qs(&v[0].x),
        qs(&v[1].x),
        qs(&v[l.contact].y),
        l.printed,
        l.immobilised
    );
    if !f["design"].is_null() {
        let de = index(
            &f["design"]["clamp_edge"],
            &format!("{loc}.design.clamp_edge"),
        )?;
        let dc = index(
            &f["design"]["contact_vertex"],
            &format!("{loc}.design.contact_vertex"),
        )?;
        let defeats = !l.immobilised || l.clamp_edge != de || l.contact != dc;
        let said = fields.boolean("defeats_design")?;
        if said != defeats {
            out.bad(loc, format!("defeats the design (clamp edge {de}, contact {dc}): {defeats}, the certificate says {said}"));
        }
        line.push_str(&format!("; defeats the design: {defeats}"));
    }
    box_class(f, loc, &v, &mut line, out)?;
    out.summary.push(line);
    Ok(())
}

/// The optional box class of a fact: every vertex within `ε` (in x and y)
/// of `nominal` (fixture frame).
fn box_class(
    f: &Value,
    loc: &str,
    v: &[QPoint],
    line: &mut String,
    out: &mut FactOut,
) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    if !f["nominal"].is_null() {
        let w = fields.points("nominal")?;
        let eps = fields.num("eps")?;
        if w.len() != v.len() {
            out.bad(loc, "nominal and polygon differ in vertex count");
        } else {
            for (i, (p, q)) in v.iter().zip(&w).enumerate() {
                let dx = &p.x - &q.x;
                let dy = &p.y - &q.y;
                if dx.square() > eps.square() || dy.square() > eps.square() {
                    out.bad(
                        format!("{loc} vertex {i}"),
                        format!("outside its square of half-side ε = {}", qs(&eps)),
                    );
                }
            }
            line.push_str(&format!(
                "; every vertex within ε = {} of the nominal (fixture frame)",
                qs(&eps)
            ));
        }
    }
    Ok(())
}

/// A fact asserting that the polygon does **not** load at the clamp height
/// (`load_failure`: `"clamp-misses"` — the clamp is at or above the top of
/// the part and touches no edge — or `"clamp-at-vertex"`). With a `design`,
/// a polygon that does not load defeats it, so `defeats_design` must be
/// `true`. An invalid polygon (not convex, not on the bottom edge) is
/// rejected: it is no instance.
fn load_failure(
    f: &Value,
    loc: &str,
    v: &[QPoint],
    h: &Rational,
    out: &mut FactOut,
) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let said = f["load_failure"].as_str().ok_or_else(|| {
        malformed(format!(
            "field `{loc}.load_failure`: expected \"clamp-misses\" or \"clamp-at-vertex\""
        ))
    })?;
    // A polygon that does not load has no clamp edge, arm contact or
    // immobilisation verdict: such fields beside `load_failure` contradict
    // it and are rejected, not ignored.
    for field in [
        "clamp_edge",
        "contact_vertex",
        "immobilised",
        "x3",
        "printed_condition",
    ] {
        if !f[field].is_null() {
            out.bad(
                loc,
                format!("`{field}` given with `load_failure` ({said}): a polygon that does not load has none; remove it"),
            );
        }
    }
    let mut line = match load(v, h) {
        Ok(l) => {
            out.bad(
                loc,
                format!(
                    "the polygon loads (clamp on edge {}, arm vertex {}), the certificate says {said}",
                    l.clamp_edge, l.contact
                ),
            );
            return Ok(());
        }
        Err(e) => match e.tag() {
            Some(t) if t == said => format!(
                "{loc}: the clamp at H = {} does not load the polygon: {}",
                qs(h),
                e.text()
            ),
            _ => {
                out.bad(
                    loc,
                    format!(
                        "loading fails with: {}; the certificate says {said}",
                        e.text()
                    ),
                );
                return Ok(());
            }
        },
    };
    if !f["design"].is_null() {
        let said = fields.boolean("defeats_design")?;
        if !said {
            out.bad(
                loc,
                "a polygon that does not load defeats every design; the certificate says it does not",
            );
        }
        line.push_str("; defeats the design: true");
    }
    box_class(f, loc, v, &mut line, out)?;
    out.summary.push(line);
    Ok(())
}

pub(super) fn segment(f: &Value, loc: &str, out: &mut FactOut) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let base = fields.points("base")?;
    let m = fields.index("moving_vertex")?;
    let to = fields.point("to")?;
    let h = fields.num("clamp_height")?;
    let edge = fields.index("clamp_edge")?;
    let mono = fields.boolean("x3_monotone")?;
    let samples = fields.array("samples")?;
    if m >= base.len() {
        out.bad(loc, "moving_vertex out of range");
        return Ok(());
    }
    let from = base[m].clone();
    let mut xs = Vec::new();
    let mut verdicts = Vec::new();
    for (s, x) in samples.iter().enumerate() {
        let path = format!("{loc}.samples[{s}]");
        let sl = format!("{loc} sample {s}");
        let lam = num(&x["lambda"], &format!("{path}.lambda"))?;
        if lam.sign() == Sign::Negative || lam > Rational::ONE {
            out.bad(sl.as_str(), "λ outside [0, 1]");
        }
        let mut v = base.clone();
        let one = Rational::ONE - &lam;
        v[m] = QPoint::new(
            &(&from.x * &one) + &(&to.x * &lam),
            &(&from.y * &one) + &(&to.y * &lam),
        );
        let l = match load(&v, &h) {
            Ok(l) => l,
            Err(e) => {
                out.bad(sl.as_str(), format!("does not load: {}", e.text()));
                continue;
            }
        };
        if l.clamp_edge != edge {
            out.bad(
                sl.as_str(),
                format!("the clamp touches edge {}, not {edge}", l.clamp_edge),
            );
        }
        compare(x, &path, &sl, &l, out)?;
        xs.push(l.x3.clone());
        verdicts.push((lam, l.immobilised));
    }
    let vals: Option<Vec<Rational>> = xs.into_iter().collect();
    let real_mono = vals
        .as_ref()
        .is_some_and(|v| v.windows(2).all(|w| w[0] <= w[1]) || v.windows(2).all(|w| w[0] >= w[1]));
    if vals.is_some() && real_mono != mono {
        out.bad(
            loc,
            format!("x₃ monotone along the segment: {real_mono}, the certificate says {mono}"),
        );
    }
    let held: Vec<String> = verdicts
        .iter()
        .map(|(l, i)| format!("λ={}:{}", qs(l), if *i { "held" } else { "not held" }))
        .collect();
    out.summary.push(format!(
        "{loc}: vertex {m} moving to ({}, {}), clamp height {}: {}; x₃ monotone: {real_mono}",
        qs(&to.x),
        qs(&to.y),
        qs(&h),
        held.join(", ")
    ));
    Ok(())
}

pub(super) fn fig17_equations(
    f: &Value,
    loc: &str,
    out: &mut FactOut,
) -> Result<(), DocumentError> {
    let fields = Fields { f, loc };
    let fixed = fields.point("fixed")?;
    let lower = fields.boolean("fixed_is_lower")?;
    let h_abs = fields.num("clamp_height")?;
    let samples = fields.array("samples")?;
    if samples.len() < 4 {
        out.bad(
            loc,
            "at least 4 samples are needed (3 to fit x₃(t), 1 to confirm)",
        );
        return Ok(());
    }
    let mut yp: Option<Rational> = None;
    let mut tx: Vec<(Rational, Rational)> = Vec::new();
    let mut asserted7 = Vec::new();
    for (s, x) in samples.iter().enumerate() {
        let path = format!("{loc}.samples[{s}]");
        let sl = format!("{loc} sample {s}");
        let t = num(&x["t"], &format!("{path}.t"))?;
        let v = points(&x["polygon"], &format!("{path}.polygon"))?;
        if t.sign() != Sign::Positive || v.len() != 5 {
            out.bad(
                sl.as_str(),
                "needs t > 0 and the 5-vertex Fig. 17 polygon v₁, v₂, v_c1, v_c2, v_p",
            );
            continue;
        }
        if v[if lower { 2 } else { 3 }] != fixed {
            out.bad(
                sl.as_str(),
                "the fixed endpoint of the clamp edge is not `fixed`",
            );
        }
        let d = &v[3] - &v[2];
        if d.y != -&(&t * &d.x) {
            out.bad(
                sl.as_str(),
                "the clamp edge v_c1 v_c2 does not have slope −t (tan θ = t)",
            );
        }
        let l = match load(&v, &h_abs) {
            Ok(l) => l,
            Err(e) => {
                out.bad(sl.as_str(), format!("does not load: {}", e.text()));
                continue;
            }
        };
        if l.clamp_edge != 2 || l.contact != 4 {
            out.bad(
                sl.as_str(),
                format!(
                    "clamp edge {} and contact {} (expected 2 and 4)",
                    l.clamp_edge, l.contact
                ),
            );
            continue;
        }
        let y_p = v[4].y.clone();
        if yp.as_ref().is_some_and(|y| y != &y_p) {
            out.bad(sl.as_str(), "y_p differs between samples");
        }
        yp = Some(y_p.clone());
        let Some(x3) = l.x3.clone() else {
            out.bad(sl.as_str(), "horizontal clamp normal");
            continue;
        };
        compare(x, &path, &sl, &l, out)?;
        let (x1, x2) = (fixed.x.clone(), l.clamp.x.clone());
        let (y, h) = (&fixed.y - &y_p, &h_abs - &y_p);
        // Eq. 5: printed denominator x₂ − x₂, corrected ratios.
        #[allow(clippy::eq_op)]
        let den = &x2 - &x2;
        let said_den = num(
            &x["eq5_printed_denominator"],
            &format!("{path}.eq5_printed_denominator"),
        )?;
        if said_den != den {
            out.bad(
                sl.as_str(),
                format!(
                    "Eq. 5's printed denominator x₂ − x₂ is {}, the certificate says {}",
                    qs(&den),
                    qs(&said_den)
                ),
            );
        }
        let r1 = (!(&x2 - &x1).is_zero()).then(|| &(&y - &h) / &(&x2 - &x1));
        let r2 = (!h.is_zero()).then(|| &(&x2 - &x3) / &h);
        let said = array(&x["eq5_corrected"], &format!("{path}.eq5_corrected"))?;
        let said: Vec<Option<Rational>> = said
            .iter()
            .enumerate()
            .map(|(i, r)| opt_num(r, &format!("{path}.eq5_corrected[{i}]")))
            .collect::<Result<_, _>>()?;
        if said != vec![r1.clone(), r2.clone()] {
            out.bad(
                sl.as_str(),
                format!(
                    "Eq. 5 corrected ratios are ({}, {}), the certificate says otherwise",
                    opt_text(&r1),
                    opt_text(&r2)
                ),
            );
        }
        if r1.as_ref() != Some(&t) || r2.as_ref() != Some(&t) {
            out.bad(sl.as_str(), "the corrected Eq. 5 ratios are not tan θ");
        }
        // Eq. 6 as printed.
        let eq6 = &(&x1 + &(&(&y - &h) / &t)) - &(&h * &t);
        let said6 = num(&x["eq6_x3"], &format!("{path}.eq6_x3"))?;
        if said6 != eq6 {
            out.bad(
                sl.as_str(),
                format!(
                    "Eq. 6 gives {}, the certificate says {}",
                    qs(&eq6),
                    qs(&said6)
                ),
            );
        }
        if eq6 != x3 {
            out.bad(
                sl.as_str(),
                format!(
                    "Eq. 6 ({}) differs from the model's x₃ ({})",
                    qs(&eq6),
                    qs(&x3)
                ),
            );
        }
        // Eq. 7 as printed: −(y − h)(1 + t²)/t² − h(1 + t²).
        let s2 = Rational::ONE + t.square();
        let eq7 = &(-&(&(&y - &h) * &s2) / &t.square()) - &(&h * &s2);
        let said7 = num(&x["eq7_printed"], &format!("{path}.eq7_printed"))?;
        if said7 != eq7 {
            out.bad(
                sl.as_str(),
                format!(
                    "Eq. 7 gives {}, the certificate says {}",
                    qs(&eq7),
                    qs(&said7)
                ),
            );
        }
        asserted7.push((s, eq7));
        tx.push((t, x3));
    }
    let (Some(yp), true) = (yp, tx.len() == samples.len()) else {
        return Ok(());
    };
    // Fit g(t) = t·x₃ = c₀ + c₁t + c₂t² through the first three samples.
    let g: Vec<Rational> = tx.iter().map(|(t, x)| t * x).collect();
    let t: Vec<&Rational> = tx.iter().map(|(t, _)| t).collect();
    if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
        out.bad(loc, "the first three t must be distinct");
        return Ok(());
    }
    let d01 = &(&g[1] - &g[0]) / &(t[1] - t[0]);
    let d12 = &(&g[2] - &g[1]) / &(t[2] - t[1]);
    let c2 = &(&d12 - &d01) / &(t[2] - t[0]);
    let c1 = &d01 - &(&c2 * &(t[0] + t[1]));
    let c0 = &(&g[0] - &(&c1 * t[0])) - &(&c2 * &t[0].square());
    for (s, (ts, x)) in tx.iter().enumerate().skip(3) {
        let fit = &(&(&c0 / ts) + &c1) + &(&c2 * ts);
        if &fit != x {
            out.bad(
                format!("{loc} sample {s}"),
                "the model's x₃ is not c₀/t + c₁ + c₂t here",
            );
        }
    }
    for ((s, eq7), (ts, _)) in asserted7.iter().zip(&tx) {
        let model = &(Rational::ONE + ts.square()) * &(&c2 - &(&c0 / &ts.square()));
        if &model != eq7 {
            out.bad(
                format!("{loc} sample {s}"),
                format!(
                    "the model's dx₃/dθ is {}, Eq. 7 gives {}",
                    qs(&model),
                    qs(eq7)
                ),
            );
        }
    }
    let (y, h) = (&fixed.y - &yp, &h_abs - &yp);
    let model8 = (!c2.is_zero())
        .then(|| &c0 / &c2)
        .filter(|r| r.sign() != Sign::Negative);
    let printed8 = (!h.is_zero())
        .then(|| Rational::ONE - &(&y / &h))
        .filter(|r| r.sign() != Sign::Negative);
    if !f["eq8"].is_object() {
        return Err(malformed(format!(
            "{loc}.eq8: expected {{\"model\": …, \"printed\": …}}"
        )));
    }
    let said_m = opt_num(&f["eq8"]["model"], &format!("{loc}.eq8.model"))?;
    let said_p = opt_num(&f["eq8"]["printed"], &format!("{loc}.eq8.printed"))?;
    if said_m != model8 || said_p != printed8 {
        out.bad(
            format!("{loc} eq8"),
            format!(
                "tan²θ: model {}, printed 1 − y/h {}; the certificate says {} and {}",
                opt_text(&model8),
                opt_text(&printed8),
                opt_text(&said_m),
                opt_text(&said_p)
            ),
        );
    }
    if model8 != printed8 {
        out.bad(
            format!("{loc} eq8"),
            "Eq. 8 differs from the model's critical point",
        );
    }
    out.summary.push(format!(
        "{loc}: fixed endpoint {} ({}, {}), y = {}, h = {}: Eq. 5 printed denominator 0 (undefined), corrected ratios = tan θ; Eq. 6 = model x₃ and Eq. 7 = model dx₃/dθ at {} samples (x₃ = {}/t + {} + {}·t); Eq. 8 tan²θ = {}",
        if lower { "lower" } else { "upper" }, qs(&fixed.x), qs(&fixed.y), qs(&y), qs(&h), tx.len(), qs(&c0), qs(&c1), qs(&c2), opt_text(&model8)
    ));
    Ok(())
}
