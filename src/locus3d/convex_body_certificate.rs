//! The `convex-polytope-3d` certificate of one exact convex polytope (paper
//! §4.3: Lemma 3 with `d = 3`, the chord ratio of Lemma 4's proof, Lemma 4
//! with `d = 3`): the vertices and faces (planes and counter-clockwise
//! cycles), the exact volume and centroid, and the section the claim needs —
//! `steiner` (certified enclosures of `S`, `M = 2πw`, `w` and, per `ε`, of
//! the formula and of the decomposition of `P ⊕ B(ε)`), `chord` (the exact
//! maximal chord ratio through the centroid with a direction attaining it
//! and its exits, the chord length enclosed) or `distance` (the exact `δ²`
//! with a diametral pair, the farthest vertex from the centroid, the exact
//! ratio `max |v − c|²/δ²` and an enclosure of its root). The values come
//! from [`crate::geom3`]; the trusted checker
//! ([`crate::check::convex_polytope_3d`]) re-derives every one with its own
//! code, and [`certify_convex_polytope`] runs it before returning.
//!
//! Stated enclosures are the producer's enclosures at `bits`, widened by
//! `2^-bits·(1 + |·|)` on each side and rounded outward to multiples of
//! `2^-bits` (so they contain the checker's narrower recomputation).

use serde_json::{Value, json};

use crate::check::convex_polytope_3d::{CLAIM_SECTIONS, KIND};
use crate::check::{DocumentReport, self_check};
use crate::exact::{RInterval, Rational, enclosure};
use crate::geom3::chord::{max_chord_ratio, ray_exit};
use crate::geom3::parallel_body::parallel_body_volume;
use crate::geom3::steiner::{steiner_coefficients, steiner_volume};
use crate::geom3::{ConvexPolytope, QPoint3};
use crate::io::certificate_file::CERTIFICATE_FORMAT;
use crate::io::number::exact_json;

use super::error::Locus3dError;

/// The certificate kind (the checker's `KIND`).
pub const CONVEX_POLYTOPE_3D_KIND: &str = KIND;

fn p3(p: &QPoint3) -> Value {
    json!([exact_json(&p.x), exact_json(&p.y), exact_json(&p.z)])
}

/// `r` widened by `2^-bits·(1 + |r|)` each side, rounded out to `2^-bits`.
fn padded(r: &RInterval, bits: u32) -> Value {
    let e = Rational::pow2(-(bits as i32)) * (Rational::ONE + r.mag());
    let w = RInterval {
        lo: &r.lo - &e,
        hi: &r.hi + &e,
    }
    .round_out(bits);
    json!([exact_json(&w.lo), exact_json(&w.hi)])
}

fn steiner_section(p: &ConvexPolytope, eps: &[Rational], bits: u32) -> Value {
    let c = steiner_coefficients(p, bits);
    let cases: Vec<Value> = eps
        .iter()
        .map(|e| {
            json!({
                "eps": exact_json(e),
                "formula": padded(&steiner_volume(&c, e, bits), bits),
                "decomposition": padded(&parallel_body_volume(p, e, bits).total, bits),
            })
        })
        .collect();
    json!({
        "surface": padded(&c.surface, bits),
        "mean_curvature": padded(&c.mean_curvature, bits),
        "mean_width": padded(&c.mean_width, bits),
        "cases": cases,
    })
}

fn chord_section(p: &ConvexPolytope, bits: u32) -> Result<Value, Locus3dError> {
    let r = max_chord_ratio(p);
    let c = p.centroid();
    let d = &r.direction;
    let (Some(a), Some(b)) = (ray_exit(p, c, d), ray_exit(p, c, &d.neg())) else {
        return Err(Locus3dError::Internal {
            what: "a ray from the centroid does not leave the polytope".into(),
        });
    };
    let len = enclosure::sqrt(&d.norm2(), bits)
        .map(|n| n.scale(&(&a + &b)))
        .ok_or_else(|| Locus3dError::Internal {
            what: "√ of a squared length".into(),
        })?;
    Ok(json!({
        "max_ratio": exact_json(&r.ratio),
        "direction": p3(d),
        "rho_plus": exact_json(&a),
        "rho_minus": exact_json(&b),
        "length": padded(&len, bits),
        "attains_bound": r.ratio == Rational::from_frac(3, 4).unwrap_or(Rational::ONE),
    }))
}

fn distance_section(p: &ConvexPolytope, bits: u32) -> Result<Value, Locus3dError> {
    let v = p.vertices();
    let mut best = (Rational::ZERO, 0usize, 0usize);
    for (i, a) in v.iter().enumerate() {
        for (j, b) in v.iter().enumerate().skip(i + 1) {
            let d = a.dist2(b);
            if d > best.0 {
                best = (d, i, j);
            }
        }
    }
    let c = p.centroid();
    let (k, far2) = v
        .iter()
        .enumerate()
        .map(|(k, x)| (k, x.dist2(c)))
        .max_by(|x, y| x.1.cmp(&y.1))
        .ok_or_else(|| Locus3dError::Internal {
            what: "a polytope without vertices".into(),
        })?;
    let inv = best.0.recip().ok_or_else(|| Locus3dError::Internal {
        what: "zero diameter".into(),
    })?;
    let ratio2 = &far2 * &inv;
    let ratio = enclosure::sqrt(&ratio2, bits).ok_or_else(|| Locus3dError::Internal {
        what: "√ of a negative ratio".into(),
    })?;
    Ok(json!({
        "diameter2": exact_json(&best.0),
        "diameter_pair": [best.1, best.2],
        "farthest_vertex": k,
        "max_dist2": exact_json(&far2),
        "ratio2": exact_json(&ratio2),
        "ratio": padded(&ratio, bits),
    }))
}

/// The certificate document of `claim` (one of the checker's
/// [`CLAIM_SECTIONS`]) on `p` (not checked; see [`certify_convex_polytope`]).
/// `eps` are the Steiner cases (used by the Lemma 3 claim only).
pub fn convex_polytope_certificate(
    p: &ConvexPolytope,
    name: &str,
    claim: &str,
    eps: &[Rational],
    bits: u32,
) -> Result<Value, Locus3dError> {
    let section = CLAIM_SECTIONS
        .iter()
        .find(|(c, _)| *c == claim)
        .map(|(_, s)| *s)
        .ok_or_else(|| Locus3dError::Internal {
            what: format!("{claim} is not a claim of the {KIND} certificate"),
        })?;
    let faces: Vec<Value> = p
        .faces()
        .iter()
        .map(|f| {
            json!({
                "vertices": f.vertices,
                "normal": p3(&f.normal),
                "offset": exact_json(&f.offset),
            })
        })
        .collect();
    let mut doc = json!({
        "format": CERTIFICATE_FORMAT,
        "version": 1,
        "kind": KIND,
        "claim": claim,
        "bits": bits,
        "polytope": {
            "name": name,
            "vertices": p.vertices().iter().map(p3).collect::<Vec<_>>(),
            "faces": faces,
            "volume": exact_json(p.volume()),
            "centroid": p3(p.centroid()),
        },
    });
    doc[section] = match section {
        "steiner" => steiner_section(p, eps, bits),
        "chord" => chord_section(p, bits)?,
        _ => distance_section(p, bits)?,
    };
    Ok(doc)
}

/// [`convex_polytope_certificate`], re-verified by the trusted checker; an
/// error if the checker rejects it (a defect: the facts are then not
/// certified).
pub fn certify_convex_polytope(
    p: &ConvexPolytope,
    name: &str,
    claim: &str,
    eps: &[Rational],
    bits: u32,
) -> Result<(Value, DocumentReport), Locus3dError> {
    let cert = convex_polytope_certificate(p, name, claim, eps, bits)?;
    let report = self_check(&cert, "convex-polytope certificate")
        .map_err(|what| Locus3dError::Internal { what })?;
    Ok((cert, report))
}
