//! The tissue: a corotational FEM body with lumped mass, Rayleigh damping and
//! linearized backward-Euler integration (SI units).
//!
//! Each step solves, over the free degrees of freedom,
//! `(M + h (D + C_e) + h² (K + K_e)) Δv = h (f_el(x) + f_e − D v − h (K + K_e) v)`,
//! with `D = α M + β K`, `K` the corotated stiffness at the current positions, and
//! `f_e`, `K_e = −∂f_e/∂x`, `C_e = −∂f_e/∂v` the [`External`] terms of whatever is
//! coupled to the body (the needle), then sets `v += Δv`, `x += h v`.
//!
//! The sparsity pattern only grows when an external term couples two nodes that no
//! element couples; the symbolic Cholesky analysis (nested-dissection ordering of the
//! nodes, supernodal) is
//! redone only then, and every step reuses it, the factor's storage and the scratch
//! buffers.

use crate::element::Tet;
use crate::{FemError, Material, Mesh};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholesky, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{Pair, SparseColMat, SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};
use nalgebra::{Matrix3, Point3, Vector3};
use std::collections::{BTreeSet, HashMap};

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
}

/// Cumulative wall time of the phases of [`Tissue::step_coupled`], seconds.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepTimings {
    /// Steps timed.
    pub steps: usize,
    /// Element rotations, forces and `K v`.
    pub elements_s: f64,
    /// Filling the system matrix (elements and external blocks).
    pub matrix_s: f64,
    /// Numeric Cholesky factorization and solve.
    pub solve_s: f64,
    /// Re-analyses of a grown pattern (included in `elements_s`).
    pub analyses_s: f64,
}

/// The sparse system: pattern, slots, symbolic factorization and reusable storage.
struct Solver {
    pattern: SymbolicSparseColMat<usize>,
    /// For each tissue entry in assembly order, its position in the CSC values.
    slots: Vec<usize>,
    /// Node pairs `(a ≥ b)` coupled only by external terms.
    extra_pairs: BTreeSet<(usize, usize)>,
    /// CSC slots of the lower-triangle entries of each extra pair (row-major 3×3, or
    /// `usize::MAX` for entries on fixed DOFs or above the diagonal).
    extra_slots: HashMap<(usize, usize), [usize; 9]>,
    symbolic: SymbolicCholesky<usize>,
    factor: Vec<f64>,
    factor_scratch: MemBuffer,
    solve_scratch: MemBuffer,
}

/// A deformable body.
#[derive(Debug)]
pub struct Tissue {
    /// The mesh (rest configuration).
    pub mesh: Mesh,
    /// The material.
    pub material: Material,
    /// Current node positions, m.
    pub x: Vec<Point3<f64>>,
    /// Current node velocities, m/s.
    pub v: Vec<Vector3<f64>>,
    tets: Vec<Tet>,
    mass: Vec<f64>,
    /// Global DOF `3 node + axis` → free index.
    dof: Vec<Option<usize>>,
    free: usize,
    solver: Solver,
    /// The fill-reducing DOF order (forward, inverse).
    order: (Vec<usize>, Vec<usize>),
    /// Each element's corotation at the last step: the warm start of the next.
    rotations: Vec<Matrix3<f64>>,
    /// Number of symbolic analyses so far (1 after construction).
    analyses: usize,
    /// Cumulative phase timings of the steps so far.
    pub timings: StepTimings,
    /// The smallest element volume ratio at the start of the last step.
    last_min_volume_ratio: f64,
}

/// The per-element rotations and the elastic energy at `x`.
struct Assembly {
    rotations: Vec<Matrix3<f64>>,
    energy: f64,
}

impl std::fmt::Debug for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solver")
            .field("dofs", &self.pattern.ncols())
            .field("entries", &self.pattern.row_idx().len())
            .field("factor_entries", &self.factor.len())
            .field("extra_pairs", &self.extra_pairs.len())
            .finish()
    }
}

fn factorization_error(e: impl std::fmt::Debug) -> FemError {
    FemError::Factorization(format!("{e:?}"))
}

impl Solver {
    /// Builds the pattern of the tissue entries plus `extra_pairs`, and analyses it.
    fn new(
        tets: &[Tet],
        dof: &[Option<usize>],
        free: usize,
        order: &(Vec<usize>, Vec<usize>),
        extra_pairs: BTreeSet<(usize, usize)>,
    ) -> Result<Self, FemError> {
        let mut pairs = Vec::new();
        visit_entries(tets, dof, |r, c| pairs.push(Pair::new(r, c)));
        let tissue_entries = pairs.len();
        for d in 0..free {
            pairs.push(Pair::new(d, d));
        }
        for &(a, b) in &extra_pairs {
            for_block_entries(dof, a, b, |_, r, c| pairs.push(Pair::new(r, c)));
        }
        let (pattern, _) = SymbolicSparseColMat::try_new_from_indices(free, free, &pairs)
            .map_err(factorization_error)?;
        let slot = |r: usize, c: usize| -> usize {
            let range = pattern.col_range(c);
            let rows = &pattern.row_idx()[range.clone()];
            range.start + rows.binary_search(&r).unwrap_or(0)
        };
        // Slots of the tissue entries only: the extra pairs get theirs in `extra_slots`.
        let slots: Vec<usize> = pairs[..tissue_entries + free]
            .iter()
            .map(|p| slot(p.row, p.col))
            .collect();
        let perm = PermRef::new_checked(&order.0, &order.1, free);
        let symbolic = factorize_symbolic_cholesky(
            pattern.as_ref(),
            Side::Lower,
            SymmetricOrdering::Custom(perm),
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(factorization_error)?;
        let factor = vec![0.0; symbolic.len_val()];
        let factor_scratch = MemBuffer::new(
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
        );
        let solve_scratch = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        let mut solver = Self {
            pattern,
            slots,
            extra_pairs,
            extra_slots: HashMap::new(),
            symbolic,
            factor,
            factor_scratch,
            solve_scratch,
        };
        solver.extra_slots = solver
            .extra_pairs
            .iter()
            .map(|&(a, b)| {
                (
                    (a, b),
                    solver.block_slots(dof, a, b).unwrap_or([usize::MAX; 9]),
                )
            })
            .collect();
        Ok(solver)
    }

    /// The CSC slots of block `(a, b)`, or `None` if an entry is not in the pattern.
    fn block_slots(&self, dof: &[Option<usize>], a: usize, b: usize) -> Option<[usize; 9]> {
        let mut out = [usize::MAX; 9];
        let mut ok = true;
        for_block_entries(dof, a, b, |k, r, c| {
            let range = self.pattern.col_range(c);
            let rows = &self.pattern.row_idx()[range.clone()];
            match rows.binary_search(&r) {
                Ok(i) => out[k] = range.start + i,
                Err(_) => ok = false,
            }
        });
        ok.then_some(out)
    }

    /// Factorizes the matrix with CSC values `vals` and solves `A y = rhs` in place.
    fn solve(&mut self, vals: &[f64], rhs: &mut [f64]) -> Result<(), FemError> {
        let mat = SparseColMatRef::new(self.pattern.as_ref(), vals);
        let llt = self
            .symbolic
            .factorize_numeric_llt(
                &mut self.factor,
                mat,
                Side::Lower,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut self.factor_scratch),
                Default::default(),
            )
            .map_err(factorization_error)?;
        let n = rhs.len();
        let b = MatMut::from_column_major_slice_mut(rhs, n, 1);
        llt.solve_in_place_with_conj(
            Conj::No,
            b,
            Par::Seq,
            MemStack::new(&mut self.solve_scratch),
        );
        Ok(())
    }
}

/// Calls `f(k, row, col)` for the lower-triangle free entries of node block `(a, b)`,
/// `k = 3 i + j` being the entry's index in the row-major 3×3 block.
fn for_block_entries(
    dof: &[Option<usize>],
    a: usize,
    b: usize,
    mut f: impl FnMut(usize, usize, usize),
) {
    for i in 0..3 {
        for j in 0..3 {
            if let (Some(r), Some(c)) = (dof[3 * a + i], dof[3 * b + j]) {
                if r >= c {
                    f(3 * i + j, r, c);
                }
            }
        }
    }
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
        let mut mass = vec![0.0; n];
        for t in &tets {
            for a in t.nodes {
                mass[a] += 0.25 * material.density * t.volume;
            }
        }
        let mut dof = vec![None; 3 * n];
        let mut free = 0;
        for (i, p) in mesh.nodes.iter().enumerate() {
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
        // Fill-reducing order of the free DOFs: nested dissection of the nodes.
        let mut fwd = Vec::with_capacity(free);
        for node in crate::mesh::nested_dissection(&mesh.nodes) {
            fwd.extend((0..3).filter_map(|axis| dof[3 * node + axis]));
        }
        let mut inv = vec![0; free];
        for (i, d) in fwd.iter().enumerate() {
            inv[*d] = i;
        }
        let order = (fwd, inv);
        let solver = Solver::new(&tets, &dof, free, &order, BTreeSet::new())?;
        let x = mesh.nodes.clone();
        let rotations = vec![Matrix3::identity(); tets.len()];
        Ok(Self {
            rotations,
            v: vec![Vector3::zeros(); n],
            x,
            mesh,
            material,
            tets,
            mass,
            dof,
            free,
            solver,
            order,
            analyses: 1,
            timings: StepTimings::default(),
            last_min_volume_ratio: 1.0,
        })
    }

    /// The paper's tissue: the cube `[0, 0.1]³ m` with `cells` hexes per side (8 for
    /// the paper's 729-node mesh), the bottom face `y = 0` fixed.
    pub fn paper_cube(cells: usize, material: Material) -> Result<Self, FemError> {
        let mesh = Mesh::cube(0.1, cells)?;
        Self::new(mesh, material, |p| [p.y <= 1e-12; 3])
    }

    /// Number of free degrees of freedom.
    pub fn free_dofs(&self) -> usize {
        self.free
    }

    /// Number of symbolic analyses done so far (1 after construction; one more each
    /// time an external term coupled two nodes for the first time).
    pub fn symbolic_analyses(&self) -> usize {
        self.analyses
    }

    /// Lumped node masses, kg.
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

    /// The CSC values of `a_m M + a_k K` (K corotated by `rotations`) on the pattern,
    /// summed through the precomputed slots in the order of [`visit_entries`].
    fn matrix_values(&self, rotations: &[Matrix3<f64>], a_m: f64, a_k: f64) -> Vec<f64> {
        let mut vals = vec![0.0; self.solver.pattern.row_idx().len()];
        let mut slot = self.solver.slots.iter();
        for (t, r) in self.tets.iter().zip(rotations) {
            let rt = r.transpose();
            self.scatter_element(t, |a, b| r * t.k[a][b] * rt, a_k, &mut vals, &mut slot);
        }
        self.scatter_mass(a_m, &mut vals, &mut slot);
        vals
    }

    /// Adds `a_k` times element `t`'s lower-triangle stiffness entries, block `(a, b)`
    /// given by `block`, through the slot iterator (in the order of [`visit_entries`]).
    fn scatter_element<'s>(
        &self,
        t: &Tet,
        block: impl Fn(usize, usize) -> Matrix3<f64>,
        a_k: f64,
        vals: &mut [f64],
        slot: &mut impl Iterator<Item = &'s usize>,
    ) {
        for a in 0..4 {
            for b in 0..4 {
                // Only blocks with lower-triangle entries (as in `visit_entries`).
                if t.nodes[a] < t.nodes[b] {
                    continue;
                }
                let kab = block(a, b);
                for_block_entries(&self.dof, t.nodes[a], t.nodes[b], |k, _, _| {
                    let s = *slot.next().expect("one slot per entry");
                    vals[s] += a_k * kab[(k / 3, k % 3)];
                });
            }
        }
    }

    /// Adds `a_m M` (lumped) on the diagonal slots, which follow the element entries.
    fn scatter_mass<'s>(
        &self,
        a_m: f64,
        vals: &mut [f64],
        slot: &mut impl Iterator<Item = &'s usize>,
    ) {
        for (g, d) in self.dof.iter().enumerate() {
            if d.is_some() {
                let k = *slot.next().expect("one slot per diagonal entry");
                vals[k] += a_m * self.mass[g / 3];
            }
        }
    }

    /// The system matrix `a_m M + a_k K` over the free DOFs (lower triangle stored),
    /// with `K` corotated at the current positions.
    pub fn system_matrix(&self, a_m: f64, a_k: f64) -> Result<SparseColMat<usize, f64>, FemError> {
        let asm = self.assemble();
        let vals = self.matrix_values(&asm.rotations, a_m, a_k);
        Ok(SparseColMat::new(self.solver.pattern.clone(), vals))
    }

    /// Makes sure every block of `ext` has slots in the pattern, re-analysing the
    /// pattern if not.
    fn ensure_pattern(&mut self, ext: &External) -> Result<(), FemError> {
        let blocks = || {
            ext.stiffness
                .iter()
                .chain(&ext.damping)
                .filter(|(a, b, _)| a >= b)
        };
        let mut missing = Vec::new();
        for &(a, b, _) in blocks() {
            if self.solver.extra_slots.contains_key(&(a, b)) {
                continue;
            }
            match self.solver.block_slots(&self.dof, a, b) {
                Some(s) => {
                    self.solver.extra_slots.insert((a, b), s);
                }
                None => missing.push((a, b)),
            }
        }
        if !missing.is_empty() {
            let mut pairs = std::mem::take(&mut self.solver.extra_pairs);
            pairs.extend(missing);
            let t0 = std::time::Instant::now();
            self.solver = Solver::new(&self.tets, &self.dof, self.free, &self.order, pairs)?;
            self.timings.analyses_s += t0.elapsed().as_secs_f64();
            self.analyses += 1;
            for &(a, b, _) in blocks() {
                let s = self.solver.block_slots(&self.dof, a, b).ok_or_else(|| {
                    factorization_error("an external block is missing from the pattern")
                })?;
                self.solver.extra_slots.insert((a, b), s);
            }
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
    /// (see the module documentation). Fixed DOFs keep their positions.
    pub fn step_coupled(&mut self, h: f64, ext: &External) -> Result<(), FemError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(FemError::InvalidParameter {
                name: "time step",
                value: h,
                expected: "a duration > 0 s",
            });
        }
        for (n, f) in &ext.forces {
            if *n >= self.x.len() || !f.iter().all(|c| c.is_finite()) {
                return Err(FemError::InvalidParameter {
                    name: "external force",
                    value: f.norm(),
                    expected: "a finite force on an existing node",
                });
            }
        }
        let n_nodes = self.x.len();
        if ext
            .stiffness
            .iter()
            .chain(&ext.damping)
            .any(|(a, b, _)| *a >= n_nodes || *b >= n_nodes)
        {
            return Err(FemError::InvalidParameter {
                name: "external block node",
                value: n_nodes as f64,
                expected: "node indices below the node count",
            });
        }
        let t0 = std::time::Instant::now();
        self.ensure_pattern(ext)?;
        let (alpha, beta) = (self.material.mass_damping, self.material.stiffness_damping);
        let (a_m, a_k) = (1.0 + h * alpha, h * beta + h * h);
        // One pass over the elements: rotation, forces, K v and the matrix blocks.
        let mut f = vec![Vector3::zeros(); n_nodes];
        let mut kv = vec![Vector3::zeros(); n_nodes];
        let mut rotations = Vec::with_capacity(self.tets.len());
        let mut vals = vec![0.0; self.solver.pattern.row_idx().len()];
        let mut slot = self.solver.slots.iter();
        let mut min_ratio = f64::INFINITY;
        for (t, guess) in self.tets.iter().zip(&self.rotations) {
            let xs = t.nodes.map(|n| self.x[n]);
            let vs = t.nodes.map(|n| self.v[n]);
            let r = Tet::rotation_from(&t.deformation_gradient(&xs), guess);
            let c = t.corotated(&xs, &vs, &r);
            min_ratio = min_ratio.min(c.volume_ratio);
            for (a, n) in t.nodes.iter().enumerate() {
                f[*n] += c.forces[a];
                kv[*n] += c.kv[a];
            }
            self.scatter_element(
                t,
                |a, b| t.rotated_block(&c.rotated_grads, a, b),
                a_k,
                &mut vals,
                &mut slot,
            );
            rotations.push(r);
        }
        self.scatter_mass(a_m, &mut vals, &mut slot);
        self.last_min_volume_ratio = min_ratio;
        let t1 = std::time::Instant::now();
        for (n, fe) in &ext.forces {
            f[*n] += fe;
        }
        // External stiffness: h² K_e in the matrix, −h K_e v on the right-hand side.
        let mut ke_v = vec![Vector3::zeros(); n_nodes];
        for &(a, b, ref k) in &ext.stiffness {
            if a < b {
                continue;
            }
            ke_v[a] += k * self.v[b];
            if a != b {
                ke_v[b] += k.transpose() * self.v[a];
            }
        }
        for (blocks, scale) in [(&ext.stiffness, h * h), (&ext.damping, h)] {
            for &(a, b, ref k) in blocks {
                if a < b {
                    continue;
                }
                let slots = self.solver.extra_slots[&(a, b)];
                for (e, s) in slots.iter().enumerate() {
                    if *s != usize::MAX {
                        vals[*s] += scale * k[(e / 3, e % 3)];
                    }
                }
            }
        }
        let mut rhs = vec![0.0; self.free];
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                let (n, i) = (g / 3, g % 3);
                rhs[*d] = h * (f[n][i] - alpha * self.mass[n] * self.v[n][i])
                    - (h * beta + h * h) * kv[n][i]
                    - h * h * ke_v[n][i];
            }
        }
        let t2 = std::time::Instant::now();
        self.solver.solve(&vals, &mut rhs)?;
        let t3 = std::time::Instant::now();
        self.timings.steps += 1;
        self.timings.elements_s += (t1 - t0).as_secs_f64();
        self.timings.matrix_s += (t2 - t1).as_secs_f64();
        self.timings.solve_s += (t3 - t2).as_secs_f64();
        self.rotations = rotations;
        for (g, d) in self.dof.iter().enumerate() {
            let (n, i) = (g / 3, g % 3);
            match d {
                Some(d) => self.v[n][i] += rhs[*d],
                None => self.v[n][i] = 0.0,
            }
        }
        for (x, v) in self.x.iter_mut().zip(&self.v) {
            *x += v * h;
        }
        Ok(())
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
        self.solver.solve(&vals, &mut rhs)?;
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                self.x[g / 3][g % 3] += rhs[*d];
            }
        }
        self.v.iter_mut().for_each(|v| *v = Vector3::zeros());
        Ok(())
    }

    /// Kinetic and elastic (corotational) energy, J.
    pub fn energy(&self) -> (f64, f64) {
        let kinetic = self
            .v
            .iter()
            .zip(&self.mass)
            .map(|(v, m)| 0.5 * m * v.norm_squared())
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

/// Calls `f(row, col)` for every lower-triangle stiffness entry between free DOFs, in
/// the fixed order that [`Tissue::matrix_values`] fills.
fn visit_entries(tets: &[Tet], dof: &[Option<usize>], mut f: impl FnMut(usize, usize)) {
    for t in tets {
        for a in t.nodes {
            for b in t.nodes {
                if a >= b {
                    for_block_entries(dof, a, b, |_, r, c| f(r, c));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Consistent nodal loads of a uniform pressure `p` (Pa, pushing down) on the top
    /// face `y = L` of a structured cube: each boundary triangle gives a third of
    /// `p · area` to each vertex.
    fn top_pressure(t: &Tissue, p: f64) -> Vec<Vector3<f64>> {
        let l = t.mesh.size;
        let mut f = vec![Vector3::zeros(); t.x.len()];
        let top = |n: usize| (t.mesh.nodes[n].y - l).abs() < 1e-12;
        for tet in &t.mesh.tets {
            for skip in 0..4 {
                let face: Vec<usize> = (0..4).filter(|i| *i != skip).map(|i| tet[i]).collect();
                if face.iter().all(|n| top(*n)) {
                    let (a, b, c) = (
                        t.mesh.nodes[face[0]],
                        t.mesh.nodes[face[1]],
                        t.mesh.nodes[face[2]],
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
        for (n, x) in t.mesh.nodes.iter().enumerate() {
            let u = t.x[n] - x;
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
            .mesh
            .nodes
            .iter()
            .position(|p| (p.y - l).abs() < 1e-12)
            .unwrap();
        let strain = -(t.x[top].y - t.mesh.nodes[top].y) / l;
        assert!((p / strain / m.youngs_modulus - 1.0).abs() < 1e-6);
    }

    /// The assembled system matrix is symmetric positive definite, also in a
    /// deformed state: its Cholesky factorization succeeds and `zᵀ A z > 0` for random z.
    #[test]
    fn system_matrix_is_spd() {
        let mut t = Tissue::paper_cube(3, Material::default()).unwrap();
        for (i, x) in t.x.iter_mut().enumerate() {
            if x.y > 1e-12 {
                x.x += 0.002 * (i as f64 * 0.37).sin();
                x.z += 0.001 * (i as f64 * 0.91).cos();
            }
        }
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
        assert!(t.solver.solve(a.as_ref().val(), &mut rhs).is_ok());
    }

    /// With damping and no forcing, the total energy decays monotonically.
    #[test]
    fn energy_decays_under_damping() {
        let mut t = Tissue::paper_cube(4, Material::default()).unwrap();
        // An initial shear velocity field (zero on the fixed bottom).
        for (x, v) in t.mesh.nodes.iter().zip(t.v.iter_mut()) {
            *v = Vector3::new(0.05 * x.y / 0.1, 0.0, 0.02 * (x.y / 0.1).powi(2));
        }
        let none = vec![Vector3::zeros(); t.x.len()];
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
}
