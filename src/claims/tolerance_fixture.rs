//! Claims of Chen et al., *Shape tolerance in feeding and fixturing*
//! (`papers/shape-tolerance-feeding-fixturing.md`), §4 fixturing: the
//! model, the tolerance class, Eqs. 5–8, the O(1) max-ε algorithm, the
//! Fig. 15 convexity counterexample, Table 2 and the Fig. 19 observation.
//! The computations are in `crate::tolerance::fixture_*`; the certified
//! brackets are cached (they feed several claims and their certificates).

use std::sync::OnceLock;

use serde_json::{Value, json};

use crate::exact::{Rational, Sign};
use crate::geom::{Part, Point, convex_hull};
use crate::io::{parse_part_json, part_to_json};
use crate::split_mix::SplitMix64;
use crate::tolerance::fixture_class::FixtureClass;
use crate::tolerance::fixture_convexity::fig15;
use crate::tolerance::fixture_design::tolerance_curve;
use crate::tolerance::fixture_frame::{Surd, SurdField};
use crate::tolerance::fixture_model::{
    FixtureDesign, corrected_condition, immobilised, printed_condition, rational_points,
};
use crate::tolerance::fixture_radius::{CertifiedRadius, Defeat, certified_radius};
use crate::tolerance::fixture_table2::{run_table2, table2_cases, table2_markdown};

use super::artifacts::FamilyCertificate;
use super::registry::{Claim, ClaimContext, ClaimKind, Evidence};
use super::tolerance_fixture_equations as equations;

const PAPER: &str = "shape-tolerance-feeding-fixturing.md";

/// Monte Carlo trials per level in the registered Table 2 claim (the paper
/// uses 5 000; `pushproof fixture-table2 --trials 5000` runs the full table).
pub const CLAIM_TRIALS: usize = 1000;

/// The registered §4 claims.
pub(crate) static CLAIMS: [Claim; 10] = [
    Claim {
        id: "tol.fixture.model",
        paper: PAPER,
        section: "§4, Fig. 13",
        statement: "The condition for the right angle fixel and clamp to immobilize the part is that the normal of the clamp edge at the clamp contact point intersects the fixturing segment f1f2.",
        kind: ClaimKind::Observation,
        check: check_model,
        test: "claims_tolerance_fixture::tol_fixture_model",
    },
    Claim {
        id: "tol.fixture.class",
        paper: PAPER,
        section: "§4.1, Fig. 14",
        statement: "P' ∈ Δ(P, ε) if we can place part P' such that c' is coincident with c, the bottom edges are aligned, and all the vertices of P' are within a square of size ε around the corresponding vertices of the nominal part P. It is easy to check if a candidate P' ∈ Δ(P, ε) in O(n) time.",
        kind: ClaimKind::Definition,
        check: check_class,
        test: "claims_tolerance_fixture::tol_fixture_class",
    },
    Claim {
        id: "tol.fixture.eq5",
        paper: PAPER,
        section: "§4.4, Eq. 5",
        statement: "Because the normal is perpendicular to the clamp edge, (y − h)/(x2 − x2) = (x2 − x3)/h = tan θ.",
        kind: ClaimKind::Observation,
        check: equations::check_eq5,
        test: "claims_tolerance_fixture::tol_fixture_eq5",
    },
    Claim {
        id: "tol.fixture.eq6",
        paper: PAPER,
        section: "§4.4, Eq. 6",
        statement: "From Equation 5, we eliminate x2 and get x3 = x1 + (y − h) cot θ − h tan θ.",
        kind: ClaimKind::Observation,
        check: equations::check_eq6,
        test: "claims_tolerance_fixture::tol_fixture_eq6",
    },
    Claim {
        id: "tol.fixture.eq7",
        paper: PAPER,
        section: "§4.4, Eq. 7",
        statement: "Take the derivative of x3 on θ and set it to be 0: −(y − h)/sin²θ − h/cos²θ = 0.",
        kind: ClaimKind::Observation,
        check: equations::check_eq7,
        test: "claims_tolerance_fixture::tol_fixture_eq7",
    },
    Claim {
        id: "tol.fixture.eq8",
        paper: PAPER,
        section: "§4.4, Eq. 8",
        statement: "Solving Equation 7, we get θ = arctan √(1 − y/h). Equation 8 has at most one solution in [0, π/2].",
        kind: ClaimKind::Observation,
        check: equations::check_eq8,
        test: "claims_tolerance_fixture::tol_fixture_eq8",
    },
    Claim {
        id: "tol.fixture.max-eps",
        paper: PAPER,
        section: "§4.4",
        statement: "For each fixed endpoint we only need to consider at most three directions … a total of 8 clamp edges and 2 points (f1(ε) and f2(ε)) … This leads to a system with a constant number of equations from which we can compute the largest ε in which the fixture design will work for all parts in Δ(P, ε) (assuming no topological change). Since only five vertices are relevant in the calculation of ε, the complexity of this algorithm is O(1).",
        kind: ClaimKind::Observation,
        check: check_max_eps,
        test: "claims_tolerance_fixture::tol_fixture_max_eps",
    },
    Claim {
        id: "tol.fixture.fig15-convexity",
        paper: PAPER,
        section: "§4.3, Fig. 15",
        statement: "(The convexity intuition that §4.3 refutes:) If P and P'' differ only in one vertex, at A in P and A'' in P'', and both are held with the same fixture, then every polygon with that vertex on the segment AA'' is held with the same fixture (the x-coordinate where the clamp normal meets the fixturing segment changes monotonically).",
        kind: ClaimKind::Figure,
        check: check_fig15,
        test: "claims_tolerance_fixture::tol_fixture_fig15_convexity",
    },
    Claim {
        id: "tol.fixture.table2",
        paper: PAPER,
        section: "§4.5, Table 2",
        statement: "Results for 4 nominal parts, 5000 trials each: the percentage of polygons that cannot be immobilized by the nominal plan at 1.0ε … 1.4ε; the first column corresponds to polygons in the computed tolerance class (no failures); the numerical experiment suggests that the tolerance zone we compute provides a tight bound.",
        kind: ClaimKind::Table,
        check: check_table2,
        test: "claims_tolerance_fixture::tol_fixture_table2",
    },
    Claim {
        id: "tol.fixture.fig19",
        paper: PAPER,
        section: "§4.5, Fig. 19",
        statement: "The same part may have very different tolerance zones for different fixture plans: the two parts in Figure 19 are identical but the clamp height is different, and the radius of the tolerance class in (b) is significantly larger than in (a); small changes in fixture design can produce counterintuitive effects on shape tolerance.",
        kind: ClaimKind::Figure,
        check: check_fig19,
        test: "claims_tolerance_fixture::tol_fixture_fig19",
    },
];

pub(crate) fn q(n: i64, d: i64) -> Rational {
    Rational::from_frac(n, d).unwrap_or(Rational::ZERO)
}

pub(crate) fn pts_json(v: &[Point<Rational>]) -> Value {
    json!(
        v.iter()
            .map(|p| [p.x.to_exact_string(), p.y.to_exact_string()])
            .collect::<Vec<_>>()
    )
}

/// The Table 2 parts and designs, parsed.
pub fn cases() -> Vec<(String, Part, FixtureDesign)> {
    table2_cases()
        .into_iter()
        .filter_map(|(label, text, d)| {
            parse_part_json(text, label)
                .ok()
                .map(|p| (label.to_string(), p, d))
        })
        .collect()
}

/// The certified brackets of the Table 2 designs (computed once).
type Bracket = (String, Part, Result<CertifiedRadius, String>);

fn brackets() -> &'static Vec<Bracket> {
    static CELL: OnceLock<Vec<Bracket>> = OnceLock::new();
    CELL.get_or_init(|| {
        cases()
            .into_iter()
            .map(|(l, p, d)| {
                let r = certified_radius(&p, &d).map_err(|e| e.to_string());
                (l, p, r)
            })
            .collect()
    })
}

/// Random fixture-frame polygons: bottom `(−a, 0)–(a, 0)`, 3–6 random
/// points above, convex hull.
fn random_polygon(rng: &mut SplitMix64) -> Option<Vec<Point<Rational>>> {
    let r = |rng: &mut SplitMix64, lo: i64, hi: i64| {
        lo + (rng.next_u64() % (hi - lo + 1) as u64) as i64
    };
    let a = q(r(rng, 4, 40), 2);
    let mut pts = vec![
        Point::new(-&a, Rational::ZERO),
        Point::new(a.clone(), Rational::ZERO),
    ];
    let k = r(rng, 3, 6);
    for _ in 0..k {
        pts.push(Point::new(q(r(rng, -120, 120), 4), q(r(rng, 1, 160), 4)));
    }
    let h = convex_hull(&pts);
    let start = h.iter().position(|p| p == &pts[0])?;
    let n = h.len();
    let v: Vec<_> = (0..n).map(|i| h[(start + i) % n].clone()).collect();
    (n >= 4 && v[1] == pts[1]).then_some(v)
}

fn check_model(ctx: &ClaimContext) -> Evidence {
    let f = SurdField::rationals();
    let mut rng = SplitMix64::new(ctx.seed ^ 0xF1);
    let (mut tested, mut agree, mut corrected_ok) = (0usize, 0usize, 0usize);
    let mut first_down: Option<Value> = None;
    let mut first_other: Option<Value> = None;
    let mut down = 0usize;
    let mut other = 0usize;
    for _ in 0..(ctx.parts * 10) {
        let Some(v) = random_polygon(&mut rng) else {
            continue;
        };
        let top = v.iter().map(|p| p.y.clone()).max().unwrap_or(Rational::ONE);
        let h = &top * &q((rng.next_u64() % 997 + 1) as i64, 999);
        let sv = rational_points(&v);
        let Ok((truth, l)) = immobilised(&f, &sv, &Surd::rational(h.clone())) else {
            continue;
        };
        let (Some(printed), Some(corr)) = (
            printed_condition(&f, &sv, &l),
            corrected_condition(&f, &sv, &l),
        ) else {
            continue;
        };
        tested += 1;
        if corr == truth {
            corrected_ok += 1;
        } else {
            return Evidence::NotCheckable {
                reason: format!(
                    "internal: the corrected condition disagrees with the form-closure test on {:?} at H = {h} (a defect)",
                    v
                ),
            };
        }
        if printed == truth {
            agree += 1;
        } else {
            let inst = json!({"polygon_fixture_frame": pts_json(&v), "clamp_height": h.to_exact_string(), "clamp_edge": l.clamp_edge, "printed_condition": printed, "immobilised": truth, "clamp_normal": [l.normal.x.a.to_exact_string(), l.normal.y.a.to_exact_string()]});
            if f.sign(&l.normal.y) != Sign::Positive {
                down += 1;
                first_down.get_or_insert(inst);
            } else {
                other += 1;
                first_other.get_or_insert(inst);
            }
        }
    }
    // The explicit instance: a clamp on the downward-facing edge (4,0)→(8,3).
    let v: Vec<Point<Rational>> = [(-4, 0), (4, 0), (8, 3), (2, 10), (-6, 5)]
        .iter()
        .map(|&(x, y)| Point::new(q(x, 1), q(y, 1)))
        .collect();
    let sv = rational_points(&v);
    let h = Surd::rational(Rational::ONE);
    let explicit = match immobilised(&f, &sv, &h) {
        Ok((truth, l)) => (printed_condition(&f, &sv, &l), truth, l),
        Err(e) => {
            return Evidence::NotCheckable {
                reason: format!("explicit instance does not load: {e:?}"),
            };
        }
    };
    let detail = format!(
        "Exact test on {tested} random loaded polygons (fixture frame, rational): the printed condition (normal line meets the closed segment f1f2) agrees with the exact form-closure test (contact wrenches positively span ℝ³) on {agree}; it says \"immobilised\" wrongly on {down} where the clamp lands on a downward-facing edge of the lower right chain (outward normal n_y < 0: the part lifts straight up, sliding along the vertical arm) and differs on {other} others. \
         The corrected condition — n_y > 0 and x1 < x3 < x2 (open segment), derived from the null vector λ = (n_y(x2−x3), n_y(x3−x1), n_x(x2−x1), x2−x1) of the wrench matrix — agrees on all {corrected_ok}. \
         Instance: polygon (−4,0),(4,0),(8,3),(2,10),(−6,5), clamp height 1 on edge (4,0)→(8,3): x3 = 7/3 ∈ [−4, 4], printed condition {:?}, immobilised {}.",
        explicit.0, explicit.1
    );
    if explicit.0 == Some(true) && !explicit.1 {
        Evidence::Refuted {
            detail,
            instance: json!({
                "polygon_fixture_frame": pts_json(&v),
                "clamp_height": "1",
                "clamp_edge": explicit.2.clamp_edge,
                "x3": "7/3",
                "fixturing_segment": {"x1": "-4", "x2": "4", "y": "5"},
                "printed_condition": true,
                "immobilised": false,
                "random_disagreement_down": first_down,
                "random_disagreement_other": first_other,
            }),
        }
    } else {
        Evidence::NotCheckable {
            reason: format!("the explicit instance behaves unexpectedly: {detail}"),
        }
    }
}

fn check_class(ctx: &ClaimContext) -> Evidence {
    let mut accepted = 0usize;
    let mut rejected = 0usize;
    for (label, _, r) in brackets() {
        let Ok(cr) = r else {
            return Evidence::NotCheckable {
                reason: format!(
                    "part {label}: {}",
                    r.as_ref().err().cloned().unwrap_or_default()
                ),
            };
        };
        let Some(class) = FixtureClass::new(&cr.placed, cr.eps_lo.clone()) else {
            continue;
        };
        let f = &cr.placed.frame.field;
        let mut rng = SplitMix64::new(ctx.seed ^ 0xC1A5);
        for _ in 0..40 {
            let Some(m) = class.sample(&Rational::ONE, &mut rng) else {
                continue;
            };
            // Independent exact check: (x − X)² ≤ ε² coordinate-wise.
            let e2 = Surd::rational(cr.eps_lo.square());
            let inside = m.iter().zip(&cr.placed.frame.vertices).all(|(p, n)| {
                [(&p.x, &n.x), (&p.y, &n.y)].iter().all(|(a, b)| {
                    let d = f.sub(&Surd::rational((*a).clone()), b);
                    f.le(&f.mul(&d, &d), &e2)
                })
            });
            if class.member(&m).is_ok() != inside {
                return Evidence::Refuted {
                    detail: format!(
                        "internal: membership test disagrees with the squared-distance check on part {label}"
                    ),
                    instance: json!({"member": pts_json(&m)}),
                };
            }
            accepted += 1;
            // Push vertex 2 just outside its square: must be rejected.
            let mut out = m.clone();
            out[2].x = &class.nominal[2].0.hi + &(&cr.eps_lo * &q(1001, 1000));
            if class.member(&out).is_ok() {
                return Evidence::Refuted {
                    detail: format!(
                        "membership test accepts a vertex outside its square (part {label})"
                    ),
                    instance: json!({"candidate": pts_json(&out)}),
                };
            }
            rejected += 1;
        }
    }
    Evidence::ConfirmedExact {
        detail: format!(
            "Δ(P, ε) implemented in the fixture frame of v1v2 (origin at its midpoint, x-axis along it); \"square of size ε\" read as half-side ε (side 2ε), matching the tables' \"tolerance radius\". The O(n) test (bottom edge (−a',0)–(a',0), each vertex in its square decided exactly in ℚ(√D), strict convexity) accepted {accepted} sampled members, agreeing with an independent squared-distance check, and rejected {rejected} candidates with one vertex moved 0.1 % outside (4 Table 2 parts, ε = certified ε_lo)."
        ),
    }
}

fn bracket_line(label: &str, cr: &CertifiedRadius) -> String {
    format!(
        "part {label} (bottom {}, clamp {}, H = {}): ε_paper = {:.7}, ε_lo = {} ({:.7}), ε_hi = {}, bound {:?}",
        cr.placed.design.bottom_edge,
        cr.placed.design.clamp_edge,
        cr.placed.design.height.to_exact_string(),
        cr.paper.eps,
        cr.eps_lo.to_exact_string(),
        cr.eps_lo.to_f64(),
        cr.eps_hi
            .as_ref()
            .map(|(e, _, d)| format!("{} ({:.7}, {:?})", e.to_exact_string(), e.to_f64(), d))
            .unwrap_or_else(|| "not found".into()),
        cr.paper.bound
    )
}

fn check_max_eps(_ctx: &ClaimContext) -> Evidence {
    let mut lines = Vec::new();
    for (label, _, r) in brackets() {
        let cr = match r {
            Ok(c) => c,
            Err(e) => {
                return Evidence::NotCheckable {
                    reason: format!("part {label}: {e}"),
                };
            }
        };
        let Some((hi, member, defeat)) = &cr.eps_hi else {
            return Evidence::NotCheckable {
                reason: format!("part {label}: no failing member found above ε_lo"),
            };
        };
        let lo = cr.eps_lo.to_f64();
        let hif = hi.to_f64();
        if cr.paper.eps > hif {
            return Evidence::Refuted {
                detail: format!(
                    "The O(1) algorithm's ε = {:.7} exceeds ε_hi = {hif:.7}: the design is defeated ({defeat:?}) by an exact member of Δ(P, ε_hi). {}",
                    cr.paper.eps,
                    bracket_line(label, cr)
                ),
                instance: json!({"part": label, "epsilon_hi": hi.to_exact_string(), "member_fixture_frame": pts_json(member)}),
            };
        }
        if cr.paper.eps < lo {
            return Evidence::Refuted {
                detail: format!(
                    "The O(1) algorithm's ε = {:.7} is below the certified ε_lo = {lo:.7} (it is not the largest ε). {}",
                    cr.paper.eps,
                    bracket_line(label, cr)
                ),
                instance: json!({"part": label, "epsilon_lo": cr.eps_lo.to_exact_string()}),
            };
        }
        lines.push(bracket_line(label, cr));
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "The printed algorithm (4 common tangents through the extreme corners + Eq. 8 at each extreme corner, Eq. 6 for x3, both extreme segment heights, bisection on ε, capped by the §4.2 restrictions) lies inside the certified bracket on every design: {}. ε_lo is proved for every member by exact interval branch and bound (certificate `fixture-tolerance`, checked by `pushproof check`); ε_hi by an exact member the exact immobilisation test rejects. Note: the fixture margin itself needs only v1, v2, v_p, v_c1, v_c2 (O(1)), but the §4.2 restriction that v_p stays the contact vertex compares v_p with every other vertex, so the complete computation is O(n).",
            lines.join("; ")
        ),
    }
}

fn check_fig15(_ctx: &ClaimContext) -> Evidence {
    let fig = fig15();
    let Some(samples) = fig.samples(8) else {
        return Evidence::NotCheckable {
            reason: "the Fig. 15 configuration does not load".into(),
        };
    };
    let (first, last) = (&samples[0], &samples[samples.len() - 1]);
    let mid = &samples[samples.len() / 2];
    let xs: Vec<String> = samples
        .iter()
        .map(|s| {
            format!(
                "λ={}: x3={}{}",
                s.lambda.to_exact_string(),
                s.x3.to_exact_string(),
                if s.immobilised { "" } else { " (not held)" }
            )
        })
        .collect();
    if first.immobilised && last.immobilised && !mid.immobilised && first.x3 == last.x3 {
        Evidence::Refuted {
            detail: format!(
                "As §4.3 shows, the intuition fails. Exact instance (fixture frame): P = (−1/5,0),(1/5,0),(6,12),(−2,16),(−6,10); P'' moves v_c2 = (−2,16) to (0,18); clamp height 14, fixturing segment [−1/5, 1/5] at y = 10. The normals of both end polygons meet the segment at Q = (0, 10) and both are immobilised (exact form-closure test), but along v_c2 v_c2'' x3 rises and falls: {}. The midpoint polygon (v_c2' = (−1,17), x3 = 12/35 > 1/5) is not immobilised.",
                xs.join(", ")
            ),
            instance: fig.to_json(&samples),
        }
    } else {
        Evidence::NotCheckable {
            reason: format!(
                "the construction does not behave as designed: {}",
                xs.join(", ")
            ),
        }
    }
}

fn check_table2(ctx: &ClaimContext) -> Evidence {
    let cs: Vec<(Part, FixtureDesign)> = cases().into_iter().map(|(_, p, d)| (p, d)).collect();
    let rows = match run_table2(&cs, CLAIM_TRIALS, ctx.seed, false) {
        Ok(r) => r,
        Err(e) => {
            return Evidence::NotCheckable {
                reason: e.to_string(),
            };
        }
    };
    let md = table2_markdown(&rows);
    let inside: usize = rows.iter().map(|r| r.failures[0]).sum();
    let unverified: usize = rows.iter().map(|r| r.unverified).sum();
    if inside > 0 {
        return Evidence::Refuted {
            detail: format!(
                "{inside} failures inside the certified class — a defect in the proof or the test:\n\n{md}"
            ),
            instance: json!({"table": md}),
        };
    }
    Evidence::ConfirmedNumerical {
        detail: format!(
            "Monte Carlo on our 4 parts (examples/parts/fixture_*.json; the paper's parts are only in its missing Fig. 18), {CLAIM_TRIALS} trials per level in this registered run (the paper's 5 000: `pushproof fixture-table2 --trials 5000`), ε = certified ε_lo, every draw an exact member of Δ(P, kε) ({unverified} unverified draws), each judged by the exact immobilisation test (failure = not immobilised, clamp on another edge, or contact vertex changed). 0 failures at 1.0ε as the proof guarantees; the failure rates above it are small, as in the paper, because only a thin corner of the zone defeats the design.\n\n{md}"
        ),
        samples: rows.len()
            * rows
                .first()
                .map(|r| r.trials * r.failures.len())
                .unwrap_or(0),
    }
}

/// The design of the Fig. 19 curve: part a, bottom edge 1, clamp edge 3.
pub const FIG19: (usize, usize) = (1, 3);

/// The Fig. 19 curve and the certified radii at its best grid height (b)
/// and one unit higher (a) (computed once).
type Fig19 = (
    Vec<crate::tolerance::fixture_design::CurvePoint>,
    Vec<(Rational, Result<CertifiedRadius, String>)>,
);

fn fig19_data() -> &'static Option<Fig19> {
    static CELL: OnceLock<Option<Fig19>> = OnceLock::new();
    CELL.get_or_init(|| {
        let (_, part, _) = brackets().first()?;
        let curve = tolerance_curve(part, FIG19.0, FIG19.1, 24);
        let best = curve.iter().max_by(|a, b| a.eps.total_cmp(&b.eps))?;
        let hb = Rational::parse(&best.height).ok()?;
        let radii = [hb.clone(), &hb + &Rational::ONE]
            .into_iter()
            .map(|h| {
                let d = FixtureDesign {
                    bottom_edge: FIG19.0,
                    clamp_edge: FIG19.1,
                    height: h.clone(),
                };
                (h, certified_radius(part, &d).map_err(|e| e.to_string()))
            })
            .collect();
        Some((curve, radii))
    })
}

fn check_fig19(_ctx: &ClaimContext) -> Evidence {
    let Some((curve, radii)) = fig19_data() else {
        return Evidence::NotCheckable {
            reason: "no part, empty curve or bad height".into(),
        };
    };
    let mut certified = Vec::new();
    for (h, r) in radii {
        match r {
            Ok(c) => certified.push((
                h.to_f64(),
                c.eps_lo.to_f64(),
                c.eps_hi.as_ref().map(|x| x.0.to_f64()),
            )),
            Err(e) => {
                return Evidence::NotCheckable { reason: e.clone() };
            }
        }
    }
    let (lo, hi) = (
        curve.first().map(|c| c.height_f64).unwrap_or(0.0),
        curve.last().map(|c| c.height_f64).unwrap_or(0.0),
    );
    let ratio = if certified.len() == 2 {
        certified[0].1 / certified[1].2.unwrap_or(f64::INFINITY)
    } else {
        0.0
    };
    let how = match radii
        .get(1)
        .and_then(|(_, r)| r.as_ref().ok()?.eps_hi.as_ref())
    {
        Some((_, _, Defeat::LoadFails)) => {
            "the clamp at H does not load it (its vertices all lie below H: the top of the clamp edge moved down by ε_hi, past the §4.2 restriction H < y(v_c2)); a fixture-immobilisation fact with load_failure verifies it"
        }
        Some((_, _, Defeat::NotImmobilised)) => "loaded as designed but not immobilised",
        Some((_, _, Defeat::ClampEdgeChanges(_))) => "the clamp lands on another edge",
        Some((_, _, Defeat::ContactVertexChanges)) => "the arm touches another vertex",
        None => "no failing member found",
    };
    if ratio > 1.15 && certified[1].0 > certified[0].0 {
        Evidence::ConfirmedCertified {
            detail: format!(
                "Reproduced with our part a (fixture_pentagon), bottom edge {}, clamp edge {}: ε(H) over the valid heights ({lo:.3}…{hi:.3}) is a tent (limited by f1 below the peak, by f2 above it). As in Fig. 19, the slightly lower clamp (b) is the more robust one: at H = {:.4} the certified ε_lo = {:.5}, while {:.1} mm higher, at (a) H = {:.4}, an exact member of Δ(P, ε_hi) with ε_hi = {:.5} already defeats the design ({how}) — a certified ratio of at least {ratio:.2} for a clamp move of {:.1} % of the edge's range. Curve (H→ε, paper algorithm): {}.",
                FIG19.0,
                FIG19.1,
                certified[0].0,
                certified[0].1,
                certified[1].0 - certified[0].0,
                certified[1].0,
                certified[1].2.unwrap_or(f64::NAN),
                100.0 * (certified[1].0 - certified[0].0) / (hi - lo).max(1e-12),
                curve
                    .iter()
                    .map(|c| format!("{:.2}→{:.3}", c.height_f64, c.eps))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    } else {
        Evidence::NotCheckable {
            reason: format!(
                "the certified ratio {ratio:.2} at neighbouring heights is not significant"
            ),
        }
    }
}

/// Fig. 19: the `fixture-tolerance` certificates at both heights and the
/// exact ε_hi member at (a) that defeats the design (a
/// `fixture-immobilisation` fact, with the nominal box class when the
/// fixture frame is rational).
fn fig19_certificates(claim: &Claim) -> Vec<FamilyCertificate> {
    let Some((_, radii)) = fig19_data() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (tag, (h, r)) in ["b", "a"].iter().zip(radii) {
        let Ok(cr) = r else { continue };
        out.push(FamilyCertificate {
            witness: format!("fig19-({tag}) H = {}", h.to_exact_string()),
            producer: "tolerance::fixture_radius (interval branch and bound)".into(),
            certificate: cr.certificate.clone(),
        });
    }
    if let Some((h, Ok(cr))) = radii.get(1)
        && let Some((eps_hi, member, _)) = &cr.eps_hi
        && let Some(mut fact) = super::tolerance_fact_certs::immobilisation_fact(member, h)
            .or_else(|| super::tolerance_fact_certs::load_failure_fact(member, h))
    {
        fact["design"] = json!({"clamp_edge": cr.placed.vc1, "contact_vertex": cr.placed.vp});
        let defeats = fact["immobilised"] != json!(true)
            || fact["clamp_edge"] != json!(cr.placed.vc1)
            || fact["contact_vertex"] != json!(cr.placed.vp);
        fact["defeats_design"] = json!(defeats);
        let nominal: Option<Vec<Point<Rational>>> = cr
            .placed
            .frame
            .vertices
            .iter()
            .map(|p| {
                Some(Point::new(
                    p.x.as_rational()?.clone(),
                    p.y.as_rational()?.clone(),
                ))
            })
            .collect();
        if let Some(w) = nominal {
            fact["nominal"] = pts_json(&w);
            fact["eps"] = json!(eps_hi.to_exact_string());
        }
        out.push(super::tolerance_fact_certs::facts_cert(
            claim.id,
            "fig19-(a) ε_hi member",
            "tolerance::fixture_radius (failing member search)",
            vec![fact],
        ));
    }
    out
}

/// The `fixture-tolerance` certificates accompanying a `tol.fixture.` claim.
pub(crate) fn certificates(claim: &Claim, ctx: &ClaimContext) -> Vec<FamilyCertificate> {
    if claim.id == "tol.fixture.fig19" {
        return fig19_certificates(claim);
    }
    let facts = super::tolerance_fact_certs::fixture(claim, ctx);
    if !facts.is_empty() {
        return facts;
    }
    if !matches!(
        claim.id,
        "tol.fixture.max-eps" | "tol.fixture.table2" | "tol.fixture.class"
    ) {
        return Vec::new();
    }
    brackets()
        .iter()
        .filter_map(|(label, part, r)| {
            let cr = r.as_ref().ok()?;
            let _ = part_to_json(part);
            Some(FamilyCertificate {
                witness: format!("table2-part-{label}"),
                producer: "tolerance::fixture_radius (interval branch and bound)".into(),
                certificate: cr.certificate.clone(),
            })
        })
        .collect()
}
