//! SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number
//! generators", OOPSLA 2014; the constants of Vigna's reference `splitmix64.c`):
//! the one seeded generator behind every generated instance — claims,
//! property tests, tables and benchmarks — so each is reproducible from its
//! seed alone.
//!
//! The helpers draw in fixed ways that the committed artifacts depend on:
//! [`SplitMix64::int`] always takes one draw, [`SplitMix64::int_in`] takes
//! none when the range is a single value (the claims generator's stream,
//! kept so `proofs/` stays byte-identical); do not change either.

/// The generator state (the seed is the initial state).
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` (the top 53 bits of one draw).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in the unit disk (rejection from the square, two draws per try).
    pub fn in_unit_disk(&mut self) -> (f64, f64) {
        loop {
            let x = 2.0 * self.unit() - 1.0;
            let y = 2.0 * self.unit() - 1.0;
            if x * x + y * y <= 1.0 {
                return (x, y);
            }
        }
    }

    /// An integer in `lo..=hi`: `lo + next_u64() mod (hi − lo + 1)` (the
    /// modulo bias is irrelevant for instance generation). Always takes
    /// exactly one draw, also when `hi ≤ lo` (then it is `lo`), so a stream
    /// does not depend on the ranges asked.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        let r = self.next_u64();
        if hi <= lo {
            return lo;
        }
        match hi.abs_diff(lo).checked_add(1) {
            Some(n) => lo.wrapping_add((r % n) as i64),
            None => r as i64, // the range is all of i64
        }
    }

    /// Uniform in `0..n` (`0`, and no draw, when `n == 0`).
    pub fn below(&mut self, n: u64) -> u64 {
        if n == 0 { 0 } else { self.next_u64() % n }
    }

    /// An integer in `lo..=hi` as [`Self::int`], but taking **no** draw when
    /// `hi ≤ lo` (then it is `lo`): the claims generator's stream.
    pub fn int_in(&mut self, lo: i64, hi: i64) -> i64 {
        if hi <= lo {
            return lo;
        }
        lo + self.below((hi - lo + 1) as u64) as i64
    }
}

#[cfg(test)]
mod tests {
    use super::SplitMix64;

    /// The first outputs of Vigna's reference `splitmix64.c` from seed 0
    /// (any change to the constants or the mixing breaks every stream).
    #[test]
    fn outputs_match_the_reference_splitmix64() {
        let mut g = SplitMix64::new(0);
        assert_eq!(g.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(g.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(g.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn int_is_lo_plus_one_draw_modulo_the_range_size() {
        let (mut a, mut b) = (SplitMix64::new(7), SplitMix64::new(7));
        for (lo, hi) in [(-20, 20), (0, 7), (-256, 256), (5, 5), (3, 1)] {
            let r = b.next_u64();
            let want = if hi <= lo {
                lo
            } else {
                lo + (r % ((hi - lo + 1) as u64)) as i64
            };
            assert_eq!(a.int(lo, hi), want, "int({lo}, {hi})");
        }
        for _ in 0..100 {
            let x = a.int(i64::MIN, i64::MAX);
            assert_eq!(x, b.next_u64() as i64);
        }
    }

    #[test]
    fn int_in_takes_no_draw_on_a_single_value() {
        let (mut a, mut b) = (SplitMix64::new(11), SplitMix64::new(11));
        assert_eq!(a.int_in(4, 4), 4);
        assert_eq!(a.int_in(9, 2), 9);
        assert_eq!(a.int_in(-3, 3), -3 + (b.next_u64() % 7) as i64);
        assert_eq!(a.next_u64(), b.next_u64());
    }

    #[test]
    fn unit_is_in_the_half_open_interval_and_disk_points_inside() {
        let mut g = SplitMix64::new(3);
        for _ in 0..1000 {
            let u = g.unit();
            assert!((0.0..1.0).contains(&u));
            let (x, y) = g.in_unit_disk();
            assert!(x * x + y * y <= 1.0);
        }
    }
}
