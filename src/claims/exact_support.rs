//! The radius function from its definition, exactly, independent of
//! `mech::critical_points`: `r(u) = max_w ⟨w, u⟩ / |u|` over the hull
//! vertices `w` taken about the centre of mass, its support sets and
//! one-sided derivative signs; and the minimum-width bounding box of a
//! convex polygon (rotating calipers, cross-checked by brute force).

use crate::exact::{Rational, Sign};
use crate::geom::{QPoint, canonical_mod, cmp_angle, same_direction};

/// `max_w ⟨w, u⟩` (the radius times `|u|`).
pub(crate) fn support_value(ws: &[QPoint], u: &QPoint) -> Rational {
    let mut best: Option<Rational> = None;
    for w in ws {
        let v = w.dot(u);
        if best.as_ref().is_none_or(|b| &v > b) {
            best = Some(v);
        }
    }
    best.unwrap_or(Rational::ZERO)
}

/// `r(u)² = (max_w ⟨w, u⟩)² / |u|²` (the maximum is positive when the centre
/// lies strictly inside the hull).
pub(crate) fn radius_sq(ws: &[QPoint], u: &QPoint) -> Rational {
    let s = support_value(ws, u);
    let n = u.norm2();
    if n.is_zero() {
        Rational::ZERO
    } else {
        &s.square() / &n
    }
}

/// The local shape of `r` at a direction `u`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LocalShape {
    /// Strict local minimum (both one-sided derivatives nonzero, `−` then `+`).
    StrictMin,
    /// Strict local maximum: `u` points at the unique support vertex, where
    /// `r = |w| cos(ψ − θ)`.
    StrictMax,
    /// A one-sided horizontal tangency: one one-sided derivative is zero,
    /// the other positive (`r` increases through `u`) or negative.
    OneSidedFlat,
    /// Not a critical point.
    Regular,
}

/// Classify `u` from the support set: for `ψ` slightly clockwise of `u` the
/// support vertex is the maximiser with the smallest `cross(u, w)`, and the
/// left derivative has that sign; counter-clockwise, the largest.
pub(crate) fn classify(ws: &[QPoint], u: &QPoint) -> LocalShape {
    let m = support_value(ws, u);
    let set: Vec<&QPoint> = ws.iter().filter(|w| w.dot(u) == m).collect();
    let crosses: Vec<Rational> = set.iter().map(|w| u.cross(w)).collect();
    let (mut lo, mut hi) = match crosses.first() {
        Some(c) => (c.clone(), c.clone()),
        None => return LocalShape::Regular,
    };
    for c in &crosses[1..] {
        if c < &lo {
            lo = c.clone();
        }
        if c > &hi {
            hi = c.clone();
        }
    }
    match (lo.sign(), hi.sign()) {
        (Sign::Negative, Sign::Positive) => LocalShape::StrictMin,
        (Sign::Zero, Sign::Zero) if set.len() == 1 => LocalShape::StrictMax,
        (Sign::Zero, _) | (_, Sign::Zero) => LocalShape::OneSidedFlat,
        _ => LocalShape::Regular,
    }
}

/// The critical directions of `r`, each reduced modulo `2π/k` and sorted.
#[derive(Clone, Debug, Default)]
pub(crate) struct CriticalSet {
    /// Strict local minima.
    pub minima: Vec<QPoint>,
    /// Strict local maxima.
    pub maxima: Vec<QPoint>,
    /// One-sided flat points.
    pub flats: Vec<QPoint>,
}

/// Every critical point of `r` for the hull `hull` about `com`: `r` is
/// smooth except at edge normals, and inside vertex `j`'s normal cone its
/// derivative vanishes only at the direction of `w_j`; so the candidates are
/// the edge normals and the vertex directions, each classified by
/// [`classify`].
pub(crate) fn critical_set(hull: &[QPoint], com: &QPoint, k: u32) -> CriticalSet {
    let ws: Vec<QPoint> = hull.iter().map(|h| h - com).collect();
    let n = ws.len();
    let mut cands: Vec<QPoint> = Vec::with_capacity(2 * n);
    for i in 0..n {
        let d = &hull[(i + 1) % n] - &hull[i];
        cands.push(QPoint::new(d.y.clone(), -d.x.clone()));
        if !(ws[i].x.is_zero() && ws[i].y.is_zero()) {
            cands.push(ws[i].clone());
        }
    }
    let mut out = CriticalSet::default();
    for u in cands {
        let list = match classify(&ws, &u) {
            LocalShape::StrictMin => &mut out.minima,
            LocalShape::StrictMax => &mut out.maxima,
            LocalShape::OneSidedFlat => &mut out.flats,
            LocalShape::Regular => continue,
        };
        list.push(canonical_mod(&u, k));
    }
    for list in [&mut out.minima, &mut out.maxima, &mut out.flats] {
        list.sort_by(cmp_angle);
        list.dedup_by(|a, b| same_direction(a, b));
    }
    out
}

/// `true` when the two sorted direction lists are the same directions.
pub(crate) fn same_directions(a: &[QPoint], b: &[QPoint]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut b2 = b.to_vec();
    b2.sort_by(cmp_angle);
    let mut a2 = a.to_vec();
    a2.sort_by(cmp_angle);
    a2.iter().zip(&b2).all(|(x, y)| same_direction(x, y))
}

/// The minimum-width bounding box of a strictly convex counter-clockwise
/// polygon, as exact squares.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct WidthBox {
    /// Squared width (distance of the closest parallel supporting lines).
    pub width_sq: Rational,
    /// Squared length (extent along those lines).
    pub length_sq: Rational,
    /// Hull edge whose supporting line is one of the closest pair.
    pub edge: usize,
    /// How many hull edges attain the minimum width.
    pub ties: usize,
    /// `true` when tied edges give different box lengths (the definition
    /// then does not fix the aspect ratio).
    pub ambiguous: bool,
}

impl WidthBox {
    /// Squared aspect ratio `a² = length² / width²` (exact).
    pub fn aspect_sq(&self) -> Rational {
        if self.width_sq.is_zero() {
            Rational::ZERO
        } else {
            &self.length_sq / &self.width_sq
        }
    }
}

fn height(h: &[QPoint], i: usize, j: usize) -> Rational {
    let n = h.len();
    let d = &h[(i + 1) % n] - &h[i];
    d.cross(&(&h[j % n] - &h[i]))
}

fn length_sq_along(h: &[QPoint], i: usize) -> Rational {
    let n = h.len();
    let d = &h[(i + 1) % n] - &h[i];
    let dots: Vec<Rational> = h.iter().map(|p| p.dot(&d)).collect();
    let (mut lo, mut hi) = (dots[0].clone(), dots[0].clone());
    for v in &dots[1..] {
        if v < &lo {
            lo = v.clone();
        }
        if v > &hi {
            hi = v.clone();
        }
    }
    &(&hi - &lo).square() / &d.norm2()
}

/// Squared width for each hull edge by brute force (every vertex).
pub(crate) fn edge_widths_brute(h: &[QPoint]) -> Vec<Rational> {
    let n = h.len();
    (0..n)
        .map(|i| {
            let d = &h[(i + 1) % n] - &h[i];
            let mut best = Rational::ZERO;
            for j in 0..n {
                let v = height(h, i, j);
                if v > best {
                    best = v;
                }
            }
            &best.square() / &d.norm2()
        })
        .collect()
}

/// Squared width for each hull edge by rotating calipers: the antipodal
/// vertex advances monotonically as the edge turns.
pub(crate) fn edge_widths_calipers(h: &[QPoint]) -> Vec<Rational> {
    let n = h.len();
    if n < 3 {
        return vec![Rational::ZERO; n];
    }
    let mut j = 0usize;
    for c in 1..n {
        if height(h, 0, c) > height(h, 0, j) {
            j = c;
        }
    }
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut guard = 0;
        while height(h, i, j + 1) > height(h, i, j) && guard < n {
            j += 1;
            guard += 1;
        }
        let d = &h[(i + 1) % n] - &h[i];
        out.push(&height(h, i, j).square() / &d.norm2());
    }
    out
}

/// The minimum-width box (`None` for fewer than 3 vertices). The minimum
/// width of a polygon is attained with one supporting line flush with an
/// edge, so minimising over edges is exact.
pub(crate) fn min_width_box(h: &[QPoint]) -> Option<WidthBox> {
    if h.len() < 3 {
        return None;
    }
    let widths = edge_widths_calipers(h);
    let mut best = 0usize;
    for i in 1..widths.len() {
        if widths[i] < widths[best] {
            best = i;
        }
    }
    let tied: Vec<usize> = (0..widths.len())
        .filter(|&i| widths[i] == widths[best])
        .collect();
    let lengths: Vec<Rational> = tied.iter().map(|&i| length_sq_along(h, i)).collect();
    let ambiguous = lengths.iter().any(|l| l != &lengths[0]);
    Some(WidthBox {
        width_sq: widths[best].clone(),
        length_sq: lengths[0].clone(),
        edge: best,
        ties: tied.len(),
        ambiguous,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(i64, i64)]) -> Vec<QPoint> {
        v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
    }

    #[test]
    fn rectangle_critical_set_and_box() {
        let h = pts(&[(-2, -1), (2, -1), (2, 1), (-2, 1)]);
        let cs = critical_set(&h, &QPoint::from_ints(0, 0), 1);
        assert_eq!(cs.minima.len(), 4);
        assert_eq!(cs.maxima.len(), 4);
        assert!(cs.flats.is_empty());
        let b = min_width_box(&h).unwrap();
        assert_eq!(b.width_sq, Rational::from_int(4));
        assert_eq!(b.length_sq, Rational::from_int(16));
        assert_eq!(b.aspect_sq(), Rational::from_int(4));
        assert!(!b.ambiguous);
    }

    #[test]
    fn calipers_match_brute_force() {
        let h = pts(&[(0, 0), (10, 0), (12, 3), (9, 8), (3, 9), (-1, 4)]);
        assert_eq!(edge_widths_calipers(&h), edge_widths_brute(&h));
    }

    #[test]
    fn foot_at_vertex_is_one_sided_flat() {
        // Triangle (0,0),(3,0),(−3,3): centroid (0,1), foot on the bottom
        // edge is the vertex (0,0).
        let h = pts(&[(-3, 3), (0, 0), (3, 0)]);
        let c = QPoint::from_ints(0, 1);
        let ws: Vec<QPoint> = h.iter().map(|p| p - &c).collect();
        assert_eq!(
            classify(&ws, &QPoint::from_ints(0, -1)),
            LocalShape::OneSidedFlat
        );
    }
}
