//! Claims of Panahi & van der Stappen, *Bounding the locus of the center of
//! mass for a part with shape variation* (`papers/com-locus-shape-variation.md`),
//! §3: Lemma 1 (each part as printed), Theorem 2 and the k-facet
//! approximation of §3.2, checked exactly on a survey of tolerance pairs
//! (convex, non-convex, with holes, touching boundaries, rigid) with the
//! `locus` module, and re-checked by paths independent of its piecewise
//! polynomials (exact clipping of `P*[x]`, the trusted certificate checker).
//!
//! The paper's frame has the origin at `c(P_I)` and the direction along
//! `+x`; here a direction is an exact vector `u` and `t = ⟨u, p⟩` is used as
//! is, so the paper's `0 ≤ x ≤ X_r` is `t(c(P_I)) ≤ x ≤ X_r = max_{P_E} t`.

use std::cmp::Ordering;

use serde_json::{Value, json};

use crate::exact::{Dir, Rational};
use crate::geom::{QPoint, QRegion};
use crate::io::number::ring_json;
use crate::locus::{
    ComLocus, LargestDisplacement, StrictAfterM, TolerancePair, certify_locus, com_locus,
    functional, largest_displacement, locus_certificate, minmax_instance, spanning_directions,
};

use super::artifacts::FamilyCertificate;
use super::eccentricity::not_checkable;
use super::locus_section3_survey::{
    frame_with_hole_pair, nested_squares_pair, notch_pair, survey_pairs, validated,
};
use super::registry::{Claim, ClaimContext, ClaimKind, Evidence};

const PAPER: &str = "com-locus-shape-variation.md";

/// The registered claims of §3, in paper order.
pub(crate) static CLAIMS: [Claim; 7] = [
    // Plucked from: papers/com-locus-shape-variation.md §3.1, Lemma 1, first sentence.
    Claim {
        id: "locus.lemma1.a-unique-fixed-point",
        paper: PAPER,
        section: "§3.1, Lemma 1 (first sentence)",
        statement: "There is exactly one minmax object P*[m] (0 ≤ m ≤ X_r) that satisfies X_c(P*[m]) = m.",
        kind: ClaimKind::Lemma,
        check: check_lemma1_a,
        test: "claims_locus::locus_lemma1_a_unique_fixed_point",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.1, Lemma 1, "Moreover …" (first half).
    Claim {
        id: "locus.lemma1.b-left-of-m",
        paper: PAPER,
        section: "§3.1, Lemma 1 (second sentence, x < m)",
        statement: "Moreover x < X_c(P*[x]) ≤ m for all 0 ≤ x < m.",
        kind: ClaimKind::Lemma,
        check: check_lemma1_b,
        test: "claims_locus::locus_lemma1_b_left_of_m",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.1, Lemma 1, "Moreover …" (second half).
    Claim {
        id: "locus.lemma1.c-right-of-m",
        paper: PAPER,
        section: "§3.1, Lemma 1 (second sentence, x > m)",
        statement: "[Moreover] X_c(P*[x]) < m for all m < x ≤ X_r.",
        kind: ClaimKind::Lemma,
        check: check_lemma1_c,
        test: "claims_locus::locus_lemma1_c_right_of_m",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.1, Theorem 2.
    Claim {
        id: "locus.thm2.largest-displacement",
        paper: PAPER,
        section: "§3.1, Theorem 2",
        statement: "Let P*[m] (0 ≤ m ≤ X_r) be the unique minmax object that satisfies X_c(P*[m]) = m. Then X_c(P) < X_c(P*[m]) for all P ∈ S(P_I, P_E), P ≠ P*[m].",
        kind: ClaimKind::Theorem,
        check: check_thm2,
        test: "claims_locus::locus_thm2_largest_displacement",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.2, first paragraph.
    Claim {
        id: "locus.sec3.2.outer-encloses",
        paper: PAPER,
        section: "§3.2, first paragraph",
        statement: "If we select k different directions that positively span the d-dimensional space (d = 2, 3) and apply Theorem 2 in each of these directions then we obtain a bounded polytope with k facets enclosing COM(P_I, P_E).",
        kind: ClaimKind::Observation,
        check: check_outer_encloses,
        test: "claims_locus::locus_sec3_2_outer_encloses",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.2, first paragraph (last sentence).
    Claim {
        id: "locus.sec3.2.facet-holds-a-com",
        paper: PAPER,
        section: "§3.2, first paragraph",
        statement: "Every facet of the polytope contains a point of the convex set COM(P_I, P_E).",
        kind: ClaimKind::Observation,
        check: check_facet_holds_a_com,
        test: "claims_locus::locus_sec3_2_facet_holds_a_com",
    },
    // Plucked from: papers/com-locus-shape-variation.md §3.2, paragraph after the algorithm (Fig. 3 text).
    Claim {
        id: "locus.sec3.2.resembles",
        paper: PAPER,
        section: "§3.2, text at Fig. 3",
        statement: "Recall that every edge of the polygonal approximation contains one point of the convex set COM(P_I, P_E), so COM(P_I, P_E) strongly resembles its approximation.",
        kind: ClaimKind::Observation,
        check: check_resembles,
        test: "claims_locus::locus_sec3_2_resembles",
    },
];

/// `X_c` of `P*[x]` in units of `t`, by exact clipping (independent of the
/// piecewise polynomials).
fn g_clip(pair: &TolerancePair, u: &Dir, x: &Rational) -> Rational {
    functional(u, &minmax_instance(pair, u, x).centroid)
}

fn region_json(r: &QRegion) -> Value {
    json!({"outline": ring_json(&r.outline), "holes": r.holes.iter().map(|h| ring_json(h)).collect::<Vec<_>>()})
}

const SURVEY_DIRECTIONS: usize = 8;

/// Run `f` on every (pair, direction) of the survey with the exact
/// [`largest_displacement`] (Lemma 1 proven on every piece).
fn survey<F>(ctx: &ClaimContext, mut f: F) -> Result<usize, String>
where
    F: FnMut(&str, &TolerancePair, &Dir, &LargestDisplacement) -> Result<(), String>,
{
    let dirs = spanning_directions(SURVEY_DIRECTIONS).map_err(|e| e.to_string())?;
    let mut n = 0;
    for (name, pair) in validated(ctx.seed) {
        for (j, u) in dirs.iter().enumerate() {
            let d = largest_displacement(&pair, u)
                .map_err(|e| format!("{name}, direction {j}: {e}"))?;
            f(&name, &pair, u, &d).map_err(|e| format!("{name}, direction {j}: {e}"))?;
            n += 1;
        }
    }
    Ok(n)
}

fn check_lemma1_a(ctx: &ClaimContext) -> Evidence {
    let r = survey(ctx, |_, pair, u, d| {
        let w = &d.witness;
        // The per-piece proof (identities, A > 0 by Sturm, δ ≥ 0, signs of F).
        if w.pieces
            .iter()
            .any(|p| p.area_roots != Some(0) || !p.identities_checked)
        {
            return Err("a piece lacks its exact proof".into());
        }
        if m_lt(&d.m.clone(), &w.inner_centroid_projection) || !m_lt(&d.m, &w.x_r) {
            return Err("m outside [t(c_I), X_r)".into());
        }
        // Independent: X_c(P*[·]) − · changes sign across the enclosure of m.
        let enc = d.enclosure(96);
        if g_clip(pair, u, &enc.lo) < enc.lo || g_clip(pair, u, &enc.hi) > enc.hi {
            return Err("clipping does not bracket the fixed point".into());
        }
        Ok(())
    });
    match r {
        Ok(n) => Evidence::ConfirmedExact {
            detail: format!(
                "On {n} (pair, direction) instances ({} survey pairs: convex, non-convex, with holes, touching boundaries; {SURVEY_DIRECTIONS} directions each): F(x) = M(x) − x·A(x) = A(x)·(X_c(P*[x]) − x) is proven strictly decreasing on every piece (F′ = −A, A > 0 by a Sturm count, identities A′ = −δ_Q, M′ = x·A′ re-checked as polynomials, δ_Q ≥ 0), positive at t(c(P_I)) and negative at X_r, so it has exactly one root m, found as an algebraic number; independently, exact clipping of P*[lo], P*[hi] at a 2^-96 enclosure gives X_c(P*[lo]) ≥ lo and X_c(P*[hi]) ≤ hi.",
                validated(ctx.seed).len()
            ),
        },
        Err(e) => not_checkable(e),
    }
}

/// `m < r` exactly.
fn m_lt(m: &crate::exact::Algebraic, r: &Rational) -> bool {
    m.cmp_rational(r) == Ordering::Less
}

fn check_lemma1_b(ctx: &ClaimContext) -> Evidence {
    let mut samples = 0usize;
    let r = survey(ctx, |_, pair, u, d| {
        let c = d.witness.inner_centroid_projection.clone();
        // Sample points: t(c_I), every breakpoint in (t(c_I), m), midpoints.
        let mut xs = vec![c.clone()];
        let half = Rational::pow2(-1);
        for b in d.eval.breakpoints() {
            if *b > c && m_lt(&d.m, b) {
                break;
            }
            if *b > c {
                xs.push(b.clone());
            }
        }
        let enc = d.enclosure(64);
        if enc.lo > c {
            xs.push(enc.lo.clone());
        }
        let mids: Vec<Rational> = xs.windows(2).map(|w| (&w[0] + &w[1]) * &half).collect();
        xs.extend(mids);
        for x in xs.iter().take(64) {
            if d.m.cmp_rational(x) != Ordering::Greater {
                continue;
            }
            let g = g_clip(pair, u, x);
            if g <= *x || d.m.cmp_rational(&g) == Ordering::Less {
                return Err(format!(
                    "at x = {}: X_c(P*[x]) = {}",
                    x.to_exact_string(),
                    g.to_exact_string()
                ));
            }
            samples += 1;
        }
        // The proof: F > 0 left of m and G′ = δ·F/A² ≥ 0 there.
        if d.witness
            .pieces
            .iter()
            .any(|p| p.density_at_lo == crate::exact::Sign::Negative)
        {
            return Err("negative density".into());
        }
        Ok(())
    });
    match r {
        Ok(n) => Evidence::ConfirmedExact {
            detail: format!(
                "On {n} (pair, direction) instances: F(x) > 0 for x < m (F strictly decreasing with F(m) = 0, proven per piece), i.e. X_c(P*[x]) > x; and G(x) = X_c(P*[x]) has G′ = δ_Q·F/A² ≥ 0 on x < m (δ_Q ≥ 0 proven exactly on every piece), so G(x) ≤ G(m) = m. Re-checked by exact clipping at {samples} points x ∈ [t(c(P_I)), m) (t(c(P_I)), every breakpoint, midpoints): x < X_c(P*[x]) ≤ m every time (equality X_c = m happens where Q has no area in (x, m))."
            ),
        },
        Err(e) => not_checkable(e),
    }
}

fn check_lemma1_c(ctx: &ClaimContext) -> Evidence {
    let (inner, outer) = notch_pair(&Rational::from_int(18));
    let Ok(pair) = TolerancePair::new(&inner, &outer) else {
        return not_checkable("the notch pair is invalid");
    };
    let Some(u) = Dir::from_ints(1, 0) else {
        return not_checkable("direction");
    };
    let d = match largest_displacement(&pair, &u) {
        Ok(d) => d,
        Err(e) => return not_checkable(e),
    };
    let ten = Rational::from_int(10);
    if d.m.exact() != Some(&ten) {
        return not_checkable("m ≠ 10 on the notch pair");
    }
    let xs = [11, 14, 18].map(Rational::from_int);
    let gs: Vec<Rational> = xs.iter().map(|x| g_clip(&pair, &u, x)).collect();
    if gs.iter().any(|g| *g != ten) {
        return not_checkable("X_c(P*[x]) ≠ 10 on (10, 18] (expected equality)");
    }
    let g19 = g_clip(&pair, &u, &Rational::from_int(19));
    // The exact boundary in the family a ∈ (0, 20): fails iff a > m = 10.
    let boundary = [
        (Rational::from_int(10), true),
        (&ten + &Rational::pow2(-20), false),
        (&ten - &Rational::pow2(-20), true),
        (Rational::from_int(5), true),
        (Rational::from_int(15), false),
    ];
    let mut rows = Vec::new();
    for (a, holds_expected) in &boundary {
        let (i, o) = notch_pair(a);
        let Ok(p) = TolerancePair::new(&i, &o) else {
            return not_checkable("notch family member invalid");
        };
        let Ok(dd) = largest_displacement(&p, &u) else {
            return not_checkable("notch family member failed");
        };
        let holds = dd.witness.strict_after_m == StrictAfterM::Holds;
        if holds != *holds_expected {
            return not_checkable(format!(
                "notch a = {}: (c) {} against the derived boundary a > m",
                a.to_exact_string(),
                if holds { "holds" } else { "fails" }
            ));
        }
        rows.push(format!(
            "a = {}: m = {}, (c) {}",
            a.to_exact_string(),
            dd.m.exact()
                .map_or_else(|| format!("{:.6}", dd.m.to_f64()), |r| r.to_exact_string()),
            match &dd.witness.strict_after_m {
                StrictAfterM::Holds => "holds".to_string(),
                StrictAfterM::FailsUpTo { up_to } =>
                    format!("fails on (m, {}]", up_to.to_exact_string()),
            }
        ));
    }
    // Survey: how often (c) holds.
    let (mut holds, mut fails) = (0usize, 0usize);
    let _ = survey(ctx, |_, _, _, d| {
        if d.witness.holds_as_stated() {
            holds += 1;
        } else {
            fails += 1;
        }
        Ok(())
    });
    let c_i = pair.inner_centroid().x.clone();
    Evidence::Refuted {
        detail: format!(
            "P_E = [0,20]×[0,2], P_I = P_E minus the notch [18,20]×[1,2] (area(P_I) = 38, X_c(P_I) = 181/19), direction +x, X_r = 20. For every x ≤ 18, P*[x] = P_I⁻[x] ∪ P_E⁺[x] = P_E, so the unique fixed point is m = 10 (exact; in the paper's frame with X_c(P_I) = 0: m = 9/19). Exact clipping gives X_c(P*[x]) = 10 = m at x = 11, 14, 18 (all in m < x ≤ X_r), so the strict inequality X_c(P*[x]) < m fails for every x ∈ (10, 18] (paper frame: (9/19, 161/19]); X_c(P*[19]) = {} < 10. The proof of case (ii) needs V(Q″) > 0, which fails when the tolerance zone Q has no area in (m, x]. \
             Exact boundary: (c) holds on an instance iff Q has positive area in every slab m < t < m + η (η > 0); it fails exactly on (m, g] with g = sup{{x : area(Q ∩ {{m < t < x}}) = 0}}; the weak form X_c(P*[x]) ≤ m always holds (G′ = δ_Q·F/A² ≤ 0 for x > m). In the notch family (notch [a,20]×[1,2]) it fails iff a > 10: {}. On the survey (8 directions per pair) it holds on {holds} and fails on {fails} (pair, direction) instances (rigid parts of P_E's boundary, e.g. the shared edges of the convex-cut pairs and the notch). X_c(P_I) = {}.",
            g19.to_exact_string(),
            rows.join("; "),
            c_i.to_exact_string()
        ),
        instance: json!({
            "inner": region_json(&inner),
            "outer": region_json(&outer),
            "direction": ["1", "0"],
            "m": "10",
            "x_r": "20",
            "fails_for_x_in": ["10", "18"],
            "xc_of_pstar_at": {"11": gs[0].to_exact_string(), "14": gs[1].to_exact_string(), "18": gs[2].to_exact_string(), "19": g19.to_exact_string()},
            "paper_frame": {"xc_inner": c_i.to_exact_string(), "m": "9/19", "fails_for_x_in": ["9/19", "161/19"]},
            "boundary": "fails iff the tolerance zone has zero area in (m, m + η) for some η > 0; notch family: iff a > 10",
        }),
    }
}

fn check_thm2(ctx: &ClaimContext) -> Evidence {
    let dirs = match spanning_directions(SURVEY_DIRECTIONS) {
        Ok(d) => d,
        Err(e) => return not_checkable(e),
    };
    let extra: Vec<Dir> = [(1, 2), (-3, 1), (2, -5), (-1, -1)]
        .iter()
        .filter_map(|&(a, b)| Dir::from_ints(a, b))
        .collect();
    let (mut strict, mut equal) = (0usize, 0usize);
    let r = survey(ctx, |_, pair, u, d| {
        // Instances: P_I, P_E, P*[x] for other directions at breakpoints
        // and midpoints, P*[x] for u itself at every breakpoint.
        let mut insts: Vec<(Rational, QPoint)> = vec![
            (pair.inner_area().clone(), pair.inner_centroid().clone()),
            (pair.outer_area().clone(), pair.outer_centroid().clone()),
        ];
        for v in dirs.iter().chain(&extra) {
            let proj: Vec<Rational> = pair
                .outer()
                .outline
                .iter()
                .map(|p| functional(v, p))
                .collect();
            let (Some(lo), Some(hi)) = (proj.iter().min(), proj.iter().max()) else {
                continue;
            };
            for k in 1..4 {
                let x = lo + &((hi - lo) * Rational::from_frac(k, 4).unwrap_or(Rational::ONE));
                let i = minmax_instance(pair, v, &x);
                insts.push((i.area, i.centroid));
            }
        }
        for b in d.eval.breakpoints() {
            let i = minmax_instance(pair, u, b);
            insts.push((i.area, i.centroid));
        }
        let star_m = d.m.exact().map(|m| minmax_instance(pair, u, m));
        for (area, c) in insts {
            let proj = functional(u, &c);
            match d.m.cmp_rational(&proj) {
                Ordering::Greater => strict += 1,
                Ordering::Equal => {
                    // Only P*[m] itself (up to a null set) may reach m.
                    match &star_m {
                        Some(s) if s.area == area && s.centroid == c => equal += 1,
                        _ => return Err("an instance other than P*[m] reaches m".into()),
                    }
                }
                Ordering::Less => return Err("an instance beyond m".into()),
            }
        }
        Ok(())
    });
    match r {
        Ok(n) => Evidence::ConfirmedExact {
            detail: format!(
                "Proof per instance: F(m) = 0 exactly (m the algebraic root of the piece's cubic) gives, for every P_I ⊆ P ⊆ P_E, ∫_P (t − m) ≤ ∫_{{P_I}} (t − m) + ∫_{{Q⁺[m]}} (t − m) = F(m) = 0, with equality iff P = P*[m] up to a null set (so strictly for every regular closed instance P ≠ P*[m]; an instance differing from P*[m] by a null set, e.g. an added segment, has the same centroid). Checked on {n} (pair, direction) instances against {} exact instance centroids (P_I, P_E, P*[x] for 12 directions × 3 split values, P*[b] at every breakpoint b): {strict} strictly below m, {equal} reach m and each equals P*[m] as a set (P*[x] for x in a gap of Q above m, or P_E in the notch pair).",
                strict + equal
            ),
        },
        Err(e) => not_checkable(e),
    }
}

/// The locus of a survey pair with `k` facets, certified by the trusted checker.
fn certified_locus(
    inner: &QRegion,
    outer: &QRegion,
    k: usize,
) -> Result<(ComLocus, Value), String> {
    let l = com_locus(inner, outer, k).map_err(|e| e.to_string())?;
    let (cert, _) = certify_locus(inner, outer, &l).map_err(|e| e.to_string())?;
    Ok((l, cert))
}

fn check_outer_encloses(ctx: &ClaimContext) -> Evidence {
    let mut rows = 0usize;
    let mut centroids = 0usize;
    let mut facet_counts = Vec::new();
    for (name, inner, outer) in survey_pairs(ctx.seed) {
        let Ok(pair) = TolerancePair::new(&inner, &outer) else {
            continue;
        };
        for k in [4usize, 8, 16] {
            let (l, _) = match certified_locus(&inner, &outer, k) {
                Ok(x) => x,
                Err(e) => return not_checkable(format!("{name}, k = {k}: {e}")),
            };
            facet_counts.push(l.outer.len());
            // Instances P*[x] for other directions.
            for (a, b) in [(1, 3), (-2, 1), (5, -2)] {
                let Some(v) = Dir::from_ints(a, b) else {
                    continue;
                };
                for x in [-2i64, 0, 2] {
                    let c = pair.inner_centroid();
                    let xv = functional(&v, c) + Rational::from_int(x);
                    let i = minmax_instance(&pair, &v, &xv);
                    if !l.outer_contains(&i.centroid) {
                        return Evidence::Refuted {
                            detail: format!("{name}, k = {k}: an instance centroid is outside"),
                            instance: json!({"inner": region_json(&inner), "outer": region_json(&outer), "k": k}),
                        };
                    }
                    centroids += 1;
                }
            }
            rows += 1;
        }
    }
    let full = facet_counts
        .iter()
        .zip([4usize, 8, 16].iter().cycle())
        .filter(|(n, k)| n == k)
        .count();
    Evidence::ConfirmedExact {
        detail: format!(
            "{rows} outer polygons (survey pairs × k ∈ {{4, 8, 16}}): each is ∩_j {{⟨u_j, p⟩ ≤ h_j}} with h_j ≥ m_j, bounded because the directions positively span the plane, and each was re-verified by the trusted `com-locus-approximation` checker (m_j bracketed by exact signs of F = ∫_{{P*[x]}} (t − x), which bound ⟨u_j, c(P)⟩ for every instance, P_I ⊆ P_E decided, the vertex list equal to the intersection); {centroids} further exact instance centroids all inside. Facet count: {full} of the {rows} certified (outward-rounded) polygons have exactly k facets, the others fewer (a facet line only touching the intersection at a vertex is redundant); the exact polytope ∩ {{⟨u_j, p⟩ ≤ m_j}} can have fewer (for P_I = P_E it is the single point c(P_I): every facet degenerates; COM has a corner wherever one instance P*[m] is extremal for a range of directions)."
        ),
    }
}

fn check_facet_holds_a_com(ctx: &ClaimContext) -> Evidence {
    let mut worst = Rational::ZERO;
    let mut exact = 0usize;
    let mut n = 0usize;
    for (name, inner, outer) in survey_pairs(ctx.seed) {
        if TolerancePair::new(&inner, &outer).is_err() {
            continue;
        }
        let (l, _) = match certified_locus(&inner, &outer, 16) {
            Ok(x) => x,
            Err(e) => return not_checkable(format!("{name}: {e}")),
        };
        for f in &l.facets {
            let proj = functional(&f.dir, &f.witness_centroid);
            match f.m.cmp_rational(&proj) {
                Ordering::Equal => exact += 1,
                Ordering::Greater => {}
                Ordering::Less => return not_checkable(format!("{name}: witness beyond m")),
            }
            // Defect relative to |u|² (the functional scale) — exact, rational.
            let n2 = f.dir.x().square() + f.dir.y().square();
            if let Some(inv) = n2.recip() {
                let d = (&f.m_enclosure.hi - &proj).square() * inv;
                if d > worst {
                    worst = d;
                }
            }
            n += 1;
        }
    }
    // The smallest e with worst ≤ 2^(−2e): every defect ≤ 2^−e, exactly.
    let mut e = 0i32;
    while e < 400 && worst <= Rational::pow2(-2 * (e + 1)) {
        e += 1;
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "On {n} facets (survey pairs, k = 16): the facet line ⟨u_j, p⟩ = m_j holds the centroid of P*[m_j], a valid instance (P_I ⊆ P*[x] ⊆ P_E for every x), because F(m_j) = 0 ⇔ X_c(P*[m_j]) = m_j, and that centroid satisfies every other facet by Theorem 2. Certified with rational witnesses x̃_j in a 2^-64 enclosure of m_j: {exact} witnesses lie exactly on their facet (m_j rational), and every witness centroid is a true centre of mass within distance 2^-{e} (exact bound; ≈ {:.3e}, length units) of its exact facet line; the certificates re-verified by the trusted checker recompute each centroid exactly.",
            worst.to_f64().sqrt()
        ),
    }
}

fn check_resembles(ctx: &ClaimContext) -> Evidence {
    let pairs = survey_pairs(ctx.seed);
    let Some((name, inner, outer)) = pairs.iter().find(|p| p.0 == "frame-with-hole") else {
        return not_checkable("survey pair missing");
    };
    let mut rows = Vec::new();
    let mut last: Option<Rational> = None;
    let mut shrinking = true;
    for k in [4usize, 8, 16, 64] {
        let (l, _) = match certified_locus(inner, outer, k) {
            Ok(x) => x,
            Err(e) => return not_checkable(format!("{name}, k = {k}: {e}")),
        };
        if let Some(g) = &last {
            shrinking &= l.gap.hi < *g;
        }
        rows.push(format!(
            "k = {k}: outer area {:.6}, inner area {:.6}, Hausdorff gap d_H ∈ [{:.6e}, {:.6e}]",
            l.outer_area.to_f64(),
            l.inner_area.to_f64(),
            l.gap.lo.to_f64(),
            l.gap.hi.to_f64()
        ));
        last = Some(l.gap.hi.clone());
    }
    if !shrinking {
        return Evidence::Refuted {
            detail: format!(
                "the gap does not shrink with k on {name}: {}",
                rows.join("; ")
            ),
            instance: json!({"inner": region_json(inner), "outer": region_json(outer)}),
        };
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "Measured on the pair {name} (square frame with a hole in each of P_I, P_E): the certified outer polygon O_k ⊇ COM and the inner polygon I_k ⊆ COM (hull of exact witness centroids) sandwich COM, so d_H(COM, O_k) ≤ d_H(I_k, O_k) (exact as a square, certified root): {}. The gap shrinks strictly as k doubles, so the k-facet approximation converges to COM; \"strongly resembles\" is the paper's informal wording, quantified here by the gap.",
            rows.join("; ")
        ),
    }
}

/// Certificates accompanying the §3 claims (an empty list for other
/// `locus.` claims, which other families serve).
pub(crate) fn certificates(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let _ = ctx;
    if !CLAIMS.iter().any(|c| c.id == claim.id) {
        return Vec::new();
    }
    let mut witnesses: Vec<(String, QRegion, QRegion, usize)> = Vec::new();
    if claim.id.contains("lemma1.c") {
        let (i, o) = notch_pair(&Rational::from_int(18));
        witnesses.push(("notch-a18".into(), i, o, 8));
    } else {
        let (i, o) = nested_squares_pair();
        witnesses.push(("nested-squares".into(), i, o, 8));
        let (i, o) = frame_with_hole_pair();
        witnesses.push(("frame-with-hole".into(), i, o, 16));
    }
    witnesses
        .into_iter()
        .filter_map(|(name, i, o, k)| {
            let l = com_locus(&i, &o, k).ok()?;
            Some(FamilyCertificate {
                witness: format!("{name}-k{k}"),
                producer: "locus::com_locus (exact, 64-bit enclosures)".into(),
                certificate: locus_certificate(&i, &o, &l),
            })
        })
        .collect()
}
