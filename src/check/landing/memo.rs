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
use std::hash::{BuildHasherDefault, Hasher};

use dashu::integer::IBig;

#[cfg(test)]
use crate::exact::Dir;
use crate::exact::Rational;
use crate::exact::enclosure::{RInterval, dir_enclosure};

/// A multiply–rotate hasher (the `FxHash` recurrence) for the memo keys:
/// the keys are exact numbers, hashing them with SipHash cost more than the
/// lookups it served. A collision only costs a comparison (every lookup
/// compares the full key), never a wrong value.
#[derive(Default, Clone, Copy)]
struct WordHasher(u64);

impl WordHasher {
    const K: u64 = 0x517c_c1b7_2722_0a95;

    fn add(&mut self, w: u64) {
        self.0 = (self.0.rotate_left(5) ^ w).wrapping_mul(Self::K);
    }
}

impl Hasher for WordHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            self.add(u64::from_le_bytes(b));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut b = [0u8; 8];
            b[..rest.len()].copy_from_slice(rest);
            self.add(u64::from_le_bytes(b) ^ ((rest.len() as u64) << 59));
        }
    }
    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }
    fn write_u32(&mut self, i: u32) {
        self.add(u64::from(i));
    }
    fn write_u64(&mut self, i: u64) {
        self.add(i);
    }
    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// A `HashMap` with [`WordHasher`].
type WordMap<K, V> = HashMap<K, V, BuildHasherDefault<WordHasher>>;

/// The integer coordinates `(X, Y)` of a positive multiple of a direction
/// (see `super::integer_coords`).
pub(super) type IntCoords = (IBig, IBig);

/// One memoised rotation enclosure: `dir_enclosure(Δ, bits)` and the
/// integer coordinates of both ends, which every rotation multiplies by.
pub(super) struct Rotation {
    bits: u32,
    /// Clockwise end (kept for the tests; every caller multiplies by
    /// `coords`).
    #[cfg(test)]
    pub(super) lo: Dir,
    /// Counter-clockwise end.
    #[cfg(test)]
    pub(super) hi: Dir,
    /// `integer_coords` of `lo` and of `hi`.
    pub(super) coords: [IntCoords; 2],
}

/// Most entries kept by each memo (per thread).
pub(super) const CAPACITY: usize = 4096;

/// The key of an angle memo: the normalized vector `(x, y)` and the precision.
type AngleKey = (Rational, Rational, u32);

/// The rotation enclosures of one `Δ`, one per precision asked.
type RotationsOf = Vec<Rotation>;

thread_local! {
    /// Rotation enclosures by `Δ`, each with its precisions: a lookup
    /// borrows `Δ` (no copy of the key on a hit).
    static ROTATIONS: RefCell<WordMap<Rational, RotationsOf>> =
        RefCell::new(WordMap::default());
    /// `angle_lower` by normalized direction.
    static ANGLE_LOWER: RefCell<WordMap<AngleKey, Rational>> = RefCell::new(WordMap::default());
    /// `angle_enclosure` by normalized direction.
    static ANGLE_ENCLOSURE: RefCell<WordMap<AngleKey, RInterval>> = RefCell::new(WordMap::default());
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

/// `f` applied to the (memoised) `dir_enclosure(delta, bits)` and its
/// integer coordinates, borrowed from the memo (no copies of its big
/// coordinates).
pub(super) fn with_rotation<R>(delta: &Rational, bits: u32, f: impl Fn(&Rotation) -> R) -> R {
    let hit = ROTATIONS.with(|c| {
        c.borrow()
            .get(delta)
            .and_then(|v| v.iter().find(|r| r.bits == bits))
            .map(&f)
    });
    if let Some(r) = hit {
        return r;
    }
    let (lo, hi) = dir_enclosure(delta, bits);
    let coords = [
        super::integer_coords_of(lo.x(), lo.y()),
        super::integer_coords_of(hi.x(), hi.y()),
    ];
    let rot = Rotation {
        bits,
        #[cfg(test)]
        lo,
        #[cfg(test)]
        hi,
        coords,
    };
    let r = f(&rot);
    ROTATIONS.with(|c| {
        let mut m = c.borrow_mut();
        if !m.contains_key(delta) && m.len() >= CAPACITY {
            m.clear();
        }
        m.entry(delta.clone()).or_default().push(rot);
    });
    r
}

/// The value of `compute` at `key`, through the thread-local `memo`.
fn memoised<V: Clone>(
    memo: &'static std::thread::LocalKey<RefCell<WordMap<AngleKey, V>>>,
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
