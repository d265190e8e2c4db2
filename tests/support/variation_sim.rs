//! An independent push simulator for ONE instance `P` of a toleranced part,
//! written from the mechanics (Goldberg; DESIGN.md conventions), not from
//! `pushproof::mech` or `pushproof::plan`: the instance's own radius function
//! about the origin, rotate downhill to its local minimum.
//!
//! `r(ψ) = max_v ⟨v, u(ψ)⟩`; inside the normal cone of vertex `p` the sign of
//! `r′(ψ)` is the sign of `u(ψ) × p`; the part rotates so that `r`
//! decreases, crossing cone boundaries (edge normals) until the next vertex
//! would make `r` increase again: that edge normal is the rest direction.

#![allow(dead_code)]

use std::f64::consts::TAU;

/// A convex polygon, ccw, origin strictly inside (f64).
pub struct Instance {
    v: Vec<[f64; 2]>,
    /// Edge normal angles, `normal[i]` for edge `v[i] → v[i+1]`, in [0, 2π).
    normal: Vec<f64>,
}

fn wrap(x: f64) -> f64 {
    let r = x.rem_euclid(TAU);
    if r >= TAU { 0.0 } else { r }
}

/// Result of one push.
#[derive(Clone, Copy, Debug)]
pub struct Settle {
    /// Rest contact direction ψ* (part frame) in [0, 2π).
    pub rest: f64,
    /// The start was within `tol` of an equilibrium or cone boundary.
    pub near_degenerate: bool,
}

impl Instance {
    /// From ccw vertices.
    pub fn new(v: Vec<[f64; 2]>) -> Instance {
        let n = v.len();
        let normal = (0..n)
            .map(|i| {
                let (a, b) = (v[i], v[(i + 1) % n]);
                wrap((-(b[0] - a[0])).atan2(b[1] - a[1]))
            })
            .collect();
        Instance { v, normal }
    }

    /// The vertex supporting direction ψ: the one with the largest ⟨v,u⟩.
    fn support(&self, psi: f64) -> usize {
        let (c, s) = (psi.cos(), psi.sin());
        let mut best = 0;
        for (i, p) in self.v.iter().enumerate() {
            if p[0] * c + p[1] * s > self.v[best][0] * c + self.v[best][1] * s {
                best = i;
            }
        }
        best
    }

    /// Push with contact direction ψ; where does the part come to rest?
    pub fn push(&self, psi: f64, tol: f64) -> Settle {
        let n = self.v.len();
        let mut psi = wrap(psi);
        let mut i = self.support(psi);
        let mut near = false;
        let cross = |a: f64, p: [f64; 2]| a.cos() * p[1] - a.sin() * p[0];
        let c0 = cross(psi, self.v[i]);
        if c0.abs() < tol {
            near = true;
        }
        // Vertex i's cone: from normal[i-1] (edge into i) to normal[i].
        if c0 > 0.0 {
            // r increasing: rotate clockwise to the edge normal normal[i-1].
            loop {
                let e = (i + n - 1) % n;
                let ne = self.normal[e];
                if (wrap(psi - ne)).abs() < tol || (wrap(psi - ne) - TAU).abs() < tol {
                    near = true;
                }
                psi = ne;
                let prev = e; // vertex before i
                if cross(psi, self.v[prev]) > 0.0 {
                    // keep rotating clockwise through vertex prev
                    i = prev;
                    if cross(psi, self.v[prev]).abs() < tol {
                        near = true;
                    }
                } else {
                    if cross(psi, self.v[prev]).abs() < tol {
                        near = true;
                    }
                    return Settle {
                        rest: wrap(psi),
                        near_degenerate: near,
                    };
                }
            }
        } else {
            loop {
                let ne = self.normal[i];
                if (wrap(ne - psi)).abs() < tol || (wrap(ne - psi) - TAU).abs() < tol {
                    near = true;
                }
                psi = ne;
                let next = (i + 1) % n;
                if cross(psi, self.v[next]) < 0.0 {
                    i = next;
                    if cross(psi, self.v[next]).abs() < tol {
                        near = true;
                    }
                } else {
                    if cross(psi, self.v[next]).abs() < tol {
                        near = true;
                    }
                    return Settle {
                        rest: wrap(psi),
                        near_degenerate: near,
                    };
                }
            }
        }
    }

    /// Execute a plan of world jaw directions from world orientation φ;
    /// returns the final φ and whether any step was near-degenerate.
    pub fn run(&self, phi0: f64, plan: &[f64], tol: f64) -> (f64, bool) {
        let mut phi = phi0;
        let mut near = false;
        for &beta in plan {
            let s = self.push(beta - phi, tol);
            near |= s.near_degenerate;
            phi = wrap(beta - s.rest);
        }
        (phi, near)
    }
}

/// `true` when φ lies in the ccw interval `[lo, hi]` (widened by `tol`).
pub fn in_interval(phi: f64, lo: f64, hi: f64, tol: f64) -> bool {
    if hi - lo >= TAU - tol {
        return true;
    }
    let d = wrap(phi - lo + tol);
    d <= (hi - lo) + 2.0 * tol
}
