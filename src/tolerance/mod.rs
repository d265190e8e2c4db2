//! Shape tolerance (Chen, Goldberg, Overmars, Halperin, Böhringer, Zhuang,
//! *Shape tolerance in feeding and fixturing*,
//! `papers/shape-tolerance-feeding-fixturing.md`).
//!
//! Feeding (§3), one concept per file:
//!
//! * [`feeding_class`]: the tolerance class Δ(P, ε) (§3.1): vertex disks in
//!   the centre-of-mass frame, the exact membership test, verified sampling.
//! * [`feeding_push`]: the exact push structure of a convex polygon about
//!   its centre of mass (stable edges, equilibrium vertices, left
//!   half-intervals |l(e_i)|), the left Chen–Ierardi plan and an exact judge
//!   of that plan on a member.
//! * [`feeding_radius`]: the certified tolerance radius: the branch-and-bound
//!   proof over the vertex disks, the `feeding-tolerance` certificate, and the
//!   exact failing member just outside (ε_hi).
//! * [`feeding_half_bound`]: a certified bound on one left half-interval
//!   over its vertex disks (Lemmas 1–3's setting) and its
//!   `half-interval-bound` certificate.
//! * [`feeding_lemmas`]: Lemmas 1–3 (Eqs. 2–4) as printed, the paper-style ε
//!   (§3.5), and the certified truth they are compared with.
//! * [`feeding_fig10`]: the §3.6 Fig. 10 construction (convexity fails).
//! * [`feeding_fast`]: interval-filtered sampling and judging (Monte Carlo speed).
//! * [`feeding_table`]: the Monte Carlo reproduction of Table 1.
//! * [`feeding_witness`]: the exact failing member just outside (ε_hi).
//! * [`feeding_error`]: the error type of the feeding modules.
//!
//! Fixturing (§4): the right-angle fixel + clamp model and its exact
//! immobilisation test ([`fixture_model`]), the box tolerance class in the
//! frame of the bottom edge ([`fixture_class`], [`fixture_frame`]), Eqs. 5–8
//! ([`fixture_equations`]), the max-ε algorithm with a certified bracket
//! ([`fixture_radius`], [`fixture_bounds`]), the fixture-design search
//! ([`fixture_design`]), Fig. 15 ([`fixture_convexity`]), Table 2
//! ([`fixture_table2`]) and figures ([`fixture_svg`]).

pub mod feeding_class;
pub mod feeding_error;
pub mod feeding_fast;
pub mod feeding_fig10;
pub mod feeding_half_bound;
pub mod feeding_lemmas;
pub mod feeding_push;
pub mod feeding_radius;
pub mod feeding_table;
pub mod feeding_topology;
pub mod feeding_witness;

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
