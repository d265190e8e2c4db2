//! The claim report: `report.md`, `report.html`, `report.json` and the
//! figures (the thin n-gon of Fig. 6 with its radius function, its
//! counterweighted realisation, its transfer function with a plan, and the
//! degenerate triangle of `ecc.sec2.settles-at-local-minimum`).

use std::f64::consts::{PI, TAU};
use std::fmt::Write as _;
use std::io;
use std::path::Path;

use serde_json::json;

use crate::claims::generate::{ThinCom, thin_ngon, thin_ngon_part};
use crate::claims::{Claim, Evidence};
use crate::geom::{Part, QPoint, QRegion};
use crate::mech::Action;
use crate::plan::{AngleSteps, PlanOptions, Planner, f64_step_function, plan};

use super::ReportError;
use super::svg::{part_svg, radius_samples, radius_svg, transfer_svg};

/// A written figure: file name and caption.
struct Figure {
    file: String,
    caption: String,
}

fn write_figure(
    dir: &Path,
    file: &str,
    caption: &str,
    svg: Result<String, ReportError>,
    figs: &mut Vec<Figure>,
    notes: &mut Vec<String>,
) -> io::Result<()> {
    match svg {
        Ok(s) => {
            std::fs::write(dir.join(file), s)?;
            figs.push(Figure {
                file: file.to_string(),
                caption: caption.to_string(),
            });
        }
        Err(e) => notes.push(format!("figure {file} not drawn: {e}")),
    }
    Ok(())
}

fn thin_part(com: ThinCom) -> Result<Part, ReportError> {
    let ng = thin_ngon(16).map_err(|e| ReportError::Input(e.to_string()))?;
    thin_ngon_part(&ng, com).map_err(|e| ReportError::Input(e.to_string()))
}

fn figures(dir: &Path, notes: &mut Vec<String>) -> io::Result<Vec<Figure>> {
    let mut figs = Vec::new();
    match thin_part(ThinCom::ArcCentreOverride) {
        Ok(part) => {
            let pl = plan(
                &part,
                Action::Push,
                Planner::Goldberg,
                &PlanOptions::default(),
            )
            .ok();
            if pl.is_none() {
                notes.push(
                    "no Goldberg push plan for the thin 16-gon; figures drawn without it".into(),
                );
            }
            write_figure(
                dir,
                "fig6-thin-16-gon.svg",
                "Fig. 6: the thin 16-gon (exact integer vertices, centre-of-mass override at the arc centre) with the final jaw of its shortest push plan.",
                part_svg(&part, pl.as_ref()),
                &mut figs,
                notes,
            )?;
            match f64_step_function(&part, Action::Push) {
                Ok(sf) => {
                    let asf = AngleSteps::from_step_function(&sf);
                    let full = radius_samples(&part, Action::Push, 0.0, TAU, 2000);
                    write_figure(
                        dir,
                        "fig6-thin-16-gon-radius.svg",
                        "Radius function of the thin 16-gon over the full circle: breaks (local maxima) dashed red, rests (local minima) blue.",
                        radius_svg(&asf, &full, "thin 16-gon: radius function r(ψ)", None),
                        &mut figs,
                        notes,
                    )?;
                    let (lo, hi) = (PI - 0.6, PI + 0.6);
                    let zoom = radius_samples(&part, Action::Push, lo, hi, 3000);
                    write_figure(
                        dir,
                        "fig6-thin-16-gon-radius-arc.svg",
                        "The same radius function over the arc (ψ ∈ [π − 0.6, π + 0.6]): the 15 maxima of value r at the arc vertices and the 14 minima r·cos(γ_i/2) on the arc edges.",
                        radius_svg(
                            &asf,
                            &zoom,
                            "thin 16-gon: r(ψ) over the arc",
                            Some((lo, hi)),
                        ),
                        &mut figs,
                        notes,
                    )?;
                    write_figure(
                        dir,
                        "fig6-thin-16-gon-transfer.svg",
                        "Push function of the thin 16-gon with the intervals met by each action of the shortest plan shaded.",
                        transfer_svg(&asf, pl.as_ref()),
                        &mut figs,
                        notes,
                    )?;
                }
                Err(e) => notes.push(format!("thin 16-gon f64 step function: {e}")),
            }
        }
        Err(e) => notes.push(format!("thin 16-gon: {e}")),
    }
    match thin_part(ThinCom::Counterweighted) {
        Ok(part) => write_figure(
            dir,
            "fig6-thin-16-gon-counterweighted.svg",
            "A uniform non-convex part with the same hull whose true centroid is exactly the arc centre (circular segment plus a thin counterweight spike).",
            part_svg(&part, None),
            &mut figs,
            notes,
        )?,
        Err(e) => notes.push(format!("counterweighted thin 16-gon: {e}")),
    }
    let tri: Vec<QPoint> = [(0, 0), (3, 0), (-3, 3)]
        .iter()
        .map(|&(x, y)| QPoint::from_ints(x, y))
        .collect();
    match Part::new(
        QRegion::simple(tri),
        None,
        Some("degenerate triangle (COM foot at a vertex)".into()),
        None,
    ) {
        Ok(part) => write_figure(
            dir,
            "sec2-degenerate-triangle.svg",
            "The triangle refuting ecc.sec2.settles-at-local-minimum: its centroid (0, 1) projects onto the bottom edge exactly at the vertex (0, 0).",
            part_svg(&part, None),
            &mut figs,
            notes,
        )?,
        Err(e) => notes.push(format!("degenerate triangle: {e}")),
    }
    for (file, caption, svg) in super::locus_figures::figures() {
        write_figure(dir, &file, &caption, svg, &mut figs, notes)?;
    }
    Ok(figs)
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn html_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

fn summary(results: &[(Claim, Evidence)]) -> String {
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for (_, e) in results {
        match counts.iter_mut().find(|(s, _)| *s == e.status()) {
            Some(c) => c.1 += 1,
            None => counts.push((e.status(), 1)),
        }
    }
    let parts: Vec<String> = counts.iter().map(|(s, n)| format!("{n} {s}")).collect();
    format!("{} claims: {}.", results.len(), parts.join(", "))
}

fn markdown(results: &[(Claim, Evidence)], figs: &[Figure], notes: &[String]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# pushproof claim report\n\n{}\n", summary(results));
    let _ = writeln!(
        md,
        "| id | paper | section | statement | status | detail | test |\n|---|---|---|---|---|---|---|"
    );
    for (c, e) in results {
        let _ = writeln!(
            md,
            "| `{}` | {} | {} | {} | **{}** | {} | `{}` |",
            c.id,
            md_cell(c.paper),
            md_cell(c.section),
            md_cell(c.statement),
            e.status(),
            md_cell(e.detail()),
            c.test
        );
    }
    let refuted: Vec<&(Claim, Evidence)> = results
        .iter()
        .filter(|(_, e)| e.instance().is_some())
        .collect();
    if !refuted.is_empty() {
        let _ = writeln!(md, "\n## Refuting instances\n");
        for (c, e) in refuted {
            let inst = e
                .instance()
                .map(|i| serde_json::to_string_pretty(i).unwrap_or_default())
                .unwrap_or_default();
            let _ = writeln!(md, "### `{}`\n\n```json\n{inst}\n```\n", c.id);
        }
    }
    if !figs.is_empty() {
        let _ = writeln!(md, "\n## Figures\n");
        for f in figs {
            let _ = writeln!(md, "![{}]({})\n\n*{}*\n", f.file, f.file, f.caption);
        }
    }
    if !notes.is_empty() {
        let _ = writeln!(md, "\n## Notes\n");
        for n in notes {
            let _ = writeln!(md, "- {n}");
        }
    }
    md
}

fn html(results: &[(Claim, Evidence)], figs: &[Figure], notes: &[String]) -> String {
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pushproof claim report</title>\n<style>body{{font-family:sans-serif;margin:2em;max-width:90em}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:4px 6px;vertical-align:top;font-size:0.9em}}.refuted{{background:#fdd}}.confirmed-exact,.confirmed-certified{{background:#dfd}}.confirmed-numerical{{background:#ffd}}.not-checkable{{background:#eee}}pre{{background:#f6f6f6;padding:0.5em;overflow-x:auto}}figure{{margin:1em 0}}</style></head><body>\n<h1>pushproof claim report</h1>\n<p>{}</p>",
        html_escape(&summary(results))
    );
    let _ = writeln!(
        h,
        "<table><tr><th>id</th><th>paper</th><th>section</th><th>statement</th><th>status</th><th>detail</th><th>test</th></tr>"
    );
    for (c, e) in results {
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\"><b>{}</b></td><td>{}</td><td><code>{}</code></td></tr>",
            html_escape(c.id),
            html_escape(c.paper),
            html_escape(c.section),
            html_escape(c.statement),
            e.status(),
            e.status(),
            html_escape(e.detail()),
            html_escape(c.test)
        );
    }
    let _ = writeln!(h, "</table>");
    for (c, e) in results {
        if let Some(i) = e.instance() {
            let _ = writeln!(
                h,
                "<h3>Refuting instance: <code>{}</code></h3><pre>{}</pre>",
                html_escape(c.id),
                html_escape(&serde_json::to_string_pretty(i).unwrap_or_default())
            );
        }
    }
    if !figs.is_empty() {
        let _ = writeln!(h, "<h2>Figures</h2>");
        for f in figs {
            let _ = writeln!(
                h,
                "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                html_escape(&f.file),
                html_escape(&f.file),
                html_escape(&f.caption)
            );
        }
    }
    if !notes.is_empty() {
        let _ = writeln!(h, "<h2>Notes</h2><ul>");
        for n in notes {
            let _ = writeln!(h, "<li>{}</li>", html_escape(n));
        }
        let _ = writeln!(h, "</ul>");
    }
    let _ = writeln!(h, "</body></html>");
    h
}

fn json_report(results: &[(Claim, Evidence)]) -> serde_json::Value {
    json!(
        results
            .iter()
            .map(|(c, e)| json!({
                "id": c.id,
                "paper": c.paper,
                "section": c.section,
                "statement": c.statement,
                "kind": c.kind.name(),
                "test": c.test,
                "evidence": e,
            }))
            .collect::<Vec<_>>()
    )
}

/// Write `report.md`, `report.html`, `report.json` and the figures into
/// `dir` (created if missing). A figure that cannot be drawn is listed
/// under "Notes" instead of failing the report.
pub fn write_report(dir: &Path, results: &[(Claim, Evidence)]) -> io::Result<()> {
    write_report_with(dir, results, true)
}

/// [`write_report`], optionally without the figures (`figures = false`).
pub fn write_report_with(
    dir: &Path,
    results: &[(Claim, Evidence)],
    with_figures: bool,
) -> io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut notes = Vec::new();
    let figs = if with_figures {
        figures(dir, &mut notes)?
    } else {
        Vec::new()
    };
    std::fs::write(dir.join("report.md"), markdown(results, &figs, &notes))?;
    std::fs::write(dir.join("report.html"), html(results, &figs, &notes))?;
    let j = serde_json::to_string_pretty(&json_report(results)).map_err(io::Error::other)?;
    std::fs::write(dir.join("report.json"), j)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::claims::{ClaimContext, find_claim};

    #[test]
    fn report_files_and_escaping() {
        let Some(c) = find_claim("ecc.fig5.example-eccentricity") else {
            panic!("claim missing")
        };
        let ev = c.run(&ClaimContext::default());
        let bad = Evidence::Refuted {
            detail: "a <b> | c".into(),
            instance: json!({"x": "<y>"}),
        };
        let results = vec![(c, ev), (c, bad)];
        let dir =
            std::env::temp_dir().join(format!("pushproof-report-test-{}", std::process::id()));
        write_report(&dir, &results).unwrap();
        let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
        assert!(md.contains("| `ecc.fig5.example-eccentricity` |") && md.contains("a <b> \\| c"));
        let h = std::fs::read_to_string(dir.join("report.html")).unwrap();
        assert!(
            h.contains("a &lt;b&gt; | c") && h.contains("fig6-thin-16-gon-radius-arc.svg"),
            "{h}"
        );
        for f in [
            "fig6-thin-16-gon.svg",
            "fig6-thin-16-gon-radius.svg",
            "fig6-thin-16-gon-counterweighted.svg",
            "report.json",
        ] {
            assert!(dir.join(f).exists(), "{f}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
