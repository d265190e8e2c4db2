//! Trusted checker of `half-interval-bound` certificates: "for every
//! placement of the vertices `v'_j, v'_k, v'_{k+1}` in their closed ε disks
//! around the nominal vertices (centre of mass fixed at the origin), the
//! left half-interval of edge `e'_k` bounded by `v'_j` is `> τ` (or `< τ`)"
//! — the universal bounds on `|l(e'_i)|` of the shape-tolerance paper's
//! §3.5, Lemmas 1–3 (Eqs. 2–4), proved by the feeding branch and bound.
//!
//! **The bounded quantity.** In the centre-of-mass frame, with `n'_k` the
//! outward normal of `e'_k = v'_k v'_{k+1}` (counter-clockwise outline),
//! `φ` is the angle from the ray `c v'_j` to `n'_k`, taken in `[0, 2π)`:
//! the left half-interval `|l(e'_k)|` when `v'_j` bounds it (Case 1 of the
//! paper's §3.5 is `j = k`, Case 2 `j ≠ k`). Letting the three vertices
//! range independently with the origin fixed is the paper's own setting for
//! the lemmas (`c` fixed, the vertices on their ε balls) and contains every
//! member of Δ(P, ε).
//!
//! **What the checker re-derives.** From the part alone (exact): the
//! centre-of-mass frame, strict convexity, the signs `a_k = sign(w_k·d_k)`,
//! `b_k = sign(w_{k+1}·d_k)` (no zero sign), that `e_k` is a stable edge
//! (`a_k < 0 < b_k`), the vertex `v_j` bounding its left half-interval (the
//! first vertex clockwise from `v_k` with `b_{j−1} > 0`), the case, and the
//! disk list `j, k, k + 1` (distinct, in that order; it fixes the split
//! coordinates). The bound `τ` must be an exact `f64` value in `(0, 3)`;
//! `sin τ`, `cos τ` are certified enclosures (`sin_cos_interval`). Two
//! conditions are then replayed by `half_rho_replay` (outward-rounded
//! interval arithmetic over every box; `X` leaves decided exactly):
//!
//! * `half-open e_k`: `w'_j × n'_k > 0`, i.e. `φ ∈ (0, π)`;
//! * `half-rho e_k`: `R(τ)w'_j × n'_k > 0` (direction `≥`) or `< 0`
//!   (direction `≤`). With `φ ∈ (0, π)` and `τ ∈ (0, π)`,
//!   `sin(φ − τ) > 0 ⇔ φ > τ` and `sin(φ − τ) < 0 ⇔ φ < τ`.
//!
//! So a valid certificate proves the *strict* inequality `φ > τ` (`≥`) or
//! `φ < τ` (`≤`) on the whole product of closed disks. Every leaf that does
//! not hold is reported with its path (`tree half-rho e2 node
//! root/v2.s-lo/v3.t-hi`).
//!
//! **The printed side (optional `printed`).** `{"equation": 3, "theta0":
//! "<exact>"}` asks the checker to refute Eq. 3 (Lemma 2) or Eq. 2
//! (Lemma 1) as printed: it evaluates the printed right-hand side at `θ₀`
//! itself (`printed_eq23`, certified) and requires it on the far side of
//! `τ` — Eq. 3 needs a `≤` bound and `RHS(θ₀) > τ`, Eq. 2 a `≥` bound and
//! `RHS(θ₀) < τ`, both Case 1 (`j = k`). Since the printed extremum over θ
//! is at least as far out as `RHS(θ₀)`, a valid certificate then proves that
//! the printed extremum is not attained by any placement. Fields the checker
//! does not read (`claim`, `bound.value_f64`, `context`) are labels for
//! people.

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::{Part, QPoint};
use crate::io::parse_part_json;

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::half_rho_replay::{
    Cond, Kind, TreeSetting, bounding_vertex, distinct, edge_signs, replay_trees, strictly_convex,
};
use super::printed_eq23::{PrintedEquation, printed_rhs};

/// The certificate kind.
pub const KIND: &str = "half-interval-bound";

/// `bound.direction` of a lower bound (`φ > τ` proved).
pub const AT_LEAST: &str = "≥";
/// `bound.direction` of an upper bound (`φ < τ` proved).
pub const AT_MOST: &str = "≤";

fn malformed(reason: String) -> DocumentError {
    DocumentError::Malformed {
        kind: KIND.into(),
        reason,
    }
}

fn index(v: &Value, field: &str) -> Result<usize, DocumentError> {
    v.as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| malformed(format!("field `{field}`: expected a nonnegative integer")))
}

fn exact(v: &Value, field: &str) -> Result<Rational, DocumentError> {
    v.as_str()
        .and_then(|s| Rational::parse(s).ok())
        .ok_or_else(|| malformed(format!("field `{field}`: expected an exact number string")))
}

/// Check a `half-interval-bound` certificate.
pub fn check_half_interval_bound(v: &Value) -> Result<DocumentReport, DocumentError> {
    let text = serde_json::to_string(&v["part"]).map_err(|e| malformed(e.to_string()))?;
    let part: Part = parse_part_json(&text, "certificate field `part`")
        .map_err(|e| malformed(format!("field `part`: {e}")))?;
    let hi = &v["half_interval"];
    let k = index(&hi["edge"], "half_interval.edge")?;
    let j = index(&hi["vertex"], "half_interval.vertex")?;
    let case = index(&hi["case"], "half_interval.case")?;
    let eps = exact(&v["disks"]["eps"], "disks.eps")?;
    let listed: Vec<usize> = v["disks"]["vertices"]
        .as_array()
        .ok_or_else(|| malformed("field `disks.vertices`: expected an array".into()))?
        .iter()
        .enumerate()
        .map(|(i, x)| index(x, &format!("disks.vertices[{i}]")))
        .collect::<Result<_, _>>()?;
    let tau = exact(&v["bound"]["value"], "bound.value")?;
    let direction = v["bound"]["direction"].as_str().unwrap_or("");
    let trees = v["trees"]
        .as_array()
        .ok_or_else(|| malformed("field `trees`: expected an array".into()))?;

    let mut viol = Vec::new();
    let bad = |viol: &mut Vec<DocumentViolation>, location: &str, reason: String| {
        viol.push(DocumentViolation {
            location: location.into(),
            severity: Severity::Invalid,
            reason,
        })
    };
    if v["version"] != json!(1) {
        bad(
            &mut viol,
            "version",
            format!("expected version 1, found {}", v["version"]),
        );
    }
    let w: Vec<QPoint> = part.hull.iter().map(|p| p - &part.com).collect();
    let n = w.len();
    if part.hull.len() != part.region.outline.len()
        || !part.region.holes.is_empty()
        || !strictly_convex(&w)
    {
        bad(
            &mut viol,
            "part",
            "the part is not a strictly convex polygon".into(),
        );
        return Ok(report(viol, json!({})));
    }
    let (a, b) = edge_signs(&w);
    if let Some(e) = (0..n).find(|&e| a[e] == Sign::Zero || b[e] == Sign::Zero) {
        bad(
            &mut viol,
            &format!("part edge {e}"),
            "semi-stable (degenerate) push structure".into(),
        );
        return Ok(report(viol, json!({})));
    }
    if k >= n {
        bad(
            &mut viol,
            "half_interval.edge",
            format!("edge {k} does not exist (the part has {n} edges)"),
        );
        return Ok(report(viol, json!({})));
    }
    if !(a[k] == Sign::Negative && b[k] == Sign::Positive) {
        bad(
            &mut viol,
            "half_interval.edge",
            format!("edge {k} is not a stable edge of the part (its half-intervals are undefined)"),
        );
    }
    let jj = bounding_vertex(&b, k);
    if jj != Some(j) {
        bad(
            &mut viol,
            "half_interval.vertex",
            format!(
                "the left half-interval of edge {k} is bounded by vertex {}, not {j}",
                jj.map_or("none".to_string(), |x| x.to_string())
            ),
        );
    }
    let want_case = if j == k { 1 } else { 2 };
    if case != want_case {
        bad(
            &mut viol,
            "half_interval.case",
            format!("vertex {j} bounding edge {k} is Case {want_case} of §3.5, not Case {case}"),
        );
    }
    let vars = distinct(&[j, k, (k + 1) % n]);
    if listed != vars {
        bad(
            &mut viol,
            "disks.vertices",
            format!("expected the disks of vertices {vars:?} (j, k, k + 1), found {listed:?}"),
        );
    }
    if eps.sign() != Sign::Positive {
        bad(&mut viol, "disks.eps", "ε must be positive".into());
    }
    let tau_f = tau.to_f64_exact();
    if tau.sign() != Sign::Positive || tau >= Rational::from_int(3) || tau_f.is_none() {
        bad(
            &mut viol,
            "bound.value",
            "the bound τ must be an exact f64 value in (0, 3)".into(),
        );
    }
    let need = match direction {
        AT_LEAST => Some(Sign::Positive),
        AT_MOST => Some(Sign::Negative),
        _ => None,
    };
    if need.is_none() {
        bad(
            &mut viol,
            "bound.direction",
            format!("expected \"{AT_LEAST}\" or \"{AT_MOST}\", found {direction:?}"),
        );
    }
    let conds = [
        Cond {
            id: format!("half-open e{k}"),
            kind: Kind::HalfOpen,
            at: k,
            j,
            need: Sign::Positive,
            vars: vars.clone(),
            excl: Vec::new(),
        },
        Cond {
            id: format!("half-rho e{k}"),
            kind: Kind::HalfRho,
            at: k,
            j,
            need: need.unwrap_or(Sign::Positive),
            vars: vars.clone(),
            excl: Vec::new(),
        },
    ];
    let structure_ok = viol.is_empty();
    let done = replay_trees(
        &conds,
        trees,
        &TreeSetting {
            w: &w,
            eps: &eps,
            angle: tau_f,
            angle_name: "τ",
            // The replay needs j, k, k + 1 valid and the disks as derived.
            replay: structure_ok,
        },
        &|id| format!("tree {id}"),
        &|i, id| {
            (
                format!("trees[{i}]"),
                format!(
                    "{id:?} is not a condition of this bound (expected half-open e{k}, half-rho e{k})"
                ),
            )
        },
    );
    for (l, reason) in done.violations {
        bad(&mut viol, &l, reason);
    }
    let (tokens, leaf_failures) = (done.tokens, done.leaf_failures);
    let printed = if v.get("printed").is_some_and(|p| !p.is_null()) {
        let p = check_printed(&v["printed"], &w, k, j, &eps, &tau, direction, structure_ok);
        if let Err((l, reason)) = &p {
            bad(&mut viol, l, reason.clone());
        }
        p.ok()
    } else {
        None
    };
    let details = json!({
        "edge": k,
        "vertex": j,
        "case": want_case,
        "disks": vars,
        "eps": eps.to_exact_string(),
        "bound": tau.to_exact_string(),
        "direction": direction,
        "tree_tokens": tokens,
        "failing_leaves": leaf_failures,
        "printed": printed.as_ref().map(|p| p.details.clone()),
    });
    let mut rep = report(viol, details);
    if rep.is_valid() {
        let rel = if direction == AT_LEAST { ">" } else { "<" };
        rep.summary.push(format!(
            "for every placement of vertices {vars:?} in their ε = {} disks (centre of mass at the origin), the angle φ from the normal of edge {k} to the ray to v{j} lies in (0, π) and is {rel} τ = {} ≈ {:.9} rad ({tokens} tree tokens); φ is the left half-interval of edge {k} wherever v{j} bounds it (Case {want_case}); that v{j} keeps bounding it over the disks is not part of this proof",
            eps.to_exact_string(),
            tau.to_exact_string(),
            tau.to_f64()
        ));
        if let Some(p) = printed {
            rep.summary.push(p.summary);
        }
    }
    Ok(rep)
}

/// The checked printed side: report details and a summary line.
struct PrintedChecked {
    details: Value,
    summary: String,
}

/// The optional `printed` section: `{"equation": 2 | 3, "theta0": "<exact>"}`.
/// The checker evaluates the printed right-hand side of Eq. 2 or 3 at `θ₀`
/// itself ([`printed_rhs`]) and requires it on the far side of `τ`: Eq. 3's
/// right-hand side `> τ` for a `≤` bound, Eq. 2's `< τ` for a `≥` bound. With
/// the proved bound this refutes the printed extremum (printed max ≥
/// RHS₃(θ₀) > τ > every φ; printed min ≤ RHS₂(θ₀) < τ < every φ).
#[allow(clippy::too_many_arguments)]
fn check_printed(
    p: &Value,
    w: &[QPoint],
    k: usize,
    j: usize,
    eps: &Rational,
    tau: &Rational,
    direction: &str,
    structure_ok: bool,
) -> Result<PrintedChecked, (String, String)> {
    let fail = |field: &str, reason: String| (format!("printed{field}"), reason);
    let equation = p["equation"]
        .as_u64()
        .and_then(PrintedEquation::from_number)
        .ok_or_else(|| {
            fail(
                ".equation",
                format!(
                    "expected 2 (Eq. 2, Lemma 1) or 3 (Eq. 3, Lemma 2), found {}",
                    p["equation"]
                ),
            )
        })?;
    let theta0 = p["theta0"]
        .as_str()
        .and_then(|s| Rational::parse(s).ok())
        .ok_or_else(|| fail(".theta0", "expected an exact number string".into()))?;
    let eq = equation.number();
    let want = match equation {
        PrintedEquation::Eq2Min => AT_LEAST,
        PrintedEquation::Eq3Max => AT_MOST,
    };
    if direction != want {
        return Err(fail(
            ".equation",
            format!(
                "Eq. {eq} states an extremum that only a \"{want}\" bound can refute, but the bound is {direction:?}"
            ),
        ));
    }
    if j != k {
        return Err(fail(
            "",
            format!(
                "Eqs. 2–3 are Case 1 (v{k} bounds its own edge); the left half-interval of edge {k} is bounded by v{j} (Case 2)"
            ),
        ));
    }
    if !structure_ok {
        return Err(fail(
            "",
            "not evaluated: the certificate's structure is invalid".into(),
        ));
    }
    let side = printed_rhs(w, k, eps, &theta0, equation).map_err(|reason| {
        fail(
            "",
            format!(
                "Eq. {eq} could not be evaluated at θ₀ = {}: {reason}",
                theta0.to_exact_string()
            ),
        )
    })?;
    let (lo, hi) = (&side.rhs.lo, &side.rhs.hi);
    let (separated, what, rel, end) = match equation {
        PrintedEquation::Eq3Max => (lo > tau, "maximum", ">", lo),
        PrintedEquation::Eq2Min => (hi < tau, "minimum", "<", hi),
    };
    let t0 = theta0.to_exact_string();
    if !separated {
        return Err(fail(
            "",
            format!(
                "Eq. {eq} at θ₀ = {t0} is enclosed in [{:.12}, {:.12}], not certainly {rel} τ = {:.12}: the printed {what} is not separated from the proved bound",
                lo.to_f64(),
                hi.to_f64(),
                tau.to_f64()
            ),
        ));
    }
    let pair =
        |r: &crate::exact::RInterval| json!([r.lo.to_exact_string(), r.hi.to_exact_string()]);
    let details = json!({
        "equation": eq,
        "theta0": t0,
        "rhs": pair(&side.rhs),
        "rhs_f64": [lo.to_f64(), hi.to_f64()],
        "nominal_half_interval": pair(&side.nominal),
        "gamma": pair(&side.gamma),
        "delta_plus_lambda": pair(&side.delta_lambda),
    });
    let ge = if equation == PrintedEquation::Eq3Max {
        "≥"
    } else {
        "≤"
    };
    let summary = format!(
        "Eq. {eq} as printed, evaluated here at θ₀ = {t0}, is {ge} {:.9} {rel} τ; the printed {what} over θ is at least that far out, beyond every value of φ the disks allow, so over the Case-1 placements it is not the {what} of |l(e'_{k})| (Lemma {} as printed fails on this part)",
        end.to_f64(),
        if equation == PrintedEquation::Eq3Max {
            2
        } else {
            1
        }
    );
    Ok(PrintedChecked { details, summary })
}

fn report(violations: Vec<DocumentViolation>, details: Value) -> DocumentReport {
    DocumentReport::new(KIND, violations, Vec::new(), details)
}
