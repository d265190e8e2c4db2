//! The survey of tolerance pairs on which the §3 claims of the COM-locus
//! paper (`papers/com-locus-shape-variation.md`) are checked: nested squares,
//! the Lemma 1(c) notch family, an L-shape, a frame with a hole, seeded star
//! rings (some with holes) and convex cuts of their hulls.

use crate::exact::Rational;
use crate::geom::{HalfPlane, QPoint, QRegion, clip_ring, convex_hull};
use crate::locus::TolerancePair;

fn ring(pts: &[(i64, i64)]) -> Vec<QPoint> {
    pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
}

fn square(cx: i64, cy: i64, h: i64) -> Vec<QPoint> {
    ring(&[
        (cx - h, cy - h),
        (cx + h, cy - h),
        (cx + h, cy + h),
        (cx - h, cy + h),
    ])
}

/// `P_I` = the square of half-side 1 in `P_E` = the square of half-side 2,
/// both about the origin.
pub(crate) fn nested_squares_pair() -> (QRegion, QRegion) {
    (
        QRegion::simple(square(0, 0, 1)),
        QRegion::simple(square(0, 0, 2)),
    )
}

/// A square frame with a square hole (`P_I`: half-side 8, hole of half-side 5
/// about `(1, 0)`; `P_E`: half-side 10, hole of half-side 3 about `(1, 0)`).
pub(crate) fn frame_with_hole_pair() -> (QRegion, QRegion) {
    (
        QRegion {
            outline: square(0, 0, 8),
            holes: vec![square(1, 0, 5)],
        },
        QRegion {
            outline: square(0, 0, 10),
            holes: vec![square(1, 0, 3)],
        },
    )
}

/// The Lemma 1(c) counterexample family: `P_E = [0,20]×[0,2]`, `P_I = P_E`
/// minus the notch `[a,20]×[1,2]` (`0 < a < 20`). For direction `+x`,
/// `P*[x] = P_E` for `x ≤ a`, whose centroid is at `x = 10`.
pub(crate) fn notch_pair(a: &Rational) -> (QRegion, QRegion) {
    let outer = QRegion::simple(ring(&[(0, 0), (20, 0), (20, 2), (0, 2)]));
    let inner = QRegion::simple(vec![
        QPoint::from_ints(0, 0),
        QPoint::from_ints(20, 0),
        QPoint::from_ints(20, 1),
        QPoint::new(a.clone(), Rational::ONE),
        QPoint::new(a.clone(), Rational::from_int(2)),
        QPoint::from_ints(0, 2),
    ]);
    (inner, outer)
}

/// A deterministic star-shaped ring about the origin (`n` vertices, radii
/// 300…1000), from a linear congruential generator (generation only; the
/// integer vertices are then used exactly).
fn star(seed: u64, n: usize) -> Vec<QPoint> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 33) as f64 / (1u64 << 31) as f64
    };
    (0..n)
        .map(|i| {
            let th = 2.0 * std::f64::consts::PI * (i as f64 + 0.8 * next()) / n as f64;
            let r = 300.0 + 700.0 * next();
            QPoint::from_ints((r * th.cos()).round() as i64, (r * th.sin()).round() as i64)
        })
        .collect()
}

/// The survey of tolerance pairs: `(name, P_I, P_E)`.
pub(crate) fn survey_pairs(seed: u64) -> Vec<(String, QRegion, QRegion)> {
    let q = |n: i64, d: i64| Rational::from_frac(n, d).unwrap_or(Rational::ONE);
    let mut out = vec![
        {
            let (i, o) = nested_squares_pair();
            ("nested-squares".to_string(), i, o)
        },
        {
            let (i, o) = notch_pair(&Rational::from_int(18));
            ("notch-a18".to_string(), i, o)
        },
        (
            "L-shape-in-box".to_string(),
            QRegion::simple(ring(&[(0, 0), (8, 0), (8, 2), (2, 2), (2, 8), (0, 8)])),
            QRegion::simple(ring(&[(-1, -1), (9, -1), (9, 9), (-1, 9)])),
        ),
        {
            let (i, o) = frame_with_hole_pair();
            ("frame-with-hole".to_string(), i, o)
        },
    ];
    for t in 0..4u64 {
        let n = 5 + (t as usize * 3) % 7;
        let pts = star(seed ^ (t + 1), n);
        let lam = q(4 + t as i64, 10);
        let inner: Vec<QPoint> = pts.iter().map(|p| p.scale(&lam)).collect();
        let (mut o, mut i) = (QRegion::simple(pts.clone()), QRegion::simple(inner));
        if t % 2 == 1 {
            o.holes.push(square(10, 5, 4));
            i.holes.push(square(10, 5, 8));
        }
        out.push((format!("star-{t}"), i, o));
        let hull = convex_hull(&pts);
        if hull.len() >= 3 {
            let hp = HalfPlane::new(Rational::ONE, q(t as i64 - 1, 2), Rational::from_int(0));
            let cut = clip_ring(&hull, &hp);
            if cut.len() >= 3 {
                out.push((
                    format!("convex-cut-{t}"),
                    QRegion::simple(cut),
                    QRegion::simple(hull),
                ));
            }
        }
    }
    out
}

/// Validated survey pairs (a pair the generator made invalid is skipped).
pub(super) fn validated(seed: u64) -> Vec<(String, TolerancePair)> {
    survey_pairs(seed)
        .into_iter()
        .filter_map(|(n, i, o)| TolerancePair::new(&i, &o).ok().map(|p| (n, p)))
        .collect()
}
