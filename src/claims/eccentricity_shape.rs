//! Checks of the eccentricity paper's §2 (Definition 1, Fig. 5, the push
//! function) and of the thin n-gon of Fig. 6.

use serde_json::json;

use crate::exact::enclosure;
use crate::exact::{Rational, Sign};
use crate::geom::{Part, QPoint, QRegion, same_direction};
use crate::mech::{Action, RestKind, arc_contains};

use super::ClaimsError;
use super::circle::mid_f64;
use super::eccentricity::{exact_sf, not_checkable};
use super::exact_support::{
    LocalShape, classify, critical_set, edge_widths_brute, edge_widths_calipers, min_width_box,
    radius_sq, same_directions,
};
use super::generate::{PartFamily, ThinCom, generate_parts, part_json, thin_ngon, thin_ngon_part};
use super::registry::{ClaimContext, Evidence};

fn pts(v: &[(i64, i64)]) -> Vec<QPoint> {
    v.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
}

fn q(p: i64, d: i64) -> Rational {
    Rational::from_frac(p, d).unwrap_or(Rational::ZERO)
}

fn sqrt_f64(x: &Rational) -> f64 {
    x.to_f64().sqrt()
}

// ---------------------------------------------------------------- Definition 1

pub(crate) fn check_def1(ctx: &ClaimContext) -> Evidence {
    let parts = generate_parts(ctx.seed, ctx.parts);
    let mut ambiguous = 0usize;
    let mut ties = 0usize;
    let mut worst_min = f64::INFINITY;
    for g in &parts {
        let h = &g.part.hull;
        if edge_widths_calipers(h) != edge_widths_brute(h) {
            return Evidence::Refuted {
                detail: "internal: rotating-calipers widths differ from brute force (a defect in the checker, not the paper)".into(),
                instance: part_json(&g.part),
            };
        }
        let Some(b) = min_width_box(h) else { continue };
        if b.length_sq < b.width_sq {
            return Evidence::Refuted {
                detail: format!("box length² {} < width² {}: ε < 0", b.length_sq, b.width_sq),
                instance: part_json(&g.part),
            };
        }
        worst_min = worst_min.min(sqrt_f64(&b.aspect_sq()) - 1.0);
        ties += usize::from(b.ties > 1);
        ambiguous += usize::from(b.ambiguous);
    }
    // Examples with known exact aspect ratios.
    let rot =
        |x: i64, y: i64| QPoint::new(&q(3 * x, 5) - &q(4 * y, 5), &q(4 * x, 5) + &q(3 * y, 5));
    let examples: Vec<(&str, Vec<QPoint>, Rational)> = vec![
        (
            "4×1 rectangle rotated by (3/5, 4/5)",
            vec![rot(0, 0), rot(4, 0), rot(4, 1), rot(0, 1)],
            Rational::from_int(16),
        ),
        (
            "unit square (ε = 0)",
            pts(&[(0, 0), (1, 0), (1, 1), (0, 1)]),
            Rational::ONE,
        ),
        (
            "triangle (0,0),(10,0),(3,4): width 4, length 10",
            pts(&[(0, 0), (10, 0), (3, 4)]),
            q(25, 4),
        ),
    ];
    let mut lines = Vec::new();
    for (name, poly, want) in &examples {
        let part = match Part::new(QRegion::simple(poly.clone()), None, None, None) {
            Ok(p) => p,
            Err(e) => return not_checkable(e),
        };
        let Some(b) = min_width_box(&part.hull) else {
            return not_checkable("example without a box");
        };
        if &b.aspect_sq() != want {
            return Evidence::Refuted {
                detail: format!("{name}: a² = {} but {want} expected", b.aspect_sq()),
                instance: part_json(&part),
            };
        }
        lines.push(format!(
            "{name}: a² = {} exactly, ε = {:.4}",
            b.aspect_sq(),
            sqrt_f64(&b.aspect_sq()) - 1.0
        ));
    }
    let thin = thin_ngon(16).and_then(|ng| thin_ngon_part(&ng, ThinCom::ArcCentreOverride));
    if let Ok(p) = thin
        && let Some(b) = min_width_box(&p.hull)
    {
        lines.push(format!(
            "thin 16-gon of Fig. 6: a² exact ({} bits), ε ≈ {:.3}",
            b.aspect_sq().bit_size(),
            sqrt_f64(&b.aspect_sq()) - 1.0
        ));
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "Min-width box computed exactly (width² and length² as rationals; rotating calipers equal to brute force over all hull edges on {} generated parts). ε ≥ 0 (length² ≥ width²) holds exactly on all of them (smallest ε ≈ {worst_min:.4}); {ties} have several min-width edges, {ambiguous} of those with different box lengths (definition ambiguous there). Examples: {}.",
            parts.len(),
            lines.join("; ")
        ),
    }
}

pub(crate) fn check_fig5(_ctx: &ClaimContext) -> Evidence {
    let eps = &(&q(106, 10) / &q(37, 10)) - &Rational::ONE;
    let diff = (&eps - &q(19, 10)).abs();
    if eps == q(69, 37) && diff < q(1, 20) {
        Evidence::ConfirmedExact {
            detail: format!(
                "10.6/3.7 − 1 = {} = {:.5} exactly; |{} − 1.9| = {} < 1/20, so it rounds to 1.9 at one decimal. Only the arithmetic is checkable: the figure is missing from the text copy, so the lengths 10.6 and 3.7 cannot be re-measured.",
                eps,
                eps.to_f64(),
                eps,
                diff
            ),
        }
    } else {
        Evidence::Refuted {
            detail: format!("10.6/3.7 − 1 = {eps} does not round to 1.9"),
            instance: json!({"value": eps.to_exact_string()}),
        }
    }
}

// ---------------------------------------------------------- push function (§2)

/// Outcome of the exact structure check of one push function.
enum PushCheck {
    Generic { rests: usize },
    Degenerate,
    Fail(String),
}

fn check_push_structure(part: &Part) -> Result<PushCheck, ClaimsError> {
    let sf = exact_sf(part, Action::Push)?;
    let k = sf.symmetry;
    let cs = critical_set(&part.hull, &part.com, k);
    if !cs.flats.is_empty() || !sf.degeneracies.is_empty() {
        if cs.flats.is_empty() != sf.degeneracies.is_empty() {
            return Ok(PushCheck::Fail(format!(
                "one-sided flat points: {} from the definition, {} degeneracies in the step function",
                cs.flats.len(),
                sf.degeneracies.len()
            )));
        }
        return Ok(PushCheck::Degenerate);
    }
    if !same_directions(&cs.minima, &sf.rests) {
        return Ok(PushCheck::Fail(format!(
            "rests ({}) are not the strict local minima of r ({})",
            sf.rests.len(),
            cs.minima.len()
        )));
    }
    if !same_directions(&cs.maxima, &sf.breaks) {
        return Ok(PushCheck::Fail(format!(
            "breaks ({}) are not the strict local maxima of r ({})",
            sf.breaks.len(),
            cs.maxima.len()
        )));
    }
    let (n, r) = (sf.breaks.len(), sf.rests.len());
    if n != r || sf.steps.len() != n || sf.rest_kinds.iter().any(|k| *k != RestKind::Stable) {
        return Ok(PushCheck::Fail(format!(
            "{n} breaks, {r} rests, {} steps",
            sf.steps.len()
        )));
    }
    let ws: Vec<QPoint> = part.hull.iter().map(|h| h - &part.com).collect();
    for j in 0..n {
        let o = sf.steps[j];
        if !o.is_single() {
            return Ok(PushCheck::Fail(format!(
                "step {j} has several outcomes on a generic part"
            )));
        }
        let (a, b, rest) = (&sf.breaks[j], &sf.breaks[(j + 1) % n], &sf.rests[o.first]);
        if !arc_contains(a, b, rest, k) {
            return Ok(PushCheck::Fail(format!(
                "the rest of step {j} is not strictly inside the step"
            )));
        }
        let rr = radius_sq(&ws, rest);
        if !(rr < radius_sq(&ws, a) && rr < radius_sq(&ws, b)) {
            return Ok(PushCheck::Fail(format!(
                "r at the rest of step {j} is not below r at both breaks"
            )));
        }
        if sf.steps[(j + 1) % n].first != (o.first + 1) % r {
            return Ok(PushCheck::Fail(format!(
                "outcomes do not advance by one rest from step {j} to the next"
            )));
        }
    }
    Ok(PushCheck::Generic { rests: r })
}

pub(crate) fn check_push_monotone(ctx: &ClaimContext) -> Evidence {
    let parts = generate_parts(ctx.seed, ctx.parts);
    let (mut generic, mut degenerate, mut rests, mut nonconvex) = (0usize, 0usize, 0usize, 0usize);
    for g in &parts {
        match check_push_structure(&g.part) {
            Ok(PushCheck::Generic { rests: r }) => {
                generic += 1;
                rests += r;
                nonconvex += usize::from(matches!(
                    g.family,
                    PartFamily::StarShaped | PartFamily::StarWithHole
                ));
            }
            Ok(PushCheck::Degenerate) => degenerate += 1,
            Ok(PushCheck::Fail(why)) => {
                return Evidence::Refuted {
                    detail: why,
                    instance: part_json(&g.part),
                };
            }
            Err(e) => return not_checkable(e),
        }
    }
    if generic == 0 {
        return not_checkable("no generic part generated");
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "On {generic} generated parts ({nonconvex} non-convex or with a hole; {rests} rests in all), exactly: the rests of the exact push function are the strict local minima of r and its breaks the strict local maxima, both recomputed from the definition r(u) = max⟨v − c, u⟩/|u| (support sets and one-sided derivative signs); each rest lies strictly inside its step; r² at each rest is below r² at both breaks of its step; outcomes advance by one rest per step, once around the circle (monotone of degree one). {degenerate} generated parts had a one-sided flat point (COM foot exactly at a hull vertex) and were excluded here: there the fixed point is not a local minimum (see ecc.sec2.settles-at-local-minimum). Polygons have no ramps."
        ),
    }
}

pub(crate) fn check_settles_at_minimum(_ctx: &ClaimContext) -> Evidence {
    // Triangle (0,0),(3,0),(−3,3): centroid (0,1) projects onto the bottom
    // edge exactly at the vertex (0,0).
    let part = match Part::new(
        QRegion::simple(pts(&[(0, 0), (3, 0), (-3, 3)])),
        None,
        Some("degenerate triangle".into()),
        None,
    ) {
        Ok(p) => p,
        Err(e) => return not_checkable(e),
    };
    if part.com != QPoint::from_ints(0, 1) {
        return not_checkable("centroid is not (0, 1)");
    }
    let sf = match exact_sf(&part, Action::Push) {
        Ok(s) => s,
        Err(e) => return not_checkable(e),
    };
    let u = QPoint::from_ints(0, -1);
    let ws: Vec<QPoint> = part.hull.iter().map(|h| h - &part.com).collect();
    let shape = classify(&ws, &u);
    let semi = sf
        .rests
        .iter()
        .zip(&sf.rest_kinds)
        .any(|(r, k)| *k == RestKind::SemiStable && same_direction(r, &u));
    let cw = QPoint::from_ints(-1, -1000);
    let ccw = QPoint::from_ints(1, -1000);
    let (r_u, r_cw, r_ccw) = (
        radius_sq(&ws, &u),
        radius_sq(&ws, &cw),
        radius_sq(&ws, &ccw),
    );
    // The flow from just counter-clockwise of u: its step's outcome includes u.
    let from_ccw = sf.evaluate(&QPoint::from_ints(1, -10));
    let stops_possible = from_ccw.is_some_and(|o| {
        let mut i = o.first;
        let mut hit = false;
        for _ in 0..sf.rests.len() {
            hit |= same_direction(&sf.rests[i], &u);
            if i == o.last {
                break;
            }
            i = (i + 1) % sf.rests.len();
        }
        hit
    });
    if shape == LocalShape::OneSidedFlat && semi && r_cw < r_u && r_u < r_ccw && stops_possible {
        Evidence::Refuted {
            detail: format!(
                "Degenerate but inside the stated setting (a convex part, uniform density): for the triangle (0,0),(3,0),(−3,3) with its centroid c = (0,1), the contact direction u = (0,−1) is an equilibrium (its contact normal at (0,0) passes through c) and a fixed point of p, yet r is strictly increasing through it: r²(−1,−1000) = {} < r²(u) = {} < r²(1,−1000) = {} (exact). Pushed from the counter-clockwise side the part rotates clockwise with r decreasing and, in the quasi-static model, stops at u (r′ → 0 there; the exact push function lists u among the outcomes of that step) — an orientation that is not a local minimum of r. Generic parts behave as stated (ecc.push-function.monotone-step).",
                r_cw, r_u, r_ccw
            ),
            instance: json!({"part": part_json(&part), "contact_direction": "0,-1", "r_squared": {"cw (-1,-1000)": r_cw.to_exact_string(), "u": r_u.to_exact_string(), "ccw (1,-1000)": r_ccw.to_exact_string()}}),
        }
    } else {
        not_checkable(format!(
            "the degenerate triangle did not show the expected structure (shape {shape:?}, semi-stable rest {semi}, flow may stop {stops_possible})"
        ))
    }
}

// ---------------------------------------------------------------- Figure 6

/// Exact equilibrium counts of one thin n-gon part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct ThinCounts {
    pub maxima: usize,
    pub minima: usize,
    pub flats: usize,
    pub arc_maxima_at_r: usize,
    pub arc_minima: usize,
    pub v0_maximum: bool,
    pub long_edge_minima: usize,
}

pub(crate) fn thin_counts(
    part: &Part,
    arc: &[QPoint],
    v0: &QPoint,
    radius: &Rational,
) -> Result<ThinCounts, ClaimsError> {
    let sf = exact_sf(part, Action::Push)?;
    let cs = critical_set(&part.hull, &part.com, sf.symmetry);
    if !same_directions(&cs.minima, &sf.rests) && cs.flats.is_empty() {
        return Err(ClaimsError::Construction(
            "step-function rests differ from the strict minima of r".into(),
        ));
    }
    let c = &part.com;
    let normal = |a: &QPoint, b: &QPoint| {
        let d = b - a;
        QPoint::new(d.y.clone(), -d.x)
    };
    let has = |list: &[QPoint], u: &QPoint| list.iter().any(|m| same_direction(m, u));
    let r2 = radius.square();
    let arc_maxima_at_r = arc
        .iter()
        .filter(|v| has(&cs.maxima, &(*v - c)) && (*v - c).norm2() == r2)
        .count();
    let arc_minima = arc
        .windows(2)
        .filter(|w| has(&cs.minima, &normal(&w[0], &w[1])))
        .count();
    let (first, last) = (arc.first(), arc.last());
    let long_edge_minima = match (first, last) {
        (Some(f), Some(l)) => {
            usize::from(has(&cs.minima, &normal(v0, f)))
                + usize::from(has(&cs.minima, &normal(l, v0)))
        }
        _ => 0,
    };
    Ok(ThinCounts {
        maxima: cs.maxima.len(),
        minima: cs.minima.len(),
        flats: cs.flats.len(),
        arc_maxima_at_r,
        arc_minima,
        v0_maximum: has(&cs.maxima, &(v0 - c)),
        long_edge_minima,
    })
}

/// The n of the Fig. 6 instances.
pub(crate) const FIG6_NS: [usize; 4] = [5, 8, 16, 32];

pub(crate) fn check_fig6_equilibria(_ctx: &ClaimContext) -> Evidence {
    let mut lines = Vec::new();
    for &n in &FIG6_NS {
        let ng = match thin_ngon(n) {
            Ok(x) => x,
            Err(e) => return not_checkable(e),
        };
        let mut eps = String::new();
        for com in [
            ThinCom::ArcCentreOverride,
            ThinCom::Counterweighted,
            ThinCom::TrueCentroid,
        ] {
            let part = match thin_ngon_part(&ng, com) {
                Ok(p) => p,
                Err(e) => return not_checkable(e),
            };
            if eps.is_empty()
                && let Some(b) = min_width_box(&part.hull)
            {
                eps = format!("ε ≈ {:.2}", sqrt_f64(&b.aspect_sq()) - 1.0);
            }
            let c = match thin_counts(&part, &ng.arc, &ng.v0, &ng.radius) {
                Ok(c) => c,
                Err(e) => return not_checkable(e),
            };
            let premise = com != ThinCom::TrueCentroid;
            if premise && (c.arc_maxima_at_r != n - 1 || c.arc_minima != n - 2) {
                return Evidence::Refuted {
                    detail: format!(
                        "thin {n}-gon ({}): {} arc maxima of value r and {} arc minima, text says n − 1 = {} and n − 2 = {}",
                        com.name(),
                        c.arc_maxima_at_r,
                        c.arc_minima,
                        n - 1,
                        n - 2
                    ),
                    instance: json!({"part": part_json(&part), "counts": format!("{c:?}")}),
                };
            }
            lines.push(format!(
                "n = {n} {}: {} maxima ({} at arc vertices with value r{}), {} minima ({} on arc edges, {} on the two long edges){}",
                com.name(),
                c.maxima,
                c.arc_maxima_at_r,
                if c.v0_maximum { ", 1 at v_0" } else { "" },
                c.minima,
                c.arc_minima,
                c.long_edge_minima,
                if c.flats > 0 { format!(", {} one-sided flat points", c.flats) } else { String::new() }
            ));
        }
        lines.push(format!("n = {n}: {eps}"));
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "Thin n-gons with exact integer vertices (v_1…v_{{n−1}} integer points of the circle of radius r = 5·13·17·29·37 about the origin, nearest to uniform spacing over an arc β ≈ π/3; v_0 = (12r, 0)); equilibria counted exactly from the definition of r and cross-checked with the exact push function. Three centres of mass: (a) override at the arc centre (the figure's premise); (b) a non-convex uniform part with the same hull (circular segment plus a thin spike to v_0 whose half-width is solved exactly) whose true centroid is exactly the arc centre — so the premise is realisable; (c) the convex n-gon's own centroid, which lies far from the arc centre (toward v_0). For (a) and (b) the text's n − 1 maxima (value r) and n − 2 minima on the arc hold exactly; the full radius function also has a maximum at v_0 and minima on the two long edges (n maxima and n minima in all), which the text does not count. For (c) the count does not grow with n: the construction needs the centre of mass at the arc centre. Counts: {}.",
            lines.join("; ")
        ),
    }
}

pub(crate) fn check_fig6_min_value(ctx: &ClaimContext) -> Evidence {
    let bits = ctx.bits.max(64);
    let mut lines = Vec::new();
    for &n in &FIG6_NS {
        let ng = match thin_ngon(n) {
            Ok(x) => x,
            Err(e) => return not_checkable(e),
        };
        let part = match thin_ngon_part(&ng, ThinCom::ArcCentreOverride) {
            Ok(p) => p,
            Err(e) => return not_checkable(e),
        };
        let ws: Vec<QPoint> = part.hull.iter().map(|h| h - &part.com).collect();
        let r2 = ng.radius.square();
        // Maxima: value r exactly (|v_i − c|² = r²) — checked in the count claim; recheck here.
        if ng
            .arc
            .iter()
            .any(|v| v.norm2() != r2 || classify(&ws, v) != LocalShape::StrictMax)
        {
            return Evidence::Refuted {
                detail: format!("n = {n}: an arc vertex is not a maximum of value r"),
                instance: part_json(&part),
            };
        }
        let mut vals: Vec<Rational> = Vec::new();
        for w in ng.arc.windows(2) {
            let d = &w[1] - &w[0];
            let u = QPoint::new(d.y.clone(), -d.x.clone());
            let v2 = radius_sq(&ws, &u);
            // r² cos²(γ/2) = r² (1 + cos γ)/2 with r² cos γ = ⟨v_i, v_{i+1}⟩.
            let identity = &(&r2 + &w[0].dot(&w[1])) * &q(1, 2);
            if classify(&ws, &u) != LocalShape::StrictMin || v2 != identity {
                return Evidence::Refuted {
                    detail: format!("n = {n}: edge minimum is not r cos(γ/2)"),
                    instance: part_json(&part),
                };
            }
            vals.push(v2);
        }
        let Some(first) = vals.first() else {
            return not_checkable(format!("n = {n}: no arc edge"));
        };
        let (mut lo, mut hi) = (first.clone(), first.clone());
        for v in &vals {
            lo = Rational::min(&lo, v);
            hi = Rational::max(&hi, v);
        }
        // β = 2·atan(y_1/|x_1|); printed value r·cos(β/(2(n−2))) (reading A).
        let beta = enclosure::atan(&ng.half_beta_tan, bits).scale(&Rational::from_int(2));
        let theta = beta.scale(&q(1, 2 * (n as i64 - 2)));
        let c_hi = enclosure::sin_cos(&theta.lo, bits).1.hi;
        let c_lo = enclosure::sin_cos(&theta.hi, bits).1.lo;
        if c_lo.sign() != Sign::Positive {
            return not_checkable(format!("n = {n}: cos enclosure not positive"));
        }
        let p2 = crate::exact::enclosure::RInterval {
            lo: &r2 * &c_lo.square(),
            hi: &r2 * &c_hi.square(),
        };
        let between = lo <= p2.lo && p2.hi <= hi;
        if !between {
            return Evidence::Refuted {
                detail: format!(
                    "n = {n}: printed r·cos(β/(2(n−2)))² ∈ [{:.12}, {:.12}] outside the actual minima² [{:.12}, {:.12}]",
                    p2.lo.to_f64(),
                    p2.hi.to_f64(),
                    lo.to_f64(),
                    hi.to_f64()
                ),
                instance: part_json(&part),
            };
        }
        let p = mid_f64(&p2).sqrt();
        let dev = vals
            .iter()
            .map(|v| (sqrt_f64(v) - p).abs() / p)
            .fold(0.0f64, f64::max);
        // Reading B: r·cos((β/2)·(n−2)).
        let theta_b = beta.scale(&q(n as i64 - 2, 2));
        let (cb_lo, cb_hi) = (
            enclosure::sin_cos(&theta_b.lo, bits).1,
            enclosure::sin_cos(&theta_b.hi, bits).1,
        );
        let b_val = 0.5 * (cb_lo.mid().to_f64() + cb_hi.mid().to_f64()) * ng.radius.to_f64();
        lines.push(format!("n = {n}: actual minima ∈ [{:.9}, {:.9}], printed r·cos(β/(2(n−2))) = {:.9} (max relative deviation {:.1e}, from the rounded spacing); reading B r·cos((β/2)(n−2)) = {:.4}", sqrt_f64(&lo), sqrt_f64(&hi), p, dev, b_val));
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "Reading tested: r·cos(β/(2(n−2))) — half the angular spacing β/(n−2) of uniformly spaced vertices (reading B, r·cos((β/2)·(n−2)), is not a distance: it is ≈ 0 or negative below). On the thin n-gon with the centre of mass at the arc centre: every arc vertex is a strict maximum of value exactly r (|v_i − c|² = r²), every arc-edge minimum equals r·cos(γ_i/2) exactly (as r²(1 + cos γ_i)/2 with r² cos γ_i = ⟨v_i, v_{{i+1}}⟩), where γ_i is the actual angle of edge i; exactly uniform spacing is impossible with rational vertices, so the printed value — enclosed with certified atan/cos at {bits} bits, β = 2·atan(y_1/|x_1|) — is certified to lie between the smallest and largest actual minimum, as it must since the γ_i sum to β. {}",
            lines.join("; ")
        ),
    }
}
