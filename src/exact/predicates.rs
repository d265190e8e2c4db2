//! Sign-valued predicates, filtered: interval arithmetic first, exact
//! rational fallback only when the interval cannot decide (CGAL-style).
//!
//! The number of exact fallbacks is counted in a global counter that benches
//! read ([`exact_fallbacks`]).

use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};

use super::interval::Interval;
use super::rational::Rational;

/// The sign of a real number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    /// `< 0`.
    Negative,
    /// `= 0`.
    Zero,
    /// `> 0`.
    Positive,
}

impl Sign {
    /// The sign of `-x` given the sign of `x`.
    pub fn flip(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }

    /// Product of signs.
    pub fn times(self, other: Sign) -> Sign {
        match (self, other) {
            (Sign::Zero, _) | (_, Sign::Zero) => Sign::Zero,
            (a, b) if a == b => Sign::Positive,
            _ => Sign::Negative,
        }
    }
}

/// Orientation of an ordered point triple, or of a vector pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// Left turn.
    CounterClockwise,
    /// Right turn.
    Clockwise,
    /// On one line.
    Collinear,
}

impl From<Sign> for Orientation {
    fn from(s: Sign) -> Self {
        match s {
            Sign::Positive => Orientation::CounterClockwise,
            Sign::Negative => Orientation::Clockwise,
            Sign::Zero => Orientation::Collinear,
        }
    }
}

/// Where a point lies relative to an oriented line or a closed curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// Left of the line / inside the curve.
    Left,
    /// Right of the line / outside the curve.
    Right,
    /// On it.
    On,
}

static EXACT_FALLBACKS: AtomicU64 = AtomicU64::new(0);
static FILTERED_CALLS: AtomicU64 = AtomicU64::new(0);

/// How many filtered predicate evaluations needed the exact fallback since
/// the last [`reset_filter_counters`].
pub fn exact_fallbacks() -> u64 {
    EXACT_FALLBACKS.load(AtomicOrdering::Relaxed)
}

/// How many filtered predicate evaluations ran since the last reset.
pub fn filtered_calls() -> u64 {
    FILTERED_CALLS.load(AtomicOrdering::Relaxed)
}

/// Reset both filter counters.
pub fn reset_filter_counters() {
    EXACT_FALLBACKS.store(0, AtomicOrdering::Relaxed);
    FILTERED_CALLS.store(0, AtomicOrdering::Relaxed);
}

/// Run a filtered sign computation: `filter` is an interval enclosure of the
/// value, `exact` computes it exactly and is only called when the enclosure
/// contains zero.
pub fn filtered_sign(filter: Interval, exact: impl FnOnce() -> Rational) -> Sign {
    FILTERED_CALLS.fetch_add(1, AtomicOrdering::Relaxed);
    match filter.sign() {
        Some(s) => s,
        None => {
            EXACT_FALLBACKS.fetch_add(1, AtomicOrdering::Relaxed);
            exact().sign()
        }
    }
}

/// Sign of the 2×2 determinant `a·d − b·c`, filtered.
pub fn det2_sign(
    a: (&Rational, Interval),
    b: (&Rational, Interval),
    c: (&Rational, Interval),
    d: (&Rational, Interval),
) -> Sign {
    filtered_sign(a.1 * d.1 - b.1 * c.1, || a.0 * d.0 - b.0 * c.0)
}

/// Sign of the dot-product-like sum `a·c + b·d`, filtered.
pub fn dot2_sign(
    a: (&Rational, Interval),
    b: (&Rational, Interval),
    c: (&Rational, Interval),
    d: (&Rational, Interval),
) -> Sign {
    filtered_sign(a.1 * c.1 + b.1 * d.1, || a.0 * c.0 + b.0 * d.0)
}

/// Sign comparison of two rationals through their enclosures.
pub fn cmp_rational(a: &Rational, b: &Rational) -> std::cmp::Ordering {
    let ia = a.enclosure();
    let ib = b.enclosure();
    if ia.hi < ib.lo {
        std::cmp::Ordering::Less
    } else if ia.lo > ib.hi {
        std::cmp::Ordering::Greater
    } else {
        a.cmp(b)
    }
}
