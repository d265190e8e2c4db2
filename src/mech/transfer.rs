//! The transfer function of an action on a part.

use std::fmt;
use std::str::FromStr;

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

impl<T: Scalar> TransferFunction<T> {
    /// Build the transfer function of `action` for a part with convex hull
    /// `hull` (counter-clockwise, strictly convex) and centre of mass `com`.
    pub fn new(
        action: Action,
        hull: Vec<Point<T>>,
        com: Point<T>,
    ) -> Result<Self, StepFunctionError> {
        let hull = SupportPolygon {
            vertices: hull,
            center: com,
        };
        let steps = match action {
            Action::Push => StepFunction::from_radius(&hull)?,
            Action::Squeeze => StepFunction::from_radius(&hull.difference_body())?,
            Action::PushSqueeze => {
                let p = StepFunction::from_radius(&hull)?;
                StepFunction::compose_push_squeeze(&p, &hull.difference_body())?
            }
        };
        Ok(TransferFunction {
            action,
            steps,
            hull,
        })
    }
}
