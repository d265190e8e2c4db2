//! Each class of bad input in DESIGN.md ("Errors and bad input") gives a
//! typed library error whose message names the file, the vertex or field and
//! the problem. (Non-convex where convexity is required and `P_I ⊄ P_E`
//! belong to the toleranced-part loaders and are tested there.)

use pushproof::geom::{MAX_COORD_BITS, MAX_VERTICES, RegionIssue, Ring};
use pushproof::io::dxf_import::{DxfImportError, DxfOptions, bracket_drawing};
use pushproof::io::{PartFileError, load_part, parse_part_dxf, parse_part_json};

fn err(json: &str) -> (PartFileError, String) {
    match parse_part_json(json, "part.json") {
        Ok(p) => panic!("accepted bad input {json}: {p:?}"),
        Err(e) => {
            let m = e.to_string();
            assert!(
                m.starts_with("part.json"),
                "message does not name the file: {m}"
            );
            (e, m)
        }
    }
}

fn issues(e: &PartFileError) -> &[RegionIssue] {
    match e {
        PartFileError::Region { issues, .. } => issues,
        other => panic!("expected a region error, got {other}"),
    }
}

#[test]
fn non_simple_outline() {
    let (e, m) = err(r#"{"outline": [[0,0],[10,10],[10,0],[0,10]]}"#);
    assert!(issues(&e).iter().any(|i| matches!(
        i,
        RegionIssue::SelfIntersection {
            ring: Ring::Outline,
            ..
        }
    )));
    assert!(
        m.contains("outline is not simple") && m.contains("edge 0->1 crosses edge 2->3"),
        "{m}"
    );
}

#[test]
fn fewer_than_three_distinct_vertices() {
    let (e, m) = err(r#"{"outline": [[0,0],[1,1],[0,0],[1,1]]}"#);
    assert!(matches!(
        issues(&e)[0],
        RegionIssue::TooFewVertices { distinct: 2, .. }
    ));
    assert!(
        m.contains("outline has only 2 distinct vertices") && m.contains("at least 3"),
        "{m}"
    );
}

#[test]
fn zero_area() {
    let (_, m) = err(r#"{"outline": [[0,0],[1,1],[2,2],[3,3]]}"#);
    assert!(m.contains("collinear") && m.contains("zero area"), "{m}");
    let (_, m) = err(r#"{"outline": [[0,0],[2,2],[2,0],[0,2]]}"#);
    assert!(m.contains("signed area is exactly zero"), "{m}");
}

#[test]
fn nan_and_infinity() {
    for (bad, field) in [
        ("\"inf\"", "outline[1][0]"),
        ("\"NaN\"", "outline[1][0]"),
        ("\"-Infinity\"", "outline[1][0]"),
    ] {
        let (e, m) = err(&format!(r#"{{"outline": [[0,0],[{bad},0],[1,1]]}}"#));
        assert!(matches!(e, PartFileError::Field { .. }));
        assert!(m.contains(field) && m.contains("not finite"), "{m}");
    }
    let (_, m) = err(r#"{"outline": [[0,0],[1,0],[1,1]], "center_of_mass": ["nan", 0]}"#);
    assert!(
        m.contains("center_of_mass[0]") && m.contains("not finite"),
        "{m}"
    );
    // JSON itself cannot hold NaN or an overflowing number.
    let (e, _) = err(r#"{"outline": [[0,0],[1e400,0],[1,1]]}"#);
    assert!(matches!(e, PartFileError::Json { .. }));
}

#[test]
fn hole_outside_the_outline() {
    let (e, m) =
        err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[20,20],[22,20],[22,22]]]}"#);
    assert!(matches!(
        issues(&e)[0],
        RegionIssue::HoleOutsideOutline { hole: 0, .. }
    ));
    assert!(m.contains("hole 0") && m.contains("outside"), "{m}");
    // A hole crossing the outline or touching it.
    let (_, m) = err(
        r#"{"outline": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[8,4],[12,4],[12,6],[8,6]]]}"#,
    );
    assert!(
        m.contains("hole 0 crosses the outline") && m.contains("strictly inside"),
        "{m}"
    );
    let (_, m) =
        err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[0,4],[2,4],[2,6]]]}"#);
    assert!(m.contains("hole 0") && m.contains("the outline"), "{m}");
}

#[test]
fn holes_overlapping() {
    let (e, m) = err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]],
            "holes": [[[1,1],[4,1],[4,4],[1,4]], [[3,3],[6,3],[6,6],[3,6]]]}"#);
    assert!(matches!(
        issues(&e)[0],
        RegionIssue::HolesIntersect {
            hole_a: 0,
            hole_b: 1,
            ..
        }
    ));
    assert!(m.contains("holes 0 and 1 overlap"), "{m}");
    let (_, m) = err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]],
            "holes": [[[1,1],[8,1],[8,8],[1,8]], [[2,2],[3,2],[3,3]]]}"#);
    assert!(m.contains("hole 1 lies inside hole 0"), "{m}");
}

#[test]
fn every_issue_is_listed_one_per_line() {
    let (e, m) = err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]],
            "holes": [[[20,20],[22,20],[22,22]], [[1,1],[2,2]], [[3,3],[6,3],[3,6],[6,6]]]}"#);
    let n = issues(&e).len();
    assert!(n >= 3, "{m}");
    assert_eq!(m.lines().count(), n + 1, "{m}");
    assert!(
        m.contains("hole 0") && m.contains("hole 1") && m.contains("hole 2"),
        "{m}"
    );
}

#[test]
fn numbers_over_the_limits() {
    // A coordinate over MAX_COORD_BITS: 2^300 written out.
    let big = num_pow2(300);
    let (e, m) = err(&format!(r#"{{"outline": [[0,0],["{big}",0],[1,1]]}}"#));
    assert!(matches!(
        issues(&e)[0],
        RegionIssue::CoordinateTooLarge { vertex: 1, .. }
    ));
    assert!(
        m.contains("outline vertex 1") && m.contains(&format!("limit of {MAX_COORD_BITS}")),
        "{m}"
    );
    // Exponents and text length are bounded before parsing.
    let (_, m) = err(r#"{"outline": [[0,0],["1e99999999",0],[1,1]]}"#);
    assert!(m.contains("outline[1][0]") && m.contains("too long"), "{m}");
    let (_, m) = err(r#"{"outline": [[0,0],["1e5000",0],[1,1]]}"#);
    assert!(m.contains("outline[1][0]"), "{m}");
    // Too many vertices.
    let pts: Vec<String> = (0..=MAX_VERTICES)
        .map(|i| format!("[{i},{}]", i * i))
        .collect();
    let (e, m) = err(&format!(r#"{{"outline": [{}]}}"#, pts.join(",")));
    assert!(matches!(issues(&e)[0], RegionIssue::TooManyVertices { .. }));
    assert!(m.contains(&format!("limit of {MAX_VERTICES}")), "{m}");
}

fn num_pow2(e: u32) -> String {
    // Decimal digits of 2^e by repeated doubling.
    let mut digits = vec![1u8];
    for _ in 0..e {
        let mut carry = 0;
        for d in digits.iter_mut() {
            let v = *d * 2 + carry;
            *d = v % 10;
            carry = v / 10;
        }
        if carry > 0 {
            digits.push(carry);
        }
    }
    digits.iter().rev().map(|d| char::from(b'0' + d)).collect()
}

#[test]
fn malformed_json() {
    let (e, m) = err("{\"outline\": [[0,0],\n[1,0],\n[1,1]");
    assert!(matches!(e, PartFileError::Json { line: 3, .. }), "{m}");
    assert!(m.contains("malformed JSON"), "{m}");
    let (_, m) = err(r#"{"outline": "square"}"#);
    assert!(
        m.contains("field outline") && m.contains("array of points"),
        "{m}"
    );
    let (_, m) = err(r#"{"outline": [[0,0],[1,0],[1]]}"#);
    assert!(m.contains("outline[2]") && m.contains("[x, y]"), "{m}");
    let (_, m) = err(r#"{"outline": [[0,0],[1,0],[1,"one"]]}"#);
    assert!(m.contains("outline[2][1]") && m.contains("'one'"), "{m}");
    let (_, m) = err(r#"{"holes": []}"#);
    assert!(m.contains("field outline") && m.contains("missing"), "{m}");
}

#[test]
fn malformed_dxf() {
    let opts = DxfOptions::default();
    let e = parse_part_dxf(b"this is not a drawing", "cad.dxf", &opts).unwrap_err();
    let m = e.to_string();
    match &e {
        PartFileError::Dxf { source, .. } => {
            assert!(matches!(**source, DxfImportError::Read(_)), "{m}")
        }
        other => panic!("expected a DXF error, got {other}"),
    }
    assert!(
        m.starts_with("cad.dxf") && m.contains("malformed DXF"),
        "{m}"
    );
    // A valid drawing truncated in the middle.
    let mut bytes = Vec::new();
    bracket_drawing().save(&mut bytes).unwrap();
    let cut = &bytes[..bytes.len() * 9 / 10];
    // Must not panic; either outcome is acceptable for a cut that may end at a boundary.
    let _ = parse_part_dxf(cut, "cut.dxf", &opts);
    // Nothing to import.
    let mut empty = Vec::new();
    dxf::Drawing::new().save(&mut empty).unwrap();
    let m = parse_part_dxf(&empty, "empty.dxf", &opts)
        .unwrap_err()
        .to_string();
    assert!(m.contains("empty.dxf") && m.contains("no closed"), "{m}");
}

#[test]
fn com_override_outside_hull() {
    let (e, m) = err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]], "center_of_mass": [11, 5]}"#);
    assert!(matches!(e, PartFileError::Part { .. }));
    assert!(
        m.contains("center_of_mass")
            && m.contains("outside the convex hull")
            && m.contains("strictly inside"),
        "{m}"
    );
    let (_, m) = err(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]], "center_of_mass": [10, 5]}"#);
    assert!(m.contains("on the boundary"), "{m}");
}

#[test]
fn unreadable_and_unknown_files() {
    let e = load_part(std::path::Path::new("/nonexistent/dir/part.json")).unwrap_err();
    assert!(matches!(e, PartFileError::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/dir/part.json"));
    let e = load_part(std::path::Path::new("part.step")).unwrap_err();
    assert!(
        e.to_string().contains(".json") && e.to_string().contains(".dxf"),
        "{e}"
    );
}
