//! The integer fast path of the re-derivation: the same push and squeeze
//! transfer functions as the rational path of [`super`], computed on `i128`
//! coordinates with exact 256-bit products, and `None` whenever it cannot
//! decide (a coordinate that does not fit, or any failed test), so that the
//! caller falls back to the rational path, which then gives its own result
//! or error.
//!
//! # Why the result is the same
//!
//! Every test of the method in [`super`] (orientations, signs of dot and cross
//! products of differences, the angular order, exact equality of difference
//! vectors in the symmetry test) is invariant under a uniform scaling by a
//! positive factor. The hull is scaled by the least common denominator `L`
//! of its coordinates (integers `H_i = L·h_i`), the centre `L·c = C/D` is
//! kept as an integer vector `C` over a positive integer `D`, and the
//! vertex directions are `W_i = D·H_i − C = D·L·(h_i − c)`: positive
//! multiples of the rational ones. The directions written to the output are
//! normalized (divided by the larger absolute value of their components),
//! which is the same rational vector for every positive multiple; so the
//! output is identical coordinate for coordinate (pinned by proptests against
//! the rational path in `tests_integer_path.rs`).
//!
//! The difference body `P ⊕ (−P)` (Goldberg 1993: the support function of
//! `P ⊕ (−P)` about the origin is the width function `d(ψ) = r(ψ) + r(ψ+π)`)
//! is the O(n) merge of the edge sequences of `P` and `−P` by angle, parallel
//! edges merged, as in [`super::difference_body`], on the integers.

use std::cmp::Ordering;

use dashu::base::{BitTest, Gcd};
use dashu::integer::{IBig, UBig};

use crate::exact::Rational;
use crate::geom::{Part, QPoint};

use super::CheckedSteps;
use super::circle::{Kind, Runs, build_runs};

/// Largest coordinate magnitude stored (`2^125`): the sum or difference of
/// two stored values and the negation of one are then `i128`s.
const BOUND: i128 = 1 << 125;

/// An integer vector (both components below [`BOUND`] in magnitude).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct IVec {
    x: i128,
    y: i128,
}

impl IVec {
    /// `(x, y)` when both fit under [`BOUND`].
    fn new(x: i128, y: i128) -> Option<IVec> {
        (x.unsigned_abs() < BOUND as u128 && y.unsigned_abs() < BOUND as u128)
            .then_some(IVec { x, y })
    }

    fn sub(self, o: IVec) -> Option<IVec> {
        IVec::new(self.x - o.x, self.y - o.y)
    }

    fn add(self, o: IVec) -> Option<IVec> {
        IVec::new(self.x + o.x, self.y + o.y)
    }

    fn neg(self) -> IVec {
        IVec {
            x: -self.x,
            y: -self.y,
        }
    }

    /// Rotation by `+π/2`.
    fn perp(self) -> IVec {
        IVec {
            x: -self.y,
            y: self.x,
        }
    }

    fn is_zero(self) -> bool {
        self.x == 0 && self.y == 0
    }
}

/// `|a|·|b|` as a 256-bit `(high, low)` pair.
fn mag_mul(a: u128, b: u128) -> (u128, u128) {
    const M: u128 = u64::MAX as u128;
    let (a1, a0) = (a >> 64, a & M);
    let (b1, b0) = (b >> 64, b & M);
    let p00 = a0 * b0;
    let p01 = a0 * b1;
    let p10 = a1 * b0;
    let p11 = a1 * b1;
    let mid = (p00 >> 64) + (p01 & M) + (p10 & M);
    let lo = (p00 & M) | (mid << 64);
    let hi = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    (hi, lo)
}

/// The exact product `a·b` as (sign, magnitude).
fn product(a: i128, b: i128) -> (i8, (u128, u128)) {
    let s = (a.signum() * b.signum()) as i8;
    (s, mag_mul(a.unsigned_abs(), b.unsigned_abs()))
}

/// `a·b` compared with `c·d` (negated when `negate`), exactly, for any
/// `i128` operands.
#[inline(always)]
pub(super) fn cmp_products(a: i128, b: i128, c: i128, d: i128, negate: bool) -> Ordering {
    // All four in `i64`: two single-instruction 64×64→128 products (the
    // common case, inlined; the wide cases out of line).
    let small = |v: i128| v == v as i64 as i128;
    if small(a) && small(b) && small(c) && small(d) {
        let q = (c as i64 as i128) * (d as i64 as i128);
        return ((a as i64 as i128) * (b as i64 as i128)).cmp(&if negate { -q } else { q });
    }
    cmp_wide_products(a, b, c, d, negate)
}

/// [`cmp_products`] beyond `i64` operands.
#[cold]
#[inline(never)]
fn cmp_wide_products(a: i128, b: i128, c: i128, d: i128, negate: bool) -> Ordering {
    // Both products below 2^126 in magnitude: plain `i128` arithmetic.
    let fits = |u: i128, v: i128| {
        u.unsigned_abs().leading_zeros() + v.unsigned_abs().leading_zeros() >= 130
    };
    if fits(a, b) && fits(c, d) {
        let q = c * d;
        return (a * b).cmp(&if negate { -q } else { q });
    }
    let (s1, m1) = product(a, b);
    let (mut s2, m2) = product(c, d);
    if negate {
        s2 = -s2;
    }
    if s1 != s2 {
        s1.cmp(&s2)
    } else if s1 >= 0 {
        m1.cmp(&m2)
    } else {
        m2.cmp(&m1)
    }
}

/// Sign of `u × v` as an ordering against 0.
#[inline]
fn cross_sign(u: IVec, v: IVec) -> Ordering {
    cmp_products(u.x, v.y, u.y, v.x, false)
}

/// Sign of `u · v` as an ordering against 0.
#[inline]
fn dot_sign(u: IVec, v: IVec) -> Ordering {
    cmp_products(u.x, v.x, u.y, v.y, true)
}

/// `0` for angles in `[0, π)`, `1` for `[π, 2π)` (as `geom::cmp_angle`).
#[inline]
fn half(v: IVec) -> u8 {
    match v.y.cmp(&0) {
        Ordering::Greater => 0,
        Ordering::Less => 1,
        Ordering::Equal => u8::from(v.x <= 0),
    }
}

/// Angular order on `[0, 2π)` of nonzero vectors (as `geom::cmp_angle`).
#[inline]
fn cmp_angle(a: IVec, b: IVec) -> Ordering {
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    cross_sign(a, b).reverse()
}

/// The representative modulo `2π/k` in `[0, 2π/k)` (as
/// `geom::canonical_mod`; exact rotations by multiples of `π/2`).
fn canonical_mod(v: IVec, k: u32) -> IVec {
    match k {
        2 if half(v) == 1 => v.neg(),
        4 => {
            let mut w = v;
            for _ in 0..4 {
                if w.x > 0 && w.y >= 0 {
                    break;
                }
                w = IVec { x: w.y, y: -w.x };
            }
            w
        }
        _ => v,
    }
}

/// `v` in `[0, 2π/k)` (as the rational path's `in_fundamental`).
fn in_fundamental(v: IVec, k: u32) -> bool {
    match k {
        2 => half(v) == 0,
        4 => v.x > 0 && v.y >= 0,
        _ => true,
    }
}

/// The rational `p / q` (`q > 0`), reduced (by dashu's one gcd).
fn ratio(p: i128, q: u128) -> Rational {
    Rational::from_big(IBig::from(p), IBig::from(q)).unwrap_or(Rational::ZERO)
}

/// `v` divided by the larger absolute value of its components, as the
/// rational path's `normalized` (a nonzero `v`).
fn normalized(v: IVec) -> QPoint {
    let (ax, ay) = (v.x.unsigned_abs(), v.y.unsigned_abs());
    let unit = |c: i128| Rational::from_int(if c < 0 { -1 } else { 1 });
    if ax >= ay {
        QPoint::new(unit(v.x), ratio(v.y, ax))
    } else {
        QPoint::new(ratio(v.x, ay), unit(v.y))
    }
}

/// The centre of the support function: `C / D` with `D > 0`.
#[derive(Clone, Copy, Debug)]
struct Centre {
    c: IVec,
    d: i128,
}

const ORIGIN: Centre = Centre {
    c: IVec { x: 0, y: 0 },
    d: 1,
};

/// `W_i = D·H_i − C`, positive multiples of the vertices seen from the centre.
fn from_centre(hull: &[IVec], centre: Centre) -> Option<Vec<IVec>> {
    if centre.d == 1 && centre.c.is_zero() {
        // About the origin: `W_i = H_i`.
        return Some(hull.to_vec());
    }
    let small = |v: i128| v == v as i64 as i128;
    // `D·h` exactly: one 64×64→128 product when both fit an `i64`.
    let times_d = |h: i128| {
        if small(h) && small(centre.d) {
            Some((h as i64 as i128) * (centre.d as i64 as i128))
        } else {
            h.checked_mul(centre.d)
        }
    };
    let mut w = Vec::with_capacity(hull.len());
    for h in hull {
        let x = times_d(h.x)?.checked_sub(centre.c.x)?;
        let y = times_d(h.y)?.checked_sub(centre.c.y)?;
        w.push(IVec::new(x, y)?);
    }
    Some(w)
}

/// The integer hull `L·hull` and the centre `L·com = C/D`.
fn frame(part: &Part) -> Option<(Vec<IVec>, Centre)> {
    let mut l = UBig::ONE;
    for p in &part.hull {
        for v in [&p.x, &p.y] {
            let d = v.denom();
            if !d.is_one() && !(&l % d).is_zero() {
                let g = l.clone().gcd(d);
                l = &l / &g * d;
                if l.bit_len() > 126 {
                    return None;
                }
            }
        }
    }
    let li = IBig::from(l.clone());
    let integers = l.is_one();
    let scale = |v: &Rational| -> Option<i128> {
        if integers {
            // L = 1: every coordinate is its own numerator.
            return i128::try_from(v.numer()).ok();
        }
        let d = v.denom();
        let n = if d.is_one() {
            v.numer() * &li
        } else {
            v.numer() * (&li / IBig::from(d.clone()))
        };
        i128::try_from(n).ok()
    };
    let mut hull = Vec::with_capacity(part.hull.len());
    for p in &part.hull {
        hull.push(IVec::new(scale(&p.x)?, scale(&p.y)?)?);
    }
    let lr = Rational::from_ubig(l);
    let (cx, cy) = (&part.com.x * &lr, &part.com.y * &lr);
    let (dx, dy) = (cx.denom(), cy.denom());
    let dd = dx.clone().gcd(dy);
    let den = dx / &dd * dy;
    let num = |v: &Rational| -> Option<i128> {
        i128::try_from(v.numer() * IBig::from(&den / v.denom())).ok()
    };
    let c = IVec::new(num(&cx)?, num(&cy)?)?;
    let d = i128::try_from(IBig::from(den.clone())).ok()?;
    Some((hull, Centre { c, d }))
}

/// Edge vectors `d_i = H_{i+1} − H_i`.
fn edges(hull: &[IVec]) -> Option<Vec<IVec>> {
    let n = hull.len();
    let mut d = Vec::with_capacity(n);
    for i in 0..n {
        d.push(hull[if i + 1 == n { 0 } else { i + 1 }].sub(hull[i])?);
    }
    Some(d)
}

/// The rational path's `validate` (strictly convex, counter-clockwise, one
/// turn, centre strictly inside) on the integers: `true` when it passes.
/// `w` are the vertices seen from the centre ([`from_centre`]).
fn valid(d: &[IVec], w: &[IVec]) -> bool {
    let n = d.len();
    if n < 3 {
        return false;
    }
    // orient(h_{i−1}, h_i, h_{i+1}) = sign(d_{i−1} × d_i).
    if (0..n).any(|i| cross_sign(d[(i + n - 1) % n], d[i]) != Ordering::Greater) {
        return false;
    }
    let descents = (0..n)
        .filter(|&i| cmp_angle(d[i], d[(i + 1) % n]) != Ordering::Less)
        .count();
    if descents != 1 {
        return false;
    }
    // orient(h_i, h_{i+1}, c) = sign(d_i × (c − h_i)) = −sign(d_i × W_i).
    (0..n).all(|i| cross_sign(d[i], w[i]) == Ordering::Less)
}

/// `true` when `f` maps the cyclic sequence `w` onto itself.
fn maps_onto_itself(w: &[IVec], f: impl Fn(IVec) -> IVec) -> bool {
    let n = w.len();
    if n == 0 {
        return true;
    }
    let image0 = f(w[0]);
    let Some(j) = w.iter().position(|p| *p == image0) else {
        return false;
    };
    (0..n).all(|i| f(w[i]) == w[(i + j) % n])
}

/// The rotational symmetry order (4, 2 or 1) of the vertices `w`.
fn symmetry(w: &[IVec]) -> u32 {
    if maps_onto_itself(w, IVec::perp) {
        4
    } else if maps_onto_itself(w, IVec::neg) {
        2
    } else {
        1
    }
}

/// The rational path's `difference_body` on the integers.
pub(super) fn difference_body(hull: &[IVec]) -> Option<Vec<IVec>> {
    let n = hull.len();
    let key = |p: &IVec| (p.y, p.x);
    let mut start = 0usize;
    let mut top = 0usize;
    for i in 1..n {
        if key(&hull[i]) < key(&hull[start]) {
            start = i;
        }
        if key(&hull[i]) > key(&hull[top]) {
            top = i;
        }
    }
    let edge = |i: usize| hull[(i + 1) % n].sub(hull[i]);
    let mut ep: Vec<IVec> = Vec::with_capacity(n);
    let mut en: Vec<IVec> = Vec::with_capacity(n);
    for t in 0..n {
        ep.push(edge((start + t) % n)?);
        en.push(edge((top + t) % n)?.neg());
    }
    let mut cur = hull[start].sub(hull[top])?;
    let mut out = Vec::with_capacity(2 * n);
    let (mut i, mut j) = (0usize, 0usize);
    while i < n || j < n {
        out.push(cur);
        let e = if i < n && j < n {
            match cmp_angle(ep[i], en[j]) {
                Ordering::Less => {
                    i += 1;
                    ep[i - 1]
                }
                Ordering::Greater => {
                    j += 1;
                    en[j - 1]
                }
                Ordering::Equal => {
                    i += 1;
                    j += 1;
                    ep[i - 1].add(en[j - 1])?
                }
            }
        } else if i < n {
            i += 1;
            ep[i - 1]
        } else {
            j += 1;
            en[j - 1]
        };
        cur = cur.add(e)?;
    }
    Some(out)
}

/// The sorted critical directions (unnormalized) and their kinds, as the
/// rational path's `critical_points`; `None` for two in one direction.
fn critical_points(d: &[IVec], w: &[IVec]) -> Option<(Vec<IVec>, Vec<Kind>)> {
    let n = d.len();
    let mut crits: Vec<(IVec, Kind)> = Vec::with_capacity(2 * n);
    for i in 0..n {
        let prev = d[(i + n - 1) % n];
        let left = dot_sign(d[i], w[i]);
        if dot_sign(prev, w[i]) == Ordering::Greater && left == Ordering::Less {
            crits.push((w[i], Kind::Unstable));
        }
        let right = dot_sign(d[i], w[(i + 1) % n]);
        let kind = match (left, right) {
            (Ordering::Less, Ordering::Greater) => Some(Kind::Stable),
            (Ordering::Equal, Ordering::Greater) => Some(Kind::SemiFromCcw),
            (Ordering::Less, Ordering::Equal) => Some(Kind::SemiFromCw),
            _ => None,
        };
        if let Some(kind) = kind {
            crits.push((
                IVec {
                    x: d[i].y,
                    y: -d[i].x,
                },
                kind,
            ));
        }
    }
    if crits.iter().any(|c| c.0.is_zero()) {
        return None;
    }
    // Walking a convex polygon counter-clockwise visits its critical
    // directions counter-clockwise once round: the sorted order is then a
    // rotation of the generated one, found by its single descent (strictly
    // increasing everywhere else, so also distinct). Otherwise sort.
    let m = crits.len();
    let descents: Vec<usize> = (0..m)
        .filter(|&i| cmp_angle(crits[i].0, crits[(i + 1) % m].0) != Ordering::Less)
        .collect();
    match descents[..] {
        [i] if cmp_angle(crits[i].0, crits[(i + 1) % m].0) == Ordering::Greater => {
            crits.rotate_left((i + 1) % m);
        }
        _ => crits.sort_by(|a, b| cmp_angle(a.0, b.0)),
    }
    if crits
        .windows(2)
        .any(|p| cmp_angle(p[0].0, p[1].0) != Ordering::Less)
    {
        return None;
    }
    Some(crits.into_iter().unzip())
}

/// The rational path's `reduce` on the integer critical directions.
fn reduce(dirs: &[IVec], kinds: &[Kind], runs: &Runs, k: u32) -> Option<CheckedSteps> {
    let rest_ids: Vec<usize> = (0..dirs.len())
        .filter(|&i| kinds[i].is_rest() && in_fundamental(dirs[i], k))
        .collect();
    if rest_ids.is_empty() {
        return None;
    }
    // The critical directions of a transfer function with symmetry `k` are
    // the images of the first `m/k` ones under the rotations by `2π/k`:
    // the representative of direction `ci` is usually exactly direction
    // `ci mod m/k` (tested by vector equality, else searched by angle).
    let m = dirs.len();
    let mut pos_in_rests = vec![usize::MAX; m];
    for (i, &r) in rest_ids.iter().enumerate() {
        pos_in_rests[r] = i;
    }
    let period = if m.is_multiple_of(k as usize) {
        m / k as usize
    } else {
        0
    };
    let rest_index = |ci: usize| -> Option<usize> {
        if !kinds[ci].is_rest() {
            return None;
        }
        let c = canonical_mod(dirs[ci], k);
        if period > 0 {
            let t = ci % period;
            if dirs[t] == c && pos_in_rests[t] != usize::MAX {
                return Some(pos_in_rests[t]);
            }
        }
        rest_ids.binary_search_by(|&r| cmp_angle(dirs[r], c)).ok()
    };
    let map_run = |(f, l): (usize, usize)| Some((rest_index(f)?, rest_index(l)?));
    let mut breaks = Vec::new();
    let mut steps = Vec::new();
    let mut at_breaks = Vec::new();
    for (j, &ci) in runs.breaks.iter().enumerate() {
        if !in_fundamental(dirs[ci], k) {
            continue;
        }
        breaks.push(normalized(dirs[ci]));
        steps.push(map_run(runs.step_runs[j])?);
        at_breaks.push(match runs.at_break[j] {
            Some(run) => Some(map_run(run)?),
            None => None,
        });
    }
    if breaks.is_empty() {
        return None;
    }
    Some(CheckedSteps {
        symmetry: k,
        rests: rest_ids.iter().map(|&i| normalized(dirs[i])).collect(),
        breaks,
        steps,
        at_breaks,
    })
}

/// The full-circle flow of the support function of `hull` about `centre`
/// reduced modulo `k` (given) or the symmetry of `hull` about `centre`.
fn steps_about(hull: &[IVec], centre: Centre, min_k: u32) -> Option<CheckedSteps> {
    let d = edges(hull)?;
    let w = from_centre(hull, centre)?;
    if !valid(&d, &w) {
        return None;
    }
    let k = symmetry(&w);
    if k < min_k {
        return None;
    }
    let (dirs, kinds) = critical_points(&d, &w)?;
    let runs = build_runs(&kinds).ok()?;
    reduce(&dirs, &kinds, &runs, k)
}

/// The push transfer function on the integers, or `None` (then the rational
/// path decides).
pub(super) fn push_steps(part: &Part) -> Option<CheckedSteps> {
    let (hull, com) = frame(part)?;
    steps_about(&hull, com, 1)
}

/// The squeeze transfer function on the integers (the flow on the width
/// function, the support function of the difference body about the origin),
/// or `None` (then the rational path decides).
pub(super) fn squeeze_steps(part: &Part) -> Option<CheckedSteps> {
    let (hull, com) = frame(part)?;
    // The rational path first validates the hull about the centre of mass.
    if !valid(&edges(&hull)?, &from_centre(&hull, com)?) {
        return None;
    }
    if hull.len() < 3 {
        return None;
    }
    let q = difference_body(&hull)?;
    steps_about(&q, ORIGIN, 2)
}

/// [`difference_body`] on coordinate pairs (for the tests).
#[cfg(test)]
pub(super) fn difference_body_of_pairs(h: &[(i128, i128)]) -> Option<Vec<(i128, i128)>> {
    let hull = h
        .iter()
        .map(|&(x, y)| IVec::new(x, y))
        .collect::<Option<Vec<_>>>()?;
    Some(
        difference_body(&hull)?
            .into_iter()
            .map(|v| (v.x, v.y))
            .collect(),
    )
}
