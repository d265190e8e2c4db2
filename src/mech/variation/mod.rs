//! Orienting parts with shape variation (Panahi, Davoodi & van der Stappen,
//! UUCS-2014-007): the bounding functions `r_I`, `r_E`, `δ_E` of a
//! toleranced part `S(P_I, P_E)` (§2), the critical intervals (§3), the
//! lower and upper push functions `Φ_L*`, `Φ_U*` (§4) — an f64 fast path and
//! an exact path (endpoints as real algebraic numbers) — and the critical
//! instance of Algorithm 1.
//!
//! Exact path cost: the classification ([`ZoneExact::critical_intervals`])
//! and `Φ_U*` ([`UpperBoundExact`]) take `O(n)` exact operations outside
//! near-ties — the visibility scans in rounds of offline batches
//! (`level_batch.rs`), the candidates ordered by a radix sort of rigorous
//! enclosures with exact comparisons only inside clusters of overlapping
//! enclosures (`exact_order.rs`), cells located by cursors; in all
//! `O(n + Σ cᵢ log cᵢ + s)` for clusters of sizes `cᵢ` and `s` cells whose
//! enclosures admit a level they do not reach (`critical_exact_batch.rs`).
//!
//! Conventions: angles are directions of the contact normal in the part
//! frame, counter-clockwise; all functions are about the origin of the
//! [`TolerancedPart`](crate::io::toleranced_part::TolerancedPart) (which is
//! `(0, 0)` after validation).

mod critical_exact;
mod critical_f64;
mod critical_instance;
mod exact_dir;
mod exact_order;
#[cfg(test)]
mod f64_oracle_tests;
#[cfg(test)]
mod f64_work_tests;
mod generate;
mod level_batch;
mod level_search;
mod next_alive;
mod piece_table;
mod push_bounds_f64;
mod scan_batch;
mod scan_walk;
mod sort_f64;
mod zone_f64;

pub use critical_exact::{
    CriticalExact, CriticalIntervalExact, ExactVariationError, PushBoundUndecided, UpperBoundExact,
    ZoneExact,
};
pub use critical_f64::{CriticalF64, CriticalIntervalF64, CriticalKind, Visibility};
pub use critical_instance::{
    Bound, Construction, CriticalInstance, CriticalInstanceError, CriticalInstances,
    CriticalOptions, RestPolygon, exact_rest,
};
pub use exact_dir::{ExactDir, Lifted, sign_linear_at, sign_quadratic_at};
pub use generate::{GenParams, SplitMix, generate_toleranced, random_instance, thin_zone};
pub use push_bounds_f64::PushBoundsF64;
pub use zone_f64::{ANGLE_EPS, ConvexF64, Func, ZoneF64, wrap};
