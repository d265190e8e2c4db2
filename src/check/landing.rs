//! Where a rest direction lands after the jaw turns by an exact rational
//! angle `Δ`: the rotated direction is transcendental, so it is enclosed
//! between two exact directions (`enclosure::dir_enclosure`) and every
//! decision is made on those, exactly. A decision the enclosure cannot make
//! is "not robust", never guessed.

use std::cmp::Ordering;

use crate::exact::enclosure::{RInterval, angle_of_dir, dir_enclosure};
use crate::exact::{Dir, Rational};
use crate::geom::{QPoint, canonical_mod, cmp_angle};

/// An exact enclosure of a rotated direction: the true direction lies strictly
/// counter-clockwise of `lo` and strictly clockwise of `hi`, within a tiny arc.
#[derive(Clone, Debug)]
pub struct Enclosed {
    /// Clockwise bound.
    pub lo: QPoint,
    /// Counter-clockwise bound.
    pub hi: QPoint,
}

fn to_point(d: &Dir) -> QPoint {
    QPoint::new(d.x().clone(), d.y().clone())
}

fn to_dir(p: &QPoint) -> Option<Dir> {
    Dir::new(p.x.clone(), p.y.clone())
}

thread_local! {
    /// The last rotation enclosure computed: both ends of a set are rotated
    /// by the same `Δ` one after the other, so this halves the work.
    static LAST_ENCLOSURE: std::cell::RefCell<Option<(Rational, u32, Dir, Dir)>> = const { std::cell::RefCell::new(None) };
}

fn cached_dir_enclosure(delta: &Rational, bits: u32) -> (Dir, Dir) {
    let hit = LAST_ENCLOSURE.with(|c| {
        c.borrow()
            .as_ref()
            .and_then(|(d, b, lo, hi)| (d == delta && *b == bits).then(|| (lo.clone(), hi.clone())))
    });
    if let Some(h) = hit {
        return h;
    }
    let (lo, hi) = dir_enclosure(delta, bits);
    LAST_ENCLOSURE.with(|c| *c.borrow_mut() = Some((delta.clone(), bits, lo.clone(), hi.clone())));
    (lo, hi)
}

/// Enclose `dir` rotated by `delta` radians, to `bits` bits.
pub fn rotate_enclosed(dir: &QPoint, delta: &Rational, bits: u32) -> Option<Enclosed> {
    let d = to_dir(dir)?;
    if delta.is_zero() {
        return Some(Enclosed {
            lo: dir.clone(),
            hi: dir.clone(),
        });
    }
    let (lo, hi) = cached_dir_enclosure(delta, bits);
    Some(Enclosed {
        lo: to_point(&d.rotate(&lo)),
        hi: to_point(&d.rotate(&hi)),
    })
}

/// Position of `x` measured counter-clockwise from `base` on `ℝ / (2π/k)`,
/// as a direction whose angle is that position.
pub fn position(x: &QPoint, base: &QPoint, k: u32) -> QPoint {
    let q = QPoint::new(
        &x.x * &base.x + &x.y * &base.y,
        &x.y * &base.x - &x.x * &base.y,
    );
    canonical_mod(&q, k)
}

/// `true` when `x` is strictly inside the open arc from `a` to `b` on
/// `ℝ / (2π/k)` (`a = b`: the circle minus `a`).
pub fn strictly_inside(a: &QPoint, b: &QPoint, x: &QPoint, k: u32) -> bool {
    let zero = QPoint::from_ints(1, 0);
    let px = position(x, a, k);
    if cmp_angle(&px, &zero) == Ordering::Equal {
        return false;
    }
    let pb = position(b, a, k);
    if cmp_angle(&pb, &zero) == Ordering::Equal {
        return true;
    }
    cmp_angle(&px, &pb) == Ordering::Less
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
pub fn lands(a: &QPoint, b: &QPoint, e: &Enclosed, k: u32) -> Verdict {
    let lo_in = strictly_inside(a, b, &e.lo, k);
    let hi_in = strictly_inside(a, b, &e.hi, k);
    if lo_in && hi_in {
        let ordered =
            cmp_angle(&position(&e.lo, a, k), &position(&e.hi, a, k)) != Ordering::Greater;
        if ordered {
            Verdict::Inside
        } else {
            Verdict::Straddles
        }
    } else if !lo_in && !hi_in {
        // Both outside: outside unless the enclosure wraps over the whole arc,
        // which it cannot when it is shorter than the arc; call it straddling
        // if the arc is shorter than the enclosure.
        let zero = QPoint::from_ints(1, 0);
        let span_e = position(&e.hi, &e.lo, k);
        let span_arc = position(b, a, k);
        if cmp_angle(&span_arc, &zero) != Ordering::Equal
            && cmp_angle(&span_e, &span_arc) != Ordering::Less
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
pub fn angle_lower(p: &QPoint, bits: u32) -> Rational {
    // Fast certified path: the angle of the f64 enclosure box of the vector
    // (rigorous interval arithmetic); exact series only when it fails.
    // The vector is first brought to its canonical representative (largest
    // component ±1), so every caller holding the same direction — certify
    // with mech's vectors, check with its own — gets the same bound.
    let Some(d) = to_dir(p) else {
        return Rational::ZERO;
    };
    let n = d.normalized();
    if let Some(iv) = crate::exact::enclosure::angle_interval(n.x().enclosure(), n.y().enclosure())
        && let Some(lo) = Rational::from_f64(iv.lo)
    {
        return Rational::max(&lo, &Rational::ZERO);
    }
    angle_of_dir(&n, bits).lo
}

/// Certified enclosure of the angle of a direction.
pub fn angle_enclosure(p: &QPoint, bits: u32) -> RInterval {
    match to_dir(p) {
        Some(d) => angle_of_dir(&d, bits),
        None => RInterval::point(Rational::ZERO),
    }
}

/// Certified lower bound on the room clockwise of a landing: the angular
/// distance from the arc's start `a` to the enclosure.
pub fn left_room(a: &QPoint, e: &Enclosed, k: u32, bits: u32) -> Rational {
    angle_lower(&position(&e.lo, a, k), bits)
}

/// Certified lower bound on the room counter-clockwise of a landing: the
/// angular distance from the enclosure to the arc's end `b`.
pub fn right_room(b: &QPoint, e: &Enclosed, k: u32, bits: u32) -> Rational {
    angle_lower(&position(b, &e.hi, k), bits)
}
