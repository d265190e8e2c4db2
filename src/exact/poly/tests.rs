//! Tests of polynomials, root isolation and algebraic numbers.

// Only compiled under `cfg(test)`; the attribute also marks the rest of the
// file as test code for `tests/architecture.rs`.
#[cfg(test)]
use std::cmp::Ordering;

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
            let mut want: Vec<&Rational> = roots.iter().filter(|r| &a < *r && *r <= &b).collect();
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
