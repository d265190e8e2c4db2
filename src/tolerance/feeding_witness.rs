//! The exact failing member just outside the certified radius (ε_hi).
//!
//! Untrusted search, exact result: an f64 coordinate descent over the
//! vertex offsets of a *real* member (its own centre-of-mass frame is
//! recomputed at every evaluation) looks for a member on which one of the
//! plan's conditions (`feeding_radius`) is violated; the candidate is then
//! rounded to dyadic rationals, moved exactly into its own centre-of-mass
//! frame, its radius `ε_hi` is an exact rational upper bound of
//! `max_i |v'_i − v_i|` (membership re-verified by the exact test), and the
//! plan's failure is decided by the exact judge and by the perfect-part
//! checker (`certify::certify`, which re-runs `check::check_certificate`).

use crate::certify::{CertifyError, certify};
use crate::exact::{Rational, Sign};
use crate::geom::{Part, QPoint, Region, same_direction};
use crate::io::part_to_json;
use crate::mech::Action;

use super::feeding_class::{FeedingClass, own_frame};
use super::feeding_error::FeedingError;
use super::feeding_push::{LeftPlan, PushStructure, Verdict, edge_normal, judge};
use super::feeding_radius::{CondKind, Condition, conditions};
use crate::split_mix::SplitMix64;

/// A member of Δ(P, ε_hi) on which the nominal plan fails.
#[derive(Clone, Debug, PartialEq)]
pub struct FailingMember {
    /// Vertices in the member's own centre-of-mass frame (exact).
    pub vertices: Vec<QPoint>,
    /// The same member as drawn (dyadic coordinates, before moving it into
    /// its own frame; the push function does not depend on the frame).
    pub drawn: Vec<QPoint>,
    /// An exact radius with the member in Δ(P, ε_hi) (identity rotation).
    pub eps_hi: Rational,
    /// The condition the search violated.
    pub condition: String,
    /// Final rests the exact judge finds.
    pub final_rests: Vec<usize>,
}

type F2 = (f64, f64);

fn own_frame_f64(p: &[F2]) -> Vec<F2> {
    let n = p.len();
    let (mut a2, mut mx, mut my) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        let c = a.0 * b.1 - a.1 * b.0;
        a2 += c;
        mx += (a.0 + b.0) * c;
        my += (a.1 + b.1) * c;
    }
    let (cx, cy) = (mx / (3.0 * a2), my / (3.0 * a2));
    p.iter().map(|&(x, y)| (x - cx, y - cy)).collect()
}

/// The violation margin of a condition on a polygon in its own frame (f64):
/// negative = violated.
fn margin(c: &Condition, u: &[F2], rho: f64) -> f64 {
    let n = u.len();
    let k = c.at;
    let sub = |a: F2, b: F2| (a.0 - b.0, a.1 - b.1);
    let cross = |a: F2, b: F2| a.0 * b.1 - a.1 * b.0;
    let dot = |a: F2, b: F2| a.0 * b.0 + a.1 * b.1;
    let need = match c.need {
        Sign::Positive => 1.0,
        Sign::Negative => -1.0,
        Sign::Zero => 0.0,
    };
    match c.kind {
        CondKind::Convex => need * cross(sub(u[k], u[(k + n - 1) % n]), sub(u[(k + 1) % n], u[k])),
        CondKind::EdgeA | CondKind::EdgeB => {
            let d = sub(u[(k + 1) % n], u[k]);
            let p = if c.kind == CondKind::EdgeA {
                u[k]
            } else {
                u[(k + 1) % n]
            };
            need * dot(p, d)
        }
        CondKind::HalfOpen | CondKind::HalfRho => {
            let d = sub(u[(k + 1) % n], u[k]);
            let nk = (d.1, -d.0);
            let a = cross(u[c.j], nk).atan2(dot(u[c.j], nk));
            if c.kind == CondKind::HalfOpen {
                a
            } else {
                need * (a - rho)
            }
        }
    }
}

fn polygon(w: &[F2], o: &[F2], eps: f64) -> Vec<F2> {
    w.iter()
        .zip(o)
        .map(|(a, b)| (a.0 + eps * b.0, a.1 + eps * b.1))
        .collect()
}

fn clamp(p: F2) -> F2 {
    let r = (p.0 * p.0 + p.1 * p.1).sqrt();
    if r > 1.0 { (p.0 / r, p.1 / r) } else { p }
}

/// Minimise a condition's margin over members of radius `eps` (f64).
fn minimise(c: &Condition, w: &[F2], eps: f64, rho: f64, rng: &mut SplitMix64) -> (f64, Vec<F2>) {
    let n = w.len();
    let f = |o: &[F2]| margin(c, &own_frame_f64(&polygon(w, o, eps)), rho);
    let mut best_o = vec![(0.0, 0.0); n];
    let mut best = f(&best_o);
    for _ in 0..300 {
        let mut o = vec![(0.0, 0.0); n];
        for &v in &c.vars {
            o[v] = rng.in_unit_disk();
            let r = (o[v].0 * o[v].0 + o[v].1 * o[v].1).sqrt().max(1e-12);
            o[v] = (o[v].0 / r, o[v].1 / r);
        }
        let m = f(&o);
        if m < best {
            best = m;
            best_o = o;
        }
    }
    let mut step = 0.5;
    while step > 1e-4 {
        let mut improved = false;
        for i in 0..n {
            for (dx, dy) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
                let mut o = best_o.clone();
                o[i] = clamp((o[i].0 + dx, o[i].1 + dy));
                let m = f(&o);
                if m < best {
                    best = m;
                    best_o = o;
                    improved = true;
                }
            }
        }
        if !improved {
            step /= 2.0;
        }
    }
    (best, best_o)
}

/// Exact rational upper bound (a multiple of 2^-40) of `sqrt(x)`.
fn sqrt_up(x: &Rational) -> Rational {
    let mut r = Rational::from_dyadic(
        (x.to_f64().sqrt() * (1u64 << 40) as f64).ceil() as i64 + 1,
        -40,
    );
    while r.square() < *x {
        r = &r + &Rational::from_dyadic(1, -40);
    }
    r
}

/// The exact member of `class` for offsets `o` at radius `eps`, in its own
/// frame, with its exact radius.
#[allow(clippy::type_complexity)]
fn exact_member(
    class: &FeedingClass,
    w: &[F2],
    o: &[F2],
    eps: f64,
) -> Option<(Vec<QPoint>, Vec<QPoint>, Rational)> {
    let q: Vec<QPoint> = polygon(w, o, eps)
        .iter()
        .map(|&(x, y)| {
            let g = |v: f64| Rational::from_dyadic((v * (1u64 << 36) as f64).round() as i64, -36);
            QPoint::new(g(x), g(y))
        })
        .collect();
    let u = own_frame(&q)?;
    let r2 = u
        .iter()
        .zip(&class.nominal)
        .map(|(a, b)| (a - b).norm2())
        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b));
    let e = sqrt_up(&r2);
    let m = class.membership(&e, &u).ok()?;
    m.member.then_some((q, u, e))
}

/// Search a failing member with radius above `eps_lo` (as small as the
/// search finds): radii `eps_lo · t` for growing `t`, then bisection.
pub fn failing_member(
    class: &FeedingClass,
    plan: &LeftPlan,
    eps_lo: &Rational,
) -> Result<FailingMember, FeedingError> {
    let s = PushStructure::of(&class.nominal)?;
    let mut conds = conditions(&s, plan);
    conds.sort_by_key(|c| c.kind != CondKind::HalfRho);
    let w: Vec<F2> = class
        .nominal
        .iter()
        .map(|p| (p.x.to_f64(), p.y.to_f64()))
        .collect();
    let rho = plan.rho.to_f64();
    let e0 = eps_lo.to_f64();
    let mut rng = SplitMix64(0x7E57_F00D);
    let attempt = |t: f64, rng: &mut SplitMix64| -> Option<FailingMember> {
        for c in &conds {
            let (m, o) = minimise(c, &w, e0 * t, rho, rng);
            if m >= 0.0 {
                continue;
            }
            let Some((q, u, e)) = exact_member(class, &w, &o, e0 * t) else {
                continue;
            };
            if let Verdict::Fails { rests } = judge(&u, plan) {
                return Some(FailingMember {
                    vertices: u,
                    drawn: q,
                    eps_hi: e,
                    condition: c.id(),
                    final_rests: rests,
                });
            }
        }
        None
    };
    let ts = [
        1.02, 1.05, 1.1, 1.2, 1.4, 1.7, 2.0, 3.0, 5.0, 8.0, 16.0, 32.0,
    ];
    let mut prev = 1.0;
    for &t in &ts {
        if let Some(mut found) = attempt(t, &mut rng) {
            let (mut lo, mut hi) = (prev, t);
            for _ in 0..5 {
                let mid = (lo + hi) / 2.0;
                match attempt(mid, &mut rng) {
                    Some(f) => {
                        hi = mid;
                        if f.eps_hi < found.eps_hi {
                            found = f;
                        }
                    }
                    None => lo = mid,
                }
            }
            return Ok(found);
        }
        prev = t;
    }
    Err(FeedingError::NotCertified {
        reason: format!("no failing member found up to 32·ε_lo = {:.6e}", 32.0 * e0),
    })
}

/// Run the perfect-part checker on the plan for a member (vertices in any
/// frame, e.g. [`FailingMember::drawn`]): `Ok(true)` when
/// the plan provably does **not** orient the member onto the anchor edge
/// (`certify` reports it not oriented, or its checked outcome is another
/// rest), `Ok(false)` when it is certified to work.
pub fn perfect_part_check_fails(vertices: &[QPoint], plan: &LeftPlan) -> Result<bool, String> {
    let part = Part::new(
        Region::simple(vertices.to_vec()),
        None,
        Some("member".into()),
        None,
    )
    .map_err(|e| e.to_string())?;
    match certify(
        &part,
        part_to_json(&part),
        Action::Push,
        &plan.angles(),
        None,
    ) {
        Ok(c) => {
            let normal = edge_normal(vertices, plan.anchor);
            Ok(!c
                .report
                .final_rest
                .as_ref()
                .is_some_and(|r| same_direction(r, &normal)))
        }
        Err(CertifyError::NotOriented { .. }) => Ok(true),
        Err(e) => Err(e.to_string()),
    }
}
