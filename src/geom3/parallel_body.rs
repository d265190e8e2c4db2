//! `V(P ⊕ B(ε))` of a convex polytope by decomposing the parallel body,
//! written independently of [`super::steiner`] to check Lemma 3.
//!
//! `P ⊕ B(ε)` is the disjoint union (up to null sets) of `P`, a right prism
//! `F × [0, ε]` over each face `F`, a wedge over each edge `e` (a circular
//! sector of radius `ε` and angle `φ_e = π − α_e`, `α_e` the interior
//! dihedral angle, extruded along the edge: volume `ℓ_e φ_e ε²/2`), and a
//! sector of the ball at each vertex `v` (its normal cone: volume
//! `Ω_v ε³/3`, `Ω_v` the solid angle). `Ω_v` is the area of the spherical
//! polygon of the outward unit normals of the faces at `v`; its angles are
//! `π − β_i` (`β_i` the face angles of `P` at `v`), so by Girard's theorem
//! `Ω_v = Σ(π − β_i) − (k − 2)π = 2π − Σ β_i` (the angular defect).
//!
//! Independence from the Steiner side: face areas here come from a shoelace
//! sum in the coordinate plane of the normal's largest component, scaled by
//! `|n|/|n_k|`; the edge angles from the interior dihedral angle between the
//! in-face perpendiculars of the edge (not from the normals); the vertex
//! terms from face angles and Girard's theorem (not from `4π/3`).

use crate::exact::{RInterval, Rational, enclosure};

use super::point3::QPoint3;
use super::polytope::ConvexPolytope;
use super::steiner::{angle_enc, sqrt_enc};

/// The terms of the decomposition, enclosed.
#[derive(Clone, Debug, PartialEq)]
pub struct ParallelBody {
    /// `V(P)`, exact.
    pub volume: Rational,
    /// `Σ_F area(F)·ε` (prisms).
    pub prisms: RInterval,
    /// `Σ_e ℓ_e φ_e ε²/2` (edge wedges).
    pub wedges: RInterval,
    /// `Σ_v Ω_v ε³/3` (vertex sectors).
    pub sectors: RInterval,
    /// `Σ_v Ω_v` (equal to `4π` by Gauss–Bonnet; enclosed).
    pub total_solid_angle: RInterval,
    /// The sum: `V(P ⊕ B(ε))`.
    pub total: RInterval,
}

fn coord(p: &QPoint3, k: usize) -> &Rational {
    match k {
        0 => &p.x,
        1 => &p.y,
        _ => &p.z,
    }
}

/// The face area from a projected shoelace sum.
fn face_area(pts: &[QPoint3], normal: &QPoint3, bits: u32) -> RInterval {
    let comps = [normal.x.abs(), normal.y.abs(), normal.z.abs()];
    let k = (0..3).max_by(|&i, &j| comps[i].cmp(&comps[j])).unwrap_or(2);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let mut twice = Rational::ZERO;
    for t in 0..pts.len() {
        let (p, q) = (&pts[t], &pts[(t + 1) % pts.len()]);
        twice += &(coord(p, i) * coord(q, j) - coord(q, i) * coord(p, j));
    }
    // area = |twice/2| · |n| / |n_k|, so area² = twice²·|n|²/(4 n_k²).
    let nk = coord(normal, k);
    let a2 = &twice * &twice * normal.norm2() / (Rational::from_int(4) * nk * nk);
    sqrt_enc(&a2, bits)
}

/// The decomposition of `P ⊕ B(ε)` (`ε ≥ 0`).
pub fn parallel_body_volume(p: &ConvexPolytope, eps: &Rational, bits: u32) -> ParallelBody {
    let v = p.vertices();
    let faces = p.faces();
    let zero = || RInterval::point(Rational::ZERO);
    let mut area = zero();
    for (f, pts) in faces.iter().zip(p.face_polygons()) {
        area = &area + &face_area(&pts, &f.normal, bits);
    }
    let pi = enclosure::pi(bits);
    let mut wedge_sum = zero();
    for (a, b, f, g) in p.edges() {
        let d = v[b].sub(&v[a]);
        let d2 = d.norm2();
        let perp = |fi: usize| {
            // A vertex of face fi off the edge line, made perpendicular to d.
            let c = faces[fi]
                .vertices
                .iter()
                .map(|&i| v[i].sub(&v[a]))
                .find(|w| !w.cross(&d).is_zero())
                .unwrap_or_else(QPoint3::zero);
            let t = c.dot(&d) / &d2;
            c.sub(&d.scale(&t))
        };
        let (wf, wg) = (perp(f), perp(g));
        let alpha = angle_enc(&wf.dot(&wg), &sqrt_enc(&wf.cross(&wg).norm2(), bits), bits);
        let phi = &pi - &alpha;
        let len = sqrt_enc(&d2, bits);
        wedge_sum = &wedge_sum + &(&len * &phi);
    }
    // Face angles at each vertex.
    let mut angle_sum: Vec<RInterval> = vec![zero(); v.len()];
    for f in faces {
        let k = f.vertices.len();
        for t in 0..k {
            let (pv, cv, nv) = (
                f.vertices[(t + k - 1) % k],
                f.vertices[t],
                f.vertices[(t + 1) % k],
            );
            let (e1, e2) = (v[pv].sub(&v[cv]), v[nv].sub(&v[cv]));
            let beta = angle_enc(&e1.dot(&e2), &sqrt_enc(&e1.cross(&e2).norm2(), bits), bits);
            angle_sum[cv] = &angle_sum[cv] + &beta;
        }
    }
    let two_pi = pi.scale(&Rational::from_int(2));
    let mut omega = zero();
    for s in &angle_sum {
        omega = &omega + &(&two_pi - s);
    }
    let e2 = eps * eps;
    let e3 = &e2 * eps;
    let prisms = area.scale(eps);
    let wedges = wedge_sum.scale(&(&e2 * &Rational::from_frac(1, 2).unwrap_or(Rational::ZERO)));
    let sectors = omega.scale(&(&e3 * &Rational::from_frac(1, 3).unwrap_or(Rational::ZERO)));
    let total = (&(&prisms + &wedges) + &sectors).add_rational(p.volume());
    ParallelBody {
        volume: p.volume().clone(),
        prisms,
        wedges,
        sectors,
        total_solid_angle: omega,
        total,
    }
}
