//! The f64 fast path of the locus algorithm. **Untrusted**: nothing here
//! decides anything on the exact path; the tests compare it with the exact
//! path.
//!
//! # Algorithm (per direction `u`)
//!
//! With `t = ⟨u, p⟩`, `F(x) = ∫_{P*[x]} (t − x)` and `A(x) = area(P*[x])`,
//! `F′ = −A` and `F″ = δ_Q ≥ 0` (see
//! [`super::largest_displacement`](mod@super::largest_displacement)): `F` is
//! convex and strictly decreasing, and its Newton step from `x` is
//! `x + F(x)/A(x) = X_c(P*[x])`. So Newton's method on `F` is the
//! fixed-point iteration `x ← X_c(P*[x])`, started at `x_0 = t(c(P_I))`
//! where `F ≥ 0` (Lemma 1): on a convex decreasing function it increases
//! monotonically to the root `m` without overshooting, and it converges
//! quadratically because `G′(m) = δ_Q(m)·F(m)/A(m)² = 0`. Each step is one
//! `O(n)` pass over the edges (no sort): by Green's theorem in the rotated
//! frame `(t, s)`, `s = cross(u, p)`, with potentials that vanish on the
//! cutting line `t = x` (`e = t − x`; `Φ = e` for the area, `e²/2` for
//! `∫ e`, `e·s` for `∫ s`), the integrals over `P_I ∩ {t ≤ x}` and
//! `P_E ∩ {t ≥ x}` are sums over the kept parts of their boundary edges
//! only — the cut segment contributes nothing. A pass also yields the
//! centroid of `P*[x]` (the witness). Typically 3–5 passes (the last one is
//! skipped when the quadratic rate predicts a step far below the tolerance); if the
//! iteration has not converged after [`MAX_FIXED_POINT_STEPS`] the sweep
//! below is used.
//!
//! The sweep ([`FastPair::largest_displacement_sweep`], kept as a second,
//! independent f64 path) is the same algorithm as [`super::minmax`] in
//! floating point, `O(n log n)` per direction: one sort of the vertex
//! projections, difference arrays and prefix sums over the pieces, a
//! safeguarded Newton step on one piece. Its sort dominates at large `n`
//! (it is what made the 64-direction locus cost ~0.25 s at n = 10 000 on
//! the shared machine), which is why the default path does not sort.
//!
//! # Numerics
//!
//! Coordinates are taken relative to the centroid of `P_I` (so functional
//! values are `O(D)`, `D` the size of `P_E`). In the sweep an edge nearly
//! parallel to the level lines has a huge slope `ds/dt` that is added to
//! the prefix sums at one vertex and removed at another; the difference
//! arrays and prefix sums are kept in double-double (error-free `TwoSum`),
//! so the removal is exact to `O(ε²)`. The Green sums of the fixed-point
//! path have no such slopes (they integrate along `s`); their rounding error
//! is `O(ε·Σ|Δs|·D²)`, so `m` is off by `O(ε·perimeter·D²/area(P_I))`. The
//! tests check `|m_f64 − m| ≤ 4·n·ε·D·(area(P_E)/area(P_I))` with `D` the
//! extent of `P_E` in units of the functional `⟨u, ·⟩`.

use rayon::prelude::*;

use crate::geom::{
    HalfPlane, Point, Region, Ring, area_centroid, clip_region, clip_ring, convex_hull,
};

use super::error::LocusError;

/// Largest number of fixed-point (Newton) passes before the f64 path falls
/// back to the sweep.
pub const MAX_FIXED_POINT_STEPS: usize = 100;

/// `a + b` as an unevaluated sum (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s, err)
}

/// A double-double accumulator.
#[derive(Clone, Copy, Debug, Default)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.hi, x);
        let (h, l) = two_sum(s, e + self.lo);
        self.hi = h;
        self.lo = l;
    }
    fn add_dd(&mut self, x: Dd) {
        self.add(x.hi);
        self.add(x.lo);
    }
    fn value(self) -> f64 {
        self.hi + self.lo
    }
}

/// A pair prepared for the fast path: rings with sweep weights, in
/// coordinates relative to the centroid of `P_I`.
#[derive(Clone, Debug)]
pub struct FastPair {
    /// Rings (relative coordinates) with weight `±1`: `+1` when the ring
    /// counts positively in `δ_Q = δ_E − δ_I` with its given orientation.
    rings: Vec<(Vec<Point<f64>>, f64)>,
    /// The reference point (centroid of `P_I`).
    origin: Point<f64>,
    /// Every ring's vertices (relative coordinates), `P_E`'s then `P_I`'s.
    pts: Vec<Point<f64>>,
    /// Per ring: `pts[start..end]`, orientation weight `±1` (`+1` when the
    /// region is on the left), and `true` for `P_I` (kept below the cut).
    ring_ranges: Vec<(usize, usize, f64, bool)>,
    inner: Region<f64>,
    outer: Region<f64>,
    inner_area: f64,
    outer_area: f64,
}

fn signed_area(r: &[Point<f64>]) -> f64 {
    crate::geom::twice_signed_area(r) * 0.5
}

fn check_region(r: &Region<f64>, name: &'static str) -> Result<(), LocusError> {
    let rings = std::iter::once((Ring::Outline, &r.outline))
        .chain(r.holes.iter().enumerate().map(|(k, h)| (Ring::Hole(k), h)));
    for (ring, pts) in rings {
        for (vertex, p) in pts.iter().enumerate() {
            if !p.x.is_finite() || !p.y.is_finite() {
                return Err(LocusError::NotFinite {
                    region: name,
                    ring,
                    vertex,
                });
            }
        }
        if pts.len() < 3 || signed_area(pts) == 0.0 {
            return Err(LocusError::Degenerate {
                what: format!("{name} {ring} has fewer than 3 vertices or zero area"),
            });
        }
    }
    Ok(())
}

impl FastPair {
    /// Prepare `P_I ⊆ P_E` (f64; containment is assumed, not checked: use
    /// the exact [`TolerancePair`](super::TolerancePair) for that). Ring
    /// orientations may be arbitrary.
    pub fn new(inner: &Region<f64>, outer: &Region<f64>) -> Result<FastPair, LocusError> {
        check_region(inner, "inner")?;
        check_region(outer, "outer")?;
        let (inner_area, origin) = area_centroid(inner).ok_or_else(|| LocusError::Degenerate {
            what: "inner region has no positive area".into(),
        })?;
        let (outer_area, _) = area_centroid(outer).ok_or_else(|| LocusError::Degenerate {
            what: "outer region has no positive area".into(),
        })?;
        let rel = |r: &[Point<f64>]| -> Vec<Point<f64>> {
            r.iter()
                .map(|p| Point::new(p.x - origin.x, p.y - origin.y))
                .collect()
        };
        let mut rings = Vec::new();
        let mut pts = Vec::new();
        let mut ring_ranges = Vec::new();
        for (region, w) in [(outer, 1.0), (inner, -1.0)] {
            let left = if signed_area(&region.outline) > 0.0 {
                1.0
            } else {
                -1.0
            };
            let mut push = |r: Vec<Point<f64>>, left: f64| {
                let start = pts.len();
                pts.extend(r.iter().cloned());
                ring_ranges.push((start, pts.len(), left, w < 0.0));
                rings.push((r, w * left));
            };
            push(rel(&region.outline), left);
            for h in &region.holes {
                let left = if signed_area(h) < 0.0 { 1.0 } else { -1.0 };
                push(rel(h), left);
            }
        }
        Ok(FastPair {
            rings,
            origin,
            pts,
            ring_ranges,
            inner: inner.clone(),
            outer: outer.clone(),
            inner_area,
            outer_area,
        })
    }

    /// Area of `P_I`.
    pub fn inner_area(&self) -> f64 {
        self.inner_area
    }

    /// Area of `P_E`.
    pub fn outer_area(&self) -> f64 {
        self.outer_area
    }

    /// The largest displacement `m` for direction `u` (any nonzero vector;
    /// the functional `⟨u, p⟩` is used as is), by the fixed-point iteration
    /// (see the [module docs](self)).
    pub fn largest_displacement(&self, u: Point<f64>) -> Result<f64, LocusError> {
        self.largest_displacement_and_witness(u).map(|(m, _)| m)
    }

    /// `m` and the centroid of `P*[m]` (absolute coordinates) by the
    /// fixed-point iteration, falling back to the sweep and clipping.
    pub fn largest_displacement_and_witness(
        &self,
        u: Point<f64>,
    ) -> Result<(f64, Option<Point<f64>>), LocusError> {
        let n2 = u.x * u.x + u.y * u.y;
        if !(n2 > 0.0 && n2.is_finite()) {
            return Err(LocusError::Degenerate {
                what: "zero or non-finite direction".into(),
            });
        }
        let ts: Vec<(f64, f64)> = self
            .pts
            .iter()
            .map(|p| (u.x * p.x + u.y * p.y, u.x * p.y - u.y * p.x))
            .collect();
        let (lo, hi) = ts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
            (a.0.min(p.0), a.1.max(p.0))
        });
        let shift = u.x * self.origin.x + u.y * self.origin.y;
        let extent = hi - lo;
        let mut x = 0.0;
        let mut prev_step = f64::INFINITY;
        for pass in 0..MAX_FIXED_POINT_STEPS {
            let (a, ie, is) = self.green_sums(&ts, x);
            if !(a > 0.0 && a.is_finite()) {
                break;
            }
            let step = ie / a;
            let tol = 4.0 * f64::EPSILON * (x.abs() + extent);
            // Quadratic convergence: the next step would be about
            // C·step² with C ≈ step/prev_step²; stop a pass early when that
            // is far below the tolerance, once the steps visibly contract
            // (from the third pass on, each step < 1/1024 of the previous).
            // The witness is P*[x] itself, whose centroid projects to
            // x + step = X_c(P*[x]).
            let ratio = step / prev_step;
            let early = pass >= 2 && (0.0..1.0 / 1024.0).contains(&ratio) && {
                let predicted = step * ratio * ratio;
                predicted.is_finite() && 16.0 * predicted <= tol
            };
            if step <= tol || early {
                let (tb, sb) = (x + step, is / a);
                let c = Point::new(
                    (tb * u.x - sb * u.y) / n2 + self.origin.x,
                    (tb * u.y + sb * u.x) / n2 + self.origin.y,
                );
                return Ok((x + step.max(0.0) + shift, Some(c)));
            }
            x += step;
            prev_step = step;
        }
        let m = self.largest_displacement_sweep(u.clone())?;
        Ok((m, self.minmax_centroid(u, m)))
    }

    /// `(A, ∫ e, ∫ s)` of `P*[x]` in the `(t, s)` frame (all scaled by
    /// `|u|²`, which cancels in every ratio), `e = t − x`: Green sums over
    /// the kept parts of the boundary edges (see the [module docs](self)).
    fn green_sums(&self, ts: &[(f64, f64)], x: f64) -> (f64, f64, f64) {
        let (mut a, mut ie, mut is) = (0.0, 0.0, 0.0);
        for &(start, end, w, below) in &self.ring_ranges {
            let Some(ring) = ts.get(start..end) else {
                continue;
            };
            let (ra, re, rs) = ring_green_sums(ring, x, if below { 1.0 } else { -1.0 });
            a += w * ra * 0.5;
            ie += w * re / 6.0;
            is += w * rs / 6.0;
        }
        (a, ie, is)
    }

    /// The largest displacement `m` for direction `u` by the `O(n log n)`
    /// sweep (sort, difference arrays, prefix sums; see the [module
    /// docs](self)).
    pub fn largest_displacement_sweep(&self, u: Point<f64>) -> Result<f64, LocusError> {
        let n2 = u.x * u.x + u.y * u.y;
        if !(n2 > 0.0 && n2.is_finite()) {
            return Err(LocusError::Degenerate {
                what: "zero or non-finite direction".into(),
            });
        }
        let total: usize = self.rings.iter().map(|(r, _)| r.len()).sum();
        let mut t = Vec::with_capacity(total);
        let mut s = Vec::with_capacity(total);
        for (r, _) in &self.rings {
            for p in r {
                t.push(u.x * p.x + u.y * p.y);
                s.push(u.x * p.y - u.y * p.x);
            }
        }
        // Sort (key, index) pairs contiguously; total_cmp orders the bits
        // of finite values like the values.
        let mut order: Vec<(f64, u32)> =
            t.iter().enumerate().map(|(i, &v)| (v, i as u32)).collect();
        order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let mut rank = vec![0usize; total];
        let mut breaks: Vec<f64> = Vec::with_capacity(total);
        for &(v, i) in &order {
            if breaks.last() != Some(&v) {
                breaks.push(v);
            }
            if let Some(r) = rank.get_mut(i as usize) {
                *r = breaks.len() - 1;
            }
        }
        let nb = breaks.len();
        if nb < 2 {
            return Err(LocusError::Degenerate {
                what: "all vertices project to one value".into(),
            });
        }
        let mut da = vec![Dd::default(); nb];
        let mut db = vec![Dd::default(); nb];
        let mut base = 0;
        for (r, w) in &self.rings {
            let k = r.len();
            for i in 0..k {
                let (a, b) = (base + i, base + (i + 1) % k);
                let (ra, rb) = (rank[a], rank[b]);
                if ra == rb {
                    continue;
                }
                let dt = t[b] - t[a];
                let c1 = (s[b] - s[a]) / dt;
                let c0 = s[a] - c1 * t[a];
                let kappa = if dt < 0.0 { *w } else { -*w };
                let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
                da[lo].add(kappa * c0);
                db[lo].add(kappa * c1);
                da[hi].add(-kappa * c0);
                db[hi].add(-kappa * c1);
            }
            base += k;
        }
        // Density at both ends of each piece.
        let mut dens: Vec<(f64, f64)> = Vec::with_capacity(nb - 1);
        let (mut al, mut be) = (Dd::default(), Dd::default());
        for j in 0..nb - 1 {
            al.add_dd(da[j]);
            be.add_dd(db[j]);
            let (a, b) = (al.value(), be.value());
            let (lo, hi) = (breaks[j], breaks[j + 1]);
            let d_lo = ((a + b * lo) / n2).max(0.0);
            let d_hi = ((a + b * hi) / n2).max(0.0);
            dens.push((d_lo, d_hi));
        }
        // A, M at every breakpoint, from the top (P_I, centroid at 0).
        let mut area = vec![0.0; nb];
        let mut moment = vec![0.0; nb];
        let (mut a_acc, mut m_acc) = (
            Dd {
                hi: self.inner_area,
                lo: 0.0,
            },
            Dd::default(),
        );
        area[nb - 1] = self.inner_area;
        for j in (0..nb - 1).rev() {
            let (lo, hi) = (breaks[j], breaks[j + 1]);
            let (d_lo, d_hi) = dens[j];
            let w = hi - lo;
            a_acc.add(0.5 * (d_lo + d_hi) * w);
            let mid = 0.5 * (lo + hi);
            m_acc.add(w / 6.0 * (lo * d_lo + 2.0 * mid * (d_lo + d_hi) + hi * d_hi));
            area[j] = a_acc.value();
            moment[j] = m_acc.value();
        }
        let f = |j: usize| moment[j] - breaks[j] * area[j];
        let shift = u.x * self.origin.x + u.y * self.origin.y;
        let Some(j) = (0..nb - 1).find(|&j| f(j + 1) <= 0.0) else {
            return Ok(breaks[nb - 1] + shift);
        };
        // Solve on piece j with h = hi − x ∈ [0, w]: g(h) = F(hi − h), increasing.
        let (lo, hi) = (breaks[j], breaks[j + 1]);
        let (d_lo, d_hi) = dens[j];
        let w = hi - lo;
        let beta = if w > 0.0 { (d_hi - d_lo) / w } else { 0.0 };
        let (a_hi, m_hi) = (area[j + 1], moment[j + 1]);
        let g = |h: f64| -> (f64, f64) {
            let a = a_hi + d_hi * h - beta * h * h * 0.5;
            let m =
                m_hi + hi * d_hi * h - (hi * beta + d_hi) * h * h * 0.5 + beta * h * h * h / 3.0;
            (m - (hi - h) * a, a)
        };
        let (mut l, mut r) = (0.0, w);
        let mut h = 0.5 * w;
        let tol = 4.0 * f64::EPSILON * (hi.abs() + w);
        for _ in 0..200 {
            let (gv, gd) = g(h);
            if gv == 0.0 {
                break;
            }
            if gv > 0.0 {
                r = h;
            } else {
                l = h;
            }
            let newton = h - gv / gd;
            let next = if gd > 0.0 && newton >= l && newton <= r {
                newton
            } else {
                0.5 * (l + r)
            };
            let done = (next - h).abs() <= tol || r - l <= tol;
            h = next;
            if done {
                break;
            }
        }
        Ok(hi - h + shift)
    }

    /// The exact-in-f64 centroid of `P*[x]` for direction `u` (by clipping).
    pub fn minmax_centroid(&self, u: Point<f64>, x: f64) -> Option<Point<f64>> {
        let lower = clip_region(&self.inner, &HalfPlane::new(u.x, u.y, x));
        let upper = clip_region(&self.outer, &HalfPlane::new(-u.x, -u.y, -x));
        let part = |r: &Region<f64>| {
            if r.outline.is_empty() {
                None
            } else {
                area_centroid(r)
            }
        };
        let (a1, c1) = part(&lower).unwrap_or((0.0, Point::new(0.0, 0.0)));
        let (a2, c2) = part(&upper).unwrap_or((0.0, Point::new(0.0, 0.0)));
        let a = a1 + a2;
        (a > 0.0).then(|| Point::new((a1 * c1.x + a2 * c2.x) / a, (a1 * c1.y + a2 * c2.y) / a))
    }
}

/// Twice the area, 6·∫e and 6·∫s of `ring ∩ {σ·(t − x) ≤ 0}` by Green sums
/// over the kept parts of its edges (`ring` in `(t, s)` coordinates, region
/// on its left; see the [module docs](self)). The cut segment on `t = x`
/// contributes nothing because every potential vanishes there.
fn ring_green_sums(ring: &[(f64, f64)], x: f64, sigma: f64) -> (f64, f64, f64) {
    let Some(&(mut t0, mut s0)) = ring.last() else {
        return (0.0, 0.0, 0.0);
    };
    let (mut ra, mut re, mut rs) = (0.0, 0.0, 0.0);
    let mut e0 = t0 - x;
    let mut k0 = sigma * e0 <= 0.0;
    for &(t1, s1) in ring {
        let e1 = t1 - x;
        let k1 = sigma * e1 <= 0.0;
        if k0 || k1 {
            let (ea, sa, eb, sb) = if k0 && k1 {
                (e0, s0, e1, s1)
            } else {
                let sc = s0 + (s1 - s0) * (e0 / (e0 - e1));
                if k0 {
                    (e0, s0, 0.0, sc)
                } else {
                    (0.0, sc, e1, s1)
                }
            };
            let ds = sb - sa;
            ra += ds * (ea + eb);
            re += ds * (ea * (ea + eb) + eb * eb);
            rs += ds * (ea * (sa + sa + sb) + eb * (sa + sb + sb));
        }
        (t0, s0, e0, k0) = (t1, s1, e1, k1);
    }
    let _ = t0;
    (ra, re, rs)
}

/// The largest displacement in direction `u` by the f64 path.
pub fn largest_displacement_f64(
    inner: &Region<f64>,
    outer: &Region<f64>,
    u: Point<f64>,
) -> Result<f64, LocusError> {
    FastPair::new(inner, outer)?.largest_displacement(u)
}

/// The f64 approximations of `COM(P_I, P_E)` (same construction as
/// [`ComLocus`](super::ComLocus), no rounding, no guarantee).
#[derive(Clone, Debug, PartialEq)]
pub struct FastLocus {
    /// Outer polygon vertices (counter-clockwise).
    pub outer: Vec<Point<f64>>,
    /// Inner polygon vertices (hull of the witness centroids).
    pub inner: Vec<Point<f64>>,
    /// The directions (unit vectors).
    pub directions: Vec<Point<f64>>,
    /// `m_j` per direction.
    pub m: Vec<f64>,
    /// Area of the outer polygon.
    pub outer_area: f64,
    /// Area of the inner polygon.
    pub inner_area: f64,
    /// Hausdorff distance between them (max over outer vertices of the
    /// distance to the inner polygon).
    pub gap: f64,
}

/// [`com_locus_f64_dirs`] with `k` directions `(cos 2πj/k, sin 2πj/k)`.
pub fn com_locus_f64(
    inner: &Region<f64>,
    outer: &Region<f64>,
    k: usize,
) -> Result<FastLocus, LocusError> {
    if k < 3 {
        return Err(LocusError::TooFewDirections { k });
    }
    if k > super::MAX_DIRECTIONS {
        return Err(LocusError::TooManyDirections {
            k,
            limit: super::MAX_DIRECTIONS,
        });
    }
    let dirs: Vec<Point<f64>> = (0..k)
        .map(|j| {
            let a = 2.0 * std::f64::consts::PI * j as f64 / k as f64;
            Point::new(a.cos(), a.sin())
        })
        .collect();
    com_locus_f64_dirs(inner, outer, &dirs)
}

fn dist2_seg(p: &Point<f64>, a: &Point<f64>, b: &Point<f64>) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p.x - a.x) * dx + (p.y - a.y) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (fx, fy) = (a.x + t * dx - p.x, a.y + t * dy - p.y);
    fx * fx + fy * fy
}

fn dist_to_convex(p: &Point<f64>, poly: &[Point<f64>]) -> f64 {
    let n = poly.len();
    if n == 0 {
        return f64::INFINITY;
    }
    let inside = n >= 3
        && (0..n).all(|i| {
            let (a, b) = (&poly[i], &poly[(i + 1) % n]);
            (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) >= 0.0
        });
    if inside {
        return 0.0;
    }
    (0..n)
        .map(|i| dist2_seg(p, &poly[i], &poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

/// The f64 locus for explicit directions (any nonzero vectors, positively
/// spanning; not checked beyond `k ≥ 3`).
pub fn com_locus_f64_dirs(
    inner: &Region<f64>,
    outer: &Region<f64>,
    dirs: &[Point<f64>],
) -> Result<FastLocus, LocusError> {
    if dirs.len() < 3 {
        return Err(LocusError::TooFewDirections { k: dirs.len() });
    }
    let pair = FastPair::new(inner, outer)?;
    // Directions are independent: computed in parallel (rayon).
    let per_dir: Vec<(f64, Option<Point<f64>>)> = dirs
        .par_iter()
        .map(|u| pair.largest_displacement_and_witness(u.clone()))
        .collect::<Result<Vec<_>, LocusError>>()?;
    let m: Vec<f64> = per_dir.iter().map(|x| x.0).collect();
    let cents: Vec<Point<f64>> = per_dir.iter().filter_map(|x| x.1.clone()).collect();
    // Box from the bounding box of P_E (contains COM) enlarged by the
    // largest facet slack; then clip by every facet.
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in &outer.outline {
        x0 = x0.min(p.x);
        x1 = x1.max(p.x);
        y0 = y0.min(p.y);
        y1 = y1.max(p.y);
    }
    let span = (x1 - x0).max(y1 - y0).max(1.0) * 4.0 * dirs.len() as f64;
    let mut ring = vec![
        Point::new(x0 - span, y0 - span),
        Point::new(x1 + span, y0 - span),
        Point::new(x1 + span, y1 + span),
        Point::new(x0 - span, y1 + span),
    ];
    for (u, mj) in dirs.iter().zip(&m) {
        ring = clip_ring(&ring, &HalfPlane::new(u.x, u.y, *mj));
    }
    let outer_poly = convex_hull(&ring);
    let inner_poly = convex_hull(&cents);
    let area = |r: &[Point<f64>]| {
        if r.len() < 3 {
            0.0
        } else {
            signed_area(r).abs()
        }
    };
    let gap = outer_poly
        .iter()
        .map(|v| dist_to_convex(v, &inner_poly))
        .fold(0.0, f64::max);
    Ok(FastLocus {
        outer_area: area(&outer_poly),
        inner_area: area(&inner_poly),
        outer: outer_poly,
        inner: inner_poly,
        directions: dirs.to_vec(),
        m,
        gap,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq(h: f64) -> Vec<Point<f64>> {
        vec![
            Point::new(-h, -h),
            Point::new(h, -h),
            Point::new(h, h),
            Point::new(-h, h),
        ]
    }

    #[test]
    fn nested_squares_closed_form() {
        let m = largest_displacement_f64(
            &Region::simple(sq(1.0)),
            &Region::simple(sq(2.0)),
            Point::new(1.0, 0.0),
        )
        .unwrap();
        let want = 5.0 - 3.0 * 2f64.sqrt();
        assert!((m - want).abs() < 1e-14, "{m} vs {want}");
    }
}
