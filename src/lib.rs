//! pushproof: sensorless orienting plans for planar parts, certified with
//! exact arithmetic. See `DESIGN.md`-derived `ARCHITECTURE.md` for the map.
#![forbid(unsafe_code)]
#![deny(rustdoc::broken_intra_doc_links)]
#![warn(missing_docs)]

pub mod certify;
pub mod check;
pub mod claims;
pub mod exact;
pub mod geom;
pub mod geom3;
pub mod io;
pub mod locus;
pub mod locus3d;
pub mod mech;
pub mod plan;
pub mod report;
pub mod split_mix;
pub mod tolerance;
