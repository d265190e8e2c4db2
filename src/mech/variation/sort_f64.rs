//! Sorting the f64 candidate angles of the classification in `O(n)`: an
//! LSD radix sort (8-bit digits) on the `u64` image of `f64::total_cmp`'s
//! order, replacing the comparison sorts (`O(n log n)`) that ordered the
//! horizontal-visibility hits and the roots of `δ_E = r_I`.
//!
//! **Same output as `sort_by(f64::total_cmp)`, bit for bit**: the key map
//! below is strictly increasing in `total_cmp` order and invertible, and
//! two `total_cmp`-equal values have the same bits, so stability or not,
//! the sorted sequence is the same (`radix_sort_is_the_total_cmp_sort`).
//!
//! Cost: one histogram pass over the keys for all eight digits, then one
//! scatter pass per digit that is not the same for every key (angles in
//! `[0, 2π)` share their sign and most exponent bits, so usually six of
//! the eight), each `O(n + 256)`: `O(n)` with a constant independent of
//! `n` (word-RAM model; a comparison sort needs `Ω(n log n)` comparisons).
//! Below [`SMALL`] values the standard comparison sort is used (a bounded
//! size, so `O(1)` work; same result).

/// Sizes up to this use `sort_unstable_by(f64::total_cmp)` (the radix
/// passes' 256-entry histograms would dominate).
const SMALL: usize = 64;

/// The order-preserving key of `f64::total_cmp`: flip every bit of a
/// negative value, only the sign bit of a positive one.
fn key(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 1 { !b } else { b | (1 << 63) }
}

/// The inverse of [`key`].
fn unkey(k: u64) -> f64 {
    f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k })
}

/// Sort `v` ascending in `f64::total_cmp` order, in `O(n)`.
pub(crate) fn sort_total(v: &mut [f64]) {
    if v.len() <= SMALL {
        v.sort_unstable_by(f64::total_cmp);
        return;
    }
    let keys = v.iter().map(|&x| key(x)).collect();
    let (keys, _) = radix_passes(keys, vec![(); v.len()]);
    for (x, k) in v.iter_mut().zip(keys) {
        *x = unkey(k);
    }
}

/// The indices of `v` in ascending `f64::total_cmp` order of their values,
/// equal values in index order (a stable sort), in `O(n)`: the same LSD
/// radix passes as [`sort_total`], carrying the indices. Used by the
/// offline level searches (`level_batch.rs`) to order pieces and queries
/// by level.
pub(crate) fn order_total(v: &[f64]) -> Vec<u32> {
    let n = v.len();
    let mut idx: Vec<u32> = (0..n as u32).collect();
    if n <= SMALL {
        idx.sort_by(|&a, &b| v[a as usize].total_cmp(&v[b as usize]));
        return idx;
    }
    radix_passes(v.iter().map(|&x| key(x)).collect(), idx).1
}

/// The stable LSD radix sort (8-bit digits) of `keys`, moving `payload[i]`
/// with `keys[i]` (`()` when only the keys matter).
fn radix_passes<P: Copy + Default>(mut keys: Vec<u64>, mut payload: Vec<P>) -> (Vec<u64>, Vec<P>) {
    let n = keys.len();
    let mut hist = [[0usize; 256]; 8];
    for &k in &keys {
        for (d, h) in hist.iter_mut().enumerate() {
            h[((k >> (8 * d)) & 0xFF) as usize] += 1;
        }
    }
    let (mut kbuf, mut pbuf) = (vec![0u64; n], vec![P::default(); n]);
    for (d, h) in hist.iter().enumerate() {
        if h.contains(&n) {
            // Every key has this digit: the pass would not move anything.
            continue;
        }
        let mut at = [0usize; 256];
        let mut sum = 0;
        for (a, &c) in at.iter_mut().zip(h.iter()) {
            *a = sum;
            sum += c;
        }
        for (&k, &p) in keys.iter().zip(payload.iter()) {
            let b = ((k >> (8 * d)) & 0xFF) as usize;
            kbuf[at[b]] = k;
            pbuf[at[b]] = p;
            at[b] += 1;
        }
        std::mem::swap(&mut keys, &mut kbuf);
        std::mem::swap(&mut payload, &mut pbuf);
    }
    (keys, payload)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Angles in `[0, 2π)` (the classification's use) with a third of them
    /// repeated, arbitrary bit patterns (NaNs, infinities, huge and negative
    /// values), both signed zeros (`+0` twice, for stability), the
    /// infinities and the smallest normal.
    fn values() -> impl Strategy<Value = Vec<f64>> {
        (
            proptest::collection::vec(0.0f64..std::f64::consts::TAU, 0..600),
            proptest::collection::vec(any::<u64>(), 0..300),
            0usize..5,
        )
            .prop_map(|(angles, raw, dup)| {
                let mut v = angles.clone();
                for _ in 0..dup {
                    v.extend_from_slice(&angles[..angles.len() / 3]);
                }
                v.extend(raw.iter().map(|&b| f64::from_bits(b)));
                v.extend([
                    0.0,
                    -0.0,
                    0.0,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::MIN_POSITIVE,
                ]);
                v
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        /// The radix sort gives the comparison sort's sequence bit for bit:
        /// angles in `[0, 2π)` (the classification's use), repeated values,
        /// signed zeros, negative and huge values, NaNs and infinities.
        #[test]
        fn radix_sort_is_the_total_cmp_sort(mut v in values()) {
            let mut want = v.clone();
            want.sort_by(f64::total_cmp);
            sort_total(&mut v);
            prop_assert_eq!(
                v.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                want.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
        }

        /// The index order is the stable `total_cmp` sort of the indices.
        #[test]
        fn radix_order_is_the_stable_total_cmp_order(v in values()) {
            let mut want: Vec<u32> = (0..v.len() as u32).collect();
            want.sort_by(|&a, &b| v[a as usize].total_cmp(&v[b as usize]));
            prop_assert_eq!(order_total(&v), want);
        }
    }

    #[test]
    fn key_is_strictly_increasing_in_total_cmp_order_and_invertible() {
        let xs = [
            f64::NEG_INFINITY,
            -1e300,
            -1.0,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            1.0,
            std::f64::consts::TAU,
            f64::INFINITY,
        ];
        for w in xs.windows(2) {
            assert!(key(w[0]) < key(w[1]), "{} {}", w[0], w[1]);
        }
        for x in xs {
            assert_eq!(unkey(key(x)).to_bits(), x.to_bits());
        }
    }
}
