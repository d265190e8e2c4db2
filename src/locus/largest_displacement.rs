//! The largest displacement of the centre of mass in one direction
//! (Theorem 2) as an exact algebraic number, and Lemma 1 as a statement
//! checked exactly on each instance.
//!
//! # What is computed and why it is the right number
//!
//! With the notation of [`super::minmax`] (functional `t = ⟨u, p⟩`, area
//! `A(x)` and moment `M(x)` of `P*[x]`, density `δ_Q ≥ 0` of the tolerance
//! zone `Q`), let `F(x) = M(x) − x·A(x) = A(x)·(X_c(P*[x]) − x)`.
//!
//! *Derivatives.* `A(x) = area(P_I) + ∫_x^∞ δ_Q` and
//! `M(x) = ∫_{P_I} t + ∫_x^∞ t·δ_Q(t) dt`, so on every piece
//! `A′ = −δ_Q`, `M′ = x·A′`, hence
//!
//! ```text
//! F′(x) = M′ − A − x·A′ = −A(x),
//! G(x) := X_c(P*[x]) = M/A,   G′(x) = (M′A − MA′)/A² = δ_Q(x)·F(x)/A(x)².
//! ```
//!
//! With [`Lemma1Proof::Full`] these are checked per piece as exact
//! polynomial identities (`A_j′ = −δ_j`, `M_j′ = x·A_j′`, `F_j′ = −A_j`),
//! continuity of `A` and `M` across breakpoints is checked, and `A_j > 0` on
//! the closed piece is proven by a Sturm count (no root of `A_j` in
//! `(lo, hi]`, and `A_j(lo) > 0`). With [`Lemma1Proof::Monotone`] (the
//! default of the locus, `O(1)` exact operations per piece) the identities
//! hold by construction of the coefficients and are not re-checked, and
//! `A_j > 0` follows from `A_j′ = −δ_j ≤ 0` and `A_j(hi) > 0`. In both modes
//! `δ_j ≥ 0` on the piece is proven exactly (linear: both ends `≥ 0`) and
//! every sign below is exact; nothing is sampled. Outside the pieces `F` is linear with slopes
//! `−area(P_E)` (below) and `−area(P_I)` (above). So `F` is continuous and
//! strictly decreasing on ℝ, and with `F(b_0) > 0 > F(b_N)` (checked) it has
//! exactly one root `m`, found in the piece where `F` changes sign and
//! isolated from that piece's cubic `F_j` by a Sturm count
//! ([`Algebraic::new`]). The isolating interval is first narrowed to
//! `2^-`[`ISOLATION_BITS`] by Newton's method (iterates rounded to dyadics);
//! the narrowed bracket is accepted only after the exact signs `F_j(l) > 0 ≥
//! F_j(h)` — with `F_j` strictly decreasing on the piece that proves the
//! root is in `(l, h]` — and the Sturm count confirms it; otherwise the
//! whole piece is used. The guesses decide nothing.
//!
//! *Theorem 2 from `F(m) = 0`.* For any instance `P_I ⊆ P ⊆ P_E`,
//! `∫_P (t − m) = ∫_{P_I} (t − m) + ∫_{P∖P_I} (t − m) ≤ ∫_{P_I} (t − m) +
//! ∫_{Q⁺[m]} (t − m) = F(m) = 0`, because `P∖P_I ⊆ Q` and `t − m > 0`
//! exactly on `Q⁺[m]`. So `X_c(P) ≤ m` for every instance, with equality for
//! `P*[m]`: `m` is the largest displacement, and the half-plane
//! `{⟨u, p⟩ ≤ m}` contains `COM(P_I, P_E)` and touches it. This argument
//! needs only the exact fact `F(m) = 0`.
//!
//! *Lemma 1, as stated in the paper* (origin at `c(P_I)`: the paper's
//! `0 ≤ x ≤ X_r` is `t(c(P_I)) ≤ x ≤ X_r` here):
//! (a) exactly one `m` in `[t(c_I), X_r]` with `X_c(P*[m]) = m` — from the
//! above, plus `F(t(c_I)) ≥ 0` (checked) and `m < X_r`;
//! (b) `x < X_c(P*[x]) ≤ m` for `x < m` — `F(x) > 0` there and `G′ ≥ 0`, so
//! `G(x) ≤ G(m) = m`;
//! (c) `X_c(P*[x]) < m` for `m < x ≤ X_r` — `G′ ≤ 0` there gives `≤`, and
//! `G(x) < m` iff `δ_Q` is not almost everywhere zero on `(m, x)`. When the
//! tolerance zone has no area just above `m` (for instance `P_I` fills
//! `P_E`'s whole cross-section there), `P*[x] = P*[m]` up to a null set
//! and **(c) fails** as stated. The witness records which case holds
//! ([`StrictAfterM`]), with the exact range where (c) fails.

use crate::exact::{Algebraic, Dir, Poly, RInterval, Rational, Sign};

use super::error::LocusError;
use super::minmax::{MinmaxPiece, MinmaxPieces, functional};
use super::pair::TolerancePair;
use super::slab::MinmaxEval;

/// How the facts of Lemma 1 are proven (all exact; see the [module
/// docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Lemma1Proof {
    /// On every piece: re-check the polynomial identities and continuity,
    /// and prove `A > 0` by a Sturm count of `A` on the piece.
    #[default]
    Full,
    /// On every piece: prove `A > 0` from `A′ = −δ ≤ 0` (by construction)
    /// and `A(hi) > 0`, and record the signs; `O(1)` exact operations per
    /// piece after the sweep.
    Monotone,
    /// Only the root piece is examined (as in `Full`); on the other pieces
    /// `A > 0` follows structurally from `A(x) = area(P_I) + area(Q⁺[x]) ≥
    /// area(P_I) > 0`, which holds because `P_I ⊆ P_E` was decided exactly,
    /// and `F′ = −A` from the derivation. The root piece is located by a
    /// binary search on exact signs of `F`: `O(n log n)` in all.
    Structural,
}

/// The sign facts proven exactly on one piece `[lo, hi]`.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceFacts {
    /// The piece index `j` (`[lo, hi] = [b_j, b_{j+1}]`).
    pub index: usize,
    /// Lower end of the piece.
    pub lo: Rational,
    /// Upper end of the piece.
    pub hi: Rational,
    /// `true` when the identities `A′ = −δ`, `M′ = x·A′`, `F′ = −A` and the
    /// continuity of `A`, `M` at `lo` were re-checked ([`Lemma1Proof::Full`]).
    pub identities_checked: bool,
    /// Roots of `A` in `(lo, hi]` by a Sturm count (`Some(0)` in
    /// [`Lemma1Proof::Full`], `None` otherwise).
    pub area_roots: Option<usize>,
    /// Sign of `A(lo)` (positive).
    pub area_at_lo: Sign,
    /// Sign of `A(hi)` (positive). With `A` nonincreasing, or with no root
    /// in `(lo, hi]`, `A > 0` on `[lo, hi]`, so `F′ = −A < 0`: `F` strictly
    /// decreases.
    pub area_at_hi: Sign,
    /// Sign of `δ_Q(lo)` (never negative).
    pub density_at_lo: Sign,
    /// Sign of `δ_Q(hi)` (never negative); `δ_Q` is linear, so `≥ 0` on the
    /// piece and `G = X_c(P*[·])` is monotone where `F` keeps its sign.
    pub density_at_hi: Sign,
    /// `true` when `δ_Q` is identically zero on the piece (`Q` has no area
    /// in the slab, `P*[x]` does not change).
    pub density_vanishes: bool,
    /// Sign of `F(lo)`.
    pub f_at_lo: Sign,
    /// Sign of `F(hi)`.
    pub f_at_hi: Sign,
}

/// Whether part (c) of Lemma 1 (`X_c(P*[x]) < m` for all `m < x ≤ X_r`)
/// holds on this instance.
#[derive(Clone, Debug, PartialEq)]
pub enum StrictAfterM {
    /// It holds: `δ_Q` is not identically zero on the piece just above `m`.
    Holds,
    /// It fails: `X_c(P*[x]) = m` exactly for every `x ∈ (m, up_to]`
    /// (`Q` has no area in that slab, so `P*[x] = P*[m]` up to a null set).
    FailsUpTo {
        /// The end of the range where it fails (a breakpoint).
        up_to: Rational,
    },
}

/// The exact facts proving Lemma 1 (existence and uniqueness of the fixed
/// point, and the sign and monotonicity statements) on one instance; see the
/// [module docs](self) for how they combine.
#[derive(Clone, Debug, PartialEq)]
pub struct Lemma1Witness {
    /// Per piece examined, in increasing `x` (every piece, or only the root
    /// piece for [`Lemma1Proof::Structural`]).
    pub pieces: Vec<PieceFacts>,
    /// How the per-piece facts were proven.
    pub proof: Lemma1Proof,
    /// Sign of `F(b_0)` (positive): with slope `−area(P_E)` below `b_0`,
    /// `F > 0` on `(−∞, b_0]`.
    pub f_at_start: Sign,
    /// Sign of `F(X_r)` (negative): with slope `−area(P_I)` above `X_r`,
    /// `F < 0` on `[X_r, ∞)`.
    pub f_at_end: Sign,
    /// The piece holding the root `m`.
    pub root_piece: usize,
    /// `t(c(P_I))`, the paper's origin.
    pub inner_centroid_projection: Rational,
    /// Sign of `F(t(c(P_I)))` (never negative): `m ≥ t(c(P_I))`.
    pub f_at_inner_centroid: Sign,
    /// `X_r = max_{P_E} t`; `m < X_r`.
    pub x_r: Rational,
    /// Part (c) of Lemma 1 on this instance.
    pub strict_after_m: StrictAfterM,
}

impl Lemma1Witness {
    /// `true` when every part of Lemma 1 holds as the paper states it
    /// (parts (a) and (b) always hold; (c) may fail, see [`StrictAfterM`]).
    pub fn holds_as_stated(&self) -> bool {
        self.strict_after_m == StrictAfterM::Holds
    }
}

/// The largest displacement `m` of the centroid in direction `u` (the
/// unique root of `F`), with the piecewise polynomials and the Lemma 1
/// witness.
#[derive(Clone, Debug)]
pub struct LargestDisplacement {
    /// Direct evaluation of `A`, `M` at any `x` and on any piece.
    pub eval: MinmaxEval,
    /// The full sweep (every piece's values), for [`Lemma1Proof::Full`] and
    /// [`Lemma1Proof::Monotone`].
    pub sweep: Option<MinmaxPieces>,
    /// `m`, exactly: `max {⟨u, c(P)⟩ : P_I ⊆ P ⊆ P_E} = m`.
    pub m: Algebraic,
    /// The exact facts of Lemma 1.
    pub witness: Lemma1Witness,
}

impl LargestDisplacement {
    /// A rational interval at most `2^-bits` wide containing `m`.
    pub fn enclosure(&self, bits: u32) -> RInterval {
        self.m.enclosure(bits)
    }

    /// The direction.
    pub fn dir(&self) -> &Dir {
        self.eval.dir()
    }
}

/// Width `2^-ISOLATION_BITS` of the isolating interval of `m` as computed
/// (the locus's default enclosures, 64 bits, need no further bisection).
pub const ISOLATION_BITS: u32 = 72;

/// A bracket `[l, h] ⊆ [lo, hi]` at most `2^-bits` wide with `F(l) > 0 ≥
/// F(h)`, for `F` strictly decreasing on `[lo, hi]` with `F(lo) > 0 > F(hi)`
/// (the root piece's cubic): Newton's method from the regula-falsi point,
/// iterates rounded to `bits + 4` fractional bits, then the two signs at the
/// ends checked **exactly**, which with the monotonicity of `F` proves that
/// the root is in `(l, h]`. `None` (use the whole piece) if the iteration
/// does not settle or a sign check fails: the guesses decide nothing.
fn newton_bracket(
    f: &Poly,
    lo: &Rational,
    hi: &Rational,
    bits: u32,
) -> Option<(Rational, Rational)> {
    let df = f.derivative();
    let (f_lo, f_hi) = (f.eval(lo), f.eval(hi));
    if f_lo.sign() != Sign::Positive || f_hi.sign() != Sign::Negative {
        return None;
    }
    let prec = bits + 4;
    let settle = Rational::pow2(-(prec as i32) + 2);
    let clamp = |x: Rational| -> Rational {
        if &x < lo {
            lo.clone()
        } else if &x > hi {
            hi.clone()
        } else {
            x
        }
    };
    let secant = lo + &((hi - lo) * &f_lo * (&f_lo - &f_hi).recip()?);
    let mut x = clamp(secant.floor_dyadic(prec));
    let mut settled = false;
    for _ in 0..48 {
        let d = df.eval(&x);
        let step = f.eval(&x) * d.recip()?;
        let next = clamp((&x - &step).floor_dyadic(prec));
        let moved = (&next - &x).abs();
        x = next;
        if moved <= settle {
            settled = true;
            break;
        }
    }
    if !settled {
        return None;
    }
    let half_w = Rational::pow2(-(bits as i32) - 1);
    let l = Rational::max(&(&x - &half_w), lo);
    let h = Rational::min(&(&x + &half_w), hi);
    let l_ok = &l == lo || f.sign_at(&l) == Sign::Positive;
    let h_ok = f.sign_at(&h) != Sign::Positive;
    (l_ok && h_ok && l < h).then_some((l, h))
}

fn fail(piece: usize, fact: &str) -> LocusError {
    LocusError::Lemma1Violated {
        piece,
        fact: fact.to_string(),
    }
}

/// Theorem 2 for direction `u` with the [`Lemma1Proof::Full`] witness.
pub fn largest_displacement(
    pair: &TolerancePair,
    u: &Dir,
) -> Result<LargestDisplacement, LocusError> {
    largest_displacement_with(pair, u, Lemma1Proof::Full)
}

/// Exact facts of one piece; with `full`, the identities, the continuity
/// with `values` (`(A, M)` at both ends) and a Sturm count are checked too.
fn piece_facts(
    j: usize,
    p: &MinmaxPiece,
    signs: ((Sign, Sign), (Sign, Sign)),
    density: (Sign, Sign),
    full: Option<((Rational, Rational), (Rational, Rational))>,
) -> Result<PieceFacts, LocusError> {
    let ((area_at_lo, f_at_lo), (area_at_hi, f_at_hi)) = signs;
    let (density_at_lo, density_at_hi) = density;
    if density_at_lo == Sign::Negative || density_at_hi == Sign::Negative {
        return Err(fail(j, "δ_Q < 0 (the tolerance zone has negative width)"));
    }
    if area_at_lo != Sign::Positive || area_at_hi != Sign::Positive {
        return Err(fail(j, "A is not positive at the ends of the piece"));
    }
    let mut area_roots = None;
    let identities_checked = full.is_some();
    if let Some(((a_lo, m_lo), (a_hi, m_hi))) = full {
        let f = p.fixed_point_poly();
        if p.area.derivative() != -&p.density {
            return Err(fail(j, "A′ ≠ −δ"));
        }
        if p.moment.derivative() != &Poly::x() * &p.area.derivative() {
            return Err(fail(j, "M′ ≠ x·A′"));
        }
        if f.derivative() != -&p.area {
            return Err(fail(j, "F′ ≠ −A"));
        }
        if p.area.eval(&p.lo) != a_lo
            || p.moment.eval(&p.lo) != m_lo
            || p.area.eval(&p.hi) != a_hi
            || p.moment.eval(&p.hi) != m_hi
        {
            return Err(fail(j, "A or M is discontinuous at a breakpoint"));
        }
        if p.density.sign_at(&p.lo) != density_at_lo || p.density.sign_at(&p.hi) != density_at_hi {
            return Err(fail(
                j,
                "density polynomial disagrees with the swept section",
            ));
        }
        let roots = if p.area.degree().unwrap_or(0) == 0 {
            0
        } else {
            p.area.count_roots_in(&p.lo, &p.hi).unwrap_or(usize::MAX)
        };
        if roots != 0 {
            return Err(fail(j, "A has a root on the piece"));
        }
        area_roots = Some(roots);
    }
    Ok(PieceFacts {
        index: j,
        lo: p.lo.clone(),
        hi: p.hi.clone(),
        identities_checked,
        area_roots,
        area_at_lo,
        area_at_hi,
        density_at_lo,
        density_at_hi,
        density_vanishes: p.density.is_zero(),
        f_at_lo,
        f_at_hi,
    })
}

/// Theorem 2 for direction `u`: the exact `m` and the Lemma 1 witness (see
/// the [module docs](self) and [`Lemma1Proof`] for the cost).
pub fn largest_displacement_with(
    pair: &TolerancePair,
    u: &Dir,
    proof: Lemma1Proof,
) -> Result<LargestDisplacement, LocusError> {
    let eval = MinmaxEval::new(pair, u)?;
    let np = eval.piece_count();
    let internal = |what: &str| LocusError::Internal {
        what: what.to_string(),
    };
    let mut facts = Vec::new();
    let mut sweep = None;
    let (f_at_start, f_at_end, root_piece);
    match proof {
        Lemma1Proof::Full | Lemma1Proof::Monotone => {
            let sw = MinmaxPieces::new(pair, u)?;
            if sw.breakpoints() != eval.breakpoints() {
                return Err(internal(
                    "sweep and direct evaluation disagree on the breakpoints",
                ));
            }
            let signs: Option<Vec<(Sign, Sign)>> = (0..=np).map(|i| sw.signs_at_break(i)).collect();
            let signs = signs.ok_or_else(|| internal("breakpoint values missing"))?;
            for j in 0..np {
                let (Some(p), Some(&s_lo), Some(&s_hi), Some(dens)) = (
                    sw.piece(j),
                    signs.get(j),
                    signs.get(j + 1),
                    sw.density_signs(j),
                ) else {
                    return Err(internal("piece missing"));
                };
                let full = if proof == Lemma1Proof::Full {
                    match (sw.values_at_break(j), sw.values_at_break(j + 1)) {
                        (Some(a), Some(b)) => Some((a, b)),
                        _ => return Err(internal("breakpoint values missing")),
                    }
                } else {
                    None
                };
                facts.push(piece_facts(j, &p, (s_lo, s_hi), dens, full)?);
            }
            f_at_start = signs.first().map(|s| s.1).unwrap_or(Sign::Zero);
            f_at_end = signs.last().map(|s| s.1).unwrap_or(Sign::Zero);
            root_piece = facts.iter().position(|f| f.f_at_hi != Sign::Positive);
            sweep = Some(sw);
        }
        Lemma1Proof::Structural => {
            f_at_start = eval.signs_at_break(0).map_or(Sign::Zero, |s| s.1);
            f_at_end = eval.signs_at_break(np).map_or(Sign::Zero, |s| s.1);
            root_piece = eval.root_piece().map(|r| r.0);
        }
    }
    if f_at_start != Sign::Positive || f_at_end != Sign::Negative {
        return Err(fail(0, "F does not change sign from b_0 to X_r"));
    }
    let Some(root_piece) = root_piece else {
        return Err(fail(np.saturating_sub(1), "no sign change of F"));
    };
    let rp = eval
        .piece(root_piece)
        .ok_or_else(|| internal("root piece out of range"))?;
    if proof == Lemma1Proof::Structural {
        let (Some(vl), Some(vh)) = (
            eval.values_at_break(root_piece),
            eval.values_at_break(root_piece + 1),
        ) else {
            return Err(internal("root piece values missing"));
        };
        // Signs of A and F = M − x·A at both ends, from the exact values.
        let sg = |(a, m): &(Rational, Rational), x: &Rational| (a.sign(), (m - &(x * a)).sign());
        let s = (sg(&vl, &rp.lo), sg(&vh, &rp.hi));
        let dens = (rp.density.sign_at(&rp.lo), rp.density.sign_at(&rp.hi));
        facts.push(piece_facts(root_piece, &rp, s, dens, Some((vl, vh)))?);
    } else if sweep.as_ref().and_then(|s| s.piece(root_piece)).as_ref() != Some(&rp) {
        return Err(internal(
            "sweep and direct evaluation disagree on the root piece",
        ));
    }
    let rf = facts
        .iter()
        .find(|f| f.index == root_piece)
        .ok_or_else(|| internal("root piece facts missing"))?;
    if rf.f_at_lo != Sign::Positive || rf.f_at_hi == Sign::Positive {
        return Err(fail(root_piece, "F does not change sign on the root piece"));
    }
    let root_at_hi = rf.f_at_hi == Sign::Zero;
    let fp = rp.fixed_point_poly();
    let linear_root = match (fp.degree(), fp.coeff(1).recip()) {
        (Some(1), Some(inv)) => Some(-(fp.coeff(0) * inv)),
        _ => None,
    };
    let m = if root_at_hi {
        Algebraic::from_rational(&rp.hi)
    } else if let Some(r) = linear_root {
        Algebraic::from_rational(&r)
    } else {
        let (lo, hi) = newton_bracket(&fp, &rp.lo, &rp.hi, ISOLATION_BITS)
            .unwrap_or_else(|| (rp.lo.clone(), rp.hi.clone()));
        Algebraic::new(&fp, lo, hi)
            .or_else(|| Algebraic::new(&fp, rp.lo.clone(), rp.hi.clone()))
            .ok_or_else(|| fail(root_piece, "the piece's cubic has no single isolated root"))?
    };
    let c_proj = functional(u, pair.inner_centroid());
    let f_at_inner_centroid = eval.signs_at(&c_proj).1;
    if f_at_inner_centroid == Sign::Negative || m.cmp_rational(&c_proj) == std::cmp::Ordering::Less
    {
        return Err(fail(root_piece, "m < t(c(P_I))"));
    }
    let x_r = eval.x_max().clone();
    if m.cmp_rational(&x_r) != std::cmp::Ordering::Less {
        return Err(fail(root_piece, "m ≥ X_r"));
    }
    // Lemma 1 (c): the pieces just above m.
    let mut j = if root_at_hi {
        root_piece + 1
    } else {
        root_piece
    };
    let mut up_to = None;
    while j < np {
        let vanishes = match facts.iter().find(|f| f.index == j) {
            Some(f) => f.density_vanishes,
            None => eval.piece(j).is_some_and(|p| p.density.is_zero()),
        };
        if !vanishes {
            break;
        }
        up_to = eval.breakpoint(j + 1).cloned();
        j += 1;
    }
    let strict_after_m = match up_to {
        Some(up_to) => StrictAfterM::FailsUpTo { up_to },
        None => StrictAfterM::Holds,
    };
    let witness = Lemma1Witness {
        pieces: facts,
        proof,
        f_at_start,
        f_at_end,
        root_piece,
        inner_centroid_projection: c_proj,
        f_at_inner_centroid,
        x_r,
        strict_after_m,
    };
    Ok(LargestDisplacement {
        eval,
        sweep,
        m,
        witness,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{QPoint, QRegion};

    fn ring(pts: &[(i64, i64)]) -> Vec<QPoint> {
        pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect()
    }

    #[test]
    fn nested_squares_give_five_minus_three_root_two() {
        let inner = QRegion::simple(ring(&[(-1, -1), (1, -1), (1, 1), (-1, 1)]));
        let outer = QRegion::simple(ring(&[(-2, -2), (2, -2), (2, 2), (-2, 2)]));
        let pair = TolerancePair::new(&inner, &outer).unwrap();
        let d = largest_displacement(&pair, &Dir::from_ints(1, 0).unwrap()).unwrap();
        // m = 5 − 3√2, the root of x² − 10x + 7 in (0, 1).
        let expect = Algebraic::new(
            &Poly::from_ints(&[7, -10, 1]),
            Rational::ZERO,
            Rational::ONE,
        )
        .unwrap();
        assert_eq!(d.m, expect);
        assert!(d.witness.holds_as_stated());
        assert_eq!(d.witness.root_piece, 1);
        assert!(
            d.witness
                .pieces
                .iter()
                .all(|f| f.area_roots == Some(0) && f.area_at_lo == Sign::Positive)
        );
        let fast =
            largest_displacement_with(&pair, &Dir::from_ints(1, 0).unwrap(), Lemma1Proof::Monotone)
                .unwrap();
        assert_eq!(fast.m, d.m);
        assert!(
            fast.witness
                .pieces
                .iter()
                .all(|f| f.area_roots.is_none() && !f.identities_checked)
        );
        let st = largest_displacement_with(
            &pair,
            &Dir::from_ints(1, 0).unwrap(),
            Lemma1Proof::Structural,
        )
        .unwrap();
        assert_eq!(st.m, d.m);
        assert_eq!(st.witness.pieces.len(), 1);
        assert_eq!(st.witness.pieces[0], d.witness.pieces[1]);
    }

    #[test]
    fn rigid_pair_has_the_centroid_as_m() {
        let r = QRegion::simple(ring(&[(0, 0), (6, 0), (0, 3)]));
        let pair = TolerancePair::new(&r, &r).unwrap();
        let d = largest_displacement(&pair, &Dir::from_ints(1, 1).unwrap()).unwrap();
        assert_eq!(d.m.exact(), Some(&Rational::from_int(3)));
        // Q has no area anywhere: part (c) fails all the way to X_r.
        assert_eq!(
            d.witness.strict_after_m,
            StrictAfterM::FailsUpTo {
                up_to: Rational::from_int(6)
            }
        );
    }

    #[test]
    fn lemma1_part_c_fails_when_the_zone_has_a_gap_above_m() {
        // P_E = [0,10]×[0,1]; P_I = P_E minus the notch [9,10]×[1/2,1] (scaled by 2).
        let outer = QRegion::simple(ring(&[(0, 0), (20, 0), (20, 2), (0, 2)]));
        let inner = QRegion::simple(ring(&[(0, 0), (20, 0), (20, 1), (18, 1), (18, 2), (0, 2)]));
        let pair = TolerancePair::new(&inner, &outer).unwrap();
        let d = largest_displacement(&pair, &Dir::from_ints(1, 0).unwrap()).unwrap();
        // P*[x] = P_E for x ≤ 18, whose centroid is 10: m = 10, and X_c(P*[x]) = 10 = m on (10, 18].
        assert_eq!(d.m.exact(), Some(&Rational::from_int(10)));
        assert_eq!(
            d.witness.strict_after_m,
            StrictAfterM::FailsUpTo {
                up_to: Rational::from_int(18)
            }
        );
        assert_eq!(
            d.eval.centroid_projection_at(&Rational::from_int(18)),
            Rational::from_int(10)
        );
        assert!(!d.witness.holds_as_stated());
    }
}
