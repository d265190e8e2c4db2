//! The 3D polytope kernel and the 3D centre-of-mass locus, tested against
//! independent oracles: brute-force hull facts, closed-form volumes, random
//! instances between `P_I` and `P_E`, and the f64 path.

use proptest::prelude::*;

use pushproof::exact::{Rational, Sign};
use pushproof::geom3::mass3::clipped_volume_moment;
use pushproof::geom3::{ConvexPolytope, Geom3Error, QPoint3, orient3d};
use pushproof::locus3d::{
    FastPair3, Lemma1Proof3, Locus3dError, TolerancePair3, com_locus_3d, com_locus_3d_f64,
    largest_displacement3_with, standard_directions,
};
use pushproof::split_mix::SplitMix64;

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap()
}

fn cube(h: i64) -> Vec<QPoint3> {
    let mut v = Vec::new();
    for x in [-h, h] {
        for y in [-h, h] {
            for z in [-h, h] {
                v.push(QPoint3::from_ints(x, y, z));
            }
        }
    }
    v
}

/// Random rational points near a sphere of radius `r` (coordinates k/8).
fn blob(rng: &mut SplitMix64, n: usize, r: i64) -> Vec<QPoint3> {
    let mut out = Vec::new();
    while out.len() < n {
        let (x, y, z) = (
            rng.int(-8 * r, 8 * r),
            rng.int(-8 * r, 8 * r),
            rng.int(-8 * r, 8 * r),
        );
        let n2 = x * x + y * y + z * z;
        if n2 <= 64 * r * r && n2 >= 36 * r * r {
            out.push(QPoint3::new(q(x, 8), q(y, 8), q(z, 8)));
        }
    }
    out
}

/// A generated pair: P_E = hull of a blob, P_I = P_E scaled by s about its
/// centroid plus a small offset (inside by convexity).
fn pair(seed: u64, n: usize) -> (Vec<QPoint3>, Vec<QPoint3>) {
    let mut rng = SplitMix64::new(seed);
    let outer = blob(&mut rng, n, 4);
    let pe = ConvexPolytope::from_points(&outer, "outer").unwrap();
    // Scale about the origin when it is inside (short numbers), else about
    // the centroid; either way P_I ⊆ P_E by convexity.
    let c = if pe.contains(&QPoint3::zero()) {
        QPoint3::zero()
    } else {
        pe.centroid().clone()
    };
    let s = q(rng.int(5, 9), 10);
    let inner: Vec<QPoint3> = pe
        .vertices()
        .iter()
        .map(|v| c.add(&v.sub(&c).scale(&s)))
        .collect();
    (inner, outer)
}

#[test]
fn hull_of_cube_has_eight_vertices_six_faces_volume_and_centroid() {
    let mut pts = cube(1);
    pts.push(QPoint3::zero()); // interior
    pts.push(QPoint3::from_ints(1, 0, 0)); // face centre
    pts.push(QPoint3::from_ints(1, 1, 0)); // edge midpoint
    let p = ConvexPolytope::from_points(&pts, "cube").unwrap();
    assert_eq!(p.vertices().len(), 8);
    assert_eq!(p.faces().len(), 6);
    assert!(p.faces().iter().all(|f| f.vertices.len() == 4));
    assert_eq!(p.edges().len(), 12);
    assert_eq!(p.volume(), &Rational::from_int(8));
    assert_eq!(p.centroid(), &QPoint3::zero());
    assert_eq!(p.non_extreme(), &[8, 9, 10]);
}

#[test]
fn hull_faces_are_supporting_planes_and_contain_every_input_point() {
    for seed in 0..20 {
        let mut rng = SplitMix64::new(seed);
        let pts = blob(&mut rng, 40, 3);
        let p = ConvexPolytope::from_points(&pts, "blob").unwrap();
        // Oracle: every face plane supports (all points on its inner side),
        // with at least three vertices on it; every vertex is extreme (it is
        // strictly outside the plane... of some face not containing it? use
        // Euler's formula and the input containment instead).
        for f in p.faces() {
            assert!(pts.iter().all(|x| f.normal.dot(x) <= f.offset));
            assert!(f.vertices.len() >= 3);
            for &i in &f.vertices {
                assert_eq!(f.normal.dot(&p.vertices()[i]), f.offset);
            }
        }
        let (v, e, fc) = (p.vertices().len(), p.edges().len(), p.faces().len());
        assert_eq!(v + fc, e + 2, "Euler");
        let distinct: std::collections::HashSet<&QPoint3> = pts.iter().collect();
        assert_eq!(v + p.non_extreme().len(), distinct.len());
        // Volume by an independent decomposition: tetrahedra from the
        // centroid to every face fan must sum to the same value.
        let c = p.centroid();
        let mut vol = Rational::ZERO;
        for f in p.face_polygons() {
            for w in f[1..].windows(2) {
                let d = f[0].sub(c).dot(&w[0].sub(c).cross(&w[1].sub(c)));
                vol += &(d * q(1, 6));
            }
        }
        assert_eq!(&vol, p.volume());
    }
}

#[test]
fn degenerate_inputs_get_typed_errors() {
    let flat: Vec<QPoint3> = (0..5).map(|i| QPoint3::from_ints(i, i * i, 0)).collect();
    assert!(matches!(
        ConvexPolytope::from_points(&flat, "x"),
        Err(Geom3Error::Coplanar { .. })
    ));
    let line: Vec<QPoint3> = (0..5)
        .map(|i| QPoint3::from_ints(i, 2 * i, 3 * i))
        .collect();
    assert!(matches!(
        ConvexPolytope::from_points(&line, "x"),
        Err(Geom3Error::Collinear { .. })
    ));
    let three = vec![QPoint3::from_ints(0, 0, 0); 3];
    assert!(matches!(
        ConvexPolytope::from_points(&three, "x"),
        Err(Geom3Error::TooFewPoints { count: 1, .. })
    ));
    let big = Rational::parse(&format!("1/{}", "7".repeat(120))).unwrap();
    let mut c = cube(1);
    c[3].x = big;
    assert!(matches!(
        ConvexPolytope::from_points(&c, "x"),
        Err(Geom3Error::CoordinateTooLarge { vertex: 3, .. })
    ));
    assert!(matches!(
        TolerancePair3::from_points(&cube(2), &cube(1)),
        Err(Locus3dError::InnerVertexOutside { .. })
    ));
}

#[test]
fn clipped_volume_and_moment_of_a_cube_match_closed_forms() {
    let p = ConvexPolytope::from_points(&cube(1), "cube").unwrap();
    let faces = p.face_polygons();
    let u = QPoint3::from_ints(1, 0, 0);
    for (n, d) in [(-1, 1), (-1, 3), (0, 1), (2, 5), (1, 1)] {
        let x = q(n, d);
        let (v, m) = clipped_volume_moment(&faces, &u, &x, true);
        // [-1, x] × [-1, 1]²: volume 4(x + 1), x-moment 2(x² − 1).
        assert_eq!(v, Rational::from_int(4) * (&x + &Rational::ONE));
        assert_eq!(m.x, Rational::from_int(2) * (&x * &x - Rational::ONE));
    }
}

#[test]
fn orient3d_matches_the_exact_determinant_on_near_degenerate_input() {
    let a = QPoint3::zero();
    let b = QPoint3::from_ints(1, 0, 0);
    let c = QPoint3::from_ints(0, 1, 0);
    let tiny = Rational::pow2(-200);
    let d = QPoint3::new(q(1, 3), q(1, 7), tiny.clone());
    assert_eq!(orient3d(&a, &b, &c, &d), Sign::Positive);
    let d = QPoint3::new(q(1, 3), q(1, 7), -tiny);
    assert_eq!(orient3d(&a, &b, &c, &d), Sign::Negative);
    assert_eq!(
        orient3d(&a, &b, &c, &QPoint3::from_ints(5, 6, 0)),
        Sign::Zero
    );
}

#[test]
fn cube_pair_largest_displacement_matches_the_closed_form() {
    // P_I = [-1,1]³, P_E = [-2,2]³, u = e_x. For 0 ≤ x ≤ 1:
    // V = 4(x+1) + 16(2−x), M = 2(x²−1) + 8(4−x²) ; F = M − xV = 0 ⇔
    // 2x² − 2 + 32 − 8x² − 4x² − 4x − 32x + 16x² = 0 ⇔ 6x² − 36x + 30 = 0
    // ⇔ x² − 6x + 5 = 0 ⇔ x = 1 (the root in [0, 1]).
    let pair = TolerancePair3::from_points(&cube(1), &cube(2)).unwrap();
    let ld = largest_displacement3_with(&pair, &QPoint3::from_ints(1, 0, 0), Lemma1Proof3::Full)
        .unwrap();
    assert_eq!(ld.m.cmp_rational(&Rational::ONE), std::cmp::Ordering::Equal);
    assert!(ld.witness.holds_as_stated());
}

#[test]
fn rigid_pair_has_a_point_locus_and_lemma_1c_fails_as_stated() {
    let pair = TolerancePair3::from_points(&cube(1), &cube(1)).unwrap();
    let ld = largest_displacement3_with(&pair, &QPoint3::from_ints(0, 0, 1), Lemma1Proof3::Full)
        .unwrap();
    assert_eq!(ld.m.sign(), Sign::Zero);
    assert!(!ld.witness.holds_as_stated());
    let locus = com_locus_3d(&pair, 6).unwrap();
    assert_eq!(locus.inner_volume, Rational::ZERO);
    assert!(locus.outer_contains(&QPoint3::zero()));
}

#[test]
fn gap_shrinks_and_inner_nests_in_outer_as_directions_grow() {
    let (inner, outer) = pair(7, 30);
    let pair = TolerancePair3::from_points(&inner, &outer).unwrap();
    let mut last_outer = None::<Rational>;
    for k in [6, 14, 26] {
        let l = com_locus_3d(&pair, k).unwrap();
        assert!(l.inner_volume <= l.outer_volume);
        for p in &l.inner_points {
            assert!(l.outer_contains(p));
        }
        if let Some(prev) = &last_outer {
            assert!(
                &l.outer_volume <= prev,
                "outer volume must not grow with nested sets"
            );
        }
        last_outer = Some(l.outer_volume.clone());
    }
}

#[test]
fn exact_and_f64_paths_agree_on_generated_pairs() {
    for seed in 0..12 {
        let (inner, outer) = pair(100 + seed, 24);
        let pair = TolerancePair3::from_points(&inner, &outer).unwrap();
        let f = |v: &[QPoint3]| v.iter().map(QPoint3::to_f64).collect::<Vec<_>>();
        let fast = FastPair3::new(&f(&inner), &f(&outer)).unwrap();
        let dirs = standard_directions(14).unwrap();
        let fd: Vec<[f64; 3]> = dirs.iter().map(QPoint3::to_f64).collect();
        let fl = com_locus_3d_f64(&fast, &fd).unwrap();
        for (j, u) in dirs.iter().enumerate() {
            let ld = largest_displacement3_with(&pair, u, Lemma1Proof3::Structural).unwrap();
            let m = ld.m.to_f64();
            assert!(
                (m - fl.m[j]).abs() <= 1e-9 * (1.0 + m.abs()),
                "seed {seed} dir {j}: {m} vs {}",
                fl.m[j]
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10))]

    /// Centroids of random instances P (convex hulls of P_I with random points
    /// of P_E, and non-convex unions P_I ∪ (P_E ∩ half-space)) lie in the
    /// certified outer polytope; each witness attains its facet: F changes
    /// sign exactly across the enclosure of m.
    #[test]
    fn instance_centroids_lie_in_the_certified_outer_polytope(seed in 0u64..1000, extra in 1usize..6) {
        let (inner, outer) = pair(seed, 12);
        let pair = TolerancePair3::from_points(&inner, &outer).unwrap();
        let locus = com_locus_3d(&pair, 6).unwrap();
        let mut rng = SplitMix64::new(seed ^ 0xABCD);
        let pe = pair.outer();
        // Convex instances.
        let mut pts = pair.inner().vertices().to_vec();
        for _ in 0..extra {
            let (a, b) = (rng.int(0, pe.vertices().len() as i64 - 1) as usize, rng.int(0, 7));
            let t = q(b, 7);
            let c = pe.centroid();
            pts.push(c.lerp(&pe.vertices()[a], &(Rational::ONE - &t * &t / Rational::from_int(49))));
        }
        let p = ConvexPolytope::from_points(&pts, "instance").unwrap();
        prop_assert!(locus.outer_contains(p.centroid()));
        // Non-convex instance: P_I ∪ (P_E ∩ {⟨a, p⟩ ≥ b}).
        let a = QPoint3::from_ints(rng.int(-3, 3), rng.int(-3, 3), rng.int(1, 3));
        let (lo, hi) = pe.support_range(&a);
        let b = &lo + &((&hi - &lo) * q(rng.int(0, 8), 8));
        let (ve, me) = clipped_volume_moment(&pe.face_polygons(), &a, &b, false);
        let (vi, mi) = clipped_volume_moment(&pair.inner().face_polygons(), &a, &b, false);
        let v = pair.inner().volume() + &ve - &vi;
        let m = pair.inner().centroid().scale(pair.inner().volume()).add(&me).sub(&mi);
        let c = m.scale(&v.recip().unwrap());
        prop_assert!(locus.outer_contains(&c));
        // Witnesses: F(lo) ≥ 0 ≥ F(hi) on the enclosure of each m_j.
        for f in &locus.facets {
            let ev = pushproof::locus3d::MinmaxEval3::new(&pair, &f.dir).unwrap();
            prop_assert!(ev.f_at(&f.m_enclosure.lo).sign() != Sign::Negative);
            prop_assert!(ev.f_at(&f.m_enclosure.hi).sign() != Sign::Positive);
            prop_assert!(f.dir.dot(&f.witness_centroid) < f.bound);
        }
    }
}
