//! Figures of the centre-of-mass locus paper's §3.2/§4 (2D): Fig. 3 (the
//! 4-, 8-, 16- and 64-facet outer approximations of `COM(P_I, P_E)` with
//! their inner polygons) and the pair it is computed for. f64 coordinates,
//! for humans only; every decision is made by the exact claims.

use plotters::prelude::*;

use crate::locus::ComLocus;
use crate::locus::figure3::{FIG3_K, fig3_loci, fig3_pair};

use super::ReportError;

fn perr(e: impl std::fmt::Display) -> ReportError {
    ReportError::Plot(e.to_string())
}

const ZONE: RGBAColor = RGBAColor(200, 200, 200, 0.6);
const OUTER: RGBAColor = RGBAColor(40, 90, 200, 1.0);
const INNER: RGBAColor = RGBAColor(200, 40, 40, 1.0);

fn closed(pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut c = pts.to_vec();
    if let Some(&f) = pts.first() {
        c.push(f);
    }
    c
}

fn approx(poly: &[crate::geom::QPoint]) -> Vec<(f64, f64)> {
    poly.iter().map(|p| (p.x.to_f64(), p.y.to_f64())).collect()
}

/// Bounding box of the coarsest outer polygon, padded, square.
fn view(loci: &[ComLocus]) -> (f64, f64, f64, f64) {
    let pts = loci.first().map(|l| approx(&l.outer)).unwrap_or_default();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let s = (x1 - x0).max(y1 - y0).max(1e-9) * 0.56;
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    (cx - s, cx + s, cy - s, cy + s)
}

/// Fig. 3: four panels (k = 4, 8, 16, 64), each with the certified outer
/// polygon (blue) and the inner polygon of witness centroids (red), on a
/// common zoom around the locus.
pub fn fig3_svg(loci: &[ComLocus]) -> Result<String, ReportError> {
    if loci.len() != FIG3_K.len() {
        return Err(ReportError::Input("Fig. 3 needs the four loci".into()));
    }
    let (x0, x1, y0, y1) = view(loci);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (900, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let root = root
            .titled(
                "Fig. 3: outer approximations of COM(P_I, P_E) (blue) and inner polygons (red)",
                ("sans-serif", 18),
            )
            .map_err(perr)?;
        let panels = root.split_evenly((2, 2));
        for ((area, locus), k) in panels.iter().zip(loci).zip(FIG3_K) {
            let title = format!(
                "({}) k = {k}: gap ≤ {:.2e}",
                ["a", "b", "c", "d"][FIG3_K.iter().position(|&x| x == k).unwrap_or(0)],
                locus.gap.hi.to_f64()
            );
            let mut chart = ChartBuilder::on(area)
                .caption(title, ("sans-serif", 15))
                .margin(12)
                .x_label_area_size(24)
                .y_label_area_size(36)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .light_line_style(WHITE)
                .x_labels(5)
                .y_labels(5)
                .draw()
                .map_err(perr)?;
            let outer = approx(&locus.outer);
            chart
                .draw_series(std::iter::once(Polygon::new(
                    outer.clone(),
                    OUTER.mix(0.12).filled(),
                )))
                .map_err(perr)?;
            chart
                .draw_series(LineSeries::new(closed(&outer), OUTER.stroke_width(2)))
                .map_err(perr)?;
            let inner = approx(&locus.inner);
            chart
                .draw_series(LineSeries::new(closed(&inner), INNER.stroke_width(1)))
                .map_err(perr)?;
            chart
                .draw_series(inner.iter().map(|&p| Circle::new(p, 2, INNER.filled())))
                .map_err(perr)?;
        }
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

/// The pair of Fig. 3 (tolerance zone grey, `P_I` white) with the 64-facet
/// outer polygon.
pub fn fig3_pair_svg(locus: &ComLocus) -> Result<String, ReportError> {
    let (inner, outer) = fig3_pair();
    let (pi, pe) = (approx(&inner.outline), approx(&outer.outline));
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (720, 640)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Fig. 3 pair: P_E (grey zone), P_I (white), COM(P_I, P_E) ⊆ 64-facet outer polygon (blue)",
                ("sans-serif", 15),
            )
            .margin(16)
            .x_label_area_size(24)
            .y_label_area_size(30)
            .build_cartesian_2d(-1.0f64..12.0, -1.0f64..10.0)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .light_line_style(WHITE)
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(Polygon::new(pe.clone(), ZONE.filled())))
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(Polygon::new(pi.clone(), WHITE.filled())))
            .map_err(perr)?;
        for ring in [&pe, &pi] {
            chart
                .draw_series(LineSeries::new(closed(ring), BLACK.stroke_width(1)))
                .map_err(perr)?;
        }
        let o = approx(&locus.outer);
        chart
            .draw_series(std::iter::once(Polygon::new(o.clone(), OUTER.filled())))
            .map_err(perr)?;
        root.present().map_err(perr)?;
    }
    Ok(buf)
}

/// The report's locus figures: `(file, caption, svg)`.
pub fn figures() -> Vec<(String, String, Result<String, ReportError>)> {
    let loci = match fig3_loci() {
        Ok(l) => l,
        Err(e) => {
            let err = || Err(ReportError::Input(e.to_string()));
            return vec![
                ("fig3-com-locus.svg".into(), String::new(), err()),
                ("fig3-pair.svg".into(), String::new(), err()),
            ];
        }
    };
    let pair = loci
        .last()
        .map(fig3_pair_svg)
        .unwrap_or_else(|| Err(ReportError::Input("no 64-facet locus".into())));
    vec![
        (
            "fig3-com-locus.svg".into(),
            "Fig. 3 (locus.fig3): certified outer approximations of COM(P_I, P_E) with 4, 8, 16, 64 facets (blue) and the inner polygons of witness centroids P*[m_j] (red, true points of the set); the gap shrinks and each outer polygon contains the next finer inner one.".into(),
            fig3_svg(&loci),
        ),
        (
            "fig3-pair.svg".into(),
            "The pair of Fig. 3: P_I (white) inside P_E (grey tolerance zone); the small blue polygon is the 64-facet outer approximation of COM(P_I, P_E).".into(),
            pair,
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fig3_figures_are_drawn() {
        let figs = figures();
        assert_eq!(figs.len(), 2);
        for (file, caption, svg) in figs {
            let svg = svg.unwrap_or_else(|e| panic!("{file}: {e}"));
            assert!(svg.starts_with("<svg") && !caption.is_empty());
        }
    }
}
