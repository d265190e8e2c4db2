//! A planar part: a validated exact region, its convex hull (what the jaws
//! touch) and its center of mass (the centroid unless overridden).

use crate::exact::{Orientation, Rational};

use super::hull::convex_hull;
use super::mass::area_centroid;
use super::point::{Point, QPoint};
use super::region::QRegion;
use super::scalar::Scalar;
use super::validate::{
    ApproxPoint, MAX_COORD_BITS, RegionIssue, RegionNote, format_issues,
    validate_owned_region_with_notes,
};

/// A part ready for the mechanics: exact, validated, normalized.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Optional human name.
    pub name: Option<String>,
    /// Optional length unit of the coordinates (e.g. `"mm"`).
    pub units: Option<String>,
    /// The validated region: outline counter-clockwise, holes clockwise.
    pub region: QRegion,
    /// The center of mass: the exact centroid of the region (uniform
    /// density), or the override.
    pub com: QPoint,
    /// `true` when `com` was given by the caller rather than computed.
    pub com_overridden: bool,
    /// The strictly convex hull of the outline, counter-clockwise, starting
    /// at the lexicographically smallest vertex (holes do not affect it).
    pub hull: Vec<QPoint>,
}

/// Why a part cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PartError {
    /// The region fails validation; every issue is listed.
    #[error("invalid part region ({} issue(s)):\n{}", .0.len(), format_issues(.0))]
    InvalidRegion(Vec<RegionIssue>),
    /// The center-of-mass override lies outside the convex hull.
    #[error(
        "center_of_mass override {at} (exact [\"{}\", \"{}\"]) lies outside the convex hull of the outline (beyond hull edge {edge}); a part must balance strictly inside its hull: move center_of_mass inside or remove the override to use the centroid",
        com.x, com.y
    )]
    ComOutsideHull {
        /// The override.
        com: QPoint,
        /// Its approximate location.
        at: ApproxPoint,
        /// Index `i` of a hull edge `hull[i] → hull[i+1]` it lies beyond.
        edge: usize,
    },
    /// The center-of-mass override lies on the hull boundary.
    #[error(
        "center_of_mass override {at} (exact [\"{}\", \"{}\"]) lies on the boundary of the convex hull (hull edge {edge}); a part must balance strictly inside its hull: move center_of_mass inward or remove the override to use the centroid",
        com.x, com.y
    )]
    ComOnHullBoundary {
        /// The override.
        com: QPoint,
        /// Its approximate location.
        at: ApproxPoint,
        /// Index `i` of the hull edge `hull[i] → hull[i+1]` it lies on.
        edge: usize,
    },
    /// A center-of-mass coordinate over the size limit.
    #[error(
        "center_of_mass override: a coordinate needs {bits} bits (numerator + denominator), over the limit of {limit}; round it to fewer digits"
    )]
    ComTooLarge {
        /// Bits of the larger coordinate.
        bits: usize,
        /// The limit ([`MAX_COORD_BITS`]).
        limit: usize,
    },
}

/// Where a point lies relative to a strictly convex counter-clockwise hull.
enum HullSide {
    Inside,
    On(usize),
    Outside(usize),
}

fn hull_side(hull: &[QPoint], p: &QPoint) -> HullSide {
    let n = hull.len();
    if n < 3 {
        return HullSide::Outside(0);
    }
    let mut on = None;
    for i in 0..n {
        match Rational::orient2d(&hull[i], &hull[(i + 1) % n], p) {
            Orientation::Clockwise => return HullSide::Outside(i),
            Orientation::Collinear => {
                if on.is_none() {
                    on = Some(i);
                }
            }
            Orientation::CounterClockwise => {}
        }
    }
    match on {
        Some(i) => HullSide::On(i),
        None => HullSide::Inside,
    }
}

impl Part {
    /// Validate `region`, compute the hull of its outline and its centroid
    /// (or check the override). The override must lie strictly inside the
    /// hull. Repairs validation made are dropped; see [`Part::new_with_notes`].
    pub fn new(
        region: QRegion,
        com_override: Option<QPoint>,
        name: Option<String>,
        units: Option<String>,
    ) -> Result<Part, PartError> {
        Part::new_with_notes(region, com_override, name, units).map(|(p, _)| p)
    }

    /// Like [`Part::new`], also returning the notes on what validation
    /// repaired (removed repeated vertices).
    pub fn new_with_notes(
        region: QRegion,
        com_override: Option<QPoint>,
        name: Option<String>,
        units: Option<String>,
    ) -> Result<(Part, Vec<RegionNote>), PartError> {
        if let Some(c) = &com_override {
            let bits = c.x.bit_size().max(c.y.bit_size());
            if bits > MAX_COORD_BITS {
                return Err(PartError::ComTooLarge {
                    bits,
                    limit: MAX_COORD_BITS,
                });
            }
        }
        let validated =
            validate_owned_region_with_notes(region).map_err(PartError::InvalidRegion)?;
        let region = validated.region;
        // A strictly convex outline is its own hull (validation found it so
        // in linear time and hands it over in the hull's vertex order).
        let hull = match validated.outline_hull {
            Some(h) => h,
            None => convex_hull(&region.outline),
        };
        let (_, centroid) = validated.area_centroid;
        let (com, com_overridden) = match com_override {
            Some(c) => (c, true),
            None => (centroid, false),
        };
        // The centroid of a region R with positive area lies strictly inside
        // its hull H: for a supporting line n·x = h of H, n·x ≤ h on R, and
        // n·centroid (the mean of n·x over R) equals h only if n·x = h almost
        // everywhere on R, i.e. only if R has zero area. So only an override
        // can fail the test below (pinned by `centroid_is_strictly_inside_hull`).
        let side = if com_overridden {
            hull_side(&hull, &com)
        } else {
            HullSide::Inside
        };
        match side {
            HullSide::Inside => {}
            HullSide::On(edge) => {
                return Err(PartError::ComOnHullBoundary {
                    at: ApproxPoint::of(&com),
                    com,
                    edge,
                });
            }
            HullSide::Outside(edge) => {
                return Err(PartError::ComOutsideHull {
                    at: ApproxPoint::of(&com),
                    com,
                    edge,
                });
            }
        }
        Ok((
            Part {
                name,
                units,
                region,
                com,
                com_overridden,
                hull,
            },
            validated.notes,
        ))
    }

    /// The exact area of the region (outline minus holes).
    pub fn area(&self) -> Rational {
        area_centroid(&self.region)
            .map(|(a, _)| a)
            .unwrap_or(Rational::ZERO)
    }

    /// The exact centroid of the region (equal to `com` unless overridden).
    pub fn centroid(&self) -> QPoint {
        area_centroid(&self.region)
            .map(|(_, c)| c)
            .unwrap_or_else(|| self.com.clone())
    }

    /// The hull with f64 coordinates (for the fast path and plots).
    pub fn approx_hull(&self) -> Vec<Point<f64>> {
        self.hull.iter().map(|p| p.approx()).collect()
    }

    /// The center of mass with f64 coordinates.
    pub fn approx_com(&self) -> Point<f64> {
        self.com.approx()
    }

    /// The display name: `name`, or `"unnamed part"`.
    pub fn label(&self) -> &str {
        self.name.as_deref().unwrap_or("unnamed part")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(i64, i64)]) -> Vec<QPoint> {
        v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
    }

    #[test]
    fn l_shape_hull_and_centroid() {
        // L = [0,4]×[0,1] ∪ [0,1]×[1,4]: area 7; centroid x = (4·2 + 3·0.5)/7 = 19/14, same for y.
        // Given clockwise with a repeated closing vertex.
        let mut outline = pts(&[(0, 0), (4, 0), (4, 1), (1, 1), (1, 4), (0, 4), (0, 0)]);
        outline.reverse();
        let (part, notes) = Part::new_with_notes(
            QRegion::simple(outline),
            None,
            Some("L".into()),
            Some("mm".into()),
        )
        .unwrap();
        assert_eq!(notes.len(), 1);
        assert_eq!(part.area(), Rational::from_int(7));
        let c = Rational::from_frac(19, 14).unwrap();
        assert_eq!(part.com, QPoint::new(c.clone(), c));
        assert!(!part.com_overridden);
        assert_eq!(part.hull, pts(&[(0, 0), (4, 0), (4, 1), (1, 4), (0, 4)]));
        assert_eq!(
            crate::geom::twice_signed_area(&part.region.outline).sign(),
            crate::exact::Sign::Positive
        );
        assert_eq!(part.approx_hull().len(), 5);
        assert!((part.approx_com().x - 19.0 / 14.0).abs() < 1e-12);
        assert_eq!(part.label(), "L");
    }

    #[test]
    fn com_override_inside_outside_and_on_hull() {
        let sq = || QRegion::simple(pts(&[(0, 0), (2, 0), (2, 2), (0, 2)]));
        let p = Part::new(sq(), Some(QPoint::from_ints(1, 1)), None, None).unwrap();
        assert!(p.com_overridden);
        // Inside the hull but not in the region is fine (the hull is what matters).
        let outside = Part::new(sq(), Some(QPoint::from_ints(3, 1)), None, None).unwrap_err();
        assert!(matches!(outside, PartError::ComOutsideHull { .. }));
        let msg = outside.to_string();
        assert!(
            msg.contains("outside") && msg.contains("center_of_mass"),
            "{msg}"
        );
        let on = Part::new(sq(), Some(QPoint::from_ints(2, 1)), None, None).unwrap_err();
        assert!(matches!(on, PartError::ComOnHullBoundary { .. }), "{on}");
        let corner = Part::new(sq(), Some(QPoint::from_ints(0, 0)), None, None).unwrap_err();
        assert!(matches!(corner, PartError::ComOnHullBoundary { .. }));
        let big = Rational::pow2(300);
        let too_big =
            Part::new(sq(), Some(QPoint::new(big, Rational::ONE)), None, None).unwrap_err();
        assert!(matches!(too_big, PartError::ComTooLarge { .. }));
    }

    #[test]
    fn com_override_inside_hull_of_nonconvex_part() {
        // The notch of a U is inside the hull: allowed.
        let u = pts(&[
            (0, 0),
            (6, 0),
            (6, 4),
            (4, 4),
            (4, 1),
            (2, 1),
            (2, 4),
            (0, 4),
        ]);
        let p = Part::new(
            QRegion::simple(u),
            Some(QPoint::from_ints(3, 3)),
            None,
            None,
        )
        .unwrap();
        assert_eq!(p.hull.len(), 4);
        assert_eq!(p.centroid().x, Rational::from_int(3));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        /// The hull test `Part::new` skips for the centroid: on random valid
        /// regions (convex or not, with holes) the centroid is strictly
        /// inside the hull, and the hull is the hull of the outline (also
        /// when validation handed it over from the convex path).
        #[test]
        fn centroid_is_strictly_inside_hull(
            outline in proptest::collection::vec((-6i64..7, -6i64..7), 3..12),
            hole in proptest::collection::vec((-2i64..3, -2i64..3), 0..5),
            convex in proptest::prelude::any::<bool>(),
        ) {
            let mut o = pts(&outline);
            if convex {
                o = convex_hull(&o);
            }
            let holes = if hole.len() >= 3 { vec![pts(&hole)] } else { vec![] };
            if let Ok(p) = Part::new(QRegion { outline: o, holes }, None, None, None) {
                proptest::prop_assert!(matches!(hull_side(&p.hull, &p.com), HullSide::Inside));
                proptest::prop_assert_eq!(&p.hull, &convex_hull(&p.region.outline));
            }
        }
    }

    #[test]
    fn invalid_region_lists_issues() {
        let bow = pts(&[(0, 0), (2, 2), (2, 0), (0, 2)]);
        let e = Part::new(QRegion::simple(bow), None, None, None).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("not simple"), "{msg}");
    }
}
