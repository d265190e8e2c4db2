//! [`super::sin_cos_fixed_sums`] on fixed-size arrays of `u64` limbs: the
//! same integer recurrence `tₙ = ⌊⌊tₙ₋₁·|R| / 2^W⌋ / n⌋` and the same
//! stopping rule, so the same integers `(S, C, E)`, without a heap
//! allocation per operation. `tests.rs` compares it with the big-integer
//! version on generated arguments.

use dashu::base::UnsignedAbs;
use dashu::integer::{IBig, UBig};

/// Largest number of limbs handled (`W < 64·LIMBS`); wider sums return `None`.
const LIMBS: usize = 12;

type Limbs = [u64; LIMBS];

fn to_limbs(u: &UBig) -> Option<Limbs> {
    let bytes = u.to_le_bytes();
    if bytes.len() > 8 * LIMBS {
        return None;
    }
    let mut out = [0u64; LIMBS];
    for (i, chunk) in bytes.chunks(8).enumerate() {
        let mut b = [0u8; 8];
        b[..chunk.len()].copy_from_slice(chunk);
        out[i] = u64::from_le_bytes(b);
    }
    Some(out)
}

fn from_limbs(a: &[u64]) -> UBig {
    let bytes: Vec<u8> = a.iter().flat_map(|w| w.to_le_bytes()).collect();
    UBig::from_le_bytes(&bytes)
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
    let mag = r.clone().unsigned_abs();
    if mag > (UBig::ONE << w) {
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
    let mut s = big(&sp) - big(&sn);
    let c = big(&cp) - big(&cn);
    let err = IBig::from(2 * n + 2) + last;
    if neg {
        s = -s;
    }
    Some((s, c, err))
}
