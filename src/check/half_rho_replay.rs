//! Replay of a half-interval subdivision tree (shape-tolerance paper,
//! §3.4–§3.5), shared by the `feeding-tolerance` and `half-interval-bound`
//! checkers.
//!
//! A condition is a sign requirement on one polynomial of a few vertices of
//! a part in its centre-of-mass frame, each vertex ranging over its disk in
//! offset coordinates `w + ε·(s, t)`, `(s, t) ∈ [−1, 1]²`:
//!
//! * `convex v_k`: `(w_k − w_{k−1}) × (w_{k+1} − w_k)`;
//! * `edge-a e_k`, `edge-b e_k`: `w_k·d_k` and `w_{k+1}·d_k`;
//! * `half-open e_k`: `w_j × n_k` (`> 0` ⇔ the half-interval is in `(0, π)`);
//! * `half-rho e_k`: `R(ρ)w_j × n_k` (with `half-open`: `> 0` ⇔ `|l(e'_k)| > ρ`,
//!   `< 0` ⇔ `|l(e'_k)| < ρ`).
//!
//! The tree is written in preorder: `X` (a box that misses the unit disk,
//! decided exactly on the dyadic box), `P` (the condition's sign decided by
//! outward-rounded interval arithmetic on the box), `E` (some requirement
//! of the condition's topological case certified violated on the box), or
//! a split token (`d` for `d < 10`, `a + (d − 10)` above) halving
//! coordinate `d` (`s`, `t` of variable `d / 2`). Structural faults (an
//! unknown token, a split of a missing coordinate, too deep, the tree
//! ending early) stop the replay; a leaf that does not hold is recorded
//! with its path and the replay goes on, so **every** violating leaf is
//! reported.

use serde_json::Value;

use crate::exact::enclosure::sin_cos_interval;
use crate::exact::{Interval, Rational, Sign};
use crate::geom::QPoint;

/// Largest subdivision depth accepted.
pub const MAX_TREE_DEPTH: usize = 200;
/// Largest number of tokens per tree accepted.
pub const MAX_TREE_TOKENS: usize = 10_000_000;

/// A point with interval coordinates.
pub(super) type IvPoint = (Interval, Interval);

/// What a condition says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    Convex,
    EdgeA,
    EdgeB,
    HalfOpen,
    HalfRho,
}

/// A closed requirement `(kind, edge, sign)` of a topological case.
pub(super) type Req = (Kind, usize, Sign);

/// One condition to replay.
pub(super) struct Cond {
    pub id: String,
    pub kind: Kind,
    /// Vertex (convexity) or edge index.
    pub at: usize,
    /// The vertex bounding the half-interval.
    pub j: usize,
    /// The sign required on every box.
    pub need: Sign,
    /// The vertices whose disks are subdivided, in box order.
    pub vars: Vec<usize>,
    /// Requirements of the condition's case (`E` leaves).
    pub excl: Vec<Req>,
}

/// The distinct entries of `v`, first occurrences in order.
pub(super) fn distinct(v: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    for &x in v {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

/// Exact: `w` (counter-clockwise) is a strictly convex polygon.
pub(super) fn strictly_convex(w: &[QPoint]) -> bool {
    let n = w.len();
    if n < 3 {
        return false;
    }
    let mut wraps = 0;
    for i in 0..n {
        let d0 = &w[(i + 1) % n] - &w[i];
        let d1 = &w[(i + 2) % n] - &w[(i + 1) % n];
        if d0.cross(&d1).sign() != Sign::Positive {
            return false;
        }
        let upper = |d: &QPoint| {
            d.y.sign() == Sign::Positive || (d.y.is_zero() && d.x.sign() == Sign::Positive)
        };
        if upper(&d1) && !upper(&d0) {
            wraps += 1;
        }
    }
    wraps == 1
}

/// Exact signs `a_k = sign(w_k·d_k)`, `b_k = sign(w_{k+1}·d_k)` of every
/// edge of the centre-of-mass-frame polygon `w`.
pub(super) fn edge_signs(w: &[QPoint]) -> (Vec<Sign>, Vec<Sign>) {
    let n = w.len();
    (0..n)
        .map(|k| {
            let d = &w[(k + 1) % n] - &w[k];
            (w[k].dot(&d).sign(), w[(k + 1) % n].dot(&d).sign())
        })
        .unzip()
}

/// The vertex bounding the left half-interval of edge `k`: the first
/// vertex `v` clockwise from `v_k` (`v_k` itself included) with
/// `b_{v−1} > 0`; `None` if the walk goes all the way round.
pub(super) fn bounding_vertex(b: &[Sign], k: usize) -> Option<usize> {
    let n = b.len();
    let mut v = k;
    for _ in 0..n {
        let e = (v + n - 1) % n;
        if e == k {
            return None;
        }
        if b[e] == Sign::Positive {
            return Some(v);
        }
        v = e;
    }
    None
}

/// The interval enclosure of a condition's polynomial over a box.
#[allow(clippy::too_many_arguments)]
pub(super) fn enclose(
    kind: Kind,
    k: usize,
    j: usize,
    vars: &[usize],
    w: &[IvPoint],
    eps: Interval,
    sc: (Interval, Interval),
    bx: &[[f64; 4]],
) -> Interval {
    let n = w.len();
    let pos = |v: usize| -> IvPoint {
        // A vertex that is not one of the box's subdivided variables ranges
        // over its whole disk: its bounding square `[-1, 1]²` (sound; it was
        // slot 0's box before, which is neither the vertex's nominal position
        // nor its disk).
        let whole = [-1.0, 1.0, -1.0, 1.0];
        let b = match vars.iter().position(|&x| x == v) {
            Some(slot) => bx.get(slot).copied().unwrap_or(whole),
            None => whole,
        };
        (
            w[v].0 + eps * Interval::new_unchecked(b[0], b[1]),
            w[v].1 + eps * Interval::new_unchecked(b[2], b[3]),
        )
    };
    let sub = |a: IvPoint, b: IvPoint| (a.0 - b.0, a.1 - b.1);
    let cross = |a: IvPoint, b: IvPoint| a.0 * b.1 - a.1 * b.0;
    let dot = |a: IvPoint, b: IvPoint| a.0 * b.0 + a.1 * b.1;
    match kind {
        Kind::Convex => {
            let (p, m, q) = (pos((k + n - 1) % n), pos(k), pos((k + 1) % n));
            cross(sub(m, p), sub(q, m))
        }
        Kind::EdgeA => dot(pos(k), sub(pos((k + 1) % n), pos(k))),
        Kind::EdgeB => dot(pos((k + 1) % n), sub(pos((k + 1) % n), pos(k))),
        Kind::HalfOpen | Kind::HalfRho => {
            let d = sub(pos((k + 1) % n), pos(k));
            let nk = (d.1, -d.0);
            let u = pos(j);
            let u = if kind == Kind::HalfRho {
                (sc.1 * u.0 - sc.0 * u.1, sc.0 * u.0 + sc.1 * u.1)
            } else {
                u
            };
            cross(u, nk)
        }
    }
}

/// Exact: does some variable's dyadic box miss the closed unit disk?
pub(super) fn misses_disk(bx: &[[f64; 4]]) -> bool {
    bx.iter().any(|b| {
        let m = |lo: f64, hi: f64| -> Rational {
            let (l, h) = (
                Rational::from_f64(lo).unwrap_or(Rational::ZERO),
                Rational::from_f64(hi).unwrap_or(Rational::ZERO),
            );
            if l.sign() == Sign::Positive {
                l
            } else if h.sign() == Sign::Negative {
                -h
            } else {
                Rational::ZERO
            }
        };
        let (s, t) = (m(b[0], b[1]), m(b[2], b[3]));
        &s.square() + &t.square() > Rational::ONE
    })
}

/// A leaf of the tree that does not hold.
pub(super) struct NodeFailure {
    /// The splits from the root (`root/v3.s-lo/v4.t-hi`).
    pub path: String,
    /// Position of the leaf's token in the tree.
    pub token: usize,
    /// What does not hold.
    pub reason: String,
}

/// The outcome of a replay.
pub(super) struct Replayed {
    /// A structural fault (the replay stopped there), if any.
    pub malformed: Option<String>,
    /// Every leaf that does not hold (up to the structural fault).
    pub failures: Vec<NodeFailure>,
}

struct Replay<'a> {
    c: &'a Cond,
    w: &'a [IvPoint],
    eps: Interval,
    sc: (Interval, Interval),
    tokens: &'a [u8],
    pos: usize,
    /// `(coordinate, upper half)` of every split above the current node.
    path: Vec<(usize, bool)>,
    failures: Vec<NodeFailure>,
}

impl Replay<'_> {
    fn path_text(&self) -> String {
        let mut s = String::from("root");
        for &(d, upper) in &self.path {
            let v = self.c.vars.get(d / 2).copied().unwrap_or(usize::MAX);
            let st = if d % 2 == 0 { 's' } else { 't' };
            let half = if upper { "hi" } else { "lo" };
            s.push_str(&format!("/v{v}.{st}-{half}"));
        }
        s
    }

    fn fail(&mut self, at: usize, reason: String) {
        let path = self.path_text();
        self.failures.push(NodeFailure {
            path,
            token: at,
            reason,
        });
    }

    fn node(&mut self, bx: &mut Vec<[f64; 4]>, depth: usize) -> Result<(), String> {
        let Some(&t) = self.tokens.get(self.pos) else {
            return Err(format!(
                "tree ends early at token {} (node {})",
                self.pos,
                self.path_text()
            ));
        };
        let at = self.pos;
        self.pos += 1;
        match t {
            b'X' => {
                if !misses_disk(bx) {
                    self.fail(
                        at,
                        format!("box {bx:?} meets every disk; it cannot be pruned"),
                    );
                }
                Ok(())
            }
            b'E' => {
                let c = self.c;
                let sc0 = (Interval::point(0.0), Interval::point(1.0));
                let hit = c.excl.iter().any(|r| {
                    let v = enclose(r.0, r.1, r.1, &c.vars, self.w, self.eps, sc0, bx);
                    v.sign() == Some(r.2.flip())
                });
                if !hit {
                    self.fail(
                        at,
                        format!(
                            "no requirement of the case is certified violated on box {bx:?}; it cannot be excluded"
                        ),
                    );
                }
                Ok(())
            }
            b'P' => {
                let c = self.c;
                let v = enclose(c.kind, c.at, c.j, &c.vars, self.w, self.eps, self.sc, bx);
                if v.sign() != Some(c.need) {
                    self.fail(
                        at,
                        format!(
                            "the enclosure [{:e}, {:e}] over box {bx:?} does not have the required sign",
                            v.lo, v.hi
                        ),
                    );
                }
                Ok(())
            }
            b'0'..=b'9' | b'a'..=b'z' => {
                let d = if t.is_ascii_digit() {
                    usize::from(t - b'0')
                } else {
                    usize::from(t - b'a') + 10
                };
                if d >= 2 * bx.len() {
                    return Err(format!(
                        "token {at} (node {}): split coordinate {d} does not exist",
                        self.path_text()
                    ));
                }
                if depth >= MAX_TREE_DEPTH {
                    return Err(format!(
                        "token {at} (node {}): deeper than {MAX_TREE_DEPTH}",
                        self.path_text()
                    ));
                }
                let (slot, half) = (d / 2, d % 2);
                let (lo, hi) = (bx[slot][2 * half], bx[slot][2 * half + 1]);
                // arch: f64-ok (midpoint of two dyadic box ends: exact in binary)
                let mid = (lo + hi) / 2.0;
                bx[slot][2 * half + 1] = mid;
                self.path.push((d, false));
                let r = self.node(bx, depth + 1);
                self.path.pop();
                r?;
                bx[slot][2 * half + 1] = hi;
                bx[slot][2 * half] = mid;
                self.path.push((d, true));
                let r = self.node(bx, depth + 1);
                self.path.pop();
                r?;
                bx[slot][2 * half] = lo;
                Ok(())
            }
            other => Err(format!(
                "token {at} (node {}): unknown token '{}'",
                self.path_text(),
                char::from(other)
            )),
        }
    }
}

/// Replay `tree` for condition `c` over the product of its vertex disks
/// (`w` the enclosed centre-of-mass-frame vertices, `sc = (sin ρ, cos ρ)`
/// enclosures). A tree longer than [`MAX_TREE_TOKENS`], with trailing
/// tokens or ending early is malformed.
pub(super) fn replay(
    c: &Cond,
    w: &[IvPoint],
    eps: Interval,
    sc: (Interval, Interval),
    tree: &str,
) -> Replayed {
    if tree.len() > MAX_TREE_TOKENS {
        return Replayed {
            malformed: Some(format!("tree longer than {MAX_TREE_TOKENS} tokens")),
            failures: Vec::new(),
        };
    }
    let mut r = Replay {
        c,
        w,
        eps,
        sc,
        tokens: tree.as_bytes(),
        pos: 0,
        path: Vec::new(),
        failures: Vec::new(),
    };
    let mut bx = vec![[-1.0, 1.0, -1.0, 1.0]; c.vars.len()];
    let malformed = match r.node(&mut bx, 0) {
        Ok(()) if r.pos == tree.len() => None,
        Ok(()) => Some(format!("trailing tokens after position {}", r.pos)),
        Err(e) => Some(e),
    };
    Replayed {
        malformed,
        failures: r.failures,
    }
}

/// Most failing leaves listed per tree in a report (all are counted).
pub const MAX_LISTED_FAILURES: usize = 64;

/// The violations `(location, reason)` of one replayed condition: the
/// structural fault, every failing leaf up to [`MAX_LISTED_FAILURES`]
/// (location `{loc} node {path}`), and the total count if more failed.
pub(super) fn violations(loc: &str, r: &Replayed) -> Vec<(String, String)> {
    let mut out = Vec::new();
    if let Some(m) = &r.malformed {
        out.push((loc.to_string(), m.clone()));
    }
    for f in r.failures.iter().take(MAX_LISTED_FAILURES) {
        out.push((
            format!("{loc} node {}", f.path),
            format!("token {}: {}", f.token, f.reason),
        ));
    }
    if r.failures.len() > MAX_LISTED_FAILURES {
        out.push((
            loc.to_string(),
            format!(
                "{} leaves fail in all (the first {MAX_LISTED_FAILURES} are listed)",
                r.failures.len()
            ),
        ));
    }
    out
}

/// The per-condition trees of one certificate after [`replay_trees`].
pub(super) struct TreesReplayed {
    /// `(location, reason)` of every violation: per condition in order, then
    /// every tree whose id names no condition.
    pub violations: Vec<(String, String)>,
    /// Tokens of all trees found (trees over [`MAX_TREE_TOKENS`] excluded).
    pub tokens: usize,
    /// Failing leaves over all replayed trees.
    pub leaf_failures: usize,
}

/// What [`replay_trees`] replays against, and how it names locations.
pub(super) struct TreeSetting<'a> {
    /// The part's vertices in its centre-of-mass frame.
    pub w: &'a [QPoint],
    /// The disk radius ε.
    pub eps: &'a Rational,
    /// The angle ρ (or τ) as an exact f64, `None` if it is not one. Its
    /// `sin`, `cos` are enclosed with certified bounds; without them the
    /// replay fails closed (every condition is reported not certified).
    pub angle: Option<f64>,
    /// The angle's name in messages (`ρ`, `τ`).
    pub angle_name: &'a str,
    /// `false` when the certificate's structure is already wrong: trees are
    /// still looked up and counted, but not replayed.
    pub replay: bool,
}

/// Finds each condition's tree in `trees` by id (exactly one), replays it
/// ([`replay`]) and lists its [`violations`]; then flags every tree whose
/// id is no condition. `loc(id)` names a condition's location;
/// `unknown(i, id)` gives the `(location, reason)` of tree `i` naming none.
/// Shared by the `feeding-tolerance` and `half-interval-bound` checkers.
pub(super) fn replay_trees(
    conds: &[Cond],
    trees: &[Value],
    at: &TreeSetting<'_>,
    loc: &dyn Fn(&str) -> String,
    unknown: &dyn Fn(usize, &str) -> (String, String),
) -> TreesReplayed {
    let mut out = TreesReplayed {
        violations: Vec::new(),
        tokens: 0,
        leaf_failures: 0,
    };
    let w: Vec<IvPoint> =
        at.w.iter()
            .map(|p| (p.x.enclosure(), p.y.enclosure()))
            .collect();
    let eps = at.eps.enclosure();
    let sc = at.angle.and_then(sin_cos_interval);
    for c in conds {
        let here = loc(&c.id);
        let found: Vec<&Value> = trees
            .iter()
            .filter(|t| t["id"].as_str() == Some(c.id.as_str()))
            .collect();
        let tree = match found.as_slice() {
            [one] => one["tree"].as_str().unwrap_or(""),
            [] => {
                out.violations
                    .push((here, "no subdivision tree for this condition".into()));
                continue;
            }
            _ => {
                out.violations
                    .push((here, "several trees for this condition".into()));
                continue;
            }
        };
        if tree.len() > MAX_TREE_TOKENS {
            out.violations
                .push((here, format!("tree longer than {MAX_TREE_TOKENS} tokens")));
            continue;
        }
        out.tokens += tree.len();
        if !at.replay {
            continue;
        }
        // Fail closed: without certified sin, cos nothing is replayed.
        let Some(sc) = sc else {
            out.violations.push((
                here,
                format!(
                    "no certified enclosure of sin {a}, cos {a}: the tree cannot be replayed (not certified)",
                    a = at.angle_name
                ),
            ));
            continue;
        };
        let r = replay(c, &w, eps, sc, tree);
        out.leaf_failures += r.failures.len();
        out.violations.extend(violations(&here, &r));
    }
    for (i, t) in trees.iter().enumerate() {
        let id = t["id"].as_str().unwrap_or("");
        if !conds.iter().any(|c| c.id == id) {
            out.violations.push(unknown(i, id));
        }
    }
    out
}
