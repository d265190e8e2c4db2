//! The part file: JSON (or a DXF drawing) → [`Part`], and [`Part`] → JSON.
//!
//! JSON format (DESIGN.md, "File contracts"; extra fields are allowed and
//! ignored):
//!
//! ```json
//! {
//!   "name": "L bracket",            // optional
//!   "units": "mm",                  // optional
//!   "outline": [[0, 0], [60, 0], ["60", "20"], …],
//!   "holes": [[[x, y], …], …],      // optional
//!   "center_of_mass": ["1/3", 2]    // optional override of the centroid
//! }
//! ```
//!
//! Numbers are JSON numbers (exact binary value) or exact strings; see
//! [`number`](super::number). Rings may be given in either orientation; the
//! part holds them normalized.

use std::fmt;
use std::io::Read;
use std::path::Path;

use serde_json::{Map, Value};

use crate::exact::Rational;
use crate::geom::{
    MAX_VERTICES, Part, PartError, QPoint, QRegion, RegionIssue, RegionNote, area_centroid,
    format_issues,
};

use super::dxf_import::{DxfImportError, DxfOptions, import_dxf};
use super::number::{
    NumberError, approx_json, exact_json, insert_exact, json_kind, point_approx_json, point_json,
    read_point, ring_approx_json, ring_json,
};

/// Largest part file read, in bytes.
pub const MAX_PART_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Why a part file cannot be loaded. Every message names the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PartFileError {
    /// The file cannot be read.
    #[error("{file}: cannot read the file: {source}")]
    Io {
        /// The file.
        file: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file is over [`MAX_PART_FILE_BYTES`].
    #[error("{file}: the file is larger than {limit} bytes; part files must be smaller")]
    TooLarge {
        /// The file.
        file: String,
        /// The limit.
        limit: u64,
    },
    /// The extension is not `.json` or `.dxf`.
    #[error("{file}: unknown part file type; use a .json part file or a .dxf drawing")]
    UnknownFormat {
        /// The file.
        file: String,
    },
    /// Not valid JSON.
    #[error("{file}:{line}:{column}: malformed JSON: {message}")]
    Json {
        /// The file.
        file: String,
        /// Line (from 1).
        line: usize,
        /// Column (from 1).
        column: usize,
        /// The parser's message.
        message: String,
    },
    /// A field is missing or has the wrong shape or value.
    #[error("{file}: field {field}: {problem}")]
    Field {
        /// The file.
        file: String,
        /// The field path, e.g. `outline[3][1]`.
        field: String,
        /// What is wrong and how to fix it.
        problem: String,
    },
    /// The region fails validation; every issue is listed, one per line.
    #[error("{file}: invalid part region ({} issue(s)):\n{}{}", issues.len(), format_issues(issues), legend(ring_sources))]
    Region {
        /// The file.
        file: String,
        /// Every issue.
        issues: Vec<RegionIssue>,
        /// Where each ring came from, for DXF input (e.g. `hole 0 = entity
        /// #3 (LWPOLYLINE, handle 2B)`); empty for JSON.
        ring_sources: Vec<String>,
    },
    /// The part cannot be built (center-of-mass override problems).
    #[error("{file}: {source}")]
    Part {
        /// The file.
        file: String,
        /// The reason.
        source: Box<PartError>,
    },
    /// The DXF drawing cannot be imported.
    #[error("{file}: {source}")]
    Dxf {
        /// The file.
        file: String,
        /// The reason.
        source: Box<DxfImportError>,
    },
}

fn legend(sources: &[String]) -> String {
    if sources.is_empty() {
        return String::new();
    }
    let mut s = String::from("\n  rings:");
    for line in sources {
        s.push_str("\n    ");
        s.push_str(line);
    }
    s
}

fn field_err(file: &str, field: &str, problem: impl fmt::Display) -> PartFileError {
    PartFileError::Field {
        file: file.to_string(),
        field: field.to_string(),
        problem: problem.to_string(),
    }
}

fn number_err(file: &str, e: NumberError) -> PartFileError {
    let (field, problem) = match &e {
        NumberError::WrongType { path, .. }
        | NumberError::Malformed { path, .. }
        | NumberError::NotFinite { path, .. }
        | NumberError::TooLong { path, .. }
        | NumberError::TooLarge { path, .. }
        | NumberError::NotAPoint { path, .. } => {
            let msg = e.to_string();
            let problem = msg
                .strip_prefix(&format!("{path}: "))
                .map(str::to_string)
                .unwrap_or(msg.clone());
            (path.clone(), problem)
        }
    };
    PartFileError::Field {
        file: file.to_string(),
        field,
        problem,
    }
}

fn part_err(file: &str, e: PartError, ring_sources: Vec<String>) -> PartFileError {
    match e {
        PartError::InvalidRegion(issues) => PartFileError::Region {
            file: file.to_string(),
            issues,
            ring_sources,
        },
        other => PartFileError::Part {
            file: file.to_string(),
            source: Box::new(other),
        },
    }
}

fn read_ring(v: &Value, path: &str, file: &str) -> Result<Vec<QPoint>, PartFileError> {
    let Value::Array(items) = v else {
        return Err(field_err(
            file,
            path,
            format!(
                "expected an array of points [[x, y], …], found {}",
                json_kind(v)
            ),
        ));
    };
    let mut ring = Vec::with_capacity(items.len());
    for (i, p) in items.iter().enumerate() {
        ring.push(match plain_integer_point(p) {
            Some(q) => q,
            None => read_point(p, &format!("{path}[{i}]")).map_err(|e| number_err(file, e))?,
        });
    }
    Ok(ring)
}

/// Longest digit string [`plain_integer`] reads itself (any 18-digit
/// number fits an `i64`).
const PLAIN_INTEGER_DIGITS: usize = 18;

/// `[x, y]` with both coordinates plain integers: exactly the point
/// [`read_point`] reads, without building the field paths its errors would
/// name (anything else, valid or not, goes to [`read_point`]).
fn plain_integer_point(p: &Value) -> Option<QPoint> {
    let Value::Array(a) = p else {
        return None;
    };
    if a.len() != 2 {
        return None;
    }
    Some(QPoint::new(plain_integer(&a[0])?, plain_integer(&a[1])?))
}

/// A JSON integer in `i64`, or a string of an optional `-` and 1 to
/// [`PLAIN_INTEGER_DIGITS`] ASCII digits (no sign `+`, spaces, point or
/// exponent): its exact value, as [`read_number`](super::number::read_number)
/// gives it (well inside every size limit).
fn plain_integer(v: &Value) -> Option<Rational> {
    match v {
        Value::Number(n) => n.as_i64().map(Rational::from_int),
        Value::String(s) => {
            let (negative, digits) = match s.strip_prefix('-') {
                Some(d) => (true, d),
                None => (false, s.as_str()),
            };
            if digits.is_empty() || digits.len() > PLAIN_INTEGER_DIGITS {
                return None;
            }
            // At most 18 digits: no overflow.
            let mut m: i64 = 0;
            for b in digits.bytes() {
                if !b.is_ascii_digit() {
                    return None;
                }
                m = m * 10 + i64::from(b - b'0');
            }
            Some(Rational::from_int(if negative { -m } else { m }))
        }
        _ => None,
    }
}

fn optional_string(
    obj: &Map<String, Value>,
    key: &str,
    file: &str,
) -> Result<Option<String>, PartFileError> {
    match obj.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) => Ok(Some(s.clone())),
        Some(other) => Err(field_err(
            file,
            key,
            format!("expected a string, found {}", json_kind(other)),
        )),
    }
}

/// Parse a JSON part file's text. `file_label` names the file in errors.
pub fn parse_part_json(text: &str, file_label: &str) -> Result<Part, PartFileError> {
    parse_part_json_with_notes(text, file_label).map(|(p, _)| p)
}

/// Like [`parse_part_json`], also returning what validation repaired.
pub fn parse_part_json_with_notes(
    text: &str,
    file_label: &str,
) -> Result<(Part, Vec<RegionNote>), PartFileError> {
    let file = file_label;
    let v: Value = serde_json::from_str(text).map_err(|e| PartFileError::Json {
        file: file.to_string(),
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    parse_part_value_with_notes(&v, file)
}

/// Like [`parse_part_json`] for a part object already parsed as JSON (e.g.
/// the `part` field of a plan or certificate): the same checks and errors,
/// without writing the value out as text and parsing it again.
pub fn parse_part_value(v: &Value, file_label: &str) -> Result<Part, PartFileError> {
    parse_part_value_with_notes(v, file_label).map(|(p, _)| p)
}

/// Like [`parse_part_value`], also returning what validation repaired.
pub fn parse_part_value_with_notes(
    v: &Value,
    file_label: &str,
) -> Result<(Part, Vec<RegionNote>), PartFileError> {
    let file = file_label;
    let Value::Object(obj) = v else {
        return Err(field_err(
            file,
            "(top level)",
            format!(
                "expected a JSON object with an \"outline\" field, found {}",
                json_kind(v)
            ),
        ));
    };
    let Some(outline_v) = obj.get("outline") else {
        let hint = if obj.contains_key("inner") || obj.contains_key("outer") {
            "missing; this looks like a toleranced part (inner/outer), which is a different file type"
        } else {
            "missing; give the outline as an array of points [[x, y], …]"
        };
        return Err(field_err(file, "outline", hint));
    };
    let holes_v: &[Value] = match obj.get("holes") {
        None | Some(Value::Null) => &[],
        Some(Value::Array(a)) => a,
        Some(other) => {
            return Err(field_err(
                file,
                "holes",
                format!(
                    "expected an array of rings [[[x, y], …], …], found {}",
                    json_kind(other)
                ),
            ));
        }
    };
    // Count vertices before converting any number.
    let count = [outline_v]
        .into_iter()
        .chain(holes_v.iter())
        .map(|r| r.as_array().map_or(0, Vec::len))
        .sum::<usize>();
    if count > MAX_VERTICES {
        return Err(PartFileError::Region {
            file: file.to_string(),
            issues: vec![RegionIssue::TooManyVertices {
                count,
                limit: MAX_VERTICES,
            }],
            ring_sources: vec![],
        });
    }
    let outline = read_ring(outline_v, "outline", file)?;
    let holes = holes_v
        .iter()
        .enumerate()
        .map(|(k, h)| read_ring(h, &format!("holes[{k}]"), file))
        .collect::<Result<Vec<_>, _>>()?;
    let com = match obj.get("center_of_mass") {
        None | Some(Value::Null) => None,
        Some(c) => Some(read_point(c, "center_of_mass").map_err(|e| number_err(file, e))?),
    };
    let name = optional_string(obj, "name", file)?;
    let units = optional_string(obj, "units", file)?;
    Part::new_with_notes(QRegion { outline, holes }, com, name, units)
        .map_err(|e| part_err(file, e, vec![]))
}

/// A part together with the JSON part object it was made from by
/// [`parse_part_value`] — the only way to build one. Lets a producer that
/// has parsed a part object once hand both to a consumer that would parse
/// the same object again (e.g. `certify`'s closing self-check,
/// `check::with_part`), which then compares the objects instead.
#[derive(Clone, Debug)]
pub struct SourcedPart {
    part: Part,
    json: Value,
}

impl SourcedPart {
    /// Parse `json` with [`parse_part_value`] (same checks, same errors) and
    /// keep the object with its part.
    pub fn parse(json: Value, file_label: &str) -> Result<SourcedPart, PartFileError> {
        let part = parse_part_value(&json, file_label)?;
        Ok(SourcedPart { part, json })
    }

    /// The part parsed from [`SourcedPart::json`].
    pub fn part(&self) -> &Part {
        &self.part
    }

    /// The JSON part object, as given.
    pub fn json(&self) -> &Value {
        &self.json
    }
}

/// Import a DXF drawing's bytes as a part (see
/// [`dxf_import`](super::dxf_import)). The part's name is the file stem of
/// `file_label`; its units come from `$INSUNITS`.
pub fn parse_part_dxf(
    bytes: &[u8],
    file_label: &str,
    options: &DxfOptions,
) -> Result<(Part, Vec<RegionNote>), PartFileError> {
    let file = file_label;
    let imp = import_dxf(bytes, options).map_err(|source| PartFileError::Dxf {
        file: file.to_string(),
        source: Box::new(source),
    })?;
    let mut sources = vec![format!("outline = {}", imp.outline_entity)];
    sources.extend(
        imp.hole_entities
            .iter()
            .enumerate()
            .map(|(k, e)| format!("hole {k} = {e}")),
    );
    let name = Path::new(file)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned());
    Part::new_with_notes(imp.region, None, name, imp.units).map_err(|e| part_err(file, e, sources))
}

fn read_limited(path: &Path, file: &str) -> Result<Vec<u8>, PartFileError> {
    let io = |source| PartFileError::Io {
        file: file.to_string(),
        source,
    };
    let f = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    f.take(MAX_PART_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_PART_FILE_BYTES {
        return Err(PartFileError::TooLarge {
            file: file.to_string(),
            limit: MAX_PART_FILE_BYTES,
        });
    }
    Ok(bytes)
}

/// Load a part file, by extension: `.json` (part file) or `.dxf` (drawing,
/// imported with the default chord tolerance
/// [`DEFAULT_CHORD_TOLERANCE`](super::dxf_import::DEFAULT_CHORD_TOLERANCE)).
pub fn load_part(path: &Path) -> Result<Part, PartFileError> {
    load_part_with(path, &DxfOptions::default()).map(|(p, _)| p)
}

/// Like [`load_part`], with DXF options, also returning what validation
/// repaired.
pub fn load_part_with(
    path: &Path,
    dxf: &DxfOptions,
) -> Result<(Part, Vec<RegionNote>), PartFileError> {
    let file = path.display().to_string();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        Some("json") => {
            let bytes = read_limited(path, &file)?;
            let text = String::from_utf8(bytes).map_err(|_| PartFileError::Json {
                file: file.clone(),
                line: 0,
                column: 0,
                message: "the file is not UTF-8 text".to_string(),
            })?;
            parse_part_json_with_notes(&text, &file)
        }
        Some("dxf") => {
            let bytes = read_limited(path, &file)?;
            parse_part_dxf(&bytes, &file, dxf)
        }
        _ => Err(PartFileError::UnknownFormat { file }),
    }
}

/// A part as JSON that [`parse_part_json`] reads back to the same part:
/// exact strings, each with an `_f64` sibling for humans. `center_of_mass`
/// is written only when it was overridden; the computed values (area,
/// centroid, hull) are written under `"derived"` for reference.
pub fn part_to_json(part: &Part) -> Value {
    let mut obj = Map::new();
    if let Some(n) = &part.name {
        obj.insert("name".into(), Value::String(n.clone()));
    }
    if let Some(u) = &part.units {
        obj.insert("units".into(), Value::String(u.clone()));
    }
    insert_exact(
        &mut obj,
        "outline",
        ring_json(&part.region.outline),
        ring_approx_json(&part.region.outline),
    );
    if !part.region.holes.is_empty() {
        let holes = Value::Array(part.region.holes.iter().map(|h| ring_json(h)).collect());
        let approx = Value::Array(
            part.region
                .holes
                .iter()
                .map(|h| ring_approx_json(h))
                .collect(),
        );
        insert_exact(&mut obj, "holes", holes, approx);
    }
    if part.com_overridden {
        insert_exact(
            &mut obj,
            "center_of_mass",
            point_json(&part.com),
            point_approx_json(&part.com),
        );
    }
    let mut derived = Map::new();
    // `Part::area` and `Part::centroid`, from one pass over the rings.
    let (area, centroid) =
        area_centroid(&part.region).unwrap_or_else(|| (Rational::ZERO, part.com.clone()));
    insert_exact(&mut derived, "area", exact_json(&area), approx_json(&area));
    insert_exact(
        &mut derived,
        "centroid",
        point_json(&centroid),
        point_approx_json(&centroid),
    );
    insert_exact(
        &mut derived,
        "com",
        point_json(&part.com),
        point_approx_json(&part.com),
    );
    insert_exact(
        &mut derived,
        "hull",
        ring_json(&part.hull),
        ring_approx_json(&part.hull),
    );
    obj.insert("derived".into(), Value::Object(derived));
    Value::Object(obj)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_exact() {
        let text = r#"{"name": "t", "units": "mm", "outline": [[0, 0], ["1/3", 0], [0.1, "2"]],
                       "center_of_mass": ["1/10", "1/2"], "extra": true}"#;
        let p = parse_part_json(text, "t.json").unwrap();
        assert!(p.com_overridden);
        let back = parse_part_json(&part_to_json(&p).to_string(), "t2.json").unwrap();
        assert_eq!(back, p);
        let j = part_to_json(&p);
        assert_eq!(j["outline"][1], serde_json::json!(["1/3", "0"]));
        assert!(j["outline_f64"][1][0].as_f64().is_some());
        assert_eq!(
            j["derived"]["area_f64"].as_f64().map(|a| a > 0.0),
            Some(true)
        );
    }

    /// A part object parsed from a `Value` is the part parsed from its text,
    /// and an invalid one gets the same error (every issue with its place).
    #[test]
    fn value_and_text_parsing_agree_on_parts_and_errors() {
        let texts = [
            r#"{"outline": [[0, 0], ["3/2", 0], [1, "0.75"]], "name": "t"}"#,
            r#"{"outline": [[0, 0], [4, 0], [4, 4], [0, 4]], "holes": [[[1, 1], [2, 1], [2, 2], [1, 2]]], "center_of_mass": ["1.5", "2"]}"#,
            r#"{"outline": [[0, 0], [4, 4], [4, 0], [0, 4]]}"#,
            r#"{"outline": [[0, 0], [1, 1], [2, 2]]}"#,
            r#"{"outline": "none"}"#,
            r#"{"inner": []}"#,
            r#"[1, 2]"#,
        ];
        for t in texts {
            let v: Value = serde_json::from_str(t).unwrap();
            let a = parse_part_json_with_notes(t, "f.json").map_err(|e| e.to_string());
            let b = parse_part_value_with_notes(&v, "f.json").map_err(|e| e.to_string());
            assert_eq!(a, b, "{t}");
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(1000))]
        /// Strings of signs, digits, spaces, points and exponents: the
        /// plain-integer reader reads what `read_point` reads, or declines.
        #[test]
        fn plain_integer_reads_what_read_point_reads(t in "[-+0-9 .e]{0,3}[0-9]{0,19}") {
            let v = serde_json::json!([t, 1]);
            if let Some(f) = plain_integer_point(&v) {
                proptest::prop_assert_eq!(Some(f), super::read_point(&v, "p").ok());
            }
        }
    }

    /// The plain-integer fast path reads exactly what the general number
    /// reader reads, and leaves everything else (signs, spaces, decimals,
    /// overlong digit strings, bad text) to it, errors included.
    #[test]
    fn plain_integer_fast_path_agrees_with_read_point() {
        let items = [
            "0",
            "-0",
            "7",
            "-12",
            "007",
            "123456789012345678",
            "-999999999999999999",
            "1234567890123456789",
            "+5",
            " 5",
            "5 ",
            "1.0",
            "1e3",
            "1/2",
            "",
            "-",
            "x",
            "--1",
            "9223372036854775807",
        ];
        for t in items {
            let v = serde_json::json!([t, "3"]);
            let fast = plain_integer_point(&v);
            let slow = super::read_point(&v, "p").ok();
            if let Some(f) = &fast {
                assert_eq!(Some(f), slow.as_ref(), "{t}");
            }
            let plain = t.len() <= 19
                && t.len() > usize::from(t.starts_with('-'))
                && t.trim_start_matches('-').len() <= PLAIN_INTEGER_DIGITS
                && !t.starts_with("--")
                && t.trim_start_matches('-')
                    .bytes()
                    .all(|b| b.is_ascii_digit());
            assert_eq!(fast.is_some(), plain, "{t}");
        }
        for v in [
            serde_json::json!([1, -2]),
            serde_json::json!([i64::MAX, i64::MIN]),
            serde_json::json!([u64::MAX, 0]),
            serde_json::json!([0.5, 1]),
            serde_json::json!([1, 2, 3]),
            serde_json::json!([1, null]),
        ] {
            let fast = plain_integer_point(&v);
            let slow = super::read_point(&v, "p").ok();
            if fast.is_some() {
                assert_eq!(fast, slow, "{v}");
            }
        }
        assert!(plain_integer_point(&serde_json::json!([u64::MAX, 0])).is_none());
    }

    #[test]
    fn field_errors_name_file_and_field() {
        let e = parse_part_json(r#"{"outline": [[0,0],[1,0],[1,"x"]]}"#, "a.json").unwrap_err();
        let m = e.to_string();
        assert!(m.starts_with("a.json: field outline[2][1]:"), "{m}");
        let e = parse_part_json(r#"{"inner": []}"#, "b.json").unwrap_err();
        assert!(e.to_string().contains("toleranced"), "{e}");
        let e = parse_part_json(r#"[1]"#, "c.json").unwrap_err();
        assert!(e.to_string().contains("JSON object"));
        let e = parse_part_json(r#"{"outline": [[0,0],[1,0],[0,1]], "name": 3}"#, "d.json")
            .unwrap_err();
        assert!(e.to_string().contains("field name"));
        let e = parse_part_json("{\"outline\": [[0,0],\n [1,0]", "e.json").unwrap_err();
        assert!(matches!(e, PartFileError::Json { line: 2, .. }), "{e}");
    }

    #[test]
    fn region_errors_list_each_issue_on_its_own_line() {
        let e = parse_part_json(r#"{"outline": [[0,0],[10,0],[10,10],[0,10]], "holes": [[[20,20],[21,20],[21,21]], [[1,1],[2,2]]]}"#, "f.json")
            .unwrap_err();
        let m = e.to_string();
        assert_eq!(m.lines().count(), 3, "{m}");
        assert!(
            m.contains("hole 0 lies outside") && m.contains("hole 1 has only 2 distinct"),
            "{m}"
        );
    }

    #[test]
    fn dxf_bytes_become_a_part() {
        let mut bytes = Vec::new();
        super::super::dxf_import::bracket_drawing()
            .save(&mut bytes)
            .unwrap();
        let (p, _) = parse_part_dxf(&bytes, "dir/bracket.dxf", &DxfOptions::default()).unwrap();
        assert_eq!(p.name.as_deref(), Some("bracket"));
        assert_eq!(p.units.as_deref(), Some("mm"));
        assert_eq!(p.region.holes.len(), 1);
        assert!(p.area() > Rational::from_int(2900) && p.area() < Rational::from_int(2929));
    }
}
