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

/// A plan's claimed `final_interval` comes from an f64 planner whose ends are
/// not rounded outward; it is accepted when it holds after widening each end
/// by `2^PLAN_CLAIM_SLACK_LOG2` radians (≈ 1.5e-5). The certificate written
/// states the certifier's own outward-rounded interval.
pub const PLAN_CLAIM_SLACK_LOG2: i32 = -16;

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

/// The certificate for the plan, from the (untrusted) toleranced certifier.
fn produce_certificate(plan: &Value, file: &str) -> Result<Value, Exit> {
    use pushproof::certify::toleranced::{TolerancedCertifyError, certify_toleranced_plan};
    certify_toleranced_plan(plan, file).map_err(|e| match e {
        // The plan file itself is unusable.
        TolerancedCertifyError::BadPlan { .. } | TolerancedCertifyError::Part(_) => bad_input(e),
        // The certifier could not build a certificate for a usable plan.
        other => Exit(1, anyhow!(other).context("NOT CERTIFIED")),
    })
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
    let mut cert = produce_certificate(plan, &label)?;
    // The certificate must be about this plan: the checker reads the plan's
    // own part (below), and the pushes must be the plan's.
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
    if !same_angles {
        return Err(bad_input(anyhow!(
            "{label}: the certifier returned a certificate for other angles than the plan's"
        )));
    }
    cert["part"] = plan["part"].clone();
    // 1. The certificate as the certifier wrote it (its own, outward-rounded
    //    final interval).
    let r = check_document(&cert)
        .with_context(|| format!("{label}: checking the certificate"))
        .map_err(bad_input)?;
    if !r.is_valid() {
        print(&r, as_json, "NOT CERTIFIED");
        return Ok(1);
    }
    // 2. The plan's own claim, exactly and then widened by
    //    [`PLAN_CLAIM_SLACK`] (an f64 planner's ends are not rounded outward).
    let certified = cert["final_interval"].clone();
    for (widen, note) in [
        (Rational::ZERO, "the plan's final_interval holds exactly"),
        (
            Rational::pow2(PLAN_CLAIM_SLACK_LOG2),
            "the plan's final_interval holds up to the f64 planning slack 2^-16 rad",
        ),
    ] {
        let (l, h) = (&lo - &widen, &hi + &widen);
        let mut c = cert.clone();
        c["final_interval"] = json!({
            "lo": l.to_exact_string(),
            "hi": h.to_exact_string(),
            "approx": [l.to_f64(), h.to_f64()],
        });
        let rc = check_document(&c)
            .with_context(|| format!("{label}: checking the certificate"))
            .map_err(bad_input)?;
        if rc.is_valid() {
            if let Some(o) = o {
                let text = serde_json::to_string_pretty(&cert).map_err(bad_input)?;
                crate::write(o, &text)?;
            }
            let mut r = r;
            r.summary.push(format!(
                "{note}: plan [{:.9}, {:.9}] rad; certified world interval [{}, {}]",
                lo.to_f64(),
                hi.to_f64(),
                certified["lo"].as_str().unwrap_or("?"),
                certified["hi"].as_str().unwrap_or("?")
            ));
            print(&r, as_json, "CERTIFIED");
            return Ok(0);
        }
    }
    let mut r = r;
    r.summary.push(format!(
        "but the plan's final_interval [{}, {}] misses certified orientations by more than 2^-16 rad (certified world interval [{}, {}])",
        lo.to_exact_string(),
        hi.to_exact_string(),
        certified["lo"].as_str().unwrap_or("?"),
        certified["hi"].as_str().unwrap_or("?")
    ));
    if as_json {
        out!("{}", r.to_json());
    } else {
        out!(
            "NOT CERTIFIED ({}): the certificate is valid, but the plan's claim is not",
            r.kind
        );
        for line in &r.summary {
            out!("  {line}");
        }
    }
    Ok(1)
}
