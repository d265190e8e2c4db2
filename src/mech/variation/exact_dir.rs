//! Exact directions that are roots of homogeneous quadratic forms with
//! rational coefficients — the endpoints of every critical interval (§3):
//! `δ_E = r_I` is `⟨v,u⟩⟨N,u⟩ = c‖u‖²`, a horizontal hit of `δ_E` at a
//! level `ℓ` with `ℓ²` rational is `c²‖u‖² = ℓ²⟨N,u⟩²`, a hit of `r_X` is
//! `⟨v,u⟩² = ℓ²‖u‖²` — all of the form `a x² + b xy + c y² = 0`.
//!
//! An [`ExactDir`] is held as a *sector* (open half-plane `x > 0` split at
//! the +x axis, the two vertical directions, and `x < 0`) and, off the
//! vertical, the slope `s = y/x` as a real [`Algebraic`] number of degree
//! ≤ 2. The angular order on `[0, 2π)` is (sector, slope) — exact,
//! including equality (the kernel's gcd test), so coincident endpoints are
//! *detected*, never guessed. Signs of linear and quadratic forms at an
//! `ExactDir` are exact.

use std::cmp::Ordering;
use std::f64::consts::{PI, TAU};

use crate::exact::{Algebraic, Dir, Poly, Rational, Sign};

/// An exact direction (see the module docs).
#[derive(Clone, Debug)]
pub struct ExactDir {
    /// 0: `x > 0, y ≥ 0`; 1: `+y` axis; 2: `x < 0`; 3: `−y` axis; 4: `x > 0, y < 0`.
    sector: u8,
    /// `y/x` in sectors 0, 2, 4.
    slope: Option<Algebraic>,
}

fn sign_of(o: Ordering) -> Sign {
    match o {
        Ordering::Less => Sign::Negative,
        Ordering::Equal => Sign::Zero,
        Ordering::Greater => Sign::Positive,
    }
}

fn neg(s: Sign) -> Sign {
    match s {
        Sign::Negative => Sign::Positive,
        Sign::Zero => Sign::Zero,
        Sign::Positive => Sign::Negative,
    }
}

fn mul(a: Sign, b: Sign) -> Sign {
    match (a, b) {
        (Sign::Zero, _) | (_, Sign::Zero) => Sign::Zero,
        (x, y) if x == y => Sign::Positive,
        _ => Sign::Negative,
    }
}

/// Exact sign of `p + q s` at the algebraic `s`.
pub fn sign_linear_at(p: &Rational, q: &Rational, s: &Algebraic) -> Sign {
    if q.is_zero() {
        return p.sign();
    }
    let r = -(p / q);
    mul(q.sign(), sign_of(s.cmp_rational(&r)))
}

/// Exact sign of `a + b s + c s²` at the algebraic `s`.
pub fn sign_quadratic_at(a: &Rational, b: &Rational, c: &Rational, s: &Algebraic) -> Sign {
    if c.is_zero() {
        return sign_linear_at(a, b, s);
    }
    let disc = b * b - Rational::from_int(4) * a * c;
    match disc.sign() {
        Sign::Negative => c.sign(),
        Sign::Zero => {
            let r = -(b / &(Rational::from_int(2) * c));
            if s.cmp_rational(&r) == Ordering::Equal {
                Sign::Zero
            } else {
                c.sign()
            }
        }
        Sign::Positive => {
            let g = Poly::new(vec![a.clone(), b.clone(), c.clone()]);
            let mut sg = c.sign();
            for r in g.isolate_real_roots() {
                sg = mul(sg, sign_of(s.cmp(&r)));
            }
            sg
        }
    }
}

impl ExactDir {
    /// The direction of the nonzero rational vector `(x, y)`.
    pub fn from_vector(x: &Rational, y: &Rational) -> Option<ExactDir> {
        if x.is_zero() {
            return match y.sign() {
                Sign::Positive => Some(ExactDir {
                    sector: 1,
                    slope: None,
                }),
                Sign::Negative => Some(ExactDir {
                    sector: 3,
                    slope: None,
                }),
                Sign::Zero => None,
            };
        }
        let s = y / x;
        let sector = if x.sign() == Sign::Negative {
            2
        } else if s.sign() == Sign::Negative {
            4
        } else {
            0
        };
        Some(ExactDir {
            sector,
            slope: Some(Algebraic::from_rational(&s)),
        })
    }

    /// From a kernel [`Dir`].
    pub fn from_dir(d: &Dir) -> ExactDir {
        ExactDir::from_vector(d.x(), d.y()).unwrap_or(ExactDir {
            sector: 0,
            slope: None,
        })
    }

    /// Every direction `u` with `a x² + b xy + c y² = 0`; `None` when the
    /// form is identically zero (every direction solves it).
    pub fn roots_of_form(a: &Rational, b: &Rational, c: &Rational) -> Option<Vec<ExactDir>> {
        if a.is_zero() && b.is_zero() && c.is_zero() {
            return None;
        }
        let mut out = Vec::new();
        if c.is_zero() {
            out.push(ExactDir {
                sector: 1,
                slope: None,
            });
            out.push(ExactDir {
                sector: 3,
                slope: None,
            });
        }
        let g = Poly::new(vec![a.clone(), b.clone(), c.clone()]);
        if g.degree().is_some_and(|d| d >= 1) {
            for s in g.isolate_real_roots() {
                let pos = s.sign() == Sign::Negative;
                out.push(ExactDir {
                    sector: if pos { 4 } else { 0 },
                    slope: Some(s.clone()),
                });
                out.push(ExactDir {
                    sector: 2,
                    slope: Some(s),
                });
            }
        }
        Some(out)
    }

    /// The sign of `x` (+1, 0, −1) of the direction.
    fn x_sign(&self) -> Sign {
        match self.sector {
            0 | 4 => Sign::Positive,
            2 => Sign::Negative,
            _ => Sign::Zero,
        }
    }

    /// Exact sign of `p x + q y` at the direction.
    pub fn sign_linear(&self, p: &Rational, q: &Rational) -> Sign {
        match (&self.slope, self.sector) {
            (_, 1) => q.sign(),
            (_, 3) => neg(q.sign()),
            (Some(s), _) => mul(self.x_sign(), sign_linear_at(p, q, s)),
            (None, _) => Sign::Zero,
        }
    }

    /// Exact sign of `a x² + b xy + c y²` at the direction.
    pub fn sign_form(&self, a: &Rational, b: &Rational, c: &Rational) -> Sign {
        match (&self.slope, self.sector) {
            (_, 1) | (_, 3) => c.sign(),
            (Some(s), _) => sign_quadratic_at(a, b, c, s),
            (None, _) => Sign::Zero,
        }
    }

    /// `true` when the direction is in the closed ccw arc from `s` to `t`
    /// (rational vectors, arc shorter than π).
    pub fn in_arc(&self, s: &Dir, t: &Dir) -> bool {
        // cross(s, u) ≥ 0 and cross(u, t) ≥ 0.
        let a = self.sign_linear(&-s.y(), s.x());
        let b = self.sign_linear(t.y(), &-t.x());
        a != Sign::Negative && b != Sign::Negative
    }

    /// The angle in `[0, 2π)` (for humans, plots and the f64 comparison; not rigorous).
    pub fn to_f64(&self) -> f64 {
        match (self.sector, &self.slope) {
            (1, _) => PI / 2.0,
            (3, _) => 1.5 * PI,
            (2, Some(s)) => s.to_f64().atan() + PI,
            (4, Some(s)) => s.to_f64().atan() + TAU,
            (_, Some(s)) => s.to_f64().atan(),
            _ => 0.0,
        }
    }

    /// A rational direction near the angle `t` (f64), `2^-bits` accurate.
    pub fn rational_near(t: f64, bits: i32) -> Option<Dir> {
        let k = 2f64.powi(bits);
        let x = Rational::from_f64((t.cos() * k).round())?;
        let y = Rational::from_f64((t.sin() * k).round())?;
        Dir::new(x, y)
    }

    /// A rational direction strictly inside the ccw arc `(self, other)`
    /// (`wraps`: the arc crosses angle 0). `None` if f64 guidance fails
    /// (arc narrower than ~2^-60 rad).
    pub fn rational_between(&self, other: &ExactDir, wraps: bool) -> Option<Dir> {
        let (a, mut b) = (self.to_f64(), other.to_f64());
        if wraps || b <= a {
            b += TAU;
        }
        for bits in [40, 52, 60] {
            for frac in [0.5, 0.3, 0.7] {
                let m = a + (b - a) * frac;
                let d = Self::rational_near(m, bits)?;
                let e = ExactDir::from_dir(&d);
                let ok = if wraps {
                    e > *self || e < *other
                } else {
                    e > *self && e < *other
                };
                if ok {
                    return Some(d);
                }
            }
        }
        None
    }
}

impl PartialEq for ExactDir {
    fn eq(&self, o: &ExactDir) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl Eq for ExactDir {}

impl PartialOrd for ExactDir {
    fn partial_cmp(&self, o: &ExactDir) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for ExactDir {
    /// Angular order on `[0, 2π)`, exact.
    fn cmp(&self, o: &ExactDir) -> Ordering {
        match self.sector.cmp(&o.sector) {
            Ordering::Equal => match (&self.slope, &o.slope) {
                (Some(a), Some(b)) => a.cmp(b),
                _ => Ordering::Equal,
            },
            other => other,
        }
    }
}

/// A lifted exact angle: `turn · 2π + angle(dir)`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Lifted {
    /// Whole turns.
    pub turn: i32,
    /// The direction.
    pub dir: ExactDir,
}

impl Lifted {
    /// The f64 value (not rigorous).
    pub fn to_f64(&self) -> f64 {
        f64::from(self.turn) * TAU + self.dir.to_f64()
    }
}
