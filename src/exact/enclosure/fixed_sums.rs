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

/// `acc += t` (`acc` has one limb more than `t` needs).
fn add_into(acc: &mut [u64; LIMBS + 1], t: &Limbs, nl: usize) {
    let mut carry = 0u64;
    for i in 0..nl {
        let (s1, c1) = acc[i].overflowing_add(t[i]);
        let (s2, c2) = s1.overflowing_add(carry);
        acc[i] = s2;
        carry = u64::from(c1) + u64::from(c2);
    }
    let mut i = nl;
    while carry != 0 && i <= LIMBS {
        let (s, c) = acc[i].overflowing_add(carry);
        acc[i] = s;
        carry = u64::from(c);
        i += 1;
    }
}

/// `⌊t·m / 2^w⌋` for `t, m ≤ 2^w` (the result is `≤ 2^w`, `nl` limbs).
fn mul_shift(t: &Limbs, m: &Limbs, nl: usize, w: usize) -> Limbs {
    let mut prod = [0u64; 2 * LIMBS];
    for i in 0..nl {
        if t[i] == 0 {
            continue;
        }
        let mut carry = 0u128;
        for j in 0..nl {
            let cur = u128::from(prod[i + j]) + u128::from(t[i]) * u128::from(m[j]) + carry;
            prod[i + j] = cur as u64;
            carry = cur >> 64;
        }
        let mut k = i + nl;
        while carry != 0 && k < 2 * LIMBS {
            let cur = u128::from(prod[k]) + carry;
            prod[k] = cur as u64;
            carry = cur >> 64;
            k += 1;
        }
    }
    let (ws, bs) = (w / 64, (w % 64) as u32);
    let mut out = [0u64; LIMBS];
    for (i, o) in out.iter_mut().enumerate().take(nl) {
        let lo = prod.get(i + ws).copied().unwrap_or(0);
        let hi = prod.get(i + ws + 1).copied().unwrap_or(0);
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
fn div_small(t: &mut Limbs, nl: usize, n: u64) {
    if n < 1 << 32 {
        let mut rem = 0u64;
        for i in (0..nl).rev() {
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
    for i in (0..nl).rev() {
        let cur = (rem << 64) | u128::from(t[i]);
        t[i] = (cur / u128::from(n)) as u64;
        rem = cur % u128::from(n);
    }
}

fn at_most_one(t: &Limbs, nl: usize) -> bool {
    t[0] <= 1 && t[1..nl].iter().all(|&w| w == 0)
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
    let mut t = [0u64; LIMBS];
    t[w / 64] = 1u64 << (w % 64);
    // Non-negative parts: sin = sp − sn, cos = cp − cn.
    let (mut sp, mut sn, mut cp, mut cn) = (
        [0u64; LIMBS + 1],
        [0u64; LIMBS + 1],
        [0u64; LIMBS + 1],
        [0u64; LIMBS + 1],
    );
    let mut n: u64 = 0;
    loop {
        match n % 4 {
            0 => add_into(&mut cp, &t, nl),
            1 => add_into(&mut sp, &t, nl),
            2 => add_into(&mut cn, &t, nl),
            _ => add_into(&mut sn, &t, nl),
        }
        n += 1;
        t = mul_shift(&t, &m, nl, w);
        div_small(&mut t, nl, n);
        if (at_most_one(&t, nl) && n > 2) || n > u64::from(big_w) * 4 + 64 {
            break;
        }
    }
    let big = |a: &[u64]| IBig::from(from_limbs(a));
    let mut s = big(&sp) - big(&sn);
    let c = big(&cp) - big(&cn);
    let err = IBig::from(2 * n + 2) + big(&t[..nl]);
    if neg {
        s = -s;
    }
    Some((s, c, err))
}
