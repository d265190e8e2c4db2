//! Self-tests of the independent push/squeeze oracle (`tests/support/oracle.rs`).
//! Expected values are derived by hand or by brute force written here.

#[path = "support/oracle.rs"]
mod oracle;

use dashu::float::FBig;
use oracle::{
    Action, OraclePart, angle_dist, execute_plan, matches_any, sample_outcomes, settle_push,
    settle_push_squeeze, settle_squeeze,
};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

// ---------------------------------------------------------------------------
// independent brute-force helpers (no hull, plain f64)

struct Rng(u64);
impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

fn centroid_f64(p: &[(f64, f64)]) -> (f64, f64) {
    let n = p.len();
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (x0, y0) = p[i];
        let (x1, y1) = p[(i + 1) % n];
        let cr = x0 * y1 - x1 * y0;
        a += cr;
        cx += (x0 + x1) * cr;
        cy += (y0 + y1) * cr;
    }
    (cx / (3.0 * a), cy / (3.0 * a))
}

fn r_brute(verts: &[(f64, f64)], c: (f64, f64), psi: f64) -> f64 {
    let (cs, sn) = (psi.cos(), psi.sin());
    verts
        .iter()
        .map(|&(x, y)| (x - c.0) * cs + (y - c.1) * sn)
        .fold(f64::NEG_INFINITY, f64::max)
}

fn d_brute(verts: &[(f64, f64)], psi: f64) -> f64 {
    let (cs, sn) = (psi.cos(), psi.sin());
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &(x, y) in verts {
        let p = x * cs + y * sn;
        lo = lo.min(p);
        hi = hi.max(p);
    }
    hi - lo
}

/// Slow gradient descent on a fine grid: direction from a tiny central
/// difference, then march with step `h` while the function decreases.
/// `None` if the start direction is ambiguous.
fn grid_descent(fun: &dyn Fn(f64) -> f64, psi0: f64, h: f64) -> Option<f64> {
    let eps = 1e-7;
    let (a, b) = (fun(psi0 - eps), fun(psi0 + eps));
    if (a - b).abs() < 1e-13 {
        return None;
    }
    let s = if b < a { 1.0 } else { -1.0 };
    let mut psi = psi0;
    let mut val = fun(psi);
    let max_steps = (TAU / h) as usize + 2;
    for _ in 0..max_steps {
        let nxt = psi + s * h;
        let v = fun(nxt);
        if v >= val {
            break;
        }
        psi = nxt;
        val = v;
    }
    Some(oracle::wrap(psi))
}

/// Edge normal angle of CCW edge a -> b.
fn normal_angle(a: (f64, f64), b: (f64, f64)) -> f64 {
    oracle::wrap((-(b.0 - a.0)).atan2(b.1 - a.1))
}

/// Foot parameter of point p on the line a->b (0 at a, 1 at b).
fn foot_param(a: (f64, f64), b: (f64, f64), p: (f64, f64)) -> f64 {
    let t = (b.0 - a.0, b.1 - a.1);
    ((p.0 - a.0) * t.0 + (p.1 - a.1) * t.1) / (t.0 * t.0 + t.1 * t.1)
}

fn hp(x: f64) -> FBig {
    FBig::try_from(x).unwrap().with_precision(200).value()
}

/// |sin(angle between u(psi) and the normal of edge a->b)| evaluated with
/// 200-bit floats: the angular error of `psi` as an edge-normal direction.
fn flush_residual_hp(psi: f64, a: (f64, f64), b: (f64, f64)) -> f64 {
    let (s, c) = hp(psi).sin_cos();
    let tx = hp(b.0) - hp(a.0);
    let ty = hp(b.1) - hp(a.1);
    let len = tx.to_f64().value().hypot(ty.to_f64().value());
    let dot = tx * c + ty * s;
    dot.to_f64().value().abs() / len
}

fn rect() -> OraclePart {
    OraclePart::polygon(vec![(-1.0, -0.5), (1.0, -0.5), (1.0, 0.5), (-1.0, 0.5)]).unwrap()
}

// ---------------------------------------------------------------------------

#[test]
fn rectangle_push_settles_at_nearby_edge_normal() {
    let p = rect();
    assert_eq!(p.com(), (0.0, 0.0));
    assert_eq!(p.hull().len(), 4);
    let normals = [0.0, FRAC_PI_2, PI, 3.0 * FRAC_PI_2];
    for &n in &normals {
        for off in [1e-6, 1e-3, 0.1, 0.3, 0.45] {
            for sgn in [-1.0, 1.0] {
                let s = settle_push(&p, n + sgn * off);
                assert!(!s.degenerate_touch, "n={n} off={off}");
                assert!(
                    angle_dist(s.psi_star, n) < 1e-15,
                    "n={n} off={off} got {}",
                    s.psi_star
                );
                assert!((s.swept + sgn * off).abs() < 1e-12);
            }
        }
        // starting exactly on a stable equilibrium: no motion
        let s = settle_push(&p, n);
        assert!(angle_dist(s.psi_star, n) < 1e-15 && s.swept == 0.0 && !s.degenerate_touch);
    }
    // basins end at the vertex angles ±atan(1/2) (+π): just beyond one, the other normal
    let m = 0.5f64.atan2(1.0);
    assert!(angle_dist(settle_push(&p, m + 0.01).psi_star, FRAC_PI_2) < 1e-15);
    assert!(angle_dist(settle_push(&p, m - 0.01).psi_star, 0.0) < 1e-15);
    assert!(angle_dist(settle_push(&p, PI - m + 0.01).psi_star, PI) < 1e-15);
}

#[test]
fn unstable_points_are_flagged() {
    let p = rect();
    let m = 0.5f64.atan2(1.0); // vertex (1, 0.5): local max of r
    let s = settle_push(&p, m);
    assert!(s.degenerate_touch);
    assert_eq!(s.swept, 0.0);
    let a = settle_push(&p, m + 1e-11);
    let b = settle_push(&p, m - 1e-11);
    assert!(a.degenerate_touch && b.degenerate_touch);
    assert!(angle_dist(a.psi_star, FRAC_PI_2) < 1e-15);
    assert!(angle_dist(b.psi_star, 0.0) < 1e-15);
    // far enough: not flagged
    assert!(!settle_push(&p, m + 1e-8).degenerate_touch);
}

#[test]
fn triangles_settle_only_on_edges_with_foot_inside() {
    // right triangle (all feet inside) and an obtuse one (one foot outside)
    let tris = [
        vec![(0.0, 0.0), (3.0, 0.0), (0.0, 1.0)],
        vec![(0.0, 0.0), (10.0, 0.0), (11.0, 1.0)],
    ];
    for (ti, t) in tris.iter().enumerate() {
        let p = OraclePart::polygon(t.clone()).unwrap();
        let c = centroid_f64(t);
        assert!((p.com().0 - c.0).abs() < 1e-14 && (p.com().1 - c.1).abs() < 1e-14);
        let mut stable = Vec::new();
        let mut unstable = Vec::new();
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            let s = foot_param(a, b, c);
            if s > 0.0 && s < 1.0 {
                stable.push(normal_angle(a, b));
            } else {
                unstable.push(normal_angle(a, b));
            }
        }
        if ti == 0 {
            assert_eq!(stable.len(), 3);
        } else {
            assert_eq!(stable.len(), 2);
        }
        let mut reached = vec![false; stable.len()];
        for k in 0..2000 {
            let psi0 = TAU * (k as f64 + 0.37) / 2000.0;
            let s = settle_push(&p, psi0);
            assert!(!s.degenerate_touch);
            assert!(
                matches_any(s.psi_star, &stable, 1e-14),
                "tri {ti} psi0 {psi0} -> {}",
                s.psi_star
            );
            assert!(!matches_any(s.psi_star, &unstable, 1e-6));
            for (j, &st) in stable.iter().enumerate() {
                if angle_dist(s.psi_star, st) < 1e-14 {
                    reached[j] = true;
                }
            }
            // outcome is downhill and a local minimum of brute-force r
            let r = |x: f64| r_brute(t, c, x);
            assert!(r(s.psi_star) <= r(psi0) + 1e-15);
            assert!(r(s.psi_star + 1e-7) > r(s.psi_star) && r(s.psi_star - 1e-7) > r(s.psi_star));
        }
        assert!(reached.iter().all(|&x| x), "tri {ti}: {reached:?}");
    }
}

#[test]
fn semi_stable_edge_is_passed_through_and_flagged() {
    // centroid (1, 1/3) projects exactly onto vertex (1, 0) of the bottom edge
    let p = OraclePart::polygon(vec![(0.0, 0.0), (1.0, 0.0), (2.0, 1.0)]).unwrap();
    let bottom = 3.0 * FRAC_PI_2;
    let next = 7.0 * FRAC_PI_4; // edge (1,0)->(2,1)
    let s = settle_push(&p, bottom - 0.1);
    assert!(s.degenerate_touch);
    assert!(angle_dist(s.psi_star, next) < 1e-15, "{}", s.psi_star);
    // starting exactly there: moves on (semi-stable treated as not stable)
    let s = settle_push(&p, bottom);
    assert!(s.degenerate_touch);
    assert!(angle_dist(s.psi_star, next) < 1e-15);
    // far from it: clean
    let s = settle_push(&p, bottom + 0.1);
    assert!(!s.degenerate_touch);
    assert!(angle_dist(s.psi_star, next) < 1e-15);
}

#[test]
fn rectangle_squeeze() {
    let p = rect();
    // d(ψ) = 2|cos ψ| + |sin ψ|: minima at 0 and π/2 (mod π), maxima at ±atan(1/2) (mod π)
    let m = 0.5f64.atan2(1.0);
    for k in 0..720 {
        let psi0 = TAU * (k as f64 + 0.29) / 720.0;
        let s = settle_squeeze(&p, psi0);
        let rel = psi0 % PI; // in [0, π)
        let expect = if rel < m {
            psi0 - rel
        } else if rel > PI - m {
            psi0 - rel + PI
        } else {
            psi0 - rel + FRAC_PI_2
        };
        assert!(!s.degenerate_touch);
        assert!(
            angle_dist(s.psi_star, expect) < 1e-14,
            "psi0={psi0} got {} want {expect}",
            s.psi_star
        );
        let d = |x: f64| d_brute(p.hull(), x);
        assert!(d(s.psi_star) <= d(psi0) + 1e-15);
    }
    for (psi0, want) in [
        (0.3, 0.0),
        (0.5, FRAC_PI_2),
        (3.0, PI),
        (2.0, FRAC_PI_2),
        (TAU - 0.3, 0.0),
        (4.0, 3.0 * FRAC_PI_2),
    ] {
        assert!(
            angle_dist(settle_squeeze(&p, psi0).psi_star, want) < 1e-15,
            "{psi0}"
        );
    }
    assert!(settle_squeeze(&p, m).degenerate_touch);
    // a rectangle's push equilibria are squeeze equilibria: push-squeeze == push
    for k in 0..100 {
        let psi0 = 0.05 + k as f64 * 0.0613;
        assert_eq!(
            settle_push_squeeze(&p, psi0).psi_star,
            settle_push(&p, psi0).psi_star
        );
    }
}

/// Random convex polygon: points on a random ellipse at sorted random angles.
fn random_convex(rng: &mut Rng) -> Vec<(f64, f64)> {
    let k = 3 + (rng.next_u64() % 12) as usize;
    let (a, b) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0));
    let rot = rng.range(0.0, TAU);
    let (ox, oy) = (rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
    loop {
        let mut t: Vec<f64> = (0..k).map(|_| rng.range(0.0, TAU)).collect();
        t.sort_by(|x, y| x.partial_cmp(y).unwrap());
        let ok = (0..k).all(|i| {
            let d = if i + 1 < k {
                t[i + 1] - t[i]
            } else {
                t[0] + TAU - t[i]
            };
            d > 0.05 && d < PI - 0.05
        });
        if !ok {
            continue;
        }
        return t
            .iter()
            .map(|&s| {
                let (x, y) = (a * s.cos(), b * s.sin());
                (
                    ox + x * rot.cos() - y * rot.sin(),
                    oy + x * rot.sin() + y * rot.cos(),
                )
            })
            .collect();
    }
}

/// Smallest |sin| of the angle between an edge normal and the direction from
/// `q` to either endpoint: small means the foot of `q` is near an endpoint.
fn foot_margin(a: (f64, f64), b: (f64, f64), q: (f64, f64)) -> f64 {
    let t = (b.0 - a.0, b.1 - a.1);
    let lt = (t.0 * t.0 + t.1 * t.1).sqrt();
    let m = |v: (f64, f64)| {
        let w = (v.0 - q.0, v.1 - q.1);
        ((w.0 * t.0 + w.1 * t.1) / lt).abs() / (w.0 * w.0 + w.1 * w.1).sqrt()
    };
    m(a).min(m(b))
}

#[test]
fn event_simulation_matches_brute_force_grid_descent() {
    let mut rng = Rng(0x05ee_d0f0_ac1e);
    let h = 2e-4;
    let (mut compared, mut skipped, mut rejected) = (0usize, 0usize, 0usize);
    let mut max_resid = 0.0f64;
    let mut polys = 0;
    while polys < 30 {
        let v = random_convex(&mut rng);
        let c = centroid_f64(&v);
        let n = v.len();
        // reject near-degenerate polygons (a max within ~5e-3 rad of a min)
        let mut ok = true;
        for i in 0..n {
            let (a, b) = (v[i], v[(i + 1) % n]);
            if foot_margin(a, b, c) < 5e-3 {
                ok = false;
            }
            let nrm = normal_angle(a, b);
            let (cs, sn) = (nrm.cos(), nrm.sin());
            let anti = v
                .iter()
                .copied()
                .min_by(|p, q| {
                    (p.0 * cs + p.1 * sn)
                        .partial_cmp(&(q.0 * cs + q.1 * sn))
                        .unwrap()
                })
                .unwrap();
            if foot_margin(a, b, anti) < 5e-3 {
                ok = false;
            }
        }
        if !ok {
            rejected += 1;
            continue;
        }
        polys += 1;
        let p = OraclePart::polygon(v.clone()).unwrap();
        assert_eq!(p.hull().len(), n);
        let normals: Vec<f64> = (0..n).map(|i| normal_angle(v[i], v[(i + 1) % n])).collect();
        for _ in 0..40 {
            let psi0 = rng.range(0.0, TAU);
            for action in [Action::Push, Action::Squeeze] {
                let (s, brute) = match action {
                    Action::Push => (
                        settle_push(&p, psi0),
                        grid_descent(&|x| r_brute(&v, c, x), psi0, h),
                    ),
                    _ => (
                        settle_squeeze(&p, psi0),
                        grid_descent(&|x| d_brute(&v, x), psi0, h),
                    ),
                };
                let Some(bf) = brute else {
                    skipped += 1;
                    continue;
                };
                if s.degenerate_touch {
                    skipped += 1;
                    continue;
                }
                compared += 1;
                assert!(
                    angle_dist(s.psi_star, bf) <= 1.01 * h,
                    "{action:?} poly {v:?} psi0 {psi0}: oracle {} brute {bf}",
                    s.psi_star
                );
                // swept direction/amount consistent with the brute-force march
                assert!(angle_dist(oracle::wrap(psi0 + s.swept), s.psi_star) < 1e-12);
                // accuracy: the settled direction is an edge normal (either jaw)
                let resid = normals
                    .iter()
                    .map(|&nn| angle_dist(s.psi_star, nn).min(angle_dist(s.psi_star + PI, nn)))
                    .fold(f64::INFINITY, f64::min);
                let (cs, sn) = (s.psi_star.cos(), s.psi_star.sin());
                let (edge, flush) = (0..n)
                    .map(|i| {
                        let (a, b) = (v[i], v[(i + 1) % n]);
                        let t = (b.0 - a.0, b.1 - a.1);
                        (
                            i,
                            ((t.0 * cs + t.1 * sn) / (t.0 * t.0 + t.1 * t.1).sqrt()).abs(),
                        )
                    })
                    .fold((0, f64::INFINITY), |x, y| if y.1 < x.1 { y } else { x });
                assert!(
                    resid < 1e-13 && flush < 1e-13,
                    "resid {resid} flush {flush}"
                );
                let flush = flush_residual_hp(s.psi_star, v[edge], v[(edge + 1) % n]);
                assert!(flush < 2e-15, "hp flush {flush}");
                max_resid = max_resid.max(flush);
            }
        }
    }
    eprintln!(
        "brute-force comparison: {compared} compared, {skipped} skipped, {rejected} polygons rejected; \
         max angular error of psi* (200-bit check) {max_resid:e} rad"
    );
    assert!(compared > 2000);
    assert!(skipped < compared / 50);
}

#[test]
fn l_shape_with_hole_uses_region_com_and_hull() {
    let outline = vec![
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, 1.0),
        (1.0, 1.0),
        (1.0, 3.0),
        (0.0, 3.0),
    ];
    let hole = vec![(2.5, 0.25), (3.5, 0.25), (3.5, 0.75), (2.5, 0.75)];
    let p = OraclePart::new(outline.clone(), vec![hole.clone()], None).unwrap();
    // area 6 - 0.5; moments by hand: c = (7.5/5.5, 5.75/5.5) = (15/11, 23/22)
    let c = (15.0 / 11.0, 23.0 / 22.0);
    assert!((p.com().0 - c.0).abs() < 1e-15 && (p.com().1 - c.1).abs() < 1e-15);
    assert_eq!(p.hull().len(), 5);
    assert!(!p.hull().contains(&(1.0, 1.0)));
    // hole orientation does not matter
    let mut hole_cw = hole.clone();
    hole_cw.reverse();
    let p2 = OraclePart::new(outline.clone(), vec![hole_cw], None).unwrap();
    assert_eq!(p2.com(), p.com());
    // stable: bottom (3π/2), diagonal (4,1)->(1,3) (atan2(3,2)), left (π);
    // unstable (foot outside): right edge (0), top edge (π/2)
    let diag = 3f64.atan2(2.0);
    let stable = [3.0 * FRAC_PI_2, diag, PI];
    let mut reached = [false; 3];
    let r = |x: f64| r_brute(&outline, c, x);
    for k in 0..3000 {
        let psi0 = TAU * (k as f64 + 0.61) / 3000.0;
        let s = settle_push(&p, psi0);
        assert!(!s.degenerate_touch);
        assert!(
            matches_any(s.psi_star, &stable, 1e-15),
            "psi0 {psi0} -> {}",
            s.psi_star
        );
        for (j, &st) in stable.iter().enumerate() {
            reached[j] |= angle_dist(s.psi_star, st) < 1e-15;
        }
        assert!(r(s.psi_star) <= r(psi0) + 1e-15);
    }
    assert!(reached.iter().all(|&x| x));
    for psi0 in [0.01, -0.01, FRAC_PI_2 + 0.01, FRAC_PI_2 - 0.01] {
        assert!(
            angle_dist(settle_push(&p, psi0).psi_star, diag) < 1e-15,
            "{psi0}"
        );
    }
    // COM override inside the vertical bar makes the top edge stable
    let q = OraclePart::new(outline.clone(), vec![hole], Some((0.5, 2.5))).unwrap();
    assert_eq!(q.com(), (0.5, 2.5));
    for psi0 in [FRAC_PI_2 + 0.01, FRAC_PI_2 - 0.01] {
        assert!(
            angle_dist(settle_push(&q, psi0).psi_star, FRAC_PI_2) < 1e-15,
            "{psi0}"
        );
    }
    // squeeze outcomes are local minima of d on the hull
    for k in 0..500 {
        let psi0 = TAU * (k as f64 + 0.5) / 500.0;
        let s = settle_squeeze(&p, psi0);
        if s.degenerate_touch {
            continue;
        }
        let d = |x: f64| d_brute(&outline, x);
        assert!(d(s.psi_star + 1e-7) > d(s.psi_star) && d(s.psi_star - 1e-7) > d(s.psi_star));
        assert!(d(s.psi_star) <= d(psi0) + 1e-15);
    }
}

#[test]
fn execute_plan_bookkeeping_on_rectangle() {
    let p = rect();
    // push map: (-m, m) -> 0, (m, π-m) -> π/2, (π-m, π+m) -> π, (π+m, 2π-m) -> 3π/2
    // plan β = [0, π/4]; by hand:
    //   φ0=0.2: ψ=-0.2 -> 0, φ=0;      ψ=π/4 -> π/2,  φ=-π/4 = 7π/4
    //   φ0=1.0: ψ=-1 -> 3π/2, φ=π/2;   ψ=-π/4 -> 3π/2, φ=-5π/4 = 3π/4
    //   φ0=3.0: ψ=-3 -> π, φ=π;        ψ=-3π/4 -> 3π/2, φ=3π/4
    //   φ0=4.0: ψ=-4 -> π/2, φ=3π/2;   ψ=-5π/4 -> π/2, φ=7π/4
    let plan = [0.0, FRAC_PI_4];
    for (phi0, want) in [
        (0.2, 7.0 * FRAC_PI_4),
        (1.0, 3.0 * FRAC_PI_4),
        (3.0, 3.0 * FRAC_PI_4),
        (4.0, 7.0 * FRAC_PI_4),
    ] {
        let (phi, d) = execute_plan(&p, Action::Push, &plan, phi0);
        assert!(!d);
        assert!(
            angle_dist(phi, want) < 1e-14,
            "phi0 {phi0}: {phi} want {want}"
        );
    }
    let (phi, _) = execute_plan(&p, Action::Push, &plan[..1], 1.0);
    assert!(angle_dist(phi, FRAC_PI_2) < 1e-15);
    let out = sample_outcomes(&p, Action::Push, &plan, 1000);
    assert_eq!(out.len(), 1000);
    let finals = [3.0 * FRAC_PI_4, 7.0 * FRAC_PI_4];
    assert!(
        out.iter()
            .all(|&(_, f, d)| !d && matches_any(f, &finals, 1e-14))
    );
    assert!(
        finals
            .iter()
            .all(|&t| out.iter().any(|&(_, f, _)| angle_dist(f, t) < 1e-14))
    );
    // phi0 evenly spaced with jitter, all distinct in [0, 2π)
    assert!(out.windows(2).all(|w| w[1].0 > w[0].0) && out[0].0 > 0.0 && out[999].0 < TAU);
    // first step alone leaves the four edge orientations
    let one = sample_outcomes(&p, Action::Push, &plan[..1], 400);
    let four = [0.0, FRAC_PI_2, PI, 3.0 * FRAC_PI_2];
    assert!(one.iter().all(|&(_, f, _)| matches_any(f, &four, 1e-15)));
    // squeeze β = [0]: φ0=0.2: ψ=-0.2 -> 0, φ=0; φ0=1.0: ψ=-1 -> 3π/2, φ=π/2
    let (phi, _) = execute_plan(&p, Action::Squeeze, &[0.0], 0.2);
    assert!(angle_dist(phi, 0.0) < 1e-15);
    let (phi, _) = execute_plan(&p, Action::Squeeze, &[0.0], 1.0);
    assert!(angle_dist(phi, FRAC_PI_2) < 1e-15);
    // push-squeeze == push here
    let a = sample_outcomes(&p, Action::PushSqueeze, &plan, 300);
    let b = sample_outcomes(&p, Action::Push, &plan, 300);
    assert_eq!(a, b);
}

#[test]
fn large_star_polygon_descends_monotonically() {
    let mut rng = Rng(42);
    let n = 400;
    let v: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            let r = 1.0 + 0.3 * rng.unit();
            (r * t.cos() + 0.25, 0.6 * r * t.sin() - 0.1)
        })
        .collect();
    let c = centroid_f64(&v);
    let start = std::time::Instant::now();
    let p = OraclePart::polygon(v.clone()).unwrap();
    let built = start.elapsed();
    assert!((p.com().0 - c.0).abs() < 1e-13 && (p.com().1 - c.1).abs() < 1e-13);
    let start = std::time::Instant::now();
    let mut flagged = 0;
    let samples = 1000;
    for k in 0..samples {
        let psi0 = TAU * (k as f64 + 0.123) / samples as f64;
        for (sq, s) in [
            (false, settle_push(&p, psi0)),
            (true, settle_squeeze(&p, psi0)),
        ] {
            if s.degenerate_touch {
                flagged += 1;
                continue;
            }
            let fun = |x: f64| {
                if sq {
                    d_brute(&v, x)
                } else {
                    r_brute(&v, c, x)
                }
            };
            assert!(angle_dist(oracle::wrap(psi0 + s.swept), s.psi_star) < 1e-12);
            let steps = 64;
            let mut prev = fun(psi0);
            for j in 1..=steps {
                let x = psi0 + s.swept * j as f64 / steps as f64;
                let val = fun(x);
                assert!(val <= prev + 1e-13, "not monotone (sq={sq}) psi0={psi0}");
                prev = val;
            }
            let f0 = fun(s.psi_star);
            assert!(fun(s.psi_star + 1e-6) >= f0 - 1e-14 && fun(s.psi_star - 1e-6) >= f0 - 1e-14);
        }
    }
    eprintln!(
        "400-gon: hull {} vertices, built in {built:?}, {} settles in {:?}, {flagged} flagged",
        p.hull().len(),
        2 * samples,
        start.elapsed()
    );
    assert!(flagged < 10);

    // 500-gon in convex position (hull = all vertices): cost per construction / settle
    let v: Vec<(f64, f64)> = (0..500)
        .map(|i| {
            let t = TAU * (i as f64 + 0.3 * rng.unit()) / 500.0;
            (2.0 * t.cos(), t.sin())
        })
        .collect();
    let c = centroid_f64(&v);
    let start = std::time::Instant::now();
    let p = OraclePart::polygon(v.clone()).unwrap();
    let built = start.elapsed();
    assert_eq!(p.hull().len(), 500);
    let start = std::time::Instant::now();
    let outs: Vec<_> = (0..1000)
        .map(|k| {
            let psi0 = TAU * (k as f64 + 0.77) / 1000.0;
            (settle_push(&p, psi0), settle_squeeze(&p, psi0))
        })
        .collect();
    let elapsed = start.elapsed();
    for (a, b) in outs {
        if !a.degenerate_touch {
            let r = |x: f64| r_brute(&v, c, x);
            assert!(r(a.psi_star + 1e-7) >= r(a.psi_star) && r(a.psi_star - 1e-7) >= r(a.psi_star));
        }
        if !b.degenerate_touch {
            let d = |x: f64| d_brute(&v, x);
            assert!(d(b.psi_star + 1e-7) >= d(b.psi_star) && d(b.psi_star - 1e-7) >= d(b.psi_star));
        }
    }
    eprintln!("convex 500-gon: built in {built:?}, 2000 settles in {elapsed:?}");
}

#[test]
fn com_outside_hull_and_com_on_vertex() {
    let outline = vec![(-1.0, -0.5), (1.0, -0.5), (1.0, 0.5), (-1.0, 0.5)];
    // COM outside the hull, nearest hull point the vertex (1, 0.5): r has a
    // smooth local minimum at the angle of (c − v), atan2(1.5, 2)
    let c = (3.0, 2.0);
    let p = OraclePart::new(outline.clone(), vec![], Some(c)).unwrap();
    let m = 1.5f64.atan2(2.0);
    for psi0 in [0.05, 0.3, 1.0, 1.5] {
        let s = settle_push(&p, psi0);
        assert!(!s.degenerate_touch);
        assert!(
            angle_dist(s.psi_star, m) < 1e-15,
            "{psi0} -> {}",
            s.psi_star
        );
    }
    let r = |x: f64| r_brute(&outline, c, x);
    assert!(r(m + 1e-6) > r(m) && r(m - 1e-6) > r(m));
    // COM exactly on a hull vertex: r is constant (0) on that cone; the walk
    // stops where it enters it, flagged
    let q = OraclePart::new(outline, vec![], Some((1.0, 0.5))).unwrap();
    let s = settle_push(&q, 0.3);
    assert!(s.degenerate_touch && s.psi_star == 0.3);
    assert!(settle_push(&q, PI + 0.2).degenerate_touch);
}

#[test]
fn helpers_and_invalid_input() {
    assert!(angle_dist(0.1, TAU - 0.1) - 0.2 < 1e-15);
    assert!((angle_dist(0.0, PI) - PI).abs() < 1e-15);
    assert!(matches_any(TAU - 1e-12, &[0.0], 1e-11));
    assert!(!matches_any(1.0, &[0.0, 2.0], 0.5));
    assert!(oracle::wrap(-1e-20) < TAU && oracle::wrap(-1e-20) >= 0.0);
    assert!(oracle::wrap(7.0 * TAU + 0.5) - 0.5 < 1e-14);
    assert!(OraclePart::polygon(vec![(0.0, 0.0), (1.0, 0.0)]).is_err());
    assert!(OraclePart::polygon(vec![(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]).is_err());
    assert!(OraclePart::polygon(vec![(0.0, 0.0), (f64::NAN, 0.0), (0.0, 1.0)]).is_err());
    let p = rect();
    let s = settle_push(&p, f64::NAN);
    assert!(s.psi_star.is_nan() && s.degenerate_touch);
    // clockwise outline is accepted
    let cw = OraclePart::polygon(vec![(-1.0, 0.5), (1.0, 0.5), (1.0, -0.5), (-1.0, -0.5)]).unwrap();
    assert_eq!(cw.com(), (0.0, 0.0));
    assert_eq!(settle_push(&cw, 0.3).psi_star, 0.0);
}
