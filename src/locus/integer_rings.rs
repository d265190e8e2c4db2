//! The vertices of a tolerance pair on one common denominator, as exact
//! integers: the exact path's per-direction sums run on integers (no `gcd`
//! per operation), and only the few terms of edges cut by a level line are
//! rational.
//!
//! With `D` the least common multiple of the denominators of every vertex
//! coordinate of `P_I` and `P_E`, the scaled vertex `D·p` is an integer
//! point. For a direction `u = (a, b)` with rational components, `E` the
//! least common multiple of the denominators of `a` and `b` makes
//! `(E·a, E·b)` integer, so the scaled projections
//! `T = ⟨E·u, D·p⟩ = K·t` and `S = ⟨(E·u)⊥, D·p⟩ = K·s`, `K = D·E`, are
//! integers for every vertex ([`IntegerRings::project`]). Everything stays
//! exact: a value in the units of `t` is the scaled value divided by the
//! matching power of `K`.

use dashu::base::Gcd;
use dashu::integer::{IBig, UBig};

use crate::exact::{Dir, Rational};
use crate::geom::{QPoint, QRegion};

/// `lcm(a, b)` of positive integers.
fn lcm(a: &UBig, b: &UBig) -> UBig {
    if a == b || b == &UBig::ONE {
        return a.clone();
    }
    let g = a.gcd(b);
    a / &g * b
}

/// The rings of a pair on the common denominator `D` (see the [module
/// docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct IntegerRings {
    /// `D ≥ 1`: `D·p` is an integer point for every vertex `p`.
    denom: UBig,
    /// Per ring: the scaled vertices `D·p`, and `true` for a ring of `P_E`
    /// (outline and holes of `P_E`, then those of `P_I`).
    rings: Vec<(Vec<(IBig, IBig)>, bool)>,
}

/// One projected ring: per vertex `(T, S)`, and `true` for a ring of `P_E`.
pub(crate) type ProjectedRing = (Vec<(IBig, IBig)>, bool);

impl IntegerRings {
    /// Scale the rings of `outer` (weight `true`) and `inner` (`false`).
    pub(crate) fn new(inner: &QRegion, outer: &QRegion) -> IntegerRings {
        let mut all: Vec<(&Vec<QPoint>, bool)> = Vec::new();
        all.push((&outer.outline, true));
        all.extend(outer.holes.iter().map(|h| (h, true)));
        all.push((&inner.outline, false));
        all.extend(inner.holes.iter().map(|h| (h, false)));
        let mut denom = UBig::ONE;
        for (ring, _) in &all {
            for p in ring.iter() {
                denom = lcm(&denom, p.x.denom());
                denom = lcm(&denom, p.y.denom());
            }
        }
        let d = IBig::from(denom.clone());
        let scale = |r: &Rational| -> IBig { r.numer() * &(&d / &IBig::from(r.denom().clone())) };
        let rings = all
            .into_iter()
            .map(|(ring, w)| (ring.iter().map(|p| (scale(&p.x), scale(&p.y))).collect(), w))
            .collect();
        IntegerRings { denom, rings }
    }

    /// The common denominator `D`.
    #[cfg(test)]
    pub(crate) fn denom(&self) -> &UBig {
        &self.denom
    }

    /// For direction `u`: the integer direction `(E·a, E·b)`, the scale
    /// `K = D·E`, and every ring projected to `(T, S) = K·(t, s)`.
    pub(crate) fn project(&self, u: &Dir) -> ((IBig, IBig), UBig, Vec<ProjectedRing>) {
        let e = lcm(u.x().denom(), u.y().denom());
        let ei = IBig::from(e.clone());
        let int = |r: &Rational| -> IBig { r.numer() * &(&ei / &IBig::from(r.denom().clone())) };
        let (a, b) = (int(u.x()), int(u.y()));
        let rings = self
            .rings
            .iter()
            .map(|(ring, w)| {
                let pts = ring
                    .iter()
                    .map(|(x, y)| (&a * x + &b * y, &a * y - &b * x))
                    .collect();
                (pts, *w)
            })
            .collect();
        let k = &self.denom * &e;
        ((a, b), k, rings)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_projections_are_k_times_the_exact_ones() {
        let q = |n: i64, d: i64| Rational::from_frac(n, d).unwrap();
        let outer = QRegion::simple(vec![
            QPoint::new(q(0, 1), q(0, 1)),
            QPoint::new(q(7, 3), q(1, 2)),
            QPoint::new(q(1, 1), q(5, 4)),
        ]);
        let inner = QRegion::simple(vec![
            QPoint::new(q(1, 2), q(1, 3)),
            QPoint::new(q(6, 5), q(1, 2)),
            QPoint::new(q(1, 1), q(3, 4)),
        ]);
        let ir = IntegerRings::new(&inner, &outer);
        assert_eq!(ir.denom(), &UBig::from(60u8));
        let u = Dir::new(q(3, 2), q(-2, 7)).unwrap();
        let (_, k, rings) = ir.project(&u);
        let kq = Rational::from_ubig(k);
        let all: Vec<&QPoint> = outer.outline.iter().chain(&inner.outline).collect();
        let flat: Vec<&(IBig, IBig)> = rings.iter().flat_map(|(r, _)| r.iter()).collect();
        for (p, (t, s)) in all.iter().zip(flat) {
            let tt = u.x() * &p.x + u.y() * &p.y;
            let ss = u.x() * &p.y - u.y() * &p.x;
            assert_eq!(Rational::from_ibig(t.clone()), &tt * &kq);
            assert_eq!(Rational::from_ibig(s.clone()), &ss * &kq);
        }
    }
}
