//! Pins the status of every §4 (2D) claim of the centre-of-mass locus paper
//! (`src/claims/locus_section4.rs`), plus property tests of the §4 library
//! code (`locus::{steiner, hammer, fatness, thin_box, comb}`) against
//! independent oracles written from the definitions.

use proptest::prelude::*;

use pushproof::exact::{Rational, enclosure};
use pushproof::geom::QPoint;
use pushproof::locus::comb::{Comb, comb_facts, comb_offset_cover};
use pushproof::locus::convex_body::{ConvexPolygon, Section4Error};
use pushproof::locus::hammer::{chord_ratio_in_direction, hammer_distance, max_chord_ratio};
use pushproof::locus::steiner::steiner_check;
use pushproof::locus::thin_box::{ThinBox, thin_box_boundaries, thin_box_facts};

#[path = "support/claim_status.rs"]
mod claim_status;
use claim_status::expect;

fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap()
}

#[test]
fn locus_thm5_def1_fatness_2d() {
    expect("locus.thm5.def1-fatness-2d", "confirmed-certified");
}

#[test]
fn locus_sec4_necessity() {
    expect("locus.sec4.necessity", "confirmed-exact");
}

#[test]
fn locus_sec4_1_pe_within_offset() {
    expect("locus.sec4.1.pe-within-offset", "confirmed-exact");
}

#[test]
fn locus_sec4_1_areas_centroids() {
    expect("locus.sec4.1.areas-centroids", "confirmed-exact");
}

/// Known failure of the paper (documented): λ < 2ε²/(L − ε) does not imply
/// V(Q⁺[L/2]) > V(P_I); the exact threshold is ε²/(2L − ε).
#[test]
fn locus_sec4_1_q_exceeds_pi() {
    let ev = expect("locus.sec4.1.q-exceeds-pi", "refuted");
    assert!(ev.detail().contains("ε²/(2L − ε)"));
    let inst = ev.instance().unwrap();
    assert_eq!(inst["lambda"], "1/9");
    assert_eq!(inst["boundary"]["lambda_star"], "1/19");
}

/// Known failure of the paper (documented): X_c(P*[L/2]) > L/4 needs
/// λ < ε²(L+ε)/((2L+ε)(L−ε)).
#[test]
fn locus_sec4_1_com_beyond_l4() {
    let ev = expect("locus.sec4.1.com-beyond-l4", "refuted");
    let inst = ev.instance().unwrap();
    // L = 10, ε = 1: 11/(21·9) = 11/189.
    assert_eq!(inst["boundary"]["lambda_star"], "11/189");
}

#[test]
fn locus_sec4_2_comb_fatness() {
    expect("locus.sec4.2.comb-fatness", "confirmed-numerical");
}

#[test]
fn locus_sec4_2_pe_within_offset() {
    expect("locus.sec4.2.pe-within-offset", "confirmed-exact");
}

#[test]
fn locus_sec4_2_centroid_zero() {
    expect("locus.sec4.2.centroid-zero", "confirmed-exact");
}

#[test]
fn locus_sec4_2_q_more_than_half() {
    expect("locus.sec4.2.q-more-than-half", "confirmed-exact");
}

/// Known failure of the paper's text for strips well below ε/2 (documented
/// in the claim): V(Q⁺[0]) < V(P_I) holds only for ε below an algebraic ε*.
#[test]
fn locus_sec4_2_q_less_than_pi() {
    let ev = expect("locus.sec4.2.q-less-than-pi", "refuted");
    assert_eq!(ev.instance().unwrap()["N"], 5);
}

#[test]
fn locus_sec4_2_q_centroid_beyond_l4() {
    expect("locus.sec4.2.q-centroid-beyond-l4", "confirmed-exact");
}

#[test]
fn locus_sec4_2_com_beyond_l16() {
    expect("locus.sec4.2.com-beyond-l16", "confirmed-exact");
}

#[test]
fn locus_lemma3_steiner_2d() {
    expect("locus.lemma3.steiner-2d", "confirmed-certified");
}

#[test]
fn locus_lemma4_chord_ratio_2d() {
    expect("locus.lemma4.chord-ratio-2d", "confirmed-exact");
}

#[test]
fn locus_lemma4_triangles_attain() {
    expect("locus.lemma4.triangles-attain", "confirmed-exact");
}

#[test]
fn locus_lemma4_distance_2d() {
    expect("locus.lemma4.distance-2d", "confirmed-exact");
}

#[test]
fn locus_thm5_diameter_bound_2d() {
    expect("locus.thm5.diameter-bound-2d", "confirmed-certified");
}

#[test]
fn locus_thm5_proof_steps_2d() {
    expect("locus.thm5.proof-steps-2d", "confirmed-certified");
}

#[test]
fn locus_thm5_tightness_2d() {
    expect("locus.thm5.tightness-2d", "confirmed-certified");
}

#[test]
fn locus_fig3() {
    expect("locus.fig3", "confirmed-exact");
}

// ------------------------------------------------------------ bad input

#[test]
fn section4_rejects_non_convex_and_bad_parameters() {
    let l_shape: Vec<QPoint> = [(0, 0), (4, 0), (4, 1), (1, 1), (1, 4), (0, 4)]
        .iter()
        .map(|&(x, y)| QPoint::from_ints(x, y))
        .collect();
    match ConvexPolygon::new(&l_shape, "P_I") {
        Err(Section4Error::NotConvex { vertex, .. }) => assert_eq!(vertex, 3),
        other => panic!("expected NotConvex, got {other:?}"),
    }
    let line: Vec<QPoint> = (0..3).map(|i| QPoint::from_ints(i, i)).collect();
    assert!(matches!(
        ConvexPolygon::new(&line, "P_I"),
        Err(Section4Error::Degenerate { .. })
    ));
    assert!(
        ThinBox::new(q(10, 1), q(1, 1), q(2, 9)).is_err(),
        "λ = λ_max is excluded"
    );
    assert!(
        ThinBox::new(q(1, 1), q(1, 1), q(1, 9)).is_err(),
        "L = ε is excluded"
    );
    assert!(Comb::new(6, q(1, 1), q(1, 1)).is_err(), "even N");
    assert!(
        Comb::new(5, q(1, 1), q(2, 5)).is_err(),
        "w = ε/2 is excluded"
    );
}

// ------------------------------------------------------- independent oracles

/// Thin box: the paper's closed forms, evaluated independently of the
/// clipping code, and the λ-boundary at the exact threshold.
#[test]
fn sec4_1_thin_box_boundary_is_exact_equality() {
    let (l, e) = (q(10, 1), q(1, 1));
    let bd = thin_box_boundaries(&l, &e).unwrap();
    assert_eq!(bd.lambda_volume, q(1, 19));
    let at = thin_box_facts(&ThinBox::new(l.clone(), e.clone(), q(1, 19)).unwrap()).unwrap();
    assert_eq!(at.v_q, at.v_inner, "equality exactly at λ*");
    let below = thin_box_facts(&ThinBox::new(l, e, q(1, 20)).unwrap()).unwrap();
    assert!(below.v_q > below.v_inner);
}

/// Comb: areas against a hand count of teeth and strips.
#[test]
fn sec4_2_comb_area_matches_hand_count() {
    for n in [5usize, 7, 9] {
        let c = Comb::new(n, q(1, 1), q(4, n as i64)).unwrap();
        let f = comb_facts(&c).unwrap();
        let n = n as i64;
        // (N+1)/2 teeth of w × L plus (N−1)/2 bottom squares w × w.
        let expect = q((n + 1) / 2, n) + q((n - 1) / 2, n * n);
        assert_eq!(f.v_inner, expect);
        assert!(comb_offset_cover(&c).uncovered.is_empty());
    }
}

fn convex_from(raw: &[(i64, i64)]) -> Option<ConvexPolygon> {
    let pts: Vec<QPoint> = raw.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
    ConvexPolygon::hull_of(&pts, "generated").ok()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// Lemma 4 on generated convex polygons: the vertex-chord maximum
    /// dominates the brute-force ratio in random rational directions, is
    /// attained, is ≤ 2/3, and the distance bound holds.
    #[test]
    fn hammer_vertex_chord_dominates_random_directions(
        raw in prop::collection::vec((-30i64..30, -30i64..30), 3..12),
        dirs in prop::collection::vec((-50i64..50, -50i64..50), 8..24),
    ) {
        let Some(p) = convex_from(&raw) else { return Ok(()) };
        let r = max_chord_ratio(&p);
        prop_assert!(r.ratio <= q(2, 3));
        for (x, y) in dirs {
            if let Some(b) = chord_ratio_in_direction(&p, &QPoint::from_ints(x, y)) {
                prop_assert!(b <= r.ratio);
            }
        }
        let vd = &p.vertices()[r.vertex] - p.centroid();
        prop_assert_eq!(chord_ratio_in_direction(&p, &vd), Some(r.ratio.clone()));
        prop_assert!(hammer_distance(&p).holds());
    }

    /// Lemma 3 on generated convex polygons and ε.
    #[test]
    fn steiner_formula_inside_exact_bracket(
        raw in prop::collection::vec((-30i64..30, -30i64..30), 3..10),
        num in 1i64..40, den in 1i64..8,
    ) {
        let Some(p) = convex_from(&raw) else { return Ok(()) };
        let c = steiner_check(&p, &q(num, den), 80, 12).unwrap();
        prop_assert!(c.holds());
        let two_pi = enclosure::pi(60).scale(&Rational::from_int(2));
        prop_assert!(c.turning.intersect(&two_pi).is_some());
    }
}

/// The committed proof bundles of Theorem 5 and Fig. 3 carry
/// `com-locus-approximation` certificates that `pushproof check` accepts.
#[test]
fn thm5_and_fig3_proofs_carry_checked_locus_certificates() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for (id, count) in [("locus.thm5.diameter-bound-2d", 6), ("locus.fig3", 4)] {
        let path = root.join("proofs").join(format!("{id}.json"));
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_pushproof"))
            .arg("check")
            .arg(&path)
            .output()
            .expect("run pushproof check");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{id}: {text}");
        assert!(
            text.contains(&format!("{count} certificate(s) checked")),
            "{id}: {text}"
        );
        assert_eq!(
            text.matches("(com-locus-approximation)").count(),
            count,
            "{id}: {text}"
        );
    }
}
