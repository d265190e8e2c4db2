//! Where a rest direction lands after the jaw turns by an exact rational
//! angle `Δ`: the rotated direction is transcendental, so it is enclosed
//! between two exact directions (`enclosure::dir_enclosure`) and every
//! decision is made on those, exactly. A decision the enclosure cannot make
//! is "not robust", never guessed.

use std::cmp::Ordering;

use crate::exact::enclosure::angle_fixed::angle_lower_fixed;
use crate::exact::enclosure::{RInterval, angle_of, angle_of_dir};
use crate::exact::{Dir, Interval, Rational, Sign};
use crate::geom::{QPoint, canonical_mod, cmp_angle};
use dashu::base::UnsignedAbs;
use dashu::integer::{IBig, UBig};

/// An exact enclosure of a rotated direction: the true direction lies strictly
/// counter-clockwise of `lo` and strictly clockwise of `hi`, within a tiny arc.
#[derive(Clone, Debug)]
pub struct Enclosed {
    /// Clockwise bound.
    pub lo: QPoint,
    /// Counter-clockwise bound.
    pub hi: QPoint,
}

#[cfg(test)]
fn to_point(d: &Dir) -> QPoint {
    QPoint::new(d.x().clone(), d.y().clone())
}

fn to_dir(p: &QPoint) -> Option<Dir> {
    Dir::new(p.x.clone(), p.y.clone())
}

mod memo;

/// Most rotation enclosures kept by [`cached_dir_enclosure`] (distinct `Δ`,
/// per thread).
#[cfg(test)]
const ENCLOSURE_MEMO_CAPACITY: usize = memo::CAPACITY;

/// Empty this thread's memos of rotation enclosures and angle bounds
/// (benches use it to time a cold check). Both ends of a set are rotated by
/// the same `Δ` one after the other, and `certify`'s closing self-check
/// re-checks every landing and margin it has just made, so each value is
/// computed once; every memoised value is a pure function of its key.
pub fn clear_enclosure_memo() {
    memo::clear();
}

#[cfg(test)]
fn cached_dir_enclosure(delta: &Rational, bits: u32) -> (Dir, Dir) {
    memo::with_rotation(delta, bits, |r| (r.lo.clone(), r.hi.clone()))
}

/// The integer coordinates ([`integer_coords`]) of the clockwise and
/// counter-clockwise ends of the (memoised) rotation enclosure
/// `dir_enclosure(delta, bits)`: the factors [`rotate_enclosed`] multiplies
/// a direction's integer coordinates by (`None` for `Δ = 0`, which
/// [`rotate_enclosed`] does not rotate).
pub fn rotation_coords(delta: &Rational, bits: u32) -> Option<[(IBig, IBig); 2]> {
    if delta.is_zero() {
        return None;
    }
    Some(memo::with_rotation(delta, bits, |r| r.coords.clone()))
}

/// The integer coordinates `(X, Y)` of a positive multiple of the vector
/// `p`: both coordinates over their common denominator when they share one,
/// else cross-multiplied by the denominators (`p·dx·dy`). No gcd and no
/// division, so the products that follow are integer products.
fn integer_coords(p: &QPoint) -> (IBig, IBig) {
    integer_coords_of(&p.x, &p.y)
}

/// [`integer_coords`] of the vector `(x, y)`.
fn integer_coords_of(x: &Rational, y: &Rational) -> (IBig, IBig) {
    let (dx, dy) = (x.denom(), y.denom());
    if dx == dy {
        (x.numer().clone(), y.numer().clone())
    } else {
        (x.numer().clone() * dy, y.numer().clone() * dx)
    }
}

/// A vector with integer coordinates pointing the same way as `p` (a
/// positive multiple of it, see [`integer_coords`]).
pub fn integer_direction(p: &QPoint) -> QPoint {
    if p.x.denom().is_one() && p.y.denom().is_one() {
        return p.clone();
    }
    let (x, y) = integer_coords(p);
    QPoint::new(Rational::from_ibig(x), Rational::from_ibig(y))
}

/// The complex product `a·b` (or `a·conj(b)` with `conjugate`) of integer
/// vectors, as a point with integer coordinates.
///
/// On `i128` when every factor fits and no product or sum overflows
/// (checked operations: the same integers), else on big integers
/// ([`integer_product_big`], the reference kept for the tests). A rest or a
/// break of a part on the integer grid has coordinates of a few dozen bits
/// and a 64-bit rotation enclosure of about 70, so most products fit.
pub fn integer_product(a: &(IBig, IBig), b: &(IBig, IBig), conjugate: bool) -> QPoint {
    match small_product(a, b, conjugate) {
        Some((x, y)) => QPoint::new(
            Rational::from_ibig(IBig::from(x)),
            Rational::from_ibig(IBig::from(y)),
        ),
        None => integer_product_big(a, b, conjugate),
    }
}

/// [`integer_product`] on `i128`, `None` when a factor does not fit or an
/// operation would overflow.
fn small_product(a: &(IBig, IBig), b: &(IBig, IBig), conjugate: bool) -> Option<(i128, i128)> {
    let f = |v: &IBig| i128::try_from(v).ok();
    let (ax, ay, bx, by) = (f(&a.0)?, f(&a.1)?, f(&b.0)?, f(&b.1)?);
    let (xx, yy, xy, yx) = (
        ax.checked_mul(bx)?,
        ay.checked_mul(by)?,
        ax.checked_mul(by)?,
        ay.checked_mul(bx)?,
    );
    Some(if conjugate {
        (xx.checked_add(yy)?, yx.checked_sub(xy)?)
    } else {
        (xx.checked_sub(yy)?, xy.checked_add(yx)?)
    })
}

/// [`integer_product`] on big integers (any size).
fn integer_product_big(a: &(IBig, IBig), b: &(IBig, IBig), conjugate: bool) -> QPoint {
    let ((ax, ay), (bx, by)) = (a, b);
    let (x, y) = if conjugate {
        (ax * bx + ay * by, ay * bx - ax * by)
    } else {
        (ax * bx - ay * by, ax * by + ay * bx)
    };
    QPoint::new(Rational::from_ibig(x), Rational::from_ibig(y))
}

/// Enclose `dir` rotated by `delta` radians, to `bits` bits.
///
/// The bounds are the complex products of `dir` with the enclosure
/// directions of `delta`, taken on integer multiples of both
/// ([`integer_coords`]): the same directions as the rational products, with
/// integer coordinates (positive scalings do not move a direction).
pub fn rotate_enclosed(dir: &QPoint, delta: &Rational, bits: u32) -> Option<Enclosed> {
    if dir.x.is_zero() && dir.y.is_zero() {
        return None;
    }
    if delta.is_zero() {
        return Some(Enclosed {
            lo: dir.clone(),
            hi: dir.clone(),
        });
    }
    let d = integer_coords(dir);
    Some(memo::with_rotation(delta, bits, |r| Enclosed {
        lo: integer_product(&d, &r.coords[0], false),
        hi: integer_product(&d, &r.coords[1], false),
    }))
}

/// Position of `x` measured counter-clockwise from `base` on `ℝ / (2π/k)`,
/// as a direction whose angle is that position (the complex product
/// `x·conj(base)` of integer multiples of both: integer coordinates).
pub fn position(x: &QPoint, base: &QPoint, k: u32) -> QPoint {
    let q = integer_product(&integer_coords(x), &integer_coords(base), true);
    canonical_mod(&q, k)
}

// ---------------------------------------------------------------------------
// Interval filter for positions. Every function below either decides from
// rigorous enclosures (outward-rounded, `exact::Interval`) through `Sign`s,
// or answers `None`, and the callers then decide exactly. The exact products
// of `position` (rational multiplications with big denominators) are the
// main cost of checking, and almost every decision is far from a tie.

/// A position as an enclosure box, before or after reduction.
type IvPoint = (Interval, Interval);

/// Upper half `[0, π)` (`Some(false)`) or lower half `[π, 2π)` (`Some(true)`).
fn lower_half(p: &IvPoint) -> Option<bool> {
    match p.1.sign()? {
        Sign::Positive => Some(false),
        Sign::Negative => Some(true),
        Sign::Zero => match p.0.sign()? {
            Sign::Positive => Some(false),
            Sign::Negative => Some(true),
            Sign::Zero => None,
        },
    }
}

/// The interval image of [`position`], or `None` when the reduction modulo
/// `2π/k` cannot be decided on the enclosure.
fn position_iv(x: &QPoint, base: &QPoint, k: u32) -> Option<IvPoint> {
    position_iv_of(&iv_point(x), &iv_point(base), k)
}

/// The enclosure box of a point's coordinates.
fn iv_point(p: &QPoint) -> IvPoint {
    (p.x.enclosure(), p.y.enclosure())
}

/// [`position_iv`] from the enclosure boxes of `x` and `base` (taken once
/// by the caller: the same boxes, the same result).
fn position_iv_of(x: &IvPoint, base: &IvPoint, k: u32) -> Option<IvPoint> {
    let ((xx, xy), (bx, by)) = (*x, *base);
    let q = (xx * bx + xy * by, xy * bx - xx * by);
    match k {
        2 => {
            if lower_half(&q)? {
                Some((-q.0, -q.1))
            } else {
                Some(q)
            }
        }
        4 => {
            // Quadrant from strict signs; rotate by −π/2 into [0, π/2).
            let (sx, sy) = (q.0.sign()?, q.1.sign()?);
            match (sx, sy) {
                (Sign::Positive, Sign::Positive | Sign::Zero) => Some(q),
                (Sign::Negative | Sign::Zero, Sign::Positive) => Some((q.1, -q.0)),
                (Sign::Negative, Sign::Negative | Sign::Zero) => Some((-q.0, -q.1)),
                (Sign::Positive | Sign::Zero, Sign::Negative) => Some((-q.1, q.0)),
                (Sign::Zero, Sign::Zero) => None,
            }
        }
        _ => Some(q),
    }
}

/// Angular order on `[0, 2π)` of two enclosure boxes, when decided.
fn cmp_angle_iv(p: &IvPoint, q: &IvPoint) -> Option<Ordering> {
    let (hp, hq) = (lower_half(p)?, lower_half(q)?);
    if hp != hq {
        return Some(if hp {
            Ordering::Greater
        } else {
            Ordering::Less
        });
    }
    match (p.0 * q.1 - p.1 * q.0).sign()? {
        Sign::Positive => Some(Ordering::Less),
        Sign::Negative => Some(Ordering::Greater),
        Sign::Zero => None,
    }
}

/// `position(x, bx, k)` against `position(y, by, k)` in angular order.
fn cmp_positions(x: &QPoint, bx: &QPoint, y: &QPoint, by: &QPoint, k: u32) -> Ordering {
    cmp_positions_with(
        position_iv(x, bx, k),
        position_iv(y, by, k),
        x,
        bx,
        y,
        by,
        k,
    )
}

/// [`cmp_positions`] given `p = position_iv(x, bx, k)` and
/// `q = position_iv(y, by, k)`.
fn cmp_positions_with(
    p: Option<IvPoint>,
    q: Option<IvPoint>,
    x: &QPoint,
    bx: &QPoint,
    y: &QPoint,
    by: &QPoint,
    k: u32,
) -> Ordering {
    if let (Some(p), Some(q)) = (p, q)
        && let Some(o) = cmp_angle_iv(&p, &q)
    {
        return o;
    }
    cmp_angle(&position(x, bx, k), &position(y, by, k))
}

/// Is `position(x, base, k)` the zero position (`x` in the direction of
/// `base`, modulo `2π/k`)?
fn at_zero(x: &QPoint, base: &QPoint, k: u32) -> bool {
    at_zero_with(position_iv(x, base, k), x, base, k)
}

/// [`at_zero`] given `p = position_iv(x, base, k)`.
fn at_zero_with(p: Option<IvPoint>, x: &QPoint, base: &QPoint, k: u32) -> bool {
    if let Some(p) = p
        && matches!(p.1.sign(), Some(Sign::Positive | Sign::Negative))
    {
        return false;
    }
    let zero = QPoint::from_ints(1, 0);
    cmp_angle(&position(x, base, k), &zero) == Ordering::Equal
}

/// A filtered sufficient condition for `position(e.lo, a) ≤ position(e.hi, a)`.
///
/// An [`Enclosed`] made by [`rotate_enclosed`] spans a counter-clockwise
/// arc from `lo` to `hi` shorter than 1/2 rad (its width is at most
/// `2^-bits`, `bits ≥ 1`), hence shorter than the period `2π/k` (k ≤ 4).
/// Measured from `a`, `position(hi) = position(lo) + w` modulo `2π/k`, so the
/// two are in order exactly when no image `a_j = a + j·2π/k` lies in the
/// arc `(lo, hi]`. This returns `true` when the enclosures prove every
/// image outside the closed cone spanned by `lo` and `hi` (clockwise of
/// `lo`, counter-clockwise of `hi`, or on the far side of `lo`), and `false`
/// when undecided (the caller then decides exactly).
#[cfg(test)]
fn short_arc_misses_every_image(e: &Enclosed, a: &QPoint, k: u32) -> bool {
    short_arc_misses_every_image_iv(&iv_point(&e.lo), &iv_point(&e.hi), &iv_point(a), k)
}

/// [`short_arc_misses_every_image`] on the enclosure boxes of `e.lo`,
/// `e.hi` and `a`.
fn short_arc_misses_every_image_iv(lo: &IvPoint, hi: &IvPoint, a: &IvPoint, k: u32) -> bool {
    let (lo, hi, a) = (*lo, *hi, *a);
    let cross = |p: &IvPoint, q: &IvPoint| (p.0 * q.1 - p.1 * q.0).sign();
    let dot = |p: &IvPoint, q: &IvPoint| (p.0 * q.0 + p.1 * q.1).sign();
    let outside = |p: &IvPoint| {
        cross(&lo, p) == Some(Sign::Negative)
            || cross(p, &hi) == Some(Sign::Negative)
            || dot(&lo, p) == Some(Sign::Negative)
    };
    // The images in the same order as before (`all` stops at the first
    // one not proved outside), without a vector.
    let images = [a, (-a.1, a.0), (-a.0, -a.1), (a.1, -a.0)];
    match k {
        2 => outside(&images[0]) && outside(&images[2]),
        4 => images.iter().all(outside),
        _ => outside(&a),
    }
}

/// `true` when `x` is strictly inside the open arc from `a` to `b` on
/// `ℝ / (2π/k)` (`a = b`: the circle minus `a`).
pub fn strictly_inside(a: &QPoint, b: &QPoint, x: &QPoint, k: u32) -> bool {
    if at_zero(x, a, k) {
        return false;
    }
    if at_zero(b, a, k) {
        return true;
    }
    cmp_positions(x, a, b, a, k) == Ordering::Less
}

/// The verdict on one landing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The whole enclosure lies strictly inside the arc, in order.
    Inside,
    /// The enclosure meets an end of the arc: undecided at this precision.
    Straddles,
    /// The enclosure lies outside the arc.
    Outside,
}

/// Is the enclosed direction strictly inside the open arc `(a, b)`?
///
/// The decisions of [`strictly_inside`] for both ends and of the order
/// tests, with each point's enclosure box and each interval position taken
/// once (every one is a pure function of its points; `tests` compares this
/// with the composition of the separate tests).
pub fn lands(a: &QPoint, b: &QPoint, e: &Enclosed, k: u32) -> Verdict {
    let (ia, ib, ilo, ihi) = (iv_point(a), iv_point(b), iv_point(&e.lo), iv_point(&e.hi));
    let (plo, phi, pb) = (
        position_iv_of(&ilo, &ia, k),
        position_iv_of(&ihi, &ia, k),
        position_iv_of(&ib, &ia, k),
    );
    let b_zero = std::cell::OnceCell::new();
    let b_at_zero = || *b_zero.get_or_init(|| at_zero_with(pb, b, a, k));
    // strictly_inside(a, b, x, k) with p = position_iv(x, a, k).
    let inside = |x: &QPoint, p: Option<IvPoint>| {
        if at_zero_with(p, x, a, k) {
            false
        } else if b_at_zero() {
            true
        } else {
            cmp_positions_with(p, pb, x, a, b, a, k) == Ordering::Less
        }
    };
    let lo_in = inside(&e.lo, plo);
    let hi_in = inside(&e.hi, phi);
    if lo_in && hi_in {
        let ordered = short_arc_misses_every_image_iv(&ilo, &ihi, &ia, k)
            || cmp_positions_with(plo, phi, &e.lo, a, &e.hi, a, k) != Ordering::Greater;
        if ordered {
            Verdict::Inside
        } else {
            Verdict::Straddles
        }
    } else if !lo_in && !hi_in {
        // Both outside: outside unless the enclosure wraps over the whole arc,
        // which it cannot when it is shorter than the arc; call it straddling
        // if the arc is shorter than the enclosure.
        if !b_at_zero()
            && cmp_positions_with(position_iv_of(&ihi, &ilo, k), pb, &e.hi, &e.lo, b, a, k)
                != Ordering::Less
        {
            Verdict::Straddles
        } else {
            Verdict::Outside
        }
    } else {
        Verdict::Straddles
    }
}

/// Certified lower bound (radians) on the angle of a direction in `[0, 2π)`.
///
/// Memoised per thread on the normalized direction (see `memo`): the
/// bound is a function of the direction alone.
pub fn angle_lower(p: &QPoint, bits: u32) -> Rational {
    // The vector is first brought to its canonical representative (largest
    // component ±1), so every caller holding the same direction — certify
    // with mech's vectors, check with its own — gets the same bound.
    let Some((nx, ny)) = normalized_parts(p) else {
        return Rational::ZERO;
    };
    memo::angle_lower(nx, ny, bits, angle_lower_normalized)
}

/// [`angle_lower`] of the normalized vector `(nx, ny)`.
fn angle_lower_normalized(nx: &Rational, ny: &Rational, bits: u32) -> Rational {
    // Fast certified path: the angle of the f64 enclosure box of the vector
    // (rigorous interval arithmetic); exact series only when it fails.
    if let Some(iv) = crate::exact::enclosure::angle_interval(nx.enclosure(), ny.enclosure())
        && let Some(lo) = Rational::from_f64(iv.lo)
    {
        return Rational::max(&lo, &Rational::ZERO);
    }
    match Dir::new(nx.clone(), ny.clone()) {
        Some(n) => angle_of_dir(&n, bits).lo,
        None => Rational::ZERO,
    }
}

/// The components of `Dir::normalized` of `p` (the larger one `±1`, the
/// other divided by the larger's magnitude: the same rationals), with one
/// reduction `Y/|X|` when both coordinates are integers (positions are);
/// `None` for the zero vector.
pub(crate) fn normalized_parts(p: &QPoint) -> Option<(Rational, Rational)> {
    if p.x.is_zero() && p.y.is_zero() {
        return None;
    }
    if !(p.x.denom().is_one() && p.y.denom().is_one()) {
        let n = to_dir(p)?.normalized();
        return Some((n.x().clone(), n.y().clone()));
    }
    let unit = |v: &Rational| Rational::from_int(if v.sign() == Sign::Negative { -1 } else { 1 });
    let (ax, ay) = (
        p.x.numer().clone().unsigned_abs(),
        p.y.numer().clone().unsigned_abs(),
    );
    let over = |num: &IBig, den: UBig| Rational::from_big(num.clone(), IBig::from(den));
    Some(if ax >= ay {
        (unit(&p.x), over(p.y.numer(), ax)?)
    } else {
        (over(p.x.numer(), ay)?, unit(&p.y))
    })
}

/// Certified enclosure of the angle of a direction.
///
/// `angle_of(x, y)` depends on the signs of `x`, `y` and the value `|y|/|x|`
/// only, which the normalized vector shares: it is computed there, memoised
/// per thread (see `memo`).
pub fn angle_enclosure(p: &QPoint, bits: u32) -> RInterval {
    let Some((nx, ny)) = normalized_parts(p) else {
        return RInterval::point(Rational::ZERO);
    };
    memo::angle_enclosure(nx, ny, bits, |x, y, bits| {
        angle_of(x, y, bits).unwrap_or_else(|| RInterval::point(Rational::ZERO))
    })
}

/// Certified lower bound on the room clockwise of a landing: the angular
/// distance from the arc's start `a` to the enclosure, a multiple of
/// `2^-64` (`enclosure::angle_fixed`: a function of the directions only, so
/// certify and check, holding different vectors, get the same bound).
pub fn left_room(a: &QPoint, e: &Enclosed, k: u32) -> Rational {
    let p = position(&e.lo, a, k);
    angle_lower_fixed(&p.x, &p.y)
}

/// Certified lower bound on the room counter-clockwise of a landing: the
/// angular distance from the enclosure to the arc's end `b` (as
/// [`left_room`]).
pub fn right_room(b: &QPoint, e: &Enclosed, k: u32) -> Rational {
    let p = position(b, &e.hi, k);
    angle_lower_fixed(&p.x, &p.y)
}

#[cfg(test)]
#[path = "landing/fast_route_tests.rs"]
mod fast_route_tests;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::enclosure::dir_enclosure;
    /// [`position`] by rational products (the reference for tests).
    fn position_rational(x: &QPoint, base: &QPoint, k: u32) -> QPoint {
        let q = QPoint::new(
            &x.x * &base.x + &x.y * &base.y,
            &x.y * &base.x - &x.x * &base.y,
        );
        canonical_mod(&q, k)
    }
    use crate::geom::same_direction;

    /// Exact reference for the filtered position order.
    fn exact_cmp(x: &QPoint, bx: &QPoint, y: &QPoint, by: &QPoint, k: u32) -> Ordering {
        cmp_angle(&position_rational(x, bx, k), &position_rational(y, by, k))
    }

    fn exact_zero(x: &QPoint, base: &QPoint, k: u32) -> bool {
        cmp_angle(&position_rational(x, base, k), &QPoint::from_ints(1, 0)) == Ordering::Equal
    }

    fn small_point() -> impl proptest::strategy::Strategy<Value = QPoint> {
        use proptest::prelude::*;
        (-50i64..50, 1i64..40, -50i64..50, 1i64..40)
            .prop_filter("nonzero", |(a, _, c, _)| *a != 0 || *c != 0)
            .prop_map(|(a, b, c, d)| {
                QPoint::new(
                    Rational::from_frac(a, b).unwrap(),
                    Rational::from_frac(c, d).unwrap(),
                )
            })
    }

    /// [`angle_lower`] through `Dir::normalized` (the reference).
    fn angle_lower_via_dir(p: &QPoint, bits: u32) -> Rational {
        let Some(d) = to_dir(p) else {
            return Rational::ZERO;
        };
        let n = d.normalized();
        if let Some(iv) =
            crate::exact::enclosure::angle_interval(n.x().enclosure(), n.y().enclosure())
            && let Some(lo) = Rational::from_f64(iv.lo)
        {
            return Rational::max(&lo, &Rational::ZERO);
        }
        angle_of_dir(&n, bits).lo
    }

    proptest::proptest! {
        #[test]
        fn angle_lower_is_the_bound_of_the_normalized_direction(
            x in proptest::num::i64::ANY, y in proptest::num::i64::ANY, shift in 0u32..200,
            frac in proptest::bool::ANY, bits in proptest::sample::select(vec![16u32, 64]),
        ) {
            let big = Rational::pow2(shift as i32);
            let (mut px, mut py) = (&Rational::from_int(x) * &big, Rational::from_int(y));
            if frac {
                px = &px / &Rational::from_int(3);
                py = &py / &Rational::from_int(7);
            }
            let p = QPoint::new(px, py);
            proptest::prop_assert_eq!(angle_lower(&p, bits), angle_lower_via_dir(&p, bits));
            let s = format!("{},{}", p.x, p.y);
            let want = Dir::parse(&s).map(|d| QPoint::new(d.x().clone(), d.y().clone()));
            proptest::prop_assert_eq!(crate::check::verify::parse_dir(&s), want);
        }

        #[test]
        fn integer_position_is_the_rational_position(
            x in small_point(), b in small_point(), k in proptest::sample::select(vec![1u32, 2, 4]),
        ) {
            let (fast, slow) = (position(&x, &b, k), position_rational(&x, &b, k));
            proptest::prop_assert!(same_direction(&fast, &slow), "{fast:?} vs {slow:?}");
            proptest::prop_assert!(fast.x.denom().is_one() && fast.y.denom().is_one());
            let i = integer_direction(&x);
            proptest::prop_assert!(same_direction(&i, &x));
        }

        #[test]
        fn integer_rotation_is_the_rational_rotation(
            x in small_point(), num in -2000i64..2000, den in 1i64..1000, bits in 1u32..80,
        ) {
            let delta = Rational::from_frac(num, den).unwrap();
            let e = rotate_enclosed(&x, &delta, bits).unwrap();
            let d = to_dir(&x).unwrap();
            if delta.is_zero() {
                proptest::prop_assert!(e.lo == x && e.hi == x);
            } else {
                let (lo, hi) = dir_enclosure(&delta, bits);
                proptest::prop_assert!(same_direction(&e.lo, &to_point(&d.rotate(&lo))));
                proptest::prop_assert!(same_direction(&e.hi, &to_point(&d.rotate(&hi))));
            }
        }
    }

    /// The memo returns exactly what `dir_enclosure` computes, for the same
    /// `Δ` at different precisions, for values equal but built differently,
    /// and across the clearing when it is full.
    #[test]
    fn memoised_rotation_enclosures_are_the_computed_ones() {
        clear_enclosure_memo();
        let same = |a: &(Dir, Dir), b: &(Dir, Dir)| {
            same_direction(&to_point(&a.0), &to_point(&b.0))
                && same_direction(&to_point(&a.1), &to_point(&b.1))
                && a.0.x() == b.0.x()
                && a.0.y() == b.0.y()
                && a.1.x() == b.1.x()
                && a.1.y() == b.1.y()
        };
        let deltas: Vec<Rational> = (0..ENCLOSURE_MEMO_CAPACITY + 40)
            .map(|i| Rational::from_frac(i as i64 * 7919 - 40_000, 4099).unwrap())
            .collect();
        for round in 0..2 {
            for (i, d) in deltas.iter().enumerate() {
                if i % 97 != 0 && round == 1 {
                    continue;
                }
                for bits in [1u32, 64, 128] {
                    let fresh = dir_enclosure(d, bits);
                    let first = cached_dir_enclosure(d, bits);
                    let again = cached_dir_enclosure(d, bits);
                    assert!(
                        same(&fresh, &first) && same(&fresh, &again),
                        "Δ={d:?} bits={bits}"
                    );
                }
            }
        }
        // An equal value reached another way is the same key.
        let a = Rational::from_frac(3, 7).unwrap();
        let b = &Rational::from_frac(6, 7).unwrap() - &Rational::from_frac(3, 7).unwrap();
        assert!(same(
            &cached_dir_enclosure(&a, 64),
            &cached_dir_enclosure(&b, 64)
        ));
        assert!(memo::rotations_len() <= ENCLOSURE_MEMO_CAPACITY);
    }

    #[test]
    fn angle_lower_and_parse_dir_on_axes_and_odd_texts() {
        for (x, y) in [(0, 0), (1, 0), (0, -3), (-5, 5), (7, -7), (-1, 0), (0, 1)] {
            let p = QPoint::from_ints(x, y);
            assert_eq!(angle_lower(&p, 64), angle_lower_via_dir(&p, 64));
        }
        for t in [
            "1,0",
            "0,0",
            " 3/7 , -1",
            "1",
            "1,2,3",
            "a,b",
            "0.5,1e2",
            ",1",
            "1/0,1",
            "-0,0",
        ] {
            let want = Dir::parse(t).map(|d| QPoint::new(d.x().clone(), d.y().clone()));
            assert_eq!(crate::check::verify::parse_dir(t), want, "{t}");
        }
    }

    #[test]
    fn filtered_positions_agree_with_exact_positions_including_ties() {
        // Small integer and fractional vectors: many exact ties (equal,
        // opposite, perpendicular directions) next to generic ones.
        let mut pts = Vec::new();
        for (x, y) in [
            (1, 0),
            (0, 1),
            (-1, 0),
            (0, -1),
            (1, 1),
            (-2, -2),
            (3, -1),
            (-1, 3),
            (2, 7),
            (-7, 2),
        ] {
            pts.push(QPoint::from_ints(x, y));
        }
        let third = Rational::from_frac(1, 3).unwrap();
        pts.push(QPoint::new(third.clone(), -&third));
        pts.push(QPoint::new(Rational::from_frac(-10, 7).unwrap(), third));
        for k in [1u32, 2, 4] {
            for x in &pts {
                for a in &pts {
                    assert_eq!(at_zero(x, a, k), exact_zero(x, a, k), "k={k}");
                    for y in &pts {
                        for b in &pts {
                            assert_eq!(
                                cmp_positions(x, a, y, b, k),
                                exact_cmp(x, a, y, b, k),
                                "k={k} x={x:?} a={a:?} y={y:?} b={b:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn short_arc_filter_implies_exact_order() {
        // Rest-like directions rotated by small and large angles; the arc
        // start `a` runs over directions near and far from the enclosure
        // (including its own images under the symmetry).
        let dirs = [(3, 1), (-5, 2), (1, -7), (0, 1), (-1, -1)];
        let deltas = ["1/1000", "-3/7", "2", "1/1099511627776"];
        let mut decided = 0;
        for (x, y) in dirs {
            let d = QPoint::from_ints(x, y);
            for s in deltas {
                let delta = Rational::parse(s).unwrap();
                for bits in [1u32, 8, 64] {
                    let e = rotate_enclosed(&d, &delta, bits).unwrap();
                    for (ax, ay) in dirs.iter().chain(&[(x, y), (-x, -y), (-y, x)]) {
                        let a = QPoint::from_ints(*ax, *ay);
                        for k in [1u32, 2, 4] {
                            if short_arc_misses_every_image(&e, &a, k) {
                                decided += 1;
                                assert_ne!(
                                    exact_cmp(&e.lo, &a, &e.hi, &a, k),
                                    Ordering::Greater,
                                    "d={d:?} delta={s} bits={bits} a={a:?} k={k}"
                                );
                            }
                        }
                    }
                }
            }
        }
        assert!(
            decided > 100,
            "the filter should decide most cases ({decided})"
        );
    }
}
