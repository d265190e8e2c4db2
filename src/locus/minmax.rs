//! Minmax objects `P*[x] = P_I⁻[x] ∪ P_E⁺[x]` (paper §2) for a direction
//! `u`, with their area and first moment as exact piecewise polynomials.
//!
//! # Conventions
//!
//! `u = (a, b)` is the rational vector of an exact [`Dir`], **not
//! normalized**; everything is stated for the linear functional
//! `t(p) = ⟨u, p⟩ = a·p.x + b·p.y`, so "`x`" is a value of that functional.
//! With the paper's orientation (the direction to bound is "+x"):
//! `P⁺[x] = {p ∈ P : t(p) ≥ x}`, `P⁻[x] = {p ∈ P : t(p) ≤ x}`, and
//! `P*[x] = P_I⁻[x] ∪ P_E⁺[x] = P_I ∪ Q⁺[x]` with `Q = P_E − int(P_I)`.
//! `A(x)` is the area of `P*[x]` and `M(x) = ∫_{P*[x]} t(p) dp` its first
//! moment along `u`, so `X_c(P*[x]) = M(x)/A(x)` in units of `t`.
//!
//! # How the polynomials are obtained (exact coefficients, no sampling)
//!
//! Use coordinates `t = ⟨u, p⟩`, `s = ⟨u⊥, p⟩` (`u⊥ = (−b, a)`); `(t, s)` is a
//! rotation-and-scaling of the plane by `|u|`, orientation preserving, with
//! area element `dp = dt·ds / |u|²`. For a region whose boundary edges all
//! have its interior on their left (validated regions: outline
//! counter-clockwise, holes clockwise), the length of the cross-section at a
//! level `t` that is no vertex level is the signed sum over the edges
//! crossing the level, `ℓ(t) = Σ_e −sign(t₁−t₀)·s_e(t)` (an edge running
//! towards smaller `t` is an upper boundary of the section, one running
//! towards larger `t` a lower one; holes need no special case). Each
//! `s_e(t)` is linear in `t` on the edge's `t`-range, so between consecutive
//! vertex projections the *density* `δ(t) = ℓ(t)/|u|²` (area per unit of
//! `t`) is a linear polynomial. Edges parallel to the level lines (`t₀ = t₁`)
//! contribute nothing.
//!
//! We sweep the edges of `P_E` (weight `+1`) and of `P_I` (weight `−1`)
//! together: the result is the density `δ_Q = δ_E − δ_I ≥ 0` of the
//! tolerance zone `Q`. After sorting the vertex projections once
//! (`O(n log n)`), each edge contributes, at the index of its lower end, a
//! jump `κ·s` of the section length (`κ = ±1`, `s` the vertex's `s`) and a
//! slope `κ·ds/dt`, and removes both at its upper end (difference arrays);
//! one sweep of prefix sums gives `ℓ = |u|²·δ_Q` at both ends of every piece
//! in `O(n)` exact operations. Then, from the top (`x ≥ X_r`, where
//! `P*[x] = P_I` up to a null set: `A = area(P_I)`,
//! `M = area(P_I)·t(c(P_I))`) downwards, with `w = b_{j+1} − b_j`,
//!
//! ```text
//! A(b_j) = A(b_{j+1}) + ∫ δ     = A(b_{j+1}) + w·(ℓ_lo + ℓ_hi) / (2|u|²)
//! M(b_j) = M(b_{j+1}) + ∫ t·δ   = M(b_{j+1}) + w·(b_j(2ℓ_lo + ℓ_hi) + b_{j+1}(ℓ_lo + 2ℓ_hi)) / (6|u|²)
//! ```
//!
//! (exact for linear `ℓ`; stored scaled by `2|u|²` and `6|u|²`). On a piece,
//! `A_j(x) = A(b_{j+1}) + ∫_x^{b_{j+1}} δ` is a quadratic and
//! `M_j(x) = M(b_{j+1}) + ∫_x^{b_{j+1}} t·δ` a cubic, built on demand
//! ([`MinmaxPieces::piece`]). At `x = b_0` the values must be those of
//! `P_E`, which is checked exactly against [`area_centroid`] (an
//! independent formula): a failure is [`LocusError::Internal`].
//! [`minmax_instance`] builds `P*[x]` itself by exact half-plane clipping,
//! an independent computation the tests compare with the polynomials at
//! random rational `x`.

use crate::exact::{Dir, Poly, Rational, Sign};
use crate::geom::{HalfPlane, QPoint, QRegion, area_centroid, clip_region};

use super::error::LocusError;
use super::pair::TolerancePair;

/// The value `⟨u, p⟩` of the (unnormalized) functional of `u` at `p`.
pub fn functional(u: &Dir, p: &QPoint) -> Rational {
    u.x() * &p.x + u.y() * &p.y
}

/// Where a value `x` lies relative to the breakpoints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Position {
    /// `x < b_0` (below every vertex projection: `P*[x] = P_E`).
    Below,
    /// `b_j ≤ x ≤ b_{j+1}` for this piece `j` (the lowest such `j`).
    Piece(usize),
    /// `x > b_N` (above every vertex projection: `P*[x] = P_I`).
    Above,
}

/// One piece `[lo, hi]` between consecutive vertex projections.
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxPiece {
    /// Lower end (a vertex projection).
    pub lo: Rational,
    /// Upper end (the next vertex projection).
    pub hi: Rational,
    /// `δ_Q(t)` on the piece, degree ≤ 1: area of `Q` per unit of `t`.
    pub density: Poly,
    /// `A(x)` on the piece, degree ≤ 2.
    pub area: Poly,
    /// `M(x)` on the piece, degree ≤ 3.
    pub moment: Poly,
}

impl MinmaxPiece {
    /// `F(x) = M(x) − x·A(x)` on the piece (degree ≤ 3): `X_c(P*[x]) − x =
    /// F(x)/A(x)`, so the fixed point of Theorem 2 is the root of `F`.
    pub fn fixed_point_poly(&self) -> Poly {
        &self.moment - &(&Poly::x() * &self.area)
    }
}

/// Piece `[lo, hi]` with density `δ(t) = α + β·t` and the values
/// `A(hi)`, `M(hi)` at its upper end: `A(x) = A(hi) + ∫_x^{hi} δ` (degree
/// ≤ 2) and `M(x) = M(hi) + ∫_x^{hi} t·δ` (degree ≤ 3), exactly. The one
/// construction of the piece polynomials, shared by the sweep
/// ([`MinmaxPieces::piece`]) and the direct evaluator
/// ([`MinmaxEval::piece`](super::slab::MinmaxEval::piece)).
pub(crate) fn piece_from_density(
    lo: &Rational,
    hi: &Rational,
    al: Rational,
    be: Rational,
    a_hi: Rational,
    m_hi: Rational,
) -> Option<MinmaxPiece> {
    let half = Rational::pow2(-1);
    let third = Rational::from_frac(1, 3)?;
    let (hb, ha, tb) = (&be * &half, &al * &half, &be * &third);
    // Λ(x) = α x + β x²/2,  Μ(x) = α x²/2 + β x³/3.
    let hi2 = hi * hi;
    let lam_hi = &al * hi + &(&hb * &hi2);
    let mu_hi = &ha * &hi2 + &(&tb * &(&hi2 * hi));
    let area = Poly::new(vec![a_hi + lam_hi, -&al, -&hb]);
    let moment = Poly::new(vec![m_hi + mu_hi, Rational::ZERO, -ha, -tb]);
    Some(MinmaxPiece {
        lo: lo.clone(),
        hi: hi.clone(),
        density: Poly::new(vec![al, be]),
        area,
        moment,
    })
}

/// What the sweep and the direct evaluator share: the direction, `|u|²`,
/// and the area and first moment `∫ t` of `P_I` and `P_E`, with their
/// accessors.
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxTotals {
    dir: Dir,
    norm2: Rational,
    inner_area: Rational,
    inner_moment: Rational,
    outer_area: Rational,
    outer_moment: Rational,
}

impl MinmaxTotals {
    /// The totals of `pair` for direction `dir` (`|u|² > 0`).
    pub fn new(pair: &TolerancePair, dir: &Dir) -> Result<MinmaxTotals, LocusError> {
        let norm2 = dir.x().square() + dir.y().square();
        if norm2.is_zero() {
            return Err(LocusError::Internal {
                what: "zero direction vector".into(),
            });
        }
        let inner_area = pair.inner_area().clone();
        let inner_moment = &inner_area * &functional(dir, pair.inner_centroid());
        let outer_area = pair.outer_area().clone();
        let outer_moment = &outer_area * &functional(dir, pair.outer_centroid());
        Ok(MinmaxTotals {
            dir: dir.clone(),
            norm2,
            inner_area,
            inner_moment,
            outer_area,
            outer_moment,
        })
    }

    /// The direction.
    pub fn dir(&self) -> &Dir {
        &self.dir
    }

    /// `|u|²`.
    pub fn norm2(&self) -> &Rational {
        &self.norm2
    }

    /// Area of `P_I`.
    pub fn inner_area(&self) -> &Rational {
        &self.inner_area
    }

    /// `∫_{P_I} t`.
    pub fn inner_moment(&self) -> &Rational {
        &self.inner_moment
    }

    /// Area of `P_E`.
    pub fn outer_area(&self) -> &Rational {
        &self.outer_area
    }

    /// `∫_{P_E} t`.
    pub fn outer_moment(&self) -> &Rational {
        &self.outer_moment
    }

    /// `(2|u|²·area(P_I), 6|u|²·∫_{P_I} t)`: the scaled values above every
    /// breakpoint.
    pub fn scaled_inner(&self) -> (Rational, Rational) {
        (
            &self.norm2 * &Rational::from_int(2) * &self.inner_area,
            &self.norm2 * &Rational::from_int(6) * &self.inner_moment,
        )
    }

    /// `(2|u|²·area(P_E), 6|u|²·∫_{P_E} t)`: the scaled values below every
    /// breakpoint.
    pub fn scaled_outer(&self) -> (Rational, Rational) {
        (
            &self.norm2 * &Rational::from_int(2) * &self.outer_area,
            &self.norm2 * &Rational::from_int(6) * &self.outer_moment,
        )
    }

    /// `(A, M)` from the scaled values `(2|u|²·A, 6|u|²·M)`.
    pub fn unscale(&self, a2: &Rational, m6: &Rational) -> Option<(Rational, Rational)> {
        let inv = self.norm2.recip()?;
        Some((
            a2 * &(&inv * &Rational::pow2(-1)),
            m6 * &(&inv * &Rational::from_frac(1, 6)?),
        ))
    }
}

/// Every ring of the pair (P_E's outline and holes with weight `true`, P_I's
/// with `false`) with each vertex `p` projected to `(⟨u, p⟩, ⟨u⊥, p⟩)`, and
/// `|u|²`. Shared by the piecewise sweep and the slab evaluator.
pub(crate) type ProjectedRings = (Rational, Vec<(Vec<(Rational, Rational)>, bool)>);

/// See [`ProjectedRings`].
pub(crate) fn projected_rings(
    pair: &TolerancePair,
    dir: &Dir,
) -> Result<ProjectedRings, LocusError> {
    let (a, b) = (dir.x().clone(), dir.y().clone());
    let norm2 = &a * &a + &b * &b;
    if norm2.is_zero() {
        return Err(LocusError::Internal {
            what: "zero direction vector".into(),
        });
    }
    let proj = |p: &QPoint| (&a * &p.x + &b * &p.y, &a * &p.y - &b * &p.x);
    let mut rings: Vec<(&Vec<QPoint>, bool)> = Vec::new();
    rings.push((&pair.outer().outline, true));
    rings.extend(pair.outer().holes.iter().map(|h| (h, true)));
    rings.push((&pair.inner().outline, false));
    rings.extend(pair.inner().holes.iter().map(|h| (h, false)));
    Ok((
        norm2,
        rings
            .into_iter()
            .map(|(r, w)| (r.iter().map(&proj).collect(), w))
            .collect(),
    ))
}

/// `A(x)` and `M(x)` of the minmax objects of a pair for one direction, as
/// exact piecewise polynomials (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxPieces {
    totals: MinmaxTotals,
    /// Sorted distinct vertex projections `b_0 < … < b_N` (`N ≥ 1`).
    breaks: Vec<Rational>,
    /// Per piece: `ℓ = |u|²·δ_Q` at its lower and upper end, and its slope.
    sections: Vec<(Rational, Rational, Rational)>,
    /// Per breakpoint: `(2|u|²·A(b_i), 6|u|²·M(b_i))`.
    scaled: Vec<(Rational, Rational)>,
}

impl MinmaxPieces {
    /// The piecewise polynomials of `A` and `M` for direction `dir`, in
    /// `O(n log n)` exact operations.
    pub fn new(pair: &TolerancePair, dir: &Dir) -> Result<MinmaxPieces, LocusError> {
        let (_, rings) = projected_rings(pair, dir)?;
        let ts: Vec<&Vec<(Rational, Rational)>> = rings.iter().map(|(r, _)| r).collect();
        let mut breaks: Vec<Rational> = ts
            .iter()
            .flat_map(|r| r.iter())
            .map(|(t, _)| t.clone())
            .collect();
        breaks.sort();
        breaks.dedup();
        let n = breaks.len();
        if n < 2 {
            return Err(LocusError::Internal {
                what: "fewer than two distinct vertex projections".into(),
            });
        }
        let missing = || LocusError::Internal {
            what: "vertex projection missing from the breakpoints".into(),
        };
        let mut jump = vec![Rational::ZERO; n];
        let mut dslope = vec![Rational::ZERO; n];
        for ((_, outer), ring_ts) in rings.iter().zip(ts.iter().copied()) {
            let k = ring_ts.len();
            for i in 0..k {
                let (Some(p0), Some(p1)) = (ring_ts.get(i), ring_ts.get((i + 1) % k)) else {
                    continue;
                };
                let dt = &p1.0 - &p0.0;
                let Some(inv_dt) = dt.recip() else { continue };
                let slope = (&p1.1 - &p0.1) * inv_dt;
                // κ = −sign(dt)·weight.
                let positive = (dt.sign() == Sign::Negative) == *outer;
                let ((t_lo, s_lo), (t_hi, s_hi)) = if p0.0 < p1.0 { (p0, p1) } else { (p1, p0) };
                let il = breaks.binary_search(t_lo).map_err(|_| missing())?;
                let ih = breaks.binary_search(t_hi).map_err(|_| missing())?;
                let (Some(jl), Some(jh), Some(sl), Some(sh)) =
                    (jump.get(il), jump.get(ih), dslope.get(il), dslope.get(ih))
                else {
                    return Err(missing());
                };
                let (jl, jh, sl, sh) = if positive {
                    (jl + s_lo, jh - s_hi, sl + &slope, sh - &slope)
                } else {
                    (jl - s_lo, jh + s_hi, sl - &slope, sh + &slope)
                };
                jump[il] = jl;
                jump[ih] = jh;
                dslope[il] = sl;
                dslope[ih] = sh;
            }
        }
        // Section length ℓ at both ends of every piece.
        let mut sections: Vec<(Rational, Rational, Rational)> = Vec::with_capacity(n - 1);
        let (mut l, mut beta) = (Rational::ZERO, Rational::ZERO);
        for j in 0..n - 1 {
            let (Some(jp), Some(sp), Some(lo), Some(hi)) =
                (jump.get(j), dslope.get(j), breaks.get(j), breaks.get(j + 1))
            else {
                return Err(missing());
            };
            l += jp;
            beta += sp;
            let l_hi = &l + &(&beta * &(hi - lo));
            sections.push((l.clone(), l_hi.clone(), beta.clone()));
            l = l_hi;
        }
        let totals = MinmaxTotals::new(pair, dir)?;
        let mut scaled: Vec<(Rational, Rational)> = Vec::with_capacity(n);
        let (mut a2, mut m6) = totals.scaled_inner();
        scaled.push((a2.clone(), m6.clone()));
        for j in (0..n - 1).rev() {
            let (Some((l_lo, l_hi, _)), Some(lo), Some(hi)) =
                (sections.get(j), breaks.get(j), breaks.get(j + 1))
            else {
                return Err(missing());
            };
            let w = hi - lo;
            a2 += &(&w * &(l_lo + l_hi));
            let sum = l_lo + l_hi;
            let m_inc = lo * &(&sum + l_lo) + hi * &(&sum + l_hi);
            m6 += &(&w * &m_inc);
            scaled.push((a2.clone(), m6.clone()));
        }
        scaled.reverse();
        if (a2, m6) != totals.scaled_outer() {
            return Err(LocusError::Internal {
                what: "the swept area/moment at the lowest breakpoint differ from those of P_E"
                    .into(),
            });
        }
        Ok(MinmaxPieces {
            totals,
            breaks,
            sections,
            scaled,
        })
    }

    /// The direction, `|u|²` and the totals of `P_I` and `P_E`.
    pub fn totals(&self) -> &MinmaxTotals {
        &self.totals
    }

    /// The direction.
    pub fn dir(&self) -> &Dir {
        self.totals.dir()
    }

    /// `|u|²`.
    pub fn norm2(&self) -> &Rational {
        self.totals.norm2()
    }

    /// Number of pieces `N` (at least 1).
    pub fn piece_count(&self) -> usize {
        self.sections.len()
    }

    /// The breakpoints `b_0 < … < b_N` (the distinct vertex projections).
    pub fn breakpoints(&self) -> &[Rational] {
        &self.breaks
    }

    /// Piece `j` with its polynomials (built on demand, a few exact
    /// operations).
    pub fn piece(&self, j: usize) -> Option<MinmaxPiece> {
        let (l_lo, _, beta) = self.sections.get(j)?;
        let (lo, hi) = (self.breaks.get(j)?, self.breaks.get(j + 1)?);
        let (a_hi, m_hi) = self.values_at_break(j + 1)?;
        let inv = self.norm2().recip()?;
        // δ(t) = α + β·t with α = (ℓ_lo − β·lo)/|u|², β = slope/|u|².
        let al = (l_lo - &(beta * lo)) * &inv;
        let be = beta * &inv;
        piece_from_density(lo, hi, al, be, a_hi, m_hi)
    }

    /// All pieces with their polynomials (builds every one).
    pub fn pieces(&self) -> Vec<MinmaxPiece> {
        (0..self.piece_count())
            .filter_map(|j| self.piece(j))
            .collect()
    }

    /// Signs of `δ_Q` at the lower and upper end of piece `j`.
    pub fn density_signs(&self, j: usize) -> Option<(Sign, Sign)> {
        self.sections.get(j).map(|(a, b, _)| (a.sign(), b.sign()))
    }

    /// `true` when `δ_Q` vanishes identically on piece `j`.
    pub fn density_vanishes(&self, j: usize) -> bool {
        self.sections
            .get(j)
            .is_some_and(|(a, b, _)| a.is_zero() && b.is_zero())
    }

    /// `(A(b_i), M(b_i))` at breakpoint `i` (exact, by division).
    pub fn values_at_break(&self, i: usize) -> Option<(Rational, Rational)> {
        let (a2, m6) = self.scaled.get(i)?;
        self.totals.unscale(a2, m6)
    }

    /// Signs of `A(b_i)` and of `F(b_i) = M(b_i) − b_i·A(b_i)` (from the
    /// scaled values; the scale factors are positive).
    pub fn signs_at_break(&self, i: usize) -> Option<(Sign, Sign)> {
        let (a2, m6) = self.scaled.get(i)?;
        let b = self.breaks.get(i)?;
        let f6 = m6 - &(&(b * a2) * &Rational::from_int(3));
        Some((a2.sign(), f6.sign()))
    }

    /// The breakpoint `b_i`, `i = 0 … N`.
    pub fn breakpoint(&self, i: usize) -> Option<&Rational> {
        self.breaks.get(i)
    }

    /// The lowest vertex projection `b_0 = min_{P_E} t`.
    pub fn x_min(&self) -> &Rational {
        self.breaks.first().unwrap_or(self.totals.inner_area())
    }

    /// The highest vertex projection `X_r = max_{P_E} t`.
    pub fn x_max(&self) -> &Rational {
        self.breaks.last().unwrap_or(self.totals.inner_area())
    }

    /// Area of `P_I`.
    pub fn inner_area(&self) -> &Rational {
        self.totals.inner_area()
    }

    /// `∫_{P_I} t`.
    pub fn inner_moment(&self) -> &Rational {
        self.totals.inner_moment()
    }

    /// Area of `P_E`.
    pub fn outer_area(&self) -> &Rational {
        self.totals.outer_area()
    }

    /// `∫_{P_E} t`.
    pub fn outer_moment(&self) -> &Rational {
        self.totals.outer_moment()
    }

    /// Where `x` lies (binary search, exact).
    pub fn locate(&self, x: &Rational) -> Position {
        if x < self.x_min() {
            return Position::Below;
        }
        if x > self.x_max() {
            return Position::Above;
        }
        let j = self.breaks.partition_point(|b| b < x).saturating_sub(1);
        Position::Piece(j.min(self.piece_count().saturating_sub(1)))
    }

    /// `A(x)` for any rational `x`.
    pub fn area_at(&self, x: &Rational) -> Rational {
        match self.locate(x) {
            Position::Below => self.outer_area().clone(),
            Position::Above => self.inner_area().clone(),
            Position::Piece(j) => self.piece(j).map(|p| p.area.eval(x)).unwrap_or_default(),
        }
    }

    /// `M(x)` for any rational `x`.
    pub fn moment_at(&self, x: &Rational) -> Rational {
        match self.locate(x) {
            Position::Below => self.outer_moment().clone(),
            Position::Above => self.inner_moment().clone(),
            Position::Piece(j) => self.piece(j).map(|p| p.moment.eval(x)).unwrap_or_default(),
        }
    }

    /// `F(x) = M(x) − x·A(x)` for any rational `x`.
    pub fn f_at(&self, x: &Rational) -> Rational {
        self.moment_at(x) - x * &self.area_at(x)
    }

    /// `X_c(P*[x]) = M(x)/A(x)`, the centroid's value of the functional
    /// (`A(x) ≥ area(P_I) > 0`).
    pub fn centroid_projection_at(&self, x: &Rational) -> Rational {
        let a = self.area_at(x);
        match a.recip() {
            Some(r) => self.moment_at(x) * r,
            None => Rational::ZERO,
        }
    }
}

/// The minmax object `P*[x]`, built by exact clipping: its two parts, area
/// and exact centroid.
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxInstance {
    /// The split value `x`.
    pub x: Rational,
    /// `P_I⁻[x] = P_I ∩ {t ≤ x}` (possibly empty or weakly simple).
    pub lower: QRegion,
    /// `P_E⁺[x] = P_E ∩ {t ≥ x}` (possibly empty or weakly simple).
    pub upper: QRegion,
    /// `area(P*[x])`: the two parts meet only along the line `t = x`.
    pub area: Rational,
    /// The exact centroid of `P*[x]`.
    pub centroid: QPoint,
}

/// Build `P*[x]` for direction `u` by exact half-plane clipping.
///
/// `P*[x]` is a valid instance for every real `x`: `P_I ⊆ P_E` gives
/// `P_I = P_I⁻[x] ∪ P_I⁺[x] ⊆ P_I⁻[x] ∪ P_E⁺[x] = P*[x] ⊆ P_E⁻[x] ∪ P_E⁺[x] = P_E`,
/// so its centroid is a point of `COM(P_I, P_E)`.
pub fn minmax_instance(pair: &TolerancePair, u: &Dir, x: &Rational) -> MinmaxInstance {
    let (a, b) = (u.x().clone(), u.y().clone());
    let below = HalfPlane::new(a.clone(), b.clone(), x.clone());
    let above = HalfPlane::new(-a, -b, -x);
    let lower = clip_region(pair.inner(), &below);
    let upper = clip_region(pair.outer(), &above);
    let part = |r: &QRegion| -> (Rational, QPoint) {
        if r.outline.is_empty() {
            return (Rational::ZERO, QPoint::from_ints(0, 0));
        }
        area_centroid(r).unwrap_or((Rational::ZERO, QPoint::from_ints(0, 0)))
    };
    let (a1, c1) = part(&lower);
    let (a2, c2) = part(&upper);
    let area = &a1 + &a2;
    let centroid = match area.recip() {
        Some(inv) => QPoint::new(
            (&a1 * &c1.x + &a2 * &c2.x) * &inv,
            (&a1 * &c1.y + &a2 * &c2.y) * &inv,
        ),
        None => pair.inner_centroid().clone(),
    };
    MinmaxInstance {
        x: x.clone(),
        lower,
        upper,
        area,
        centroid,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn square(c: i64, h: i64) -> Vec<QPoint> {
        vec![
            QPoint::from_ints(c - h, c - h),
            QPoint::from_ints(c + h, c - h),
            QPoint::from_ints(c + h, c + h),
            QPoint::from_ints(c - h, c + h),
        ]
    }

    fn q(n: i64, d: i64) -> Rational {
        Rational::from_frac(n, d).unwrap()
    }

    fn star_pair() -> TolerancePair {
        // Non-convex star with a hole, and its half-scaled copy with a bigger hole.
        let outline: Vec<QPoint> = [
            (10, 0),
            (3, 2),
            (6, 8),
            (0, 4),
            (-7, 7),
            (-4, 0),
            (-8, -6),
            (0, -3),
            (5, -9),
            (4, -2),
        ]
        .iter()
        .map(|&(x, y)| QPoint::from_ints(2 * x, 2 * y))
        .collect();
        let inner_outline: Vec<QPoint> = outline.iter().map(|p| p.scale(&q(1, 2))).collect();
        let mut hole_e = vec![
            QPoint::from_ints(-1, -1),
            QPoint::from_ints(1, -1),
            QPoint::from_ints(0, 1),
        ];
        hole_e.reverse();
        let mut hole_i = vec![
            QPoint::from_ints(-2, -2),
            QPoint::from_ints(2, -2),
            QPoint::from_ints(0, 2),
        ];
        hole_i.reverse();
        let outer = QRegion {
            outline,
            holes: vec![hole_e],
        };
        let inner = QRegion {
            outline: inner_outline,
            holes: vec![hole_i],
        };
        TolerancePair::new(&inner, &outer).unwrap()
    }

    #[test]
    fn polynomials_agree_with_clipping_at_rational_points() {
        let pair = star_pair();
        for u in [
            Dir::from_ints(1, 0),
            Dir::from_ints(3, 4),
            Dir::from_ints(-2, 7),
            Dir::from_ints(0, -1),
        ] {
            let u = u.unwrap();
            let pm = MinmaxPieces::new(&pair, &u).unwrap();
            let lo = pm.x_min().clone() - Rational::ONE;
            let hi = pm.x_max().clone() + Rational::ONE;
            for i in 0..=40 {
                let x = &lo + &((&hi - &lo) * q(i, 40));
                let inst = minmax_instance(&pair, &u, &x);
                assert_eq!(pm.area_at(&x), inst.area, "area at {x}");
                assert_eq!(
                    pm.moment_at(&x),
                    &inst.area * &functional(&u, &inst.centroid),
                    "moment at {x}"
                );
            }
            // Breakpoints themselves, from both adjacent pieces.
            for (j, p) in pm.pieces().iter().enumerate() {
                let inst = minmax_instance(&pair, &u, &p.lo);
                assert_eq!(p.area.eval(&p.lo), inst.area);
                assert_eq!(pm.values_at_break(j).unwrap().0, inst.area);
                let inst = minmax_instance(&pair, &u, &p.hi);
                assert_eq!(
                    p.moment.eval(&p.hi),
                    &inst.area * &functional(&u, &inst.centroid)
                );
            }
        }
    }

    #[test]
    fn nested_squares_closed_form() {
        // P_I = [-1,1]², P_E = [-2,2]², u = +x. On [-1, 1]: A = 10 − 2x, M = 7 − x².
        let inner = QRegion::simple(square(0, 1));
        let outer = QRegion::simple(square(0, 2));
        let pair = TolerancePair::new(&inner, &outer).unwrap();
        let pm = MinmaxPieces::new(&pair, &Dir::from_ints(1, 0).unwrap()).unwrap();
        assert_eq!(pm.piece_count(), 3);
        let mid = &pm.pieces()[1];
        assert_eq!(mid.area, Poly::from_ints(&[10, -2]));
        assert_eq!(mid.moment, Poly::from_ints(&[7, 0, -1]));
        assert_eq!(mid.fixed_point_poly(), Poly::from_ints(&[7, -10, 1]));
        // Unnormalized direction (2, 0): the functional doubles.
        let pm2 = MinmaxPieces::new(&pair, &Dir::from_ints(2, 0).unwrap()).unwrap();
        assert_eq!(pm2.area_at(&Rational::ZERO), Rational::from_int(10));
        assert_eq!(pm2.moment_at(&Rational::ZERO), Rational::from_int(14));
    }
}
