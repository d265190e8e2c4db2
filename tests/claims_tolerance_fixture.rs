//! Pins the status of every `tol.fixture.` claim (paper §4 of *Shape
//! tolerance in feeding and fixturing*) and the acceptance properties:
//! random exact members at ε_lo never defeat the design, the ε_hi member
//! always does (both judged by the exact immobilisation test), the
//! certificates are accepted by the trusted checker and tampering is caught.

use proptest::prelude::*;
use serde_json::Value;

use pushproof::check::check_document;
use pushproof::claims::run_claim;
use pushproof::exact::Rational;
use pushproof::io::parse_part_json;
use pushproof::split_mix::SplitMix64;
use pushproof::tolerance::fixture_class::FixtureClass;
use pushproof::tolerance::fixture_convexity::fig15;
use pushproof::tolerance::fixture_design::tolerance_curve;
use pushproof::tolerance::fixture_model::FixtureDesign;
use pushproof::tolerance::fixture_radius::{CertifiedRadius, certified_radius, defeat_of};
use pushproof::tolerance::fixture_svg::{fig15_svg, tolerance_curve_svg};
use pushproof::tolerance::fixture_table2::table2_cases;

#[path = "../benches/support/fixture_ngon.rs"]
mod fixture_ngon;
use fixture_ngon::fixture_ngon;

fn status(id: &str) -> (String, String) {
    let (_, ev) = run_claim(id).expect("registered");
    (ev.status().to_string(), ev.detail().to_string())
}

#[test]
fn tol_fixture_model() {
    let (s, d) = status("tol.fixture.model");
    assert_eq!(s, "refuted", "{d}");
    assert!(d.contains("n_y > 0"), "{d}");
}

#[test]
fn tol_fixture_class() {
    let (s, d) = status("tol.fixture.class");
    assert_eq!(s, "confirmed-exact", "{d}");
}

#[test]
fn tol_fixture_eq5() {
    let (s, d) = status("tol.fixture.eq5");
    assert_eq!(s, "refuted", "{d}");
}

#[test]
fn tol_fixture_eq6() {
    assert_eq!(status("tol.fixture.eq6").0, "confirmed-exact");
}

#[test]
fn tol_fixture_eq7() {
    assert_eq!(status("tol.fixture.eq7").0, "confirmed-exact");
}

#[test]
fn tol_fixture_eq8() {
    assert_eq!(status("tol.fixture.eq8").0, "confirmed-exact");
}

#[test]
fn tol_fixture_max_eps() {
    let (s, d) = status("tol.fixture.max-eps");
    assert_eq!(s, "confirmed-certified", "{d}");
}

#[test]
fn tol_fixture_fig15_convexity() {
    let (s, d) = status("tol.fixture.fig15-convexity");
    assert_eq!(s, "refuted", "{d}");
    assert!(d.contains("12/35"), "{d}");
}

#[test]
fn tol_fixture_table2() {
    let (s, d) = status("tol.fixture.table2");
    assert_eq!(s, "confirmed-numerical", "{d}");
    assert!(
        d.contains("| fixture_pentagon |") && d.contains("| fixture_tilted_hexagon |"),
        "{d}"
    );
    assert!(d.contains("| 0.0 |"), "{d}");
}

#[test]
fn tol_fixture_fig19() {
    let (s, d) = status("tol.fixture.fig19");
    assert_eq!(s, "confirmed-certified", "{d}");
}

fn brackets() -> &'static [(pushproof::geom::Part, CertifiedRadius)] {
    static CELL: std::sync::OnceLock<Vec<(pushproof::geom::Part, CertifiedRadius)>> =
        std::sync::OnceLock::new();
    CELL.get_or_init(compute_brackets)
}

fn compute_brackets() -> Vec<(pushproof::geom::Part, CertifiedRadius)> {
    table2_cases()
        .into_iter()
        .map(|(l, t, d)| {
            let p = parse_part_json(t, l).unwrap();
            let c = certified_radius(&p, &d).unwrap();
            (p, c)
        })
        .collect()
}

#[test]
fn eps_hi_member_always_defeats_the_design() {
    for (_, cr) in brackets() {
        let (eh, member, _) = cr.eps_hi.clone().expect("ε_hi found");
        let class = FixtureClass::new(&cr.placed, eh.clone()).unwrap();
        assert!(class.member(&member).is_ok(), "ε_hi member is a member");
        assert!(defeat_of(&cr.placed, &member).is_some());
        assert!(eh > cr.eps_lo);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]
    #[test]
    fn members_at_eps_lo_never_defeat_the_design(seed in any::<u64>(), which in 0usize..4) {
        let (_, cr) = &brackets()[which];
        let class = FixtureClass::new(&cr.placed, cr.eps_lo.clone()).unwrap();
        let mut rng = SplitMix64::new(seed);
        for _ in 0..20 {
            // Corners of the zone are where designs fail: push every draw to
            // its box extremes half the time.
            if let Some(m) = class.sample(&Rational::ONE, &mut rng) {
                prop_assert!(class.member(&m).is_ok());
                prop_assert!(defeat_of(&cr.placed, &m).is_none(), "member {:?} defeats", m);
            }
        }
    }
}

#[test]
fn certificates_are_accepted_and_tampering_is_rejected() {
    for (_, cr) in brackets() {
        let c = &cr.certificate;
        assert!(check_document(c).unwrap().is_valid());
        // Enlarged ε: the cover no longer proves it (or restrictions fail).
        let mut t: Value = c.clone();
        let eps = Rational::parse(c["epsilon"].as_str().unwrap()).unwrap();
        t["epsilon"] = Value::String((eps * Rational::from_frac(3, 2).unwrap()).to_exact_string());
        assert!(!check_document(&t).unwrap().is_valid());
        // Dropped leaf.
        let mut t = c.clone();
        let tree = c["cover_x3_above_f1"].as_str().unwrap();
        t["cover_x3_above_f1"] = Value::String(tree[..tree.len() - 1].to_string());
        assert!(!check_document(&t).unwrap().is_valid());
        // Changed height.
        let mut t = c.clone();
        let h = Rational::parse(c["design"]["height"].as_str().unwrap()).unwrap();
        t["design"]["height"] = Value::String((h + Rational::from_int(3)).to_exact_string());
        assert!(!check_document(&t).unwrap().is_valid());
        // Changed clamp edge.
        let mut t = c.clone();
        let ce = c["design"]["clamp_edge"].as_u64().unwrap();
        t["design"]["clamp_edge"] = Value::from((ce + 1) % 5);
        assert!(!check_document(&t).unwrap().is_valid());
        // Removed field.
        let mut t = c.clone();
        t.as_object_mut().unwrap().remove("cover_x3_below_f2");
        assert!(check_document(&t).is_err());
    }
}

/// The committed figures equal the generated ones (`PUSHPROOF_BLESS=1` rewrites them).
#[test]
fn fixture_figures_are_in_sync() {
    let part = parse_part_json(table2_cases()[0].1, "a").unwrap();
    let curve = tolerance_curve(&part, 1, 3, 24);
    let d = FixtureDesign {
        bottom_edge: 1,
        clamp_edge: 3,
        height: Rational::parse("33.4").unwrap(),
    };
    let cr = certified_radius(&part, &d).unwrap();
    let figs = [
        (
            "docs/figures/tol_fixture_fig15.svg",
            fig15_svg(&fig15()).unwrap(),
        ),
        (
            "docs/figures/tol_fixture_fig19_curve.svg",
            tolerance_curve_svg(
                "fixture_pentagon: ε(H), bottom edge 1, clamp edge 3",
                &curve,
                &[(33.4, cr.eps_lo.to_f64())],
            )
            .unwrap(),
        ),
    ];
    for (path, svg) in figs {
        if std::env::var("PUSHPROOF_BLESS").is_ok() {
            std::fs::create_dir_all("docs/figures").unwrap();
            std::fs::write(path, &svg).unwrap();
        }
        let committed = std::fs::read_to_string(path).unwrap_or_default();
        assert_eq!(
            committed, svg,
            "{path} is stale: run with PUSHPROOF_BLESS=1"
        );
    }
}

/// `ε_lo` of the four Table 2 designs as certified by the earlier pure
/// interval branch and bound (committed `proofs/tol.fixture.*` before the
/// exact line bound): the faster proof must never certify less.
const EPS_LO_BASELINE: [&str; 4] = [
    "68968789/16777216",
    "38095897/16777216",
    "13749811/8388608",
    "51063053/16777216",
];

#[test]
fn certified_eps_lo_is_never_below_the_interval_branch_and_bound_baseline() {
    for ((_, cr), base) in brackets().iter().zip(EPS_LO_BASELINE) {
        let base = Rational::parse(base).unwrap();
        assert!(cr.eps_lo >= base, "{} < {}", cr.eps_lo, base);
        let (eh, _, _) = cr.eps_hi.as_ref().expect("ε_hi found");
        assert!(&cr.eps_lo < eh);
    }
}

/// For n = 5 … 64 the first design with a height range certifies with a
/// handful of leaves, the checker accepts it, random exact members at
/// `ε_lo` are immobilised and the `ε_hi` member is not (exact tests).
#[test]
fn ngon_series_certifies_with_few_leaves_and_brackets_the_radius() {
    use pushproof::tolerance::fixture_design::height_range;
    use pushproof::tolerance::fixture_frame::FixtureFrame;
    for n in [5usize, 8, 16, 32, 64] {
        let part = fixture_ngon(n);
        let nh = part.hull.len();
        let cr = (0..nh)
            .flat_map(|b| (0..nh).map(move |c| (b, c)))
            .find_map(|(b, c)| {
                let (lo, hi) = height_range(&part, b, c)?;
                let f = FixtureFrame::new(&part, b)?;
                let mid = ((&f.field.enclosure(&lo, 64).hi + &f.field.enclosure(&hi, 64).lo)
                    * Rational::from_frac(1, 2).unwrap())
                .floor_dyadic(16);
                let d = FixtureDesign {
                    bottom_edge: b,
                    clamp_edge: c,
                    height: mid,
                };
                certified_radius(&part, &d).ok()
            })
            .unwrap_or_else(|| panic!("n = {n}: no design certifies"));
        let leaves: usize = ["cover_x3_above_f1", "cover_x3_below_f2"]
            .iter()
            .map(|k| cr.certificate[*k].as_str().unwrap().matches('L').count())
            .sum();
        assert!(leaves <= 64, "n = {n}: {leaves} leaves");
        assert!(check_document(&cr.certificate).unwrap().is_valid());
        let class = FixtureClass::new(&cr.placed, cr.eps_lo.clone()).unwrap();
        let mut rng = SplitMix64::new(n as u64);
        for _ in 0..20 {
            if let Some(m) = class.sample(&Rational::ONE, &mut rng) {
                assert!(defeat_of(&cr.placed, &m).is_none(), "n = {n}: {m:?}");
            }
        }
        let (eh, member, _) = cr.eps_hi.clone().expect("ε_hi found");
        assert!(eh > cr.eps_lo);
        let hi_class = FixtureClass::new(&cr.placed, eh).unwrap();
        assert!(hi_class.member(&member).is_ok());
        assert!(defeat_of(&cr.placed, &member).is_some());
    }
}

/// The checker decides the class itself: the same certificate at `ε_hi`
/// (where an exact member defeats the design) is rejected, and a finer
/// cover of the same domain is accepted (it still tiles the domain).
#[test]
fn checker_rejects_the_certificate_at_eps_hi_and_accepts_a_finer_cover() {
    for (_, cr) in brackets() {
        let (eh, _, _) = cr.eps_hi.as_ref().expect("ε_hi found");
        let mut t = cr.certificate.clone();
        t["epsilon"] = Value::String(eh.to_exact_string());
        assert!(!check_document(&t).unwrap().is_valid(), "accepted at ε_hi");
        let mut t = cr.certificate.clone();
        for key in ["cover_x3_above_f1", "cover_x3_below_f2"] {
            let tree = t[key].as_str().unwrap().replacen('L', "0LL", 1);
            t[key] = Value::String(tree);
        }
        assert!(check_document(&t).unwrap().is_valid());
        // A split with a missing half is malformed, not a proof.
        let mut t = cr.certificate.clone();
        t["cover_x3_below_f2"] = Value::String("0L".into());
        assert!(!check_document(&t).unwrap().is_valid());
    }
}
