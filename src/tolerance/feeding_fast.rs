//! Interval-filtered sampling and judging for the Monte Carlo runs.
//!
//! A drawn polygon has dyadic vertex coordinates that are exact f64 values.
//! Its centroid, the membership witness and the plan's execution are
//! enclosed with outward-rounded intervals (`exact::Interval`); whenever an
//! enclosure does not decide, the caller falls back to the exact path
//! (`feeding_class::FeedingClass::membership`, `feeding_push::judge`).
//!
//! **Membership certificate.** A draw is accepted as a member of Δ(P, ε)
//! when (1) every turn is strictly left and the edge directions wrap past
//! angle 0 exactly once (so the polygon is strictly convex with winding number 1), and
//! (2) some rational rotation `R = ((1−t²)/(1+t²), 2t/(1+t²))`, `t` a
//! dyadic near `tan(ω*/2)` for the f64 midpoint `ω*` of the intersection of
//! the arcs `Ω'_i`, puts every `u_i = v'_i − c'` into the closed disk about
//! `v_i`, all with intervals. This is a sufficient test: accepted draws are
//! verified members; a member whose witness is not found this way is
//! rejected like a non-member (a slight bias towards the interior, stated in
//! Table 1's detail).

use crate::exact::enclosure::sin_cos_interval;
use crate::exact::{Interval, Rational, Sign};

use super::feeding_push::{LeftPlan, Verdict};

type IvPoint = (Interval, Interval);

fn ip(x: f64) -> Interval {
    Interval::point(x)
}

fn sub(a: IvPoint, b: IvPoint) -> IvPoint {
    (a.0 - b.0, a.1 - b.1)
}
fn cross(a: IvPoint, b: IvPoint) -> Interval {
    a.0 * b.1 - a.1 * b.0
}
fn dot(a: IvPoint, b: IvPoint) -> Interval {
    a.0 * b.0 + a.1 * b.1
}

/// Enclosure of the centroid of a polygon with exact f64 vertices.
pub fn centroid_iv(q: &[(f64, f64)]) -> Option<IvPoint> {
    let n = q.len();
    let (mut a2, mut mx, mut my) = (ip(0.0), ip(0.0), ip(0.0));
    for i in 0..n {
        let (a, b) = (
            (ip(q[i].0), ip(q[i].1)),
            (ip(q[(i + 1) % n].0), ip(q[(i + 1) % n].1)),
        );
        let c = cross(a, b);
        a2 = a2 + c;
        mx = mx + (a.0 + b.0) * c;
        my = my + (a.1 + b.1) * c;
    }
    if a2.sign() != Some(Sign::Positive) {
        return None;
    }
    let d = ip(3.0) * a2;
    Some((mx.div(&d), my.div(&d)))
}

/// Upper (0) or lower (1) half of the circle of directions, `[0, π)` / `[π, 2π)`.
fn half(d: IvPoint) -> Option<u8> {
    Some(match (d.1.sign()?, d.0.sign()?) {
        (Sign::Positive, _) | (Sign::Zero, Sign::Positive) => 0,
        _ => 1,
    })
}

/// `Some(true)` when the polygon is certified strictly convex and
/// counter-clockwise (every turn strictly left, and the edge directions wrap
/// past angle 0 exactly once, so the winding number is 1), `Some(false)`
/// when certified not, `None` if an enclosure is open.
fn convex_iv(u: &[IvPoint]) -> Option<bool> {
    let n = u.len();
    let mut wraps = 0;
    for i in 0..n {
        let d0 = sub(u[(i + 1) % n], u[i]);
        let d1 = sub(u[(i + 2) % n], u[(i + 1) % n]);
        let c = cross(d0, d1);
        if c.sign()? != Sign::Positive {
            return Some(false);
        }
        let (h0, h1) = (half(d0)?, half(d1)?);
        // angle(d1) < angle(d0): a lower half, or the same half and a right turn (impossible here).
        if h1 < h0 {
            wraps += 1;
        }
    }
    Some(wraps == 1)
}

/// The interval-certified membership test described in the module docs.
/// `w` are the nominal vertices (enclosures), `eps` the radius. Returns the
/// member's vertices in its own frame (enclosures) when certified.
pub fn certified_member(w: &[IvPoint], eps: &Rational, q: &[(f64, f64)]) -> Option<Vec<IvPoint>> {
    let c = centroid_iv(q)?;
    let u: Vec<IvPoint> = q.iter().map(|&(x, y)| sub((ip(x), ip(y)), c)).collect();
    if convex_iv(&u)? {
        let e = eps.enclosure();
        let e2 = e.square();
        let fits = |cs: Interval, sn: Interval| {
            u.iter().zip(w).all(|(a, b)| {
                let r = (cs * a.0 - sn * a.1, sn * a.0 + cs * a.1);
                let d = sub(r, *b);
                (dot(d, d) - e2).sign() == Some(Sign::Negative)
            })
        };
        if fits(ip(1.0), ip(0.0)) {
            return Some(u);
        }
        // Arcs Ω'_i in f64 (untrusted, only to find a witness rotation).
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        let ef = eps.to_f64();
        for (a, b) in u.iter().zip(w) {
            let (ux, uy, vx, vy) = (a.0.mid(), a.1.mid(), b.0.mid(), b.1.mid());
            let (aa, bb) = (ux * vx + uy * vy, ux * vy - uy * vx);
            let k = (ux * ux + uy * uy + vx * vx + vy * vy - ef * ef) / 2.0;
            let r = aa.hypot(bb);
            let ratio = k / r;
            if ratio > 1.0 {
                return None;
            }
            let (th, h) = (bb.atan2(aa), ratio.max(-1.0).acos());
            lo = lo.max(th - h);
            hi = hi.min(th + h);
        }
        if lo > hi {
            return None;
        }
        let t = ((lo + hi) / 4.0).tan();
        let t = (t * 1_073_741_824.0).round() / 1_073_741_824.0;
        let (t, t2) = (ip(t), ip(t) * ip(t));
        let den = ip(1.0) + t2;
        let (cs, sn) = ((ip(1.0) - t2).div(&den), (ip(2.0) * t).div(&den));
        if fits(cs, sn) {
            return Some(u);
        }
    }
    None
}

/// The plan's verdict on a member given by vertex enclosures (own frame),
/// or `None` when an enclosure does not decide (use `feeding_push::judge`).
pub fn judge_iv(u: &[IvPoint], plan: &LeftPlan) -> Option<Verdict> {
    let n = u.len();
    let mut a = Vec::with_capacity(n);
    let mut b = Vec::with_capacity(n);
    for k in 0..n {
        let d = sub(u[(k + 1) % n], u[k]);
        a.push(dot(u[k], d).sign()?);
        b.push(dot(u[(k + 1) % n], d).sign()?);
    }
    if a.contains(&Sign::Zero) || b.contains(&Sign::Zero) {
        return None;
    }
    let stable: Vec<usize> = (0..n)
        .filter(|&k| a[k] == Sign::Negative && b[k] == Sign::Positive)
        .collect();
    let eq: Vec<usize> = (0..n)
        .filter(|&k| b[(k + n - 1) % n] == Sign::Positive && a[k] == Sign::Negative)
        .collect();
    if stable.len() == 1 {
        return Some(if stable[0] == plan.anchor {
            Verdict::Oriented
        } else {
            Verdict::Fails { rests: stable }
        });
    }
    // Rest of arc t (from eq[t] to eq[t+1]): the stable edge k with eq[t] ≤ k < eq[t+1] cyclically.
    let rest_of_arc: Vec<usize> = (0..eq.len())
        .map(|t| {
            let s = eq[t];
            (0..n)
                .map(|i| (s + i) % n)
                .find(|k| stable.contains(k))
                .unwrap_or(usize::MAX)
        })
        .collect();
    let (sn, cs) = sin_cos_interval(-plan.rho.to_f64())?;
    let breaks: Vec<IvPoint> = eq.iter().map(|&j| u[j]).collect();
    let m = breaks.len();
    let mut land = vec![usize::MAX; n];
    for &k in &stable {
        let d = sub(u[(k + 1) % n], u[k]);
        let nk = (d.1, -d.0);
        let psi = (cs * nk.0 - sn * nk.1, sn * nk.0 + cs * nk.1);
        let mut found = None;
        for t in 0..m {
            let (p, q) = (breaks[t], breaks[(t + 1) % m]);
            let inside = match cross(p, q).sign()? {
                Sign::Positive => {
                    cross(p, psi).sign()? == Sign::Positive
                        && cross(psi, q).sign()? == Sign::Positive
                }
                Sign::Negative => {
                    !(cross(q, psi).sign()? != Sign::Negative
                        && cross(psi, p).sign()? != Sign::Negative)
                }
                Sign::Zero => cross(p, psi).sign()? == Sign::Positive,
            };
            if inside {
                found = Some(t);
                break;
            }
        }
        land[k] = rest_of_arc[found?];
    }
    let mut state = stable.clone();
    for _ in 1..plan.actions {
        let mut next: Vec<usize> = state.iter().map(|&k| land[k]).collect();
        next.sort_unstable();
        next.dedup();
        state = next;
    }
    Some(if state == [plan.anchor] {
        Verdict::Oriented
    } else {
        Verdict::Fails { rests: state }
    })
}
