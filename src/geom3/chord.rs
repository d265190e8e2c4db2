//! The exact maximal chord ratio of a convex polytope through its centroid
//! (for Hammer's bound, paper Lemma 4 with `d = 3`).
//!
//! For the centroid `c` (an interior point) and a direction `d`, the chord
//! through `c` along `d` has the parts `ρ(d)` and `ρ(−d)`, with
//! `ρ(d) = min_{⟨n_f, d⟩ > 0} (h_f − ⟨n_f, c⟩)/⟨n_f, d⟩` (ray casting, exact
//! for rational `d`). The chord ratio is `r(d) = ρ(d)/(ρ(d) + ρ(−d))`.
//!
//! **Where the maximum is attained (proof).** Split the sphere of directions
//! into cells on which the face `F_1` hit by `d` and the face `F_2` hit by
//! `−d` are fixed. With `α_i = h_i − ⟨n_i, c⟩ > 0`,
//! `r(d) = α_1⟨−n_2, d⟩ / (α_1⟨−n_2, d⟩ + α_2⟨n_1, d⟩)`: a quotient of linear
//! forms, positive on the cell's cone, so homogeneous of degree 0 and
//! quasi-linear — its maximum over the (convex, polyhedral) cone is attained
//! on an extreme ray. The cell boundaries lie on the planes through `c` and
//! an edge of `P` (where `F_1` changes) and the planes through `c` and an
//! edge of `P` seen through `−d` (where `F_2` changes), so every extreme ray
//! is a direction `±(v − c)` through a vertex `v`, or the intersection line
//! `N_1 × N_2` of two such planes (normals `N_i = (a_i − c) × (b_i − c)` for
//! edges `a_i b_i`). [`max_chord_ratio`] evaluates `r` exactly at all of
//! these candidates (both signs), so it returns the exact maximum.
//! `O(E²·F)`.

use crate::exact::{Rational, Sign};

use super::point3::QPoint3;
use super::polytope::ConvexPolytope;

/// `ρ(d)`: the distance parameter from `p` (interior) to the boundary along
/// `d` (`p + ρ d` on the boundary). `None` for `d = 0`.
pub fn ray_exit(poly: &ConvexPolytope, p: &QPoint3, d: &QPoint3) -> Option<Rational> {
    let mut best: Option<Rational> = None;
    for f in poly.faces() {
        let nd = f.normal.dot(d);
        if nd.sign() != Sign::Positive {
            continue;
        }
        let t = (&f.offset - &f.normal.dot(p)) / &nd;
        if best.as_ref().is_none_or(|b| &t < b) {
            best = Some(t);
        }
    }
    best
}

/// The maximal chord ratio through the centroid and a direction attaining
/// it (see the module docs for why the candidates suffice).
#[derive(Clone, Debug, PartialEq)]
pub struct ChordRatio {
    /// `max_d ρ(d)/(ρ(d) + ρ(−d))`, exact.
    pub ratio: Rational,
    /// A direction attaining it.
    pub direction: QPoint3,
    /// Number of candidate directions evaluated.
    pub candidates: usize,
}

/// The exact maximal chord ratio of `poly` through its centroid.
pub fn max_chord_ratio(poly: &ConvexPolytope) -> ChordRatio {
    let c = poly.centroid();
    let v = poly.vertices();
    let mut cands: Vec<QPoint3> = v.iter().map(|x| x.sub(c)).collect();
    let planes: Vec<QPoint3> = poly
        .edges()
        .iter()
        .map(|&(a, b, _, _)| v[a].sub(c).cross(&v[b].sub(c)))
        .collect();
    for (i, n1) in planes.iter().enumerate() {
        for n2 in &planes[i + 1..] {
            let d = n1.cross(n2);
            if !d.is_zero() {
                cands.push(d);
            }
        }
    }
    let mut best = ChordRatio {
        ratio: Rational::ZERO,
        direction: QPoint3::from_ints(1, 0, 0),
        candidates: 0,
    };
    for d in cands {
        for dd in [d.clone(), d.neg()] {
            best.candidates += 1;
            let (Some(a), Some(b)) = (ray_exit(poly, c, &dd), ray_exit(poly, c, &dd.neg())) else {
                continue;
            };
            let r = &a / &(&a + &b);
            if r > best.ratio {
                best.ratio = r;
                best.direction = dd;
            }
        }
    }
    best
}
