//! `pushproof certify PLAN` for a toleranced plan (a plan whose `part` has
//! `inner`/`outer` and which claims a `final_interval`): build the
//! `toleranced-push-plan` certificate (`docs/toleranced-certificate.md`),
//! put the plan's own claimed `final_interval` into it, and let the trusted
//! checker decide — so `CERTIFIED` means the checker verified the plan's
//! claim, not the certifier's. `main.rs::cmd_certify` hands off here.

use std::path::Path;

use anyhow::{Context, anyhow};
use serde_json::{Value, json};

use pushproof::check::{DocumentReport, Severity, check_document};
use pushproof::exact::Rational;

use crate::{Exit, bad_input};

/// `true` when a plan file is a toleranced plan: `part.inner`, `part.outer`
/// and `final_interval` are present.
pub fn is_toleranced_plan(v: &Value) -> bool {
    v.get("final_interval").is_some()
        && v["part"].get("inner").is_some()
        && v["part"].get("outer").is_some()
}

/// The plan's claim as exact numbers: angles and `[lo, hi]` (each f64 by its
/// exact binary value).
fn plan_claim(v: &Value, file: &str) -> anyhow::Result<(Vec<Rational>, Rational, Rational)> {
    let angles = v["angles"]
        .as_array()
        .ok_or_else(|| anyhow!("{file}: `angles` is missing or not a list of radians"))?;
    if angles.is_empty() {
        return Err(anyhow!(
            "{file}: `angles` is empty; a plan has at least one push"
        ));
    }
    let mut out = Vec::with_capacity(angles.len());
    for (i, a) in angles.iter().enumerate() {
        let r = a
            .as_f64()
            .and_then(Rational::from_f64)
            .ok_or_else(|| anyhow!("{file}: angles[{i}] is not a finite number"))?;
        out.push(r);
    }
    let fi = v["final_interval"]
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| anyhow!("{file}: `final_interval` must be [lo, hi] (radians)"))?;
    let end = |i: usize| {
        fi[i]
            .as_f64()
            .and_then(Rational::from_f64)
            .ok_or_else(|| anyhow!("{file}: final_interval[{i}] is not a finite number"))
    };
    Ok((out, end(0)?, end(1)?))
}

/// The certificate for the plan, from the toleranced certifier.
fn produce_certificate(_plan: &Value, file: &str) -> anyhow::Result<Value> {
    Err(anyhow!(
        "{file}: this build has no certifier for toleranced plans (`certify::toleranced`, the planner branch); \
         a toleranced-push-plan certificate written by another tool can still be checked with `pushproof check`"
    ))
}

fn print(r: &DocumentReport, as_json: bool, tag: &str) {
    if as_json {
        out!("{}", r.to_json());
    } else if r.is_valid() {
        out!("{tag} ({})", r.kind);
        for line in &r.summary {
            out!("  {line}");
        }
    } else {
        for x in &r.violations {
            let t = match x.severity {
                Severity::Invalid => "INVALID",
                _ => "NOT ROBUST",
            };
            out!("{t}: {}: {}", x.location, x.reason);
        }
    }
}

/// Certify a toleranced plan (already parsed as JSON). Exit 0 certified,
/// 1 not certified (the checker rejects the plan's claim), 2 unusable.
pub fn run(plan: &Value, file: &Path, o: Option<&Path>, as_json: bool) -> Result<u8, Exit> {
    let label = file.display().to_string();
    let (angles, lo, hi) = plan_claim(plan, &label).map_err(bad_input)?;
    let mut cert = produce_certificate(plan, &label).map_err(bad_input)?;
    // The certificate must be about this plan: same part, same pushes.
    let same_angles = cert["angles"].as_array().is_some_and(|a| {
        a.len() == angles.len()
            && a.iter().zip(&angles).all(|(x, want)| {
                x["exact"]
                    .as_str()
                    .and_then(|s| Rational::parse(s).ok())
                    .as_ref()
                    == Some(want)
            })
    });
    if !same_angles || cert["part"] != plan["part"] {
        return Err(bad_input(anyhow!(
            "{label}: the certifier returned a certificate for another plan (part or angles differ)"
        )));
    }
    cert["final_interval"] = json!({
        "lo": lo.to_exact_string(),
        "hi": hi.to_exact_string(),
        "approx": [lo.to_f64(), hi.to_f64()],
    });
    let r = check_document(&cert)
        .with_context(|| format!("{label}: checking the certificate"))
        .map_err(bad_input)?;
    if r.is_valid() {
        if let Some(o) = o {
            let text = serde_json::to_string_pretty(&cert).map_err(bad_input)?;
            crate::write(o, &text)?;
        }
        print(&r, as_json, "CERTIFIED");
        Ok(0)
    } else {
        print(&r, as_json, "NOT CERTIFIED");
        Ok(1)
    }
}
