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
/// `domain`, or `None` past `max_nodes` nodes or depth 64.
pub fn prove(m: &Margin, domain: &Box4, max_nodes: usize) -> Option<String> {
    let mut out = String::new();
    fn rec(m: &Margin, b: &Box4, depth: u32, out: &mut String, max: usize) -> bool {
        if out.len() >= max || depth > 64 {
            return false;
        }
        if m.lower_bound(b) > Rational::ZERO {
            out.push('L');
            return true;
        }
        let k = widest(b);
        out.push(char::from(b'0' + k as u8));
        let (lo, hi) = split(b, k);
        rec(m, &lo, depth + 1, out, max) && rec(m, &hi, depth + 1, out, max)
    }
    rec(m, domain, 0, &mut out, max_nodes).then_some(out)
}
