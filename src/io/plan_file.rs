//! The plan file: `part` (the part object), `action`, `angles` (world jaw
//! directions β, radians), `final_orientations` (radians) — names other tools
//! read — plus pushproof's extras (planner, symmetry, margins). Extra fields
//! are allowed on input.

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// A plan as written to / read from a file.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PlanFile {
    /// The part object itself (same schema as a part file).
    pub part: Value,
    /// `push`, `squeeze` or `push-squeeze`.
    pub action: String,
    /// World jaw directions β (radians). Each f64 is taken as its exact binary value.
    pub angles: Vec<f64>,
    /// Claimed final orientations φ (radians).
    pub final_orientations: Vec<f64>,
    /// Planner name (informational).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<String>,
    /// Symmetry order the plan orients up to (informational).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub symmetry: Option<u32>,
    /// Planner's per-action margins (radians; informational, not trusted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub margins: Option<Vec<f64>>,
}

/// Why a plan file is unusable.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlanFileError {
    /// Not JSON of the plan shape.
    #[error(
        "{file}: not a plan file: {source} (a plan needs `part`, `action`, `angles`, `final_orientations`)"
    )]
    Json {
        /// File label.
        file: String,
        /// Parser error.
        source: serde_json::Error,
    },
    /// An angle is not finite.
    #[error("{file}: angles[{index}] is not a finite number")]
    NonFinite {
        /// File label.
        file: String,
        /// Index.
        index: usize,
    },
    /// No angles.
    #[error("{file}: `angles` is empty; a plan has at least one action")]
    Empty {
        /// File label.
        file: String,
    },
}

/// Parse a plan file.
pub fn parse_plan(text: &str, file: &str) -> Result<PlanFile, PlanFileError> {
    let p: PlanFile = serde_json::from_str(text).map_err(|source| PlanFileError::Json {
        file: file.into(),
        source,
    })?;
    if p.angles.is_empty() {
        return Err(PlanFileError::Empty { file: file.into() });
    }
    if let Some(i) = p.angles.iter().position(|a| !a.is_finite()) {
        return Err(PlanFileError::NonFinite {
            file: file.into(),
            index: i,
        });
    }
    Ok(p)
}
