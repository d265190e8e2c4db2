//! `pushproof com-locus PAIR` for a 3D part pair (`inner` and `outer` given
//! as vertex lists): the certified outer polytope, the inner polytope of
//! witness centroids, their volumes and the Hausdorff gap.
//!
//! With `-o CERT` the `com-locus-3d-approximation` certificate is written
//! (re-verified by the trusted checker first; `pushproof check CERT` verifies
//! it again; exit 1 if the checker rejects it).
//!
//! `-k` picks the standard direction set (6, 14, 26 or 98 directions); other
//! values use the largest standard set not above `k` and say so.

use anyhow::Context;

use pushproof::io::pair3_file::parse_pair3_value;
use std::path::Path;

use pushproof::locus3d::{STANDARD_COUNTS, certify_locus_3d, com_locus_3d, standard_count_at_most};

use crate::{Exit, write};

/// Run the 3D locus on a parsed pair file (writing the certificate to `cert`
/// when given). Exit 0 on success, 1 when the checker rejects the
/// certificate, 2 on unusable input.
pub fn run(
    label: &str,
    v: &serde_json::Value,
    k: usize,
    cert: Option<&Path>,
    as_json: bool,
) -> Result<u8, Exit> {
    let parsed = parse_pair3_value(v, label).map_err(|e| Exit(2, e.into()))?;
    for n in &parsed.notes {
        eprintln!("{n}");
    }
    let kk = if STANDARD_COUNTS.contains(&k) {
        k
    } else {
        let c = standard_count_at_most(k);
        eprintln!(
            "note: 3D uses the standard direction sets {STANDARD_COUNTS:?}; using {c} directions for -k {k}"
        );
        c
    };
    let locus = com_locus_3d(&parsed.pair, kk)
        .with_context(|| label.to_string())
        .map_err(|e| Exit(2, e))?;
    if let Some(o) = cert {
        let (doc, _) = certify_locus_3d(&parsed.pair, &locus)
            .with_context(|| format!("{label}: certifying the 3D locus"))
            .map_err(|e| Exit(1, e))?;
        let mut text = serde_json::to_string_pretty(&doc).unwrap_or_default();
        text.push('\n');
        write(o, &text)?;
    }
    if as_json {
        let mut j = locus.to_json();
        if let Some(o) = cert {
            j["certificate"] = serde_json::Value::String(o.display().to_string());
        }
        out!("{j}");
    } else {
        out!(
            "{label}: COM(P_I, P_E) in 3D with {kk} facets: outer volume {:.6e}, inner volume {:.6e}, Hausdorff gap ≤ {:.6e}",
            locus.outer_volume.to_f64(),
            locus.inner_volume.to_f64(),
            locus.gap.hi.to_f64()
        );
        out!(
            "  outer polytope (certified superset): {} vertices, {} faces; inner polytope (true centroids of witnesses): {} points",
            locus.outer.vertices().len(),
            locus.outer.faces().len(),
            locus.inner_points.len()
        );
        if let Some(o) = cert {
            out!(
                "  certificate ({}) written to {} and accepted by the trusted checker",
                pushproof::locus3d::LOCUS_3D_CERTIFICATE_KIND,
                o.display()
            );
        }
    }
    Ok(0)
}

/// `true` when the file's JSON is a 3D pair (for the dispatch in `main.rs`).
pub fn is_3d(v: &serde_json::Value) -> bool {
    pushproof::io::pair3_file::is_3d_pair(v)
}
