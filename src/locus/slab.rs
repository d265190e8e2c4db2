//! Direct evaluation of the minmax area `A(x)` and moment `M(x)` at any
//! value `x`, and of the polynomials on one slab, in `O(n)` exact
//! operations after one `O(n log n)` sort — without sweeping every piece.
//!
//! Same conventions as [`super::minmax`]: `t = ⟨u, p⟩`, `s = ⟨u⊥, p⟩`, the
//! section length of `Q` is `ℓ(t) = Σ_e κ_e·s_e(t)` over the edges of `P_E`
//! and `P_I` crossing the level (`κ_e = ±1`), and `A(x) = area(P_I) +
//! ∫_x^∞ ℓ/|u|²`, `M(x) = ∫_{P_I} t + ∫_x^∞ t·ℓ/|u|²`. Each edge contributes
//! independently: over its `t`-range `[t_lo, t_hi]`, where `s_e` is linear,
//!
//! ```text
//! 2·∫_a^{t_hi} s_e = (t_hi − a)·(s_e(a) + s_hi)
//! 6·∫_a^{t_hi} t·s_e = (t_hi − a)·(a·(2s_e(a) + s_hi) + t_hi·(s_e(a) + 2s_hi))
//! ```
//!
//! with `a = max(x, t_lo)`. Edges sorted by `t_lo` give suffix sums of the
//! whole-edge contributions (`t_lo ≥ x`), so an evaluation costs one binary
//! search plus the edges that straddle `x` — the only terms whose
//! denominators are not small. Values are kept scaled by `2|u|²` and `6|u|²`.
//! At `x = b_0` the sum must equal the values of `P_E` from
//! [`area_centroid`](crate::geom::area_centroid), an independent formula:
//! checked exactly on construction.

use std::cmp::Ordering;

use crate::exact::{Dir, Poly, Rational, Sign};

use super::error::LocusError;
use super::minmax::{MinmaxPiece, functional, projected_rings};
use super::pair::TolerancePair;

#[derive(Clone, Debug, PartialEq)]
struct SlabEdge {
    t_lo: Rational,
    s_lo: Rational,
    t_hi: Rational,
    s_hi: Rational,
    /// `κ = +1`.
    positive: bool,
}

impl SlabEdge {
    /// `s_e(x)` for `t_lo ≤ x ≤ t_hi`.
    fn s_at(&self, x: &Rational) -> Rational {
        let dt = &self.t_hi - &self.t_lo;
        match dt.recip() {
            Some(inv) => &self.s_lo + &((&self.s_hi - &self.s_lo) * (x - &self.t_lo) * inv),
            None => self.s_lo.clone(),
        }
    }

    /// `(2∫_a^{t_hi} s, 6∫_a^{t_hi} t·s)` with the edge's sign, `s_a = s_e(a)`.
    fn tail(&self, a: &Rational, s_a: &Rational) -> (Rational, Rational) {
        let w = &self.t_hi - a;
        let two = &w * &(s_a + &self.s_hi);
        let six = &w
            * &(a * &(&(s_a + s_a) + &self.s_hi)
                + &self.t_hi * &(&(&self.s_hi + &self.s_hi) + s_a));
        if self.positive {
            (two, six)
        } else {
            (-two, -six)
        }
    }
}

/// `A`, `M` of the minmax objects of a pair for one direction, evaluated
/// directly (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxEval {
    dir: Dir,
    norm2: Rational,
    breaks: Vec<Rational>,
    /// Edges with `t_lo < t_hi`, sorted by `t_lo`.
    edges: Vec<SlabEdge>,
    /// `suffix[i]` = scaled whole contributions of `edges[i..]`.
    suffix: Vec<(Rational, Rational)>,
    inner_area: Rational,
    inner_moment: Rational,
    outer_area: Rational,
    outer_moment: Rational,
}

impl MinmaxEval {
    /// Sort the projections and prepare the suffix sums (`O(n log n)`).
    pub fn new(pair: &TolerancePair, dir: &Dir) -> Result<MinmaxEval, LocusError> {
        let (norm2, rings) = projected_rings(pair, dir)?;
        let mut breaks = Vec::new();
        let mut edges = Vec::new();
        for (ts, outer) in &rings {
            let k = ts.len();
            for i in 0..k {
                let (Some(p0), Some(p1)) = (ts.get(i), ts.get((i + 1) % k)) else {
                    continue;
                };
                breaks.push(p0.0.clone());
                let (lo, hi, falling) = match p0.0.cmp(&p1.0) {
                    Ordering::Less => (p0, p1, false),
                    Ordering::Greater => (p1, p0, true),
                    Ordering::Equal => continue,
                };
                // κ = −sign(dt)·weight: positive iff (dt < 0) == outer.
                edges.push(SlabEdge {
                    t_lo: lo.0.clone(),
                    s_lo: lo.1.clone(),
                    t_hi: hi.0.clone(),
                    s_hi: hi.1.clone(),
                    positive: falling == *outer,
                });
            }
        }
        breaks.sort();
        breaks.dedup();
        if breaks.len() < 2 {
            return Err(LocusError::Internal {
                what: "fewer than two distinct vertex projections".into(),
            });
        }
        edges.sort_by(|x, y| x.t_lo.cmp(&y.t_lo));
        let mut suffix = vec![(Rational::ZERO, Rational::ZERO); edges.len() + 1];
        for i in (0..edges.len()).rev() {
            let (Some(e), Some((a2, m6))) = (edges.get(i), suffix.get(i + 1)) else {
                continue;
            };
            let (da, dm) = e.tail(&e.t_lo, &e.s_lo);
            suffix[i] = (a2 + &da, m6 + &dm);
        }
        let inner_area = pair.inner_area().clone();
        let inner_moment = &inner_area * &functional(dir, pair.inner_centroid());
        let outer_area = pair.outer_area().clone();
        let outer_moment = &outer_area * &functional(dir, pair.outer_centroid());
        let ev = MinmaxEval {
            dir: dir.clone(),
            norm2,
            breaks,
            edges,
            suffix,
            inner_area,
            inner_moment,
            outer_area,
            outer_moment,
        };
        // The whole sweep must give area(P_E) − area(P_I) and the moment difference.
        let (Some((qa2, qm6)), Some((ea, em))) = (ev.suffix.first(), ev.scale_pair()) else {
            return Err(LocusError::Internal {
                what: "no suffix sums".into(),
            });
        };
        let (ia2, im6) = ev.scaled_inner();
        if (&ia2 + qa2) != ea || (&im6 + qm6) != em {
            return Err(LocusError::Internal {
                what: "edge integrals disagree with the area and centroid of P_E".into(),
            });
        }
        Ok(ev)
    }

    fn scaled_inner(&self) -> (Rational, Rational) {
        (
            &self.norm2 * &Rational::from_int(2) * &self.inner_area,
            &self.norm2 * &Rational::from_int(6) * &self.inner_moment,
        )
    }

    fn scale_pair(&self) -> Option<(Rational, Rational)> {
        Some((
            &self.norm2 * &Rational::from_int(2) * &self.outer_area,
            &self.norm2 * &Rational::from_int(6) * &self.outer_moment,
        ))
    }

    /// The direction.
    pub fn dir(&self) -> &Dir {
        &self.dir
    }

    /// `|u|²`.
    pub fn norm2(&self) -> &Rational {
        &self.norm2
    }

    /// The breakpoints `b_0 < … < b_N`.
    pub fn breakpoints(&self) -> &[Rational] {
        &self.breaks
    }

    /// The breakpoint `b_i`.
    pub fn breakpoint(&self, i: usize) -> Option<&Rational> {
        self.breaks.get(i)
    }

    /// Number of pieces `N`.
    pub fn piece_count(&self) -> usize {
        self.breaks.len().saturating_sub(1)
    }

    /// `b_0 = min_{P_E} t`.
    pub fn x_min(&self) -> &Rational {
        self.breaks.first().unwrap_or(&self.inner_area)
    }

    /// `X_r = max_{P_E} t`.
    pub fn x_max(&self) -> &Rational {
        self.breaks.last().unwrap_or(&self.inner_area)
    }

    /// Area of `P_I`.
    pub fn inner_area(&self) -> &Rational {
        &self.inner_area
    }

    /// `∫_{P_I} t`.
    pub fn inner_moment(&self) -> &Rational {
        &self.inner_moment
    }

    /// `(2|u|²·A(x), 6|u|²·M(x))` for any rational `x`, in `O(n)`.
    pub fn scaled_values_at(&self, x: &Rational) -> (Rational, Rational) {
        let (mut a2, mut m6) = self.scaled_inner();
        let idx = self.edges.partition_point(|e| &e.t_lo < x);
        if let Some((sa, sm)) = self.suffix.get(idx) {
            a2 += sa;
            m6 += sm;
        }
        for e in self.edges.iter().take(idx) {
            if &e.t_hi <= x {
                continue;
            }
            let (da, dm) = e.tail(x, &e.s_at(x));
            a2 += &da;
            m6 += &dm;
        }
        (a2, m6)
    }

    /// `(A(x), M(x))` for any rational `x`.
    pub fn values_at(&self, x: &Rational) -> (Rational, Rational) {
        let (a2, m6) = self.scaled_values_at(x);
        match self.norm2.recip() {
            Some(inv) => (
                a2 * &(&inv * &Rational::pow2(-1)),
                m6 * &(&inv * &Rational::from_frac(1, 6).unwrap_or_default()),
            ),
            None => (Rational::ZERO, Rational::ZERO),
        }
    }

    /// Signs of `A(x)` and `F(x) = M(x) − x·A(x)`.
    pub fn signs_at(&self, x: &Rational) -> (Sign, Sign) {
        let (a2, m6) = self.scaled_values_at(x);
        let f6 = &m6 - &(&(x * &a2) * &Rational::from_int(3));
        (a2.sign(), f6.sign())
    }

    /// `A(x)`.
    pub fn area_at(&self, x: &Rational) -> Rational {
        self.values_at(x).0
    }

    /// `M(x)`.
    pub fn moment_at(&self, x: &Rational) -> Rational {
        self.values_at(x).1
    }

    /// `F(x) = M(x) − x·A(x)`.
    pub fn f_at(&self, x: &Rational) -> Rational {
        let (a, m) = self.values_at(x);
        m - x * &a
    }

    /// `X_c(P*[x]) = M(x)/A(x)`.
    pub fn centroid_projection_at(&self, x: &Rational) -> Rational {
        let (a, m) = self.values_at(x);
        match a.recip() {
            Some(r) => m * r,
            None => Rational::ZERO,
        }
    }

    /// Piece `j` = `[b_j, b_{j+1}]` with its polynomials, from the edges
    /// spanning it (`O(n)`).
    pub fn piece(&self, j: usize) -> Option<MinmaxPiece> {
        let (lo, hi) = (self.breaks.get(j)?, self.breaks.get(j + 1)?);
        // ℓ(t) = c0 + c1·t from the edges with t_lo ≤ lo and t_hi ≥ hi.
        let (mut c0, mut c1) = (Rational::ZERO, Rational::ZERO);
        for e in self.edges.iter().take_while(|e| &e.t_lo <= lo) {
            if &e.t_hi < hi {
                continue;
            }
            let slope = (&e.s_hi - &e.s_lo) * (&e.t_hi - &e.t_lo).recip()?;
            let k0 = &e.s_lo - &(&slope * &e.t_lo);
            if e.positive {
                c0 += &k0;
                c1 += &slope;
            } else {
                c0 -= &k0;
                c1 -= &slope;
            }
        }
        let inv = self.norm2.recip()?;
        let (al, be) = (c0 * &inv, c1 * &inv);
        let (a_hi, m_hi) = self.values_at(hi);
        let half = Rational::pow2(-1);
        let third = Rational::from_frac(1, 3)?;
        let (hb, ha, tb) = (&be * &half, &al * &half, &be * &third);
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

    /// The piece holding the root of `F`, by binary search on the signs of
    /// `F` at the breakpoints (`F` strictly decreases): `(j, F(b_j) sign,
    /// F(b_{j+1}) sign)` with `F(b_j) > 0 ≥ F(b_{j+1})`; `None` when
    /// `F(b_0) ≤ 0` or `F(b_N) > 0` (impossible for a valid pair).
    pub fn root_piece(&self) -> Option<(usize, Sign, Sign)> {
        let n = self.piece_count();
        let f = |i: usize| self.breaks.get(i).map(|b| self.signs_at(b).1);
        let (s0, sn) = (f(0)?, f(n)?);
        if s0 != Sign::Positive || sn == Sign::Positive {
            return None;
        }
        let (mut lo, mut hi) = (0usize, n);
        let mut shi = sn;
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            let sm = f(mid)?;
            if sm == Sign::Positive {
                lo = mid;
            } else {
                hi = mid;
                shi = sm;
            }
        }
        Some((lo, Sign::Positive, shi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{QPoint, QRegion};
    use crate::locus::MinmaxPieces;

    #[test]
    fn direct_evaluation_matches_the_sweep() {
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
        let half = Rational::pow2(-1);
        let inner: Vec<QPoint> = outline.iter().map(|p| p.scale(&half)).collect();
        let pair = TolerancePair::new(&QRegion::simple(inner), &QRegion::simple(outline)).unwrap();
        for u in [
            Dir::from_ints(1, 0).unwrap(),
            Dir::from_ints(3, -4).unwrap(),
            Dir::from_ints(-5, 2).unwrap(),
        ] {
            let ev = MinmaxEval::new(&pair, &u).unwrap();
            let sw = MinmaxPieces::new(&pair, &u).unwrap();
            assert_eq!(ev.breakpoints(), sw.breakpoints());
            for j in 0..sw.piece_count() {
                assert_eq!(ev.piece(j), sw.piece(j), "piece {j}");
                let mid = (&sw.breakpoints()[j] + &sw.breakpoints()[j + 1]) * half.clone();
                assert_eq!(ev.values_at(&mid), (sw.area_at(&mid), sw.moment_at(&mid)));
            }
        }
    }
}
