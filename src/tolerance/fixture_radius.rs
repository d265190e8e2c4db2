//! The largest tolerance ε of a fixture design (paper §4.4): the printed
//! O(1) algorithm (untrusted, f64) and a certified bracket `[ε_lo, ε_hi]`.
//!
//! * [`paper_max_eps`]: for a given ε the paper's candidate clamp edges — the
//!   four common tangents of the two clamp-edge boxes through their extreme
//!   (lower-left, upper-right) corners, plus, at each extreme corner, the
//!   orientation of Eq. 8 when it stabs the other box — give the extreme
//!   `x₃` by Eq. 6, compared with `f₁(ε)`, `f₂(ε)`; the largest ε is found by
//!   bisection, capped by the §4.2 restrictions ([`restriction_limit`]).
//! * [`dense_max_eps`]: the same with the extremes taken over a grid of the
//!   four clamp-edge coordinates (an independent f64 estimate).
//! * [`certified_radius`]: `ε_lo` is proved for every member of `Δ(P, ε_lo)`
//!   by branch and bound on `G₊`, `G₋` whose leaves are decided by the exact
//!   line bound (the margin depends on the clamp edge only through its
//!   line; usually the whole domain is one leaf, for any n) or an interval
//!   bound ([`super::fixture_bounds`]); the proof is a `fixture-tolerance`
//!   certificate re-checked by `check::fixture_tolerance`. `ε_hi` comes with
//!   an exact member of `Δ(P, ε_hi)` on which the design is invalid, verified
//!   by the exact immobilisation test ([`super::fixture_model::immobilised`]).

use serde_json::{Value, json};

use crate::check::check_document;
use crate::exact::{RInterval, Rational};
use crate::geom::{Part, Point};
use crate::io::part_to_json;

use super::fixture_bounds::{Box4, Margin, prove};
use super::fixture_class::{ENCLOSURE_BITS, FixtureClass, Restriction, restriction_limit, to_surd};
use super::fixture_frame::Surd;
use super::fixture_model::{FixtureDesign, FixtureError, PlacedDesign, immobilised};

/// Nominal quantities in f64 (for the untrusted search only).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nominal {
    /// Half-length of the bottom edge.
    pub a: f64,
    /// Height of `v_p`.
    pub yp: f64,
    /// `v_c1 = (p, q)`.
    pub p: f64,
    /// see `p`.
    pub q: f64,
    /// `v_c2 = (r, s)`.
    pub r: f64,
    /// see `r`.
    pub s: f64,
    /// Clamp height.
    pub h: f64,
}

impl Nominal {
    /// From a placed design.
    pub fn of(pd: &PlacedDesign) -> Nominal {
        let f = &pd.frame.field;
        let v = &pd.frame.vertices;
        let n = v.len();
        let (c1, c2) = (&v[pd.vc1], &v[(pd.vc1 + 1) % n]);
        Nominal {
            a: f.approx(&v[1].x),
            yp: f.approx(&v[pd.vp].y),
            p: f.approx(&c1.x),
            q: f.approx(&c1.y),
            r: f.approx(&c2.x),
            s: f.approx(&c2.y),
            h: pd.design.height.to_f64(),
        }
    }

    /// `x₃` of the edge `(p, q)–(r, s)` with segment height `yp`.
    pub fn x3(&self, p: f64, q: f64, r: f64, s: f64, yp: f64) -> Option<f64> {
        let (u, w) = (p - r, s - q);
        (u > 0.0 && w > 0.0).then(|| p - (self.h - q) * u / w - (w / u) * (self.h - yp))
    }
}

/// A candidate clamp edge of the paper's algorithm: a line through `corner`
/// with slope `−t`, and a point of it in the other box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    /// `x₃` by Eq. 6.
    pub x3: f64,
    /// Lower endpoint `v_c1`.
    pub c1: (f64, f64),
    /// Upper endpoint `v_c2`.
    pub c2: (f64, f64),
    /// Segment height used.
    pub yp: f64,
    /// `"tangent"` or `"eq8"`.
    pub kind: &'static str,
}

fn eq6(x1: f64, y: f64, h: f64, t: f64) -> f64 {
    x1 + (y - h) / t - h * t
}

/// The paper's candidates at `eps` for segment height `yp`.
pub fn paper_candidates(nom: &Nominal, eps: f64, yp: f64) -> Vec<Candidate> {
    let b1 = [(nom.p - eps, nom.q - eps), (nom.p + eps, nom.q + eps)];
    let b2 = [(nom.r - eps, nom.s - eps), (nom.r + eps, nom.s + eps)];
    let h = nom.h - yp;
    let mut out = Vec::new();
    for &c1 in &b1 {
        for &c2 in &b2 {
            let t = (c2.1 - c1.1) / (c1.0 - c2.0);
            if t > 0.0 && t.is_finite() {
                let x3 = eq6(c1.0, c1.1 - yp, h, t);
                out.push(Candidate {
                    x3,
                    c1,
                    c2,
                    yp,
                    kind: "tangent",
                });
            }
        }
    }
    // Eq. 8 at each extreme corner, if the line stabs the other box.
    let stab = |corner: (f64, f64), t: f64, lo: (f64, f64), hi: (f64, f64)| -> Option<(f64, f64)> {
        // Y(X) = corner.y − t (X − corner.x) over X ∈ [lo.x, hi.x].
        let ya = corner.1 - t * (lo.0 - corner.0);
        let yb = corner.1 - t * (hi.0 - corner.0);
        let (ymin, ymax) = (ya.min(yb), ya.max(yb));
        let (l, u) = (ymin.max(lo.1), ymax.min(hi.1));
        (l <= u).then(|| {
            let y = 0.5 * (l + u);
            (corner.0 - (y - corner.1) / t, y)
        })
    };
    for (corners, other, lower) in [(&b1, &b2, true), (&b2, &b1, false)] {
        for &c in corners.iter() {
            let y = c.1 - yp;
            if h == 0.0 {
                continue;
            }
            let rad = 1.0 - y / h;
            if rad < 0.0 {
                continue;
            }
            let t = rad.sqrt();
            if t <= 0.0 {
                continue;
            }
            if let Some(o) = stab(c, t, other[0], other[1]) {
                let x3 = eq6(c.0, y, h, t);
                let (c1, c2) = if lower { (c, o) } else { (o, c) };
                out.push(Candidate {
                    x3,
                    c1,
                    c2,
                    yp,
                    kind: "eq8",
                });
            }
        }
    }
    out
}

/// Extreme `x₃` at `eps`: `(min over yp − ε, max over yp + ε)` with the
/// configurations, from the paper's candidates or a grid.
fn extremes(nom: &Nominal, eps: f64, dense: bool) -> Option<(Candidate, Candidate)> {
    let lo = gather(nom, eps, nom.yp - eps, dense);
    let hi = gather(nom, eps, nom.yp + eps, dense);
    let min = lo.into_iter().min_by(|a, b| a.x3.total_cmp(&b.x3))?;
    let max = hi.into_iter().max_by(|a, b| a.x3.total_cmp(&b.x3))?;
    Some((min, max))
}

fn gather(nom: &Nominal, eps: f64, yp: f64, dense: bool) -> Vec<Candidate> {
    if !dense {
        return paper_candidates(nom, eps, yp);
    }
    const K: usize = 7;
    let lv = |c: f64, i: usize| c - eps + 2.0 * eps * i as f64 / (K - 1) as f64;
    let mut out = Vec::new();
    for i in 0..K {
        for j in 0..K {
            for k in 0..K {
                for l in 0..K {
                    let (p, q, r, s) = (lv(nom.p, i), lv(nom.q, j), lv(nom.r, k), lv(nom.s, l));
                    if let Some(x3) = nom.x3(p, q, r, s, yp) {
                        out.push(Candidate {
                            x3,
                            c1: (p, q),
                            c2: (r, s),
                            yp,
                            kind: "grid",
                        });
                    }
                }
            }
        }
    }
    out
}

fn valid_at(nom: &Nominal, eps: f64, dense: bool) -> bool {
    match extremes(nom, eps, dense) {
        Some((mn, mx)) => mn.x3 > -(nom.a - eps) && mx.x3 < nom.a - eps,
        None => false,
    }
}

/// What limits ε.
#[derive(Clone, Debug, PartialEq)]
pub enum Bound {
    /// The clamp normal reaches `f₁` (`"f1"`) or `f₂` (`"f2"`).
    Fixture(&'static str),
    /// A §4.2 restriction.
    Restriction(Restriction),
}

/// An untrusted (f64) largest ε.
#[derive(Clone, Debug, PartialEq)]
pub struct EpsEstimate {
    /// The value.
    pub eps: f64,
    /// What binds.
    pub bound: Bound,
}

fn max_eps(pd: &PlacedDesign, dense: bool) -> EpsEstimate {
    let nom = Nominal::of(pd);
    let (lim, restriction) = restriction_limit(pd);
    let top = pd.frame.field.approx(&lim) * (1.0 - 1e-12);
    if valid_at(&nom, top, dense) || !valid_at(&nom, 0.0, dense) && top <= 0.0 {
        return EpsEstimate {
            eps: top.max(0.0),
            bound: Bound::Restriction(restriction),
        };
    }
    let (mut lo, mut hi) = (0.0, top);
    for _ in 0..70 {
        let m = 0.5 * (lo + hi);
        if valid_at(&nom, m, dense) {
            lo = m
        } else {
            hi = m
        }
    }
    let side = match extremes(&nom, hi, dense) {
        Some((mn, _)) if mn.x3 <= -(nom.a - hi) => "f1",
        _ => "f2",
    };
    EpsEstimate {
        eps: lo,
        bound: Bound::Fixture(side),
    }
}

/// The paper's O(1) algorithm (§4.4) with bisection on ε, as printed.
pub fn paper_max_eps(pd: &PlacedDesign) -> EpsEstimate {
    max_eps(pd, false)
}

/// The same with the extremes over a 7⁴ grid (independent f64 estimate).
pub fn dense_max_eps(pd: &PlacedDesign) -> EpsEstimate {
    max_eps(pd, true)
}

/// How the `ε_hi` member defeats the design.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Defeat {
    /// Loaded as designed but not immobilised.
    NotImmobilised,
    /// The clamp touches another edge (fixture index).
    ClampEdgeChanges(usize),
    /// The contact vertex changes (leaves the §4.2 restricted class).
    ContactVertexChanges,
    /// Loading fails (clamp at a vertex or misses).
    LoadFails,
}

/// The certified bracket.
#[derive(Clone, Debug)]
pub struct CertifiedRadius {
    /// The design.
    pub placed: PlacedDesign,
    /// Paper-style ε (f64).
    pub paper: EpsEstimate,
    /// Dense-grid ε (f64).
    pub dense: EpsEstimate,
    /// Restriction limit (approximate) and which one.
    pub restriction: (f64, Restriction),
    /// Certified lower bound.
    pub eps_lo: Rational,
    /// The `fixture-tolerance` certificate proving `eps_lo`.
    pub certificate: Value,
    /// Upper bound with its exact failing member (fixture frame), if found.
    pub eps_hi: Option<(Rational, Vec<Point<Rational>>, Defeat)>,
}

/// The rational enclosure of a surd at [`ENCLOSURE_BITS`].
fn enc(pd: &PlacedDesign, x: &Surd) -> RInterval {
    pd.frame.field.enclosure(x, ENCLOSURE_BITS)
}

/// The proof domain and the two margins at `eps` (as the checker derives them).
pub fn proof_setup(pd: &PlacedDesign, eps: &Rational) -> (Box4, Margin, Margin) {
    let v = &pd.frame.vertices;
    let n = v.len();
    let (c1, c2) = (&v[pd.vc1], &v[(pd.vc1 + 1) % n]);
    let widen = |x: &Surd| {
        let e = enc(pd, x);
        RInterval::spanning(&e.lo - eps, &e.hi + eps)
    };
    let domain = [widen(&c1.x), widen(&c1.y), widen(&c2.x), widen(&c2.y)];
    let a = &enc(pd, &v[1].x).lo - eps;
    let yp = enc(pd, &v[pd.vp].y);
    let h = pd.design.height.clone();
    let plus = Margin {
        sigma: 1,
        a: a.clone(),
        c: &h - &(&yp.lo - eps),
        h: h.clone(),
    };
    let minus = Margin {
        sigma: -1,
        a,
        c: &h - &(&yp.hi + eps),
        h,
    };
    (domain, plus, minus)
}

/// The `fixture-tolerance` certificate for `eps`, if the branch and bound
/// closes within `max_nodes` nodes per margin.
pub fn prove_eps(
    part: &Part,
    pd: &PlacedDesign,
    eps: &Rational,
    max_nodes: usize,
) -> Option<Value> {
    let (lim, _) = restriction_limit(pd);
    if !pd.frame.field.lt(&Surd::rational(eps.clone()), &lim) {
        return None;
    }
    let (domain, plus, minus) = proof_setup(pd, eps);
    let tp = prove(&plus, &domain, max_nodes)?;
    let tm = prove(&minus, &domain, max_nodes)?;
    Some(json!({
        "format": crate::io::certificate_file::CERTIFICATE_FORMAT,
        "version": 1,
        "kind": "fixture-tolerance",
        "part": part_to_json(part),
        "design": {
            "bottom_edge": pd.design.bottom_edge,
            "clamp_edge": pd.design.clamp_edge,
            "height": pd.design.height.to_exact_string(),
        },
        "epsilon": eps.to_exact_string(),
        "epsilon_f64": eps.to_f64(),
        "enclosure_bits": ENCLOSURE_BITS,
        "claim": "every strictly convex P' with every vertex in the square of half-side epsilon about its nominal vertex (fixture frame of bottom_edge) is immobilised by the design, with the clamp on clamp_edge and the same contact vertex",
        "cover_x3_above_f1": tp,
        "cover_x3_below_f2": tm,
    }))
}

/// The relative steps `2^-k` below / above the f64 estimate at which `ε_lo`
/// is attempted and `ε_hi` searched, closest first.
const EPS_STEPS: [i32; 8] = [20, 14, 11, 8, 5, 3, 2, 1];

fn dyadic_down(x: f64) -> Option<Rational> {
    Rational::from_f64(x).map(|r| r.floor_dyadic(24))
}

fn dyadic_up(x: f64) -> Option<Rational> {
    Rational::from_f64(x).map(|r| r.ceil_dyadic(24))
}

/// Compute the certified bracket for a design.
pub fn certified_radius(
    part: &Part,
    design: &FixtureDesign,
) -> Result<CertifiedRadius, FixtureError> {
    let pd = PlacedDesign::new(part, design)?;
    let paper = paper_max_eps(&pd);
    let dense = dense_max_eps(&pd);
    let (lim, restriction) = restriction_limit(&pd);
    let lim_f = pd.frame.field.approx(&lim);
    let reference = paper.eps.min(dense.eps);
    if reference <= 0.0 {
        return Err(FixtureError::Tolerance(format!(
            "the design does not immobilise the nominal part with any positive tolerance (estimated ε = {reference:.3e})"
        )));
    }
    // Each attempt is cheap: on a box where the signs of ∂x₃/∂p, ∂x₃/∂q are
    // definite the line bound decides exactly (usually the whole domain is
    // one leaf), and a failing box ends the attempt at once.
    let mut proved = None;
    for k in EPS_STEPS {
        let target = reference * (1.0 - (0.5f64).powi(k));
        let Some(eps) = dyadic_down(target) else {
            continue;
        };
        if eps <= Rational::ZERO {
            continue;
        }
        if let Some(cert) = prove_eps(part, &pd, &eps, 60_000) {
            proved = Some((eps, cert));
            break;
        }
    }
    let Some((eps_lo, certificate)) = proved else {
        return Err(FixtureError::Tolerance(
            "not certified: the branch and bound did not close within its budget even at ε = ε_est/2".into(),
        ));
    };
    // The trusted checker must accept what we return.
    match check_document(&certificate) {
        Ok(r) if r.is_valid() => {}
        Ok(r) => {
            return Err(FixtureError::Tolerance(format!(
                "not certified: the checker rejected the proof: {:?}",
                r.violations.first()
            )));
        }
        Err(e) => return Err(FixtureError::Tolerance(format!("not certified: {e}"))),
    }
    let bound_is_restriction = matches!(
        (&paper.bound, &dense.bound),
        (Bound::Restriction(_), _) | (_, Bound::Restriction(_))
    ) && reference >= lim_f * (1.0 - 1e-9);
    let mut eps_hi = None;
    for k in EPS_STEPS {
        let e = reference * (1.0 + (0.5f64).powi(k));
        let Some(eh) = dyadic_up(e) else { continue };
        let cand = if bound_is_restriction {
            restriction_witness(&pd, &eh, &restriction)
        } else {
            fixture_witness(&pd, &eh)
        };
        if let Some((member, defeat)) = cand {
            eps_hi = Some((eh, member, defeat));
            break;
        }
    }
    Ok(CertifiedRadius {
        placed: pd,
        paper,
        dense,
        restriction: (lim_f, restriction),
        eps_lo,
        certificate,
        eps_hi,
    })
}

/// A nominal-ish exact member of `Δ(P, eps)`: every vertex at the rational
/// lower end of its enclosure (inside the square), bottom at `a`.
fn base_member(pd: &PlacedDesign) -> Vec<Point<Rational>> {
    let v = &pd.frame.vertices;
    let a = enc(pd, &v[1].x).lo;
    let mut out = vec![
        Point::new(-&a, Rational::ZERO),
        Point::new(a, Rational::ZERO),
    ];
    for p in &v[2..] {
        out.push(Point::new(enc(pd, &p.x).lo, enc(pd, &p.y).lo));
    }
    out
}

/// Put the rational `x` (from f64) into `[c − eps, c + eps]` exactly.
fn into_box(pd: &PlacedDesign, c: &Surd, eps: &Rational, x: f64) -> Rational {
    let e = enc(pd, c);
    let lo = &e.hi - eps;
    let hi = &e.lo + eps;
    let r = Rational::from_f64(x).unwrap_or_else(|| e.lo.clone());
    if r < lo {
        lo
    } else if r > hi {
        hi
    } else {
        r
    }
}

/// Judge a member: the design is defeated if it is not immobilised, the
/// clamp lands on another edge, or `v_p` changes.
pub fn defeat_of(pd: &PlacedDesign, member: &[Point<Rational>]) -> Option<Defeat> {
    let f = super::fixture_frame::SurdField::rationals();
    let v = to_surd(member);
    match immobilised(&f, &v, &pd.height) {
        Err(_) => Some(Defeat::LoadFails),
        Ok((ok, l)) => {
            if l.clamp_edge != pd.vc1 {
                Some(Defeat::ClampEdgeChanges(l.clamp_edge))
            } else if l.contact != super::fixture_model::Leftmost::Vertex(pd.vp) {
                Some(Defeat::ContactVertexChanges)
            } else if !ok {
                Some(Defeat::NotImmobilised)
            } else {
                None
            }
        }
    }
}

fn fixture_witness(pd: &PlacedDesign, eps: &Rational) -> Option<(Vec<Point<Rational>>, Defeat)> {
    let nom = Nominal::of(pd);
    let ef = eps.to_f64();
    let class = FixtureClass::new(pd, eps.clone())?;
    let v = &pd.frame.vertices;
    let n = v.len();
    let mut cands: Vec<(Candidate, bool)> = Vec::new();
    for dense in [false, true] {
        if let Some((mn, mx)) = extremes(&nom, ef, dense) {
            cands.push((mn, true));
            cands.push((mx, false));
        }
    }
    for (c, low_side) in cands {
        let mut m = base_member(pd);
        // a' = a − eps (rational, inside): enclosure hi − eps.
        let a = &enc(pd, &v[1].x).hi - eps;
        m[0] = Point::new(-&a, Rational::ZERO);
        m[1] = Point::new(a, Rational::ZERO);
        let ypv = &v[pd.vp].y;
        let yp = if low_side {
            &enc(pd, ypv).hi - eps
        } else {
            &enc(pd, ypv).lo + eps
        };
        m[pd.vp].y = yp;
        let (i1, i2) = (pd.vc1, (pd.vc1 + 1) % n);
        m[i1] = Point::new(
            into_box(pd, &v[i1].x, eps, c.c1.0),
            into_box(pd, &v[i1].y, eps, c.c1.1),
        );
        m[i2] = Point::new(
            into_box(pd, &v[i2].x, eps, c.c2.0),
            into_box(pd, &v[i2].y, eps, c.c2.1),
        );
        if class.member(&m).is_err() {
            continue;
        }
        if let Some(d) = defeat_of(pd, &m) {
            return Some((m, d));
        }
    }
    None
}

fn restriction_witness(
    pd: &PlacedDesign,
    eps: &Rational,
    r: &Restriction,
) -> Option<(Vec<Point<Rational>>, Defeat)> {
    let class = FixtureClass::new(pd, eps.clone())?;
    let v = &pd.frame.vertices;
    let n = v.len();
    let mut m = base_member(pd);
    let (i1, i2) = (pd.vc1, (pd.vc1 + 1) % n);
    let up = |x: &Surd| &enc(pd, x).lo + eps;
    let down = |x: &Surd| &enc(pd, x).hi - eps;
    match r {
        Restriction::ClampEdgeLower => m[i1].y = up(&v[i1].y),
        Restriction::ClampEdgeUpper => m[i2].y = down(&v[i2].y),
        Restriction::ClampEdgeNormal => {
            m[i1].x = down(&v[i1].x);
            m[i2].x = up(&v[i2].x);
        }
        Restriction::ContactAboveBottom => m[pd.vp].y = down(&v[pd.vp].y),
        Restriction::ContactVertex(w) => {
            m[pd.vp].x = up(&v[pd.vp].x);
            if *w <= 1 {
                let a = &enc(pd, &v[1].x).lo + eps;
                m[0] = Point::new(-&a, Rational::ZERO);
                m[1] = Point::new(a, Rational::ZERO);
            } else {
                m[*w].x = down(&v[*w].x);
            }
        }
    }
    class.member(&m).ok()?;
    defeat_of(pd, &m).map(|d| (m, d))
}
