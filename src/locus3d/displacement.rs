//! Theorem 2 in 3D: the largest displacement `m` of the centroid in
//! direction `u` as an exact algebraic number, with Lemma 1 checked exactly
//! per instance.
//!
//! With `F(x) = M(x) − x·V(x)` ([`super::minmax`]): on each piece
//! `V′ = −δ` with `δ(x) = (area of Q ∩ {t = x})/|u| ≥ 0` (the tolerance zone's
//! section density), `M′ = x·V′`, hence `F′ = M′ − V − x·V′ = −V < 0`: `F`
//! is continuous and strictly decreasing, `F(b_0) = ∫_{P_E}(t − b_0) > 0`,
//! `F(X_r) = ∫_{P_I}(t − X_r) < 0`, so `F` has exactly one root `m`, and
//! `X_c(P*[x]) − x = F(x)/V(x)` is positive before `m` and negative after
//! (Lemma 1's fixed point and signs). The identities `F_j′ = −V_j` and
//! `M_j′ = x·V_j′` are checked as exact polynomial identities on each piece
//! examined, `V_j > 0` on the closed piece by a Sturm count, and `δ_j ≥ 0` by
//! the exact minimum of the quadratic `δ_j` on the piece.
//!
//! *Theorem 2 from `F(m) = 0`.* For any instance `P_I ⊆ P ⊆ P_E`:
//! `∫_P (t − m) ≤ ∫_{P_I}(t − m) + ∫_{Q⁺[m]}(t − m) = F(m) = 0`, so
//! `⟨u, c(P)⟩ ≤ m`, with equality for `P*[m]`.
//!
//! *Lemma 1 (c)* (`X_c(P*[x]) < m` for `m < x ≤ X_r`) needs `δ` not almost
//! everywhere zero just above `m`; when `P_I`'s and `P_E`'s sections coincide
//! there it fails as stated, and [`StrictAfterM3`] records it.
//!
//! The root piece is located by binary search on exact signs of `F` at the
//! breakpoints (`O(n log n)`), as in the paper's §3.2.

use crate::exact::{Algebraic, Poly, RInterval, Rational, Sign};
use crate::geom3::QPoint3;

use super::error::Locus3dError;
use super::minmax::{MinmaxEval3, MinmaxPiece3};
use super::pair::TolerancePair3;

/// Which pieces Lemma 1's facts are checked on (all exact).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Lemma1Proof3 {
    /// Only the root piece; elsewhere `F′ = −V ≤ −V(P_I) < 0` follows from
    /// the derivation and the exact containment `P_I ⊆ P_E`.
    #[default]
    Structural,
    /// Every piece (`O(n²)`).
    Full,
}

/// The exact facts proven on one piece.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceFacts3 {
    /// Piece index.
    pub index: usize,
    /// `F_j′ = −V_j` as polynomials.
    pub f_derivative_is_minus_volume: bool,
    /// `M_j′ = x·V_j′` as polynomials.
    pub moment_derivative_matches: bool,
    /// Roots of `V_j` in `[lo, hi]` (Sturm; 0).
    pub volume_roots: usize,
    /// Sign of `V_j(lo)` (positive).
    pub volume_at_lo: Sign,
    /// `δ_j = −V_j′ ≥ 0` on `[lo, hi]` (exact minimum of a quadratic).
    pub density_nonnegative: bool,
    /// `δ_j ≡ 0` (the sections of `P_I` and `P_E` coincide on the slab).
    pub density_vanishes: bool,
    /// Sign of `F(lo)`.
    pub f_at_lo: Sign,
    /// Sign of `F(hi)`.
    pub f_at_hi: Sign,
}

/// Part (c) of Lemma 1 on this instance.
#[derive(Clone, Debug, PartialEq)]
pub enum StrictAfterM3 {
    /// Holds: `δ` is not identically zero just above `m`.
    Holds,
    /// Fails: `X_c(P*[x]) = m` for every `x ∈ (m, up_to]` (at least).
    FailsUpTo {
        /// A breakpoint up to which it fails.
        up_to: Rational,
    },
}

/// The exact facts of Lemma 1 for one direction.
#[derive(Clone, Debug, PartialEq)]
pub struct Lemma1Witness3 {
    /// How the facts were proven.
    pub proof: Lemma1Proof3,
    /// The pieces examined.
    pub pieces: Vec<PieceFacts3>,
    /// Sign of `F(b_0)` (positive).
    pub f_at_start: Sign,
    /// Sign of `F(X_r)` (negative).
    pub f_at_end: Sign,
    /// The piece holding `m` (or the breakpoint index when `m` is one).
    pub root_piece: usize,
    /// `⟨u, c(P_I)⟩`, the paper's origin.
    pub inner_centroid_projection: Rational,
    /// Sign of `F(⟨u, c(P_I)⟩)` (never negative): `m ≥ ⟨u, c(P_I)⟩`.
    pub f_at_inner_centroid: Sign,
    /// `X_r`; `m < X_r` was checked.
    pub x_r: Rational,
    /// Part (c).
    pub strict_after_m: StrictAfterM3,
}

impl Lemma1Witness3 {
    /// `true` when Lemma 1 holds as printed (parts (a), (b) always; (c) may
    /// fail).
    pub fn holds_as_stated(&self) -> bool {
        self.strict_after_m == StrictAfterM3::Holds
    }
}

/// `m` for one direction, with the root piece and the Lemma 1 witness.
#[derive(Clone, Debug)]
pub struct LargestDisplacement3 {
    /// The direction.
    pub dir: QPoint3,
    /// `m = max {⟨u, c(P)⟩ : P_I ⊆ P ⊆ P_E}`, exactly.
    pub m: Algebraic,
    /// The piece holding `m` (its polynomials).
    pub piece: MinmaxPiece3,
    /// Lemma 1's facts.
    pub witness: Lemma1Witness3,
}

impl LargestDisplacement3 {
    /// A rational interval at most `2^-bits` wide holding `m`.
    pub fn enclosure(&self, bits: u32) -> RInterval {
        self.m.enclosure(bits)
    }
}

fn fail(piece: usize, fact: &str) -> Locus3dError {
    Locus3dError::Lemma1Violated {
        piece,
        fact: fact.to_string(),
    }
}

/// Minimum of `p` (degree ≤ 2) on `[lo, hi]`, exact.
fn min_on(p: &Poly, lo: &Rational, hi: &Rational) -> Rational {
    let mut best = Rational::min(&p.eval(lo), &p.eval(hi));
    if p.degree() == Some(2) {
        let (b, a) = (p.coeff(1), p.coeff(2));
        if let Some(r) = (a * Rational::from_int(2)).recip() {
            let v = -(b * r);
            if lo < &v && &v < hi {
                best = Rational::min(&best, &p.eval(&v));
            }
        }
    }
    best
}

fn piece_facts(ev: &MinmaxEval3, piece: &MinmaxPiece3) -> Result<PieceFacts3, Locus3dError> {
    let j = piece.index;
    let dv = piece.volume.derivative();
    let f_derivative_is_minus_volume = piece.f.derivative() == -&piece.volume;
    let moment_derivative_matches = piece.moment.derivative() == &Poly::x() * &dv;
    let volume_roots = piece
        .volume
        .count_roots_in(&piece.lo, &piece.hi)
        .unwrap_or(usize::MAX);
    let volume_roots = if piece.volume.sign_at(&piece.lo) == Sign::Zero {
        volume_roots.saturating_add(1)
    } else {
        volume_roots
    };
    let density = -&dv;
    let density_nonnegative = min_on(&density, &piece.lo, &piece.hi).sign() != Sign::Negative;
    let facts = PieceFacts3 {
        index: j,
        f_derivative_is_minus_volume,
        moment_derivative_matches,
        volume_roots,
        volume_at_lo: piece.volume.sign_at(&piece.lo),
        density_nonnegative,
        density_vanishes: density.is_zero(),
        f_at_lo: ev.f_at(&piece.lo).sign(),
        f_at_hi: ev.f_at(&piece.hi).sign(),
    };
    if !facts.f_derivative_is_minus_volume {
        return Err(fail(j, "F' = -V"));
    }
    if !facts.moment_derivative_matches {
        return Err(fail(j, "M' = x V'"));
    }
    if facts.volume_roots != 0 || facts.volume_at_lo != Sign::Positive {
        return Err(fail(j, "V > 0 on the piece"));
    }
    if !facts.density_nonnegative {
        return Err(fail(j, "section density of Q >= 0"));
    }
    Ok(facts)
}

/// `m` in direction `u` with Lemma 1 proven on the root piece.
pub fn largest_displacement3(
    pair: &TolerancePair3,
    u: &QPoint3,
) -> Result<LargestDisplacement3, Locus3dError> {
    largest_displacement3_with(pair, u, Lemma1Proof3::Structural)
}

/// `m` in direction `u` with the chosen Lemma 1 proof mode.
pub fn largest_displacement3_with(
    pair: &TolerancePair3,
    u: &QPoint3,
    proof: Lemma1Proof3,
) -> Result<LargestDisplacement3, Locus3dError> {
    let ev = MinmaxEval3::new(pair, u)?;
    let b = ev.breakpoints().to_vec();
    let n = b.len();
    if n < 2 {
        return Err(Locus3dError::Internal {
            what: "fewer than two breakpoints".into(),
        });
    }
    let f_at_start = ev.f_at(&b[0]).sign();
    let f_at_end = ev.f_at(&b[n - 1]).sign();
    if f_at_start != Sign::Positive {
        return Err(fail(0, "F(b_0) > 0"));
    }
    if f_at_end != Sign::Negative {
        return Err(fail(n - 2, "F(X_r) < 0"));
    }
    // Invariant: F(b[lo]) > 0, F(b[hi]) <= 0.
    let (mut lo, mut hi) = (0usize, n - 1);
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if ev.f_at(&b[mid]).sign() == Sign::Positive {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let j = lo;
    let piece = ev.piece(j)?;
    let m = if ev.f_at(&b[j + 1]).sign() == Sign::Zero {
        Algebraic::from_rational(&b[j + 1])
    } else {
        Algebraic::new(&piece.f, b[j].clone(), b[j + 1].clone())
            .ok_or_else(|| fail(j, "exactly one root of F_j in (lo, hi]"))?
    };
    let mut pieces = Vec::new();
    match proof {
        Lemma1Proof3::Structural => pieces.push(piece_facts(&ev, &piece)?),
        Lemma1Proof3::Full => {
            for p in ev.pieces()? {
                let f = piece_facts(&ev, &p)?;
                // Strict decrease across the whole range: signs never go up.
                if f.f_at_lo == Sign::Negative && f.f_at_hi != Sign::Negative {
                    return Err(fail(p.index, "F decreasing"));
                }
                pieces.push(f);
            }
        }
    }
    let c = ev.inner_centroid_projection();
    let f_at_inner_centroid = ev.f_at(&c).sign();
    if f_at_inner_centroid == Sign::Negative {
        return Err(fail(j, "F(<u, c(P_I)>) >= 0"));
    }
    if m.cmp_rational(ev.x_r()) != std::cmp::Ordering::Less {
        return Err(fail(j, "m < X_r"));
    }
    // Part (c): the piece just above m.
    let above = if m.exact() == Some(&b[j + 1]) {
        if j + 2 < n {
            Some(ev.piece(j + 1)?)
        } else {
            None
        }
    } else {
        Some(piece.clone())
    };
    let strict_after_m = match above {
        Some(p) if p.volume.derivative().is_zero() => StrictAfterM3::FailsUpTo { up_to: p.hi },
        _ => StrictAfterM3::Holds,
    };
    let witness = Lemma1Witness3 {
        proof,
        pieces,
        f_at_start,
        f_at_end,
        root_piece: j,
        inner_centroid_projection: c,
        f_at_inner_centroid,
        x_r: ev.x_r().clone(),
        strict_after_m,
    };
    Ok(LargestDisplacement3 {
        dir: u.clone(),
        m,
        piece,
        witness,
    })
}
