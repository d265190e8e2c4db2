//! The toleranced part file for orienting with shape variation (Panahi,
//! Davoodi & van der Stappen, §2.1): every instance `P` satisfies
//! `P_I ⊆ P ⊆ P_E` and rotates about the given origin.
//!
//! JSON format (DESIGN.md, "File contracts"; extra fields are ignored):
//!
//! ```json
//! {
//!   "name": "toleranced hexagon",   // optional
//!   "inner": [[x, y], …],           // P_I: convex polygon, either orientation
//!   "outer": [[x, y], …],           // P_E: convex polygon, either orientation
//!   "origin": ["1/3", 0]            // optional, default [0, 0]
//! }
//! ```
//!
//! Validation (every failure is a typed [`TolerancedPartError`] naming the
//! field and vertex): at least three vertices, no repeated vertex, nonzero
//! area, strictly convex up to collinear vertices (collinear vertices are
//! removed and reported as a note), `P_I` strictly inside `P_E` (the paper
//! assumes disjoint boundaries, §2.1: a vertex of `P_I` *on* `∂P_E` is the
//! separate error [`TolerancedPartError::TouchingBoundaries`]) and the
//! origin **strictly** inside `P_I` (the paper's radius functions map into
//! `ℝ⁺`, §2.2, which needs `r_I > 0`; an origin on `∂P_I` makes `r_I` vanish
//! in some direction and is rejected as [`TolerancedPartError::OriginOnInnerBoundary`]).
//!
//! The validated [`TolerancedPart`] holds both polygons counter-clockwise,
//! **translated so that the origin is `(0, 0)`** (all radius functions are
//! about the origin), plus the origin itself to translate back.

use std::path::Path;

use serde_json::{Map, Value};

use crate::exact::{Rational, Sign, filtered_sign};
use crate::geom::{MAX_COORD_BITS, MAX_VERTICES, QPoint};

use super::number::{NumberError, json_kind, point_json, read_point, ring_json};

/// Largest toleranced part file read, in bytes.
pub const MAX_TOLERANCED_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// Which polygon of a toleranced part.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Which {
    /// `P_I`, field `inner`.
    Inner,
    /// `P_E`, field `outer`.
    Outer,
}

impl Which {
    /// The JSON field name.
    pub fn field(self) -> &'static str {
        match self {
            Which::Inner => "inner",
            Which::Outer => "outer",
        }
    }
}

/// Why a toleranced part cannot be used. Every message names the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TolerancedPartError {
    /// The file cannot be read.
    #[error("{file}: cannot read the file: {source}")]
    Io {
        /// The file.
        file: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// Over [`MAX_TOLERANCED_FILE_BYTES`].
    #[error("{file}: the file is larger than {limit} bytes")]
    TooLarge {
        /// The file.
        file: String,
        /// The limit.
        limit: u64,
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
    /// A field is missing or has the wrong shape.
    #[error("{file}: field {field}: {problem}")]
    Field {
        /// The file.
        file: String,
        /// Field path, e.g. `inner[2][0]`.
        field: String,
        /// What is wrong and how to fix it.
        problem: String,
    },
    /// A polygon is not a proper polygon (too few vertices, repeated vertex,
    /// zero area, too many vertices, too many bits).
    #[error("{file}: field {}: {problem}", which.field())]
    InvalidPolygon {
        /// The file.
        file: String,
        /// Which polygon.
        which: Which,
        /// What is wrong and the fix.
        problem: String,
    },
    /// A polygon is not convex (reflex vertex).
    #[error(
        "{file}: field {}: polygon is not convex at vertex {vertex} ({x}, {y}); P_I and P_E must be convex (use the convex hull)",
        which.field()
    )]
    NotConvex {
        /// The file.
        file: String,
        /// Which polygon.
        which: Which,
        /// Vertex index as given in the file.
        vertex: usize,
        /// Approximate x.
        x: f64,
        /// Approximate y.
        y: f64,
    },
    /// A vertex of `P_I` lies outside `P_E`.
    #[error(
        "{file}: P_I is not contained in P_E: inner[{vertex}] ({x}, {y}) lies outside outer; enlarge outer or shrink inner"
    )]
    NotContained {
        /// The file.
        file: String,
        /// Index of the inner vertex (as given).
        vertex: usize,
        /// Approximate x.
        x: f64,
        /// Approximate y.
        y: f64,
    },
    /// A vertex of `P_I` lies on `∂P_E` (the paper requires disjoint boundaries).
    #[error(
        "{file}: the boundaries of P_I and P_E touch: inner[{vertex}] ({x}, {y}) lies on the boundary of outer; the paper (§2.1) requires disjoint boundaries, move it strictly inside"
    )]
    TouchingBoundaries {
        /// The file.
        file: String,
        /// Index of the inner vertex (as given).
        vertex: usize,
        /// Approximate x.
        x: f64,
        /// Approximate y.
        y: f64,
    },
    /// The origin is outside `P_I`.
    #[error(
        "{file}: field origin ({x}, {y}) lies outside P_I; every instance rotates about the origin, which must be strictly inside inner"
    )]
    OriginOutsideInner {
        /// The file.
        file: String,
        /// Approximate x.
        x: f64,
        /// Approximate y.
        y: f64,
    },
    /// The origin is on `∂P_I` (r_I would vanish in some direction).
    #[error(
        "{file}: field origin ({x}, {y}) lies on the boundary of P_I; the radius functions must be positive (paper §2.2), put the origin strictly inside inner"
    )]
    OriginOnInnerBoundary {
        /// The file.
        file: String,
        /// Approximate x.
        x: f64,
        /// Approximate y.
        y: f64,
    },
}

/// A validated toleranced part: `P_I`, `P_E` counter-clockwise, strictly
/// convex, translated so that the origin is `(0, 0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct TolerancedPart {
    /// Optional name.
    pub name: Option<String>,
    /// `P_I` (origin at (0,0)), counter-clockwise, no collinear vertex.
    pub inner: Vec<QPoint>,
    /// `P_E` (origin at (0,0)), counter-clockwise, no collinear vertex.
    pub outer: Vec<QPoint>,
    /// The origin in the file's coordinates.
    pub origin: QPoint,
    /// Notes about the input (removed collinear vertices, reversed rings).
    pub notes: Vec<String>,
}

fn cross3(a: &QPoint, b: &QPoint, c: &QPoint) -> Rational {
    let (ux, uy) = (&b.x - &a.x, &b.y - &a.y);
    let (vx, vy) = (&c.x - &a.x, &c.y - &a.y);
    &ux * &vy - &uy * &vx
}

/// Sign of [`cross3`]`(a, b, c)`, filtered: an interval enclosure from the
/// coordinates' f64 enclosures decides unless it contains zero, then the
/// exact products do.
fn orient(a: &QPoint, b: &QPoint, c: &QPoint) -> Sign {
    let (ax, ay) = (a.x.enclosure(), a.y.enclosure());
    let (ux, uy) = (b.x.enclosure() - ax, b.y.enclosure() - ay);
    let (vx, vy) = (c.x.enclosure() - ax, c.y.enclosure() - ay);
    filtered_sign(ux * vy - uy * vx, || cross3(a, b, c))
}

fn twice_area(r: &[QPoint]) -> Rational {
    let mut s = Rational::ZERO;
    for i in 0..r.len() {
        let (a, b) = (&r[i], &r[(i + 1) % r.len()]);
        s += &(&a.x * &b.y - &a.y * &b.x);
    }
    s
}

/// Normalise one polygon: counter-clockwise, collinear vertices removed,
/// convexity checked. Returns the polygon and, for each kept vertex, its
/// index in the input.
fn normalize(
    file: &str,
    which: Which,
    pts: Vec<QPoint>,
    notes: &mut Vec<String>,
) -> Result<(Vec<QPoint>, Vec<usize>), TolerancedPartError> {
    let bad = |problem: String| TolerancedPartError::InvalidPolygon {
        file: file.to_string(),
        which,
        problem,
    };
    if pts.len() > MAX_VERTICES {
        return Err(bad(format!(
            "{} vertices, more than the limit {MAX_VERTICES}",
            pts.len()
        )));
    }
    if pts.len() < 3 {
        return Err(bad(format!(
            "{} vertices; a polygon needs at least 3",
            pts.len()
        )));
    }
    for (i, p) in pts.iter().enumerate() {
        for (k, c) in [("0", &p.x), ("1", &p.y)] {
            if c.bit_size() > MAX_COORD_BITS {
                return Err(bad(format!(
                    "coordinate [{i}][{k}] has {} bits, more than the limit {MAX_COORD_BITS}; round it",
                    c.bit_size()
                )));
            }
        }
    }
    for i in 0..pts.len() {
        let j = (i + 1) % pts.len();
        if pts[i] == pts[j] {
            return Err(bad(format!(
                "vertices {i} and {j} coincide; remove the repeated vertex"
            )));
        }
    }
    let area = twice_area(&pts);
    if area.is_zero() {
        return Err(bad("the polygon has zero area".into()));
    }
    let mut idx: Vec<usize> = (0..pts.len()).collect();
    let mut pts = pts;
    if area < Rational::ZERO {
        pts.reverse();
        idx.reverse();
        notes.push(format!(
            "{}: given clockwise, reversed to counter-clockwise",
            which.field()
        ));
    }
    // Remove collinear vertices, then check convexity. A removal changes
    // only the turns at the two neighbours, so they are re-examined (a
    // worklist over a linked ring: O(n) turns in all, where restarting the
    // scan after each removal took O(n²)).
    let n0 = pts.len();
    let mut prev: Vec<usize> = (0..n0).map(|i| (i + n0 - 1) % n0).collect();
    let mut next: Vec<usize> = (0..n0).map(|i| (i + 1) % n0).collect();
    let mut alive = vec![true; n0];
    let mut left = n0;
    let mut work: Vec<usize> = (0..n0).rev().collect();
    let mut removed: Vec<usize> = Vec::new();
    while let Some(i) = work.pop() {
        if !alive[i] {
            continue;
        }
        if left < 3 {
            break;
        }
        let (a, b) = (prev[i], next[i]);
        if cross3(&pts[a], &pts[i], &pts[b]).is_zero() {
            alive[i] = false;
            left -= 1;
            next[a] = b;
            prev[b] = a;
            removed.push(i);
            work.push(b);
            work.push(a);
        }
    }
    if left < 3 {
        return Err(bad("fewer than 3 non-collinear vertices".into()));
    }
    removed.sort_unstable_by_key(|&i| idx[i]);
    for &i in &removed {
        notes.push(format!(
            "{}[{}]: collinear with its neighbours, removed",
            which.field(),
            idx[i]
        ));
    }
    for i in (0..n0).filter(|&i| alive[i]) {
        if cross3(&pts[prev[i]], &pts[i], &pts[next[i]]) < Rational::ZERO {
            let p = &pts[i];
            return Err(TolerancedPartError::NotConvex {
                file: file.to_string(),
                which,
                vertex: idx[i],
                x: p.x.to_f64(),
                y: p.y.to_f64(),
            });
        }
    }
    let keep: Vec<usize> = (0..n0).filter(|&i| alive[i]).collect();
    let idx: Vec<usize> = keep.iter().map(|&i| idx[i]).collect();
    let pts: Vec<QPoint> = keep.into_iter().map(|i| pts[i].clone()).collect();
    // A convex polygon's boundary winds once: the turning must total 2π.
    // With all left turns and positive area, check simplicity by the angular
    // order of edges (a star-shaped self-overlap would wind twice).
    let n = pts.len();
    let mut wraps = 0usize;
    for i in 0..n {
        let (a, b, c) = (&pts[i], &pts[(i + 1) % n], &pts[(i + 2) % n]);
        let e1 = (&b.x - &a.x, &b.y - &a.y);
        let e2 = (&c.x - &b.x, &c.y - &b.y);
        // Count how often the edge direction crosses the +x axis upward
        // from below (half-plane test, exact).
        let below1 = e1.1 < Rational::ZERO || (e1.1.is_zero() && e1.0 < Rational::ZERO);
        let below2 = e2.1 < Rational::ZERO || (e2.1.is_zero() && e2.0 < Rational::ZERO);
        if below1 && !below2 {
            wraps += 1;
        }
    }
    if wraps != 1 {
        return Err(bad(
            "the boundary winds more than once (self-overlapping); give a simple convex polygon"
                .into(),
        ));
    }
    Ok((pts, idx))
}

/// Where a point is relative to a strictly convex ccw polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConvexLocation {
    /// Strictly inside.
    Inside,
    /// On the boundary.
    Boundary,
    /// Outside.
    Outside,
}

/// Exact location of `p` relative to the convex ccw polygon `poly`, in
/// `O(log n)` exact orientation tests: a binary search over the fan of
/// diagonals from vertex 0 finds the wedge `v_0 v_i v_{i+1}` that holds `p`,
/// then one test against the edge `v_i v_{i+1}` decides. Points on the
/// support lines of the two edges at vertex 0 (where the fan's wedges are
/// closed or, for a collinear vertex 0, degenerate) and polygons with fewer
/// than 6 vertices take the linear scan [`locate_in_convex_linear`], so
/// boundary points are classified exactly as the edge-by-edge definition
/// does. `poly` must be convex (collinear vertices allowed) and
/// counter-clockwise; for any other ring the answer is unspecified.
pub fn locate_in_convex(p: &QPoint, poly: &[QPoint]) -> ConvexLocation {
    let n = poly.len();
    if n < 6 {
        return locate_in_convex_linear(p, poly);
    }
    // cross(v_i - v_0, p - v_0): >= 0 iff p is on or left of the diagonal.
    let side = |i: usize| orient(&poly[0], &poly[i], p);
    let first = side(1);
    let last = side(n - 1);
    if first == Sign::Negative || last == Sign::Positive {
        // Strictly right of edge v_0 v_1, or strictly right of edge v_{n-1} v_0.
        return ConvexLocation::Outside;
    }
    if first == Sign::Zero || last == Sign::Zero {
        return locate_in_convex_linear(p, poly);
    }
    // side(lo) = Positive-or-zero, side(hi) = Negative.
    let (mut lo, mut hi) = (1usize, n - 1);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if side(mid) == Sign::Negative {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    match orient(&poly[lo], &poly[hi], p) {
        Sign::Negative => ConvexLocation::Outside,
        Sign::Zero => ConvexLocation::Boundary,
        Sign::Positive => ConvexLocation::Inside,
    }
}

/// [`locate_in_convex`] by the definition: `p` against every edge's line,
/// `O(n)` exact orientation tests. The reference for the fast path's tests
/// and its fallback on the support lines at vertex 0.
pub fn locate_in_convex_linear(p: &QPoint, poly: &[QPoint]) -> ConvexLocation {
    let n = poly.len();
    let mut on = false;
    for i in 0..n {
        match orient(&poly[i], &poly[(i + 1) % n], p) {
            Sign::Negative => return ConvexLocation::Outside,
            Sign::Zero => on = true,
            Sign::Positive => {}
        }
    }
    if on {
        ConvexLocation::Boundary
    } else {
        ConvexLocation::Inside
    }
}

impl TolerancedPart {
    /// Validate a toleranced part given in file coordinates (see the module
    /// docs for every check). `file` names the source in errors.
    pub fn new(
        inner: Vec<QPoint>,
        outer: Vec<QPoint>,
        origin: QPoint,
        name: Option<String>,
        file: &str,
    ) -> Result<TolerancedPart, TolerancedPartError> {
        let mut notes = Vec::new();
        let (inner, iidx) = normalize(file, Which::Inner, inner, &mut notes)?;
        let (outer, _) = normalize(file, Which::Outer, outer, &mut notes)?;
        for (p, &k) in inner.iter().zip(&iidx) {
            match locate_in_convex(p, &outer) {
                ConvexLocation::Inside => {}
                ConvexLocation::Boundary => {
                    return Err(TolerancedPartError::TouchingBoundaries {
                        file: file.into(),
                        vertex: k,
                        x: p.x.to_f64(),
                        y: p.y.to_f64(),
                    });
                }
                ConvexLocation::Outside => {
                    return Err(TolerancedPartError::NotContained {
                        file: file.into(),
                        vertex: k,
                        x: p.x.to_f64(),
                        y: p.y.to_f64(),
                    });
                }
            }
        }
        match locate_in_convex(&origin, &inner) {
            ConvexLocation::Inside => {}
            ConvexLocation::Boundary => {
                return Err(TolerancedPartError::OriginOnInnerBoundary {
                    file: file.into(),
                    x: origin.x.to_f64(),
                    y: origin.y.to_f64(),
                });
            }
            ConvexLocation::Outside => {
                return Err(TolerancedPartError::OriginOutsideInner {
                    file: file.into(),
                    x: origin.x.to_f64(),
                    y: origin.y.to_f64(),
                });
            }
        }
        let shift = |p: &QPoint| QPoint::new(&p.x - &origin.x, &p.y - &origin.y);
        Ok(TolerancedPart {
            name,
            inner: inner.iter().map(shift).collect(),
            outer: outer.iter().map(shift).collect(),
            origin,
            notes,
        })
    }

    /// Total vertex count `n = |P_I| + |P_E|`.
    pub fn n(&self) -> usize {
        self.inner.len() + self.outer.len()
    }

    /// A label for messages.
    pub fn label(&self) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| "toleranced part".into())
    }

    /// The part as a JSON object in file coordinates (exact strings), the
    /// same schema as the input.
    pub fn to_json(&self) -> Value {
        let back = |p: &QPoint| QPoint::new(&p.x + &self.origin.x, &p.y + &self.origin.y);
        let mut m = Map::new();
        if let Some(n) = &self.name {
            m.insert("name".into(), Value::String(n.clone()));
        }
        let inner: Vec<QPoint> = self.inner.iter().map(back).collect();
        let outer: Vec<QPoint> = self.outer.iter().map(back).collect();
        m.insert("inner".into(), ring_json(&inner));
        m.insert("outer".into(), ring_json(&outer));
        m.insert("origin".into(), point_json(&self.origin));
        Value::Object(m)
    }
}

/// `true` when a JSON value looks like a toleranced part (has `inner` and
/// `outer` and no `outline`). Used by the CLI to route `plan`.
pub fn is_toleranced_json(v: &Value) -> bool {
    v.get("inner").is_some() && v.get("outer").is_some() && v.get("outline").is_none()
}

fn field_err(file: &str, field: &str, problem: impl std::fmt::Display) -> TolerancedPartError {
    TolerancedPartError::Field {
        file: file.into(),
        field: field.into(),
        problem: problem.to_string(),
    }
}

fn number_err(file: &str, e: NumberError) -> TolerancedPartError {
    let msg = e.to_string();
    field_err(file, "", msg)
}

fn read_ring(
    obj: &Map<String, Value>,
    key: &str,
    file: &str,
) -> Result<Vec<QPoint>, TolerancedPartError> {
    match obj.get(key) {
        None => Err(field_err(
            file,
            key,
            "missing; a toleranced part needs `inner` and `outer` as [[x, y], …]",
        )),
        Some(Value::Array(items)) => items
            .iter()
            .enumerate()
            .map(|(i, p)| read_point(p, &format!("{key}[{i}]")).map_err(|e| number_err(file, e)))
            .collect(),
        Some(other) => Err(field_err(
            file,
            key,
            format!(
                "expected an array of points [[x, y], …], found {}",
                json_kind(other)
            ),
        )),
    }
}

/// Parse and validate a toleranced part from a JSON value.
pub fn toleranced_part_from_json(
    v: &Value,
    file: &str,
) -> Result<TolerancedPart, TolerancedPartError> {
    let Value::Object(obj) = v else {
        return Err(field_err(
            file,
            "(top level)",
            format!(
                "expected an object with `inner` and `outer`, found {}",
                json_kind(v)
            ),
        ));
    };
    let inner = read_ring(obj, "inner", file)?;
    let outer = read_ring(obj, "outer", file)?;
    let origin = match obj.get("origin") {
        None | Some(Value::Null) => QPoint::new(Rational::ZERO, Rational::ZERO),
        Some(o) => read_point(o, "origin").map_err(|e| number_err(file, e))?,
    };
    let name = match obj.get("name") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(other) => {
            return Err(field_err(
                file,
                "name",
                format!("expected a string, found {}", json_kind(other)),
            ));
        }
    };
    TolerancedPart::new(inner, outer, origin, name, file)
}

/// Parse and validate a toleranced part file's text.
pub fn parse_toleranced_part(
    text: &str,
    file: &str,
) -> Result<TolerancedPart, TolerancedPartError> {
    let v: Value = serde_json::from_str(text).map_err(|e| TolerancedPartError::Json {
        file: file.into(),
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })?;
    toleranced_part_from_json(&v, file)
}

/// Load and validate a toleranced part file.
pub fn load_toleranced_part(path: &Path) -> Result<TolerancedPart, TolerancedPartError> {
    let file = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|source| TolerancedPartError::Io {
        file: file.clone(),
        source,
    })?;
    if meta.len() > MAX_TOLERANCED_FILE_BYTES {
        return Err(TolerancedPartError::TooLarge {
            file,
            limit: MAX_TOLERANCED_FILE_BYTES,
        });
    }
    let text = std::fs::read_to_string(path).map_err(|source| TolerancedPartError::Io {
        file: file.clone(),
        source,
    })?;
    parse_toleranced_part(&text, &file)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq(h: i64) -> Value {
        serde_json::json!([[-h, -h], [h, -h], [h, h], [-h, h]])
    }

    fn parse(v: Value) -> Result<TolerancedPart, TolerancedPartError> {
        toleranced_part_from_json(&v, "t.json")
    }

    #[test]
    fn valid_part_is_translated_to_the_origin() {
        let p = parse(serde_json::json!({"inner": sq(1), "outer": sq(3), "origin": ["1/2", 0]}))
            .unwrap();
        assert_eq!(
            p.inner[0],
            QPoint::new(Rational::from_frac(-3, 2).unwrap(), Rational::from_int(-1))
        );
        assert_eq!(p.n(), 8);
    }

    #[test]
    fn inner_not_contained_is_rejected() {
        let e = parse(serde_json::json!({"inner": sq(3), "outer": sq(2)})).unwrap_err();
        assert!(matches!(e, TolerancedPartError::NotContained { .. }), "{e}");
    }

    #[test]
    fn touching_boundaries_are_rejected() {
        let e = parse(serde_json::json!({"inner": [[-1,-1],[2,-1],[0,1]], "outer": sq(2)}))
            .unwrap_err();
        assert!(
            matches!(e, TolerancedPartError::TouchingBoundaries { vertex: 1, .. }),
            "{e}"
        );
    }

    #[test]
    fn non_convex_is_rejected() {
        let e = parse(
            serde_json::json!({"inner": sq(1), "outer": [[-3,-3],[3,-3],[0,0],[3,3],[-3,3]]}),
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                TolerancedPartError::NotConvex {
                    which: Which::Outer,
                    vertex: 2,
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn origin_outside_or_on_boundary_is_rejected() {
        let e = parse(serde_json::json!({"inner": sq(1), "outer": sq(3), "origin": [2, 0]}))
            .unwrap_err();
        assert!(
            matches!(e, TolerancedPartError::OriginOutsideInner { .. }),
            "{e}"
        );
        let e = parse(serde_json::json!({"inner": sq(1), "outer": sq(3), "origin": [1, 0]}))
            .unwrap_err();
        assert!(
            matches!(e, TolerancedPartError::OriginOnInnerBoundary { .. }),
            "{e}"
        );
    }

    #[test]
    fn degenerate_polygons_are_rejected_and_collinear_vertices_removed() {
        assert!(matches!(
            parse(serde_json::json!({"inner": [[0,0],[1,0]], "outer": sq(3)})).unwrap_err(),
            TolerancedPartError::InvalidPolygon { .. }
        ));
        assert!(matches!(
            parse(serde_json::json!({"inner": [[0,0],[1,0],[2,0]], "outer": sq(3)})).unwrap_err(),
            TolerancedPartError::InvalidPolygon { .. }
        ));
        let p = parse(
            serde_json::json!({"inner": [[-1,-1],[0,-1],[1,-1],[1,1],[-1,1]], "outer": sq(3)}),
        )
        .unwrap();
        assert_eq!(p.inner.len(), 4);
        assert!(!p.notes.is_empty());
        assert!(parse(serde_json::json!({"inner": sq(1)})).is_err());
        assert!(parse(serde_json::json!({"inner": sq(1), "outer": [[0, "x"]]})).is_err());
    }

    #[test]
    fn long_collinear_runs_are_removed_in_one_pass() {
        // A square with 200 vertices on every side: the worklist removes the
        // 796 collinear ones and names each once.
        let k = 200i64;
        let mut ring = Vec::new();
        for i in 0..k {
            ring.push(serde_json::json!([-k + 2 * i, -k]));
        }
        for i in 0..k {
            ring.push(serde_json::json!([k, -k + 2 * i]));
        }
        for i in 0..k {
            ring.push(serde_json::json!([k - 2 * i, k]));
        }
        for i in 0..k {
            ring.push(serde_json::json!([-k, k - 2 * i]));
        }
        let p = parse(serde_json::json!({"inner": sq(1), "outer": ring})).unwrap();
        assert_eq!(p.outer.len(), 4);
        assert_eq!(p.notes.len(), 4 * (k as usize - 1));
        assert!(p.notes[0].starts_with("outer[1]:"), "{}", p.notes[0]);
    }
}

/// The fan search of [`locate_in_convex`] against the edge-by-edge
/// definition [`locate_in_convex_linear`], on generated convex polygons
/// (strictly convex, and with collinear vertices inserted — also at vertex
/// 0) and query points on every vertex, edge, extended edge line and fan
/// diagonal, plus scattered points.
#[cfg(test)]
mod locate_props {
    use super::*;
    use crate::geom::convex_hull;
    use proptest::prelude::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from_frac(n, d).unwrap()
    }

    fn lerp(a: &QPoint, b: &QPoint, t: &Rational) -> QPoint {
        QPoint::new(&a.x + &(&(&b.x - &a.x) * t), &a.y + &(&(&b.y - &a.y) * t))
    }

    fn ring(pts: &[(i64, i64)], rot: usize, collinear: bool) -> Vec<QPoint> {
        let pts: Vec<QPoint> = pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        let h = convex_hull(&pts);
        let mut r = Vec::new();
        for i in 0..h.len() {
            r.push(h[i].clone());
            if collinear && i % 2 == 0 {
                r.push(lerp(&h[i], &h[(i + 1) % h.len()], &q(1, 3)));
            }
        }
        if !r.is_empty() {
            let k = rot % r.len();
            r.rotate_left(k);
        }
        r
    }

    fn queries(r: &[QPoint], extra: &[(i64, i64)]) -> Vec<QPoint> {
        let n = r.len();
        let mut out: Vec<QPoint> = extra
            .iter()
            .map(|&(x, y)| QPoint::from_ints(x, y))
            .collect();
        for i in 0..n {
            let (a, b) = (&r[i], &r[(i + 1) % n]);
            out.push(a.clone());
            for t in [q(1, 2), q(-1, 2), q(3, 2), q(1, 7)] {
                out.push(lerp(a, b, &t));
            }
            for t in [q(1, 2), q(1, 1), q(3, 2), q(999, 1000), q(1001, 1000)] {
                out.push(lerp(&r[0], a, &t));
            }
        }
        out
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(600))]
        #[test]
        fn fan_locate_agrees_with_the_edge_scan(
            pts in proptest::collection::vec((-30i64..30, -30i64..30), 3..40),
            extra in proptest::collection::vec((-35i64..35, -35i64..35), 0..16),
            rot in 0usize..80,
            collinear in any::<bool>(),
        ) {
            let r = ring(&pts, rot, collinear);
            prop_assume!(r.len() >= 3);
            for p in queries(&r, &extra) {
                prop_assert_eq!(
                    locate_in_convex(&p, &r),
                    locate_in_convex_linear(&p, &r),
                    "p = {:?}", p
                );
            }
        }
    }
}
