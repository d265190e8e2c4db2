//! Where each end of the orientation set lands after a jaw rotation, for
//! `certify`'s exact execution of a plan.
//!
//! Executing a plan step `βᵢ` on the set of rests `[first, last]` rotates
//! each end by `Δᵢ = βᵢ − βᵢ₋₁` (a contact direction `ψ` becomes `ψ + Δᵢ`,
//! DESIGN.md's conventions) and looks up the step of the transfer function
//! the rotated direction falls in. The rotated direction is transcendental,
//! so it is enclosed between two exact directions
//! ([`crate::check::landing::rotate_enclosed`]) and the step is accepted
//! only when the whole enclosure lies strictly inside it; otherwise the
//! precision is raised, and a landing undecided at 512 bits is NOT ROBUST.
//!
//! Three shortcuts, each giving exactly the values of the direct computation
//! (`tests.rs` compares them):
//! - the enclosure of `rest · e^{iΔ}` is the integer complex product of the
//!   rest's integer multiple with the integer coordinates of the enclosure of
//!   `Δ` itself, and those are taken once per `(Δ, bits)` ([`Rotations`]) —
//!   the products `rotate_enclosed` forms, without its per-call memo lookup;
//! - one end of the enclosure is located, and a proposed step (f64 guess,
//!   [`StepGuide`]) is tried first; the step is kept only when `lands` proves
//!   the enclosure inside it;
//! - a landing is a pure function of `(rest, step)`, kept for the other
//!   starting rests `certify` tries ([`Landings`]; never beyond one certify).

use std::cell::OnceCell;
use std::collections::HashMap;

use dashu::integer::IBig;

use crate::check::dir_text;
use crate::check::landing::{
    Enclosed, Verdict, integer_product, lands, rotate_enclosed, rotation_coords,
};
use crate::exact::Rational;
use crate::geom::QPoint;
use crate::io::certificate_file::ExactValue;
use crate::mech::{Location, StepFunction};

use super::{CertifyError, PRECISIONS, ev};

/// Find the step containing both ends of the enclosure of `from` rotated by
/// `delta` (`rotate(bits)` encloses it at `bits` bits), raising the
/// precision until decided.
///
/// Only the clockwise end `e.lo` is located: when [`lands`] finds the whole
/// enclosure strictly inside the open arc of that step, the other end lies
/// in the same step too (the breaks are distinct and sorted, so no other
/// break is inside the arc), which is what locating both ends and comparing
/// them decided before. For `Δ = 0` both ends are `from` itself.
///
/// `guide`, when given, proposes the step first ([`StepGuide`]); the
/// proposal is only kept when [`lands`] proves the enclosure strictly inside
/// that step — which then is the step the search finds — and otherwise the
/// search runs as without it.
pub(super) fn land(
    sf: &StepFunction<Rational>,
    step: usize,
    from: &QPoint,
    delta: &Rational,
    guide: Option<&StepGuide>,
    rotate: &mut dyn FnMut(u32) -> Option<Enclosed>,
) -> Result<(usize, Enclosed, u32), CertifyError> {
    let n = sf.breaks.len();
    for bits in PRECISIONS {
        let Some(e) = rotate(bits) else {
            break;
        };
        if let Some(a) = guide.and_then(|g| g.propose(&e.lo)) {
            let (from_b, to_b) = (&sf.breaks[a], &sf.breaks[(a + 1) % n]);
            if lands(from_b, to_b, &e, sf.symmetry) == Verdict::Inside {
                return Ok((a, e, bits));
            }
        }
        match sf.locate(&e.lo) {
            Location::InStep(a) => {
                let (from_b, to_b) = (&sf.breaks[a], &sf.breaks[(a + 1) % n]);
                if lands(from_b, to_b, &e, sf.symmetry) == Verdict::Inside {
                    return Ok((a, e, bits));
                }
            }
            Location::AtBreak(j) if delta.is_zero() => {
                return Err(CertifyError::OnBreak {
                    step,
                    reason: format!(
                        "the set sits exactly on break {j} ({}) of the transfer function",
                        dir_text(&sf.breaks[j])
                    ),
                });
            }
            Location::AtBreak(_) => {}
        }
    }
    Err(CertifyError::NotRobust {
        step,
        reason: format!(
            "the jaw rotation {} rad puts rest {} within 2^-{} rad of a break of the transfer function",
            delta.to_f64(),
            dir_text(from),
            PRECISIONS[PRECISIONS.len() - 1]
        ),
    })
}

/// A guess of the step a direction falls in, from f64 angles of the breaks
/// (`[0, 2π/k)`). Never a decision: [`land`] keeps a proposed step only
/// after the exact [`lands`] test puts the enclosure strictly inside it.
pub(super) struct StepGuide {
    /// Approximate angles of the breaks, in their (sorted) order.
    pub(super) breaks: Vec<f64>,
    /// The period `2π/k`.
    pub(super) period: f64,
}

impl StepGuide {
    pub(super) fn new(sf: &StepFunction<Rational>) -> Option<StepGuide> {
        let period = std::f64::consts::TAU / f64::from(sf.symmetry.max(1));
        let breaks: Vec<f64> = sf.breaks.iter().map(|b| approx_angle(b, period)).collect();
        let finite = breaks.iter().all(|a| a.is_finite()); // arch: f64-ok (a guess only; verified exactly by `lands`)
        (finite && !breaks.is_empty()).then_some(StepGuide { breaks, period })
    }

    /// The step whose arc holds the f64 angle of `p` (a guess).
    fn propose(&self, p: &QPoint) -> Option<usize> {
        let a = approx_angle(p, self.period);
        if !a.is_finite() {
            // arch: f64-ok (no guess; the exact search runs)
            return None;
        }
        let n = self.breaks.len();
        let idx = self.breaks.partition_point(|&b| b <= a); // arch: f64-ok (a guess only; verified exactly by `lands`)
        Some((idx + n - 1) % n)
    }
}

/// The f64 angle of `p` reduced to `[0, period)` (for [`StepGuide`] only),
/// from the ends of the coordinates' enclosures (read off their top bits;
/// cheaper than correctly rounded conversions, and any value will do for a
/// guess).
fn approx_angle(p: &QPoint, period: f64) -> f64 {
    p.y.enclosure()
        .lo
        .atan2(p.x.enclosure().lo)
        .rem_euclid(period)
}

/// The integer coordinates `(X, Y)` of a positive multiple of `p`, as
/// `check::landing` forms them: both numerators over a shared denominator,
/// else cross-multiplied by the denominators.
fn integer_coords(p: &QPoint) -> (IBig, IBig) {
    let (dx, dy) = (p.x.denom(), p.y.denom());
    if dx == dy {
        (p.x.numer().clone(), p.y.numer().clone())
    } else {
        (p.x.numer().clone() * dy, p.y.numer().clone() * dx)
    }
}

/// The complex product `a·b` of integer vectors as a point (the product
/// `rotate_enclosed` forms).
fn product(a: &(IBig, IBig), b: &(IBig, IBig)) -> QPoint {
    integer_product(a, b, false)
}

/// The enclosures of `e^{iΔ}` at each precision, as the integer coordinates
/// `rotate_enclosed` multiplies a rest by ([`rotation_coords`]: the
/// enclosure directions of the same memoised `dir_enclosure(Δ, bits)`).
#[derive(Default)]
struct Rotations {
    by_bits: Vec<(u32, Option<EnclosureCoords>)>,
}

/// The integer coordinates of the clockwise and counter-clockwise enclosure
/// directions of one rotation.
type EnclosureCoords = [(IBig, IBig); 2];

impl Rotations {
    fn get(&mut self, delta: &Rational, bits: u32) -> Option<&EnclosureCoords> {
        let at = match self.by_bits.iter().position(|(b, _)| *b == bits) {
            Some(at) => at,
            None => {
                self.by_bits.push((bits, rotation_coords(delta, bits)));
                self.by_bits.len() - 1
            }
        };
        self.by_bits[at].1.as_ref()
    }
}

/// [`rotate_enclosed`]`(rest, Δ, bits)` with the rest's integer coordinates
/// `rest_int` and the enclosures of `Δ` from `rotations`: the same points.
fn rotate_rest(
    rest: &QPoint,
    rest_int: &(IBig, IBig),
    delta: &Rational,
    bits: u32,
    rotations: &mut Rotations,
) -> Option<Enclosed> {
    if delta.is_zero() || (rest.x.is_zero() && rest.y.is_zero()) {
        return rotate_enclosed(rest, delta, bits);
    }
    let [lo, hi] = rotations.get(delta, bits)?;
    Some(Enclosed {
        lo: product(rest_int, lo),
        hi: product(rest_int, hi),
    })
}

/// The plan's relative rotations `Δᵢ = βᵢ − βᵢ₋₁` (exact, with their
/// certificate text) and the landings already made, shared by the
/// executions from different starting rests: a landing is a pure function
/// of the rest and the step (`land(rests[r], Δᵢ)`), and runs from different
/// starts may pass through the same rests, so each is computed once per
/// certify (never kept beyond it).
pub(super) struct Landings<'a> {
    sf: &'a StepFunction<Rational>,
    /// `deltas[i]` for `i ≥ 1` (`deltas[0]` unused: the first action).
    pub(super) deltas: Vec<Rational>,
    /// The certificate's `shift` of each `deltas[i]`.
    pub(super) shifts: Vec<ExactValue>,
    /// Integer coordinates of each rest (see [`integer_coords`]), made when
    /// the rest is first rotated (most rests never are).
    rests_int: Vec<OnceCell<(IBig, IBig)>>,
    /// Enclosures of `e^{iΔᵢ}`, per step.
    rotations: Vec<Rotations>,
    /// Successful landings by `(step index i, rest index)`.
    done: HashMap<(usize, usize), (usize, Enclosed, u32)>,
    /// The f64 step proposals.
    guide: Option<StepGuide>,
}

impl<'a> Landings<'a> {
    pub(super) fn new(sf: &'a StepFunction<Rational>, exact: &[Rational]) -> Self {
        let deltas: Vec<Rational> = (0..exact.len())
            .map(|i| {
                if i == 0 {
                    Rational::ZERO
                } else {
                    &exact[i] - &exact[i - 1]
                }
            })
            .collect();
        let shifts = deltas.iter().map(ev).collect();
        Landings {
            sf,
            rotations: deltas.iter().map(|_| Rotations::default()).collect(),
            deltas,
            shifts,
            rests_int: vec![OnceCell::new(); sf.rests.len()],
            done: HashMap::new(),
            guide: StepGuide::new(sf),
        }
    }

    /// [`land`] of rest `rest` by `deltas[i]` (1-based step `i + 1`).
    pub(super) fn land(
        &mut self,
        i: usize,
        rest: usize,
    ) -> Result<(usize, Enclosed, u32), CertifyError> {
        if let Some(l) = self.done.get(&(i, rest)) {
            return Ok(l.clone());
        }
        let (sf, delta) = (self.sf, &self.deltas[i]);
        let from = &sf.rests[rest];
        let from_int = self.rests_int[rest].get_or_init(|| integer_coords(from));
        let rotations = &mut self.rotations[i];
        let l = land(sf, i + 1, from, delta, self.guide.as_ref(), &mut |bits| {
            rotate_rest(from, from_int, delta, bits, rotations)
        })?;
        self.done.insert((i, rest), l.clone());
        Ok(l)
    }
}
