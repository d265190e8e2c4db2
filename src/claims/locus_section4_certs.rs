//! `locus-facts-2d` certificates of the §4 (2D) claims of the centre-of-mass
//! locus paper: the exact instances each claim is decided on and the facts
//! asserted about them, re-verified by [`crate::check::locus_facts`]. The
//! §4.1/§4.2 instances are in `locus_section4_certs_examples`.
//!
//! Representative subsets (the claim checks sweep more):
//! Lemma 3 on 3 polygons × ε ∈ {1/3, 7}; Lemma 4 and Definition 1 on the
//! five fixed convex polygons plus random hulls; Theorem 5's steps on the
//! six pairs of the claim with 3 of their 16 directions (`j = 1, 6, 11`,
//! spread over the circle; the claim check evaluates all 16).

use serde_json::{Value, json};

use crate::exact::Rational;
use crate::geom::{QPoint, QRegion};
use crate::locus::convex_body::ConvexPolygon;
use crate::locus::hammer::{hammer_distance, max_chord_ratio};
use crate::locus::steiner::{circumscribed_disk, inscribed_disk};

use super::artifacts::FamilyCertificate;
use super::locus_facts_doc::{FactsDoc, num, pstar, qplus};
use super::locus_section4::{convex_instances, q};
use super::locus_section4_certs_examples as ex;
use super::locus_section4_thm5::{thm5_instances, thm5_results};
use super::registry::Claim;

/// Precision of every enclosure in these certificates.
pub(crate) const BITS: u32 = 64;

/// The `locus-facts-2d` certificates of `claim` (empty for claims that have
/// other certificates or none).
pub(crate) fn certificates(claim: &Claim) -> Vec<FamilyCertificate> {
    let docs = match claim.id {
        "locus.lemma3.steiner-2d" => lemma3(),
        "locus.lemma4.chord-ratio-2d" => lemma4_chords(claim.id, false),
        "locus.lemma4.triangles-attain" => lemma4_chords(claim.id, true),
        "locus.lemma4.distance-2d" => lemma4_distance(),
        "locus.thm5.def1-fatness-2d" => def1(),
        "locus.thm5.proof-steps-2d" => thm5_steps(),
        "locus.thm5.tightness-2d" => thm5_tightness(),
        id => ex::example_docs(id),
    };
    docs.iter().filter_map(|d| d.certificate(BITS)).collect()
}

fn convex_set(random: usize) -> Vec<(String, ConvexPolygon)> {
    convex_instances(0, random)
}

fn lemma3() -> Vec<FactsDoc> {
    let mut out = Vec::new();
    let o = QPoint::from_ints(0, 0);
    for (name, p) in convex_set(0)
        .into_iter()
        .filter(|(n, _)| ["triangle", "thin-rectangle", "rational-16-gon"].contains(&n.as_str()))
    {
        for eps in [q(1, 3), q(7, 1)] {
            let mut d = FactsDoc::new(
                "locus.lemma3.steiner-2d",
                format!("{name}, ε = {}", eps.to_exact_string()),
            );
            d.param("eps", num(&eps))
                .poly("P", &p.region())
                .poly("K_in", &QRegion::simple(inscribed_disk(&o, &eps, 8)))
                .poly("K_out", &QRegion::simple(circumscribed_disk(&o, &eps, 8)));
            let formula = json!([
                "+",
                ["area", "P"],
                ["*", ["perimeter", "P"], "eps"],
                ["*", ["pi"], ["sq", "eps"]]
            ]);
            d.compare("K_in ⊆ B(0, ε): every vertex of the 32-gon within ε", json!(["maxdist2", "K_in", ["0", "0"]]), "<=", json!(["sq", "eps"]))
                .compare("B(0, ε) ⊆ K_out: every edge line of the 32-gon at distance ≥ ε from 0", json!(["inradius2", "K_out", ["0", "0"]]), ">=", json!(["sq", "eps"]))
                .compare("V(P ⊕ K_in) ≤ A + pε + πε² (exact Minkowski area by mixed area; certified perimeter and π)", json!(["minkowski-area", "P", "K_in"]), "<=", formula.clone())
                .compare("A + pε + πε² ≤ V(P ⊕ K_out): the Steiner value lies in the exact bracket of V(P ⊕ B(ε))", formula, "<=", json!(["minkowski-area", "P", "K_out"]));
            out.push(d);
        }
    }
    out
}

fn centroid_expr(name: &str) -> Value {
    json!([["cx", name], ["cy", name]])
}

fn lemma4_chords(id: &'static str, attain: bool) -> Vec<FactsDoc> {
    let mut polys = convex_set(4);
    if attain {
        let t = Rational::pow2(-8);
        let v = vec![
            QPoint::new(Rational::ZERO, Rational::ZERO),
            QPoint::new(&Rational::from_int(6) - &t, Rational::ZERO),
            QPoint::new(Rational::from_int(6), t.clone()),
            QPoint::new(Rational::from_int(1), Rational::from_int(5)),
        ];
        if let Ok(c) = ConvexPolygon::new(&v, "near-triangle") {
            polys.push(("near-triangle (cut 2^-8)".into(), c));
        }
    }
    let mut out = Vec::new();
    for (name, p) in polys {
        let r = max_chord_ratio(&p);
        let mut d = FactsDoc::new(id, name.clone());
        d.poly("P", &p.region());
        d.compare(
            &format!("the chord through vertex {} (the maximum, locus::hammer) divides at the centroid in ratio {}", r.vertex, r.ratio.to_exact_string()),
            json!(["chord", "P", r.vertex]),
            "=",
            json!(["maxchord", "P"]),
        )
        .expect(&r.ratio);
        if attain {
            let op = if p.len() == 3 { "=" } else { "<" };
            d.compare(
                &format!("{} vertices: the maximal vertex-chord ratio is {} 2/3 (the maximum over all chords is on a vertex chord, proof in locus::hammer)", p.len(), if op == "=" { "exactly" } else { "strictly below" }),
                json!(["maxchord", "P"]),
                op,
                json!("2/3"),
            );
        } else {
            d.compare(
                "Hammer: the maximal chord ratio (attained on a vertex chord, proof in locus::hammer) is ≤ 2/3",
                json!(["maxchord", "P"]),
                "<=",
                json!("2/3"),
            );
        }
        out.push(d);
    }
    out
}

fn lemma4_distance() -> Vec<FactsDoc> {
    let mut out = Vec::new();
    let mut polys = convex_set(4);
    for l in [10i64, 1000] {
        let v = [(0, 0), (l, -1), (l, 1)].map(|(x, y)| QPoint::from_ints(x, y));
        if let Ok(c) = ConvexPolygon::new(&v, "thin") {
            polys.push((format!("thin isosceles triangle (0,0),({l},∓1)"), c));
        }
    }
    for (name, p) in polys {
        let h = hammer_distance(&p);
        let mut d = FactsDoc::new("locus.lemma4.distance-2d", name);
        d.poly("P", &p.region());
        d.compare(
            "max over P of |q − c|² (at a vertex, |· − c|² convex) ≤ (4/9)·δ², δ² the squared diameter",
            json!(["maxdist2", "P", centroid_expr("P")]),
            "<=",
            json!(["*", "4/9", ["diam2", "P"]]),
        )
        .expect(&h.max_dist2);
        out.push(d);
    }
    out
}

/// Sampled balls of Definition 1 with `β = area_ratio`: `V(P ∩ K) ≥ β·r²·π`
/// with `K` a rational 32-gon inside `B(c, r)`, written without π.
pub(crate) fn ball_facts(
    d: &mut FactsDoc,
    poly: &str,
    centres: &[QPoint],
    radii: &[Rational],
    lhs_scale: Value,
    rhs_scale: Value,
    tag: &str,
) {
    for (ci, c) in centres.iter().enumerate() {
        for (ri, r) in radii.iter().enumerate() {
            let k = format!("{tag}{ci}_{ri}");
            d.poly(&k, &QRegion::simple(inscribed_disk(c, r, 8)));
            let cs = [num(&c.x), num(&c.y)];
            d.compare(
                &format!(
                    "{k} (32-gon) ⊆ B(({}, {}), {})",
                    c.x.to_exact_string(),
                    c.y.to_exact_string(),
                    r.to_exact_string()
                ),
                json!(["maxdist2", k, cs]),
                "<=",
                num(&r.square()),
            )
            .compare(
                "V(P ∩ B) ≥ V(P ∩ K) ≥ β·V(B) (π cancels)",
                json!(["*", lhs_scale, ["area", {"cap": poly, "by": k}]]),
                ">=",
                json!(["*", rhs_scale, num(&r.square())]),
            );
        }
    }
}

fn def1() -> Vec<FactsDoc> {
    let mut out = Vec::new();
    for (name, p) in convex_set(2) {
        let mut d = FactsDoc::new("locus.thm5.def1-fatness-2d", name);
        d.poly("P", &p.region());
        d.compare(
            "fatness ≤ V(P)/(πδ²) ≤ 1/4: the ball at a diameter endpoint with radius δ is in U(P) and contains P, so 4·V(P) ≤ π·δ²",
            json!(["*", "4", ["area", "P"]]),
            "<=",
            json!(["*", ["pi"], ["diam2", "P"]]),
        );
        let r0 = crate::exact::enclosure::sqrt(&p.diameter2(), 8)
            .map(|e| e.lo.floor_dyadic(4))
            .unwrap_or(Rational::ONE);
        let radii = [&r0 * &q(1, 4), &r0 * &q(1, 2)];
        let mut centres: Vec<QPoint> = p.vertices().iter().take(2).cloned().collect();
        centres.push(p.centroid().clone());
        // β = A/(πδ²): V(P ∩ K)·δ² ≥ A·r².
        ball_facts(
            &mut d,
            "P",
            &centres,
            &radii,
            json!(["diam2", "P"]),
            json!(["area", "P"]),
            "K",
        );
        out.push(d);
    }
    out
}

fn thm5_base(name: &str, inner: &ConvexPolygon, outer: &QRegion, id: &'static str) -> FactsDoc {
    let mut d = FactsDoc::new(id, name);
    d.poly("P_I", &inner.region())
        .poly("P_E", outer)
        .param("eps2", json!(["offset2", "P_E", "P_I"]))
        .param("delta2", json!(["diam2", "P_I"]))
        .param("eps", json!(["sqrt", "eps2"]))
        .param("delta", json!(["sqrt", "delta2"]))
        .param("A", json!(["area", "P_I"]))
        .param("cx", json!(["cx", "P_I"]))
        .param("cy", json!(["cy", "P_I"]))
        .param("beta", json!(["/", "A", ["*", ["pi"], "delta2"]]))
        .param("t", json!(["/", "eps", "delta"]));
    d.contains("P_I", "P_E");
    d
}

fn thm5_steps() -> Vec<FactsDoc> {
    let Ok(res) = thm5_results() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for ((name, inner, outer), (_, c)) in thm5_instances().into_iter().zip(res) {
        let mut d = thm5_base(&name, &inner, &outer, "locus.thm5.proof-steps-2d");
        d.compare(
            "ε² = max over P_E's vertices of d(·, P_I)² (exact; P_I convex)",
            json!("eps2"),
            "=",
            num(&c.eps2),
        )
        .compare(
            "δ² = squared diameter of P_I",
            json!("delta2"),
            "=",
            num(&c.delta2),
        )
        .compare(
            "Lemma 4: P_I ⊆ B(c, 2δ/3)",
            json!(["maxdist2", "P_I", ["cx", "cy"]]),
            "<=",
            json!(["*", "4/9", "delta2"]),
        )
        .compare(
            "P_E ⊆ B(c, 2δ/3 + ε)",
            json!(["sqrt", ["maxdist2", "P_E", ["cx", "cy"]]]),
            "<=",
            json!(["+", ["*", "2/3", "delta"], "eps"]),
        )
        .compare(
            "p ≤ 4πδ/3",
            json!(["perimeter", "P_I"]),
            "<=",
            json!(["*", "4/3", ["pi"], "delta"]),
        );
        let small = json!(["+", "8/9", ["*", "2", "t"], ["sq", "t"]]);
        if c.large_eps {
            d.compare(
                "case ε ≥ δ/6",
                json!(["*", "36", "eps2"]),
                ">=",
                json!("delta2"),
            )
            .compare(
                "2δ/3 + ε ≤ 5ε",
                json!(["+", ["*", "2/3", "delta"], "eps"]),
                "<=",
                json!(["*", "5", "eps"]),
            )
            .compare("β ≤ 1/4", json!("beta"), "<=", json!("1/4"));
        } else {
            d.compare(
                "case ε ≤ δ/6",
                json!(["*", "36", "eps2"]),
                "<=",
                json!("delta2"),
            )
            .compare(
                "8/9 + 2t + t² ≤ 5/4 (t = ε/δ ≤ 1/6)",
                small.clone(),
                "<=",
                json!("5/4"),
            );
        }
        for (j, (f, m)) in c.locus.facets.iter().zip(&c.locus.m).enumerate() {
            if ![1, 6, 11].contains(&j) {
                continue;
            }
            let u = [f.dir.x(), f.dir.y()];
            let norm = json!(["sqrt", ["+", ["sq", num(u[0])], ["sq", num(u[1])]]]);
            let disp = json!([
                "-",
                num(&m.hi),
                ["+", ["*", num(u[0]), "cx"], ["*", num(u[1]), "cy"]]
            ]);
            let fx = |x: &Rational| {
                json!([
                    "-",
                    ["moment", pstar(u, num(x)), [num(u[0]), num(u[1])]],
                    ["*", num(x), ["area", pstar(u, num(x))]]
                ])
            };
            d.compare(
                &format!(
                    "direction {j}: F(lo) ≥ 0 (F(x) = ∫_{{P*[x]}} (⟨u,p⟩ − x), strictly decreasing)"
                ),
                fx(&m.lo),
                ">=",
                json!("0"),
            )
            .compare(
                &format!("direction {j}: F(hi) ≤ 0, so m ∈ [lo, hi] and X_c(P*[m]) = m ≤ hi"),
                fx(&m.hi),
                "<=",
                json!("0"),
            )
            .compare(
                &format!("direction {j}: X_c(P*[m]) − ⟨u, c⟩ ≤ |u|·(2δ/3 + ε)"),
                disp.clone(),
                "<=",
                json!(["*", norm, ["+", ["*", "2/3", "delta"], "eps"]]),
            )
            .compare(
                &format!("direction {j}: V(Q⁺[m]) ≤ V(Q⁺[lo]) ≤ pε + πε²"),
                json!(["area", qplus(u, num(&m.lo))]),
                "<=",
                json!([
                    "+",
                    ["*", ["perimeter", "P_I"], "eps"],
                    ["*", ["pi"], "eps2"]
                ]),
            );
            if !c.large_eps {
                d.compare(
                    &format!("direction {j}: X_c(P*[m]) − ⟨u, c⟩ ≤ |u|·β⁻¹ε(8/9 + 2t + t²)"),
                    disp.clone(),
                    "<=",
                    json!(["*", norm, ["/", "eps", "beta"], small]),
                );
            }
            d.compare(
                &format!(
                    "direction {j}: X_c(P*[m]) − ⟨u, c⟩ ≤ |u|·(5/4)β⁻¹ε (COM ⊆ B(c, (5/4)β⁻¹ε))"
                ),
                disp,
                "<=",
                json!(["*", norm, "5/4", ["/", "eps", "beta"]]),
            );
        }
        out.push(d);
    }
    out
}

fn thm5_tightness() -> Vec<FactsDoc> {
    let Ok(res) = thm5_results() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for ((name, inner, outer), (_, c)) in thm5_instances().into_iter().zip(res) {
        let fs = &c.locus.facets;
        let mut best = (0, 0, Rational::ZERO);
        for a in 0..fs.len() {
            for b in a + 1..fs.len() {
                let d2 = (&fs[a].witness_centroid - &fs[b].witness_centroid).norm2();
                if d2 > best.2 {
                    best = (a, b, d2);
                }
            }
        }
        let (a, b, _) = best;
        let mut d = thm5_base(&name, &inner, &outer, "locus.thm5.tightness-2d");
        let cen = |k: usize, axis: &str| {
            let f = &fs[k];
            json!([axis, pstar([f.dir.x(), f.dir.y()], num(&f.witness_x))])
        };
        let dist = json!([
            "sqrt",
            [
                "+",
                ["sq", ["-", cen(a, "cx"), cen(b, "cx")]],
                ["sq", ["-", cen(a, "cy"), cen(b, "cy")]]
            ]
        ]);
        let ratio = json!(["/", dist, ["*", "5/2", ["/", "eps", "beta"]]]);
        let lower = c.tightness_lower.lo.floor_dyadic(20);
        d.compare(
            &format!("diam COM / ((5/2)β⁻¹ε) ≥ |c(P*[x_{a}]) − c(P*[x_{b}])| / ((5/2)β⁻¹ε) (two witness centroids, true points of COM as P_I ⊆ P_E)"),
            ratio.clone(),
            ">=",
            num(&lower),
        )
        .compare("and this lower end is below 1 (Theorem 5)", ratio, "<", json!("1"));
        out.push(d);
    }
    out
}
