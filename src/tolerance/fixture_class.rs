//! The box tolerance class `Δ(P, ε)` of paper §4.1 in the frame of the bottom
//! edge `v₁v₂`, with the restrictions of §4.2.
//!
//! **Definition.** `P' ∈ Δ(P, ε)` iff `P'` can be placed with the midpoint
//! `c'` of its edge `v'₁v'₂` at the origin `c`, that edge on the x-axis, and
//! every vertex `v'_i` in the axis-parallel square of half-side `ε` about
//! `v_i` (so `v'₁ = (−a', 0)`, `v'₂ = (a', 0)` with `|a' − a| ≤ ε`, `a` half
//! the nominal edge length). The paper says "a square of size ε"; we read
//! ε as the half-side (the tables call it a *radius*), i.e. the square is
//! `[v − ε, v + ε]²` of side `2ε`. Members are strictly convex polygons
//! with the same number of vertices (the §4 analysis is for convex parts).
//! Membership is tested exactly in `O(n)` ([`FixtureClass::member`]).
//!
//! **Restrictions (§4.2).** The paper restricts the zone so that the
//! contact vertex `v_p` cannot change and assumes `v₁, v₂, v_p, v_c1, v_c2`
//! distinct; a valid design must also keep the clamp on the same edge. For
//! boxes of half-side ε these hold for every member iff `ε` is below
//! [`restriction_limit`]: `v_p` stays the unique leftmost vertex
//! (`ε < (x_w − x_p)/2` for every other vertex `w`) and above the bottom
//! (`ε < y_p`), the clamp edge keeps `H` strictly inside its height range
//! (`ε < H − y_c1`, `ε < y_c2 − H`) and keeps its outward normal in the
//! open first quadrant (`ε < (x_c1 − x_c2)/2`).

use crate::split_mix::SplitMix64;
use std::cmp::Ordering;

use crate::exact::{RInterval, Rational, Sign};
use crate::geom::{Point, Scalar};

use super::fixture_frame::{SPoint, Surd};
use super::fixture_model::PlacedDesign;

/// Bits of the rational enclosures of the nominal fixture-frame coordinates.
pub const ENCLOSURE_BITS: u32 = 64;

/// Which §4.2 restriction binds first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Restriction {
    /// Vertex `w` (fixture index) could become leftmost instead of `v_p`.
    ContactVertex(usize),
    /// `v_p` could reach the bottom arm.
    ContactAboveBottom,
    /// The clamp edge's lower end could reach the clamp height.
    ClampEdgeLower,
    /// The clamp edge's upper end could reach the clamp height.
    ClampEdgeUpper,
    /// The clamp edge could turn vertical (normal leaves the first quadrant).
    ClampEdgeNormal,
}

impl Restriction {
    /// Short description.
    pub fn describe(&self) -> String {
        match self {
            Restriction::ContactVertex(w) => {
                format!("fixture vertex {w} could become the leftmost vertex instead of v_p")
            }
            Restriction::ContactAboveBottom => "v_p could reach the bottom arm".into(),
            Restriction::ClampEdgeLower => {
                "the clamp edge's lower end could reach the clamp height".into()
            }
            Restriction::ClampEdgeUpper => {
                "the clamp edge's upper end could reach the clamp height".into()
            }
            Restriction::ClampEdgeNormal => "the clamp edge could turn vertical".into(),
        }
    }
}

/// The supremum of ε for which every box member satisfies the §4.2
/// restrictions (strict: they hold for all ε below it), exactly, with the
/// binding restriction.
pub fn restriction_limit(pd: &PlacedDesign) -> (Surd, Restriction) {
    let f = &pd.frame.field;
    let v = &pd.frame.vertices;
    let half = Rational::from_frac(1, 2).unwrap_or(Rational::ONE);
    let (c1, c2) = (&v[pd.vc1], &v[(pd.vc1 + 1) % v.len()]);
    let mut cands: Vec<(Surd, Restriction)> = vec![
        (f.sub(&pd.height, &c1.y), Restriction::ClampEdgeLower),
        (f.sub(&c2.y, &pd.height), Restriction::ClampEdgeUpper),
        (
            f.scale(&f.sub(&c1.x, &c2.x), &half),
            Restriction::ClampEdgeNormal,
        ),
        (v[pd.vp].y.clone(), Restriction::ContactAboveBottom),
    ];
    for (w, p) in v.iter().enumerate() {
        if w != pd.vp {
            cands.push((
                f.scale(&f.sub(&p.x, &v[pd.vp].x), &half),
                Restriction::ContactVertex(w),
            ));
        }
    }
    let mut best = cands.swap_remove(0);
    for c in cands {
        if f.lt(&c.0, &best.0) {
            best = c;
        }
    }
    best
}

/// Why a candidate is not a member.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum NotMember {
    /// Wrong number of vertices.
    VertexCount(usize),
    /// The bottom edge is not `(−a', 0)–(a', 0)`.
    BottomEdge,
    /// Vertex `i` lies outside its box.
    OutsideBox(usize),
    /// Not strictly convex counter-clockwise (at vertex `i`).
    NotConvex(usize),
}

/// `Δ(P, ε)` for one placed design.
#[derive(Clone, Debug)]
pub struct FixtureClass {
    /// The design.
    pub placed: PlacedDesign,
    /// `ε` (half-side of the squares).
    pub eps: Rational,
    /// Rational enclosures of the nominal coordinates (x, y) per fixture vertex.
    pub nominal: Vec<(RInterval, RInterval)>,
}

impl FixtureClass {
    /// The class; `None` unless `ε > 0`.
    pub fn new(placed: &PlacedDesign, eps: Rational) -> Option<FixtureClass> {
        if eps.sign() != Sign::Positive {
            return None;
        }
        let f = &placed.frame.field;
        let nominal = placed
            .frame
            .vertices
            .iter()
            .map(|p| {
                (
                    f.enclosure(&p.x, ENCLOSURE_BITS),
                    f.enclosure(&p.y, ENCLOSURE_BITS),
                )
            })
            .collect();
        Some(FixtureClass {
            placed: placed.clone(),
            eps,
            nominal,
        })
    }

    fn in_range(&self, nominal: &Surd, x: &Rational) -> bool {
        let f = &self.placed.frame.field;
        let d = f.sub(&Surd::rational(x.clone()), nominal);
        let e = Surd::rational(self.eps.clone());
        f.le(&f.neg(&e), &d) && f.le(&d, &e)
    }

    /// The exact `O(n)` membership test of a rational polygon given in the
    /// fixture frame (vertex 0 = `v'₁`, counter-clockwise).
    pub fn member(&self, cand: &[Point<Rational>]) -> Result<(), NotMember> {
        let v = &self.placed.frame.vertices;
        let n = v.len();
        if cand.len() != n {
            return Err(NotMember::VertexCount(cand.len()));
        }
        if !cand[0].y.is_zero() || !cand[1].y.is_zero() || cand[0].x != -&cand[1].x {
            return Err(NotMember::BottomEdge);
        }
        for i in 0..n {
            if !self.in_range(&v[i].x, &cand[i].x) || !self.in_range(&v[i].y, &cand[i].y) {
                return Err(NotMember::OutsideBox(i));
            }
        }
        for i in 0..n {
            let (a, b, c) = (&cand[i], &cand[(i + 1) % n], &cand[(i + 2) % n]);
            if Rational::orient2d(a, b, c) != crate::exact::Orientation::CounterClockwise {
                return Err(NotMember::NotConvex((i + 1) % n));
            }
        }
        Ok(())
    }

    /// Sample a polygon with every vertex uniform in its square of
    /// half-side `scale·ε` (the bottom half-length `a'` uniform in
    /// `[a − scale·ε, a + scale·ε]`), as exact dyadic-offset rationals;
    /// non-convex draws are redrawn (at most 64 times, then `None`).
    pub fn sample(&self, scale: &Rational, rng: &mut SplitMix64) -> Option<Vec<Point<Rational>>> {
        let r = &self.eps * scale;
        let n = self.nominal.len();
        let a_enc = {
            let x1 = &self.nominal[1].0;
            x1.clone()
        };
        for _ in 0..64 {
            let a = uniform(rng, &a_enc.hi, &a_enc.lo, &r);
            let mut out = Vec::with_capacity(n);
            out.push(Point::new(-&a, Rational::ZERO));
            out.push(Point::new(a, Rational::ZERO));
            for (ex, ey) in &self.nominal[2..] {
                out.push(Point::new(
                    uniform(rng, &ex.hi, &ex.lo, &r),
                    uniform(rng, &ey.hi, &ey.lo, &r),
                ));
            }
            let convex = (0..n).all(|i| {
                Rational::orient2d(&out[i], &out[(i + 1) % n], &out[(i + 2) % n])
                    == crate::exact::Orientation::CounterClockwise
            });
            if convex {
                return Some(out);
            }
        }
        None
    }
}

/// Uniform in `[hi_enc − r, lo_enc + r]` (inside the true `[x − r, x + r]`
/// because `lo_enc ≤ x ≤ hi_enc`), on a grid of `2^32` steps.
fn uniform(rng: &mut SplitMix64, hi_enc: &Rational, lo_enc: &Rational, r: &Rational) -> Rational {
    let lo = hi_enc - r;
    let hi = lo_enc + r;
    let t = Rational::from_dyadic((rng.next_u64() >> 32) as i64, -32);
    if hi.cmp(&lo) == Ordering::Less {
        return lo;
    }
    &lo + &((&hi - &lo) * t)
}

/// Rational polygon → surd points.
pub fn to_surd(v: &[Point<Rational>]) -> Vec<SPoint> {
    super::fixture_model::rational_points(v)
}
