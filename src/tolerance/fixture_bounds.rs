//! The interval lower bound of the two immobilisation margins over a box of
//! clamp-edge endpoints (the prover's half of the certified radius; the
//! trusted checker `check::fixture_tolerance` has its own implementation).
//!
//! With `v_c1 = (p, q)`, `v_c2 = (r, s)`, `u = p − r > 0`, `w = s − q > 0`
//! (outward normal `(w, u)`), clamp height `H`, bottom half-length `a'` and
//! segment height `y_p'`, the normal meets `y = y_p'` at
//! `x₃ = p − (H − q)u/w − (w/u)(H − y_p')`. Multiplying `x₃ + a' > 0` and
//! `a' − x₃ > 0` by `uw > 0`:
//!
//! * `G₊ = uw(a' + p) − (H − q)u² − (H − y_p')w² > 0`,
//! * `G₋ = uw(a' − p) + (H − q)u² + (H − y_p')w² > 0`,
//!
//! i.e. `G_σ = uw(a' + σp) − σ(H − q)u² − σc w²` with `c = H − y_p'`. Both
//! increase with `a'`; `G₊` increases and `G₋` decreases with `y_p'`, so the
//! worst members take `a' = a − ε` and `y_p' = y_p ∓ ε`. The bound on a box
//! fixes every variable whose partial derivative has a definite sign over
//! the box at its minimising end, then evaluates `G_σ` in exact rational
//! interval arithmetic.
//!
//! **The line bound** ([`Margin::line_verdict`], exact on a box). `x₃`
//! depends on the clamp edge only through its line: with `k = w/u > 0`
//! and `A = H − q`, `x₃ = p − A/k − c·k`. Over a box with `u, w > 0` and
//! `q < H < s`:
//!
//! * `∂x₃/∂p = (s − H)/w + c·w/u²` and `∂x₃/∂q = u(s − H)/w² + c/u`; their
//!   signs are those of `(s − H)u² + c·w³` and `(s − H)u² + c·w²`
//!   (multiplied by `wu² > 0`, `w²u > 0`), decided by interval evaluation.
//!   When both are definite, `p` and `q` are fixed at the end that
//!   extremises `x₃` (low ends for the minimum, `σ = +1`; high ends for the
//!   maximum, `σ = −1`).
//! * With `(p, q)` fixed, `k = (s − q)/(p − r)` increases in `r` and `s`, so
//!   the `(r, s)` box maps onto `k ∈ [(s_lo − q)/(p − r_lo), (s_hi − q)/(p − r_hi)]`.
//!   `φ(k) = p − A/k − c·k` is concave (`φ'' = −2A/k³ < 0`): its minimum is at
//!   an end; its maximum is at an end unless `φ'` changes sign inside, and
//!   then it is `p − 2√(Ac)` at `k² = A/c` (Eq. 8), compared with `a'`
//!   without a square root (`a' − p + 2√(Ac) > 0` iff `a' > p` or
//!   `4Ac > (p − a')²`).
//!
//! So the verdict on a box is exact (proved / fails somewhere in the box)
//! whenever the two signs are definite — on the whole domain when `c > 0`,
//! independent of the number of vertices — and the branch and bound only
//! splits `p` or `q` where a sign is not definite.

use crate::exact::{RInterval, Rational};

/// `[p, q, r, s]` intervals.
pub type Box4 = [RInterval; 4];

/// The constants of one margin: `σ = ±1`, `a' = a`, `c = H − y_p'`, `H`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Margin {
    /// `+1` for `x₃ > x₁`, `−1` for `x₃ < x₂`.
    pub sigma: i8,
    /// The worst bottom half-length `a − ε`.
    pub a: Rational,
    /// `H − y_p'` at the worst segment height.
    pub c: Rational,
    /// Clamp height.
    pub h: Rational,
}

fn pt(x: &Rational) -> RInterval {
    RInterval::point(x.clone())
}

impl Margin {
    fn sgn(&self, x: &RInterval) -> RInterval {
        if self.sigma >= 0 { x.clone() } else { -x }
    }

    /// `G_σ` over the box (natural interval extension).
    pub fn eval(&self, b: &Box4) -> RInterval {
        let u = &b[0] - &b[2];
        let w = &b[3] - &b[1];
        let hq = &pt(&self.h) - &b[1];
        let aps = self.sgn(&b[0]).add_rational(&self.a);
        let t1 = &(&u * &w) * &aps;
        let t2 = self.sgn(&(&hq * &u.square()));
        let t3 = self.sgn(&w.square().scale(&self.c));
        &(&t1 - &t2) - &t3
    }

    /// Partial derivatives `∂G/∂p, ∂G/∂q, ∂G/∂r, ∂G/∂s` over the box.
    pub fn gradient(&self, b: &Box4) -> Box4 {
        let u = &b[0] - &b[2];
        let w = &b[3] - &b[1];
        let hq = &pt(&self.h) - &b[1];
        let aps = self.sgn(&b[0]).add_rational(&self.a);
        let two = Rational::from_int(2);
        let s_uw = self.sgn(&(&u * &w));
        let s_hqu2 = self.sgn(&(&hq * &u).scale(&two));
        let s_cw2 = self.sgn(&w.scale(&(&self.c * &two)));
        let w_aps = &w * &aps;
        let u_aps = &u * &aps;
        let s_u2 = self.sgn(&u.square());
        [
            &(&w_aps + &s_uw) - &s_hqu2,
            &(&(-&u_aps) + &s_u2) + &s_cw2,
            &(-&w_aps) + &s_hqu2,
            &u_aps - &s_cw2,
        ]
    }

    /// A rigorous lower bound of `G_σ` over the box.
    pub fn lower_bound(&self, b: &Box4) -> Rational {
        let g = self.gradient(b);
        let mut r = b.clone();
        for k in 0..4 {
            if g[k].strictly_positive() {
                r[k] = pt(&b[k].lo);
            } else if g[k].strictly_negative() {
                r[k] = pt(&b[k].hi);
            }
        }
        self.eval(&r).lo
    }
}

/// The exact decision of the line bound on a box.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LineVerdict {
    /// The margin is positive on the whole box.
    Proved,
    /// Some point of the box has margin `≤ 0` (no cover can prove it).
    Fails,
    /// The line bound does not apply: a precondition (`u, w > 0`,
    /// `q < H < s`) is not certain on the box, or the sign of `∂x₃/∂p`
    /// (`Some(0)`) or `∂x₃/∂q` (`Some(1)`) is not definite.
    Undecided(Option<usize>),
}

impl Margin {
    /// The line bound (module docs): exact verdict for the box, if the
    /// signs of `∂x₃/∂p`, `∂x₃/∂q` are definite on it.
    pub fn line_verdict(&self, b: &Box4) -> LineVerdict {
        let u = &b[0] - &b[2];
        let w = &b[3] - &b[1];
        let sh = b[3].add_rational(&-&self.h);
        if !(u.strictly_positive()
            && w.strictly_positive()
            && sh.strictly_positive()
            && b[1].hi < self.h)
        {
            return LineVerdict::Undecided(None);
        }
        let su2 = &sh * &u.square();
        let w2 = w.square();
        let dp = &su2 + &(&w2 * &w).scale(&self.c);
        let dq = &su2 + &w2.scale(&self.c);
        let want_low = self.sigma >= 0;
        let pick = |d: &RInterval, x: &RInterval, k: usize| -> Result<Rational, LineVerdict> {
            let low = if d.strictly_positive() {
                want_low
            } else if d.strictly_negative() {
                !want_low
            } else {
                return Err(LineVerdict::Undecided(Some(k)));
            };
            Ok(if low { x.lo.clone() } else { x.hi.clone() })
        };
        let p = match pick(&dp, &b[0], 0) {
            Ok(p) => p,
            Err(v) => return v,
        };
        let q = match pick(&dq, &b[1], 1) {
            Ok(q) => q,
            Err(v) => return v,
        };
        let big_a = &self.h - &q;
        let k_lo = &(&b[3].lo - &q) / &(&p - &b[2].lo);
        let k_hi = &(&b[3].hi - &q) / &(&p - &b[2].hi);
        let phi = |k: &Rational| &(&p - &(&big_a / k)) - &(&self.c * k);
        let positive = |x: Rational| {
            if x > Rational::ZERO {
                LineVerdict::Proved
            } else {
                LineVerdict::Fails
            }
        };
        if want_low {
            let (f_lo, f_hi) = (phi(&k_lo), phi(&k_hi));
            let m = if f_lo < f_hi { f_lo } else { f_hi };
            return positive(&m + &self.a);
        }
        // Maximum of the concave φ: φ'(k) = (A − c k²)/k².
        let slope = |k: &Rational| &big_a - &(&self.c * &k.square());
        if slope(&k_hi) >= Rational::ZERO {
            return positive(&self.a - &phi(&k_hi));
        }
        if slope(&k_lo) <= Rational::ZERO {
            return positive(&self.a - &phi(&k_lo));
        }
        // Interior maximum p − 2√(Ac) (here c > A/k_hi² > 0).
        let gap = &p - &self.a;
        if gap < Rational::ZERO {
            return LineVerdict::Proved;
        }
        positive(&(&Rational::from_int(4) * &(&big_a * &self.c)) - &gap.square())
    }
}

/// Split dimension of a box: the widest.
pub fn widest(b: &Box4) -> usize {
    let mut best = 0;
    for k in 1..4 {
        if b[k].width() > b[best].width() {
            best = k;
        }
    }
    best
}

/// The two halves of `b` along `k`.
pub fn split(b: &Box4, k: usize) -> (Box4, Box4) {
    let m = b[k].mid();
    let mut lo = b.clone();
    let mut hi = b.clone();
    lo[k] = RInterval::spanning(b[k].lo.clone(), m.clone());
    hi[k] = RInterval::spanning(m, b[k].hi.clone());
    (lo, hi)
}

/// Branch and bound: a preorder cover tree (`'L'` leaf, `'0'…'3'` split on
/// that variable at the midpoint, lower half first) proving `G_σ > 0` on
/// `domain`, or `None` past `max_nodes` nodes or depth 64, or as soon as
/// the exact line bound finds a box on which the margin fails.
///
/// A leaf is a box on which the line bound proves the margin, or else the
/// monotone interval bound [`Margin::lower_bound`] is positive. Where the
/// line bound is undecided because the sign of `∂x₃/∂p` or `∂x₃/∂q` is not
/// definite, that variable is split (the others cannot help it); otherwise
/// the widest.
pub fn prove(m: &Margin, domain: &Box4, max_nodes: usize) -> Option<String> {
    let mut out = String::new();
    fn rec(m: &Margin, b: &Box4, depth: u32, out: &mut String, max: usize) -> bool {
        if out.len() >= max || depth > 64 {
            return false;
        }
        let undecided = match m.line_verdict(b) {
            LineVerdict::Proved => {
                out.push('L');
                return true;
            }
            LineVerdict::Fails => return false,
            LineVerdict::Undecided(k) => k,
        };
        if m.lower_bound(b) > Rational::ZERO {
            out.push('L');
            return true;
        }
        let k = match undecided {
            Some(k) => k,
            None => widest(b),
        };
        out.push(char::from(b'0' + k as u8));
        let (lo, hi) = split(b, k);
        rec(m, &lo, depth + 1, out, max) && rec(m, &hi, depth + 1, out, max)
    }
    rec(m, domain, 0, &mut out, max_nodes).then_some(out)
}
