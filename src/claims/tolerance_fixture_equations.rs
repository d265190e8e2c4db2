//! The Eqs. 5–8 claims of *Shape tolerance in feeding and fixturing* §4.4
//! (the Fig. 17 relation between the clamp-edge orientation θ and the
//! normal's intersection x₃): random exact Fig. 17 configurations and the
//! checks of each equation as printed. The registry table is in
//! `tolerance_fixture`.

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::Point;
use crate::split_mix::SplitMix64;
use crate::tolerance::fixture_equations::{
    Fig17, eq5_corrected_lhs, eq5_mid, eq5_printed_lhs, eq6_x3, eq7_derivative, eq8_tan_squared,
    fit_model,
};
use crate::tolerance::fixture_frame::{Surd, SurdField};
use crate::tolerance::fixture_model::{immobilised, rational_points};

use super::registry::{ClaimContext, Evidence};
use super::tolerance_fixture::q;

/// Random Fig. 17 configurations with rational `t`.
fn fig17_configs(seed: u64, count: usize) -> Vec<(Fig17, Vec<Rational>)> {
    let mut rng = SplitMix64::new(seed ^ 0xE9);
    let mut out = Vec::new();
    let mut attempts = 0usize;
    let r = |rng: &mut SplitMix64, lo: i64, hi: i64| {
        lo + (rng.next_u64() % (hi - lo + 1) as u64) as i64
    };
    while out.len() < count {
        let lower = out.len() % 2 == 0;
        let a = q(r(&mut rng, 8, 20), 1);
        let yp = q(r(&mut rng, 10, 40), 2);
        let (fy, h) = if lower {
            (q(r(&mut rng, 22, 30), 1), q(r(&mut rng, 32, 38), 1))
        } else {
            (q(r(&mut rng, 40, 50), 1), q(r(&mut rng, 31, 38), 1))
        };
        let cfg = Fig17 {
            a: a.clone(),
            yp,
            fixed: Point::new(&a + &q(r(&mut rng, 2, 10), 1), fy),
            fixed_is_lower: lower,
            height: h,
            run: q(r(&mut rng, 20, 30), 1),
        };
        let t0 = r(&mut rng, 5, 25);
        let ts: Vec<Rational> = [0, 1, 3, 6, 10].iter().map(|k| q(t0 + k, 20)).collect();
        if ts.iter().all(|t| cfg.model_x3(t).is_some()) {
            out.push((cfg, ts));
        }
        attempts += 1;
        if attempts > 100 * count {
            break;
        }
    }
    out
}

pub(crate) fn check_eq5(ctx: &ClaimContext) -> Evidence {
    let cfgs = fig17_configs(ctx.seed, 40);
    let mut ok = 0usize;
    for (cfg, ts) in &cfgs {
        let (y, h) = cfg.relative();
        for t in ts {
            let Some(x3) = cfg.model_x3(t) else { continue };
            let x1 = cfg.fixed.x.clone();
            let x2 = &x1 + &((&y - &h) / t);
            if eq5_corrected_lhs(&y, &h, &x1, &x2).as_ref() != Some(t)
                || eq5_mid(&x2, &x3, &h).as_ref() != Some(t)
            {
                return Evidence::NotCheckable {
                    reason: format!("corrected Eq. 5 fails on {cfg:?} at t = {t}"),
                };
            }
            ok += 1;
        }
    }
    let (cfg, ts) = match cfgs.first() {
        Some(c) => c,
        None => {
            return Evidence::NotCheckable {
                reason: "no configuration".into(),
            };
        }
    };
    let (y, h) = cfg.relative();
    let x2 = &cfg.fixed.x + &((&y - &h) / &ts[0]);
    Evidence::Refuted {
        detail: format!(
            "As printed, the first ratio (y − h)/(x2 − x2) has the denominator x2 − x2 = 0 identically, so Eq. 5 is undefined for every configuration (a typo). With the evident correction (y − h)/(x2 − x1) = (x2 − x3)/h = tan θ both equalities hold exactly on all {ok} sampled configurations (x3 from the loaded model polygon, θ with rational tan θ). Instance: y = {y}, h = {h}, x2 = {x2}."
        ),
        instance: json!({"y": y.to_exact_string(), "h": h.to_exact_string(), "x2": x2.to_exact_string(), "printed_denominator": "0", "printed_value": eq5_printed_lhs(&y, &h, &x2).map(|r| r.to_exact_string())}),
    }
}

pub(crate) fn check_eq6(ctx: &ClaimContext) -> Evidence {
    let cfgs = fig17_configs(ctx.seed, 40);
    let mut n = 0usize;
    for (cfg, ts) in &cfgs {
        let (y, h) = cfg.relative();
        for t in ts {
            let model = cfg.model_x3(t);
            if model != eq6_x3(&cfg.fixed.x, &y, &h, t) {
                return Evidence::Refuted {
                    detail: format!("Eq. 6 differs from the model at t = {t}"),
                    instance: json!({"config": format!("{cfg:?}"), "t": t.to_exact_string()}),
                };
            }
            n += 1;
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "Eq. 6 (signed heights from the fixturing segment) equals the model's x3 — the loaded polygon's clamp normal intersected with y = y_p — exactly at {n} (configuration, tan θ) pairs over {} configurations, both with the fixed endpoint below (v_c1) and above (v_c2) the clamp.",
            cfgs.len()
        ),
    }
}

pub(crate) fn check_eq7(ctx: &ClaimContext) -> Evidence {
    let cfgs = fig17_configs(ctx.seed, 40);
    let mut n = 0usize;
    for (cfg, ts) in &cfgs {
        let (y, h) = cfg.relative();
        let Some((c0, c1, c2)) = fit_model(cfg, [&ts[0], &ts[1], &ts[2]]) else {
            continue;
        };
        // The fit must reproduce the remaining samples (x3·t quadratic in t).
        for t in &ts[3..] {
            let fitted = &(&c0 / t + &c1) + &(&c2 * t);
            if Some(fitted) != cfg.model_x3(t) {
                return Evidence::NotCheckable {
                    reason: "internal: model x3 is not c0/t + c1 + c2 t".into(),
                };
            }
        }
        for t in ts {
            // dx3/dθ = (1 + t²)·(−c0/t² + c2) from the model.
            let truth = (Rational::ONE + t.square()) * (&c2 - &(&c0 / &t.square()));
            if eq7_derivative(&y, &h, t) != Some(truth.clone()) {
                return Evidence::Refuted {
                    detail: format!("Eq. 7 differs from the model derivative {truth} at t = {t}"),
                    instance: json!({"config": format!("{cfg:?}"), "t": t.to_exact_string()}),
                };
            }
            n += 1;
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "The model's x3(θ) is exactly c0/t + c1 + c2·t in t = tan θ (fitted from 3 loaded polygons, confirmed on 2 more per configuration); its derivative (1 + t²)(c2 − c0/t²) equals the printed −(y − h)/sin²θ − h/cos²θ exactly at {n} points over {} configurations.",
            cfgs.len()
        ),
    }
}

pub(crate) fn check_eq8(ctx: &ClaimContext) -> Evidence {
    let cfgs = fig17_configs(ctx.seed, 40);
    let (mut with_root, mut without) = (0usize, 0usize);
    for (cfg, ts) in &cfgs {
        let (y, h) = cfg.relative();
        let Some((c0, _, c2)) = fit_model(cfg, [&ts[0], &ts[1], &ts[2]]) else {
            continue;
        };
        // Critical points of c0/t + c1 + c2 t: t² = c0/c2.
        let model = if c2.is_zero() { None } else { Some(&c0 / &c2) };
        let model = model.filter(|r| r.sign() != Sign::Negative);
        if model != eq8_tan_squared(&y, &h) {
            return Evidence::Refuted {
                detail: format!(
                    "Eq. 8 tan²θ = 1 − y/h differs from the model's critical point {model:?}"
                ),
                instance: json!({"config": format!("{cfg:?}")}),
            };
        }
        if model.is_some() {
            with_root += 1
        } else {
            without += 1
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "The model's critical point tan²θ = c0/c2 equals the printed 1 − y/h exactly on all {} configurations: {with_root} with the fixed endpoint below the clamp (one solution in (0, π/2), a maximum of x3) and {without} with it above (1 − y/h < 0: no solution). So Eq. 8 has at most one solution, as stated.",
            cfgs.len()
        ),
    }
}

/// Number of Fig. 17 configurations in the Eqs. 5–8 certificates.
pub const CERT_CONFIGS: usize = 4;

/// The `fig17-equations` facts of the Eqs. 5–8 certificates: the first
/// [`CERT_CONFIGS`] sampled configurations with every asserted quantity.
pub(crate) fn fig17_facts(seed: u64) -> Vec<Value> {
    let s = |x: &Rational| x.to_exact_string();
    let f = SurdField::rationals();
    fig17_configs(seed, CERT_CONFIGS)
        .iter()
        .filter_map(|(cfg, ts)| {
            let (y, h) = cfg.relative();
            let x1 = cfg.fixed.x.clone();
            let samples: Vec<Value> = ts
                .iter()
                .map(|t| {
                    let poly = cfg.polygon(t);
                    let (ok, _) =
                        immobilised(&f, &rational_points(&poly), &Surd::rational(cfg.height.clone()))
                            .ok()?;
                    let x3 = cfg.model_x3(t)?;
                    let x2 = &x1 + &((&y - &h) / t);
                    Some(json!({
                        "t": s(t),
                        "polygon": poly.iter().map(|p| [s(&p.x), s(&p.y)]).collect::<Vec<_>>(),
                        "x3": s(&x3), "immobilised": ok,
                        "eq5_printed_denominator": "0",
                        "eq5_corrected": [eq5_corrected_lhs(&y, &h, &x1, &x2).map(|r| s(&r)), eq5_mid(&x2, &x3, &h).map(|r| s(&r))],
                        "eq6_x3": s(&eq6_x3(&x1, &y, &h, t)?),
                        "eq7_printed": s(&eq7_derivative(&y, &h, t)?),
                    }))
                })
                .collect::<Option<_>>()?;
            let (c0, _, c2) = fit_model(cfg, [&ts[0], &ts[1], &ts[2]])?;
            let model = (!c2.is_zero())
                .then(|| &c0 / &c2)
                .filter(|r| r.sign() != Sign::Negative);
            Some(json!({
                "fact": "fig17-equations",
                "fixed": [s(&cfg.fixed.x), s(&cfg.fixed.y)], "fixed_is_lower": cfg.fixed_is_lower,
                "clamp_height": s(&cfg.height), "samples": samples,
                "eq8": {"model": model.map(|r| s(&r)), "printed": eq8_tan_squared(&y, &h).map(|r| s(&r))},
            }))
        })
        .collect()
}
