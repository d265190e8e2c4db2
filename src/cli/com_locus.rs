//! `pushproof com-locus PAIR [-k K] [--exact] [--svg FIG] [-o CERT]`:
//! certified outer and inner approximations of the centre-of-mass locus
//! `COM(P_I, P_E)` of a part with shape variation (2D; Panahi & van der
//! Stappen §3). With `-o` the `com-locus-approximation` certificate is
//! written (re-verified by the trusted checker first); `pushproof check
//! CERT` verifies it again.

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;

use pushproof::geom::{QPoint, QRegion};
use pushproof::io::parse_part_json;
use pushproof::locus::{ComLocus, certify_locus, com_locus};

use crate::{Exit, bad_input, write};

/// Arguments of `com-locus`.
#[derive(Args, Debug)]
pub struct ComLocusArgs {
    /// Part-pair file: `inner` and `outer`, each a part object (`outline`, optional `holes`).
    pub pair: PathBuf,
    /// Number of facet directions (≥ 3).
    #[arg(short, default_value_t = 16)]
    pub k: usize,
    /// Also print every largest displacement m_j exactly: the polynomial it
    /// is a root of and an isolating interval.
    #[arg(long)]
    pub exact: bool,
    /// Write an SVG of P_I, P_E and both approximations here.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Write the `com-locus-approximation` certificate here (check it with `pushproof check`).
    #[arg(short)]
    pub o: Option<PathBuf>,
}

fn load_pair(pair: &Path) -> Result<(QRegion, QRegion), Exit> {
    let label = pair.display().to_string();
    let text = std::fs::read_to_string(pair)
        .with_context(|| format!("reading {label}"))
        .map_err(bad_input)?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("{label}: not JSON"))
        .map_err(bad_input)?;
    let region = |key: &str| -> Result<QRegion, Exit> {
        let obj = v.get(key).ok_or_else(|| {
            Exit(
                2,
                anyhow::anyhow!("{label}: missing `{key}` (a part pair has `inner` and `outer`)"),
            )
        })?;
        let part =
            parse_part_json(&obj.to_string(), &format!("{label}: {key}")).map_err(bad_input)?;
        Ok(part.region)
    };
    Ok((region("inner")?, region("outer")?))
}

/// The exact `m_j` of every facet: polynomial, isolating interval, f64.
fn exact_rows(locus: &ComLocus) -> Vec<serde_json::Value> {
    locus
        .facets
        .iter()
        .map(|f| {
            let (poly, lo, hi) = match f.m.exact() {
                Some(r) => (
                    format!("x - {}", r.to_exact_string()),
                    r.to_exact_string(),
                    r.to_exact_string(),
                ),
                None => (
                    f.m.poly().to_string(),
                    f.m.lo().to_exact_string(),
                    f.m.hi().to_exact_string(),
                ),
            };
            serde_json::json!({
                "direction": [f.dir.x().to_exact_string(), f.dir.y().to_exact_string()],
                "poly": poly,
                "isolating_interval": [lo, hi],
                "approx": f.m.to_f64(),
                "support": f.m.to_f64() / f.dir.x().to_f64().hypot(f.dir.y().to_f64()),
            })
        })
        .collect()
}

/// Run `com-locus`: exit 0 when computed (and certified with `-o`), 2 on unusable input.
pub fn run(args: &ComLocusArgs, as_json: bool) -> Result<u8, Exit> {
    let label = args.pair.display().to_string();
    // A 3D pair (vertex lists of 3-vectors) goes to the 3D locus.
    if let Ok(text) = std::fs::read_to_string(&args.pair)
        && let Ok(v) = serde_json::from_str::<serde_json::Value>(&text)
        && super::com_locus_3d::is_3d(&v)
    {
        if args.exact || args.svg.is_some() {
            return Err(Exit(
                2,
                anyhow::anyhow!(
                    "{label}: a 3D pair is always computed exactly; --exact and --svg are 2D-only (use -o for the com-locus-3d-approximation certificate)"
                ),
            ));
        }
        return super::com_locus_3d::run(&label, &v, args.k, args.o.as_deref(), as_json);
    }
    let (inner, outer) = load_pair(&args.pair)?;
    let locus = com_locus(&inner, &outer, args.k)
        .with_context(|| label.clone())
        .map_err(bad_input)?;
    if let Some(svg) = &args.svg {
        write(svg, &locus_svg(&inner, &outer, &locus))?;
    }
    if let Some(o) = &args.o {
        let (cert, _) = certify_locus(&inner, &outer, &locus)
            .with_context(|| format!("{label}: certifying the locus"))
            .map_err(|e| Exit(1, e))?;
        let mut text = serde_json::to_string_pretty(&cert).unwrap_or_default();
        text.push('\n');
        write(o, &text)?;
    }
    if as_json {
        let mut v = locus.to_json();
        if args.exact {
            v["m_exact"] = serde_json::Value::Array(exact_rows(&locus));
        }
        if let Some(o) = &args.o {
            v["certificate"] = serde_json::Value::String(o.display().to_string());
        }
        out!("{v}");
        return Ok(0);
    }
    out!(
        "{label}: COM(P_I, P_E) with {} facets: outer area {:.6e}, inner area {:.6e}, Hausdorff gap ≤ {:.6e}",
        args.k,
        locus.outer_area.to_f64(),
        locus.inner_area.to_f64(),
        locus.gap.hi.to_f64()
    );
    out!(
        "  outer polygon (certified superset): {} vertices; inner polygon (true centroids of witnesses): {} vertices",
        locus.outer.len(),
        locus.inner.len()
    );
    if args.exact {
        for (j, r) in exact_rows(&locus).iter().enumerate() {
            out!(
                "  m_{j} (u = ({}, {})): root of {} in [{}, {}] ≈ {:.12} (support {:.12} along u/|u|)",
                r["direction"][0].as_str().unwrap_or("?"),
                r["direction"][1].as_str().unwrap_or("?"),
                r["poly"].as_str().unwrap_or("?"),
                r["isolating_interval"][0].as_str().unwrap_or("?"),
                r["isolating_interval"][1].as_str().unwrap_or("?"),
                r["approx"].as_f64().unwrap_or(f64::NAN),
                r["support"].as_f64().unwrap_or(f64::NAN)
            );
        }
    }
    if let Some(o) = &args.o {
        out!(
            "  certificate: {} (checked; re-check with `pushproof check`)",
            o.display()
        );
    }
    Ok(0)
}

/// A plain SVG of the tolerance zone and both locus approximations.
pub fn locus_svg(inner: &QRegion, outer: &QRegion, l: &ComLocus) -> String {
    let pts: Vec<(f64, f64)> = outer
        .outline
        .iter()
        .map(|p| (p.x.to_f64(), p.y.to_f64()))
        .collect();
    let (x0, x1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
        (a.0.min(p.0), a.1.max(p.0))
    });
    let (y0, y1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
        (a.0.min(p.1), a.1.max(p.1))
    });
    let s = 560.0 / (x1 - x0).max(y1 - y0).max(1e-300);
    let tr = |x: f64, y: f64| (20.0 + (x - x0) * s, 20.0 + (y1 - y) * s);
    let poly = |ring: &[QPoint], style: &str| {
        let d: Vec<String> = ring
            .iter()
            .map(|p| {
                let (a, b) = tr(p.x.to_f64(), p.y.to_f64());
                format!("{a:.2},{b:.2}")
            })
            .collect();
        format!("<polygon points=\"{}\" {style}/>\n", d.join(" "))
    };
    let mut body = String::new();
    body += &poly(&outer.outline, "fill=\"#ddd\" stroke=\"#555\"");
    body += &poly(&inner.outline, "fill=\"#fff\" stroke=\"#555\"");
    for h in outer.holes.iter().chain(inner.holes.iter()) {
        body += &poly(h, "fill=\"none\" stroke=\"#555\" stroke-dasharray=\"3,2\"");
    }
    body += &poly(&l.outer, "fill=\"rgba(220,60,60,0.25)\" stroke=\"#c33\"");
    body += &poly(&l.inner, "fill=\"rgba(60,90,220,0.35)\" stroke=\"#33c\"");
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"{h:.0}\">\n{body}<text x=\"20\" y=\"{ty:.0}\" font-size=\"13\">P_E grey, P_I white; COM locus: certified outer (red), inner witnesses (blue)</text>\n</svg>\n",
        h = 70.0 + (y1 - y0) * s,
        ty = 55.0 + (y1 - y0) * s
    )
}
