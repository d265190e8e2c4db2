//! Verification of a perfect-part plan certificate, step by step, each step
//! a local exact test against the transfer function the checker re-derives
//! itself from the part (`super::rederive`). Nothing else in the file is
//! trusted: hints are only used to know *which* exact comparison to make.

use crate::exact::Rational;
use crate::exact::enclosure::RInterval;
use crate::exact::enclosure::angle_fixed::{angle_fixed, pi_fixed_interval};
use crate::geom::{Part, QPoint, same_direction};
use crate::io::certificate_file::{
    CERTIFICATE_FORMAT, CERTIFICATE_VERSION, Certificate, Landing, RestRef,
};
use crate::io::part_file::parse_part_value;

use super::landing::{Enclosed, Verdict, lands, left_room, right_room, rotate_enclosed};
use super::rederive::{CheckedSteps, push_squeeze_steps, push_steps, squeeze_steps};

/// Largest rotation-enclosure precision the checker will use.
pub const MAX_BITS: u32 = 1024;
/// Resolution (fraction bits) of the margin and orientation enclosures the
/// checker reports: both are computed in fixed point at `2^-64`
/// (`enclosure::angle_fixed`).
pub const REPORT_BITS: u32 = crate::exact::enclosure::angle_fixed::FRAC_BITS;
/// Largest plan angle magnitude (radians) the checker accepts; plan angles
/// are f64 jaw directions, so anything larger is a malformed file (and would
/// make the angle reduction needlessly expensive).
pub const MAX_ANGLE: i64 = 1 << 20;
/// Widest claimed final-orientation enclosure accepted (radians, as 2^-k):
/// a wider one is true but says nothing useful.
pub const MAX_ENCLOSURE_WIDTH_LOG2: i32 = -32;

/// What is wrong at one place of a certificate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ViolationKind {
    /// The claim is false or a hint does not match the part.
    Invalid,
    /// The claim may be true but an enclosure straddles a break: a jaw angle
    /// sits on (or within the enclosure of) an equilibrium boundary.
    NotRobust,
}

/// A violation with its location.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation {
    /// 1-based action number (0: the certificate as a whole).
    pub step: usize,
    /// Kind.
    pub kind: ViolationKind,
    /// Explanation naming the field.
    pub reason: String,
}

/// The checker's verdict.
#[derive(Clone, Debug)]
pub struct CheckReport {
    /// Every violation found (empty = valid).
    pub violations: Vec<Violation>,
    /// Certified margins per action (lower bounds, radians; `None` for the first).
    pub margins: Vec<Option<Rational>>,
    /// Enclosures `(lo, hi)` of the final orientations (radians, `[0, 2π)`).
    pub final_orientations: Vec<(Rational, Rational)>,
    /// The final rest direction, when the certificate got that far.
    pub final_rest: Option<QPoint>,
    /// Symmetry order re-derived from the part.
    pub symmetry: u32,
}

impl CheckReport {
    /// `true` when there is no violation.
    pub fn is_valid(&self) -> bool {
        self.violations.is_empty()
    }

    /// `true` when some violation is a real invalidity (not only robustness).
    pub fn has_invalid(&self) -> bool {
        self.violations
            .iter()
            .any(|v| v.kind == ViolationKind::Invalid)
    }
}

/// Why a certificate cannot be checked at all (exit code 2).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum UnusableCertificate {
    /// Not JSON or not of the certificate shape.
    #[error("not a pushproof certificate: {0}")]
    Shape(String),
    /// The part inside is unusable.
    #[error("the certificate's part is unusable: {0}")]
    Part(String),
}

struct Ctx<'a, 't> {
    cs: &'a CheckedSteps,
    violations: Vec<Violation>,
    /// Memo of [`Ctx::names`] for rests (`[0]`) and breaks (`[1]`), by
    /// index: the last text checked there and its verdict. The same rest
    /// and break names recur from step to step of a certificate.
    named: [Vec<Option<(&'t str, bool)>>; 2],
}

impl<'a, 't> Ctx<'a, 't> {
    /// Does `text` name the direction `want` (entry `index` of the rests, or
    /// of the breaks when `is_break`)? Parsed and compared exactly once per
    /// distinct `(is_break, index, text)`.
    fn names(&mut self, is_break: bool, index: usize, text: &'t str, want: &QPoint) -> bool {
        let memo = &mut self.named[usize::from(is_break)];
        if let Some(Some((t, verdict))) = memo.get(index)
            && *t == text
        {
            return *verdict;
        }
        // The certificate writes each direction as its normalized vector, as
        // the re-derivation holds it: a text equal to the exact text of
        // `want`'s coordinates parses back to exactly those coordinates
        // (`Rational::parse` of `to_exact_string` is the same rational), so
        // it names `want` without a parse; any other text is parsed, and
        // equal coordinates are the same direction without the (exact,
        // zero-cross) predicate.
        let verdict = names_coordinates(text, want)
            || parse_dir(text).is_some_and(|d| d == *want || same_direction(&d, want));
        if index < memo.len() {
            memo[index] = Some((text, verdict));
        }
        verdict
    }

    fn invalid(&mut self, step: usize, reason: String) {
        self.violations.push(Violation {
            step,
            kind: ViolationKind::Invalid,
            reason,
        });
    }
    fn not_robust(&mut self, step: usize, reason: String) {
        self.violations.push(Violation {
            step,
            kind: ViolationKind::NotRobust,
            reason,
        });
    }

    /// The rest a reference names, if index and direction agree.
    fn rest(&mut self, step: usize, field: &str, r: &'t RestRef) -> Option<&'a QPoint> {
        let cs = self.cs;
        let Some(want) = cs.rests.get(r.index) else {
            self.invalid(
                step,
                format!(
                    "{field}.index = {} but the part has {} rest orientations",
                    r.index,
                    self.cs.rests.len()
                ),
            );
            return None;
        };
        if self.names(false, r.index, &r.dir, want) {
            return Some(want);
        }
        self.invalid(
            step,
            format!(
                "{field}.dir = \"{}\" is not rest {} of the part (which is {})",
                r.dir,
                r.index,
                dir_text(want)
            ),
        );
        None
    }
}

/// `true` when `text` is exactly `"{x},{y}"` with the exact texts
/// (`Rational::to_exact_string`) of `want`'s coordinates.
fn names_coordinates(text: &str, want: &QPoint) -> bool {
    let Some((a, b)) = text.split_once(',') else {
        return false;
    };
    a == want.x.to_exact_string() && b == want.y.to_exact_string()
}

/// Parse `"x,y"`.
///
/// Exactly what `Dir::parse` accepts (two exact numbers split at the first
/// comma, not both zero), without building the `Dir`'s enclosures.
pub fn parse_dir(s: &str) -> Option<QPoint> {
    let (a, b) = s.split_once(',')?;
    let (x, y) = (Rational::parse(a).ok()?, Rational::parse(b).ok()?);
    if x.is_zero() && y.is_zero() {
        return None;
    }
    Some(QPoint::new(x, y))
}

/// Exact text of a direction: `Dir::to_exact_string` of it (the normalized
/// vector, larger component `±1`), written from `landing::normalized_parts`
/// (the same rationals) without building the two `Dir`s.
pub fn dir_text(p: &QPoint) -> String {
    match super::landing::normalized_parts(p) {
        Some((x, y)) => {
            let mut s = x.to_exact_string();
            s.push(',');
            s.push_str(&y.to_exact_string());
            s
        }
        None => "0,0".into(),
    }
}

/// Parse a certificate's JSON text.
pub fn parse_certificate(text: &str) -> Result<Certificate, UnusableCertificate> {
    serde_json::from_str(text).map_err(|e| UnusableCertificate::Shape(e.to_string()))
}

/// The checker's own transfer function for the certificate's action.
pub fn transfer_for(part: &Part, action: &str) -> Result<CheckedSteps, UnusableCertificate> {
    let r = match action {
        "push" => push_steps(part),
        "squeeze" => squeeze_steps(part),
        "push-squeeze" => push_squeeze_steps(part),
        other => {
            return Err(UnusableCertificate::Shape(format!(
                "action '{other}' (use push, squeeze or push-squeeze)"
            )));
        }
    };
    r.map_err(|e| UnusableCertificate::Part(e.to_string()))
}

/// Check a certificate.
pub fn check_certificate(cert: &Certificate) -> Result<CheckReport, UnusableCertificate> {
    check_kind(cert)?;
    // The part object as already parsed with the certificate (no second
    // text round trip; the same checks and errors as a part file).
    let part = parse_part_value(&cert.part, "certificate.part")
        .map_err(|e| UnusableCertificate::Part(e.to_string()))?;
    check_with_parsed_part(cert, &part)
}

/// The format / version / kind gate of [`check_certificate`].
fn check_kind(cert: &Certificate) -> Result<(), UnusableCertificate> {
    if cert.format != CERTIFICATE_FORMAT
        || cert.version != CERTIFICATE_VERSION
        || cert.kind != "perfect-part-plan"
    {
        return Err(UnusableCertificate::Shape(format!(
            "format/version/kind = {}/{}/{} (want {CERTIFICATE_FORMAT}/{CERTIFICATE_VERSION}/perfect-part-plan)",
            cert.format, cert.version, cert.kind
        )));
    }
    Ok(())
}

/// [`check_certificate`] after its part parsing: `part` must be what
/// `parse_part_value` makes of `cert.part` (see `super::with_part`).
pub(super) fn check_with_parsed_part(
    cert: &Certificate,
    part: &Part,
) -> Result<CheckReport, UnusableCertificate> {
    check_kind(cert)?;
    let cs = transfer_for(part, &cert.action)?;
    let k = cs.symmetry;
    let mut ctx = Ctx {
        cs: &cs,
        violations: Vec::new(),
        named: [vec![None; cs.rests.len()], vec![None; cs.breaks.len()]],
    };
    if cert.symmetry != k {
        ctx.invalid(
            0,
            format!(
                "symmetry = {} but the part's transfer function has symmetry order {k}",
                cert.symmetry
            ),
        );
    }
    if cert.steps.len() != cert.angles.len() {
        ctx.invalid(
            0,
            format!(
                "{} steps for {} angles",
                cert.steps.len(),
                cert.angles.len()
            ),
        );
    }
    let mut angles = Vec::with_capacity(cert.angles.len());
    for (i, a) in cert.angles.iter().enumerate() {
        match Rational::parse(&a.exact) {
            Ok(r) if r.abs() <= Rational::from_int(MAX_ANGLE) => angles.push(r),
            Ok(_) => {
                return Err(UnusableCertificate::Shape(format!(
                    "angles[{i}].exact = {} is outside ±{MAX_ANGLE} rad",
                    a.exact
                )));
            }
            Err(e) => {
                return Err(UnusableCertificate::Shape(format!(
                    "angles[{i}].exact: {e}"
                )));
            }
        }
    }
    if cert.steps.is_empty() || angles.is_empty() {
        ctx.invalid(0, "the certificate has no actions".into());
    }
    let nr = cs.rests.len();
    let mut margins = Vec::new();
    // State carried from step to step: the certificate's claim, each step
    // checked locally given the previous claim.
    let mut prev: Option<(&QPoint, &QPoint, usize, usize)> = None;
    for (i, st) in cert.steps.iter().enumerate() {
        let step = i + 1;
        if st.step != step {
            ctx.invalid(step, format!("steps[{i}].step = {} (want {step})", st.step));
        }
        let first = ctx.rest(step, "state_first", &st.state_first);
        let last = ctx.rest(step, "state_last", &st.state_last);
        if step == 1 {
            margins.push(None);
            // After the first action from an unknown orientation every rest is
            // possible: the claimed run must cover them all.
            if nr > 0 && (st.state_first.index + nr - 1) % nr != st.state_last.index {
                ctx.invalid(step, format!(
                    "after the first action every rest is possible, but the claimed run {}..{} does not cover all {nr}",
                    st.state_first.index, st.state_last.index
                ));
            }
        } else if let (Some((pf, pl, pfi, pli)), Some(a1), Some(a0)) =
            (prev, angles.get(i), angles.get(i - 1))
        {
            let delta = a1 - a0;
            match &st.shift {
                Some(s) if Rational::parse(&s.exact).ok().as_ref() == Some(&delta) => {}
                _ => ctx.invalid(
                    step,
                    format!("shift must be angles[{i}] − angles[{}] = {delta}", i - 1),
                ),
            }
            let got_first = landing(
                &mut ctx,
                step,
                "first_lands",
                st.first_lands.as_ref(),
                pf,
                &delta,
            );
            let got_last = landing(
                &mut ctx,
                step,
                "last_lands",
                st.last_lands.as_ref(),
                pl,
                &delta,
            );
            let mut margin = None;
            if let (Some((j1, e1, a1b, _)), Some((j2, e2, _, b2))) = (&got_first, &got_last) {
                // Both ends in one step: the shifted run is either in order
                // inside it, or goes once round the circle (image: every rest).
                let mut wraps = false;
                if j1 == j2 && pfi != pli {
                    let pos = |e: &QPoint| super::landing::position(e, a1b, k);
                    let ordered = crate::geom::cmp_angle(&pos(&e1.hi), &pos(&e2.lo))
                        != std::cmp::Ordering::Greater;
                    let reversed = crate::geom::cmp_angle(&pos(&e2.hi), &pos(&e1.lo))
                        == std::cmp::Ordering::Less;
                    if reversed {
                        wraps = true;
                    } else if !ordered {
                        ctx.not_robust(step, "the shifted set's ends land in one step but their order is not decided".into());
                    }
                }
                let (o1, _) = cs.steps[*j1];
                let (_, o2) = if wraps {
                    (0, (o1 + nr - 1) % nr)
                } else {
                    cs.steps[*j2]
                };
                if o1 != st.state_first.index || o2 != st.state_last.index {
                    ctx.invalid(step, format!(
                        "the set lands in steps {j1}..{j2}, whose outcomes are rests {o1}..{o2}, but the certificate claims {}..{}",
                        st.state_first.index, st.state_last.index
                    ));
                }
                let room = Rational::min(&left_room(a1b, e1, k), &right_room(b2, e2, k));
                match &st.margin {
                    Some(m) => match Rational::parse(&m.exact) {
                        Ok(claimed) if claimed <= room => {}
                        _ => ctx.invalid(
                            step,
                            format!(
                                "margin {} exceeds the certified room {} rad",
                                m.exact,
                                room.to_f64()
                            ),
                        ),
                    },
                    None => ctx.invalid(step, "margin is missing".into()),
                }
                margin = Some(room);
            }
            margins.push(margin);
        } else {
            margins.push(None);
        }
        prev = match (first, last) {
            (Some(f), Some(l)) => Some((f, l, st.state_first.index, st.state_last.index)),
            _ => None,
        };
    }
    // Outcome.
    let mut final_orientations = Vec::new();
    let mut final_rest = None;
    if let Some(last_step) = cert.steps.last() {
        if last_step.state_first.index != last_step.state_last.index {
            ctx.invalid(
                cert.steps.len(),
                format!(
                    "the plan ends with rests {}..{} possible: it does not orient the part",
                    last_step.state_first.index, last_step.state_last.index
                ),
            );
        }
        if cert.outcome.rest != last_step.state_first {
            ctx.invalid(
                cert.steps.len(),
                "outcome.rest differs from the last step's state".into(),
            );
        }
        if let (Some(rest), Some(beta)) = (
            ctx.rest(cert.steps.len(), "outcome.rest", &cert.outcome.rest),
            angles.last(),
        ) {
            final_orientations = orientations(beta, rest, k);
            if cert.outcome.final_orientations.len() != final_orientations.len() {
                ctx.invalid(
                    0,
                    format!(
                        "{} final orientations claimed, symmetry order {k} gives {}",
                        cert.outcome.final_orientations.len(),
                        final_orientations.len()
                    ),
                );
            }
            for (q, (enc, (lo, hi))) in cert
                .outcome
                .final_orientations
                .iter()
                .zip(final_orientations.iter())
                .enumerate()
            {
                let ok = match (Rational::parse(&enc.lo), Rational::parse(&enc.hi)) {
                    (Ok(clo), Ok(chi)) => {
                        &clo <= lo
                            && hi <= &chi
                            && &chi - &clo <= Rational::pow2(MAX_ENCLOSURE_WIDTH_LOG2)
                    }
                    _ => false,
                };
                if !ok {
                    ctx.invalid(0, format!(
                        "outcome.final_orientations[{q}] = [{}, {}] does not contain the certified [{}, {}] or is wider than 2^{MAX_ENCLOSURE_WIDTH_LOG2} rad",
                        enc.lo, enc.hi, lo, hi
                    ));
                }
            }
            final_rest = Some(rest.clone());
        }
    }
    Ok(CheckReport {
        violations: ctx.violations,
        margins,
        final_orientations,
        final_rest,
        symmetry: k,
    })
}

/// Check one landing hint; returns the step, the enclosure and the step's ends.
fn landing<'c, 't>(
    ctx: &mut Ctx<'c, 't>,
    step: usize,
    field: &str,
    hint: Option<&'t Landing>,
    from: &QPoint,
    delta: &Rational,
) -> Option<(usize, Enclosed, &'c QPoint, &'c QPoint)> {
    let Some(h) = hint else {
        ctx.invalid(step, format!("{field} is missing"));
        return None;
    };
    let cs = ctx.cs;
    let n = cs.breaks.len();
    if h.step_index >= n {
        ctx.invalid(
            step,
            format!(
                "{field}.step_index = {} but there are {n} steps",
                h.step_index
            ),
        );
        return None;
    }
    let a = &cs.breaks[h.step_index];
    let b = &cs.breaks[(h.step_index + 1) % n];
    let to_index = (h.step_index + 1) % n;
    if !ctx.names(true, h.step_index, &h.from_break, a)
        || !ctx.names(true, to_index, &h.to_break, b)
    {
        ctx.invalid(
            step,
            format!(
                "{field}: breaks ({}, {}) are not the ends of step {} ({}, {})",
                h.from_break,
                h.to_break,
                h.step_index,
                dir_text(a),
                dir_text(b)
            ),
        );
        return None;
    }
    if h.bits == 0 || h.bits > MAX_BITS {
        ctx.invalid(step, format!("{field}.bits = {} (1..={MAX_BITS})", h.bits));
        return None;
    }
    let e = rotate_enclosed(from, delta, h.bits)?;
    match lands(a, b, &e, cs.symmetry) {
        Verdict::Inside => Some((h.step_index, e, a, b)),
        Verdict::Straddles => {
            if delta.is_zero()
                && cs
                    .at_breaks
                    .iter()
                    .enumerate()
                    .any(|(j, _)| same_direction(&cs.breaks[j], from))
            {
                ctx.invalid(
                    step,
                    format!("{field}: the set sits exactly on a break of the transfer function"),
                );
            } else {
                ctx.not_robust(step, format!("{field}: at {} bits the rotated direction is not separated from the ends of step {}", h.bits, h.step_index));
            }
            None
        }
        Verdict::Outside => {
            ctx.invalid(
                step,
                format!(
                    "{field}: the rotated direction is not in step {}",
                    h.step_index
                ),
            );
            None
        }
    }
}

/// Enclosures of `β − angle(rest) − q·2π/k` reduced to `[0, 2π)`.
///
/// The angle of the rest and `π` are the 64-bit fixed-point enclosures of
/// `enclosure::angle_fixed` (a function of the rest's direction only, so
/// certify and check, holding different vectors for it, compute the same
/// enclosures).
pub fn orientations(beta: &Rational, rest: &QPoint, k: u32) -> Vec<(Rational, Rational)> {
    let th = angle_fixed(&rest.x, &rest.y).unwrap_or_else(|| RInterval::point(Rational::ZERO));
    let p = pi_fixed_interval();
    let two = Rational::from_int(2);
    let mut out = Vec::new();
    for q in 0..k {
        // 2π·q/k
        let qk = Rational::from_frac(2 * q as i64, k as i64).unwrap_or(Rational::ZERO);
        let mut lo = beta - &th.hi - &(&p.hi * &qk);
        let mut hi = beta - &th.lo - &(&p.lo * &qk);
        // reduce: subtract multiples of 2π until lo ≥ 0 side is right
        for _ in 0..64 {
            if hi < Rational::ZERO {
                lo = lo + &p.lo * &two;
                hi = hi + &p.hi * &two;
            } else if lo >= &p.lo * &two {
                lo = lo - &p.hi * &two;
                hi = hi - &p.lo * &two;
            } else {
                break;
            }
        }
        out.push((lo, hi));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Dir;
    use proptest::prelude::*;

    /// `Dir::to_exact_string` (the text the certificate format defines).
    fn dir_text_via_dir(p: &QPoint) -> String {
        Dir::new(p.x.clone(), p.y.clone())
            .map(|d| d.to_exact_string())
            .unwrap_or_else(|| "0,0".into())
    }

    proptest! {
        #[test]
        fn dir_text_is_the_text_of_the_normalized_dir(
            x in proptest::num::i64::ANY, y in proptest::num::i64::ANY,
            dx in 1i64..1000, dy in 1i64..1000, shift in 0i32..140, integer in proptest::bool::ANY,
        ) {
            let s = Rational::pow2(shift);
            let (px, py) = if integer {
                (&Rational::from_int(x) * &s, Rational::from_int(y))
            } else {
                (Rational::from_frac(x, dx).unwrap(), &Rational::from_frac(y, dy).unwrap() * &s)
            };
            let p = QPoint::new(px, py);
            prop_assert_eq!(dir_text(&p), dir_text_via_dir(&p));
        }
    }

    proptest! {
        /// The parse-free shortcut of `Ctx::names` accepts exactly the
        /// text of the coordinates, which parses back to those coordinates.
        #[test]
        fn a_text_naming_the_coordinates_parses_to_them(
            x in proptest::num::i64::ANY, y in proptest::num::i64::ANY,
            dx in 1i64..1000, dy in 1i64..1000, shift in -130i32..130,
        ) {
            prop_assume!(x != 0 || y != 0);
            let p = QPoint::new(
                &Rational::from_frac(x, dx).unwrap() * &Rational::pow2(shift),
                Rational::from_frac(y, dy).unwrap(),
            );
            let text = format!("{},{}", p.x.to_exact_string(), p.y.to_exact_string());
            prop_assert!(names_coordinates(&text, &p));
            prop_assert_eq!(parse_dir(&text), Some(p.clone()));
            let other = format!("{},{}", (&p.x + &Rational::pow2(-200)).to_exact_string(), p.y.to_exact_string());
            prop_assert!(!names_coordinates(&other, &p));
            let spaced = format!(" {}", text);
            prop_assert!(!names_coordinates(&spaced, &p));
        }
    }

    #[test]
    fn dir_text_on_axes_diagonals_and_zero() {
        for (x, y) in [
            (0, 0),
            (3, 0),
            (0, -2),
            (-4, 4),
            (5, -5),
            (-7, 0),
            (1, 2),
            (-9, -3),
        ] {
            let p = QPoint::from_ints(x, y);
            assert_eq!(dir_text(&p), dir_text_via_dir(&p), "({x}, {y})");
        }
    }
}
