//! One entry point for every certificate kind.
//!
//! A certificate is a JSON document with `format` = `"pushproof-certificate"`,
//! a `version` and a `kind`. [`check_document`] dispatches on `kind` to the
//! checker of that kind and returns a [`DocumentReport`]: valid or not, every
//! violation with its location (the step, box, direction or vertex it is
//! about), and the human summary lines the CLI prints. Claim proof bundles
//! (`proofs/*.json`) hold certificates of any kind and are checked through
//! this function.
//!
//! Adding a kind: write its checker in its own file under `check/` (only
//! `exact`, the exact part of `geom` and `io` may be imported) and add one
//! arm to [`check_document`] plus one line to [`KNOWN_KINDS`].

use serde::Serialize;
use serde_json::{Value, json};
use thiserror::Error;

use crate::io::certificate_file::{CERTIFICATE_FORMAT, Certificate};

use super::verify::{CheckReport, ViolationKind, check_certificate};

/// Every certificate kind [`check_document`] knows.
pub const KNOWN_KINDS: &[&str] = &[
    "perfect-part-plan",
    super::com_locus::KIND,
    super::com_locus_3d::KIND,
    super::locus_facts::KIND,
    super::convex_polytope_3d::KIND,
    "feeding-tolerance",
    "fixture-tolerance",
    "toleranced-push-plan",
    super::tolerance_claim_facts::KIND,
    super::half_interval_bound::KIND,
];

/// Why a document could not be checked at all (exit code 2, unusable input).
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum DocumentError {
    /// `format` is missing or not `"pushproof-certificate"`.
    #[error(
        "field `format`: expected \"{CERTIFICATE_FORMAT}\", found {found}; this is not a pushproof certificate"
    )]
    NotACertificate {
        /// What the document had.
        found: String,
    },
    /// `kind` names no checker.
    #[error("field `kind`: unknown certificate kind {found}; known kinds: {known}")]
    UnknownKind {
        /// What the document had.
        found: String,
        /// The known kinds, comma-separated.
        known: String,
    },
    /// The document does not have the fields its kind requires.
    #[error("certificate of kind `{kind}` is malformed: {reason}")]
    Malformed {
        /// The kind.
        kind: String,
        /// What is wrong, naming the field.
        reason: String,
    },
}

/// Whether a violation makes the claim false or only undecided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Severity {
    /// The claim is false as stated (exit code 1, `INVALID`).
    Invalid,
    /// The claim could not be decided at the certificate's precision
    /// (exit code 1, `NOT ROBUST` / not certified).
    NotRobust,
}

/// One violation, with where it is.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DocumentViolation {
    /// Where: `"step 3"`, `"box 17"`, `"direction 5"`, `"vertex 2"`…
    pub location: String,
    /// Invalid or not robust.
    pub severity: Severity,
    /// What is wrong.
    pub reason: String,
}

/// The outcome of checking one certificate of any kind.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DocumentReport {
    /// The certificate kind.
    pub kind: String,
    /// Every violation found (empty iff valid).
    pub violations: Vec<DocumentViolation>,
    /// Human summary lines for a valid certificate (outcome, margins).
    pub summary: Vec<String>,
    /// Machine-readable details of the kind's report.
    pub details: Value,
}

impl DocumentReport {
    /// A report of certificate kind `kind` with its violations, summary lines and details.
    pub fn new(
        kind: &str,
        violations: Vec<DocumentViolation>,
        summary: Vec<String>,
        details: Value,
    ) -> Self {
        Self {
            kind: kind.into(),
            violations,
            summary,
            details,
        }
    }

    /// `true` iff there is no violation.
    pub fn is_valid(&self) -> bool {
        self.violations.is_empty()
    }

    /// `"valid"`, `"invalid"` or `"not-robust"`.
    pub fn status(&self) -> &'static str {
        if self.is_valid() {
            "valid"
        } else if self
            .violations
            .iter()
            .any(|v| v.severity == Severity::Invalid)
        {
            "invalid"
        } else {
            "not-robust"
        }
    }

    /// The report as JSON (`status`, `kind`, `violations`, `summary`, `details`).
    pub fn to_json(&self) -> Value {
        json!({
            "status": self.status(),
            "kind": self.kind,
            "violations": self.violations,
            "summary": self.summary,
            "details": self.details,
        })
    }
}

fn perfect_part(v: &Value) -> Result<DocumentReport, DocumentError> {
    let cert: Certificate =
        serde_json::from_value(v.clone()).map_err(|e| DocumentError::Malformed {
            kind: "perfect-part-plan".into(),
            reason: e.to_string(),
        })?;
    let r = check_certificate(&cert).map_err(|e| DocumentError::Malformed {
        kind: "perfect-part-plan".into(),
        reason: e.to_string(),
    })?;
    Ok(from_plan_report(&r))
}

/// A perfect-part [`CheckReport`] as a [`DocumentReport`].
pub fn from_plan_report(r: &CheckReport) -> DocumentReport {
    let violations = r
        .violations
        .iter()
        .map(|x| DocumentViolation {
            location: format!("step {}", x.step),
            severity: if x.kind == ViolationKind::Invalid {
                Severity::Invalid
            } else {
                Severity::NotRobust
            },
            reason: x.reason.clone(),
        })
        .collect();
    let fin: Vec<String> = r
        .final_orientations
        .iter()
        .map(|(lo, hi)| format!("[{}, {}]", lo.to_exact_string(), hi.to_exact_string()))
        .collect();
    DocumentReport {
        kind: "perfect-part-plan".into(),
        violations,
        summary: vec![format!(
            "final orientation direction(s) {} (up to {}-fold symmetry)",
            fin.join(", "),
            r.symmetry
        )],
        details: json!({
            "symmetry": r.symmetry,
            "final_rest": r.final_rest.as_ref().map(|p| format!("{},{}", p.x.to_exact_string(), p.y.to_exact_string())),
        }),
    }
}

/// Run the checker on a certificate a producer has just written (the
/// producers' closing self-check): its report if valid, else a message
/// naming the certificate (`what`) and the first violation, for the
/// producer's own `Internal` error.
pub fn self_check(cert: &Value, what: &str) -> Result<DocumentReport, String> {
    let report = check_document(cert).map_err(|e| format!("the {what} is unusable: {e}"))?;
    if let Some(v) = report.violations.first() {
        return Err(format!(
            "the trusted checker rejected the {what} ({}: {})",
            v.location, v.reason
        ));
    }
    Ok(report)
}

/// Check a certificate of any known kind.
pub fn check_document(v: &Value) -> Result<DocumentReport, DocumentError> {
    if v["format"] != CERTIFICATE_FORMAT {
        return Err(DocumentError::NotACertificate {
            found: v["format"].to_string(),
        });
    }
    match v["kind"].as_str() {
        Some("perfect-part-plan") => perfect_part(v),
        Some(super::com_locus::KIND) => super::com_locus::check_com_locus(v),
        Some(super::com_locus_3d::KIND) => super::com_locus_3d::check_com_locus_3d(v),
        Some(super::locus_facts::KIND) => super::locus_facts::check_locus_facts(v),
        Some(super::convex_polytope_3d::KIND) => {
            super::convex_polytope_3d::check_convex_polytope_3d(v)
        }
        Some("feeding-tolerance") => super::feeding_tolerance::check_feeding_tolerance(v),
        Some("fixture-tolerance") => super::fixture_tolerance::check_fixture_tolerance(v),
        Some("toleranced-push-plan") => super::toleranced::check_toleranced(v),
        Some(super::tolerance_claim_facts::KIND) => {
            super::tolerance_claim_facts::check_tolerance_claim_facts(v)
        }
        Some(super::half_interval_bound::KIND) => {
            super::half_interval_bound::check_half_interval_bound(v)
        }
        _ => Err(DocumentError::UnknownKind {
            found: v["kind"].to_string(),
            known: KNOWN_KINDS.join(", "),
        }),
    }
}
