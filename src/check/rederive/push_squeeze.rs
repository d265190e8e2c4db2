//! The checker's push-squeeze transfer function: a push, then a squeeze
//! from the settled contact direction, composed on the full circle.

use std::cmp::Ordering;

use crate::geom::{Part, QPoint, canonical_mod, cmp_angle};

use super::circle::Circle;
use super::{CheckedSteps, RederiveError, index_of, push_circle, reduce, squeeze_circle};

/// The squeeze outcome run (indices of `sc.crits`) from the direction `dir`.
pub(super) fn squeeze_run_from(sc: &Circle, dir: &QPoint) -> (usize, usize) {
    let nb = sc.breaks.len();
    let pos = sc
        .breaks
        .partition_point(|&b| cmp_angle(&sc.crits[b].v, dir) == Ordering::Less);
    if pos < nb && cmp_angle(&sc.crits[sc.breaks[pos]].v, dir) == Ordering::Equal {
        match sc.at_break[pos] {
            Some(run) => run,
            // Undetermined: the union of the two neighbouring steps' runs.
            None => (sc.step_runs[(pos + nb - 1) % nb].0, sc.step_runs[pos].1),
        }
    } else {
        sc.step_runs[(pos + nb - 1) % nb]
    }
}

/// The push transfer function, the composite rests, and for each push rest
/// the image run `(first, last)` in composite rest indices.
pub(super) struct Images {
    pub(super) push: CheckedSteps,
    pub(super) rests: Vec<QPoint>,
    pub(super) img: Vec<(usize, usize)>,
}

/// Squeeze every push rest of `part` (see [`Images`]).
pub(super) fn composite_images(part: &Part) -> Result<Images, RederiveError> {
    let (pc, kp) = push_circle(part)?;
    let push = reduce(&pc, kp)?;
    let (sc, _ks) = squeeze_circle(part)?;
    let m = sc.crits.len();
    // For each push rest: the reached squeeze rests, lifted to the full
    // circle (the circle itself, not a reduction, so no copy is ambiguous)
    // and then reduced modulo the push period.
    let mut per_rest: Vec<Vec<QPoint>> = Vec::with_capacity(push.rests.len());
    for rho in &push.rests {
        let (first, last) = squeeze_run_from(&sc, rho);
        let mut elems = Vec::new();
        let mut t = first;
        loop {
            let crit = &sc.crits[t];
            if !crit.kind.is_rest() {
                return Err(RederiveError::Inconsistent(
                    "a squeeze outcome is not a rest",
                ));
            }
            elems.push(canonical_mod(&crit.v, kp));
            if t == last {
                break;
            }
            t = (t + 1) % m;
            if elems.len() > m {
                return Err(RederiveError::Inconsistent("endless squeeze outcome run"));
            }
        }
        per_rest.push(elems);
    }
    let mut rests: Vec<QPoint> = per_rest.iter().flatten().cloned().collect();
    rests.sort_by(cmp_angle);
    rests.dedup_by(|a, b| cmp_angle(a, b) == Ordering::Equal);
    let mut images = Vec::with_capacity(per_rest.len());
    for elems in &per_rest {
        let (Some(f), Some(l)) = (elems.first(), elems.last()) else {
            return Err(RederiveError::Inconsistent("an empty squeeze outcome"));
        };
        images.push((index_of(&rests, f)?, index_of(&rests, l)?));
    }
    Ok(Images {
        push,
        rests,
        img: images,
    })
}

/// The push-squeeze transfer function of `part`: a push, then a squeeze
/// from the settled contact direction. Reduced modulo the push symmetry.
///
/// Its breaks are the push breaks minus those where the steps on both sides
/// and a direction exactly at the break all end at the same single rest
/// (the steps around a removed break are merged). If that would remove every
/// break, the first push break is kept, so the result always has at least one
/// break; its single step (the whole circle minus the break) then has the
/// single outcome, and so does the break.
pub fn push_squeeze_steps(part: &Part) -> Result<CheckedSteps, RederiveError> {
    let Images { push, rests, img } = composite_images(part)?;
    let n = push.breaks.len();
    let get = |i: usize| {
        img.get(i)
            .copied()
            .ok_or(RederiveError::Inconsistent("a rest index out of range"))
    };
    let mut comp = Vec::with_capacity(n);
    for &(f, l) in &push.steps {
        comp.push((get(f)?.0, get(l)?.1));
    }
    let mut at = Vec::with_capacity(n);
    for j in 0..n {
        let prev = comp[(j + n - 1) % n];
        at.push(match push.at_breaks[j] {
            Some((f, l)) => (get(f)?.0, get(l)?.1),
            None => (prev.0, comp[j].1),
        });
    }
    let single = |r: (usize, usize)| r.0 == r.1;
    let removable: Vec<bool> = (0..n)
        .map(|j| {
            let prev = comp[(j + n - 1) % n];
            single(prev) && prev == comp[j] && at[j] == prev
        })
        .collect();
    let mut kept: Vec<usize> = (0..n).filter(|&j| !removable[j]).collect();
    if kept.is_empty() {
        kept.push(0);
    }
    let nk = kept.len();
    // Merged step after kept break t: constituent push steps t … t'−1.
    let merged: Vec<(usize, usize)> = (0..nk)
        .map(|u| {
            let t = kept[u];
            let t_next = kept[(u + 1) % nk];
            (comp[t].0, comp[(t_next + n - 1) % n].1)
        })
        .collect();
    let mut breaks = Vec::with_capacity(nk);
    let mut at_breaks = Vec::with_capacity(nk);
    for (u, &t) in kept.iter().enumerate() {
        breaks.push(push.breaks[t].clone());
        at_breaks.push(match push.at_breaks[t] {
            Some(_) => Some(at[t]),
            None => {
                let union = (merged[(u + nk - 1) % nk].0, merged[u].1);
                if single(union) { Some(union) } else { None }
            }
        });
    }
    Ok(CheckedSteps {
        symmetry: push.symmetry,
        rests,
        breaks,
        steps: merged,
        at_breaks,
    })
}
