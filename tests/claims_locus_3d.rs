//! Runs every registered 3D claim of the COM-locus paper and pins its
//! status. Each test's name is the claim id with `.` and `-` replaced by `_`.

#[path = "support/claim_status.rs"]
mod claim_status;
use claim_status::expect;

#[test]
fn locus_lemma1_fixed_point_3d() {
    // Part (c) fails as printed on a pair with a shared (datum) face.
    let ev = expect("locus.lemma1.fixed-point-3d", "refuted");
    assert!(ev.detail().contains("datum-face box"));
}

#[test]
fn locus_thm2_largest_displacement_3d() {
    expect("locus.thm2.largest-displacement-3d", "confirmed-exact");
}

#[test]
fn locus_sec3_2_outer_approximation_3d() {
    expect("locus.sec3-2.outer-approximation-3d", "confirmed-exact");
}

#[test]
fn locus_lemma3_steiner_3d() {
    expect("locus.lemma3.steiner-3d", "confirmed-certified");
}

#[test]
fn locus_lemma4_chord_ratio_3d() {
    let ev = expect("locus.lemma4.chord-ratio-3d", "confirmed-exact");
    // Attained exactly by the simplex and the square pyramid (cones).
    assert!(ev.detail().contains("simplex"));
    assert!(ev.detail().contains("square pyramid"));
}

#[test]
fn locus_lemma4_centroid_distance_3d() {
    expect("locus.lemma4.centroid-distance-3d", "confirmed-exact");
}

#[test]
fn locus_thm5_diameter_bound_3d() {
    let ev = expect("locus.thm5.diameter-bound-3d", "confirmed-certified");
    assert!(ev.detail().contains("Misprint"));
}
