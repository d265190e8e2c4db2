//! Exact convex polygons for §4 of the paper (Lemma 3, Lemma 4, Theorem 5):
//! validation, area, centroid, squared diameter, edge lengths, and the error
//! type shared by the §4 modules ([`Section4Error`]).
//!
//! A [`ConvexPolygon`] holds the vertices of a strictly convex polygon
//! counter-clockwise (collinear and repeated input points removed). The
//! input is accepted only when *every* input point is a vertex of its
//! convex hull or lies on the hull boundary — i.e. the input polygon itself
//! is convex — so a non-convex outline is an error, not silently hulled.

use crate::exact::{Orientation, RInterval, Rational, enclosure};
use crate::geom::{QPoint, QRegion, Scalar, area_centroid, convex_hull};

/// Why a §4 quantity cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Section4Error {
    /// Fewer than 3 non-collinear points.
    #[error(
        "{what}: the {count} point(s) given are collinear or fewer than 3; give a polygon with positive area"
    )]
    Degenerate {
        /// Which polygon.
        what: String,
        /// Number of input points.
        count: usize,
    },
    /// An input vertex is not on the boundary of the convex hull.
    #[error(
        "{what}: vertex {vertex} at ({x}, {y}) is a reflex vertex (inside the convex hull); §4 needs a convex polygon — remove the vertex or use the convex hull"
    )]
    NotConvex {
        /// Which polygon.
        what: String,
        /// Input index of the reflex vertex.
        vertex: usize,
        /// Approximate x.
        x: f64,
        /// Approximate y.
        y: f64,
    },
    /// A parameter is outside its admissible range.
    #[error("parameter {name} = {value} is out of range: {need}")]
    Parameter {
        /// Parameter name.
        name: &'static str,
        /// Its value (exact string).
        value: String,
        /// The admissible range.
        need: &'static str,
    },
    /// The centre-of-mass locus failed.
    #[error(transparent)]
    Locus(#[from] super::LocusError),
    /// An exact self-check failed (a bug).
    #[error("internal consistency check failed: {0}")]
    Internal(String),
}

/// A strictly convex polygon with rational vertices, counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexPolygon {
    vertices: Vec<QPoint>,
    area: Rational,
    centroid: QPoint,
}

impl ConvexPolygon {
    /// Validate that `points` (in order) form a convex polygon and keep its
    /// strictly convex vertex list; `what` names the polygon in errors.
    pub fn new(points: &[QPoint], what: &str) -> Result<ConvexPolygon, Section4Error> {
        let hull = convex_hull(points);
        if hull.len() < 3 {
            return Err(Section4Error::Degenerate {
                what: what.into(),
                count: points.len(),
            });
        }
        for (i, p) in points.iter().enumerate() {
            let on_boundary = (0..hull.len()).any(|j| {
                let (a, b) = (&hull[j], &hull[(j + 1) % hull.len()]);
                Rational::orient2d(a, b, p) == Orientation::Collinear
                    && (p - a).dot(&(p - b)).sign() != crate::exact::Sign::Positive
            });
            if !on_boundary {
                return Err(Section4Error::NotConvex {
                    what: what.into(),
                    vertex: i,
                    x: p.x.to_f64(),
                    y: p.y.to_f64(),
                });
            }
        }
        // A convex polygon must also visit its hull vertices in cyclic
        // order (a self-intersecting "star" of hull points is rejected).
        let idx: Vec<usize> = hull
            .iter()
            .filter_map(|h| points.iter().position(|p| p == h))
            .collect();
        let n = idx.len();
        let start = idx
            .iter()
            .enumerate()
            .min_by_key(|(_, v)| **v)
            .map(|(i, _)| i);
        if let Some(s) = start {
            let seq: Vec<usize> = (0..n).map(|k| idx[(s + k) % n]).collect();
            let inc = seq.windows(2).all(|w| w[0] < w[1]);
            let mut rev = seq.clone();
            rev[1..].reverse();
            let dec = rev.windows(2).all(|w| w[0] < w[1]);
            if !inc && !dec {
                return Err(Section4Error::NotConvex {
                    what: what.into(),
                    vertex: seq.get(1).copied().unwrap_or(0),
                    x: hull[0].x.to_f64(),
                    y: hull[0].y.to_f64(),
                });
            }
        }
        Self::from_hull(hull, what)
    }

    /// The convex hull of `points` (any order).
    pub fn hull_of(points: &[QPoint], what: &str) -> Result<ConvexPolygon, Section4Error> {
        let hull = convex_hull(points);
        if hull.len() < 3 {
            return Err(Section4Error::Degenerate {
                what: what.into(),
                count: points.len(),
            });
        }
        Self::from_hull(hull, what)
    }

    fn from_hull(hull: Vec<QPoint>, what: &str) -> Result<ConvexPolygon, Section4Error> {
        let (area, centroid) = area_centroid(&QRegion::simple(hull.clone())).ok_or_else(|| {
            Section4Error::Degenerate {
                what: what.into(),
                count: hull.len(),
            }
        })?;
        Ok(ConvexPolygon {
            vertices: hull,
            area,
            centroid,
        })
    }

    /// The vertices, counter-clockwise, strictly convex.
    pub fn vertices(&self) -> &[QPoint] {
        &self.vertices
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always `false` (a convex polygon has at least 3 vertices).
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// Exact area.
    pub fn area(&self) -> &Rational {
        &self.area
    }

    /// Exact centroid (centre of mass, uniform density).
    pub fn centroid(&self) -> &QPoint {
        &self.centroid
    }

    /// The region (outline only).
    pub fn region(&self) -> QRegion {
        QRegion::simple(self.vertices.clone())
    }

    /// Edge `i` as the pair `(v_i, v_{i+1})`.
    pub fn edge(&self, i: usize) -> (&QPoint, &QPoint) {
        let n = self.vertices.len();
        (&self.vertices[i % n], &self.vertices[(i + 1) % n])
    }

    /// Squared edge lengths, exact.
    pub fn edge_lengths2(&self) -> Vec<Rational> {
        (0..self.len())
            .map(|i| {
                let (a, b) = self.edge(i);
                (b - a).norm2()
            })
            .collect()
    }

    /// Squared diameter `δ²` = the largest squared distance between two
    /// vertices (the diameter of a polygon is attained at two vertices:
    /// `|p − q|` is convex in each argument).
    pub fn diameter2(&self) -> Rational {
        let mut best = Rational::ZERO;
        for (i, p) in self.vertices.iter().enumerate() {
            for q in &self.vertices[i + 1..] {
                let d = (p - q).norm2();
                if d > best {
                    best = d;
                }
            }
        }
        best
    }

    /// A certified enclosure of the perimeter `Σ |e|` (each edge length by
    /// a certified square root at `bits + 8 + log n` bits).
    pub fn perimeter(&self, bits: u32) -> RInterval {
        let extra = 8 + usize::BITS - self.len().leading_zeros();
        let mut acc = RInterval::point(Rational::ZERO);
        for l2 in self.edge_lengths2() {
            let s = enclosure::sqrt(&l2, bits + extra).unwrap_or(RInterval::point(Rational::ZERO));
            acc = &acc + &s;
        }
        acc
    }

    /// `true` when `p` lies in the closed polygon (exact).
    pub fn contains(&self, p: &QPoint) -> bool {
        super::convex::in_convex(p, &self.vertices)
    }

    /// Exact squared distance from `p` to the polygon (0 inside).
    pub fn dist2(&self, p: &QPoint) -> Rational {
        super::convex::dist2_to_convex(p, &self.vertices).unwrap_or(Rational::ZERO)
    }

    /// f64 outline (for figures).
    pub fn approx(&self) -> Vec<(f64, f64)> {
        self.vertices
            .iter()
            .map(|p| (p.x.to_f64(), p.y.to_f64()))
            .collect()
    }
}

/// `1/x` for an interval of positive numbers; `None` if it contains 0 or
/// negative numbers.
pub fn recip_positive(x: &RInterval) -> Option<RInterval> {
    if !x.strictly_positive() {
        return None;
    }
    RInterval::new(x.hi.recip()?, x.lo.recip()?)
}

/// A certified enclosure of `√x` (`x ≥ 0`), `[0, 0]` for negative input.
pub fn sqrt_enc(x: &Rational, bits: u32) -> RInterval {
    enclosure::sqrt(x, bits).unwrap_or(RInterval::point(Rational::ZERO))
}
