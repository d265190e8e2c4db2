//! Claims of Panahi & van der Stappen, *Bounding the locus of the center of
//! mass for a part with shape variation* (`papers/com-locus-shape-variation.md`)
//! in three dimensions: Theorem 2 / Lemma 1 and the §3.2 approximation with
//! `d = 3`, Lemma 3 (Steiner), Lemma 4 (Hammer) and Theorem 5 for `d = 3`.
//! Theorem 5's check is in `locus_3d_thm5`.
//!
//! Instances: fixed polytopes (cube, simplex, square pyramid = cone,
//! octahedron, a long box) and seeded random hulls with coordinates on a
//! `1/8` grid, all exact.

use serde_json::json;

use crate::exact::{RInterval, Rational, Sign, enclosure};
use crate::geom3::chord::max_chord_ratio;
use crate::geom3::parallel_body::parallel_body_volume;
use crate::geom3::steiner::{steiner_coefficients, steiner_volume};
use crate::geom3::{ConvexPolytope, QPoint3};
use crate::locus3d::{
    Lemma1Proof3, TolerancePair3, certify_convex_polytope, certify_locus_3d, com_locus_3d,
    largest_displacement3_with, standard_directions,
};
use crate::split_mix::SplitMix64;

use super::artifacts::FamilyCertificate;
use super::locus_3d_thm5::check_thm5_3d;
use super::registry::{Claim, ClaimContext, ClaimKind, Evidence};

const PAPER: &str = "com-locus-shape-variation.md";

/// Precision of the certified enclosures in these checks.
const BITS: u32 = 80;

/// The registered 3D claims of the COM-locus paper, in paper order.
pub(crate) static CLAIMS: [Claim; 7] = [
    // Plucked from: papers/com-locus-shape-variation.md §3.1, Lemma 1 (d = 3).
    Claim {
        id: "locus.lemma1.fixed-point-3d",
        paper: PAPER,
        section: "§3.1, Lemma 1 (d = 3)",
        statement: "There is exactly one minmax object P*[m] (0 ≤ m ≤ X_r) that satisfies X_c(P*[m]) = m. Moreover x < X_c(P*[x]) ≤ m for all 0 ≤ x < m and X_c(P*[x]) < m for all m < x ≤ X_r.",
        kind: ClaimKind::Lemma,
        check: check_lemma1_3d,
        test: "claims_locus_3d::locus_lemma1_fixed_point_3d",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.1, Theorem 2 (d = 3).
    Claim {
        id: "locus.thm2.largest-displacement-3d",
        paper: PAPER,
        section: "§3.1, Theorem 2 (d = 3)",
        statement: "Let P*[m] (0 ≤ m ≤ X_r) be the unique minmax object that satisfies X_c(P*[m]) = m. Then X_c(P) < X_c(P*[m]) for all P ∈ S(P_I, P_E), P ≠ P*[m].",
        kind: ClaimKind::Theorem,
        check: check_thm2_3d,
        test: "claims_locus_3d::locus_thm2_largest_displacement_3d",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.2, first paragraph (d = 3).
    Claim {
        id: "locus.sec3-2.outer-approximation-3d",
        paper: PAPER,
        section: "§3.2 (d = 3)",
        statement: "If we select k different directions that positively span the d-dimensional space (d = 2, 3) and apply Theorem 2 in each of these directions then we obtain a bounded polytope with k facets enclosing COM(P_I, P_E). Every facet of the polytope contains a point of the convex set COM(P_I, P_E).",
        kind: ClaimKind::Observation,
        check: check_sec32_3d,
        test: "claims_locus_3d::locus_sec3_2_outer_approximation_3d",
    },
    // Plucked from: papers/com-locus-shape-variation.md §4.3, Lemma 3 (second bullet).
    Claim {
        id: "locus.lemma3.steiner-3d",
        paper: PAPER,
        section: "§4.3, Lemma 3 (d = 3)",
        statement: "Let P ⊂ ℝ^d (d = 2, 3) be a convex object. Then … V(P ⊕ B(ε)) = V(P) + aε + 2πwε² + (4/3)πε³, where a is the surface area and w is the mean width of P, when d = 3.",
        kind: ClaimKind::Lemma,
        check: check_lemma3_3d,
        test: "claims_locus_3d::locus_lemma3_steiner_3d",
    },
    // Plucked from: papers/com-locus-shape-variation.md §4.3, proof of Lemma 4 (3D chord ratio).
    Claim {
        id: "locus.lemma4.chord-ratio-3d",
        paper: PAPER,
        section: "§4.3, Lemma 4 proof (d = 3)",
        statement: "We will extend Hammer's construction to show that the center of mass of every three-dimensional convex body divides every chord through it in a ratio less than or equal to 3/4.",
        kind: ClaimKind::Lemma,
        check: check_lemma4_chord_3d,
        test: "claims_locus_3d::locus_lemma4_chord_ratio_3d",
    },
    // Plucked from: papers/com-locus-shape-variation.md §4.3, Lemma 4 (d = 3).
    Claim {
        id: "locus.lemma4.centroid-distance-3d",
        paper: PAPER,
        section: "§4.3, Lemma 4 (d = 3)",
        statement: "Let P ⊂ ℝ^d (d = 2, 3) be a convex object with diameter δ. Then no point in P has distance larger than δd/(d+1) to the center of mass of P.",
        kind: ClaimKind::Lemma,
        check: check_lemma4_distance_3d,
        test: "claims_locus_3d::locus_lemma4_centroid_distance_3d",
    },
    // Plucked from: papers/com-locus-shape-variation.md §4.3, Theorem 5 (d = 3) and its proof.
    Claim {
        id: "locus.thm5.diameter-bound-3d",
        paper: PAPER,
        section: "§4.3, Theorem 5 (d = 3) and proof",
        statement: "Let P_I ⊂ ℝ^d (d = 2, 3) be a bounded convex β-fat object (0 < β ≤ 1) and let P_E ⊂ ℝ^d be a bounded object satisfying P_I ⊆ P_E ⊆ P_I ⊕ B(ε). Then the diameter of COM(P_I, P_E) is bounded by … 3β⁻¹ε if d = 3.",
        kind: ClaimKind::Theorem,
        check: check_thm5_3d,
        test: "claims_locus_3d::locus_thm5_diameter_bound_3d",
    },
];

pub(crate) fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

fn pts(v: &[[i64; 3]]) -> Vec<QPoint3> {
    v.iter()
        .map(|p| QPoint3::from_ints(p[0], p[1], p[2]))
        .collect()
}

/// The eight corners of the box `[lo, hi]`, `x` varying fastest, then `y`,
/// then `z`.
fn box_corners(lo: [i64; 3], hi: [i64; 3]) -> Vec<QPoint3> {
    let mut out = Vec::with_capacity(8);
    for z in [lo[2], hi[2]] {
        for y in [lo[1], hi[1]] {
            for x in [lo[0], hi[0]] {
                out.push(QPoint3::from_ints(x, y, z));
            }
        }
    }
    out
}

/// Random points on a `1/8` grid in the shell `0.75 r ≤ |p| ≤ r`.
pub(crate) fn blob(rng: &mut SplitMix64, n: usize, r: i64) -> Vec<QPoint3> {
    let mut out = Vec::new();
    while out.len() < n {
        let c = [
            rng.int(-8 * r, 8 * r),
            rng.int(-8 * r, 8 * r),
            rng.int(-8 * r, 8 * r),
        ];
        let n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if n2 <= 64 * r * r && n2 >= 36 * r * r {
            out.push(QPoint3::new(q(c[0], 8), q(c[1], 8), q(c[2], 8)));
        }
    }
    out
}

/// Named exact convex polytopes: fixed shapes and seeded random hulls.
pub(crate) fn polytopes(seed: u64, random: usize) -> Vec<(String, ConvexPolytope)> {
    let mut out: Vec<(String, Vec<QPoint3>)> = vec![
        ("cube [-1,1]^3".into(), box_corners([-1; 3], [1; 3])),
        (
            "simplex".into(),
            pts(&[[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]),
        ),
        (
            "square pyramid (cone)".into(),
            pts(&[[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [0, 0, 2]]),
        ),
        (
            "octahedron".into(),
            pts(&[
                [1, 0, 0],
                [-1, 0, 0],
                [0, 1, 0],
                [0, -1, 0],
                [0, 0, 1],
                [0, 0, -1],
            ]),
        ),
        ("box 8×1×1".into(), box_corners([0; 3], [8, 1, 1])),
    ];
    let mut rng = SplitMix64::new(seed);
    for i in 0..random {
        out.push((
            format!("random hull #{i} (seed {seed})"),
            blob(&mut rng, 10, 3),
        ));
    }
    out.into_iter()
        .filter_map(|(n, p)| ConvexPolytope::from_points(&p, &n).ok().map(|p| (n, p)))
        .collect()
}

pub(crate) fn poly_json(p: &ConvexPolytope) -> serde_json::Value {
    json!(
        p.vertices()
            .iter()
            .map(|v| [
                v.x.to_exact_string(),
                v.y.to_exact_string(),
                v.z.to_exact_string()
            ])
            .collect::<Vec<_>>()
    )
}

/// Seeded pairs `P_I ⊆ P_E`: `P_I` a fixed or random hull, `P_E` the hull of
/// `P_I` with each vertex pushed outward by a random grid offset.
pub(crate) fn pairs(seed: u64, random: usize) -> Vec<(String, TolerancePair3)> {
    let mut rng = SplitMix64::new(seed ^ 0x3D);
    polytopes(seed, random)
        .into_iter()
        .filter_map(|(name, pi)| {
            let mut outer: Vec<QPoint3> = pi.vertices().to_vec();
            for v in pi.vertices() {
                let d = QPoint3::new(
                    q(rng.int(-2, 2), 16),
                    q(rng.int(-2, 2), 16),
                    q(rng.int(-2, 2), 16),
                );
                outer.push(v.add(&d));
            }
            let pe = ConvexPolytope::from_points(&outer, "outer").ok()?;
            TolerancePair3::new(pi, pe).ok().map(|p| (name, p))
        })
        .collect()
}

fn pair_json(p: &TolerancePair3) -> serde_json::Value {
    json!({"inner": poly_json(p.inner()), "outer": poly_json(p.outer())})
}

/// A tolerance pair with a datum face: `P_I = [-1,1]³`, `P_E = [-1,2]×[-1,1]²`
/// (the face `x = −1` is exact, the face `x = 1` may grow to `x = 2`).
fn datum_pair() -> Option<TolerancePair3> {
    let inner = box_corners([-1; 3], [1; 3]);
    let outer = box_corners([-1; 3], [2, 1, 1]);
    TolerancePair3::from_points(&inner, &outer).ok()
}

/// Runs Theorem 2 / Lemma 1 (every piece, exact) on the instances; returns
/// the case count and the cases where part (c) fails, or the refutation.
fn lemma1_cases(
    ctx: &ClaimContext,
    with_datum: bool,
    proof: Lemma1Proof3,
) -> Result<(usize, Vec<String>, Option<TolerancePair3>), Evidence> {
    let mut checked = 0usize;
    let mut fails_c = Vec::new();
    let mut failing = None;
    let mut instances = pairs(ctx.seed, 1);
    if with_datum && let Some(d) = datum_pair() {
        instances.push((
            "datum-face box (P_I = [-1,1]³, P_E = [-1,2]×[-1,1]²)".into(),
            d,
        ));
    }
    let dirs = standard_directions(14).map_err(|e| Evidence::NotCheckable {
        reason: e.to_string(),
    })?;
    for (name, pair) in &instances {
        for u in &dirs {
            match largest_displacement3_with(pair, u, proof) {
                Ok(ld) => {
                    checked += 1;
                    if !ld.witness.holds_as_stated() {
                        fails_c.push(format!(
                            "{name}, u = {:?}, m = {:.6}",
                            u.to_f64(),
                            ld.m.to_f64()
                        ));
                        failing.get_or_insert_with(|| pair.clone());
                    }
                }
                Err(e) => {
                    return Err(Evidence::Refuted {
                        detail: format!(
                            "{name}, u = {:?}: an exact fact of Lemma 1 failed: {e}",
                            u.to_f64()
                        ),
                        instance: pair_json(pair),
                    });
                }
            }
        }
    }
    Ok((checked, fails_c, failing))
}

const PIECE_FACTS: &str = "on every piece between vertex projections F = M − x·V was built from 5 exact clipped-volume samples (re-checked at a 6th), F′ = −V and M′ = x·V′ hold as polynomial identities, V > 0 (Sturm), the section density of Q is ≥ 0 (exact quadratic minimum), F(b_0) > 0 > F(X_r), F(⟨u, c(P_I)⟩) ≥ 0 and m < X_r, so m is the unique root (algebraic, Sturm-isolated)";

fn check_lemma1_3d(ctx: &ClaimContext) -> Evidence {
    let (checked, fails_c, failing) = match lemma1_cases(ctx, true, Lemma1Proof3::Full) {
        Ok(x) => x,
        Err(e) => return e,
    };
    match failing {
        Some(pair) => Evidence::Refuted {
            detail: format!(
                "existence, uniqueness and 'x < X_c(P*[x]) ≤ m for x < m' hold exactly in all {checked} cases ({PIECE_FACTS}), but the last part 'X_c(P*[x]) < m for all m < x ≤ X_r' fails in {} case(s), e.g. {}: for u = −e_x the face x = −1 is shared by P_I and P_E, so Q has no volume beyond m = ⟨u, c(P_I)⟩ = 0, P*[x] = P_I for every x > m and X_c(P*[x]) = m exactly (≤ holds, < does not). The paper's proof divides by V(Q″) = 0 implicitly. It holds whenever Q has volume in every slab just above m.",
                fails_c.len(),
                fails_c.first().cloned().unwrap_or_default()
            ),
            instance: pair_json(&pair),
        },
        None => Evidence::ConfirmedExact {
            detail: format!("{checked} cases: {PIECE_FACTS}; part (c) holds on each."),
        },
    }
}

fn check_thm2_3d(ctx: &ClaimContext) -> Evidence {
    let (checked, _, _) = match lemma1_cases(ctx, false, Lemma1Proof3::Structural) {
        Ok(x) => x,
        Err(e) => return e,
    };
    Evidence::ConfirmedExact {
        detail: format!(
            "{checked} (pair, direction) cases on exact 3D pairs × 14 directions (root piece located by binary search on exact signs of F, as in §3.2; every piece is examined in locus.lemma1.fixed-point-3d): {PIECE_FACTS}. Theorem 2 follows from F(m) = 0: for every instance ∫_P (t − m) ≤ ∫_{{P_I}} (t − m) + ∫_{{Q⁺[m]}} (t − m) = F(m) = 0, with equality only when P agrees with P*[m] up to a null set (the strict '<' is for sets differing in volume). The witnesses' centroids (checked in locus.sec3-2.outer-approximation-3d and by the property tests) never pass m."
        ),
    }
}

fn check_sec32_3d(ctx: &ClaimContext) -> Evidence {
    let mut rows = Vec::new();
    for (name, pair) in pairs(ctx.seed, 2).iter().take(4) {
        let mut prev: Option<Rational> = None;
        for k in [6, 14, 26] {
            let l = match com_locus_3d(pair, k) {
                Ok(l) => l,
                Err(e) => {
                    return Evidence::NotCheckable {
                        reason: format!("{name}, k = {k}: {e}"),
                    };
                }
            };
            // Every facet holds a point of COM: the witness P*[m_j] has
            // <u_j, c> = m_j exactly (F(m_j) = 0 by construction, checked by
            // sign change of F across the enclosure), and the facet bound is
            // above m_j by at most 2^-bits + the enclosure width.
            for f in &l.facets {
                let ev = match crate::locus3d::MinmaxEval3::new(pair, &f.dir) {
                    Ok(e) => e,
                    Err(e) => {
                        return Evidence::NotCheckable {
                            reason: e.to_string(),
                        };
                    }
                };
                let (a, b) = (
                    ev.f_at(&f.m_enclosure.lo).sign(),
                    ev.f_at(&f.m_enclosure.hi).sign(),
                );
                if a == Sign::Negative
                    || b == Sign::Positive
                    || f.dir.dot(&f.witness_centroid) >= f.bound
                {
                    return Evidence::Refuted {
                        detail: format!("{name}, k = {k}: facet witness check failed"),
                        instance: pair_json(pair),
                    };
                }
            }
            if l.outer.faces().len() > k {
                return Evidence::Refuted {
                    detail: format!(
                        "{name}: the outer polytope has {} > k = {k} facets",
                        l.outer.faces().len()
                    ),
                    instance: pair_json(pair),
                };
            }
            let nested = prev.as_ref().is_none_or(|p| &l.outer_volume <= p);
            rows.push(format!(
                "{name} k={k}: {} facets, V(O) ≈ {:.4e}, V(I) ≈ {:.4e}, gap ≤ {:.3e}{}",
                l.outer.faces().len(),
                l.outer_volume.to_f64(),
                l.inner_volume.to_f64(),
                l.gap.hi.to_f64(),
                if nested { "" } else { " (not nested)" }
            ));
            prev = Some(l.outer_volume.clone());
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "outer polytope = box ∩ {{⟨u_j, p⟩ ≤ h_j}} with h_j > m_j dyadic (exact half-space clipping), bounded with at most k facets for the positively spanning sets of 6, 14, 26 directions (positive spanning checked exactly: origin inside the directions' hull); each facet's witness P*[m_j] lies on ⟨u_j, p⟩ = m_j (F changes sign exactly across the enclosure of m_j) and its rational neighbour P*[x̃_j] is a true instance inside. {}",
            rows.join("; ")
        ),
    }
}

fn check_lemma3_3d(_ctx: &ClaimContext) -> Evidence {
    let four_pi = enclosure::pi(BITS).scale(&Rational::from_int(4));
    let mut worst_width = 0.0f64;
    let mut n = 0usize;
    let mut rows = Vec::new();
    for (name, p) in polytopes(7, 3) {
        let c = steiner_coefficients(&p, BITS);
        for eps in [q(1, 10), q(1, 2), q(2, 1)] {
            let a = steiner_volume(&c, &eps, BITS);
            let b = parallel_body_volume(&p, &eps, BITS);
            if a.intersect(&b.total).is_none() {
                return Evidence::Refuted {
                    detail: format!(
                        "{name}, ε = {eps}: Steiner formula [{:.12}, {:.12}] and the decomposition [{:.12}, {:.12}] are disjoint",
                        a.lo.to_f64(),
                        a.hi.to_f64(),
                        b.total.lo.to_f64(),
                        b.total.hi.to_f64()
                    ),
                    instance: json!({"polytope": poly_json(&p), "eps": eps.to_exact_string()}),
                };
            }
            if b.total_solid_angle.intersect(&four_pi).is_none() {
                return Evidence::Refuted {
                    detail: format!("{name}: the vertex solid angles do not sum to 4π"),
                    instance: json!({"polytope": poly_json(&p)}),
                };
            }
            let w =
                (a.width().to_f64() + b.total.width().to_f64()) / a.hi.to_f64().abs().max(1e-300);
            worst_width = worst_width.max(w);
            n += 1;
        }
        rows.push(format!(
            "{name}: S ≈ {:.6}, M = 2πw ≈ {:.6}, w ≈ {:.6}",
            c.surface.mid().to_f64(),
            c.mean_curvature.mid().to_f64(),
            c.mean_width.mid().to_f64()
        ));
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "{n} (polytope, ε) cases, ε ∈ {{1/10, 1/2, 2}}: the Steiner value V + Sε + Mε² + (4π/3)ε³ (S from fan cross products, M = ½Σ ℓ_e θ_e from the normals' angles, all as certified enclosures at {BITS} bits) overlaps the independent decomposition of P ⊕ B(ε) (face prisms with shoelace areas, edge wedges from interior dihedral angles, vertex sectors from angular defects via Girard's theorem); the vertex solid angles sum to an enclosure of 4π; relative enclosure widths ≤ {worst_width:.1e}. The paper's 2πw equals M for the mean width w (w = M/2π). {}",
            rows.join("; ")
        ),
    }
}

fn check_lemma4_chord_3d(_ctx: &ClaimContext) -> Evidence {
    let three_quarters = q(3, 4);
    let mut rows = Vec::new();
    let mut attained = Vec::new();
    for (name, p) in polytopes(11, 4) {
        let r = max_chord_ratio(&p);
        if r.ratio > three_quarters {
            return Evidence::Refuted {
                detail: format!("{name}: maximal chord ratio {} > 3/4", r.ratio),
                instance: json!({"polytope": poly_json(&p)}),
            };
        }
        if r.ratio == three_quarters {
            attained.push(name.clone());
        }
        rows.push(format!("{name}: {} ({} candidates)", r.ratio, r.candidates));
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "exact maximal chord ratio through the centroid (ray casting at every extreme-ray candidate: vertex directions and intersections of planes through the centroid and an edge — the ratio is quasi-linear on each cell, see geom3::chord) is ≤ 3/4 on every polytope; = 3/4 exactly on {} (apex–base chords of cones; the bound is attained by every cone). {}",
            attained.join(", "),
            rows.join("; ")
        ),
    }
}

fn check_lemma4_distance_3d(_ctx: &ClaimContext) -> Evidence {
    let nine_sixteenths = q(9, 16);
    let mut worst = (Rational::ZERO, String::new());
    let mut n = 0usize;
    for (name, p) in polytopes(13, 8) {
        let d2 = p.diameter2();
        let c = p.centroid();
        let far2 = p
            .vertices()
            .iter()
            .map(|v| v.dist2(c))
            .max()
            .unwrap_or(Rational::ZERO);
        let ratio2 = &far2 / &d2;
        if ratio2 > nine_sixteenths {
            return Evidence::Refuted {
                detail: format!("{name}: max |v − c|²/δ² = {ratio2} > 9/16"),
                instance: json!({"polytope": poly_json(&p)}),
            };
        }
        if ratio2 > worst.0 {
            worst = (ratio2, name);
        }
        n += 1;
    }
    let r = enclosure::sqrt(&worst.0, 40).unwrap_or_else(|| RInterval::point(Rational::ZERO));
    Evidence::ConfirmedExact {
        detail: format!(
            "{n} polytopes: the farthest point from the centroid is a vertex (|· − c|² is convex), and max |v − c|² ≤ (9/16)δ² exactly on each (δ² = max vertex pair distance²). Largest ratio |v − c|/δ ≈ {:.6} on {} (exact square {}), below 3/4: the distance bound follows from the chord bound but is not attained in 3D by these shapes (a chord reaching ratio 3/4 is shorter than δ).",
            r.mid().to_f64(),
            worst.1,
            worst.0
        ),
    }
}

/// The `com-locus-3d-approximation` certificates of the 3D claims (each
/// re-checked by the trusted checker before it is attached): Lemma 1 and
/// Theorem 2 on the datum pair and the cube pair (their brackets of `m_j`
/// are the per-direction proof hints), §3.2 and Theorem 5 on the first
/// seeded pairs (the certified outer polytope bounds `diam COM` from above,
/// the witness centroids from below). Lemma 3 and Lemma 4 are statements
/// about one polytope: their `convex-polytope-3d` certificates (re-checked by
/// `check::convex_polytope_3d`) are in [`convex_certificates`].
pub(crate) fn certificates(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let convex = convex_certificates(claim);
    if !convex.is_empty() {
        return convex;
    }
    let mut todo: Vec<(String, TolerancePair3, usize)> = Vec::new();
    match claim.id {
        "locus.lemma1.fixed-point-3d" | "locus.thm2.largest-displacement-3d" => {
            if let Some(p) = datum_pair() {
                todo.push(("datum pair".into(), p, 6));
            }
            for (name, p) in pairs(ctx.seed, 0).into_iter().take(1) {
                todo.push((name, p, 14));
            }
        }
        "locus.sec3-2.outer-approximation-3d" => {
            for (name, p) in pairs(ctx.seed, 2).into_iter().take(2) {
                todo.push((name.clone(), p.clone(), 6));
                todo.push((name, p, 14));
            }
        }
        "locus.thm5.diameter-bound-3d" => {
            for (name, p) in pairs(ctx.seed, 3).into_iter().take(3) {
                todo.push((name, p, 14));
            }
        }
        _ => {}
    }
    todo.into_iter()
        .filter_map(|(name, pair, k)| {
            let l = com_locus_3d(&pair, k).ok()?;
            let (cert, _) = certify_locus_3d(&pair, &l).ok()?;
            Some(FamilyCertificate {
                witness: format!("{name} (k = {k})"),
                producer: "locus3d::com_locus_3d (exact, 64-bit enclosures), re-checked by check::com_locus_3d".into(),
                certificate: cert,
            })
        })
        .collect()
}

/// The `convex-polytope-3d` certificates of Lemma 3 and Lemma 4 (`d = 3`):
/// one per representative polytope — the five fixed shapes (cube, simplex,
/// square pyramid = the cone attaining the chord bound 3/4, octahedron, the
/// long box 8×1×1) and the first seeded random hull of the claim's own
/// survey (same seed as its check); Lemma 3 at ε ∈ {1/10, 1/2, 2}.
fn convex_certificates(claim: &Claim) -> Vec<FamilyCertificate> {
    let seed = match claim.id {
        "locus.lemma3.steiner-3d" => 7,
        "locus.lemma4.chord-ratio-3d" => 11,
        "locus.lemma4.centroid-distance-3d" => 13,
        _ => return Vec::new(),
    };
    let eps = [q(1, 10), q(1, 2), q(2, 1)];
    polytopes(seed, 1)
        .into_iter()
        .filter_map(|(name, p)| {
            let (cert, _) = certify_convex_polytope(&p, &name, claim.id, &eps, BITS).ok()?;
            Some(FamilyCertificate {
                witness: name,
                producer: "geom3 (steiner, parallel_body, chord; exact, 80-bit enclosures) via locus3d::convex_body_certificate, re-checked by check::convex_polytope_3d".into(),
                certificate: cert,
            })
        })
        .collect()
}
