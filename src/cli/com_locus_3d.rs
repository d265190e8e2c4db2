//! `pushproof com-locus PAIR` for a 3D part pair (`inner` and `outer` given
//! as vertex lists): the certified outer polytope, the inner polytope of
//! witness centroids, their volumes and the Hausdorff gap.
//!
//! `-k` picks the standard direction set (6, 14, 26 or 98 directions); other
//! values use the largest standard set not above `k` and say so.

use anyhow::Context;

use pushproof::io::pair3_file::parse_pair3_value;
use pushproof::locus3d::{STANDARD_COUNTS, com_locus_3d, standard_count_at_most};

use crate::Exit;

/// Run the 3D locus on a parsed pair file. Exit 0 on success, 2 on unusable
/// input.
pub fn run(label: &str, v: &serde_json::Value, k: usize, as_json: bool) -> Result<u8, Exit> {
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
    if as_json {
        out!("{}", locus.to_json());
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
    }
    Ok(0)
}

/// `true` when the file's JSON is a 3D pair (for the dispatch in `main.rs`).
pub fn is_3d(v: &serde_json::Value) -> bool {
    pushproof::io::pair3_file::is_3d_pair(v)
}
