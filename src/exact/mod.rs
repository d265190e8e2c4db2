//! Numbers: exact rationals, outward-rounded intervals, filtered predicates,
//! exact directions, certified enclosures of transcendental functions, and
//! univariate polynomials with exact real-root isolation.
//!
//! **Invariant:** no decision in this module reads an `f64` except through an
//! [`Interval`] that provably encloses the exact value (enforced by
//! `tests/architecture.rs`).

mod dir;
pub mod enclosure;
mod enclosure_f64;
mod interval;
pub mod poly;
mod predicates;
mod rational;

pub use dir::Dir;
pub use enclosure::RInterval;
pub use interval::Interval;
pub use poly::{Algebraic, Poly};
pub use predicates::{
    Orientation, Side, Sign, cmp_rational, det2_sign, dot2_sign, exact_fallbacks, filtered_calls,
    filtered_sign, reset_filter_counters,
};
pub use rational::{ParseRationalError, Rational};
