//! Claims as data, the evidence a check returns, and the runners.

use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};

use rayon::prelude::*;
use serde::Serialize;

use super::ClaimsError;
use super::eccentricity;
use super::locus_3d;
use super::locus_section4;
use super::orienting;
use super::tolerance_fixture;

/// What kind of statement a claim is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClaimKind {
    /// A definition whose stated consequences (e.g. `ε ≥ 0`) are checked.
    Definition,
    /// A numbered lemma.
    Lemma,
    /// A numbered theorem.
    Theorem,
    /// A figure (or the construction it shows).
    Figure,
    /// A table.
    Table,
    /// A worked example with numbers.
    Example,
    /// A statement in the running text (including steps of proofs and
    /// results attributed to other papers).
    Observation,
}

impl ClaimKind {
    /// Lower-case name.
    pub fn name(&self) -> &'static str {
        match self {
            ClaimKind::Definition => "definition",
            ClaimKind::Lemma => "lemma",
            ClaimKind::Theorem => "theorem",
            ClaimKind::Figure => "figure",
            ClaimKind::Table => "table",
            ClaimKind::Example => "example",
            ClaimKind::Observation => "observation",
        }
    }
}

/// The outcome of checking a claim.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "kebab-case")]
pub enum Evidence {
    /// Confirmed with every decision made in exact rational arithmetic.
    ConfirmedExact {
        /// What was computed.
        detail: String,
    },
    /// Confirmed with rigorous interval bounds deciding every comparison.
    ConfirmedCertified {
        /// What was computed, with the bounds.
        detail: String,
    },
    /// Consistent with sampling only.
    ConfirmedNumerical {
        /// What was sampled.
        detail: String,
        /// How many samples.
        samples: usize,
    },
    /// Fails on an exact instance.
    Refuted {
        /// What fails and by how much.
        detail: String,
        /// The instance (part and parameters, exact strings).
        instance: serde_json::Value,
    },
    /// Could not be decided.
    NotCheckable {
        /// Why.
        reason: String,
    },
}

impl Evidence {
    /// `"confirmed-exact"`, `"confirmed-certified"`, `"confirmed-numerical"`,
    /// `"refuted"` or `"not-checkable"`.
    pub fn status(&self) -> &'static str {
        match self {
            Evidence::ConfirmedExact { .. } => "confirmed-exact",
            Evidence::ConfirmedCertified { .. } => "confirmed-certified",
            Evidence::ConfirmedNumerical { .. } => "confirmed-numerical",
            Evidence::Refuted { .. } => "refuted",
            Evidence::NotCheckable { .. } => "not-checkable",
        }
    }

    /// The detail (or the reason, for [`Evidence::NotCheckable`]).
    pub fn detail(&self) -> &str {
        match self {
            Evidence::ConfirmedExact { detail }
            | Evidence::ConfirmedCertified { detail }
            | Evidence::ConfirmedNumerical { detail, .. }
            | Evidence::Refuted { detail, .. } => detail,
            Evidence::NotCheckable { reason } => reason,
        }
    }

    /// `true` for the three confirmed variants.
    pub fn is_confirmed(&self) -> bool {
        matches!(
            self,
            Evidence::ConfirmedExact { .. }
                | Evidence::ConfirmedCertified { .. }
                | Evidence::ConfirmedNumerical { .. }
        )
    }

    /// The refuting instance, if any.
    pub fn instance(&self) -> Option<&serde_json::Value> {
        match self {
            Evidence::Refuted { instance, .. } => Some(instance),
            _ => None,
        }
    }
}

/// Parameters shared by every check.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClaimContext {
    /// Seed of the part generator ([`super::generate::generate_parts`]).
    pub seed: u64,
    /// How many random parts a survey claim generates.
    pub parts: usize,
    /// Largest precision (bits) of the certified enclosures; a decision that
    /// is still open at this precision makes the instance not checkable.
    pub bits: u32,
}

impl Default for ClaimContext {
    /// Seed `0x5EED_0001`, 200 parts, 200 bits.
    fn default() -> Self {
        ClaimContext {
            seed: 0x5EED_0001,
            parts: 200,
            bits: 200,
        }
    }
}

/// A claim of a paper, with the check that produces its evidence.
#[derive(Clone, Copy)]
pub struct Claim {
    /// Stable id, e.g. `"ecc.thm3.plan-length-bound"`.
    pub id: &'static str,
    /// File name in `papers/`.
    pub paper: &'static str,
    /// Where it is printed, e.g. `"§3, Theorem 3"`.
    pub section: &'static str,
    /// The statement, quoted or closely paraphrased as printed.
    pub statement: &'static str,
    /// Kind of statement.
    pub kind: ClaimKind,
    /// The check.
    pub check: fn(&ClaimContext) -> Evidence,
    /// The test that pins the expected status:
    /// `"<integration test file stem>::<test function>"`.
    pub test: &'static str,
}

impl fmt::Debug for Claim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Claim")
            .field("id", &self.id)
            .field("paper", &self.paper)
            .field("section", &self.section)
            .field("kind", &self.kind)
            .field("test", &self.test)
            .finish_non_exhaustive()
    }
}

impl Claim {
    /// Run the check; a panic inside it becomes [`Evidence::NotCheckable`]
    /// (so one broken check cannot take a whole report down).
    pub fn run(&self, ctx: &ClaimContext) -> Evidence {
        match catch_unwind(AssertUnwindSafe(|| (self.check)(ctx))) {
            Ok(e) => e,
            Err(payload) => {
                let msg = payload
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_else(|| "unknown panic".into());
                Evidence::NotCheckable {
                    reason: format!("the check panicked (a defect to fix): {msg}"),
                }
            }
        }
    }
}

/// Every registered claim, in registry order.
pub fn all_claims() -> Vec<Claim> {
    // One slice per paper family; ids are prefixed `ecc.`, `locus.`, `tol.`, `orient.`.
    [
        &eccentricity::CLAIMS[..],
        &super::locus_section3::CLAIMS[..],
        &locus_section4::CLAIMS[..],
        &locus_3d::CLAIMS[..],
        &super::tolerance_feed::CLAIMS[..],
        &tolerance_fixture::CLAIMS[..],
        &orienting::CLAIMS[..],
    ]
    .concat()
}

/// The claim with this id.
pub fn find_claim(id: &str) -> Option<Claim> {
    all_claims().into_iter().find(|c| c.id == id)
}

/// Run one claim with the default context.
pub fn run_claim(id: &str) -> Result<(Claim, Evidence), ClaimsError> {
    run_claim_with(id, &ClaimContext::default())
}

/// Run one claim with a given context.
pub fn run_claim_with(id: &str, ctx: &ClaimContext) -> Result<(Claim, Evidence), ClaimsError> {
    let claim = find_claim(id).ok_or_else(|| ClaimsError::UnknownClaim(id.to_string()))?;
    let ev = claim.run(ctx);
    Ok((claim, ev))
}

/// Run every claim with the default context (in parallel), optionally
/// showing a progress bar on stderr. Results are in registry order.
pub fn run_all(progress: bool) -> Vec<(Claim, Evidence)> {
    run_all_with(&ClaimContext::default(), progress)
}

/// Run every claim with a given context.
pub fn run_all_with(ctx: &ClaimContext, progress: bool) -> Vec<(Claim, Evidence)> {
    let claims = all_claims();
    let bar = if progress {
        let b = indicatif::ProgressBar::new(claims.len() as u64);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} claims {msg}")
        {
            b.set_style(style);
        }
        Some(b)
    } else {
        None
    };
    let out: Vec<(Claim, Evidence)> = claims
        .par_iter()
        .map(|c| {
            let ev = c.run(ctx);
            if let Some(b) = &bar {
                b.set_message(c.id);
                b.inc(1);
            }
            (*c, ev)
        })
        .collect();
    if let Some(b) = bar {
        b.finish_with_message("done");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn claims_ids_are_unique_and_tests_are_named() {
        let all = all_claims();
        assert!(!all.is_empty());
        let mut ids: Vec<_> = all.iter().map(|c| c.id).collect();
        ids.sort_unstable();
        let n = ids.len();
        ids.dedup();
        assert_eq!(ids.len(), n, "duplicate claim ids");
        for c in &all {
            assert!(c.test.contains("::"), "{}: test '{}'", c.id, c.test);
            assert!(!c.statement.is_empty() && !c.section.is_empty());
        }
    }

    #[test]
    fn unknown_claim_is_an_error() {
        assert!(matches!(
            run_claim("no.such.claim"),
            Err(ClaimsError::UnknownClaim(_))
        ));
    }

    #[test]
    fn evidence_status_strings() {
        let e = Evidence::NotCheckable { reason: "x".into() };
        assert_eq!(e.status(), "not-checkable");
        assert_eq!(e.detail(), "x");
        let j = serde_json::to_value(&e).unwrap_or_default();
        assert_eq!(j["status"], "not-checkable");
    }
}
