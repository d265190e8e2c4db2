//! Fixture-design search (paper §4.2, §4.5 and Fig. 19): for a nominal part,
//! every valid design (bottom edge, clamp edge, the exact range of clamp
//! heights that immobilise the nominal part), ranked by certified tolerance.
//!
//! For a bottom edge with a contact vertex `v_p` and a clamp edge on the
//! upper right chain, `x₃(H) = p − (H − q)u/w − (w/u)(H − y_p)` is affine in
//! `H` with slope `−(u/w + w/u) < 0`, so the heights with `x₁ < x₃ < x₂`
//! form an open interval, computed exactly ([`height_range`]) and
//! intersected with the clamp edge's height range. Along it the tolerance
//! ε(H) is far from constant — the Fig. 19 observation that a small change
//! of clamp height changes the tolerance a lot — so [`tolerance_curve`]
//! samples it and the ranking certifies the best height of each design.

use serde::Serialize;

use crate::exact::Rational;
use crate::geom::Part;

use super::fixture_frame::Surd;
use super::fixture_model::{FixtureDesign, FixtureError, PlacedDesign};
use super::fixture_radius::{CertifiedRadius, certified_radius, paper_max_eps};

/// The exact open interval of clamp heights on `clamp_edge` (bottom edge
/// `bottom_edge`) at which the nominal part is immobilised, or `None` if
/// the pair is not a valid design at any height (or the interval is empty).
pub fn height_range(part: &Part, bottom_edge: usize, clamp_edge: usize) -> Option<(Surd, Surd)> {
    let n = part.hull.len();
    // Place with a provisional height inside the edge to validate the pair.
    let frame = super::fixture_frame::FixtureFrame::new(part, bottom_edge)?;
    let f = &frame.field;
    let c1 = frame.local_index(clamp_edge);
    let (a, b) = (&frame.vertices[c1], &frame.vertices[(c1 + 1) % n]);
    let mid = f
        .enclosure(
            &f.scale(&f.add(&a.y, &b.y), &Rational::from_frac(1, 2)?),
            64,
        )
        .lo;
    let pd = PlacedDesign::new(
        part,
        &FixtureDesign {
            bottom_edge,
            clamp_edge,
            height: mid,
        },
    )
    .ok()?;
    let v = &pd.frame.vertices;
    let (p, q, r, s) = (&a.x, &a.y, &b.x, &b.y);
    let u = f.sub(p, r);
    let w = f.sub(s, q);
    let uw = f.div(&u, &w)?;
    let wu = f.div(&w, &u)?;
    let slope = f.add(&uw, &wu);
    let base = f.add(&f.add(p, &f.mul(q, &uw)), &f.mul(&v[pd.vp].y, &wu));
    // x₃(H) = base − H·slope; x₃ = X at H = (base − X)/slope.
    let at = |x: &Surd| f.div(&f.sub(&base, x), &slope);
    let h1 = at(&v[0].x)?; // x₃ > x₁ ⟺ H < h1
    let h2 = at(&v[1].x)?; // x₃ < x₂ ⟺ H > h2
    let lo = if f.lt(q, &h2) { h2 } else { q.clone() };
    let hi = if f.lt(&h1, s) { h1 } else { s.clone() };
    f.lt(&lo, &hi).then_some((lo, hi))
}

/// One sample of the tolerance curve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CurvePoint {
    /// Clamp height (exact string).
    pub height: String,
    /// Clamp height (f64).
    pub height_f64: f64,
    /// Paper-style ε at this height.
    pub eps: f64,
}

/// ε(H) at `count` heights strictly inside the valid range (rational
/// heights on a uniform grid, rounded to 2⁻²⁰).
pub fn tolerance_curve(
    part: &Part,
    bottom_edge: usize,
    clamp_edge: usize,
    count: usize,
) -> Vec<CurvePoint> {
    let Some((lo, hi)) = height_range(part, bottom_edge, clamp_edge) else {
        return Vec::new();
    };
    let Some(frame) = super::fixture_frame::FixtureFrame::new(part, bottom_edge) else {
        return Vec::new();
    };
    let f = &frame.field;
    let (lo, hi) = (f.enclosure(&lo, 64).hi, f.enclosure(&hi, 64).lo);
    let mut out = Vec::new();
    let count = count.max(2);
    for i in 1..=count {
        let t = Rational::from_frac(i as i64, (count + 1) as i64).unwrap_or(Rational::ZERO);
        let h = (&lo + &((&hi - &lo) * t)).floor_dyadic(20);
        if h <= lo || h >= hi {
            continue;
        }
        let d = FixtureDesign {
            bottom_edge,
            clamp_edge,
            height: h.clone(),
        };
        if let Ok(pd) = PlacedDesign::new(part, &d) {
            out.push(CurvePoint {
                height: h.to_exact_string(),
                height_f64: h.to_f64(),
                eps: paper_max_eps(&pd).eps,
            });
        }
    }
    out
}

/// One ranked design.
#[derive(Clone, Debug)]
pub struct RankedDesign {
    /// The design at its best sampled height.
    pub design: FixtureDesign,
    /// Valid height range (approximate ends).
    pub range: (f64, f64),
    /// The sampled curve.
    pub curve: Vec<CurvePoint>,
    /// The certified bracket at the best height (or why not certified).
    pub radius: Result<CertifiedRadius, FixtureError>,
}

/// Every valid design of a convex part, ranked by certified `ε_lo`
/// (uncertified last). `samples` heights per design.
pub fn search(part: &Part, samples: usize) -> Result<Vec<RankedDesign>, FixtureError> {
    let n = part.hull.len();
    if part.region.outline.len() != n {
        return Err(FixtureError::NonConvex {
            part: part.label().to_string(),
            outline: part.region.outline.len(),
            hull: n,
        });
    }
    if n < 5 {
        return Err(FixtureError::TooFewVertices { n });
    }
    let mut out = Vec::new();
    for b in 0..n {
        for c in 0..n {
            let Some((lo, hi)) = height_range(part, b, c) else {
                continue;
            };
            let Some(frame) = super::fixture_frame::FixtureFrame::new(part, b) else {
                continue;
            };
            let curve = tolerance_curve(part, b, c, samples);
            let Some(best) = curve.iter().max_by(|x, y| x.eps.total_cmp(&y.eps)) else {
                continue;
            };
            let Ok(height) = Rational::parse(&best.height) else {
                continue;
            };
            let design = FixtureDesign {
                bottom_edge: b,
                clamp_edge: c,
                height,
            };
            let radius = certified_radius(part, &design);
            out.push(RankedDesign {
                design,
                range: (frame.field.approx(&lo), frame.field.approx(&hi)),
                curve,
                radius,
            });
        }
    }
    out.sort_by(|x, y| {
        let ex = x.radius.as_ref().map(|r| r.eps_lo.clone()).ok();
        let ey = y.radius.as_ref().map(|r| r.eps_lo.clone()).ok();
        ey.cmp(&ex)
    });
    Ok(out)
}
