//! Planar geometry, generic over the scalar (`f64` fast path, `Rational`
//! exact): points, regions, validation, convex hull, area and centroid,
//! half-plane clipping.

mod angle_order;
mod hull;
mod integer_frame;
mod mass;
mod point;
mod region;
mod scalar;

pub use angle_order::{canonical_mod, cmp_angle, same_direction};
pub use hull::convex_hull;
pub use integer_frame::integer_frame;
pub use mass::{area_centroid, twice_signed_area};
pub use point::{Point, QPoint};
pub use region::{QRegion, Region};
pub use scalar::{SMALL_INT_LIMIT, Scalar, SmallIntFrame, cross_sign};
mod clip;
mod part;
mod validate;

pub use clip::{HalfPlane, clip_region, clip_ring};
pub use part::{Part, PartError};
pub use validate::{
    ApproxPoint, Contact, EdgeRef, MAX_COORD_BITS, MAX_REPORTED_ISSUES, MAX_VERTICES, RegionIssue,
    RegionNote, Ring, RingLocation, Validated, format_issues, point_in_ring, segment_contact,
    validate_owned_region_with_notes, validate_region, validate_region_with_notes,
};
