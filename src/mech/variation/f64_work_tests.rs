//! Deterministic work counts of the f64 classification and push bounds
//! (the counters of `piece_table::work`, test builds only): the linear
//! terms (solver calls, scans, pieces walked, leaf steps, tree queries) are
//! bounded by `c·n` on generated parts and grow at most ×1.2 per vertex
//! from n = 1 024 to 16 384 on the bench rings, so a change that makes one
//! of them super-linear (a scan walking `O(n)` pieces, a per-gap search over
//! the candidates, …) fails here. The counted super-linear term — the
//! level tree's finger-search nodes, `O(log d)` per query for a hit `d`
//! pieces away — is in the documented list [`KNOWN_SUPERLINEAR`], bounded
//! by `c·n·log₂ n`; the per-vertex counts are printed (`-- --nocapture`).

use super::piece_table::work;
use super::{GenParams, PushBoundsF64, ZoneF64, generate_toleranced};

use super::f64_oracle_tests::orient_rings;

/// Per-vertex bound on each linear counter (solves, scans, pieces walked,
/// linear leaf steps, tree queries) on any part: the structure gives
/// `≤ 7n` gaps (`2|P_I| + 3|P_E|` ray hits and edge normals, `≤ 2` roots of
/// `δ_E = r_I` per merged breakpoint) with `≤ 4` scans each plus `≤ 4n` ray
/// scans, each walking `O(1)` pieces and `≤ 12` linear leaves per leaf
/// search; the measured maxima are far below (printed by the tests).
const PER_VERTEX: f64 = 64.0;

/// On the bench rings, a linear counter's count per vertex at n = 16 384
/// is at most this factor times its count per vertex at n = 1 024. An
/// `n log₂ n` counter would grow by `14/10 = 1.4`.
const GROWTH: f64 = 1.2;

/// **Known super-linear counters** (documented, not skipped): the level
/// tree's finger-search nodes. On the smooth bench rings a visibility hit
/// is a fixed *angle* away, so `Θ(n)` pieces away, and the finger search
/// costs `Θ(log n)` nodes: measured 5.6, 10.8, 22.3, 36.6 nodes per vertex
/// at n = 256, 1 024, 4 096, 16 384 (the share of leaf searches that miss
/// the 12-leaf linear window grows too, but the number of tree queries is
/// bounded by the pieces walked, so it stays linear). Why no stack sweep
/// removes it for these cross-function queries: the doc of
/// `ZoneF64::critical_intervals`. The test asserts these still grow (so a
/// fix that makes one linear must move it out of this list).
const KNOWN_SUPERLINEAR: [usize; 1] = [work::TREE_NODES];

/// Names for the messages, in counter order.
const NAMES: [&str; work::N] = [
    "solves",
    "scans",
    "pieces",
    "leaf steps",
    "tree queries",
    "tree nodes",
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
    for (&k, name) in c.iter().zip(NAMES).take(work::TREE_NODES) {
        if k as f64 > lim {
            return Err(format!(
                "{what}: {name} = {k} > {lim} (n = {n}, {:.2} per vertex)",
                k as f64 / n as f64
            ));
        }
    }
    let log = (n.max(2) as f64).log2();
    let lim = 8.0 * n as f64 * log + 256.0;
    if c[work::TREE_NODES] as f64 > lim {
        return Err(format!(
            "{what}: tree nodes = {} > 8 n log2 n = {lim}",
            c[work::TREE_NODES]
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

/// The bench part (`benches/support/orient_rings.rs`) at n = 256 … 16 384:
/// every linear counter within `c·n`; the per-vertex counts printed, with
/// the ratio between consecutive sizes (4× n).
#[test]
fn f64_push_bounds_work_is_linear_in_n_on_the_bench_rings() {
    let sizes = [256usize, 1024, 4096, 16384];
    let all: Vec<[u64; work::N]> = sizes
        .iter()
        .map(|&n| {
            let (i, o) = orient_rings::orient_rings(n);
            let c = counts(ZoneF64::from_rings(i, o));
            eprintln!("n = {n}: per vertex {}", per_vertex(n, &c));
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
        } else if i == work::SOLVES || i == work::SCANS || i == work::PIECES {
            assert!(
                b <= GROWTH * a + 0.05,
                "{name}: {a:.3} per vertex at n = 1024, {b:.3} at n = 16384 (> ×{GROWTH})"
            );
        }
    }
    // Per leaf search: at most 12 linear leaves and at most one tree
    // query, and a walk makes at most one leaf search per piece it stands
    // on — linear whatever the geometry.
    for (n, c) in sizes.iter().zip(&all) {
        let p = c[work::PIECES];
        assert!(c[work::LEAF_STEPS] <= 12 * p, "n = {n}: leaf steps {c:?}");
        assert!(c[work::TREE_QUERIES] <= p, "n = {n}: tree queries {c:?}");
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
        let c = counts(ZoneF64::new(&part));
        if seed < 8 {
            eprintln!("seed {seed} n = {n}: per vertex {}", per_vertex(n, &c));
        }
        check_linear(n, &c, &format!("seed {seed} thin {thin}")).unwrap_or_else(|m| panic!("{m}"));
        checked += 1;
    }
    assert!(checked >= 40, "only {checked} parts generated");
}
