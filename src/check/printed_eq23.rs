//! The printed side of Lemmas 1–2 of *Shape tolerance in feeding and
//! fixturing* (§3.5, Eqs. 2–3, Case 1), evaluated by the checker: a
//! certified enclosure of the printed right-hand side
//!
//! ```text
//! |l(e_k)| ∓ [ asin( ε sin(β−θ) / √((|cv_k| − ε cos(β−θ))² + ε² sin²(β−θ)) )
//!            + asin( ε (1 + sin θ) / √((|e_k| − ε cos θ)² + ε² sin² θ) ) ]
//! ```
//!
//! at one rational `θ₀`, with `β = π/2 − |l(e_k)|` (the angle at `v_k`
//! between `v_k c` and `e_k`; Eq. 1 reads `β'_k = γ + β_k + δ + λ`, and
//! `|l(e'_k)| = π/2 − β'_k`). Eq. 2 (Lemma 1) subtracts the bracket and
//! states the *minimum* over θ; Eq. 3 (Lemma 2) adds it and states the
//! *maximum*. Either way the printed extremum is at least as far out as the
//! right-hand side at any single `θ₀`, so one enclosure bounds it:
//! printed max ≥ RHS₃(θ₀) ≥ `lo`, printed min ≤ RHS₂(θ₀) ≤ `hi`.
//!
//! **Written for the checker, not copied from the claim code.** Both
//! `asin` terms are rewritten as `atan` of quotients whose ends are
//! monotone in the inputs, so no `asin` series and only one square root
//! (`|e_k|`) is needed:
//!
//! * `γ`: with `X = |cv_k| − ε cos(β−θ)` and `Y = ε sin(β−θ)` the argument
//!   is `Y / √(X² + Y²)`, the sine of the angle of `(X, Y)`; for `X > 0`
//!   that angle lies in `(−π/2, π/2)`, so `γ = atan(Y / X)`. With
//!   `cos|l|, sin|l|` the normalised components of `D = n_k · conj(w_k)`
//!   (`|D| = |e_k| |cv_k|`) both `X` and `Y` carry the factor
//!   `1 / (|e_k||cv_k|)`, which cancels: `Y/X = ε (D_x c − D_y s) /
//!   (|e_k| |cv_k|² − ε (D_y c + D_x s))` with `(s, c) = (sin θ₀, cos θ₀)`
//!   and `|cv_k|² = w_k · w_k` exact. `X ≤ 0` anywhere in the enclosure is
//!   reported, not guessed.
//! * the second term: with `N = ε(1 + sin θ) ≥ 0` and `L² = |e_k|² + ε² −
//!   2ε|e_k| cos θ` (the printed radicand, expanded exactly), `asin(N/L) =
//!   atan(N / √(L² − N²))` for `N < L`, increasing in `N` and decreasing in
//!   `L²`; so its lower end is taken at `(N_lo, L²_hi)` and its upper end at
//!   `(N_hi, L²_lo)`. `N ≥ L` anywhere is reported (`asin` undefined).
//!
//! Every enclosure is rigorous rational interval arithmetic
//! (`exact::enclosure`: `sin_cos`, `sqrt`, `atan`, `angle_of`); nothing is
//! decided on an f64.

use crate::exact::enclosure::{angle_of, atan, sin_cos, sqrt};
use crate::exact::{RInterval, Rational, Sign};
use crate::geom::QPoint;

/// Precision of every enclosure here, in bits.
const BITS: u32 = 128;

/// Which printed equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PrintedEquation {
    /// Eq. 2 (Lemma 1): `min |l(e'_k)| = |l(e_k)| − γ − asin(…)`.
    Eq2Min,
    /// Eq. 3 (Lemma 2): `max |l(e'_k)| = |l(e_k)| + γ + asin(…)`.
    Eq3Max,
}

impl PrintedEquation {
    /// From the certificate's `printed.equation` number.
    pub(crate) fn from_number(n: u64) -> Option<Self> {
        match n {
            2 => Some(Self::Eq2Min),
            3 => Some(Self::Eq3Max),
            _ => None,
        }
    }

    /// The equation's number in the paper.
    pub(crate) fn number(self) -> u64 {
        match self {
            Self::Eq2Min => 2,
            Self::Eq3Max => 3,
        }
    }
}

/// A certified enclosure of the printed right-hand side at `θ₀`, with its
/// parts (for the report).
#[derive(Clone, Debug)]
pub(crate) struct PrintedSide {
    /// `|l(e_k)|`, the nominal left half-interval (Case 1).
    pub(crate) nominal: RInterval,
    /// `γ(θ₀)`.
    pub(crate) gamma: RInterval,
    /// `asin(ε(1 + sin θ₀)/L(θ₀))`, the printed `δ + λ`.
    pub(crate) delta_lambda: RInterval,
    /// The right-hand side `|l| ∓ (γ + asin(…))`.
    pub(crate) rhs: RInterval,
}

/// `atan(n / √(r))` for `n ≥ 0`, `r > 0`, rounded down (`up = false`) or up.
fn atan_over_sqrt(n: &Rational, r: &Rational, up: bool) -> Option<Rational> {
    if n.is_zero() {
        return Some(Rational::ZERO);
    }
    let root = sqrt(r, BITS)?;
    if root.lo.sign() != Sign::Positive {
        return None;
    }
    Some(if up {
        atan(&(n / &root.lo), BITS).hi
    } else {
        atan(&(n / &root.hi), BITS).lo
    })
}

/// The printed right-hand side of `equation` for Case-1 edge `k` of the
/// centred outline `w` (counter-clockwise, centre of mass at the origin),
/// rational `eps > 0` and `theta0`. `Err` names what could not be evaluated.
pub(crate) fn printed_rhs(
    w: &[QPoint],
    k: usize,
    eps: &Rational,
    theta0: &Rational,
    equation: PrintedEquation,
) -> Result<PrintedSide, String> {
    let n = w.len();
    if k >= n || n < 3 {
        return Err(format!("edge {k} does not exist"));
    }
    if eps.sign() != Sign::Positive {
        return Err("ε must be positive".into());
    }
    let (wk, wk1) = (&w[k], &w[(k + 1) % n]);
    let e = wk1 - wk;
    // Outward normal of a counter-clockwise edge: (e_y, −e_x).
    let (nx, ny) = (e.y.clone(), -&e.x);
    // D = n · conj(w_k): angle |l| from the ray c→v_k to n_k.
    let dx = &(&nx * &wk.x) + &(&ny * &wk.y);
    let dy = &(&ny * &wk.x) - &(&nx * &wk.y);
    let nominal = angle_of(&dx, &dy, BITS).ok_or("edge normal or vertex ray is zero")?;
    let e2 = e.norm2();
    let cv2 = wk.norm2();
    let e_len = sqrt(&e2, BITS).ok_or("|e_k| enclosure failed")?;
    let (s, c) = sin_cos(theta0, BITS);
    let ep = RInterval::point(eps.clone());
    let (dxi, dyi) = (RInterval::point(dx), RInterval::point(dy));
    // γ = atan(Y/X), Y/X = ε(D_x c − D_y s) / (|e||cv|² − ε(D_y c + D_x s)).
    let num = &ep * &(&(&dxi * &c) - &(&dyi * &s));
    let den = &e_len.scale(&cv2) - &(&ep * &(&(&dyi * &c) + &(&dxi * &s)));
    let q = num.div_positive(&den).ok_or_else(|| {
        "|cv_k| − ε cos(β − θ₀) is not certainly positive, so γ's asin is not atan(Y/X) (not handled)"
            .to_string()
    })?;
    let gamma =
        RInterval::new(atan(&q.lo, BITS).lo, atan(&q.hi, BITS).hi).ok_or("γ enclosure is empty")?;
    // asin(N/L), N = ε(1 + sin θ₀), L² = |e|² + ε² − 2ε|e| cos θ₀.
    let big_n = s.scale(eps).add_rational(eps);
    if big_n.lo.sign() == Sign::Negative {
        return Err("ε(1 + sin θ₀) enclosure is negative".into());
    }
    let minus_two_eps = -(eps * &Rational::from_int(2));
    let l2 = (&e_len * &c)
        .scale(&minus_two_eps)
        .add_rational(&(&e2 + &eps.square()));
    let r_lo = &l2.lo - &big_n.hi.square();
    let r_hi = &l2.hi - &big_n.lo.square();
    if r_lo.sign() != Sign::Positive {
        return Err("ε(1 + sin θ₀) ≥ L(θ₀) is possible: the printed asin is undefined".into());
    }
    let dl_lo = atan_over_sqrt(&big_n.lo, &r_hi, false).ok_or("asin(N/L) lower end failed")?;
    let dl_hi = atan_over_sqrt(&big_n.hi, &r_lo, true).ok_or("asin(N/L) upper end failed")?;
    let delta_lambda = RInterval::new(dl_lo, dl_hi).ok_or("asin(N/L) enclosure is empty")?;
    let dev = &gamma + &delta_lambda;
    let rhs = match equation {
        PrintedEquation::Eq2Min => &nominal - &dev,
        PrintedEquation::Eq3Max => &nominal + &dev,
    };
    Ok(PrintedSide {
        nominal,
        gamma,
        delta_lambda,
        rhs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The printed formula as printed (asin form, f64): an independent
    /// evaluation to compare the certified rewrite against.
    fn printed_f64(w: &[(f64, f64)], k: usize, eps: f64, th: f64, sign: f64) -> f64 {
        let n = w.len();
        let (a, b) = (w[k], w[(k + 1) % n]);
        let nk = (b.1 - a.1, -(b.0 - a.0));
        let l = (nk.1.atan2(nk.0) - a.1.atan2(a.0)).rem_euclid(std::f64::consts::TAU);
        let beta = std::f64::consts::FRAC_PI_2 - l;
        let cv = a.0.hypot(a.1);
        let e = (b.0 - a.0).hypot(b.1 - a.1);
        let t = beta - th;
        let g = (eps * t.sin() / ((cv - eps * t.cos()).powi(2) + (eps * t.sin()).powi(2)).sqrt())
            .asin();
        let big_l = ((e - eps * th.cos()).powi(2) + (eps * th.sin()).powi(2)).sqrt();
        l + sign * (g + (eps * (1.0 + th.sin()) / big_l).asin())
    }

    #[test]
    fn printed_eq23_enclosure_contains_the_asin_form_evaluated_directly() {
        // A centred convex pentagon (counter-clockwise), several θ₀ and ε.
        let pts = [(40i64, -10i64), (30, 35), (-20, 30), (-45, -5), (-5, -50)];
        let w: Vec<QPoint> = pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        let wf: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| (x as f64, y as f64)).collect();
        for k in 0..pts.len() {
            for (num, den) in [(1, 1), (3, 1), (1, 4)] {
                let eps = Rational::from_int(num) / Rational::from_int(den);
                for t in [0i64, 1, 2, 3, 4, 5, 6] {
                    let th = Rational::from_int(t) / Rational::from_int(1);
                    for (eq, sign) in [
                        (PrintedEquation::Eq2Min, -1.0),
                        (PrintedEquation::Eq3Max, 1.0),
                    ] {
                        let got = printed_rhs(&w, k, &eps, &th, eq).expect("evaluates");
                        let want = printed_f64(&wf, k, eps.to_f64(), t as f64, sign);
                        let (lo, hi) = got.rhs.to_f64_pair();
                        assert!(
                            lo - 1e-9 <= want && want <= hi + 1e-9 && hi - lo < 1e-12,
                            "k={k} ε={eps:?} θ={t} {eq:?}: [{lo}, {hi}] vs {want}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn printed_eq23_reports_an_undefined_asin_instead_of_guessing() {
        // ε larger than the edge: N = ε(1 + sin θ) ≥ L at θ = π/2-ish.
        let pts = [(10i64, 0i64), (0, 10), (-10, 0), (0, -10)];
        let w: Vec<QPoint> = pts.iter().map(|&(x, y)| QPoint::from_ints(x, y)).collect();
        let eps = Rational::from_int(100);
        let th = Rational::from_int(3) / Rational::from_int(2);
        let r = printed_rhs(&w, 0, &eps, &th, PrintedEquation::Eq3Max);
        assert!(r.is_err(), "{r:?}");
    }
}
