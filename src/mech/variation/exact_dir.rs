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

use dashu::base::{Gcd, UnsignedAbs};
use dashu::integer::{IBig, UBig};

use crate::exact::{Algebraic, Dir, Poly, Rational, Sign};

/// `(a, b, c)` scaled by a positive rational to coprime integers (same
/// roots, same signs): the common denominator is cleared and the content
/// divided out, so the root isolation works on the shortest numbers.
fn primitive(a: &Rational, b: &Rational, c: &Rational) -> [Rational; 3] {
    let mut l = UBig::ONE;
    for v in [a, b, c] {
        let d = v.denom();
        if !(&l % d).is_zero() {
            let g = l.clone().gcd(d);
            l = &l / &g * d;
        }
    }
    let li = IBig::from(l);
    let ints: Vec<IBig> = [a, b, c]
        .iter()
        .map(|v| v.numer() * (&li / IBig::from(v.denom().clone())))
        .collect();
    let mut g = UBig::ZERO;
    for i in &ints {
        let m = i.clone().unsigned_abs();
        g = if g.is_zero() { m } else { g.gcd(&m) };
    }
    let gi = IBig::from(g);
    let scale = |i: &IBig| {
        if gi.is_zero() || gi == IBig::ONE {
            Rational::from_ibig(i.clone())
        } else {
            Rational::from_ibig(i / &gi)
        }
    };
    [scale(&ints[0]), scale(&ints[1]), scale(&ints[2])]
}

/// An exact direction (see the module docs).
#[derive(Clone, Debug)]
pub struct ExactDir {
    /// 0: `x > 0, y ≥ 0`; 1: `+y` axis; 2: `x < 0`; 3: `−y` axis; 4: `x > 0, y < 0`.
    sector: u8,
    /// `y/x` in sectors 0, 2, 4.
    slope: Option<Algebraic>,
    /// The angle in `[0, 2π)` as an f64, computed once (for humans, plots,
    /// probe guidance; never for a decision).
    approx: f64,
}

/// The f64 angle of sector + slope (not rigorous).
fn angle_from(sector: u8, slope: f64) -> f64 {
    match sector {
        1 => PI / 2.0,
        3 => 1.5 * PI,
        2 => slope.atan() + PI,
        4 => slope.atan() + TAU,
        _ => slope.atan(),
    }
}

/// The two roots of `a + b s + c s²` (`c ≠ 0`, positive discriminant),
/// increasing, each with an f64 value: f64 roots, then rational brackets
/// `2^-40` relative wide *verified exactly* (the polynomial changes sign
/// across each bracket, brackets disjoint) and turned into [`Algebraic`]s.
/// `None` when f64 cannot guide (overflow, near-double root, failed
/// verification): the caller isolates with Sturm sequences instead.
fn guided_roots(
    g: &Poly,
    a: &Rational,
    b: &Rational,
    c: &Rational,
) -> Option<Vec<(Algebraic, f64)>> {
    let (af, bf, cf) = (a.to_f64(), b.to_f64(), c.to_f64());
    if !(af.is_finite() && bf.is_finite() && cf.is_finite()) || cf == 0.0 {
        return None;
    }
    let d = bf * bf - 4.0 * af * cf;
    if d.is_nan() || d <= 0.0 {
        return None;
    }
    let sq = d.sqrt();
    let qv = -0.5 * (bf + if bf < 0.0 { -sq } else { sq });
    if qv == 0.0 {
        return None;
    }
    let mut r = [qv / cf, af / qv];
    if !(r[0].is_finite() && r[1].is_finite()) {
        return None;
    }
    r.sort_by(f64::total_cmp);
    let mut out: Vec<(Algebraic, f64)> = Vec::with_capacity(2);
    let mut prev_hi: Option<Rational> = None;
    for x in r {
        let w = (x.abs() * 2f64.powi(-40)).max(2f64.powi(-60));
        let lo = Rational::from_f64(x - w)?;
        let hi = Rational::from_f64(x + w)?;
        if prev_hi.as_ref().is_some_and(|p| *p >= lo) {
            return None;
        }
        let (sl, sh) = (g.sign_at(&lo), g.sign_at(&hi));
        if sl == Sign::Zero || sh == Sign::Zero || sl == sh {
            return None;
        }
        let alg = Algebraic::new(g, lo, hi.clone())?;
        prev_hi = Some(hi);
        out.push((alg, x));
    }
    Some(out)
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
                Sign::Positive => Some(ExactDir::vertical(1)),
                Sign::Negative => Some(ExactDir::vertical(3)),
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
        let approx = angle_from(sector, s.to_f64());
        Some(ExactDir {
            sector,
            slope: Some(Algebraic::from_rational(&s)),
            approx,
        })
    }

    fn vertical(sector: u8) -> ExactDir {
        ExactDir {
            sector,
            slope: None,
            approx: angle_from(sector, 0.0),
        }
    }

    /// The two directions with slope `s` (`x > 0` and `x < 0`).
    fn with_slope(s: Algebraic, approx_slope: f64, out: &mut Vec<ExactDir>) {
        let sector = if s.sign() == Sign::Negative { 4 } else { 0 };
        out.push(ExactDir {
            sector,
            slope: Some(s.clone()),
            approx: angle_from(sector, approx_slope),
        });
        out.push(ExactDir {
            sector: 2,
            slope: Some(s),
            approx: angle_from(2, approx_slope),
        });
    }

    /// From a kernel [`Dir`].
    pub fn from_dir(d: &Dir) -> ExactDir {
        ExactDir::from_vector(d.x(), d.y()).unwrap_or(ExactDir {
            sector: 0,
            slope: None,
            approx: 0.0,
        })
    }

    /// Every direction `u` with `a x² + b xy + c y² = 0`; `None` when the
    /// form is identically zero (every direction solves it).
    pub fn roots_of_form(a: &Rational, b: &Rational, c: &Rational) -> Option<Vec<ExactDir>> {
        if a.is_zero() && b.is_zero() && c.is_zero() {
            return None;
        }
        let [a, b, c] = primitive(a, b, c);
        let (a, b, c) = (&a, &b, &c);
        let mut out = Vec::new();
        if c.is_zero() {
            out.push(ExactDir::vertical(1));
            out.push(ExactDir::vertical(3));
        }
        let g = Poly::new(vec![a.clone(), b.clone(), c.clone()]);
        if !c.is_zero() {
            let disc = b * b - Rational::from_int(4) * a * c;
            match disc.sign() {
                Sign::Negative => return Some(out),
                Sign::Zero => {
                    let r = -(b / &(Rational::from_int(2) * c));
                    let f = r.to_f64();
                    ExactDir::with_slope(Algebraic::from_rational(&r), f, &mut out);
                    return Some(out);
                }
                Sign::Positive => {
                    if let Some(rs) = guided_roots(&g, a, b, c) {
                        for (s, f) in rs {
                            ExactDir::with_slope(s, f, &mut out);
                        }
                        return Some(out);
                    }
                }
            }
        } else if !b.is_zero() {
            let r = -(a / b);
            let f = r.to_f64();
            ExactDir::with_slope(Algebraic::from_rational(&r), f, &mut out);
            return Some(out);
        }
        if g.degree().is_some_and(|d| d >= 1) {
            for s in g.isolate_real_roots() {
                let f = s.to_f64();
                ExactDir::with_slope(s, f, &mut out);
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

    /// Rigorous f64 bounds for the radix ordering of directions
    /// (`exact_order.rs`): `(sector, lo, hi)` with `lo ≤ slope ≤ hi` (both
    /// `0` on the vertical sectors, where every direction of the sector is
    /// the same). The exact order is (sector, slope), so two directions of
    /// one sector whose `[lo, hi]` are disjoint compare as their bounds do.
    /// `None` for the degenerate zero direction (no slope off the vertical),
    /// which compares equal to its whole sector.
    pub(crate) fn order_bounds(&self) -> Option<(u8, f64, f64)> {
        match (&self.slope, self.sector) {
            (_, 1) | (_, 3) => Some((self.sector, 0.0, 0.0)),
            (Some(s), sector) => Some((sector, s.lo().enclosure().lo, s.hi().enclosure().hi)),
            (None, _) => None,
        }
    }

    /// The angle in `[0, 2π)` (for humans, plots and the f64 comparison; not
    /// rigorous; cached at construction).
    pub fn to_f64(&self) -> f64 {
        self.approx
    }

    /// The angle from the algebraic slope refined to 2^-60 (slower than
    /// [`Self::to_f64`]; not rigorous either).
    fn precise_f64(&self) -> f64 {
        match &self.slope {
            Some(s) => angle_from(self.sector, s.to_f64()),
            None => self.approx,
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
    ///
    /// Small probes first (2^-12 … 2^-60 grids): every exact quantity
    /// derived from the probe (`δ_E(m)²`, the level forms) is then short.
    pub fn rational_between(&self, other: &ExactDir, wraps: bool) -> Option<Dir> {
        self.rational_between_at(other, wraps, self.to_f64(), other.to_f64())
            .or_else(|| {
                self.rational_between_at(other, wraps, self.precise_f64(), other.precise_f64())
            })
    }

    fn rational_between_at(&self, other: &ExactDir, wraps: bool, a: f64, b: f64) -> Option<Dir> {
        let mut b = b;
        if wraps || b <= a {
            b += TAU;
        }
        for bits in [12, 20, 28, 40, 52, 60] {
            if bits < 60 && (b - a) * 2f64.powi(bits) < 4.0 {
                continue;
            }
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
    /// Angular order on `[0, 2π)`, exact. Filter: disjoint isolating
    /// brackets decide without the (cloning, gcd-testing) algebraic
    /// comparison; only near-ties and exact ties reach it.
    fn cmp(&self, o: &ExactDir) -> Ordering {
        match self.sector.cmp(&o.sector) {
            Ordering::Equal => match (&self.slope, &o.slope) {
                (Some(a), Some(b)) => {
                    if a.hi() < b.lo() {
                        Ordering::Less
                    } else if b.hi() < a.lo() {
                        Ordering::Greater
                    } else {
                        a.cmp(b)
                    }
                }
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
