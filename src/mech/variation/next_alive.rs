//! Deletions with successor and predecessor queries on `0..n` — "the first
//! element `≥ i` (or `≤ i`) not yet deleted" — in `O(n + m)` total for `m`
//! operations (word-RAM, words of 64 bits, `n < 2⁶⁴`): the structure behind
//! the offline level searches of [`super::level_batch`].
//!
//! **Layout** (the micro/macro split of Gabow and Tarjan's linear-time
//! special case of union–find, *J. Comput. Syst. Sci.* 30, 1985):
//!
//! * *micro*: one 64-bit word per block of 64 elements, bit set = alive; a
//!   query inside its own block is a mask and a `trailing_zeros` /
//!   `leading_zeros`, `O(1)`;
//! * *macro*: two union–find forests over the `N = ⌈n/64⌉` blocks (one for
//!   successors, one for predecessors). A block whose last element is
//!   deleted is united with its right (left) neighbour's set; every set is a
//!   run of consecutive blocks of which only the last (first) is non-empty,
//!   and its root records that block. A query that leaves its own block
//!   asks the forest for the set of the next block: one `find`.
//!
//! **Why linear.** Union by rank with path halving costs `O(m′ α(m′, N))`
//! for `m′` operations on `N` elements (Tarjan 1975; Tarjan & van Leeuwen
//! 1984), where `α(m′, N) = min{i ≥ 1 : A(i, ⌊m′/N⌋) > log₂ N}`. The bound
//! holds for any sequence, so pad the `m′ ≤ 2m + 2N` forest operations with
//! unused finds up to `m″ = max(m′, 64N)`: then `⌊m″/N⌋ ≥ 64` and
//! `A(1, 64) = 2⁶⁴ > log₂ N`, so `α = 1` and the forest work is
//! `O(m″) = O(m + n)`. The micro work is `O(1)` per operation. (Blocks of
//! `w ≥ log₂ n` bits are the whole trick: the forest has so few elements per
//! operation that its inverse-Ackermann factor is a constant.)

/// The union–find forest over blocks, with each root's recorded block.
#[derive(Clone, Debug)]
struct BlockForest {
    parent: Vec<u32>,
    rank: Vec<u8>,
    /// Per root: the non-empty block (or the sentinel) its run ends at.
    target: Vec<u32>,
}

impl BlockForest {
    fn new(len: usize) -> BlockForest {
        BlockForest {
            parent: (0..len as u32).collect(),
            rank: vec![0; len],
            target: (0..len as u32).collect(),
        }
    }

    /// The root of `x`'s set (path halving), counting the hops in `steps`.
    fn find(&mut self, mut x: u32, steps: &mut u64) -> u32 {
        loop {
            let p = self.parent[x as usize];
            if p == x {
                return x;
            }
            let g = self.parent[p as usize];
            self.parent[x as usize] = g;
            x = g;
            *steps += 1;
        }
    }

    /// Unite the sets of `a` and `b`; the new root records `b`'s target.
    fn unite(&mut self, a: u32, b: u32, steps: &mut u64) {
        let (ra, rb) = (self.find(a, steps), self.find(b, steps));
        if ra == rb {
            return;
        }
        let t = self.target[rb as usize];
        let (lo, hi) = if self.rank[ra as usize] < self.rank[rb as usize] {
            (ra, rb)
        } else {
            (rb, ra)
        };
        self.parent[lo as usize] = hi;
        if self.rank[lo as usize] == self.rank[hi as usize] {
            self.rank[hi as usize] += 1;
        }
        self.target[hi as usize] = t;
    }

    /// The block recorded for `x`'s set.
    fn target_of(&mut self, x: u32, steps: &mut u64) -> u32 {
        let r = self.find(x, steps);
        self.target[r as usize]
    }
}

/// The alive elements of `0..n` under deletions (see the module doc).
#[derive(Clone, Debug)]
pub(crate) struct NextAlive {
    n: usize,
    /// Bit `i % 64` of word `i / 64`: element `i` alive.
    words: Vec<u64>,
    /// Successor forest: element `b` is block `b`, element `N` a sentinel
    /// that never empties ("no successor").
    succ: BlockForest,
    /// Predecessor forest: element `b + 1` is block `b`, element `0` the
    /// sentinel ("no predecessor").
    pred: BlockForest,
    /// Forest hops so far (work counter for the linearity tests).
    steps: u64,
}

impl NextAlive {
    /// All of `0..n` alive. Panics only if `n ≥ 2³²·64` (not reachable:
    /// four turns of a part's pieces).
    pub(crate) fn new(n: usize) -> NextAlive {
        let blocks = n.div_ceil(64);
        assert!(blocks < u32::MAX as usize, "NextAlive: n = {n} too large");
        let mut words = vec![u64::MAX; blocks];
        if !n.is_multiple_of(64) {
            // The tail bits past n are not elements.
            words[blocks - 1] = (1u64 << (n % 64)) - 1;
        }
        NextAlive {
            n,
            words,
            succ: BlockForest::new(blocks + 1),
            pred: BlockForest::new(blocks + 1),
            steps: 0,
        }
    }

    /// Number of elements (alive or not).
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.n
    }

    /// Forest hops so far (path-halving steps; the micro work is `O(1)` per
    /// call on top).
    pub(crate) fn steps(&self) -> u64 {
        self.steps
    }

    /// Whether `i` is alive (`false` outside `0..n`).
    #[cfg(test)]
    pub(crate) fn is_alive(&self, i: usize) -> bool {
        i < self.n && self.words[i / 64] >> (i % 64) & 1 == 1
    }

    /// Delete `i` (no-op if already deleted or outside `0..n`).
    pub(crate) fn delete(&mut self, i: usize) {
        if i >= self.n {
            return;
        }
        let (w, bit) = (i / 64, 1u64 << (i % 64));
        if self.words[w] & bit == 0 {
            return;
        }
        self.words[w] &= !bit;
        if self.words[w] == 0 {
            let b = w as u32;
            self.succ.unite(b, b + 1, &mut self.steps);
            self.pred.unite(b + 1, b, &mut self.steps);
        }
    }

    /// The smallest alive element `≥ i`, if any.
    pub(crate) fn next(&mut self, i: usize) -> Option<usize> {
        if i >= self.n {
            return None;
        }
        let w = i / 64;
        let m = self.words[w] & (u64::MAX << (i % 64));
        if m != 0 {
            return Some(w * 64 + m.trailing_zeros() as usize);
        }
        let b = self.succ.target_of(w as u32 + 1, &mut self.steps) as usize;
        (b < self.words.len()).then(|| b * 64 + self.words[b].trailing_zeros() as usize)
    }

    /// The largest alive element `≤ i` (`i` clamped to `n − 1`), if any.
    pub(crate) fn prev(&mut self, i: usize) -> Option<usize> {
        if self.n == 0 {
            return None;
        }
        let i = i.min(self.n - 1);
        let w = i / 64;
        let keep = if i % 64 == 63 {
            u64::MAX
        } else {
            (1u64 << (i % 64 + 1)) - 1
        };
        let m = self.words[w] & keep;
        if m != 0 {
            return Some(w * 64 + 63 - m.leading_zeros() as usize);
        }
        // Block w − 1 is forest element w; element 0 is the sentinel.
        let e = self.pred.target_of(w as u32, &mut self.steps) as usize;
        (e > 0).then(|| {
            let b = e - 1;
            b * 64 + 63 - self.words[b].leading_zeros() as usize
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::collections::BTreeSet;

    /// One operation of a generated sequence.
    #[derive(Clone, Debug)]
    enum Op {
        Delete(usize),
        Next(usize),
        Prev(usize),
    }

    fn op(n: usize) -> impl Strategy<Value = Op> {
        let k = n + 3;
        prop_oneof![
            3 => (0..k).prop_map(Op::Delete),
            2 => (0..k).prop_map(Op::Next),
            2 => (0..k).prop_map(Op::Prev),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Every answer equals the ordered-set oracle's, on sizes around the
        /// 64-bit block boundaries and on dense deletion runs.
        #[test]
        fn next_alive_matches_an_ordered_set(
            (n, ops) in (0usize..400).prop_flat_map(|n| (Just(n), proptest::collection::vec(op(n), 0..600)))
        ) {
            let mut s = NextAlive::new(n);
            let mut oracle: BTreeSet<usize> = (0..n).collect();
            for o in ops {
                match o {
                    Op::Delete(i) => {
                        s.delete(i);
                        oracle.remove(&i);
                    }
                    Op::Next(i) => {
                        prop_assert_eq!(s.next(i), oracle.range(i..).next().copied(), "next({})", i);
                    }
                    Op::Prev(i) => {
                        prop_assert_eq!(s.prev(i), oracle.range(..=i).next_back().copied(), "prev({})", i);
                    }
                }
            }
            for i in 0..n + 2 {
                prop_assert_eq!(s.is_alive(i), oracle.contains(&i));
            }
        }
    }

    #[test]
    fn empty_and_full_deletion_have_no_neighbours() {
        let mut e = NextAlive::new(0);
        assert_eq!((e.next(0), e.prev(0), e.len()), (None, None, 0));
        let n = 64 * 5 + 7;
        let mut s = NextAlive::new(n);
        assert_eq!((s.next(0), s.prev(usize::MAX)), (Some(0), Some(n - 1)));
        for i in (0..n).rev() {
            s.delete(i);
        }
        assert_eq!((s.next(0), s.prev(n - 1)), (None, None));
    }

    /// The forest work stays linear when every query crosses many emptied
    /// blocks (the case path compression exists for): `n` deletions of a
    /// long prefix and `n` successor queries from its start cost `O(n)` hops.
    #[test]
    fn forest_work_is_linear_on_long_empty_runs() {
        for n in [1usize << 12, 1 << 16] {
            let mut s = NextAlive::new(n);
            for i in 0..n - 1 {
                s.delete(i);
                assert_eq!(s.next(0), Some(i + 1));
                assert_eq!(s.prev(n - 1), Some(n - 1));
            }
            assert!(s.steps() <= 8 * n as u64, "n = {n}: {} hops", s.steps());
        }
    }
}
