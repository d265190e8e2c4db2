//! Pins the status of every feeding claim of *Shape tolerance in feeding and
//! fixturing* (§3), checks the `feeding-tolerance` certificates with the
//! trusted checker (with tamper tests), and property-tests the certified
//! radius: verified members of Δ(P, ε_lo) are always fed by the nominal
//! plan (exact judge), the ε_hi member never (perfect-part checker).

use pushproof::check::check_document;
use pushproof::claims::tolerance_feed::table1_certificate;
use pushproof::claims::{Evidence, run_claim};
use pushproof::tolerance::feeding_class::SplitMix;
use pushproof::tolerance::feeding_push::{Verdict, judge};
use pushproof::tolerance::feeding_table::{prepare, table1_part};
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
    let (_, ev) = run_claim("tol.feed.sec3-5.max-eps").expect("claim");
    eprintln!("{}: {}", ev.status(), ev.detail());
    assert!(
        matches!(ev.status(), "refuted" | "not-checkable"),
        "{}",
        ev.detail()
    );
    assert!(ev.detail().contains("ε_lo"));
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

#[test]
fn members_inside_eps_lo_are_fed_and_the_eps_hi_member_is_not() {
    for n in [3usize, 5, 7] {
        let part = table1_part(n).unwrap();
        let p = prepare(&part).unwrap();
        let mut rng = SplitMix(0xBEEF ^ n as u64);
        let mut seen = 0;
        for _ in 0..25 {
            if let Some((m, _)) = p.class.sample_member(&p.proof.eps_lo, &mut rng, 24, 100) {
                assert_eq!(
                    judge(&m, &p.plan),
                    Verdict::Oriented,
                    "{n}-gon member {m:?}"
                );
                seen += 1;
            }
        }
        assert!(seen > 10, "{n}-gon: only {seen} members drawn");
        let hi = p.hi.as_ref().expect("failing member");
        assert!(hi.eps_hi > p.proof.eps_lo);
        assert!(p.class.membership(&hi.eps_hi, &hi.vertices).unwrap().member);
        assert!(matches!(
            judge(&hi.vertices, &p.plan),
            Verdict::Fails { .. }
        ));
        assert_eq!(perfect_part_check_fails(&hi.drawn, &p.plan), Ok(true));
    }
}
