//! Certificate files of kind `toleranced-push-plan`: a push plan for a part
//! with shape variation (`P_I ⊆ P ⊆ P_E`, Panahi, Davoodi & van der Stappen),
//! the claimed intervals `Θ_0 … Θ_h` as brackets of rational directions, the
//! per-step soundness hints (pivots) and the tightness witnesses (exact
//! polygons). The format is specified in `docs/toleranced-certificate.md`;
//! every number is exact (`"p/q"`, directions `"x,y"`), `approx` fields are
//! for humans and never read by the checker.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::certificate_file::ExactValue;

/// The certificate kind.
pub const TOLERANCED_KIND: &str = "toleranced-push-plan";

/// A toleranced push-plan certificate.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TolerancedCertificate {
    /// Always `"pushproof-certificate"`.
    pub format: String,
    /// Always 1.
    pub version: u32,
    /// Always [`TOLERANCED_KIND`].
    pub kind: String,
    /// The toleranced part as given: `inner`, `outer`, optional `origin`.
    pub part: Value,
    /// Always `"push"`.
    pub action: String,
    /// World jaw directions `β_1 … β_h` (radians, exact).
    pub angles: Vec<ExactValue>,
    /// Bound on every bracket's angular width (radians, exact).
    pub margin: String,
    /// `Θ_0 … Θ_h`.
    pub intervals: Vec<ClaimedInterval>,
    /// One per push.
    pub steps: Vec<TolerancedStep>,
    /// World orientations after the last push.
    pub final_interval: FinalInterval,
}

/// One claimed interval `Θ_i`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ClaimedInterval {
    /// `i`.
    pub index: usize,
    /// `true`: `Θ_i = S¹` (then `lower`/`upper` are absent).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub full: bool,
    /// Bracket of the lower (clockwise) end `L(Θ_i)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<Bracket>,
    /// Bracket of the upper (counter-clockwise) end `U(Θ_i)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<Bracket>,
}

/// The true endpoint lies on the closed counter-clockwise arc from `cw` to
/// `ccw` (two exact rational directions `"x,y"`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Bracket {
    /// Clockwise end.
    pub cw: String,
    /// Counter-clockwise end.
    pub ccw: String,
    /// For humans (radians).
    pub approx: f64,
}

/// Soundness hint for the upper end of a step's image.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct UpperHint {
    /// `"x,y"`, `"start"` (the outer end of the shifted previous interval) or
    /// `"end"` (the claimed upper end).
    pub pivot: String,
    /// The arc from the pivot to the shifted upper end is clockwise unstable.
    #[serde(default)]
    pub cw_run: bool,
}

/// Soundness hint for the lower end of a step's image (mirror of [`UpperHint`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct LowerHint {
    /// `"x,y"`, `"start"` or `"end"`.
    pub pivot: String,
    /// The arc from the shifted lower end to the pivot is counter-clockwise unstable.
    #[serde(default)]
    pub ccw_run: bool,
}

/// A tightness witness: an exact instance pushed from `start` settles at `rest`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Witness {
    /// `"lower"` or `"upper"`: which end it attains.
    pub end: String,
    /// Exact convex polygon, part frame (numbers or exact strings).
    pub polygon: Vec<Value>,
    /// Push direction relative to the part (`"x,y"`).
    pub start: String,
    /// Claimed rest contact direction (`"x,y"`).
    pub rest: String,
}

/// Hints and witnesses for one push.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TolerancedStep {
    /// 1-based push number.
    pub step: usize,
    /// `β_i − β_{i−1}` (absent for the first push).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shift: Option<ExactValue>,
    /// Rotation-enclosure precision (absent for the first push).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bits: Option<u32>,
    /// `"complement"`, `"pivots"` or `"full"`.
    pub proof: String,
    /// Upper-end hint (`"pivots"` only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<UpperHint>,
    /// Lower-end hint (`"pivots"` only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<LowerHint>,
    /// Tightness witnesses (one per end for a non-full interval).
    #[serde(default)]
    pub witnesses: Vec<Witness>,
}

/// World orientations after the last push.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct FinalInterval {
    /// `true` when `Θ_h = S¹`.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub full: bool,
    /// Lower end (radians, exact).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lo: Option<String>,
    /// Upper end (radians, exact), counter-clockwise from `lo`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hi: Option<String>,
    /// For humans.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub approx: Option<[f64; 2]>,
}
