//! `pushproof plan TOLERANCED_PART [--pushes H] [-o PLAN] [--svg FIG]`: the
//! toleranced-part branch of `plan` (Panahi, Davoodi & van der Stappen,
//! Algorithm 2). `main.rs::cmd_plan` hands off here when the part file has
//! `inner` and `outer`.

use std::path::Path;

use anyhow::Context;
use serde_json::{Value, json};

use pushproof::io::toleranced_part::{TolerancedPart, toleranced_part_from_json};
use pushproof::mech::variation::{PushBoundsF64, ZoneF64};
use pushproof::plan::variation::{VariationOptions, VariationPlan, plan_with_bounds};
use pushproof::report::variation_svg::variation_svg;

use crate::{Exit, bad_input};

/// The plan file of a toleranced part (DESIGN.md "File contracts":
/// `part`, `action`, `angles`, `final_interval`; the rest is informational).
pub fn plan_file_json(part: &TolerancedPart, plan: &VariationPlan) -> Value {
    json!({
        "part": part.to_json(),
        "action": "push",
        "angles": plan.angles(),
        "final_interval": plan.final_interval,
        "planner": "panahi-algorithm-2",
        "interval_lengths": plan.lengths,
        "unstable_intervals": plan.unstable,
        "steps": plan.steps,
        "stop": plan.stop,
        "endless_shrink": plan.endless,
    })
}

/// Run the toleranced `plan` (the part file is already parsed as JSON).
pub fn run(
    value: &Value,
    file: &Path,
    pushes: Option<usize>,
    o: Option<&Path>,
    svg: Option<&Path>,
    as_json: bool,
) -> Result<u8, Exit> {
    let part = toleranced_part_from_json(value, &file.display().to_string()).map_err(bad_input)?;
    let pushes = pushes.unwrap_or(20);
    if pushes == 0 {
        return Err(bad_input(anyhow::anyhow!(
            "--pushes must be at least 1 (a plan has at least one push)"
        )));
    }
    let bounds = PushBoundsF64::new(ZoneF64::new(&part));
    let plan = plan_with_bounds(
        &bounds,
        &VariationOptions {
            pushes,
            ..Default::default()
        },
    );
    let doc = plan_file_json(&part, &plan);
    let text = serde_json::to_string_pretty(&doc).map_err(bad_input)?;
    if let Some(o) = o {
        write(o, &text)?;
    }
    if let Some(svg) = svg {
        let fig = variation_svg(&part, &bounds, Some(&plan), None).map_err(bad_input)?;
        write(svg, &fig)?;
    }
    if as_json {
        out!("{text}");
    } else {
        let [lo, hi] = plan.final_interval;
        out!(
            "{}: toleranced push plan, {} push(es) (Algorithm 2, {} critical intervals, {} unstable), stopped: {:?}",
            part.label(),
            plan.steps.len(),
            bounds.critical.intervals.len(),
            plan.unstable.len(),
            plan.stop
        );
        for (i, s) in plan.steps.iter().enumerate() {
            out!(
                "  {:>2}. β = {:>8.5} rad  |Θ_{}| = {:.6} rad",
                i + 1,
                s.beta,
                i + 1,
                s.interval[1] - s.interval[0]
            );
        }
        out!(
            "  final orientations: [{lo:.6}, {hi:.6}] rad (width {:.6})",
            hi - lo
        );
        if let Some(e) = &plan.endless {
            out!(
                "  Lemma 5.5: still shrinking geometrically (rate {:.4}) towards ≈ {:.6} rad",
                e.rate,
                e.limit
            );
        }
        out!("  (f64 planner; not certified)");
    }
    Ok(0)
}

fn write(path: &Path, text: &str) -> Result<(), Exit> {
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating {}", dir.display()))
            .map_err(bad_input)?;
    }
    std::fs::write(path, text)
        .with_context(|| format!("writing {}", path.display()))
        .map_err(bad_input)
}
