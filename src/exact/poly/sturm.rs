//! Sturm sequences of rational polynomials: exact counts of distinct real
//! roots in an interval, and isolation of every real root by bisection.

use super::algebraic::alg;
use super::{Poly, half};
use crate::exact::predicates::Sign;
use crate::exact::rational::Rational;

use super::RootInterval;

impl Poly {
    /// The Sturm sequence of the square-free part (each remainder scaled by a
    /// positive constant); empty for the zero polynomial.
    pub fn sturm_sequence(&self) -> Vec<Poly> {
        Sturm::new(self).map(|s| s.seq).unwrap_or_default()
    }

    /// Number of distinct real roots in the half-open interval `(lo, hi]`
    /// (0 when `lo ≥ hi`); `None` for the zero polynomial.
    pub fn count_roots_in(&self, lo: &Rational, hi: &Rational) -> Option<usize> {
        Sturm::new(self).map(|s| s.count_in(lo, hi))
    }

    /// Number of distinct real roots; `None` for the zero polynomial.
    pub fn count_real_roots(&self) -> Option<usize> {
        Sturm::new(self).map(|s| {
            s.variations_at_infinity(false)
                .saturating_sub(s.variations_at_infinity(true))
        })
    }

    /// All distinct real roots in increasing order, each isolated: either an
    /// exact rational root or an open interval with exactly one root and a
    /// sign change of the square-free part at its ends. Ends are dyadic. The
    /// zero polynomial (every number is a root) and constants give `[]`.
    pub fn isolate_real_roots(&self) -> Vec<RootInterval> {
        let Some(s) = Sturm::new(self) else {
            return Vec::new();
        };
        let q = s.seq[0].clone();
        let Some(b) = q.root_bound() else {
            return Vec::new();
        };
        let mut out = Vec::new();
        let lo = -&b;
        let (vl, vh) = (s.variations(&lo), s.variations(&b));
        let mut stack = vec![(lo, b, vl, vh)];
        while let Some((a, b, va, vb)) = stack.pop() {
            let count = va.saturating_sub(vb);
            if count == 0 {
                continue;
            }
            if count == 1 {
                if q.sign_at(&b) == Sign::Zero {
                    out.push(alg(q.clone(), b.clone(), b));
                    continue;
                }
                if q.sign_at(&a) != Sign::Zero {
                    out.push(alg(q.clone(), a, b));
                    continue;
                }
                // `a` is a root counted to the left: keep bisecting.
            }
            let m = (&a + &b) * half();
            let vm = s.variations(&m);
            stack.push((m.clone(), b, vm, vb));
            stack.push((a, m, va, vm));
        }
        out
    }
}

/// A Sturm sequence of a square-free polynomial, for repeated root counts.
#[derive(Clone, Debug)]
pub struct Sturm {
    seq: Vec<Poly>,
}

impl Sturm {
    /// The Sturm sequence of the square-free part of `p`; `None` for zero.
    pub fn new(p: &Poly) -> Option<Sturm> {
        let p0 = p.square_free_part();
        if p0.is_zero() {
            return None;
        }
        let mut seq = vec![p0.clone()];
        let mut a = p0;
        let mut b = a.derivative();
        while !b.is_zero() {
            let r = a.div_rem(&b).map(|(_, r)| r).unwrap_or_default();
            // −r scaled by 1/|lc(r)| > 0 (keeps every sign).
            let next = match r.leading_coeff().and_then(|l| l.abs().recip()) {
                Some(k) => r.scale(&-k),
                None => Poly::zero(),
            };
            seq.push(b.clone());
            a = b;
            b = next;
        }
        Some(Sturm { seq })
    }

    /// The polynomials `p₀ (square-free, monic), p₁ = p₀', …`.
    pub fn polys(&self) -> &[Poly] {
        &self.seq
    }

    fn changes(signs: impl Iterator<Item = Sign>) -> usize {
        let mut last = Sign::Zero;
        let mut n = 0;
        for s in signs.filter(|s| *s != Sign::Zero) {
            if last != Sign::Zero && s != last {
                n += 1;
            }
            last = s;
        }
        n
    }

    /// Sign changes of the sequence at `x` (zeros skipped).
    pub fn variations(&self, x: &Rational) -> usize {
        Sturm::changes(self.seq.iter().map(|p| p.sign_at(x)))
    }

    /// Sign changes at `+∞` (`positive`) or `−∞`.
    pub fn variations_at_infinity(&self, positive: bool) -> usize {
        Sturm::changes(self.seq.iter().map(|p| {
            let s = p.leading_coeff().map(Rational::sign).unwrap_or(Sign::Zero);
            let odd = p.degree().unwrap_or(0) % 2 == 1;
            if !positive && odd { s.flip() } else { s }
        }))
    }

    /// Distinct roots in `(lo, hi]` (0 when `lo ≥ hi`).
    pub fn count_in(&self, lo: &Rational, hi: &Rational) -> usize {
        if lo >= hi {
            return 0;
        }
        self.variations(lo).saturating_sub(self.variations(hi))
    }
}
