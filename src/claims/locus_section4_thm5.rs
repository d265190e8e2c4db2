//! Theorem 5 (d = 2) of the centre-of-mass locus paper, its proof steps and
//! tightness, and Fig. 3 (`papers/com-locus-shape-variation.md`, §4.3 and
//! §3.2): the instance pairs, the cached checks and the claim checks, plus
//! the `com-locus-approximation` certificates of the loci they rest on.
//! Split out of `locus_section4` (one concept per file).

use std::fmt::Write as _;
use std::sync::OnceLock;

use serde_json::json;

use crate::exact::{Rational, Sign};
use crate::geom::{QPoint, QRegion};
use crate::locus::convex_body::ConvexPolygon;
use crate::locus::fat_convex_bound::{Theorem5Check, theorem5_check};
use crate::locus::figure3::{FIG3_K, check_fig3, fig3_loci};
use crate::locus::steiner::{inscribed_disk, minkowski_sum};

use super::artifacts::FamilyCertificate;
use super::locus_section4::{not_checkable, poly_json, pts, q};
use super::registry::{Claim, ClaimContext, Evidence};

// ---------------------------------------------------------------- Theorem 5

/// The Theorem 5 instances: `(name, P_I, P_E)`.
pub(crate) fn thm5_instances() -> Vec<(String, ConvexPolygon, QRegion)> {
    let mut out = Vec::new();
    let origin = QPoint::from_ints(0, 0);
    let mut add = |name: &str, inner: Vec<QPoint>, outer: QRegion| {
        if let Ok(c) = ConvexPolygon::new(&inner, name) {
            out.push((name.to_string(), c, outer));
        }
    };
    let disk = inscribed_disk(&origin, &Rational::from_int(10), 4);
    let offset = minkowski_sum(&disk, &inscribed_disk(&origin, &Rational::ONE, 2));
    add(
        "rational 16-gon (radius 10) ⊕ 8-gon (radius 1)",
        disk.clone(),
        QRegion::simple(offset),
    );
    let tri = pts(&[(0, 0), (12, 0), (3, 9)]);
    let c = QPoint::from_ints(5, 3);
    let scaled: Vec<QPoint> = tri
        .iter()
        .map(|v| &c + &(v - &c).scale(&q(11, 10)))
        .collect();
    add(
        "triangle, P_E scaled by 11/10 about the centroid",
        tri,
        QRegion::simple(scaled),
    );
    add(
        "square 10, P_E with a spike on one side (non-convex P_E)",
        pts(&[(-5, -5), (5, -5), (5, 5), (-5, 5)]),
        QRegion::simple(pts(&[
            (-5, -5),
            (5, -5),
            (5, -1),
            (7, 0),
            (5, 1),
            (5, 5),
            (-5, 5),
        ])),
    );
    add(
        "rectangle 20×2 in rectangle 22×4",
        pts(&[(-10, -1), (10, -1), (10, 1), (-10, 1)]),
        QRegion::simple(pts(&[(-11, -2), (11, -2), (11, 2), (-11, 2)])),
    );
    add(
        "square 2 in square 4 (case ε ≥ δ/6)",
        pts(&[(-1, -1), (1, -1), (1, 1), (-1, 1)]),
        QRegion::simple(pts(&[(-2, -2), (2, -2), (2, 2), (-2, 2)])),
    );
    let hex = pts(&[(0, 0), (8, -2), (14, 3), (12, 10), (4, 12), (-3, 6)]);
    let sq = pts(&[(0, 0), (1, 0), (1, 1), (0, 1)]);
    let grown = minkowski_sum(&hex, &sq);
    add(
        "hexagon ⊕ unit square (one-sided growth)",
        hex,
        QRegion::simple(grown),
    );
    out
}

pub(crate) type Thm5Result = Result<Vec<(String, Theorem5Check)>, String>;

pub(crate) fn thm5_results() -> &'static Thm5Result {
    static CACHE: OnceLock<Thm5Result> = OnceLock::new();
    CACHE.get_or_init(|| {
        thm5_instances()
            .into_iter()
            .map(|(name, i, o)| {
                theorem5_check(&i, &o, 16, 64)
                    .map(|c| (name.clone(), c))
                    .map_err(|e| format!("{name}: {e}"))
            })
            .collect()
    })
}

fn thm5_instance_json(name: &str) -> serde_json::Value {
    thm5_instances()
        .into_iter()
        .find(|(n, _, _)| n == name)
        .map(|(n, i, o)| {
            json!({"name": n, "inner": poly_json(&i), "outer": o.outline.iter().map(|p| p.to_strings()).collect::<Vec<_>>()})
        })
        .unwrap_or(json!({}))
}

pub(crate) fn check_thm5(_ctx: &ClaimContext) -> Evidence {
    let res = match thm5_results() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let mut d = String::new();
    for (name, c) in res {
        let last = c.steps.last();
        if !last.is_some_and(|s| s.holds) {
            return Evidence::Refuted {
                detail: format!(
                    "{name}: diam O (certified outer polygon, 16 facets) = √{} is not certified ≤ (5/2)β⁻¹ε ∈ [{:.6}, {:.6}]",
                    c.outer_diam2.to_f64(),
                    c.bound.lo.to_f64(),
                    c.bound.hi.to_f64()
                ),
                instance: thm5_instance_json(name),
            };
        }
        let _ = write!(
            d,
            "; {name}: ε² = {}, β ∈ [{:.5}, {:.5}], bound ≈ {:.4}, diam O ≈ {:.4}",
            c.eps2.to_exact_string(),
            c.fatness.beta.lo.to_f64(),
            c.fatness.beta.hi.to_f64(),
            c.bound.lo.to_f64(),
            c.outer_diam2.to_f64().sqrt()
        );
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "{} pairs (convex P_I, P_E convex or not): with ε the exact largest distance from P_E to P_I (ε² = max over P_E's vertices of the squared distance to P_I, rational), β = A/(πδ²) enclosed, and the certified 16-facet outer polygon O ⊇ COM, diam COM ≤ diam O ≤ (5/2)β⁻¹ε is certified for each{d}",
            res.len()
        ),
    }
}

pub(crate) fn check_thm5_steps(_ctx: &ClaimContext) -> Evidence {
    let res = match thm5_results() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let mut total = 0;
    let mut large = 0;
    for (name, c) in res {
        if let Some(f) = c.first_failure() {
            return Evidence::Refuted {
                detail: format!("{name}: the proof step '{}' is not certified", f.step),
                instance: thm5_instance_json(name),
            };
        }
        total += c.steps.len();
        large += usize::from(c.large_eps);
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "{total} evaluated steps on {} pairs ({large} in the case ε ≥ δ/6, {} in the case ε ≤ δ/6), 16 directions each, all certified: Lemma 4's P_I ⊆ B(2δ/3), P_E ⊆ B(2δ/3 + ε), per direction X_c(P*[m]) and X_c(Q⁺[m]) ≤ 2δ/3 + ε (from Theorem 2's exact m and the exact piece polynomials A, M on its enclosure), V(Q⁺[m]) ≤ pε + πε² (Lemma 3) and V(Q) ≤ pε + πε², p ≤ 4πδ/3, V(P_I) ≥ βπδ² (equality for β = A/(πδ²)), X_c(P*[m]) ≤ β⁻¹ε(8/9 + 2t + t²), the identity (2/3 + t)(4/3 + t) = 8/9 + 2t + t² (exact), 8/9 + 2t + t² ≤ 5/4 at t ≤ 1/6 (= 5/4 at t = 1/6), or in the other case 2δ/3 + ε ≤ 5ε and β ≤ 1/4; finally X_c(P*[m]) ≤ (5/4)β⁻¹ε in every direction (COM ⊆ B(c(P_I), (5/4)β⁻¹ε))",
            res.len(),
            res.len() - large
        ),
    }
}

pub(crate) fn check_thm5_tightness(_ctx: &ClaimContext) -> Evidence {
    let res = match thm5_results() {
        Ok(r) => r,
        Err(e) => return not_checkable(e),
    };
    let mut d = String::new();
    let mut best = 0.0f64;
    for (name, c) in res {
        let _ = write!(
            d,
            "; {name}: diam COM / bound ∈ [{:.4}, {:.4}]",
            c.tightness_lower.lo.to_f64(),
            c.tightness_upper.hi.to_f64()
        );
        best = best.max(c.tightness_upper.hi.to_f64());
        if c.tightness_lower.lo.sign() == Sign::Negative {
            return not_checkable(format!("{name}: negative tightness enclosure"));
        }
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "certified enclosures of diam COM / ((5/2)β⁻¹ε) (lower end from the inner polygon of true centroids, upper end from the outer polygon): the bound is loose by a factor ≥ {:.1} on every instance tried{d}",
            1.0 / best
        ),
    }
}

// -------------------------------------------------------------------- Fig. 3

pub(crate) fn check_fig3_claim(_ctx: &ClaimContext) -> Evidence {
    let loci = match fig3_loci() {
        Ok(l) => l,
        Err(e) => return not_checkable(e),
    };
    let f = check_fig3(&loci);
    let gaps: Vec<String> = FIG3_K
        .iter()
        .zip(&loci)
        .map(|(k, l)| {
            format!(
                "k = {k}: gap ≈ {:.3e}, outer area ≈ {:.4e}, inner area ≈ {:.4e}",
                l.gap.hi.to_f64(),
                l.outer_area.to_f64(),
                l.inner_area.to_f64()
            )
        })
        .collect();
    if !(f.gaps_shrink && f.outer_contains_next_inner && f.outers_nested) {
        return Evidence::Refuted {
            detail: format!(
                "gaps shrink: {}, O_k ⊇ I_next: {}, outers nested: {} ({})",
                f.gaps_shrink,
                f.outer_contains_next_inner,
                f.outers_nested,
                gaps.join("; ")
            ),
            instance: fig3_json(),
        };
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "Fig. 3 redrawn (report: fig3-com-locus.svg) for a pair of the figure's kind (nested non-convex L-shapes, fixed in locus::figure3): the exact Hausdorff gap between the certified outer polygon and the inner polygon of witness centroids strictly decreases over k = 4, 8, 16, 64, each outer polygon contains the next finer inner one, and the outer polygons are nested (all decided exactly): {}",
            gaps.join("; ")
        ),
    }
}

fn fig3_json() -> serde_json::Value {
    let (i, o) = crate::locus::figure3::fig3_pair();
    json!({
        "inner": i.outline.iter().map(|p| p.to_strings()).collect::<Vec<_>>(),
        "outer": o.outline.iter().map(|p| p.to_strings()).collect::<Vec<_>>(),
    })
}

// -------------------------------------------------------------- certificates

/// `com-locus-approximation` certificates (locus-sec3's kind, produced and
/// re-verified by [`crate::locus::certificate::certify_locus`]) for the
/// loci `locus.thm5.diameter-bound-2d` (its six pairs, k = 16) and
/// `locus.fig3` (k = 4, 8, 16, 64) rest on; other §4 claims have none.
pub(crate) fn com_locus_certificates(claim: &Claim) -> Vec<FamilyCertificate> {
    use crate::locus::certificate::certify_locus;
    let producer = "locus::com_locus (exact, 64-bit enclosures), re-checked by check::com_locus";
    if claim.id == "locus.thm5.diameter-bound-2d" {
        let Ok(res) = thm5_results() else {
            return Vec::new();
        };
        return thm5_instances()
            .into_iter()
            .zip(res)
            .filter_map(|((name, inner, outer), (_, check))| {
                let (cert, _) = certify_locus(&inner.region(), &outer, &check.locus).ok()?;
                Some(FamilyCertificate {
                    witness: format!("{name} (k = 16)"),
                    producer: producer.into(),
                    certificate: cert,
                })
            })
            .collect();
    }
    if claim.id == "locus.fig3" {
        let (inner, outer) = crate::locus::figure3::fig3_pair();
        let Ok(loci) = fig3_loci() else {
            return Vec::new();
        };
        return FIG3_K
            .iter()
            .zip(&loci)
            .filter_map(|(k, l)| {
                let (cert, _) = certify_locus(&inner, &outer, l).ok()?;
                Some(FamilyCertificate {
                    witness: format!("fig3-pair-k{k}"),
                    producer: producer.into(),
                    certificate: cert,
                })
            })
            .collect();
    }
    Vec::new()
}
