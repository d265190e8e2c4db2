//! SVG figures drawn with `plotters` (SVG backend only).
//!
//! Text: `plotters` is built without the `ttf` / `ab_glyph` features, so it
//! uses its "naive" font backend — a crude size estimate for layout — and
//! the SVG backend writes every label as a native `<text>` element that the
//! viewer renders with its own fonts. No font library is needed; label
//! placement is approximate (axis descriptions and captions can sit a few
//! pixels off), which is acceptable for report figures. The unit tests
//! check that the labels are present as `<text>`.
//!
//! All figures use f64 coordinates (they are for humans; nothing is decided
//! from them).

use std::f64::consts::TAU;

use plotters::prelude::*;

use crate::geom::{Part, Point};
use crate::mech::{Action, SupportPolygon};
use crate::plan::{AngleSteps, Plan};

use super::ReportError;

fn perr(e: impl std::fmt::Display) -> ReportError {
    ReportError::Plot(e.to_string())
}

const BAND: RGBAColor = RGBAColor(70, 130, 220, 0.18);
const FILL: RGBAColor = RGBAColor(200, 200, 200, 0.6);

/// Samples `(ψ, r(ψ))` of the radius function (push) or `(ψ, d(ψ))` of the
/// diameter function (squeeze, push-squeeze) over `[lo, hi]`, `count ≥ 2`
/// points.
pub fn radius_samples(
    part: &Part,
    action: Action,
    lo: f64,
    hi: f64,
    count: usize,
) -> Vec<(f64, f64)> {
    let sp = SupportPolygon {
        vertices: part.approx_hull(),
        center: part.approx_com(),
    };
    let body = match action {
        Action::Push => sp,
        Action::Squeeze | Action::PushSqueeze => sp.difference_body(),
    };
    let count = count.max(2);
    (0..count)
        .map(|i| {
            let psi = lo + (hi - lo) * i as f64 / (count - 1) as f64;
            (psi, body.radius_f64(psi))
        })
        .collect()
}

/// The part in its own frame: outline (filled), holes, convex hull
/// (dashed), centre of mass (marked, labelled "c"; "c (override)" when
/// given by the caller), and with a plan the final jaw's supporting line
/// (contact direction `ψ*` of the last action).
pub fn part_svg(part: &Part, plan: Option<&Plan>) -> Result<String, ReportError> {
    let outline: Vec<(f64, f64)> = part
        .region
        .outline
        .iter()
        .map(|p| (p.x.to_f64(), p.y.to_f64()))
        .collect();
    let hull: Vec<(f64, f64)> = part.approx_hull().iter().map(|p| (p.x, p.y)).collect();
    let com = part.approx_com();
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in &hull {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !(x0.is_finite() && y0.is_finite()) {
        return Err(ReportError::Plot("part has no vertices".into()));
    }
    let pad = 0.08 * (x1 - x0).max(y1 - y0).max(1e-9);
    let (mut x0, mut x1, mut y0, mut y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    // Equal scales: pick the pixel height from the aspect ratio (clamped),
    // then widen the smaller span.
    let w = 720u32;
    let h = ((w as f64) * (y1 - y0) / (x1 - x0)).clamp(200.0, 720.0) as u32;
    let (pw, ph) = (w as f64 - 40.0, h as f64 - 60.0);
    let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    x0 = cx - scale * pw / 2.0;
    x1 = cx + scale * pw / 2.0;
    y0 = cy - scale * ph / 2.0;
    y1 = cy + scale * ph / 2.0;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let title = format!("{} ({} hull vertices)", part.label(), part.hull.len());
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(20)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(Polygon::new(
                outline.clone(),
                FILL.filled(),
            )))
            .map_err(perr)?;
        let mut closed = outline.clone();
        if let Some(&f) = outline.first() {
            closed.push(f);
        }
        chart
            .draw_series(LineSeries::new(closed, BLACK.stroke_width(1)))
            .map_err(perr)?;
        for hole in &part.region.holes {
            let pts: Vec<(f64, f64)> = hole.iter().map(|p| (p.x.to_f64(), p.y.to_f64())).collect();
            chart
                .draw_series(std::iter::once(Polygon::new(pts.clone(), WHITE.filled())))
                .map_err(perr)?;
            let mut c = pts.clone();
            if let Some(&f) = pts.first() {
                c.push(f);
            }
            chart
                .draw_series(LineSeries::new(c, BLACK.stroke_width(1)))
                .map_err(perr)?;
        }
        let mut hc = hull.clone();
        if let Some(&f) = hull.first() {
            hc.push(f);
        }
        chart
            .draw_series(DashedLineSeries::new(hc, 6, 4, BLUE.stroke_width(1)))
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(Circle::new(
                (com.x, com.y),
                4,
                RED.filled(),
            )))
            .map_err(perr)?;
        let label = if part.com_overridden {
            "c (override)"
        } else {
            "c"
        };
        chart
            .draw_series(std::iter::once(Text::new(
                label,
                (com.x + 2.0 * scale * 6.0, com.y + 2.0 * scale * 6.0),
                ("sans-serif", 13).into_font().color(&RED),
            )))
            .map_err(perr)?;
        if let Some(p) = plan {
            let psi = p.final_contact;
            let u = Point::new(psi.cos(), psi.sin());
            let r = hull
                .iter()
                .map(|&(x, y)| (x - com.x) * u.x + (y - com.y) * u.y)
                .fold(f64::NEG_INFINITY, f64::max);
            let base = (com.x + r * u.x, com.y + r * u.y);
            // plotters clamps off-chart coordinates one axis at a time (which
            // bends a long line), so clip the jaw line to the chart first.
            if let Some(line) = clip_line(base, (-u.y, u.x), (x0, x1, y0, y1)) {
                chart
                    .draw_series(LineSeries::new(line, GREEN.stroke_width(2)))
                    .map_err(perr)?;
            }
            let caption = format!("final jaw ({} {} actions)", p.angles.len(), p.action);
            chart
                .draw_series(std::iter::once(Text::new(
                    caption,
                    (base.0 + 12.0 * scale * u.x, base.1 + 12.0 * scale * u.y),
                    ("sans-serif", 13).into_font().color(&GREEN),
                )))
                .map_err(perr)?;
        }
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

/// The part of the line `p + t·d` inside the box `(x0, x1, y0, y1)`.
fn clip_line(p: (f64, f64), d: (f64, f64), b: (f64, f64, f64, f64)) -> Option<Vec<(f64, f64)>> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (pc, dc, a, z) in [(p.0, d.0, b.0, b.1), (p.1, d.1, b.2, b.3)] {
        if dc.abs() < 1e-300 {
            if pc < a || pc > z {
                return None;
            }
            continue;
        }
        let (t1, t2) = ((a - pc) / dc, (z - pc) / dc);
        lo = lo.max(t1.min(t2));
        hi = hi.min(t1.max(t2));
    }
    (lo < hi && lo.is_finite() && hi.is_finite()).then(|| {
        vec![
            (p.0 + lo * d.0, p.1 + lo * d.1),
            (p.0 + hi * d.0, p.1 + hi * d.1),
        ]
    })
}

/// The radius (or diameter) function from `samples` (see
/// [`radius_samples`]), with the breaks of `steps` (local maxima, dashed
/// red) and its rests (local minima, blue dots) marked at every symmetric
/// copy. `window`: the ψ range shown (default: the range of the samples).
pub fn radius_svg(
    steps: &AngleSteps,
    samples: &[(f64, f64)],
    title: &str,
    window: Option<(f64, f64)>,
) -> Result<String, ReportError> {
    let (lo, hi) = window.unwrap_or_else(|| {
        (
            samples.first().map(|s| s.0).unwrap_or(0.0),
            samples.last().map(|s| s.0).unwrap_or(TAU),
        )
    });
    if hi.is_nan() || lo.is_nan() || hi <= lo {
        return Err(ReportError::Plot("empty ψ window".into()));
    }
    let shown: Vec<(f64, f64)> = samples
        .iter()
        .copied()
        .filter(|s| s.0 >= lo && s.0 <= hi)
        .collect();
    let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &shown {
        y0 = y0.min(s.1);
        y1 = y1.max(s.1);
    }
    if !(y0.is_finite() && y1.is_finite()) {
        return Err(ReportError::Plot("no samples in the window".into()));
    }
    let pad = 0.06 * (y1 - y0).max(1e-12 * y1.abs().max(1.0));
    let (y0, y1) = (y0 - pad, y1 + pad);
    let copies = |a: f64| -> Vec<f64> {
        (0..steps.symmetry.max(1))
            .map(|q| a + q as f64 * steps.period)
            .filter(|x| *x >= lo && *x <= hi)
            .collect()
    };
    let value_at = |x: f64| -> f64 {
        // nearest sample (plots only)
        samples
            .iter()
            .min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
            .map(|s| s.1)
            .unwrap_or(0.0)
    };
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (760, 360)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(80)
            .build_cartesian_2d(lo..hi, y0..y1)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .x_desc("contact direction ψ (rad)")
            .y_desc("radius")
            .draw()
            .map_err(perr)?;
        for b in steps.breaks.iter().flat_map(|&b| copies(b)) {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(b, y0), (b, y1)],
                    4,
                    4,
                    RED.stroke_width(1),
                ))
                .map_err(perr)?;
        }
        chart
            .draw_series(LineSeries::new(shown, BLACK.stroke_width(2)))
            .map_err(perr)?;
        let dots: Vec<(f64, f64)> = steps
            .rests
            .iter()
            .flat_map(|&r| copies(r))
            .map(|x| (x, value_at(x)))
            .collect();
        chart
            .draw_series(dots.into_iter().map(|p| Circle::new(p, 4, BLUE.filled())))
            .map_err(perr)?;
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

/// The transfer function on one period as horizontal segments (each step
/// at the height of its outcome, lifted so the function is monotone), the
/// diagonal `p(ψ) = ψ` (dotted), and, with a plan, the interval of contact
/// directions each action meets shaded and numbered.
pub fn transfer_svg(steps: &AngleSteps, plan: Option<&Plan>) -> Result<String, ReportError> {
    let l = steps.period;
    let n = steps.len();
    if n == 0 {
        return Err(ReportError::Plot("empty step function".into()));
    }
    let mut segs: Vec<((f64, f64), (f64, f64))> = Vec::new();
    for j in 0..n {
        let (a, b) = (steps.breaks[j], steps.break_lifted(j + 1));
        let y = steps.first_lift[j];
        if b > l {
            segs.push(((a, y), (l, y)));
            segs.push(((0.0, y - l), (b - l, y - l)));
        } else {
            segs.push(((a, y), (b, y)));
        }
    }
    let (mut y0, mut y1) = (0.0f64, l);
    for s in &segs {
        y0 = y0.min(s.0.1);
        y1 = y1.max(s.0.1);
    }
    let pad = 0.05 * (y1 - y0);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (640, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let title = match plan {
            Some(p) => format!(
                "{} transfer function, period {:.4} rad, {}-action plan",
                p.action,
                l,
                p.angles.len()
            ),
            None => format!("transfer function, period {l:.4} rad"),
        };
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..l, y0..y1)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .x_desc("contact direction ψ (rad)")
            .y_desc("outcome (lifted)")
            .draw()
            .map_err(perr)?;
        if let Some(p) = plan {
            for (i, st) in p.steps.iter().enumerate().skip(1) {
                let prev = &p.steps[i - 1];
                let lo = (prev.state_lo + st.shift).rem_euclid(l);
                let hi = lo + prev.state_span;
                let mut bands = vec![(lo, hi.min(l))];
                if hi > l {
                    bands.push((0.0, hi - l));
                }
                for (a, b) in bands {
                    let b = if b - a < l * 0.004 { a + l * 0.004 } else { b };
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(a, y0), (b, y1)],
                            BAND.filled(),
                        )))
                        .map_err(perr)?;
                }
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{}", i + 1),
                        (lo.min(l * 0.97), y1 - pad * 0.8),
                        ("sans-serif", 12).into_font().color(&BLUE),
                    )))
                    .map_err(perr)?;
            }
        }
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, 0.0), (l, l)],
                2,
                4,
                BLACK.mix(0.5).stroke_width(1),
            ))
            .map_err(perr)?;
        for (a, b) in segs {
            chart
                .draw_series(LineSeries::new(vec![a, b], BLACK.stroke_width(2)))
                .map_err(perr)?;
        }
        for &b in &steps.breaks {
            chart
                .draw_series(std::iter::once(Circle::new(
                    (b, y0 + pad * 0.5),
                    3,
                    RED.filled(),
                )))
                .map_err(perr)?;
        }
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{QPoint, QRegion};
    use crate::plan::{PlanOptions, Planner, f64_step_function, plan};

    fn triangle() -> Part {
        let pts = [(0, 0), (10, 0), (3, 4)]
            .iter()
            .map(|&(x, y)| QPoint::from_ints(x, y))
            .collect();
        Part::new(QRegion::simple(pts), None, Some("triangle".into()), None).unwrap()
    }

    #[test]
    fn figures_are_svg_with_native_text_labels() {
        let p = triangle();
        let pl = plan(&p, Action::Push, Planner::Goldberg, &PlanOptions::default()).unwrap();
        let s = part_svg(&p, Some(&pl)).unwrap();
        assert!(
            s.starts_with("<svg") && s.contains("<text") && s.contains("final jaw"),
            "{s}"
        );
        let asf = AngleSteps::from_step_function(&f64_step_function(&p, Action::Push).unwrap());
        let samples = radius_samples(&p, Action::Push, 0.0, TAU, 400);
        let r = radius_svg(&asf, &samples, "radius", None).unwrap();
        assert!(r.contains("<text") && r.contains("contact direction"));
        let t = transfer_svg(&asf, Some(&pl)).unwrap();
        assert!(t.contains("<rect") && t.contains("<text"));
    }
}
