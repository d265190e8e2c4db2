//! Points of ℝ³ with rational coordinates for the 3D checkers
//! (`com_locus_3d`, `com_locus_3d_solid`, `convex_polytope_3d`): exact
//! vector arithmetic, the exact text of a point, and the readers of a
//! certificate's exact numbers and points (errors are `Malformed` of the
//! checker's kind, naming the field).
//!
//! The checker's own code: it imports only `exact` and `io`, never `geom3`
//! or `locus3d`.

use serde_json::Value;

use crate::exact::Rational;
use crate::io::number::read_number;

use super::document::DocumentError;

/// A point (or vector) of ℝ³ with rational coordinates.
pub(super) type P3 = [Rational; 3];

/// `a + b`.
pub(super) fn add(a: &P3, b: &P3) -> P3 {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

/// `a − b`.
pub(super) fn sub(a: &P3, b: &P3) -> P3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

/// `k·a`.
pub(super) fn scale(a: &P3, k: &Rational) -> P3 {
    [&a[0] * k, &a[1] * k, &a[2] * k]
}

/// `−a`.
pub(super) fn neg(a: &P3) -> P3 {
    [-a[0].clone(), -a[1].clone(), -a[2].clone()]
}

/// `⟨a, b⟩`.
pub(super) fn dot(a: &P3, b: &P3) -> Rational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// `a × b`.
pub(super) fn cross(a: &P3, b: &P3) -> P3 {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// Whether `a` is the zero vector.
pub(super) fn is_zero(a: &P3) -> bool {
    a.iter().all(Rational::is_zero)
}

/// `(x, y, z)` with exact coordinates, for violation reasons.
pub(super) fn text(p: &P3) -> String {
    format!(
        "({}, {}, {})",
        p[0].to_exact_string(),
        p[1].to_exact_string(),
        p[2].to_exact_string()
    )
}

/// Reads exact numbers and points of a certificate of one kind; every error
/// is [`DocumentError::Malformed`] of that kind, naming the field.
#[derive(Clone, Copy, Debug)]
pub(super) struct Reader {
    kind: &'static str,
}

impl Reader {
    /// A reader for certificates of `kind`.
    pub(super) const fn new(kind: &'static str) -> Reader {
        Reader { kind }
    }

    /// The certificate is malformed for `reason`.
    pub(super) fn malformed(&self, reason: impl Into<String>) -> DocumentError {
        DocumentError::Malformed {
            kind: self.kind.into(),
            reason: reason.into(),
        }
    }

    /// The exact number at field `path`.
    pub(super) fn num(&self, v: &Value, path: &str) -> Result<Rational, DocumentError> {
        read_number(v, path).map_err(|e| self.malformed(e.to_string()))
    }

    /// The point `[x, y, z]` at field `path`.
    pub(super) fn point(&self, v: &Value, path: &str) -> Result<P3, DocumentError> {
        match v.as_array().map(Vec::as_slice) {
            Some([x, y, z]) => Ok([
                self.num(x, &format!("{path}[0]"))?,
                self.num(y, &format!("{path}[1]"))?,
                self.num(z, &format!("{path}[2]"))?,
            ]),
            _ => Err(self.malformed(format!("field `{path}`: expected a point [x, y, z]"))),
        }
    }

    /// The array of at most `limit` points at field `path`.
    pub(super) fn points(
        &self,
        v: &Value,
        path: &str,
        limit: usize,
    ) -> Result<Vec<P3>, DocumentError> {
        let a = v.as_array().ok_or_else(|| {
            self.malformed(format!("field `{path}`: expected an array of [x, y, z]"))
        })?;
        if a.len() > limit {
            return Err(self.malformed(format!(
                "field `{path}`: {} entries exceed the limit {limit}",
                a.len()
            )));
        }
        a.iter()
            .enumerate()
            .map(|(i, p)| self.point(p, &format!("{path}[{i}]")))
            .collect()
    }
}
