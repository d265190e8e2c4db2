//! Claims of Panahi & van der Stappen, *Bounding the locus of the center of
//! mass for a part with shape variation* (`papers/com-locus-shape-variation.md`),
//! §4 in 2D: Lemma 3 (Steiner), Lemma 4 (Hammer), Definition 1 (fatness),
//! Theorem 5 and its proof, §4.1 (thin box), §4.2 (comb) and Fig. 3. The
//! checks of §4.1/§4.2 are in `locus_section4_examples`; the library code in
//! [`crate::locus`] (`steiner`, `hammer`, `fatness`, `fat_convex_bound`,
//! `thin_box`, `comb`, `figure3`).

use serde_json::json;

use crate::exact::Rational;
use crate::geom::QPoint;
use crate::locus::convex_body::ConvexPolygon;
use crate::locus::fatness::{convex_fatness, fatness_sample_check};
use crate::locus::hammer::{
    brute_force_max_ratio, chord_ratio_in_direction, hammer_distance, max_chord_ratio,
};
use crate::locus::steiner::{inscribed_disk, steiner_check};
use crate::split_mix::SplitMix64;

use super::artifacts::FamilyCertificate;
use super::locus_section4_examples as ex;
use super::locus_section4_thm5 as t5;
use super::registry::{Claim, ClaimContext, ClaimKind, Evidence};

const PAPER: &str = "com-locus-shape-variation.md";

macro_rules! claim {
    ($id:literal, $sec:literal, $kind:ident, $check:path, $test:literal, $st:literal) => {
        Claim {
            id: $id,
            paper: PAPER,
            section: $sec,
            statement: $st,
            kind: ClaimKind::$kind,
            check: $check,
            test: $test,
        }
    };
}

/// The registered §4 (2D) claims, in paper order.
pub(crate) static CLAIMS: [Claim; 21] = [
    claim!(
        "locus.thm5.def1-fatness-2d",
        "§4, Definition 1",
        Definition,
        check_def1,
        "claims_locus_section4::locus_thm5_def1_fatness_2d",
        "Define U(P) as the set of all balls centered inside P whose boundary intersects P. P is β-fat if for all balls B ∈ U(P) we have V(P ∩ B) ≥ β·V(B). The fatness of P is the maximal β for which P is β-fat. For bounded objects the value of β is at most 1/2^d."
    ),
    claim!(
        "locus.sec4.1.pe-within-offset",
        "§4.1",
        Observation,
        ex::check_box_offset,
        "claims_locus_section4::locus_sec4_1_pe_within_offset",
        "Let L ≫ ε and pick λ such that 0 < λ < 2ε²/(L − ε). We define P_I = [−L/2, L/2] × [−λ/2, λ/2] and P_E = [−(L + ε)/2, (L + ε)/2] × [−(λ + ε)/2, (λ + ε)/2], and note that P_E ⊆ P_I ⊕ B(ε)."
    ),
    claim!(
        "locus.sec4.1.areas-centroids",
        "§4.1",
        Observation,
        ex::check_box_quantities,
        "claims_locus_section4::locus_sec4_1_areas_centroids",
        "We observe that V(P_I) = λL, X_c(P_I) = 0, V(Q⁺[L/2]) = ε(ε + λ)/2, and X_c(Q⁺[L/2]) = L/2 + ε/4 > L/2."
    ),
    claim!(
        "locus.sec4.1.q-exceeds-pi",
        "§4.1",
        Observation,
        ex::check_box_volume,
        "claims_locus_section4::locus_sec4_1_q_exceeds_pi",
        "The upper bound on λ implies that V(Q⁺[L/2]) > V(P_I)."
    ),
    claim!(
        "locus.sec4.1.com-beyond-l4",
        "§4.1, Fig. 4(a)",
        Figure,
        ex::check_box_com,
        "claims_locus_section4::locus_sec4_1_com_beyond_l4",
        "From Eq. (2) it follows that X_c(P*[L/2]) > L/4, showing that the diameter of COM(P_I, P_E) is not proportional to ε in this case."
    ),
    claim!(
        "locus.sec4.2.comb-fatness",
        "§4.2",
        Observation,
        ex::check_comb_fatness,
        "claims_locus_section4::locus_sec4_2_comb_fatness",
        "The resulting object P_I is a comb-shaped object that is known to be at least 1/4π-fat [23]."
    ),
    claim!(
        "locus.sec4.2.pe-within-offset",
        "§4.2",
        Observation,
        ex::check_comb_offset,
        "claims_locus_section4::locus_sec4_2_pe_within_offset",
        "We subdivide A both horizontally and vertically into an odd number (≥ 5) of strips of width just smaller than ε/2 … Note that P_E ⊆ P_I ⊕ B(ε)."
    ),
    claim!(
        "locus.sec4.2.centroid-zero",
        "§4.2",
        Observation,
        ex::check_comb_centroid,
        "claims_locus_section4::locus_sec4_2_centroid_zero",
        "From the symmetry of P_I it is immediately clear that X_c(P_I) = 0."
    ),
    claim!(
        "locus.sec4.2.q-more-than-half",
        "§4.2",
        Observation,
        ex::check_comb_q_half,
        "claims_locus_section4::locus_sec4_2_q_more_than_half",
        "It is clear from the construction that V(Q⁺[0]) > V(P_I)/2."
    ),
    claim!(
        "locus.sec4.2.q-less-than-pi",
        "§4.2",
        Observation,
        ex::check_comb_q_less,
        "claims_locus_section4::locus_sec4_2_q_less_than_pi",
        "It is clear from the construction … that V(Q⁺[0]) < V(P_I)."
    ),
    claim!(
        "locus.sec4.2.q-centroid-beyond-l4",
        "§4.2",
        Observation,
        ex::check_comb_q_centroid,
        "claims_locus_section4::locus_sec4_2_q_centroid_beyond_l4",
        "It is also easy to verify that X_c(Q⁺[0]) > L/4."
    ),
    claim!(
        "locus.sec4.2.com-beyond-l16",
        "§4.2, Fig. 4(b)",
        Figure,
        ex::check_comb_com,
        "claims_locus_section4::locus_sec4_2_com_beyond_l16",
        "Combining the inequalities with Eq. (2) yields that X_c(P*[0]) > L/16 showing that the diameter of COM(P_I, P_E) is also not proportional to ε in this case."
    ),
    claim!(
        "locus.lemma3.steiner-2d",
        "§4.3, Lemma 3 (d = 2)",
        Lemma,
        check_lemma3,
        "claims_locus_section4::locus_lemma3_steiner_2d",
        "Let P ⊂ ℝ^d be a convex object. Then V(P ⊕ B(ε)) = V(P) + pε + πε², where p is the perimeter of P, when d = 2."
    ),
    claim!(
        "locus.lemma4.chord-ratio-2d",
        "§4.3, Lemma 4 (proof, d = 2)",
        Lemma,
        check_lemma4_chords,
        "claims_locus_section4::locus_lemma4_chord_ratio_2d",
        "Hammer's result says that the center of mass of every planar convex body divides every chord through it in a ratio less than or equal to 2/3, meaning that the part of the chord on one side of the center of mass cannot be more than twice as long as the part on the other side."
    ),
    claim!(
        "locus.lemma4.triangles-attain",
        "§4.3, Lemma 4 (proof, d = 2)",
        Observation,
        check_lemma4_triangles,
        "claims_locus_section4::locus_lemma4_triangles_attain",
        "(Tightness of Hammer's bound 2/3, not printed: which planar convex bodies attain ratio 2/3.)"
    ),
    claim!(
        "locus.lemma4.distance-2d",
        "§4.3, Lemma 4 (d = 2)",
        Lemma,
        check_lemma4_distance,
        "claims_locus_section4::locus_lemma4_distance_2d",
        "Let P ⊂ ℝ^d be a convex object with diameter δ. Then no point in P has distance larger than δd/(d+1) to the center of mass of P."
    ),
    claim!(
        "locus.thm5.diameter-bound-2d",
        "§4.3, Theorem 5 (d = 2)",
        Theorem,
        t5::check_thm5,
        "claims_locus_section4::locus_thm5_diameter_bound_2d",
        "Let P_I ⊂ ℝ^d be a bounded convex β-fat object (0 < β ≤ 1) and let P_E ⊂ ℝ^d be a bounded object satisfying P_I ⊆ P_E ⊆ P_I ⊕ B(ε). Then the diameter of COM(P_I, P_E) is bounded by (5/2)β⁻¹ε if d = 2."
    ),
    claim!(
        "locus.thm5.proof-steps-2d",
        "§4.3, proof of Theorem 5 (d = 2)",
        Observation,
        t5::check_thm5_steps,
        "claims_locus_section4::locus_thm5_proof_steps_2d",
        "P_I lies inside B(δd/(d+1)); P*[m] lies inside B(δd/(d+1) + ε), so X_c(P*[m]), X_c(Q⁺[m]) ≤ 2δ/3 + ε. If ε ≥ δ/6 then X_c(P*[m]) ≤ 2δ/3 + ε ≤ 5ε ≤ 5β⁻¹ε/4 (β ≤ 1/4). If ε ≤ δ/6: V(P_I) ≥ βπδ², V(Q⁺[m]) ≤ V(P_I ⊕ B(ε)) − V(P_I) = pε + πε², p ≤ 4πδ/3, and X_c(P*[m]) ≤ (2δ/3 + ε)(4πδε/3 + πε²)/(βπδ²) = β⁻¹ε(8/9 + 2(ε/δ) + (ε/δ)²) ≤ (5/4)β⁻¹ε, which shows COM(P_I, P_E) ⊆ B((5/4)β⁻¹ε)."
    ),
    claim!(
        "locus.thm5.tightness-2d",
        "§4.3, Theorem 5 (d = 2)",
        Observation,
        t5::check_thm5_tightness,
        "claims_locus_section4::locus_thm5_tightness_2d",
        "(How tight (5/2)β⁻¹ε is on the instances tried: certified bounds on diam COM / ((5/2)β⁻¹ε), not printed.)"
    ),
    claim!(
        "locus.sec4.necessity",
        "§4, before §4.1",
        Observation,
        ex::check_necessity,
        "claims_locus_section4::locus_sec4_necessity",
        "Two planar polygonal examples in Sections 4.1 and 4.2 show that both fatness and convexity of P_I are necessary for a bound that is independent of the size of P_I (and P_E)."
    ),
    claim!(
        "locus.fig3",
        "§3.2, Fig. 3",
        Figure,
        t5::check_fig3_claim,
        "claims_locus_section4::locus_fig3",
        "Fig. 3 shows a two-dimensional P_I and P_E and 4-, 8-, 16-, and 64-edge outer approximations of COM(P_I, P_E). Every edge of the polygonal approximation contains one point of the convex set COM(P_I, P_E), so COM(P_I, P_E) strongly resembles its approximation."
    ),
];

pub(crate) fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

pub(crate) fn not_checkable(e: impl std::fmt::Display) -> Evidence {
    Evidence::NotCheckable {
        reason: e.to_string(),
    }
}

pub(crate) fn pts(v: &[(i64, i64)]) -> Vec<QPoint> {
    v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
}

/// Convex test polygons: named fixed shapes plus random hulls and random
/// triangles (seeded).
pub(crate) fn convex_instances(seed: u64, random: usize) -> Vec<(String, ConvexPolygon)> {
    let mut out = Vec::new();
    let fixed: [(&str, Vec<QPoint>); 5] = [
        ("triangle", pts(&[(0, 0), (7, 1), (2, 5)])),
        ("square", pts(&[(0, 0), (2, 0), (2, 2), (0, 2)])),
        ("thin-rectangle", pts(&[(0, 0), (40, 0), (40, 1), (0, 1)])),
        ("quadrilateral", pts(&[(0, 0), (6, 0), (5, 3), (1, 4)])),
        (
            "rational-16-gon",
            inscribed_disk(&QPoint::from_ints(0, 0), &Rational::from_int(5), 4),
        ),
    ];
    for (name, p) in fixed {
        if let Ok(c) = ConvexPolygon::new(&p, name) {
            out.push((name.to_string(), c));
        }
    }
    let mut rng = SplitMix64::new(seed ^ 0x10C5_5EC4);
    for i in 0..random {
        let n = if i % 3 == 0 { 3 } else { 6 + (i % 7) };
        let p: Vec<QPoint> = (0..n)
            .map(|_| QPoint::from_ints(rng.int(-20, 20), rng.int(-20, 20)))
            .collect();
        if let Ok(c) = ConvexPolygon::hull_of(&p, "random") {
            out.push((format!("random-{i} ({} vertices)", c.len()), c));
        }
    }
    out
}

pub(crate) fn poly_json(p: &ConvexPolygon) -> serde_json::Value {
    json!(
        p.vertices()
            .iter()
            .map(|v| v.to_strings())
            .collect::<Vec<_>>()
    )
}

// ------------------------------------------------------------------ Lemma 3

fn check_lemma3(ctx: &ClaimContext) -> Evidence {
    let polys = convex_instances(ctx.seed, 8);
    let eps = [q(1, 100), q(1, 3), q(1, 1), q(7, 1)];
    let bits = ctx.bits.clamp(64, 256);
    let mut n = 0;
    let mut worst_rel = 0.0f64;
    for (name, p) in &polys {
        for e in &eps {
            let c = match steiner_check(p, e, bits, 24) {
                Ok(c) => c,
                Err(err) => return not_checkable(err),
            };
            if !c.holds() {
                return Evidence::Refuted {
                    detail: format!(
                        "{name}, ε = {}: A + pε + πε² ∈ [{}, {}] is not inside the exact bracket [{}, {}] of A(P ⊕ B(ε)) or misses the decomposition [{}, {}]",
                        e.to_exact_string(),
                        c.formula.lo.to_f64(),
                        c.formula.hi.to_f64(),
                        c.lower.to_f64(),
                        c.upper.to_f64(),
                        c.decomposition.lo.to_f64(),
                        c.decomposition.hi.to_f64()
                    ),
                    instance: json!({"polygon": poly_json(p), "epsilon": e.to_exact_string()}),
                };
            }
            let rel = (c.upper.to_f64() - c.lower.to_f64()) / c.formula.hi.to_f64();
            worst_rel = worst_rel.max(rel);
            n += 1;
        }
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "{n} (polygon, ε) instances ({} convex polygons incl. a triangle, a 40×1 rectangle and a rational 16-gon; ε ∈ {{1/100, 1/3, 1, 7}}): the enclosure of A + pε + πε² (perimeter as a sum of certified square roots, certified π, {bits} bits) meets the enclosure of the independent decomposition A + Σ|e_i|ε + Σθ_iε²/2 (exterior angles θ_i enclosed from the exact edge vectors by certified atan, not from Σθ_i = 2π) and lies inside the exact rational bracket A(P ⊕ K_in) ≤ A(P ⊕ B(ε)) ≤ A(P ⊕ K_out) (K_in, K_out rational 96-gons inside / around the disk, exact Minkowski sums; relative bracket width ≤ {worst_rel:.2e})",
            polys.len()
        ),
    }
}

// ------------------------------------------------------------------ Lemma 4

fn check_lemma4_chords(ctx: &ClaimContext) -> Evidence {
    let polys = convex_instances(ctx.seed, 24);
    let two_thirds = q(2, 3);
    let mut dirs_total = 0usize;
    let mut worst_non_triangle = Rational::ZERO;
    for (name, p) in &polys {
        let r = max_chord_ratio(p);
        let (brute, _) = brute_force_max_ratio(p, 8);
        dirs_total += 17 * 17 - 1;
        let vdir = &p.vertices()[r.vertex] - p.centroid();
        let at_vertex = chord_ratio_in_direction(p, &vdir);
        if brute > r.ratio || at_vertex.as_ref() != Some(&r.ratio) {
            return Evidence::Refuted {
                detail: format!(
                    "internal: {name}: the vertex-chord maximum {} disagrees with the brute force ({} over 288 directions, {:?} on the vertex chord) — a defect of the checker, not of the paper",
                    r.ratio.to_exact_string(),
                    brute.to_exact_string(),
                    at_vertex.map(|x| x.to_exact_string())
                ),
                instance: json!({"polygon": poly_json(p)}),
            };
        }
        if r.ratio > two_thirds {
            return Evidence::Refuted {
                detail: format!(
                    "{name}: the centroid divides the chord through vertex {} in ratio {} > 2/3",
                    r.vertex,
                    r.ratio.to_exact_string()
                ),
                instance: json!({"polygon": poly_json(p)}),
            };
        }
        if p.len() > 3 && r.ratio > worst_non_triangle {
            worst_non_triangle = r.ratio.clone();
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{} convex polygons: the exact maximal chord ratio (attained on a chord through a vertex — proof in locus::hammer — and rational) is ≤ 2/3 for all; each agrees with an independent brute force over {} integer directions (never larger) and equals the brute-force ratio on its own vertex chord exactly; largest ratio of a non-triangle: {} ≈ {:.6}",
            polys.len(),
            dirs_total,
            worst_non_triangle.to_exact_string(),
            worst_non_triangle.to_f64()
        ),
    }
}

fn check_lemma4_triangles(ctx: &ClaimContext) -> Evidence {
    let polys = convex_instances(ctx.seed ^ 0x7A1, 30);
    let two_thirds = q(2, 3);
    let (mut tri, mut other) = (0, 0);
    // Near-triangles: a triangle with one corner cut off by 1/2^k.
    let mut near = Vec::new();
    for k in [2i32, 8, 20] {
        let t = Rational::pow2(-k);
        let v = vec![
            QPoint::new(Rational::ZERO, Rational::ZERO),
            QPoint::new(&Rational::from_int(6) - &t, Rational::ZERO),
            QPoint::new(Rational::from_int(6), t.clone()),
            QPoint::new(Rational::from_int(1), Rational::from_int(5)),
        ];
        if let Ok(c) = ConvexPolygon::new(&v, "near-triangle") {
            near.push((format!("near-triangle (cut 2^-{k})"), c));
        }
    }
    let mut closest = Rational::ZERO;
    for (name, p) in polys.iter().chain(&near) {
        let r = max_chord_ratio(p).ratio;
        let attains = r == two_thirds;
        if attains != (p.len() == 3) {
            return Evidence::Refuted {
                detail: format!(
                    "{name} ({} vertices) has maximal chord ratio {} (triangles attain 2/3, nothing else)",
                    p.len(),
                    r.to_exact_string()
                ),
                instance: json!({"polygon": poly_json(p)}),
            };
        }
        if p.len() == 3 {
            tri += 1;
        } else {
            other += 1;
            closest = Rational::max(&closest, &r);
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "exactly the triangles attain the bound: {tri} triangles have maximal chord ratio exactly 2/3 (the chord through a vertex is a median), {other} other convex polygons (incl. triangles with a corner cut off by 2^-2, 2^-8, 2^-20) have ratio < 2/3, the closest 2/3 − {} (exact); consistent with the equality case of the Minkowski–Radon inequality (cones)",
            (&two_thirds - &closest).to_exact_string()
        ),
    }
}

fn check_lemma4_distance(ctx: &ClaimContext) -> Evidence {
    let mut polys = convex_instances(ctx.seed, 24);
    for l in [10i64, 100, 1000] {
        if let Ok(c) = ConvexPolygon::new(&pts(&[(0, 0), (l, -1), (l, 1)]), "thin") {
            polys.push((format!("thin isosceles triangle (0,0),({l},∓1)"), c));
        }
    }
    let mut best = Rational::ZERO;
    let mut best_name = String::new();
    for (name, p) in &polys {
        let h = hammer_distance(p);
        if !h.holds() {
            return Evidence::Refuted {
                detail: format!(
                    "{name}: max |v − c|² / δ² = {} > 4/9",
                    h.ratio2.to_exact_string()
                ),
                instance: json!({"polygon": poly_json(p)}),
            };
        }
        if h.ratio2 > best {
            best = h.ratio2.clone();
            best_name = name.clone();
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "{} convex polygons: max over vertices |v − c|² ≤ (4/9)δ² exactly (the farthest point of P from c is a vertex; δ² = max squared vertex distance). Not attained: the largest ratio (max|v − c|/δ) / (2/3) is {:.9}, by the {best_name}; thin isosceles triangles approach 1 as they get thinner",
            polys.len(),
            best.to_f64().sqrt() * 1.5
        ),
    }
}

// ----------------------------------------------------- Definition 1, fatness

fn check_def1(ctx: &ClaimContext) -> Evidence {
    let polys = convex_instances(ctx.seed, 12);
    let quarter = q(1, 4);
    let (mut proven, mut undecided) = (0, 0);
    let mut largest = 0.0f64;
    for (name, p) in &polys {
        let f = convex_fatness(p, ctx.bits.clamp(64, 256));
        if f.beta.hi > quarter {
            return Evidence::Refuted {
                detail: format!(
                    "{name}: fatness A/(πδ²) ∈ [{}, {}] exceeds 1/4",
                    f.beta.lo.to_f64(),
                    f.beta.hi.to_f64()
                ),
                instance: json!({"polygon": poly_json(p)}),
            };
        }
        largest = largest.max(f.beta.hi.to_f64());
        let s = fatness_sample_check(p, 12);
        proven += s.proven;
        undecided += s.undecided;
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "for a convex polygon the fatness is exactly β = A/(πδ²) (proof in locus::fatness: V(P ∩ B(p, r))/(πr²) is non-increasing in r, P ⊆ B(p, δ), and the ball at a diameter endpoint attains it); on {} convex polygons the certified enclosure of β is ≤ 1/4 (largest ≈ {largest:.6}, the rational 16-gon; the disk's 1/4 is the supremum, isodiametric inequality). Definition 1 re-checked on {} sampled balls of U(P) (centres at vertices, edge midpoints, centroid; 4 radii each): V(P ∩ B) ≥ β·V(B) proven exactly for {proven} of them with a rational 48-gon inside B (π cancels), {undecided} too close to equality for that lower bound (the balls at diameter endpoints attain β)",
            polys.len(),
            proven + undecided
        ),
    }
}

// -------------------------------------------------------------- certificates

/// The certificates of a §4 (2D) claim: `com-locus-approximation`
/// certificates of the loci `locus.thm5.diameter-bound-2d` and `locus.fig3`
/// rest on ([`t5::com_locus_certificates`]), and `locus-facts-2d`
/// certificates of the exact instances and facts of every other claim
/// ([`super::locus_section4_certs::certificates`]).
pub(crate) fn certificates(claim: &Claim) -> Vec<FamilyCertificate> {
    [
        t5::com_locus_certificates(claim),
        super::locus_section4_certs::certificates(claim),
    ]
    .concat()
}
