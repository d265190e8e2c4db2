//! §3.6, Fig. 10: convexity fails for feeding — built exactly.
//!
//! Construction (as printed, in the paper's relaxed model with the centre
//! of mass `c` fixed at the origin): `c v_{i+2}` is parallel to `v_i v_{i+1}`;
//! `v''_{i+1}` lies on the extension of `v_i v_{i+1}` with
//! `|c v''_{i+1}| = |v_{i+1} v_{i+2}|` and `|c v_{i+1}| = |v''_{i+1} v_{i+2}|`,
//! so `c, v_{i+2}, v''_{i+1}, v_{i+1}` is an isosceles trapezoid (hence
//! cyclic), `β = β''` at the ends and `β' > β` at the midpoint `v'_{i+1}`:
//! `|l(e_{i+1})| = π/2 − β` shrinks, then grows back. Here
//! `c = (0, 0)`, `v_{i+2} = (4, 0)`, `v_i = (−2, −3)`, `v_{i+1} = (1, −3)`,
//! `v''_{i+1} = (3, −3)`; the vertex moves along `(1 + 2t, −3)`, `t ∈ [0, 1]`,
//! and `v_{i+1}` stays an equilibrium vertex throughout (exactly checked),
//! so Case 1 applies and `|l(e_{i+1})|` is the angle from `c v'_{i+1}` to
//! the outward normal of `v'_{i+1} v_{i+2}`.
//!
//! Every comparison is exact (angles of rational directions compared with
//! `Dir`); the printed numbers are certified enclosures.

use plotters::prelude::*;
use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::QPoint;

use super::feeding_lemmas::certified_half;
use super::feeding_push::edge_normal;

/// The construction's points `(v_i, v_{i+1}, v''_{i+1}, v_{i+2})`, `c = 0`.
pub fn fig10_points() -> [QPoint; 4] {
    [
        QPoint::from_ints(-2, -3),
        QPoint::from_ints(1, -3),
        QPoint::from_ints(3, -3),
        QPoint::from_ints(4, 0),
    ]
}

/// The moving vertex at parameter `t`.
pub fn fig10_vertex(t: &Rational) -> QPoint {
    QPoint::new(
        &Rational::ONE + &(t * &Rational::from_int(2)),
        Rational::from_int(-3),
    )
}

/// One sample along the segment.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig10Sample {
    /// Parameter `t` (exact).
    pub t: Rational,
    /// Certified enclosure of `|l(e_{i+1})|` (radians).
    pub half: (Rational, Rational),
    /// `v'_{i+1}` is an equilibrium vertex (Case 1) — exact.
    pub equilibrium: bool,
}

/// The exact analysis: samples at `t = k/8` and the exact verdicts
/// `(ends equal, shrinks to the midpoint, grows back)`.
pub fn fig10_analysis() -> (Vec<Fig10Sample>, bool, bool, bool) {
    let [vi, _, _, v2] = fig10_points();
    let c = QPoint::from_ints(0, 0);
    let mut samples = Vec::new();
    let mut dirs = Vec::new();
    for k in 0..=8 {
        let t = Rational::from_frac(k, 8).unwrap_or(Rational::ZERO);
        let p = fig10_vertex(&t);
        let eq = (&p - &c).dot(&(&p - &vi)).sign() == Sign::Positive
            && (&p - &c).dot(&(&p - &v2)).sign() == Sign::Positive;
        let half = certified_half(&p, &p, &v2, 64).map(|r| (r.lo, r.hi));
        let d = edge_normal(&[p.clone(), v2.clone()], 0)
            .dir()
            .and_then(|n| p.dir().map(|u| n.div(&u)));
        if let (Some(h), Some(d)) = (half, d) {
            samples.push(Fig10Sample {
                t,
                half: h,
                equilibrium: eq,
            });
            dirs.push(d);
        }
    }
    let ord = |i: usize, j: usize| dirs[i].cmp_angle(&dirs[j]);
    let ends_equal = dirs.len() == 9 && ord(0, 8) == std::cmp::Ordering::Equal;
    let shrinks = dirs.len() == 9 && (0..4).all(|i| ord(i + 1, i) == std::cmp::Ordering::Less);
    let grows = dirs.len() == 9 && (4..8).all(|i| ord(i + 1, i) == std::cmp::Ordering::Greater);
    (samples, ends_equal, shrinks, grows)
}

/// The instance as exact JSON.
pub fn fig10_instance() -> Value {
    let [vi, v1, v1b, v2] = fig10_points();
    let s = |p: &QPoint| json!([p.x.to_exact_string(), p.y.to_exact_string()]);
    let (samples, ..) = fig10_analysis();
    json!({
        "model": "relaxed (centre of mass c fixed at the origin), as in §3.6",
        "c": ["0", "0"],
        "v_i": s(&vi), "v_i+1": s(&v1), "v''_i+1": s(&v1b), "v_i+2": s(&v2),
        "moving_vertex": "(1 + 2t, -3), t in [0, 1]",
        "samples": samples.iter().map(|x| json!({
            "t": x.t.to_exact_string(),
            "half_interval_lo": x.half.0.to_exact_string(),
            "half_interval_hi": x.half.1.to_exact_string(),
            "approx": (x.half.0.to_f64() + x.half.1.to_f64()) / 2.0,
            "equilibrium_vertex": x.equilibrium,
        })).collect::<Vec<_>>(),
    })
}

/// SVG: the construction (left) and `|l(e_{i+1})|` along the segment (right).
pub fn fig10_svg() -> Result<String, String> {
    let perr = |e: &dyn std::fmt::Display| e.to_string();
    let [vi, v1, v1b, v2] = fig10_points();
    let f = |p: &QPoint| (p.x.to_f64(), p.y.to_f64());
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (900, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| perr(&e))?;
        let (left, right) = root.split_horizontally(450);
        let mut ch = ChartBuilder::on(&left)
            .caption("Fig. 10: the construction (c fixed)", ("sans-serif", 15))
            .margin(20)
            .build_cartesian_2d(-2.5f64..4.5, -4.0f64..1.5)
            .map_err(|e| perr(&e))?;
        let pts = [f(&vi), f(&v1), f(&v1b), (4.0, 0.0)];
        ch.draw_series(std::iter::once(PathElement::new(
            vec![pts[0], pts[2]],
            BLACK.stroke_width(2),
        )))
        .map_err(|e| perr(&e))?;
        for (p, col) in [(f(&v1), BLUE), ((2.0, -3.0), RED), (f(&v1b), GREEN)] {
            ch.draw_series(std::iter::once(PathElement::new(
                vec![p, f(&v2)],
                col.stroke_width(1),
            )))
            .map_err(|e| perr(&e))?;
            ch.draw_series(std::iter::once(PathElement::new(
                vec![p, (0.0, 0.0)],
                col.mix(0.5).stroke_width(1),
            )))
            .map_err(|e| perr(&e))?;
        }
        ch.draw_series(
            [
                ((0.0, 0.0), "c"),
                (f(&vi), "v_i"),
                (f(&v1), "v_i+1"),
                ((2.0, -3.0), "v'_i+1"),
                (f(&v1b), "v''_i+1"),
                (f(&v2), "v_i+2"),
            ]
            .into_iter()
            .map(|(p, name)| {
                EmptyElement::at(p)
                    + Circle::new((0, 0), 3, BLACK.filled())
                    + Text::new(name.to_string(), (5, -12), ("sans-serif", 12))
            }),
        )
        .map_err(|e| perr(&e))?;
        let curve: Vec<(f64, f64)> = (0..=200)
            .map(|i| {
                let t = i as f64 / 200.0;
                let p = (1.0 + 2.0 * t, -3.0);
                let d = (4.0 - p.0, -p.1);
                let n = (d.1, -d.0);
                (t, (p.0 * n.1 - p.1 * n.0).atan2(p.0 * n.0 + p.1 * n.1))
            })
            .collect();
        let (lo, hi) = curve
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |a, c| {
                (a.0.min(c.1), a.1.max(c.1))
            });
        let pad = 0.1 * (hi - lo);
        let mut ch2 = ChartBuilder::on(&right)
            .caption("|l(e_i+1)| along v_i+1 -> v''_i+1", ("sans-serif", 15))
            .margin(20)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..1.0, (lo - pad)..(hi + pad))
            .map_err(|e| perr(&e))?;
        ch2.configure_mesh()
            .x_desc("t")
            .y_desc("rad")
            .draw()
            .map_err(|e| perr(&e))?;
        ch2.draw_series(LineSeries::new(curve, BLUE.stroke_width(2)))
            .map_err(|e| perr(&e))?;
        let (samples, ..) = fig10_analysis();
        ch2.draw_series(samples.iter().map(|s| {
            Circle::new(
                (s.t.to_f64(), (s.half.0.to_f64() + s.half.1.to_f64()) / 2.0),
                3,
                RED.filled(),
            )
        }))
        .map_err(|e| perr(&e))?;
        root.present().map_err(|e| perr(&e))?;
    }
    Ok(buf)
}
