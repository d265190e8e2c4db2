//! Ordering exact directions ([`ExactDir`]) without a comparison sort over
//! all of them: the candidates of the exact classification (roots of
//! `δ_E = r_I`, edge normals, horizontal-visibility hits) are ordered by a
//! radix sort of rigorous f64 bounds of their slopes, and compared exactly
//! only inside *clusters* — maximal runs whose bounds overlap (near-ties
//! and exact ties).
//!
//! **Same result as `sort_by(ExactDir::cmp)`** (a stable sort): the exact
//! order is (sector, slope); the directions are bucketed by sector (a
//! counting sort, stable), ordered inside a sector by the lower bound of
//! the slope ([`order_total`], stable), and cut into clusters where the
//! next lower bound exceeds every upper bound so far. Two directions in
//! different clusters are then strictly ordered as their clusters are
//! (`a ≤ hi(a) < lo(b) ≤ b`), so sorting each cluster by (exact order,
//! input index) gives exactly the stable comparison sort
//! (`radix_cluster_order_is_the_stable_sort`). Exactly equal directions
//! share their bounds' common point, so they always share a cluster: a
//! coincidence is never split.
//!
//! **Cost**: `O(n)` for the bounds and the radix passes, plus
//! `Σ cᵢ log cᵢ` exact comparisons over the clusters of sizes `cᵢ ≥ 2`
//! (`cᵢ = 1` generically: slope brackets are `2⁻⁴⁰` relative wide, so a
//! cluster is a near-tie or an exact tie). A vertical sector is one
//! cluster without comparisons (all its directions are equal). The
//! degenerate zero direction (no slope off the vertical; never built from
//! a valid part) compares equal to its whole sector, which no bound can
//! express: then the whole input falls back to the comparison sort.

use std::cmp::Ordering;

use super::exact_dir::ExactDir;
use super::sort_f64::order_total;

/// What one ordering cost (work counters and the cluster report).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct OrderWork {
    /// Directions ordered.
    pub(crate) items: u64,
    /// Clusters of two or more directions (near-ties or exact ties).
    pub(crate) clusters: u64,
    /// Directions in those clusters.
    pub(crate) clustered: u64,
    /// The largest cluster.
    pub(crate) largest: u64,
    /// Exact comparisons made (inside clusters, or by the fallback sort).
    pub(crate) comparisons: u64,
    /// Inputs that fell back to the comparison sort (degenerate directions).
    pub(crate) fallbacks: u64,
}

/// The indices of `dirs` in the order of a stable `sort_by(ExactDir::cmp)`
/// (see the module docs), with the work in `work`.
pub(crate) fn stable_exact_order(dirs: &[&ExactDir], work: &mut OrderWork) -> Vec<usize> {
    let n = dirs.len();
    work.items += n as u64;
    let bounds: Option<Vec<(u8, f64, f64)>> = dirs.iter().map(|d| d.order_bounds()).collect();
    let Some(bounds) = bounds else {
        work.fallbacks += 1;
        let mut idx: Vec<usize> = (0..n).collect();
        let mut cmps = 0u64;
        idx.sort_by(|&a, &b| {
            cmps += 1;
            dirs[a].cmp(dirs[b])
        });
        work.comparisons += cmps;
        return idx;
    };
    // Counting sort by sector (stable).
    let mut buckets: [Vec<usize>; 5] = Default::default();
    for (i, b) in bounds.iter().enumerate() {
        buckets[usize::from(b.0.min(4))].push(i);
    }
    let mut out = Vec::with_capacity(n);
    for (sector, bucket) in buckets.iter().enumerate() {
        if bucket.is_empty() {
            continue;
        }
        if sector == 1 || sector == 3 {
            // Every vertical direction of a sector is the same: one cluster,
            // input order.
            note_cluster(bucket.len(), work);
            out.extend_from_slice(bucket);
            continue;
        }
        let los: Vec<f64> = bucket.iter().map(|&i| bounds[i].1).collect();
        let order = order_total(&los);
        let mut k = 0;
        while k < order.len() {
            let first = bucket[order[k] as usize];
            let mut reach = bounds[first].2;
            let mut end = k + 1;
            while end < order.len() {
                let i = bucket[order[end] as usize];
                // Not strictly above every upper bound so far: overlapping.
                if bounds[i].1 > reach {
                    break;
                }
                if bounds[i].2 > reach || bounds[i].2.is_nan() {
                    reach = bounds[i].2;
                }
                end += 1;
            }
            let start = out.len();
            out.extend(order[k..end].iter().map(|&o| bucket[o as usize]));
            if end - k > 1 {
                note_cluster(end - k, work);
                let mut cmps = 0u64;
                out[start..].sort_by(|&a, &b| {
                    cmps += 1;
                    dirs[a].cmp(dirs[b]).then(a.cmp(&b))
                });
                work.comparisons += cmps;
            }
            k = end;
        }
    }
    out
}

fn note_cluster(size: usize, work: &mut OrderWork) {
    if size > 1 {
        work.clusters += 1;
        work.clustered += size as u64;
        work.largest = work.largest.max(size as u64);
    }
}

/// Sort `items` by the exact angle of their kernel direction, as a stable
/// `sort_by(cmp_angle)` would — in `O(n)` comparisons when the input is
/// already in strictly increasing *cyclic* order (the normals and vertex
/// directions of a convex polygon around an interior origin): then the
/// sorted sequence is the rotation that starts at the one descent. Any
/// other input (an exact tie, more than one descent) is sorted by the
/// comparison sort, so the result is always the stable sort's.
pub(crate) fn sort_cyclic_by_angle<T>(items: &mut [T], dir: impl Fn(&T) -> &crate::exact::Dir) {
    let n = items.len();
    if n < 2 {
        return;
    }
    let mut descent = None;
    let mut strictly_cyclic = true;
    for k in 0..n {
        match dir(&items[k]).cmp_angle(dir(&items[(k + 1) % n])) {
            Ordering::Less => {}
            Ordering::Greater if descent.is_none() => descent = Some((k + 1) % n),
            _ => {
                strictly_cyclic = false;
                break;
            }
        }
    }
    match (strictly_cyclic, descent) {
        (true, Some(d)) => items.rotate_left(d),
        _ => items.sort_by(|a, b| dir(a).cmp_angle(dir(b))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Dir, Rational};
    use proptest::prelude::*;

    /// Directions with many exact ties and near-ties: rational slopes from a
    /// small set, roots of random small forms, and the vertical axes.
    fn dirs() -> impl Strategy<Value = Vec<ExactDir>> {
        proptest::collection::vec((-6i64..7, 1i64..4, 0u8..4, -3i64..4), 0..80).prop_map(|v| {
            let mut out = Vec::new();
            for (a, b, kind, c) in v {
                match kind {
                    0 => {
                        let (x, y) = (Rational::from_int(b), Rational::from_int(a));
                        out.extend(ExactDir::from_vector(&x, &y));
                    }
                    1 => {
                        let (x, y) = (Rational::from_int(-b), Rational::from_int(a));
                        out.extend(ExactDir::from_vector(&x, &y));
                    }
                    2 => {
                        let f = ExactDir::roots_of_form(
                            &Rational::from_int(a),
                            &Rational::from_int(c),
                            &Rational::from_int(-b),
                        );
                        out.extend(f.into_iter().flatten());
                    }
                    _ => {
                        let y = Rational::from_int(if a < 0 { -1 } else { 1 });
                        out.extend(ExactDir::from_vector(&Rational::ZERO, &y));
                    }
                }
            }
            out
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// The radix + cluster order is the stable comparison sort's, index
        /// for index (ties keep input order), and exact ties share a cluster.
        #[test]
        fn radix_cluster_order_is_the_stable_sort(d in dirs()) {
            let refs: Vec<&ExactDir> = d.iter().collect();
            let mut w = OrderWork::default();
            let got = stable_exact_order(&refs, &mut w);
            let mut want: Vec<usize> = (0..d.len()).collect();
            want.sort_by(|&a, &b| d[a].cmp(&d[b]));
            prop_assert_eq!(got, want);
            prop_assert_eq!(w.fallbacks, 0);
        }

        /// The cyclic rotation gives the stable sort of the directions.
        #[test]
        fn cyclic_rotation_is_the_stable_angle_sort(
            v in proptest::collection::vec((-5i64..6, -5i64..6), 0..30),
            rot in 0usize..30,
        ) {
            let mut items: Vec<(Dir, usize)> = v
                .iter()
                .enumerate()
                .filter_map(|(i, &(x, y))| Some((Dir::from_ints(x, y)?, i)))
                .collect();
            // Sometimes an already cyclic sequence (sorted then rotated).
            if rot % 2 == 0 {
                items.sort_by(|a, b| a.0.cmp_angle(&b.0));
                items.dedup_by(|a, b| a.0.cmp_angle(&b.0) == Ordering::Equal);
                if !items.is_empty() {
                    let r = rot % items.len();
                    items.rotate_left(r);
                }
            }
            let mut want = items.clone();
            want.sort_by(|a, b| a.0.cmp_angle(&b.0));
            sort_cyclic_by_angle(&mut items, |t| &t.0);
            let ids = |x: &[(Dir, usize)]| x.iter().map(|t| t.1).collect::<Vec<_>>();
            prop_assert_eq!(ids(&items), ids(&want));
        }
    }

    #[test]
    fn generic_directions_form_no_cluster() {
        let d: Vec<ExactDir> = (0..500)
            .filter_map(|k| ExactDir::rational_near(k as f64 * 0.0125 + 0.001, 30))
            .map(|d| ExactDir::from_dir(&d))
            .collect();
        let refs: Vec<&ExactDir> = d.iter().collect();
        let mut w = OrderWork::default();
        let got = stable_exact_order(&refs, &mut w);
        let mut want: Vec<usize> = (0..d.len()).collect();
        want.sort_by(|&a, &b| d[a].cmp(&d[b]));
        assert_eq!(got, want);
        assert_eq!((w.clusters, w.comparisons), (0, 0), "{w:?}");
    }
}
