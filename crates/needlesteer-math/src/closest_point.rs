//! Branch-and-bound closest point between a helix and a point (Sections V-A to V-C).
//!
//! For a helix `t_φ` and a point `p` (both in the helix's start tip frame) we seek the
//! global minimum of `f(d) = ‖t_φ(d) − p‖` over an insertion interval `[d_lo, d_hi]`.
//! In the helix's cylindrical coordinates `p = (r_p, θ_p, z_p)` and the helix point is
//! `(a, q d, d sin θ)`, so
//!
//! ```text
//! f²(d) = (r_p − a)² + 4 a r_p sin²((q d − θ_p)/2) + (d sin θ − z_p)².
//! ```
//!
//! * **Initial intervals (Section V-B).** (a) Half a turn about the parameter where the
//!   helix reaches `z = z_p`: `|q d* − q z_p / sin θ| ≤ π`, corrected for the bounds of the
//!   insertion interval (a full-turn shift toward `z_p` must stay inside it) and for
//!   `b = a tan θ → 0`, where any one full turn suffices. (b) The sphere/cylinder bound:
//!   if `U` is the distance to any known point (of this or any other proposal), a better
//!   point must satisfy `|z* − z_p| ≤ sqrt(U² − (r_p − a)²)`, and none exists when
//!   `U < |r_p − a|`.
//! * **Lower bound (Section V-C, eq. (6)).** The distance from `p` to the cylindrical
//!   patch `{a} × [q d₀, q d₁] × [d₀ sin θ, d₁ sin θ]`, clamping the angle (modulo 2π) and
//!   `z` separately.
//! * **Search.** Depth-first, nearest child first; a node is pruned when its lower bound
//!   is within `tol` of the best value found. Each split evaluates the midpoint, and small
//!   nodes are polished by a few safeguarded Newton steps, which only tightens the upper
//!   bound. The returned distance is therefore within `tol` of the true global minimum
//!   (unless the search hits its work cap [`MAX_NODES`], which it reports).

use crate::helix::Helix;
use nalgebra::Point3;
use std::f64::consts::{PI, TAU};

/// The closest point found on a helix: the distance and the insertion length `d*`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// `‖t_φ(d*) − p‖`, in the unit of the helix radius.
    pub distance: f64,
    /// The insertion length `d*` at which it is attained.
    pub insertion: f64,
}

/// The closest point to `p` (tip frame) on the untwisted needle's path over insertions
/// `[0, length]`, in closed form: with no twist the tip runs the circle
/// `t(s) = (0, −r + r cos(s/r), r sin(s/r))` (it bends toward `−y`), so
/// `‖t(s) − p‖² = ‖p‖² + 2 r p_y + 2r² − 2 r (A cos(s/r) + B sin(s/r))` with
/// `A = p_y + r`, `B = p_z`. That is `C − 2 r R cos(s/r − c)`, `R = √(A² + B²)`,
/// `c = atan2(B, A)`: one minimum per turn, at `s = r c` (mod `2π r`), so over a prefix
/// the minimum is there if the prefix reaches it, else at an end. `length` may be
/// `+∞`. Lengths in the unit of `radius`.
pub fn circle_closest(radius: f64, p: &Point3<f64>, length: f64) -> ClosestPoint {
    let r = radius;
    let (a, b) = (p.y + r, p.z);
    let dist = |s: f64| {
        let th = s / r;
        let t = nalgebra::Vector3::new(0.0, -r + r * th.cos(), r * th.sin());
        (t - p.coords).norm()
    };
    let c = b.atan2(a).rem_euclid(std::f64::consts::TAU);
    let s_min = r * c;
    let length = length.max(0.0);
    if s_min <= length {
        return ClosestPoint {
            distance: dist(s_min),
            insertion: s_min,
        };
    }
    // Within the first turn, short of the minimum: the distance falls from 0 up to the
    // minimum only if the minimum comes before the maximum (c ≤ π), so compare the ends.
    let (d0, d1) = (dist(0.0), dist(length));
    if d1 < d0 {
        ClosestPoint {
            distance: d1,
            insertion: length,
        }
    } else {
        ClosestPoint {
            distance: d0,
            insertion: 0.0,
        }
    }
}

/// Counters of the branch-and-bound search, accumulated across calls.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Branch-and-bound nodes (intervals) examined.
    pub nodes: u64,
    /// Helix searches that survived the initial-interval bounds.
    pub searched: u64,
    /// Helix searches pruned before any node was examined.
    pub pruned: u64,
    /// Interval bounding boxes examined by workspace truncation (Section V-D).
    pub boxes: u64,
    /// Local minimisations of the continuous twist refinement (not branch and bound).
    pub refinements: u64,
    /// Searches stopped by [`MAX_NODES`] (the result is the best point found).
    pub exhausted: u64,
}

impl SearchStats {
    /// Adds `other`'s counters to `self`.
    pub fn add(&mut self, other: &SearchStats) {
        self.nodes += other.nodes;
        self.searched += other.searched;
        self.pruned += other.pruned;
        self.boxes += other.boxes;
        self.refinements += other.refinements;
        self.exhausted += other.exhausted;
    }
}

/// `(sin(α/2), cos(α/2))` of an angle `α`: the trigonometry of the search, carried from
/// node to node by the angle-addition and half-angle identities instead of recomputed.
/// Half angles keep `1 − cos α = 2 sin²(α/2)` exact for small `α`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Half {
    s: f64,
    c: f64,
}

impl Half {
    /// `Half` of `alpha`, by one `sin_cos`.
    #[inline]
    fn of(alpha: f64) -> Self {
        let (s, c) = crate::trig::sin_cos(0.5 * alpha);
        Self { s, c }
    }

    /// `Half` of `α + β`.
    #[inline]
    fn plus(self, o: Half) -> Half {
        Half {
            s: self.s * o.c + self.c * o.s,
            c: self.c * o.c - self.s * o.s,
        }
    }

    /// `Half` of `α − β`.
    #[inline]
    fn minus(self, o: Half) -> Half {
        Half {
            s: self.s * o.c - self.c * o.s,
            c: self.c * o.c + self.s * o.s,
        }
    }

    /// `Half` of `α / 2`, for `α ∈ [−π, π]` (so `cos(α/2) ≥ 0`): `cos(α/4) =
    /// √((1 + cos(α/2))/2)` (no cancellation for `cos(α/2) ≥ 0`), `sin(α/4) =
    /// sin(α/2) / (2 cos(α/4))`.
    #[inline]
    fn halved(self) -> Half {
        let c = (0.5 * (1.0 + self.c)).sqrt();
        Half {
            s: self.s / (2.0 * c),
            c,
        }
    }

    /// `sin α`.
    #[inline]
    fn sin(self) -> f64 {
        2.0 * self.s * self.c
    }

    /// `cos α`.
    #[inline]
    fn cos(self) -> f64 {
        1.0 - 2.0 * self.s * self.s
    }
}

/// A point expressed relative to one helix: the data every bound and evaluation needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelixQuery {
    rho: f64,
    /// `Half` of the point's angle `θ_p` about the helix axis.
    angle: Half,
    z: f64,
    a: f64,
    q: f64,
    s: f64,
    /// `(r_p − a)²`, the part of `f²` no insertion length can reduce.
    radial_sq: f64,
    /// `4 a r_p`.
    k: f64,
}

/// The midpoint of `[a, b]`, without overflow at the ends of the float range (near-planar
/// helices put an interval's ends near 1e308).
#[inline]
fn midpoint(a: f64, b: f64) -> f64 {
    let m = 0.5 * (a + b);
    if m.is_finite() {
        m
    } else {
        a + 0.5 * (b - a)
    }
}

/// Most nodes one search may examine. The depth cap alone bounds the stack, not the
/// work: on a near-planar helix (twist ~1e-300) the bounds cannot tell its turns apart
/// over an interval of 1e300, and a search once ran for minutes. Past the cap the search
/// returns the best point found so far and counts the event in
/// [`SearchStats::exhausted`]; no test trial comes near it (about ten nodes per helix).
pub const MAX_NODES: u64 = 1 << 18;

/// Safety cap on the search depth: intervals are never split below this width relative
/// to the initial interval (2⁻⁶⁰), so the search always terminates, even with `tol = 0`.
const MAX_DEPTH: u32 = 60;

/// Below this half-width angle `w` (rad) a node's half-width trigonometry comes from its
/// parent's by the half-angle identity; above it, from `sin_cos` (the identity needs
/// `w ≤ π`).
const HALVING_LIMIT: f64 = 2.0;

/// A branch-and-bound node: the insertion interval `[d0, d1]`, the lower bound on `f²`
/// over it, its depth, and `Half` of the angle `x = q m − θ_p` at its midpoint `m`.
#[derive(Debug, Clone, Copy)]
struct Node {
    d0: f64,
    d1: f64,
    lb: f64,
    depth: u32,
    x: Half,
}

/// What [`HelixQuery::eval`] finds on a node: the lower bound on `f²`, the midpoint
/// and `f²` there.
#[derive(Debug, Clone, Copy)]
struct NodeValue {
    lb: f64,
    m: f64,
    fm: f64,
}

/// The state of one branch-and-bound search: the best point so far, the node budget
/// and the counters. The search is a depth-first recursion (depth at most
/// [`MAX_DEPTH`]), nearer child first; its frames need no initialised stack array.
struct Search<'a> {
    q: &'a HelixQuery,
    tol: f64,
    polish_width: f64,
    best_sq: f64,
    best_d: f64,
    carried: bool,
    budget: u64,
    exhausted: bool,
    stats: &'a mut SearchStats,
}

impl Search<'_> {
    /// Examines node `n`, whose half-width angle has `Half` `hw`: prunes it if its bound
    /// cannot beat the best by `tol`, else polishes small nodes, splits it, and visits
    /// the children that can still win, nearer first.
    fn visit(&mut self, n: Node, hw: Half) {
        if self.exhausted {
            return;
        }
        if self.budget == 0 {
            // A degenerate query (a near-planar helix whose turns the bounds cannot
            // tell apart over a huge interval): keep the best point found.
            self.exhausted = true;
            return;
        }
        self.budget -= 1;
        self.stats.nodes += 1;
        let q = self.q;
        let cut = self.best_sq.sqrt() - self.tol;
        if n.lb.max(0.0).sqrt() >= cut || n.depth >= MAX_DEPTH {
            return;
        }
        let (a, b) = (n.d0, n.d1);
        let mid = midpoint(a, b);
        if b - a <= self.polish_width {
            let dz = mid * q.s - q.z;
            let fm = q.radial_sq + q.k * n.x.s * n.x.s + dz * dz;
            let (pd, pv) = q.polish(mid, fm, n.x, a, b);
            if pv < self.best_sq {
                self.best_sq = pv;
                self.best_d = pd;
                self.carried = pd == mid;
            }
        }
        // The children's half-width angle is half of this node's.
        let wc = 0.25 * q.q * (b - a);
        let hc = if 2.0 * wc <= HALVING_LIMIT {
            hw.halved()
        } else {
            Half::of(wc)
        };
        let (x1, x2) = (n.x.minus(hc), n.x.plus(hc));
        let v1 = q.eval(a, mid, x1, hc);
        let v2 = q.eval(mid, b, x2, hc);
        for v in [v1, v2] {
            if v.fm < self.best_sq {
                self.best_sq = v.fm;
                self.best_d = v.m;
                self.carried = true;
            }
        }
        let cut = self.best_sq.sqrt() - self.tol;
        let depth = n.depth + 1;
        let left = Node {
            d0: a,
            d1: mid,
            lb: v1.lb,
            depth,
            x: x1,
        };
        let right = Node {
            d0: mid,
            d1: b,
            lb: v2.lb,
            depth,
            x: x2,
        };
        let (near, far) = if v1.lb <= v2.lb {
            (left, right)
        } else {
            (right, left)
        };
        // Both admitted against the bound after this split; each re-checked on entry
        // against the best found by then.
        let (go_near, go_far) = (near.lb.max(0.0).sqrt() < cut, far.lb.max(0.0).sqrt() < cut);
        if go_near {
            self.visit(near, hc);
        }
        if go_far {
            self.visit(far, hc);
        }
    }
}

impl HelixQuery {
    /// Prepares the query of point `p` (in the helix's start tip frame) against `helix`.
    pub fn new(helix: &Helix, p: &Point3<f64>) -> Self {
        Self::within(helix, p, f64::INFINITY).expect("an infinite bound admits every helix")
    }

    /// Like [`HelixQuery::new`], but returns `None` when no point of the helix can be
    /// closer than `upper`: every helix point is at distance `a` from the axis, so the
    /// distance is at least `|r_p − a|`.
    ///
    /// The angle `θ_p = atan2(Y, X)` is kept as `(sin(θ_p/2), cos(θ_p/2))`, from
    /// `1 ± cos θ_p = (ρ ± X)/ρ` (written as `Y²/(ρ ∓ X)/ρ` where the sum would cancel).
    #[inline]
    pub fn within(helix: &Helix, p: &Point3<f64>, upper: f64) -> Option<Self> {
        let (x, y, z, rho) = Self::axial(helix, p);
        let a = helix.helix_radius();
        let radial = (rho - a).abs();
        if radial >= upper {
            return None;
        }
        let angle = if rho > 0.0 {
            let (plus, minus) = if x >= 0.0 {
                (rho + x, y * y / (rho + x))
            } else {
                (y * y / (rho - x), rho - x)
            };
            Half {
                s: (0.5 * minus / rho).sqrt().copysign(y),
                c: (0.5 * plus / rho).sqrt(),
            }
        } else {
            Half { s: 0.0, c: 1.0 }
        };
        Some(Self {
            rho,
            angle,
            z,
            a,
            q: helix.angular_rate(),
            s: helix.axial_rate(),
            radial_sq: radial * radial,
            k: 4.0 * a * rho,
        })
    }

    /// `|r_p − a|`: the distance from `p` (start tip frame) to the helix's cylinder, a
    /// lower bound on its distance to every point of the helix. Lengths in the unit of
    /// the helix radius.
    #[inline]
    pub fn radial_gap(helix: &Helix, p: &Point3<f64>) -> f64 {
        (Self::axial(helix, p).3 - helix.helix_radius()).abs()
    }

    /// `p − h_o` in the helix frame's `h_x, h_y, h_z` (see `Helix::cylindrical`), and
    /// its distance `r_p` from the axis.
    #[inline]
    fn axial(helix: &Helix, p: &Point3<f64>) -> (f64, f64, f64, f64) {
        let a = helix.helix_radius();
        let (s, c) = (helix.axial_rate(), helix.cos_slope());
        let x = p.y + a;
        let y = -s * p.x + c * p.z;
        let z = c * p.x + s * p.z;
        (x, y, z, (x * x + y * y).sqrt())
    }

    /// `Half` of the angle `q d − θ_p` at insertion `d`.
    #[inline]
    fn angle_at(&self, d: f64) -> Half {
        Half::of(self.q * d).minus(self.angle)
    }

    /// `f²` at insertion `d`, given `Half` of its angle `q d − θ_p`.
    #[inline]
    fn value(&self, d: f64, x: Half) -> f64 {
        let dz = d * self.s - self.z;
        self.radial_sq + self.k * x.s * x.s + dz * dz
    }

    /// `f²(d)`: the squared distance from the helix point at insertion `d` to the point.
    #[inline]
    pub fn distance_sq(&self, d: f64) -> f64 {
        self.value(d, self.angle_at(d))
    }

    /// `f(d)`.
    #[inline]
    pub fn distance(&self, d: f64) -> f64 {
        self.distance_sq(d).sqrt()
    }

    /// The eq. (6) lower bound on `f²` over `d ∈ [d0, d1]`.
    pub fn lower_bound_sq(&self, d0: f64, d1: f64) -> f64 {
        let m = midpoint(d0, d1);
        let w = 0.5 * self.q * (d1 - d0);
        self.patch(d0, d1, w, self.angle_at(m), Half::of(w))
    }

    /// The eq. (6) patch bound over `[d0, d1]` whose midpoint has angle `x` and whose
    /// half-width angle is `w` (`hw = Half` of it). The angular part is the distance from
    /// `θ_p` to the arc `[x − w, x + w]` (mod 2π): zero if the arc holds a multiple of 2π
    /// (`w ≥ π`, or `sin²(x/2) ≤ sin²(w/2)`, i.e. `cos x ≥ cos w`), else the nearer end,
    /// `min(sin²((x − w)/2), sin²((x + w)/2))`, since `sin²(·/2)` has no interior minimum
    /// between consecutive multiples of 2π.
    #[inline]
    fn patch(&self, d0: f64, d1: f64, w: f64, x: Half, hw: Half) -> f64 {
        let ang = if w >= PI || x.s * x.s <= hw.s * hw.s {
            0.0
        } else {
            let lo = x.minus(hw).s;
            let hi = x.plus(hw).s;
            (lo * lo).min(hi * hi)
        };
        let (z0, z1) = if self.s >= 0.0 {
            (d0 * self.s, d1 * self.s)
        } else {
            (d1 * self.s, d0 * self.s)
        };
        let dz = if self.z < z0 {
            z0 - self.z
        } else if self.z > z1 {
            self.z - z1
        } else {
            0.0
        };
        self.radial_sq + self.k * ang + dz * dz
    }

    /// The Section V-B initial interval within `[lo, hi]` that must contain every point
    /// closer than `upper` (pass `f64::INFINITY` for no bound), or `None` if no point of
    /// the helix in `[lo, hi]` can be closer than `upper`.
    pub fn initial_interval(&self, lo: f64, hi: f64, upper: f64) -> Option<(f64, f64)> {
        if lo > hi {
            return None;
        }
        let period = TAU / self.q;
        // (a) Half a turn about d_c = z_p / sin θ, kept valid under the bounds [lo, hi].
        let (mut d0, mut d1) = if self.s != 0.0 {
            let dc = self.z / self.s;
            let half = PI / self.q;
            (
                lo.max((dc - half).min(hi - period)),
                hi.min((dc + half).max(lo + period)),
            )
        } else {
            (lo, hi.min(lo + period))
        };
        // (b) Sphere of radius `upper` about p against the helix's cylinder.
        if upper.is_finite() {
            let w2 = upper * upper - self.radial_sq;
            if w2 < 0.0 {
                return None;
            }
            let w = w2.sqrt();
            if self.s != 0.0 {
                let (e0, e1) = ((self.z - w) / self.s, (self.z + w) / self.s);
                let (e0, e1) = if e0 <= e1 { (e0, e1) } else { (e1, e0) };
                d0 = d0.max(e0);
                d1 = d1.min(e1);
            } else if self.z.abs() > w {
                return None;
            }
        }
        (d0 <= d1).then_some((d0, d1))
    }

    /// Evaluates the node `[d0, d1]` with midpoint angle `x` and half-width angle
    /// `w = q (d1 − d0)/2` (`hw = Half` of it): the lower bound on `f²`, the midpoint `m`
    /// and `f²(m)`. The bound is the larger of the eq. (6) patch bound and a second-order
    /// Taylor bound about `m`: with `g = (f²)'(m)` and `L` a lower bound of `(f²)''` over
    /// the node (`(f²)'' = (k/2) q² cos(q d − θ_p) + 2 sin²θ`, with the cosine minimised
    /// over the node's angle range: `−1` if the range holds an odd multiple of π, i.e.
    /// `cos x ≤ −cos w`, else `cos x cos w − |sin x| sin w`),
    /// `f²(m + t) ≥ f²(m) + g t + L t²/2` for `|t| ≤ h = (d1 − d0)/2` by Taylor's
    /// theorem. The patch bound converges linearly in the node width, the Taylor bound
    /// quadratically; together they keep the node count logarithmic in `1/tol` even at
    /// flat minima. No trigonometric call: `x` and `hw` come from the parent.
    #[inline]
    fn eval(&self, d0: f64, d1: f64, x: Half, hw: Half) -> NodeValue {
        let m = midpoint(d0, d1);
        let h = 0.5 * (d1 - d0);
        let w = self.q * h;
        let patch = self.patch(d0, d1, w, x, hw);
        let dz = m * self.s - self.z;
        let fm = self.radial_sq + self.k * x.s * x.s + dz * dz;
        if w > 1.0 {
            return NodeValue { lb: patch, m, fm };
        }
        let (sx, cx) = (x.sin(), x.cos());
        let (sw, cw) = (hw.sin(), hw.cos());
        let cmin = if cx <= -cw {
            -1.0
        } else {
            cx * cw - sx.abs() * sw
        };
        let g = 0.5 * self.k * self.q * sx + 2.0 * self.s * dz;
        let l = 0.5 * self.k * self.q * self.q * cmin + 2.0 * self.s * self.s;
        let drop = if l > 0.0 && g.abs() <= l * h {
            -0.5 * g * g / l
        } else {
            -g.abs() * h + 0.5 * l * h * h
        };
        NodeValue {
            lb: patch.max(fm + drop),
            m,
            fm,
        }
    }

    /// [`HelixQuery::eval`] of `[d0, d1]` from scratch (two `sin_cos`).
    fn node(&self, d0: f64, d1: f64) -> (NodeValue, Half, Half) {
        let w = 0.5 * self.q * (d1 - d0);
        let x = self.angle_at(midpoint(d0, d1));
        let hw = Half::of(w);
        (self.eval(d0, d1, x, hw), x, hw)
    }

    /// The initial interval within `[lo, hi]` (Section V-B) if its lower bound can beat
    /// `upper` by more than `tol`; `None` if this helix cannot. Used to skip work (such
    /// as workspace truncation) for helices that would be pruned anyway.
    pub fn candidate_interval(&self, lo: f64, hi: f64, upper: f64, tol: f64) -> Option<(f64, f64)> {
        let (d0, d1) = self.initial_interval(lo, hi, upper)?;
        let (v, _, _) = self.node(d0, d1);
        (v.lb.max(0.0).sqrt() < upper - tol).then_some((d0, d1))
    }

    /// Up to three safeguarded Newton steps on `f²` from `d` (with `f²(d) = best_sq` and
    /// angle `x` there), kept inside `[d0, d1]`. One `sin_cos` per step. Returns the best
    /// (insertion, f²) seen, starting from `(d, best_sq)`.
    fn polish(&self, mut d: f64, mut best_sq: f64, mut x: Half, d0: f64, d1: f64) -> (f64, f64) {
        let mut best_d = d;
        for _ in 0..3 {
            let (sx, cx) = (x.sin(), x.cos());
            let dz = d * self.s - self.z;
            // d/dd f² and d²/dd² f².
            let g = 0.5 * self.k * self.q * sx + 2.0 * self.s * dz;
            let h = 0.5 * self.k * self.q * self.q * cx + 2.0 * self.s * self.s;
            if h <= 0.0 {
                break;
            }
            // max/min, not clamp: never a panic, whatever the interval's ends are.
            let next = (d - g / h).max(d0).min(d1);
            let xn = self.angle_at(next);
            let v = self.value(next, xn);
            if v < best_sq {
                best_sq = v;
                best_d = next;
                d = next;
                x = xn;
            } else {
                break;
            }
        }
        (best_d, best_sq)
    }

    /// A local minimum of `f` near `start`: up to `iterations` safeguarded Newton steps
    /// on `f²`, kept inside `[lo, hi]`. Not global (use [`HelixQuery::closest`] for
    /// that); it never returns a point worse than `start`.
    pub fn local_min(&self, start: f64, lo: f64, hi: f64, iterations: usize) -> ClosestPoint {
        let d = start.max(lo).min(hi);
        let x = self.angle_at(d);
        let mut best = (d, self.value(d, x));
        for _ in 0..iterations.div_ceil(3) {
            let next = self.polish(best.0, best.1, self.angle_at(best.0), lo, hi);
            if next.1 >= best.1 {
                break;
            }
            best = next;
        }
        ClosestPoint {
            distance: best.1.sqrt(),
            insertion: best.0,
        }
    }

    /// Global minimum of `f` over `[lo, hi]`, searched only if it can beat `upper` by
    /// more than `tol`.
    ///
    /// Returns `Some` with a point whose distance is below `upper` and within `tol` of
    /// the true minimum over `[lo, hi]`, or `None` if no point is closer than
    /// `upper − tol`. Node counts are added to `stats`.
    ///
    /// Two `sin_cos` set up the root; every node below takes its trigonometry from its
    /// parent: a child's midpoint angle is the parent's `∓` the child's half-width
    /// (angle addition), and the child's half-width is half the parent's (half-angle
    /// identity). Each polish step costs one `sin_cos`. A distance taken
    /// from carried trigonometry is recomputed from scratch at the insertion returned.
    pub fn closest(
        &self,
        lo: f64,
        hi: f64,
        upper: f64,
        tol: f64,
        stats: &mut SearchStats,
    ) -> Option<ClosestPoint> {
        let Some((d0, d1)) = self.initial_interval(lo, hi, upper) else {
            stats.pruned += 1;
            return None;
        };
        let (root, x0, hw0) = self.node(d0, d1);
        if root.lb.max(0.0).sqrt() >= upper - tol {
            stats.pruned += 1;
            return None;
        }
        stats.searched += 1;
        let mut best_sq = upper * upper;
        let mut best_d = f64::NAN;
        // Whether best_sq came from a node's carried trigonometry (rounding accumulates
        // with depth) rather than a fresh `sin_cos`.
        let mut carried = false;
        for (d, v) in [
            (d0, self.value(d0, x0.minus(hw0))),
            (d1, self.value(d1, x0.plus(hw0))),
            (root.m, root.fm),
        ] {
            if v < best_sq {
                best_sq = v;
                best_d = d;
            }
        }
        let mut search = Search {
            q: self,
            tol,
            polish_width: 0.25 * TAU / self.q,
            best_sq,
            best_d,
            carried: false,
            budget: MAX_NODES,
            exhausted: false,
            stats,
        };
        search.visit(
            Node {
                d0,
                d1,
                lb: root.lb,
                depth: 0,
                x: x0,
            },
            hw0,
        );
        if search.exhausted {
            search.stats.exhausted += 1;
        }
        let (mut best_sq, best_d) = (search.best_sq, search.best_d);
        carried |= search.carried;
        if best_d.is_nan() {
            None
        } else {
            if carried {
                best_sq = self.distance_sq(best_d);
            }
            Some(ClosestPoint {
                distance: best_sq.sqrt(),
                insertion: best_d,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Dense brute-force minimum of f over [lo, hi]: the independent truth.
    fn dense_min(h: &Helix, p: &Point3<f64>, lo: f64, hi: f64, n: usize) -> (f64, f64) {
        let mut best = (f64::INFINITY, lo);
        for i in 0..=n {
            let d = lo + (hi - lo) * i as f64 / n as f64;
            let v = (h.position(d) - p.coords).norm();
            if v < best.0 {
                best = (v, d);
            }
        }
        best
    }

    #[test]
    fn distance_formula_matches_cartesian() {
        let h = Helix::new(1.0, 3.7).unwrap();
        let p = Point3::new(0.3, -0.8, 2.1);
        let q = HelixQuery::new(&h, &p);
        for i in 0..100 {
            let d = i as f64 * 0.07;
            let want = (h.position(d) - p.coords).norm();
            assert!((q.distance(d) - want).abs() < 1e-12);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// The eq. (6) patch bound never exceeds f anywhere in the interval.
        #[test]
        fn lower_bound_is_a_lower_bound(phi in -40.0f64..40.0, px in -3.0f64..3.0, py in -3.0f64..3.0,
                                         pz in -1.0f64..6.0, d0 in 0.0f64..6.0, w in 0.0f64..3.0) {
            let h = Helix::new(1.0, phi).unwrap();
            let q = HelixQuery::new(&h, &Point3::new(px, py, pz));
            let lb = q.lower_bound_sq(d0, d0 + w);
            for i in 0..=200 {
                let d = d0 + w * i as f64 / 200.0;
                prop_assert!(lb <= q.distance_sq(d) + 1e-12);
            }
        }

        /// The combined (patch + Taylor) node bound never exceeds f in the node.
        #[test]
        fn node_bound_is_a_lower_bound(phi in -40.0f64..40.0, px in -3.0f64..3.0, py in -3.0f64..3.0,
                                       pz in -1.0f64..6.0, d0 in 0.0f64..6.0, w in 0.0f64..1.0) {
            let h = Helix::new(1.0, phi).unwrap();
            let q = HelixQuery::new(&h, &Point3::new(px, py, pz));
            let w = w / h.angular_rate();
            let (v, _, _) = q.node(d0, d0 + w);
            let lb = v.lb;
            for i in 0..=200 {
                let d = d0 + w * i as f64 / 200.0;
                prop_assert!(lb <= q.distance_sq(d) + 1e-12, "lb {} f2 {}", lb, q.distance_sq(d));
            }
        }

        /// Branch and bound is global. It is never worse than dense sampling by
        /// more than the tolerance, on random helices, points and intervals (incl. φ = 0
        /// and huge |φ|).
        #[test]
        fn branch_and_bound_matches_dense_sampling(
            theta_frac in -0.99995f64..0.99995, r in 0.3f64..3.0,
            px in -4.0f64..4.0, py in -4.0f64..4.0, pz in -2.0f64..7.0,
            lo in 0.0f64..2.0, len in 0.0f64..8.0, circle in proptest::bool::weighted(0.1)
        ) {
            let theta = if circle { 0.0 } else { theta_frac * std::f64::consts::FRAC_PI_2 };
            let h = Helix::from_slope(r, theta).unwrap();
            let p = Point3::new(px, py, pz) * r;
            let (lo, hi) = (lo * r, (lo + len) * r);
            let q = HelixQuery::new(&h, &p);
            let tol = 1e-7 * r;
            let mut stats = SearchStats::default();
            let got = q.closest(lo, hi, f64::INFINITY, tol, &mut stats).expect("unbounded search finds a point");
            prop_assert!(got.insertion >= lo && got.insertion <= hi);
            prop_assert!(((h.position(got.insertion) - p.coords).norm() - got.distance).abs() < 1e-9);
            let (dense, _) = dense_min(&h, &p, lo, hi, 20_000);
            prop_assert!(got.distance <= dense + tol, "bb {} > dense {}", got.distance, dense);
        }
    }

    #[test]
    fn upper_bound_prunes_and_never_misses_better_points() {
        let h = Helix::new(1.0, 2.0).unwrap();
        let p = Point3::new(0.5, -0.5, 3.0);
        let q = HelixQuery::new(&h, &p);
        let mut st = SearchStats::default();
        let best = q.closest(0.0, 10.0, f64::INFINITY, 1e-9, &mut st).unwrap();
        // With an upper bound just above the optimum, we still find it.
        let again = q
            .closest(0.0, 10.0, best.distance + 1e-3, 1e-9, &mut st)
            .unwrap();
        assert!((again.distance - best.distance).abs() < 1e-9);
        // With an upper bound below the optimum, nothing is returned.
        assert!(q
            .closest(0.0, 10.0, best.distance - 1e-3, 1e-9, &mut st)
            .is_none());
    }

    #[test]
    fn respects_lower_insertion_bound() {
        // The target is behind the tip: the best admissible point is d = 0 (the tip).
        let h = Helix::new(1.0, 0.5).unwrap();
        let p = Point3::new(0.0, 0.0, -1.0);
        let q = HelixQuery::new(&h, &p);
        let got = q
            .closest(0.0, 3.0, f64::INFINITY, 1e-9, &mut SearchStats::default())
            .unwrap();
        assert!(got.insertion.abs() < 1e-9);
        assert!((got.distance - 1.0).abs() < 1e-9);
    }

    /// The closed-form circle minimum against dense sampling, for prefixes shorter and
    /// longer than a turn, targets in and out of the circle's plane.
    #[test]
    fn circle_closest_matches_dense_sampling() {
        let h = crate::Helix::new(1.5, 0.0).unwrap();
        for p in [
            Point3::new(0.0, -1.0, 2.0),
            Point3::new(0.3, 0.5, -0.4),
            Point3::new(-0.2, -4.0, 0.1),
            Point3::new(1.0, 0.0, 0.0),
        ] {
            for len in [0.3, 2.0, 5.0, 12.0, f64::INFINITY] {
                let c = circle_closest(1.5, &p, len);
                let top = len.min(3.0 * std::f64::consts::TAU);
                let mut best = f64::INFINITY;
                for k in 0..=200_000 {
                    let d = top * k as f64 / 200_000.0;
                    best = best.min((h.position(d) - p.coords).norm());
                }
                assert!(
                    (c.distance - best).abs() < 1e-6,
                    "{p} {len}: {} vs {best}",
                    c.distance
                );
                assert!(c.insertion <= len);
                assert!(((h.position(c.insertion) - p.coords).norm() - c.distance).abs() < 1e-12);
            }
        }
    }
}
