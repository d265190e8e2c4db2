//! 3D part-pair files for the centre-of-mass locus: a JSON object with
//! `inner` and `outer`, each a list of vertices `[x, y, z]` (JSON numbers,
//! taken as their exact binary value, or exact strings like `"-3/7"`).
//!
//! A vertex list always describes a convex polytope: its **convex hull is
//! taken**, so "non-convex" input is impossible; a vertex that is not extreme
//! (inside the hull, or on a face or edge without being a corner) is reported
//! as a warning note, never silently dropped. Either list may also be given
//! as an object `{"vertices": [...]}`.

use serde_json::Value;

use crate::geom3::QPoint3;
use crate::io::number::{NumberError, json_kind, read_number};
use crate::locus3d::{Locus3dError, TolerancePair3};

/// Why a 3D part-pair file cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Pair3FileError {
    /// Not JSON.
    #[error("{file}: not JSON: {reason}")]
    NotJson {
        /// File label.
        file: String,
        /// Parser message.
        reason: String,
    },
    /// `inner` or `outer` is missing or not a vertex list.
    #[error("{file}: `{field}` must be a list of 3D vertices [[x, y, z], …] (found {found})")]
    BadField {
        /// File label.
        file: String,
        /// `inner` or `outer`.
        field: &'static str,
        /// What was found.
        found: String,
    },
    /// A vertex is not `[x, y, z]`.
    #[error("{file}: {field}[{index}]: expected a vertex [x, y, z] (found {found})")]
    BadVertex {
        /// File label.
        file: String,
        /// `inner` or `outer`.
        field: &'static str,
        /// Vertex index.
        index: usize,
        /// What was found.
        found: String,
    },
    /// A coordinate is not an acceptable number.
    #[error("{file}: {source}")]
    Number {
        /// File label.
        file: String,
        /// The number error (names the field path).
        source: NumberError,
    },
    /// The pair is not usable (degenerate polytope, `P_I ⊄ P_E`, …).
    #[error("{file}: {source}")]
    Pair {
        /// File label.
        file: String,
        /// The reason.
        source: Locus3dError,
    },
}

/// A parsed 3D pair with its warning notes (non-extreme vertices).
#[derive(Clone, Debug)]
pub struct Pair3File {
    /// The validated pair.
    pub pair: TolerancePair3,
    /// The input vertex lists, exactly.
    pub inner_points: Vec<QPoint3>,
    /// The input vertex lists, exactly.
    pub outer_points: Vec<QPoint3>,
    /// Warnings for the user (one line each).
    pub notes: Vec<String>,
}

fn vertex_list(v: &Value) -> Option<&Vec<Value>> {
    match v {
        Value::Array(a) => Some(a),
        Value::Object(o) => o.get("vertices").and_then(Value::as_array),
        _ => None,
    }
}

/// `true` when the JSON object looks like a 3D pair: `inner` is a vertex list
/// whose first entry is an array of 3 values.
pub fn is_3d_pair(v: &Value) -> bool {
    v.get("inner")
        .and_then(vertex_list)
        .and_then(|a| a.first())
        .and_then(Value::as_array)
        .is_some_and(|p| p.len() == 3)
}

fn read_list(v: &Value, file: &str, field: &'static str) -> Result<Vec<QPoint3>, Pair3FileError> {
    let val = v.get(field).ok_or_else(|| Pair3FileError::BadField {
        file: file.into(),
        field,
        found: "nothing".into(),
    })?;
    let list = vertex_list(val).ok_or_else(|| Pair3FileError::BadField {
        file: file.into(),
        field,
        found: json_kind(val).into(),
    })?;
    let mut out = Vec::with_capacity(list.len());
    for (i, p) in list.iter().enumerate() {
        let a = match p {
            Value::Array(a) if a.len() == 3 => a,
            other => {
                return Err(Pair3FileError::BadVertex {
                    file: file.into(),
                    field,
                    index: i,
                    found: match other {
                        Value::Array(a) => format!("an array of {} values", a.len()),
                        o => json_kind(o).into(),
                    },
                });
            }
        };
        let c = |k: usize| {
            read_number(&a[k], &format!("{field}[{i}][{k}]")).map_err(|source| {
                Pair3FileError::Number {
                    file: file.into(),
                    source,
                }
            })
        };
        out.push(QPoint3::new(c(0)?, c(1)?, c(2)?));
    }
    Ok(out)
}

/// Parse and validate a 3D pair from JSON text.
pub fn parse_pair3_json(text: &str, file: &str) -> Result<Pair3File, Pair3FileError> {
    let v: Value = serde_json::from_str(text).map_err(|e| Pair3FileError::NotJson {
        file: file.into(),
        reason: e.to_string(),
    })?;
    parse_pair3_value(&v, file)
}

/// Parse and validate a 3D pair from a JSON value.
pub fn parse_pair3_value(v: &Value, file: &str) -> Result<Pair3File, Pair3FileError> {
    let inner_points = read_list(v, file, "inner")?;
    let outer_points = read_list(v, file, "outer")?;
    let pair = TolerancePair3::from_points(&inner_points, &outer_points).map_err(|source| {
        Pair3FileError::Pair {
            file: file.into(),
            source,
        }
    })?;
    let mut notes = Vec::new();
    for (name, poly) in [("inner", pair.inner()), ("outer", pair.outer())] {
        for &i in poly.non_extreme() {
            notes.push(format!(
                "warning: {file}: {name}[{i}] is not an extreme vertex (inside the hull, or on a face or edge); the convex hull is used"
            ));
        }
    }
    Ok(Pair3File {
        pair,
        inner_points,
        outer_points,
        notes,
    })
}
