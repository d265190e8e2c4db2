//! The f64 path for 3D convex polytopes: hull and mass properties by
//! `parry3d-f64`, and the volume and first moment of the part on one side of
//! a plane by signed tetrahedra over the clipped hull triangles (the same
//! formula as the exact [`super::mass3`]). Untrusted; compared with the exact
//! path by the tests.

use parry3d_f64::mass_properties::MassProperties;
use parry3d_f64::math::Vector;
use parry3d_f64::transformation::try_convex_hull;

use super::error::Geom3Error;

/// A convex polytope in f64: hull triangles (outward) and mass properties.
#[derive(Clone, Debug)]
pub struct FastPolytope {
    /// Hull vertices.
    pub vertices: Vec<[f64; 3]>,
    /// Outward triangles (indices into `vertices`).
    pub triangles: Vec<[u32; 3]>,
    /// Volume.
    pub volume: f64,
    /// Centroid.
    pub centroid: [f64; 3],
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl FastPolytope {
    /// The hull of `points` (finite; at least 4 affinely independent).
    pub fn from_points(points: &[[f64; 3]], what: &str) -> Result<FastPolytope, Geom3Error> {
        if let Some(i) = points.iter().position(|p| p.iter().any(|c| !c.is_finite())) {
            return Err(Geom3Error::NotFinite {
                what: what.into(),
                vertex: i,
            });
        }
        if points.len() < 4 {
            return Err(Geom3Error::TooFewPoints {
                what: what.into(),
                count: points.len(),
            });
        }
        let pts: Vec<Vector> = points
            .iter()
            .map(|p| Vector::new(p[0], p[1], p[2]))
            .collect();
        let (hv, tris) = try_convex_hull(&pts).map_err(|_| Geom3Error::Empty {
            what: format!("{what}: f64 hull (flat or degenerate input)"),
        })?;
        let mp = MassProperties::from_convex_polyhedron(1.0, &hv, &tris);
        let volume = mp.mass();
        if !(volume.is_finite() && volume > 0.0) || tris.len() < 4 {
            return Err(Geom3Error::Empty {
                what: format!("{what}: f64 hull has no volume"),
            });
        }
        let c = mp.local_com;
        Ok(FastPolytope {
            vertices: hv.iter().map(|p| [p.x, p.y, p.z]).collect(),
            triangles: tris,
            volume,
            centroid: [c.x, c.y, c.z],
        })
    }

    /// `(min, max)` of `⟨u, v⟩` over the vertices.
    pub fn support_range(&self, u: &[f64; 3]) -> (f64, f64) {
        self.vertices
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                let t = dot(u, v);
                (lo.min(t), hi.max(t))
            })
    }

    /// `(V, ⟨u, ∫ p dV⟩)` of the part with `⟨u, p⟩ ≤ x` (`below`) or `≥ x`.
    pub fn clipped(&self, u: &[f64; 3], x: f64, below: bool) -> (f64, f64) {
        self.clipped_along(u, x, below, u)
    }

    /// `(V, ⟨e, ∫ p dV⟩)` of the part with `⟨u, p⟩ ≤ x` (`below`) or `≥ x`:
    /// the hull triangles clipped by the plane (Sutherland–Hodgman), then
    /// signed tetrahedra with the apex `o` on the plane, so the cap
    /// contributes nothing. The moment is linear in the functional, so any
    /// `e` is measured from the same clip. The one f64 clipping routine of
    /// the crate's 3D f64 paths.
    pub fn clipped_along(&self, u: &[f64; 3], x: f64, below: bool, e: &[f64; 3]) -> (f64, f64) {
        let n2 = dot(u, u);
        let o = [u[0] * x / n2, u[1] * x / n2, u[2] * x / n2];
        let side = |p: &[f64; 3]| {
            let t = dot(u, p) - x;
            if below { t } else { -t }
        };
        let eo = 4.0 * dot(e, &o);
        let (mut s, mut m) = (0.0, 0.0);
        let mut poly: Vec<[f64; 3]> = Vec::with_capacity(4);
        for t in &self.triangles {
            poly.clear();
            let tri = [
                self.vertices[t[0] as usize],
                self.vertices[t[1] as usize],
                self.vertices[t[2] as usize],
            ];
            for i in 0..3 {
                let (p, q) = (tri[i], tri[(i + 1) % 3]);
                let (sp, sq) = (side(&p), side(&q));
                if sp <= 0.0 {
                    poly.push(p);
                }
                if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
                    let r = sp / (sp - sq);
                    poly.push([
                        p[0] + r * (q[0] - p[0]),
                        p[1] + r * (q[1] - p[1]),
                        p[2] + r * (q[2] - p[2]),
                    ]);
                }
            }
            if poly.len() < 3 {
                continue;
            }
            let sub = |p: &[f64; 3]| [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
            let a = sub(&poly[0]);
            for w in poly[1..].windows(2) {
                let (b, c) = (sub(&w[0]), sub(&w[1]));
                let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0]);
                s += det;
                m += det * (eo + dot(e, &a) + dot(e, &b) + dot(e, &c));
            }
        }
        (s / 6.0, m / 24.0)
    }
}
