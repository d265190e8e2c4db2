//! The trusted checker for `toleranced-push-plan` certificates (format in
//! `docs/toleranced-certificate.md`): a push plan for a part with shape
//! variation `S(P_I, P_E)` (Panahi, Davoodi & van der Stappen, UUCS-2014-007)
//! and the claimed intervals `Θ_0 … Θ_h` of contact directions.
//!
//! For every push it verifies, exactly and locally:
//! * **soundness** — every instance `P` pushed from every contact direction
//!   of the shifted previous interval `A = Θ_{i−1} + Δ_i` settles inside the
//!   claimed `Θ_i`. Either (`complement`) the arc outside `Θ_i` is unstable
//!   (Lemma 3.1: no instance rests where `δ_E < r_I`), or (`pivots`) each end
//!   of the image `Φ(A) = [Φ_L*(L(A)), Φ_U*(U(A))]` (Definition 2.3,
//!   Theorem 4.8) is bounded through a pivot direction `ξ`: an instance still
//!   turning counter-clockwise at `ξ` has `r_P(ξ) ≤ σ⁻(ξ)` (Lemma 4.1) and a
//!   decreasing `r_P ≥ r_I` (Lemma 2.2) afterwards, so it stops before the
//!   claimed end `X` once `r_I(X) ≥ σ⁻(ξ)`; starts past `ξ` must lie in a
//!   clockwise-unstable run (Observation 3.2). The lower end is the mirror.
//! * **tightness** — a witness instance (an exact polygon in the zone)
//!   pushed from a start in `A` settles inside each end's bracket, so the
//!   claimed end is within the bracket width (≤ `margin`) of the true hull.
//!
//! The checker's functions (`toleranced_zone`) are its own; nothing here
//! reads an `f64` to decide.

use std::cmp::Ordering;

use dashu::integer::IBig;
use serde_json::{Value, json};

use crate::exact::enclosure::{angle_of_dir, pi};
use crate::exact::{Dir, Rational};
use crate::geom::{QPoint, cmp_angle, same_direction};
use crate::io::certificate_file::{CERTIFICATE_FORMAT, CERTIFICATE_VERSION};
use crate::io::toleranced_certificate_file::{
    Bracket, ClaimedInterval, TOLERANCED_KIND, TolerancedCertificate, TolerancedStep, Witness,
};

use super::document::{DocumentError, DocumentReport, DocumentViolation, Severity};
use super::landing::{Enclosed, Verdict, lands, position, rotate_enclosed};
use super::toleranced_witness::{PushResult, push_polygon, read_witness};
use super::toleranced_zone::{
    ArcProperty, Side, Zone, arc_has, half_support_sq, on_closed_arc, parse_zone, r_inner_sq,
};

/// Smallest and largest rotation-enclosure precision accepted for a step.
pub const TOLERANCED_BITS: (u32, u32) = (32, 1024);
/// Precision of the angle enclosures used for margins and the final interval.
const ANGLE_BITS: u32 = 128;
/// Largest plan angle magnitude (radians).
const MAX_ANGLE: i64 = 1 << 20;

/// A claimed interval, parsed.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // a handful per certificate, never boxed for speed
enum Theta {
    Full,
    Arc {
        lcw: QPoint,
        lccw: QPoint,
        ucw: QPoint,
        uccw: QPoint,
    },
}

/// An angle lifted to the real line: whole turns plus a position on
/// `[0, 2π)` measured counter-clockwise from the step's base direction.
#[derive(Clone, Debug)]
struct Lifted {
    turns: i64,
    pos: QPoint,
}

/// The smallest lift of `pos` that is `≥ at`.
fn lift_at_or_after(pos: QPoint, at: &Lifted) -> Lifted {
    let turns = if cmp_angle(&pos, &at.pos) == Ordering::Less {
        at.turns + 1
    } else {
        at.turns
    };
    Lifted { turns, pos }
}

/// The largest lift of `pos` that is `≤ at`.
fn lift_at_or_before(pos: QPoint, at: &Lifted) -> Lifted {
    let turns = if cmp_angle(&pos, &at.pos) == Ordering::Greater {
        at.turns - 1
    } else {
        at.turns
    };
    Lifted { turns, pos }
}

fn dir_text(p: &QPoint) -> String {
    Dir::new(p.x.clone(), p.y.clone())
        .map(|d| d.to_exact_string())
        .unwrap_or_else(|| "0,0".into())
}

fn parse_dir(s: &str) -> Option<QPoint> {
    let d = Dir::parse(s)?;
    Some(QPoint::new(d.x().clone(), d.y().clone()))
}

fn angle(p: &QPoint) -> crate::exact::RInterval {
    match Dir::new(p.x.clone(), p.y.clone()) {
        Some(d) => angle_of_dir(&d, ANGLE_BITS),
        None => crate::exact::RInterval::point(Rational::ZERO),
    }
}

struct Ctx {
    violations: Vec<DocumentViolation>,
}

impl Ctx {
    fn invalid(&mut self, location: impl Into<String>, reason: impl Into<String>) {
        self.violations.push(DocumentViolation {
            location: location.into(),
            severity: Severity::Invalid,
            reason: reason.into(),
        });
    }
    fn not_robust(&mut self, location: impl Into<String>, reason: impl Into<String>) {
        self.violations.push(DocumentViolation {
            location: location.into(),
            severity: Severity::NotRobust,
            reason: reason.into(),
        });
    }
}

fn malformed(reason: impl Into<String>) -> DocumentError {
    DocumentError::Malformed {
        kind: TOLERANCED_KIND.into(),
        reason: reason.into(),
    }
}

/// Parse one bracket end; a bad direction is a violation at its location.
fn bracket_dir(ctx: &mut Ctx, loc: &str, field: &str, s: &str) -> Option<QPoint> {
    let d = parse_dir(s);
    if d.is_none() {
        ctx.invalid(
            loc,
            format!("{field} = \"{s}\" is not a nonzero rational direction \"x,y\""),
        );
    }
    d
}

fn parse_theta(ctx: &mut Ctx, i: usize, c: &ClaimedInterval, margin: &Rational) -> Option<Theta> {
    let loc = format!("interval {i}");
    if c.index != i {
        ctx.invalid(&loc, format!("index = {} (want {i})", c.index));
    }
    if c.full {
        if c.lower.is_some() || c.upper.is_some() {
            ctx.invalid(&loc, "a full interval has no lower/upper brackets");
        }
        return Some(Theta::Full);
    }
    let (Some(lo), Some(up)) = (&c.lower, &c.upper) else {
        ctx.invalid(
            &loc,
            "missing bracket: a non-full interval needs `lower` and `upper`",
        );
        return None;
    };
    let mut get = |b: &Bracket, end: &str| {
        let l = format!("interval {i} {end}");
        let cw = bracket_dir(ctx, &l, "cw", &b.cw);
        let ccw = bracket_dir(ctx, &l, "ccw", &b.ccw);
        cw.zip(ccw)
    };
    let l = get(lo, "lower");
    let u = get(up, "upper");
    let ((lcw, lccw), (ucw, uccw)) = (l?, u?);
    for (end, cw, ccw) in [("lower", &lcw, &lccw), ("upper", &ucw, &uccw)] {
        let l = format!("interval {i} {end}");
        let rel = position(ccw, cw, 1);
        if cmp_angle(&rel, &QPoint::from_ints(0, 1)) != Ordering::Less {
            ctx.invalid(
                &l,
                "the bracket from cw to ccw is not shorter than π/2 (are cw and ccw swapped?)",
            );
            continue;
        }
        let w = angle(&rel);
        if w.hi > *margin {
            if w.lo > *margin {
                ctx.invalid(
                    &l,
                    format!(
                        "bracket width ≈ {:.3e} rad exceeds the margin {}",
                        w.mid().to_f64(),
                        margin.to_exact_string()
                    ),
                );
            } else {
                ctx.not_robust(
                    &l,
                    "bracket width equals the margin to within the enclosure",
                );
            }
        }
    }
    // Order lower.cw ≤ lower.ccw ≤ upper.cw ≤ upper.ccw around the circle.
    let p1 = position(&lccw, &lcw, 1);
    let p2 = position(&ucw, &lcw, 1);
    let p3 = position(&uccw, &lcw, 1);
    if cmp_angle(&p1, &p2) == Ordering::Greater || cmp_angle(&p2, &p3) == Ordering::Greater {
        ctx.invalid(
            &loc,
            "brackets out of order: want lower.cw ≤ lower.ccw ≤ upper.cw ≤ upper.ccw counter-clockwise",
        );
    }
    Some(Theta::Arc {
        lcw,
        lccw,
        ucw,
        uccw,
    })
}

/// The shifted previous interval: enclosures of its two outer ends.
struct Shifted {
    lower: Enclosed,
    upper: Enclosed,
}

struct StepCtx<'a> {
    zone: &'a Zone,
    step: usize,
    prev: &'a Theta,
    cur: &'a Theta,
    delta: Option<Rational>,
    bits: u32,
}

/// Which end of the image `Φ(A)` a `pivots` hint bounds.
#[derive(Clone, Copy, PartialEq, Eq)]
enum End {
    /// `Φ_U*(U(A))`, bounded by the claimed `X = upper.ccw`.
    Upper,
    /// `Φ_L*(L(A))`, bounded by the claimed `Y = lower.cw` (the mirror image).
    Lower,
}

/// One end of a `pivots` step (Lemma 4.1 + Lemma 2.2 through the pivot `ξ`,
/// Observation 3.2 for a `cw_run`/`ccw_run`); returns the lift of the claimed
/// end `claimed` (`X` for [`End::Upper`], `Y` for [`End::Lower`]). The lower
/// end is the mirror image of the upper one: every "after" becomes "before",
/// `σ⁻` becomes `σ⁺`, clockwise-unstable becomes counter-clockwise-unstable.
fn pivot_end(
    ctx: &mut Ctx,
    s: &StepCtx,
    st: &TolerancedStep,
    a: &Shifted,
    claimed: &QPoint,
    end: End,
) -> Option<Lifted> {
    let upper = end == End::Upper;
    let name = if upper { "upper" } else { "lower" };
    let loc = format!("step {} {name}", s.step);
    let hint = if upper {
        st.upper.as_ref().map(|h| (h.pivot.as_str(), h.cw_run))
    } else {
        st.lower.as_ref().map(|h| (h.pivot.as_str(), h.ccw_run))
    };
    let Some((pivot, run)) = hint else {
        ctx.invalid(&loc, format!("missing `{name}` hint (pivot)"));
        return None;
    };
    let base = &a.lower.lo;
    // The outer end of A on this side (and the inner side of its enclosure).
    let (outer, inner) = if upper {
        (&a.upper.hi, &a.upper.lo)
    } else {
        (&a.lower.lo, &a.lower.hi)
    };
    let a_end = Lifted {
        turns: 0,
        pos: position(outer, base, 1),
    };
    let (xi, alt) = match pivot {
        "start" => (outer.clone(), Some(inner.clone())),
        "end" => (claimed.clone(), None),
        other => match parse_dir(other) {
            Some(d) => (d, None),
            None => {
                ctx.invalid(
                    &loc,
                    format!("pivot = \"{other}\": want \"start\", \"end\" or a direction \"x,y\""),
                );
                return None;
            }
        },
    };
    // "after" on this side: counter-clockwise for the upper end.
    let after = |p: QPoint, at: &Lifted| {
        if upper {
            lift_at_or_after(p, at)
        } else {
            lift_at_or_before(p, at)
        }
    };
    let before = |p: QPoint, at: &Lifted| {
        if upper {
            lift_at_or_before(p, at)
        } else {
            lift_at_or_after(p, at)
        }
    };
    let xi_l = if run {
        let (arc, prop, what) = if upper {
            (
                (&xi, outer),
                ArcProperty::CwUnstable,
                "cw_run: the arc from the pivot {p} to the shifted upper end is not clockwise unstable",
            )
        } else {
            (
                (outer, &xi),
                ArcProperty::CcwUnstable,
                "ccw_run: the arc from the shifted lower end to the pivot {p} is not counter-clockwise unstable",
            )
        };
        if let Err(f) = arc_has(s.zone, Some(arc), prop) {
            ctx.invalid(
                &loc,
                format!(
                    "{} at {}: {}",
                    what.replace("{p}", &dir_text(&xi)),
                    dir_text(&f.at),
                    f.reason
                ),
            );
        }
        before(position(&xi, base, 1), &a_end)
    } else {
        after(position(&xi, base, 1), &a_end)
    };
    let end_l = after(position(claimed, base, 1), &xi_l);
    let side = if upper { Side::Cw } else { Side::Ccw };
    let r_claimed = r_inner_sq(s.zone, claimed);
    if r_claimed < half_support_sq(s.zone, &xi, side) {
        let robust_fail = alt
            .as_ref()
            .is_none_or(|d| r_claimed < half_support_sq(s.zone, d, side));
        let msg = if upper {
            format!(
                "r_I(upper.ccw = {}) < σ⁻(pivot {}): an instance still turning counter-clockwise at the pivot can pass the claimed upper end; Θ_{} does not contain Φ_U*",
                dir_text(claimed),
                dir_text(&xi),
                s.step
            )
        } else {
            format!(
                "r_I(lower.cw = {}) < σ⁺(pivot {}): an instance still turning clockwise at the pivot can pass the claimed lower end; Θ_{} does not contain Φ_L*",
                dir_text(claimed),
                dir_text(&xi),
                s.step
            )
        };
        if robust_fail {
            ctx.invalid(&loc, msg);
        } else {
            ctx.not_robust(
                &loc,
                format!("{msg} at the outer enclosure end only (raise bits)"),
            );
        }
    }
    Some(end_l)
}

fn shifted(ctx: &mut Ctx, s: &StepCtx) -> Option<Shifted> {
    let (Theta::Arc { lcw, uccw, .. }, Some(delta)) = (s.prev, &s.delta) else {
        return None;
    };
    let lower = rotate_enclosed(lcw, delta, s.bits)?;
    let upper = rotate_enclosed(uccw, delta, s.bits)?;
    // The two enclosures must not overlap and must keep their order.
    let base = &lower.lo;
    let p_lhi = position(&lower.hi, base, 1);
    let p_ulo = position(&upper.lo, base, 1);
    let p_uhi = position(&upper.hi, base, 1);
    if cmp_angle(&p_lhi, &p_ulo) == Ordering::Greater
        || cmp_angle(&p_ulo, &p_uhi) == Ordering::Greater
    {
        ctx.not_robust(
            format!("step {}", s.step),
            "the enclosures of the shifted previous interval's ends overlap (raise bits)",
        );
        return None;
    }
    Some(Shifted { lower, upper })
}

fn soundness(ctx: &mut Ctx, s: &StepCtx, st: &TolerancedStep) {
    let loc = format!("step {}", s.step);
    let Theta::Arc {
        lcw: y, uccw: x, ..
    } = s.cur
    else {
        if st.proof != "full" {
            ctx.invalid(
                &loc,
                format!(
                    "proof = \"{}\" but Θ_{} is full: write \"full\"",
                    st.proof, s.step
                ),
            );
        }
        return;
    };
    match st.proof.as_str() {
        "complement" => {
            if let Err(f) = arc_has(s.zone, Some((x, y)), ArcProperty::Unstable) {
                ctx.invalid(
                    &loc,
                    format!(
                        "complement: the arc outside Θ_{} (from upper.ccw {} to lower.cw {}) contains a p-stable direction near {}: {}",
                        s.step,
                        dir_text(x),
                        dir_text(y),
                        dir_text(&f.at),
                        f.reason
                    ),
                );
            }
        }
        "pivots" => {
            if matches!(s.prev, Theta::Full) {
                ctx.invalid(
                    &loc,
                    "proof \"pivots\" needs a non-full previous interval; use \"complement\"",
                );
                return;
            }
            let Some(a) = shifted(ctx, s) else {
                return;
            };
            let xl = pivot_end(ctx, s, st, &a, x, End::Upper);
            let yl = pivot_end(ctx, s, st, &a, y, End::Lower);
            if let (Some(xl), Some(yl)) = (xl, yl) {
                let ok = match xl.turns - yl.turns {
                    0 => cmp_angle(&xl.pos, &yl.pos) != Ordering::Less,
                    1 => cmp_angle(&xl.pos, &yl.pos) == Ordering::Less,
                    _ => false,
                };
                if !ok {
                    ctx.invalid(
                        &loc,
                        format!(
                            "the proven bounds span {} turns: the lower bound and upper bound of the image are not the ends of the claimed arc Θ_{} (the image wraps or the pivots are on the wrong side)",
                            xl.turns - yl.turns,
                            s.step
                        ),
                    );
                }
            }
        }
        other => ctx.invalid(
            &loc,
            format!("proof = \"{other}\": want \"complement\" or \"pivots\""),
        ),
    }
}

fn tightness(ctx: &mut Ctx, s: &StepCtx, st: &TolerancedStep) {
    let Theta::Arc {
        lcw,
        lccw,
        ucw,
        uccw,
    } = s.cur
    else {
        if let Err(f) = arc_has(s.zone, None, ArcProperty::Stable) {
            ctx.invalid(
                format!("interval {}", s.step),
                format!(
                    "Θ_{} is claimed full but direction {} is unstable ({}): the interval after this push is smaller",
                    s.step,
                    dir_text(&f.at),
                    f.reason
                ),
            );
        }
        return;
    };
    for (end, cw, ccw) in [("lower", lcw, lccw), ("upper", ucw, uccw)] {
        let loc = format!("step {} witness {end}", s.step);
        let ws: Vec<&Witness> = st.witnesses.iter().filter(|w| w.end == end).collect();
        if ws.len() != 1 {
            ctx.invalid(
                &loc,
                format!("{} witnesses for the {end} end (want exactly 1)", ws.len()),
            );
            continue;
        }
        witness(ctx, s, ws[0], &loc, cw, ccw);
    }
    for w in &st.witnesses {
        if w.end != "lower" && w.end != "upper" {
            ctx.invalid(
                format!("step {} witness", s.step),
                format!("end = \"{}\" (want \"lower\" or \"upper\")", w.end),
            );
        }
    }
}

fn witness(ctx: &mut Ctx, s: &StepCtx, w: &Witness, loc: &str, cw: &QPoint, ccw: &QPoint) {
    let poly = match read_witness(s.zone, &w.polygon, "polygon") {
        Ok(p) => p,
        Err(es) => {
            for e in es {
                ctx.invalid(loc, e);
            }
            return;
        }
    };
    let Some(start) = parse_dir(&w.start) else {
        ctx.invalid(loc, format!("start = \"{}\" is not a direction", w.start));
        return;
    };
    if let (Theta::Arc { lcw, uccw, .. }, Some(delta)) = (s.prev, &s.delta) {
        match rotate_enclosed(&start, &(-delta), s.bits) {
            Some(e) => match lands(lcw, uccw, &e, 1) {
                Verdict::Inside => {}
                Verdict::Straddles => ctx.not_robust(
                    loc,
                    "start − Δ is on the edge of Θ_{i−1} at this precision (raise bits or move the start inward)",
                ),
                Verdict::Outside => ctx.invalid(
                    loc,
                    format!(
                        "start {} is not in the shifted previous interval Θ_{} + Δ: that contact direction is not possible before this push",
                        w.start,
                        s.step - 1
                    ),
                ),
            },
            None => ctx.invalid(loc, "start is the zero vector"),
        }
    }
    let rest = match push_polygon(&poly, &start) {
        PushResult::Rest { normal, .. } => normal,
        PushResult::Degenerate(r) => {
            ctx.invalid(loc, format!("degenerate push: {r}"));
            return;
        }
    };
    match parse_dir(&w.rest) {
        Some(r) if same_direction(&r, &rest) => {}
        _ => ctx.invalid(
            loc,
            format!(
                "rest = \"{}\" but the witness pushed at {} settles at {}",
                w.rest,
                w.start,
                dir_text(&rest)
            ),
        ),
    }
    if !on_closed_arc(cw, ccw, &rest) {
        ctx.invalid(
            loc,
            format!(
                "not tight: the witness settles at {} (≈ {:.6} rad), outside the bracket [{}, {}]",
                dir_text(&rest),
                angle(&rest).mid().to_f64(),
                dir_text(cw),
                dir_text(ccw)
            ),
        );
    }
}

fn final_interval(
    ctx: &mut Ctx,
    cert: &TolerancedCertificate,
    last: &Theta,
    beta: &Rational,
) -> Option<(Rational, Rational)> {
    let f = &cert.final_interval;
    let Theta::Arc { lcw, uccw, .. } = last else {
        if !f.full {
            ctx.invalid(
                "final_interval",
                "Θ_h is full: final_interval must be {\"full\": true}",
            );
        }
        return None;
    };
    let (Some(lo), Some(hi)) = (
        f.lo.as_deref().and_then(|s| Rational::parse(s).ok()),
        f.hi.as_deref().and_then(|s| Rational::parse(s).ok()),
    ) else {
        ctx.invalid(
            "final_interval",
            "lo and hi must be exact rationals (radians)",
        );
        return None;
    };
    let p = pi(ANGLE_BITS);
    let two = Rational::from_int(2);
    let w = &hi - &lo;
    if w.sign() == crate::exact::Sign::Negative || w >= &two * &p.lo {
        ctx.invalid("final_interval", "want lo ≤ hi < lo + 2π");
        return None;
    }
    let al = angle(lcw);
    let len = angle(&position(uccw, lcw, 1));
    // World orientations φ = β − ψ lie in [β − angL − len, β − angL].
    let c_lo = beta - &al.hi - &len.hi - &lo; // need 2πk ≤ c_lo
    let c_hi = beta - &al.lo - &hi; // need 2πk ≥ c_hi
    let two_pi_lo = &two * &p.lo;
    let two_pi_hi = &two * &p.hi;
    let k0 = (&c_hi / &two_pi_hi).floor();
    for dk in -1i64..=2 {
        let k = Rational::from_big(&k0 + IBig::from(dk), IBig::ONE)?;
        let (tk_lo, tk_hi) = if k.sign() == crate::exact::Sign::Negative {
            (&two_pi_hi * &k, &two_pi_lo * &k)
        } else {
            (&two_pi_lo * &k, &two_pi_hi * &k)
        };
        if tk_lo >= c_hi && tk_hi <= c_lo {
            return Some((lo, hi));
        }
    }
    ctx.invalid(
        "final_interval",
        format!(
            "[{}, {}] does not contain the world orientations β_h − Θ_h ≈ [{:.9}, {:.9}] (mod 2π)",
            lo.to_exact_string(),
            hi.to_exact_string(),
            (beta - &al.mid() - &len.mid()).to_f64(),
            (beta - &al.mid()).to_f64()
        ),
    );
    None
}

/// Check a `toleranced-push-plan` certificate document.
pub fn check_toleranced(v: &Value) -> Result<DocumentReport, DocumentError> {
    let cert: TolerancedCertificate =
        serde_json::from_value(v.clone()).map_err(|e| malformed(e.to_string()))?;
    if cert.format != CERTIFICATE_FORMAT
        || cert.version != CERTIFICATE_VERSION
        || cert.kind != TOLERANCED_KIND
    {
        return Err(malformed(format!(
            "format/version/kind = {}/{}/{} (want {CERTIFICATE_FORMAT}/{CERTIFICATE_VERSION}/{TOLERANCED_KIND})",
            cert.format, cert.version, cert.kind
        )));
    }
    if cert.action != "push" {
        return Err(malformed(format!(
            "action = \"{}\": toleranced plans are pushes",
            cert.action
        )));
    }
    let zone = parse_zone(&cert.part).map_err(|e| malformed(e.to_string()))?;
    let mut angles = Vec::with_capacity(cert.angles.len());
    for (i, a) in cert.angles.iter().enumerate() {
        match Rational::parse(&a.exact) {
            Ok(r) if r.abs() <= Rational::from_int(MAX_ANGLE) => angles.push(r),
            _ => {
                return Err(malformed(format!(
                    "angles[{i}].exact = \"{}\" is not an exact rational within ±{MAX_ANGLE} rad",
                    a.exact
                )));
            }
        }
    }
    let margin = Rational::parse(&cert.margin)
        .ok()
        .filter(|m| m.sign() != crate::exact::Sign::Negative)
        .ok_or_else(|| {
            malformed(format!(
                "margin = \"{}\" is not a nonnegative rational",
                cert.margin
            ))
        })?;
    let mut ctx = Ctx {
        violations: Vec::new(),
    };
    let h = angles.len();
    if h == 0 {
        ctx.invalid("angles", "the plan has no push");
    }
    if cert.intervals.len() != h + 1 {
        ctx.invalid(
            "intervals",
            format!(
                "{} intervals for {h} pushes (want Θ_0 … Θ_{h})",
                cert.intervals.len()
            ),
        );
    }
    if cert.steps.len() != h {
        ctx.invalid(
            "steps",
            format!("{} steps for {h} pushes", cert.steps.len()),
        );
    }
    let thetas: Vec<Option<Theta>> = cert
        .intervals
        .iter()
        .enumerate()
        .map(|(i, c)| parse_theta(&mut ctx, i, c, &margin))
        .collect();
    if let Some(Some(t)) = thetas.first()
        && !matches!(t, Theta::Full)
    {
        ctx.invalid(
            "interval 0",
            "Θ_0 is the whole circle: write {\"index\": 0, \"full\": true}",
        );
    }
    for (i, st) in cert.steps.iter().enumerate().take(h) {
        let step = i + 1;
        let loc = format!("step {step}");
        if st.step != step {
            ctx.invalid(&loc, format!("steps[{i}].step = {} (want {step})", st.step));
        }
        let (delta, bits) = if step == 1 {
            if st.shift.is_some() || st.bits.is_some() {
                ctx.invalid(&loc, "the first push has no shift/bits");
            }
            (None, 0)
        } else {
            let want = &angles[i] - &angles[i - 1];
            match &st.shift {
                Some(s) if Rational::parse(&s.exact).ok().as_ref() == Some(&want) => {}
                _ => ctx.invalid(
                    &loc,
                    format!(
                        "shift must be angles[{i}] − angles[{}] = {}",
                        i - 1,
                        want.to_exact_string()
                    ),
                ),
            }
            let bits = match st.bits {
                Some(b) if (TOLERANCED_BITS.0..=TOLERANCED_BITS.1).contains(&b) => b,
                other => {
                    ctx.invalid(
                        &loc,
                        format!(
                            "bits = {other:?}: want {} … {}",
                            TOLERANCED_BITS.0, TOLERANCED_BITS.1
                        ),
                    );
                    continue;
                }
            };
            (Some(want), bits)
        };
        let (Some(Some(prev)), Some(Some(cur))) = (thetas.get(i), thetas.get(step)) else {
            continue;
        };
        if matches!(prev, Theta::Full) && !matches!(cur, Theta::Full) && st.proof != "complement" {
            ctx.invalid(
                &loc,
                format!(
                    "after a full interval the proof must be \"complement\", not \"{}\"",
                    st.proof
                ),
            );
            continue;
        }
        let s = StepCtx {
            zone: &zone,
            step,
            prev,
            cur,
            delta: if matches!(prev, Theta::Full) {
                None
            } else {
                delta
            },
            bits,
        };
        soundness(&mut ctx, &s, st);
        tightness(&mut ctx, &s, st);
    }
    let last = thetas.get(h).and_then(|t| t.clone());
    let fin = match (&last, angles.last()) {
        (Some(t), Some(b)) => final_interval(&mut ctx, &cert, t, b),
        _ => None,
    };
    let mut summary = Vec::new();
    let mut details = json!({ "pushes": h, "margin": margin.to_exact_string() });
    match &last {
        Some(Theta::Arc { lcw, uccw, .. }) => {
            let len = angle(&position(uccw, lcw, 1));
            summary.push(format!(
                "Θ_{h} = [{}, {}] (contact directions ≈ [{:.6}, {:.6}] rad, length ≤ {:.6} rad), tight within margin {}",
                dir_text(lcw),
                dir_text(uccw),
                angle(lcw).mid().to_f64(),
                angle(uccw).mid().to_f64(),
                len.hi.to_f64(),
                margin.to_exact_string()
            ));
            details["final_theta"] = json!([dir_text(lcw), dir_text(uccw)]);
            details["final_theta_length_upper"] = json!(len.hi.to_exact_string());
        }
        Some(Theta::Full) => summary.push(format!(
            "Θ_{h} = S¹ (no push can reduce the uncertainty: no unstable direction)"
        )),
        None => {}
    }
    if let Some((lo, hi)) = fin {
        summary.push(format!(
            "final world orientations within [{}, {}] rad",
            lo.to_exact_string(),
            hi.to_exact_string()
        ));
        details["final_interval"] = json!([lo.to_exact_string(), hi.to_exact_string()]);
    }
    Ok(DocumentReport {
        kind: TOLERANCED_KIND.into(),
        violations: ctx.violations,
        summary,
        details,
    })
}
