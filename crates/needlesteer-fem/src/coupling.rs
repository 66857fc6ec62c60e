//! Coupling terms of what is embedded in the tissue (the needle), SI units.
//!
//! Whatever is coupled to the body acts on it through forces `f_e` on its nodes and
//! their derivatives `K_e = −∂f_e/∂x` (stiffness) and `C_e = −∂f_e/∂v` (damping), the
//! [`External`] terms of one step. In the tissue's linearized backward-Euler step of
//! length `h` they add `h² K_e + h C_e` to the system matrix and `h (f_e − h K_e v)` to
//! the right-hand side (see [`crate::tissue`]).
//!
//! Terms given on embedded material points ([`Embedded`], `p = Σ_k w_k x_{n_k}`) act on
//! the nodes through the barycentric weights: a force `f` on `p` gives `w_k f` to node
//! `n_k`, and a 3×3 block `B` between points `p` and `q` gives `w_a w_b B` to the node
//! block `(n_a, n_b)`.

use crate::embedding::Embedded;
use crate::solver::Pattern;
use crate::FemError;
use nalgebra::{Matrix3, Vector3};
use needlesteer_math::{finite, non_negative};
use rustc_hash::FxHashMap as HashMap;

/// A spring of stiffness `k` (N/m) along the unit direction `t` at the embedded point
/// `p`: the rank-one stiffness `k (w ⊗ t)(w ⊗ t)ᵀ` over the DOFs of `p`'s nodes (`w`
/// its barycentric weights: `k w_a w_b t tᵀ` in node block `(n_a, n_b)`), N/m. The
/// needle's tip contact is one: it moves with the cutting front at every step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingSpring {
    /// Where the spring acts.
    pub at: Embedded,
    /// Its unit direction `t`.
    pub direction: Vector3<f64>,
    /// Its stiffness `k ≥ 0`, N/m.
    pub stiffness: f64,
}

/// Forces and their derivatives from something coupled to the tissue, for one step.
///
/// Blocks are 3×3 and indexed by node pairs `(a, b)`; only pairs with `a ≥ b` are
/// read (the lower triangle of a symmetric matrix: for `a > b` give the block
/// `(a, b)` once, for `a = b` the whole diagonal block). Entries on fixed DOFs are
/// ignored.
#[derive(Debug, Clone, Default)]
pub struct External {
    /// Forces on nodes, N (a node may appear more than once; they add).
    pub forces: Vec<(usize, Vector3<f64>)>,
    /// Stiffness blocks `K_e = −∂f_e/∂x`, N/m.
    pub stiffness: Vec<(usize, usize, Matrix3<f64>)>,
    /// Damping blocks `C_e = −∂f_e/∂v`, N·s/m.
    pub damping: Vec<(usize, usize, Matrix3<f64>)>,
    /// A part of `stiffness` that moves from step to step, named so that the solver's
    /// preconditioner follows it exactly instead of waiting for its next factorization
    /// (a Woodbury update of the factor, see [`crate::tissue`]). It must be in
    /// `stiffness` as well, which alone carries it into the step's matrix: a spring
    /// named here but not there costs iterations, not accuracy.
    pub moving_spring: Option<MovingSpring>,
}

impl External {
    /// Checks that every term names a node below `nodes` and is finite.
    pub fn validate(&self, nodes: usize) -> Result<(), FemError> {
        for (n, f) in &self.forces {
            check_node("external force", *n, nodes)?;
            for c in f.iter() {
                finite("external force component", *c)?;
            }
        }
        for (what, blocks) in [
            ("external stiffness block", &self.stiffness),
            ("external damping block", &self.damping),
        ] {
            for (a, b, m) in blocks {
                check_node(what, *a, nodes)?;
                check_node(what, *b, nodes)?;
                for c in m.iter() {
                    finite(what, *c)?;
                }
            }
        }
        if let Some(s) = &self.moving_spring {
            for (n, w) in s.at.nodes.iter().zip(&s.at.weights) {
                check_node("moving spring", *n, nodes)?;
                finite("moving spring weight", *w)?;
            }
            for c in s.direction.iter() {
                finite("moving spring direction component", *c)?;
            }
            non_negative("moving spring stiffness", s.stiffness)?;
        }
        Ok(())
    }

    /// The node pairs `(a, b)`, `a ≥ b`, of the stiffness and damping blocks that are
    /// read.
    pub(crate) fn lower_blocks(&self) -> impl Iterator<Item = (usize, usize)> + Clone + '_ {
        self.stiffness
            .iter()
            .chain(&self.damping)
            .filter(|(a, b, _)| a >= b)
            .map(|(a, b, _)| (*a, *b))
    }

    /// Adds the forces to the node forces `f`, N.
    pub(crate) fn add_forces(&self, f: &mut [Vector3<f64>]) {
        for (n, fe) in &self.forces {
            f[*n] += fe;
        }
    }

    /// `K_e v` for node velocities `v` (m/s), the symmetric `K_e` given by its lower
    /// blocks (a diagonal block by its lower triangle mirrored, as in the matrix), N/s.
    pub(crate) fn stiffness_times(&self, v: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
        let mut ke_v = vec![Vector3::zeros(); v.len()];
        add_blocks_times(&self.stiffness, 1.0, v, &mut ke_v);
        ke_v
    }

    /// Adds `h² K_e + h C_e` to the CSC values `vals` through the pattern's slots of the
    /// external blocks (which [`crate::solver::Solver::ensure_blocks`] must have made
    /// for them).
    pub(crate) fn add_matrix_blocks(&self, h: f64, pattern: &Pattern, vals: &mut [f64]) {
        for (blocks, scale) in [(&self.stiffness, h * h), (&self.damping, h)] {
            for &(a, b, ref k) in blocks {
                if a < b {
                    continue;
                }
                let slots = pattern.extra_slots(a, b);
                for (e, s) in slots.iter().enumerate() {
                    if *s != usize::MAX {
                        vals[*s] += scale * k[(e / 3, e % 3)];
                    }
                }
            }
        }
    }

    /// Adds `(h² K_e + h C_e) p` to `y` (node vectors: `p` in m/s, `y` in N·s), the
    /// matrix of [`External::add_matrix_blocks`]. Entries on fixed DOFs must see zeros
    /// in `p` and be ignored in `y`.
    pub(crate) fn add_matrix_times(&self, h: f64, p: &[Vector3<f64>], y: &mut [Vector3<f64>]) {
        add_blocks_times(&self.stiffness, h * h, p, y);
        add_blocks_times(&self.damping, h, p, y);
    }
}

/// Adds `scale B p` to `y` for the symmetric matrix `B` given by its lower blocks
/// `blocks`: a block `(a, b)`, `a > b`, acts as itself on `p_b` and transposed on `p_a`,
/// a diagonal block by its lower triangle mirrored (as the assembled matrix stores it);
/// blocks with `a < b` are not read.
fn add_blocks_times(
    blocks: &[(usize, usize, Matrix3<f64>)],
    scale: f64,
    p: &[Vector3<f64>],
    y: &mut [Vector3<f64>],
) {
    for &(a, b, ref k) in blocks {
        if a < b {
            continue;
        }
        if a == b {
            let lower = k.lower_triangle();
            let m = lower + lower.transpose() - Matrix3::from_diagonal(&k.diagonal());
            y[a] += m * p[a] * scale;
        } else {
            y[a] += k * p[b] * scale;
            y[b] += k.transpose() * p[a] * scale;
        }
    }
}

/// `index` if it is below the node count `nodes`.
fn check_node(what: &'static str, index: usize, nodes: usize) -> Result<usize, FemError> {
    if index < nodes {
        Ok(index)
    } else {
        Err(FemError::NodeOutOfRange { what, index, nodes })
    }
}

/// Sums forces on embedded points and blocks between them into [`External`] node terms
/// (see the module documentation).
///
/// The maps are keyed by node indices and hashed with rustc's Fx hash, a multiply and a
/// rotate per word: the default SipHash took about 4 % of the instructions of a
/// Figure 8 trial at 8 cells. Each key's sum is added in call order and the terms are
/// sorted at the end, so the hash does not touch the results.
#[derive(Default)]
pub(crate) struct Accumulator {
    forces: HashMap<usize, Vector3<f64>>,
    stiffness: HashMap<(usize, usize), Matrix3<f64>>,
    damping: HashMap<(usize, usize), Matrix3<f64>>,
    moving_spring: Option<MovingSpring>,
}

impl Accumulator {
    /// Adds the force `f` (N) on point `e`.
    pub(crate) fn force(&mut self, e: &Embedded, f: Vector3<f64>) {
        self.spread_force(e.nodes.into_iter().zip(e.weights), f);
    }

    /// Adds the force `f` (N) spread over node weights `(node, w)` (summing to one).
    pub(crate) fn spread_force(
        &mut self,
        weights: impl IntoIterator<Item = (usize, f64)>,
        f: Vector3<f64>,
    ) {
        for (n, w) in weights {
            *self.forces.entry(n).or_insert_with(Vector3::zeros) += f * w;
        }
    }

    /// Adds the block `m` of the point pair `(p, q)` (of a symmetric matrix given in
    /// full over ordered point pairs) to the lower node blocks.
    fn add(
        map: &mut HashMap<(usize, usize), Matrix3<f64>>,
        p: &Embedded,
        q: &Embedded,
        m: Matrix3<f64>,
    ) {
        for (a, wa) in p.nodes.iter().zip(&p.weights) {
            for (b, wb) in q.nodes.iter().zip(&q.weights) {
                if a >= b {
                    *map.entry((*a, *b)).or_insert_with(Matrix3::zeros) += m * (wa * wb);
                }
            }
        }
    }

    /// Adds the stiffness block `m` (N/m) of the point pair `(p, q)`.
    pub(crate) fn stiffness(&mut self, p: &Embedded, q: &Embedded, m: Matrix3<f64>) {
        Self::add(&mut self.stiffness, p, q, m);
    }

    /// Adds the spring `spring` to the stiffness blocks and names it the moving spring
    /// ([`External::moving_spring`]; a later one replaces it there, but both stay in the
    /// blocks).
    pub(crate) fn moving_spring(&mut self, spring: MovingSpring) {
        let t = spring.direction;
        self.stiffness(&spring.at, &spring.at, t * t.transpose() * spring.stiffness);
        self.moving_spring = Some(spring);
    }

    /// Adds the stiffness block `m` (N/m) of node `n` with itself.
    pub(crate) fn node_stiffness(&mut self, n: usize, m: Matrix3<f64>) {
        *self.stiffness.entry((n, n)).or_insert_with(Matrix3::zeros) += m;
    }

    /// Adds a point's own damping block `m` (N·s/m; `p = q`: the full matrix over its
    /// node pairs).
    pub(crate) fn damping(&mut self, p: &Embedded, q: &Embedded, m: Matrix3<f64>) {
        Self::add(&mut self.damping, p, q, m);
    }

    /// The node terms, sorted by node (forces) and node pair (blocks).
    pub(crate) fn finish(self) -> External {
        let blocks = |m: HashMap<(usize, usize), Matrix3<f64>>| {
            let mut v: Vec<_> = m.into_iter().map(|((a, b), k)| (a, b, k)).collect();
            v.sort_by_key(|(a, b, _)| (*a, *b));
            v
        };
        let mut forces: Vec<_> = self.forces.into_iter().collect();
        forces.sort_by_key(|(n, _)| *n);
        External {
            forces,
            stiffness: blocks(self.stiffness),
            damping: blocks(self.damping),
            moving_spring: self.moving_spring,
        }
    }
}
