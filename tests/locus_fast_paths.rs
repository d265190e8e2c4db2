//! The fast exact paths of the 2D locus pinned against the reference exact
//! paths, on generated pairs (star-shaped non-convex, with holes, convex;
//! rational vertices and rational directions so the common-denominator
//! integer frame has `D, E > 1`):
//!
//! * `MinmaxEval` (integer frame, suffix sums) against `MinmaxPieces` (the
//!   rational sweep over every piece): breakpoints, every piece's
//!   polynomials, values and signs at breakpoints and at random rationals,
//!   the root piece;
//! * `MinmaxEval::instance_at` (centroid of `P*[x]` from `A`, `M`, `∫s`)
//!   against `minmax_instance` (exact half-plane clipping + `area_centroid`);
//! * `Lemma1Proof::Structural` (root bracket tightened by Newton's method,
//!   checked by exact signs) against `Lemma1Proof::Full` (root isolated on
//!   the whole piece by Sturm bisection): the same algebraic `m`;
//! * the locus's witness centroids against clipping;
//! * `ring_area` (balanced sum) against the signed-area formula.

use proptest::prelude::*;
use pushproof::exact::{Dir, Rational, Sign};
use pushproof::geom::{QPoint, QRegion, convex_hull, twice_signed_area};
use pushproof::locus::convex::ring_area;
use pushproof::locus::{
    Lemma1Proof, MinmaxEval, MinmaxPieces, TolerancePair, com_locus, largest_displacement_with,
    minmax_instance,
};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap()
}

fn star_points(radii: &[u32], jitter: &[u8]) -> Vec<QPoint> {
    let n = radii.len();
    (0..n)
        .map(|i| {
            let th = 2.0 * std::f64::consts::PI * (i as f64 + jitter[i] as f64 / 320.0) / n as f64;
            let r = radii[i] as f64;
            QPoint::from_ints((r * th.cos()).round() as i64, (r * th.sin()).round() as i64)
        })
        .collect()
}

fn square(cx: i64, cy: i64, h: i64) -> Vec<QPoint> {
    let mut v = vec![
        QPoint::from_ints(cx - h, cy - h),
        QPoint::from_ints(cx + h, cy - h),
        QPoint::from_ints(cx + h, cy + h),
        QPoint::from_ints(cx - h, cy + h),
    ];
    v.reverse();
    v
}

/// kind 0: star, `P_I = λ·P_E`; 1: star with nested square holes; 2: convex
/// hull, `P_I = λ·P_E`; 3: star with `P_E` scaled by a rational (rational
/// vertices on both sides).
fn build(radii: &[u32], jitter: &[u8], lambda: i64, kind: u8) -> Option<TolerancePair> {
    let mut pts = star_points(radii, jitter);
    if kind == 2 {
        pts = convex_hull(&pts);
    }
    if kind == 3 {
        let s = q(7, 3);
        pts = pts.iter().map(|p| p.scale(&s)).collect();
    }
    let lam = q(lambda, 10);
    let mut outer = QRegion::simple(pts.clone());
    let mut inner = QRegion::simple(pts.iter().map(|p| p.scale(&lam)).collect());
    if kind == 1 {
        outer.holes.push(square(10, 5, 4));
        inner.holes.push(square(10, 5, 8));
    }
    TolerancePair::new(&inner, &outer).ok()
}

fn pair_strategy() -> impl Strategy<Value = TolerancePair> {
    (5usize..10)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(300u32..1000, n),
                prop::collection::vec(0u8..=255, n),
                3i64..10,
                0u8..4,
            )
        })
        .prop_filter_map("invalid after rounding", |(r, j, l, k)| build(&r, &j, l, k))
}

/// Integer or rational direction.
fn dir_strategy() -> impl Strategy<Value = Dir> {
    (-9i64..10, -9i64..10, 1i64..5, 1i64..5)
        .prop_filter_map("zero", |(a, b, da, db)| Dir::new(q(a, da), q(b, db)))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn integer_slab_evaluation_equals_the_rational_sweep(
        pair in pair_strategy(),
        u in dir_strategy(),
        ts in prop::collection::vec(0i64..=1000, 6),
    ) {
        let ev = MinmaxEval::new(&pair, &u).unwrap();
        let sw = MinmaxPieces::new(&pair, &u).unwrap();
        prop_assert_eq!(ev.breakpoints(), sw.breakpoints());
        prop_assert_eq!(ev.x_min(), sw.x_min());
        prop_assert_eq!(ev.x_max(), sw.x_max());
        let n = sw.piece_count();
        prop_assert_eq!(ev.piece_count(), n);
        for j in 0..n {
            prop_assert_eq!(ev.piece(j), sw.piece(j), "piece {}", j);
        }
        for i in 0..=n {
            prop_assert_eq!(ev.values_at_break(i), sw.values_at_break(i), "break {}", i);
            prop_assert_eq!(ev.signs_at_break(i), sw.signs_at_break(i), "break {}", i);
        }
        let root = (0..n).find(|&j| sw.signs_at_break(j + 1).map(|s| s.1) != Some(Sign::Positive));
        prop_assert_eq!(ev.root_piece().map(|r| r.0), root);
        // Random rationals across (and beyond) the breakpoint range.
        let (lo, hi) = (sw.x_min() - &Rational::ONE, sw.x_max() + &Rational::ONE);
        for t in ts {
            let x = &lo + &((&hi - &lo) * q(t, 1000) + q(1, 7));
            prop_assert_eq!(ev.values_at(&x), (sw.area_at(&x), sw.moment_at(&x)));
            prop_assert_eq!(ev.signs_at(&x).1, sw.f_at(&x).sign());
        }
    }

    #[test]
    fn witness_instance_from_integrals_equals_clipping(
        pair in pair_strategy(),
        u in dir_strategy(),
        ts in prop::collection::vec(0i64..=1000, 4),
    ) {
        let ev = MinmaxEval::new(&pair, &u).unwrap();
        let (lo, hi) = (ev.x_min() - &Rational::ONE, ev.x_max() + &Rational::ONE);
        let mut xs: Vec<Rational> = ts.iter().map(|&t| &lo + &((&hi - &lo) * q(t, 1000))).collect();
        xs.extend(ev.breakpoints().iter().take(3).cloned());
        for x in xs {
            let inst = minmax_instance(&pair, &u, &x);
            let (area, c) = ev.instance_at(&x).unwrap();
            prop_assert_eq!(&area, &inst.area, "area at {}", x);
            prop_assert_eq!(&c, &inst.centroid, "centroid at {}", x);
        }
    }

    #[test]
    fn structural_m_with_newton_bracket_equals_full_isolation(
        pair in pair_strategy(),
        u in dir_strategy(),
    ) {
        let st = largest_displacement_with(&pair, &u, Lemma1Proof::Structural).unwrap();
        let full = largest_displacement_with(&pair, &u, Lemma1Proof::Full).unwrap();
        prop_assert_eq!(&st.m, &full.m);
        prop_assert_eq!(st.witness.root_piece, full.witness.root_piece);
        prop_assert_eq!(&st.witness.strict_after_m, &full.witness.strict_after_m);
        let rf = full.witness.pieces.iter().find(|f| f.index == full.witness.root_piece);
        prop_assert_eq!(st.witness.pieces.first(), rf);
        // The 64-bit enclosure is at most 2^-64 wide and holds m.
        let e = st.enclosure(64);
        prop_assert!(&e.hi - &e.lo <= Rational::pow2(-64));
        prop_assert!(st.m.cmp_rational(&e.lo) != std::cmp::Ordering::Less);
        prop_assert!(st.m.cmp_rational(&e.hi) != std::cmp::Ordering::Greater);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    #[test]
    fn locus_witness_centroids_equal_clipping_and_areas_the_signed_formula(
        pair in pair_strategy(),
        k in 3usize..9,
    ) {
        let l = com_locus(pair.inner(), pair.outer(), k).unwrap();
        for f in &l.facets {
            let inst = minmax_instance(&pair, &f.dir, &f.witness_x);
            prop_assert_eq!(&f.witness_centroid, &inst.centroid);
        }
        for poly in [&l.outer, &l.inner] {
            let a2 = twice_signed_area(poly);
            let want = if poly.len() < 3 { Rational::ZERO } else { (a2 * Rational::pow2(-1)).abs() };
            prop_assert_eq!(ring_area(poly), want);
        }
    }
}
