//! The `com-locus-3d-approximation` certificate of a computed 3D locus
//! (paper §3.2 with `d = 3`; format in `docs/com-locus-3d-certificate.md`):
//! the pair as vertex lists (the hull vertices), and per direction `u_j` the
//! bracket `[lo_j, hi_j]` of the largest displacement `m_j` (Theorem 2) with
//! the signs of the monotone `F(x) = ∫_{P*[x]} (⟨u_j, p⟩ − x)` at its ends
//! (Lemma 1: the local hint), the facet bound `h_j`, the witness split
//! `x_j` and the exact centroid of the instance `P*[x_j]`; the precision
//! `bits` and the largest facet slack `max_j (h_j − ⟨u_j, c_j⟩)` (rounded up
//! to a multiple of `2^-bits`). The trusted checker
//! ([`crate::check::com_locus_3d`]) re-verifies every item with its own hull
//! and clipping code; [`certify_locus_3d`] runs it before returning.

use serde_json::{Value, json};

use crate::check::com_locus_3d::{KIND, sign_name};
use crate::check::{DocumentReport, self_check};
use crate::exact::Rational;
use crate::geom3::QPoint3;
use crate::io::certificate_file::CERTIFICATE_FORMAT;
use crate::io::number::exact_json;

use super::approximation::ComLocus3;
use super::error::Locus3dError;
use super::minmax::MinmaxEval3;
use super::pair::TolerancePair3;

/// The certificate kind (the checker's `KIND`).
pub const LOCUS_3D_CERTIFICATE_KIND: &str = KIND;

fn p3(p: &QPoint3) -> Value {
    json!([exact_json(&p.x), exact_json(&p.y), exact_json(&p.z)])
}

/// The certificate document of `locus` for `pair` (not checked; see
/// [`certify_locus_3d`]).
pub fn locus_3d_certificate(
    pair: &TolerancePair3,
    locus: &ComLocus3,
) -> Result<Value, Locus3dError> {
    let mut slack = Rational::ZERO;
    let mut facets = Vec::with_capacity(locus.facets.len());
    for f in &locus.facets {
        let ev = MinmaxEval3::new(pair, &f.dir)?;
        let (lo, hi) = (&f.m_enclosure.lo, &f.m_enclosure.hi);
        slack = Rational::max(&slack, &(&f.bound - &f.dir.dot(&f.witness_centroid)));
        facets.push(json!({
            "lo": exact_json(lo),
            "hi": exact_json(hi),
            "sign_f_lo": sign_name(ev.f_at(lo).sign()),
            "sign_f_hi": sign_name(ev.f_at(hi).sign()),
            "bound": exact_json(&f.bound),
            "witness_x": exact_json(&f.witness_x),
            "witness_centroid": p3(&f.witness_centroid),
        }));
    }
    Ok(json!({
        "format": CERTIFICATE_FORMAT,
        "version": 1,
        "kind": KIND,
        "pair": {
            "inner": pair.inner().vertices().iter().map(p3).collect::<Vec<_>>(),
            "outer": pair.outer().vertices().iter().map(p3).collect::<Vec<_>>(),
        },
        "directions": locus.facets.iter().map(|f| p3(&f.dir)).collect::<Vec<_>>(),
        "facets": facets,
        "bits": locus.bits,
        "facet_slack": exact_json(&slack.ceil_dyadic(locus.bits)),
    }))
}

/// The certificate of `locus`, re-verified by the trusted checker; an error
/// if the checker rejects it (a defect: the locus is then not certified).
pub fn certify_locus_3d(
    pair: &TolerancePair3,
    locus: &ComLocus3,
) -> Result<(Value, DocumentReport), Locus3dError> {
    let cert = locus_3d_certificate(pair, locus)?;
    let report = self_check(&cert, "3D locus certificate")
        .map_err(|what| Locus3dError::Internal { what })?;
    Ok((cert, report))
}
