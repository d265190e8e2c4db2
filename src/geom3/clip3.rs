//! Exact clipping of a convex polytope by a closed half-space, returning the
//! clipped polytope with its full face structure.
//!
//! The clipped polytope `P ∩ {⟨a, p⟩ ≤ b}` is the convex hull of the
//! vertices of `P` on the kept side and the intersections of the plane with
//! the edges of `P` that cross it (every vertex of the intersection is one of
//! these), so it is rebuilt by the exact hull (`O(V·F)`), which also merges
//! the new cap face and drops non-extreme points.

use crate::exact::{Rational, Sign};

use super::error::Geom3Error;
use super::point3::QPoint3;
use super::polytope::ConvexPolytope;

/// `P ∩ {p : ⟨a, p⟩ ≤ b}`, exact. [`Geom3Error::Empty`] when the result has
/// no interior.
pub fn clip_halfspace(
    p: &ConvexPolytope,
    a: &QPoint3,
    b: &Rational,
) -> Result<ConvexPolytope, Geom3Error> {
    let s: Vec<Rational> = p.vertices().iter().map(|v| a.dot(v) - b).collect();
    if s.iter().all(|t| t.sign() != Sign::Positive) {
        return Ok(p.clone());
    }
    let mut pts: Vec<QPoint3> = p
        .vertices()
        .iter()
        .zip(&s)
        .filter(|(_, t)| t.sign() != Sign::Positive)
        .map(|(v, _)| v.clone())
        .collect();
    for (i, j, _, _) in p.edges() {
        let (si, sj) = (&s[i], &s[j]);
        if (si.sign() == Sign::Positive && sj.sign() == Sign::Negative)
            || (si.sign() == Sign::Negative && sj.sign() == Sign::Positive)
        {
            let t = si / &(si - sj);
            pts.push(p.vertices()[i].lerp(&p.vertices()[j], &t));
        }
    }
    ConvexPolytope::from_points_limited(&pts, "clipped polytope", usize::MAX).map_err(|e| match e {
        Geom3Error::TooFewPoints { .. }
        | Geom3Error::Collinear { .. }
        | Geom3Error::Coplanar { .. } => Geom3Error::Empty {
            what: "half-space clip".into(),
        },
        other => other,
    })
}
