//! The convex polygon whose support function gives a transfer function, and
//! its centre: the part's hull about its centre of mass for pushing, the
//! difference body `P ⊕ (−P)` about the origin for squeezing (its support
//! function is the diameter function `d(ψ) = r(ψ) + r(ψ + π)`).

use crate::geom::{Point, Scalar, cmp_angle, convex_hull};

/// A strictly convex polygon (counter-clockwise) and the point its radius
/// function is measured from. The centre lies strictly inside.
#[derive(Clone, Debug)]
pub struct SupportPolygon<T> {
    /// Vertices, counter-clockwise, strictly convex.
    pub vertices: Vec<Point<T>>,
    /// Centre (centre of mass, or the origin for the difference body).
    pub center: Point<T>,
}

impl<T: Scalar> SupportPolygon<T> {
    /// Translate so the centre is the origin: the radius function is then the
    /// support function of the translated vertices.
    pub fn centered_vertices(&self) -> Vec<Point<T>> {
        if self.center_is_origin() {
            // `v − 0 = v` exactly (also in f64): skip the subtractions (the
            // difference body is centred at the origin).
            return self.vertices.clone();
        }
        self.vertices.iter().map(|v| v - &self.center).collect()
    }

    /// `true` when the centre is exactly the origin.
    pub fn center_is_origin(&self) -> bool {
        self.center.x.sign() == crate::exact::Sign::Zero
            && self.center.y.sign() == crate::exact::Sign::Zero
    }

    /// Outward normal of edge `i` (from vertex `i` to `i+1`): `(dy, −dx)`.
    pub fn edge_normal(&self, i: usize) -> Point<T> {
        let n = self.vertices.len();
        let d = &self.vertices[(i + 1) % n] - &self.vertices[i];
        Point::new(d.y.clone(), -d.x)
    }

    /// Order of rotational symmetry about the centre: 4, 2 or 1. With
    /// rational vertices only these orders are possible (a rational rotation
    /// matrix of finite order has cos ∈ {0, ±1}), so the test is complete
    /// for exact input.
    pub fn symmetry_order(&self) -> u32 {
        let n = self.vertices.len();
        let origin = self.center_is_origin();
        // Centred vertex `i`, computed on demand: an asymmetric polygon
        // fails at the first pair, so only a few vertices are ever centred.
        let centred = |i: usize| -> Point<T> {
            if origin {
                self.vertices[i].clone()
            } else {
                &self.vertices[i] - &self.center
            }
        };
        let rotated_by = |shift: usize, f: &dyn Fn(&Point<T>) -> Point<T>| -> bool {
            (0..n).all(|i| {
                let w = f(&centred(i));
                let v = centred((i + shift) % n);
                w.x == v.x && w.y == v.y
            })
        };
        let start_matches = |f: &dyn Fn(&Point<T>) -> Point<T>, div: usize| -> bool {
            if !n.is_multiple_of(div) {
                return false;
            }
            rotated_by(n / div, f)
        };
        let quarter = |p: &Point<T>| p.perp();
        let half = |p: &Point<T>| Point::new(-p.x.clone(), -p.y.clone());
        if start_matches(&quarter, 4) {
            4
        } else if start_matches(&half, 2) {
            2
        } else {
            1
        }
    }

    /// The difference body `P ⊕ (−P)` about the origin (Minkowski sum by
    /// merging the edge sequences of `P` and `−P` by angle; parallel edges
    /// merge into one).
    pub fn difference_body(&self) -> SupportPolygon<T> {
        let p = &self.vertices;
        let n = p.len();
        // Start each polygon at its lowest-then-leftmost vertex so edge angles
        // increase from 0 through 2π. For `−P` that is the vertex of `P`
        // highest-then-rightmost (`−v` lowest-then-leftmost).
        let mut sa = 0;
        let mut sb = 0;
        for i in 1..n {
            let (a, b, c) = (&p[sa], &p[sb], &p[i]);
            if c.y < a.y || (c.y == a.y && c.x < a.x) {
                sa = i;
            }
            if c.y > b.y || (c.y == b.y && c.x > b.x) {
                sb = i;
            }
        }
        // Edge vectors, each computed once. The edges of −P are the negated
        // edges of P (`(−a) − (−b) = −(a − b)`, exact also in f64), taken
        // from `sb` on.
        let edges_p: Vec<Point<T>> = (0..n)
            .map(|i| &p[(sa + i + 1) % n] - &p[(sa + i) % n])
            .collect();
        let edges_neg: Vec<Point<T>> = (0..n)
            .map(|i| {
                let e = &edges_p[(sb + n - sa + i) % n];
                Point::new(-e.x.clone(), -e.y.clone())
            })
            .collect();
        let mut out: Vec<Point<T>> = Vec::with_capacity(2 * n);
        let mut steps: Vec<Point<T>> = Vec::with_capacity(2 * n);
        let mut cur = &p[sa] - &p[sb];
        let (mut i, mut j) = (0usize, 0usize);
        while i < n || j < n {
            let step = if i < n && j < n {
                let (ea, eb) = (&edges_p[i], &edges_neg[j]);
                match cmp_angle(ea, eb) {
                    std::cmp::Ordering::Less => {
                        i += 1;
                        ea.clone()
                    }
                    std::cmp::Ordering::Greater => {
                        j += 1;
                        eb.clone()
                    }
                    std::cmp::Ordering::Equal => {
                        i += 1;
                        j += 1;
                        ea + eb
                    }
                }
            } else if i < n {
                i += 1;
                edges_p[i - 1].clone()
            } else {
                j += 1;
                edges_neg[j - 1].clone()
            };
            let next = &cur + &step;
            out.push(cur);
            steps.push(step);
            cur = next;
        }
        // Merging by angle keeps the sum strictly convex. With exact
        // arithmetic that is verified on the merged edges (linear) and the
        // merged ring is returned as the hull would return it; otherwise (or
        // if the check fails) the hull drops any vertex made collinear.
        let vertices = exact_arithmetic::<T>()
            .then(|| strictly_convex_ring(&out, &steps))
            .flatten()
            .unwrap_or_else(|| convex_hull(&out));
        SupportPolygon {
            vertices,
            center: Point::new(T::zero(), T::zero()),
        }
    }

    /// Radius function `r(ψ)` at the f64 direction `(cos ψ, sin ψ)` (plots).
    pub fn radius_f64(&self, psi: f64) -> f64 {
        let (s, c) = psi.sin_cos();
        let cx = self.center.x.approx();
        let cy = self.center.y.approx();
        self.vertices
            .iter()
            .map(|v| (v.x.approx() - cx) * c + (v.y.approx() - cy) * s)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// `true` for a scalar with exact addition (the `Rational` kernel):
/// `(2^53 + 1) − 2^53` is `1` exactly, whereas f64 rounds `2^53 + 1` to
/// `2^53`. The difference body's linear convexity check below is only taken
/// with exact predicates (an f64 ring keeps the hull's own decisions), and
/// `critical_points` reuses centred edges as uncentred ones only then.
pub(super) fn exact_arithmetic<T: Scalar>() -> bool {
    let big = T::from_i64(1 << 53);
    let one = T::from_i64(1);
    (big.clone() + one.clone()) - big == one
}

/// The ring `out` (vertex `i` to `i + 1` along `edges[i]`, closed) as
/// [`convex_hull`] returns it — the same points, counter-clockwise from the
/// lexicographically smallest — when it is verified strictly convex and
/// simple: every turn `edges[i] → edges[i+1]` (cyclic) strictly
/// counter-clockwise (`cross > 0`, a turn in `(0, π)`) and the edge angles
/// strictly increasing in `[0, 2π)` from the first edge on (so the total
/// turning is below `2π + π` and, the ring being closed, exactly `2π`: the
/// ring goes once round a strictly convex polygon, all its points distinct
/// and extreme). `None` when a test fails (the caller then runs the hull).
fn strictly_convex_ring<T: Scalar>(out: &[Point<T>], edges: &[Point<T>]) -> Option<Vec<Point<T>>> {
    let m = out.len();
    if m < 3 || edges.len() != m {
        return None;
    }
    for i in 0..m {
        let (a, b) = (&edges[i], &edges[(i + 1) % m]);
        if T::cross_sign(a, b) != crate::exact::Sign::Positive {
            return None;
        }
        if i + 1 < m && cmp_angle(a, b) != std::cmp::Ordering::Less {
            return None;
        }
    }
    let mut start = 0;
    for i in 1..m {
        let (b, c) = (&out[start], &out[i]);
        if c.x < b.x || (c.x == b.x && c.y < b.y) {
            start = i;
        }
    }
    Some((0..m).map(|i| out[(start + i) % m].clone()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::QPoint;

    #[test]
    fn difference_body_of_triangle_is_hexagon_with_doubled_width() {
        let t = SupportPolygon {
            vertices: vec![
                QPoint::from_ints(0, 0),
                QPoint::from_ints(2, 0),
                QPoint::from_ints(0, 1),
            ],
            center: QPoint::from_ints(0, 0),
        };
        let q = t.difference_body();
        assert_eq!(q.vertices.len(), 6);
        // width in x: 2·2 = 4 → vertices span x ∈ [−2, 2]
        let xs: Vec<_> = q.vertices.iter().map(|v| v.x.clone()).collect();
        assert!(xs.contains(&crate::exact::Rational::from_int(2)));
        assert!(xs.contains(&crate::exact::Rational::from_int(-2)));
    }

    #[test]
    fn difference_body_merges_parallel_edges() {
        // A rectangle's difference body is the doubled rectangle: 4 vertices.
        let r = SupportPolygon {
            vertices: vec![
                QPoint::from_ints(0, 0),
                QPoint::from_ints(3, 0),
                QPoint::from_ints(3, 1),
                QPoint::from_ints(0, 1),
            ],
            center: QPoint::from_ints(0, 0),
        };
        let q = r.difference_body();
        assert_eq!(q.vertices.len(), 4);
        assert_eq!(q.symmetry_order(), 2);
    }

    #[test]
    fn square_has_fourfold_symmetry_rectangle_twofold_triangle_none() {
        let sq = SupportPolygon {
            vertices: vec![
                QPoint::from_ints(-1, -1),
                QPoint::from_ints(1, -1),
                QPoint::from_ints(1, 1),
                QPoint::from_ints(-1, 1),
            ],
            center: QPoint::from_ints(0, 0),
        };
        assert_eq!(sq.symmetry_order(), 4);
        let shifted = SupportPolygon {
            center: QPoint::from_ints(0, 0),
            vertices: sq
                .vertices
                .iter()
                .map(|v| v + &QPoint::from_ints(1, 0))
                .collect(),
        };
        assert_eq!(shifted.symmetry_order(), 1);
    }

    /// The difference body as the hull of all pairwise differences (brute
    /// force), the reference of the merge and its linear convexity check.
    fn brute_body(v: &[QPoint]) -> Vec<QPoint> {
        let mut all = Vec::new();
        for a in v {
            for b in v {
                all.push(a - b);
            }
        }
        convex_hull(&all)
    }

    fn ring(
        pts: &[(i64, i64)],
        scale: &crate::exact::Rational,
    ) -> SupportPolygon<crate::exact::Rational> {
        let hull = convex_hull(
            &pts.iter()
                .map(|&(x, y)| {
                    let p = QPoint::from_ints(x, y);
                    QPoint::new(&p.x * scale, &p.y * scale)
                })
                .collect::<Vec<_>>(),
        );
        SupportPolygon {
            vertices: hull,
            center: QPoint::from_ints(0, 0),
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(120))]

        /// The merged ring returned without the hull is the brute-force hull,
        /// point for point and in the same order, also with parallel edges
        /// (symmetric input) and coordinates scaled by `2^-70`.
        #[test]
        fn merged_difference_body_is_the_hull_of_all_differences(
            pts in proptest::collection::vec((-50i64..50, -50i64..50), 3..20),
            symmetric in proptest::prelude::any::<bool>(),
            tiny in proptest::prelude::any::<bool>(),
        ) {
            let mut all = pts.clone();
            if symmetric {
                all.extend(pts.iter().map(|&(x, y)| (-x, -y)));
            }
            let s = if tiny {
                crate::exact::Rational::pow2(-70)
            } else {
                crate::exact::Rational::ONE
            };
            let p = ring(&all, &s);
            proptest::prop_assume!(p.vertices.len() >= 3);
            let body = p.difference_body();
            proptest::prop_assert_eq!(body.vertices, brute_body(&p.vertices));
        }
    }

    #[test]
    fn exact_arithmetic_is_told_apart_from_f64() {
        assert!(exact_arithmetic::<crate::exact::Rational>());
        assert!(!exact_arithmetic::<f64>());
    }
}
