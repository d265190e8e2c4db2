//! The linear-time strictly-convex path of validation against the general
//! checks it skips (kept as the oracle: `validate(region, false)`), and the
//! hull it hands over against [`convex_hull`](crate::geom::convex_hull).

use super::*;
use crate::geom::convex_hull;
use proptest::prelude::*;

fn ring_of(v: &[(i64, i64)], s: &Rational) -> Vec<QPoint> {
    v.iter()
        .map(|&(x, y)| QPoint::new(&Rational::from_int(x) * s, &Rational::from_int(y) * s))
        .collect()
}

/// Fast and oracle validation agree on everything: the same issues (same
/// order, same wording), or the same region, notes, area and centroid; and
/// a hull handed over is the hull of the normalized outline.
fn assert_same(region: &QRegion) -> Result<(), TestCaseError> {
    let fast = validate(region.clone(), true);
    let slow = validate(region.clone(), false);
    prop_assert_eq!(&validate_region_with_notes(region), &fast);
    match (fast, slow) {
        (Ok(f), Ok(s)) => {
            prop_assert!(s.outline_hull.is_none());
            prop_assert_eq!(&f.region, &s.region);
            prop_assert_eq!(&f.notes, &s.notes);
            prop_assert_eq!(&f.area_centroid, &s.area_centroid);
            if let Some(h) = &f.outline_hull {
                prop_assert_eq!(h, &convex_hull(&s.region.outline));
            }
        }
        (Err(f), Err(s)) => {
            prop_assert_eq!(&f, &s);
            prop_assert_eq!(format_issues(&f), format_issues(&s));
        }
        (f, s) => prop_assert!(false, "fast {:?} vs oracle {:?}", f, s),
    }
    Ok(())
}

/// A strictly convex ring: the hull of random grid points (even
/// coordinates, so edge midpoints are grid points too).
fn convex_ring() -> impl Strategy<Value = Vec<(i64, i64)>> {
    proptest::collection::vec((-500i64..501, -500i64..501), 3..40).prop_map(|v| {
        let q: Vec<QPoint> = v
            .iter()
            .map(|&(x, y)| QPoint::from_ints(2 * x, 2 * y))
            .collect();
        convex_hull(&q)
            .iter()
            .map(|p| {
                let int = |r: &Rational| i64::try_from(r.numer()).unwrap();
                (int(&p.x), int(&p.y))
            })
            .collect()
    })
}

/// How a convex ring is presented or spoiled.
#[derive(Clone, Copy, Debug)]
enum Twist {
    AsIs,
    /// A repeated vertex (removed with a note; still convex).
    Repeat(usize),
    /// The closing vertex repeated.
    Closed,
    /// An edge midpoint inserted (collinear: not strictly convex).
    Midpoint(usize),
    /// The ring walked twice (every turn convex, winding two).
    Twice,
    /// Two vertices swapped (usually self-intersecting).
    Swap(usize, usize),
    /// A vertex moved inward to the centroid of its neighbours (reflex or collinear).
    Dent(usize),
}

fn twist() -> impl Strategy<Value = Twist> {
    prop_oneof![
        3 => Just(Twist::AsIs),
        1 => (0usize..64).prop_map(Twist::Repeat),
        1 => Just(Twist::Closed),
        1 => (0usize..64).prop_map(Twist::Midpoint),
        1 => Just(Twist::Twice),
        1 => (0usize..64, 0usize..64).prop_map(|(a, b)| Twist::Swap(a, b)),
        1 => (0usize..64).prop_map(Twist::Dent),
    ]
}

fn apply(mut r: Vec<(i64, i64)>, t: Twist, rotate: usize, reverse: bool) -> Vec<(i64, i64)> {
    let n = r.len();
    if n == 0 {
        return r;
    }
    r.rotate_left(rotate % n);
    if reverse {
        r.reverse();
    }
    match t {
        Twist::AsIs => {}
        Twist::Repeat(i) => {
            let p = r[i % n];
            r.insert(i % n, p);
        }
        Twist::Closed => r.push(r[0]),
        Twist::Midpoint(i) => {
            let (a, b) = (r[i % n], r[(i + 1) % n]);
            r.insert(i % n + 1, ((a.0 + b.0) / 2, (a.1 + b.1) / 2));
        }
        Twist::Twice => r.extend(r.clone()),
        Twist::Swap(a, b) => r.swap(a % n, b % n),
        Twist::Dent(i) => {
            let (a, b) = (r[(i + n - 1) % n], r[(i + 1) % n]);
            r[i % n] = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
        }
    }
    r
}

/// Scales: integers, a rational grid, huge (near the 2^62 grid limit and
/// beyond it), tiny (2^-60: a large common denominator, still on the grid)
/// and 2^-70 (off the grid: the general rational predicates).
fn scale() -> impl Strategy<Value = Rational> {
    prop_oneof![
        Just(Rational::ONE),
        (1i64..20, 1i64..20).prop_map(|(p, q)| Rational::from_frac(p, q).unwrap()),
        Just(Rational::pow2(50)),
        Just(Rational::pow2(55)),
        Just(Rational::pow2(-60)),
        Just(Rational::pow2(-70)),
        Just(-Rational::ONE),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    /// Convex rings, as given or spoiled (repeated, closed, collinear,
    /// doubly wound, swapped, dented), either orientation, any start, at
    /// any scale: the convex path decides exactly as the general checks.
    #[test]
    fn convex_path_decides_as_the_general_checks(
        ring in convex_ring(),
        t in twist(),
        rotate in 0usize..64,
        reverse in any::<bool>(),
        s in scale(),
    ) {
        let r = apply(ring, t, rotate, reverse);
        assert_same(&QRegion::simple(ring_of(&r, &s)))?;
    }

    /// A convex outline with holes (inside, touching, outside): the sweep
    /// still runs, and everything agrees.
    #[test]
    fn convex_outline_with_holes_decides_as_the_general_checks(
        ring in convex_ring(),
        holes in proptest::collection::vec(convex_ring(), 1..3),
        shrink in 1i64..8,
    ) {
        let s = Rational::ONE;
        let small = Rational::from_frac(1, shrink).unwrap();
        let region = QRegion {
            outline: ring_of(&ring, &s),
            holes: holes.iter().map(|h| ring_of(h, &small)).collect(),
        };
        assert_same(&region)?;
    }

    /// Random small rings (self-intersecting, repeated, collinear, spiky).
    #[test]
    fn random_rings_decide_as_the_general_checks(
        r in proptest::collection::vec((-4i64..5, -4i64..5), 0..10),
        s in scale(),
    ) {
        assert_same(&QRegion::simple(ring_of(&r, &s)))?;
    }
}

#[test]
fn pentagram_turns_one_way_but_winds_twice() {
    // Every vertex of the pentagram turns left, the total turning is 4π.
    let star = [(0, 10), (-6, -8), (10, 3), (-10, 3), (6, -8)];
    let f = Rational::small_integer_frame(&ring_of(&star, &Rational::ONE)).unwrap();
    assert_eq!(convex_turn(&f.coords), None);
    let e = validate_region(&QRegion::simple(ring_of(&star, &Rational::ONE))).unwrap_err();
    assert!(
        e.iter()
            .any(|i| matches!(i, RegionIssue::SelfIntersection { .. })),
        "{e:?}"
    );
    assert_same(&QRegion::simple(ring_of(&star, &Rational::ONE))).unwrap();
}

#[test]
fn convex_turn_of_squares_and_degenerate_rings() {
    let sq = [(0, 0), (2, 0), (2, 2), (0, 2)];
    let f = |v: &[(i64, i64)]| convex_turn(v);
    assert_eq!(f(&sq), Some(Orientation::CounterClockwise));
    let mut cw = sq;
    cw.reverse();
    assert_eq!(f(&cw), Some(Orientation::Clockwise));
    assert_eq!(f(&[(0, 0), (1, 0), (2, 0), (1, 1)]), None);
    assert_eq!(f(&[(0, 0), (1, 0)]), None);
    assert_eq!(f(&[(0, 0), (1, 0), (0, 0), (1, 0)]), None);
    let v = validate_region_with_notes(&QRegion::simple(ring_of(&cw, &Rational::ONE))).unwrap();
    assert_eq!(
        v.outline_hull.unwrap(),
        convex_hull(&ring_of(&sq, &Rational::ONE))
    );
}
