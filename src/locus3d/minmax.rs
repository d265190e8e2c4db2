//! The 3D minmax objects `P*[x] = P_I⁻[x] ∪ P_E⁺[x]` (paper §2) for a
//! rational direction `u`, with the functional `t = ⟨u, p⟩` (not normalized),
//! their volume `V(x)` and first moment `M(x) = ∫_{P*[x]} t` evaluated
//! exactly at any rational `x` (two clipped-volume sums, `O(n)`, on integer
//! coordinates: [`crate::geom3::clipped_sums_int`]), and as
//! exact polynomials on every piece between consecutive vertex projections.
//!
//! **Degree bound (why 5 samples determine a piece).** On an open slab
//! `lo < t < hi` containing no vertex projection of a convex polytope `P`,
//! the section `P ∩ {t = x}` is a convex polygon whose vertices are the
//! intersections of the plane with a fixed set of edges of `P`, each moving
//! affinely in `x`; its area is a sum of cross products of affine functions,
//! a polynomial `a(x)` of degree ≤ 2. The volume element is
//! `dV = a(t) dt/|u|`, so `V(P⁻[x]) = ∫_lo^x a/|u|` is a cubic and
//! `∫_{P⁻[x]} t = ∫ t·a(t)/|u| dt` a quartic (rational coefficients, since
//! both take rational values at rational `x`). Hence on every piece `V` has
//! degree ≤ 3 and `M` degree ≤ 4 (continuous up to the ends), and the
//! Lagrange interpolants through 5 exact samples are the polynomials
//! themselves. Each piece is also re-checked at a sixth point and `V`'s
//! quartic coefficient checked to vanish; a mismatch is a typed
//! [`Locus3dError::Internal`].

use crate::exact::{Poly, Rational};
use crate::geom3::QPoint3;
use crate::geom3::clipped_sums_int::IntClipper;
use crate::geom3::mass3::clipped_volume_moment;

use super::error::Locus3dError;
use super::pair::TolerancePair3;

/// `V`, `M` and `F = M − x·V` on one piece `[lo, hi]`.
#[derive(Clone, Debug, PartialEq)]
pub struct MinmaxPiece3 {
    /// Piece index `j` (`[b_j, b_{j+1}]`).
    pub index: usize,
    /// Lower end.
    pub lo: Rational,
    /// Upper end.
    pub hi: Rational,
    /// `V(P*[x])`, degree ≤ 3.
    pub volume: Poly,
    /// `∫_{P*[x]} ⟨u, p⟩`, degree ≤ 4.
    pub moment: Poly,
    /// `F(x) = M(x) − x·V(x) = V(x)·(X_c(P*[x]) − x)`.
    pub f: Poly,
}

/// Direct exact evaluation of the minmax quantities for one direction.
#[derive(Clone, Debug)]
pub struct MinmaxEval3 {
    u: QPoint3,
    inner_faces: Vec<Vec<QPoint3>>,
    outer_faces: Vec<Vec<QPoint3>>,
    inner_clip: IntClipper,
    outer_clip: IntClipper,
    breakpoints: Vec<Rational>,
    inner_volume: Rational,
    inner_moment: Rational,
    outer_volume: Rational,
    outer_moment: Rational,
    inner_centroid: QPoint3,
}

/// Lagrange interpolation through `(x_i, y_i)` (distinct `x_i`).
pub(crate) fn interpolate(xs: &[Rational], ys: &[Rational]) -> Poly {
    let mut p = Poly::zero();
    for (i, (xi, yi)) in xs.iter().zip(ys).enumerate() {
        let others: Vec<Rational> = xs
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, x)| x.clone())
            .collect();
        let mut denom = Rational::ONE;
        for x in &others {
            denom = denom * (xi - x);
        }
        let Some(r) = denom.recip() else { continue };
        p = &p + &Poly::from_roots(&others).scale(&(yi * &r));
    }
    p
}

impl MinmaxEval3 {
    /// The evaluator for direction `u ≠ 0`.
    pub fn new(pair: &TolerancePair3, u: &QPoint3) -> Result<MinmaxEval3, Locus3dError> {
        if u.is_zero() {
            return Err(Locus3dError::NotPositivelySpanning {
                reason: "a direction is the zero vector".into(),
            });
        }
        let (pi, pe) = (pair.inner(), pair.outer());
        let mut breakpoints: Vec<Rational> = pi
            .vertices()
            .iter()
            .chain(pe.vertices())
            .map(|v| u.dot(v))
            .collect();
        breakpoints.sort_unstable();
        breakpoints.dedup();
        let (inner_faces, outer_faces) = (pi.face_polygons(), pe.face_polygons());
        Ok(MinmaxEval3 {
            u: u.clone(),
            inner_clip: IntClipper::new(&inner_faces, u),
            outer_clip: IntClipper::new(&outer_faces, u),
            inner_faces,
            outer_faces,
            breakpoints,
            inner_volume: pi.volume().clone(),
            inner_moment: u.dot(pi.centroid()) * pi.volume(),
            outer_volume: pe.volume().clone(),
            outer_moment: u.dot(pe.centroid()) * pe.volume(),
            inner_centroid: pi.centroid().clone(),
        })
    }

    /// The direction.
    pub fn dir(&self) -> &QPoint3 {
        &self.u
    }

    /// Sorted distinct vertex projections `b_0 < … < b_N` (`b_0 = min_{P_E}
    /// t`, `b_N = X_r = max_{P_E} t`).
    pub fn breakpoints(&self) -> &[Rational] {
        &self.breakpoints
    }

    /// `X_r = max_{P_E} ⟨u, p⟩`.
    pub fn x_r(&self) -> &Rational {
        static ZERO: Rational = Rational::ZERO;
        self.breakpoints.last().unwrap_or(&ZERO)
    }

    /// `⟨u, c(P_I)⟩`.
    pub fn inner_centroid_projection(&self) -> Rational {
        self.u.dot(&self.inner_centroid)
    }

    /// `V(P_I)`.
    pub fn inner_volume(&self) -> &Rational {
        &self.inner_volume
    }

    /// `(V, ∫ p)` of `P*[x]` as a full moment vector (for centroids).
    pub fn volume_moment_vector(&self, x: &Rational) -> (Rational, QPoint3) {
        let (vi, mi) = clipped_volume_moment(&self.inner_faces, &self.u, x, true);
        let (ve, me) = clipped_volume_moment(&self.outer_faces, &self.u, x, false);
        (vi + ve, mi.add(&me))
    }

    /// `(V(x), M(x))`, exact.
    pub fn volume_moment(&self, x: &Rational) -> (Rational, Rational) {
        let first = self.breakpoints.first().cloned().unwrap_or(Rational::ZERO);
        if x <= &first {
            return (self.outer_volume.clone(), self.outer_moment.clone());
        }
        if x >= self.x_r() {
            return (self.inner_volume.clone(), self.inner_moment.clone());
        }
        let (vi, mi) = self.inner_clip.clipped(x, true);
        let (ve, me) = self.outer_clip.clipped(x, false);
        (vi + ve, mi + me)
    }

    /// `F(x) = M(x) − x·V(x)`.
    pub fn f_at(&self, x: &Rational) -> Rational {
        let (v, m) = self.volume_moment(x);
        m - x * &v
    }

    /// The exact centroid of `P*[x]`.
    pub fn centroid_at(&self, x: &Rational) -> Option<QPoint3> {
        let (v, m) = self.volume_moment_vector(x);
        Some(m.scale(&v.recip()?))
    }

    /// Number of pieces `N` (`[b_j, b_{j+1}]`, `j < N`).
    pub fn piece_count(&self) -> usize {
        self.breakpoints.len().saturating_sub(1)
    }

    /// The polynomials on piece `j` (5 exact samples, re-checked at a sixth;
    /// see the module docs).
    pub fn piece(&self, j: usize) -> Result<MinmaxPiece3, Locus3dError> {
        let (lo, hi) = match (self.breakpoints.get(j), self.breakpoints.get(j + 1)) {
            (Some(a), Some(b)) => (a.clone(), b.clone()),
            _ => {
                return Err(Locus3dError::Internal {
                    what: format!("piece {j} does not exist"),
                });
            }
        };
        let w = &hi - &lo;
        let xs: Vec<Rational> = (0..5)
            .map(|i| &lo + &(&w * &Rational::from_frac(i, 4).unwrap_or(Rational::ZERO)))
            .collect();
        let vals: Vec<(Rational, Rational)> = xs.iter().map(|x| self.volume_moment(x)).collect();
        let vs: Vec<Rational> = vals.iter().map(|p| p.0.clone()).collect();
        let ms: Vec<Rational> = vals.iter().map(|p| p.1.clone()).collect();
        let volume = interpolate(&xs, &vs);
        let moment = interpolate(&xs, &ms);
        if volume.degree().unwrap_or(0) > 3 || moment.degree().unwrap_or(0) > 4 {
            return Err(Locus3dError::Internal {
                what: format!("piece {j}: V or M exceeds its degree bound"),
            });
        }
        let x7 = &lo + &(&w * &Rational::from_frac(3, 7).unwrap_or(Rational::ZERO));
        let (v7, m7) = self.volume_moment(&x7);
        if volume.eval(&x7) != v7 || moment.eval(&x7) != m7 {
            return Err(Locus3dError::Internal {
                what: format!("piece {j}: the interpolants disagree with a direct evaluation"),
            });
        }
        let f = &moment - &(&Poly::x() * &volume);
        Ok(MinmaxPiece3 {
            index: j,
            lo,
            hi,
            volume,
            moment,
            f,
        })
    }

    /// Every piece (`O(N·n)`; for small inputs, the claims and the tests).
    pub fn pieces(&self) -> Result<Vec<MinmaxPiece3>, Locus3dError> {
        (0..self.piece_count()).map(|j| self.piece(j)).collect()
    }
}
