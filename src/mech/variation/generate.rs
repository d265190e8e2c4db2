//! A seeded generator of random toleranced parts `P_I ⊂ P_E` with rational
//! vertices (for tests, claims and benchmarks), and of random instances
//! `P ∈ S(P_I, P_E)`.

use crate::exact::Rational;
use crate::geom::{QPoint, convex_hull};
use crate::io::toleranced_part::{ConvexLocation, TolerancedPart, locate_in_convex};

/// The crate's seeded generator under this module's historical name.
pub use crate::split_mix::SplitMix64 as SplitMix;

/// Parameters of [`generate_toleranced`].
#[derive(Clone, Copy, Debug)]
pub struct GenParams {
    /// Vertices sampled for `P_I` (the hull may keep fewer).
    pub inner_vertices: usize,
    /// Vertices sampled for `P_E`.
    pub outer_vertices: usize,
    /// Radius range of `P_I`'s sample points.
    pub inner_radius: (f64, f64),
    /// `P_E` is the hull of every `P_I` vertex scaled by a factor in this
    /// range (and rotated by up to `jitter` radians) plus `outer_vertices`
    /// extra points at radius `outer_radius × max |v|`.
    pub zone: (f64, f64),
    /// Rotation jitter of the scaled vertices (radians).
    pub jitter: f64,
    /// Radius range of the extra `P_E` points, relative to `max |v|` of `P_I`.
    pub outer_radius: (f64, f64),
    /// Coordinates are multiples of `1/denominator`.
    pub denominator: i64,
}

impl Default for GenParams {
    fn default() -> Self {
        GenParams {
            inner_vertices: 7,
            outer_vertices: 2,
            inner_radius: (0.5, 1.0),
            zone: (1.01, 1.08),
            jitter: 0.02,
            outer_radius: (0.95, 1.05),
            denominator: 1024,
        }
    }
}

fn q(x: f64, den: i64) -> Rational {
    Rational::from_frac((x * den as f64).round() as i64, den).unwrap_or(Rational::ZERO)
}

fn ring(rng: &mut SplitMix, k: usize, r: (f64, f64), den: i64) -> Vec<QPoint> {
    let mut pts = Vec::with_capacity(k);
    for _ in 0..k {
        let a = rng.unit() * std::f64::consts::TAU;
        let rad = r.0 + (r.1 - r.0) * rng.unit();
        pts.push(QPoint::new(q(rad * a.cos(), den), q(rad * a.sin(), den)));
    }
    convex_hull(&pts)
}

/// A random valid toleranced part from `seed` (retries internally until the
/// sampled polygons pass validation; `None` after 64 failed tries).
pub fn generate_toleranced(seed: u64, p: &GenParams) -> Option<TolerancedPart> {
    let mut rng = SplitMix(seed);
    for _ in 0..64 {
        let inner = ring(&mut rng, p.inner_vertices, p.inner_radius, p.denominator);
        let vmax = inner
            .iter()
            .map(|v| v.approx().x.hypot(v.approx().y))
            .fold(0.0, f64::max);
        let mut opts = Vec::new();
        for v in &inner {
            let a = v.approx();
            let s = p.zone.0 + (p.zone.1 - p.zone.0) * rng.unit();
            let r = p.jitter * (2.0 * rng.unit() - 1.0);
            let (x, y) = (a.x * s, a.y * s);
            let (x, y) = (x * r.cos() - y * r.sin(), x * r.sin() + y * r.cos());
            opts.push(QPoint::new(q(x, p.denominator), q(y, p.denominator)));
        }
        let r = (p.outer_radius.0 * vmax, p.outer_radius.1 * vmax);
        opts.extend(ring(&mut rng, p.outer_vertices, r, p.denominator));
        let outer = convex_hull(&opts);
        let origin = QPoint::new(Rational::ZERO, Rational::ZERO);
        if let Ok(t) = TolerancedPart::new(
            inner,
            outer,
            origin,
            Some(format!("generated seed {seed}")),
            "generated",
        ) {
            return Some(t);
        }
    }
    None
}

/// The toleranced part with `P_E = (1 + ε) P_I` (zone width → 0 as ε → 0).
pub fn thin_zone(inner: &[QPoint], eps: &Rational) -> Option<TolerancedPart> {
    let s = Rational::ONE + eps;
    let outer: Vec<QPoint> = inner
        .iter()
        .map(|p| QPoint::new(&p.x * &s, &p.y * &s))
        .collect();
    TolerancedPart::new(
        inner.to_vec(),
        outer,
        QPoint::new(Rational::ZERO, Rational::ZERO),
        Some("thin zone".into()),
        "generated",
    )
    .ok()
}

/// A random instance `P` with `P_I ⊆ P ⊆ P_E`: the hull of `P_I`'s vertices
/// and `extra` random points of `P_E` (exact, counter-clockwise).
pub fn random_instance(part: &TolerancedPart, rng: &mut SplitMix, extra: usize) -> Vec<QPoint> {
    let mut pts = part.inner.clone();
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in &part.outer {
        let a = p.approx();
        lo = [lo[0].min(a.x), lo[1].min(a.y)];
        hi = [hi[0].max(a.x), hi[1].max(a.y)];
    }
    let mut tries = 0;
    while pts.len() < part.inner.len() + extra && tries < extra * 50 {
        tries += 1;
        // Bias towards the outer boundary: sample a vertex-ish point.
        let x = lo[0] + (hi[0] - lo[0]) * rng.unit();
        let y = lo[1] + (hi[1] - lo[1]) * rng.unit();
        let p = QPoint::new(q(x, 1 << 20), q(y, 1 << 20));
        if locate_in_convex(&p, &part.outer) != ConvexLocation::Outside {
            pts.push(p);
        }
    }
    // Occasionally use outer vertices themselves (extreme instances).
    for p in &part.outer {
        if rng.unit() < 0.3 {
            pts.push(p.clone());
        }
    }
    convex_hull(&pts)
}
