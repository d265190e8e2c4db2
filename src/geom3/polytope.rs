//! Exact convex polytopes of ℝ³ with rational vertices: construction from a
//! vertex list (the convex hull is taken), validation with typed errors, and
//! exact queries (faces as planes with rational normals, containment,
//! support, edges).

use std::collections::HashMap;

use crate::exact::{Rational, Sign};

use super::error::Geom3Error;
use super::hull3::{merge_faces, triangle_hull};
use super::mass3::{cone_sums, moment_from_sums, volume_from_sums};
use super::point3::QPoint3;

/// Most input vertices of one polytope.
pub const MAX_VERTICES_3D: usize = 20_000;

/// Most bits a coordinate may take ([`Rational::bit_size`]).
pub const MAX_COORD_BITS_3D: usize = 256;

/// A face: a convex polygon (vertex indices into the polytope's vertices,
/// counter-clockwise seen from outside) on the plane `⟨normal, p⟩ = offset`,
/// with the polytope on the side `⟨normal, p⟩ ≤ offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    /// Boundary cycle (indices into [`ConvexPolytope::vertices`]), ≥ 3.
    pub vertices: Vec<usize>,
    /// Outward normal (exact, not normalized).
    pub normal: QPoint3,
    /// `⟨normal, v⟩` for every vertex `v` of the face.
    pub offset: Rational,
}

/// A convex polytope with positive volume, held exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexPolytope {
    vertices: Vec<QPoint3>,
    faces: Vec<Face>,
    input_index: Vec<usize>,
    non_extreme: Vec<usize>,
    volume: Rational,
    centroid: QPoint3,
}

impl ConvexPolytope {
    /// The convex hull of `points` (validated first: count, coordinate size,
    /// at least 4 affinely independent points). `what` names the object in
    /// errors (`"inner"`, `"outer"`). Points that are not extreme (inside the
    /// hull or on a face or edge without being a corner) are recorded in
    /// [`ConvexPolytope::non_extreme`].
    pub fn from_points(points: &[QPoint3], what: &str) -> Result<ConvexPolytope, Geom3Error> {
        ConvexPolytope::from_points_limited(points, what, MAX_COORD_BITS_3D)
    }

    /// [`ConvexPolytope::from_points`] for computed points (witness
    /// centroids, clip results), whose coordinates may exceed the input
    /// limit; `coord_bits` is the limit applied.
    pub fn from_points_limited(
        points: &[QPoint3],
        what: &str,
        coord_bits: usize,
    ) -> Result<ConvexPolytope, Geom3Error> {
        if points.len() > MAX_VERTICES_3D {
            return Err(Geom3Error::TooManyVertices {
                what: what.to_string(),
                count: points.len(),
                limit: MAX_VERTICES_3D,
            });
        }
        for (i, p) in points.iter().enumerate() {
            let bits = p.bit_size();
            if bits > coord_bits {
                return Err(Geom3Error::CoordinateTooLarge {
                    what: what.to_string(),
                    vertex: i,
                    bits,
                    limit: coord_bits,
                });
            }
        }
        // Distinct points, first occurrence kept.
        let mut seen: HashMap<&QPoint3, usize> = HashMap::new();
        let mut distinct: Vec<usize> = Vec::new();
        for (i, p) in points.iter().enumerate() {
            if !seen.contains_key(p) {
                seen.insert(p, i);
                distinct.push(i);
            }
        }
        if distinct.len() < 4 {
            return Err(Geom3Error::TooFewPoints {
                what: what.to_string(),
                count: distinct.len(),
            });
        }
        let pts: Vec<QPoint3> = distinct.iter().map(|&i| points[i].clone()).collect();
        let hull = triangle_hull(&pts, what).map_err(|e| match e {
            Geom3Error::Coplanar { what, a, b, c } => Geom3Error::Coplanar {
                what,
                a: distinct[a],
                b: distinct[b],
                c: distinct[c],
            },
            other => other,
        })?;
        let merged = merge_faces(&pts, &hull)?;
        let mut used: Vec<usize> = merged
            .iter()
            .flat_map(|f| f.cycle.iter().copied())
            .collect();
        used.sort_unstable();
        used.dedup();
        let new_index: HashMap<usize, usize> =
            used.iter().enumerate().map(|(k, &i)| (i, k)).collect();
        let vertices: Vec<QPoint3> = used.iter().map(|&i| pts[i].clone()).collect();
        let input_index: Vec<usize> = used.iter().map(|&i| distinct[i]).collect();
        let non_extreme: Vec<usize> = (0..pts.len())
            .filter(|i| !new_index.contains_key(i))
            .map(|i| distinct[i])
            .collect();
        let faces: Vec<Face> = merged
            .into_iter()
            .map(|f| {
                let vs: Vec<usize> = f.cycle.iter().map(|i| new_index[i]).collect();
                let offset = f.normal.dot(&vertices[vs[0]]);
                Face {
                    vertices: vs,
                    normal: f.normal,
                    offset,
                }
            })
            .collect();
        ConvexPolytope::from_parts(vertices, faces, input_index, non_extreme)
    }

    fn from_parts(
        vertices: Vec<QPoint3>,
        faces: Vec<Face>,
        input_index: Vec<usize>,
        non_extreme: Vec<usize>,
    ) -> Result<ConvexPolytope, Geom3Error> {
        let polys: Vec<Vec<QPoint3>> = faces
            .iter()
            .map(|f| f.vertices.iter().map(|&i| vertices[i].clone()).collect())
            .collect();
        let (s6, m24) = cone_sums(&vertices[0], polys.iter().map(|p| p.as_slice()));
        let volume = volume_from_sums(&s6);
        if volume.sign() != Sign::Positive {
            return Err(Geom3Error::Internal {
                what: "hull volume is not positive".into(),
            });
        }
        let centroid = moment_from_sums(&m24).scale(&volume.recip().unwrap_or(Rational::ZERO));
        Ok(ConvexPolytope {
            vertices,
            faces,
            input_index,
            non_extreme,
            volume,
            centroid,
        })
    }

    /// The extreme vertices (sorted by input index).
    pub fn vertices(&self) -> &[QPoint3] {
        &self.vertices
    }

    /// The faces.
    pub fn faces(&self) -> &[Face] {
        &self.faces
    }

    /// For each vertex, its index in the input list.
    pub fn input_index(&self) -> &[usize] {
        &self.input_index
    }

    /// Input indices of points that are not vertices of the hull (inside it,
    /// or on a face or edge without being a corner).
    pub fn non_extreme(&self) -> &[usize] {
        &self.non_extreme
    }

    /// Exact volume.
    pub fn volume(&self) -> &Rational {
        &self.volume
    }

    /// Exact centroid (uniform density).
    pub fn centroid(&self) -> &QPoint3 {
        &self.centroid
    }

    /// The face polygons as point lists.
    pub fn face_polygons(&self) -> Vec<Vec<QPoint3>> {
        self.faces
            .iter()
            .map(|f| {
                f.vertices
                    .iter()
                    .map(|&i| self.vertices[i].clone())
                    .collect()
            })
            .collect()
    }

    /// `true` when `p` lies in the closed polytope (exact).
    pub fn contains(&self, p: &QPoint3) -> bool {
        self.faces.iter().all(|f| f.normal.dot(p) <= f.offset)
    }

    /// The first face whose plane `p` lies strictly outside of.
    pub fn violated_face(&self, p: &QPoint3) -> Option<usize> {
        self.faces.iter().position(|f| f.normal.dot(p) > f.offset)
    }

    /// `max ⟨u, v⟩` over the polytope, and `min`.
    pub fn support_range(&self, u: &QPoint3) -> (Rational, Rational) {
        let mut it = self.vertices.iter().map(|v| u.dot(v));
        let first = it.next().unwrap_or(Rational::ZERO);
        it.fold((first.clone(), first), |(lo, hi), t| {
            (Rational::min(&lo, &t), Rational::max(&hi, &t))
        })
    }

    /// Every edge once: `(a, b, f, g)` with vertex indices `a → b` as walked
    /// by face `f` (counter-clockwise from outside) and `g` the face on the
    /// other side.
    pub fn edges(&self) -> Vec<(usize, usize, usize, usize)> {
        let mut by_edge: HashMap<(usize, usize), usize> = HashMap::new();
        for (fi, f) in self.faces.iter().enumerate() {
            let k = f.vertices.len();
            for i in 0..k {
                by_edge.insert((f.vertices[i], f.vertices[(i + 1) % k]), fi);
            }
        }
        let mut out: Vec<(usize, usize, usize, usize)> = by_edge
            .iter()
            .filter(|((a, b), _)| a < b)
            .filter_map(|(&(a, b), &f)| by_edge.get(&(b, a)).map(|&g| (a, b, f, g)))
            .collect();
        out.sort_unstable();
        out
    }

    /// `max |v − w|²` over vertex pairs: the squared diameter, exact.
    pub fn diameter2(&self) -> Rational {
        let mut best = Rational::ZERO;
        for (i, a) in self.vertices.iter().enumerate() {
            for b in &self.vertices[i + 1..] {
                let d = a.dist2(b);
                if d > best {
                    best = d;
                }
            }
        }
        best
    }

    /// The axis-aligned bounding box `(min, max)`.
    pub fn bounding_box(&self) -> (QPoint3, QPoint3) {
        let ax = |k: usize| {
            let u = match k {
                0 => QPoint3::from_ints(1, 0, 0),
                1 => QPoint3::from_ints(0, 1, 0),
                _ => QPoint3::from_ints(0, 0, 1),
            };
            self.support_range(&u)
        };
        let (x, y, z) = (ax(0), ax(1), ax(2));
        (QPoint3::new(x.0, y.0, z.0), QPoint3::new(x.1, y.1, z.1))
    }

    /// The box `[lo, hi]` as a polytope (`lo < hi` in every coordinate).
    pub fn cuboid(lo: &QPoint3, hi: &QPoint3) -> Result<ConvexPolytope, Geom3Error> {
        let mut pts = Vec::with_capacity(8);
        for i in 0..8 {
            let pick = |bit: usize, a: &Rational, b: &Rational| {
                if i & bit == 0 { a.clone() } else { b.clone() }
            };
            pts.push(QPoint3::new(
                pick(1, &lo.x, &hi.x),
                pick(2, &lo.y, &hi.y),
                pick(4, &lo.z, &hi.z),
            ));
        }
        ConvexPolytope::from_points_limited(&pts, "box", usize::MAX)
    }
}
