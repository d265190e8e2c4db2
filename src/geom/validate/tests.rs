//! Unit tests of region validation.

use super::*;

fn pts(v: &[(i64, i64)]) -> Vec<QPoint> {
    v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
}

fn square(x0: i64, y0: i64, s: i64) -> Vec<QPoint> {
    pts(&[(x0, y0), (x0 + s, y0), (x0 + s, y0 + s), (x0, y0 + s)])
}

fn issues(r: &QRegion) -> Vec<RegionIssue> {
    validate_region(r).unwrap_err()
}

#[test]
fn valid_region_is_normalized() {
    let mut outline = square(0, 0, 10);
    outline.reverse();
    let r = QRegion {
        outline,
        holes: vec![square(2, 2, 2), square(6, 6, 2)],
    };
    let v = validate_region(&r).unwrap();
    assert_eq!(twice_signed_area(&v.outline).sign(), Sign::Positive);
    for h in &v.holes {
        assert_eq!(twice_signed_area(h).sign(), Sign::Negative);
    }
}

#[test]
fn repeated_vertices_are_removed_with_notes() {
    let r = QRegion::simple(pts(&[(0, 0), (0, 0), (4, 0), (4, 4), (0, 4), (0, 0)]));
    let v = validate_region_with_notes(&r).unwrap();
    assert_eq!(v.region.outline.len(), 4);
    assert_eq!(
        v.notes,
        vec![
            RegionNote::RepeatedVertexRemoved {
                ring: Ring::Outline,
                vertex: 1,
                same_as: 0
            },
            RegionNote::RepeatedVertexRemoved {
                ring: Ring::Outline,
                vertex: 5,
                same_as: 0
            },
        ]
    );
    assert!(
        v.notes[0]
            .to_string()
            .contains("outline vertex 1 repeats vertex 0")
    );
}

#[test]
fn too_few_and_collinear() {
    let r = QRegion {
        outline: pts(&[(0, 0), (1, 1), (0, 0), (1, 1)]),
        holes: vec![pts(&[(0, 0), (1, 1), (2, 2)]), vec![]],
    };
    let is = issues(&r);
    assert!(
        is.contains(&RegionIssue::TooFewVertices {
            ring: Ring::Outline,
            distinct: 2
        }),
        "{is:?}"
    );
    assert!(is.contains(&RegionIssue::Collinear {
        ring: Ring::Hole(0)
    }));
    assert!(is.contains(&RegionIssue::TooFewVertices {
        ring: Ring::Hole(1),
        distinct: 0
    }));
    assert!(is[0].to_string().contains("at least 3"));
}

#[test]
fn bowtie_reports_crossing_and_zero_area() {
    let r = QRegion::simple(pts(&[(0, 0), (2, 2), (2, 0), (0, 2)]));
    let is = issues(&r);
    assert!(is.contains(&RegionIssue::ZeroArea {
        ring: Ring::Outline
    }));
    let crossing = is
        .iter()
        .find(|i| matches!(i, RegionIssue::SelfIntersection { .. }))
        .unwrap();
    match crossing {
        RegionIssue::SelfIntersection {
            edge_a,
            edge_b,
            contact,
            at,
            ..
        } => {
            assert_eq!(*edge_a, EdgeRef { from: 0, to: 1 });
            assert_eq!(*edge_b, EdgeRef { from: 2, to: 3 });
            assert_eq!(*contact, Contact::Cross);
            assert_eq!((at.x, at.y), (1.0, 1.0));
        }
        _ => unreachable!(),
    }
    assert!(
        crossing.to_string().contains("edge 0->1 crosses edge 2->3"),
        "{crossing}"
    );
}

#[test]
fn vertex_touching_an_edge_and_repeated_vertex_elsewhere() {
    // Vertex 3 (2,0) lies on edge 0->1.
    let r = QRegion::simple(pts(&[(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)]));
    let is = issues(&r);
    assert!(
        is.iter().any(|i| matches!(
            i,
            RegionIssue::SelfIntersection {
                contact: Contact::Touch,
                ..
            }
        )),
        "{is:?}"
    );
    // Two squares sharing a corner, written as one ring (figure eight).
    let r = QRegion::simple(pts(&[
        (0, 0),
        (2, 0),
        (2, 2),
        (4, 2),
        (4, 4),
        (2, 4),
        (2, 2),
        (0, 2),
    ]));
    let is = issues(&r);
    assert!(
        is.iter().all(|i| matches!(
            i,
            RegionIssue::SelfIntersection {
                contact: Contact::Touch,
                ..
            }
        )),
        "{is:?}"
    );
    assert!(!is.is_empty());
}

#[test]
fn spike_and_collinear_overlap() {
    // Spike: (4,2) → (6,2) → (5,2) doubles back at vertex 3.
    let r = QRegion::simple(pts(&[
        (0, 0),
        (4, 0),
        (4, 2),
        (6, 2),
        (5, 2),
        (4, 3),
        (0, 4),
    ]));
    let is = issues(&r);
    assert!(
        is.iter()
            .any(|i| matches!(i, RegionIssue::Spike { vertex: 3, .. })),
        "{is:?}"
    );
    // Collinear vertices that go straight on are fine.
    let ok = QRegion::simple(pts(&[(0, 0), (2, 0), (4, 0), (4, 4), (0, 4)]));
    assert!(validate_region(&ok).is_ok());
}

#[test]
fn holes_outside_touching_overlapping_nested() {
    let outline = square(0, 0, 10);
    let outside = QRegion {
        outline: outline.clone(),
        holes: vec![square(20, 20, 2)],
    };
    let is = issues(&outside);
    assert!(
        matches!(
            is[0],
            RegionIssue::HoleOutsideOutline {
                hole: 0,
                vertex: 0,
                ..
            }
        ),
        "{is:?}"
    );
    assert!(is[0].to_string().contains("hole 0") && is[0].to_string().contains("outside"));

    let crossing = QRegion {
        outline: outline.clone(),
        holes: vec![square(8, 4, 4)],
    };
    let is = issues(&crossing);
    assert!(
        matches!(
            is[0],
            RegionIssue::HoleTouchesOutline {
                hole: 0,
                contact: Contact::Cross,
                pairs: 2,
                ..
            }
        ),
        "{is:?}"
    );

    let touching = QRegion {
        outline: outline.clone(),
        holes: vec![square(0, 4, 2)],
    };
    let is = issues(&touching);
    assert!(
        matches!(is[0], RegionIssue::HoleTouchesOutline { hole: 0, .. }),
        "{is:?}"
    );

    let overlapping = QRegion {
        outline: outline.clone(),
        holes: vec![square(1, 1, 3), square(3, 3, 3)],
    };
    let is = issues(&overlapping);
    assert!(
        matches!(
            is[0],
            RegionIssue::HolesIntersect {
                hole_a: 0,
                hole_b: 1,
                ..
            }
        ),
        "{is:?}"
    );
    assert!(is[0].to_string().contains("overlap"));

    let nested = QRegion {
        outline: outline.clone(),
        holes: vec![square(1, 1, 6), square(2, 2, 2)],
    };
    let is = issues(&nested);
    assert_eq!(is, vec![RegionIssue::HoleInsideHole { inner: 1, outer: 0 }]);

    // Outline inside the hole: the hole's vertex is outside the outline.
    let swallowed = QRegion {
        outline: square(2, 2, 2),
        holes: vec![square(0, 0, 10)],
    };
    assert!(matches!(
        issues(&swallowed)[0],
        RegionIssue::HoleOutsideOutline { hole: 0, .. }
    ));
}

#[test]
fn every_issue_is_listed() {
    // Self-intersecting outline, a too-small hole and a hole outside.
    let r = QRegion {
        outline: pts(&[(0, 0), (10, 10), (10, 0), (0, 10)]),
        holes: vec![pts(&[(1, 1), (2, 2)]), square(50, 50, 1)],
    };
    let is = issues(&r);
    assert!(
        is.iter()
            .any(|i| matches!(i, RegionIssue::SelfIntersection { .. }))
    );
    assert!(is.iter().any(|i| matches!(
        i,
        RegionIssue::TooFewVertices {
            ring: Ring::Hole(0),
            ..
        }
    )));
    let text = format_issues(&is);
    assert_eq!(text.lines().count(), is.len());
}

#[test]
fn limits() {
    let big = Rational::pow2(300);
    let mut outline = square(0, 0, 1);
    outline[2] = QPoint::new(big, Rational::ONE);
    let is = issues(&QRegion::simple(outline));
    assert!(
        matches!(
            is[0],
            RegionIssue::CoordinateTooLarge {
                ring: Ring::Outline,
                vertex: 2,
                ..
            }
        ),
        "{is:?}"
    );
    let many: Vec<QPoint> = (0..(MAX_VERTICES as i64 + 1))
        .map(|i| QPoint::from_ints(i, i * i))
        .collect();
    let is = issues(&QRegion::simple(many));
    assert!(matches!(is[0], RegionIssue::TooManyVertices { .. }));
}

#[test]
fn issue_list_is_capped() {
    // A zig-zag comb whose closing edge crosses every tooth.
    let mut v = vec![];
    for i in 0..200 {
        v.push((2 * i, 0));
        v.push((2 * i + 1, 10));
    }
    v.push((400, 5));
    v.push((-1, 5));
    let is = issues(&QRegion::simple(pts(&v)));
    assert_eq!(is.len(), MAX_REPORTED_ISSUES + 1);
    assert!(matches!(is.last(), Some(RegionIssue::TooManyIssues { .. })));
}

#[test]
fn segment_contact_cases() {
    let p = |x, y| QPoint::from_ints(x, y);
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 2), &p(0, 2), &p(2, 0)),
        Some(Contact::Cross)
    );
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 0), &p(1, 0), &p(1, 5)),
        Some(Contact::Touch)
    );
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 0), &p(1, 0), &p(3, 0)),
        Some(Contact::Overlap)
    );
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 0), &p(2, 0), &p(3, 0)),
        Some(Contact::Touch)
    );
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 0), &p(3, 0), &p(4, 0)),
        None
    );
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 0), &p(3, 1), &p(4, 1)),
        None
    );
    assert_eq!(
        segment_contact(&p(0, 0), &p(2, 0), &p(3, -1), &p(3, 1)),
        None
    );
    assert_eq!(
        point_in_ring(&p(1, 1), &square(0, 0, 2)),
        RingLocation::Inside
    );
    assert_eq!(
        point_in_ring(&p(2, 1), &square(0, 0, 2)),
        RingLocation::Boundary
    );
    assert_eq!(
        point_in_ring(&p(3, 1), &square(0, 0, 2)),
        RingLocation::Outside
    );
    assert_eq!(
        point_in_ring(&p(0, 3), &square(0, 0, 2)),
        RingLocation::Outside
    );
}

#[test]
fn five_thousand_vertices_validate_quickly() {
    // A 5000-gon on the unit circle (f64 coordinates taken exactly) with a 5000-gon hole.
    let n = 5000;
    let ring = |r: f64, reverse: bool| {
        let mut v: Vec<QPoint> = (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * (k as f64) / (n as f64);
                QPoint::from_f64(r * t.cos(), r * t.sin()).unwrap()
            })
            .collect();
        if reverse {
            v.reverse();
        }
        v
    };
    let r = QRegion {
        outline: ring(1.0, false),
        holes: vec![ring(0.5, true)],
    };
    let start = std::time::Instant::now();
    let v = validate_region(&r).unwrap();
    let took = start.elapsed();
    assert_eq!(v.outline.len(), n);
    eprintln!("validated 10000 vertices in {took:?}");
    assert!(took.as_secs_f64() < 10.0, "{took:?}");
}

/// The area and centroid validation returns (from the ring sums it made
/// once) are `area_centroid`'s, for either orientation of every ring, with
/// holes, fractions and coordinates near the bit limit.
#[test]
fn validated_area_centroid_is_area_centroid_of_the_region() {
    let q = |s: &str| Rational::parse(s).unwrap();
    let pt = |x: &str, y: &str| QPoint::new(q(x), q(y));
    let big = "57896044618658097711785492504343953926634992332820282019728792003956564819967";
    let square = |x0: i64, y0: i64, s: i64| {
        vec![
            QPoint::from_ints(x0, y0),
            QPoint::from_ints(x0 + s, y0),
            QPoint::from_ints(x0 + s, y0 + s),
            QPoint::from_ints(x0, y0 + s),
        ]
    };
    let rev = |mut v: Vec<QPoint>| {
        v.reverse();
        v
    };
    let regions = vec![
        QRegion::simple(square(0, 0, 4)),
        QRegion::simple(rev(square(0, 0, 4))),
        QRegion {
            outline: square(0, 0, 10),
            holes: vec![square(1, 1, 2), rev(square(5, 5, 3))],
        },
        QRegion {
            outline: rev(square(-7, 3, 10)),
            holes: vec![rev(square(-6, 4, 1))],
        },
        QRegion::simple(vec![
            pt("1/3", "-2/7"),
            pt("5/2", "1/9"),
            pt("0.125", "17/11"),
            pt("-4/5", "1/3"),
        ]),
        QRegion::simple(vec![pt("0", "0"), pt(big, "1"), pt(big, big), pt("1", big)]),
    ];
    for r in &regions {
        let v = validate_region_with_notes(r).unwrap();
        assert_eq!(Some(v.area_centroid.clone()), area_centroid(&v.region));
        assert_eq!(Some(v.area_centroid), area_centroid(r));
    }
}

mod small_integer_fast_path {
    use super::*;
    use proptest::prelude::*;

    fn ring(max_len: usize) -> impl Strategy<Value = Vec<(i64, i64)>> {
        proptest::collection::vec((-5i64..6, -5i64..6), 0..max_len)
    }

    fn to_ring(v: &[(i64, i64)], s: &Rational) -> Vec<QPoint> {
        v.iter()
            .map(|&(x, y)| QPoint::new(&Rational::from_int(x) * s, &Rational::from_int(y) * s))
            .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(500))]
        /// Validation on a small integer grid (machine-integer orientations,
        /// distinct counts) decides exactly as on the same region scaled by
        /// 2^-70, whose denominators force the general rational path: the
        /// same issues in the same order, the same notes, the same
        /// normalized region (scaled), on random rings — self-intersecting,
        /// repeated, collinear and spiky ones included — with holes.
        #[test]
        fn small_integer_validation_decides_as_the_rational_path(
            outline in ring(12),
            holes in proptest::collection::vec(ring(6), 0..3),
        ) {
            let one = Rational::ONE;
            let tiny = Rational::pow2(-70);
            let region = |s: &Rational| QRegion {
                outline: to_ring(&outline, s),
                holes: holes.iter().map(|h| to_ring(h, s)).collect(),
            };
            let (fast_r, slow_r) = (region(&one), region(&tiny));
            for r in fast_r.outline.iter().chain(fast_r.holes.iter().flatten()) {
                prop_assert!(r.x.denom().is_one());
            }
            prop_assert!(Rational::small_integer_frame(&slow_r.outline).is_none() || slow_r.outline.iter().all(|p| p.x.is_zero() && p.y.is_zero()));
            let fast = validate_region_with_notes(&fast_r);
            let slow = validate_region_with_notes(&slow_r);
            match (fast, slow) {
                (Ok(f), Ok(s)) => {
                    prop_assert_eq!(f.notes, s.notes);
                    let back = |v: &[QPoint]| -> Vec<QPoint> {
                        v.iter().map(|p| QPoint::new(&p.x * &tiny, &p.y * &tiny)).collect()
                    };
                    prop_assert_eq!(back(&f.region.outline), s.region.outline);
                    prop_assert_eq!(f.region.holes.len(), s.region.holes.len());
                    for (a, b) in f.region.holes.iter().zip(&s.region.holes) {
                        prop_assert_eq!(&back(a), b);
                    }
                    prop_assert_eq!(&f.area_centroid.0 * &(&tiny * &tiny), s.area_centroid.0);
                }
                (Err(f), Err(s)) => {
                    let kinds = |v: &[RegionIssue]| -> Vec<std::mem::Discriminant<RegionIssue>> {
                        v.iter().map(std::mem::discriminant).collect()
                    };
                    prop_assert_eq!(kinds(&f), kinds(&s));
                }
                (f, s) => prop_assert!(false, "fast {:?} vs slow {:?}", f.is_ok(), s.is_ok()),
            }
        }
    }
}
