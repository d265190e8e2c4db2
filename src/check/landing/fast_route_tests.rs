//! The shared-enclosure [`lands`], the memoised [`angle_lower`] and
//! [`angle_enclosure`] against the routes they replace (kept here as
//! oracles): the separate `strictly_inside` / `at_zero` / `cmp_positions`
//! tests, and the angle bounds computed directly on the given vector.

use super::*;
use proptest::prelude::*;

/// The composition `lands` was before it shared enclosures (the oracle).
fn lands_reference(a: &QPoint, b: &QPoint, e: &Enclosed, k: u32) -> Verdict {
    let lo_in = strictly_inside(a, b, &e.lo, k);
    let hi_in = strictly_inside(a, b, &e.hi, k);
    if lo_in && hi_in {
        let ordered = short_arc_reference(e, a, k)
            || cmp_positions(&e.lo, a, &e.hi, a, k) != Ordering::Greater;
        if ordered {
            Verdict::Inside
        } else {
            Verdict::Straddles
        }
    } else if !lo_in && !hi_in {
        if !at_zero(b, a, k) && cmp_positions(&e.hi, &e.lo, b, a, k) != Ordering::Less {
            Verdict::Straddles
        } else {
            Verdict::Outside
        }
    } else {
        Verdict::Straddles
    }
}

/// The short-arc filter as it was (images collected in a vector).
fn short_arc_reference(e: &Enclosed, a: &QPoint, k: u32) -> bool {
    let iv = |p: &QPoint| (p.x.enclosure(), p.y.enclosure());
    let (lo, hi, a) = (iv(&e.lo), iv(&e.hi), iv(a));
    let cross = |p: &IvPoint, q: &IvPoint| (p.0 * q.1 - p.1 * q.0).sign();
    let dot = |p: &IvPoint, q: &IvPoint| (p.0 * q.0 + p.1 * q.1).sign();
    let outside = |p: &IvPoint| {
        cross(&lo, p) == Some(Sign::Negative)
            || cross(p, &hi) == Some(Sign::Negative)
            || dot(&lo, p) == Some(Sign::Negative)
    };
    let images: Vec<IvPoint> = match k {
        2 => vec![a, (-a.0, -a.1)],
        4 => vec![a, (-a.1, a.0), (-a.0, -a.1), (a.1, -a.0)],
        _ => vec![a],
    };
    images.iter().all(outside)
}

/// `angle_enclosure` on the vector as given, no memo (the oracle).
fn angle_enclosure_reference(p: &QPoint, bits: u32) -> RInterval {
    match to_dir(p) {
        Some(d) => angle_of_dir(&d, bits),
        None => RInterval::point(Rational::ZERO),
    }
}

/// `(x, y)·2^shift` (shift may be negative), optionally over 3 and 7.
fn point(x: i64, y: i64, shift: i32, frac: bool) -> QPoint {
    let s = Rational::pow2(shift);
    let (mut px, mut py) = (&Rational::from_int(x) * &s, &Rational::from_int(y) * &s);
    if frac {
        px = &px / &Rational::from_int(3);
        py = &py / &Rational::from_int(7);
    }
    QPoint::new(px, py)
}

fn small() -> impl Strategy<Value = (i64, i64)> {
    prop_oneof![
        (-6i64..7, -6i64..7),
        (-1_000_000i64..1_000_000, -1_000_000i64..1_000_000),
        (proptest::num::i64::ANY, proptest::num::i64::ANY),
    ]
    .prop_filter("nonzero", |(x, y)| *x != 0 || *y != 0)
}

/// Points of the test: the images of `p` under the symmetry, `p` itself
/// scaled, and the given others (near-ties and exact ties).
fn candidates(p: &QPoint, others: &[QPoint]) -> Vec<QPoint> {
    let mut v = vec![
        p.clone(),
        QPoint::new(-&p.x, -&p.y),
        QPoint::new(-&p.y, p.x.clone()),
        QPoint::new(p.y.clone(), -&p.x),
        QPoint::new(&p.x * &Rational::pow2(100), &p.y * &Rational::pow2(100)),
    ];
    v.extend_from_slice(others);
    v
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// `lands` gives the verdict of the composition of the separate tests,
    /// for rotated directions (at coarse and fine precisions, so some
    /// straddle), arc ends near and on the enclosure and its images, axes,
    /// and coordinates from 2^-100 to 2^100 times 64-bit integers.
    #[test]
    fn lands_is_the_composition_of_the_separate_tests(
        d in small(), a in small(), shift in -100i32..100, frac in any::<bool>(),
        num in -2000i64..2000, den in 1i64..1000, bits in prop::sample::select(vec![1u32, 4, 64]),
    ) {
        let from = point(d.0, d.1, shift, frac);
        let delta = Rational::from_frac(num, den).unwrap();
        let e = rotate_enclosed(&from, &delta, bits).unwrap();
        let a = point(a.0, a.1, -shift, !frac);
        let axes = [QPoint::from_ints(1, 0), QPoint::from_ints(0, -1), QPoint::from_ints(-3, 0)];
        let mut others = vec![e.lo.clone(), e.hi.clone(), from.clone()];
        others.extend(axes.iter().cloned());
        let pts = candidates(&a, &others);
        for k in [1u32, 2, 4] {
            for x in &pts {
                for y in &pts {
                    prop_assert_eq!(
                        lands(x, y, &e, k),
                        lands_reference(x, y, &e, k),
                        "a={:?} b={:?} e={:?} k={}", x, y, e, k
                    );
                }
            }
            // Degenerate enclosures (a point, or reversed ends) too.
            for f in [
                Enclosed { lo: e.lo.clone(), hi: e.lo.clone() },
                Enclosed { lo: e.hi.clone(), hi: e.lo.clone() },
            ] {
                for x in &pts {
                    prop_assert_eq!(lands(x, &e.hi, &f, k), lands_reference(x, &e.hi, &f, k));
                    prop_assert_eq!(lands(&e.lo, x, &f, k), lands_reference(&e.lo, x, &f, k));
                }
            }
        }
    }

    /// The memoised `angle_enclosure` is the enclosure of the vector as
    /// given, for any positive scaling (the memo key is the normalized
    /// direction), near the axes, at 0, π/2, π, 3π/2 and near 2π.
    #[test]
    fn angle_enclosure_is_the_direct_enclosure(
        d in small(), shift in -100i32..100, frac in any::<bool>(),
        bits in prop::sample::select(vec![16u32, 64]),
    ) {
        let p = point(d.0, d.1, shift, frac);
        let near_axes = [
            QPoint::new(Rational::ONE, Rational::pow2(-100)),
            QPoint::new(Rational::ONE, -&Rational::pow2(-100)),
            QPoint::new(Rational::pow2(-100), Rational::ONE),
            QPoint::new(-&Rational::ONE, Rational::pow2(-90)),
            QPoint::from_ints(0, 5),
            QPoint::from_ints(-5, 0),
            QPoint::from_ints(0, -5),
            QPoint::from_ints(5, 0),
        ];
        for q in candidates(&p, &near_axes) {
            let want = angle_enclosure_reference(&q, bits);
            prop_assert_eq!(&angle_enclosure(&q, bits), &want, "{:?}", q);
            prop_assert_eq!(&angle_enclosure(&q, bits), &want, "memo hit {:?}", q);
            let scaled = QPoint::new(&q.x * &Rational::from_int(12345), &q.y * &Rational::from_int(12345));
            prop_assert_eq!(&angle_enclosure(&scaled, bits), &want, "scaled {:?}", q);
            prop_assert_eq!(angle_lower(&scaled, bits), angle_lower(&q, bits));
        }
    }
}

/// The exact fallback of `angle_lower` (the f64 box of a direction on the
/// positive x-axis from below wraps around 0, so `angle_interval` refuses
/// it) gives the exact route's bound, memoised or not.
#[test]
fn angle_lower_fallback_is_the_exact_bound() {
    clear_enclosure_memo();
    // (1, -2^-1100): the y enclosure is [-tiny, 0] (underflow), which meets
    // the positive x-axis: the f64 route declines.
    let p = QPoint::new(Rational::ONE, -&Rational::pow2(-1100));
    let n = to_dir(&p).unwrap().normalized();
    assert!(
        crate::exact::enclosure::angle_interval(n.x().enclosure(), n.y().enclosure()).is_none()
    );
    let want = angle_of_dir(&n, 64).lo;
    assert_eq!(angle_lower(&p, 64), want);
    assert_eq!(angle_lower(&p, 64), want);
    assert_eq!(angle_enclosure(&p, 64), angle_of_dir(&n, 64));
    assert_eq!(angle_lower(&QPoint::from_ints(0, 0), 64), Rational::ZERO);
    assert_eq!(
        angle_enclosure(&QPoint::from_ints(0, 0), 64),
        RInterval::point(Rational::ZERO)
    );
}

/// The angle memos keep their values across being emptied when full.
#[test]
fn angle_memos_survive_clearing_when_full() {
    clear_enclosure_memo();
    let pts: Vec<QPoint> = (1..(memo::CAPACITY as i64 + 50))
        .map(|i| QPoint::from_ints(i * 7 + 1, 3 - i))
        .collect();
    let first: Vec<Rational> = pts.iter().map(|p| angle_lower(p, 64)).collect();
    for (p, want) in pts.iter().zip(&first).step_by(97) {
        assert_eq!(&angle_lower(p, 64), want);
        assert_eq!(angle_enclosure(p, 64), angle_enclosure_reference(p, 64));
    }
}

/// Integers of every size around the `i128` limits: small ones, 64-bit
/// ones, ones just below and above `2^63` and `2^127`, and a few beyond.
fn wide_int() -> impl Strategy<Value = IBig> {
    prop_oneof![
        (-1000i64..1000).prop_map(IBig::from),
        any::<i64>().prop_map(IBig::from),
        (any::<i64>(), 0usize..130, -3i64..4)
            .prop_map(|(m, s, d)| (IBig::from(m) << s) + IBig::from(d)),
        (any::<i128>()).prop_map(IBig::from),
        (any::<i128>(), 1usize..70).prop_map(|(m, s)| IBig::from(m) << s),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// The `i128` route of `integer_product` gives the big-integer
    /// products exactly, and falls back (to the same values) whenever a
    /// factor or a product does not fit.
    #[test]
    fn integer_product_is_the_big_integer_product(
        ax in wide_int(), ay in wide_int(), bx in wide_int(), by in wide_int(),
        conjugate in any::<bool>(),
    ) {
        let (a, b) = ((ax, ay), (bx, by));
        let fast = integer_product(&a, &b, conjugate);
        let big = integer_product_big(&a, &b, conjugate);
        prop_assert_eq!(&fast.x, &big.x);
        prop_assert_eq!(&fast.y, &big.y);
        if let Some((x, y)) = small_product(&a, &b, conjugate) {
            prop_assert_eq!(Rational::from_ibig(IBig::from(x)), big.x);
            prop_assert_eq!(Rational::from_ibig(IBig::from(y)), big.y);
        }
    }
}

/// The `i128` route is taken on the products a 512-vertex part's landings
/// form (a rest on the integer grid times a 64-bit rotation enclosure), and
/// at the exact overflow edge it falls back.
#[test]
fn integer_product_takes_the_small_route_when_it_fits() {
    let rest = (IBig::from(-1_234_567i64), IBig::from(2_000_001i64));
    let rot = (
        (IBig::ONE << 69usize) - IBig::from(12_345u32),
        IBig::from(987_654_321_987i64),
    );
    assert!(small_product(&rest, &rot, false).is_some());
    assert!(small_product(&rest, &rot, true).is_some());
    let max = IBig::from(i128::MAX);
    let edge = (max.clone(), IBig::ZERO);
    let one = (IBig::ONE, IBig::ZERO);
    assert!(small_product(&edge, &one, false).is_some());
    let two = (IBig::from(2u8), IBig::ZERO);
    assert!(small_product(&edge, &two, false).is_none());
    let p = integer_product(&edge, &two, false);
    assert_eq!(p.x, Rational::from_ibig(max * IBig::from(2u8)));
}
