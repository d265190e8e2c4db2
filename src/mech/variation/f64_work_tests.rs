//! Deterministic work counts of the f64 classification and push bounds
//! (the counters of `piece_table::work`, test builds only): every term —
//! solver calls, scans, pieces walked, leaf steps, level-tree queries and
//! nodes (small-`n` path only), and the offline level searches' deletions,
//! lookups, union–find hops and runs — is bounded by `c·n` on generated
//! parts and grows at most ×1.2 per vertex from n = 1 024 to 16 384 on the
//! bench rings, so a change that makes one of them super-linear (a scan
//! walking `O(n)` pieces, a per-gap search, a tree search per scan, …)
//! fails here. Above the small-`n` cut the construction asks the level
//! tree nothing (asserted). The per-vertex counts are printed
//! (`-- --nocapture`).

use super::piece_table::{TREE_NODES_PER_PIECE, work};
use super::{GenParams, PushBoundsF64, ZoneF64, generate_toleranced};

use super::f64_oracle_tests::orient_rings;

/// Per-vertex bound on each counter on any part: the structure gives
/// `≤ 7n` gaps (`2|P_I| + 3|P_E|` ray hits and edge normals, `≤ 2` roots of
/// `δ_E = r_I` per merged breakpoint) with `≤ 4` scans each plus `≤ 4n` ray
/// scans, each walking `O(1)` pieces and `≤ 12` linear leaves per leaf
/// search; each of the four batches (rays, `r_I`, `r_E`, `B_U(θ_m)`) deletes
/// each of its table's `4·pieces` leaves at most once per sweep (two sweeps
/// per run); the measured maxima are far below (printed by the tests).
const PER_VERTEX: f64 = 64.0;

/// On the bench rings, a linear counter's count per vertex at n = 16 384
/// is at most this factor times its count per vertex at n = 1 024. An
/// `n log₂ n` counter would grow by `14/10 = 1.4`.
const GROWTH: f64 = 1.2;

/// **Known super-linear counters** (documented, not skipped): none. Until
/// the scans were batched the level tree's finger-search nodes were here —
/// on the smooth bench rings a hit is a fixed *angle*, so `Θ(n)` pieces,
/// away, and the finger search cost `Θ(log n)` nodes: 5.6, 10.8, 22.3, 36.6
/// nodes per vertex at n = 256, 1 024, 4 096, 16 384. The batched route
/// (`scan_batch.rs`) asks the tree nothing above the small-`n` cut (its
/// offline deletions and lookups are linear and counted instead). A counter
/// put here must still grow (the test asserts it).
const KNOWN_SUPERLINEAR: [usize; 0] = [];

/// The counters whose per-vertex count on the bench rings must not grow by
/// more than [`GROWTH`]. The others are bounded per operation of these
/// (asserted next to it): leaf steps `≤ 12` per piece walked, batch lookups
/// `≤ 1` per piece walked (one per far leaf search), union–find hops
/// `≤ 2` per lookup plus one per 8 deletions (measured `< 1` per lookup;
/// the amortised bound of `next_alive.rs`); tree queries and nodes are 0.
/// Those three grow per vertex on the bench rings because the share of
/// scans whose next root is beyond the 12-leaf window grows with `n`
/// (17 %, 27 %, 47 %, 70 % of the scans at n = 256 … 16 384) — towards
/// at most one far search per piece walked, a constant.
const GROWTH_TESTED: [usize; 4] = [
    work::SOLVES,
    work::SCANS,
    work::PIECES,
    work::BATCH_DELETIONS,
];

/// Batch runs per construction: one per batch (rays, `r_I`, `r_E`,
/// `B_U(θ_m)` / `B_L(θ_m)`) when no scan needs a second round.
const RUNS: u64 = 4;

/// Names for the messages, in counter order.
const NAMES: [&str; work::N] = [
    "solves",
    "scans",
    "pieces",
    "leaf steps",
    "tree queries",
    "tree nodes",
    "batch deletions",
    "batch lookups",
    "batch hops",
    "batch runs",
];

/// The counters of building `PushBoundsF64` (classification included).
fn counts(z: ZoneF64) -> [u64; work::N] {
    work::take();
    let pb = PushBoundsF64::new(z);
    std::hint::black_box(&pb);
    work::take()
}

fn check_linear(n: usize, c: &[u64; work::N], what: &str) -> Result<(), String> {
    let lim = PER_VERTEX * n as f64 + 64.0;
    for (&k, name) in c.iter().zip(NAMES) {
        if k as f64 > lim {
            return Err(format!(
                "{what}: {name} = {k} > {lim} (n = {n}, {:.2} per vertex)",
                k as f64 / n as f64
            ));
        }
    }
    if c[work::BATCH_RUNS] > RUNS {
        return Err(format!(
            "{what}: {} batch runs (a scan needed another round)",
            c[work::BATCH_RUNS]
        ));
    }
    Ok(())
}

fn per_vertex(n: usize, c: &[u64; work::N]) -> String {
    NAMES
        .iter()
        .zip(c)
        .map(|(name, &k)| format!("{name} {:.2}", k as f64 / n as f64))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The tree's share of the construction as the budget allows it: at most
/// [`TREE_NODES_PER_PIECE`] nodes per piece per batch, four batches over
/// tables of at most `n` pieces each — a linear bound whatever the hits.
fn tree_nodes_within_budget(n: usize, c: &[u64; work::N]) -> Result<(), String> {
    let lim = (4 * TREE_NODES_PER_PIECE * n) as u64;
    if c[work::TREE_NODES] > lim {
        return Err(format!(
            "n = {n}: tree nodes {} > budget {lim}",
            c[work::TREE_NODES]
        ));
    }
    Ok(())
}

/// The bench part (`benches/support/orient_rings.rs`) at n = 256 … 16 384,
/// on the offline route (every table forced to its batch, tree budget 0:
/// n = 256 is below the small-`n` cut): every linear counter within `c·n`;
/// the per-vertex counts printed, with the ratio between consecutive sizes
/// (4× n). The natural route (the tree within its budget, the offline
/// batch beyond) is checked against the budget's linear bound.
#[test]
fn f64_push_bounds_work_is_linear_in_n_on_the_bench_rings() {
    let sizes = [256usize, 1024, 4096, 16384];
    let all: Vec<[u64; work::N]> = sizes
        .iter()
        .map(|&n| {
            let (i, o) = orient_rings::orient_rings(n);
            let z = ZoneF64::from_rings(i, o);
            let natural = counts(z.clone());
            eprintln!(
                "n = {n}: natural route, per vertex {}",
                per_vertex(n, &natural)
            );
            check_linear(n, &natural, "bench rings, natural").unwrap_or_else(|m| panic!("{m}"));
            tree_nodes_within_budget(n, &natural).unwrap_or_else(|m| panic!("{m}"));
            let c = counts(z.with_forced_batches());
            eprintln!("n = {n}: offline route, per vertex {}", per_vertex(n, &c));
            c
        })
        .collect();
    for (n, c) in sizes.iter().zip(&all) {
        check_linear(*n, c, "bench rings").unwrap_or_else(|m| panic!("{m}"));
    }
    let (small, big) = ((1024.0, &all[1]), (16384.0, &all[3]));
    for (i, ((&ks, &kb), name)) in small.1.iter().zip(big.1).zip(NAMES).enumerate() {
        let (a, b) = (ks as f64 / small.0, kb as f64 / big.0);
        if KNOWN_SUPERLINEAR.contains(&i) {
            assert!(
                b > GROWTH * a,
                "{name} ({a:.3} → {b:.3} per vertex) is no longer super-linear: \
                 move it out of KNOWN_SUPERLINEAR"
            );
        } else if GROWTH_TESTED.contains(&i) {
            assert!(
                b <= GROWTH * a + 0.05,
                "{name}: {a:.3} per vertex at n = 1024, {b:.3} at n = 16384 (> ×{GROWTH})"
            );
        }
    }
    // The offline route never asks the level tree, and from n = 1024 (a
    // far scan in every batch) it makes one run per batch.
    for (n, c) in sizes.iter().zip(&all) {
        assert_eq!(c[work::TREE_QUERIES], 0, "n = {n}: tree queries {c:?}");
        assert_eq!(c[work::TREE_NODES], 0, "n = {n}: tree nodes {c:?}");
        if *n >= 1024 {
            assert_eq!(c[work::BATCH_RUNS], RUNS, "n = {n}: batch runs {c:?}");
        }
    }
    // Per leaf search: at most 12 linear leaves and at most one batch
    // lookup, and a walk makes at most one leaf search per piece it stands
    // on — linear whatever the geometry.
    for (n, c) in sizes.iter().zip(&all) {
        let p = c[work::PIECES];
        assert!(c[work::LEAF_STEPS] <= 12 * p, "n = {n}: leaf steps {c:?}");
        assert!(c[work::BATCH_LOOKUPS] <= p, "n = {n}: batch lookups {c:?}");
        let ops = 2 * c[work::BATCH_LOOKUPS] + c[work::BATCH_DELETIONS] / 8;
        assert!(c[work::BATCH_HOPS] <= ops, "n = {n}: batch hops {c:?}");
    }
}

/// Generated toleranced parts (random convex rings, thin zones): the
/// linear counters within `c·n` for every part.
#[test]
fn f64_push_bounds_work_is_linear_in_n_on_generated_parts() {
    let mut checked = 0;
    for seed in 0..60u64 {
        let thin = seed.is_multiple_of(2);
        let ni = [8usize, 40, 200, 900][(seed % 4) as usize];
        let p = GenParams {
            inner_vertices: ni,
            outer_vertices: ni / 4 + (seed % 7) as usize,
            ..if thin {
                GenParams {
                    inner_radius: (0.97, 1.0),
                    zone: (1.002, 1.01),
                    jitter: 0.002,
                    outer_radius: (1.0, 1.01),
                    denominator: 1 << 20,
                    ..GenParams::default()
                }
            } else {
                GenParams::default()
            }
        };
        let Some(part) = generate_toleranced(seed, &p) else {
            continue;
        };
        let n = part.inner.len() + part.outer.len();
        let big = part.inner.len().min(part.outer.len()) > super::piece_table::BATCH_MIN_PIECES;
        let c = counts(ZoneF64::new(&part));
        if big {
            tree_nodes_within_budget(n, &c).unwrap_or_else(|m| panic!("seed {seed}: {m}"));
            let f = counts(ZoneF64::new(&part).with_forced_batches());
            assert_eq!(
                f[work::TREE_QUERIES],
                0,
                "seed {seed}: offline route asked the tree {f:?}"
            );
            check_linear(n, &f, &format!("seed {seed} offline")).unwrap_or_else(|m| panic!("{m}"));
        }
        if seed < 8 {
            eprintln!("seed {seed} n = {n}: per vertex {}", per_vertex(n, &c));
        }
        check_linear(n, &c, &format!("seed {seed} thin {thin}")).unwrap_or_else(|m| panic!("{m}"));
        checked += 1;
    }
    assert!(checked >= 40, "only {checked} parts generated");
}

/// Forced batches on small generated parts (below the small-`n` cut): the
/// batched route's counters are linear there too and the tree is not asked.
#[test]
fn f64_batched_work_is_linear_on_small_parts_with_forced_batches() {
    for seed in 0..40u64 {
        let p = GenParams {
            inner_vertices: 3 + (seed % 40) as usize,
            outer_vertices: (seed % 8) as usize,
            ..GenParams::default()
        };
        let Some(part) = generate_toleranced(seed, &p) else {
            continue;
        };
        let n = part.inner.len() + part.outer.len();
        let c = counts(ZoneF64::new(&part).with_forced_batches());
        check_linear(n, &c, &format!("forced seed {seed}")).unwrap_or_else(|m| panic!("{m}"));
        assert_eq!(c[work::TREE_QUERIES], 0, "seed {seed}: {c:?}");
    }
}
