//! Per-thread memos of `check::landing`'s pure functions: the rotation
//! enclosures `dir_enclosure(Δ, bits)`, and the angle bounds of a direction
//! (keyed on its canonical normalized vector, so every caller holding the
//! same direction — certify with mech's vectors, check with its own — finds
//! the same entry).
//!
//! `certify` runs the whole checker as its closing self-check, so each value
//! it has just computed is asked for again with the same key. Every value is
//! a pure function of its key (a certified enclosure or bound, whatever the
//! file says), so a memo cannot change a verdict or a number; each memo is
//! emptied when full, and [`clear`] empties them all (benches and the cold
//! measurements use it).

use std::cell::RefCell;
use std::collections::HashMap;

use crate::exact::enclosure::{RInterval, dir_enclosure};
use crate::exact::{Dir, Rational};

/// Most entries kept by each memo (per thread).
pub(super) const CAPACITY: usize = 4096;

/// The key of an angle memo: the normalized vector `(x, y)` and the precision.
type AngleKey = (Rational, Rational, u32);

/// The rotation enclosures of one `Δ`: `(bits, lo, hi)` per precision asked.
type RotationsOf = Vec<(u32, Dir, Dir)>;

thread_local! {
    /// Rotation enclosures by `Δ`, each with its precisions: a lookup
    /// borrows `Δ` (no copy of the key on a hit).
    static ROTATIONS: RefCell<HashMap<Rational, RotationsOf>> =
        RefCell::new(HashMap::new());
    /// `angle_lower` by normalized direction.
    static ANGLE_LOWER: RefCell<HashMap<AngleKey, Rational>> = RefCell::new(HashMap::new());
    /// `angle_enclosure` by normalized direction.
    static ANGLE_ENCLOSURE: RefCell<HashMap<AngleKey, RInterval>> = RefCell::new(HashMap::new());
}

/// Empty every memo of this thread.
pub(super) fn clear() {
    ROTATIONS.with(|c| c.borrow_mut().clear());
    ANGLE_LOWER.with(|c| c.borrow_mut().clear());
    ANGLE_ENCLOSURE.with(|c| c.borrow_mut().clear());
}

/// Number of distinct `Δ` in the rotation memo (tests).
#[cfg(test)]
pub(super) fn rotations_len() -> usize {
    ROTATIONS.with(|c| c.borrow().len())
}

/// `f` applied to the (memoised) `dir_enclosure(delta, bits)`, borrowed
/// from the memo (no copies of its big coordinates).
pub(super) fn with_rotation<R>(delta: &Rational, bits: u32, f: impl Fn(&Dir, &Dir) -> R) -> R {
    let hit = ROTATIONS.with(|c| {
        c.borrow()
            .get(delta)
            .and_then(|v| v.iter().find(|(b, _, _)| *b == bits))
            .map(|(_, lo, hi)| f(lo, hi))
    });
    if let Some(r) = hit {
        return r;
    }
    let (lo, hi) = dir_enclosure(delta, bits);
    let r = f(&lo, &hi);
    ROTATIONS.with(|c| {
        let mut m = c.borrow_mut();
        if !m.contains_key(delta) && m.len() >= CAPACITY {
            m.clear();
        }
        m.entry(delta.clone()).or_default().push((bits, lo, hi));
    });
    r
}

/// The value of `compute` at `key`, through the thread-local `memo`.
fn memoised<V: Clone>(
    memo: &'static std::thread::LocalKey<RefCell<HashMap<AngleKey, V>>>,
    key: AngleKey,
    compute: impl FnOnce(&Rational, &Rational, u32) -> V,
) -> V {
    if let Some(v) = memo.with(|c| c.borrow().get(&key).cloned()) {
        return v;
    }
    let v = compute(&key.0, &key.1, key.2);
    memo.with(|c| {
        let mut m = c.borrow_mut();
        if m.len() >= CAPACITY {
            m.clear();
        }
        m.insert(key, v.clone());
    });
    v
}

/// `angle_lower` of the normalized direction `(x, y)` at `bits`.
pub(super) fn angle_lower(
    x: Rational,
    y: Rational,
    bits: u32,
    compute: impl FnOnce(&Rational, &Rational, u32) -> Rational,
) -> Rational {
    memoised(&ANGLE_LOWER, (x, y, bits), compute)
}

/// `angle_enclosure` of the normalized direction `(x, y)` at `bits`.
pub(super) fn angle_enclosure(
    x: Rational,
    y: Rational,
    bits: u32,
    compute: impl FnOnce(&Rational, &Rational, u32) -> RInterval,
) -> RInterval {
    memoised(&ANGLE_ENCLOSURE, (x, y, bits), compute)
}
