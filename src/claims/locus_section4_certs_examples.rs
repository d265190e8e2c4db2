//! `locus-facts-2d` certificates of §4.1 (thin box) and §4.2 (comb) and of
//! the necessity remark: the exact instances (polygons tied to the paper's
//! `L`, `ε`, `λ`, `N` by `polygon-is` facts) and every asserted quantity.
//!
//! Representative instances: thin box `ε = 1` with `(L, λ/λ_max) ∈
//! {(1 + 2^-10, 1 − 2^-20), (10, 1/2), (1000, 2^-20)}` and `ε = 1/10, L = 1,
//! λ/λ_max = 7/8` for the confirmed claims, `L = 10, ε = 1, λ = 1/9` for the
//! refuted ones; comb `(N, L, w/(ε/2)) ∈ {(5, 1, 1/2), (7, 7/3, 99/100),
//! (9, 1, 1/8)}`, `(5, 1, 1/2)` for the refuted one.

use serde_json::{Value, json};

use crate::exact::Rational;
use crate::geom::QPoint;
use crate::locus::comb::{Comb, comb_facts};
use crate::locus::thin_box::{ThinBox, thin_box_boundaries, thin_box_facts};

use super::locus_facts_doc::{FactsDoc, num, pstar, qplus};
use super::locus_section4::q;
use super::locus_section4_certs::ball_facts;

fn x_axis() -> [Rational; 2] {
    [Rational::ONE, Rational::ZERO]
}

fn thin_box(
    l: Rational,
    eps: Rational,
    frac: Option<Rational>,
    lambda: Option<Rational>,
) -> Option<ThinBox> {
    let lam = match (frac, lambda) {
        (_, Some(x)) => x,
        (Some(f), None) => &ThinBox::lambda_max(&l, &eps)? * &f,
        _ => return None,
    };
    ThinBox::new(l, eps, lam).ok()
}

fn confirmed_boxes() -> Vec<ThinBox> {
    let one = Rational::ONE;
    [
        (
            &one + &Rational::pow2(-10),
            one.clone(),
            &one - &Rational::pow2(-20),
        ),
        (q(10, 1), one.clone(), q(1, 2)),
        (q(1000, 1), one.clone(), Rational::pow2(-20)),
        (one.clone(), q(1, 10), q(7, 8)),
    ]
    .into_iter()
    .filter_map(|(l, e, f)| thin_box(l, e, Some(f), None))
    .collect()
}

fn refuted_box() -> Option<ThinBox> {
    thin_box(q(10, 1), Rational::ONE, None, Some(q(1, 9)))
}

/// The box instance: parameters, polygons, the paper's range and shape.
fn box_doc(id: &'static str, b: &ThinBox) -> FactsDoc {
    let mut d = FactsDoc::new(
        id,
        format!(
            "thin box L = {}, ε = {}, λ = {}",
            b.l.to_exact_string(),
            b.eps.to_exact_string(),
            b.lambda.to_exact_string()
        ),
    );
    let (i, o) = b.regions();
    d.param("L", num(&b.l))
        .param("eps", num(&b.eps))
        .param("lambda", num(&b.lambda))
        .param(
            "lmax",
            json!(["/", ["*", "2", ["sq", "eps"]], ["-", "L", "eps"]]),
        )
        .poly("P_I", &i)
        .poly("P_E", &o);
    let corners = |a: Value, h: Value| {
        let na = json!(["neg", a.clone()]);
        let nh = json!(["neg", h.clone()]);
        json!([
            [na.clone(), nh.clone()],
            [a.clone(), nh],
            [a, h.clone()],
            [na, h]
        ])
    };
    d.compare("L > ε", json!("L"), ">", json!("eps"))
        .compare("λ > 0", json!("lambda"), ">", json!("0"))
        .compare("λ < 2ε²/(L − ε), the paper's range", json!("lambda"), "<", json!("lmax"))
        .fact(json!({"fact": "polygon-is", "says": "P_I = [−L/2, L/2] × [−λ/2, λ/2]", "polygon": "P_I", "ring": 0,
            "vertices": corners(json!(["*", "1/2", "L"]), json!(["*", "1/2", "lambda"]))}))
        .fact(json!({"fact": "polygon-is", "says": "P_E = [−(L+ε)/2, (L+ε)/2] × [−(λ+ε)/2, (λ+ε)/2]", "polygon": "P_E", "ring": 0,
            "vertices": corners(json!(["*", "1/2", ["+", "L", "eps"]]), json!(["*", "1/2", ["+", "lambda", "eps"]]))}));
    d
}

fn box_docs(id: &'static str) -> Vec<FactsDoc> {
    let u = x_axis();
    let u = [&u[0], &u[1]];
    let half_l = json!(["*", "1/2", "L"]);
    let mut out = Vec::new();
    let boxes: Vec<ThinBox> = match id {
        "locus.sec4.1.q-exceeds-pi" | "locus.sec4.1.com-beyond-l4" => {
            refuted_box().into_iter().collect()
        }
        _ => confirmed_boxes(),
    };
    for b in boxes {
        let Ok(f) = thin_box_facts(&b) else { continue };
        let mut d = box_doc(id, &b);
        match id {
            "locus.sec4.1.pe-within-offset" => {
                d.compare(
                    "P_E ⊆ P_I ⊕ B(ε): max over P_E's vertices of d(·, P_I)² ≤ ε² (P_I convex)",
                    json!(["offset2", "P_E", "P_I"]),
                    "<=",
                    json!(["sq", "eps"]),
                )
                .expect(&f.eps_pair2);
            }
            "locus.sec4.1.areas-centroids" => {
                d.contains("P_I", "P_E")
                    .compare(
                        "V(P_I) = λL",
                        json!(["area", "P_I"]),
                        "=",
                        json!(["*", "lambda", "L"]),
                    )
                    .expect(&f.v_inner)
                    .compare("X_c(P_I) = 0", json!(["cx", "P_I"]), "=", json!("0"))
                    .compare(
                        "V(Q⁺[L/2]) = ε(ε + λ)/2",
                        json!(["area", qplus(u, half_l.clone())]),
                        "=",
                        json!(["*", "1/2", "eps", ["+", "eps", "lambda"]]),
                    )
                    .expect(&f.v_q)
                    .compare(
                        "X_c(Q⁺[L/2]) = L/2 + ε/4",
                        json!(["xc", qplus(u, half_l.clone()), ["1", "0"]]),
                        "=",
                        json!(["+", half_l.clone(), ["*", "1/4", "eps"]]),
                    )
                    .expect(&f.xc_q)
                    .compare(
                        "X_c(Q⁺[L/2]) > L/2",
                        json!(["xc", qplus(u, half_l.clone()), ["1", "0"]]),
                        ">",
                        half_l.clone(),
                    );
            }
            "locus.sec4.1.q-exceeds-pi" => {
                d.contains("P_I", "P_E")
                    .compare("REFUTES the printed V(Q⁺[L/2]) > V(P_I): here V(Q⁺[L/2]) ≤ V(P_I) for a λ the paper allows", json!(["area", qplus(u, half_l.clone())]), "<=", json!(["area", "P_I"]))
                    .expect(&f.v_q)
                    .compare("λ is at or above the exact boundary λ* = ε²/(2L − ε) of the inequality (below the paper's bound)", json!("lambda"), ">=", json!(["/", ["sq", "eps"], ["-", ["*", "2", "L"], "eps"]]));
            }
            "locus.sec4.1.com-beyond-l4" => {
                d.compare("REFUTES the printed X_c(P*[L/2]) > L/4: here X_c(P*[L/2]) ≤ L/4 for a λ the paper allows", json!(["xc", pstar(u, half_l.clone()), ["1", "0"]]), "<=", json!(["*", "1/4", "L"]))
                    .expect(&f.xc_pstar)
                    .compare("λ is at or above the exact boundary λ* = ε²(L + ε)/((2L + ε)(L − ε))", json!("lambda"), ">=",
                        json!(["/", ["*", ["sq", "eps"], ["+", "L", "eps"]], ["*", ["+", ["*", "2", "L"], "eps"], ["-", "L", "eps"]]]));
            }
            _ => continue,
        }
        out.push(d);
    }
    out
}

fn comb_instances(id: &str) -> Vec<Comb> {
    let list: Vec<(usize, Rational, Rational)> =
        if id == "locus.sec4.2.q-less-than-pi" || id == "locus.sec4.2.comb-fatness" {
            vec![(5, Rational::ONE, q(1, 2))]
        } else {
            vec![
                (5, Rational::ONE, q(1, 2)),
                (7, q(7, 3), q(99, 100)),
                (9, Rational::ONE, q(1, 8)),
            ]
        };
    list.into_iter()
        .filter_map(|(n, l, rho)| {
            let w = &l * &q(1, n as i64);
            let eps = &(&w * &Rational::from_int(2)) * &rho.recip()?;
            Comb::new(n, l, eps).ok()
        })
        .collect()
}

/// The expression of a comb coordinate: `−L/2 + k·w`, `L/2`, `w − L/2`,
/// `±(L + ε)/2`.
fn comb_coord(c: &Comb, v: &Rational) -> Value {
    let h = &c.l * &Rational::pow2(-1);
    let w = c.width();
    if v == &h {
        return json!(["*", "1/2", "L"]);
    }
    if v == &(&w - &h) {
        return json!(["-", "w", ["*", "1/2", "L"]]);
    }
    let k = &(v + &h) * &w.recip().unwrap_or(Rational::ZERO);
    if k.denom() == &dashu::integer::UBig::ONE {
        return json!(["+", ["*", "-1/2", "L"], ["*", num(&k), "w"]]);
    }
    num(v)
}

fn seg_dist2(p: &QPoint, a: &QPoint, b: &QPoint) -> Rational {
    let d = b - a;
    let t = (p - a).dot(&d);
    let l2 = d.norm2();
    if t.sign() != crate::exact::Sign::Positive || l2.is_zero() {
        return (p - a).norm2();
    }
    if t >= l2 {
        return (p - b).norm2();
    }
    &(p - a).norm2() - &(&t.square() * &l2.recip().unwrap_or(Rational::ZERO))
}

/// The grid cells of `P_E` (all strip coordinates) with the edge of `P_I`
/// nearest to all their corners.
fn cover_cells(c: &Comb) -> Vec<Value> {
    let (inner, _) = c.regions();
    let h = &c.l * &Rational::pow2(-1);
    let o = (&c.l + &c.eps) * Rational::pow2(-1);
    let mut xs = vec![-o.clone()];
    let w = c.width();
    xs.extend((0..=c.n).map(|k| &(&w * &Rational::from_int(k as i64)) - &h));
    xs.push(o.clone());
    let ys = [-o.clone(), -h.clone(), &w - &h, h.clone(), o];
    let ring = &inner.outline;
    let mut cells = Vec::new();
    for xw in xs.windows(2) {
        for yw in ys.windows(2) {
            let corners = [
                QPoint::new(xw[0].clone(), yw[0].clone()),
                QPoint::new(xw[1].clone(), yw[0].clone()),
                QPoint::new(xw[1].clone(), yw[1].clone()),
                QPoint::new(xw[0].clone(), yw[1].clone()),
            ];
            let best = (0..ring.len())
                .map(|k| {
                    let (a, b) = (&ring[k], &ring[(k + 1) % ring.len()]);
                    let m = corners
                        .iter()
                        .map(|p| seg_dist2(p, a, b))
                        .fold(Rational::ZERO, |x, y| Rational::max(&x, &y));
                    (k, m)
                })
                .min_by(|x, y| x.1.cmp(&y.1))
                .map(|(k, _)| k)
                .unwrap_or(0);
            cells.push(json!({"cell": corners.iter().map(|p| p.to_strings()).collect::<Vec<_>>(), "edge": [0, best]}));
        }
    }
    cells
}

fn comb_doc(id: &'static str, c: &Comb) -> FactsDoc {
    let mut d = FactsDoc::new(
        id,
        format!(
            "comb N = {}, L = {}, ε = {}",
            c.n,
            c.l.to_exact_string(),
            c.eps.to_exact_string()
        ),
    );
    let (i, o) = c.regions();
    d.param("N", json!(c.n.to_string()))
        .param("L", num(&c.l))
        .param("eps", num(&c.eps))
        .param("w", json!(["/", "L", "N"]))
        .poly("P_I", &i)
        .poly("P_E", &o);
    let verts: Vec<Value> = i
        .outline
        .iter()
        .map(|p| json!([comb_coord(c, &p.x), comb_coord(c, &p.y)]))
        .collect();
    let oe = json!(["*", "1/2", ["+", "L", "eps"]]);
    let no = json!(["neg", oe.clone()]);
    d.compare("N ≥ 5 strips", json!("N"), ">=", json!("5"))
        .compare("strip width w = L/N just smaller than ε/2", json!(["*", "2", "w"]), "<", json!("eps"))
        .fact(json!({"fact": "polygon-is", "says": "P_I = every second vertical strip of A = [−L/2, L/2]² (first to last) ∪ the bottom strip", "polygon": "P_I", "ring": 0, "vertices": verts}))
        .fact(json!({"fact": "polygon-is", "says": "P_E = [−(L+ε)/2, (L+ε)/2]²", "polygon": "P_E", "ring": 0,
            "vertices": [[no.clone(), no.clone()], [oe.clone(), no.clone()], [oe.clone(), oe.clone()], [no, oe]]}));
    d
}

fn comb_docs(id: &'static str) -> Vec<FactsDoc> {
    let u = x_axis();
    let u = [&u[0], &u[1]];
    let zero = json!("0");
    let mut out = Vec::new();
    for c in comb_instances(id) {
        let Ok(f) = comb_facts(&c) else { continue };
        let mut d = comb_doc(id, &c);
        match id {
            "locus.sec4.2.pe-within-offset" => {
                d.fact(json!({"fact": "offset-cover", "says": "P_E ⊆ P_I ⊕ B(ε): grid cells covering P_E, each within ε of one edge of P_I", "inner": "P_I", "outer": "P_E", "eps": "eps", "cells": cover_cells(&c)}));
            }
            "locus.sec4.2.centroid-zero" => {
                d.compare("X_c(P_I) = 0", json!(["cx", "P_I"]), "=", zero.clone())
                    .expect(&f.c_inner.x);
            }
            "locus.sec4.2.q-more-than-half" => {
                d.contains("P_I", "P_E")
                    .compare(
                        "V(Q⁺[0]) > V(P_I)/2",
                        json!(["area", qplus(u, zero.clone())]),
                        ">",
                        json!(["*", "1/2", ["area", "P_I"]]),
                    )
                    .expect(&f.v_q);
            }
            "locus.sec4.2.q-less-than-pi" => {
                d.contains("P_I", "P_E")
                    .compare("REFUTES the printed V(Q⁺[0]) < V(P_I): here V(Q⁺[0]) ≥ V(P_I) with w < ε/2", json!(["area", qplus(u, zero.clone())]), ">=", json!(["area", "P_I"]))
                    .expect(&f.v_q);
            }
            "locus.sec4.2.q-centroid-beyond-l4" => {
                d.contains("P_I", "P_E")
                    .compare(
                        "X_c(Q⁺[0]) > L/4",
                        json!(["xc", qplus(u, zero.clone()), ["1", "0"]]),
                        ">",
                        json!(["*", "1/4", "L"]),
                    )
                    .expect(&f.xc_q);
            }
            "locus.sec4.2.com-beyond-l16" => {
                d.compare(
                    "X_c(P*[0]) > L/16",
                    json!(["xc", pstar(u, zero.clone()), ["1", "0"]]),
                    ">",
                    json!(["*", "1/16", "L"]),
                )
                .expect(&f.xc_pstar);
            }
            "locus.sec4.2.comb-fatness" => {
                let (inner, _) = c.regions();
                let corner = inner.outline[0].clone();
                d.compare("the ball at corner (−L/2, −L/2) with radius δ = L√2 contains P_I, so the fatness is ≤ V(P_I)/(2πL²)", json!(["maxdist2", "P_I", [num(&corner.x), num(&corner.y)]]), "<=", json!(["*", "2", ["sq", "L"]]))
                    .compare("V(P_I)/(2L²) = (N² + 2N − 1)/(4N²) (π × the upper bound on the fatness)", json!(["/", ["area", "P_I"], ["*", "2", ["sq", "L"]]]), "=",
                        json!(["/", ["-", ["+", ["sq", "N"], ["*", "2", "N"]], "1"], ["*", "4", ["sq", "N"]]]));
                let h = &c.l * &Rational::pow2(-1);
                let centres: Vec<QPoint> = inner
                    .outline
                    .iter()
                    .take(6)
                    .cloned()
                    .chain([QPoint::new(
                        &(&c.width() * &Rational::pow2(-1)) - &h,
                        Rational::ZERO,
                    )])
                    .collect();
                let radii = [
                    &c.width() * &Rational::pow2(-1),
                    c.width(),
                    h.clone(),
                    c.l.clone(),
                ];
                ball_facts(&mut d, "P_I", &centres, &radii, json!("4"), json!("1"), "B");
            }
            _ => continue,
        }
        out.push(d);
    }
    out
}

fn necessity_docs() -> Vec<FactsDoc> {
    let u = x_axis();
    let u = [&u[0], &u[1]];
    let mut out = Vec::new();
    for l in [10i64, 100, 1000] {
        let (l, eps) = (Rational::from_int(l), Rational::ONE);
        let Ok(bd) = thin_box_boundaries(&l, &eps) else {
            continue;
        };
        let Some(b) = thin_box(l, eps, None, Some(&bd.lambda_com * &Rational::pow2(-1))) else {
            continue;
        };
        let mut d = box_doc("locus.sec4.necessity", &b);
        d.compare(
            "thin convex box: X_c(P*[L/2]) > L/4 (grows with L at fixed ε)",
            json!(["xc", pstar(u, json!(["*", "1/2", "L"])), ["1", "0"]]),
            ">",
            json!(["*", "1/4", "L"]),
        );
        out.push(d);
    }
    for n in [5usize, 13] {
        let l = Rational::ONE;
        let eps = &l * &q(200, 99 * n as i64);
        let Ok(c) = Comb::new(n, l, eps) else {
            continue;
        };
        let mut d = comb_doc("locus.sec4.necessity", &c);
        d.compare(
            "fat non-convex comb: X_c(P*[0]) > L/16 (ε ~ 2L/N, so X_c/ε grows with N)",
            json!(["xc", pstar(u, json!("0")), ["1", "0"]]),
            ">",
            json!(["*", "1/16", "L"]),
        );
        out.push(d);
    }
    out
}

/// The certificates' instances and facts of the §4.1/§4.2/necessity claims.
pub(crate) fn example_docs(id: &'static str) -> Vec<FactsDoc> {
    if id == "locus.sec4.necessity" {
        return necessity_docs();
    }
    if id.starts_with("locus.sec4.1.") {
        return box_docs(id);
    }
    if id.starts_with("locus.sec4.2.") {
        return comb_docs(id);
    }
    Vec::new()
}
