//! Every f64 that a pushproof file carries is read back bit-exactly.
//!
//! A JSON number in a part, plan or certificate is taken as its *exact binary
//! value* (DESIGN.md), so a reader that parses `1.2345678901234567` one ulp
//! off changes the part or plan that is certified. serde_json's default float
//! parser is not correctly rounded for every 17-digit decimal; the crate
//! enables its `float_roundtrip` feature (Cargo.toml), and these tests pin
//! that writing (serde_json's shortest round-trip output, as the CLI writes
//! files) and reading give back the same bits — over random bit patterns,
//! subnormals and the extremes — for every f64 field of every file kind:
//! the plan file's `angles`, `final_orientations` and `margins` (angles are
//! read by `certify` as exact values), part coordinates (read by `check`
//! and `certify` through `io::number`), and the human-facing `approx` fields
//! of both certificate kinds (never read by the checker, but a file
//! rewritten by a tool must not drift either).

use proptest::prelude::*;
use pushproof::exact::Rational;
use pushproof::io::certificate_file::{ExactValue, OrientationEnclosure};
use pushproof::io::number::read_number;
use pushproof::io::plan_file::{PlanFile, parse_plan};
use pushproof::io::toleranced_certificate_file::{Bracket, FinalInterval};
use serde_json::{Value, json};

/// Any finite f64: random bit patterns (all exponents, both signs), the
/// subnormals, the neighbourhoods of the extremes, and "typical" angles.
fn any_finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<u64>().prop_map(f64::from_bits),
        (0u64..(1u64 << 52), any::<bool>()).prop_map(|(m, s)| {
            let x = f64::from_bits(m);
            if s { -x } else { x }
        }),
        (0u64..1_000_000, any::<bool>()).prop_map(|(k, s)| {
            let x = f64::from_bits(f64::MAX.to_bits() - k);
            if s { -x } else { x }
        }),
        (0u64..1_000_000).prop_map(|k| f64::from_bits(f64::MIN_POSITIVE.to_bits() + k)),
        (0.0f64..std::f64::consts::TAU),
    ]
    .prop_filter("finite", |x| x.is_finite())
}

fn same_bits(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

fn plan_file(x: f64, y: f64) -> PlanFile {
    PlanFile {
        part: json!({"outline": [[0, 0], [10, 0], [3, 4]]}),
        action: "push".into(),
        angles: vec![x, y],
        final_orientations: vec![y, x],
        planner: None,
        symmetry: None,
        margins: Some(vec![x]),
    }
}

fn assert_plan_round_trips(x: f64, y: f64) {
    let pf = plan_file(x, y);
    for text in [
        serde_json::to_string_pretty(&pf).unwrap(),
        serde_json::to_string(&pf).unwrap(),
    ] {
        let back = parse_plan(&text, "roundtrip").unwrap();
        for (a, b) in pf.angles.iter().zip(&back.angles) {
            assert!(
                same_bits(*a, *b),
                "angle {a:e} read back as {b:e} from {text}"
            );
        }
        for (a, b) in pf.final_orientations.iter().zip(&back.final_orientations) {
            assert!(
                same_bits(*a, *b),
                "final orientation {a:e} read back as {b:e}"
            );
        }
        let m = back.margins.unwrap()[0];
        assert!(same_bits(x, m), "margin {x:e} read back as {m:e}");
    }
}

/// A part coordinate written as a JSON number is read as the exact binary
/// value of the f64 that was written (or refused for its size, both ways
/// alike).
fn assert_coordinate_round_trips(x: f64) {
    let text = serde_json::to_string(&json!({"outline": [[x, 0], [10, 0], [3, 4]]})).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    let read = read_number(&v["outline"][0][0], "outline[0][0]");
    let direct = read_number(&json!(x), "outline[0][0]");
    match (read, direct) {
        (Ok(r), Ok(d)) => {
            assert_eq!(r, d, "{x:e}: {text}");
            assert_eq!(Some(r), Rational::from_f64(x), "{x:e}");
        }
        (Err(_), Err(_)) => {}
        (r, d) => panic!("{x:e}: read {r:?}, direct {d:?}"),
    }
}

fn assert_certificate_fields_round_trip(x: f64) {
    let ev = ExactValue {
        exact: "1/3".into(),
        approx: x,
    };
    let back: ExactValue = serde_json::from_str(&serde_json::to_string(&ev).unwrap()).unwrap();
    assert!(same_bits(ev.approx, back.approx), "{x:e}");
    let oe = OrientationEnclosure {
        lo: "0".into(),
        hi: "1".into(),
        approx: x,
    };
    let back: OrientationEnclosure =
        serde_json::from_str(&serde_json::to_string(&oe).unwrap()).unwrap();
    assert!(same_bits(oe.approx, back.approx), "{x:e}");
    let br = Bracket {
        cw: "1,0".into(),
        ccw: "0,1".into(),
        approx: x,
    };
    let back: Bracket = serde_json::from_str(&serde_json::to_string(&br).unwrap()).unwrap();
    assert!(same_bits(br.approx, back.approx), "{x:e}");
    let fi = FinalInterval {
        full: false,
        lo: Some("0".into()),
        hi: Some("1".into()),
        approx: Some([x, -x]),
    };
    let back: FinalInterval = serde_json::from_str(&serde_json::to_string(&fi).unwrap()).unwrap();
    let (a, b) = (fi.approx.unwrap(), back.approx.unwrap());
    assert!(same_bits(a[0], b[0]) && same_bits(a[1], b[1]), "{x:e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4000, .. ProptestConfig::default() })]

    #[test]
    fn plan_file_angles_round_trip_bit_exactly(x in any_finite(), y in any_finite()) {
        assert_plan_round_trips(x, y);
    }

    #[test]
    fn part_coordinates_round_trip_bit_exactly(x in any_finite()) {
        assert_coordinate_round_trips(x);
    }

    #[test]
    fn certificate_approx_fields_round_trip_bit_exactly(x in any_finite()) {
        assert_certificate_fields_round_trip(x);
    }
}

/// Hand-picked hard cases: the extremes, the subnormal boundary, halfway
/// cases between neighbours and 17-significant-digit values.
#[test]
fn hard_floats_round_trip_bit_exactly() {
    let cases = [
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
        f64::from_bits((1u64 << 52) - 1),
        f64::MAX,
        -f64::MAX,
        f64::EPSILON,
        std::f64::consts::PI,
        std::f64::consts::TAU,
        std::f64::consts::TAU - f64::EPSILON * 4.0,
        0.1 + 0.2,
        2.225_073_858_507_201e-308,
        1.797_693_134_862_315_7e308,
        9_007_199_254_740_993.0,
        5e-324,
        1.234_567_890_123_456_7,
        f64::from_bits(2),
        8.988_465_674_311_579e307,
    ];
    for &x in &cases {
        assert_plan_round_trips(x, -x);
        assert_coordinate_round_trips(x);
        assert_certificate_fields_round_trip(x);
    }
}

/// Literal text, not only serde_json's own output: a 17-digit decimal and a
/// long decimal are read as the correctly rounded f64 (what Rust's `parse`,
/// which is correctly rounded, gives).
#[test]
fn long_decimals_are_read_correctly_rounded() {
    let texts = [
        "2.2250738585072011e-308",
        "2.2250738585072012e-308",
        "0.30000000000000004",
        "1.7976931348623157e308",
        "4.9406564584124654e-324",
        "2.4703282292062327e-324",
        "2.4703282292062328e-324",
        "1.00000000000000011102230246251565404236316680908203125",
        "9007199254740993",
        "0.1000000000000000055511151231257827021181583404541015625",
        "6.283185307179586476925286766559",
        "3.14159265358979323846264338327950288419716939937510582097494459",
    ];
    for t in texts {
        let v: Value = serde_json::from_str(t).unwrap();
        let got = v.as_f64().unwrap();
        let want: f64 = t.parse().unwrap();
        assert!(
            same_bits(got, want),
            "{t}: serde_json {got:e}, correctly rounded {want:e}"
        );
    }
}
