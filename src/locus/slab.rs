//! Direct evaluation of the minmax area `A(x)`, moment `M(x)` and the
//! witness centroid at any value `x`, and of the polynomials on one slab,
//! after one `O(n log n)` sort — without sweeping every piece, and on
//! **integers** for every edge that a level line does not cut.
//!
//! Same conventions as [`super::minmax`]: `t = ⟨u, p⟩`, `s = ⟨u⊥, p⟩`, the
//! section length of `Q` is `ℓ(t) = Σ_e κ_e·s_e(t)` over the edges of `P_E`
//! and `P_I` crossing the level (`κ_e = ±1`), and `A(x) = area(P_I) +
//! ∫_x^∞ ℓ/|u|²`, `M(x) = ∫_{P_I} t + ∫_x^∞ t·ℓ/|u|²`. The section of `Q`
//! at level `t` is a union of intervals `[s_l, s_u]` with `κ = +1` on the
//! upper and `−1` on the lower ends, so `∫ s ds` over it is
//! `Σ_e κ_e·s_e(t)²/2` and `S(x) = ∫_{P*[x]} s = ∫_{P_I} s + ∫_x^∞
//! Σ κ_e s_e²/(2|u|²)`. Each edge contributes independently: over its
//! `t`-range `[t_lo, t_hi]`, where `s_e` is linear, with `w = t_hi − a`,
//!
//! ```text
//! 2·∫_a^{t_hi} s_e   = w·(s_e(a) + s_hi)
//! 6·∫_a^{t_hi} t·s_e = w·(a·(2s_e(a) + s_hi) + t_hi·(s_e(a) + 2s_hi))
//! 3·∫_a^{t_hi} s_e²  = w·(s_e(a)² + s_e(a)·s_hi + s_hi²)
//! ```
//!
//! with `a = max(x, t_lo)`.
//!
//! **Integer frame.** The vertices are taken on the pair's common
//! denominator and the direction on its own
//! ([`IntegerRings`](super::integer_rings::IntegerRings)), so every vertex
//! has integer scaled projections `(T, S) = K·(t, s)`. A whole edge then
//! contributes *integers* `K²·(2∫s)`, `K³·(6∫t·s)`, `K³·(3∫s²)`. Edges
//! sorted by `t_lo` give integer suffix sums of the whole-edge
//! contributions (`t_lo ≥ x`), so an evaluation costs one binary search, a
//! scan for the edges that straddle `x` (integer comparisons) and a few
//! rational operations for those edges only — the only terms whose
//! denominators are not small. Values are returned scaled by `2|u|²` and
//! `6|u|²` (or unscaled). At `x = b_0` the sums must equal the values of
//! `P_E` from [`area_centroid`](crate::geom::area_centroid), an independent
//! formula: checked exactly on construction, for `A`, `M` and `S`.

use std::cmp::Ordering;
use std::sync::OnceLock;

use dashu::integer::IBig;

use crate::exact::{Dir, Rational, Sign};
use crate::geom::QPoint;

use super::error::LocusError;
use super::minmax::{MinmaxPiece, MinmaxTotals, piece_from_density};
use super::pair::TolerancePair;

/// An edge in the integer frame, `T_lo < T_hi`.
#[derive(Clone, Debug, PartialEq)]
struct SlabEdge {
    t_lo: IBig,
    s_lo: IBig,
    t_hi: IBig,
    s_hi: IBig,
    /// `κ = +1`.
    positive: bool,
}

/// Scaled integrals `(K²·2∫s, K³·6∫t·s, K³·3∫s²)`.
#[derive(Clone, Debug, PartialEq, Default)]
struct Sums {
    two: IBig,
    six: IBig,
    ss: IBig,
}

/// The same with rational values (edges cut by the level line).
type QSums = (Rational, Rational, Rational);

impl SlabEdge {
    /// The whole edge's integrals (integers), with its sign.
    fn whole(&self) -> Sums {
        let (a, sa, th, sh) = (&self.t_lo, &self.s_lo, &self.t_hi, &self.s_hi);
        let w = th - a;
        let two = &w * &(sa + sh);
        let six = &w * &(a * &(sa + sa + sh) + th * &(sh + sh + sa));
        let ss = &w * &(sa * sa + sa * sh + sh * sh);
        if self.positive {
            Sums { two, six, ss }
        } else {
            Sums {
                two: -two,
                six: -six,
                ss: -ss,
            }
        }
    }

    /// The integrals over `[x, T_hi]` for `T_lo < x < T_hi` (rational `x`,
    /// scaled), with its sign.
    fn tail(&self, x: &Rational) -> Option<QSums> {
        let q = |v: &IBig| Rational::from_ibig(v.clone());
        let (tl, sl, th, sh) = (q(&self.t_lo), q(&self.s_lo), q(&self.t_hi), q(&self.s_hi));
        let inv = (&th - &tl).recip()?;
        let sa = &sl + &((&sh - &sl) * (x - &tl) * inv);
        let w = &th - x;
        let two = &w * &(&sa + &sh);
        let six = &w * &(x * &(&(&sa + &sa) + &sh) + &th * &(&(&sh + &sh) + &sa));
        let ss = &w * &(&(&sa * &sa) + &(&(&sa * &sh) + &(&sh * &sh)));
        Some(if self.positive {
            (two, six, ss)
        } else {
            (-two, -six, -ss)
        })
    }
}

/// A scaled level `X = K·x`, with `⌊X⌋` for integer comparisons.
struct Level {
    x: Rational,
    floor: IBig,
    integral: bool,
}

impl Level {
    fn new(x: Rational) -> Level {
        let floor = x.floor();
        let integral = x.denom() == &dashu::integer::UBig::ONE;
        Level { x, floor, integral }
    }

    fn of_int(t: &IBig) -> Level {
        Level {
            x: Rational::from_ibig(t.clone()),
            floor: t.clone(),
            integral: true,
        }
    }

    /// `T < X`.
    fn above(&self, t: &IBig) -> bool {
        if self.integral {
            t < &self.floor
        } else {
            t <= &self.floor
        }
    }

    /// `T > X`.
    fn below(&self, t: &IBig) -> bool {
        t > &self.floor
    }
}

/// `A`, `M` of the minmax objects of a pair for one direction, evaluated
/// directly (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxEval {
    totals: MinmaxTotals,
    /// `K`, the scale of `T` (areas scale by `K²`, moments by `K³`).
    k: Rational,
    /// Sorted distinct scaled vertex projections `B_0 < … < B_N`.
    breaks: Vec<IBig>,
    /// The same in units of `t` (`B_i/K`), built on first use.
    breaks_q: OnceLock<Vec<Rational>>,
    x_min: Rational,
    x_max: Rational,
    /// Edges with `T_lo < T_hi`, sorted by `T_lo`.
    edges: Vec<SlabEdge>,
    /// `suffix[i]` = whole contributions of `edges[i..]`.
    suffix: Vec<Sums>,
    /// `∫_{P_I} s` and `∫_{P_E} s`.
    inner_s: Rational,
    outer_s: Rational,
    /// `(2|u|²·area(P_I), 6|u|²·∫_{P_I} t, 6|u|²·∫_{P_I} s)`, `1/K²`, `1/K³`.
    base: QSums,
    inv_k2: Rational,
    inv_k3: Rational,
    /// `K²·2|u|²·area(P_I)` and `K³·6|u|²·∫_{P_I} t`: the sign of `F` at a
    /// scaled level `X` is that of `K³·6|u|²·F = c_m + six − X·(c_a + 3·two)`
    /// with `c_a = 3·K²·2|u|²·area(P_I)`, `c_m = K³·6|u|²·∫_{P_I} t`.
    sign_base: (Rational, Rational, Rational),
}

impl MinmaxEval {
    /// Project on integers, sort, and prepare the suffix sums
    /// (`O(n log n)`); the totals are checked against `P_E`'s.
    pub fn new(pair: &TolerancePair, dir: &Dir) -> Result<MinmaxEval, LocusError> {
        let totals = MinmaxTotals::new(pair, dir)?;
        let internal = |what: &str| LocusError::Internal {
            what: what.to_string(),
        };
        let (_, k, rings) = pair.integer_rings().project(dir);
        let mut breaks = Vec::new();
        let mut edges = Vec::new();
        for (ts, outer) in &rings {
            let n = ts.len();
            for i in 0..n {
                let (Some(p0), Some(p1)) = (ts.get(i), ts.get((i + 1) % n)) else {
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
        breaks.sort_unstable();
        breaks.dedup();
        if breaks.len() < 2 {
            return Err(internal("fewer than two distinct vertex projections"));
        }
        edges.sort_unstable_by(|x, y| x.t_lo.cmp(&y.t_lo));
        let mut suffix = vec![Sums::default(); edges.len() + 1];
        for i in (0..edges.len()).rev() {
            let (Some(e), Some(next)) = (edges.get(i), suffix.get(i + 1)) else {
                continue;
            };
            let w = e.whole();
            let s = Sums {
                two: &next.two + &w.two,
                six: &next.six + &w.six,
                ss: &next.ss + &w.ss,
            };
            suffix[i] = s;
        }
        let k = Rational::from_ubig(k);
        let (k2, k3) = (k.square(), k.powi(3));
        let perp = |c: &QPoint| dir.x() * &c.y - dir.y() * &c.x;
        let inner_s = pair.inner_area() * &perp(pair.inner_centroid());
        let outer_s = pair.outer_area() * &perp(pair.outer_centroid());
        let q = |v: Option<&IBig>| v.map(|b| Rational::from_ibig(b.clone()));
        let (Some(b0), Some(bn), Some(kinv)) = (q(breaks.first()), q(breaks.last()), k.recip())
        else {
            return Err(internal("no breakpoints"));
        };
        let (ia, im) = totals.scaled_inner();
        let is = totals.norm2() * &Rational::from_int(6) * &inner_s;
        let (Some(inv_k2), Some(inv_k3)) = (k2.recip(), k3.recip()) else {
            return Err(internal("zero scale"));
        };
        let sign_base = (&ia * &k2, &ia * &k2 * &Rational::from_int(3), &im * &k3);
        let ev = MinmaxEval {
            sign_base,
            base: (ia, im, is),
            inv_k2,
            inv_k3,
            totals,
            x_min: b0 * &kinv,
            x_max: bn * &kinv,
            k,
            breaks,
            breaks_q: OnceLock::new(),
            edges,
            suffix,
            inner_s,
            outer_s,
        };
        // The whole sweep must give area(P_E) − area(P_I), and the moment
        // differences in t and in s.
        let Some(all) = ev.suffix.first() else {
            return Err(internal("no suffix sums"));
        };
        let (a2, m6, s6) = ev.combine(&ev.int_sums(all));
        let (ea, em) = ev.totals.scaled_outer();
        let es = ev.totals.norm2() * &Rational::from_int(6) * &ev.outer_s;
        if a2 != ea || m6 != em || s6 != es {
            return Err(internal(
                "edge integrals disagree with the area and centroid of P_E",
            ));
        }
        Ok(ev)
    }

    fn int_sums(&self, s: &Sums) -> QSums {
        let q = |v: &IBig| Rational::from_ibig(v.clone());
        (q(&s.two), q(&s.six), q(&s.ss))
    }

    /// Raw scaled sums `Σ κ·(…)` over the part of every edge above the
    /// level.
    fn raw_sums(&self, lv: &Level) -> QSums {
        let idx = self.edges.partition_point(|e| lv.above(&e.t_lo));
        let (mut two, mut six, mut ss) = match self.suffix.get(idx) {
            Some(s) => self.int_sums(s),
            None => (Rational::ZERO, Rational::ZERO, Rational::ZERO),
        };
        for e in self.edges.iter().take(idx) {
            if !lv.below(&e.t_hi) {
                continue;
            }
            if let Some((a, m, s)) = e.tail(&lv.x) {
                two += &a;
                six += &m;
                ss += &s;
            }
        }
        (two, six, ss)
    }

    /// `(2|u|²·A, 6|u|²·M, 6|u|²·S)` from raw sums.
    fn combine(&self, raw: &QSums) -> QSums {
        let (ia, im, is) = &self.base;
        let (two, six, ss) = raw;
        (
            ia + &(two * &self.inv_k2),
            im + &(six * &self.inv_k3),
            is + &(ss * &self.inv_k3),
        )
    }

    fn level(&self, x: &Rational) -> Level {
        Level::new(x * &self.k)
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

    /// The breakpoints `b_0 < … < b_N`.
    pub fn breakpoints(&self) -> &[Rational] {
        self.breaks_q.get_or_init(|| {
            let kinv = self.k.recip().unwrap_or(Rational::ONE);
            self.breaks
                .iter()
                .map(|b| Rational::from_ibig(b.clone()) * &kinv)
                .collect()
        })
    }

    /// The breakpoint `b_i`.
    pub fn breakpoint(&self, i: usize) -> Option<&Rational> {
        self.breakpoints().get(i)
    }

    /// Number of pieces `N`.
    pub fn piece_count(&self) -> usize {
        self.breaks.len().saturating_sub(1)
    }

    /// `b_0 = min_{P_E} t`.
    pub fn x_min(&self) -> &Rational {
        &self.x_min
    }

    /// `X_r = max_{P_E} t`.
    pub fn x_max(&self) -> &Rational {
        &self.x_max
    }

    /// Area of `P_I`.
    pub fn inner_area(&self) -> &Rational {
        self.totals.inner_area()
    }

    /// `∫_{P_I} t`.
    pub fn inner_moment(&self) -> &Rational {
        self.totals.inner_moment()
    }

    /// `(2|u|²·A(x), 6|u|²·M(x))` for any rational `x`.
    pub fn scaled_values_at(&self, x: &Rational) -> (Rational, Rational) {
        let (a2, m6, _) = self.combine(&self.raw_sums(&self.level(x)));
        (a2, m6)
    }

    /// `(A(x), M(x))` for any rational `x`.
    pub fn values_at(&self, x: &Rational) -> (Rational, Rational) {
        let (a2, m6) = self.scaled_values_at(x);
        self.totals
            .unscale(&a2, &m6)
            .unwrap_or((Rational::ZERO, Rational::ZERO))
    }

    /// `(A(b_i), M(b_i))` at breakpoint `i`.
    pub fn values_at_break(&self, i: usize) -> Option<(Rational, Rational)> {
        let b = self.breaks.get(i)?;
        let (a2, m6, _) = self.combine(&self.raw_sums(&Level::of_int(b)));
        self.totals.unscale(&a2, &m6)
    }

    /// Signs of `A` and of `F = M − x·A` at the scaled level: only the
    /// area and `t`-moment sums, integers except for the edges the level
    /// cuts, combined with the constants of `sign_base` (all scale factors
    /// are positive).
    fn signs_at_level(&self, lv: &Level) -> (Sign, Sign) {
        let idx = self.edges.partition_point(|e| lv.above(&e.t_lo));
        let (mut two, mut six) = match self.suffix.get(idx) {
            Some(s) => (s.two.clone(), s.six.clone()),
            None => (IBig::ZERO, IBig::ZERO),
        };
        let (ka, ca, cm) = &self.sign_base;
        let cut: Vec<&SlabEdge> = self
            .edges
            .iter()
            .take(idx)
            .filter(|e| lv.below(&e.t_hi))
            .collect();
        if lv.integral && cut.is_empty() {
            // Integer level, no cut edge: K³·6|u|²·F = c_m + six − X·(c_a + 3·two).
            let three_two_x = &(&two * &IBig::from(3u8)) * &lv.floor;
            six -= &three_two_x;
            let x = Rational::from_ibig(lv.floor.clone());
            let f = cm + &Rational::from_ibig(six) - &(&x * ca);
            return ((ka + &Rational::from_ibig(two)).sign(), f.sign());
        }
        let (mut q2, mut q6) = (
            Rational::from_ibig(std::mem::take(&mut two)),
            Rational::from_ibig(std::mem::take(&mut six)),
        );
        for e in cut {
            if let Some((a, m, _)) = e.tail(&lv.x) {
                q2 += &a;
                q6 += &m;
            }
        }
        let f = cm + &q6 - &(&lv.x * &(ca + &(&q2 * &Rational::from_int(3))));
        ((ka + &q2).sign(), f.sign())
    }

    /// Signs of `A(x)` and `F(x) = M(x) − x·A(x)`.
    pub fn signs_at(&self, x: &Rational) -> (Sign, Sign) {
        self.signs_at_level(&self.level(x))
    }

    /// Signs of `A(b_i)` and `F(b_i)` at breakpoint `i`.
    pub fn signs_at_break(&self, i: usize) -> Option<(Sign, Sign)> {
        self.breaks
            .get(i)
            .map(|b| self.signs_at_level(&Level::of_int(b)))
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

    /// `(area, centroid)` of `P*[x]`, exactly, from `A(x)`, `M(x)` and
    /// `S(x) = ∫_{P*[x]} s`: with `c_t = M/A`, `c_s = S/A` the centroid is
    /// `((a·c_t − b·c_s), (b·c_t + a·c_s))/|u|²` for `u = (a, b)` (the
    /// inverse of `t = a·x + b·y`, `s = a·y − b·x`). `None` only if
    /// `A(x) = 0`, which a valid pair excludes.
    pub fn instance_at(&self, x: &Rational) -> Option<(Rational, QPoint)> {
        let (a2, m6, s6) = self.combine(&self.raw_sums(&self.level(x)));
        let inv_a = a2.recip()?;
        // c_t = M/A = (m6/6)/(a2/2) = m6/(3·a2); likewise c_s.
        let third = Rational::from_frac(1, 3)?;
        let ct = &m6 * &inv_a * &third;
        let cs = &s6 * &inv_a * &third;
        let inv_n = self.norm2().recip()?;
        let (a, b) = (self.dir().x(), self.dir().y());
        let c = QPoint::new((a * &ct - b * &cs) * &inv_n, (b * &ct + a * &cs) * &inv_n);
        Some((a2 * &Rational::pow2(-1) * &inv_n, c))
    }

    /// Piece `j` = `[b_j, b_{j+1}]` with its polynomials, from the edges
    /// spanning it (`O(n)`).
    pub fn piece(&self, j: usize) -> Option<MinmaxPiece> {
        let (blo, bhi) = (self.breaks.get(j)?, self.breaks.get(j + 1)?);
        // ℓ(t) = c1·t + C0/K over the edges with T_lo ≤ B_j and T_hi ≥ B_{j+1}:
        // s_e(t) = slope·t + (S_lo − slope·T_lo)/K.
        let (mut c0, mut c1) = (Rational::ZERO, Rational::ZERO);
        for e in self.edges.iter().take_while(|e| &e.t_lo <= blo) {
            if &e.t_hi < bhi {
                continue;
            }
            let dt = Rational::from_ibig(&e.t_hi - &e.t_lo);
            let slope = Rational::from_ibig(&e.s_hi - &e.s_lo) * dt.recip()?;
            let k0 =
                Rational::from_ibig(e.s_lo.clone()) - &slope * &Rational::from_ibig(e.t_lo.clone());
            if e.positive {
                c0 += &k0;
                c1 += &slope;
            } else {
                c0 -= &k0;
                c1 -= &slope;
            }
        }
        let inv = self.norm2().recip()?;
        let kinv = self.k.recip()?;
        let (al, be) = (c0 * &kinv * &inv, c1 * &inv);
        let (lo, hi) = (
            Rational::from_ibig(blo.clone()) * &kinv,
            Rational::from_ibig(bhi.clone()) * &kinv,
        );
        let (a_hi, m_hi) = self.values_at_break(j + 1)?;
        piece_from_density(&lo, &hi, al, be, a_hi, m_hi)
    }

    /// The piece holding the root of `F`, by binary search on the exact
    /// signs of `F` at the breakpoints (`F` strictly decreases): `(j, F(b_j)
    /// sign, F(b_{j+1}) sign)` with `F(b_j) > 0 ≥ F(b_{j+1})`; `None` when
    /// `F(b_0) ≤ 0` or `F(b_N) > 0` (impossible for a valid pair).
    pub fn root_piece(&self) -> Option<(usize, Sign, Sign)> {
        let n = self.piece_count();
        let f = |i: usize| self.signs_at_break(i).map(|s| s.1);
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
