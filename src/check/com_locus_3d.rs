//! Trusted checker of `com-locus-3d-approximation` certificates
//! (`docs/com-locus-3d-certificate.md`): certified outer and inner
//! approximations of the centre-of-mass locus `COM(P_I, P_E)` of convex
//! polytopes `P_I ⊆ P_E` in ℝ³ (Panahi & van der Stappen, §3.1 Lemma 1 /
//! Theorem 2 and §3.2 with `d = 3`), re-verified with the checker's own
//! exact code ([`super::com_locus_3d_solid`]: its own hull, clipping,
//! volumes and centroids; it imports only `exact` and `io`, never `geom3`
//! or `locus3d`).
//!
//! # What is verified, and why it suffices
//!
//! For a rational direction `u` (the functional `t = ⟨u, p⟩`, not
//! normalised) and a split value `x`,
//!
//! ```text
//! P*[x] = (P_I ∩ {t ≤ x}) ∪ (P_E ∩ {t ≥ x}),   F(x) = ∫_{P*[x]} (t − x) dp,
//! ```
//!
//! both computed exactly here. `F = V·(X_c(P*[x]) − x)` with `V > 0`, and by
//! Leibniz's rule (the integrand vanishes on the moving plane) `F′(x) =
//! −V(P*[x]) < 0`: `F` is continuous and strictly decreasing with exactly one
//! root `m` (Lemma 1 in 3D), and `m = max ⟨u, c(P)⟩` over all instances
//! `P_I ⊆ P ⊆ P_E` (Theorem 2: `∫_P (t − h) ≤ F(h)` for every `h`).
//!
//! * **Pair.** Both hulls are computed from the vertex lists (positive
//!   volume required); `P_I ⊆ P_E` ⇔ every vertex of `P_I` satisfies every
//!   boundary plane of `P_E` (exact).
//! * **Directions** positively span ℝ³: the origin lies strictly inside
//!   every boundary plane of the hull of the directions.
//! * **Bracket of `m_j`** (the local hint): `F(lo_j) ≥ 0 ≥ F(hi_j)` with the
//!   signs stated in the certificate (`sign_f_lo`, `sign_f_hi`) equal to the
//!   recomputed ones ⇒ `m_j ∈ [lo_j, hi_j]`; `hi_j − lo_j ≤ 2^-bits`.
//! * **Outer approximation ⊇ COM.** `h_j ≥ hi_j` ⇒ `F(h_j) ≤ 0` ⇒ every
//!   instance has `⟨u_j, c(P)⟩ ≤ h_j`, so `O = ∩_j {⟨u_j, p⟩ ≤ h_j}` (bounded,
//!   the directions positively span) contains `COM(P_I, P_E)`; the rounding
//!   is stated: `h_j − hi_j ≤ 2^(1−bits)`.
//! * **Witnesses ⊆ COM.** `P_I ⊆ P_E`, so every `P*[x]` is an instance; the
//!   claimed centroid of `P*[x_j]` must equal the recomputed exact one, hence
//!   it is a true point of `COM` (and `COM` is convex, so the hull of the
//!   witnesses is inside it); `x_j ∈ [lo_j, hi_j]`; and the witness attains
//!   its facet up to the stated slack: `0 ≤ h_j − ⟨u_j, c_j⟩ ≤ facet_slack`.
//!
//! Every violation is reported with its location (`direction j (facets[j].
//! field)`, `pair.inner vertex i`, `directions`). No decision reads an f64;
//! f64 appear only in the human summary.

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};

use super::com_locus_3d_solid::{Flat, Solid, hull};
use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::point3::{self, P3, Reader, dot, is_zero};

/// The certificate kind this module checks.
pub const KIND: &str = "com-locus-3d-approximation";

/// Largest number of directions a certificate may hold.
pub const MAX_FACETS_3D: usize = 4096;

/// Largest number of vertices of either polytope of the pair.
pub const MAX_PAIR_VERTICES_3D: usize = 20_000;

/// Largest `bits` (precision of the brackets) a certificate may state.
pub const MAX_BITS_3D: u64 = 1024;

/// Reads this kind's exact numbers and points.
const READ: Reader = Reader::new(KIND);

/// A stated sign: `"positive"`, `"zero"` or `"negative"`.
fn sign(v: &Value, path: &str) -> Result<Sign, DocumentError> {
    match v.as_str() {
        Some("positive") => Ok(Sign::Positive),
        Some("zero") => Ok(Sign::Zero),
        Some("negative") => Ok(Sign::Negative),
        _ => Err(READ.malformed(format!(
            "field `{path}`: expected \"positive\", \"zero\" or \"negative\""
        ))),
    }
}

/// The name a certificate uses for a sign.
pub fn sign_name(s: Sign) -> &'static str {
    match s {
        Sign::Positive => "positive",
        Sign::Zero => "zero",
        Sign::Negative => "negative",
    }
}

/// One direction's claims.
struct ClaimedFacet {
    u: P3,
    lo: Rational,
    hi: Rational,
    sign_lo: Sign,
    sign_hi: Sign,
    bound: Rational,
    witness_x: Rational,
    witness_centroid: P3,
}

fn facets(v: &Value) -> Result<Vec<ClaimedFacet>, DocumentError> {
    let dirs = READ.points(&v["directions"], "directions", MAX_FACETS_3D)?;
    let fs = v["facets"]
        .as_array()
        .ok_or_else(|| READ.malformed("field `facets`: expected an array of facet objects"))?;
    if dirs.len() != fs.len() {
        return Err(READ.malformed(format!(
            "`directions` has {} entries but `facets` has {}; give one facet per direction",
            dirs.len(),
            fs.len()
        )));
    }
    let mut out = Vec::with_capacity(fs.len());
    for (j, (u, f)) in dirs.into_iter().zip(fs).enumerate() {
        let p = |k: &str| format!("facets[{j}].{k}");
        out.push(ClaimedFacet {
            u,
            lo: READ.num(&f["lo"], &p("lo"))?,
            hi: READ.num(&f["hi"], &p("hi"))?,
            sign_lo: sign(&f["sign_f_lo"], &p("sign_f_lo"))?,
            sign_hi: sign(&f["sign_f_hi"], &p("sign_f_hi"))?,
            bound: READ.num(&f["bound"], &p("bound"))?,
            witness_x: READ.num(&f["witness_x"], &p("witness_x"))?,
            witness_centroid: READ.point(&f["witness_centroid"], &p("witness_centroid"))?,
        });
    }
    Ok(out)
}

fn flat_reason(f: &Flat) -> &'static str {
    match f {
        Flat::OnePoint => "all vertices coincide",
        Flat::Collinear => "all vertices are collinear",
        Flat::Coplanar => "all vertices are coplanar",
    }
}

/// `(V, ∫ p)` of `P*[x]` (times 6 and 24), exact.
fn minmax_mass(inner: &Solid, outer: &Solid, u: &P3, x: &Rational) -> (Rational, P3) {
    let (vi, mi) = inner.clipped_mass(u, x, true);
    let (ve, me) = outer.clipped_mass(u, x, false);
    (vi + ve, point3::add(&mi, &me))
}

/// `24·F(x) = 24 (⟨u, ∫ p⟩ − x·V)`, exact (same sign as `F`).
fn f_value(inner: &Solid, outer: &Solid, u: &P3, x: &Rational) -> Rational {
    let (v6, m24) = minmax_mass(inner, outer, u, x);
    dot(u, &m24) - &(x * &(v6 * Rational::from_int(4)))
}

/// The exact centroid of `P*[x]` (`None` when its volume is zero).
fn minmax_centroid(inner: &Solid, outer: &Solid, u: &P3, x: &Rational) -> Option<P3> {
    let (v6, m24) = minmax_mass(inner, outer, u, x);
    let inv = (v6 * Rational::from_int(4)).recip()?;
    Some(point3::scale(&m24, &inv))
}

fn violation(location: String, reason: String) -> DocumentViolation {
    DocumentViolation {
        location,
        severity: Severity::Invalid,
        reason,
    }
}

/// Violations of "the directions positively span ℝ³".
fn spanning_violations(dirs: &[P3]) -> Vec<DocumentViolation> {
    let mut out: Vec<DocumentViolation> = dirs
        .iter()
        .enumerate()
        .filter(|(_, u)| is_zero(u))
        .map(|(j, _)| {
            violation(
                format!("direction {j} (directions[{j}])"),
                "the zero vector is not a direction".into(),
            )
        })
        .collect();
    if !out.is_empty() {
        return out;
    }
    match hull(dirs) {
        Err(f) => out.push(violation(
            "directions".into(),
            format!(
                "the directions do not positively span ℝ³: {} (their hull has no volume)",
                flat_reason(&f)
            ),
        )),
        Ok(h) => {
            for (k, (n, c)) in h.planes().iter().enumerate() {
                if c.sign() != Sign::Positive {
                    let t = h.triangles()[k];
                    out.push(violation(
                        "directions".into(),
                        format!(
                            "the origin is not strictly inside the hull of the directions (boundary triangle of directions {}, {}, {} with normal ({}, {}, {})): they do not positively span ℝ³",
                            t[0],
                            t[1],
                            t[2],
                            n[0].to_exact_string(),
                            n[1].to_exact_string(),
                            n[2].to_exact_string()
                        ),
                    ));
                    break;
                }
            }
        }
    }
    out
}

fn report(
    violations: Vec<DocumentViolation>,
    summary: Vec<String>,
    details: Value,
) -> DocumentReport {
    DocumentReport::new(KIND, violations, summary, details)
}

/// Check a `com-locus-3d-approximation` certificate (see the [module
/// docs](self)); every violation is reported with its location.
pub fn check_com_locus_3d(v: &Value) -> Result<DocumentReport, DocumentError> {
    let pair = &v["pair"];
    if !pair.is_object() {
        return Err(READ.malformed(
            "field `pair` is missing (an object with `inner` and `outer` vertex lists)",
        ));
    }
    let inner_pts = READ.points(&pair["inner"], "pair.inner", MAX_PAIR_VERTICES_3D)?;
    let outer_pts = READ.points(&pair["outer"], "pair.outer", MAX_PAIR_VERTICES_3D)?;
    let facets = facets(v)?;
    let bits = v["bits"]
        .as_u64()
        .filter(|b| (1..=MAX_BITS_3D).contains(b))
        .ok_or_else(|| {
            READ.malformed(format!(
                "field `bits`: expected an integer in 1..={MAX_BITS_3D}"
            ))
        })?;
    let slack = READ.num(&v["facet_slack"], "facet_slack")?;
    let mut violations = Vec::new();
    let inner = hull(&inner_pts).map_err(|f| (f, "pair.inner"));
    let outer = hull(&outer_pts).map_err(|f| (f, "pair.outer"));
    let (inner, outer) = match (inner, outer) {
        (Ok(i), Ok(o)) => (i, o),
        (i, o) => {
            for (f, what) in [i.err(), o.err()].into_iter().flatten() {
                violations.push(violation(
                    what.into(),
                    format!("not a polytope with volume: {}", flat_reason(&f)),
                ));
            }
            return Ok(report(violations, Vec::new(), json!({})));
        }
    };
    for (i, p) in inner_pts.iter().enumerate() {
        if let Some(t) = outer.violated(p) {
            violations.push(violation(
                format!("pair.inner vertex {i}"),
                format!(
                    "P_I ⊄ P_E: inner vertex {i} {} lies outside the plane of P_E's boundary triangle {t}",
                    point3::text(p)
                ),
            ));
        }
    }
    let pair_ok = violations.is_empty();
    let dirs: Vec<P3> = facets.iter().map(|f| f.u.clone()).collect();
    violations.extend(spanning_violations(&dirs));
    if dirs.iter().any(is_zero) {
        return Ok(report(violations, Vec::new(), json!({})));
    }
    if slack.sign() == Sign::Negative {
        violations.push(violation(
            "facet_slack".into(),
            "the stated facet slack is negative".into(),
        ));
    }
    let width = Rational::pow2(-(bits as i32));
    let rounding = Rational::pow2(1 - bits as i32);
    let mut largest_slack = Rational::ZERO;
    for (j, f) in facets.iter().enumerate() {
        let mut bad = |field: &str, reason: String| {
            violations.push(violation(
                format!("direction {j} (facets[{j}].{field})"),
                reason,
            ));
        };
        if f.lo > f.hi {
            bad("lo", "lo > hi".into());
        }
        if &f.hi - &f.lo > width {
            bad(
                "hi",
                format!("the bracket [lo, hi] is wider than 2^-{bits} (the stated precision)"),
            );
        }
        // The bracket's ends: F(lo) ≥ 0 ≥ F(hi), with the stated signs.
        let ends = [
            ("lo", &f.lo, f.sign_lo, Sign::Negative, "<", "below"),
            ("hi", &f.hi, f.sign_hi, Sign::Positive, ">", "above"),
        ];
        for (end, x, stated, wrong, cmp, side) in ends {
            let s = f_value(&inner, &outer, &f.u, x).sign();
            if s == wrong {
                bad(
                    end,
                    format!(
                        "F({end}) {cmp} 0, i.e. X_c(P*[{end}]) {cmp} {end}: the largest displacement m_{j} is {side} {end}"
                    ),
                );
            }
            if s != stated {
                bad(
                    &format!("sign_f_{end}"),
                    format!(
                        "stated sign of F({end}) is {} but it is {}",
                        sign_name(stated),
                        sign_name(s)
                    ),
                );
            }
        }
        if f.bound < f.hi {
            bad(
                "bound",
                "the facet bound h is below hi: the half-space may cut off true centres of mass"
                    .into(),
            );
        }
        if &f.bound - &f.hi > rounding {
            bad(
                "bound",
                format!("the facet bound exceeds hi by more than the stated rounding 2^(1-{bits})"),
            );
        }
        if f.witness_x < f.lo || f.witness_x > f.hi {
            bad(
                "witness_x",
                "the witness split value is outside [lo, hi]".into(),
            );
        }
        match minmax_centroid(&inner, &outer, &f.u, &f.witness_x) {
            Some(c) => {
                if c != f.witness_centroid {
                    bad(
                        "witness_centroid",
                        format!(
                            "not the centroid of P*[x_{j}], which is {}",
                            point3::text(&c)
                        ),
                    );
                }
                let gap = &f.bound - &dot(&f.u, &c);
                if gap.sign() == Sign::Negative {
                    bad(
                        "witness_centroid",
                        "the witness centroid lies beyond the facet bound (contradicts Theorem 2)"
                            .into(),
                    );
                }
                if gap > slack {
                    bad(
                        "witness_centroid",
                        format!(
                            "the witness misses its facet by {} > facet_slack",
                            gap.to_exact_string()
                        ),
                    );
                }
                largest_slack = Rational::max(&largest_slack, &gap);
            }
            None => bad("witness_x", "P*[x_j] has zero volume".into()),
        }
    }
    let summary = vec![
        format!(
            "COM(P_I, P_E) ⊆ the intersection of {} half-spaces ⟨u_j, p⟩ ≤ h_j (certified superset{})",
            facets.len(),
            if pair_ok { "" } else { "; but P_I ⊄ P_E" }
        ),
        format!(
            "{} witness centroids (exact centroids of instances P*[x_j], true points of COM); largest facet slack {:.3e}",
            facets.len(),
            largest_slack.to_f64()
        ),
    ];
    let details = json!({
        "facets": facets.len(),
        "bits": bits,
        "largest_facet_slack": largest_slack.to_exact_string(),
    });
    Ok(report(violations, summary, details))
}
