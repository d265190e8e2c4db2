//! A pair of convex polytopes `P_I ⊆ P_E` in ℝ³, validated exactly.

use crate::exact::Rational;
use crate::geom3::{ConvexPolytope, QPoint3};

use super::error::Locus3dError;

/// Validated convex polytopes `P_I ⊆ P_E` (containment decided exactly: every
/// vertex of `P_I` satisfies every face inequality of `P_E`, which suffices
/// for convex `P_I`).
#[derive(Clone, Debug)]
pub struct TolerancePair3 {
    inner: ConvexPolytope,
    outer: ConvexPolytope,
}

impl TolerancePair3 {
    /// Hulls of the two vertex lists, validated, with `P_I ⊆ P_E` checked.
    pub fn from_points(
        inner: &[QPoint3],
        outer: &[QPoint3],
    ) -> Result<TolerancePair3, Locus3dError> {
        let pi = ConvexPolytope::from_points(inner, "inner").map_err(Locus3dError::Inner)?;
        let pe = ConvexPolytope::from_points(outer, "outer").map_err(Locus3dError::Outer)?;
        TolerancePair3::new(pi, pe)
    }

    /// The pair, with `P_I ⊆ P_E` checked.
    pub fn new(
        inner: ConvexPolytope,
        outer: ConvexPolytope,
    ) -> Result<TolerancePair3, Locus3dError> {
        for (k, v) in inner.vertices().iter().enumerate() {
            if let Some(face) = outer.violated_face(v) {
                return Err(Locus3dError::InnerVertexOutside {
                    vertex: inner.input_index()[k],
                    face,
                    at: v.to_f64(),
                });
            }
        }
        Ok(TolerancePair3 { inner, outer })
    }

    /// `P_I`.
    pub fn inner(&self) -> &ConvexPolytope {
        &self.inner
    }

    /// `P_E`.
    pub fn outer(&self) -> &ConvexPolytope {
        &self.outer
    }

    /// Total vertex count of both hulls.
    pub fn vertex_count(&self) -> usize {
        self.inner.vertices().len() + self.outer.vertices().len()
    }

    /// `V(P_E) − V(P_I)`, the volume of the tolerance zone.
    pub fn zone_volume(&self) -> Rational {
        self.outer.volume() - self.inner.volume()
    }
}
