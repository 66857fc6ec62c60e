//! The system matrix of a tissue step (SI units):
//! `A = a_m M + a_k K(R) + h C_e + h² K_e` over the free degrees of freedom, with
//! `a_m = 1 + h α`, `a_k = h β + h²` (see [`crate::tissue`]), as the linear solve uses
//! it: through products `A p`, and assembled on the solver's pattern only when a
//! numeric factorization needs its values.
//!
//! A product is computed element by element from the rotated shape-function gradients
//! `g_a = R ∇N_a` of the step, without the matrix. With `G = Σ_a p_a g_aᵀ`, the
//! corotated stiffness `R K Rᵀ` (blocks `V (λ g_a g_bᵀ + μ g_b g_aᵀ + μ (g_a·g_b) I)`,
//! [`crate::element`]) gives
//! `(R K Rᵀ p)_a = V (λ tr(G) I + μ (G + Gᵀ)) g_a`,
//! the stress of the strain `sym(G)` in the current frame applied to `g_a`, and the
//! consistent mass `(M p)_a = ρ V / 20 (p_a + Σ_b p_b)`: about 130 flops per element,
//! far fewer than computing and adding the element's 78 matrix entries at every step.
//! The matrix is assembled only when the factor is computed anew
//! ([`crate::renewal`]; `needlesteer bench --suite tissue` reports how often).
//!
//! The external blocks of [`External`] act through their own products, each diagonal
//! block by its lower triangle mirrored, as in the assembled matrix.

use crate::coupling::External;
use crate::element::{packed_index, Tet, PACKED};
use crate::solver::{visit_entries, Operator, Pattern};
use nalgebra::{Matrix3, Vector3};
use std::borrow::Cow;

/// The consistent mass of a linear tetrahedron over `ρ V / 20`, packed like its
/// stiffness ([`packed_index`]): `(1 + δ_ab) δ_ij` for row `3 a + i`, column `3 b + j`,
/// the exact integral of `ρ N_a N_b` over the element.
const CONSISTENT_MASS: [f64; PACKED] = {
    let mut m = [0.0; PACKED];
    let mut row = 0;
    while row < 12 {
        let mut col = 0;
        while col <= row {
            if row % 3 == col % 3 {
                m[packed_index(row, col)] = if row / 3 == col / 3 { 2.0 } else { 1.0 };
            }
            col += 1;
        }
        row += 1;
    }
    m
};

/// Where each element's matrix entries go: element `e` adds to the pattern's element
/// slots `start[e]..start[e + 1]` the entries `local` of its packed 12 × 12 matrix
/// ([`packed_index`]), in the order of [`visit_entries`].
#[derive(Debug, Clone)]
pub(crate) struct ElementSlots {
    local: Vec<u8>,
    start: Vec<usize>,
}

impl ElementSlots {
    /// The entries of `tets` between free DOFs (`dof`: global DOF `3 node + axis` →
    /// free index).
    pub(crate) fn new(tets: &[Tet], dof: &[Option<usize>]) -> Self {
        let mut local = Vec::new();
        let mut start = vec![0];
        for t in tets {
            visit_entries(std::slice::from_ref(t), dof, |l, _, _| {
                local.push(packed_index(l / 12, l % 12) as u8)
            });
            start.push(local.len());
        }
        Self { local, start }
    }
}

/// The elements' part of the CSC values on `pattern`: `a_m M + a_k K`, each element's
/// stiffness corotated by `rotations[e]`, `density` in kg/m³.
pub(crate) fn element_values(
    tets: &[Tet],
    slots: &ElementSlots,
    density: f64,
    rotations: &[Matrix3<f64>],
    (a_m, a_k): (f64, f64),
    pattern: &Pattern,
) -> Vec<f64> {
    let mut vals = pattern.zero_values();
    let tissue_slots = pattern.tissue_slots();
    for (e, (t, r)) in tets.iter().zip(rotations).enumerate() {
        let k = t.rotated_stiffness(&t.grads.map(|g| r * g));
        let m = a_m * density * t.volume / 20.0;
        let range = slots.start[e]..slots.start[e + 1];
        for (s, l) in tissue_slots[range.clone()].iter().zip(&slots.local[range]) {
            let l = usize::from(*l);
            vals[*s as usize] += a_k * k[l] + m * CONSISTENT_MASS[l];
        }
    }
    vals
}

/// What a product needs of one element at one step (the default: an element of
/// nothing, with zero coefficients, before it is filled).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct RotatedElement {
    nodes: [usize; 4],
    /// `g_a = R ∇N_a` of nodes 1 to 3, 1/m (`g_0 = −(g_1 + g_2 + g_3)`).
    grads: [Vector3<f64>; 3],
    /// `a_k V λ` and `a_k V μ`, N/m · (the units of `a_k`).
    lambda: f64,
    mu: f64,
    /// `a_m ρ V / 20`, kg · (the units of `a_m`).
    mass: f64,
}

impl RotatedElement {
    /// Element `t` with rotated gradients `rotated` (`R ∇N_a`, all four), density in
    /// kg/m³, and the coefficients `(a_m, a_k)` of the step.
    pub(crate) fn new(
        t: &Tet,
        rotated: &[Vector3<f64>; 4],
        density: f64,
        (a_m, a_k): (f64, f64),
    ) -> Self {
        let (lambda, mu) = t.lame;
        Self {
            nodes: t.nodes,
            grads: [rotated[1], rotated[2], rotated[3]],
            lambda: a_k * t.volume * lambda,
            mu: a_k * t.volume * mu,
            mass: a_m * density * t.volume / 20.0,
        }
    }

    /// Adds this element's `(a_m M_e + a_k R K_e Rᵀ) p` to `y` (node vectors).
    ///
    /// Written out on arrays: `G = D Hᵀ` with `D = [p_1 − p_0, p_2 − p_0, p_3 − p_0]`
    /// and `H = [g_1, g_2, g_3]`, `S = μ' (G + Gᵀ) + λ' tr(G) I` (symmetric), `y_a = S g_a`
    /// for `a ≥ 1` and `y_0 = −Σ y_a`: 27 + 27 multiply-adds and the mass.
    #[inline]
    fn add_product(&self, p: &[Vector3<f64>], y: &mut [Vector3<f64>]) {
        let [n0, n1, n2, n3] = self.nodes;
        let (p0, p1, p2, p3) = (p[n0], p[n1], p[n2], p[n3]);
        let d = [p1 - p0, p2 - p0, p3 - p0];
        let h = &self.grads;
        let g = |i: usize, j: usize| d[0][i] * h[0][j] + d[1][i] * h[1][j] + d[2][i] * h[2][j];
        let (g00, g01, g02) = (g(0, 0), g(0, 1), g(0, 2));
        let (g10, g11, g12) = (g(1, 0), g(1, 1), g(1, 2));
        let (g20, g21, g22) = (g(2, 0), g(2, 1), g(2, 2));
        let (mu, tr) = (self.mu, self.lambda * (g00 + g11 + g22));
        let (s00, s11, s22) = (
            2.0 * mu * g00 + tr,
            2.0 * mu * g11 + tr,
            2.0 * mu * g22 + tr,
        );
        let (s01, s02, s12) = (mu * (g01 + g10), mu * (g02 + g20), mu * (g12 + g21));
        let apply = |v: &Vector3<f64>| {
            Vector3::new(
                s00 * v[0] + s01 * v[1] + s02 * v[2],
                s01 * v[0] + s11 * v[1] + s12 * v[2],
                s02 * v[0] + s12 * v[1] + s22 * v[2],
            )
        };
        let (y1, y2, y3) = (apply(&h[0]), apply(&h[1]), apply(&h[2]));
        let m = self.mass;
        let sum = (p0 + p1 + p2 + p3) * m;
        y[n0] += sum + p0 * m - (y1 + y2 + y3);
        y[n1] += sum + p1 * m + y1;
        y[n2] += sum + p2 * m + y2;
        y[n3] += sum + p3 * m + y3;
    }
}

/// The sum of [`RotatedElement::add_product`] over `elements`, node vectors.
fn element_products(elements: &[RotatedElement], p: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    let mut y = vec![Vector3::zeros(); p.len()];
    for e in elements {
        e.add_product(p, &mut y);
    }
    y
}

/// The system matrix of one step, for [`crate::solver::Solver::solve_operator`].
pub(crate) struct StepSystem<'a> {
    /// The elements (rest data).
    pub tets: &'a [Tet],
    /// Where their entries go in the pattern.
    pub slots: &'a ElementSlots,
    /// Density, kg/m³.
    pub density: f64,
    /// Each element's corotation `R`.
    pub rotations: &'a [Matrix3<f64>],
    /// The same elements' product data.
    pub elements: &'a [RotatedElement],
    /// Global DOF `3 node + axis` → free index.
    pub dof: &'a [Option<usize>],
    /// The number of free DOFs.
    pub free: usize,
    /// The coupled terms.
    pub ext: &'a External,
    /// The time step, s.
    pub h: f64,
    /// `(a_m, a_k)`.
    pub coefficients: (f64, f64),
    /// Whether the halves of a product run on two threads ([`crate::parallel`]).
    pub parallel: bool,
}

impl Operator for StepSystem<'_> {
    /// The elements in two fixed halves, each summed into a buffer of its own (on two
    /// threads on large meshes, [`crate::parallel`]), added in order, then the external
    /// blocks: the same sums, bit for bit, whatever the number of threads.
    fn times(&self, x: &[f64]) -> Vec<f64> {
        let mut p = vec![Vector3::zeros(); self.dof.len() / 3];
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                p[g / 3][g % 3] = x[*d];
            }
        }
        let half = self.elements.len() / 2;
        let (mut y, upper) = crate::parallel::join(
            self.parallel,
            || element_products(&self.elements[..half], &p),
            || element_products(&self.elements[half..], &p),
        );
        for (a, b) in y.iter_mut().zip(&upper) {
            *a += b;
        }
        self.ext.add_matrix_times(self.h, &p, &mut y);
        let mut out = vec![0.0; x.len()];
        for (g, d) in self.dof.iter().enumerate() {
            if let Some(d) = d {
                out[*d] = y[g / 3][g % 3];
            }
        }
        out
    }

    /// The external terms' moving spring `k (w ⊗ t)(w ⊗ t)ᵀ` as `h² k u uᵀ`, `u` the
    /// free DOFs' part of `w ⊗ t`.
    fn moving_spring(&self) -> Option<(Vec<f64>, f64)> {
        let spring = self.ext.moving_spring.as_ref()?;
        let mut u = vec![0.0; self.free];
        for (n, w) in spring.at.nodes.iter().zip(&spring.at.weights) {
            for (i, t) in spring.direction.iter().enumerate() {
                if let Some(d) = self.dof[3 * n + i] {
                    u[d] += w * t;
                }
            }
        }
        Some((u, self.h * self.h * spring.stiffness))
    }

    fn values(&self, pattern: &Pattern) -> Cow<'_, [f64]> {
        let mut vals = element_values(
            self.tets,
            self.slots,
            self.density,
            self.rotations,
            self.coefficients,
            pattern,
        );
        self.ext.add_matrix_blocks(self.h, pattern, &mut vals);
        Cow::Owned(vals)
    }
}
