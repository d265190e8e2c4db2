//! Tightness witnesses of a toleranced certificate: an exact convex polygon
//! `W` with `P_I ⊆ W ⊆ P_E` (a valid instance of `S(P_I, P_E)`, §2.1) and the
//! checker's own simulation of one push on it — rotate downhill on the radius
//! function of `W` about the origin (the support function) until the first
//! edge normal whose foot lies strictly inside its edge (a stable rest).

use std::cmp::Ordering;

use serde_json::Value;

use crate::exact::Sign;
use crate::geom::{QPoint, cross_sign};

use super::toleranced_zone::{WITNESS_COORD_BITS, Zone, ZoneError, locate, read_polygon, support};

/// Where a pushed polygon settles.
#[derive(Clone, Debug, PartialEq)]
pub enum PushResult {
    /// A stable rest: the outward normal of edge `edge` (`W[edge] → W[edge+1]`).
    Rest {
        /// Edge index (counter-clockwise ring).
        edge: usize,
        /// Its outward normal (a rational direction).
        normal: QPoint,
    },
    /// The push is degenerate (starts on an equilibrium, or meets a
    /// semi-stable edge end); the reason says which.
    Degenerate(String),
}

/// Parse a witness polygon (part frame), translate it to the zone's origin and
/// check `P_I ⊆ W ⊆ P_E` (closed). Every containment failure names a vertex.
pub fn read_witness(zone: &Zone, arr: &[Value], field: &str) -> Result<Vec<QPoint>, Vec<String>> {
    let w = read_polygon(arr, field, &zone.origin, WITNESS_COORD_BITS)
        .map_err(|e: ZoneError| vec![e.to_string()])?;
    let mut bad = Vec::new();
    for (i, v) in w.iter().enumerate() {
        if let (Ordering::Less, Some(e)) = locate(&zone.outer, v) {
            bad.push(format!(
                "vertex {i} lies outside the outer polygon P_E (beyond edge {e}): not an instance of S(P_I, P_E)"
            ));
        }
    }
    for (i, v) in zone.inner.iter().enumerate() {
        if let (Ordering::Less, Some(e)) = locate(&w, v) {
            bad.push(format!(
                "vertex {i} of P_I lies outside the witness (beyond its edge {e}): the witness does not contain P_I"
            ));
        }
    }
    if bad.is_empty() { Ok(w) } else { Err(bad) }
}

fn normal(w: &[QPoint], i: usize) -> QPoint {
    let e = &w[(i + 1) % w.len()] - &w[i];
    QPoint::new(e.y.clone(), -e.x.clone())
}

/// Push the counter-clockwise convex polygon `w` (origin strictly inside) with
/// contact direction `start`.
pub fn push_polygon(w: &[QPoint], start: &QPoint) -> PushResult {
    let n = w.len();
    let (_, at) = support(w, start);
    if at.len() > 1 {
        return PushResult::Degenerate(
            "the start direction is an edge normal of the witness (it starts on an equilibrium)"
                .into(),
        );
    }
    let Some(&k) = at.first() else {
        return PushResult::Degenerate("the witness has no vertices".into());
    };
    match cross_sign(start, &w[k]) {
        Sign::Zero => PushResult::Degenerate(format!(
            "the start direction points at witness vertex {k} (an unstable equilibrium)"
        )),
        // Contact clockwise of the ray: r decreases counter-clockwise.
        Sign::Negative => {
            let mut j = k;
            for _ in 0..n {
                let nj = normal(w, j);
                let next = &w[(j + 1) % n];
                match cross_sign(&nj, next) {
                    Sign::Positive => {
                        if cross_sign(&nj, &w[j]) == Sign::Zero {
                            return PushResult::Degenerate(format!(
                                "the foot of edge {j} is its end vertex {j} (semi-stable)"
                            ));
                        }
                        return PushResult::Rest {
                            edge: j,
                            normal: nj,
                        };
                    }
                    Sign::Zero => {
                        return PushResult::Degenerate(format!(
                            "the foot of edge {j} is its end vertex {} (semi-stable)",
                            (j + 1) % n
                        ));
                    }
                    Sign::Negative => j = (j + 1) % n,
                }
            }
            PushResult::Degenerate("no rest found (the origin is not inside the witness)".into())
        }
        // Contact counter-clockwise of the ray: r decreases clockwise.
        Sign::Positive => {
            let mut j = k;
            for _ in 0..n {
                let pj = (j + n - 1) % n;
                let nj = normal(w, pj);
                let prev = &w[pj];
                match cross_sign(&nj, prev) {
                    Sign::Negative => {
                        if cross_sign(&nj, &w[j]) == Sign::Zero {
                            return PushResult::Degenerate(format!(
                                "the foot of edge {pj} is its end vertex {j} (semi-stable)"
                            ));
                        }
                        return PushResult::Rest {
                            edge: pj,
                            normal: nj,
                        };
                    }
                    Sign::Zero => {
                        return PushResult::Degenerate(format!(
                            "the foot of edge {pj} is its end vertex {pj} (semi-stable)"
                        ));
                    }
                    Sign::Positive => j = pj,
                }
            }
            PushResult::Degenerate("no rest found (the origin is not inside the witness)".into())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_pushed_off_a_face_settles_on_the_nearest_face() {
        let w: Vec<QPoint> = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
            .iter()
            .map(|&(x, y)| QPoint::from_ints(x, y))
            .collect();
        // Contact direction 10° above +x: vertex (1,1) is counter-clockwise of
        // the ray, so it rotates clockwise back to the face normal (1,0).
        match push_polygon(&w, &QPoint::from_ints(10, 2)) {
            PushResult::Rest { normal, .. } => {
                assert_eq!(cross_sign(&normal, &QPoint::from_ints(1, 0)), Sign::Zero)
            }
            other => panic!("{other:?}"),
        }
        match push_polygon(&w, &QPoint::from_ints(2, 10)) {
            PushResult::Rest { normal, .. } => {
                assert_eq!(cross_sign(&normal, &QPoint::from_ints(0, 1)), Sign::Zero)
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            push_polygon(&w, &QPoint::from_ints(1, 1)),
            PushResult::Degenerate(_)
        ));
    }
}
