//! Univariate polynomials over ℚ, exact real-root isolation (Sturm sequences
//! and bisection), and real algebraic numbers.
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
use std::ops::{Add, Mul, Neg, Sub};

use dashu::base::BitTest;
use dashu::integer::UBig;

use super::enclosure::RInterval;
use super::predicates::Sign;
use super::rational::Rational;

/// A polynomial with rational coefficients, dense, lowest degree first, with
/// no trailing zero coefficient (the zero polynomial has no coefficients).
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct Poly {
    c: Vec<Rational>,
}

fn trim(mut c: Vec<Rational>) -> Vec<Rational> {
    while c.last().is_some_and(Rational::is_zero) {
        c.pop();
    }
    c
}

fn half() -> Rational {
    Rational::pow2(-1)
}

fn alg(poly: Poly, lo: Rational, hi: Rational) -> Algebraic {
    Algebraic { poly, lo, hi }
}

impl Poly {
    /// From coefficients, lowest degree first (trailing zeros are dropped).
    pub fn new(coeffs: Vec<Rational>) -> Poly {
        Poly { c: trim(coeffs) }
    }

    /// From integer coefficients, lowest degree first.
    pub fn from_ints(coeffs: &[i64]) -> Poly {
        Poly::new(coeffs.iter().map(|&v| Rational::from_int(v)).collect())
    }

    /// `∏ (x − r)` over `roots` (with repetition).
    pub fn from_roots(roots: &[Rational]) -> Poly {
        roots
            .iter()
            .fold(Poly::one(), |p, r| &p * &Poly::linear_root(r))
    }

    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly { c: Vec::new() }
    }

    /// The constant 1.
    pub fn one() -> Poly {
        Poly::constant(Rational::ONE)
    }

    /// The constant `k`.
    pub fn constant(k: Rational) -> Poly {
        Poly::new(vec![k])
    }

    /// The polynomial `x`.
    pub fn x() -> Poly {
        Poly::from_ints(&[0, 1])
    }

    /// `x − r`.
    pub fn linear_root(r: &Rational) -> Poly {
        Poly::new(vec![-r, Rational::ONE])
    }

    /// Coefficients, lowest degree first.
    pub fn coeffs(&self) -> &[Rational] {
        &self.c
    }

    /// Coefficient of `x^i` (zero beyond the degree).
    pub fn coeff(&self, i: usize) -> Rational {
        self.c.get(i).cloned().unwrap_or(Rational::ZERO)
    }

    /// `true` for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }

    /// The degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.c.len().checked_sub(1)
    }

    /// The leading coefficient; `None` for the zero polynomial.
    pub fn leading_coeff(&self) -> Option<&Rational> {
        self.c.last()
    }

    /// `k · self`.
    pub fn scale(&self, k: &Rational) -> Poly {
        Poly::new(self.c.iter().map(|v| v * k).collect())
    }

    /// `self` divided by its leading coefficient (zero stays zero).
    pub fn monic(&self) -> Poly {
        match self.leading_coeff().and_then(Rational::recip) {
            Some(r) => self.scale(&r),
            None => Poly::zero(),
        }
    }

    /// `self(−x)`.
    pub fn reflect(&self) -> Poly {
        Poly::new(
            self.c
                .iter()
                .enumerate()
                .map(|(i, v)| if i % 2 == 1 { -v } else { v.clone() })
                .collect(),
        )
    }

    /// Exact value at `x` (Horner).
    pub fn eval(&self, x: &Rational) -> Rational {
        let mut acc = Rational::ZERO;
        for v in self.c.iter().rev() {
            acc = &acc * x + v;
        }
        acc
    }

    /// Sign of the value at `x`.
    pub fn sign_at(&self, x: &Rational) -> Sign {
        self.eval(x).sign()
    }

    /// A rigorous enclosure of `{p(t) : t ∈ x}` (Horner in exact interval
    /// arithmetic; the zero polynomial gives `[0, 0]`).
    pub fn eval_interval(&self, x: &RInterval) -> RInterval {
        let mut acc = RInterval::point(Rational::ZERO);
        for v in self.c.iter().rev() {
            acc = (&acc * x).add_rational(v);
        }
        acc
    }

    /// The derivative.
    pub fn derivative(&self) -> Poly {
        Poly::new(
            self.c
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, v)| v * &Rational::from_int(i as i64))
                .collect(),
        )
    }

    /// Euclidean division `self = q·d + r` with `deg r < deg d`; `None` when
    /// `d` is zero.
    pub fn div_rem(&self, d: &Poly) -> Option<(Poly, Poly)> {
        let dn = d.degree()?;
        let inv = d.leading_coeff()?.recip()?;
        let mut r = self.c.clone();
        if r.len() <= dn {
            return Some((Poly::zero(), self.clone()));
        }
        let mut q = vec![Rational::ZERO; r.len() - dn];
        while r.len() > dn {
            let top = r.len() - 1;
            let t = &r[top] * &inv;
            let s = top - dn;
            if !t.is_zero() {
                for (j, dj) in d.c.iter().enumerate() {
                    let sub = &t * dj;
                    r[s + j] -= &sub;
                }
            }
            q[s] = t;
            r.pop();
            r = trim(r);
        }
        Some((Poly::new(q), Poly::new(r)))
    }

    /// The monic greatest common divisor (`gcd(0, 0) = 0`).
    pub fn gcd(&self, other: &Poly) -> Poly {
        let (mut a, mut b) = (self.monic(), other.monic());
        while !b.is_zero() {
            let r = match a.div_rem(&b) {
                Some((_, r)) => r,
                None => break,
            };
            a = b;
            b = r.monic();
        }
        a.monic()
    }

    /// The monic square-free part `p / gcd(p, p')` (same distinct roots, all
    /// simple). A nonzero constant gives 1; zero gives zero.
    pub fn square_free_part(&self) -> Poly {
        if self.is_zero() {
            return Poly::zero();
        }
        let g = self.gcd(&self.derivative());
        match self.div_rem(&g) {
            Some((q, _)) => q.monic(),
            None => self.monic(),
        }
    }

    /// A power of two `B` with `|z| < B` for every complex root `z` (Cauchy:
    /// `1 + max |a_i / a_n|`); `None` for constants and zero.
    pub fn root_bound(&self) -> Option<Rational> {
        let n = self.degree().filter(|&n| n >= 1)?;
        let lc = self.c[n].abs();
        let m = self.c[..n]
            .iter()
            .map(|v| v.abs())
            .max()
            .unwrap_or(Rational::ZERO);
        let b = Rational::ONE + &m / &lc;
        let ceil = -(-&b).floor();
        let bits = UBig::try_from(ceil).map(|u| u.bit_len()).unwrap_or(1);
        Some(Rational::pow2(bits as i32))
    }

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

impl fmt::Debug for Poly {
    /// Human-readable, highest degree first, e.g. `1·x^2 + -2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let terms: Vec<String> = (0..self.c.len())
            .rev()
            .filter(|&i| !self.c[i].is_zero())
            .map(|i| match i {
                0 => format!("{}", self.c[i]),
                1 => format!("{}·x", self.c[i]),
                _ => format!("{}·x^{i}", self.c[i]),
            })
            .collect();
        if terms.is_empty() {
            write!(f, "0")
        } else {
            write!(f, "{}", terms.join(" + "))
        }
    }
}

impl fmt::Display for Poly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

fn zip_with(a: &Poly, b: &Poly, f: impl Fn(&Rational, &Rational) -> Rational) -> Poly {
    let n = a.c.len().max(b.c.len());
    let z = Rational::ZERO;
    Poly::new(
        (0..n)
            .map(|i| f(a.c.get(i).unwrap_or(&z), b.c.get(i).unwrap_or(&z)))
            .collect(),
    )
}

impl Add<&Poly> for &Poly {
    type Output = Poly;
    fn add(self, r: &Poly) -> Poly {
        zip_with(self, r, |x, y| x + y)
    }
}

impl Sub<&Poly> for &Poly {
    type Output = Poly;
    fn sub(self, r: &Poly) -> Poly {
        zip_with(self, r, |x, y| x - y)
    }
}

impl Mul<&Poly> for &Poly {
    type Output = Poly;
    fn mul(self, r: &Poly) -> Poly {
        if self.is_zero() || r.is_zero() {
            return Poly::zero();
        }
        let mut c = vec![Rational::ZERO; self.c.len() + r.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            for (j, b) in r.c.iter().enumerate() {
                c[i + j] += &(a * b);
            }
        }
        Poly::new(c)
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        Poly {
            c: self.c.iter().map(|v| -v).collect(),
        }
    }
}

macro_rules! owned_binop {
    ($tr:ident, $m:ident) => {
        impl $tr for Poly {
            type Output = Poly;
            fn $m(self, r: Poly) -> Poly {
                $tr::$m(&self, &r)
            }
        }
    };
}
owned_binop!(Add, add);
owned_binop!(Sub, sub);
owned_binop!(Mul, mul);

impl Neg for Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        -&self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Rational {
        Rational::parse(s).unwrap()
    }
    fn qs(v: &[&str]) -> Vec<Rational> {
        v.iter().map(|s| q(s)).collect()
    }
    fn ints(c: &[i64]) -> Poly {
        Poly::from_ints(c)
    }

    fn check_isolation(p: &Poly, roots: &[Rational]) {
        let mut want: Vec<Rational> = roots.to_vec();
        want.sort();
        want.dedup();
        let iso = p.isolate_real_roots();
        assert_eq!(iso.len(), want.len(), "{p:?}: {iso:?}");
        assert_eq!(p.count_real_roots(), Some(want.len()));
        let sf = p.square_free_part();
        for (r, a) in want.iter().zip(&iso) {
            assert!(a.brackets(r), "{p:?}: {r} not in {a:?}");
            assert_eq!(a.cmp_rational(r), Ordering::Equal);
            if a.exact().is_none() {
                let (sl, sh) = (sf.sign_at(a.lo()), sf.sign_at(a.hi()));
                assert!(sl != Sign::Zero && sh == sl.flip(), "{a:?}");
                assert_eq!(p.count_roots_in(a.lo(), a.hi()), Some(1));
            }
            let mut b = a.clone();
            b.refine(40);
            assert!(b.width() <= Rational::pow2(-40) && b.brackets(r));
        }
    }

    #[test]
    fn arithmetic_division_and_gcd() {
        let a = ints(&[1, 2, 3, 4]);
        let d = ints(&[-1, 0, 2]);
        let (qq, r) = a.div_rem(&d).unwrap();
        assert_eq!(&(&qq * &d) + &r, a);
        assert!(r.degree().unwrap() < 2);
        assert!(a.div_rem(&Poly::zero()).is_none());
        assert_eq!(
            ints(&[1, 1]).div_rem(&a).unwrap(),
            (Poly::zero(), ints(&[1, 1]))
        );
        let p = Poly::from_roots(&qs(&["1/3", "2", "2"]));
        assert_eq!(
            p.gcd(&Poly::from_roots(&qs(&["2", "-7"]))),
            Poly::from_roots(&qs(&["2"]))
        );
        assert_eq!(p.square_free_part(), Poly::from_roots(&qs(&["1/3", "2"])));
        assert_eq!(ints(&[5]).square_free_part(), Poly::one());
        assert_eq!(ints(&[0, 0, 0]), Poly::zero());
        assert_eq!(Poly::zero().degree(), None);
        assert_eq!(ints(&[1, 0, 3]).derivative(), ints(&[0, 6]));
        assert_eq!(&a - &a, Poly::zero());
        assert_eq!(-&a + a.clone(), Poly::zero());
        assert_eq!(p.eval(&q("2")), Rational::ZERO);
        assert_eq!(p.sign_at(&q("0")), Sign::Negative);
        let x = RInterval::new(q("-1"), q("1/2")).unwrap();
        let e = a.eval_interval(&x);
        for t in ["-1", "-1/2", "0", "1/4", "1/2"] {
            assert!(e.contains(&a.eval(&q(t))));
        }
        assert_eq!(format!("{:?}", ints(&[-2, 0, 1])), "1·x^2 + -2");
        assert_eq!(Poly::zero().count_roots_in(&q("0"), &q("1")), None);
        assert!(Poly::zero().isolate_real_roots().is_empty());
        assert!(ints(&[3]).isolate_real_roots().is_empty());
    }

    #[test]
    fn sqrt_two() {
        let p = ints(&[-2, 0, 1]);
        let r = p.isolate_real_roots();
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].sign(), Sign::Negative);
        assert_eq!(r[1].sign(), Sign::Positive);
        for a in &r {
            assert!(a.exact().is_none());
            assert_ne!(p.sign_at(a.lo()), p.sign_at(a.hi()));
        }
        let s2 = r[1].enclosure(60);
        assert!(s2.lo.square() < q("2") && q("2") < s2.hi.square());
        assert!(s2.width() <= Rational::pow2(-60));
        assert_eq!(r[1].cmp_rational(&q("1.41421356")), Ordering::Greater);
        assert_eq!(r[1].cmp_rational(&q("1.41421357")), Ordering::Less);
        assert_eq!(r[0].cmp_rational(&q("-1.41421356")), Ordering::Less);
        assert_eq!(r[0], r[1].neg());
        assert!((r[1].to_f64() - std::f64::consts::SQRT_2).abs() < 1e-15);
        assert_eq!(p.count_roots_in(&q("-2"), &q("0")), Some(1));
        assert_eq!(p.count_roots_in(&q("1.5"), &q("1.4")), Some(0));
    }

    #[test]
    fn multiple_and_exact_roots() {
        let roots = qs(&["1/3", "1/2", "-5", "-5"]);
        let p = Poly::from_roots(&roots);
        check_isolation(&p, &roots);
        // (lo, hi] semantics.
        assert_eq!(p.count_roots_in(&q("-5"), &q("1/2")), Some(2));
        assert_eq!(p.count_roots_in(&q("-6"), &q("-5")), Some(1));
        assert_eq!(p.count_roots_in(&q("1/3"), &q("0.4")), Some(0));
        // Roots exactly on bisection points: 0 and the bound's halves.
        let r = qs(&["0", "1", "-1", "2"]);
        check_isolation(&Poly::from_roots(&r), &r);
    }

    #[test]
    fn four_roots_of_sqrt2_plus_sqrt3() {
        let p = ints(&[1, 0, -10, 0, 1]);
        let r = p.isolate_real_roots();
        assert_eq!(r.len(), 4);
        let (a, b) = (2f64.sqrt(), 3f64.sqrt());
        let want = [-a - b, a - b, b - a, a + b];
        for (a, w) in r.iter().zip(want) {
            assert!((a.to_f64() - w).abs() < 1e-14, "{a:?} vs {w}");
            assert_ne!(p.sign_at(a.lo()), p.sign_at(a.hi()));
        }
        // √2 + √3 ≈ 3.14626 > π-ish rational, < 3.1463.
        assert_eq!(r[3].cmp_rational(&q("3.1416")), Ordering::Greater);
        assert_eq!(r[3].cmp_rational(&q("3.1463")), Ordering::Less);
        assert!(r[0] < r[1] && r[1] < r[2] && r[2] < r[3]);
    }

    #[test]
    fn equality_across_different_polynomials() {
        let s2 = Algebraic::root_of(&ints(&[-2, 0, 1]), 1).unwrap();
        let s2b = Algebraic::root_of(&ints(&[4, 0, -4, 0, 1]), 1).unwrap();
        assert_eq!(s2.cmp(&s2b), Ordering::Equal);
        // (x² − 2)(x − 3): a genuinely different polynomial with √2 as a root.
        let c = ints(&[6, -2, -3, 1]);
        let roots = c.isolate_real_roots();
        assert_eq!(roots.len(), 3);
        assert_eq!(roots[1].cmp(&s2), Ordering::Equal);
        assert_eq!(s2.cmp(&roots[1]), Ordering::Equal);
        assert_eq!(roots[0].cmp(&s2), Ordering::Less);
        assert_eq!(roots[2].cmp(&s2), Ordering::Greater);
        // A wide user interval around √2 for (x²−2)(x²−3): equal to √2, less than √3.
        let d = ints(&[6, 0, -5, 0, 1]);
        let w = Algebraic::new(&d, q("1"), q("1.5")).unwrap();
        assert_eq!(w, s2);
        let s3 = Algebraic::new(&d, q("1.5"), q("2")).unwrap();
        assert_eq!(s2.cmp(&s3), Ordering::Less);
        assert!(Algebraic::new(&d, q("1"), q("2")).is_none());
        assert!(Algebraic::new(&d, q("2"), q("3")).is_none());
        // An exact root reached through `new`, and rational vs algebraic.
        let t = Poly::from_roots(&qs(&["1/3", "1"]));
        assert!(Algebraic::new(&t, q("0"), q("1")).is_none());
        let e = Algebraic::new(&t, q("0"), q("1/2")).unwrap();
        assert!(e.exact().is_none() && e == Algebraic::from_rational(&q("1/3")));
        assert_eq!(
            Algebraic::new(&t, q("1/3"), q("1")).unwrap().exact(),
            Some(&q("1"))
        );
        assert!(Algebraic::from_rational(&q("1.5")) > s2);
        assert!(Algebraic::from_rational(&q("1.4")) < s2);
        // Very close but distinct numbers: √2 vs the root of x² − 2 − 10⁻³⁰.
        let close = Algebraic::root_of(
            &Poly::new(vec![-q("2.000000000000000000000000000001"), q("0"), q("1")]),
            1,
        )
        .unwrap();
        assert_eq!(s2.cmp(&close), Ordering::Less);
        assert_eq!(close.cmp(&s2), Ordering::Greater);
        assert_eq!(Algebraic::from_rational(&q("0")).sign(), Sign::Zero);
        // `new` with a root at the (excluded) lower end.
        let x2 = Poly::from_roots(&qs(&["0", "1"]));
        assert_eq!(
            Algebraic::new(&x2, q("0"), q("2")).unwrap().exact(),
            Some(&q("1"))
        );
        let h = Algebraic::new(&x2, q("0"), q("3")).unwrap();
        assert!(h.brackets(&q("1")) && h.lo() > &q("0") && x2.sign_at(h.lo()) != Sign::Zero);
        assert!(Algebraic::new(&x2, q("5"), q("5")).is_none());
        assert!(Algebraic::new(&ints(&[7]), q("0"), q("1")).is_none());
    }

    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1);
            self.0 >> 33
        }
        fn small(&mut self, n: u64) -> i64 {
            (self.next() % (2 * n + 1)) as i64 - n as i64
        }
    }

    #[test]
    fn random_products_of_linear_factors() {
        let mut g = Lcg(0x5eed);
        for _ in 0..60 {
            let k = 1 + (g.next() % 6) as usize;
            let mut roots: Vec<Rational> = Vec::new();
            for _ in 0..k {
                let r = if !roots.is_empty() && g.next().is_multiple_of(4) {
                    roots[(g.next() as usize) % roots.len()].clone()
                } else {
                    Rational::from_frac(g.small(40), 1 + (g.next() % 12) as i64).unwrap()
                };
                roots.push(r);
            }
            let lead = Rational::from_frac(g.small(5).max(1), 1 + (g.next() % 3) as i64).unwrap();
            let p = Poly::from_roots(&roots).scale(&lead);
            check_isolation(&p, &roots);
            // Counting on random windows agrees with the known roots.
            for _ in 0..5 {
                let a = Rational::from_frac(g.small(50), 3).unwrap();
                let b = Rational::from_frac(g.small(50), 3).unwrap();
                let mut want: Vec<&Rational> =
                    roots.iter().filter(|r| &a < *r && *r <= &b).collect();
                want.sort();
                want.dedup();
                assert_eq!(p.count_roots_in(&a, &b), Some(want.len()));
            }
        }
    }

    #[test]
    fn random_quadratics_and_sorting() {
        // ±√n for n in 1..=20 and n/3: the exact order agrees with f64.
        let mut v: Vec<Algebraic> = Vec::new();
        for n in 1..=20 {
            v.extend(ints(&[-n, 0, 1]).isolate_real_roots());
            v.push(Algebraic::from_rational(
                &Rational::from_frac(n, 3).unwrap(),
            ));
        }
        let mut sorted = v.clone();
        sorted.sort();
        for w in sorted.windows(2) {
            assert!(w[0] <= w[1]);
            assert!(w[0].to_f64() <= w[1].to_f64());
        }
        // √4 = 2 = 6/3 and √9 = 3 = 9/3 are ties found exactly.
        let two = Algebraic::from_rational(&q("2"));
        assert_eq!(sorted.iter().filter(|a| **a == two).count(), 2);
    }
}
