//! The transfer function of an action on a part.

use std::fmt;
use std::str::FromStr;

use crate::exact::Rational;
use crate::geom::{Point, Scalar};

use super::step_function::{StepFunction, StepFunctionError};
use super::support_polygon::SupportPolygon;

/// A gripper action.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Action {
    /// One frictionless jaw pushes; the part settles at a local minimum of `r`.
    Push,
    /// Two parallel jaws close simultaneously; local minimum of `d`.
    Squeeze,
    /// Push until settled, then squeeze.
    PushSqueeze,
}

impl Action {
    /// The file-format name.
    pub fn name(&self) -> &'static str {
        match self {
            Action::Push => "push",
            Action::Squeeze => "squeeze",
            Action::PushSqueeze => "push-squeeze",
        }
    }
}

impl fmt::Display for Action {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Unknown action name.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown action '{0}' (use push, squeeze or push-squeeze)")]
pub struct ParseActionError(pub String);

impl FromStr for Action {
    type Err = ParseActionError;
    fn from_str(s: &str) -> Result<Action, ParseActionError> {
        match s {
            "push" => Ok(Action::Push),
            "squeeze" => Ok(Action::Squeeze),
            "push-squeeze" | "push_squeeze" | "pushsqueeze" => Ok(Action::PushSqueeze),
            other => Err(ParseActionError(other.to_string())),
        }
    }
}

/// A transfer function with the support polygons it came from.
#[derive(Clone, Debug)]
pub struct TransferFunction<T> {
    /// The action.
    pub action: Action,
    /// The step function.
    pub steps: StepFunction<T>,
    /// Hull about the COM (radius function).
    pub hull: SupportPolygon<T>,
}

/// The scalars a [`TransferFunction`] is built over. Each type may offer a
/// faster route to the step function that gives exactly the result of the
/// generic derivation; [`Rational`] does (`integer_transfer.rs`: the same
/// decisions on machine integers, `None` when it does not apply), `f64`
/// does not.
pub trait TransferScalar: Scalar {
    /// The step function of `action` for `hull` about `com` by the faster
    /// route, or `None` to take the generic derivation.
    fn fast_step_function(
        _action: Action,
        _hull: &[Point<Self>],
        _com: &Point<Self>,
    ) -> Option<StepFunction<Self>> {
        None
    }
}

impl TransferScalar for f64 {}

impl TransferScalar for Rational {
    fn fast_step_function(
        action: Action,
        hull: &[Point<Rational>],
        com: &Point<Rational>,
    ) -> Option<StepFunction<Rational>> {
        super::integer_transfer::integer_step_function(action, hull, com)
    }
}

impl<T: TransferScalar> TransferFunction<T> {
    /// Build the transfer function of `action` for a part with convex hull
    /// `hull` (counter-clockwise, strictly convex) and centre of mass `com`.
    pub fn new(
        action: Action,
        hull: Vec<Point<T>>,
        com: Point<T>,
    ) -> Result<Self, StepFunctionError> {
        let fast = T::fast_step_function(action, &hull, &com);
        let hull = SupportPolygon {
            vertices: hull,
            center: com,
        };
        let steps = match fast {
            Some(steps) => steps,
            None => generic_steps(action, &hull)?,
        };
        Ok(TransferFunction {
            action,
            steps,
            hull,
        })
    }
}

/// The step function of `action` by the generic derivation (radius
/// function of the hull about the centre of mass, or of the difference
/// body) — the only route for `f64`, and the oracle of the integer route.
pub(super) fn generic_steps<T: Scalar>(
    action: Action,
    hull: &SupportPolygon<T>,
) -> Result<StepFunction<T>, StepFunctionError> {
    match action {
        Action::Push => StepFunction::from_radius(hull),
        Action::Squeeze => StepFunction::from_radius(&hull.difference_body()),
        Action::PushSqueeze => {
            let p = StepFunction::from_radius(hull)?;
            StepFunction::compose_push_squeeze(&p, &hull.difference_body())
        }
    }
}
