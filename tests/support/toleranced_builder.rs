//! Test-side builder of `toleranced-push-plan` certificates, for tests that
//! must not wait for the planner: finds the unstable intervals of a zone by
//! sampling and exact bisection, builds `Θ_1 = S¹ − Π_max` (one push) and,
//! for a second push whose shifted interval ends both land in unstable runs,
//! `Θ_2 = [U(Γ'), L(Γ)]`. Witnesses are the instances of Lemma 3.1: `P_I`
//! plus a short segment perpendicular to a p-stable direction. Nothing here
//! is trusted: the checker decides, the oracle simulates.
#![allow(dead_code)]

use std::f64::consts::TAU;

use pushproof::check::landing::rotate_enclosed;
use pushproof::check::toleranced_zone::{
    Zone, delta_outer_sq, locate, parse_zone, r_inner_sq, support,
};
use pushproof::exact::{Dir, Rational};
use pushproof::geom::{QPoint, convex_hull};
use serde_json::{Value, json};

/// Rotation-enclosure precision written into certificates.
pub const BITS: u32 = 128;

/// A rational direction for an f64 angle.
pub fn dir_at(a: f64) -> QPoint {
    QPoint::from_f64(a.cos(), a.sin()).unwrap()
}

/// The angle of a direction in `[0, 2π)` (f64, for searching only).
pub fn ang(p: &QPoint) -> f64 {
    let a = p.y.to_f64().atan2(p.x.to_f64());
    if a < 0.0 { a + TAU } else { a }
}

/// `"x,y"`.
pub fn dtext(p: &QPoint) -> String {
    Dir::new(p.x.clone(), p.y.clone())
        .unwrap()
        .to_exact_string()
}

fn pt_json(p: &QPoint) -> Value {
    json!([p.x.to_exact_string(), p.y.to_exact_string()])
}

/// Unstable (δ_E < r_I) at `u`, exactly.
pub fn unstable(z: &Zone, u: &QPoint) -> bool {
    delta_outer_sq(z, u) < r_inner_sq(z, u)
}

/// `Some(true)`: clockwise unstable, `Some(false)`: counter-clockwise
/// unstable, `None`: p-stable.
pub fn unstable_side(z: &Zone, u: &QPoint) -> Option<bool> {
    if !unstable(z, u) {
        return None;
    }
    let (_, at) = support(&z.outer, u);
    let w = &z.outer[at[0]];
    Some(u.cross(w) > Rational::ZERO)
}

/// Bisect the state change between angles `a < b` (f64) to ~1e-13; returns
/// the directions on the `a` side and the `b` side.
pub fn bisect(z: &Zone, mut a: f64, mut b: f64) -> (QPoint, QPoint) {
    let sa = unstable(z, &dir_at(a));
    for _ in 0..200 {
        if b - a < 1e-13 {
            break;
        }
        let m = 0.5 * (a + b);
        if unstable(z, &dir_at(m)) == sa {
            a = m;
        } else {
            b = m;
        }
    }
    (dir_at(a), dir_at(b))
}

/// An unstable run `[lo, hi]` (angles, `hi > lo`, `hi` may exceed 2π) with
/// exact brackets of both ends: `lo_b = (stable side, unstable side)`,
/// `hi_b = (unstable side, stable side)`.
#[derive(Clone, Debug)]
pub struct Run {
    pub lo: f64,
    pub hi: f64,
    pub lo_b: (QPoint, QPoint),
    pub hi_b: (QPoint, QPoint),
}

/// Every unstable run of the zone (sampled at `n` angles, then bisected).
pub fn unstable_runs(z: &Zone, n: usize) -> Vec<Run> {
    let st: Vec<bool> = (0..n)
        .map(|i| unstable(z, &dir_at(TAU * i as f64 / n as f64)))
        .collect();
    let Some(start) = (0..n).find(|&i| !st[i]) else {
        return Vec::new();
    };
    let mut runs = Vec::new();
    let mut i = start;
    let at = |k: usize| TAU * k as f64 / n as f64;
    for _ in 0..n {
        let j = i + 1;
        if !st[i % n] && st[j % n] {
            // Run begins between i and j; find its end.
            let mut k = j;
            while st[k % n] {
                k += 1;
            }
            let lo_b = bisect(z, at(i), at(j));
            let hi_b = bisect(z, at(k - 1), at(k));
            let lo = ang(&lo_b.1);
            let hi = lo + (ang(&hi_b.0) - lo).rem_euclid(TAU);
            runs.push(Run { lo, hi, lo_b, hi_b });
        }
        i = j;
    }
    runs
}

/// A witness resting exactly at the p-stable direction `phi` (strictly
/// p-stable): `hull(P_I ∪ {m ± ε φ⊥})` with `m = tφ` between the support
/// line of `P_I` and `∂P_E`. Returns `(polygon about the origin, start, rest)`
/// with a start just counter-clockwise of `phi` (`ccw_start`) or clockwise.
pub fn segment_witness(
    z: &Zone,
    phi: &QPoint,
    ccw_start: bool,
) -> Option<(Vec<QPoint>, QPoint, QPoint)> {
    let n2 = phi.norm2();
    let (m_in, _) = support(&z.inner, phi);
    let t_in = &m_in / &n2;
    let (_, nrm, c) = pushproof::check::toleranced_zone::ray_edge(&z.outer, phi);
    let t_out = &c / &nrm.dot(phi);
    if t_in >= t_out {
        return None;
    }
    let t = ((&t_in + &t_out) * Rational::from_frac(1, 2).unwrap()).floor_dyadic(80);
    if t <= t_in {
        return None;
    }
    let m = phi.scale(&t);
    let perp = phi.perp();
    let mut eps = (&t * &Rational::from_frac(1, 64).unwrap()).floor_dyadic(40);
    for _ in 0..200 {
        let qp = &m + &perp.scale(&eps);
        let qm = &m - &perp.scale(&eps);
        if locate(&z.outer, &qp).0 != std::cmp::Ordering::Less
            && locate(&z.outer, &qm).0 != std::cmp::Ordering::Less
        {
            let mut pts = z.inner.clone();
            pts.push(qp);
            pts.push(qm);
            let h = convex_hull(&pts);
            let half = &eps * &Rational::from_frac(1, 2).unwrap();
            let s = if ccw_start {
                &m + &perp.scale(&half)
            } else {
                &m - &perp.scale(&half)
            };
            return Some((h, s, phi.clone()));
        }
        eps = &eps * &Rational::from_frac(1, 2).unwrap();
    }
    None
}

fn poly_json(z: &Zone, p: &[QPoint]) -> Value {
    Value::Array(p.iter().map(|q| pt_json(&(q + &z.origin))).collect())
}

fn bracket(cw: &QPoint, ccw: &QPoint) -> Value {
    json!({"cw": dtext(cw), "ccw": dtext(ccw), "approx": ang(cw)})
}

fn exact(r: &Rational) -> Value {
    json!({"exact": r.to_exact_string(), "approx": r.to_f64()})
}

/// The witness JSON, with the rest the oracle finds (so the certificate is
/// not built from the checker's own simulation).
fn witness_json(z: &Zone, end: &str, w: &(Vec<QPoint>, QPoint, QPoint)) -> Value {
    json!({"end": end, "polygon": poly_json(z, &w.0), "start": dtext(&w.1), "rest": dtext(&w.2)})
}

/// The final world interval `[β − ang(U.ccw), β − ang(L.cw)]`, rounded out by `pad`.
fn final_json(beta: f64, lcw: &QPoint, uccw: &QPoint) -> Value {
    let al = ang(lcw);
    let len = (ang(uccw) - al).rem_euclid(TAU);
    let lo = Rational::from_f64(beta - al - len - 1e-9).unwrap();
    let hi = Rational::from_f64(beta - al + 1e-9).unwrap();
    json!({"lo": lo.to_exact_string(), "hi": hi.to_exact_string(), "approx": [lo.to_f64(), hi.to_f64()]})
}

/// Θ_1 = S¹ − Π_max for a part: `(Θ_1 as (lcw, lccw, ucw, uccw), witnesses)`.
pub fn theta1(z: &Zone) -> Option<([QPoint; 4], Value, Value)> {
    let runs = unstable_runs(z, 2048);
    let pmax = runs
        .iter()
        .max_by(|a, b| (a.hi - a.lo).total_cmp(&(b.hi - b.lo)))?;
    // Upper end of Θ_1 = L(Π_max): stable side is lo_b.0 (cw); lower end = U(Π_max).
    let ucw = pmax.lo_b.0.clone();
    let uccw = pmax.lo_b.1.clone();
    let lcw = pmax.hi_b.0.clone();
    let lccw = pmax.hi_b.1.clone();
    let wu = segment_witness(z, &ucw, false)?;
    let wl = segment_witness(z, &lccw, true)?;
    Some((
        [lcw, lccw, ucw, uccw],
        witness_json(z, "upper", &wu),
        witness_json(z, "lower", &wl),
    ))
}

/// The part JSON for a zone given by integer-ish f64 rings.
pub fn part_json(inner: &[(f64, f64)], outer: &[(f64, f64)]) -> Value {
    let ring = |r: &[(f64, f64)]| -> Value {
        Value::Array(
            r.iter()
                .map(|&(x, y)| {
                    json!([
                        Rational::from_f64(x).unwrap().to_exact_string(),
                        Rational::from_f64(y).unwrap().to_exact_string()
                    ])
                })
                .collect(),
        )
    };
    json!({"inner": ring(inner), "outer": ring(outer), "origin": ["0", "0"]})
}

/// A one-push certificate (`β_1 = beta`).
pub fn one_push(part: &Value, beta: f64) -> Option<Value> {
    let z = parse_zone(part).ok()?;
    let ([lcw, lccw, ucw, uccw], wu, wl) = theta1(&z)?;
    Some(json!({
        "format": "pushproof-certificate", "version": 1, "kind": "toleranced-push-plan",
        "part": part, "action": "push",
        "angles": [exact(&Rational::from_f64(beta).unwrap())],
        "margin": "1/1000000",
        "intervals": [
            {"index": 0, "full": true},
            {"index": 1, "lower": bracket(&lcw, &lccw), "upper": bracket(&ucw, &uccw)}
        ],
        "steps": [{"step": 1, "proof": "complement", "witnesses": [wl, wu]}],
        "final_interval": final_json(beta, &lcw, &uccw),
    }))
}

/// A two-push certificate whose second push sends both ends of the shifted
/// `Θ_1` into unstable runs (lower end counter-clockwise unstable, upper end
/// clockwise unstable): pivots `"end"` with runs. Searches the shift.
pub fn two_pushes(part: &Value) -> Option<Value> {
    let z = parse_zone(part).ok()?;
    let ([lcw, lccw, ucw, uccw], wu1, wl1) = theta1(&z)?;
    let runs = unstable_runs(&z, 2048);
    let in_run = |a: f64| {
        runs.iter().find(|r| {
            let x = (a - r.lo).rem_euclid(TAU);
            x > 1e-5 && x < (r.hi - r.lo) - 1e-5
        })
    };
    for k in 1..2000 {
        let delta = k as f64 * 0.00313;
        let dq = Rational::from_f64(delta).unwrap();
        let lo_e = rotate_enclosed(&lcw, &dq, BITS)?;
        let up_e = rotate_enclosed(&uccw, &dq, BITS)?;
        let (al, au) = (ang(&lo_e.lo), ang(&up_e.hi));
        let ok_l =
            (-1..=1).all(|s| unstable_side(&z, &dir_at(al + s as f64 * 1e-5)) == Some(false));
        let ok_u = (-1..=1).all(|s| unstable_side(&z, &dir_at(au + s as f64 * 1e-5)) == Some(true));
        if !(ok_l && ok_u) {
            continue;
        }
        let (Some(rl), Some(ru)) = (in_run(al), in_run(au)) else {
            continue;
        };
        // New lower end: U(Γ') of rl; new upper end: L(Γ) of ru.
        let (n_lcw, n_lccw) = rl.hi_b.clone();
        let (n_ucw, n_uccw) = ru.lo_b.clone();
        // The new interval must run from U(Γ') counter-clockwise to L(Γ) inside A.
        let len_new = (ang(&n_uccw) - ang(&n_lcw)).rem_euclid(TAU);
        let len_a = (au - al).rem_euclid(TAU);
        if len_new >= len_a || (ang(&n_lcw) - al).rem_euclid(TAU) > len_a {
            continue;
        }
        let wl = segment_witness(&z, &n_lccw, true)?;
        let wu = segment_witness(&z, &n_ucw, false)?;
        // Starts inside A, in the unstable runs next to the ends.
        let sl = dir_at(al + 2e-6);
        let su = dir_at(au - 2e-6);
        let rest_l = crate_rest(&wl.0, &sl)?;
        let rest_u = crate_rest(&wu.0, &su)?;
        let wl = (wl.0, sl, rest_l);
        let wu = (wu.0, su, rest_u);
        let beta2 = delta;
        return Some(json!({
            "format": "pushproof-certificate", "version": 1, "kind": "toleranced-push-plan",
            "part": part, "action": "push",
            "angles": [exact(&Rational::ZERO), exact(&dq)],
            "margin": "1/1000000",
            "intervals": [
                {"index": 0, "full": true},
                {"index": 1, "lower": bracket(&lcw, &lccw), "upper": bracket(&ucw, &uccw)},
                {"index": 2, "lower": bracket(&n_lcw, &n_lccw), "upper": bracket(&n_ucw, &n_uccw)}
            ],
            "steps": [
                {"step": 1, "proof": "complement", "witnesses": [wl1, wu1]},
                {"step": 2, "shift": exact(&dq), "bits": BITS, "proof": "pivots",
                 "upper": {"pivot": "end", "cw_run": true},
                 "lower": {"pivot": "end", "ccw_run": true},
                 "witnesses": [witness_json(&z, "lower", &wl), witness_json(&z, "upper", &wu)]}
            ],
            "final_interval": final_json(beta2, &n_lcw, &n_uccw),
        }));
    }
    None
}

/// Where the oracle says polygon `p` settles from start `s`.
fn crate_rest(p: &[QPoint], s: &QPoint) -> Option<QPoint> {
    let rs = super::toleranced_oracle::rests(p);
    super::toleranced_oracle::push(p, &rs, ang(s)).map(|r| r.normal.clone())
}
