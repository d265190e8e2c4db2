//! Shape tolerance in feeding and fixturing (Chen, Goldberg, Overmars,
//! Halperin, Böhringer, Zhuang; `papers/shape-tolerance-feeding-fixturing.md`).
//! The fixturing half (§4): the right-angle fixel + clamp model and its exact
//! immobilisation test, the box tolerance class `Δ(P, ε)` in the frame of the
//! bottom edge, Eqs. 5–8, the O(1) max-ε algorithm with a certified bracket
//! `[ε_lo, ε_hi]` (proof checked by `check::fixture_tolerance`), the
//! fixture-design search, the Fig. 15 convexity counterexample and the Table 2
//! Monte Carlo run.

pub mod fixture_bounds;
pub mod fixture_class;
pub mod fixture_convexity;
pub mod fixture_design;
pub mod fixture_equations;
pub mod fixture_frame;
pub mod fixture_model;
pub mod fixture_radius;
pub mod fixture_svg;
pub mod fixture_table2;
