//! The integer fast path of the re-derivation against the rational path it
//! replaces (the reference, kept as the fallback): identical transfer
//! functions on generated convex parts (integer and rational coordinates,
//! centre-of-mass overrides, parallel edges, centrally and 4-fold symmetric
//! parts, near-degenerate and oversized coordinates), the integer difference
//! body against the hull of all pairwise differences, and the 256-bit
//! products against big integers.

use dashu::integer::IBig;
use proptest::prelude::*;

use super::integer_path;
use super::*;
use crate::geom::{QRegion, convex_hull};

fn part_of(points: &[QPoint], com: Option<QPoint>) -> Option<Part> {
    let hull = convex_hull(points);
    if hull.len() < 3 {
        return None;
    }
    Part::new(QRegion::simple(hull), com, None, None).ok()
}

/// Both paths on one part: the integer path gives exactly the rational
/// path's result whenever that succeeds, and gives up when it fails.
fn paths_agree(part: &Part) {
    let push = push_steps_rational(part);
    match integer_path::push_steps(part) {
        Some(fast) => assert_eq!(Ok(fast), push, "push, hull {:?}", part.hull),
        None => assert!(
            push.is_err() || !fits(part),
            "the integer push path gave up on {:?}",
            part.hull
        ),
    }
    let squeeze = squeeze_steps_rational(part);
    match integer_path::squeeze_steps(part) {
        Some(fast) => assert_eq!(Ok(fast), squeeze, "squeeze, hull {:?}", part.hull),
        None => assert!(
            squeeze.is_err() || !fits(part),
            "the integer squeeze path gave up on {:?}",
            part.hull
        ),
    }
    assert_eq!(push_steps(part), push);
    assert_eq!(squeeze_steps(part), squeeze);
}

/// Coordinates small enough that the integer path must decide.
fn fits(part: &Part) -> bool {
    part.hull
        .iter()
        .chain([&part.com])
        .all(|p| p.x.bit_size() < 60 && p.y.bit_size() < 60)
}

fn ints(v: &[(i64, i64)]) -> Vec<QPoint> {
    v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
}

/// Regular-ish polygons, squares, rectangles, parallel edges, symmetric
/// and semi-stable cases.
#[test]
fn integer_path_matches_the_rational_path_on_special_parts() {
    let shapes: Vec<Vec<(i64, i64)>> = vec![
        vec![(0, 0), (3, 0), (3, 3), (0, 3)],
        vec![(0, 0), (4, 0), (4, 2), (0, 2)],
        vec![(1, 0), (0, 1), (-1, 0), (0, -1)],
        vec![(2, 0), (1, 2), (-1, 2), (-2, 0), (-1, -2), (1, -2)],
        vec![
            (2, 1),
            (1, 2),
            (-1, 2),
            (-2, 1),
            (-2, -1),
            (-1, -2),
            (1, -2),
            (2, -1),
        ],
        vec![(0, 0), (7, 0), (2, 5)],
        vec![(0, 0), (1, 0), (-1, 3), (-1, 1)],
        vec![(0, 0), (1, 0), (-3, 1), (-1, 0)],
        vec![(0, 0), (10, 0), (9, 2), (1, 3)],
        vec![(0, 0), (6, 0), (6, 1), (0, 1)],
        vec![(0, 0), (5, 0), (8, 3), (6, 7), (1, 6), (-2, 3)],
        vec![(-3, -1), (3, -1), (3, 1), (-3, 1)],
    ];
    for s in &shapes {
        let part = part_of(&ints(s), None).unwrap();
        paths_agree(&part);
        // Centre-of-mass overrides at vertices' feet (semi-stable points)
        // and off-centre.
        for (cx, cy, d) in [(1, 1, 3), (1, 0, 2), (2, 1, 5), (0, 1, 7)] {
            let c = QPoint::new(
                Rational::from_frac(cx, d).unwrap(),
                Rational::from_frac(cy, d).unwrap(),
            );
            if let Some(p) = part_of(&ints(s), Some(c)) {
                paths_agree(&p);
            }
        }
        // Rational coordinates: each vertex divided by its own denominator
        // keeps the shape similar only when uniform, so scale uniformly.
        let scaled: Vec<QPoint> = ints(s)
            .iter()
            .map(|p| QPoint::new(&p.x / &Rational::from_int(7), &p.y / &Rational::from_int(3)))
            .collect();
        paths_agree(&part_of(&scaled, None).unwrap());
    }
    // The semi-stable triangle (COM foot exactly at a vertex).
    let tri = part_of(
        &ints(&[(0, 0), (4, 0), (0, 4)]),
        Some(QPoint::from_ints(0, 1)),
    );
    if let Some(t) = tri {
        paths_agree(&t);
    }
}

/// Coordinates beyond the integer path's range: it gives up and the
/// rational path decides (the public functions still give the result).
#[test]
fn oversized_coordinates_fall_back_to_the_rational_path() {
    let big = Rational::pow2(130);
    let pts: Vec<QPoint> = [(0, 0), (3, 0), (2, 2), (0, 1)]
        .iter()
        .map(|&(x, y)| {
            QPoint::new(
                &Rational::from_int(x) * &big + Rational::ONE,
                &Rational::from_int(y) * &big,
            )
        })
        .collect();
    let part = part_of(&pts, None).unwrap();
    assert_eq!(integer_path::push_steps(&part), None);
    assert_eq!(integer_path::squeeze_steps(&part), None);
    assert_eq!(push_steps(&part), push_steps_rational(&part));
    assert_eq!(squeeze_steps(&part), squeeze_steps_rational(&part));
    assert!(push_steps(&part).is_ok() && squeeze_steps(&part).is_ok());
    // Denominators beyond the range too (coprime, their product > 2^126).
    let dx = IBig::from(1u128 << 70) + IBig::from(1u8);
    let dy = IBig::from(1u128 << 70) + IBig::from(3u8);
    let unit = IBig::from(1u128 << 70);
    let pts: Vec<QPoint> = [(0, 0), (3, 0), (2, 2), (0, 1)]
        .iter()
        .map(|&(x, y)| {
            QPoint::new(
                Rational::from_big(IBig::from(x) * &unit, dx.clone()).unwrap(),
                Rational::from_big(IBig::from(y) * &unit, dy.clone()).unwrap(),
            )
        })
        .collect();
    let part = part_of(&pts, None).unwrap();
    assert_eq!(integer_path::push_steps(&part), None);
    assert_eq!(push_steps(&part), push_steps_rational(&part));
    assert_eq!(squeeze_steps(&part), squeeze_steps_rational(&part));
    // Invalid hulls: the integer path gives up, the rational path names the
    // error.
    let good = part_of(&ints(&[(0, 0), (4, 0), (0, 4)]), None).unwrap();
    let mut cw = good.clone();
    cw.hull.reverse();
    assert_eq!(integer_path::push_steps(&cw), None);
    assert_eq!(integer_path::squeeze_steps(&cw), None);
    assert!(matches!(
        push_steps(&cw),
        Err(RederiveError::NotStrictlyConvex(_))
    ));
    let mut outside = good.clone();
    outside.com = QPoint::from_ints(5, 5);
    assert_eq!(integer_path::push_steps(&outside), None);
    assert!(matches!(
        push_steps(&outside),
        Err(RederiveError::ComNotInside(_))
    ));
    assert_eq!(squeeze_steps(&outside), squeeze_steps_rational(&outside));
}

fn point_set() -> impl Strategy<Value = Vec<(i64, i64)>> {
    prop::collection::vec((-40i64..=40, -40i64..=40), 3..24)
}

/// `(x, y)` rotated by `q·π/2`.
fn rot(p: (i64, i64), q: u32) -> (i64, i64) {
    (0..q).fold(p, |(x, y), _| (-y, x))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 192, ..ProptestConfig::default() })]

    /// Random convex parts (hull of random grid points) at several scales,
    /// including huge ones whose products need 256 bits.
    #[test]
    fn integer_path_matches_the_rational_path(
        pts in point_set(),
        shift in 0u32..3,
        den in 1i64..12,
    ) {
        let scale = [Rational::ONE, Rational::pow2(40), Rational::pow2(100)][shift as usize].clone();
        let d = Rational::from_int(den);
        let pts: Vec<QPoint> = pts
            .iter()
            .map(|&(x, y)| QPoint::new(
                &(&Rational::from_int(x) * &scale) / &d,
                &Rational::from_int(y) * &scale,
            ))
            .collect();
        if let Some(part) = part_of(&pts, None) {
            paths_agree(&part);
        }
    }

    /// Centrally symmetric (parallel edges in pairs) and 4-fold symmetric
    /// parts, and centre-of-mass overrides.
    #[test]
    fn integer_path_matches_on_symmetric_parts_and_overrides(
        pts in point_set(),
        fold in 0u32..3,
        com in (-3i64..=3, -3i64..=3, 1i64..5),
    ) {
        let mut all: Vec<(i64, i64)> = pts.clone();
        let copies = [1u32, 2, 4][fold as usize];
        for p in &pts {
            for q in 1..copies {
                all.push(rot(*p, q * 4 / copies));
            }
        }
        let pts = ints(&all);
        if let Some(part) = part_of(&pts, None) {
            paths_agree(&part);
            let c = QPoint::new(
                &part.com.x + &Rational::from_frac(com.0, com.2).unwrap(),
                &part.com.y + &Rational::from_frac(com.1, com.2).unwrap(),
            );
            if let Some(p) = part_of(&pts, Some(c)) {
                paths_agree(&p);
            }
            // A centre of mass at a vertex's foot on an edge line is a
            // semi-stable point: overrides at vertex midpoints hit them.
            let h = &part.hull;
            let mid = QPoint::new(
                &(&h[0].x + &h[1].x) / &Rational::from_int(2),
                &(&(&h[0].y + &h[1].y) / &Rational::from_int(2)) + &Rational::from_frac(1, 3).unwrap(),
            );
            if let Some(p) = part_of(&pts, Some(mid)) {
                paths_agree(&p);
            }
        }
    }

    /// Near-degenerate parts: large coordinates with almost collinear
    /// vertices (tiny turns).
    #[test]
    fn integer_path_matches_on_near_degenerate_parts(
        n in 4usize..12,
        bumps in prop::collection::vec(1i64..3, 12),
    ) {
        let r = 1i64 << 40;
        // Points on a flat parabola y = t² with huge x spacing.
        let mut pts: Vec<(i64, i64)> = (0..n as i64).map(|t| (t * r, t * t + bumps[t as usize])).collect();
        pts.push((r * (n as i64) / 2, -(1 << 50)));
        let pts = ints(&pts);
        if let Some(part) = part_of(&pts, None) {
            paths_agree(&part);
        }
    }

    /// The integer difference body is the hull of all differences
    /// `h_i − h_j` (an independent route), in the rational merge's order.
    #[test]
    fn integer_difference_body_is_the_hull_of_differences(pts in point_set()) {
        let hull = convex_hull(&ints(&pts));
        prop_assume!(hull.len() >= 3);
        let merged = difference_body(&hull);
        let mut diffs = Vec::new();
        for a in &hull {
            for b in &hull {
                diffs.push(QPoint::new(&a.x - &b.x, &a.y - &b.y));
            }
        }
        let oracle = convex_hull(&diffs);
        prop_assert_eq!(merged.len(), oracle.len());
        let at = oracle.iter().position(|p| *p == merged[0]).unwrap();
        for (i, m) in merged.iter().enumerate() {
            prop_assert_eq!(m, &oracle[(at + i) % oracle.len()]);
        }
        let int_hull: Vec<IVecPair> = pts_of(&hull);
        let int_body = integer_difference_body(&int_hull).unwrap();
        prop_assert_eq!(int_body, pts_of(&merged));
    }

    /// The exact 256-bit product comparison against big integers.
    #[test]
    fn products_compare_as_big_integers(
        a in any::<i128>(), b in any::<i128>(), c in any::<i128>(), d in any::<i128>(),
        small in any::<bool>(), negate in any::<bool>(),
    ) {
        let (a, b, c, d) = if small {
            (a >> 70, b >> 70, c >> 70, d >> 70)
        } else {
            (a, b, c, d)
        };
        let lhs = IBig::from(a) * IBig::from(b);
        let rhs = IBig::from(c) * IBig::from(d);
        let rhs = if negate { -rhs } else { rhs };
        prop_assert_eq!(integer_path::cmp_products(a, b, c, d, negate), lhs.cmp(&rhs));
        prop_assert_eq!(integer_path::cmp_products(a, b, a, b, false), std::cmp::Ordering::Equal);
    }
}

type IVecPair = (i128, i128);

fn pts_of(v: &[QPoint]) -> Vec<IVecPair> {
    v.iter()
        .map(|p| {
            (
                i128::try_from(p.x.numer().clone()).unwrap(),
                i128::try_from(p.y.numer().clone()).unwrap(),
            )
        })
        .collect()
}

fn integer_difference_body(h: &[IVecPair]) -> Option<Vec<IVecPair>> {
    integer_path::difference_body_of_pairs(h)
}
