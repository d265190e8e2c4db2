//! The trusted checker for certificate files.
//!
//! **Architecture invariants** (enforced by `tests/architecture.rs`): this
//! module never imports `plan`, `mech` or `certify`, and no decision in it
//! reads an `f64` — every comparison is exact or made on a rigorous
//! enclosure. It does no search: the transfer function is re-derived from the
//! part once (`rederive`, an implementation independent of `mech`), and each
//! step of a certificate is a local exact test at the place its hints name.

pub mod com_locus;
pub mod com_locus_3d;
mod com_locus_3d_solid;
pub mod convex_polytope_3d;
mod convex_polytope_3d_lemma4;
mod convex_polytope_3d_steiner;
mod document;
pub mod feeding_tolerance;
pub mod fixture_tolerance;
pub mod half_interval_bound;
mod half_rho_replay;
pub mod landing;
pub mod locus_facts;
mod locus_facts_eval;
mod point3;
mod printed_eq23;
pub mod rederive;
pub mod tolerance_claim_facts;
mod tolerance_claim_facts_fixture;
pub mod toleranced;
pub mod toleranced_witness;
pub mod toleranced_zone;
mod verify;
pub mod with_part;

pub use document::{
    DocumentError, DocumentReport, DocumentViolation, KNOWN_KINDS, Severity, check_document,
    from_plan_report, self_check,
};
pub use verify::{
    CheckReport, MAX_ANGLE, MAX_BITS, MAX_ENCLOSURE_WIDTH_LOG2, REPORT_BITS, UnusableCertificate,
    Violation, ViolationKind, check_certificate, dir_text, orientations, parse_certificate,
    parse_dir, transfer_for,
};
