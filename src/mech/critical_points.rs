//! Critical points of a radius function, classified exactly.
//!
//! For a strictly convex polygon `h₀…h_{k−1}` (counter-clockwise) with centre
//! `c`, the radius function is `r(ψ) = maxᵢ ⟨hᵢ − c, u(ψ)⟩`. On the normal cone
//! of vertex `hᵢ` it equals `|hᵢ − c| cos(ψ − θᵢ)`, so `r′(ψ)` has the sign of
//! `cross(u(ψ), hᵢ − c)`. At the normal `nᵢ` of edge `eᵢ = hᵢhᵢ₊₁` (direction
//! `dᵢ = hᵢ₊₁ − hᵢ`) the one-sided derivatives have the signs of
//! `⟨dᵢ, hᵢ − c⟩` (left) and `⟨dᵢ, hᵢ₊₁ − c⟩` (right); the right one is always
//! larger (by `|dᵢ|²`). Hence, exactly:
//!
//! | left | right | at `nᵢ` |
//! |---|---|---|
//! | `< 0` | `> 0` | strict local minimum: **stable** (COM foot strictly inside the edge) |
//! | `= 0` | `> 0` | **semi-stable**: foot at `hᵢ`; reached from the counter-clockwise side, the flow may stop or continue clockwise |
//! | `< 0` | `= 0` | **semi-stable**: foot at `hᵢ₊₁`; reached from the clockwise side |
//! | same sign | | no critical point |
//!
//! and the direction of `hᵢ − c` is a strict local maximum (**unstable**)
//! exactly when `⟨dᵢ₋₁, hᵢ − c⟩ > 0 > ⟨dᵢ, hᵢ − c⟩`. Polygons have no ramps
//! (intervals of constant radius need circular arcs), and every critical
//! point is one of these (Eccentricity paper, §2: "all points of horizontal
//! tangency … are fixed points of the push function").

use crate::exact::Sign;
use crate::geom::{Point, Scalar};

use super::support_polygon::SupportPolygon;

/// The rotation sense from which a flow arrives at a semi-stable point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Approach {
    /// Arrives from larger angles (moving clockwise).
    FromCounterClockwise,
    /// Arrives from smaller angles (moving counter-clockwise).
    FromClockwise,
}

/// Kind of a critical point of `r`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CriticalKind {
    /// Strict local minimum: a stable rest orientation.
    Stable,
    /// Strict local maximum: an unstable equilibrium (a step boundary).
    Unstable,
    /// One-sided flat point (COM foot exactly at an edge end): an equilibrium
    /// that a flow from one side reaches and may stop at or pass.
    SemiStable(Approach),
}

/// What produced a critical point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Feature {
    /// Normal of edge `i` (vertex `i` → `i+1` of the support polygon).
    Edge(usize),
    /// Direction from the centre to vertex `i`.
    Vertex(usize),
}

/// A critical point: its direction (a vector, exact for rationals), kind and
/// the polygon feature it comes from.
#[derive(Clone, Debug)]
pub struct Critical<T> {
    /// Contact direction ψ (as a vector, not normalized).
    pub dir: Point<T>,
    /// Classification.
    pub kind: CriticalKind,
    /// Source feature.
    pub feature: Feature,
}

/// Every critical point of the radius function, in counter-clockwise order
/// starting with vertex 0's sector (the list is cyclic; callers sort it).
pub fn critical_points<T: Scalar>(poly: &SupportPolygon<T>) -> Vec<Critical<T>> {
    critical_points_of_first(poly, poly.vertices.len())
}

/// The critical points of the sectors of vertices `0..count` (vertex `i`'s
/// direction and edge `i`'s normal), in counter-clockwise order. With
/// `count = n/k` for a polygon of exact rotational symmetry `k` this is one
/// representative of every orbit: the other critical points are their exact
/// rotations by multiples of `2π/k`.
pub fn critical_points_of_first<T: Scalar>(
    poly: &SupportPolygon<T>,
    count: usize,
) -> Vec<Critical<T>> {
    let v = poly.centered_vertices();
    let k = v.len();
    let count = count.min(k);
    let origin = poly.center_is_origin();
    let exact = super::support_polygon::exact_arithmetic::<T>();
    let mut out = Vec::with_capacity(2 * count);
    // `d_prev` of vertex i is `d_here` of vertex i − 1 (the same difference).
    let mut d_prev = if k > 0 {
        &v[0] - &v[k - 1]
    } else {
        return out;
    };
    for i in 0..count {
        let next = (i + 1) % k;
        let d_here = &v[next] - &v[i];
        // Vertex i: strict local maximum at the direction of v[i]?
        if T::dot_sign(&d_prev, &v[i]) == Sign::Positive
            && T::dot_sign(&d_here, &v[i]) == Sign::Negative
        {
            out.push(Critical {
                dir: v[i].clone(),
                kind: CriticalKind::Unstable,
                feature: Feature::Vertex(i),
            });
        }
        // Edge i.
        let left = T::dot_sign(&d_here, &v[i]);
        let right = T::dot_sign(&d_here, &v[next]);
        if let Some(kind) = edge_normal_kind(left, right) {
            // The normal of the uncentred edge (for a centre at the origin,
            // or with exact arithmetic, the centred edge is the same vector:
            // `(b − c) − (a − c) = b − a`).
            let dir = if origin || exact {
                Point::new(d_here.y.clone(), -d_here.x.clone())
            } else {
                poly.edge_normal(i)
            };
            out.push(Critical {
                dir,
                kind,
                feature: Feature::Edge(i),
            });
        }
        d_prev = d_here;
    }
    out
}

/// The kind of the critical point at the normal of an edge from the signs
/// of the one-sided derivatives there (`⟨dᵢ, hᵢ − c⟩` on the left,
/// `⟨dᵢ, hᵢ₊₁ − c⟩` on the right; the table in the module notes), `None`
/// when the normal is not critical.
pub(super) fn edge_normal_kind(left: Sign, right: Sign) -> Option<CriticalKind> {
    match (left, right) {
        (Sign::Negative, Sign::Positive) => Some(CriticalKind::Stable),
        (Sign::Zero, Sign::Positive) => {
            Some(CriticalKind::SemiStable(Approach::FromCounterClockwise))
        }
        (Sign::Negative, Sign::Zero) => Some(CriticalKind::SemiStable(Approach::FromClockwise)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::QPoint;

    fn poly(pts: &[(i64, i64)], c: (i64, i64)) -> SupportPolygon<crate::exact::Rational> {
        SupportPolygon {
            vertices: pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect(),
            center: QPoint::from_ints(c.0, c.1),
        }
    }

    #[test]
    fn rectangle_has_four_stable_and_four_unstable() {
        let p = poly(&[(-2, -1), (2, -1), (2, 1), (-2, 1)], (0, 0));
        let cr = critical_points(&p);
        assert_eq!(
            cr.iter().filter(|c| c.kind == CriticalKind::Stable).count(),
            4
        );
        assert_eq!(
            cr.iter()
                .filter(|c| c.kind == CriticalKind::Unstable)
                .count(),
            4
        );
    }

    #[test]
    fn foot_exactly_at_vertex_is_semi_stable() {
        // Right triangle (0,0),(4,0),(0,4) with centre (0,1): the foot on the
        // bottom edge is the vertex (0,0) exactly.
        let p = poly(&[(0, 0), (4, 0), (0, 4)], (0, 1));
        let cr = critical_points(&p);
        let semi: Vec<_> = cr
            .iter()
            .filter(|c| matches!(c.kind, CriticalKind::SemiStable(_)))
            .collect();
        assert_eq!(semi.len(), 1, "{cr:?}");
        assert!(semi.iter().any(|c| c.feature == Feature::Edge(0)
            && c.kind == CriticalKind::SemiStable(Approach::FromCounterClockwise)));
        // the vertex (0,0) is then not a strict maximum
        assert!(!cr.iter().any(|c| c.feature == Feature::Vertex(0)));
    }

    #[test]
    fn right_triangle_alternates_three_stable_three_unstable() {
        // (0,0),(10,0),(0,1) with its centroid (10/3, 1/3): every foot inside.
        let p = SupportPolygon {
            vertices: vec![
                QPoint::from_ints(0, 0),
                QPoint::from_ints(10, 0),
                QPoint::from_ints(0, 1),
            ],
            center: QPoint::new(
                crate::exact::Rational::from_frac(10, 3).unwrap(),
                crate::exact::Rational::from_frac(1, 3).unwrap(),
            ),
        };
        let cr = critical_points(&p);
        let kinds: Vec<_> = cr.iter().map(|c| c.kind).collect();
        assert_eq!(
            kinds.iter().filter(|k| **k == CriticalKind::Stable).count(),
            3
        );
        assert_eq!(
            kinds
                .iter()
                .filter(|k| **k == CriticalKind::Unstable)
                .count(),
            3
        );
        for w in kinds.windows(2) {
            assert_ne!(w[0], w[1], "stable and unstable alternate: {kinds:?}");
        }
    }

    #[test]
    fn obtuse_triangle_short_edge_is_not_stable() {
        // (0,0),(10,0),(9,1): centroid (19/3, 1/3). On the short edge
        // (10,0)→(9,1), d = (−1,1) and ⟨d, h − c⟩ = −4 and −2: the foot lies
        // outside, so that edge is not an equilibrium; the other two are.
        let p = SupportPolygon {
            vertices: vec![
                QPoint::from_ints(0, 0),
                QPoint::from_ints(10, 0),
                QPoint::from_ints(9, 1),
            ],
            center: QPoint::new(
                crate::exact::Rational::from_frac(19, 3).unwrap(),
                crate::exact::Rational::from_frac(1, 3).unwrap(),
            ),
        };
        let cr = critical_points(&p);
        let stable: Vec<_> = cr
            .iter()
            .filter(|c| c.kind == CriticalKind::Stable)
            .map(|c| c.feature)
            .collect();
        assert_eq!(stable, vec![Feature::Edge(0), Feature::Edge(2)]);
        assert_eq!(
            cr.iter()
                .filter(|c| c.kind == CriticalKind::Unstable)
                .count(),
            2
        );
    }
}
