//! The tissue: a corotational FEM body with consistent mass, Rayleigh damping and
//! linearized backward-Euler integration (SI units).
//!
//! Each step solves, over the free degrees of freedom,
//! `(M + h (D + C_e) + h² (K + K_e)) Δv = h (f_el(x) + f_e − D v − h (K + K_e) v)`,
//! with `D = α M + β K`, `K` the corotated stiffness at the current positions, and
//! `f_e`, `K_e = −∂f_e/∂x`, `C_e = −∂f_e/∂v` the [`External`] terms of whatever is
//! coupled to the body (the needle), then sets `v += Δv`, `x += h v`.
//!
//! The system is solved by conjugate gradients to a relative residual of `10⁻⁵`,
//! preconditioned by a Cholesky factor of a recent step's matrix (computed in single
//! precision, stored in half precision, renewed once the solves on it cost more than
//! their mean, its own cost included, and updated in between for the needle's moving
//! tip contact; the crate's private `solver`, `subtree_solve`, `half`, `renewal` and
//! `rank_update` modules); its products with the matrix are computed
//! element by element, and the matrix is assembled only when a factorization needs it
//! (the private `system` module). The sparsity pattern only grows when an
//! external term couples two nodes that no element couples; the symbolic analysis is
//! redone only at the next factorization after that, and every step reuses it, the
//! factor's storage and the scratch buffers.

use crate::coupling::External;
use crate::element::{Corotated, Tet};
use crate::lanes::{corotated4, LANES};
use crate::solver::Solver;
use crate::system::{element_values, ElementSlots, RotatedElement, StepSystem};
use crate::{FemError, Material, Mesh};
use faer::sparse::SparseColMat;
use nalgebra::{Matrix3, Point3, Vector3};
use needlesteer_math::{finite, positive};
use std::time::Instant;

/// [`Tissue::element_range`]'s work as a `pulp` operation: compiled for the best vector
/// instructions the processor has (four elements' `f64` lanes in one instruction where
/// it has AVX) and chosen at run time, with the same results on every path.
struct ElementRange<'a, 'b> {
    tissue: &'a Tissue,
    range: std::ops::Range<usize>,
    out: (&'b mut [Matrix3<f64>], &'b mut [RotatedElement]),
    a_m: f64,
    a_k: f64,
}

impl pulp::WithSimd for ElementRange<'_, '_> {
    type Output = NodeSums;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> NodeSums {
        self.tissue
            .element_range_body(self.range, self.out, self.a_m, self.a_k)
    }
}

/// Cumulative wall time of the phases of [`Tissue::step_coupled`], seconds.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepTimings {
    /// Steps timed.
    pub steps: usize,
    /// Element rotations, forces and `K v`.
    pub elements_s: f64,
    /// The external terms and the right-hand side.
    pub rhs_s: f64,
    /// The linear solve: conjugate gradients (their products with the system matrix
    /// computed element by element), and at a numeric
    /// factorization the matrix's assembly, the factorization and any symbolic
    /// analysis.
    pub solve_s: f64,
    /// Growing the pattern when an external term couples two nodes for the first time
    /// (included in `elements_s`; its symbolic analysis waits for the next
    /// factorization, in `solve_s`).
    pub pattern_growth_s: f64,
    /// What the linear solves took (factorizations, conjugate-gradient iterations).
    pub solver: crate::SolveStats,
}

/// A deformable body.
///
/// Fixed degrees of freedom (Dirichlet conditions) stay at their rest positions with
/// zero velocity; every state change goes through methods that keep it so.
#[derive(Debug)]
pub struct Tissue {
    /// The mesh (rest configuration).
    mesh: Mesh,
    /// The material.
    material: Material,
    /// Current node positions, m.
    x: Vec<Point3<f64>>,
    /// Current node velocities, m/s.
    v: Vec<Vector3<f64>>,
    tets: Vec<Tet>,
    mass: Vec<f64>,
    /// Global DOF `3 node + axis` → free index.
    dof: Vec<Option<usize>>,
    free: usize,
    solver: Solver,
    /// Where each element's matrix entries sit in the pattern.
    slots: ElementSlots,
    /// Each element's corotation at the last step: the warm start of the next.
    rotations: Vec<Matrix3<f64>>,
    /// The per-element outputs' storage of the next step's element pass.
    buffers: PassBuffers,
    /// Cumulative phase timings of the steps so far.
    timings: StepTimings,
    /// The smallest element volume ratio at the start of the last step.
    last_min_volume_ratio: f64,
}

/// The per-element rotations and the elastic energy at `x`.
struct Assembly {
    rotations: Vec<Matrix3<f64>>,
    energy: f64,
}

/// Storage for a step's per-element outputs (rotations and product data), kept
/// between steps: the pass writes every element's entries, so a step neither
/// allocates nor clears them (at 16 cells they are 4.9 MB).
#[derive(Debug, Clone, Default)]
struct PassBuffers {
    rotations: Vec<Matrix3<f64>>,
    rotated: Vec<RotatedElement>,
}

/// What one pass over the elements gives for a step.
struct ElementPass {
    /// Elastic node forces `f_el(x)`, N.
    forces: Vec<Vector3<f64>>,
    /// `K v`, N/s.
    kv: Vec<Vector3<f64>>,
    /// `M v`, kg m/s.
    mv: Vec<Vector3<f64>>,
    /// Each element's corotation.
    rotations: Vec<Matrix3<f64>>,
    /// Each element's data for products with `a_m M + a_k K`.
    rotated: Vec<RotatedElement>,
    /// The smallest element volume ratio `det F`.
    min_volume_ratio: f64,
}

/// What one half of an element pass sums over the nodes.
struct NodeSums {
    /// Elastic node forces, N.
    forces: Vec<Vector3<f64>>,
    /// `K v`, N/s.
    kv: Vec<Vector3<f64>>,
    /// `M v`, kg m/s.
    mv: Vec<Vector3<f64>>,
    /// The smallest element volume ratio `det F`.
    min_volume_ratio: f64,
}

/// Node masses (kg), the row sums of the consistent mass matrix: each element gives a
/// quarter of its mass `ρ V` to each of its nodes.
fn node_masses(tets: &[Tet], density: f64, nodes: usize) -> Vec<f64> {
    let mut mass = vec![0.0; nodes];
    for t in tets {
        for a in t.nodes {
            mass[a] += 0.25 * density * t.volume;
        }
    }
    mass
}

/// Numbers the free DOFs in global order (`3 node + axis`), `fixed(p)` saying which
/// axes of the node at rest position `p` are held; returns the numbering and the count.
fn number_dofs(
    nodes: &[Point3<f64>],
    fixed: impl Fn(&Point3<f64>) -> [bool; 3],
) -> Result<(Vec<Option<usize>>, usize), FemError> {
    let mut dof = vec![None; 3 * nodes.len()];
    let mut free = 0;
    for (i, p) in nodes.iter().enumerate() {
        let f = fixed(p);
        for axis in 0..3 {
            if !f[axis] {
                dof[3 * i + axis] = Some(free);
                free += 1;
            }
        }
    }
    if free == 0 {
        return Err(FemError::InvalidParameter {
            name: "free degrees of freedom",
            value: 0.0,
            expected: "at least one",
        });
    }
    Ok((dof, free))
}

impl Tissue {
    /// A body from `mesh` and `material`; `fixed(p)` says which axes of the node at rest
    /// position `p` are held at rest (Dirichlet conditions).
    pub fn new(
        mesh: Mesh,
        material: Material,
        fixed: impl Fn(&Point3<f64>) -> [bool; 3],
    ) -> Result<Self, FemError> {
        material.validate()?;
        let tets = mesh
            .tets
            .iter()
            .enumerate()
            .map(|(i, t)| Tet::new(i, *t, t.map(|n| mesh.nodes[n]), &material))
            .collect::<Result<Vec<_>, _>>()?;
        let n = mesh.nodes.len();
        let mass = node_masses(&tets, material.density, n);
        let (dof, free) = number_dofs(&mesh.nodes, fixed)?;
        let parallel = crate::parallel::step_is_parallel(tets.len());
        let solver = Solver::new(&mesh.nodes, &tets, &dof, free, parallel)?;
        let slots = ElementSlots::new(&tets, &dof);
        let x = mesh.nodes.clone();
        let rotations = vec![Matrix3::identity(); tets.len()];
        Ok(Self {
            rotations,
            buffers: PassBuffers::default(),
            v: vec![Vector3::zeros(); n],
            x,
            mesh,
            material,
            tets,
            mass,
            dof,
            free,
            solver,
            slots,
            timings: StepTimings::default(),
            last_min_volume_ratio: 1.0,
        })
    }

    /// The paper's tissue: the cube `[0, 0.1]³ m` with `cells` hexes per side
    /// ([`crate::mesh::DEFAULT_CELLS`] for the default mesh), the bottom face `y = 0`
    /// fixed.
    pub fn paper_cube(cells: usize, material: Material) -> Result<Self, FemError> {
        let mesh = Mesh::cube(0.1, cells)?;
        Self::new(mesh, material, |p| [p.y <= 1e-12; 3])
    }

    /// The mesh (rest configuration).
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The material.
    pub fn material(&self) -> &Material {
        &self.material
    }

    /// Current node positions, m (one per mesh node).
    pub fn positions(&self) -> &[Point3<f64>] {
        &self.x
    }

    /// Current node velocities, m/s (one per mesh node).
    pub fn velocities(&self) -> &[Vector3<f64>] {
        &self.v
    }

    /// Sets the node positions (m, one per node). Fixed DOFs must keep their rest
    /// positions. The elements' corotations from the last step stay the warm start of
    /// the next (a starting guess only: see [`Tet::rotation_from`]).
    pub fn set_positions(&mut self, x: &[Point3<f64>]) -> Result<(), FemError> {
        self.check_node_count("node positions", x.len())?;
        for (g, d) in self.dof.iter().enumerate() {
            let (n, i) = (g / 3, g % 3);
            let c = finite("node position coordinate", x[n][i])?;
            if d.is_none() && c != self.mesh.nodes[n][i] {
                return Err(FemError::InvalidParameter {
                    name: "position of a fixed degree of freedom",
                    value: c,
                    expected: "its rest position",
                });
            }
        }
        self.x.copy_from_slice(x);
        Ok(())
    }

    /// Sets the node velocities (m/s, one per node). Fixed DOFs must have zero velocity.
    pub fn set_velocities(&mut self, v: &[Vector3<f64>]) -> Result<(), FemError> {
        self.check_node_count("node velocities", v.len())?;
        for (g, d) in self.dof.iter().enumerate() {
            let (n, i) = (g / 3, g % 3);
            let c = finite("node velocity component", v[n][i])?;
            if d.is_none() && c != 0.0 {
                return Err(FemError::InvalidParameter {
                    name: "velocity of a fixed degree of freedom",
                    value: c,
                    expected: "0 m/s",
                });
            }
        }
        self.v.copy_from_slice(v);
        Ok(())
    }

    fn check_node_count(&self, what: &'static str, given: usize) -> Result<(), FemError> {
        let nodes = self.x.len();
        if given == nodes {
            Ok(())
        } else {
            Err(FemError::NodeCount { what, given, nodes })
        }
    }

    /// Whether a step runs its halves on two threads ([`crate::parallel`]: by default
    /// from [`crate::parallel::PARALLEL_MIN_TETS`] elements on).
    pub fn parallel_step(&self) -> bool {
        self.solver.parallel()
    }

    /// Runs the steps' halves on two threads (when the rayon pool has them) or on the
    /// calling thread, whatever the mesh size ([`crate::parallel::PARALLEL_MIN_TETS`]
    /// is the default threshold). The results are the
    /// same, bit for bit, either way.
    pub fn set_parallel_step(&mut self, parallel: bool) {
        self.solver.set_parallel(parallel);
    }

    /// Chooses one or two threads for the steps by [`crate::StepThreads`] (for this
    /// tissue's element count).
    pub fn set_step_threads(&mut self, threads: crate::StepThreads) {
        self.set_parallel_step(threads.parallel(self.tets.len()));
    }

    /// Number of free degrees of freedom.
    pub fn free_dofs(&self) -> usize {
        self.free
    }

    /// Number of symbolic analyses done so far (1 after construction; one more at each
    /// factorization after an external term coupled two nodes for the first time).
    pub fn symbolic_analyses(&self) -> usize {
        self.solver.stats().analyses
    }

    /// Cumulative phase timings of the steps so far.
    pub fn timings(&self) -> StepTimings {
        self.timings
    }

    /// The elements (rest data), in the mesh's order.
    pub(crate) fn elements(&self) -> &[Tet] {
        &self.tets
    }

    /// The elements and the free-DOF numbering, for the solver's tests.
    #[cfg(test)]
    pub(crate) fn solver_parts(&self) -> (Vec<Tet>, Vec<Option<usize>>) {
        (self.tets.clone(), self.dof.clone())
    }

    /// Node masses, kg: the row sums of the consistent mass matrix (a quarter of each
    /// element's mass `ρ V` to each of its nodes), whose product with a uniform
    /// acceleration is the consistent load of a body force.
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    /// The smallest element volume ratio `det F` at the start of the last step (1
    /// before any step): no element is inverted while it is positive.
    pub fn last_min_volume_ratio(&self) -> f64 {
        self.last_min_volume_ratio
    }

    /// Whether global DOF `3 node + axis` is fixed.
    pub fn is_fixed(&self, node: usize, axis: usize) -> bool {
        self.dof[3 * node + axis].is_none()
    }

    fn assemble(&self) -> Assembly {
        let mut rotations = Vec::with_capacity(self.tets.len());
        let mut energy = 0.0;
        for (t, guess) in self.tets.iter().zip(&self.rotations) {
            let xs = t.nodes.map(|n| self.x[n]);
            let r = Tet::rotation_from(&t.deformation_gradient(&xs), guess);
            let (_, r, e) = t.forces_with_rotation(&xs, r);
            rotations.push(r);
            energy += e;
        }
        Assembly { rotations, energy }
    }

    /// The CSC values of `a_m M + a_k K` (K corotated by `rotations`) on the pattern.
    fn matrix_values(&self, rotations: &[Matrix3<f64>], a_m: f64, a_k: f64) -> Vec<f64> {
        element_values(
            &self.tets,
            &self.slots,
            self.material.density,
            rotations,
            (a_m, a_k),
            self.solver.slots(),
        )
    }

    /// The system matrix `a_m M + a_k K` over the free DOFs (lower triangle stored),
    /// with `K` corotated at the current positions.
    pub fn system_matrix(&self, a_m: f64, a_k: f64) -> Result<SparseColMat<usize, f64>, FemError> {
        let asm = self.assemble();
        let vals = self.matrix_values(&asm.rotations, a_m, a_k);
        Ok(SparseColMat::new(self.solver.pattern().clone(), vals))
    }

    /// Makes sure every block of `ext` has slots in the pattern, growing the pattern if
    /// not.
    fn ensure_pattern(&mut self, ext: &External) -> Result<(), FemError> {
        if let Some(seconds) = self.solver.ensure_blocks(&self.dof, ext.lower_blocks())? {
            self.timings.pattern_growth_s += seconds;
        }
        Ok(())
    }

    /// One linearized backward-Euler step of `h` seconds under external node forces
    /// `f_ext` (N, one per node). Fixed DOFs keep their positions.
    pub fn step(&mut self, h: f64, f_ext: &[Vector3<f64>]) -> Result<(), FemError> {
        let ext = External {
            forces: f_ext.iter().copied().enumerate().collect(),
            ..Default::default()
        };
        self.step_coupled(h, &ext)
    }

    /// One linearized backward-Euler step of `h` seconds with the external terms `ext`
    /// (see the module documentation). Fixed DOFs keep their positions. The inputs are
    /// checked before anything changes.
    pub fn step_coupled(&mut self, h: f64, ext: &External) -> Result<(), FemError> {
        // A two-thread step runs inside the rayon pool, where a join hands its half to
        // the other thread far faster than from outside, and keeps the other worker
        // awake for its duration ([`crate::parallel`]).
        if self.parallel_step() && rayon::current_thread_index().is_none() {
            return crate::parallel::in_pool_kept_awake(|| self.step_coupled(h, ext));
        }
        positive("time step", h)?;
        ext.validate(self.x.len())?;
        let t0 = Instant::now();
        self.ensure_pattern(ext)?;
        let (alpha, beta) = (self.material.mass_damping, self.material.stiffness_damping);
        let (a_m, a_k) = (1.0 + h * alpha, h * beta + h * h);
        let buffers = std::mem::take(&mut self.buffers);
        let mut pass = self.element_pass(a_m, a_k, buffers);
        self.last_min_volume_ratio = pass.min_volume_ratio;
        let t1 = Instant::now();
        ext.add_forces(&mut pass.forces);
        // External stiffness: h² K_e in the matrix, −h K_e v on the right-hand side.
        let ke_v = ext.stiffness_times(&self.v);
        let mut rhs = self.step_rhs(h, &pass, &ke_v);
        let t2 = Instant::now();
        let system = StepSystem {
            tets: &self.tets,
            slots: &self.slots,
            density: self.material.density,
            rotations: &pass.rotations,
            elements: &pass.rotated,
            dof: &self.dof,
            free: self.free,
            ext,
            h,
            coefficients: (a_m, a_k),
            parallel: self.parallel_step(),
        };
        self.solver
            .solve_operator(&system, &mut rhs, crate::solver::STEP_PCG_TOLERANCE)?;
        if let Some(bad) = rhs.iter().find(|v| !v.is_finite()) {
            // Nothing has changed yet: the state stays the last finite one.
            return Err(FemError::NonFiniteStep {
                step: self.timings.steps,
                value: *bad,
            });
        }
        let t3 = Instant::now();
        self.timings.steps += 1;
        self.timings.elements_s += (t1 - t0).as_secs_f64();
        self.timings.rhs_s += (t2 - t1).as_secs_f64();
        self.timings.solve_s += (t3 - t2).as_secs_f64();
        self.timings.solver = self.solver.stats();
        // The last rotations become the next pass's storage.
        let rotations = std::mem::replace(&mut self.rotations, pass.rotations);
        self.buffers = PassBuffers {
            rotations,
            rotated: pass.rotated,
        };
        self.advance(h, &rhs);
        Ok(())
    }

    /// The system matrix of a step of `h` seconds with the elements' data of `pass`, the
    /// external terms `ext` and the coefficients `(a_m, a_k)` (see the module
    /// documentation), on the tissue's threads per step: what
    /// [`Tissue::step_coupled`] solves, for the tests (the step itself borrows the
    /// fields one by one, beside its solver).
    #[cfg(test)]
    fn step_system<'a>(
        &'a self,
        pass: &'a ElementPass,
        ext: &'a External,
        h: f64,
        coefficients: (f64, f64),
    ) -> StepSystem<'a> {
        StepSystem {
            tets: &self.tets,
            slots: &self.slots,
            density: self.material.density,
            rotations: &pass.rotations,
            elements: &pass.rotated,
            dof: &self.dof,
            free: self.free,
            ext,
            h,
            coefficients,
            parallel: self.parallel_step(),
        }
    }

    /// One pass over the elements at the current state: rotation (warm-started at the
    /// last step's), forces, `K v`, `M v` and what products with `a_m M + a_k K` need
    /// ([`RotatedElement`]), written into `buffers`' storage.
    ///
    /// The elements are split into two fixed halves, each summed into buffers of its own
    /// (on two threads on large meshes, [`crate::parallel`]), and the halves are added in order:
    /// the same sums, bit for bit, whatever the number of threads.
    fn element_pass(&self, a_m: f64, a_k: f64, buffers: PassBuffers) -> ElementPass {
        let (n, half) = (self.tets.len(), self.tets.len() / 2);
        let PassBuffers {
            mut rotations,
            mut rotated,
        } = buffers;
        // Every entry is written below: the old values need no clearing.
        rotations.resize(n, Matrix3::zeros());
        rotated.resize(n, RotatedElement::default());
        let (r_low, r_high) = rotations.split_at_mut(half);
        let (e_low, e_high) = rotated.split_at_mut(half);
        let (mut pass, upper) = crate::parallel::join(
            self.parallel_step(),
            || self.element_range(0..half, (r_low, e_low), a_m, a_k),
            || self.element_range(half..n, (r_high, e_high), a_m, a_k),
        );
        for (a, b) in pass.forces.iter_mut().zip(&upper.forces) {
            *a += b;
        }
        for (a, b) in pass.kv.iter_mut().zip(&upper.kv) {
            *a += b;
        }
        for (a, b) in pass.mv.iter_mut().zip(&upper.mv) {
            *a += b;
        }
        ElementPass {
            forces: pass.forces,
            kv: pass.kv,
            mv: pass.mv,
            rotations,
            rotated,
            min_volume_ratio: pass.min_volume_ratio.min(upper.min_volume_ratio),
        }
    }

    /// The elements `range`'s part of [`Tissue::element_pass`]: their rotations and
    /// product data into `out` (one entry per element of `range`), their node sums
    /// returned.
    fn element_range(
        &self,
        range: std::ops::Range<usize>,
        out: (&mut [Matrix3<f64>], &mut [RotatedElement]),
        a_m: f64,
        a_k: f64,
    ) -> NodeSums {
        pulp::Arch::new().dispatch(ElementRange {
            tissue: self,
            range,
            out,
            a_m,
            a_k,
        })
    }

    /// The body of [`Tissue::element_range`].
    #[inline(always)]
    fn element_range_body(
        &self,
        range: std::ops::Range<usize>,
        out: (&mut [Matrix3<f64>], &mut [RotatedElement]),
        a_m: f64,
        a_k: f64,
    ) -> NodeSums {
        let n_nodes = self.x.len();
        let mut f = vec![Vector3::zeros(); n_nodes];
        let mut kv = vec![Vector3::zeros(); n_nodes];
        let mut mv = vec![Vector3::zeros(); n_nodes];
        let mut min_ratio = f64::INFINITY;
        let (rotations, rotated) = out;
        let density = self.material.density;
        let mut add = |e: usize, vs: &[Vector3<f64>; 4], r: Matrix3<f64>, c: &Corotated| {
            let t = &self.tets[e];
            min_ratio = min_ratio.min(c.volume_ratio);
            // M_e v: ρV/20 (v_a + Σ_b v_b) on node a.
            let m = density * t.volume / 20.0;
            let sum: Vector3<f64> = vs.iter().sum();
            for (a, &n) in t.nodes.iter().enumerate() {
                f[n] += c.forces[a];
                kv[n] += c.kv[a];
                mv[n] += (vs[a] + sum) * m;
            }
            let i = e - range.start;
            rotated[i] = RotatedElement::new(t, &c.rotated_grads, density, (a_m, a_k));
            rotations[i] = r;
        };
        // Four elements at once ([`crate::lanes`]), the last few one by one: the same
        // results, bit for bit, added in element order.
        let mut e = range.start;
        while e + LANES <= range.end {
            let tets = [0, 1, 2, 3].map(|k| &self.tets[e + k]);
            let guesses = [0, 1, 2, 3].map(|k| &self.rotations[e + k]);
            let mut xs = [[Point3::origin(); 4]; LANES];
            let mut vs = [[Vector3::zeros(); 4]; LANES];
            for k in 0..LANES {
                for a in 0..4 {
                    let n = tets[k].nodes[a];
                    xs[k][a] = self.x[n];
                    vs[k][a] = self.v[n];
                }
            }
            corotated4(tets, &xs, &vs, guesses, |k, r, c| add(e + k, &vs[k], r, c));
            e += LANES;
        }
        for e in e..range.end {
            let t = &self.tets[e];
            let xs = t.nodes.map(|n| self.x[n]);
            let vs = t.nodes.map(|n| self.v[n]);
            let f_e = t.deformation_gradient(&xs);
            let r = Tet::rotation_from(&f_e, &self.rotations[e]);
            let c = t.corotated(&f_e, &vs, &r);
            add(e, &vs, r, &c);
        }
        NodeSums {
            forces: f,
            kv,
            mv,
            min_volume_ratio: min_ratio,
        }
    }

    /// The right-hand side `h (f − α M v) − (h β + h²) K v − h² K_e v` over the free
    /// DOFs (`f` the elastic and external forces of `pass`).
    fn step_rhs(&self, h: f64, pass: &ElementPass, ke_v: &[Vector3<f64>]) -> Vec<f64> {
        let (alpha, beta) = (self.material.mass_damping, self.material.stiffness_damping);
        let (f, kv) = (&pass.forces, &pass.kv);
        let mut rhs = vec![0.0; self.free];
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                let (n, i) = (g / 3, g % 3);
                rhs[*d] = h * (f[n][i] - alpha * pass.mv[n][i])
                    - (h * beta + h * h) * kv[n][i]
                    - h * h * ke_v[n][i];
            }
        }
        rhs
    }

    /// `v += Δv` on the free DOFs (`dv` over the free DOFs, m/s), `v = 0` on the fixed
    /// ones, then `x += h v`.
    fn advance(&mut self, h: f64, dv: &[f64]) {
        for (g, d) in self.dof.iter().enumerate() {
            let (n, i) = (g / 3, g % 3);
            match d {
                Some(d) => self.v[n][i] += dv[*d],
                None => self.v[n][i] = 0.0,
            }
        }
        for (x, v) in self.x.iter_mut().zip(&self.v) {
            *x += v * h;
        }
    }

    /// The linear static response `K u = f_ext` about the rest state (small
    /// deformations); sets `x = X + u` and `v = 0`.
    pub fn solve_static(&mut self, f_ext: &[Vector3<f64>]) -> Result<(), FemError> {
        self.x = self.mesh.nodes.clone();
        let rest_rot = vec![Matrix3::identity(); self.tets.len()];
        let vals = self.matrix_values(&rest_rot, 0.0, 1.0);
        let mut rhs = vec![0.0; self.free];
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                rhs[*d] = f_ext.get(g / 3).map_or(0.0, |f| f[g % 3]);
            }
        }
        self.solver
            .solve(&vals, &mut rhs, crate::solver::PCG_TOLERANCE)?;
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                self.x[g / 3][g % 3] += rhs[*d];
            }
        }
        self.v.iter_mut().for_each(|v| *v = Vector3::zeros());
        Ok(())
    }

    /// Kinetic (`½ vᵀ M v`, consistent mass) and elastic (corotational) energy, J.
    pub fn energy(&self) -> (f64, f64) {
        let kinetic = self
            .tets
            .iter()
            .map(|t| {
                // vᵀ M_e v = ρV/20 (Σ_a |v_a|² + |Σ_a v_a|²).
                let vs = t.nodes.map(|n| self.v[n]);
                let sum: Vector3<f64> = vs.iter().sum();
                let squares: f64 = vs.iter().map(|v| v.norm_squared()).sum();
                0.5 * self.material.density * t.volume / 20.0 * (squares + sum.norm_squared())
            })
            .sum();
        (kinetic, self.assemble().energy)
    }

    /// The smallest ratio of current to rest volume over all elements (negative if an
    /// element is inverted).
    pub fn min_volume_ratio(&self) -> f64 {
        self.tets
            .iter()
            .map(|t| {
                let xs = t.nodes.map(|n| self.x[n]);
                crate::mesh::signed_volume(&xs, &[0, 1, 2, 3]) / t.volume
            })
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::visit_entries;

    /// A mesh large enough for a two-thread step gives the same state, bit for bit,
    /// stepped from outside the rayon pool (the step moves into it), inside a pool of
    /// two threads, inside a pool of one, and with the step set to one thread.
    #[test]
    fn two_thread_step_is_the_same_outside_and_inside_the_pool() {
        let cells = 8;
        assert!(crate::parallel::step_is_parallel(6 * cells * cells * cells));
        let run = || {
            let mut t = Tissue::paper_cube(cells, Material::default()).unwrap();
            assert!(t.parallel_step());
            let f = top_pressure(&t, 500.0);
            for _ in 0..3 {
                t.step(0.02, &f).unwrap();
            }
            assert!(t.x != t.mesh().nodes, "the pressure moved the top");
            t.x
        };
        let outside = run();
        let mut serial = Tissue::paper_cube(cells, Material::default()).unwrap();
        serial.set_parallel_step(false);
        assert!(!serial.parallel_step());
        let f = top_pressure(&serial, 500.0);
        for _ in 0..3 {
            serial.step(0.02, &f).unwrap();
        }
        assert!(serial.x == outside, "one thread");
        for threads in [2, 1] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            assert!(pool.install(run) == outside, "{threads} threads");
        }
    }

    /// Consistent nodal loads of a uniform pressure `p` (Pa, pushing down) on the top
    /// face `y = L` of a structured cube: each boundary triangle gives a third of
    /// `p · area` to each vertex.
    fn top_pressure(t: &Tissue, p: f64) -> Vec<Vector3<f64>> {
        let mesh = t.mesh();
        let l = mesh.size;
        let mut f = vec![Vector3::zeros(); t.positions().len()];
        let top = |n: usize| (mesh.nodes[n].y - l).abs() < 1e-12;
        for tet in &mesh.tets {
            for skip in 0..4 {
                let face: Vec<usize> = (0..4).filter(|i| *i != skip).map(|i| tet[i]).collect();
                if face.iter().all(|n| top(*n)) {
                    let (a, b, c) = (
                        mesh.nodes[face[0]],
                        mesh.nodes[face[1]],
                        mesh.nodes[face[2]],
                    );
                    let area = 0.5 * (b - a).cross(&(c - a)).norm();
                    for n in face {
                        f[n].y -= p * area / 3.0;
                    }
                }
            }
        }
        f
    }

    /// Uniaxial compression under a known pressure matches E. With roller
    /// conditions on the planes x = 0, y = 0, z = 0 the exact solution is uniform
    /// uniaxial stress: the top moves by −pL/E and the sides expand by ν pL/E, which
    /// linear tetrahedra represent exactly.
    #[test]
    fn uniaxial_compression_matches_youngs_modulus() {
        let m = Material::default();
        let mesh = Mesh::cube(0.1, 4).unwrap();
        let mut t = Tissue::new(mesh, m, |p| [p.x < 1e-12, p.y < 1e-12, p.z < 1e-12]).unwrap();
        let p = 600.0; // Pa: 1 % strain
        let f = top_pressure(&t, p);
        t.solve_static(&f).unwrap();
        let l = 0.1;
        let want_y = -p * l / m.youngs_modulus;
        let want_x = m.poisson_ratio * p * l / m.youngs_modulus;
        for (n, x) in t.mesh().nodes.iter().enumerate() {
            let u = t.positions()[n] - x;
            let exp_y = want_y * x.y / l;
            let exp_x = want_x * x.x / l;
            assert!(
                (u.y - exp_y).abs() < 1e-6 * want_y.abs(),
                "node {n}: {} vs {exp_y}",
                u.y
            );
            assert!(
                (u.x - exp_x).abs() < 1e-6 * want_x.abs(),
                "node {n}: {} vs {exp_x}",
                u.x
            );
        }
        // The measured modulus, from the top displacement.
        let top = t
            .mesh()
            .nodes
            .iter()
            .position(|p| (p.y - l).abs() < 1e-12)
            .unwrap();
        let strain = -(t.positions()[top].y - t.mesh().nodes[top].y) / l;
        assert!((p / strain / m.youngs_modulus - 1.0).abs() < 1e-6);
    }

    /// The assembled system matrix is symmetric positive definite, also in a
    /// deformed state: its Cholesky factorization succeeds and `zᵀ A z > 0` for random z.
    #[test]
    fn system_matrix_is_spd() {
        let mut t = Tissue::paper_cube(3, Material::default()).unwrap();
        let mut x = t.positions().to_vec();
        for (i, x) in x.iter_mut().enumerate() {
            if x.y > 1e-12 {
                x.x += 0.002 * (i as f64 * 0.37).sin();
                x.z += 0.001 * (i as f64 * 0.91).cos();
            }
        }
        t.set_positions(&x).unwrap();
        let h = 0.01;
        let a = t.system_matrix(1.0 + h, h * h + 0.01 * h).unwrap();
        // Lower triangle stored: z^T A z = sum over entries with off-diagonals twice.
        let mut seed = 12345u64;
        for _ in 0..5 {
            let z: Vec<f64> = (0..t.free_dofs())
                .map(|_| {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
                    (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
                })
                .collect();
            let mut q = 0.0;
            for (c, col) in (0..a.ncols()).map(|c| (c, a.as_ref().col_range(c))) {
                let rows = a.as_ref().symbolic().row_idx();
                let vals = a.as_ref().val();
                for k in col {
                    let r = rows[k];
                    let v = vals[k];
                    q += if r == c {
                        v * z[r] * z[c]
                    } else {
                        2.0 * v * z[r] * z[c]
                    };
                }
            }
            assert!(q > 0.0);
        }
        let mut rhs = vec![1.0; t.free_dofs()];
        assert!(t
            .solver
            .solve(a.as_ref().val(), &mut rhs, crate::solver::PCG_TOLERANCE)
            .is_ok());
    }

    /// The product computed element by element equals the product with the assembled
    /// matrix (its lower triangle mirrored), in a deformed, moving state with external
    /// stiffness and damping blocks, diagonal and between nodes no element couples,
    /// some on fixed DOFs.
    #[test]
    fn element_products_match_the_assembled_matrix() {
        use crate::solver::Operator;
        let mut t = Tissue::paper_cube(4, Material::default()).unwrap();
        let mut x = t.positions().to_vec();
        let mut v = vec![Vector3::zeros(); x.len()];
        for (i, (x, v)) in x.iter_mut().zip(&mut v).enumerate() {
            if x.y > 1e-12 {
                let s = i as f64;
                *x += Vector3::new(0.004 * (s * 0.37).sin(), 0.003 * (s * 0.7).cos(), 0.002);
                *v = Vector3::new((s * 0.21).cos(), 0.5, (s * 1.3).sin()) * 0.01;
            }
        }
        t.set_positions(&x).unwrap();
        t.set_velocities(&v).unwrap();
        let bottom = t.mesh().nodes.iter().position(|p| p.y < 1e-12).unwrap();
        let top = t.mesh().nodes.len() - 1;
        let block = |k: f64| Matrix3::new(3.0, 0.5, -0.2, 0.7, 2.0, 0.1, -0.4, 0.3, 1.5) * k;
        let ext = External {
            forces: vec![],
            // A non-symmetric diagonal block: only its lower triangle counts.
            stiffness: vec![
                (top, top, block(400.0)),
                (top, 0, block(-90.0)),
                (top, bottom, block(50.0)),
            ],
            damping: vec![
                (top - 7, 3, block(2.0)),
                (5, 5, block(1.0)),
                (2, 9, block(7.0)),
            ],
            moving_spring: None,
        };
        t.ensure_pattern(&ext).unwrap();
        let h = 0.02;
        let coefficients = (1.0 + h, h * h + 0.01 * h);
        let pass = t.element_pass(coefficients.0, coefficients.1, Default::default());
        let system = StepSystem {
            parallel: true,
            ..t.step_system(&pass, &ext, h, coefficients)
        };
        let vals = system.values(t.solver.slots());
        let pattern = t.solver.pattern();
        let z: Vec<f64> = (0..t.free_dofs())
            .map(|i| (i as f64 * 0.613).sin())
            .collect();
        let mut want = vec![0.0; z.len()];
        for c in 0..pattern.ncols() {
            for k in pattern.col_range(c) {
                let r = pattern.row_idx()[k];
                want[r] += vals[k] * z[c];
                if r != c {
                    want[c] += vals[k] * z[r];
                }
            }
        }
        let got = system.times(&z);
        // One after the other, the halves give the same sums, bit for bit.
        let serial = StepSystem {
            parallel: false,
            ..system
        };
        assert_eq!(serial.times(&z), got);
        let scale = want.iter().fold(0.0, |m: f64, w| m.max(w.abs()));
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            assert!((g - w).abs() <= 1e-12 * scale, "DOF {i}: {g} vs {w}");
        }
    }

    /// The moving spring that the accumulator names is the one it adds to the blocks:
    /// `h² k (w ⊗ t)(w ⊗ t)ᵀ p` through the step system's `(u, c)` equals the blocks'
    /// product, on the free DOFs (the spring's tet touches the fixed bottom).
    #[test]
    fn the_named_moving_spring_is_the_one_in_the_blocks() {
        let t = Tissue::paper_cube(3, Material::default()).unwrap();
        let (e, tet) = t
            .tets
            .iter()
            .enumerate()
            .find(|(_, tet)| tet.nodes.iter().any(|n| t.mesh().nodes[*n].y < 1e-12))
            .unwrap();
        let at = crate::Embedded {
            tet: e,
            nodes: tet.nodes,
            weights: [0.1, 0.2, 0.3, 0.4],
        };
        let direction = Vector3::new(0.3, -0.5, 0.8).normalize();
        let mut acc = crate::coupling::Accumulator::default();
        acc.moving_spring(crate::MovingSpring {
            at,
            direction,
            stiffness: 2e4,
        });
        let ext = acc.finish();
        ext.validate(t.x.len()).unwrap();
        let h = 0.02;
        let pass = t.element_pass(1.0, 0.0, Default::default());
        let system = t.step_system(&pass, &ext, h, (1.0, 0.0));
        let (u, c) = crate::solver::Operator::moving_spring(&system).unwrap();
        assert_eq!(c, h * h * 2e4);
        let mut p = vec![Vector3::zeros(); t.x.len()];
        for (g, d) in t.dof.iter().enumerate() {
            if let Some(d) = d {
                p[g / 3][g % 3] = (*d as f64 * 0.37).sin();
            }
        }
        let mut want = vec![Vector3::zeros(); t.x.len()];
        ext.add_matrix_times(h, &p, &mut want);
        let free_p: Vec<f64> = (0..t.free)
            .map(|d| {
                let g = t.dof.iter().position(|x| *x == Some(d)).unwrap();
                p[g / 3][g % 3]
            })
            .collect();
        let up: f64 = u.iter().zip(&free_p).map(|(a, b)| a * b).sum();
        let mut checked = 0;
        for (g, d) in t.dof.iter().enumerate() {
            if let Some(d) = d {
                let (got, w) = (c * u[*d] * up, want[g / 3][g % 3]);
                assert!((got - w).abs() <= 1e-12 * c, "DOF {g}: {got} vs {w}");
                checked += usize::from(u[*d] != 0.0);
            }
        }
        assert!(checked >= 6, "the spring acts on {checked} free DOFs");
    }

    /// With damping and no forcing, the total energy decays monotonically.
    #[test]
    fn energy_decays_under_damping() {
        let mut t = Tissue::paper_cube(4, Material::default()).unwrap();
        // An initial shear velocity field (zero on the fixed bottom).
        let v: Vec<Vector3<f64>> = t
            .mesh()
            .nodes
            .iter()
            .map(|x| Vector3::new(0.05 * x.y / 0.1, 0.0, 0.02 * (x.y / 0.1).powi(2)))
            .collect();
        t.set_velocities(&v).unwrap();
        let none = vec![Vector3::zeros(); t.positions().len()];
        let mut last = {
            let (k, e) = t.energy();
            k + e
        };
        let e0 = last;
        for _ in 0..200 {
            t.step(1e-3, &none).unwrap();
            let (k, e) = t.energy();
            assert!(k + e <= last * (1.0 + 1e-9), "{} > {last}", k + e);
            last = k + e;
        }
        assert!(last < 0.5 * e0, "energy {last} of {e0}");
        assert!(t.min_volume_ratio() > 0.5);
    }

    /// Every tissue slot points at the entry it stands for: the element entries in the
    /// order of `visit_entries`.
    #[test]
    fn tissue_slots_point_at_their_own_entries() {
        let t = Tissue::paper_cube(2, Material::default()).unwrap();
        let mut want = Vec::new();
        visit_entries(&t.tets, &t.dof, |_, r, c| want.push((r, c)));
        let slots = t.solver.slots().tissue_slots();
        assert_eq!(slots.len(), want.len());
        let p = t.solver.pattern();
        for (&k, &(r, c)) in slots.iter().zip(&want) {
            let k = k as usize;
            assert!(p.col_range(c).contains(&k), "slot {k} outside column {c}");
            assert_eq!(p.row_idx()[k], r);
        }
    }

    /// An external term on a node past the last one is reported with that node's index
    /// (and the node count as the limit), not with the node count alone; nothing moves.
    #[test]
    fn out_of_range_external_node_reports_the_bad_index() {
        let mut t = Tissue::paper_cube(2, Material::default()).unwrap();
        let nodes = t.positions().len();
        assert_eq!(nodes, 27);
        let block = |a, b| External {
            stiffness: vec![(a, b, Matrix3::identity())],
            ..Default::default()
        };
        for (a, b, bad) in [(30, 0, 30), (26, 27, 27)] {
            assert_eq!(
                t.step_coupled(0.01, &block(a, b)).unwrap_err(),
                FemError::NodeOutOfRange {
                    what: "external stiffness block",
                    index: bad,
                    nodes,
                }
            );
        }
        let damping = External {
            damping: vec![(5, 41, Matrix3::identity())],
            ..Default::default()
        };
        assert_eq!(
            t.step_coupled(0.01, &damping).unwrap_err(),
            FemError::NodeOutOfRange {
                what: "external damping block",
                index: 41,
                nodes,
            }
        );
        let force = External {
            forces: vec![(3, Vector3::x()), (99, Vector3::x())],
            ..Default::default()
        };
        let e = t.step_coupled(0.01, &force).unwrap_err();
        assert_eq!(
            e,
            FemError::NodeOutOfRange {
                what: "external force",
                index: 99,
                nodes,
            }
        );
        assert!(e.to_string().contains("node 99") && e.to_string().contains("27 nodes"));
        let nan = External {
            forces: vec![(3, Vector3::new(0.0, f64::NAN, 0.0))],
            ..Default::default()
        };
        assert!(matches!(
            t.step_coupled(0.01, &nan),
            Err(FemError::InvalidParameter { .. })
        ));
        assert_eq!(t.timings().steps, 0);
        assert_eq!(t.positions(), t.mesh().nodes.as_slice());
    }

    /// State setters keep the Dirichlet conditions and the node count.
    #[test]
    fn setters_keep_fixed_dofs_at_rest() {
        let mut t = Tissue::paper_cube(2, Material::default()).unwrap();
        let mut x = t.positions().to_vec();
        x[0].y += 1e-3; // node 0 is on the fixed bottom face
        assert!(t.set_positions(&x).is_err());
        assert!(matches!(
            t.set_positions(&x[1..]),
            Err(FemError::NodeCount {
                given: 26,
                nodes: 27,
                ..
            })
        ));
        let mut v = vec![Vector3::zeros(); 27];
        v[0].x = 1.0;
        assert!(t.set_velocities(&v).is_err());
        assert_eq!(t.positions(), t.mesh().nodes.as_slice());
        let top = t.mesh().nodes.iter().position(|p| p.y > 0.09).unwrap();
        x[0].y -= 1e-3;
        x[top].x += 1e-3;
        t.set_positions(&x).unwrap();
        assert_eq!(t.positions()[top].x, t.mesh().nodes[top].x + 1e-3);
    }
}
