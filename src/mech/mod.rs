//! Mechanics of frictionless pushing and squeezing: radius and diameter
//! functions, their critical points, and the push, squeeze and push-squeeze
//! transfer functions as step functions (exact or f64 from the same code).

mod critical_points;
mod integer_transfer;
mod step_function;
mod support_polygon;
mod transfer;
pub mod variation;
mod wide_product;

pub use critical_points::{Approach, Critical, CriticalKind, Feature, critical_points};
pub use step_function::{
    BreakKind, Degeneracy, Location, Outcome, RestKind, StepFunction, StepFunctionError,
    arc_contains,
};
pub use support_polygon::SupportPolygon;
pub use transfer::{Action, ParseActionError, TransferFunction, TransferScalar};
