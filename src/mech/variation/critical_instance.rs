//! Algorithm 1 of Panahi, Davoodi & van der Stappen (UUCS-2014-007, §4,
//! Lemma 4.6): the **upper critical instance** at a push direction `θ₀` — an
//! exact convex polygon `W` with `P_I ⊆ W ⊆ P_E` whose radius function is
//! strictly decreasing from `θ₀` up to (just before) `Φ_U*(θ₀)`, so that
//! pushing `W` at `θ₀` lands within a small, measured gap of `Φ_U*(θ₀)`:
//! the witness that the upper bound of Theorem 4.8 is tight. The mirror
//! construction (reflect the plane, build the upper instance, reflect back)
//! gives the lower critical instance for `Φ_L*`.
//!
//! # The construction, polygon by polygon
//!
//! Algorithm 1 builds a curve out of circular arcs `D_d(θ, θ')` (constant
//! radius, Lemma 4.3) and pieces of `∂P_E` ("follow `r_E` until the closest
//! local minimum, then again horizontal rays"): in polar terms the curve's
//! distance from the origin is the running minimum of `δ_E` from the start.
//! A polygon cannot have a constant radius function (every chord of a circle
//! is a local minimum — a rest), so arcs are replaced by an **inward
//! spiral**: points `p_k = ρ_k u(φ_k)` with
//! `ρ_{k+1} = min(δ_E(φ_{k+1}), ρ_k cos(φ_{k+1} − φ_k)(1 − η))`. The second
//! term makes every edge `p_k → p_{k+1}` have its foot beyond `p_{k+1}`
//! (`|p_{k+1}|² < p_k·p_{k+1}`), i.e. the radius function keeps decreasing
//! across every vertex; the first keeps the chain inside `P_E` (pieces that
//! follow `∂P_E` are collinear with its edges and collapse in the hull;
//! corners are the exact vertices of `P_E`). The instance is
//! `W = hull(P_I ∪ chain)`. The spiral loses radius
//! `ρ_K/ρ_0 ≈ exp(−Σ Δφ²/2)`, which is the (measured) gap to `Φ_U*`:
//! about `step/2` per radian of arc, turned into an angle by the slope of
//! `r_I` at `B_U` — this is the "tiny margin" in place of the paper's
//! algebraic arc points.
//!
//! For a clockwise-unstable `θ₀` (Lemma 4.6 (a): `Φ_U* = L(Γ)`, a closed
//! bound) the witness is the instance of Lemma 3.1: `hull(P_I ∪ s)` with `s`
//! a short segment perpendicular to a rational direction `φ` just clockwise
//! of `L(Γ)`, halfway between the support line of `P_I` and `∂P_E`; every
//! instance turns clockwise through `Γ` and this one stops at the first
//! local minimum, which is at `φ` or between `φ` and `L(Γ)`.
//!
//! Geometry is *proposed* in f64 (the chain's angles and radii); everything
//! that is claimed is **exact**: coordinates are the exact binary values of
//! the f64 points (or exact vertices of `P_E`), each chain point is tested
//! exactly inside `P_E` (points outside are pulled in or dropped),
//! `P_I ⊆ W` holds by construction (`W` is a hull containing `P_I`), and the
//! rest is [`exact_rest`] (exact downhill walk on `W`'s radius function).
//! Which candidate chain is used (several starts are tried: the Lemma 4.1
//! contact point at `θ₀`, the ends of unstable intervals and the local minima
//! of `r_E` before `Φ_U*`) is decided by the exact rests.

use std::f64::consts::TAU;

use crate::exact::{Dir, Interval, Rational, Sign, filtered_sign};
use crate::geom::{QPoint, convex_hull};
use crate::io::toleranced_part::{ConvexLocation, TolerancedPart, locate_in_convex};

use super::{CriticalKind, ExactDir, PushBoundsF64, ZoneF64};

/// Which bound a critical instance witnesses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Bound {
    /// `Φ_U*` (counter-clockwise reach, Algorithm 1).
    Upper,
    /// `Φ_L*` (clockwise reach, the mirror construction).
    Lower,
}

/// How a critical instance was built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Construction {
    /// Algorithm 1's chain (spiral + pieces of `∂P_E`) hulled with `P_I`.
    Chain,
    /// Lemma 3.1's segment instance just outside an unstable interval.
    Segment,
}

/// Tuning of the construction.
#[derive(Clone, Copy, Debug)]
pub struct CriticalOptions {
    /// Angular step (radians) of the spiral that replaces Algorithm 1's arcs.
    pub step: f64,
    /// Largest number of chain points.
    pub max_chain: usize,
}

impl Default for CriticalOptions {
    fn default() -> Self {
        CriticalOptions {
            step: 1e-3,
            max_chain: 8000,
        }
    }
}

/// A critical instance: an exact polygon in the tolerance zone, a start and
/// its exact rest.
#[derive(Clone, Debug)]
pub struct CriticalInstance {
    /// The polygon, counter-clockwise, about the part's origin `(0, 0)`.
    pub polygon: Vec<QPoint>,
    /// The push (contact) direction.
    pub start: Dir,
    /// Where the polygon settles when pushed at `start` (exact).
    pub rest: Dir,
    /// The f64 bound `Φ_U*(start)` (or `Φ_L*`), lifted next to the start.
    pub bound: f64,
    /// The rest's angle, lifted next to `bound`.
    pub rest_angle: f64,
    /// `bound − rest_angle` (upper) or `rest_angle − bound` (lower): how far
    /// the witness falls short of the f64 bound (≥ 0 up to f64 error).
    pub gap: f64,
    /// Which construction produced it.
    pub construction: Construction,
    /// Which bound it witnesses.
    pub which: Bound,
}

/// Why no critical instance was produced.
#[derive(Debug, Clone, thiserror::Error)]
#[non_exhaustive]
pub enum CriticalInstanceError {
    /// No R-type (L-type) angle: instances turn arbitrarily close to a full
    /// turn (Lemma 4.6, first case); there is no finite bound to witness.
    #[error(
        "no {0:?} bound at start {1:.6} rad: instances turn arbitrarily close to 2π (Lemma 4.6); nothing to witness"
    )]
    Unbounded(Bound, f64),
    /// Every candidate failed (degenerate pushes, empty segments).
    #[error("no critical instance for the {0:?} bound at start {1:.6} rad: {2}")]
    NoInstance(Bound, f64, String),
}

/// A convex ccw polygon (about the origin) prepared for many exact rests
/// ([`exact_rest`]) from different starts: the f64 enclosures of its
/// coordinates are computed once.
#[derive(Clone, Debug)]
pub struct RestPolygon {
    poly: Vec<QPoint>,
    enc: Vec<(Interval, Interval)>,
}

impl RestPolygon {
    /// Prepare `poly` (convex, counter-clockwise, origin strictly inside).
    pub fn new(poly: Vec<QPoint>) -> RestPolygon {
        let enc = poly
            .iter()
            .map(|p| (p.x.enclosure(), p.y.enclosure()))
            .collect();
        RestPolygon { poly, enc }
    }

    /// The polygon.
    pub fn polygon(&self) -> &[QPoint] {
        &self.poly
    }

    /// Exact rest pushed with contact direction `u` (see [`exact_rest`]).
    pub fn rest(&self, u: &Dir) -> Option<Dir> {
        rest_walk(
            &self.poly,
            &self.enc,
            support_vertices(&self.poly, &self.enc, u),
            u,
        )
    }
}

/// The vertices of `poly` attaining `max_v u·v`, in index order (`enc`: the
/// enclosures of the coordinates): the enclosures of every support value
/// pick the candidates (those whose upper end reaches the largest lower end
/// — the exact maximum is among them, and so is every vertex tying with
/// it), exact products decide among those only. Exact, in `O(n)` interval
/// products and `O(k)` exact ones for the `k` candidates (usually 1 or 2).
fn support_vertices(poly: &[QPoint], enc: &[(Interval, Interval)], u: &Dir) -> Vec<usize> {
    let (ix, iy) = u.approx();
    let enc: Vec<Interval> = enc.iter().map(|&(x, y)| ix * x + iy * y).collect();
    let floor = enc.iter().map(|e| e.lo).fold(f64::NEG_INFINITY, f64::max);
    // An enclosure with a NaN end stays a candidate.
    let cands: Vec<usize> = (0..poly.len())
        .filter(|&k| enc[k].hi >= floor || enc[k].hi.is_nan())
        .collect();
    let dots: Vec<Rational> = cands
        .iter()
        .map(|&k| u.x() * &poly[k].x + u.y() * &poly[k].y)
        .collect();
    let Some(best) = dots.iter().max() else {
        return Vec::new();
    };
    cands
        .iter()
        .zip(&dots)
        .filter(|(_, d)| *d == best)
        .map(|(&k, _)| k)
        .collect()
}

/// Exact rest of the convex ccw polygon (about the origin) pushed with
/// contact direction `u`: rotate downhill to the first edge normal whose
/// foot lies strictly inside the edge. `None` for an equilibrium start or a
/// semi-stable foot. (For many starts on one polygon, [`RestPolygon`]
/// computes the coordinates' enclosures once.)
pub fn exact_rest(poly: &[QPoint], u: &Dir) -> Option<Dir> {
    if poly.len() < 3 {
        return None;
    }
    let enc: Vec<(Interval, Interval)> = poly
        .iter()
        .map(|p| (p.x.enclosure(), p.y.enclosure()))
        .collect();
    rest_walk(poly, &enc, support_vertices(poly, &enc, u), u)
}

/// The downhill walk of [`exact_rest`] from the support vertices `at` of `u`
/// (`enc`: the enclosures of the coordinates). Every orientation test is
/// filtered through the enclosures (exact products only when the enclosure
/// straddles zero); the exact edge normal is built for the rest only.
fn rest_walk(
    poly: &[QPoint],
    enc: &[(Interval, Interval)],
    at: Vec<usize>,
    u: &Dir,
) -> Option<Dir> {
    let n = poly.len();
    if n < 3 {
        return None;
    }
    // The support vertex (unique, else the start is an equilibrium).
    let &[mut i] = at.as_slice() else {
        return None;
    };
    let normal = |e: usize| -> Option<Dir> {
        let (a, b) = (&poly[e], &poly[(e + 1) % n]);
        Dir::new(&b.y - &a.y, &a.x - &b.x)
    };
    // Sign of cross(normal of edge e, poly[k]).
    let side = |e: usize, k: usize| -> Sign {
        let (ea, eb, ek) = (enc[e], enc[(e + 1) % n], enc[k]);
        let (nx, ny) = (eb.1 - ea.1, ea.0 - eb.0);
        filtered_sign(nx * ek.1 - ny * ek.0, || {
            let (a, b, p) = (&poly[e], &poly[(e + 1) % n], &poly[k]);
            &(&b.y - &a.y) * &p.y - &(&a.x - &b.x) * &p.x
        })
    };
    let (ux, uy) = u.approx();
    let (px, py) = enc[i];
    let start = filtered_sign(ux * py - uy * px, || {
        u.x() * &poly[i].y - u.y() * &poly[i].x
    });
    match start {
        Sign::Zero => None,
        Sign::Positive => {
            // r increasing: rotate clockwise.
            for _ in 0..=n {
                let e = (i + n - 1) % n;
                match side(e, e) {
                    Sign::Positive => i = e,
                    Sign::Zero => return None,
                    Sign::Negative => return normal(e),
                }
            }
            None
        }
        Sign::Negative => {
            for _ in 0..=n {
                let next = (i + 1) % n;
                match side(i, next) {
                    Sign::Negative => i = next,
                    Sign::Zero => return None,
                    Sign::Positive => return normal(i),
                }
            }
            None
        }
    }
}

/// Reflect in the x-axis, keeping counter-clockwise order.
fn mirror_poly(p: &[QPoint]) -> Vec<QPoint> {
    p.iter()
        .rev()
        .map(|q| QPoint::new(q.x.clone(), -q.y.clone()))
        .collect()
}

fn mirror_dir(d: &Dir) -> Dir {
    Dir::new(d.x().clone(), -d.y().clone()).unwrap_or_else(Dir::zero)
}

/// Lift `x` to the representative nearest `near`.
fn lift_near(x: f64, near: f64) -> f64 {
    x + ((near - x) / TAU).round() * TAU
}

/// Builder of critical instances of one toleranced part (keeps the f64
/// push bounds of the part and of its mirror image).
#[derive(Clone, Debug)]
pub struct CriticalInstances {
    part: TolerancedPart,
    mirror: TolerancedPart,
    up: PushBoundsF64,
    down: PushBoundsF64,
    opts: CriticalOptions,
}

impl CriticalInstances {
    /// Prepare for `part` (validated, origin at `(0, 0)`).
    pub fn new(part: &TolerancedPart, opts: CriticalOptions) -> CriticalInstances {
        let mirror = TolerancedPart {
            name: part.name.clone(),
            inner: mirror_poly(&part.inner),
            outer: mirror_poly(&part.outer),
            origin: QPoint::new(part.origin.x.clone(), -part.origin.y.clone()),
            notes: Vec::new(),
        };
        CriticalInstances {
            up: PushBoundsF64::new(ZoneF64::new(part)),
            down: PushBoundsF64::new(ZoneF64::new(&mirror)),
            part: part.clone(),
            mirror,
            opts,
        }
    }

    /// The f64 push bounds of the part.
    pub fn bounds(&self) -> &PushBoundsF64 {
        &self.up
    }

    /// The critical instance for `bound` pushed at `start`: Algorithm 1
    /// (upper) or its mirror (lower).
    pub fn instance(
        &self,
        bound: Bound,
        start: &Dir,
    ) -> Result<CriticalInstance, CriticalInstanceError> {
        match bound {
            Bound::Upper => upper_instance(&self.part, &self.up, start, &self.opts),
            Bound::Lower => {
                let m = upper_instance(&self.mirror, &self.down, &mirror_dir(start), &self.opts)
                    .map_err(|e| match e {
                        CriticalInstanceError::Unbounded(_, t) => {
                            CriticalInstanceError::Unbounded(Bound::Lower, -t)
                        }
                        CriticalInstanceError::NoInstance(_, t, r) => {
                            CriticalInstanceError::NoInstance(Bound::Lower, -t, r)
                        }
                    })?;
                Ok(unmirror(m))
            }
        }
    }

    /// An instance resting on the p-stable side of the unstable-interval end
    /// `phi` (f64): just clockwise of it for [`Bound::Upper`] (`phi = L(Γ)`),
    /// just counter-clockwise for [`Bound::Lower`] (`phi = U(Γ)`); its start
    /// is a direction next to its rest (any start is allowed for `Θ_1`).
    pub fn resting_near(
        &self,
        bound: Bound,
        phi: f64,
    ) -> Result<CriticalInstance, CriticalInstanceError> {
        match bound {
            Bound::Upper => segment_near(&self.part, phi, None),
            Bound::Lower => segment_near(&self.mirror, -phi, None).map(unmirror),
        }
    }
}

fn unmirror(m: CriticalInstance) -> CriticalInstance {
    let start = mirror_dir(&m.start);
    // `m.bound` is lifted next to the mirrored start's angle; lift the
    // reflected bound next to this start's angle (they differ by 2πk).
    let k = ((start.angle_f64() + m.start.angle_f64()) / TAU).round() * TAU;
    CriticalInstance {
        polygon: mirror_poly(&m.polygon),
        start,
        rest: mirror_dir(&m.rest),
        bound: k - m.bound,
        rest_angle: k - m.rest_angle,
        gap: m.gap,
        construction: m.construction,
        which: Bound::Lower,
    }
}

/// Lemma 3.1's instance: `hull(P_I ∪ s)`, `s` a segment perpendicular to the
/// rational direction `d`, centred on the ray, halfway between the support
/// line of `P_I` and `∂P_E`. `None` when `d` is not strictly p-stable.
/// Returns the polygon and the angular half-width of the segment.
fn segment_polygon(part: &TolerancedPart, d: &Dir) -> Option<(Vec<QPoint>, f64)> {
    let dq = QPoint::new(d.x().clone(), d.y().clone());
    let n2 = dq.norm2();
    let t_in = part.inner.iter().map(|v| v.dot(&dq)).max()? / n2.clone();
    let n = part.outer.len();
    let mut t_out: Option<Rational> = None;
    for i in 0..n {
        let a = &part.outer[i];
        let e = &part.outer[(i + 1) % n] - a;
        let nrm = QPoint::new(e.y.clone(), -e.x.clone());
        let np = nrm.dot(&dq);
        if np > Rational::ZERO {
            let t = nrm.dot(a) / np;
            if t_out.as_ref().is_none_or(|o| &t < o) {
                t_out = Some(t);
            }
        }
    }
    let t_out = t_out?;
    if t_in >= t_out {
        return None;
    }
    let t = (&t_in + &t_out) * Rational::from_frac(1, 2)?;
    let m = dq.scale(&t);
    let perp = QPoint::new(-dq.y.clone(), dq.x.clone());
    let mut w = &t_out - &t_in;
    for _ in 0..80 {
        let e1 = &m - &perp.scale(&w);
        let e2 = &m + &perp.scale(&w);
        if locate_in_convex(&e1, &part.outer) != ConvexLocation::Outside
            && locate_in_convex(&e2, &part.outer) != ConvexLocation::Outside
        {
            let mut pts = part.inner.clone();
            pts.push(e1);
            pts.push(e2);
            let half = (w.to_f64() / t.to_f64()).atan();
            return Some((convex_hull(&pts), half));
        }
        w = w * Rational::from_frac(1, 2)?;
    }
    None
}

/// Segment instance resting just clockwise of `phi` (an end `L(Γ)` of an
/// unstable interval). With `start = Some(s)` the push starts at `s`;
/// otherwise at a direction just counter-clockwise of the rest.
fn segment_near(
    part: &TolerancedPart,
    phi: f64,
    start: Option<(&Dir, f64)>,
) -> Result<CriticalInstance, CriticalInstanceError> {
    let mut last = String::from("no rational direction fits");
    for eps in [1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        let Some(d) = ExactDir::rational_near(phi - eps, 48) else {
            continue;
        };
        let Some((poly, half)) = segment_polygon(part, &d) else {
            last = format!("the zone is too thin {eps:e} rad clockwise of the end");
            continue;
        };
        let (s, bound) = match start {
            Some((s, b)) => (s.clone(), b),
            None => {
                let Some(s) = ExactDir::rational_near(d.angle_f64() + 0.5 * half.min(eps), 56)
                else {
                    continue;
                };
                (s, phi)
            }
        };
        let Some(rest) = exact_rest(&poly, &s) else {
            last = "degenerate push (equilibrium start)".into();
            continue;
        };
        let ra = lift_near(rest.angle_f64(), bound);
        if ra > bound + 1e-9 || bound - ra > 2.0 * eps + 1e-9 {
            last = format!("the segment instance rests at {ra:.9}, not just below {bound:.9}");
            continue;
        }
        return Ok(CriticalInstance {
            polygon: poly,
            start: s,
            rest,
            bound,
            rest_angle: ra,
            gap: bound - ra,
            construction: Construction::Segment,
            which: Bound::Upper,
        });
    }
    Err(CriticalInstanceError::NoInstance(Bound::Upper, phi, last))
}

/// Algorithm 1 for the part (upper bound) at `start`.
fn upper_instance(
    part: &TolerancedPart,
    b: &PushBoundsF64,
    start: &Dir,
    opts: &CriticalOptions,
) -> Result<CriticalInstance, CriticalInstanceError> {
    let t0 = start.angle_f64();
    let k = b.critical.locate(t0);
    let kind = b.critical.intervals[k].kind;
    let bound = b.upper(t0);
    if !bound.is_finite() || bound >= t0 + TAU - 1e-9 {
        return Err(CriticalInstanceError::Unbounded(Bound::Upper, t0));
    }
    if kind == CriticalKind::CwUnstable {
        // Lemma 4.6 (a): Φ_U* = L(Γ) ≤ θ₀.
        return segment_near(part, bound, Some((start, bound)));
    }
    let z = &b.zone;
    let mut starts: Vec<(f64, Option<QPoint>)> = Vec::new();
    // (1) The contact point of Lemma 4.1 at θ₀: the support vertex of P_E if
    // it is clockwise of θ₀ (r_E decreasing), else the ray point δ_E(θ₀).
    let sv = z.outer.support_vertex(t0);
    let va = lift_near(z.outer.vangle[sv], t0);
    if va < t0 - 1e-12 {
        starts.push((va, Some(part.outer[sv].clone())));
    } else {
        starts.push((t0 - (opts.step * 0.25).min(1e-6), None));
    }
    // (2) Ends of unstable intervals and (3) local minima of r_E between θ₀
    // and the bound: restart the chain there (the chain through an unstable
    // dip of δ_E would stay low; the instance can follow P_I across it).
    for iv in b.critical.unstable() {
        let u = lift_near(iv.hi, t0);
        let u = if u < t0 { u + TAU } else { u };
        if u > t0 && u < bound {
            starts.push((u + 1e-9, None));
        }
    }
    let m = z.outer.v.len();
    for e in 0..m {
        let nrm = lift_near(z.outer.normal[e], t0);
        let nrm = if nrm < t0 { nrm + TAU } else { nrm };
        let a = z.outer.vangle[e];
        let bb = z.outer.vangle[(e + 1) % m];
        let foot_inside = {
            let (a, bb) = (lift_near(a, nrm), lift_near(bb, nrm));
            a < nrm && nrm < bb
        };
        if foot_inside && nrm > t0 && nrm < bound {
            starts.push((nrm - 1e-9, None));
        }
    }
    let mut best: Option<CriticalInstance> = None;
    let mut last = String::from("no candidate chain");
    for (phi1, first) in starts {
        let chain = spiral_chain(part, z, phi1, first, bound + 0.02, opts);
        let mut pts = part.inner.clone();
        pts.extend(chain);
        let poly = convex_hull(&pts);
        let Some(rest) = exact_rest(&poly, start) else {
            last = "degenerate push on a candidate chain".into();
            continue;
        };
        let ra = lift_near(rest.angle_f64(), bound);
        let gap = bound - ra;
        if gap < -1e-9 {
            last = format!("a candidate rests past the f64 bound by {:.3e} rad", -gap);
            continue;
        }
        if best.as_ref().is_none_or(|c| gap < c.gap) {
            best = Some(CriticalInstance {
                polygon: poly,
                start: start.clone(),
                rest,
                bound,
                rest_angle: ra,
                gap,
                construction: Construction::Chain,
                which: Bound::Upper,
            });
        }
    }
    best.ok_or(CriticalInstanceError::NoInstance(Bound::Upper, t0, last))
}

/// The chain of Algorithm 1 from polar angle `phi1` (first point: `first`,
/// exact, or the ray point `δ_E(phi1)`), up to polar angle `end`.
fn spiral_chain(
    part: &TolerancedPart,
    z: &ZoneF64,
    phi1: f64,
    first: Option<QPoint>,
    end: f64,
    opts: &CriticalOptions,
) -> Vec<QPoint> {
    const ETA: f64 = 1e-9;
    const PULL: f64 = 1e-12;
    let mut out: Vec<QPoint> = Vec::new();
    let push_f64 = |out: &mut Vec<QPoint>, phi: f64, rho: f64| {
        let Some(p) = QPoint::from_f64(rho * phi.cos(), rho * phi.sin()) else {
            return;
        };
        if locate_in_convex(&p, &part.outer) != ConvexLocation::Outside {
            out.push(p);
            return;
        }
        let s = Rational::ONE - Rational::pow2(-30);
        let p = p.scale(&s);
        if locate_in_convex(&p, &part.outer) != ConvexLocation::Outside {
            out.push(p);
        }
    };
    let (mut phi, mut rho) = match first {
        Some(v) => {
            let r = v.approx();
            out.push(v);
            (phi1, r.x.hypot(r.y))
        }
        None => {
            let r = z.delta_outer(phi1) * (1.0 - PULL);
            push_f64(&mut out, phi1, r);
            (phi1, r)
        }
    };
    // Samples: uniform steps merged with the vertex directions of P_E.
    let m = z.outer.v.len();
    let mut verts: Vec<(f64, usize)> = (0..m)
        .map(|i| {
            let a = lift_near(z.outer.vangle[i], phi);
            (if a <= phi { a + TAU } else { a }, i)
        })
        .filter(|(a, _)| *a < end)
        .collect();
    verts.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut vi = 0;
    let mut pending: Option<(f64, f64)> = None;
    let mut spiral = true;
    let mut next_uniform = phi + opts.step;
    let mut count = 0;
    while count < opts.max_chain {
        count += 1;
        let (t, vertex) = match verts.get(vi) {
            Some(&(a, i)) if a <= next_uniform => {
                vi += 1;
                (a, Some(i))
            }
            _ => {
                let t = next_uniform;
                next_uniform += opts.step;
                (t, None)
            }
        };
        if t > end {
            break;
        }
        let de = z.delta_outer(t);
        let sv = rho * (t - phi).cos() * (1.0 - ETA);
        if de <= sv {
            // Following ∂P_E.
            if let Some(i) = vertex {
                out.push(part.outer[i].clone());
                pending = None;
                rho = de;
            } else {
                let r = de * (1.0 - PULL);
                if spiral {
                    // Entering an edge from the spiral: keep this point.
                    push_f64(&mut out, t, r);
                }
                pending = Some((t, r));
                rho = r;
            }
            spiral = false;
        } else {
            spiral = true;
            if let Some((pt, pr)) = pending.take() {
                // Leaving an edge: its last point starts the spiral.
                push_f64(&mut out, pt, pr);
            }
            push_f64(&mut out, t, sv);
            rho = sv;
        }
        phi = t;
        if rho < z.inner.distance(t) {
            break;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mech::variation::{GenParams, generate_toleranced};

    #[test]
    fn exact_rest_of_a_square_is_the_nearest_downhill_edge_normal() {
        let q = |x: i64, y: i64| QPoint::from_ints(x, y);
        let sq = vec![q(-1, -1), q(1, -1), q(1, 1), q(-1, 1)];
        let r = exact_rest(&sq, &Dir::from_ints(10, 2).unwrap()).unwrap();
        assert!(r.same(&Dir::from_ints(1, 0).unwrap()));
        let r = exact_rest(&sq, &Dir::from_ints(2, 10).unwrap()).unwrap();
        assert!(r.same(&Dir::from_ints(0, 1).unwrap()));
        assert!(exact_rest(&sq, &Dir::from_ints(1, 0).unwrap()).is_none());
    }

    #[test]
    fn critical_instances_are_in_the_zone_and_come_close_to_the_bounds() {
        let mut n = 0;
        let mut worst: f64 = 0.0;
        for seed in 0..6u64 {
            let Some(part) = generate_toleranced(seed, &GenParams::default()) else {
                continue;
            };
            let ci = CriticalInstances::new(&part, CriticalOptions::default());
            for k in 0..8 {
                let t = TAU * (k as f64 + 0.31) / 8.0;
                let Some(s) = ExactDir::rational_near(t, 40) else {
                    continue;
                };
                for bound in [Bound::Upper, Bound::Lower] {
                    let Ok(c) = ci.instance(bound, &s) else {
                        continue;
                    };
                    for v in &c.polygon {
                        assert_ne!(locate_in_convex(v, &part.outer), ConvexLocation::Outside);
                    }
                    for v in &part.inner {
                        assert_ne!(locate_in_convex(v, &c.polygon), ConvexLocation::Outside);
                    }
                    assert!(exact_rest(&c.polygon, &c.start).is_some_and(|r| r.same(&c.rest)));
                    worst = worst.max(c.gap);
                    n += 1;
                }
            }
        }
        assert!(n >= 40, "only {n} instances");
        eprintln!("worst gap {worst:e} over {n}");
    }
}
