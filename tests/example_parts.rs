//! Every file in `examples/parts` loads and validates, and the facts stated
//! in `examples/parts/README.md` hold exactly.

use std::path::{Path, PathBuf};

use pushproof::exact::{Rational, Sign};
use pushproof::geom::{Part, QPoint, twice_signed_area};
use pushproof::io::{load_part, parse_part_json, part_to_json};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/parts")
}

fn load(name: &str) -> Part {
    let path = dir().join(name);
    load_part(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn q(s: &str) -> Rational {
    Rational::parse(s).unwrap()
}

fn pt(x: &str, y: &str) -> QPoint {
    QPoint::new(q(x), q(y))
}

#[test]
fn every_example_part_loads_and_validates() {
    let mut count = 0;
    for entry in std::fs::read_dir(dir()).unwrap() {
        let path = entry.unwrap().path();
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext != "json" && ext != "dxf" {
            continue;
        }
        let part = load_part(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        count += 1;
        assert_eq!(part.units.as_deref(), Some("mm"), "{}", path.display());
        assert_eq!(
            twice_signed_area(&part.region.outline).sign(),
            Sign::Positive
        );
        for h in &part.region.holes {
            assert_eq!(twice_signed_area(h).sign(), Sign::Negative);
        }
        assert!(part.hull.len() >= 3);
        assert!(part.area().sign() == Sign::Positive);
        // Writing and reading back gives the same part, exactly.
        let again = parse_part_json(&part_to_json(&part).to_string(), "round trip").unwrap();
        assert_eq!(again.region, part.region, "{}", path.display());
        assert_eq!(again.com, part.com);
        assert_eq!(again.com_overridden, part.com_overridden);
    }
    assert!(count >= 9, "only {count} example parts");
}

#[test]
fn rectangle_and_square() {
    let r = load("rectangle.json");
    assert_eq!(r.area(), Rational::from_int(1800));
    assert_eq!(r.com, QPoint::from_ints(30, 15));
    assert!(!r.com_overridden);
    assert_eq!(r.hull.len(), 4);
    let s = load("square.json");
    assert_eq!(s.area(), Rational::from_int(1600));
    assert_eq!(s.com, QPoint::from_ints(0, 0));
}

#[test]
fn right_triangle_centroid_is_exact() {
    // Centroid of (0,0), (40,0), (0,30) is the vertex average (40/3, 10).
    let t = load("right_triangle.json");
    assert_eq!(t.area(), Rational::from_int(600));
    assert_eq!(t.com, pt("40/3", "10"));
}

#[test]
fn trapezoid_centroid_is_exact() {
    // (0,0),(50,0),(38,20),(8,20): area (50 + 30)/2 · 20 = 800. Split into the
    // rectangle [8,38]×[0,20] (600, centroid (23,10)), the left triangle
    // (0,0),(8,0),(8,20) (80, centroid (16/3, 20/3)) and the right triangle
    // (38,0),(50,0),(38,20) (120, centroid (42, 20/3)):
    // x = (600·23 + 80·16/3 + 120·42)/800 = 289/12, y = (6000 + 1600/3 + 800)/800 = 55/6.
    let t = load("trapezoid.json");
    assert_eq!(t.area(), Rational::from_int(800));
    assert_eq!(t.com, pt("289/12", "55/6"));
}

#[test]
fn l_bracket_com_is_exact() {
    // L = [0,60]×[0,20] (area 1200, centroid (30,10)) ∪ [0,20]×[20,50]
    // (area 600, centroid (10,35)): area 1800, moments (42000, 33000).
    // Hole: 20-gon on the circle of radius 6.5 about (35/3, 10). By symmetry
    // its centroid is the center; its area is 4 × the first-quadrant fan:
    //   cross((6.5,0),(6,2.5)) + cross((6,2.5),(5.2,3.9)) + cross((5.2,3.9),(3.9,5.2))
    //   + cross((3.9,5.2),(2.5,6)) + cross((2.5,6),(0,6.5))
    //   = 16.25 + 10.4 + 11.83 + 10.4 + 16.25 = 65.13, halved: 32.565,
    // so the hole area is 130.26 = 6513/50, moments (130.26·35/3, 130.26·10) = (1519.7, 1302.6).
    // Region area 1800 − 130.26 = 1669.74 = 83487/50;
    // COM = ((42000 − 1519.7)/1669.74, (33000 − 1302.6)/1669.74)
    //     = (2024015/83487, 528290/27829) ≈ (24.2437, 18.9834).
    let l = load("l_bracket_hole.json");
    assert_eq!(l.region.holes.len(), 1);
    assert_eq!(l.region.holes[0].len(), 20);
    assert_eq!(l.area(), q("83487/50"));
    assert_eq!(l.com, pt("2024015/83487", "528290/27829"));
    // Holes do not matter for the hull: the L's hull has 5 vertices.
    assert_eq!(l.hull.len(), 5);
}

#[test]
fn near_symmetric_hexagon_keeps_only_the_x_mirror() {
    let h = load("near_symmetric_hexagon.json");
    assert_eq!(h.region.outline[0], pt("20.01", "0"));
    assert!(h.com.y.is_zero());
    assert_eq!(h.com.x.sign(), Sign::Positive);
    assert!(h.com.x < q("0.01"));
    assert_eq!(h.hull.len(), 6);
}

#[test]
fn thin_ngon_matches_the_paper_construction() {
    let t = load("thin_ngon.json");
    assert!(t.com_overridden);
    assert_eq!(t.com, QPoint::from_ints(0, 0));
    assert_eq!(t.hull.len(), 8);
    // v1…v7 are exactly on the circle of radius 10 about c.
    for v in &t.region.outline {
        if v.x.sign() == Sign::Negative {
            assert_eq!(v.norm2(), Rational::from_int(100));
        }
    }
    // The uniform-density centroid lies far to the right of c.
    assert!(t.centroid().x > Rational::from_int(50));
}

#[test]
fn com_override_is_used() {
    let p = load("com_override.json");
    assert!(p.com_overridden);
    assert_eq!(p.com, pt("30", "35/4"));
    assert_eq!(p.centroid(), QPoint::from_ints(25, 10));
}

#[test]
fn bracket_dxf_imports() {
    let b = load("bracket.dxf");
    assert_eq!(b.name.as_deref(), Some("bracket"));
    assert_eq!(b.region.holes.len(), 1);
    assert_eq!(b.region.holes[0].len(), 4);
    // 4 polyline vertices + 49 points inserted on the semicircle (50 chords at 0.01 mm).
    assert_eq!(b.region.outline.len(), 53);
    let a = b.area();
    assert!(
        a > Rational::from_int(2900) && a < Rational::from_int(2929),
        "{a}"
    );
    // The arc's far point (80, 20) is a vertex (the middle of 50 equal chords).
    assert!(
        b.region
            .outline
            .iter()
            .any(|p| (p.x.to_f64() - 80.0).abs() < 1e-9 && (p.y.to_f64() - 20.0).abs() < 1e-9)
    );
}
