//! Figures for orienting with shape variation (paper Figs. 2, 4, 5, 7):
//! `r_I`, `r_E` (black) and `δ_E` (red) with the critical intervals shaded
//! and labelled by type; `Φ_L*` (blue) and `Φ_U*` (black); the intervals
//! `Θ_0 … Θ_h` of a plan; and the part drawing with `P_I`, `P_E` and a
//! critical instance. f64 only (for humans; nothing is decided here).

use std::f64::consts::TAU;

use plotters::prelude::*;

use crate::geom::QPoint;
use crate::io::toleranced_part::TolerancedPart;
use crate::mech::variation::{CriticalKind, PushBoundsF64};
use crate::plan::variation::VariationPlan;

use super::ReportError;

fn perr(e: impl std::fmt::Display) -> ReportError {
    ReportError::Plot(e.to_string())
}

fn kind_color(k: CriticalKind) -> RGBAColor {
    match k {
        CriticalKind::CwUnstable => RGBAColor(220, 60, 60, 0.22),
        CriticalKind::CcwUnstable => RGBAColor(240, 150, 40, 0.22),
        CriticalKind::R => RGBAColor(60, 160, 80, 0.18),
        CriticalKind::L => RGBAColor(70, 110, 220, 0.18),
        CriticalKind::RL => RGBAColor(150, 80, 200, 0.25),
        CriticalKind::N => RGBAColor(160, 160, 160, 0.10),
    }
}

/// The whole figure: four panels stacked (Fig. 1/3 part drawing with the
/// critical instance, Fig. 2 bounding functions, Fig. 4(c) push bounds,
/// Fig. 5 the intervals `Θ_i`).
pub fn variation_svg(
    part: &TolerancedPart,
    bounds: &PushBoundsF64,
    plan: Option<&VariationPlan>,
    instance: Option<&[QPoint]>,
) -> Result<String, ReportError> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (820, 1380)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let areas = root.split_by_breakpoints([] as [i32; 0], [380, 720, 1040]);
        draw_part(&areas[0], part, instance)?;
        draw_bounds(&areas[1], bounds)?;
        draw_push_bounds(&areas[2], bounds)?;
        draw_intervals(&areas[3], bounds, plan)?;
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn ring(r: &[QPoint]) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = r.iter().map(|p| (p.x.to_f64(), p.y.to_f64())).collect();
    if let Some(f) = v.first().copied() {
        v.push(f);
    }
    v
}

fn draw_part(
    a: &Area,
    part: &TolerancedPart,
    instance: Option<&[QPoint]>,
) -> Result<(), ReportError> {
    let outer = ring(&part.outer);
    let m = outer
        .iter()
        .map(|p| p.0.abs().max(p.1.abs()))
        .fold(0.0, f64::max)
        * 1.1;
    let mut chart = ChartBuilder::on(a)
        .caption(
            "part: P_I (grey), P_E (black), critical instance (blue)",
            ("sans-serif", 15),
        )
        .margin(10)
        .x_label_area_size(24)
        .y_label_area_size(40)
        .build_cartesian_2d(-m..m, -m * 0.85..m * 0.85)
        .map_err(perr)?;
    chart.configure_mesh().disable_mesh().draw().map_err(perr)?;
    chart
        .draw_series(std::iter::once(Polygon::new(
            ring(&part.inner),
            RGBAColor(150, 150, 150, 0.5),
        )))
        .map_err(perr)?;
    chart
        .draw_series(LineSeries::new(outer, BLACK.stroke_width(2)))
        .map_err(perr)?;
    if let Some(inst) = instance {
        chart
            .draw_series(LineSeries::new(ring(inst), BLUE.stroke_width(2)))
            .map_err(perr)?;
    }
    chart
        .draw_series(std::iter::once(Circle::new((0.0, 0.0), 3, RED.filled())))
        .map_err(perr)?;
    Ok(())
}

fn shade(
    chart: &mut ChartContext<
        '_,
        SVGBackend<'_>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    bounds: &PushBoundsF64,
    y0: f64,
    y1: f64,
) -> Result<(), ReportError> {
    for iv in &bounds.critical.intervals {
        for shift in [0.0, -TAU] {
            let (lo, hi) = ((iv.lo + shift).max(0.0), (iv.hi + shift).min(TAU));
            if hi <= lo {
                continue;
            }
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(lo, y0), (hi, y1)],
                    kind_color(iv.kind).filled(),
                )))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    iv.kind.label().to_string(),
                    (0.5 * (lo + hi), y1 - 0.04 * (y1 - y0)),
                    ("sans-serif", 11),
                )))
                .map_err(perr)?;
        }
    }
    Ok(())
}

fn draw_bounds(a: &Area, b: &PushBoundsF64) -> Result<(), ReportError> {
    let n = 1500;
    let xs: Vec<f64> = (0..=n).map(|i| TAU * i as f64 / n as f64).collect();
    let ri: Vec<(f64, f64)> = xs.iter().map(|&t| (t, b.zone.r_inner(t))).collect();
    let re: Vec<(f64, f64)> = xs.iter().map(|&t| (t, b.zone.r_outer(t))).collect();
    let de: Vec<(f64, f64)> = xs.iter().map(|&t| (t, b.zone.delta_outer(t))).collect();
    let y0 = ri.iter().map(|p| p.1).fold(f64::INFINITY, f64::min) * 0.97;
    let y1 = re.iter().map(|p| p.1).fold(0.0, f64::max) * 1.03;
    let mut chart = ChartBuilder::on(a)
        .caption(
            "Fig. 2: r_I, r_E (black), δ_E (red); critical intervals",
            ("sans-serif", 15),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..TAU, y0..y1)
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("θ (rad)")
        .draw()
        .map_err(perr)?;
    shade(&mut chart, b, y0, y1)?;
    chart
        .draw_series(LineSeries::new(ri, BLACK.stroke_width(2)))
        .map_err(perr)?;
    chart
        .draw_series(LineSeries::new(re, BLACK.stroke_width(1)))
        .map_err(perr)?;
    chart
        .draw_series(LineSeries::new(de, RED.stroke_width(1)))
        .map_err(perr)?;
    Ok(())
}

fn draw_push_bounds(a: &Area, b: &PushBoundsF64) -> Result<(), ReportError> {
    let n = 1500;
    let mut lo_s = Vec::new();
    let mut up_s = Vec::new();
    for i in 0..=n {
        let t = TAU * i as f64 / n as f64;
        let (l, u) = (b.lower(t), b.upper(t));
        if l.is_finite() {
            lo_s.push((t, l));
        }
        if u.is_finite() {
            up_s.push((t, u));
        }
    }
    let mut chart = ChartBuilder::on(a)
        .caption(
            "Fig. 4(c): Φ_L* (blue), Φ_U* (black), lifted; diagonal dotted",
            ("sans-serif", 15),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..TAU, -TAU * 0.5..TAU * 1.5)
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("push direction θ (rad)")
        .draw()
        .map_err(perr)?;
    shade(&mut chart, b, -TAU * 0.5, TAU * 1.5)?;
    chart
        .draw_series(DashedLineSeries::new(
            vec![(0.0, 0.0), (TAU, TAU)],
            3,
            5,
            BLACK.stroke_width(1),
        ))
        .map_err(perr)?;
    // Break the curves at jumps so they draw as the paper's blocks.
    for (pts, color) in [(lo_s, BLUE), (up_s, BLACK)] {
        let mut seg: Vec<(f64, f64)> = Vec::new();
        for p in pts {
            if seg.last().is_some_and(|q| (p.1 - q.1).abs() > 0.2) {
                chart
                    .draw_series(LineSeries::new(
                        std::mem::take(&mut seg),
                        color.stroke_width(2),
                    ))
                    .map_err(perr)?;
            }
            seg.push(p);
        }
        chart
            .draw_series(LineSeries::new(seg, color.stroke_width(2)))
            .map_err(perr)?;
    }
    Ok(())
}

fn draw_intervals(
    a: &Area,
    _b: &PushBoundsF64,
    plan: Option<&VariationPlan>,
) -> Result<(), ReportError> {
    let steps = plan.map(|p| p.steps.len()).unwrap_or(0);
    let mut chart = ChartBuilder::on(a)
        .caption(
            "Fig. 5: Θ_0 … Θ_h (part frame, relative to each jaw)",
            ("sans-serif", 15),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(50)
        .build_cartesian_2d(-TAU * 0.5..TAU * 1.5, -0.5..(steps as f64 + 0.5))
        .map_err(perr)?;
    chart
        .configure_mesh()
        .x_desc("θ (rad)")
        .y_desc("i")
        .draw()
        .map_err(perr)?;
    if let Some(p) = plan {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(0.0, -0.3), (TAU, 0.3)],
                RGBAColor(70, 130, 220, 0.4).filled(),
            )))
            .map_err(perr)?;
        for (i, s) in p.steps.iter().enumerate() {
            let y = (i + 1) as f64;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(s.interval[0], y - 0.3), (s.interval[1], y + 0.3)],
                    RGBAColor(70, 130, 220, 0.4).filled(),
                )))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{:.4}", s.interval[1] - s.interval[0]),
                    (s.interval[1] + 0.05, y),
                    ("sans-serif", 10),
                )))
                .map_err(perr)?;
        }
    }
    Ok(())
}
