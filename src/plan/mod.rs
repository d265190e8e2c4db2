//! Planners (f64 fast path; untrusted — every plan is certified by
//! `certify` and re-checked by `check`).
//!
//! * [`Planner::Goldberg`]: the shortest plan (Goldberg 1993), for push,
//!   squeeze and push-squeeze (it only needs a monotone step function).
//! * [`Planner::ChenIerardi`]: the basic-action plan (eccentricity paper §3).
//!
//! Symmetric parts are oriented up to their rotational symmetry, which is
//! decided exactly on the rational part and then used by the f64 search.

mod angle_steps;
mod chen_ierardi;
mod goldberg;
pub mod variation;

use std::f64::consts::TAU;
use std::str::FromStr;

use thiserror::Error;

use crate::geom::{Part, Point, convex_hull};
use crate::mech::{Action, StepFunction, StepFunctionError, SupportPolygon};

pub use angle_steps::{AngleSteps, mod_period};
pub use chen_ierardi::anchor;
pub use chen_ierardi::{basic_rotation, half_steps};
pub use goldberg::{Level, levels};

/// Which planner.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Planner {
    /// Goldberg's shortest plan.
    Goldberg,
    /// Chen–Ierardi basic actions.
    ChenIerardi,
}

impl Planner {
    /// File-format name.
    pub fn name(&self) -> &'static str {
        match self {
            Planner::Goldberg => "goldberg",
            Planner::ChenIerardi => "chen-ierardi",
        }
    }
}

impl FromStr for Planner {
    type Err = PlanError;
    fn from_str(s: &str) -> Result<Self, PlanError> {
        match s {
            "goldberg" => Ok(Planner::Goldberg),
            "chen-ierardi" | "chen_ierardi" => Ok(Planner::ChenIerardi),
            other => Err(PlanError::Unsupported {
                reason: format!("unknown planner '{other}' (use goldberg or chen-ierardi)"),
            }),
        }
    }
}

/// Planner options. Every tolerance is named here; none is hidden.
#[derive(Clone, Debug)]
pub struct PlanOptions {
    /// Angles closer than this (radians) are treated as touching by the f64
    /// search (it never puts a set endpoint nearer than this to a break).
    pub angle_tolerance: f64,
    /// World direction of the first action (radians).
    pub first_angle: f64,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            angle_tolerance: 1e-9,
            first_angle: 0.0,
        }
    }
}

/// Why planning failed.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum PlanError {
    /// No plan orients the part.
    #[error("no plan orients this part: {reason}")]
    NoPlan {
        /// Explanation.
        reason: String,
    },
    /// The planner does not handle this transfer function.
    #[error("planner not applicable: {reason}")]
    Unsupported {
        /// Explanation.
        reason: String,
    },
    /// The transfer function could not be built.
    #[error(transparent)]
    StepFunction(#[from] StepFunctionError),
}

/// One action of a plan as the planner predicts it.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanStep {
    /// Jaw rotation relative to the previous action (radians).
    pub shift: f64,
    /// Predicted set of rest contact directions after the action: the arc
    /// from `state_lo` of length `state_span` (mod the period).
    pub state_lo: f64,
    /// Span of that arc.
    pub state_span: f64,
    /// Half the free room around the landing set: how far this action's
    /// relative rotation may err with the same outcome (∞ for the first).
    pub margin: f64,
}

/// A plan.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Action.
    pub action: Action,
    /// Planner that produced it.
    pub planner: Planner,
    /// World jaw directions β (radians, in `[0, 2π)`).
    pub angles: Vec<f64>,
    /// Per-action predictions.
    pub steps: Vec<PlanStep>,
    /// Symmetry order of the transfer function (period `2π/k`).
    pub symmetry: u32,
    /// Predicted final orientations φ (radians, `[0, 2π)`): one per symmetric copy.
    pub final_orientations: Vec<f64>,
    /// Predicted final contact direction ψ* (radians).
    pub final_contact: f64,
}

/// Exact symmetry orders of the push and squeeze functions of a part.
pub fn exact_symmetries(part: &Part) -> (u32, u32) {
    let sp = SupportPolygon {
        vertices: part.hull.clone(),
        center: part.com.clone(),
    };
    let kp = sp.symmetry_order();
    let ks = sp.difference_body().symmetry_order();
    (kp, ks)
}

/// The f64 step function of `action` on `part`.
pub fn f64_step_function(part: &Part, action: Action) -> Result<StepFunction<f64>, PlanError> {
    let (kp, ks) = exact_symmetries(part);
    let pts: Vec<parry2d_f64::math::Vector2> = part
        .region
        .outline
        .iter()
        .map(|p| parry2d_f64::math::Vector2::new(p.x.to_f64(), p.y.to_f64()))
        .collect();
    let hull_raw = parry2d_f64::transformation::convex_hull(&pts);
    let hull: Vec<Point<f64>> = convex_hull(
        &hull_raw
            .iter()
            .map(|v| Point::new(v.x, v.y))
            .collect::<Vec<_>>(),
    );
    let com = part.com.approx();
    let sp = SupportPolygon {
        vertices: hull,
        center: com,
    };
    Ok(match action {
        Action::Push => StepFunction::from_radius_with_symmetry(&sp, Some(kp))?,
        Action::Squeeze => {
            StepFunction::from_radius_with_symmetry(&sp.difference_body(), Some(ks))?
        }
        Action::PushSqueeze => {
            let p = StepFunction::from_radius_with_symmetry(&sp, Some(kp))?;
            StepFunction::compose_push_squeeze(&p, &sp.difference_body())?
        }
    })
}

/// The exact step function of `action` on `part` (via `mech`, exact path)
/// rounded to f64: the planners' fallback when the f64 classification of a
/// nearly degenerate part is inconsistent or wrong. Slower, never wrong about
/// the structure (only its angles are rounded).
pub fn exact_guided_step_function(
    part: &Part,
    action: Action,
) -> Result<StepFunction<f64>, PlanError> {
    let tf = crate::mech::TransferFunction::new(action, part.hull.clone(), part.com.clone())?;
    let sf = tf.steps;
    let f = |v: &[Point<crate::exact::Rational>]| v.iter().map(|p| p.approx()).collect::<Vec<_>>();
    Ok(StepFunction {
        symmetry: sf.symmetry,
        rests: f(&sf.rests),
        rest_kinds: sf.rest_kinds,
        breaks: f(&sf.breaks),
        break_kinds: sf.break_kinds,
        steps: sf.steps,
        at_breaks: sf.at_breaks,
        degeneracies: sf.degeneracies,
    })
}

/// Which transfer function the planner searched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepSource {
    /// Built in f64 from the f64 hull (parry) and COM.
    Fast,
    /// The exact transfer function rounded to f64.
    ExactGuided,
}

/// Plan `action` for `part` on the f64 transfer function; if the f64
/// classification is inconsistent (nearly degenerate part), on the exact one.
pub fn plan(
    part: &Part,
    action: Action,
    planner: Planner,
    opts: &PlanOptions,
) -> Result<Plan, PlanError> {
    match f64_step_function(part, action) {
        Ok(sf) => plan_on(&AngleSteps::from_step_function(&sf), action, planner, opts),
        Err(PlanError::StepFunction(StepFunctionError::Inconsistent(_))) => {
            plan_with(part, action, planner, opts, StepSource::ExactGuided)
        }
        Err(e) => Err(e),
    }
}

/// Plan on the chosen transfer function.
pub fn plan_with(
    part: &Part,
    action: Action,
    planner: Planner,
    opts: &PlanOptions,
    source: StepSource,
) -> Result<Plan, PlanError> {
    let sf = match source {
        StepSource::Fast => f64_step_function(part, action)?,
        StepSource::ExactGuided => exact_guided_step_function(part, action)?,
    };
    plan_on(&AngleSteps::from_step_function(&sf), action, planner, opts)
}

/// Plan on a prepared f64 step function.
pub fn plan_on(
    asf: &AngleSteps,
    action: Action,
    planner: Planner,
    opts: &PlanOptions,
) -> Result<Plan, PlanError> {
    let steps = match planner {
        Planner::Goldberg => goldberg::shortest_plan(asf, opts.angle_tolerance)?,
        Planner::ChenIerardi => chen_ierardi::basic_action_plan(asf, opts.angle_tolerance)?,
    };
    let mut angles = Vec::with_capacity(steps.len());
    let mut beta = opts.first_angle;
    for s in &steps {
        beta += s.shift;
        angles.push(mod_period(beta, TAU));
    }
    let last = steps.last().expect("a plan has at least one action");
    let final_contact = last.state_lo;
    let k = asf.symmetry;
    let final_orientations = (0..k)
        .map(|q| mod_period(beta - final_contact - q as f64 * asf.period, TAU))
        .collect();
    Ok(Plan {
        action,
        planner,
        angles,
        steps,
        symmetry: k,
        final_orientations,
        final_contact,
    })
}
