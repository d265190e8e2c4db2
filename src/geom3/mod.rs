//! Exact convex polytopes in ℝ³ with rational vertices, for the 3D
//! centre-of-mass results (Panahi & van der Stappen, §3 in 3D and §4.3 with
//! `d = 3`).
//!
//! * [`point3`](mod@point3): `QPoint3` and the filtered `orient3d` predicate;
//! * [`polytope`]: [`ConvexPolytope`] from a vertex list (exact hull, faces as
//!   planes with rational normals, validation with typed errors);
//! * [`mass3`]: volume and centroid by signed tetrahedra, and of the part of
//!   a polytope on one side of a plane without building it;
//! * [`clipped_sums_int`]: the same clipped sums on integer (common
//!   denominator) coordinates, for the minmax evaluations;
//! * [`clip3`]: exact half-space clipping with the full face structure;
//! * [`distance3`]: exact squared distances (point–triangle, point–polytope);
//! * [`steiner`]: the quermassintegrals of a polytope (surface area, integral
//!   of mean curvature) and the Steiner formula of `V(P ⊕ B(ε))` (Lemma 3);
//! * [`parallel_body`]: an independent decomposition of `P ⊕ B(ε)` (prisms,
//!   wedges, vertex sectors from spherical polygons) for checking Lemma 3;
//! * [`chord`]: the exact maximal chord ratio through the centroid (Lemma 4);
//! * [`fatness3`]: certified lower and upper bounds on fatness (Definition 1);
//! * [`fast3`]: the f64 path (`parry3d-f64` hull and mass properties).
//!
//! No decision reads an f64: the orientation filter decides only when an
//! outward-rounded interval excludes zero.

pub mod chord;
pub mod clip3;
pub mod clipped_sums_int;
pub mod distance3;
mod error;
pub mod fast3;
pub mod fatness3;
mod hull3;
pub mod mass3;
pub mod parallel_body;
pub mod point3;
pub mod polytope;
pub mod steiner;

pub use clip3::clip_halfspace;
pub use error::Geom3Error;
pub use point3::{QPoint3, orient3d};
pub use polytope::{ConvexPolytope, Face, MAX_COORD_BITS_3D, MAX_VERTICES_3D};
