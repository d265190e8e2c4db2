//! [`super::sin_cos_fixed_sums`] on fixed-size arrays of `u64` limbs: the
//! same integer recurrence `tₙ = ⌊⌊tₙ₋₁·|R| / 2^W⌋ / n⌋` and the same
//! stopping rule, so the same integers `(S, C, E)`, without a heap
//! allocation per operation. `tests.rs` compares it with the big-integer
//! version on generated arguments.

use dashu::base::{BitTest, PowerOfTwo, Sign, UnsignedAbs};
use dashu::integer::{IBig, UBig, Word};

/// Largest number of limbs handled (`W < 64·LIMBS`); wider sums return `None`.
const LIMBS: usize = 12;

type Limbs = [u64; LIMBS];

/// Bytes of a dashu word (8 on 64-bit targets).
const WORD_BYTES: usize = (Word::BITS / 8) as usize;

/// dashu words in `LIMBS + 1` limbs.
const BUF_WORDS: usize = 8 * (LIMBS + 1) / WORD_BYTES;

/// The limbs of `u` read off its words (no heap copy), `None` when wider
/// than [`LIMBS`] limbs.
fn to_limbs(u: &UBig) -> Option<Limbs> {
    let words = u.as_words();
    if words.len() * WORD_BYTES > 8 * LIMBS {
        return None;
    }
    let mut bytes = [0u8; 8 * LIMBS];
    for (chunk, w) in bytes.chunks_exact_mut(WORD_BYTES).zip(words) {
        chunk.copy_from_slice(&w.to_le_bytes());
    }
    let mut out = [0u64; LIMBS];
    for (o, c) in out.iter_mut().zip(bytes.chunks_exact(8)) {
        let mut b = [0u8; 8];
        b.copy_from_slice(c);
        *o = u64::from_le_bytes(b);
    }
    Some(out)
}

/// The natural number with limbs `a` (least significant first; at most
/// `LIMBS + 1` are read).
fn from_limbs(a: &[u64]) -> UBig {
    let n = a.len().min(LIMBS + 1);
    let mut bytes = [0u8; 8 * (LIMBS + 1)];
    for (chunk, l) in bytes.chunks_exact_mut(8).zip(&a[..n]) {
        chunk.copy_from_slice(&l.to_le_bytes());
    }
    let count = n * 8 / WORD_BYTES;
    let mut buf = [Word::MIN; BUF_WORDS];
    for (w, c) in buf[..count].iter_mut().zip(bytes.chunks_exact(WORD_BYTES)) {
        let mut b = [0u8; WORD_BYTES];
        b.copy_from_slice(c);
        *w = Word::from_le_bytes(b);
    }
    UBig::from_words(&buf[..count])
}

/// `a − b` of two limb naturals as a signed integer (one allocation, no
/// intermediate big integers).
fn signed_difference(a: &[u64; LIMBS + 1], b: &[u64; LIMBS + 1]) -> IBig {
    let d = limb_difference(a, b);
    let sign = if d.neg {
        Sign::Negative
    } else {
        Sign::Positive
    };
    IBig::from_parts(sign, from_limbs(&d.mag))
}

/// `acc += t` (`acc` has limbs to spare above `t`'s `NL`).
fn add_into<const NL: usize>(acc: &mut [u64; LIMBS + 1], t: &[u64; NL]) {
    let mut carry = 0u64;
    for i in 0..NL {
        let (s1, c1) = acc[i].overflowing_add(t[i]);
        let (s2, c2) = s1.overflowing_add(carry);
        acc[i] = s2;
        carry = u64::from(c1) + u64::from(c2);
    }
    let mut i = NL;
    while carry != 0 && i <= LIMBS {
        let (s, c) = acc[i].overflowing_add(carry);
        acc[i] = s;
        carry = u64::from(c);
        i += 1;
    }
}

/// `⌊t·m / 2^w⌋` for `t, m ≤ 2^w < 2^(64·NL)` (the result is `≤ 2^w`).
fn mul_shift<const NL: usize>(t: &[u64; NL], m: &[u64; NL], w: usize) -> [u64; NL] {
    let mut prod = [0u64; 2 * LIMBS];
    for i in 0..NL {
        if t[i] == 0 {
            continue;
        }
        let mut carry = 0u128;
        for j in 0..NL {
            let cur = u128::from(prod[i + j]) + u128::from(t[i]) * u128::from(m[j]) + carry;
            prod[i + j] = cur as u64;
            carry = cur >> 64;
        }
        let mut k = i + NL;
        while carry != 0 && k < 2 * LIMBS {
            let cur = u128::from(prod[k]) + carry;
            prod[k] = cur as u64;
            carry = cur >> 64;
            k += 1;
        }
    }
    let (ws, bs) = (w / 64, (w % 64) as u32);
    let mut out = [0u64; NL];
    for (i, o) in out.iter_mut().enumerate() {
        let lo = prod[i + ws];
        let hi = prod[i + ws + 1];
        *o = if bs == 0 {
            lo
        } else {
            (lo >> bs) | (hi << (64 - bs))
        };
    }
    out
}

/// `⌊t / n⌋` in place. For `n < 2^32` (every term count in practice) the
/// long division runs on 32-bit half limbs, so each step is a `u64`
/// division (the remainder is below `n`, so `rem·2^32 + half < 2^64`).
fn div_small<const NL: usize>(t: &mut [u64; NL], n: u64) {
    if n < 1 << 32 {
        let mut rem = 0u64;
        for i in (0..NL).rev() {
            let hi = (rem << 32) | (t[i] >> 32);
            let (qh, rh) = (hi / n, hi % n);
            let lo = (rh << 32) | (t[i] & 0xffff_ffff);
            let (ql, rl) = (lo / n, lo % n);
            t[i] = (qh << 32) | ql;
            rem = rl;
        }
        return;
    }
    let mut rem = 0u128;
    for i in (0..NL).rev() {
        let cur = (rem << 64) | u128::from(t[i]);
        t[i] = (cur / u128::from(n)) as u64;
        rem = cur % u128::from(n);
    }
}

fn at_most_one<const NL: usize>(t: &[u64; NL]) -> bool {
    t[0] <= 1 && t[1..].iter().all(|&w| w == 0)
}

/// The four non-negative partial sums `(sin⁺, sin⁻, cos⁺, cos⁻)`, the last
/// term and the number of terms, on `NL = W/64 + 1` limbs (a length known
/// at compile time, so the limb loops are unrolled).
#[allow(clippy::type_complexity)]
fn series<const NL: usize>(
    mag: &Limbs,
    w: usize,
    big_w: u32,
) -> ([[u64; LIMBS + 1]; 4], [u64; NL], u64) {
    let mut m = [0u64; NL];
    m.copy_from_slice(&mag[..NL]);
    let mut t = [0u64; NL];
    t[w / 64] = 1u64 << (w % 64);
    // Non-negative parts: sin = sp − sn, cos = cp − cn.
    let mut acc = [[0u64; LIMBS + 1]; 4];
    let mut n: u64 = 0;
    loop {
        let slot = match n % 4 {
            0 => 2,
            1 => 0,
            2 => 3,
            _ => 1,
        };
        add_into(&mut acc[slot], &t);
        n += 1;
        t = mul_shift(&t, &m, w);
        div_small(&mut t, n);
        if (at_most_one(&t) && n > 2) || n > u64::from(big_w) * 4 + 64 {
            break;
        }
    }
    (acc, t, n)
}

/// The sums of [`super::sin_cos_fixed_sums`], or `None` when `W` or `|R|`
/// is too wide for [`LIMBS`] limbs or `|R| > 2^W` (outside its contract).
pub(super) fn sin_cos_fixed_sums_limbs(r: &IBig, big_w: u32) -> Option<(IBig, IBig, IBig)> {
    let w = big_w as usize;
    let nl = w / 64 + 1;
    if nl >= LIMBS {
        return None;
    }
    let neg = *r < IBig::ZERO;
    let mag = r.unsigned_abs();
    // |R| ≤ 2^W: at most W + 1 bits, and exactly 2^W when it has W + 1.
    let len = mag.bit_len();
    if len > w + 1 || (len == w + 1 && !mag.is_power_of_two()) {
        return None;
    }
    let m = to_limbs(&mag)?;
    let big = |a: &[u64]| IBig::from(from_limbs(a));
    macro_rules! run {
        ($nl:literal) => {{
            let (acc, t, n) = series::<$nl>(&m, w, big_w);
            (acc, big(&t), n)
        }};
    }
    let (acc, last, n) = match nl {
        1 => run!(1),
        2 => run!(2),
        3 => run!(3),
        4 => run!(4),
        5 => run!(5),
        6 => run!(6),
        7 => run!(7),
        8 => run!(8),
        9 => run!(9),
        10 => run!(10),
        11 => run!(11),
        _ => return None,
    };
    let [sp, sn, cp, cn] = acc;
    let mut s = signed_difference(&sp, &sn);
    let c = signed_difference(&cp, &cn);
    let err = IBig::from(2 * n + 2) + last;
    if neg {
        s = -s;
    }
    Some((s, c, err))
}

/// A signed fixed-point value `±mag` on limbs (least significant first).
pub(super) struct Wide {
    /// Negative?
    pub(super) neg: bool,
    /// The magnitude.
    pub(super) mag: [u64; LIMBS + 1],
}

/// `a − b` of two limb naturals, as sign and magnitude limbs.
fn limb_difference(a: &[u64; LIMBS + 1], b: &[u64; LIMBS + 1]) -> Wide {
    let a_less = a.iter().rev().cmp(b.iter().rev()) == std::cmp::Ordering::Less;
    let (big, small) = if a_less { (b, a) } else { (a, b) };
    let mut mag = [0u64; LIMBS + 1];
    let mut borrow = false;
    for i in 0..=LIMBS {
        let (d1, b1) = big[i].overflowing_sub(small[i]);
        let (d2, b2) = d1.overflowing_sub(u64::from(borrow));
        mag[i] = d2;
        borrow = b1 || b2;
    }
    Wide { neg: a_less, mag }
}

/// The sums of [`sin_cos_fixed_sums_limbs`] left on limbs: `S` and `C` as
/// [`Wide`] values and `E` as a `u64` (the same integers), or `None` when
/// [`sin_cos_fixed_sums_limbs`] is `None` or `E` does not fit a `u64`.
pub(super) fn sin_cos_fixed_sums_wide(r: &IBig, big_w: u32) -> Option<(Wide, Wide, u64)> {
    let w = big_w as usize;
    let nl = w / 64 + 1;
    if nl >= LIMBS {
        return None;
    }
    let neg = *r < IBig::ZERO;
    let mag = r.unsigned_abs();
    let len = mag.bit_len();
    if len > w + 1 || (len == w + 1 && !mag.is_power_of_two()) {
        return None;
    }
    let m = to_limbs(&mag)?;
    macro_rules! run {
        ($nl:literal) => {{
            let (acc, t, n) = series::<$nl>(&m, w, big_w);
            if t[1..].iter().any(|&x| x != 0) {
                return None;
            }
            (acc, t[0], n)
        }};
    }
    let (acc, last, n) = match nl {
        1 => run!(1),
        2 => run!(2),
        3 => run!(3),
        4 => run!(4),
        5 => run!(5),
        6 => run!(6),
        7 => run!(7),
        8 => run!(8),
        9 => run!(9),
        10 => run!(10),
        11 => run!(11),
        _ => return None,
    };
    let [sp, sn, cp, cn] = acc;
    let mut s = limb_difference(&sp, &sn);
    let c = limb_difference(&cp, &cn);
    let err = (2 * n + 2).checked_add(last)?;
    if neg {
        s.neg = !s.neg;
    }
    Some((s, c, err))
}
