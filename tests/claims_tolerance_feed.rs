//! Pins the status of every feeding claim of *Shape tolerance in feeding and
//! fixturing* (§3), checks the `feeding-tolerance` certificates with the
//! trusted checker (with tamper tests), and property-tests the certified
//! radius: verified members of Δ(P, ε_lo) are always fed by the nominal
//! plan (exact judge), the ε_hi member never (perfect-part checker).

use std::sync::OnceLock;

use proptest::prelude::*;
use rayon::prelude::*;
use serde_json::json;

use pushproof::check::check_document;
use pushproof::claims::tolerance_feed::table1_certificate;
use pushproof::claims::{Evidence, run_claim};
use pushproof::exact::Rational;
use pushproof::geom::QPoint;
use pushproof::io::part_to_json;
use pushproof::tolerance::feeding_class::own_frame;
use pushproof::tolerance::feeding_push::{Verdict, judge};
use pushproof::tolerance::feeding_radius::certificate;
use pushproof::tolerance::feeding_table::{Prepared, TABLE1_EDGES, prepare, table1_part};
use pushproof::tolerance::feeding_witness::perfect_part_check_fails;

fn expect(id: &str, status: &str) -> Evidence {
    let (claim, ev) = match run_claim(id) {
        Ok(x) => x,
        Err(e) => panic!("{id}: {e}"),
    };
    eprintln!("{} [{}]: {}", claim.id, ev.status(), ev.detail());
    assert_eq!(ev.status(), status, "{id}: {}", ev.detail());
    ev
}

#[test]
fn tol_feed_sec3_1_membership_test() {
    let ev = expect("tol.feed.sec3-1.membership-test", "refuted");
    assert!(ev.detail().contains("∩_i Ω'_i"));
}

#[test]
fn tol_feed_sec3_2_stable_edge() {
    expect("tol.feed.sec3-2.stable-edge", "confirmed-exact");
}

#[test]
fn tol_feed_sec3_3_m_plus_1_plan() {
    expect("tol.feed.sec3-3.m-plus-1-plan", "confirmed-certified");
}

#[test]
fn tol_feed_sec3_4_common_push_angle() {
    expect("tol.feed.sec3-4.common-push-angle", "confirmed-certified");
}

#[test]
fn tol_feed_lemma1_case1_min() {
    expect("tol.feed.lemma1.case1-min", "refuted");
}

#[test]
fn tol_feed_lemma2_case1_max() {
    expect("tol.feed.lemma2.case1-max", "refuted");
}

#[test]
fn tol_feed_lemma3_case2_bounds() {
    expect("tol.feed.lemma3.case2-bounds", "refuted");
}

#[test]
fn tol_feed_sec3_5_max_eps() {
    // The printed topological step stops below the certified ε_lo (6-gon).
    let ev = expect("tol.feed.sec3-5.max-eps", "refuted");
    assert!(ev.detail().contains("does not compute the largest ε"));
    assert!(ev.detail().contains("ε_lo"));
    assert!(ev.instance().is_some());
}

#[test]
fn tol_feed_fig10_construction() {
    expect("tol.feed.fig10.construction", "confirmed-exact");
}

#[test]
fn tol_feed_sec3_6_convexity_intuition() {
    let ev = expect("tol.feed.sec3-6.convexity-intuition", "refuted");
    assert!(ev.instance().is_some());
}

#[test]
fn tol_feed_table1() {
    let ev = expect("tol.feed.table1", "confirmed-numerical");
    assert!(ev.detail().contains("| 17 |"));
}

#[test]
fn feeding_tolerance_certificate_is_valid_and_tampering_is_caught() {
    let cert = table1_certificate(3).expect("certificate of the 3-gon");
    let r = check_document(&cert).expect("checkable");
    assert!(r.is_valid(), "{:?}", r.violations);
    // Larger ε: some leaf no longer proves (or the tree no longer covers).
    let mut t = cert.clone();
    let eps = t["claim"]["eps"].as_str().unwrap().to_string();
    t["claim"]["eps"] = format!("({eps})*2").into();
    assert!(check_document(&t).is_err() || !check_document(&t).unwrap().is_valid());
    let mut t = cert.clone();
    let (n, d) = eps.split_once('/').unwrap();
    let n: i128 = n.parse().unwrap();
    t["claim"]["eps"] = format!("{}/{d}", n * 3).into();
    assert!(!check_document(&t).unwrap().is_valid());
    // Another ρ, another anchor, fewer actions.
    let mut t = cert.clone();
    t["claim"]["rho"] = "1/8".into();
    assert!(!check_document(&t).unwrap().is_valid());
    let mut t = cert.clone();
    t["claim"]["anchor_edge"] = ((t["claim"]["anchor_edge"].as_u64().unwrap() + 1) % 3).into();
    assert!(!check_document(&t).unwrap().is_valid());
    let mut t = cert.clone();
    t["claim"]["actions"] = 1.into();
    assert!(!check_document(&t).unwrap().is_valid());
    // Drop a condition, truncate a tree, change a leaf, add a token.
    let mut t = cert.clone();
    t["conditions"].as_array_mut().unwrap().pop();
    assert!(!check_document(&t).unwrap().is_valid());
    for edit in 0..3 {
        let mut t = cert.clone();
        let c = &mut t["conditions"][0]["tree"];
        let s = c.as_str().unwrap().to_string();
        *c = match edit {
            0 => s[..s.len() - 1].to_string(),
            1 => format!("{s}P"),
            _ => s.replacen('P', "X", 1),
        }
        .into();
        assert!(!check_document(&t).unwrap().is_valid(), "edit {edit}");
    }
    // Another part vertex.
    let mut t = cert;
    t["part"]["outline"][0][0] = "12345".into();
    assert!(check_document(&t).is_err() || !check_document(&t).unwrap().is_valid());
}

/// The nine Table 1 parts, prepared once (plan, certified radius with
/// topological changes, radius with every sign fixed, failing member).
fn prepared() -> &'static [Prepared] {
    static P: OnceLock<Vec<Prepared>> = OnceLock::new();
    P.get_or_init(|| {
        TABLE1_EDGES
            .par_iter()
            .map(|&n| prepare(&table1_part(n).unwrap()).unwrap())
            .collect()
    })
}

#[test]
fn topology_aware_radius_is_at_least_the_fixed_sign_radius_and_grows_where_signs_flip() {
    let mut grew = 0;
    for p in prepared() {
        eprintln!(
            "{}: ε_lo fixed signs {:.6} → with topology {:.6} (free {:?}), ε_hi {:?}",
            p.class.name,
            p.eps_lo_fixed.to_f64(),
            p.proof.eps_lo.to_f64(),
            p.proof.free_signs,
            p.hi.as_ref().map(|h| h.eps_hi.to_f64())
        );
        // The bisection grids agree up to one step of the search.
        assert!(p.proof.eps_lo.to_f64() >= 0.99 * p.eps_lo_fixed.to_f64());
        if !p.proof.free_signs.is_empty() {
            grew += 1;
            assert!(p.proof.eps_lo > p.eps_lo_fixed, "{}", p.class.name);
        }
        if let Some(h) = &p.hi {
            assert!(h.eps_hi > p.proof.eps_lo, "{}", p.class.name);
        }
    }
    assert!(grew > 0, "no part used a topological change");
}

#[test]
fn eps_hi_member_always_defeats_the_plan() {
    for p in prepared() {
        let Some(hi) = p.hi.as_ref() else {
            panic!("{}: no failing member", p.class.name)
        };
        assert!(hi.eps_hi > p.proof.eps_lo);
        assert!(p.class.membership(&hi.eps_hi, &hi.vertices).unwrap().member);
        assert!(matches!(
            judge(&hi.vertices, &p.plan),
            Verdict::Fails { .. }
        ));
        assert_eq!(
            perfect_part_check_fails(&hi.drawn, &p.plan),
            Ok(true),
            "{}",
            p.class.name
        );
    }
}

#[test]
fn topology_certificate_is_valid_and_tampering_is_caught() {
    let p = prepared()
        .iter()
        .find(|p| !p.proof.free_signs.is_empty())
        .expect("a part whose proof allows a topological change");
    let cert = certificate(part_to_json(&p.part), &p.plan, &p.proof);
    let r = check_document(&cert).expect("checkable");
    assert!(r.is_valid(), "{:?}", r.violations);
    let ids: Vec<String> = cert["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["id"].as_str().unwrap().to_string())
        .collect();
    let case = ids
        .iter()
        .position(|id| id.contains(" if "))
        .expect("a case condition");
    let invalid = |t: &serde_json::Value, what: &str| {
        let r = check_document(t).expect("checkable");
        assert!(!r.is_valid(), "{what}: accepted");
    };
    // Drop a case tree.
    let mut t = cert.clone();
    t["conditions"].as_array_mut().unwrap().remove(case);
    invalid(&t, "case tree dropped");
    // Change a requirement in a case id.
    let mut t = cert.clone();
    let id = ids[case].clone();
    let flipped = if id.ends_with('+') {
        format!("{}-", &id[..id.len() - 1])
    } else {
        format!("{}+", &id[..id.len() - 1])
    };
    t["conditions"][case]["id"] = flipped.into();
    invalid(&t, "requirement sign changed");
    // Turn an exclusion leaf into a proof or a prune.
    if let Some(e) = cert["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .position(|c| c["tree"].as_str().unwrap().contains('E'))
    {
        for leaf in ["P", "X"] {
            let mut t = cert.clone();
            let tree = t["conditions"][e]["tree"]
                .as_str()
                .unwrap()
                .replacen('E', leaf, 1);
            t["conditions"][e]["tree"] = tree.into();
            invalid(&t, &format!("E → {leaf}"));
        }
    }
    // Claim a free sign fixed with a one-leaf tree.
    let free = &p.proof.free_signs[0];
    let (tag, edge) = free.split_at(1);
    let mut t = cert.clone();
    t["conditions"]
        .as_array_mut()
        .unwrap()
        .push(json!({"id": format!("edge-{tag} e{edge}"), "tree": "P"}));
    invalid(&t, "free sign claimed fixed");
    // Leave the anchor's sign free.
    let mut t = cert.clone();
    let anchor = format!("edge-a e{}", p.plan.anchor);
    t["conditions"]
        .as_array_mut()
        .unwrap()
        .retain(|c| c["id"].as_str() != Some(anchor.as_str()));
    invalid(&t, "anchor sign left free");
    // Fewer actions than possibly stable edges.
    let mut t = cert;
    t["claim"]["actions"] = (p.structure.stable_edges().len() - 1).into();
    invalid(&t, "too few actions");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]
    /// Random exact members of Δ(P, ε_lo) — each vertex offset by up to
    /// ε_lo (dyadic), halved until the exact membership test accepts — are
    /// fed onto e_1 by the nominal plan: the exact judge and the perfect-part
    /// checker agree.
    #[test]
    fn members_of_delta_eps_lo_never_defeat_the_plan(
        which in 0usize..9,
        offsets in proptest::collection::vec((0.0f64..=1.0, 0.0f64..std::f64::consts::TAU), 17),
        to_boundary in any::<bool>(),
    ) {
        let p = &prepared()[which];
        let ef = p.proof.eps_lo.to_f64();
        let mut scale = 1.0;
        let member = loop {
            let cand: Vec<QPoint> = p
                .class
                .nominal
                .iter()
                .zip(&offsets)
                .map(|(v, &(r, th))| {
                    let r = if to_boundary { 1.0 } else { r.sqrt() } * scale * ef;
                    let q = |x: f64| Rational::from_dyadic((x * (1u64 << 30) as f64).round() as i64, -30);
                    QPoint::new(&v.x + &q(r * th.cos()), &v.y + &q(r * th.sin()))
                })
                .collect();
            if p.class.membership(&p.proof.eps_lo, &cand).unwrap().member {
                break cand;
            }
            scale /= 2.0;
            if scale < 1e-3 {
                break p.class.nominal.clone();
            }
        };
        let own = own_frame(&member).unwrap();
        prop_assert_eq!(judge(&own, &p.plan), Verdict::Oriented, "{} member {:?}", p.class.name, member);
        prop_assert_eq!(perfect_part_check_fails(&member, &p.plan), Ok(false));
    }
}
