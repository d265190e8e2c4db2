//! The claims registry: every numbered claim, figure, example and
//! observation of the papers in `../shared/papers/` that pushproof checks,
//! held as *data* (id, paper, section, the statement as printed, kind, the
//! check that produces evidence, and the test that pins its status).
//!
//! A check returns [`Evidence`]:
//!
//! * [`Evidence::ConfirmedExact`]: every decision was made on exact rationals;
//! * [`Evidence::ConfirmedCertified`]: some decisions used rigorous interval
//!   enclosures (π, angles, cos) that were narrow enough to decide;
//! * [`Evidence::ConfirmedNumerical`]: sampling only (says how much);
//! * [`Evidence::Refuted`]: an exact instance inside the claim's stated
//!   preconditions where it fails;
//! * [`Evidence::NotCheckable`]: with the reason.
//!
//! Evidence texts say what was computed and what was excluded; a claim is
//! never marked confirmed without the computation behind it.
//!
//! Modules:
//!
//! * [`registry`]: [`Claim`], [`Evidence`], [`ClaimContext`], the runners.
//! * [`generate`]: seeded, deterministic generators of exact test parts,
//!   including the thin n-gon of the eccentricity paper's Fig. 6.
//! * `exact_support`: the radius function from its definition (support
//!   sets, one-sided derivative signs) and exact minimum-width boxes.
//! * `circle`: certified angles on `ℝ / (2π/k)`, half-steps, `⌈L/α⌉`, and a
//!   certified executor of plans on the exact step function.
//! * `tolerance_feed`: the feeding claims (§3) of *Shape tolerance in
//!   feeding and fixturing* (checks in `tolerance_feed_checks`).
//! * `eccentricity`: the claims of *Geometric eccentricity and the
//!   complexity of manipulation plans* and their checks.

pub mod artifacts;
mod circle;
mod eccentricity;
mod eccentricity_plans;
mod eccentricity_shape;
mod exact_support;
pub mod generate;
mod locus_3d;
mod locus_3d_thm5;
mod locus_facts_doc;
mod locus_section3;
mod locus_section3_survey;
mod locus_section4;
mod locus_section4_certs;
mod locus_section4_certs_examples;
mod locus_section4_examples;
mod locus_section4_thm5;
mod orienting;
mod orienting_checks;
pub mod registry;
mod tolerance_fact_certs;
pub mod tolerance_feed;
mod tolerance_feed_checks;
mod tolerance_feed_lemma12;
mod tolerance_fixture;
mod tolerance_fixture_equations;

use thiserror::Error;

use crate::geom::PartError;
use crate::mech::StepFunctionError;
use crate::plan::PlanError;

pub use registry::{
    Claim, ClaimContext, ClaimKind, Evidence, all_claims, find_claim, run_all, run_all_with,
    run_claim, run_claim_with,
};

/// Why a claim could not be run or an instance could not be built.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum ClaimsError {
    /// No claim has this id.
    #[error("no claim with id '{0}' (see claims::all_claims for the registered ids)")]
    UnknownClaim(String),
    /// A generated part was rejected by `Part::new`.
    #[error("generated part '{name}' is invalid: {source}")]
    Part {
        /// Name of the generated part.
        name: String,
        /// The validation error.
        source: Box<PartError>,
    },
    /// A transfer function could not be built.
    #[error(transparent)]
    StepFunction(#[from] StepFunctionError),
    /// A planner failed.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// A construction did not meet its own requirements.
    #[error("construction failed: {0}")]
    Construction(String),
}
