//! Univariate polynomials over ℚ, exact real-root isolation (Sturm sequences
//! and bisection), and real algebraic numbers.
//!
//! * this file: [`Poly`] — dense rational polynomials, arithmetic, division,
//!   gcd, square-free part, root bound;
//! * `sturm.rs`: [`Sturm`] sequences, root counting and isolation
//!   ([`Poly::isolate_real_roots`]);
//! * `algebraic.rs`: [`Algebraic`] real algebraic numbers, their refinement
//!   and exact comparison (see there for the procedure).
//!
//! Every decision is exact.

use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use dashu::base::BitTest;
use dashu::integer::UBig;

use super::enclosure::RInterval;
use super::predicates::Sign;
use super::rational::Rational;

mod algebraic;
mod sturm;

pub use algebraic::{Algebraic, Bracket, RootInterval};
pub use sturm::Sturm;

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

// Last in the file: `tests/architecture.rs` scans source lines up to the
// first `#[cfg(test)]`.
#[cfg(test)]
mod tests;
