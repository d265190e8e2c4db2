//! SVG figures of the fixturing results (`plotters`, SVG backend only; f64
//! coordinates for humans — nothing is decided from them): the tolerance
//! curve ε(H) of a design (the Fig. 19 point) and the Fig. 15 convexity
//! counterexample.

use plotters::prelude::*;

use crate::report::ReportError;

use super::fixture_convexity::Fig15;
use super::fixture_design::CurvePoint;

fn perr(e: impl std::fmt::Display) -> ReportError {
    ReportError::Plot(e.to_string())
}

/// ε(H) along a design's valid height range, with certified `ε_lo` marks
/// (`(H, ε_lo)` pairs) if given.
pub fn tolerance_curve_svg(
    title: &str,
    curve: &[CurvePoint],
    certified: &[(f64, f64)],
) -> Result<String, ReportError> {
    if curve.len() < 2 {
        return Err(ReportError::Input(
            "the curve needs at least two samples".into(),
        ));
    }
    let x0 = curve
        .iter()
        .map(|c| c.height_f64)
        .fold(f64::INFINITY, f64::min);
    let x1 = curve
        .iter()
        .map(|c| c.height_f64)
        .fold(f64::NEG_INFINITY, f64::max);
    let y1 = curve.iter().map(|c| c.eps).fold(0.0, f64::max).max(1e-9) * 1.1;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (720, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(20)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .x_desc("clamp height H")
            .y_desc("largest tolerance ε")
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                curve.iter().map(|c| (c.height_f64, c.eps)),
                BLUE.stroke_width(2),
            ))
            .map_err(perr)?
            .label("ε(H), paper's O(1) algorithm")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(
                certified
                    .iter()
                    .map(|&(h, e)| Circle::new((h, e), 4, RED.filled())),
            )
            .map_err(perr)?
            .label("certified ε_lo")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, RED.filled()));
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE)
            .draw()
            .map_err(perr)?;
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

/// The Fig. 15 configuration: the polygons at `λ = 0, 1/2, 1`, the clamp
/// normals, the fixturing segment and `Q`.
pub fn fig15_svg(fig: &Fig15) -> Result<String, ReportError> {
    let samples = fig
        .samples(2)
        .ok_or_else(|| ReportError::Input("the Fig. 15 configuration does not load".into()))?;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (640, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Fig. 15: x3 is not monotone along v_c2 v_c2''",
                ("sans-serif", 16),
            )
            .margin(20)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(-8.0..10.0f64, -1.0..20.0f64)
            .map_err(perr)?;
        chart.configure_mesh().draw().map_err(perr)?;
        let colours = [BLUE, MAGENTA, GREEN];
        let h = fig.height.to_f64();
        let yp = fig.yp.to_f64();
        for (s, col) in samples.iter().zip(colours) {
            let mut pts: Vec<(f64, f64)> = s
                .polygon
                .iter()
                .map(|p| (p.x.to_f64(), p.y.to_f64()))
                .collect();
            if let Some(&f) = pts.first() {
                pts.push(f);
            }
            chart
                .draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map_err(perr)?
                .label(format!(
                    "λ = {}: x3 = {}, {}",
                    s.lambda.to_exact_string(),
                    s.x3.to_exact_string(),
                    if s.immobilised { "held" } else { "NOT held" }
                ))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col));
            // Clamp point and the normal down to y = y_p.
            let (a, b) = (&s.polygon[2], &s.polygon[3]);
            let (ax, ay, bx, by) = (a.x.to_f64(), a.y.to_f64(), b.x.to_f64(), b.y.to_f64());
            let xc = ax + (h - ay) * (bx - ax) / (by - ay);
            chart
                .draw_series(LineSeries::new(
                    vec![(xc, h), (s.x3.to_f64(), yp)],
                    col.stroke_width(1),
                ))
                .map_err(perr)?;
        }
        let (x1, x2) = (fig.base[0].x.to_f64(), fig.base[1].x.to_f64());
        chart
            .draw_series(LineSeries::new(
                vec![(x1, yp), (x2, yp)],
                RED.stroke_width(4),
            ))
            .map_err(perr)?
            .label("fixturing segment f1 f2")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        chart
            .draw_series(std::iter::once(Circle::new((0.0, yp), 4, BLACK.filled())))
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(Text::new(
                "Q",
                (0.3, yp + 0.4),
                ("sans-serif", 14),
            )))
            .map_err(perr)?;
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(perr)?;
        root.present().map_err(perr)?;
    }
    Ok(buf)
}
