//! Property tests of the exact 2D centre-of-mass locus (`pushproof::locus`).
//!
//! Generated pairs `P_I ⊆ P_E` (integer or rational vertices, built so that
//! containment holds by construction and then re-checked exactly):
//! * **star**: `P_E` a random star-shaped polygon about the origin (vertices
//!   in increasing angle, radii 300…1000, rounded to integers), `P_I = λ·P_E`
//!   with rational `λ ∈ {3/10 … 9/10}` (a star-shaped set contains its
//!   shrunken copies about a kernel point); optionally a square hole in
//!   `P_E` inside a bigger square hole of `P_I` — non-convex, with holes;
//! * **convex**: `P_E` the convex hull of such points, `P_I` either `P_E`
//!   scaled about its vertex average, or `P_E` clipped by a half-plane
//!   through the vertex average (boundaries touching).
//!
//! Random valid instances `P` (`P_I ⊆ P ⊆ P_E`), built exactly:
//! * `P*[x]` for a random rational `x` and a random integer direction;
//! * grid mixtures `P = P_I ∪ (P_E ∩ ⋃ C)` for a random subset of the cells
//!   `C` of a random `g × g` grid over `P_E`'s bounding box, whose area and
//!   moment are `|P_I| + Σ_C (|P_E ∩ C| − |P_I ∩ C|)` (cells have disjoint
//!   interiors and `P_I ∩ C ⊆ P_E ∩ C`).

use proptest::prelude::*;
use pushproof::exact::{Dir, Rational};
use pushproof::geom::{
    HalfPlane, Point, QPoint, QRegion, Region, area_centroid, clip_region, clip_ring, convex_hull,
};
use pushproof::locus::convex::in_convex;
use pushproof::locus::fast::{FastPair, com_locus_f64_dirs};
use pushproof::locus::{
    ComLocus, Lemma1Proof, LocusError, TolerancePair, com_locus, functional, largest_displacement,
    largest_displacement_with, minmax_instance, spanning_directions,
};
use std::cmp::Ordering;

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap()
}

fn star_points(radii: &[u32], jitter: &[u8]) -> Vec<QPoint> {
    let n = radii.len();
    (0..n)
        .map(|i| {
            let th =
                2.0 * std::f64::consts::PI * (i as f64 + jitter[i % jitter.len()] as f64 / 320.0)
                    / n as f64;
            let r = radii[i] as f64;
            QPoint::from_ints((r * th.cos()).round() as i64, (r * th.sin()).round() as i64)
        })
        .collect()
}

fn square(cx: i64, cy: i64, h: i64) -> Vec<QPoint> {
    vec![
        QPoint::from_ints(cx - h, cy - h),
        QPoint::from_ints(cx + h, cy - h),
        QPoint::from_ints(cx + h, cy + h),
        QPoint::from_ints(cx - h, cy + h),
    ]
}

#[derive(Clone, Debug)]
struct PairSpec {
    radii: Vec<u32>,
    jitter: Vec<u8>,
    lambda: i64,
    kind: u8,
    cut: (i64, i64),
}

fn pair_spec() -> impl Strategy<Value = PairSpec> {
    (5usize..11)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(300u32..1000, n),
                prop::collection::vec(0u8..=255, n),
                3i64..10,
                0u8..4,
                (-5i64..6, -5i64..6),
            )
        })
        .prop_map(|(radii, jitter, lambda, kind, cut)| PairSpec {
            radii,
            jitter,
            lambda,
            kind,
            cut,
        })
}

/// Build the regions of a spec: kind 0 star, 1 star with holes, 2 convex
/// scaled, 3 convex clipped. `None` when the rounding made it invalid.
fn build(spec: &PairSpec) -> Option<(QRegion, QRegion)> {
    let pts = star_points(&spec.radii, &spec.jitter);
    let lam = q(spec.lambda, 10);
    match spec.kind {
        0 | 1 => {
            let inner_outline: Vec<QPoint> = pts.iter().map(|p| p.scale(&lam)).collect();
            let mut outer = QRegion::simple(pts);
            let mut inner = QRegion::simple(inner_outline);
            if spec.kind == 1 {
                outer.holes.push(square(10, 5, 4));
                inner.holes.push(square(10, 5, 8));
            }
            Some((inner, outer))
        }
        _ => {
            let hull = convex_hull(&pts);
            if hull.len() < 3 {
                return None;
            }
            let nq = Rational::from_int(hull.len() as i64);
            let cx = hull.iter().map(|p| p.x.clone()).sum::<Rational>() / nq.clone();
            let cy = hull.iter().map(|p| p.y.clone()).sum::<Rational>() / nq;
            let c = QPoint::new(cx, cy);
            let inner = if spec.kind == 2 {
                hull.iter().map(|p| &c + &(p - &c).scale(&lam)).collect()
            } else {
                let (a, b) = spec.cut;
                let (a, b) = if a == 0 && b == 0 { (1, 0) } else { (a, b) };
                let hp = HalfPlane::new(
                    Rational::from_int(a),
                    Rational::from_int(b),
                    &c.x * &Rational::from_int(a) + &c.y * &Rational::from_int(b),
                );
                clip_ring(&hull, &hp)
            };
            Some((QRegion::simple(inner), QRegion::simple(hull)))
        }
    }
}

fn region_ac(r: &QRegion) -> (Rational, QPoint) {
    if r.outline.is_empty() {
        return (Rational::ZERO, QPoint::from_ints(0, 0));
    }
    area_centroid(r).unwrap_or((Rational::ZERO, QPoint::from_ints(0, 0)))
}

/// Exact centroid of `P_I ∪ (P_E ∩ ⋃ selected cells)`.
fn mixture_centroid(pair: &TolerancePair, g: usize, mask: u64) -> QPoint {
    let o = &pair.outer().outline;
    let min = |f: &dyn Fn(&QPoint) -> Rational| o.iter().map(f).min().unwrap();
    let max = |f: &dyn Fn(&QPoint) -> Rational| o.iter().map(f).max().unwrap();
    let (x0, x1) = (min(&|p| p.x.clone()), max(&|p| p.x.clone()));
    let (y0, y1) = (min(&|p| p.y.clone()), max(&|p| p.y.clone()));
    let gq = Rational::from_int(g as i64);
    let (dx, dy) = ((&x1 - &x0) / gq.clone(), (&y1 - &y0) / gq);
    let (ai, ci) = (pair.inner_area().clone(), pair.inner_centroid().clone());
    let mut area = ai.clone();
    let mut mx = &ai * &ci.x;
    let mut my = &ai * &ci.y;
    for i in 0..g {
        for j in 0..g {
            if mask >> ((i * g + j) % 64) & 1 == 0 {
                continue;
            }
            let a = &x0 + &(&dx * &Rational::from_int(i as i64));
            let b = &a + &dx;
            let c = &y0 + &(&dy * &Rational::from_int(j as i64));
            let d = &c + &dy;
            let hps = [
                HalfPlane::new(-Rational::ONE, Rational::ZERO, -a.clone()),
                HalfPlane::new(Rational::ONE, Rational::ZERO, b),
                HalfPlane::new(Rational::ZERO, -Rational::ONE, -c.clone()),
                HalfPlane::new(Rational::ZERO, Rational::ONE, d),
            ];
            let clip = |r: &QRegion| hps.iter().fold(r.clone(), |acc, h| clip_region(&acc, h));
            let (ae, ce) = region_ac(&clip(pair.outer()));
            let (aii, cii) = region_ac(&clip(pair.inner()));
            area = area + &ae - &aii;
            mx = mx + &ae * &ce.x - &aii * &cii.x;
            my = my + &ae * &ce.y - &aii * &cii.y;
        }
    }
    QPoint::new(mx / area.clone(), my / area)
}

/// Theorem 2 for one instance centroid: below every `m_j` (exact), inside
/// the outer polygon both as half-planes and as the vertex polygon.
fn check_inside(locus: &ComLocus, c: &QPoint) -> Result<(), TestCaseError> {
    for f in &locus.facets {
        let proj = functional(&f.dir, c);
        prop_assert!(
            f.m.cmp_rational(&proj) != Ordering::Less,
            "centroid beyond m_j in direction {:?}",
            f.dir
        );
    }
    prop_assert!(locus.outer_contains(c));
    prop_assert!(in_convex(c, &locus.outer));
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_instances_have_their_centroid_in_the_certified_outer_polygon(
        spec in pair_spec(),
        k in 3usize..9,
        xs in prop::collection::vec((-20i64..21, -20i64..21, 0i64..=64), 3),
        g in 2usize..6,
        mask in any::<u64>(),
    ) {
        let Some((inner, outer)) = build(&spec) else { return Ok(()) };
        let pair = match TolerancePair::new(&inner, &outer) {
            Ok(p) => p,
            Err(LocusError::InvalidInner { .. } | LocusError::InvalidOuter { .. }) => return Ok(()),
            Err(e) => return Err(TestCaseError::fail(format!("containment by construction rejected: {e}"))),
        };
        let locus = com_locus(&inner, &outer, k).unwrap();
        prop_assert!(locus.inner_area <= locus.outer_area);
        for c in &locus.inner {
            check_inside(&locus, c)?;
        }
        // Instances P*[x] for random directions and x.
        for (a, b, frac) in &xs {
            let Some(v) = Dir::from_ints(*a, *b) else { continue };
            let proj: Vec<Rational> = outer.outline.iter().map(|p| functional(&v, p)).collect();
            let (lo, hi) = (proj.iter().min().unwrap().clone(), proj.iter().max().unwrap().clone());
            let x = &lo + &((&hi - &lo) * q(*frac, 64));
            let inst = minmax_instance(&pair, &v, &x);
            check_inside(&locus, &inst.centroid)?;
        }
        // A grid mixture, and P_I, P_E themselves.
        check_inside(&locus, &mixture_centroid(&pair, g, mask))?;
        check_inside(&locus, pair.inner_centroid())?;
        check_inside(&locus, pair.outer_centroid())?;
    }

    #[test]
    fn the_witness_attains_its_facet(spec in pair_spec(), j in 0usize..6) {
        let Some((inner, outer)) = build(&spec) else { return Ok(()) };
        let Ok(pair) = TolerancePair::new(&inner, &outer) else { return Ok(()) };
        let dirs = spanning_directions(6).unwrap();
        let u = &dirs[j];
        let d = largest_displacement(&pair, u).unwrap();
        // The three proof modes agree on m and on part (c) of Lemma 1.
        for mode in [Lemma1Proof::Monotone, Lemma1Proof::Structural] {
            let other = largest_displacement_with(&pair, u, mode).unwrap();
            prop_assert!(other.m == d.m);
            prop_assert_eq!(&other.witness.strict_after_m, &d.witness.strict_after_m);
        }
        let g = |x: &Rational| functional(u, &minmax_instance(&pair, u, x).centroid);
        match d.m.exact() {
            Some(m) => prop_assert_eq!(&g(m), m),
            None => {
                let enc = d.enclosure(110);
                prop_assert!(enc.width() < Rational::pow2(-100));
                // The fixed point of X_c(P*[·]) (by clipping, independent of the
                // polynomials) is in (lo, hi): G(lo) > lo, G(hi) < hi.
                let (glo, ghi) = (g(&enc.lo), g(&enc.hi));
                prop_assert!(glo > enc.lo && ghi < enc.hi);
                // Both witness centroids are within the enclosure and not beyond m.
                prop_assert!(enc.contains(&glo) && enc.contains(&ghi));
                prop_assert!(d.m.cmp_rational(&glo) != Ordering::Less);
                prop_assert!(d.m.cmp_rational(&ghi) != Ordering::Less);
            }
        }
        prop_assert!(d.witness.pieces.iter().all(|f| f.area_roots == Some(0)));
    }
}

fn approx_region(r: &QRegion) -> Region<f64> {
    r.approx()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    /// The f64 path agrees with the exact one: for each of 3 directions,
    /// `|m_f64 − m| ≤ 4·n·ε·D·(area(P_E)/area(P_I))`, `D` the extent of `P_E`
    /// in units of the functional `⟨u, ·⟩`.
    #[test]
    fn fast_path_agrees_with_exact_path(spec in pair_spec(), rot in 0usize..64) {
        let Some((inner, outer)) = build(&spec) else { return Ok(()) };
        let Ok(pair) = TolerancePair::new(&inner, &outer) else { return Ok(()) };
        let fast = FastPair::new(&approx_region(pair.inner()), &approx_region(pair.outer())).unwrap();
        let dirs = spanning_directions(64).unwrap();
        let n = pair.vertex_count() as f64;
        let ratio = pair.outer_area().to_f64() / pair.inner_area().to_f64();
        for t in 0..3 {
            let u = &dirs[(rot + 21 * t) % 64];
            let d = largest_displacement(&pair, u).unwrap();
            let extent = (d.eval.x_max() - d.eval.x_min()).to_f64();
            let bound = 4.0 * n * f64::EPSILON * extent * ratio;
            let uf = Point::new(u.x().to_f64(), u.y().to_f64());
            let enc = d.enclosure(80);
            // Both f64 paths: the fixed-point iteration (default) and the sweep.
            for mf in [fast.largest_displacement(uf.clone()).unwrap(), fast.largest_displacement_sweep(uf.clone()).unwrap()] {
                let err = (Rational::from_f64(mf).unwrap() - enc.mid()).abs().to_f64();
                prop_assert!(err <= bound, "m error {err:e} over bound {bound:e}");
            }
            // The f64 witness (the centroid of P*[x] at the last iterate x)
            // attains its facet within the same bound.
            let (_, wc) = fast.largest_displacement_and_witness(uf.clone()).unwrap();
            let wc = wc.unwrap();
            let proj = Rational::from_f64(uf.x * wc.x + uf.y * wc.y).unwrap();
            let err = (proj - enc.mid()).abs().to_f64();
            prop_assert!(err <= 2.0 * bound, "witness facet error {err:e} over {bound:e}");
        }
    }
}

#[test]
fn fast_locus_matches_exact_locus_on_a_star_with_holes() {
    let spec = PairSpec {
        radii: vec![900, 400, 800, 350, 950, 500, 700],
        jitter: vec![10, 200, 50, 90, 0, 120, 30],
        lambda: 7,
        kind: 1,
        cut: (0, 0),
    };
    let (inner, outer) = build(&spec).unwrap();
    let exact = com_locus(&inner, &outer, 16).unwrap();
    let dirs: Vec<Point<f64>> = exact
        .directions
        .iter()
        .map(|u| Point::new(u.x().to_f64(), u.y().to_f64()))
        .collect();
    let fast = com_locus_f64_dirs(&inner.approx(), &outer.approx(), &dirs).unwrap();
    for ((m, mf), u) in exact.m.iter().zip(&fast.m).zip(&dirs) {
        // Support values in length units: m / |u|.
        let norm = (u.x * u.x + u.y * u.y).sqrt();
        assert!((m.mid().to_f64() - mf).abs() / norm < 1e-9, "{m:?} vs {mf}");
    }
    let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(1e-300);
    assert!(rel(exact.outer_area.to_f64(), fast.outer_area) < 1e-9);
    assert!(rel(exact.inner_area.to_f64(), fast.inner_area) < 1e-9);
    assert!(rel(exact.gap.mid().to_f64(), fast.gap) < 1e-6);
}

#[test]
fn gap_shrinks_as_k_grows() {
    let spec = PairSpec {
        radii: vec![900, 400, 800, 350, 950, 500, 700],
        jitter: vec![10, 200, 50, 90, 0, 120, 30],
        lambda: 7,
        kind: 1,
        cut: (0, 0),
    };
    let (inner, outer) = build(&spec).unwrap();
    let mut prev: Option<ComLocus> = None;
    for k in [4usize, 8, 16, 64] {
        let l = com_locus(&inner, &outer, k).unwrap();
        assert!(l.inner_area < l.outer_area);
        if let Some(p) = &prev {
            assert!(
                l.gap_upper() < p.gap_upper(),
                "k={k}: gap {} !< {}",
                l.gap_upper().to_f64(),
                p.gap_upper().to_f64()
            );
            // Nested directions: outer polygons shrink, inner ones grow.
            assert!(l.outer_area <= p.outer_area && l.inner_area >= p.inner_area);
        }
        prev = Some(l);
    }
}

#[test]
fn bad_input_gets_typed_errors() {
    let big = QRegion::simple(square(0, 0, 10));
    let small = QRegion::simple(square(0, 0, 5));
    // P_I ⊄ P_E (swapped).
    assert!(matches!(
        com_locus(&big, &small, 8),
        Err(LocusError::InnerVertexOutside { vertex: 0, .. })
    ));
    // Invalid polygon.
    let bow = QRegion::simple(vec![
        QPoint::from_ints(0, 0),
        QPoint::from_ints(2, 2),
        QPoint::from_ints(2, 0),
        QPoint::from_ints(0, 2),
    ]);
    assert!(matches!(
        com_locus(&bow, &big, 8),
        Err(LocusError::InvalidInner { .. })
    ));
    // k < 3.
    assert_eq!(
        com_locus(&small, &big, 2).unwrap_err(),
        LocusError::TooFewDirections { k: 2 }
    );
    // A hole of P_E inside P_I.
    let holed = QRegion {
        outline: square(0, 0, 10),
        holes: vec![square(0, 0, 1)],
    };
    let err = com_locus(&small, &holed, 8).unwrap_err();
    assert!(
        matches!(err, LocusError::OuterBoundaryInsideInner { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("hole 0"));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    /// Generated pairs (convex, non-convex, with holes): the certificate of
    /// the exact locus is accepted by the trusted checker, which brackets
    /// every m_j by its own exact clipping, decides P_I ⊆ P_E with its own
    /// code and recomputes every witness centroid.
    #[test]
    fn generated_locus_certificates_pass_the_trusted_checker(spec in pair_spec(), k in 3usize..12) {
        let Some((inner, outer)) = build(&spec) else { return Ok(()) };
        if TolerancePair::new(&inner, &outer).is_err() {
            return Ok(());
        }
        let locus = com_locus(&inner, &outer, k).unwrap();
        let cert = pushproof::locus::locus_certificate(&inner, &outer, &locus);
        let r = pushproof::check::check_document(&cert).unwrap();
        prop_assert!(r.is_valid(), "{:?}", r.violations);
    }
}
