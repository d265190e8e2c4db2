//! Claims of Chen, Goldberg, Overmars, Halperin, Böhringer, Zhuang, *Shape
//! tolerance in feeding and fixturing* (`papers/shape-tolerance-feeding-fixturing.md`),
//! §3 (feeding): the registry table and the claims' certificates. The checks
//! are in `tolerance_feed_checks`, the algorithms in `crate::tolerance`.

use serde_json::Value;

use crate::io::part_to_json;
use crate::tolerance::feeding_radius::certificate;

use super::artifacts::FamilyCertificate;
use super::registry::{Claim, ClaimContext, ClaimKind, Evidence};
use super::tolerance_feed_checks as checks;
use super::tolerance_feed_lemma12 as lemma12;

const PAPER: &str = "shape-tolerance-feeding-fixturing.md";

fn lemma1(_: &ClaimContext) -> Evidence {
    lemma12::check_lemma12(false)
}
fn lemma2(_: &ClaimContext) -> Evidence {
    lemma12::check_lemma12(true)
}

/// The registered feeding claims, in paper order.
pub(crate) static CLAIMS: [Claim; 11] = [
    // Plucked from: papers/shape-tolerance-feeding-fixturing.md §3.1, last paragraph.
    Claim {
        id: "tol.feed.sec3-1.membership-test",
        paper: PAPER,
        section: "§3.1, membership test",
        statement: "We can test whether or not a polygon P' is in Δ(P, ε) by computing an angular interval Ω'_i for each vertex v'_i such that rotating P' by ω ∈ Ω'_i will move v'_i into the ε disk around v_i … If ∪_i Ω'_i ≠ ∅, then P' ∈ Δ(P, ε). The complexity of this test is O(n).",
        kind: ClaimKind::Observation,
        check: checks::check_membership,
        test: "claims_tolerance_feed::tol_feed_sec3_1_membership_test",
    },
    // Plucked from: §3.2, "Edge e_i is stable if and only if α_{r_i} > 0 and α_{l_i} > 0."
    Claim {
        id: "tol.feed.sec3-2.stable-edge",
        paper: PAPER,
        section: "§3.2",
        statement: "Edge e_i is stable if and only if α_{r_i} > 0 and α_{l_i} > 0.",
        kind: ClaimKind::Observation,
        check: checks::check_stable_edges,
        test: "claims_tolerance_feed::tol_feed_sec3_2_stable_edge",
    },
    // Plucked from: §3.3, last sentence.
    Claim {
        id: "tol.feed.sec3-3.m-plus-1-plan",
        paper: PAPER,
        section: "§3.3",
        statement: "Chen and Ierardi show that every next basic action eliminates the last stable edge in the sequence. So an m + 1 step push plan p_{α−μ} ∘ … ∘ p_{α−μ} suffices to put P into orientation α_{e_1}.",
        kind: ClaimKind::Observation,
        check: checks::check_m_plus_1,
        test: "claims_tolerance_feed::tol_feed_sec3_3_m_plus_1_plan",
    },
    // Plucked from: §3.4, the two conditions and their restatement.
    Claim {
        id: "tol.feed.sec3-4.common-push-angle",
        paper: PAPER,
        section: "§3.4",
        statement: "If the lower bound of |l(e'_1)| for any part P' ∈ Δ(P, ε) is larger than the upper bound of all other left half intervals, then there will be a push plan which will work for all the parts in the tolerance class.",
        kind: ClaimKind::Observation,
        check: checks::check_common_push_angle,
        test: "claims_tolerance_feed::tol_feed_sec3_4_common_push_angle",
    },
    // Plucked from: §3.5, Lemma 1 (Eq. 2).
    Claim {
        id: "tol.feed.lemma1.case1-min",
        paper: PAPER,
        section: "§3.5, Lemma 1 (Eq. 2)",
        statement: "When we only consider points on the ε ball, min(|l(e'_i)|) = |l(e_i)| − arcsin(ε sin(β_i − θ)/√((|cv_i| − ε cos(β_i − θ))² + ε² sin²(β_i − θ))) − arcsin(ε(1 + sin θ)/√((|e_i| − ε cos θ)² + ε² sin² θ)), where θ is the value in [0, 2π) that minimizes the righthand side.",
        kind: ClaimKind::Lemma,
        check: lemma1,
        test: "claims_tolerance_feed::tol_feed_lemma1_case1_min",
    },
    // Plucked from: §3.5, Lemma 2 (Eq. 3).
    Claim {
        id: "tol.feed.lemma2.case1-max",
        paper: PAPER,
        section: "§3.5, Lemma 2 (Eq. 3)",
        statement: "When we only consider points on the ε ball, max(|l(e'_i)|) = |l(e_i)| + arcsin(ε sin(β_i − θ)/√(…)) + arcsin(ε(1 + sin θ)/√((|e_i| − ε cos θ)² + ε² sin² θ)), where θ is the value in [0, 2π) that maximizes the righthand side.",
        kind: ClaimKind::Lemma,
        check: lemma2,
        test: "claims_tolerance_feed::tol_feed_lemma2_case1_max",
    },
    // Plucked from: §3.5, Lemma 3 (Eq. 4) and its proof.
    Claim {
        id: "tol.feed.lemma3.case2-bounds",
        paper: PAPER,
        section: "§3.5, Lemma 3 (Eq. 4)",
        statement: "When we only consider points on the ε ball, min(|l(e'_i)|) = |l(e_i)| − arctan(ε/|cv_j|) − arctan(2ε/|e_i|) and max(|l(e'_i)|) = |l(e_i)| + arctan(ε/|cv_j|) + arctan(2ε/|e_i|).",
        kind: ClaimKind::Lemma,
        check: checks::check_lemma3,
        test: "claims_tolerance_feed::tol_feed_lemma3_case2_bounds",
    },
    // Plucked from: §3.5, first paragraph and the topological-change paragraph.
    Claim {
        id: "tol.feed.sec3-5.max-eps",
        paper: PAPER,
        section: "§3.5",
        statement: "The algorithm takes as input the geometry of the nominal part and computes the largest ε such that there exists a plan to feed all the parts in Δ(P, ε), and a push angle α that defines the plan. … From these constraints [Eqs. 2–4], we can compute the largest ε zone numerically … Then we check whether ε is valid for all the topologically different situations … the overall complexity for computing ε is O(n²).",
        kind: ClaimKind::Observation,
        check: checks::check_max_eps,
        test: "claims_tolerance_feed::tol_feed_sec3_5_max_eps",
    },
    // Plucked from: §3.6, Figure 10 construction.
    Claim {
        id: "tol.feed.fig10.construction",
        paper: PAPER,
        section: "§3.6, Figure 10",
        statement: "We construct cv_{i+2} parallel to v_iv_{i+1} and |v_{i+1}v_{i+2}| > |cv_{i+1}|; extend v_iv_{i+1} to v''_{i+1} such that |cv''_{i+1}| = |v_{i+1}v_{i+2}| and |cv_{i+1}| = |v''_{i+1}v_{i+2}|; v'_{i+1} the midpoint. Then β' > β = β'' and |l(e'_{i+1})| < |l(e_{i+1})| = |l(e''_{i+1})|: the left half interval initially shrinks, then grows back to its original size.",
        kind: ClaimKind::Figure,
        check: checks::check_fig10,
        test: "claims_tolerance_feed::tol_feed_fig10_construction",
    },
    // Plucked from: §3.6, first sentence (the intuition the section refutes).
    Claim {
        id: "tol.feed.sec3-6.convexity-intuition",
        paper: PAPER,
        section: "§3.6",
        statement: "Intuition suggests that if the condition above holds for all extrema in the tolerance zone, then the condition will hold for any part in the tolerance class. (The paper itself says this is not the case; the claim is registered so that its counterexample is committed.)",
        kind: ClaimKind::Observation,
        check: checks::check_convexity,
        test: "claims_tolerance_feed::tol_feed_sec3_6_convexity_intuition",
    },
    // Plucked from: §3.7, Table 1.
    Claim {
        id: "tol.feed.table1",
        paper: PAPER,
        section: "§3.7, Table 1",
        statement: "Results for 9 nominal parts, 5000 trials each. For each part and tolerance radius, the table lists the percentage of polygons that cannot be fed with the nominal plan. The first column corresponds to polygons in the computed tolerance class (no failures). The other columns are polygons outside the tolerance class.",
        kind: ClaimKind::Table,
        check: checks::check_table1,
        test: "claims_tolerance_feed::tol_feed_table1",
    },
];

/// Certificates of the feeding claims: the exact-instance certificates of
/// `tolerance_fact_certs`, the `half-interval-bound` certificates of
/// Lemmas 1–2 (`tolerance_feed_lemma12`), and `feeding-tolerance` certificates of the 3-
/// to 5-edge Table 1 parts for the claims that rest on the certified radius.
pub(crate) fn certificates(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let facts = super::tolerance_fact_certs::feed(claim, ctx);
    if !facts.is_empty() {
        return facts;
    }
    match claim.id {
        "tol.feed.lemma1.case1-min" => return lemma12::lemma12_certificates(false),
        "tol.feed.lemma2.case1-max" => return lemma12::lemma12_certificates(true),
        _ => {}
    }
    let wanted = matches!(
        claim.id,
        "tol.feed.sec3-4.common-push-angle" | "tol.feed.sec3-5.max-eps" | "tol.feed.table1"
    );
    if !wanted {
        return Vec::new();
    }
    let Ok(rows) = checks::prepared() else {
        return Vec::new();
    };
    // The 3–5-gons, and for §3.5 also the 6-gon (its certified ε_lo is above
    // the printed algorithm's ε) and the 8-gon (a proof with a topological change).
    let sec35 = claim.id == "tol.feed.sec3-5.max-eps";
    rows.iter()
        .filter(|p| p.class.len() <= 5 || (sec35 && matches!(p.class.len(), 6 | 8)))
        .map(|p| FamilyCertificate {
            witness: p.class.name.clone(),
            producer: "tolerance::feeding_radius (branch and bound)".into(),
            certificate: certificate(part_to_json(&p.part), &p.plan, &p.proof),
        })
        .collect()
}

/// The certificate JSON of a prepared part (for tests).
pub fn table1_certificate(edges: usize) -> Option<Value> {
    let rows = checks::prepared().as_ref().ok()?;
    let p = rows.iter().find(|p| p.class.len() == edges)?;
    Some(certificate(part_to_json(&p.part), &p.plan, &p.proof))
}
