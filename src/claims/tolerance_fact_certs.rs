//! The `tolerance-claim-facts` certificates (and the perfect-part plan
//! certificates) of the claims of *Shape tolerance in feeding and
//! fixturing* §3–§4 whose content is an exact instance rather than a
//! certified radius. Each certificate carries the instance the claim is
//! decided on and the asserted exact quantities; `pushproof check`
//! recomputes them (`check::tolerance_claim_facts`).
//!
//! Which claim gets which facts:
//!
//! | claim | facts |
//! |---|---|
//! | `tol.feed.sec3-1.membership-test` | `membership-arcs` (the refuting candidate) |
//! | `tol.feed.sec3-2.stable-edge` | `stable-edges` on the nine Table 1 parts |
//! | `tol.feed.sec3-3.m-plus-1-plan` | perfect-part plan certificates of the m + 1 plans |
//! | `tol.feed.lemma1.case1-min`, `tol.feed.lemma2.case1-max` | none here: a `half-interval-bound` certificate (`tolerance_feed_lemma12`) |
//! | `tol.feed.lemma3.case2-bounds` | `lemma3-instance` (the refuting member points) |
//! | `tol.feed.fig10.construction`, `tol.feed.sec3-6.convexity-intuition` | `half-interval-path` |
//! | `tol.fixture.model` | `fixture-immobilisation` (the downward clamp edge) |
//! | `tol.fixture.eq5` … `eq8` | `fig17-equations` (four Fig. 17 configurations) |
//! | `tol.fixture.fig15-convexity` | `fixture-segment` |
//! | `tol.fixture.fig19` | `fixture-immobilisation` of the ε_hi member at (a), which does not load (`load_failure: clamp-misses`: its clamp-edge top vertex lies below H) (with `fixture-tolerance` certificates from `tolerance_fixture`) |

use serde_json::{Value, json};

use crate::certify::certify;
use crate::check::tolerance_claim_facts::{FACT_BITS, KIND};
use crate::exact::Rational;
use crate::exact::enclosure::angle_of_dir;
use crate::geom::Point;
use crate::geom::QPoint;
use crate::io::part_to_json;
use crate::mech::Action;
use crate::tolerance::feeding_fig10::{fig10_analysis, fig10_points, fig10_vertex};
use crate::tolerance::feeding_push::edge_normal;
use crate::tolerance::fixture_convexity::fig15;
use crate::tolerance::fixture_frame::{Surd, SurdField};
use crate::tolerance::fixture_model::{
    Leftmost, LoadFailure, immobilised, normal_meets_at, printed_condition, rational_points,
};

use super::artifacts::FamilyCertificate;
use super::registry::{Claim, ClaimContext, Evidence};
use super::tolerance_feed_checks as checks;

/// A `tolerance-claim-facts` certificate document.
pub(crate) fn facts_document(claim: &str, facts: Vec<Value>) -> Value {
    json!({"format": "pushproof-certificate", "version": 1, "kind": KIND, "claim": claim, "facts": facts})
}

/// One facts certificate as a bundle entry.
pub(crate) fn facts_cert(
    claim: &str,
    witness: &str,
    producer: &str,
    facts: Vec<Value>,
) -> FamilyCertificate {
    FamilyCertificate {
        witness: witness.into(),
        producer: producer.into(),
        certificate: facts_document(claim, facts),
    }
}

fn pt(p: &QPoint) -> Value {
    json!([p.x.to_exact_string(), p.y.to_exact_string()])
}

fn refuted_instance(ev: Evidence) -> Option<Value> {
    match ev {
        Evidence::Refuted { instance, .. } => Some(instance),
        _ => None,
    }
}

fn membership(ctx: &ClaimContext) -> Option<Value> {
    let i = refuted_instance(checks::check_membership(ctx))?;
    Some(json!({
        "fact": "membership-arcs",
        "nominal": i["nominal_com_frame"], "eps": i["eps"], "candidate": i["candidate"],
        "empty_arcs": i["empty_arcs"], "union_nonempty": i["union_nonempty"], "member": i["member"],
    }))
}

fn lemma3(ctx: &ClaimContext) -> Option<Value> {
    let i = refuted_instance(checks::check_lemma3(ctx))?;
    Some(json!({
        "fact": "lemma3-instance",
        "nominal": i["nominal_com_frame"], "eps": i["eps"], "j": i["j"], "k": i["edge"],
        "moved_j": i["v'_j"][0], "moved_k": i["v'_i"][0], "moved_k1": i["v'_i+1"][0],
        "half_interval_hi": i["half_interval_hi"], "printed_min_lower_bound": i["printed_min_lower_bound"],
    }))
}

fn fig10() -> Option<Value> {
    let (samples, ends, shrinks, grows) = fig10_analysis();
    if !(ends && shrinks && grows) || samples.len() != 9 {
        return None;
    }
    let [vi, v1, vpp, v2] = fig10_points();
    let rows: Vec<Value> = samples
        .iter()
        .map(|s| {
            let p = fig10_vertex(&s.t);
            let d = edge_normal(&[p.clone(), v2.clone()], 0).dir()?.div(&p.dir()?);
            let h = angle_of_dir(&d, FACT_BITS);
            Some(json!({"t": s.t.to_exact_string(), "half_lo": h.lo.to_exact_string(), "half_hi": h.hi.to_exact_string()}))
        })
        .collect::<Option<_>>()?;
    let rels: Vec<&str> = (0..8).map(|i| if i < 4 { "<" } else { ">" }).collect();
    Some(json!({
        "fact": "half-interval-path",
        "c": ["0", "0"], "v_i": pt(&vi), "v_i1": pt(&v1), "v_i1_pp": pt(&vpp), "v_i2": pt(&v2),
        "samples": rows, "relations": rels, "ends": "=", "interior_below_ends": true,
    }))
}

fn stable_edges() -> Vec<Value> {
    let Ok(rows) = checks::prepared() else {
        return Vec::new();
    };
    rows.iter()
        .map(|p| json!({"fact": "stable-edges", "part": part_to_json(&p.part), "stable": p.structure.stable_edges()}))
        .collect()
}

fn m_plus_1() -> Vec<FamilyCertificate> {
    let Ok(rows) = checks::prepared() else {
        return Vec::new();
    };
    rows.iter()
        .filter_map(|p| {
            let c = certify(
                &p.part,
                part_to_json(&p.part),
                Action::Push,
                &p.plan.angles(),
                None,
            )
            .ok()?;
            Some(FamilyCertificate {
                witness: format!(
                    "{} ({} actions, ρ = {})",
                    p.class.name,
                    p.plan.actions,
                    p.plan.rho.to_exact_string()
                ),
                producer: "certify (perfect-part plan, m + 1 basic actions)".into(),
                certificate: serde_json::to_value(&c.certificate).ok()?,
            })
        })
        .collect()
}

/// The facts certificates of a `tol.feed.` claim.
pub(crate) fn feed(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let id = claim.id;
    let one = |w: &str, f: Option<Value>| -> Vec<FamilyCertificate> {
        f.map(|f| {
            vec![facts_cert(
                id,
                w,
                "tolerance_fact_certs (exact instance)",
                vec![f],
            )]
        })
        .unwrap_or_default()
    };
    match id {
        "tol.feed.sec3-1.membership-test" => one("membership counterexample", membership(ctx)),
        "tol.feed.sec3-2.stable-edge" => {
            let f = stable_edges();
            if f.is_empty() {
                Vec::new()
            } else {
                vec![facts_cert(
                    id,
                    "nine Table 1 parts",
                    "tolerance_fact_certs (exact signs)",
                    f,
                )]
            }
        }
        "tol.feed.sec3-3.m-plus-1-plan" => m_plus_1(),
        "tol.feed.lemma3.case2-bounds" => one("Lemma 3 counterexample", lemma3(ctx)),
        "tol.feed.fig10.construction" | "tol.feed.sec3-6.convexity-intuition" => {
            one("Fig. 10 construction", fig10())
        }
        _ => Vec::new(),
    }
}

/// The `fixture-immobilisation` fact of a rational fixture-frame polygon
/// clamped at `h` (asserted quantities from `tolerance::fixture_model`).
pub(crate) fn immobilisation_fact(v: &[Point<Rational>], h: &Rational) -> Option<Value> {
    let f = SurdField::rationals();
    let sv = rational_points(v);
    let (ok, l) = immobilised(&f, &sv, &Surd::rational(h.clone())).ok()?;
    let Leftmost::Vertex(p) = l.contact else {
        return None;
    };
    let x3 = normal_meets_at(&f, &l, &sv[p].y)
        .map(|x| x.as_rational().map(|r| r.to_exact_string()))
        .unwrap_or(None);
    Some(json!({
        "fact": "fixture-immobilisation",
        "polygon": v.iter().map(|q| json!([q.x.to_exact_string(), q.y.to_exact_string()])).collect::<Vec<_>>(),
        "clamp_height": h.to_exact_string(), "clamp_edge": l.clamp_edge, "contact_vertex": p,
        "x3": x3, "printed_condition": printed_condition(&f, &sv, &l)?, "immobilised": ok,
    }))
}

/// The `fixture-immobilisation` fact of a rational fixture-frame polygon
/// that does **not** load at `h` (`load_failure`: the clamp misses the part
/// or touches a vertex, as `tolerance::fixture_model::load` decides); `None`
/// if it loads or is not a fixtured polygon.
pub(crate) fn load_failure_fact(v: &[Point<Rational>], h: &Rational) -> Option<Value> {
    let f = SurdField::rationals();
    let tag = match immobilised(&f, &rational_points(v), &Surd::rational(h.clone())) {
        Err(LoadFailure::ClampMisses) => "clamp-misses",
        Err(LoadFailure::ClampAtVertex(_)) => "clamp-at-vertex",
        _ => return None,
    };
    Some(json!({
        "fact": "fixture-immobilisation",
        "polygon": v.iter().map(|q| json!([q.x.to_exact_string(), q.y.to_exact_string()])).collect::<Vec<_>>(),
        "clamp_height": h.to_exact_string(), "load_failure": tag,
    }))
}

fn model_fact() -> Option<Value> {
    let v: Vec<Point<Rational>> = [(-4, 0), (4, 0), (8, 3), (2, 10), (-6, 5)]
        .iter()
        .map(|&(x, y)| Point::new(Rational::from_int(x), Rational::from_int(y)))
        .collect();
    immobilisation_fact(&v, &Rational::ONE)
}

fn fig15_fact() -> Option<Value> {
    let fig = fig15();
    let samples = fig.samples(8)?;
    Some(json!({
        "fact": "fixture-segment",
        "base": fig.base.iter().map(|q| json!([q.x.to_exact_string(), q.y.to_exact_string()])).collect::<Vec<_>>(),
        "moving_vertex": 3, "to": [fig.to.x.to_exact_string(), fig.to.y.to_exact_string()],
        "clamp_height": fig.height.to_exact_string(), "clamp_edge": 2, "x3_monotone": false,
        "samples": samples.iter().map(|s| json!({"lambda": s.lambda.to_exact_string(), "x3": s.x3.to_exact_string(), "immobilised": s.immobilised})).collect::<Vec<_>>(),
    }))
}

/// The facts certificates of the `tol.fixture.` claims that are decided on
/// exact instances (Fig. 19 is added by `tolerance_fixture`).
pub(crate) fn fixture(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    let id = claim.id;
    let facts = match id {
        "tol.fixture.model" => model_fact().into_iter().collect(),
        "tol.fixture.fig15-convexity" => fig15_fact().into_iter().collect(),
        "tol.fixture.eq5" | "tol.fixture.eq6" | "tol.fixture.eq7" | "tol.fixture.eq8" => {
            super::tolerance_fixture_equations::fig17_facts(ctx.seed)
        }
        _ => Vec::new(),
    };
    if facts.is_empty() {
        return Vec::new();
    }
    vec![facts_cert(
        id,
        "exact instance",
        "tolerance_fact_certs (exact instance)",
        facts,
    )]
}
