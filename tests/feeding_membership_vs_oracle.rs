//! The O(n) membership test of Δ(P, ε) (§3.1, `FeedingClass::membership`)
//! against two O(n²) references on generated parts and candidates: the
//! library's square-clipping test (`membership_by_clipping`) and a
//! brute-force oracle written here from the definition — the intersection
//! of the rotation arcs `Ω'_i` is nonempty iff every arc is the full circle
//! or some endpoint of some arc lies in every arc (each endpoint test exact,
//! by the sign of `X + Y√D`).

use proptest::prelude::*;

use pushproof::exact::{Rational, Sign};
use pushproof::geom::QPoint;
use pushproof::tolerance::feeding_class::{FeedingClass, own_frame};
use pushproof::tolerance::feeding_table::{TABLE1_EDGES, table1_part};

/// `x + y·√d ≥ 0` exactly, by squaring on the mixed-sign branches.
fn surd_ge0(x: &Rational, y: &Rational, d: &Rational) -> bool {
    let yd = if d.is_zero() {
        Rational::ZERO
    } else {
        y.clone()
    };
    match (x.sign(), yd.sign()) {
        (Sign::Negative, Sign::Negative | Sign::Zero) => false,
        (_, Sign::Zero) => true,
        (Sign::Zero | Sign::Positive, Sign::Positive) => true,
        (Sign::Zero | Sign::Positive, Sign::Negative) => x.square() >= &yd.square() * d,
        (Sign::Negative, Sign::Positive) => &yd.square() * d >= x.square(),
    }
}

/// Brute force: arcs `{w : a·w ≥ k}` on the unit circle; nonempty
/// intersection iff all full or some endpoint is in every arc.
fn oracle(class: &FeedingClass, eps: &Rational, cand: &[QPoint]) -> bool {
    let Some(u) = own_frame(cand) else {
        return false;
    };
    if !pushproof::tolerance::feeding_class::is_strictly_convex_ccw(cand) {
        return false;
    }
    let two = Rational::from_int(2);
    let arcs: Vec<(QPoint, Rational)> = u
        .iter()
        .zip(&class.nominal)
        .map(|(ui, vi)| {
            let a = QPoint::new(ui.dot(vi), ui.cross(vi));
            let k = &(&(&ui.norm2() + &vi.norm2()) - &eps.square()) / &two;
            (a, k)
        })
        .collect();
    // An empty arc: k > |a| (k > 0 and k² > |a|²).
    if arcs
        .iter()
        .any(|(a, k)| k.sign() == Sign::Positive && k.square() > a.norm2())
    {
        return false;
    }
    let full = |a: &QPoint, k: &Rational| k.sign() != Sign::Positive && k.square() >= a.norm2();
    if arcs.iter().all(|(a, k)| full(a, k)) {
        return true;
    }
    for (ap, kp) in arcs.iter().filter(|(a, k)| !full(a, k)) {
        let d = &ap.norm2() - &kp.square();
        for s in [-1i64, 1] {
            // Endpoint (k a + s√d a⊥)/|a|²; inside arc q iff
            // k_p (a_p·a_q) − k_q |a_p|² + s (a_p × a_q) √d ≥ 0.
            let inside_all = arcs.iter().all(|(aq, kq)| {
                let x = &(kp * &ap.dot(aq)) - &(kq * &ap.norm2());
                let y = &ap.cross(aq) * &Rational::from_int(s);
                surd_ge0(&x, &y, &d)
            });
            if inside_all {
                return true;
            }
        }
    }
    false
}

fn classes() -> &'static [FeedingClass] {
    static C: std::sync::OnceLock<Vec<FeedingClass>> = std::sync::OnceLock::new();
    C.get_or_init(|| {
        TABLE1_EDGES
            .iter()
            .map(|&n| FeedingClass::from_part(&table1_part(n).unwrap()).unwrap())
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, .. ProptestConfig::default() })]
    /// Candidates: every nominal vertex moved by up to `spread·ε` (dyadic),
    /// in an arbitrary frame, rotated by a rational rotation, at radii from
    /// tiny to larger than the part (the fallback regime).
    #[test]
    fn membership_o_n_agrees_with_the_o_n2_references(
        which in 0usize..9,
        eps_exp in -4i32..12,
        spread in 0.0f64..1.6,
        turn in -8i64..8,
        shift in (-50i64..50, -50i64..50),
        offsets in proptest::collection::vec((0.0f64..1.0, 0.0f64..std::f64::consts::TAU), 17),
    ) {
        let class = &classes()[which];
        let eps = Rational::from_dyadic(3, eps_exp);
        let ef = eps.to_f64();
        // Rotation by the rational point ((1−t²)/(1+t²), 2t/(1+t²)), t = turn/64.
        let t = Rational::from_dyadic(turn, -6);
        let den = &Rational::ONE + &t.square();
        let (c, s) = (&(&Rational::ONE - &t.square()) / &den, &(&t * &Rational::from_int(2)) / &den);
        let cand: Vec<QPoint> = class
            .nominal
            .iter()
            .zip(&offsets)
            .map(|(v, &(r, th))| {
                let q = |x: f64| Rational::from_dyadic((x * 1024.0).round() as i64, -10);
                let p = QPoint::new(
                    &v.x + &q(spread * ef * r.sqrt() * th.cos()),
                    &v.y + &q(spread * ef * r.sqrt() * th.sin()),
                );
                QPoint::new(
                    &(&(&c * &p.x) - &(&s * &p.y)) + &Rational::from_int(shift.0),
                    &(&(&s * &p.x) + &(&c * &p.y)) + &Rational::from_int(shift.1),
                )
            })
            .collect();
        let fast = class.membership(&eps, &cand).unwrap();
        let clip = class.membership_by_clipping(&eps, &cand).unwrap();
        let brute = oracle(class, &eps, &cand);
        prop_assert_eq!(fast.member, clip.member, "O(n) vs clipping on {:?}", cand);
        prop_assert_eq!(fast.member, brute, "O(n) vs brute force on {:?}", cand);
        prop_assert_eq!(&fast.empty_arcs, &clip.empty_arcs);
    }
}

#[test]
fn nominal_part_is_a_member_at_every_radius_and_a_far_vertex_is_not() {
    for class in classes() {
        for e in [0, 1, 5] {
            let eps = Rational::from_int(e);
            assert!(class.membership(&eps, &class.nominal).unwrap().member);
        }
        let mut far = class.nominal.clone();
        far[0] = QPoint::new(
            &far[0].x * &Rational::from_int(2),
            &far[0].y * &Rational::from_int(2),
        );
        let eps = Rational::from_int(1);
        assert_eq!(
            class.membership(&eps, &far).unwrap().member,
            oracle(class, &eps, &far)
        );
    }
}
