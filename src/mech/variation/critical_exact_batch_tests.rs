//! The batched exact classification against the per-gap route it replaced
//! (`critical_exact_oracle.rs`): identical [`CriticalExact`] — every
//! endpoint (exactly equal and the same representation: same f64 guide),
//! every type, every probe, the tangencies and the coincidence count — on
//! generated parts, thin zones (`P_E = (1 + ε) P_I`: every normal and vertex
//! direction of `P_E` coincides with one of `P_I`), coarse grids (many
//! exact ties), symmetric parts and the tangent part of
//! `tests/orient_variation_exact.rs`; and its work counters bounded by
//! `c·n`.

use proptest::prelude::*;

use crate::exact::Rational;
use crate::geom::QPoint;
use crate::io::toleranced_part::TolerancedPart;
use crate::mech::variation::{GenParams, generate_toleranced, thin_zone};

use super::{CriticalExact, ExactWork, ZoneExact};

/// Field-by-field identity of two classifications (`Err`: the first
/// difference).
fn identical(a: &CriticalExact, b: &CriticalExact) -> Result<(), String> {
    if a.intervals.len() != b.intervals.len() {
        return Err(format!(
            "{} vs {} intervals",
            a.intervals.len(),
            b.intervals.len()
        ));
    }
    for (k, (x, y)) in a.intervals.iter().zip(&b.intervals).enumerate() {
        let same = x.kind == y.kind
            && x.lo == y.lo
            && x.lo.to_f64().to_bits() == y.lo.to_f64().to_bits()
            && x.hi == y.hi
            && x.hi.dir.to_f64().to_bits() == y.hi.dir.to_f64().to_bits()
            && x.probe.x() == y.probe.x()
            && x.probe.y() == y.probe.y();
        if !same {
            return Err(format!("interval {k}: {x:?} vs {y:?}"));
        }
    }
    let tb = |t: &[super::ExactDir]| t.iter().map(|d| d.to_f64().to_bits()).collect::<Vec<_>>();
    if a.tangencies != b.tangencies || tb(&a.tangencies) != tb(&b.tangencies) {
        return Err(format!(
            "tangencies {:?} vs {:?}",
            a.tangencies, b.tangencies
        ));
    }
    if a.coincidences != b.coincidences {
        return Err(format!(
            "coincidences {} vs {}",
            a.coincidences, b.coincidences
        ));
    }
    Ok(())
}

/// Batched vs per-gap on one part (both must succeed or fail alike), and
/// the roots of `δ_E = r_I` vs the sorted oracle. Returns the work.
fn check(part: &TolerancedPart) -> Result<ExactWork, String> {
    let z = ZoneExact::new(part);
    let mut w = ExactWork::default();
    let a = z.critical_intervals_counted(&mut w);
    let b = z.critical_intervals_per_gap();
    match (a, b) {
        (Ok(a), Ok(b)) => identical(&a, &b)?,
        (Err(_), Err(_)) => {}
        (a, b) => return Err(format!("one route failed: {:?} / {:?}", a.err(), b.err())),
    }
    let (r, s) = (
        z.delta_equals_r_inner().map_err(|e| e.to_string())?,
        z.delta_equals_r_inner_sorted().map_err(|e| e.to_string())?,
    );
    let bits = |v: &[(super::ExactDir, bool)]| {
        v.iter()
            .map(|x| (x.0.to_f64().to_bits(), x.1))
            .collect::<Vec<_>>()
    };
    if r.len() != s.len() || r.iter().zip(&s).any(|(x, y)| x.0 != y.0) || bits(&r) != bits(&s) {
        return Err("roots of δ_E = r_I differ".into());
    }
    Ok(w)
}

fn q(p: i64, d: i64) -> Rational {
    Rational::from_frac(p, d).unwrap_or(Rational::ZERO)
}

/// A part symmetric under `x ↦ −x` (and `y ↦ −y` when `both`): inner
/// hexagon `(±a, 0), (±b, ±c)`, outer the same shape scaled by `s`/`t` in
/// x and y, plus the axis points `(0, ±h)` — mirror-image candidates meet
/// on the axes.
fn symmetric_part(a: i64, b: i64, c: i64, s: i64, h: i64, both: bool) -> Option<TolerancedPart> {
    let p = |x: Rational, y: Rational| QPoint::new(x, y);
    let lo = if both { -c } else { -c / 2 - 1 };
    let inner = vec![
        p(q(a, 8), q(0, 1)),
        p(q(b, 8), q(c, 8)),
        p(q(-b, 8), q(c, 8)),
        p(q(-a, 8), q(0, 1)),
        p(q(-b, 8), q(lo, 8)),
        p(q(b, 8), q(lo, 8)),
    ];
    let sc = |v: &QPoint| p(&v.x * &q(s, 8), &v.y * &q(s, 8));
    let mut outer: Vec<QPoint> = inner.iter().map(sc).collect();
    outer.insert(2, p(q(0, 1), q(h, 8)));
    TolerancedPart::new(inner, outer, p(q(0, 1), q(0, 1)), None, "symmetric").ok()
}

/// The tangent part of `tests/orient_variation_exact.rs` (two exact double
/// roots of `δ_E = r_I`).
fn tangent_part(k: i64) -> Option<TolerancedPart> {
    let p = |x: Rational, y: Rational| QPoint::new(x, y);
    let inner = vec![
        p(q(-1, k), q(-1, k)),
        p(q(1, k), q(-1, k)),
        p(q(1, k), q(3, 4 * k)),
        p(q(-1, k), q(3, 4 * k)),
    ];
    let outer = vec![
        p(q(-3, 2 * k), q(-3, 2 * k)),
        p(q(3, 2 * k), q(-3, 2 * k)),
        p(q(3, 2 * k), q(1, k)),
        p(q(-3, 2 * k), q(1, k)),
    ];
    TolerancedPart::new(inner, outer, p(q(0, 1), q(0, 1)), None, "tangent").ok()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// Generated parts, from fine to very coarse coordinate grids (a coarse
    /// grid makes exact ties between candidates of different origins).
    #[test]
    fn batched_classification_is_the_per_gap_one_on_generated_parts(
        seed: u64, ni in 3usize..14, no in 0usize..5, den_pow in 2u32..11, zone in 0u8..3,
    ) {
        let params = GenParams {
            inner_vertices: ni,
            outer_vertices: no,
            denominator: 1 << den_pow,
            zone: [(1.01, 1.08), (1.2, 1.6), (1.001, 1.003)][zone as usize],
            ..GenParams::default()
        };
        if let Some(part) = generate_toleranced(seed, &params) {
            check(&part).map_err(|m| TestCaseError::fail(format!("seed {seed}: {m}")))?;
        }
    }

    /// Thin zones `P_E = (1 + ε) P_I`: the normals and vertex directions of
    /// the two rings coincide exactly (coincidences > 0).
    #[test]
    fn batched_classification_is_the_per_gap_one_on_thin_zones(
        seed: u64, ni in 3usize..12, eps_pow in 3u32..30,
    ) {
        let params = GenParams { inner_vertices: ni, ..GenParams::default() };
        if let Some(base) = generate_toleranced(seed, &params)
            && let Some(part) = thin_zone(&base.inner, &Rational::pow2(-(eps_pow as i32)))
        {
            check(&part).map_err(|m| TestCaseError::fail(format!("seed {seed}: {m}")))?;
        }
    }

    /// Symmetric parts (mirror-image candidates meeting on the axes).
    #[test]
    fn batched_classification_is_the_per_gap_one_on_symmetric_parts(
        a in 6i64..12, b in 2i64..6, c in 4i64..10, s in 9i64..14, h in 0i64..20, both: bool,
    ) {
        let h = c * s / 8 + h / 4 + 1;
        if let Some(part) = symmetric_part(a, b, c, s, h, both) {
            check(&part).map_err(|m| TestCaseError::fail(format!("{a} {b} {c} {s} {h}: {m}")))?;
        }
    }
}

/// A rectangle zone centred on the origin: `P_I = [−a, a] × [−b, b]`,
/// `P_E` the same scaled by `s/8`. The ray of `δ_E` from each edge normal
/// comes back to its level `h_j` exactly at the opposite-side normal's
/// mirror (a square: at the next normal) — exact coincidences.
fn rectangle_part(a: i64, b: i64, s: i64) -> Option<TolerancedPart> {
    let p = |x: i64, y: i64, d: i64| QPoint::new(q(x, d), q(y, d));
    let inner = vec![p(-a, -b, 1), p(a, -b, 1), p(a, b, 1), p(-a, b, 1)];
    let outer = vec![
        p(-a * s, -b * s, 8),
        p(a * s, -b * s, 8),
        p(a * s, b * s, 8),
        p(-a * s, b * s, 8),
    ];
    TolerancedPart::new(inner, outer, p(0, 0, 1), None, "rectangle").ok()
}

#[test]
fn batched_classification_is_the_per_gap_one_on_exact_ties() {
    for k in [1, 3, 7] {
        let part = tangent_part(k).expect("tangent part");
        check(&part).unwrap_or_else(|m| panic!("tangent {k}: {m}"));
        let e = ZoneExact::new(&part).critical_intervals().expect("exact");
        assert_eq!(e.tangencies.len(), 2, "tangent {k}");
    }
    for seed in 0..6u64 {
        let base = generate_toleranced(seed, &GenParams::default()).expect("part");
        let part = thin_zone(&base.inner, &Rational::pow2(-10)).expect("thin");
        check(&part).unwrap_or_else(|m| panic!("thin {seed}: {m}"));
    }
    let mut coincident = 0;
    for (a, b, s) in [(1, 1, 12), (2, 1, 10), (3, 2, 9), (1, 1, 9)] {
        let part = rectangle_part(a, b, s).expect("rectangle");
        let w = check(&part).unwrap_or_else(|m| panic!("rectangle {a} {b}: {m}"));
        let e = ZoneExact::new(&part).critical_intervals().expect("exact");
        eprintln!(
            "rectangle {a}×{b} s = {s}/8: {} coincidences, {} clusters ({} directions)",
            e.coincidences, w.order.clusters, w.order.clustered
        );
        assert!(w.order.clusters > 0 || e.coincidences == 0);
        coincident += e.coincidences;
    }
    assert!(coincident > 0, "the rectangles had no exact coincidence");
}

/// Per-vertex bounds of the counters (`n` = total vertices): the structure
/// gives `≤ 2|P_I| + 3|P_E|` ray candidates and normals plus `≤ 2` roots per
/// merged breakpoint arc, so `≤ 9n` gaps with `≤ 4` scans each and `2n` ray
/// scans; a scan costs `O(1)` exact tests and batch steps. The measured
/// maxima are far below (printed with `--nocapture`).
const EXACT_OPS_PER_VERTEX: u64 = 160;
const BATCH_STEPS_PER_VERTEX: u64 = 400;

/// Work of the batched classification is `≤ c·n` at a few sizes (generated
/// parts and the bench rings), with a constant number of batch rounds, and
/// the candidate clusters (near-ties) are reported.
#[test]
fn batched_classification_work_is_linear() {
    use super::super::f64_oracle_tests::orient_rings::orient_ring_coords;
    let ring = |r: Vec<[f64; 2]>| -> Vec<QPoint> {
        r.into_iter()
            .filter_map(|p| {
                Some(QPoint::new(
                    Rational::from_f64(p[0])?,
                    Rational::from_f64(p[1])?,
                ))
            })
            .collect()
    };
    let mut parts: Vec<(String, TolerancedPart)> = Vec::new();
    for n in [16usize, 64, 128] {
        let (i, o) = orient_ring_coords(n);
        let origin = QPoint::new(q(3, 10), Rational::ZERO);
        if let Ok(t) = TolerancedPart::new(ring(i), ring(o), origin, None, "bench") {
            parts.push((format!("bench ring n = {n}"), t));
        }
    }
    for (seed, ni) in [(1u64, 8usize), (2, 24), (3, 48)] {
        let params = GenParams {
            inner_vertices: ni,
            outer_vertices: 4,
            ..GenParams::default()
        };
        if let Some(t) = generate_toleranced(seed, &params) {
            parts.push((format!("generated seed {seed}, {ni} sampled"), t));
        }
    }
    assert!(parts.len() >= 5);
    for (name, part) in &parts {
        let n = (part.inner.len() + part.outer.len()) as u64;
        let w = check(part).unwrap_or_else(|m| panic!("{name}: {m}"));
        let coincidences = ZoneExact::new(part)
            .critical_intervals()
            .map_or(0, |e| e.coincidences);
        eprintln!(
            "{name} (n = {n}): {coincidences} exact coincidences; exact ops {} ({:.1}/vertex: cell tests {}, end signs {}, comparisons {} + {} in clusters), scans {}, batch runs {}, batch steps {} ({:.1}/vertex), skips {}, clusters {} ({} directions, largest {}) of {} ordered",
            w.exact_ops(),
            w.exact_ops() as f64 / n as f64,
            w.cell_tests,
            w.end_signs,
            w.comparisons,
            w.order.comparisons,
            w.scans,
            w.batch_runs,
            w.batch_steps,
            w.batch_steps as f64 / n as f64,
            w.skips,
            w.order.clusters,
            w.order.clustered,
            w.order.largest,
            w.order.items,
        );
        assert!(w.exact_ops() <= EXACT_OPS_PER_VERTEX * n, "{name}: {w:?}");
        assert!(w.batch_steps <= BATCH_STEPS_PER_VERTEX * n, "{name}: {w:?}");
        // One δ_E round plus one per function for the gaps; more only for
        // scans stopping on a degenerate cell end.
        assert!(w.batch_runs <= 6, "{name}: {w:?}");
        assert_eq!(w.order.fallbacks, 0, "{name}");
    }
}
