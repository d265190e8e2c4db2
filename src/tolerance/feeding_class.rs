//! The feeding tolerance class Δ(P, ε) of §3.1, exactly.
//!
//! **Definition (as used here).** The nominal part `P` is a strictly convex
//! polygon `v_1 … v_n` (counter-clockwise) with centre of mass `c`; every
//! vertex is expressed in the *centre-of-mass frame* of `P` (origin `c`). A
//! candidate `P'` with vertices `v'_1 … v'_n` (same assignment, same count)
//! is a member of Δ(P, ε) iff
//!
//! 1. `P'` is a strictly convex counter-clockwise polygon (the paper assumes
//!    the hull topology of all members is that of `P`), and
//! 2. expressed in **its own centre-of-mass frame** — origin at the centroid
//!    `c'` of `P'` as a uniform-density polygon, computed exactly — some
//!    rotation `ω` about the origin puts every `v'_i − c'` into the closed
//!    disk of radius `ε` about `v_i`.
//!
//! The frame of a member is therefore fixed by the member alone: translate
//! it so that its own centroid is the origin; only the rotation `ω` is free
//! (§3.1: "position and orient P' such that c' is aligned with c").
//!
//! **Membership test (§3.1), O(n).** For each vertex the set `Ω'_i` of
//! rotations moving `u_i = v'_i − c'` into the disk about `v_i` is an arc:
//! `|R(ω)u_i − v_i|² ≤ ε²` ⇔ `a_i·w ≥ K_i` with `w = (cos ω, sin ω)`,
//! `a_i = (u_i·v_i, u_i×v_i)`, `K_i = (|u_i|² + |v_i|² − ε²)/2`: the arc of
//! the unit circle centred on the direction of `a_i` with half-width
//! `acos(K_i/|a_i|)` (empty if `K_i > |a_i|`, the full circle if
//! `K_i ≤ −|a_i|`). `P' ∈ Δ(P, ε)` iff the **intersection** `∩ Ω'_i` is
//! nonempty. When every arc is shorter than a half circle (`K_i > 0`,
//! which holds whenever `ε < |v_i|` for every nominal vertex — the regime
//! of the paper), two such arcs meet in one arc, so one pass keeps the
//! running intersection as a single arc, named by the two arcs whose
//! endpoints bound it: O(n) exact steps, each deciding whether an arc
//! endpoint `(K a ± √(|a|² − K²) a⊥)/|a|²` lies in another arc by the sign
//! of `X + Y√D` with rationals `X, Y, D` ([`FeedingClass::membership`]).
//! When some arc is a half circle or longer (a disk reaching the centre of
//! mass), intersections may split, and the test falls back to clipping the
//! square `[−1, 1]²` by the half-planes and asking whether the unit circle
//! meets the result (O(n²) worst case; [`FeedingClass::membership_by_clipping`],
//! also the reference the O(n) pass is tested against). The paper prints
//! "if `∪_i Ω'_i ≠ ∅`"; that is wrong (claim
//! `tol.feed.sec3-1.membership-test`), the union is nonempty as soon as one
//! vertex fits.
//!
//! **Sampling.** [`FeedingClass::sample_member`] draws vertices uniformly in
//! the disks (the paper's protocol), rounds them to a dyadic grid, moves the
//! polygon into its own centre-of-mass frame and keeps it only if the exact
//! test says it is a member: every sampled "member" is a verified member.

use crate::exact::Rational;
use crate::geom::{Part, QPoint, Region, area_centroid};
use crate::split_mix::SplitMix64;

use super::feeding_error::FeedingError;

/// The nominal part of a feeding tolerance class, in its centre-of-mass frame.
#[derive(Clone, Debug, PartialEq)]
pub struct FeedingClass {
    /// Part label.
    pub name: String,
    /// Nominal vertices `v_1 … v_n` minus the centre of mass (counter-clockwise).
    pub nominal: Vec<QPoint>,
}

/// The verdict of the membership test.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Membership {
    /// `P' ∈ Δ(P, ε)`.
    pub member: bool,
    /// `P'` is strictly convex, counter-clockwise, with the right count.
    pub shape_ok: bool,
    /// The identity rotation already puts every vertex in its disk.
    pub identity_fits: bool,
    /// The printed test's union `∪ Ω'_i` is nonempty.
    pub union_nonempty: bool,
    /// Vertices whose own arc `Ω'_i` is empty.
    pub empty_arcs: Vec<usize>,
}

/// Exact centroid of a simple polygon (uniform density); `None` for zero area.
pub fn centroid(poly: &[QPoint]) -> Option<QPoint> {
    area_centroid(&Region::simple(poly.to_vec())).map(|(_, c)| c)
}

/// The polygon translated into its own centre-of-mass frame.
pub fn own_frame(poly: &[QPoint]) -> Option<Vec<QPoint>> {
    let c = centroid(poly)?;
    Some(poly.iter().map(|p| p - &c).collect())
}

/// `true` iff the polygon is strictly convex and counter-clockwise (every
/// turn strictly left and the edge directions wind exactly once).
pub fn is_strictly_convex_ccw(poly: &[QPoint]) -> bool {
    let n = poly.len();
    if n < 3 {
        return false;
    }
    let edges: Vec<QPoint> = (0..n).map(|i| &poly[(i + 1) % n] - &poly[i]).collect();
    let mut dirs = Vec::with_capacity(n);
    for e in &edges {
        match e.dir() {
            Some(d) => dirs.push(d),
            None => return false,
        }
    }
    let mut descents = 0;
    for i in 0..n {
        let j = (i + 1) % n;
        if edges[i].cross(&edges[j]).sign() != crate::exact::Sign::Positive {
            return false;
        }
        if dirs[j].cmp_angle(&dirs[i]) != std::cmp::Ordering::Greater {
            descents += 1;
        }
    }
    descents == 1
}

/// Clip a convex polygon by the closed half-plane `a·p ≥ k`.
fn clip(poly: &[QPoint], a: &QPoint, k: &Rational) -> Vec<QPoint> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..n {
        let (p, q) = (&poly[i], &poly[(i + 1) % n]);
        let fp = &a.dot(p) - k;
        let fq = &a.dot(q) - k;
        let sp = fp.sign();
        let sq = fq.sign();
        if sp != crate::exact::Sign::Negative {
            out.push(p.clone());
        }
        let crosses = (sp == crate::exact::Sign::Positive && sq == crate::exact::Sign::Negative)
            || (sp == crate::exact::Sign::Negative && sq == crate::exact::Sign::Positive);
        if crosses {
            let t = &fp / &(&fp - &fq);
            out.push(p + &(q - p).scale(&t));
        }
    }
    out.dedup();
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Squared distance from the origin to the segment `ab`.
fn dist2_segment(a: &QPoint, b: &QPoint) -> Rational {
    let d = b - a;
    let dd = d.norm2();
    if dd.is_zero() {
        return a.norm2();
    }
    let t = -(a.dot(&d)) / &dd;
    if t.sign() != crate::exact::Sign::Positive {
        a.norm2()
    } else if t >= Rational::ONE {
        b.norm2()
    } else {
        (a + &d.scale(&t)).norm2()
    }
}

/// `true` iff the unit circle meets the convex polygon (exact).
fn circle_meets(poly: &[QPoint]) -> bool {
    if poly.is_empty() {
        return false;
    }
    let one = Rational::ONE;
    let max = poly
        .iter()
        .map(|p| p.norm2())
        .fold(Rational::from_int(0), |a, b| Rational::max(&a, &b));
    if max < one {
        return false;
    }
    let n = poly.len();
    let inside = n >= 3
        && (0..n).all(|i| {
            let (p, q) = (&poly[i], &poly[(i + 1) % n]);
            p.cross(q).sign() != crate::exact::Sign::Negative
        });
    if inside {
        return true;
    }
    (0..n).any(|i| dist2_segment(&poly[i], &poly[(i + 1) % n]) <= one)
}

/// One rotation arc `{w on the unit circle : a·w ≥ k}`.
#[derive(Clone, Debug)]
struct Arc {
    a: QPoint,
    k: Rational,
    /// `|a|²`.
    n2: Rational,
    /// `|a|² − k²`.
    d: Rational,
}

impl Arc {
    fn new(a: QPoint, k: Rational) -> Arc {
        let n2 = a.norm2();
        let d = &n2 - &k.square();
        Arc { a, k, n2, d }
    }

    /// Shorter than a half circle (and not empty, given `d ≥ 0`).
    fn short(&self) -> bool {
        self.k.sign() == crate::exact::Sign::Positive
    }
}

/// `X + Y·√D ≥ 0` exactly (`D ≥ 0`).
fn surd_nonneg(x: &Rational, y: &Rational, d: &Rational) -> bool {
    use crate::exact::Sign::{Negative, Positive};
    let (sx, sy) = (
        x.sign(),
        if d.is_zero() {
            crate::exact::Sign::Zero
        } else {
            y.sign()
        },
    );
    match (sx, sy) {
        (Negative, Negative) | (Negative, crate::exact::Sign::Zero) => false,
        (_, crate::exact::Sign::Zero) | (Positive | crate::exact::Sign::Zero, Positive) => true,
        (Positive | crate::exact::Sign::Zero, Negative) => x.square() >= &y.square() * d,
        (Negative, Positive) => &y.square() * d >= x.square(),
    }
}

/// Does endpoint `s` (−1 start, +1 end, counter-clockwise) of arc `p` lie
/// in arc `q`? The endpoint is `(k_p a_p + s√D_p a_p⊥)/|a_p|²`, so
/// `a_q·w ≥ k_q` ⇔ `k_p (a_p·a_q) − k_q|a_p|² + s (a_p × a_q) √D_p ≥ 0`.
fn endpoint_in(p: &Arc, s: i64, q: &Arc) -> bool {
    let x = &(&p.k * &p.a.dot(&q.a)) - &(&q.k * &p.n2);
    let y = &p.a.cross(&q.a) * &Rational::from_int(s);
    surd_nonneg(&x, &y, &p.d)
}

/// The O(n) pass of the module docs: `Some(nonempty)` when every arc that
/// is not the full circle is short, `None` otherwise (fall back). Arcs are
/// assumed nonempty.
fn arcs_meet(arcs: &[Arc]) -> Option<bool> {
    let full = |c: &Arc| c.k.sign() != crate::exact::Sign::Positive && c.k.square() >= c.n2;
    if arcs.iter().any(|c| !full(c) && !c.short()) {
        return None;
    }
    let mut short = arcs.iter().filter(|c| c.short());
    let Some(first) = short.next() else {
        return Some(true);
    };
    // The running intersection: from the start of `lo` to the end of `hi`.
    let (mut lo, mut lo_s, mut hi, mut hi_s) = (first, -1, first, 1);
    for c in short {
        let start = if endpoint_in(lo, lo_s, c) {
            (lo, lo_s)
        } else if in_running(c, -1, lo, hi) {
            (c, -1)
        } else {
            return Some(false);
        };
        let end = if endpoint_in(hi, hi_s, c) {
            (hi, hi_s)
        } else if in_running(c, 1, lo, hi) {
            (c, 1)
        } else {
            return Some(false);
        };
        (lo, lo_s, hi, hi_s) = (start.0, start.1, end.0, end.1);
    }
    Some(true)
}

/// Is endpoint `s` of arc `c` inside the running intersection (from the
/// start of `lo` to the end of `hi`)? The running intersection is the
/// intersection of the arcs seen so far, and every point of it lies in the
/// arcs `lo` and `hi`; conversely a point of `lo ∩ hi` lies in it, since
/// `lo ∩ hi` (two short arcs) is the single arc between those endpoints.
fn in_running(c: &Arc, s: i64, lo: &Arc, hi: &Arc) -> bool {
    endpoint_in(c, s, lo) && endpoint_in(c, s, hi)
}

impl FeedingClass {
    /// The class of a convex part: its hull vertices minus its centre of mass
    /// (the override, when the part file gives one).
    pub fn from_part(part: &Part) -> Result<FeedingClass, FeedingError> {
        let outline = &part.region.outline;
        if !part.region.holes.is_empty()
            || part.hull.len() != outline.len()
            || !is_strictly_convex_ccw(&part.hull)
        {
            let vertex = outline
                .iter()
                .position(|p| !part.hull.contains(p))
                .unwrap_or(0);
            return Err(FeedingError::NotConvex {
                part: part.label().to_string(),
                vertex,
            });
        }
        Ok(FeedingClass {
            name: part.label().to_string(),
            nominal: part.hull.iter().map(|p| p - &part.com).collect(),
        })
    }

    /// A class from vertices already in the centre-of-mass frame (checked:
    /// strictly convex, counter-clockwise, centroid at the origin).
    pub fn from_com_frame(name: &str, nominal: Vec<QPoint>) -> Result<FeedingClass, FeedingError> {
        let zero = QPoint::from_ints(0, 0);
        if !is_strictly_convex_ccw(&nominal) || centroid(&nominal).as_ref() != Some(&zero) {
            return Err(FeedingError::NotConvex {
                part: name.to_string(),
                vertex: 0,
            });
        }
        Ok(FeedingClass {
            name: name.to_string(),
            nominal,
        })
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.nominal.len()
    }

    /// Never empty (a class has ≥ 3 vertices).
    pub fn is_empty(&self) -> bool {
        self.nominal.is_empty()
    }

    /// The exact O(n) membership test of §3.1 (with the intersection of
    /// the arcs; see the module docs). `candidate` may be given in any
    /// frame: it is moved into its own centre-of-mass frame first.
    pub fn membership(
        &self,
        eps: &Rational,
        candidate: &[QPoint],
    ) -> Result<Membership, FeedingError> {
        self.membership_with(eps, candidate, false)
    }

    /// The same test by clipping the square `[−1, 1]²` with every
    /// half-plane (O(n²) worst case): the reference implementation.
    pub fn membership_by_clipping(
        &self,
        eps: &Rational,
        candidate: &[QPoint],
    ) -> Result<Membership, FeedingError> {
        self.membership_with(eps, candidate, true)
    }

    fn membership_with(
        &self,
        eps: &Rational,
        candidate: &[QPoint],
        clipping: bool,
    ) -> Result<Membership, FeedingError> {
        let n = self.nominal.len();
        if candidate.len() != n {
            return Err(FeedingError::VertexCount {
                expected: n,
                found: candidate.len(),
            });
        }
        if eps.sign() == crate::exact::Sign::Negative {
            return Err(FeedingError::BadRadius {
                eps: eps.to_exact_string(),
                reason: "must be ≥ 0".into(),
            });
        }
        let shape_ok = is_strictly_convex_ccw(candidate);
        let u = match (shape_ok, own_frame(candidate)) {
            (true, Some(u)) => u,
            _ => {
                return Ok(Membership {
                    member: false,
                    shape_ok: false,
                    identity_fits: false,
                    union_nonempty: false,
                    empty_arcs: vec![],
                });
            }
        };
        let e2 = eps.square();
        let two = Rational::from_int(2);
        let identity_fits = (0..n).all(|i| (&u[i] - &self.nominal[i]).norm2() <= e2);
        let mut h = vec![
            QPoint::from_ints(-1, -1),
            QPoint::from_ints(1, -1),
            QPoint::from_ints(1, 1),
            QPoint::from_ints(-1, 1),
        ];
        let mut empty_arcs = Vec::new();
        let mut arcs = Vec::with_capacity(n);
        #[allow(clippy::needless_range_loop)] // i indexes u and the nominal together
        for i in 0..n {
            let (ui, vi) = (&u[i], &self.nominal[i]);
            let a = QPoint::new(ui.dot(vi), ui.cross(vi));
            let k = (&(&ui.norm2() + &vi.norm2()) - &e2) / &two;
            let fits_alone = k.sign() != crate::exact::Sign::Positive || k.square() <= a.norm2();
            if !fits_alone {
                empty_arcs.push(i);
            }
            arcs.push(Arc::new(a, k));
        }
        let member = identity_fits
            || (empty_arcs.is_empty()
                && match (clipping, arcs_meet(&arcs)) {
                    (false, Some(m)) => m,
                    _ => {
                        for arc in &arcs {
                            if !h.is_empty() {
                                h = clip(&h, &arc.a, &arc.k);
                            }
                        }
                        circle_meets(&h)
                    }
                });
        Ok(Membership {
            member,
            shape_ok,
            identity_fits,
            union_nonempty: empty_arcs.len() < n,
            empty_arcs,
        })
    }

    /// Draw a verified member of Δ(P, ε): vertices uniform in the disks of
    /// radius `eps`, rounded to multiples of `2^-grid_bits`, moved into the
    /// member's own centre-of-mass frame, kept iff the exact test accepts.
    /// Returns the member (own frame) and the number of draws used, or
    /// `None` after `max_draws` rejected draws.
    pub fn sample_member(
        &self,
        eps: &Rational,
        rng: &mut SplitMix64,
        grid_bits: i32,
        max_draws: usize,
    ) -> Option<(Vec<QPoint>, usize)> {
        let ef = eps.to_f64();
        let approx: Vec<(f64, f64)> = self
            .nominal
            .iter()
            .map(|p| (p.x.to_f64(), p.y.to_f64()))
            .collect();
        let scale = (grid_bits as f64).exp2();
        for draw in 1..=max_draws {
            let poly: Vec<QPoint> = approx
                .iter()
                .map(|&(x, y)| {
                    let (dx, dy) = rng.in_unit_disk();
                    let q = |v: f64| Rational::from_dyadic((v * scale).round() as i64, -grid_bits);
                    QPoint::new(q(x + ef * dx), q(y + ef * dy))
                })
                .collect();
            if let Ok(m) = self.membership(eps, &poly)
                && m.member
                && let Some(own) = own_frame(&poly)
            {
                return Some((own, draw));
            }
        }
        None
    }
}
