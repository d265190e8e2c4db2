//! Real algebraic numbers over ℚ.
//!
//! A real algebraic number ([`Algebraic`]) is a square-free defining
//! polynomial `q` with an isolating interval: either a single rational point
//! `lo = hi` with `q(lo) = 0`, or an open interval `(lo, hi)` holding exactly
//! one root of `q`, with `q(lo)·q(hi) < 0`. Every decision is exact.
//!
//! **Comparison procedure** ([`Algebraic::cmp`]): (1) if either number is an
//! exact rational, compare by the sign of the other's polynomial at it (no
//! refinement needed); (2) if the intervals are disjoint, they decide; (3)
//! otherwise let `g = gcd(q_a, q_b)` and `I = (lo_a, hi_a) ∩ (lo_b, hi_b)`.
//! `a = b` iff `g` has a root in `I` (a common root in `I` is the unique root
//! of `q_a` in its interval and of `q_b` in its interval, hence equals both;
//! conversely if `a = b` it lies in `I` and is a root of `g`), decided by a
//! Sturm count; (4) if `a ≠ b`, bisect both until the intervals separate or
//! one becomes exact, which terminates because the widths halve and
//! `|a − b| > 0`.

use std::cmp::Ordering;
use std::fmt;

use super::{Poly, Sturm, half};
use crate::exact::enclosure::RInterval;
use crate::exact::predicates::Sign;
use crate::exact::rational::Rational;

/// An [`Algebraic`] from its parts (no check: callers hold the invariant).
pub(super) fn alg(poly: Poly, lo: Rational, hi: Rational) -> Algebraic {
    Algebraic { poly, lo, hi }
}

/// An isolated real root, as returned by [`Poly::isolate_real_roots`]: the
/// same representation as [`Algebraic`] (see [`Algebraic::bracket`]).
pub type RootInterval = Algebraic;

/// How an [`Algebraic`] is currently isolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bracket<'a> {
    /// The number is exactly this rational.
    Exact(&'a Rational),
    /// The number is the unique root of the polynomial in `(lo, hi)`.
    Open {
        /// Lower end (not a root).
        lo: &'a Rational,
        /// Upper end (not a root).
        hi: &'a Rational,
    },
}

/// A real algebraic number: a square-free monic defining polynomial and an
/// isolating interval (see the [module docs](self) for the invariant and the
/// comparison procedure).
#[derive(Clone)]
pub struct Algebraic {
    poly: Poly,
    lo: Rational,
    hi: Rational,
}

impl Algebraic {
    /// The rational `r` (polynomial `x − r`).
    pub fn from_rational(r: &Rational) -> Algebraic {
        alg(Poly::linear_root(r), r.clone(), r.clone())
    }

    /// The root of `p` isolated by `[lo, hi]`: `lo = hi` must be a root;
    /// otherwise `(lo, hi]` must hold exactly one distinct root of `p`
    /// (if it is `hi`, the result is exact). `None` when this fails.
    pub fn new(p: &Poly, lo: Rational, hi: Rational) -> Option<Algebraic> {
        let q = p.square_free_part();
        q.degree().filter(|&d| d >= 1)?;
        if lo == hi {
            return (q.sign_at(&lo) == Sign::Zero).then(|| Algebraic { poly: q, lo, hi });
        }
        let sturm = Sturm::new(&q)?;
        if lo > hi || sturm.count_in(&lo, &hi) != 1 {
            return None;
        }
        let mut a = alg(q, lo, hi);
        // If lo is a root (outside (lo, hi]), bisect: each step keeps exactly
        // one root in (lo, hi]; a root at the new hi is that root.
        loop {
            if a.poly.sign_at(&a.hi) == Sign::Zero {
                return Some(alg(a.poly, a.hi.clone(), a.hi));
            }
            if a.poly.sign_at(&a.lo) != Sign::Zero {
                return Some(a);
            }
            let m = (&a.lo + &a.hi) * half();
            if sturm.count_in(&m, &a.hi) == 1 {
                a.lo = m;
            } else {
                a.hi = m;
            }
        }
    }

    /// The `index`-th (from 0, increasing) distinct real root of `p`.
    pub fn root_of(p: &Poly, index: usize) -> Option<Algebraic> {
        p.isolate_real_roots().into_iter().nth(index)
    }

    /// The defining polynomial (square-free, monic).
    pub fn poly(&self) -> &Poly {
        &self.poly
    }

    /// Lower end of the isolating interval.
    pub fn lo(&self) -> &Rational {
        &self.lo
    }

    /// Upper end of the isolating interval.
    pub fn hi(&self) -> &Rational {
        &self.hi
    }

    /// The exact rational value, when the interval has collapsed to it.
    /// (A rational root strictly inside an open interval is not detected
    /// here; [`Algebraic::cmp_rational`] is exact in any case.)
    pub fn exact(&self) -> Option<&Rational> {
        (self.lo == self.hi).then_some(&self.lo)
    }

    /// The isolation as an enum.
    pub fn bracket(&self) -> Bracket<'_> {
        match self.exact() {
            Some(r) => Bracket::Exact(r),
            None => Bracket::Open {
                lo: &self.lo,
                hi: &self.hi,
            },
        }
    }

    /// `hi − lo` (zero when exact).
    pub fn width(&self) -> Rational {
        &self.hi - &self.lo
    }

    /// `true` when `x` is in the isolating set (the point, or `(lo, hi)`).
    pub fn brackets(&self, x: &Rational) -> bool {
        match self.exact() {
            Some(r) => r == x,
            None => &self.lo < x && x < &self.hi,
        }
    }

    /// Halve an open interval, given the sign of the polynomial at `lo`
    /// (which stays the same); collapses to the midpoint if it is the root.
    fn step(&mut self, slo: Sign) {
        let m = (&self.lo + &self.hi) * half();
        match self.poly.sign_at(&m) {
            Sign::Zero => self.lo.clone_from(&m),
            s if s == slo => {
                self.lo = m;
                return;
            }
            _ => {}
        }
        self.hi = m;
    }

    /// One bisection step (exact midpoint); no-op when exact.
    pub fn bisect(&mut self) {
        if self.exact().is_none() {
            self.step(self.poly.sign_at(&self.lo));
        }
    }

    /// Bisect until the width is at most `2^-bits` (or exact).
    pub fn refine(&mut self, bits: u32) {
        let target = Rational::pow2(-(bits.min(1 << 24) as i32));
        let slo = self.poly.sign_at(&self.lo);
        while self.exact().is_none() && self.width() > target {
            self.step(slo);
        }
    }

    /// A closed rational interval at most `2^-bits` wide containing the value.
    pub fn enclosure(&self, bits: u32) -> RInterval {
        let mut a = self.clone();
        a.refine(bits);
        RInterval { lo: a.lo, hi: a.hi }
    }

    /// Exact comparison with a rational (no refinement needed).
    pub fn cmp_rational(&self, r: &Rational) -> Ordering {
        if let Some(v) = self.exact() {
            return v.cmp(r);
        }
        if r <= &self.lo {
            return Ordering::Greater;
        }
        if r >= &self.hi {
            return Ordering::Less;
        }
        match self.poly.sign_at(r) {
            Sign::Zero => Ordering::Equal,
            s if s == self.poly.sign_at(&self.lo) => Ordering::Greater,
            _ => Ordering::Less,
        }
    }

    /// The exact sign.
    pub fn sign(&self) -> Sign {
        match self.cmp_rational(&Rational::ZERO) {
            Ordering::Less => Sign::Negative,
            Ordering::Equal => Sign::Zero,
            Ordering::Greater => Sign::Positive,
        }
    }

    /// `−self`.
    pub fn neg(&self) -> Algebraic {
        alg(self.poly.reflect().monic(), -&self.hi, -&self.lo)
    }

    /// `true` when `self` and `other` (both open, overlapping) are equal:
    /// the gcd of the polynomials has a root in the open overlap.
    fn common_root_in_overlap(&self, other: &Algebraic) -> bool {
        let l = Rational::max(&self.lo, &other.lo);
        let h = Rational::min(&self.hi, &other.hi);
        if l >= h {
            return false;
        }
        let g = self.poly.gcd(&other.poly);
        if g.degree().is_none_or(|d| d == 0) {
            return false;
        }
        // Roots of g in (l, h) = those in (l, h] minus h itself (h is an end
        // of an open interval, never a root of that polynomial, hence of g).
        let at_h = usize::from(g.sign_at(&h) == Sign::Zero);
        Sturm::new(&g).is_some_and(|s| s.count_in(&l, &h) > at_h)
    }

    /// Nearest-ish f64 (for humans and plots; not rigorous).
    pub fn to_f64(&self) -> f64 {
        if self.sign() == Sign::Zero {
            return 0.0;
        }
        let mut a = self.clone();
        for _ in 0..4096 {
            if a.exact().is_some() {
                break;
            }
            let straddles = a.lo.sign() != a.hi.sign() || a.lo.is_zero() || a.hi.is_zero();
            let m = Rational::min(&a.lo.abs(), &a.hi.abs());
            if !straddles && a.width() * Rational::pow2(60) <= m {
                break;
            }
            a.bisect();
        }
        ((&a.lo + &a.hi) * half()).to_f64()
    }
}

impl PartialEq for Algebraic {
    fn eq(&self, other: &Algebraic) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Algebraic {}

impl PartialOrd for Algebraic {
    fn partial_cmp(&self, other: &Algebraic) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Algebraic {
    /// Exact comparison (procedure in the [module docs](self)).
    fn cmp(&self, other: &Algebraic) -> Ordering {
        let (mut a, mut b) = (self.clone(), other.clone());
        let mut checked_equal = false;
        loop {
            if let Some(r) = a.exact() {
                return b.cmp_rational(r).reverse();
            }
            if let Some(r) = b.exact() {
                return a.cmp_rational(r);
            }
            if a.hi <= b.lo {
                return Ordering::Less;
            }
            if b.hi <= a.lo {
                return Ordering::Greater;
            }
            if !checked_equal {
                if a.common_root_in_overlap(&b) {
                    return Ordering::Equal;
                }
                checked_equal = true;
            }
            // a ≠ b: halving both widths eventually separates them.
            if a.width() >= b.width() {
                a.bisect();
            } else {
                b.bisect();
            }
        }
    }
}

impl fmt::Debug for Algebraic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.bracket() {
            Bracket::Exact(r) => write!(f, "Algebraic({r})"),
            Bracket::Open { lo, hi } => {
                write!(f, "Algebraic(root of {:?} in ({lo}, {hi}))", self.poly)
            }
        }
    }
}
