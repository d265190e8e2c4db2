//! [`UpperBoundExact`] against the per-point definition it replaced (the
//! claim checks' `ExactUpper::upper` before it delegated: a linear search
//! for the interval, a linear search for the edge normal at `θ_m`, one
//! [`ZoneExact::first_hit`] per value), and [`UpperBoundExact::upper_many`]
//! against [`UpperBoundExact::upper`]: identical values (turn, exact
//! direction, representation) and identical undecided cases.

use proptest::prelude::*;

use crate::exact::{Dir, Rational};
use crate::mech::variation::{GenParams, SplitMix, generate_toleranced, thin_zone};

use super::{
    CriticalExact, CriticalKind, ExactDir, Func, Lifted, PushBoundUndecided, UpperBoundExact,
    ZoneExact,
};

/// The per-point `Φ_U*` of Lemma 4.6 as the claim checks computed it.
fn upper_oracle(z: &ZoneExact, crit: &CriticalExact, u: &Dir) -> Result<Option<Lifted>, String> {
    let e = ExactDir::from_dir(u);
    let ivs = &crit.intervals;
    let m = ivs.len();
    if m == 0 {
        return Err("no critical interval".into());
    }
    let k = (0..m)
        .find(|&k| {
            let (a, b) = (&ivs[k].lo, &ivs[(k + 1) % m].lo);
            if a < b {
                *a <= e && e < *b
            } else {
                e >= *a || e < *b
            }
        })
        .unwrap_or(0);
    if ivs[k].lo == e {
        return Err("start on a critical-interval end".into());
    }
    let kind = ivs[k].kind;
    let lift = |d: &ExactDir, after: bool| -> Lifted {
        let turn = match (after, *d >= e) {
            (true, true) | (false, false) => 0,
            (true, false) => 1,
            (false, true) => -1,
        };
        let turn = if !after && *d == e { 0 } else { turn };
        Lifted {
            turn,
            dir: d.clone(),
        }
    };
    if kind == CriticalKind::CwUnstable {
        let mut j = k;
        for _ in 0..m {
            let p = (j + m - 1) % m;
            if ivs[p].kind != CriticalKind::CwUnstable || p == k {
                break;
            }
            j = p;
        }
        return Ok(Some(lift(&ivs[j].lo, false)));
    }
    let hit = |from: &ExactDir, l2: &Rational| -> Result<Lifted, String> {
        z.first_hit(Func::RInner, from, l2, true)
            .map_err(|err| err.to_string())?
            .ok_or_else(|| "no hit".to_string())
    };
    if kind.is_r() {
        return hit(&e, &z.delta_sq_at(u)).map(Some);
    }
    let Some(j) = (1..=m).map(|s| (k + s) % m).find(|&j| ivs[j].kind.is_r()) else {
        return Ok(None);
    };
    let tm = &ivs[j].lo;
    let normal = z.outer_normal.iter().find_map(|n| {
        let x = ExactDir::from_vector(&n.x, &n.y)?;
        (x == *tm).then(|| Dir::new(n.x.clone(), n.y.clone()))?
    });
    let Some(d) = normal else {
        return Err("algebraic level".into());
    };
    let base = lift(tm, true);
    let h = hit(tm, &z.delta_sq_at(&d))?;
    Ok(Some(Lifted {
        turn: base.turn + h.turn,
        dir: h.dir,
    }))
}

fn same(
    a: &Result<Option<Lifted>, PushBoundUndecided>,
    b: &Result<Option<Lifted>, String>,
) -> bool {
    match (a, b) {
        (Ok(None), Ok(None)) | (Err(_), Err(_)) => true,
        (Ok(Some(x)), Ok(Some(y))) => {
            x == y && x.dir.to_f64().to_bits() == y.dir.to_f64().to_bits()
        }
        _ => false,
    }
}

/// Compare on `k` random rational directions plus every interval end and
/// its probe; returns how many values were decided.
fn compare(part: &crate::io::toleranced_part::TolerancedPart, seed: u64) -> Result<usize, String> {
    let z = ZoneExact::new(part);
    let Ok(crit) = z.critical_intervals() else {
        return Ok(0);
    };
    let b = UpperBoundExact::new(&z, &crit).map_err(|e| e.to_string())?;
    let mut rng = SplitMix(seed);
    let mut us: Vec<Dir> = (0..24)
        .filter_map(|_| ExactDir::rational_near(rng.unit() * std::f64::consts::TAU, 18))
        .collect();
    us.extend(crit.intervals.iter().map(|iv| iv.probe.clone()));
    let many = b.upper_many(&z, &crit, &us);
    let mut decided = 0;
    for (u, m) in us.iter().zip(&many) {
        let one = b.upper(&z, &crit, u);
        let want = upper_oracle(&z, &crit, u);
        if !same(&one, &want) {
            return Err(format!(
                "at {}: {one:?} vs oracle {want:?}",
                u.to_exact_string()
            ));
        }
        if one != *m && !matches!((&one, m), (Err(_), Err(_))) {
            return Err(format!(
                "at {}: upper_many {m:?} vs upper {one:?}",
                u.to_exact_string()
            ));
        }
        decided += usize::from(matches!(one, Ok(Some(_))));
    }
    Ok(decided)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(30))]

    /// Generated parts and thin zones.
    #[test]
    fn upper_bound_exact_is_the_per_point_definition(
        seed: u64, ni in 3usize..12, no in 0usize..4, den_pow in 3u32..11, thin: bool,
    ) {
        let params = GenParams {
            inner_vertices: ni,
            outer_vertices: no,
            denominator: 1 << den_pow,
            ..GenParams::default()
        };
        let Some(base) = generate_toleranced(seed, &params) else { return Ok(()) };
        let part = if thin {
            match thin_zone(&base.inner, &Rational::pow2(-8)) {
                Some(p) => p,
                None => return Ok(()),
            }
        } else {
            base
        };
        compare(&part, seed).map_err(|m| TestCaseError::fail(format!("seed {seed}: {m}")))?;
    }
}

#[test]
fn upper_bound_exact_decides_most_values_on_generated_parts() {
    let mut decided = 0;
    for seed in 0..8u64 {
        let part = generate_toleranced(seed, &GenParams::default()).expect("part");
        decided += compare(&part, seed).unwrap_or_else(|m| panic!("seed {seed}: {m}"));
    }
    assert!(decided > 100, "{decided} values decided");
}

/// Preparing `Φ_U*` costs `≤ c·n` exact operations and batch steps beyond
/// the classification (one ray scan per R-type interval, cursors).
#[test]
fn upper_bound_exact_preparation_work_is_linear() {
    for (seed, ni) in [(1u64, 8usize), (2, 24), (3, 48), (4, 96)] {
        let params = GenParams {
            inner_vertices: ni,
            outer_vertices: 4,
            ..GenParams::default()
        };
        let part = generate_toleranced(seed, &params).expect("part");
        let n = (part.inner.len() + part.outer.len()) as u64;
        let z = ZoneExact::new(&part);
        let crit = z.critical_intervals().expect("exact");
        let mut w = super::ExactWork::default();
        UpperBoundExact::new_counted(&z, &crit, &mut w).expect("bound");
        eprintln!("Φ_U* preparation, n = {n}: {w:?}");
        assert!(
            w.exact_ops() <= 40 * n && w.batch_steps <= 60 * n,
            "n = {n}: {w:?}"
        );
        assert!(w.batch_runs <= 2, "{w:?}");
    }
}
