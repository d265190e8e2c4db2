//! The `com-locus-approximation` certificate of a computed locus (paper
//! §3.2): the pair, and per direction `u_j` the enclosure `[lo_j, hi_j]` of
//! the largest displacement `m_j` (Theorem 2), the facet bound `h_j`, the
//! witness split value `x_j` and the exact centroid of `P*[x_j]`; the outer
//! and inner polygons (their areas as f64 for humans: the exact inner area
//! can exceed the 4096-bit limit of certificate numbers; the checker
//! recomputes both). The trusted checker
//! ([`crate::check::com_locus`]) re-verifies every item with its own code;
//! [`certify_locus`] runs it before returning.

use serde_json::{Value, json};

use crate::check::{DocumentReport, self_check};
use crate::geom::QRegion;
use crate::io::certificate_file::CERTIFICATE_FORMAT;
use crate::io::number::{approx_json, exact_json, point_json, ring_json};

use super::approximation::ComLocus;
use super::error::LocusError;

/// The certificate kind (the checker's `KIND`).
pub const LOCUS_CERTIFICATE_KIND: &str = "com-locus-approximation";

fn region_json(r: &QRegion) -> Value {
    json!({
        "outline": ring_json(&r.outline),
        "holes": r.holes.iter().map(|h| ring_json(h)).collect::<Vec<_>>(),
    })
}

/// The certificate document of `locus` for the pair `inner ⊆ outer` (not
/// checked; see [`certify_locus`]).
pub fn locus_certificate(inner: &QRegion, outer: &QRegion, locus: &ComLocus) -> Value {
    let facets: Vec<Value> = locus
        .facets
        .iter()
        .map(|f| {
            json!({
                "lo": exact_json(&f.m_enclosure.lo),
                "hi": exact_json(&f.m_enclosure.hi),
                "bound": exact_json(&f.bound),
                "witness_x": exact_json(&f.witness_x),
                "witness_centroid": point_json(&f.witness_centroid),
                "m_f64": f.m.to_f64(),
            })
        })
        .collect();
    json!({
        "format": CERTIFICATE_FORMAT,
        "version": 1,
        "kind": LOCUS_CERTIFICATE_KIND,
        "pair": {"inner": region_json(inner), "outer": region_json(outer)},
        "directions": locus.directions.iter().map(|u| json!([exact_json(u.x()), exact_json(u.y())])).collect::<Vec<_>>(),
        "facets": facets,
        "outer": ring_json(&locus.outer),
        "inner": ring_json(&locus.inner),
        "outer_area_f64": approx_json(&locus.outer_area),
        "inner_area_f64": approx_json(&locus.inner_area),
        "bits": locus.bits,
    })
}

/// The certificate of `locus`, re-verified by the trusted checker; an error
/// if the checker rejects it (a defect: the locus is then not certified).
pub fn certify_locus(
    inner: &QRegion,
    outer: &QRegion,
    locus: &ComLocus,
) -> Result<(Value, DocumentReport), LocusError> {
    let cert = locus_certificate(inner, outer, locus);
    let report =
        self_check(&cert, "locus certificate").map_err(|what| LocusError::Internal { what })?;
    Ok((cert, report))
}
