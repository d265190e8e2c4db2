//! The right-angle fixel + clamp of paper §4 (after Wentink, van der Stappen
//! and Overmars): the design, the loading procedure, the printed
//! immobilisation condition, and an independent exact immobilisation test.
//!
//! **Loading (§4.2).** The part is put with its bottom edge `v₁v₂` on the
//! horizontal arm (`y = 0`), shifted left until it touches the vertical arm
//! (at its leftmost vertex `v_p`), and the clamp, at height `H`, is shifted
//! horizontally from the right until it touches the part (on the edge of the
//! right chain that crosses `y = H`, the *clamp edge* `v_c1 v_c2`).
//!
//! **Printed condition (§4).** With `f₁`, `f₂` the points where the vertical
//! lines through `v₁`, `v₂` meet the horizontal line through `v_p`, the part
//! is immobilised iff "the normal of the clamp edge at the clamp contact
//! point intersects the fixturing segment `f₁f₂`" ([`printed_condition`]).
//!
//! **The truth ([`immobilised`]).** Contacts are frictionless points: `v₁`
//! and `v₂` pushed up by the horizontal arm, `v_p` pushed right by the
//! vertical arm, the clamp point pushed along the inward normal of the clamp
//! edge. The part is (first-order) immobilised iff the contact wrenches
//! `(n, p × n)` positively span `ℝ³`. The test decides this exactly with the
//! polar method: the wrenches fail to positively span iff they have rank < 3
//! or some plane through two of them leaves all of them on one closed side.
//! It shares no code with the printed condition.
//!
//! **Why the two agree exactly when the clamp edge faces up.** Normalise the
//! clamp force to `λ₄ = 1`, outward clamp-edge normal `(n_x, n_y)`, contact
//! `(x_c, H)`. Force balance gives `λ₃ = n_x` (vertical arm) and
//! `λ₁ + λ₂ = n_y` (bottom); moment balance gives
//! `λ₁x₁ + λ₂x₂ = n_y x₃` with `x₃ = x_c − (n_x/n_y)(H − y_p)`, the abscissa
//! where the normal line meets `y = y_p`. So `λ₁ = n_y(x₂ − x₃)/(x₂ − x₁)`,
//! `λ₂ = n_y(x₃ − x₁)/(x₂ − x₁)`, and the null vector is strictly positive iff
//! `n_x > 0`, `n_y > 0` and `x₁ < x₃ < x₂` ([`corrected_condition`]). The
//! printed condition drops `n_y > 0` (a clamp on a downward-facing edge of
//! the lower right chain lifts the part straight up) and counts the closed
//! segment. Claim `tol.fixture.model` registers both differences.

use std::cmp::Ordering;

use crate::exact::{Rational, Sign};
use crate::geom::{Part, Point};

use super::fixture_frame::{FixtureFrame, SPoint, Surd, SurdField};

/// A fixture design (§4.2): the bottom edge on the horizontal arm, the edge
/// the clamp is meant to touch, and the clamp height. Edge `i` is
/// `hull[i] → hull[i+1]` of the part's convex hull (counter-clockwise from
/// the lexicographically smallest vertex, as in `Part::hull`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FixtureDesign {
    /// Hull edge index of `v₁v₂`.
    pub bottom_edge: usize,
    /// Hull edge index of `v_c1 v_c2`.
    pub clamp_edge: usize,
    /// Clamp height `H` above the horizontal arm.
    pub height: Rational,
}

/// Why a part and design cannot be analysed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FixtureError {
    /// The part outline is not strictly convex.
    #[error(
        "part '{part}' is not strictly convex (outline has {outline} vertices, convex hull {hull}); §4 fixturing needs a convex polygon: use its convex hull or a convex part"
    )]
    NonConvex {
        /// Part label.
        part: String,
        /// Outline vertex count.
        outline: usize,
        /// Hull vertex count.
        hull: usize,
    },
    /// An edge index is out of range.
    #[error("{field} = {index} is out of range: the part has {n} hull edges (0…{max})", max = n - 1)]
    EdgeOutOfRange {
        /// `bottom_edge` or `clamp_edge`.
        field: &'static str,
        /// The index given.
        index: usize,
        /// Number of edges.
        n: usize,
    },
    /// The clamp height does not lie strictly inside the clamp edge's height range.
    #[error(
        "height = {height} is outside clamp edge {clamp_edge}: with bottom edge {bottom_edge} down, that edge spans heights ({lo:.6}, {hi:.6}) (exclusive); pick a height strictly inside, or another clamp edge"
    )]
    HeightOutsideEdge {
        /// The height given.
        height: String,
        /// Bottom edge.
        bottom_edge: usize,
        /// Clamp edge.
        clamp_edge: usize,
        /// Lower end (approximate, for the message).
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// The clamp edge is not on the upper right chain (outward normal not
    /// strictly in the open first quadrant), so a clamp from the right cannot
    /// press the part down and left on it.
    #[error(
        "clamp edge {clamp_edge} does not face up and right when edge {bottom_edge} is at the bottom (outward normal not in the open first quadrant); choose an edge of the upper right chain"
    )]
    ClampEdgeNotUpperRight {
        /// Bottom edge.
        bottom_edge: usize,
        /// Clamp edge.
        clamp_edge: usize,
    },
    /// The leftmost vertex is an endpoint of the bottom edge, or a vertical
    /// edge touches the vertical arm: the paper's `v_p` does not exist.
    #[error(
        "with edge {bottom_edge} at the bottom the part touches the vertical arm {what}; §4.2 needs a single vertex v_p above the bottom edge: choose another bottom edge"
    )]
    NoContactVertex {
        /// Bottom edge.
        bottom_edge: usize,
        /// What touches instead.
        what: String,
    },
    /// `v₁, v₂, v_p, v_c1, v_c2` are not five distinct vertices (§4.2).
    #[error(
        "clamp edge {clamp_edge} shares a vertex with the bottom edge or the contact vertex v_p; §4.2 assumes v1, v2, vp, vc1, vc2 are distinct"
    )]
    NotDistinct {
        /// Clamp edge.
        clamp_edge: usize,
    },
    /// Too few vertices for five distinct contact vertices.
    #[error(
        "the part has {n} hull vertices; §4.2 needs at least 5 distinct vertices v1, v2, vp, vc1, vc2"
    )]
    TooFewVertices {
        /// Hull vertex count.
        n: usize,
    },
    /// `ε` is not positive, or the design admits no positive tolerance.
    #[error("{0}")]
    Tolerance(String),
}

/// The part in the frame of `design.bottom_edge`, with the design checked
/// against §4.2's requirements (convex part, indices in range, five distinct
/// vertices, `H` strictly inside the clamp edge, clamp edge on the upper
/// right chain). Indices in the result are fixture-frame indices.
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedDesign {
    /// The frame.
    pub frame: FixtureFrame,
    /// The design.
    pub design: FixtureDesign,
    /// Height as a surd.
    pub height: Surd,
    /// Fixture-frame index of `v_p`.
    pub vp: usize,
    /// Fixture-frame index of `v_c1` (the clamp edge is `vc1 → vc1+1`).
    pub vc1: usize,
}

impl PlacedDesign {
    /// Validate and place.
    pub fn new(part: &Part, design: &FixtureDesign) -> Result<PlacedDesign, FixtureError> {
        let n = part.hull.len();
        if part.region.outline.len() != n || !part.region.holes.is_empty() && n < 3 {
            return Err(FixtureError::NonConvex {
                part: part.label().to_string(),
                outline: part.region.outline.len(),
                hull: n,
            });
        }
        if n < 5 {
            return Err(FixtureError::TooFewVertices { n });
        }
        for (field, index) in [
            ("bottom_edge", design.bottom_edge),
            ("clamp_edge", design.clamp_edge),
        ] {
            if index >= n {
                return Err(FixtureError::EdgeOutOfRange { field, index, n });
            }
        }
        let frame =
            FixtureFrame::new(part, design.bottom_edge).ok_or(FixtureError::EdgeOutOfRange {
                field: "bottom_edge",
                index: design.bottom_edge,
                n,
            })?;
        let f = &frame.field;
        let vp = match leftmost(f, &frame.vertices) {
            Leftmost::Vertex(k) if k >= 2 => k,
            Leftmost::Vertex(_) => {
                return Err(FixtureError::NoContactVertex {
                    bottom_edge: design.bottom_edge,
                    what: "at the bottom vertex v1 (its interior angle is at most 90°)".into(),
                });
            }
            Leftmost::Edge(a, b) => {
                return Err(FixtureError::NoContactVertex {
                    bottom_edge: design.bottom_edge,
                    what: format!(
                        "along the vertical edge between hull vertices {} and {}",
                        frame.hull_index(a),
                        frame.hull_index(b)
                    ),
                });
            }
        };
        let vc1 = frame.local_index(design.clamp_edge);
        let vc2 = (vc1 + 1) % n;
        if [0, 1, vp].contains(&vc1) || [0, 1, vp].contains(&vc2) {
            return Err(FixtureError::NotDistinct {
                clamp_edge: design.clamp_edge,
            });
        }
        let (a, b) = (&frame.vertices[vc1], &frame.vertices[vc2]);
        // Outward normal of the CCW edge a→b is (b.y − a.y, a.x − b.x).
        let nx = f.sub(&a.x, &b.x);
        let ny = f.sub(&b.y, &a.y);
        if f.sign(&nx) != Sign::Positive || f.sign(&ny) != Sign::Positive {
            return Err(FixtureError::ClampEdgeNotUpperRight {
                bottom_edge: design.bottom_edge,
                clamp_edge: design.clamp_edge,
            });
        }
        let height = Surd::rational(design.height.clone());
        if !(f.lt(&a.y, &height) && f.lt(&height, &b.y)) {
            return Err(FixtureError::HeightOutsideEdge {
                height: design.height.to_exact_string(),
                bottom_edge: design.bottom_edge,
                clamp_edge: design.clamp_edge,
                lo: f.approx(&a.y),
                hi: f.approx(&b.y),
            });
        }
        Ok(PlacedDesign {
            frame,
            design: design.clone(),
            height,
            vp,
            vc1,
        })
    }
}

/// What touches the vertical arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Leftmost {
    /// A single vertex (index).
    Vertex(usize),
    /// Two vertices with the same least x (a vertical edge).
    Edge(usize, usize),
}

/// The vertex or vertical edge of least x (exact).
pub fn leftmost(f: &SurdField, v: &[SPoint]) -> Leftmost {
    let mut best = 0;
    let mut tie: Option<usize> = None;
    for k in 1..v.len() {
        match f.cmp(&v[k].x, &v[best].x) {
            Ordering::Less => {
                best = k;
                tie = None;
            }
            Ordering::Equal => tie = Some(k),
            Ordering::Greater => {}
        }
    }
    match tie {
        Some(t) => Leftmost::Edge(best.min(t), best.max(t)),
        None => Leftmost::Vertex(best),
    }
}

/// The loaded configuration of a polygon in the fixture frame (bottom edge
/// `0 → 1` on `y = 0`).
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// What touches the vertical arm.
    pub contact: Leftmost,
    /// Index `k` of the clamp edge `k → k+1`.
    pub clamp_edge: usize,
    /// Clamp contact point `(x_c, H)`.
    pub clamp_point: SPoint,
    /// Outward normal `(n_x, n_y)` of the clamp edge (not normalised).
    pub normal: SPoint,
}

/// Why loading does not produce the four-contact configuration.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum LoadFailure {
    /// Not a strictly convex counter-clockwise polygon with edge `0 → 1` on
    /// `y = 0` and every other vertex above it.
    NotPlaced,
    /// The clamp height is not strictly between 0 and the top of the part.
    ClampMisses,
    /// The clamp touches a vertex (vertex index).
    ClampAtVertex(usize),
}

/// Load a polygon (fixture frame) with the clamp at `height` (§4.2).
pub fn load(f: &SurdField, v: &[SPoint], height: &Surd) -> Result<Loaded, LoadFailure> {
    let n = v.len();
    if n < 3 {
        return Err(LoadFailure::NotPlaced);
    }
    let zero = Surd::zero();
    if f.sign(&v[0].y) != Sign::Zero
        || f.sign(&v[1].y) != Sign::Zero
        || !f.lt(&v[0].x, &v[1].x)
        || v[2..].iter().any(|p| f.sign(&p.y) != Sign::Positive)
    {
        return Err(LoadFailure::NotPlaced);
    }
    // Strict convexity, counter-clockwise.
    for k in 0..n {
        let (a, b, c) = (&v[k], &v[(k + 1) % n], &v[(k + 2) % n]);
        let e1 = (f.sub(&b.x, &a.x), f.sub(&b.y, &a.y));
        let e2 = (f.sub(&c.x, &b.x), f.sub(&c.y, &b.y));
        let cr = f.sub(&f.mul(&e1.0, &e2.1), &f.mul(&e1.1, &e2.0));
        if f.sign(&cr) != Sign::Positive {
            return Err(LoadFailure::NotPlaced);
        }
    }
    if !f.lt(&zero, height) {
        return Err(LoadFailure::ClampMisses);
    }
    if let Some(k) = (0..n).find(|&k| f.cmp(&v[k].y, height) == Ordering::Equal) {
        return Err(LoadFailure::ClampAtVertex(k));
    }
    // The right chain is the run of edges with increasing y; the clamp edge
    // is the one that crosses y = H.
    for k in 0..n {
        let (a, b) = (&v[k], &v[(k + 1) % n]);
        if f.lt(&a.y, height) && f.lt(height, &b.y) {
            let dx = f.sub(&b.x, &a.x);
            let dy = f.sub(&b.y, &a.y);
            let t = f
                .div(&f.sub(height, &a.y), &dy)
                .ok_or(LoadFailure::NotPlaced)?;
            let xc = f.add(&a.x, &f.mul(&t, &dx));
            return Ok(Loaded {
                contact: leftmost(f, v),
                clamp_edge: k,
                clamp_point: Point {
                    x: xc,
                    y: height.clone(),
                },
                normal: Point {
                    x: dy,
                    y: f.neg(&dx),
                },
            });
        }
    }
    Err(LoadFailure::ClampMisses)
}

/// `x₃`: where the normal line of the clamp edge at the contact meets the
/// horizontal line `y = y_p` (`None` for a horizontal normal).
pub fn normal_meets_at(f: &SurdField, loaded: &Loaded, yp: &Surd) -> Option<Surd> {
    let n = &loaded.normal;
    let t = f.div(&f.sub(&loaded.clamp_point.y, yp), &n.y)?;
    Some(f.sub(&loaded.clamp_point.x, &f.mul(&t, &n.x)))
}

/// The printed §4 condition: the normal (line) of the clamp edge at the
/// clamp point intersects the closed fixturing segment `f₁f₂`. `None` when
/// the vertical arm touches an edge (no `v_p`).
pub fn printed_condition(f: &SurdField, v: &[SPoint], loaded: &Loaded) -> Option<bool> {
    let Leftmost::Vertex(p) = loaded.contact else {
        return None;
    };
    let yp = &v[p].y;
    match normal_meets_at(f, loaded, yp) {
        Some(x3) => Some(f.le(&v[0].x, &x3) && f.le(&x3, &v[1].x)),
        // Horizontal normal: the normal line is y = H; it meets f₁f₂ iff H = y_p.
        None => Some(f.cmp(&loaded.clamp_point.y, yp) == Ordering::Equal),
    }
}

/// The printed condition with the two corrections derived in the module
/// docs: `n_y > 0` and the open segment. Equivalent to [`immobilised`] for
/// the four-contact configuration.
pub fn corrected_condition(f: &SurdField, v: &[SPoint], loaded: &Loaded) -> Option<bool> {
    let Leftmost::Vertex(p) = loaded.contact else {
        return None;
    };
    if f.sign(&loaded.normal.y) != Sign::Positive || f.sign(&loaded.normal.x) != Sign::Positive {
        return Some(false);
    }
    let x3 = normal_meets_at(f, loaded, &v[p].y)?;
    Some(f.lt(&v[0].x, &x3) && f.lt(&x3, &v[1].x))
}

/// A contact wrench `(f_x, f_y, τ)` of a force `n` applied at `p`.
fn wrench(f: &SurdField, p: &SPoint, n: (Surd, Surd)) -> [Surd; 3] {
    let tau = f.sub(&f.mul(&p.x, &n.1), &f.mul(&p.y, &n.0));
    [n.0, n.1, tau]
}

fn cross3(f: &SurdField, a: &[Surd; 3], b: &[Surd; 3]) -> [Surd; 3] {
    [
        f.sub(&f.mul(&a[1], &b[2]), &f.mul(&a[2], &b[1])),
        f.sub(&f.mul(&a[2], &b[0]), &f.mul(&a[0], &b[2])),
        f.sub(&f.mul(&a[0], &b[1]), &f.mul(&a[1], &b[0])),
    ]
}

fn dot3(f: &SurdField, a: &[Surd; 3], b: &[Surd; 3]) -> Surd {
    f.add(
        &f.add(&f.mul(&a[0], &b[0]), &f.mul(&a[1], &b[1])),
        &f.mul(&a[2], &b[2]),
    )
}

/// Do the wrenches positively span `ℝ³`? (Exact polar test.)
pub fn positively_span(f: &SurdField, w: &[[Surd; 3]]) -> bool {
    let mut rank3 = false;
    for i in 0..w.len() {
        for j in (i + 1)..w.len() {
            let z = cross3(f, &w[i], &w[j]);
            if z.iter().all(|c| f.sign(c) == Sign::Zero) {
                continue;
            }
            let signs: Vec<Sign> = w.iter().map(|x| f.sign(&dot3(f, &z, x))).collect();
            if signs.iter().any(|s| *s != Sign::Zero) {
                rank3 = true;
            }
            // All on one closed side of the plane spanned by w_i, w_j?
            if signs.iter().all(|s| *s != Sign::Positive)
                || signs.iter().all(|s| *s != Sign::Negative)
            {
                return false;
            }
        }
    }
    rank3
}

/// The exact immobilisation test (first-order, frictionless) of a polygon
/// in the fixture frame loaded with the clamp at `height`: `Ok(loaded)` with
/// the verdict, or why loading fails.
pub fn immobilised(
    f: &SurdField,
    v: &[SPoint],
    height: &Surd,
) -> Result<(bool, Loaded), LoadFailure> {
    let loaded = load(f, v, height)?;
    let one = Surd::rational(Rational::ONE);
    let zero = Surd::zero();
    let mut w = vec![
        wrench(f, &v[0], (zero.clone(), one.clone())),
        wrench(f, &v[1], (zero.clone(), one.clone())),
    ];
    match loaded.contact {
        Leftmost::Vertex(p) => w.push(wrench(f, &v[p], (one.clone(), zero.clone()))),
        Leftmost::Edge(a, b) => {
            w.push(wrench(f, &v[a], (one.clone(), zero.clone())));
            w.push(wrench(f, &v[b], (one.clone(), zero.clone())));
        }
    }
    let inward = (f.neg(&loaded.normal.x), f.neg(&loaded.normal.y));
    w.push(wrench(f, &loaded.clamp_point, inward));
    Ok((positively_span(f, &w), loaded))
}

/// Rational polygon → surd points (`b = 0`).
pub fn rational_points(v: &[Point<Rational>]) -> Vec<SPoint> {
    v.iter()
        .map(|p| Point {
            x: Surd::rational(p.x.clone()),
            y: Surd::rational(p.y.clone()),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(i64, i64)]) -> Vec<SPoint> {
        rational_points(
            &v.iter()
                .map(|&(x, y)| Point::new(Rational::from_int(x), Rational::from_int(y)))
                .collect::<Vec<_>>(),
        )
    }

    #[test]
    fn model_upward_clamp_edge_agrees_with_form_closure() {
        // Bottom (-4,0)-(4,0), right chain (4,0)->(6,6)->(1,10), left (-6,5).
        let f = SurdField::rationals();
        let v = pts(&[(-4, 0), (4, 0), (6, 6), (1, 10), (-6, 5)]);
        for h in [7, 8, 9] {
            let hs = Surd::rational(Rational::from_int(h));
            let (ok, l) = immobilised(&f, &v, &hs).unwrap();
            assert_eq!(l.clamp_edge, 2);
            assert_eq!(corrected_condition(&f, &v, &l), Some(ok), "h = {h}");
        }
    }

    #[test]
    fn model_downward_clamp_edge_is_not_immobilised() {
        // Edge (4,0)->(8,3) faces down-right; clamp at height 1.
        let f = SurdField::rationals();
        let v = pts(&[(-4, 0), (4, 0), (8, 3), (2, 10), (-6, 5)]);
        let h = Surd::rational(Rational::ONE);
        let (ok, l) = immobilised(&f, &v, &h).unwrap();
        assert!(!ok);
        assert_eq!(corrected_condition(&f, &v, &l), Some(false));
    }
}
