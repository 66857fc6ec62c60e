//! The tissue: a corotational FEM body with lumped mass, Rayleigh damping and
//! linearized backward-Euler integration (SI units).
//!
//! Each step solves, over the free degrees of freedom,
//! `(M + h D + h² K) Δv = h (f_el(x) + f_ext − D v − h K v)`, with `D = α M + β K`
//! and `K` the corotated stiffness at the current positions, then sets `v += Δv`,
//! `x += h v`. The sparsity pattern of the system never changes, so its symbolic
//! Cholesky analysis is done once, in [`Tissue::new`], and reused by every step.

use crate::element::Tet;
use crate::{FemError, Material, Mesh};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{Pair, SparseColMat, SparseColMatRef, SymbolicSparseColMat};
use faer::{Mat, Side};
use nalgebra::{Matrix3, Point3, Vector3};

/// A deformable body.
#[derive(Debug, Clone)]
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
    pattern: SymbolicSparseColMat<usize>,
    /// For each entry in assembly order, its position in the CSC values of `pattern`.
    slots: Vec<usize>,
    symbolic: SymbolicLlt<usize>,
    /// Each element's corotation at the last step: the warm start of the next.
    rotations: Vec<Matrix3<f64>>,
}

/// Elastic forces, the per-element rotations and the elastic energy at `x`.
struct Assembly {
    forces: Vec<Vector3<f64>>,
    rotations: Vec<Matrix3<f64>>,
    energy: f64,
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
        let mut pairs = Vec::new();
        visit_entries(&tets, &dof, |r, c| pairs.push(Pair::new(r, c)));
        for d in 0..free {
            pairs.push(Pair::new(d, d));
        }
        let (pattern, _) = SymbolicSparseColMat::try_new_from_indices(free, free, &pairs)
            .map_err(|e| FemError::Factorization(format!("{e:?}")))?;
        // Row indices are sorted within each column: find each entry's slot once.
        let slots = pairs
            .iter()
            .map(|p| {
                let range = pattern.col_range(p.col);
                let rows = &pattern.row_idx()[range.clone()];
                range.start + rows.binary_search(&p.row).unwrap_or(0)
            })
            .collect();
        let symbolic = SymbolicLlt::try_new(pattern.as_ref(), Side::Lower)
            .map_err(|e| FemError::Factorization(format!("{e:?}")))?;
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
            pattern,
            slots,
            symbolic,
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

    /// Lumped node masses, kg.
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    fn assemble(&self) -> Assembly {
        let mut forces = vec![Vector3::zeros(); self.x.len()];
        let mut rotations = Vec::with_capacity(self.tets.len());
        let mut energy = 0.0;
        for (t, guess) in self.tets.iter().zip(&self.rotations) {
            let xs = t.nodes.map(|n| self.x[n]);
            let r = Tet::rotation_from(&t.deformation_gradient(&xs), guess);
            let (f, r, e) = t.forces_with_rotation(&xs, r);
            for (a, n) in t.nodes.iter().enumerate() {
                forces[*n] += f[a];
            }
            rotations.push(r);
            energy += e;
        }
        Assembly {
            forces,
            rotations,
            energy,
        }
    }

    /// The CSC values of `a_m M + a_k K` (K corotated by `rotations`) on `pattern`,
    /// summed through the precomputed slots in the order of [`visit_entries`].
    fn matrix_values(&self, rotations: &[Matrix3<f64>], a_m: f64, a_k: f64) -> Vec<f64> {
        let mut vals = vec![0.0; self.pattern.row_idx().len()];
        let mut slot = self.slots.iter();
        for (t, r) in self.tets.iter().zip(rotations) {
            let rt = r.transpose();
            for a in 0..4 {
                for b in 0..4 {
                    let kab = r * t.k[a][b] * rt;
                    for i in 0..3 {
                        for j in 0..3 {
                            let (gr, gc) = (3 * t.nodes[a] + i, 3 * t.nodes[b] + j);
                            if let (Some(rr), Some(cc)) = (self.dof[gr], self.dof[gc]) {
                                if rr >= cc {
                                    let k = *slot.next().expect("one slot per entry");
                                    vals[k] += a_k * kab[(i, j)];
                                }
                            }
                        }
                    }
                }
            }
        }
        for (g, d) in self.dof.iter().enumerate() {
            if d.is_some() {
                let k = *slot.next().expect("one slot per diagonal entry");
                vals[k] += a_m * self.mass[g / 3];
            }
        }
        vals
    }

    /// The system matrix `a_m M + a_k K` over the free DOFs (lower triangle stored),
    /// with `K` corotated at the current positions.
    pub fn system_matrix(&self, a_m: f64, a_k: f64) -> Result<SparseColMat<usize, f64>, FemError> {
        let asm = self.assemble();
        let vals = self.matrix_values(&asm.rotations, a_m, a_k);
        Ok(SparseColMat::new(self.pattern.clone(), vals))
    }

    /// `K v` over all nodes with the corotated stiffness.
    fn stiffness_times(&self, rotations: &[Matrix3<f64>], v: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
        let mut out = vec![Vector3::zeros(); v.len()];
        for (t, r) in self.tets.iter().zip(rotations) {
            let rt = r.transpose();
            let local: [Vector3<f64>; 4] = t.nodes.map(|n| rt * v[n]);
            for a in 0..4 {
                let s: Vector3<f64> = t.k[a].iter().zip(&local).map(|(k, lb)| k * lb).sum();
                out[t.nodes[a]] += r * s;
            }
        }
        out
    }

    /// Solves `A y = rhs` for the matrix with CSC values `vals` on `pattern`.
    fn solve(&self, vals: &[f64], rhs: &[f64]) -> Result<Vec<f64>, FemError> {
        let mat = SparseColMatRef::new(self.pattern.as_ref(), vals);
        let llt = Llt::try_new_with_symbolic(self.symbolic.clone(), mat, Side::Lower)
            .map_err(|e| FemError::Factorization(format!("{e:?}")))?;
        let mut b = Mat::from_fn(self.free, 1, |i, _| rhs[i]);
        llt.solve_in_place(b.as_mut());
        Ok((0..self.free).map(|i| b[(i, 0)]).collect())
    }

    /// One linearized backward-Euler step of `h` seconds under external node forces
    /// `f_ext` (N, one per node). Fixed DOFs keep their positions.
    pub fn step(&mut self, h: f64, f_ext: &[Vector3<f64>]) -> Result<(), FemError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(FemError::InvalidParameter {
                name: "time step",
                value: h,
                expected: "a duration > 0 s",
            });
        }
        let (alpha, beta) = (self.material.mass_damping, self.material.stiffness_damping);
        let asm = self.assemble();
        let kv = self.stiffness_times(&asm.rotations, &self.v);
        let vals = self.matrix_values(&asm.rotations, 1.0 + h * alpha, h * beta + h * h);
        let mut rhs = vec![0.0; self.free];
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                let (n, i) = (g / 3, g % 3);
                let fe = f_ext.get(n).map_or(0.0, |f| f[i]);
                rhs[*d] = h * (asm.forces[n][i] + fe - alpha * self.mass[n] * self.v[n][i])
                    - (h * beta + h * h) * kv[n][i];
            }
        }
        let dv = self.solve(&vals, &rhs)?;
        self.rotations = asm.rotations;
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
        let u = self.solve(&vals, &rhs)?;
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                self.x[g / 3][g % 3] += u[*d];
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
        for a in 0..4 {
            for b in 0..4 {
                for i in 0..3 {
                    for j in 0..3 {
                        let (gr, gc) = (3 * t.nodes[a] + i, 3 * t.nodes[b] + j);
                        if let (Some(rr), Some(cc)) = (dof[gr], dof[gc]) {
                            if rr >= cc {
                                f(rr, cc);
                            }
                        }
                    }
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

    /// Issue 5: uniaxial compression under a known pressure matches E. With roller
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

    /// Issue 5: the assembled system matrix is symmetric positive definite, also in a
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
        assert!(Llt::try_new_with_symbolic(t.symbolic.clone(), a.as_ref(), Side::Lower).is_ok());
    }

    /// Issue 5: with damping and no forcing, the total energy decays monotonically.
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
