//! The clipped volume and first moment of [`super::mass3::clipped_volume_functional`]
//! on integer coordinates: `V(P ∩ {⟨u, p⟩ ≤ x})` and `∫ ⟨u, p⟩` over it (or
//! over `{⟨u, p⟩ ≥ x}`), exact, with almost no rational normalisation.
//!
//! The polytope is scaled once by the common denominator `D` of its
//! coordinates and `u` by the common denominator `L` of its components, so
//! vertices `P = D·p` and `U = L·u` are integer vectors and `T = ⟨U, P⟩ =
//! L·D·t` are integers. A split `x` becomes the level `s = L·D·x = X/Q`.
//! Every point is held homogeneously as `(N, w)` (the point `N/w`, `N`
//! integer): a vertex is `(P, 1)`; the crossing of edge `i → j` is
//! `(P_i·(T_j − T_i)·Q + (X − T_i·Q)·(P_j − P_i), Q·(T_j − T_i))`; the cone
//! apex on the plane is `o = (X·U, Q·|U|²)`. With `a − o = (N_a w_o − N_o
//! w_a)/(w_a w_o)` each cone determinant is an integer determinant over the
//! product of the weights, so a face that does not meet the plane adds
//! integers only, and a face crossing it (at most two new vertices, the face
//! being convex) adds one fraction. The signed-tetrahedra identities are
//! those of [`super::mass3`] (apex on the plane: the cap contributes
//! nothing); at the end `V = S/(6 w_o³ D³)` and `∫ t = M/(24 w_o³ Q·L·D⁴)`.

use dashu::base::Gcd;
use dashu::integer::{IBig, UBig};

use crate::exact::Rational;

use super::point3::QPoint3;

type V3 = [IBig; 3];

fn lcm_denoms<'a>(it: impl Iterator<Item = &'a Rational>) -> UBig {
    let mut l = UBig::ONE;
    for r in it {
        let d = r.denom();
        let g = (&l).gcd(d);
        l = &l / &g * d;
    }
    l
}

fn scaled(r: &Rational, d: &IBig) -> IBig {
    r.numer() * &(d / &IBig::from(r.denom().clone()))
}

fn det3(a: &V3, b: &V3, c: &V3) -> IBig {
    &a[0] * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
        + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0])
}

/// A convex polytope's faces on integer coordinates, for one direction.
#[derive(Clone, Debug)]
pub struct IntClipper {
    pts: Vec<V3>,
    t: Vec<IBig>,
    faces: Vec<Vec<usize>>,
    u: V3,
    uu: IBig,
    /// `D` (coordinates' common denominator).
    d: IBig,
    /// `L·D`: the factor from `t` to the integer level.
    ld: IBig,
}

impl IntClipper {
    /// From the face polygons (outward, as point lists) and a direction `u ≠ 0`.
    pub fn new(faces: &[Vec<QPoint3>], u: &QPoint3) -> IntClipper {
        let d = IBig::from(lcm_denoms(
            faces
                .iter()
                .flatten()
                .flat_map(|p| [&p.x, &p.y, &p.z].into_iter()),
        ));
        let l = IBig::from(lcm_denoms([&u.x, &u.y, &u.z].into_iter()));
        let uv = [scaled(&u.x, &l), scaled(&u.y, &l), scaled(&u.z, &l)];
        let uu = &uv[0] * &uv[0] + &uv[1] * &uv[1] + &uv[2] * &uv[2];
        let mut index: std::collections::HashMap<&QPoint3, usize> = Default::default();
        let mut pts: Vec<V3> = Vec::new();
        let mut fs = Vec::with_capacity(faces.len());
        for f in faces {
            let mut cyc = Vec::with_capacity(f.len());
            for p in f {
                let k = *index.entry(p).or_insert_with(|| {
                    pts.push([scaled(&p.x, &d), scaled(&p.y, &d), scaled(&p.z, &d)]);
                    pts.len() - 1
                });
                cyc.push(k);
            }
            fs.push(cyc);
        }
        let t = pts
            .iter()
            .map(|p| &uv[0] * &p[0] + &uv[1] * &p[1] + &uv[2] * &p[2])
            .collect();
        IntClipper {
            pts,
            t,
            faces: fs,
            u: uv,
            uu,
            ld: &l * &d,
            d,
        }
    }

    /// `(V, ∫ ⟨u, p⟩ dV)` of the part with `⟨u, p⟩ ≤ x` (`keep_below`) or
    /// `≥ x`, exact.
    pub fn clipped(&self, x: &Rational, keep_below: bool) -> (Rational, Rational) {
        let q = IBig::from(x.denom().clone());
        let xn = x.numer() * &self.ld;
        // side > 0: cut away.
        let side = |k: usize| {
            let c = (&self.t[k] * &q).cmp(&xn);
            let c = if keep_below { c } else { c.reverse() };
            c as i8
        };
        let sides: Vec<i8> = (0..self.pts.len()).map(side).collect();
        let wo = &q * &self.uu;
        let no: V3 = [&xn * &self.u[0], &xn * &self.u[1], &xn * &self.u[2]];
        let (mut s0, mut m0) = (IBig::ZERO, IBig::ZERO);
        let (mut s1, mut m1) = (Rational::ZERO, Rational::ZERO);
        // Points of a clipped face: (numerator of p − o, index of its weight
        // among the face's new vertices or usize::MAX), and t·Q beside.
        let mut poly: Vec<(V3, usize)> = Vec::with_capacity(8);
        let mut news: Vec<IBig> = Vec::with_capacity(2);
        let mut tq: Vec<IBig> = Vec::with_capacity(8);
        let one = IBig::ONE;
        for f in &self.faces {
            if f.iter().all(|&k| sides[k] > 0) {
                continue;
            }
            poly.clear();
            news.clear();
            tq.clear();
            let n = f.len();
            for e in 0..n {
                let (i, j) = (f[e], f[(e + 1) % n]);
                let (si, sj) = (sides[i], sides[j]);
                if si <= 0 {
                    let p = &self.pts[i];
                    poly.push((
                        [
                            &p[0] * &wo - &no[0],
                            &p[1] * &wo - &no[1],
                            &p[2] * &wo - &no[2],
                        ],
                        usize::MAX,
                    ));
                    tq.push(&self.t[i] * &q);
                }
                if si * sj < 0 {
                    let (pi, pj) = (&self.pts[i], &self.pts[j]);
                    let dt = &self.t[j] - &self.t[i];
                    let a = &dt * &q;
                    let b = &xn - &self.t[i] * &q;
                    let nn: V3 = [
                        &pi[0] * &a + &b * (&pj[0] - &pi[0]),
                        &pi[1] * &a + &b * (&pj[1] - &pi[1]),
                        &pi[2] * &a + &b * (&pj[2] - &pi[2]),
                    ];
                    poly.push((
                        [
                            &nn[0] * &wo - &no[0] * &a,
                            &nn[1] * &wo - &no[1] * &a,
                            &nn[2] * &wo - &no[2] * &a,
                        ],
                        news.len(),
                    ));
                    news.push(a);
                    tq.push(xn.clone());
                }
            }
            if poly.len() < 3 {
                continue;
            }
            let (mut sf, mut mf) = (IBig::ZERO, IBig::ZERO);
            for k in 1..poly.len() - 1 {
                let tri = [0, k, k + 1];
                let det = det3(&poly[0].0, &poly[k].0, &poly[k + 1].0);
                if det == IBig::ZERO {
                    continue;
                }
                // Multiply by the weights of the new vertices not in this
                // triangle (the face's common denominator is Π w_new).
                let mut factor = one.clone();
                for (m, w) in news.iter().enumerate() {
                    if !tri.iter().any(|&v| poly[v].1 == m) {
                        factor *= w;
                    }
                }
                let det = det * factor;
                let tsum = &xn + &tq[0] + &tq[k] + &tq[k + 1];
                mf += &det * &tsum;
                sf += det;
            }
            if news.is_empty() {
                s0 += sf;
                m0 += mf;
            } else {
                let mut den = one.clone();
                for w in &news {
                    den *= w;
                }
                if let (Some(a), Some(b)) = (
                    Rational::from_big(sf, den.clone()),
                    Rational::from_big(mf, den),
                ) {
                    s1 += &a;
                    m1 += &b;
                }
            }
        }
        let wo3 = &wo * &wo * &wo;
        let d3 = &self.d * &self.d * &self.d;
        let s = (Rational::from_ibig(s0) + s1) / Rational::from_ibig(&wo3 * &d3 * IBig::from(6));
        let m = (Rational::from_ibig(m0) + m1)
            / Rational::from_ibig(&wo3 * &q * &self.ld * &d3 * IBig::from(24));
        (s, m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom3::ConvexPolytope;
    use crate::geom3::mass3::clipped_volume_functional;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from_frac(n, d).unwrap()
    }

    #[test]
    fn integer_clipped_sums_equal_the_rational_ones() {
        let pts: Vec<QPoint3> = [
            [0, 0, 0],
            [7, 1, 0],
            [1, 5, 2],
            [2, 1, 6],
            [5, 4, 5],
            [-3, 2, 1],
            [3, -2, 4],
        ]
        .iter()
        .enumerate()
        .map(|(i, p)| QPoint3::new(q(p[0], 3 + i as i64), q(p[1], 2), q(p[2], 5)))
        .collect();
        let poly = ConvexPolytope::from_points(&pts, "test").unwrap();
        let faces = poly.face_polygons();
        for u in [
            QPoint3::from_ints(1, 0, 0),
            QPoint3::new(q(1, 3), q(-2, 7), q(5, 4)),
            QPoint3::from_ints(-1, 2, 2),
        ] {
            let ft: Vec<Vec<Rational>> = faces
                .iter()
                .map(|f| f.iter().map(|v| u.dot(v)).collect())
                .collect();
            let c = IntClipper::new(&faces, &u);
            let (lo, hi) = poly.support_range(&u);
            for k in -1..=9 {
                let x = &lo + &((&hi - &lo) * q(k, 8));
                for below in [true, false] {
                    assert_eq!(
                        c.clipped(&x, below),
                        clipped_volume_functional(&faces, &ft, &u, &x, below),
                        "u = {u:?}, x = {x}, below = {below}"
                    );
                }
            }
            // A vertex level exactly.
            let x = u.dot(&poly.vertices()[2]);
            assert_eq!(
                c.clipped(&x, true),
                clipped_volume_functional(&faces, &ft, &u, &x, true)
            );
        }
    }
}
