//! Seeded, deterministic generators of exact test parts.
//!
//! Every generated coordinate is an exact rational chosen by integer
//! arithmetic from a SplitMix64 stream, so the same seed gives the same
//! parts on every platform (the only floating point used is in
//! [`thin_ngon`], where `atan2` chooses among exact lattice points the ones
//! nearest to uniformly spaced angles; the exact vertices are what is
//! checked and reported).
//!
//! Families ([`PartFamily`]): convex hulls of random small-integer points,
//! of random rational points (denominators ≤ 6), of rational points on a
//! circle (fat parts with many vertices), star-shaped non-convex polygons
//! built from primitive integer directions, and the same with a square hole.

use serde_json::{Value, json};

use crate::exact::Rational;
use crate::geom::{Part, QPoint, QRegion, area_centroid, cmp_angle, convex_hull, same_direction};
use crate::split_mix::SplitMix64;

use super::ClaimsError;

/// Which generator made a part.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PartFamily {
    /// Convex hull of 3–14 random integer points in `[-10, 10]²`.
    ConvexInteger,
    /// Convex hull of 3–14 random rational points (denominators 1–6).
    ConvexRational,
    /// Convex hull of 8–23 rational points on circles of radius 8–10 (fat).
    ConvexNearCircle,
    /// Star-shaped (non-convex) polygon around the origin.
    StarShaped,
    /// Star-shaped polygon with a small square hole at the origin.
    StarWithHole,
}

impl PartFamily {
    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            PartFamily::ConvexInteger => "convex-integer",
            PartFamily::ConvexRational => "convex-rational",
            PartFamily::ConvexNearCircle => "convex-near-circle",
            PartFamily::StarShaped => "star",
            PartFamily::StarWithHole => "star-with-hole",
        }
    }

    /// The family of part number `i` (40 % convex integer, 20 % convex
    /// rational, 20 % near-circle, 10 % star, 10 % star with hole).
    pub fn of_index(i: usize) -> PartFamily {
        match i % 10 {
            0..=3 => PartFamily::ConvexInteger,
            4 | 5 => PartFamily::ConvexRational,
            6 | 7 => PartFamily::ConvexNearCircle,
            8 => PartFamily::StarShaped,
            _ => PartFamily::StarWithHole,
        }
    }
}

/// A generated part and where it came from.
#[derive(Clone, Debug)]
pub struct GeneratedPart {
    /// Index in the generated sequence.
    pub index: usize,
    /// Generator family.
    pub family: PartFamily,
    /// The validated part (centre of mass = true centroid).
    pub part: Part,
}

fn q(p: i64, d: i64) -> Rational {
    Rational::from_frac(p, d).unwrap_or(Rational::ZERO)
}

fn random_points(rng: &mut SplitMix64, count: usize, max_den: i64) -> Vec<QPoint> {
    (0..count)
        .map(|_| {
            let d = rng.int_in(1, max_den);
            let x = rng.int_in(-10 * d, 10 * d);
            let d2 = rng.int_in(1, max_den);
            let y = rng.int_in(-10 * d2, 10 * d2);
            QPoint::new(q(x, d), q(y, d2))
        })
        .collect()
}

/// The rational point `((1−t²)/(1+t²), 2t/(1+t²))` of the unit circle.
pub fn circle_point(t: &Rational) -> QPoint {
    let t2 = t.square();
    let den = &Rational::ONE + &t2;
    QPoint::new(
        &(&Rational::ONE - &t2) / &den,
        &(t * &Rational::from_int(2)) / &den,
    )
}

fn near_circle_points(rng: &mut SplitMix64, count: usize) -> Vec<QPoint> {
    let radius = Rational::from_int(rng.int_in(8, 10));
    (0..count)
        .map(|_| {
            let b = rng.int_in(1, 12);
            let a = rng.int_in(-3 * b, 3 * b);
            let p = circle_point(&q(a, b));
            let x = if rng.below(2) == 0 { p.x } else { -p.x };
            QPoint::new(&x * &radius, &p.y * &radius)
        })
        .collect()
}

/// Primitive integer directions with `|x|, |y| ≤ 4`, sorted by angle.
fn primitive_directions() -> Vec<QPoint> {
    fn gcd(a: i64, b: i64) -> i64 {
        if b == 0 { a.abs() } else { gcd(b, a % b) }
    }
    let mut v = Vec::new();
    for x in -4i64..=4 {
        for y in -4i64..=4 {
            if (x, y) != (0, 0) && gcd(x, y) == 1 {
                v.push(QPoint::from_ints(x, y));
            }
        }
    }
    v.sort_by(cmp_angle);
    v
}

fn star_outline(rng: &mut SplitMix64) -> Vec<QPoint> {
    let dirs = primitive_directions();
    let m = rng.int_in(5, 12) as usize;
    let mut picked: Vec<usize> = Vec::new();
    while picked.len() < m {
        let i = rng.below(dirs.len() as u64) as usize;
        if !picked.contains(&i) {
            picked.push(i);
        }
    }
    picked.sort_unstable();
    picked
        .iter()
        .map(|&i| {
            let s = Rational::from_int(rng.int_in(1, 3));
            dirs[i].scale(&s)
        })
        .collect()
}

fn build(points: Vec<QPoint>, holes: Vec<Vec<QPoint>>, name: String) -> Option<Part> {
    if points.len() < 3 {
        return None;
    }
    let region = QRegion {
        outline: points,
        holes,
    };
    Part::new(region, None, Some(name), None).ok()
}

/// One part of `family` from `rng`; `None` when the draw was degenerate.
fn draw(rng: &mut SplitMix64, family: PartFamily, name: String) -> Option<Part> {
    match family {
        PartFamily::ConvexInteger => {
            let n = rng.int_in(3, 14) as usize;
            build(convex_hull(&random_points(rng, n, 1)), vec![], name)
        }
        PartFamily::ConvexRational => {
            let n = rng.int_in(3, 14) as usize;
            build(convex_hull(&random_points(rng, n, 6)), vec![], name)
        }
        PartFamily::ConvexNearCircle => {
            let n = rng.int_in(8, 23) as usize;
            build(convex_hull(&near_circle_points(rng, n)), vec![], name)
        }
        PartFamily::StarShaped => build(star_outline(rng), vec![], name),
        PartFamily::StarWithHole => {
            let outline = star_outline(rng);
            let h = q(1, 4);
            let hole = vec![
                QPoint::new(-&h, -&h),
                QPoint::new(-&h, h.clone()),
                QPoint::new(h.clone(), h.clone()),
                QPoint::new(h.clone(), -&h),
            ];
            build(outline, vec![hole], name)
        }
    }
}

/// `count` generated parts for `seed`. Part `i` depends only on `(seed, i)`
/// (a degenerate draw is redrawn from the same stream), so surveys of
/// different sizes share their first parts.
pub fn generate_parts(seed: u64, count: usize) -> Vec<GeneratedPart> {
    let mut out = Vec::with_capacity(count);
    for index in 0..count {
        let family = PartFamily::of_index(index);
        let mut rng = SplitMix64::new(seed ^ (index as u64).wrapping_mul(0xA076_1D64_78BD_642F));
        for attempt in 0..64 {
            let name = format!(
                "gen-{seed:x}-{index}-{}{}",
                family.name(),
                if attempt > 0 {
                    format!("-r{attempt}")
                } else {
                    String::new()
                }
            );
            if let Some(part) = draw(&mut rng, family, name) {
                out.push(GeneratedPart {
                    index,
                    family,
                    part,
                });
                break;
            }
        }
    }
    out
}

/// Parameters of the thin n-gon of Fig. 6.
#[derive(Clone, Debug)]
pub struct ThinNgon {
    /// Number of vertices `n` (`v_0 … v_{n−1}`).
    pub n: usize,
    /// Radius `r` of the arc: [`THIN_RADIUS`].
    pub radius: Rational,
    /// x coordinate of the far vertex `v_0 = (D, 0)`, `D = 12 r`.
    pub far: Rational,
    /// `tan(β/2) = y_1 / |x_1|` for `v_1 = (x_1, y_1)`: the exact β is
    /// `2·atan` of it.
    pub half_beta_tan: Rational,
    /// `v_1 … v_{n−1}`: integer points of the circle of radius `r` about
    /// the origin, counter-clockwise from upper left, symmetric about the
    /// x axis.
    pub arc: Vec<QPoint>,
    /// `v_0`.
    pub v0: QPoint,
}

impl ThinNgon {
    /// The same arc with `v_0` lifted to `(12r, r/4)`: still convex, no
    /// longer mirror symmetric.
    pub fn skewed(&self) -> ThinNgon {
        let mut t = self.clone();
        t.v0 = QPoint::new(self.far.clone(), &self.radius * &q(1, 4));
        t
    }

    /// All vertices `v_0, v_1, …, v_{n−1}` (counter-clockwise).
    pub fn vertices(&self) -> Vec<QPoint> {
        let mut v = vec![self.v0.clone()];
        v.extend(self.arc.iter().cloned());
        v
    }
}

/// Radius of the thin n-gon's arc: `5·13·17·29·37`, a product of primes
/// `≡ 1 (mod 4)`, so the circle `x² + y² = r²` has 972 integer points and
/// the arc vertices can be integers, nearly uniformly spaced.
pub const THIN_RADIUS: i64 = 5 * 13 * 17 * 29 * 37;

/// Integer points `(x, y)` with `x < 0`, `y ≥ 0` on the circle of radius
/// [`THIN_RADIUS`] within `max_y`, as `(angle, x, y)`.
fn upper_left_lattice_points(max_y: i64) -> Vec<(f64, i64, i64)> {
    let r = THIN_RADIUS as i128;
    let mut out = Vec::new();
    for y in 0..=max_y as i128 {
        let x2 = r * r - y * y;
        let mut x = (x2 as f64).sqrt() as i128;
        while x * x > x2 {
            x -= 1;
        }
        while (x + 1) * (x + 1) <= x2 {
            x += 1;
        }
        if x * x == x2 && x > 0 {
            let (xi, yi) = (-(x as i64), y as i64);
            out.push(((yi as f64).atan2(xi as f64), xi, yi));
        }
    }
    out
}

/// The thin n-gon of Fig. 6 with exact integer vertices (`n ≥ 4`): arc
/// radius `r` = [`THIN_RADIUS`], arc angle `β ≈ π/3` centred on the −x
/// axis, `v_0 = (12r, 0)`. Each `v_i` is the integer point of the circle
/// nearest in angle to the uniform target `π − β/2 + (i−1)·β/(n−2)` (f64 is
/// used only to choose among exact points), mirrored for the lower half, so
/// the spacing is only approximately uniform; the exact β is
/// `2·atan(half_beta_tan)`.
pub fn thin_ngon(n: usize) -> Result<ThinNgon, ClaimsError> {
    if n < 4 {
        return Err(ClaimsError::Construction(format!(
            "thin n-gon needs n ≥ 4 (got {n})"
        )));
    }
    let beta = std::f64::consts::FRAC_PI_3;
    let pi = std::f64::consts::PI;
    let pts = upper_left_lattice_points(THIN_RADIUS * 6 / 10);
    let steps = (n - 2) as f64;
    let m = n - 1;
    let mut arc: Vec<Option<QPoint>> = vec![None; m];
    let mut used: Vec<usize> = Vec::new();
    for (i, slot) in arc.iter_mut().enumerate() {
        let target = pi - beta / 2.0 + (i as f64) * beta / steps;
        if target > pi + 1e-12 {
            continue;
        }
        if 2 * i + 1 == m {
            *slot = Some(QPoint::from_ints(-THIN_RADIUS, 0));
            continue;
        }
        let mut best: Option<usize> = None;
        for (j, p) in pts.iter().enumerate() {
            if p.2 == 0 || used.contains(&j) {
                continue;
            }
            if best.is_none_or(|b| (p.0 - target).abs() < (pts[b].0 - target).abs()) {
                best = Some(j);
            }
        }
        let b = best.ok_or_else(|| {
            ClaimsError::Construction("not enough lattice points on the arc".into())
        })?;
        used.push(b);
        *slot = Some(QPoint::from_ints(pts[b].1, pts[b].2));
    }
    let missing: Vec<usize> = (0..m).filter(|&i| arc[i].is_none()).collect();
    for i in missing {
        let partner = arc[m - 1 - i]
            .clone()
            .ok_or_else(|| ClaimsError::Construction("arc mirror missing".into()))?;
        arc[i] = Some(QPoint::new(partner.x.clone(), -partner.y.clone()));
    }
    let arc: Vec<QPoint> = arc.into_iter().flatten().collect();
    for w in arc.windows(2) {
        if cmp_angle(&w[0], &w[1]) != std::cmp::Ordering::Less || same_direction(&w[0], &w[1]) {
            return Err(ClaimsError::Construction(format!(
                "thin {n}-gon: arc vertices not strictly increasing in angle"
            )));
        }
    }
    let v1 = arc
        .first()
        .cloned()
        .ok_or_else(|| ClaimsError::Construction("empty arc".into()))?;
    let half_beta_tan = &v1.y / &(-&v1.x);
    let radius = Rational::from_int(THIN_RADIUS);
    let far = Rational::from_int(12 * THIN_RADIUS);
    let v0 = QPoint::new(far.clone(), Rational::ZERO);
    Ok(ThinNgon {
        n,
        radius,
        far,
        half_beta_tan,
        arc,
        v0,
    })
}

/// Which centre of mass the thin n-gon gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ThinCom {
    /// The convex n-gon with a centre-of-mass override at the arc centre
    /// (the figure's premise: "an imaginary circular arc about the
    /// center-of-mass c").
    ArcCentreOverride,
    /// The convex n-gon with its true (uniform density) centroid.
    TrueCentroid,
    /// A non-convex uniform part with the same convex hull whose true
    /// centroid is exactly the arc centre: the circular segment
    /// `v_1 … v_{n−1}` plus a thin triangular spike to `v_0` whose base
    /// half-width is solved exactly for the balance.
    Counterweighted,
}

impl ThinCom {
    /// Short name.
    pub fn name(&self) -> &'static str {
        match self {
            ThinCom::ArcCentreOverride => "arc-centre-override",
            ThinCom::TrueCentroid => "true-centroid",
            ThinCom::Counterweighted => "counterweighted",
        }
    }
}

/// The thin n-gon as a part with the chosen centre of mass.
pub fn thin_ngon_part(ng: &ThinNgon, com: ThinCom) -> Result<Part, ClaimsError> {
    let skew = if ng.v0.y.is_zero() { "" } else { "-skewed" };
    let name = format!("fig6-thin-{}-gon{skew}-{}", ng.n, com.name());
    let err = |source| ClaimsError::Part {
        name: name.clone(),
        source: Box::new(source),
    };
    match com {
        ThinCom::ArcCentreOverride => Part::new(
            QRegion::simple(ng.vertices()),
            Some(QPoint::from_ints(0, 0)),
            Some(name.clone()),
            None,
        )
        .map_err(err),
        ThinCom::TrueCentroid => Part::new(
            QRegion::simple(ng.vertices()),
            None,
            Some(name.clone()),
            None,
        )
        .map_err(err),
        ThinCom::Counterweighted => {
            let (first, last) = match (ng.arc.first(), ng.arc.last()) {
                (Some(f), Some(l)) => (f.clone(), l.clone()),
                _ => return Err(ClaimsError::Construction("empty arc".into())),
            };
            let a = first.x.clone();
            let (area, cen) = area_centroid(&QRegion::simple(ng.arc.clone()))
                .ok_or_else(|| ClaimsError::Construction("circular segment has no area".into()))?;
            // Moment of the segment about x = 0 plus that of the spike
            // triangle (a, w), (a, −w), (D, 0): area w(D − a), centroid
            // x = (2a + D)/3. Solve for zero total moment.
            let d = &ng.far;
            let denom = &(d - &a) * &(&(&a * &Rational::from_int(2)) + d);
            let w = &(&(&area * &cen.x) * &Rational::from_int(-3)) / &denom;
            if w.sign() != crate::exact::Sign::Positive || w >= first.y {
                return Err(ClaimsError::Construction(format!(
                    "counterweight half-width {w} outside (0, {})",
                    first.y
                )));
            }
            let mut outline = vec![ng.v0.clone(), QPoint::new(a.clone(), w.clone())];
            outline.extend(ng.arc.iter().cloned());
            outline.push(QPoint::new(last.x.clone(), -&w));
            let part =
                Part::new(QRegion::simple(outline), None, Some(name.clone()), None).map_err(err)?;
            if !(part.com.x.is_zero() && part.com.y.is_zero()) {
                return Err(ClaimsError::Construction(format!(
                    "counterweighted centroid is ({}, {}), not the arc centre",
                    part.com.x, part.com.y
                )));
            }
            Ok(part)
        }
    }
}

fn pt(p: &QPoint) -> Value {
    json!([p.x.to_exact_string(), p.y.to_exact_string()])
}

/// A part as JSON in the part-file layout (`outline`, `holes`,
/// `center_of_mass`, `name`), exact strings, plus whether the centre of mass
/// is an override.
pub fn part_json(part: &Part) -> Value {
    json!({
        "name": part.label(),
        "outline": part.region.outline.iter().map(pt).collect::<Vec<_>>(),
        "holes": part.region.holes.iter().map(|h| h.iter().map(pt).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "center_of_mass": pt(&part.com),
        "center_of_mass_overridden": part.com_overridden,
        "hull_vertices": part.hull.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generator_is_deterministic_and_covers_families() {
        let a = generate_parts(7, 30);
        let b = generate_parts(7, 30);
        assert_eq!(a.len(), 30);
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.part.region, y.part.region);
        }
        assert!(
            a.iter()
                .any(|p| p.family == PartFamily::StarWithHole && !p.part.region.holes.is_empty())
        );
        assert!(a.iter().any(|p| p.family == PartFamily::StarShaped));
    }

    #[test]
    fn thin_ngon_variants_share_the_hull() {
        let ng = thin_ngon(8).unwrap();
        let o = thin_ngon_part(&ng, ThinCom::ArcCentreOverride).unwrap();
        let t = thin_ngon_part(&ng, ThinCom::TrueCentroid).unwrap();
        let c = thin_ngon_part(&ng, ThinCom::Counterweighted).unwrap();
        assert_eq!(o.hull.len(), 8);
        assert_eq!(o.hull, t.hull);
        assert_eq!(o.hull, c.hull);
        assert!(c.com.x.is_zero() && c.com.y.is_zero() && !c.com_overridden);
        assert!(t.com.x.sign() == crate::exact::Sign::Positive);
        for v in &ng.arc {
            assert_eq!(v.norm2(), ng.radius.square());
        }
        let big = thin_ngon(32).unwrap();
        assert_eq!(big.arc.len(), 31);
        assert!(thin_ngon_part(&big, ThinCom::Counterweighted).is_ok());
    }
}
