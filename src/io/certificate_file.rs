//! Certificate files for perfect-part plans. Every number is exact (strings
//! `"p/q"`; directions as `"x,y"` rational vectors); f64 values stand beside
//! them for humans and are never read by the checker.

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Format tag.
pub const CERTIFICATE_FORMAT: &str = "pushproof-certificate";
/// Current version.
pub const CERTIFICATE_VERSION: u32 = 1;

/// A plan certificate.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Certificate {
    /// Always [`CERTIFICATE_FORMAT`].
    pub format: String,
    /// Always [`CERTIFICATE_VERSION`].
    pub version: u32,
    /// `perfect-part-plan`.
    pub kind: String,
    /// The part object as given.
    pub part: Value,
    /// `push`, `squeeze`, `push-squeeze`.
    pub action: String,
    /// The plan's world jaw directions.
    pub angles: Vec<ExactValue>,
    /// Claimed rotational symmetry order `k` of the transfer function.
    pub symmetry: u32,
    /// One entry per action.
    pub steps: Vec<CertStep>,
    /// The claimed outcome.
    pub outcome: CertOutcome,
}

/// An exact rational with an f64 beside it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ExactValue {
    /// Exact value (`"p/q"`).
    pub exact: String,
    /// For humans.
    pub approx: f64,
}

/// A rest orientation: index into the sorted rests and its direction.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RestRef {
    /// Index among the rests (sorted by angle on `[0, 2π/k)`).
    pub index: usize,
    /// Exact direction `"x,y"`.
    pub dir: String,
}

/// Where one end of the shifted set lands: strictly inside step
/// `step_index`, the open arc between the two breaks given.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Landing {
    /// Step index.
    pub step_index: usize,
    /// Break at the step's clockwise end (`"x,y"`).
    pub from_break: String,
    /// Break at the step's counter-clockwise end.
    pub to_break: String,
    /// Precision (bits) of the rotation enclosure that decides it.
    pub bits: u32,
}

/// Hints and claims for one action.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CertStep {
    /// 1-based action number.
    pub step: usize,
    /// Relative rotation `β_k − β_{k−1}` (exact), absent for the first action.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shift: Option<ExactValue>,
    /// Landing of the first rest of the previous set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_lands: Option<Landing>,
    /// Landing of the last rest of the previous set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub last_lands: Option<Landing>,
    /// First rest of the set after this action.
    pub state_first: RestRef,
    /// Last rest of the set after this action (counter-clockwise run).
    pub state_last: RestRef,
    /// Certified lower bound on how far `β_k − β_{k−1}` may move with the same
    /// outcome (radians), absent for the first action.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub margin: Option<ExactValue>,
}

/// The claimed outcome.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CertOutcome {
    /// The single final rest contact direction ψ*.
    pub rest: RestRef,
    /// Enclosures of the final orientations `φ = β_m − ψ* − q·2π/k`.
    pub final_orientations: Vec<OrientationEnclosure>,
}

/// A rational enclosure of an orientation in `[0, 2π)`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OrientationEnclosure {
    /// Lower end (exact).
    pub lo: String,
    /// Upper end (exact).
    pub hi: String,
    /// For humans.
    pub approx: f64,
}
