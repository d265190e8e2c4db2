//! The `com-locus-3d-approximation` checker's own exact 3D solids: the
//! convex hull of a rational point set as an outward triangulated surface,
//! and the volume and first moment of its part on one side of a plane.
//!
//! Written for the checker, independently of `geom3` and `locus3d` (a
//! checker that shared the producer's hull and clipping code would re-use its
//! bugs).
//!
//! * **Hull** (incremental, exact): a first tetrahedron of four affinely
//!   independent points, then each further point `p` removes the triangles
//!   that see it *strictly* (`orient(a, b, c, p) > 0`) and is joined to the
//!   horizon. A point seeing no triangle lies in every closed half-space of
//!   the current surface, i.e. in the hull, and is skipped. A new triangle
//!   `(a, b, p)` on a horizon edge is never degenerate: `p` collinear with
//!   `a b` would lie on the plane of the visible triangle through `a b`.
//!   Coplanar neighbouring triangles are kept as they are (volumes and
//!   containment do not need merged faces). Orientation tests run on the
//!   points scaled to integers (a common denominator), in `i128` when the
//!   coordinates have at most 40 bits (the determinant then fits), exactly in
//!   big integers otherwise.
//! * **Clipped mass**: `P ∩ {s·(⟨u, p⟩ − x) ≤ 0}` has boundary = clipped
//!   triangles ∪ a cap on the plane; with the cone apex `o = x·u/|u|²` on
//!   the plane the cap's cones are flat, so `6V = Σ det(a − o, b − o, c − o)`
//!   and `24 ∫ p = Σ det·(o + a + b + c)` over the fans of the clipped
//!   triangles (Sutherland–Hodgman per triangle).

use std::collections::HashMap;

use dashu::base::Gcd;
use dashu::integer::{IBig, UBig};

use crate::exact::{Rational, Sign};

use super::point3::{P3, add, cross, dot, is_zero, scale, sub};

/// Why a point set has no hull with volume.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) enum Flat {
    /// Fewer than two distinct points.
    OnePoint,
    /// All points on one line.
    Collinear,
    /// All points on one plane.
    Coplanar,
}

/// The points scaled by a common denominator, for orientation tests.
struct Scaled {
    big: Vec<[IBig; 3]>,
    small: Option<Vec<[i64; 3]>>,
}

impl Scaled {
    fn new(pts: &[P3]) -> Scaled {
        let mut den = UBig::ONE;
        for p in pts {
            for c in p {
                let d = c.denom();
                let g = (&den).gcd(d);
                den = &den / &g * d;
            }
        }
        let den_i = IBig::from(den);
        let big: Vec<[IBig; 3]> = pts
            .iter()
            .map(|p| {
                let f = |c: &Rational| c.numer() * (&den_i / IBig::from(c.denom().clone()));
                [f(&p[0]), f(&p[1]), f(&p[2])]
            })
            .collect();
        let small_coord = |c: &IBig| {
            i64::try_from(c.clone())
                .ok()
                .filter(|v| v.unsigned_abs() < 1u64 << 40)
        };
        let small = big
            .iter()
            .map(|p| {
                Some([
                    small_coord(&p[0])?,
                    small_coord(&p[1])?,
                    small_coord(&p[2])?,
                ])
            })
            .collect();
        Scaled { big, small }
    }

    /// Sign of `det[b − a, c − a, d − a]`.
    fn orient(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        if let Some(s) = &self.small {
            let (pa, pb, pc, pd) = (s[a], s[b], s[c], s[d]);
            let v = |p: [i64; 3]| {
                [
                    i128::from(p[0] - pa[0]),
                    i128::from(p[1] - pa[1]),
                    i128::from(p[2] - pa[2]),
                ]
            };
            let (u, v, w) = (v(pb), v(pc), v(pd));
            let det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                + u[2] * (v[0] * w[1] - v[1] * w[0]);
            return match det.signum() {
                1 => Sign::Positive,
                -1 => Sign::Negative,
                _ => Sign::Zero,
            };
        }
        let p = &self.big;
        let v = |q: &[IBig; 3]| [&q[0] - &p[a][0], &q[1] - &p[a][1], &q[2] - &p[a][2]];
        let (u, v, w) = (v(&p[b]), v(&p[c]), v(&p[d]));
        let det = &u[0] * (&v[1] * &w[2] - &v[2] * &w[1]) - &u[1] * (&v[0] * &w[2] - &v[2] * &w[0])
            + &u[2] * (&v[0] * &w[1] - &v[1] * &w[0]);
        match det.cmp(&IBig::ZERO) {
            std::cmp::Ordering::Greater => Sign::Positive,
            std::cmp::Ordering::Less => Sign::Negative,
            std::cmp::Ordering::Equal => Sign::Zero,
        }
    }
}

/// A convex polytope with positive volume: its points and an outward
/// triangulation of its boundary (indices into the points), with each
/// triangle's plane `⟨n, p⟩ = c` (`n` outward).
pub(super) struct Solid {
    pts: Vec<P3>,
    tris: Vec<[usize; 3]>,
    planes: Vec<(P3, Rational)>,
}

/// The hull of `pts` (exact; see the [module docs](self)).
pub(super) fn hull(pts: &[P3]) -> Result<Solid, Flat> {
    let n = pts.len();
    let sc = Scaled::new(pts);
    let Some(i1) = (1..n).find(|&i| pts[i] != pts[0]) else {
        return Err(Flat::OnePoint);
    };
    let e1 = sub(&pts[i1], &pts[0]);
    let Some(i2) = (0..n).find(|&i| !is_zero(&cross(&e1, &sub(&pts[i], &pts[0])))) else {
        return Err(Flat::Collinear);
    };
    let Some(i3) = (0..n).find(|&i| sc.orient(0, i1, i2, i) != Sign::Zero) else {
        return Err(Flat::Coplanar);
    };
    let mut tris: Vec<Option<[usize; 3]>> = if sc.orient(0, i1, i2, i3) == Sign::Positive {
        vec![
            Some([0, i2, i1]),
            Some([0, i1, i3]),
            Some([i1, i2, i3]),
            Some([i2, 0, i3]),
        ]
    } else {
        vec![
            Some([0, i1, i2]),
            Some([0, i3, i1]),
            Some([i1, i3, i2]),
            Some([i2, i3, 0]),
        ]
    };
    let mut edge: HashMap<(usize, usize), usize> = HashMap::new();
    for (k, t) in tris.iter().enumerate() {
        if let Some(t) = t {
            for e in 0..3 {
                edge.insert((t[e], t[(e + 1) % 3]), k);
            }
        }
    }
    let mut visible: Vec<usize> = Vec::new();
    for p in 0..n {
        if p == 0 || p == i1 || p == i2 || p == i3 {
            continue;
        }
        visible.clear();
        for (k, t) in tris.iter().enumerate() {
            if let Some(t) = t
                && sc.orient(t[0], t[1], t[2], p) == Sign::Positive
            {
                visible.push(k);
            }
        }
        if visible.is_empty() {
            continue;
        }
        let is_visible = |k: usize| visible.binary_search(&k).is_ok();
        let mut horizon: Vec<(usize, usize)> = Vec::new();
        for &k in &visible {
            if let Some(t) = tris[k] {
                for e in 0..3 {
                    let (a, b) = (t[e], t[(e + 1) % 3]);
                    if edge.get(&(b, a)).is_none_or(|&g| !is_visible(g)) {
                        horizon.push((a, b));
                    }
                }
            }
        }
        for &k in &visible {
            if let Some(t) = tris[k].take() {
                for e in 0..3 {
                    edge.remove(&(t[e], t[(e + 1) % 3]));
                }
            }
        }
        for (a, b) in horizon {
            let k = tris.len();
            tris.push(Some([a, b, p]));
            edge.insert((a, b), k);
            edge.insert((b, p), k);
            edge.insert((p, a), k);
        }
    }
    let tris: Vec<[usize; 3]> = tris.into_iter().flatten().collect();
    let planes = tris
        .iter()
        .map(|t| {
            let nrm = cross(&sub(&pts[t[1]], &pts[t[0]]), &sub(&pts[t[2]], &pts[t[0]]));
            let c = dot(&nrm, &pts[t[0]]);
            (nrm, c)
        })
        .collect();
    Ok(Solid {
        pts: pts.to_vec(),
        tris,
        planes,
    })
}

impl Solid {
    /// The first boundary triangle whose plane `p` lies strictly outside of
    /// (`None`: `p` is in the closed polytope).
    pub(super) fn violated(&self, p: &P3) -> Option<usize> {
        self.planes.iter().position(|(n, c)| &dot(n, p) > c)
    }

    /// The triangles' planes `(outward normal, offset)`.
    pub(super) fn planes(&self) -> &[(P3, Rational)] {
        &self.planes
    }

    /// The vertex triples of the boundary triangles.
    pub(super) fn triangles(&self) -> &[[usize; 3]] {
        &self.tris
    }

    /// `(6V, 24 ∫ p dV)` of `self ∩ {⟨u, p⟩ ≤ x}` (`below`) or of
    /// `self ∩ {⟨u, p⟩ ≥ x}`, exact (`u ≠ 0`; see the [module docs](self)).
    pub(super) fn clipped_mass(&self, u: &P3, x: &Rational, below: bool) -> (Rational, P3) {
        let zero = || [Rational::ZERO, Rational::ZERO, Rational::ZERO];
        let Some(r) = dot(u, u).recip() else {
            return (Rational::ZERO, zero());
        };
        let k = x * &r;
        let o = scale(u, &k);
        let t: Vec<Rational> = self
            .pts
            .iter()
            .map(|p| {
                let d = dot(u, p) - x;
                if below { d } else { -d }
            })
            .collect();
        let four = Rational::from_int(4);
        let mut s6 = Rational::ZERO;
        let mut m24 = zero();
        let mut poly: Vec<P3> = Vec::with_capacity(4);
        for tri in &self.tris {
            let sides = [t[tri[0]].sign(), t[tri[1]].sign(), t[tri[2]].sign()];
            if sides.iter().all(|s| *s == Sign::Positive) {
                continue;
            }
            poly.clear();
            for e in 0..3 {
                let (i, j) = (tri[e], tri[(e + 1) % 3]);
                let (si, sj) = (sides[e], sides[(e + 1) % 3]);
                if si != Sign::Positive {
                    poly.push(sub(&self.pts[i], &o));
                }
                if (si == Sign::Negative && sj == Sign::Positive)
                    || (si == Sign::Positive && sj == Sign::Negative)
                {
                    let l = &t[i] / &(&t[i] - &t[j]);
                    let d = sub(&self.pts[j], &self.pts[i]);
                    let q = add(&self.pts[i], &scale(&d, &l));
                    poly.push(sub(&q, &o));
                }
            }
            if poly.len() < 3 {
                continue;
            }
            let a = &poly[0];
            for w in poly[1..].windows(2) {
                let det = dot(a, &cross(&w[0], &w[1]));
                if det.is_zero() {
                    continue;
                }
                for c in 0..3 {
                    let sum = &o[c] * &four + &a[c] + &w[0][c] + &w[1][c];
                    m24[c] += &(&sum * &det);
                }
                s6 += &det;
            }
        }
        (s6, m24)
    }
}
