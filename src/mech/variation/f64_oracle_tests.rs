//! Tests: the `O(n log n)` f64 visibility scans, classification and push
//! bounds against the pre-tree code kept as an oracle (the piece-by-piece
//! walk [`ZoneF64::first_hit_linear`], the linear interval search, the
//! per-interval scan for the nearest R/L-type interval).

use std::f64::consts::TAU;

use proptest::prelude::*;

use super::critical_f64::{CriticalF64, CriticalIntervalF64, CriticalKind};
use super::zone_f64::{Func, ZoneF64};
use super::{GenParams, PushBoundsF64, generate_toleranced};

fn params(ni: usize, no: usize, thin: bool) -> GenParams {
    if thin {
        GenParams {
            inner_vertices: ni,
            outer_vertices: no,
            inner_radius: (0.97, 1.0),
            zone: (1.002, 1.01),
            jitter: 0.002,
            outer_radius: (1.0, 1.01),
            denominator: 1 << 20,
        }
    } else {
        GenParams {
            inner_vertices: ni,
            outer_vertices: no,
            ..GenParams::default()
        }
    }
}

fn linear(z: &ZoneF64) -> CriticalF64 {
    z.critical_intervals_with(&|f, t, l, fw| z.first_hit_linear(f, t, l, fw))
}

fn same_classification(a: &CriticalF64, b: &CriticalF64) -> Result<(), String> {
    if a.intervals.len() != b.intervals.len() {
        return Err(format!(
            "{} vs {} intervals",
            a.intervals.len(),
            b.intervals.len()
        ));
    }
    for (x, y) in a.intervals.iter().zip(&b.intervals) {
        if x.kind != y.kind || (x.lo - y.lo).abs() > 1e-9 || (x.hi - y.hi).abs() > 1e-9 {
            return Err(format!("{x:?} vs {y:?}"));
        }
    }
    Ok(())
}

/// Below this width an f64 interval is beneath the f64 path's resolution:
/// candidates closer than [`super::zone_f64::ANGLE_EPS`] (10⁻¹²) are one
/// candidate, so whether a sliver between two near-tied candidates shows up
/// depends on which candidates are in the set. Such slivers are the ties
/// the exact path decides (see
/// `f64_candidate_sets_differ_only_in_slivers_the_exact_path_resolves`).
const SLIVER: f64 = 1e-9;

/// [`same_classification`] after dropping intervals narrower than
/// [`SLIVER`] and merging the same-type neighbours they separated: for
/// comparing two f64 candidate sets (first hits only vs every hit, pruned
/// vs unpruned), which may differ in slivers at f64 resolution.
fn same_classification_beyond_slivers(a: &CriticalF64, b: &CriticalF64) -> Result<(), String> {
    let coarse = |c: &CriticalF64| {
        let mut out: Vec<CriticalIntervalF64> = Vec::new();
        for iv in c.intervals.iter().filter(|iv| iv.hi - iv.lo >= SLIVER) {
            match out.last_mut() {
                Some(last) if last.kind == iv.kind => last.hi = iv.hi,
                _ => out.push(*iv),
            }
        }
        CriticalF64 { intervals: out }
    };
    same_classification(&coarse(a), &coarse(b))
}

/// `Φ_U*` from the definitions with the oracle scans (the pre-tree code).
fn upper_oracle(z: &ZoneF64, c: &CriticalF64, theta: f64) -> f64 {
    let ivs = &c.intervals;
    let m = ivs.len();
    let k = c.locate_linear(theta);
    let t = lift(c, k, theta);
    let iv = ivs[k];
    let v = match iv.kind {
        CriticalKind::CwUnstable => iv.lo,
        k2 if k2.is_r() => z
            .first_hit_linear(Func::RInner, t, z.delta_outer(t), true)
            .unwrap_or(t + TAU),
        _ => {
            let mut val = f64::INFINITY;
            for s in 1..=m {
                let j = ivs[(k + s) % m];
                if j.kind.is_r() {
                    let mut tm = j.lo;
                    while tm < iv.hi - 1e-9 {
                        tm += TAU;
                    }
                    val = z
                        .first_hit_linear(Func::RInner, tm, z.delta_outer(tm), true)
                        .unwrap_or(tm + TAU);
                    break;
                }
            }
            val
        }
    };
    v + (theta - t)
}

/// `Φ_L*` from the definitions with the oracle scans.
fn lower_oracle(z: &ZoneF64, c: &CriticalF64, theta: f64) -> f64 {
    let ivs = &c.intervals;
    let m = ivs.len();
    let k = c.locate_linear(theta);
    let t = lift(c, k, theta);
    let iv = ivs[k];
    let v = match iv.kind {
        CriticalKind::CcwUnstable => iv.hi,
        k2 if k2.is_l() => z
            .first_hit_linear(Func::RInner, t, z.delta_outer(t), false)
            .unwrap_or(t - TAU),
        _ => {
            let mut val = f64::NEG_INFINITY;
            for s in 1..=m {
                let j = ivs[(k + 2 * m - s) % m];
                if j.kind.is_l() {
                    let mut tm = j.hi;
                    while tm > iv.lo + 1e-9 {
                        tm -= TAU;
                    }
                    val = z
                        .first_hit_linear(Func::RInner, tm, z.delta_outer(tm), false)
                        .unwrap_or(tm - TAU);
                    break;
                }
            }
            val
        }
    };
    v + (theta - t)
}

fn lift(c: &CriticalF64, k: usize, theta: f64) -> f64 {
    let iv = c.intervals[k];
    let mut t = theta + ((iv.lo - theta) / TAU).ceil() * TAU;
    if t >= iv.hi {
        t -= TAU;
    }
    if t < iv.lo {
        t += TAU;
    }
    t
}

fn close(a: f64, b: f64) -> bool {
    (a.is_infinite() && a == b) || (a - b).abs() <= 1e-9
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn tree_first_hit_matches_the_linear_walk(
        seed: u64, ni in 3usize..40, no in 0usize..8, thin: bool,
        queries in proptest::collection::vec((0.0f64..TAU, 0.0f64..TAU, 0u8..3, any::<bool>()), 8),
    ) {
        let Some(part) = generate_toleranced(seed, &params(ni, no, thin)) else {
            return Ok(());
        };
        let z = ZoneF64::new(&part);
        for (theta, at, fsel, fw) in queries {
            let f = [Func::RInner, Func::ROuter, Func::DeltaOuter][usize::from(fsel)];
            // Levels that are attained somewhere (any function at any angle).
            for level in [z.r_inner(at), z.r_outer(at), z.delta_outer(at), z.delta_outer(theta)] {
                let (a, b) = (z.first_hit(f, theta, level, fw), z.first_hit_linear(f, theta, level, fw));
                let same = match (a, b) {
                    (Some(x), Some(y)) => (x - y).abs() <= 1e-9,
                    (None, None) => true,
                    _ => false,
                };
                prop_assert!(same, "{f:?} from {theta} level {level} fw {fw}: tree {a:?} linear {b:?}");
            }
        }
    }

    #[test]
    fn fast_classification_and_push_bounds_match_the_quadratic_oracle(
        seed: u64, ni in 3usize..40, no in 0usize..8, thin: bool,
        probes in proptest::collection::vec(0.0f64..TAU, 6),
    ) {
        let Some(part) = generate_toleranced(seed, &params(ni, no, thin)) else {
            return Ok(());
        };
        let z = ZoneF64::new(&part);
        let fast = z.critical_intervals();
        let slow = linear(&z);
        if let Err(m) = same_classification(&fast, &slow) {
            return Err(TestCaseError::fail(format!("seed {seed}: {m}")));
        }
        let b = PushBoundsF64::new(z.clone());
        for t in probes {
            prop_assert_eq!(b.critical.locate(t), b.critical.locate_linear(t));
            let (u, uo) = (b.upper(t), upper_oracle(&z, &slow, t));
            let (l, lo) = (b.lower(t), lower_oracle(&z, &slow, t));
            prop_assert!(close(u, uo), "seed {seed} Φ_U*({t}) = {u} vs oracle {uo}");
            prop_assert!(close(l, lo), "seed {seed} Φ_L*({t}) = {l} vs oracle {lo}");
        }
    }
}

#[test]
fn fast_classification_matches_the_oracle_on_large_thin_zones() {
    let mut compared = 0;
    for seed in 0..12u64 {
        let Some(part) = generate_toleranced(seed, &params(300, 40, true)) else {
            continue;
        };
        let z = ZoneF64::new(&part);
        same_classification(&z.critical_intervals(), &linear(&z))
            .unwrap_or_else(|m| panic!("seed {seed}: {m}"));
        compared += 1;
    }
    assert!(compared >= 8);
}

/// The parts of the candidate-set proptests: for `which == 0` a generated
/// toleranced part with `3 + seed % sizes` vertices per ring (thin zone for
/// even seeds), else [`near_tie_part`].
fn generated_or_near_tie(
    seed: u64,
    which: u8,
    sizes: u64,
) -> Option<crate::io::toleranced_part::TolerancedPart> {
    if which == 0 {
        generate_toleranced(
            seed,
            &params(
                3 + (seed % sizes) as usize,
                (seed % 8) as usize,
                seed.is_multiple_of(2),
            ),
        )
    } else {
        near_tie_part(seed)
    }
}

/// Near-tie parts: thin zones (`P_E = (1 + ε) P_I`, ε down to 2^-20), regular
/// polygons about their centre (many equal extremum levels) and generated
/// parts snapped to a coarse grid (repeated coordinates).
fn near_tie_part(seed: u64) -> Option<crate::io::toleranced_part::TolerancedPart> {
    use crate::exact::Rational;
    use crate::geom::QPoint;
    let mut rng = super::SplitMix(seed);
    match seed % 3 {
        0 => {
            let base = generate_toleranced(seed, &params(3 + (seed as usize % 30), 0, false))?;
            let e = 1i64 << (6 + rng.next_u64() % 15);
            super::thin_zone(&base.inner, &Rational::from_frac(1, e)?)
        }
        1 => {
            let k = 3 + (rng.next_u64() % 24) as usize;
            let pts: Vec<QPoint> = (0..k)
                .map(|i| {
                    let a = TAU * i as f64 / k as f64;
                    let q = |x: f64| Rational::from_frac((x * 4096.0).round() as i64, 4096);
                    QPoint::new(
                        q(a.cos()).unwrap_or(Rational::ZERO),
                        q(a.sin()).unwrap_or(Rational::ZERO),
                    )
                })
                .collect();
            let e = 1i64 << (4 + rng.next_u64() % 12);
            super::thin_zone(&pts, &Rational::from_frac(1, e)?)
        }
        _ => {
            let mut p = params(3 + (seed as usize % 20), (seed as usize) % 5, true);
            p.denominator = 64;
            generate_toleranced(seed, &p)
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2500))]

    /// The pruned candidate set (rays blocked by their own function dropped,
    /// Lemma 3.5) classifies S¹ exactly like every candidate kept: same
    /// number of intervals, same types, same endpoints (1e-9), on generated,
    /// thin-zone and near-tie parts.
    #[test]
    fn pruned_candidates_classify_like_all_candidates(seed: u64, which in 0u8..2) {
        let part = generated_or_near_tie(seed, which, 40);
        let Some(part) = part else { return Ok(()); };
        let z = ZoneF64::new(&part);
        let pruned = z.critical_intervals();
        let all = z.critical_intervals_with(&|f, t, l, fw| z.first_hit(f, t, l, fw));
        if let Err(m) = same_classification_beyond_slivers(&pruned, &all) {
            return Err(TestCaseError::fail(format!("seed {seed} which {which}: {m}")));
        }
    }
}

#[test]
fn pruned_candidates_classify_like_all_candidates_on_large_parts() {
    for seed in 0..6u64 {
        for thin in [true, false] {
            let Some(part) = generate_toleranced(seed, &params(400, 60, thin)) else {
                continue;
            };
            let z = ZoneF64::new(&part);
            let all = z.critical_intervals_with(&|f, t, l, fw| z.first_hit(f, t, l, fw));
            same_classification_beyond_slivers(&z.critical_intervals(), &all)
                .unwrap_or_else(|m| panic!("seed {seed} thin {thin}: {m}"));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1200))]

    /// Lemma 3.5 takes only the first `δ_E` hit of each horizontal ray from
    /// an extremum; adding every later hit as a candidate must not change
    /// the classification (the argument is on
    /// `ZoneF64::candidate_endpoints_with`), on generated, thin-zone and
    /// near-tie parts (equal extremum levels included).
    #[test]
    fn lemma_3_5_first_hit_suffices_all_hits_classify_alike(seed: u64, which in 0u8..2) {
        let part = generated_or_near_tie(seed, which, 30);
        let Some(part) = part else { return Ok(()); };
        let z = ZoneF64::new(&part);
        let (first, all) = (z.critical_intervals(), z.critical_intervals_all_hits());
        // One interval of one type over the whole turn: its `lo` is just the
        // first candidate, which the extra candidates may move.
        let whole_turn = |c: &CriticalF64| c.intervals.len() == 1;
        if whole_turn(&first) && whole_turn(&all) {
            prop_assert_eq!(first.intervals[0].kind, all.intervals[0].kind);
            return Ok(());
        }
        if let Err(m) = same_classification_beyond_slivers(&first, &all) {
            return Err(TestCaseError::fail(format!("seed {seed} which {which}: {m}")));
        }
    }
}

// ---------------------------------------------------------------------------
// The sweep classification and the scan shortcuts against the route they
// replaced (`ZoneF64::critical_intervals_per_gap`: per-ray candidates pruned
// after the scan, stable sort, four full pre-shortcut scans per gap). The
// comparison is **bit for bit** (same number of intervals, same types, the
// same f64 endpoints): the new route computes every endpoint with the same
// formulas on the same pieces and decides every type by the same
// comparisons, so no tolerance is needed or allowed.
// ---------------------------------------------------------------------------

fn bits(c: &CriticalF64) -> Vec<(u64, u64, CriticalKind)> {
    c.intervals
        .iter()
        .map(|i| (i.lo.to_bits(), i.hi.to_bits(), i.kind))
        .collect()
}

fn sweep_vs_per_gap(z: &ZoneF64) -> Result<(), String> {
    let (fast, old) = (z.critical_intervals(), z.critical_intervals_per_gap());
    if bits(&fast) != bits(&old) {
        let k = fast
            .intervals
            .iter()
            .zip(&old.intervals)
            .position(|(a, b)| a != b);
        return Err(format!(
            "{} vs {} intervals, first difference at {k:?}: {:?} vs {:?}",
            fast.intervals.len(),
            old.intervals.len(),
            k.map(|k| fast.intervals[k]),
            k.map(|k| old.intervals[k]),
        ));
    }
    Ok(())
}

/// The bench part's rings (`benches/support/orient_rings.rs`, shared with
/// `benches/orient_variation.rs` and `benches/orient_f64_fast.rs`).
#[path = "../../../benches/support/orient_rings.rs"]
pub(super) mod orient_rings;
use orient_rings::orient_rings as bench_rings;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    /// `first_hit` (range pre-test, stored piece-end values, `ceil_fast`,
    /// optional start hint) returns exactly the pre-shortcut walk's answer,
    /// and a limited scan returns that answer when it lies within the limit
    /// and `None` when it lies beyond (limits within `10⁻¹²` of the hit are
    /// not drawn: the scan's own `10⁻¹⁵` slack decides those).
    #[test]
    fn first_hit_shortcuts_match_the_reference_walk_bit_for_bit(
        seed: u64, ni in 3usize..40, no in 0usize..8, thin: bool,
        queries in proptest::collection::vec(
            (0.0f64..TAU, 0.0f64..TAU, 0u8..3, any::<bool>(), 0.0f64..7.0), 8),
    ) {
        let Some(part) = generate_toleranced(seed, &params(ni, no, thin)) else {
            return Ok(());
        };
        let z = ZoneF64::new(&part);
        for (theta, at, fsel, fw, lim) in queries {
            let f = [Func::RInner, Func::ROuter, Func::DeltaOuter][usize::from(fsel)];
            for level in [z.r_inner(at), z.r_outer(at), z.delta_outer(at), z.delta_outer(theta)] {
                let r = z.first_hit_reference(f, theta, level, fw);
                let a = z.first_hit(f, theta, level, fw);
                prop_assert_eq!(a.map(f64::to_bits), r.map(f64::to_bits),
                    "{:?} from {} level {} fw {}", f, theta, level, fw);
                let probe = if fw { theta + 1e-13 } else { theta - 1e-13 };
                let w = super::zone_f64::wrap(probe);
                let k = z.piece_starts(f).partition_point(|&s| s <= w);
                let h = z.first_hit_within(f, theta, level, fw, super::zone_f64::FULL_TURN, Some(k));
                prop_assert_eq!(h.map(f64::to_bits), r.map(f64::to_bits));
                let far = r.map(|s| (s - theta).abs());
                if far.is_some_and(|d| (d - lim).abs() < 1e-12) {
                    continue;
                }
                let want = r.filter(|s| (s - theta).abs() <= lim);
                let got = z.first_hit_within(f, theta, level, fw, lim, None);
                prop_assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits),
                    "{:?} from {} level {} fw {} limit {}", f, theta, level, fw, lim);
            }
        }
    }

    /// The sweep (`critical_intervals`) and the per-gap route it replaced
    /// give the same subdivision bit for bit, and the same candidates, on
    /// generated, thin-zone and near-tie parts (equal extremum levels,
    /// repeated coordinates, zones down to 2^-20 wide).
    #[test]
    fn sweep_classification_matches_the_per_gap_route_bit_for_bit(seed: u64, which in 0u8..2) {
        let part = generated_or_near_tie(seed, which, 40);
        let Some(part) = part else { return Ok(()); };
        let z = ZoneF64::new(&part);
        let old_c = z.candidate_endpoints_per_ray();
        let new_c = z.candidate_endpoints();
        prop_assert_eq!(
            new_c.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            old_c.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            "seed {} which {}: candidates differ", seed, which
        );
        if let Err(m) = sweep_vs_per_gap(&z) {
            return Err(TestCaseError::fail(format!("seed {seed} which {which}: {m}")));
        }
    }

    /// `coord_f64` is `Rational::to_f64` bit for bit (small and large
    /// numerators and denominators, the `2^53` boundary, dyadic grids).
    #[test]
    fn coord_f64_is_the_correctly_rounded_conversion(
        p in any::<i64>(), q in 1i64..i64::MAX, shift in 0u32..60, e in -80i32..80, x in -1e6f64..1e6,
    ) {
        use crate::exact::Rational;
        use super::zone_f64::coord_f64;
        let cases = [
            Rational::from_frac(p, q),
            Rational::from_frac(p >> shift, q >> shift.min(62).min(61)),
            Rational::from_frac(p >> 10, 1i64 << (shift % 60)),
            Some(Rational::from_dyadic(p >> 11, e)),
            Rational::from_f64(x),
            Rational::from_frac((1i64 << 53) + (p & 7), 1 + (q & 0xFF)),
        ];
        for r in cases.into_iter().flatten() {
            prop_assert_eq!(coord_f64(&r).to_bits(), r.to_f64().to_bits(), "{}", r.to_exact_string());
        }
    }
}

/// The same bit-for-bit comparison on large parts, up to the benchmark's
/// n = 4096 (its own rings, a regular 2048-gon thin zone with every level
/// tied, and large generated parts).
#[test]
fn sweep_classification_matches_the_per_gap_route_up_to_n_4096() {
    for n in [16usize, 256, 1024, 4096] {
        let (i, o) = bench_rings(n);
        let z = ZoneF64::from_rings(i, o);
        sweep_vs_per_gap(&z).unwrap_or_else(|m| panic!("bench rings n = {n}: {m}"));
        assert!(z.critical_intervals().unstable().len() >= 2, "n = {n}");
    }
    for k in [512usize, 2048] {
        use crate::exact::Rational;
        use crate::geom::QPoint;
        let q = |x: f64| Rational::from_frac((x * 1_048_576.0).round() as i64, 1_048_576);
        let pts: Vec<QPoint> = (0..k)
            .map(|i| {
                let a = TAU * i as f64 / k as f64;
                QPoint::new(
                    q(a.cos()).unwrap_or(Rational::ZERO),
                    q(a.sin()).unwrap_or(Rational::ZERO),
                )
            })
            .collect();
        let eps = Rational::from_frac(1, 1 << 12).unwrap_or(Rational::ZERO);
        let part = super::thin_zone(&pts, &eps).expect("regular thin zone");
        sweep_vs_per_gap(&ZoneF64::new(&part)).unwrap_or_else(|m| panic!("regular {k}-gon: {m}"));
    }
    for seed in 0..4u64 {
        for thin in [true, false] {
            let Some(part) = generate_toleranced(seed, &params(1500, 300, thin)) else {
                continue;
            };
            sweep_vs_per_gap(&ZoneF64::new(&part))
                .unwrap_or_else(|m| panic!("seed {seed} thin {thin}: {m}"));
        }
    }
}

/// Plucked from a proptest failure of
/// `lemma_3_5_first_hit_suffices_all_hits_classify_alike` (near-tie part,
/// seed 17182499366841756264: a thin zone of width 2^-k around a 9-gon on a
/// 1/4096 grid). The exact classification has 35 intervals, among them two
/// R slivers of width ≈ 1.0·10⁻¹² (at θ ≈ 1.9214056118) and ≈ 4.1·10⁻¹³
/// (at θ ≈ 4.3023390211), each between two near-tied candidates. The f64
/// path with first hits only finds neither (33 intervals); with every hit it
/// finds the first (34). Both are right about everything wider than
/// [`SLIVER`]; the slivers are f64-resolution ties that only the exact path
/// decides (issue 5: "the exact path detects the ties the f64 path misses").
#[test]
fn f64_candidate_sets_differ_only_in_slivers_the_exact_path_resolves() {
    let part = near_tie_part(17182499366841756264).expect("the near-tie part");
    let z = ZoneF64::new(&part);
    let (first, all) = (z.critical_intervals(), z.critical_intervals_all_hits());
    assert_eq!((first.intervals.len(), all.intervals.len()), (33, 34));
    same_classification_beyond_slivers(&first, &all).expect("alike beyond slivers");
    let exact = super::ZoneExact::new(&part)
        .critical_intervals()
        .expect("exact classification");
    assert_eq!(exact.intervals.len(), 35);
    let slivers: Vec<(f64, CriticalKind)> = exact
        .intervals
        .iter()
        .zip(exact.intervals.iter().cycle().skip(1))
        .filter(|(a, b)| b.lo.to_f64() - a.lo.to_f64() < 1e-11 && b.lo.to_f64() > a.lo.to_f64())
        .map(|(a, _)| (a.lo.to_f64(), a.kind))
        .collect();
    // Among the exact slivers (9 intervals under 10⁻¹¹ wide), the two that
    // the f64 first-hit route lacks: R at both places.
    for want in [1.9214056118444, 4.3023390210555] {
        assert!(
            slivers
                .iter()
                .any(|(t, k)| *k == CriticalKind::R && (t - want).abs() < 1e-12),
            "no exact R sliver at {want}: {slivers:?}"
        );
        let f64_kind = first.intervals[first.locate(want + 1e-13)].kind;
        assert_ne!(
            f64_kind,
            CriticalKind::R,
            "the f64 route has the sliver at {want}"
        );
    }
    // The f64 routes' intervals wider than a sliver sit where the exact
    // ones do (the exact list with its slivers dropped).
    let exact_f64 = CriticalF64 {
        intervals: exact
            .intervals
            .iter()
            .zip(exact.intervals.iter().cycle().skip(1))
            .map(|(a, b)| CriticalIntervalF64 {
                lo: a.lo.to_f64(),
                hi: if b.lo.to_f64() > a.lo.to_f64() {
                    b.lo.to_f64()
                } else {
                    b.lo.to_f64() + TAU
                },
                kind: a.kind,
            })
            .collect(),
    };
    same_classification_beyond_slivers(&first, &exact_f64).expect("f64 vs exact beyond slivers");
}

// ---------------------------------------------------------------------------
// The batched route (`ScanBatch`: far scans answered offline by a
// `LevelBatch`) against the online route it replaced (each scan finished at
// once by the level tree: `critical_intervals_online`,
// `PushBoundsF64::new_online`), bit for bit: the same subdivision and the
// same `Φ_U*` / `Φ_L*` constants. Small parts get forced batches (below
// `BATCH_MIN_PIECES` the batched route asks the tree itself).
// ---------------------------------------------------------------------------

fn opt_bits(v: &[Option<f64>]) -> Vec<Option<u64>> {
    v.iter().map(|x| x.map(f64::to_bits)).collect()
}

/// The batched construction (forced batches) equals the online one.
fn batched_vs_online(z: &ZoneF64) -> Result<(), String> {
    let online = PushBoundsF64::new_online(z.clone());
    let batched = PushBoundsF64::new(z.clone().with_forced_batches());
    let natural = PushBoundsF64::new(z.clone());
    for (name, pb) in [("forced", &batched), ("natural", &natural)] {
        if bits(&pb.critical) != bits(&online.critical) {
            return Err(format!(
                "{name}: {} vs {} intervals",
                pb.critical.intervals.len(),
                online.critical.intervals.len()
            ));
        }
        let ((u, l), (uo, lo)) = (pb.constants(), online.constants());
        if opt_bits(u) != opt_bits(uo) || opt_bits(l) != opt_bits(lo) {
            return Err(format!("{name}: push-bound constants differ"));
        }
    }
    let (a, b) = (
        z.clone().with_forced_batches().candidate_endpoints(),
        z.candidate_endpoints_online(),
    );
    if a.iter()
        .map(|x| x.to_bits())
        .ne(b.iter().map(|x| x.to_bits()))
    {
        return Err("candidates differ".into());
    }
    Ok(())
}

/// Every split of the batches between the tree (within a budget) and the
/// offline answer gives the online route's construction bit for bit.
fn budget_split_vs_online(z: &ZoneF64, budget: usize) -> Result<(), String> {
    let online = PushBoundsF64::new_online(z.clone());
    let split = PushBoundsF64::new(z.clone().with_tree_budget(budget));
    if bits(&split.critical) != bits(&online.critical) {
        return Err(format!("budget {budget}: classification differs"));
    }
    let ((u, l), (uo, lo)) = (split.constants(), online.constants());
    if opt_bits(u) != opt_bits(uo) || opt_bits(l) != opt_bits(lo) {
        return Err(format!("budget {budget}: push-bound constants differ"));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// The tree budget only moves the split point: budgets from none to a
    /// few queries' worth to unlimited give the online answers.
    #[test]
    fn any_tree_budget_gives_the_online_route(seed: u64, which in 0u8..2, budget in 0usize..400) {
        let Some(part) = generated_or_near_tie(seed, which, 60) else { return Ok(()); };
        let z = ZoneF64::new(&part);
        for b in [budget, 10 * budget, usize::MAX / 2] {
            if let Err(m) = budget_split_vs_online(&z, b) {
                return Err(TestCaseError::fail(format!("seed {seed} which {which}: {m}")));
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    /// The batched scans give the online route's classification and push
    /// bounds bit for bit, on generated, thin-zone and near-tie parts
    /// (equal extremum levels, repeated coordinates, zones down to 2^-20).
    #[test]
    fn batched_route_is_the_online_route_bit_for_bit(seed: u64, which in 0u8..2) {
        let part = generated_or_near_tie(seed, which, 60);
        let Some(part) = part else { return Ok(()); };
        let z = ZoneF64::new(&part);
        if let Err(m) = batched_vs_online(&z) {
            return Err(TestCaseError::fail(format!("seed {seed} which {which}: {m}")));
        }
    }
}

/// The same on large parts (natural batches: every table above the
/// small-`n` cut): the bench rings up to n = 4096, a regular 1024-gon thin
/// zone (every level tied) and large generated parts.
#[test]
fn batched_route_is_the_online_route_on_large_parts() {
    for n in [16usize, 200, 1024, 4096] {
        let (i, o) = bench_rings(n);
        batched_vs_online(&ZoneF64::from_rings(i, o))
            .unwrap_or_else(|m| panic!("bench rings n = {n}: {m}"));
    }
    {
        use crate::exact::Rational;
        use crate::geom::QPoint;
        let k = 1024;
        let q = |x: f64| Rational::from_frac((x * 1_048_576.0).round() as i64, 1_048_576);
        let pts: Vec<QPoint> = (0..k)
            .map(|i| {
                let a = TAU * i as f64 / k as f64;
                QPoint::new(
                    q(a.cos()).unwrap_or(Rational::ZERO),
                    q(a.sin()).unwrap_or(Rational::ZERO),
                )
            })
            .collect();
        let eps = Rational::from_frac(1, 1 << 12).unwrap_or(Rational::ZERO);
        let part = super::thin_zone(&pts, &eps).expect("regular thin zone");
        batched_vs_online(&ZoneF64::new(&part)).unwrap_or_else(|m| panic!("regular {k}-gon: {m}"));
    }
    for seed in 0..4u64 {
        for thin in [true, false] {
            let Some(part) = generate_toleranced(seed, &params(900, 200, thin)) else {
                continue;
            };
            batched_vs_online(&ZoneF64::new(&part))
                .unwrap_or_else(|m| panic!("seed {seed} thin {thin}: {m}"));
        }
    }
}
