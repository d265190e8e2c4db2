//! §4.2 of the paper (Fig. 4b): the fat non-convex comb, exactly.
//!
//! Parameters: an odd number `N ≥ 5` of strips, `L > 0`, and `ε` with strip
//! width `w = L/N` "just smaller than `ε/2`" (the only quantitative
//! condition is `w < ε/2`). `A = [−L/2, L/2]²`,
//! `P_E = [−(L+ε)/2, (L+ε)/2]²`; `P_I` is the union of the vertical strips
//! `1, 3, …, N` of `A` (the teeth) and the bottom horizontal strip.
//!
//! The text asserts: `P_I` is at least `1/(4π)`-fat; `P_E ⊆ P_I ⊕ B(ε)`;
//! `X_c(P_I) = 0`; `V(P_I)/2 < V(Q⁺[0]) < V(P_I)`; `X_c(Q⁺[0]) > L/4`; and
//! so `X_c(P*[0]) > L/16`.
//!
//! * [`comb_facts`] measures the quantities exactly by clipping.
//! * [`comb_offset_cover`] proves `P_E ⊆ P_I ⊕ B(ε)` exactly: `P_E` is cut
//!   into the axis-parallel cells of the grid of all strip coordinates, and
//!   each cell is assigned one rectangle `R` of `P_I` (a tooth or the
//!   bottom strip) with all four cell corners within `ε` of `R`; a convex
//!   cell whose corners lie in the convex set `R ⊕ B(ε)` lies in it.
//! * [`comb_volume_boundary`]: `V(Q⁺[0]) − V(P_I)` is a quadratic in `ε`
//!   (interpolated exactly from the geometry, [`super::parametric`]); its
//!   root `ε*` (algebraic) is the exact boundary: `V(Q⁺[0]) < V(P_I) ⇔
//!   ε < ε*`.
//! * [`comb_fatness_samples`] checks Definition 1 with `β = 1/(4π)` on
//!   sampled balls: `V(P_I ∩ B) ≥ V(B)/(4π) = r²/4` (π cancels), with a
//!   rational polygon inside `B` giving an exact lower bound of
//!   `V(P_I ∩ B)`, plus the exact value of the ball at a corner with radius
//!   `δ = L√2` (it contains `P_I`), which bounds the fatness from above by
//!   `V(P_I)/(2πL²)`.

use crate::exact::{Algebraic, Dir, Poly, Rational, Sign, enclosure};
use crate::geom::{QPoint, QRegion, area_centroid};

use super::convex::ring_area;
use super::convex_body::Section4Error;
use super::fatness::convex_intersection;
use super::minmax::minmax_instance;
use super::pair::TolerancePair;
use super::parametric::{interpolate_checked, q_plus_x, roots_in};
use super::slab::MinmaxEval;
use super::steiner::inscribed_disk;

/// The parameters of §4.2.
#[derive(Clone, Debug, PartialEq)]
pub struct Comb {
    /// Number of strips (odd, `≥ 5`).
    pub n: usize,
    /// Side `L` of `A`.
    pub l: Rational,
    /// `ε` (`> 2L/N`).
    pub eps: Rational,
}

fn pt(x: &Rational, y: &Rational) -> QPoint {
    QPoint::new(x.clone(), y.clone())
}

impl Comb {
    /// Validate `N` odd `≥ 5`, `L > 0`, `L/N < ε/2`.
    pub fn new(n: usize, l: Rational, eps: Rational) -> Result<Comb, Section4Error> {
        if n < 5 || n.is_multiple_of(2) || n > 100_001 {
            return Err(Section4Error::Parameter {
                name: "N",
                value: n.to_string(),
                need: "an odd number of strips ≥ 5 (at most 100001)",
            });
        }
        if l.sign() != Sign::Positive {
            return Err(Section4Error::Parameter {
                name: "L",
                value: l.to_exact_string(),
                need: "L > 0",
            });
        }
        let w = &l * &Rational::from_frac(1, n as i64).unwrap_or(Rational::ZERO);
        if &w * &Rational::from_int(2) >= eps {
            return Err(Section4Error::Parameter {
                name: "ε",
                value: eps.to_exact_string(),
                need: "strip width L/N < ε/2",
            });
        }
        Ok(Comb { n, l, eps })
    }

    /// Strip width `w = L/N`.
    pub fn width(&self) -> Rational {
        &self.l * &Rational::from_frac(1, self.n as i64).unwrap_or(Rational::ZERO)
    }

    /// Strip coordinates `x_k = −L/2 + k·w`, `k = 0 … N`.
    fn xs(&self) -> Vec<Rational> {
        let h = &self.l * &Rational::pow2(-1);
        let w = self.width();
        (0..=self.n)
            .map(|k| &(&w * &Rational::from_int(k as i64)) - &h)
            .collect()
    }

    /// The comb `P_I` as one simple polygon (counter-clockwise) and the
    /// square `P_E`.
    pub fn regions(&self) -> (QRegion, QRegion) {
        let h = &self.l * &Rational::pow2(-1);
        let yb = &self.width() - &h;
        let xs = self.xs();
        let (bot, top) = (-h.clone(), h.clone());
        let mut ring = vec![pt(&xs[0], &bot), pt(&xs[self.n], &bot)];
        for i in (0..=(self.n - 1) / 2).rev() {
            ring.push(pt(&xs[2 * i + 1], &top));
            ring.push(pt(&xs[2 * i], &top));
            if i > 0 {
                ring.push(pt(&xs[2 * i], &yb));
                ring.push(pt(&xs[2 * i - 1], &yb));
            }
        }
        let o = (&self.l + &self.eps) * Rational::pow2(-1);
        let outer = QRegion::simple(vec![
            pt(&-o.clone(), &-o.clone()),
            pt(&o, &-o.clone()),
            pt(&o, &o),
            pt(&-o.clone(), &o),
        ]);
        (QRegion::simple(ring), outer)
    }

    /// The rectangles `[x0, x1] × [y0, y1]` of `P_I` (teeth and the bottom
    /// strip; they overlap only on the bottom strip under the teeth).
    fn rects(&self) -> Vec<[Rational; 4]> {
        let h = &self.l * &Rational::pow2(-1);
        let yb = &self.width() - &h;
        let xs = self.xs();
        let mut r: Vec<[Rational; 4]> = (0..=(self.n - 1) / 2)
            .map(|i| {
                [
                    xs[2 * i].clone(),
                    xs[2 * i + 1].clone(),
                    -h.clone(),
                    h.clone(),
                ]
            })
            .collect();
        r.push([-h.clone(), h.clone(), -h.clone(), yb]);
        r
    }

    /// Disjoint rectangles covering `P_I` (teeth, and the bottom strip
    /// under the gaps).
    fn disjoint_rects(&self) -> Vec<[Rational; 4]> {
        let h = &self.l * &Rational::pow2(-1);
        let yb = &self.width() - &h;
        let xs = self.xs();
        let mut r = Vec::new();
        for k in 0..self.n {
            if k % 2 == 0 {
                r.push([xs[k].clone(), xs[k + 1].clone(), -h.clone(), h.clone()]);
            } else {
                r.push([xs[k].clone(), xs[k + 1].clone(), -h.clone(), yb.clone()]);
            }
        }
        r
    }

    /// The exact instance as JSON.
    pub fn to_json(&self) -> serde_json::Value {
        let (i, o) = self.regions();
        let ring = |r: &QRegion| -> Vec<[String; 2]> {
            r.outline.iter().map(|p| p.to_strings()).collect()
        };
        serde_json::json!({
            "N": self.n,
            "L": self.l.to_exact_string(),
            "epsilon": self.eps.to_exact_string(),
            "strip_width": self.width().to_exact_string(),
            "inner": ring(&i),
            "outer": ring(&o),
        })
    }
}

/// §4.2's quantities measured exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct CombFacts {
    /// `V(P_I)`.
    pub v_inner: Rational,
    /// `c(P_I)`.
    pub c_inner: QPoint,
    /// `V(Q⁺[0])`.
    pub v_q: Rational,
    /// `X_c(Q⁺[0])`.
    pub xc_q: Rational,
    /// `X_c(P*[0])` by clipping.
    pub xc_pstar: Rational,
    /// `X_c(P*[0])` from the piecewise polynomials.
    pub xc_pstar_poly: Rational,
}

/// Measure the quantities of §4.2 on the exact instance.
pub fn comb_facts(c: &Comb) -> Result<CombFacts, Section4Error> {
    let (inner, outer) = c.regions();
    let pair = TolerancePair::new(&inner, &outer)?;
    let (v_inner, c_inner) =
        area_centroid(&inner).ok_or_else(|| Section4Error::Internal("empty P_I".into()))?;
    let (v_q, m_q) = q_plus_x(&inner, &outer, &Rational::ZERO);
    let xc_q = &m_q * &v_q.recip().unwrap_or(Rational::ZERO);
    let u = Dir::from_ints(1, 0).ok_or_else(|| Section4Error::Internal("dir".into()))?;
    let xc_pstar = minmax_instance(&pair, &u, &Rational::ZERO).centroid.x;
    let xc_pstar_poly = MinmaxEval::new(&pair, &u)?.centroid_projection_at(&Rational::ZERO);
    Ok(CombFacts {
        v_inner,
        c_inner,
        v_q,
        xc_q,
        xc_pstar,
        xc_pstar_poly,
    })
}

fn dist2_rect(p: &QPoint, r: &[Rational; 4]) -> Rational {
    let clamp = |v: &Rational, lo: &Rational, hi: &Rational| -> Rational {
        if v < lo {
            lo - v
        } else if v > hi {
            v - hi
        } else {
            Rational::ZERO
        }
    };
    clamp(&p.x, &r[0], &r[1]).square() + clamp(&p.y, &r[2], &r[3]).square()
}

/// The exact cover proof of `P_E ⊆ P_I ⊕ B(ε)`: the number of cells and
/// the cells without a covering rectangle (none when the inclusion is
/// proven).
#[derive(Clone, Debug, PartialEq)]
pub struct OffsetCover {
    /// Cells of the grid.
    pub cells: usize,
    /// Lower-left corners of the cells no single rectangle covers.
    pub uncovered: Vec<QPoint>,
    /// The largest corner-to-assigned-rectangle squared distance used.
    pub worst2: Rational,
}

/// Prove `P_E ⊆ P_I ⊕ B(ε)` exactly (see the [module docs](self)).
pub fn comb_offset_cover(c: &Comb) -> OffsetCover {
    let h = &c.l * &Rational::pow2(-1);
    let o = (&c.l + &c.eps) * Rational::pow2(-1);
    let mut xs = vec![-o.clone()];
    xs.extend(c.xs());
    xs.push(o.clone());
    let ys = [-o.clone(), -h.clone(), &c.width() - &h, h.clone(), o];
    let rects = c.rects();
    let e2 = c.eps.square();
    let mut out = OffsetCover {
        cells: 0,
        uncovered: Vec::new(),
        worst2: Rational::ZERO,
    };
    for xw in xs.windows(2) {
        for yw in ys.windows(2) {
            out.cells += 1;
            let corners = [
                pt(&xw[0], &yw[0]),
                pt(&xw[1], &yw[0]),
                pt(&xw[1], &yw[1]),
                pt(&xw[0], &yw[1]),
            ];
            let best = rects
                .iter()
                .map(|r| {
                    corners
                        .iter()
                        .map(|p| dist2_rect(p, r))
                        .fold(Rational::ZERO, |a, b| Rational::max(&a, &b))
                })
                .fold(None::<Rational>, |a, b| match a {
                    Some(x) if x <= b => Some(x),
                    _ => Some(b),
                });
            match best {
                Some(d) if d <= e2 => out.worst2 = Rational::max(&out.worst2, &d),
                _ => out.uncovered.push(corners[0].clone()),
            }
        }
    }
    out
}

/// The exact boundary in `ε` of `V(Q⁺[0]) < V(P_I)` for fixed `N`, `L`.
#[derive(Clone, Debug)]
pub struct CombVolumeBoundary {
    /// `V(Q⁺[0]) − V(P_I)` as a polynomial in `ε` (exact).
    pub gap: Poly,
    /// The roots of `gap` above `2L/N` (the smallest admissible `ε`).
    pub roots: Vec<Algebraic>,
    /// Sign of `gap` just above `2L/N`.
    pub sign_at_start: Sign,
}

/// [`CombVolumeBoundary`] for `N`, `L`.
pub fn comb_volume_boundary(n: usize, l: &Rational) -> Result<CombVolumeBoundary, Section4Error> {
    let w2 = l * &Rational::from_frac(2, n as i64).unwrap_or(Rational::ZERO);
    let nodes: Vec<Rational> = (1..=6)
        .map(|j| &w2 * &(Rational::ONE + Rational::from_frac(j, 3).unwrap_or(Rational::ONE)))
        .collect();
    let gap = interpolate_checked(&nodes, 3, |e| {
        let comb = Comb::new(n, l.clone(), e.clone())?;
        let (inner, outer) = comb.regions();
        let (vi, _) = area_centroid(&inner).ok_or_else(|| Section4Error::Internal("P_I".into()))?;
        let (vq, _) = q_plus_x(&inner, &outer, &Rational::ZERO);
        Ok(vq - vi)
    })?;
    let far = &w2 * &Rational::from_int(1 << 20);
    let roots = roots_in(&gap, &w2, &far);
    let sign_at_start = gap.sign_at(&w2);
    Ok(CombVolumeBoundary {
        gap,
        roots,
        sign_at_start,
    })
}

/// Result of [`comb_fatness_samples`].
#[derive(Clone, Debug, PartialEq)]
pub struct CombFatness {
    /// Balls where `V(P_I ∩ B) ≥ V(B)/(4π)` was proven exactly.
    pub proven: usize,
    /// Balls where the rational lower bound did not suffice.
    pub undecided: usize,
    /// `V(P_I)/(2L²)`: the fatness is at most this over `π` (corner ball of
    /// radius `δ = L√2`, which contains `P_I`).
    pub corner_ratio_times_pi: Rational,
    /// `true` when that corner ball itself satisfies `V(P_I) ≥ δ²/4`.
    pub corner_ok: bool,
}

/// Sampled check of "`P_I` is at least `1/(4π)`-fat" (see the [module
/// docs](self)): centres at every vertex of `P_I` and at the centre of
/// every tooth, radii `j/4 · r₀` (`j = 1…4`, `r₀ ≤ R(p)` rational).
pub fn comb_fatness_samples(c: &Comb, m: usize) -> CombFatness {
    let (inner, _) = c.regions();
    let rects = c.disjoint_rects();
    let mut centres: Vec<QPoint> = inner.outline.clone();
    for r in c.rects().iter().take(c.n.div_ceil(2)) {
        let half = Rational::pow2(-1);
        centres.push(pt(&((&r[0] + &r[1]) * &half), &((&r[2] + &r[3]) * &half)));
    }
    let mut proven = 0;
    let mut undecided = 0;
    for p in &centres {
        let r2 = inner
            .outline
            .iter()
            .map(|q| (q - p).norm2())
            .fold(Rational::ZERO, |a, b| Rational::max(&a, &b));
        let r0 = enclosure::sqrt(&r2, 24)
            .map(|e| e.lo)
            .unwrap_or(Rational::ZERO);
        for j in 1..=4 {
            let r = &r0 * &Rational::from_frac(j, 4).unwrap_or(Rational::ONE);
            if r.is_zero() {
                continue;
            }
            let k = inscribed_disk(p, &r, m);
            let inside: Rational = rects
                .iter()
                .map(|rc| {
                    let ring = vec![
                        pt(&rc[0], &rc[2]),
                        pt(&rc[1], &rc[2]),
                        pt(&rc[1], &rc[3]),
                        pt(&rc[0], &rc[3]),
                    ];
                    ring_area(&convex_intersection(&ring, &k))
                })
                .sum();
            if inside * Rational::from_int(4) >= r.square() {
                proven += 1;
            } else {
                undecided += 1;
            }
        }
    }
    let (v, _) = area_centroid(&inner).unwrap_or((Rational::ZERO, QPoint::from_ints(0, 0)));
    let d2 = Rational::from_int(2) * c.l.square();
    CombFatness {
        proven,
        undecided,
        corner_ratio_times_pi: &v * &d2.recip().unwrap_or(Rational::ZERO),
        corner_ok: &v * &Rational::from_int(4) >= d2,
    }
}
