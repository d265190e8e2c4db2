//! Tamper tests for plan certificates (DESIGN.md, "Certificates": change any
//! single number or drop any hint and the checker must reject — or, when the
//! change keeps the claim true, still accept for the right reason).
//!
//! Valid certificates are produced by `certify` for several parts and every
//! action; then every number and string leaf of the certificate JSON is
//! mutated, every object key is dropped and every array element removed,
//! one at a time. Each mutated certificate is re-parsed through serde and
//! checked:
//!
//! * rejected: a parse/shape failure or `Err(UnusableCertificate)` (exit 2),
//!   or a report with violations — for a step-local field at least one
//!   violation must name that step;
//! * accepted: only for the right reason — re-certifying the mutated part and
//!   angles from scratch gives the claimed outcome (same final rest direction,
//!   same number of orientations, each claimed enclosure containing the exact
//!   one). Mutating an `approx` / `_f64` field (never read) must be accepted.

use std::collections::HashMap;
use std::f64::consts::TAU;

use serde_json::Value;

use pushproof::certify::certify;
use pushproof::check::{CheckReport, ViolationKind, check_certificate, parse_dir};
use pushproof::exact::Rational;
use pushproof::geom::{Part, QPoint, QRegion, same_direction};
use pushproof::io::certificate_file::Certificate;
use pushproof::io::{load_part, parse_part_json, part_to_json};
use pushproof::mech::{Action, TransferFunction};
use pushproof::plan::{PlanOptions, Planner, plan};

#[path = "support/json_tamper.rs"]
mod json_tamper;
use json_tamper::{at, leaf_paths, node_paths, pointer};

const ACTIONS: [Action; 3] = [Action::Push, Action::Squeeze, Action::PushSqueeze];

fn example(name: &str) -> Part {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/parts")
        .join(name);
    load_part(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn polygon(pts: &[(i64, i64)], com: Option<(i64, i64)>) -> Part {
    Part::new(
        QRegion::simple(pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()),
        com.map(|(x, y)| QPoint::from_ints(x, y)),
        None,
        None,
    )
    .unwrap()
}

fn rectangle() -> Part {
    example("rectangle.json")
}
fn scalene_triangle() -> Part {
    polygon(&[(0, 0), (10, 0), (3, 4)], None)
}
fn l_bracket_hole() -> Part {
    example("l_bracket_hole.json")
}
/// COM (0,1) is above the vertex (0,0): its foot on the edge (0,0)–(4,0) is
/// exactly that edge's end, a semi-stable point of the radius function.
fn semi_stable_triangle() -> Part {
    polygon(&[(0, 0), (4, 0), (-1, 4)], Some((0, 1)))
}

/// A valid certificate for a Goldberg plan of `action` on `part`.
fn certificate(part: &Part, action: Action) -> Certificate {
    let p = plan(part, action, Planner::Goldberg, &PlanOptions::default())
        .unwrap_or_else(|e| panic!("{:?} {action}: no plan: {e}", part.hull));
    let c = certify(
        part,
        part_to_json(part),
        action,
        &p.angles,
        Some(&p.final_orientations),
    )
    .unwrap_or_else(|e| panic!("{:?} {action} {:?}: {e}", part.hull, p.angles));
    assert!(c.report.is_valid());
    c.certificate
}

// ---------------------------------------------------------------- JSON paths

/// An array index segment of a path (`json_tamper` paths hold object keys as
/// strings and array indices as numbers).
fn index(n: &serde_json::Number) -> usize {
    n.as_u64().expect("an array index") as usize
}

/// Remove the object key or array element at `p` (its last segment).
fn remove_at(v: &mut Value, p: &[Value]) {
    let (last, parent) = p.split_last().expect("non-empty path");
    match (at(v, parent), last) {
        (Value::Object(m), Value::String(k)) => {
            m.remove(k);
        }
        (Value::Array(a), Value::Number(i)) => {
            a.remove(index(i));
        }
        _ => unreachable!(),
    }
}

// ----------------------------------------------------------------- mutations

fn rat(s: &str) -> Option<Rational> {
    Rational::parse(s).ok()
}

fn frac(p: i64, q: i64) -> Rational {
    Rational::from_frac(p, q).unwrap()
}

/// The string with the digit at byte `i` replaced by the next digit.
fn bump_digit(s: &str, i: usize) -> Option<String> {
    let b = s.as_bytes()[i];
    if !b.is_ascii_digit() {
        return None;
    }
    let mut out = s.as_bytes().to_vec();
    out[i] = b'0' + (b - b'0' + 1) % 10;
    String::from_utf8(out).ok()
}

fn digit_variants(s: &str) -> Vec<String> {
    let mut v = Vec::new();
    if let Some(i) = s.bytes().position(|b| b.is_ascii_digit()) {
        v.extend(bump_digit(s, i));
    }
    if let Some(i) = s.bytes().rposition(|b| b.is_ascii_digit()) {
        v.extend(bump_digit(s, i));
    }
    v
}

/// Mutations of one leaf: (description, new value).
fn leaf_mutations(path: &[Value], leaf: &Value) -> Vec<(String, Value)> {
    let key = path.iter().rev().find_map(Value::as_str).unwrap_or("");
    let mut out: Vec<(String, Value)> = Vec::new();
    match leaf {
        Value::Number(n) => {
            if let Some(u) = n.as_u64() {
                out.push(("+1".into(), Value::from(u + 1)));
                if u > 0 {
                    out.push(("-1".into(), Value::from(u - 1)));
                    out.push(("x2".into(), Value::from(u * 2)));
                }
            } else if let Some(i) = n.as_i64() {
                out.push(("+1".into(), Value::from(i + 1)));
                out.push(("x2".into(), Value::from(i * 2)));
            } else if let Some(f) = n.as_f64() {
                out.push(("+1e-9".into(), Value::from(f + 1e-9)));
                out.push(("+1".into(), Value::from(f + 1.0)));
                if f != 0.0 {
                    out.push(("x2".into(), Value::from(f * 2.0)));
                }
            }
        }
        Value::String(s) => {
            if let Some(r) = rat(s) {
                out.push((
                    "+1/1000".into(),
                    Value::from((&r + &frac(1, 1000)).to_exact_string()),
                ));
                out.push((
                    "-1/1000".into(),
                    Value::from((&r - &frac(1, 1000)).to_exact_string()),
                ));
                for d in digit_variants(s) {
                    out.push((format!("digit -> {d}"), Value::from(d)));
                }
            } else if let Some((x, y)) = s
                .split_once(',')
                .and_then(|(a, b)| Some((rat(a)?, rat(b)?)))
            {
                let d = |x: &Rational, y: &Rational| {
                    Value::from(format!("{},{}", x.to_exact_string(), y.to_exact_string()))
                };
                out.push(("x+1/7".into(), d(&(&x + &frac(1, 7)), &y)));
                out.push(("y+1/7".into(), d(&x, &(&y + &frac(1, 7)))));
                out.push(("y-1/1000".into(), d(&x, &(&y - &frac(1, 1000)))));
                // Same direction, other vector: the claim is unchanged.
                out.push((
                    "scaled x2".into(),
                    d(
                        &(&x * &Rational::from_int(2)),
                        &(&y * &Rational::from_int(2)),
                    ),
                ));
                out.push(("negated".into(), d(&-x.clone(), &-y.clone())));
                for v in digit_variants(s) {
                    out.push((format!("digit -> {v}"), Value::from(v)));
                }
            } else {
                out.push(("append x".into(), Value::from(format!("{s}x"))));
                out.push(("empty".into(), Value::from("")));
                if key == "action" {
                    for a in ACTIONS {
                        if a.name() != s {
                            out.push((format!("-> {}", a.name()), Value::from(a.name())));
                        }
                    }
                }
            }
        }
        _ => {}
    }
    out.retain(|(_, v)| v != leaf);
    out
}

// ------------------------------------------------------------ classification

/// Steps at which a violation is expected for a mutation at `path`
/// (`None`: anywhere, the field is not step-local).
fn expected_steps(path: &[Value], m: usize, removal: bool) -> Option<Vec<usize>> {
    match path {
        [Value::String(s), Value::Number(i), rest @ ..]
            if s == "steps" && !(removal && rest.is_empty()) =>
        {
            Some(vec![index(i) + 1])
        }
        [Value::String(s), Value::Number(i), ..] if s == "angles" && !removal => {
            let i = index(i);
            let mut v = Vec::new();
            if i >= 1 {
                v.push(i + 1);
            }
            if i + 1 < m {
                v.push(i + 2);
            }
            if i + 1 == m {
                v.extend([0, m]);
            }
            Some(v)
        }
        [Value::String(s), ..] if s == "outcome" => Some(vec![0, m]),
        _ => None,
    }
}

fn is_unread(path: &[Value]) -> bool {
    path.iter()
        .any(|s| matches!(s, Value::String(k) if k == "approx" || k.ends_with("_f64")))
}

enum Verdict {
    Rejected,
    AcceptedRightReason,
}

type Cache = HashMap<String, Result<(QPoint, usize, Vec<(Rational, Rational)>), String>>;

/// Re-certify the (mutated) certificate's part and angles from scratch and
/// compare with what it claims.
fn confirm(cert: &Certificate, report: &CheckReport, cache: &mut Cache) -> Result<(), String> {
    let mut angles = Vec::new();
    for (i, a) in cert.angles.iter().enumerate() {
        let r = Rational::parse(&a.exact).map_err(|e| format!("angles[{i}]: {e}"))?;
        angles.push(r.to_f64_exact().ok_or_else(|| {
            format!(
                "angles[{i}].exact = {} is not an f64; cannot re-certify",
                a.exact
            )
        })?);
    }
    let part = parse_part_json(&cert.part.to_string(), "mutated").map_err(|e| e.to_string())?;
    let action: Action = cert
        .action
        .parse()
        .map_err(|e: pushproof::mech::ParseActionError| e.to_string())?;
    let key = format!(
        "{:?}|{}|{:?}",
        (&part.region, &part.com),
        action.name(),
        angles
    );
    let got = cache
        .entry(key)
        .or_insert_with(|| {
            certify(&part, cert.part.clone(), action, &angles, None)
                .map(|c| {
                    (
                        c.report.final_rest.clone().expect("final rest"),
                        c.certificate.outcome.rest.index,
                        c.report.final_orientations.clone(),
                    )
                })
                .map_err(|e| e.to_string())
        })
        .clone();
    let (rest, index, orients) = got.map_err(|e| format!("re-certify fails: {e}"))?;
    let claimed = parse_dir(&cert.outcome.rest.dir).ok_or("outcome.rest.dir unparsable")?;
    if !same_direction(&claimed, &rest) || index != cert.outcome.rest.index {
        return Err(format!(
            "claimed rest {} / {} but re-certify gives {index}",
            cert.outcome.rest.index, cert.outcome.rest.dir
        ));
    }
    if report
        .final_rest
        .as_ref()
        .is_none_or(|r| !same_direction(r, &rest))
    {
        return Err("the checker's final rest differs from re-certify".into());
    }
    if orients.len() != cert.outcome.final_orientations.len() {
        return Err(format!(
            "{} orientations claimed, re-certify gives {}",
            cert.outcome.final_orientations.len(),
            orients.len()
        ));
    }
    for (enc, (lo, hi)) in cert.outcome.final_orientations.iter().zip(&orients) {
        let (clo, chi) = (rat(&enc.lo).ok_or("lo")?, rat(&enc.hi).ok_or("hi")?);
        if !(&clo <= lo && hi <= &chi) {
            return Err(format!(
                "claimed [{}, {}] does not contain the re-certified [{lo}, {hi}]",
                enc.lo, enc.hi
            ));
        }
    }
    Ok(())
}

/// Check a mutated certificate JSON.
fn judge(
    v: &Value,
    expect: Option<&[usize]>,
    unread: bool,
    cache: &mut Cache,
) -> Result<Verdict, String> {
    let cert: Certificate = match serde_json::from_value(v.clone()) {
        Ok(c) => c,
        Err(e) => {
            return if unread {
                Err(format!("an unread field broke parsing: {e}"))
            } else {
                Ok(Verdict::Rejected)
            };
        }
    };
    let report = match check_certificate(&cert) {
        Ok(r) => r,
        Err(e) => {
            return if unread {
                Err(format!("an unread field made it unusable: {e}"))
            } else {
                Ok(Verdict::Rejected)
            };
        }
    };
    if !report.is_valid() {
        if unread {
            return Err(format!(
                "an unread field was rejected: {:?}",
                report.violations
            ));
        }
        if let Some(steps) = expect
            && !report.violations.iter().any(|x| steps.contains(&x.step))
        {
            return Err(format!(
                "rejected, but no violation names step {steps:?}: {:?}",
                report.violations
            ));
        }
        return Ok(Verdict::Rejected);
    }
    confirm(&cert, &report, cache)
        .map(|()| Verdict::AcceptedRightReason)
        .map_err(|e| format!("ACCEPTED WRONGLY: {e}"))
}

#[derive(Default)]
struct Tally {
    rejected: usize,
    accepted_right: usize,
    accepted_unread: usize,
    failures: Vec<String>,
}

fn tamper(label: &str, part: &Part, tally: &mut Tally) {
    let mut cache = Cache::new();
    for action in ACTIONS {
        let cert = certificate(part, action);
        let m = cert.steps.len();
        let orig = serde_json::to_value(&cert).unwrap();
        let name = format!("{label}/{action}");
        let (r0, a0, u0) = (tally.rejected, tally.accepted_right, tally.accepted_unread);
        let verbose = std::env::var_os("PUSHPROOF_TAMPER_VERBOSE").is_some();
        let record =
            |what: String, res: Result<Verdict, String>, unread: bool, tally: &mut Tally| match res
            {
                Ok(Verdict::Rejected) => tally.rejected += 1,
                Ok(Verdict::AcceptedRightReason) if unread => tally.accepted_unread += 1,
                Ok(Verdict::AcceptedRightReason) => {
                    if verbose {
                        eprintln!("  accepted, claim still true: {name}: {what}");
                    }
                    tally.accepted_right += 1
                }
                Err(e) => tally.failures.push(format!("{name}: {what}: {e}")),
            };
        // Sanity: the unmutated certificate is accepted for the right reason.
        record(
            "unmutated".into(),
            judge(&orig, None, false, &mut cache),
            false,
            tally,
        );

        let ls = leaf_paths(&orig);
        for path in &ls {
            let leaf = orig
                .pointer(&pointer(path))
                .expect("a leaf of the certificate");
            let unread = is_unread(path);
            let expect = expected_steps(path, m, false);
            for (desc, new) in leaf_mutations(path, leaf) {
                let mut v = orig.clone();
                *at(&mut v, path) = new;
                let res = judge(&v, expect.as_deref(), unread, &mut cache);
                record(format!("{} {desc}", pointer(path)), res, unread, tally);
            }
        }
        let rs = node_paths(&orig);
        for path in &rs {
            // Removing a human-only field may be refused by the file schema
            // (exit 2); only its value is guaranteed to be ignored.
            let unread = false;
            let mut v = orig.clone();
            remove_at(&mut v, path);
            let expect = expected_steps(path, m, true);
            let res = judge(&v, expect.as_deref(), unread, &mut cache);
            record(format!("{} removed", pointer(path)), res, unread, tally);
        }
        // Every optional hint, dropped, is rejected at its step.
        for (i, st) in orig["steps"].as_array().unwrap().iter().enumerate() {
            for hint in ["first_lands", "last_lands", "margin", "shift"] {
                if st.get(hint).is_some() {
                    let mut v = orig.clone();
                    v["steps"][i].as_object_mut().unwrap().remove(hint);
                    let c: Certificate = serde_json::from_value(v).unwrap();
                    let rep = check_certificate(&c).unwrap();
                    let named = rep
                        .violations
                        .iter()
                        .any(|x| x.step == i + 1 && x.reason.contains(hint));
                    if !named {
                        tally.failures.push(format!(
                            "{name}: dropping steps[{i}].{hint}: no violation at step {} naming it: {:?}",
                            i + 1,
                            rep.violations
                        ));
                    }
                }
            }
        }
        eprintln!(
            "{name}: {m} action(s), {} leaves visited, {} nodes dropped: {} rejected, {} accepted for the right reason (claim still true), {} accepted (unread approx field)",
            ls.len(),
            rs.len(),
            tally.rejected - r0,
            tally.accepted_right - a0,
            tally.accepted_unread - u0
        );
    }
}

fn run(label: &str, part: Part) {
    let mut t = Tally::default();
    tamper(label, &part, &mut t);
    eprintln!(
        "{label}: total {} rejected, {} accepted for the right reason, {} accepted (unread), {} accepted wrongly / misplaced",
        t.rejected,
        t.accepted_right,
        t.accepted_unread,
        t.failures.len()
    );
    for f in t.failures.iter().take(40) {
        eprintln!("  {f}");
    }
    assert!(
        t.failures.is_empty(),
        "{label}: {} mutation(s) accepted wrongly or rejected for the wrong step (see stderr)",
        t.failures.len()
    );
    assert!(t.rejected > 100, "{label}: suspiciously few rejections");
}

#[test]
fn every_single_mutation_of_a_rectangle_certificate_is_rejected_or_right() {
    run("rectangle", rectangle());
}

#[test]
fn every_single_mutation_of_a_scalene_triangle_certificate_is_rejected_or_right() {
    run("scalene-triangle", scalene_triangle());
}

#[test]
fn every_single_mutation_of_an_l_bracket_with_hole_certificate_is_rejected_or_right() {
    run("l-bracket-hole", l_bracket_hole());
}

#[test]
fn every_single_mutation_of_a_semi_stable_part_certificate_is_rejected_or_right() {
    let p = semi_stable_triangle();
    let tf = TransferFunction::new(Action::Push, p.hull.clone(), p.com.clone()).unwrap();
    assert!(
        tf.steps
            .break_kinds
            .iter()
            .any(|k| matches!(k, pushproof::mech::BreakKind::SemiStable(_))),
        "the test part must have a semi-stable point: {:?}",
        tf.steps.break_kinds
    );
    run("semi-stable-triangle", p);
}

// ------------------------------------------------- moving an angle past a break

fn angle_of(p: &QPoint) -> f64 {
    p.y.to_f64().atan2(p.x.to_f64()).rem_euclid(TAU)
}

/// For every step k ≥ 2 of every 2+-action plan: move β_k just past the break
/// nearest to where the previous set lands, keep every hint, and the checker
/// must report a violation at step k about the landing.
#[test]
fn moving_one_plan_angle_across_a_breakpoint_is_rejected_naming_the_step() {
    let mut tried = 0;
    for (label, part) in [
        ("rectangle", rectangle()),
        ("scalene", scalene_triangle()),
        ("l-bracket", l_bracket_hole()),
        ("semi-stable", semi_stable_triangle()),
    ] {
        for action in ACTIONS {
            let cert = certificate(&part, action);
            let m = cert.steps.len();
            if m < 2 {
                continue;
            }
            let tf = TransferFunction::new(action, part.hull.clone(), part.com.clone()).unwrap();
            let sf = &tf.steps;
            if sf.breaks.len() < 2 {
                continue;
            }
            let period = TAU / sf.symmetry as f64;
            let breaks: Vec<f64> = sf
                .breaks
                .iter()
                .map(|b| angle_of(b).rem_euclid(period))
                .collect();
            let nb = breaks.len();
            let betas: Vec<f64> = cert
                .angles
                .iter()
                .map(|a| Rational::parse(&a.exact).unwrap().to_f64_exact().unwrap())
                .collect();
            for k in 2..=m {
                let prev = &cert.steps[k - 2];
                let delta = betas[k - 1] - betas[k - 2];
                // The nearest break to either end of the landing set, and
                // which way: (distance, +1 ccw / -1 cw, width of the step entered).
                let mut best: Option<(f64, f64, f64)> = None;
                for idx in [prev.state_first.index, prev.state_last.index] {
                    let th = (angle_of(&sf.rests[idx]) + delta).rem_euclid(period);
                    let j = (0..nb)
                        .find(|&j| {
                            let (a, b) = (breaks[j], breaks[(j + 1) % nb]);
                            let span = (b - a).rem_euclid(period);
                            let span = if span == 0.0 { period } else { span };
                            (th - a).rem_euclid(period) < span
                        })
                        .unwrap();
                    let (a, b) = (breaks[j], breaks[(j + 1) % nb]);
                    let ccw = (b - th).rem_euclid(period);
                    let cw = (th - a).rem_euclid(period);
                    let next_w = (breaks[(j + 2) % nb] - b).rem_euclid(period);
                    let prev_w = (a - breaks[(j + nb - 1) % nb]).rem_euclid(period);
                    for cand in [(ccw, 1.0, next_w), (cw, -1.0, prev_w)] {
                        if best.is_none_or(|b| cand.0 < b.0) {
                            best = Some(cand);
                        }
                    }
                }
                let (dist, sign, width) = best.unwrap();
                let eps = (width / 4.0).min(1e-3);
                let moved = betas[k - 1] + sign * (dist + eps);
                let mut v = serde_json::to_value(&cert).unwrap();
                v["angles"][k - 1]["exact"] =
                    Value::from(Rational::from_f64(moved).unwrap().to_exact_string());
                v["angles"][k - 1]["approx"] = Value::from(moved);
                // (a) every hint kept verbatim; (b) shifts updated to the new
                // angles, so only the landing hints are stale.
                let mut v2 = v.clone();
                for s in [k, k + 1] {
                    if s <= m {
                        let d = Rational::parse(v2["angles"][s - 1]["exact"].as_str().unwrap())
                            .unwrap()
                            - Rational::parse(v2["angles"][s - 2]["exact"].as_str().unwrap())
                                .unwrap();
                        v2["steps"][s - 1]["shift"]["exact"] = Value::from(d.to_exact_string());
                    }
                }
                for (variant, v) in [("hints kept", v), ("shifts updated", v2)] {
                    let c: Certificate = serde_json::from_value(v).unwrap();
                    let rep = check_certificate(&c).unwrap();
                    let at_k: Vec<_> = rep.violations.iter().filter(|x| x.step == k).collect();
                    assert!(
                        at_k.iter().any(|x| x.reason.contains("lands")
                            && matches!(x.kind, ViolationKind::Invalid | ViolationKind::NotRobust)),
                        "{label}/{action} step {k} ({variant}): moved β_{k} by {:+e} rad (break {dist:e} rad away): expected a landing violation at step {k}, got {:?}",
                        sign * (dist + eps),
                        rep.violations
                    );
                    if variant == "shifts updated" {
                        assert!(
                            !rep.violations.iter().any(|x| x.reason.contains("shift")),
                            "{:?}",
                            rep.violations
                        );
                    }
                }
                tried += 1;
            }
        }
    }
    eprintln!("moved {tried} plan angles across a break; every one rejected at its step");
    assert!(tried >= 8, "only {tried} steps tried");
}

// ------------------------------------------------ targeted (not single-field)

/// BUG (reported to the lead): a certificate whose plan has no actions —
/// `"angles": []`, `"steps": []` — is reported VALID (no violation, no final
/// orientation), so `pushproof check` prints `VALID` and exits 0 for a plan
/// that orients nothing. `certify` refuses an empty plan (`CertifyError::Empty`);
/// the checker should too.
#[test]
fn a_certificate_with_no_actions_is_not_valid() {
    let cert = certificate(&rectangle(), Action::Push);
    let mut v = serde_json::to_value(&cert).unwrap();
    v["angles"] = Value::Array(vec![]);
    v["steps"] = Value::Array(vec![]);
    let c: Certificate = serde_json::from_value(v).unwrap();
    match check_certificate(&c) {
        Err(_) => {}
        Ok(r) => assert!(
            !r.is_valid(),
            "an empty plan is reported VALID (final orientations {:?})",
            r.final_orientations
        ),
    }
}

/// BUG (reported to the lead): an exact angle of magnitude ≳ 10^3000 (the
/// exact-number parser accepts up to 10^4000) makes the checker panic inside
/// dashu ("internal error: not enough memory allocated", from
/// `enclosure::pi` at ≳ 10^4 bits, reached via `sin_cos_raw` →
/// `rotate_enclosed`). DESIGN.md: nothing panics on any input; over-limit
/// numbers get a clear error. Plan angles are f64, so the checker can bound
/// |angle| (e.g. by f64::MAX, or a documented limit) and report exit 2.
#[test]
fn a_huge_exact_angle_is_a_clear_error_not_a_panic() {
    let cert = certificate(&rectangle(), Action::Push);
    let mut v = serde_json::to_value(&cert).unwrap();
    let a0 = Rational::parse(v["angles"][0]["exact"].as_str().unwrap()).unwrap();
    let big = Rational::parse("1e4000").unwrap();
    v["angles"][1]["exact"] = Value::from((&a0 + &big).to_exact_string());
    v["steps"][1]["shift"]["exact"] = Value::from(big.to_exact_string());
    let c: Certificate = serde_json::from_value(v).unwrap();
    let r = std::panic::catch_unwind(|| check_certificate(&c).map(|r| r.is_valid()));
    match r {
        Err(_) => panic!("check_certificate panicked on an angle of 1e4000 rad"),
        Ok(Ok(valid)) => assert!(!valid),
        Ok(Err(_)) => {}
    }
}
