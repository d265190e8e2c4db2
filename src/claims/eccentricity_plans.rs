//! Plan-length claims of the eccentricity paper (§3): Chen–Ierardi's
//! `m + 1`, `m/2 + 1` and `2n − 1`, Lemma 2 and its proof step, Theorem 3.
//!
//! Every plan length reported here is *certified*: the plan (from the f64
//! planners of `crate::plan`, or the exact basic actions built here) is run
//! on the exact step function by the certified executor
//! (`super::circle::Executor`), starting from the set of all rests (the
//! state after one action from an unknown orientation), and counts only if
//! a single rest remains. Bounds involving `α` are decided exactly (Niven)
//! or with certified enclosures of π and of angles.

use serde_json::json;

use crate::exact::Rational;
use crate::exact::enclosure::RInterval;
use crate::geom::Part;
use crate::mech::{Action, StepFunction};
use crate::plan::{PlanOptions, Planner, plan};

use super::ClaimsError;
use super::circle::{Executor, HalfSteps, PlanVerdict, angle, ceil_i64, period};
use super::eccentricity::{exact_sf, not_checkable};
use super::eccentricity_shape::FIG6_NS;
use super::generate::{ThinCom, generate_parts, part_json, thin_ngon, thin_ngon_part};
use super::registry::{ClaimContext, Evidence};

/// A planner's result after certification.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Certified {
    /// The plan orients the part; its length.
    Length(usize),
    /// The planner returned an error.
    PlannerFailed(String),
    /// The plan leaves several rests possible (a planner defect).
    NotOriented,
    /// The executor could not decide at the top precision.
    Undecided,
}

impl Certified {
    fn len(&self) -> Option<usize> {
        match self {
            Certified::Length(n) => Some(*n),
            _ => None,
        }
    }
}

fn certified_plan(
    part: &Part,
    action: Action,
    planner: Planner,
    sf: &StepFunction<Rational>,
    bits: u32,
) -> Certified {
    match plan(part, action, planner, &PlanOptions::default()) {
        Err(e) => Certified::PlannerFailed(e.to_string()),
        Ok(p) => match Executor::new(sf, bits).run_plan(&p.angles) {
            PlanVerdict::Oriented { .. } => Certified::Length(p.angles.len()),
            PlanVerdict::NotOriented { .. } => Certified::NotOriented,
            PlanVerdict::Undecided { .. } | PlanVerdict::BadAngle { .. } => Certified::Undecided,
        },
    }
}

/// `α` (and the second longest gap) enclosed and separated, with `L`.
struct AlphaInfo {
    hs: HalfSteps,
    alpha: RInterval,
    second: Option<RInterval>,
    period: RInterval,
}

fn alpha_info(sf: &StepFunction<Rational>, max_bits: u32) -> Option<AlphaInfo> {
    let hs = HalfSteps::new(sf)?;
    let mut bits = 32u32;
    loop {
        let b = bits.min(max_bits);
        let a = angle(hs.alpha_vec(), b);
        let s = hs.second.map(|i| angle(&hs.gaps[i], b));
        let separated = s.as_ref().is_none_or(|s| a.lo > s.hi);
        if separated {
            let period = period(hs.k, b);
            return Some(AlphaInfo {
                hs,
                alpha: a,
                second: s,
                period,
            });
        }
        if b >= max_bits {
            return None;
        }
        bits *= 2;
    }
}

impl AlphaInfo {
    /// The signed basic rotation `±(α − μ)` (sign: `+` when the longest gap
    /// is a right half-step). `small`: `μ ≤ α²/(2L)` (and below half the gap
    /// to the second longest); otherwise `α − μ` just above the second
    /// longest gap (`μ` nearly as large as allowed).
    fn rotation(&self, small: bool) -> Option<Rational> {
        let a = &self.alpha.lo;
        let rho = if small {
            let mut mu = &a.square() / &(&self.period.hi * &Rational::from_int(2));
            if let Some(s) = &self.second {
                mu = Rational::min(&mu, &(&(a - &s.hi) * &Rational::from_frac(1, 2)?));
            }
            a - &mu
        } else {
            let s = self.second.as_ref()?;
            &s.hi + &(&(a - &s.hi) * &Rational::from_frac(1, 1024)?)
        };
        Some(if self.hs.alpha_is_right() { rho } else { -rho })
    }

    /// `2⌈L/α⌉ + 1`.
    fn bound(&self, max_bits: u32) -> Option<i64> {
        self.hs
            .ceil_period_over_alpha(max_bits)
            .map(|(c, _)| 2 * c + 1)
    }
}

/// Parts for the plan surveys: the generated ones plus (optionally) the
/// thin n-gons of Fig. 6 with the centre of mass at the arc centre (override
/// and counterweighted), and the override version with `v_0` lifted off the
/// axis of symmetry (mirror symmetry ties the two long half-steps; the
/// skewed one has a unique longest half-step and many rests, the case
/// Lemma 2 is about).
fn survey_parts(ctx: &ClaimContext, with_fig6: bool) -> Result<Vec<Part>, ClaimsError> {
    let mut out: Vec<Part> = generate_parts(ctx.seed, ctx.parts)
        .into_iter()
        .map(|g| g.part)
        .collect();
    if with_fig6 {
        for &n in &FIG6_NS {
            let ng = thin_ngon(n)?;
            out.push(thin_ngon_part(&ng, ThinCom::ArcCentreOverride)?);
            out.push(thin_ngon_part(&ng, ThinCom::Counterweighted)?);
            out.push(thin_ngon_part(&ng.skewed(), ThinCom::ArcCentreOverride)?);
        }
    }
    Ok(out)
}

fn opt(n: Option<usize>) -> String {
    n.map_or_else(|| "none".to_string(), |n| n.to_string())
}

fn instance(part: &Part, extra: serde_json::Value) -> serde_json::Value {
    json!({"part": part_json(part), "measured": extra})
}

// ------------------------------------------------------------ Chen–Ierardi

struct CiRow {
    part: Part,
    n_hull: usize,
    rests: usize,
    equilibria: usize,
    ci: Certified,
    goldberg: Certified,
    basic: Option<usize>,
}

struct CiSurvey {
    rows: Vec<CiRow>,
    degenerate: usize,
}

fn ci_survey(ctx: &ClaimContext) -> Result<CiSurvey, ClaimsError> {
    let mut rows = Vec::new();
    let mut degenerate = 0usize;
    for part in survey_parts(ctx, false)? {
        let sf = exact_sf(&part, Action::Push)?;
        if !sf.degeneracies.is_empty() {
            degenerate += 1;
            continue;
        }
        let ci = certified_plan(&part, Action::Push, Planner::ChenIerardi, &sf, ctx.bits);
        let goldberg = certified_plan(&part, Action::Push, Planner::Goldberg, &sf, ctx.bits);
        let basic = alpha_info(&sf, ctx.bits)
            .filter(|a| a.hs.alpha_ties == 1)
            .and_then(|a| a.rotation(true))
            .and_then(|d| {
                Executor::new(&sf, ctx.bits)
                    .run_basic(&d, 4 * sf.rests.len() + 8)
                    .ok()
            });
        let equilibria = HalfSteps::new(&sf).map(|h| h.equilibria.len()).unwrap_or(0);
        rows.push(CiRow {
            n_hull: part.hull.len(),
            rests: sf.rests.len(),
            equilibria,
            ci,
            goldberg,
            basic,
            part,
        });
    }
    Ok(CiSurvey { rows, degenerate })
}

fn failures_summary(rows: &[CiRow]) -> String {
    let count = |f: &dyn Fn(&Certified) -> bool| rows.iter().filter(|r| f(&r.ci)).count();
    let pf = count(&|c| matches!(c, Certified::PlannerFailed(_)));
    let no = count(&|c| matches!(c, Certified::NotOriented));
    let un = count(&|c| matches!(c, Certified::Undecided));
    let sample = rows.iter().find_map(|r| match &r.ci {
        Certified::PlannerFailed(e) => Some(e.clone()),
        _ => None,
    });
    format!(
        "Chen–Ierardi planner: {pf} planner errors{}, {no} plans that the certified executor found not to orient the part (planner defects), {un} undecided; these are excluded",
        sample
            .map(|s| format!(" (e.g. \"{s}\")"))
            .unwrap_or_default()
    )
}

pub(crate) fn check_ci_m_plus_1(ctx: &ClaimContext) -> Evidence {
    let s = match ci_survey(ctx) {
        Ok(s) => s,
        Err(e) => return not_checkable(e),
    };
    let ok: Vec<&CiRow> = s.rows.iter().filter(|r| r.ci.len().is_some()).collect();
    if ok.is_empty() {
        return not_checkable(format!(
            "no certified Chen–Ierardi plan. {}",
            failures_summary(&s.rows)
        ));
    }
    let mut worst = (0.0f64, 0usize);
    let mut worst_rest = 0.0f64;
    let mut over_rests = 0usize;
    for (i, r) in ok.iter().enumerate() {
        let n = r.ci.len().unwrap_or(0);
        if n > r.equilibria + 1 || n + 1 > 2 * r.n_hull {
            return Evidence::Refuted {
                detail: format!(
                    "certified Chen–Ierardi plan of length {n} > m + 1 = {} or > 2n − 1 = {}",
                    r.equilibria + 1,
                    2 * r.n_hull - 1
                ),
                instance: instance(
                    &r.part,
                    json!({"N": n, "m_equilibria": r.equilibria, "stable_rests": r.rests, "hull_vertices": r.n_hull}),
                ),
            };
        }
        let ratio = n as f64 / (r.equilibria + 1) as f64;
        if ratio > worst.0 {
            worst = (ratio, i);
        }
        worst_rest = worst_rest.max(n as f64 / (r.rests + 1) as f64);
        over_rests += usize::from(n > r.rests + 1);
    }
    let w = ok[worst.1];
    let basic_ok = s.rows.iter().filter(|r| r.basic.is_some()).count();
    let basic_max = s
        .rows
        .iter()
        .filter_map(|r| r.basic.map(|b| b as f64 / (r.rests as f64)))
        .fold(0.0, f64::max);
    Evidence::ConfirmedCertified {
        detail: format!(
            "m read as the paper's count of all equilibrium orientations in one period (the m/2 + 1 remark counts stable ones as m/2; for a generic polygon m = 2 × #rests). On {} generated parts with a certified Chen–Ierardi push plan (each plan run on the exact step function from all rests; certified enclosures of the jaw rotations): N ≤ m + 1 and N ≤ 2n − 1 (n = hull vertices) for all. Worst N/(m + 1) = {:.3} (N = {}, m = {}, n = {}). With m read as the number of stable rests instead, N ≤ m + 1 still holds in {} of {} (worst N/(#rests + 1) = {:.3}). Exact basic actions with a unique longest half-step (built here, μ small) orient after N ≤ #rests applications in {} parts (worst N/#rests = {:.3}), as the elimination argument predicts. {}; {} parts with a semi-stable degeneracy were skipped.",
            ok.len(),
            worst.0,
            w.ci.len().unwrap_or(0),
            w.equilibria,
            w.n_hull,
            ok.len() - over_rests,
            ok.len(),
            worst_rest,
            basic_ok,
            basic_max,
            failures_summary(&s.rows),
            s.degenerate
        ),
    }
}

pub(crate) fn check_ci_m_half_plus_1(ctx: &ClaimContext) -> Evidence {
    let s = match ci_survey(ctx) {
        Ok(s) => s,
        Err(e) => return not_checkable(e),
    };
    // Paper reading: m = all equilibria, bound m/2 + 1, i.e. 2N ≤ m + 2.
    let over = |n: usize, m: usize| 2 * n > m + 2;
    let g_ok: Vec<&CiRow> = s
        .rows
        .iter()
        .filter(|r| r.goldberg.len().is_some())
        .collect();
    if g_ok.is_empty() {
        return not_checkable("no certified shortest plan");
    }
    for r in &g_ok {
        let n = r.goldberg.len().unwrap_or(0);
        if over(n, r.equilibria) && r.basic.is_none_or(|b| over(b, r.equilibria)) {
            return Evidence::Refuted {
                detail: format!(
                    "Goldberg's shortest push plan (certified valid; its optimality is the planner's, not certified) has N = {n} > m/2 + 1 = {} (m = {} equilibria), and no certified shorter plan was found.",
                    r.equilibria as f64 / 2.0 + 1.0,
                    r.equilibria
                ),
                instance: instance(
                    &r.part,
                    json!({"N_goldberg": n, "N_chen_ierardi": r.ci.len(), "m_equilibria": r.equilibria, "stable_rests": r.rests}),
                ),
            };
        }
    }
    let ci_ok: Vec<&CiRow> = s.rows.iter().filter(|r| r.ci.len().is_some()).collect();
    let ci_over: Vec<&&CiRow> = ci_ok
        .iter()
        .filter(|r| over(r.ci.len().unwrap_or(0), r.equilibria))
        .collect();
    let basic: Vec<&CiRow> = s.rows.iter().filter(|r| r.basic.is_some()).collect();
    let basic_over = basic
        .iter()
        .filter(|r| over(r.basic.unwrap_or(0), r.equilibria))
        .count();
    let ci_example = ci_over
        .first()
        .map(|r| format!(" (e.g. {}: N = {} with m = {} equilibria, bound {}; its longest half-step is {}, Goldberg N = {})", r.part.label(), opt(r.ci.len()), r.equilibria, r.equilibria / 2 + 1, if r.basic.is_some() { "unique" } else { "tied, so the planner used stretching actions" }, opt(r.goldberg.len())))
        .unwrap_or_default();
    let ci_note = if ci_over.is_empty() {
        format!(
            "Our Chen–Ierardi planner's {} certified plans meet it too.",
            ci_ok.len()
        )
    } else {
        format!(
            "Our Chen–Ierardi planner (the paper's §3 description; our own search for the stretching actions) exceeds m/2 + 1 in {} of {} certified plans{} — a finding about that planner, which is not Chen and Ierardi's algorithm, not a refutation of their bound.",
            ci_over.len(),
            ci_ok.len(),
            ci_example
        )
    };
    // Alternative reading: m = stable rests, bound #rests/2 + 1.
    let g_alt: Vec<&&CiRow> = g_ok
        .iter()
        .filter(|r| over(r.goldberg.len().unwrap_or(0), r.rests))
        .collect();
    let ci_alt = ci_ok
        .iter()
        .filter(|r| over(r.ci.len().unwrap_or(0), r.rests))
        .count();
    let alt_example = g_alt
        .first()
        .map(|r| {
            format!(
                " (e.g. {}: {} rests, Goldberg's shortest N = {})",
                r.part.label(),
                r.rests,
                opt(r.goldberg.len())
            )
        })
        .unwrap_or_default();
    Evidence::ConfirmedCertified {
        detail: format!(
            "Reading: m = all equilibrium orientations (stable and unstable; m/2 = the stable rests, matching 'reduces the number of possible stable orientations by one'); sufficiency of m/2 + 1 actions is witnessed by a certified plan of at most that length. On {} generated parts with a certified Goldberg shortest push plan, N ≤ m/2 + 1 for all; exact basic actions (unique longest half-step, built here) meet it in {} of {} parts. {} Under the other reading (m = number of stable rests, bound #rests/2 + 1), {} of {} Goldberg shortest plans and {} of {} Chen–Ierardi plans exceed it{}; if the shortest-plan search is optimal, no plan meets that reading, so it cannot be what is meant. {}; {} degenerate parts skipped.",
            g_ok.len(),
            basic.len() - basic_over,
            basic.len(),
            ci_note,
            g_alt.len(),
            g_ok.len(),
            ci_alt,
            ci_ok.len(),
            alt_example,
            failures_summary(&s.rows),
            s.degenerate
        ),
    }
}

// ----------------------------------------------------------------- Lemma 2

struct LemmaRow {
    part: Part,
    action: Action,
    bound: i64,
    n_small: usize,
    n_big: Option<usize>,
    ceil_printed_big: Option<(i64, i64)>,
    rests: usize,
}

fn lemma_survey(ctx: &ClaimContext) -> Result<(Vec<LemmaRow>, usize, usize, usize), ClaimsError> {
    let mut rows = Vec::new();
    let (mut ties, mut degenerate, mut undecided) = (0usize, 0usize, 0usize);
    for part in survey_parts(ctx, true)? {
        for action in [Action::Push, Action::Squeeze] {
            let sf = exact_sf(&part, action)?;
            if !sf.degeneracies.is_empty() {
                degenerate += 1;
                continue;
            }
            let Some(info) = alpha_info(&sf, ctx.bits) else {
                undecided += 1;
                continue;
            };
            if info.hs.alpha_ties != 1 {
                ties += 1;
                continue;
            }
            let (Some(bound), Some(d_small)) = (info.bound(ctx.bits), info.rotation(true)) else {
                undecided += 1;
                continue;
            };
            let ex = Executor::new(&sf, ctx.bits);
            let cap = 4 * sf.rests.len() + 8;
            let n_small = match ex.run_basic(&d_small, cap) {
                Ok(n) => n,
                Err(PlanVerdict::Undecided { .. }) => {
                    undecided += 1;
                    continue;
                }
                Err(_) => cap + 1,
            };
            let big = info.rotation(false);
            let n_big = big.as_ref().and_then(|d| ex.run_basic(d, cap).ok());
            // The proof's step with this admissible μ: ⌈(L − α)/(α − μ)⌉ vs ⌈L/α⌉.
            let ceil_printed_big = big.as_ref().and_then(|d| {
                let rho = d.abs();
                let x = &info.period - &info.alpha;
                let (lo, hi) = (&x.lo / &rho, &x.hi / &rho);
                let c = ceil_i64(&lo);
                (c == ceil_i64(&hi)).then_some((c, (bound - 1) / 2))
            });
            rows.push(LemmaRow {
                part: part.clone(),
                action,
                bound,
                n_small,
                n_big,
                ceil_printed_big,
                rests: sf.rests.len(),
            });
        }
    }
    Ok((rows, ties, degenerate, undecided))
}

pub(crate) fn check_lemma2(ctx: &ClaimContext) -> Evidence {
    let (rows, ties, degenerate, undecided) = match lemma_survey(ctx) {
        Ok(x) => x,
        Err(e) => return not_checkable(e),
    };
    if rows.is_empty() {
        return not_checkable("no instance with a unique longest half-step");
    }
    let mut worst = (0.0f64, 0usize);
    for (i, r) in rows.iter().enumerate() {
        if r.n_small as i64 > r.bound {
            return Evidence::Refuted {
                detail: format!(
                    "{} of {}: exact basic actions (μ ≤ α²/(2L)) need N = {} > 2⌈L/α⌉ + 1 = {}",
                    r.action,
                    r.part.label(),
                    r.n_small,
                    r.bound
                ),
                instance: instance(
                    &r.part,
                    json!({"action": r.action.name(), "N": r.n_small, "bound": r.bound}),
                ),
            };
        }
        let ratio = r.n_small as f64 / r.bound as f64;
        if ratio > worst.0 {
            worst = (ratio, i);
        }
    }
    let w = &rows[worst.1];
    let pushes = rows.iter().filter(|r| r.action == Action::Push).count();
    let many = rows.iter().filter(|r| r.rests as i64 > r.bound).count();
    Evidence::ConfirmedCertified {
        detail: format!(
            "{} instances ({pushes} push, {} squeeze; generated parts plus the thin n-gons of Fig. 6, also skewed) with a unique longest half-step (decided exactly by comparing gap directions): the basic-action plan built exactly here — one application, then rotations by ±(α − μ) with α − μ a rational certified strictly between the second longest half-step and α, and μ ≤ α²/(2L) — was run on the exact step function and oriented every part within N ≤ 2⌈L/α⌉ + 1 (⌈L/α⌉ decided exactly when α is a multiple of π/4, else by certified enclosures). Worst N/bound = {:.3} ({} of {}: N = {}, bound {}). In {many} instances the number of rests exceeds the bound, so the bound is not the trivial one. Skipped: {ties} with a tied longest half-step, {degenerate} degenerate, {undecided} undecided at {} bits.",
            rows.len(),
            rows.len() - pushes,
            worst.0,
            w.action,
            w.part.label(),
            w.n_small,
            w.bound,
            ctx.bits
        ),
    }
}

pub(crate) fn check_lemma2_proof_step(ctx: &ClaimContext) -> Evidence {
    let (rows, _, _, _) = match lemma_survey(ctx) {
        Ok(x) => x,
        Err(e) => return not_checkable(e),
    };
    let failing: Vec<&LemmaRow> = rows
        .iter()
        .filter(|r| r.ceil_printed_big.is_some_and(|(a, b)| a > b))
        .collect();
    let longer: Vec<&LemmaRow> = rows
        .iter()
        .filter(|r| r.n_big.is_some_and(|n| n as i64 > r.bound))
        .collect();
    let Some(first) = longer.first().or(failing.first()) else {
        return not_checkable(format!(
            "no instance among {} where an admissible μ breaks the inequality (it holds whenever μ ≤ α²/L)",
            rows.len()
        ));
    };
    let (c_big, c_alpha) = first.ceil_printed_big.unwrap_or((0, 0));
    Evidence::Refuted {
        detail: format!(
            "The step holds only for μ ≤ α²/L (then (L − α)/(α − μ) ≤ L/α), which the proof does not require: it only asks α − μ > |r(a′)| for every other equilibrium a′. Taking α − μ just above the second longest half-step (admissible), ⌈(L − α)/(α − μ)⌉ > ⌈L/α⌉ in {} of {} instances with a unique longest half-step, e.g. {} of {}: ⌈(L − α)/(α − μ)⌉ = {c_big} > ⌈L/α⌉ = {c_alpha} (certified). Running those basic actions exactly, the plan needs more than 2⌈L/α⌉ + 1 applications in {} instances{}. Lemma 2 itself survives with a small μ (ecc.lemma2.unique-alpha): the proof should fix μ ≤ α²/L.",
            failing.len(),
            rows.len(),
            first.action,
            first.part.label(),
            longer.len(),
            longer
                .first()
                .map(|r| format!(
                    " (e.g. {} of {}: N = {} vs bound {})",
                    r.action,
                    r.part.label(),
                    opt(r.n_big),
                    r.bound
                ))
                .unwrap_or_default()
        ),
        instance: instance(
            &first.part,
            json!({
                "action": first.action.name(),
                "bound_2ceil_L_over_alpha_plus_1": first.bound,
                "ceil_(L-alpha)/(alpha-mu)": c_big,
                "ceil_L_over_alpha": c_alpha,
                "N_basic_actions_large_mu": first.n_big,
                "N_basic_actions_small_mu": first.n_small,
            }),
        ),
    }
}

// --------------------------------------------------------------- Theorem 3

pub(crate) fn check_thm3(ctx: &ClaimContext) -> Evidence {
    let parts = match survey_parts(ctx, true) {
        Ok(p) => p,
        Err(e) => return not_checkable(e),
    };
    let (mut checked, mut undecided, mut degenerate, mut g_fail, mut ci_over, mut ci_ok) =
        (0usize, 0usize, 0usize, 0usize, 0usize, 0usize);
    let mut worst = (0.0f64, String::new());
    let mut per_action = [0usize; 2];
    for part in &parts {
        for (ai, action) in [Action::Push, Action::Squeeze].into_iter().enumerate() {
            let sf = match exact_sf(part, action) {
                Ok(s) => s,
                Err(e) => return not_checkable(e),
            };
            if !sf.degeneracies.is_empty() {
                degenerate += 1;
                continue;
            }
            let Some(bound) = HalfSteps::new(&sf)
                .and_then(|h| h.ceil_period_over_alpha(ctx.bits))
                .map(|(c, _)| 2 * c + 1)
            else {
                undecided += 1;
                continue;
            };
            let g = certified_plan(part, action, Planner::Goldberg, &sf, ctx.bits);
            let Some(n) = g.len() else {
                g_fail += 1;
                continue;
            };
            if n as i64 > bound {
                return Evidence::Refuted {
                    detail: format!(
                        "{action} of {}: Goldberg's certified shortest plan has N = {n} > 2⌈L/α⌉ + 1 = {bound}",
                        part.label()
                    ),
                    instance: instance(
                        part,
                        json!({"action": action.name(), "N": n, "bound": bound}),
                    ),
                };
            }
            checked += 1;
            per_action[ai] += 1;
            let ratio = n as f64 / bound as f64;
            if ratio > worst.0 {
                worst = (
                    ratio,
                    format!("{action} of {}: N = {n}, bound {bound}", part.label()),
                );
            }
            if let Some(nc) =
                certified_plan(part, action, Planner::ChenIerardi, &sf, ctx.bits).len()
            {
                ci_ok += 1;
                ci_over += usize::from(nc as i64 > bound);
            }
        }
    }
    if checked == 0 {
        return not_checkable("no certified plan");
    }
    Evidence::ConfirmedCertified {
        detail: format!(
            "Read as an upper bound (printed with '=': 'oriented after N = 2⌈L/α⌉ + 1 applications'; a part oriented earlier stays oriented, so a shorter plan suffices). {checked} instances ({} push with L = 2π/k, {} squeeze with L = 2π/k′ (π, or π/2 for a 4-fold symmetric diameter function), k and k′ the exact symmetry orders; generated parts plus the thin n-gons of Fig. 6, also skewed): α = the longest gap between consecutive equilibria, an exact gap direction; ⌈L/α⌉ decided exactly (α a multiple of π/4) or by certified enclosures of π and atan up to {} bits; Goldberg's shortest plan, certified on the exact step function, has N ≤ 2⌈L/α⌉ + 1 in all. Worst N/bound = {:.3} ({}). Chen–Ierardi plans (basic actions with stretching), certified in {ci_ok} instances, exceed the bound in {ci_over}. Skipped: {degenerate} degenerate transfer functions, {undecided} undecided, {g_fail} without a certified Goldberg plan.",
            per_action[0], per_action[1], ctx.bits, worst.0, worst.1
        ),
    }
}
