//! Tests of the certified enclosures against exact bounds and each other.

// The whole file is the `#[cfg(test)]` module of its parent; the marker
// below also tells `tests/architecture.rs` where test code starts.
#[cfg(test)]
use super::*;

fn q(s: &str) -> Rational {
    Rational::parse(s).unwrap()
}
fn r(x: f64) -> Rational {
    Rational::from_f64(x).unwrap()
}
fn meets(a: &RInterval, b: &RInterval) -> bool {
    a.intersect(b).is_some()
}
fn narrow(a: &RInterval, bits: i32) -> bool {
    a.width() <= Rational::pow2(-bits)
}

#[test]
fn square_roots() {
    assert_eq!(sqrt(&q("9/4"), 10), Some(RInterval::point(q("3/2"))));
    assert_eq!(sqrt(&q("0"), 10), Some(RInterval::point(q("0"))));
    assert_eq!(sqrt(&q("-1"), 10), None);
    assert_eq!(sqrt(&q("1e-30"), 10), Some(RInterval::point(q("1e-15"))));
    for (x, bits) in [
        ("2", 100),
        ("1e-31", 120),
        ("12345678901234567890.5", 64),
        ("2/3", 1),
    ] {
        let s = sqrt(&q(x), bits).unwrap();
        assert!(
            narrow(&s, bits as i32) && s.lo.square() < q(x) && q(x) < s.hi.square(),
            "{x}"
        );
    }
}

/// `div_positive` is the hull of the four end quotients, and refuses a
/// divisor that is not certainly positive.
#[test]
fn division_by_a_positive_interval_is_the_hull_of_end_quotients() {
    let vals = ["-7/2", "-1", "-1/3", "0", "1/5", "2", "9/4"];
    let divs = ["1/7", "1/2", "1", "3", "11/2"];
    for (i, a) in vals.iter().enumerate() {
        for b in &vals[i..] {
            let x = RInterval::new(q(a), q(b)).unwrap();
            for (j, c) in divs.iter().enumerate() {
                for d in &divs[j..] {
                    let y = RInterval::new(q(c), q(d)).unwrap();
                    let ends = [&x.lo / &y.lo, &x.lo / &y.hi, &x.hi / &y.lo, &x.hi / &y.hi];
                    let want_lo = ends.iter().min().unwrap().clone();
                    let want_hi = ends.iter().max().unwrap().clone();
                    let got = x.div_positive(&y).unwrap();
                    assert_eq!((got.lo, got.hi), (want_lo, want_hi), "{a}..{b} / {c}..{d}");
                }
            }
        }
    }
    let one = RInterval::point(Rational::ONE);
    for bad in [("0", "1"), ("-1", "2"), ("-3", "-1")] {
        let y = RInterval::new(q(bad.0), q(bad.1)).unwrap();
        assert!(one.div_positive(&y).is_none(), "{bad:?}");
    }
}

#[test]
fn pi_matches_known_digits_and_widths() {
    let p50 = q("3.14159265358979323846264338327950288419716939937510");
    let tol = q("1e-50");
    for bits in [1, 10, 53, 100, 160, 300] {
        let p = pi(bits);
        assert!(narrow(&p, bits as i32), "bits {bits}");
        // π ∈ [p50, p50 + 1e-50]
        assert!(p.lo <= &p50 + &tol && p50 <= p.hi, "bits {bits}: {p:?}");
    }
    let p = pi(200);
    assert!(p.lo > p50 && p.hi < &p50 + &tol);
    assert!(meets(&pi(30), &p));
}

#[test]
fn atan_identities() {
    let quarter = pi(120).scale(&Rational::pow2(-2));
    let a1 = atan(&Rational::ONE, 120);
    assert!(narrow(&a1, 120) && meets(&a1, &quarter));
    // atan(1/2) + atan(1/3) = π/4.
    assert!(meets(
        &(&atan(&q("1/2"), 120) + &atan(&q("1/3"), 120)),
        &quarter
    ));
    // atan(√3) = π/3 with √3 ∈ (1.7320508, 1.7320509).
    let third = pi(80).scale(&q("1/3"));
    assert!(atan(&q("1.7320508"), 80).hi < third.hi && third.lo < atan(&q("1.7320509"), 80).lo);
    assert_eq!(atan(&Rational::ZERO, 10), RInterval::point(Rational::ZERO));
    let n = atan(&q("-7/3"), 90);
    assert!(meets(&n, &-&atan(&q("7/3"), 90)) && n.strictly_negative() && narrow(&n, 90));
    // Monotone on a grid (enclosures strictly ordered).
    let xs = [
        "-1000", "-3", "-1", "-0.2", "1e-9", "0.124", "0.126", "0.99", "1.01", "5", "1e12",
    ];
    for w in xs.windows(2) {
        assert!(atan(&q(w[0]), 60).hi < atan(&q(w[1]), 60).lo, "{w:?}");
    }
    let tiny = atan(&q("1e-40"), 200);
    assert!(tiny.lo > Rational::ZERO && tiny.hi <= q("1e-40") && narrow(&tiny, 200));
    // atan(10⁴⁰) = π/2 − atan(10⁻⁴⁰) ≈ π/2 − 10⁻⁴⁰.
    let huge = atan(&q("1e40"), 250);
    assert!(narrow(&huge, 250));
    assert!(meets(
        &huge,
        &(&pi(300).scale(&half()) - &atan(&q("1e-40"), 300))
    ));
    assert!(!meets(&huge, &pi(300).scale(&half())));
}

#[test]
fn angles_agree_with_f64_atan2_in_every_quadrant() {
    let vals = [-7.5, -1.0, -0.3, 0.0, 1e-3, 0.5, 1.0, 2.0, 123.25];
    let tau = pi(80).scale(&Rational::from_int(2));
    for &x in &vals {
        for &y in &vals {
            let Some(a) = angle_of(&r(x), &r(y), 80) else {
                assert!(x == 0.0 && y == 0.0);
                continue;
            };
            assert!(narrow(&a, 80) && a.lo >= Rational::ZERO && a.hi < tau.hi);
            let mut f = y.atan2(x);
            if f < 0.0 {
                f += std::f64::consts::TAU;
            }
            let slack = r(4.0 * f64::EPSILON * f.max(1.0));
            assert!(
                a.widen(&slack).contains(&r(f)),
                "({x},{y}): {f} vs {:?}",
                a.to_f64_pair()
            );
            let fi = angle_interval(Interval::point(x), Interval::point(y)).unwrap();
            if y == 0.0 && x > 0.0 {
                assert_eq!(fi, Interval::point(0.0));
            }
            let (lo, hi) = a.to_f64_pair();
            assert!(
                fi.lo <= hi && lo <= fi.hi && fi.width() < 1e-12,
                "({x},{y}) {fi:?}"
            );
        }
    }
    assert_eq!(angle_of(&Rational::ZERO, &Rational::ZERO, 10), None);
    let d = Dir::from_ints(-1, -1).unwrap();
    assert!(meets(&angle_of_dir(&d, 60), &pi(60).scale(&q("5/4"))));
}

#[test]
fn fixed_point_reduction_matches_libm_in_every_quadrant() {
    let thetas = [
        1e-30,
        -1e-30,
        0.5,
        -0.5,
        0.785,
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        2.0,
        3.2,
        -3.3,
        4.712_388_980_384_69,
        std::f64::consts::TAU,
        -7.0,
        100.25,
        12345.678,
        -98765.4321,
        999_999.5,
    ];
    for &t in &thetas {
        let theta = r(t);
        for w in [64u32, 200] {
            let (s, c) = sin_cos_raw_fixed(&theta, w).expect("in range");
            assert!(narrow(&s, w as i32) && narrow(&c, w as i32), "θ={t} w={w}");
            let (fs, fc) = (t.sin(), t.cos());
            // libm is accurate to an ulp or so; 1e-12 catches any wrong quadrant or sign.
            let near = |v: &RInterval, x: f64| {
                let x = r(x);
                let tol = q("1/1000000000000");
                v.lo <= &x + &tol && &v.hi + &tol >= x
            };
            assert!(near(&s, fs) && near(&c, fc), "θ={t} w={w}");
            // And the pair is consistent with sin² + cos² = 1.
            let one = &s.square() + &c.square();
            assert!(one.contains(&Rational::ONE), "θ={t}");
        }
    }
    assert!(sin_cos_raw_fixed(&r(2e9), 64).is_none());
}

#[test]
fn fixed_point_series_agrees_with_the_rational_series() {
    // Dyadic points in [-1, 1] (the fixed-point path) and a non-dyadic
    // one (rational path); both enclosures must meet and be narrow.
    for m in [
        "0",
        "1",
        "-1",
        "1/2",
        "-3/8",
        "0.75",
        "12345/65536",
        "-65535/65536",
    ] {
        let m = q(m);
        for w in [40u32, 64, 130] {
            let (fs, fc) = sin_cos_series_fixed(&m, w).expect("dyadic in [-1, 1]");
            // The rational series, run directly.
            let mut t = RInterval::point(Rational::ONE);
            let (mut s, mut c) = (
                RInterval::point(Rational::ZERO),
                RInterval::point(Rational::ZERO),
            );
            for n in 0..(2 * w as u64) {
                match n % 4 {
                    0 => c = &c + &t,
                    1 => s = &s + &t,
                    2 => c = &c - &t,
                    _ => s = &s - &t,
                }
                t = t.scale(&(&m * &inv(n + 1)));
            }
            assert!(meets(&fs, &s) && meets(&fc, &c), "m={m} w={w}");
            assert!(
                narrow(&fs, w as i32) && narrow(&fc, w as i32),
                "m={m} w={w}"
            );
        }
    }
    assert!(sin_cos_series_fixed(&q("1/3"), 64).is_none());
    assert!(sin_cos_series_fixed(&q("5/4"), 64).is_none());
}

#[test]
fn sin_cos_identities_and_fast_path() {
    let one = RInterval::point(Rational::ONE);
    let cases = [
        "0",
        "1",
        "-1",
        "0.5",
        "3",
        "-3.2",
        "1.5707963",
        "100",
        "-12345.678",
        "1e20",
        "1/7",
    ];
    for s in cases {
        let t = q(s);
        let (sn, cs) = sin_cos(&t, 100);
        assert!(narrow(&sn, 100) && narrow(&cs, 100), "{s}");
        assert!(meets(&(&sn.square() + &cs.square()), &one), "{s}");
        if t.abs() < q("1e6") {
            let tf = t.to_f64();
            let e = r(1e-9);
            assert!(
                sn.widen(&e).contains(&r(tf.sin())) && cs.widen(&e).contains(&r(tf.cos())),
                "{s}"
            );
            let (fs, fc) = sin_cos_interval(tf).unwrap();
            let ((a, b), (c, d)) = (sn.to_f64_pair(), cs.to_f64_pair());
            // The f64 argument differs from t by its rounding: allow that.
            let slack = 1e-15 * tf.abs().max(1.0) + 1e-15;
            assert!(fs.lo <= b + slack && a - slack <= fs.hi, "{s} {fs:?}");
            assert!(fc.lo <= d + slack && c - slack <= fc.hi, "{s} {fc:?}");
            assert!(fs.width() < 1e-9 && fc.width() < 1e-9);
        }
    }
    let (s6, _) = sin_cos(&q("0.5235987755982988"), 60); // ≈ π/6
    assert!((&s6.mid() - &q("0.5")).abs() < q("1e-15"));
    assert!(sin_cos(&q("-0.001"), 40).0.strictly_negative());
    assert!(sin_cos(&q("3.1415"), 40).1.strictly_negative());
    assert!(
        sin_cos(&q("-1.6"), 40).1.strictly_negative()
            && sin_cos(&q("-1.5"), 40).1.strictly_positive()
    );
    assert!(sin_cos_interval(f64::NAN).is_none() && sin_cos_interval(2e6).is_none());
    // On an exact f64 argument the fast path contains the tight enclosure.
    let (fs, fc) = sin_cos_interval(1e5).unwrap();
    let (sn, cs) = sin_cos(&r(1e5), 80);
    assert!(ri(r(fs.lo), r(fs.hi)).contains_interval(&sn));
    assert!(ri(r(fc.lo), r(fc.hi)).contains_interval(&cs));
}

#[test]
fn dir_enclosure_brackets_strictly() {
    let tau = pi(200).scale(&Rational::from_int(2));
    let cases = [
        "0",
        "1",
        "-1",
        "0.001",
        "1.5707963267948966",
        "3.14159",
        "-2.5",
        "4",
        "6.283",
        "1e3",
        "-1e9",
    ];
    for s in cases {
        let (t, bits) = (q(s), 40);
        let (lo, hi) = dir_enclosure(&t, bits);
        assert!(lo.cross_sign(&hi) == Sign::Positive, "{s}");
        // θ reduced to [0, 2π) with a tight π; compare on the circle.
        let k = (&t / &tau.mid()).floor();
        let red = &RInterval::point(t.clone()) - &tau.scale(&from_ibig(k));
        let norm = |d: RInterval| {
            if d.hi < Rational::ZERO {
                &d + &tau
            } else if d.lo > Rational::from_int(3) {
                &d - &tau
            } else {
                d
            }
        };
        let dl = norm(&red - &angle_of_dir(&lo, 120));
        let dh = norm(&angle_of_dir(&hi, 120) - &red);
        let eps = Rational::pow2(-(bits as i32));
        assert!(dl.strictly_positive() && dl.hi < eps, "{s}: {dl:?}");
        assert!(dh.strictly_positive() && dh.hi < eps, "{s}: {dh:?}");
    }
}

#[test]
fn angle_interval_boxes_and_rinterval_helpers() {
    let iv = |a: f64, b: f64| Interval::new(a, b).unwrap();
    assert!(angle_interval(iv(-1.0, 1.0), iv(-1.0, 1.0)).is_none());
    assert!(angle_interval(iv(1.0, 2.0), iv(-0.1, 0.1)).is_none());
    assert!(angle_interval(Interval::ENTIRE, iv(1.0, 2.0)).is_none());
    let a = angle_interval(iv(-2.0, -1.0), iv(-0.1, 0.1)).unwrap();
    assert!(a.lo < std::f64::consts::PI && a.hi > std::f64::consts::PI);
    let b = angle_interval(iv(1.0, 2.0), iv(0.0, 0.1)).unwrap();
    assert!(b.lo <= 0.0 && b.hi >= 0.1f64.atan());
    let a = RInterval::new(q("-1"), q("2")).unwrap();
    assert_eq!(a.square(), RInterval::new(q("0"), q("4")).unwrap());
    assert_eq!(&a * &a, RInterval::new(q("-2"), q("4")).unwrap());
    assert_eq!(a.scale(&q("-2")), RInterval::new(q("-4"), q("2")).unwrap());
    assert!(RInterval::new(q("1"), q("0")).is_none() && a.sign().is_none());
    let t = RInterval::point(q("1/3"));
    assert!(t.round_out(10).contains(&q("1/3")) && t.round_out(10).width() == Rational::pow2(-10));
    let (lo, hi) = t.to_f64_pair();
    assert!(r(lo) < q("1/3") && q("1/3") < r(hi));
}

/// The fixed-point `dir_enclosure` is the rational path, bit for bit.
fn fixed_matches_rational(theta: &Rational, bits: u32) -> bool {
    let same = |a: &Dir, b: &Dir| a.x() == b.x() && a.y() == b.y();
    let bits = bits.min(MAX_BITS);
    match dir_fixed::dir_enclosure_fixed(theta, bits) {
        Some((lo, hi)) => {
            let (rlo, rhi) = dir_enclosure_rational(theta, bits);
            same(&lo, &rlo) && same(&hi, &rhi)
        }
        None => true,
    }
}

#[test]
fn fixed_dir_enclosure_is_the_rational_one_at_ties_and_breakpoints() {
    let mut taken = 0;
    let mut thetas: Vec<Rational> = Vec::new();
    // Near multiples of π/2 (tiny reduced argument), exact π/2 f64, axes.
    for k in -9i64..=9 {
        let x = k as f64 * std::f64::consts::FRAC_PI_2;
        for d in [-2i64, -1, 0, 1, 2] {
            thetas.push(r(x) + Rational::from_dyadic(d, -60));
        }
        thetas.push(r(x));
    }
    for s in [
        "1",
        "-1",
        "1e-300",
        "-1e-30",
        "3/7",
        "-22/7",
        "355/113",
        "0.5",
        "999999999",
        "-999999999.5",
        "1e9",
        "123456789.25",
        "2",
    ] {
        thetas.push(q(s));
    }
    for t in &thetas {
        for bits in [1u32, 2, 10, 40, 64, 128, 256, 512, 1024] {
            assert!(fixed_matches_rational(t, bits), "θ = {t}, bits = {bits}");
            if !t.is_zero() && dir_fixed::dir_enclosure_fixed(t, bits).is_some() {
                taken += 1;
            }
        }
    }
    assert!(taken > thetas.len() * 7, "fixed path taken {taken} times");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    #[test]
    fn fixed_dir_enclosure_is_the_rational_one(
        a in -40.0f64..40.0, b in -40.0f64..40.0, num in -1_000_000i64..1_000_000, den in 1i64..100_000,
        pick in 0u8..3, bits in proptest::sample::select(vec![1u32, 7, 33, 64, 65, 128, 200, 256, 512]),
    ) {
        let theta = match pick {
            0 => r(a) - r(b),
            1 => Rational::from_frac(num, den).unwrap(),
            _ => r(a * 1e7),
        };
        proptest::prop_assert!(fixed_matches_rational(&theta, bits), "θ = {theta}, bits = {bits}");
    }
}

#[test]
fn limb_sums_are_the_big_integer_sums_at_the_edges() {
    for w in [1u32, 2, 63, 64, 65, 127, 128, 147, 200, 575, 700] {
        let one = IBig::ONE << w as usize;
        for r in [
            IBig::ZERO,
            IBig::ONE,
            -IBig::ONE,
            one.clone(),
            -one.clone(),
            &one - IBig::ONE,
            &one >> 1usize,
            -(&one / IBig::from(3)),
            &one * IBig::from(7) / IBig::from(10),
        ] {
            if let Some(v) = fixed_sums::sin_cos_fixed_sums_limbs(&r, w) {
                assert_eq!(v, sin_cos_fixed_sums_big(&r, w), "r = {r}, W = {w}");
            } else {
                assert!(w >= 700, "limbs refused W = {w}");
            }
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    #[test]
    fn limb_sums_are_the_big_integer_sums(
        hi in proptest::prelude::any::<u64>(), lo in proptest::prelude::any::<u64>(),
        w in 1u32..400, neg in proptest::prelude::any::<bool>(),
    ) {
        // |R| ≤ 2^W: the generated 128 bits, shifted into range.
        let raw = (IBig::from(hi) << 64usize) + IBig::from(lo);
        let r = if w >= 128 { raw << (w as usize - 128) } else { raw >> (128 - w as usize) };
        let r = if neg { -r } else { r };
        let v = fixed_sums::sin_cos_fixed_sums_limbs(&r, w);
        proptest::prop_assert!(v.is_some());
        proptest::prop_assert_eq!(v.unwrap(), sin_cos_fixed_sums_big(&r, w));
    }
}
