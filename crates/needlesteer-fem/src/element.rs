//! The corotational linear tetrahedron (SI units).
//!
//! With rest shape matrix `Dm = [X1 − X0, X2 − X0, X3 − X0]`, the deformation gradient
//! is `F = Ds Dm⁻¹`. The shape-function gradients are the rows of `Dm⁻¹` for nodes 1–3
//! and minus their sum for node 0. The linear stiffness blocks are
//! `K_ab = V (λ ∇N_a ∇N_bᵀ + μ ∇N_b ∇N_aᵀ + μ (∇N_a·∇N_b) I)`.
//!
//! Corotation: `R` is the rotation of the polar decomposition of `F`, from the SVD
//! `F = U Σ Vᵀ` with the sign of the smallest singular direction flipped when
//! `det(U Vᵀ) < 0`, so it stays a proper rotation for nearly inverted or inverted
//! elements. The elastic force is `f_a = −R Σ_b K_ab (Rᵀ x_b − X_b)` and the (warped)
//! stiffness `R K_ab Rᵀ`. Rigid motions give exactly zero force.

use crate::{FemError, Material};
use nalgebra::{Matrix3, Point3, Vector3};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// One tetrahedron's precomputed rest data.
#[derive(Debug, Clone, PartialEq)]
pub struct Tet {
    /// Node indices.
    pub nodes: [usize; 4],
    /// Rest positions, m.
    pub rest: [Point3<f64>; 4],
    /// `Dm⁻¹`.
    pub dm_inv: Matrix3<f64>,
    /// Rest volume `V`, m³.
    pub volume: f64,
    /// Shape-function gradients `∇N_a`, 1/m.
    pub grads: [Vector3<f64>; 4],
    /// Lamé parameters `(λ, μ)`, Pa.
    pub lame: (f64, f64),
}

impl Tet {
    /// Precomputes the element `index` with nodes `nodes` at rest positions `rest`.
    pub fn new(
        index: usize,
        nodes: [usize; 4],
        rest: [Point3<f64>; 4],
        material: &Material,
    ) -> Result<Self, FemError> {
        let dm = Matrix3::from_columns(&[rest[1] - rest[0], rest[2] - rest[0], rest[3] - rest[0]]);
        let volume = dm.determinant() / 6.0;
        if volume.is_nan() || volume <= 0.0 {
            return Err(FemError::DegenerateElement { index, volume });
        }
        let dm_inv = dm
            .try_inverse()
            .ok_or(FemError::DegenerateElement { index, volume })?;
        let mut grads = [Vector3::zeros(); 4];
        for (a, g) in grads.iter_mut().enumerate().skip(1) {
            *g = dm_inv.row(a - 1).transpose();
        }
        grads[0] = -(grads[1] + grads[2] + grads[3]);
        Ok(Self {
            nodes,
            rest,
            dm_inv,
            volume,
            grads,
            lame: material.lame(),
        })
    }

    /// The linear stiffness block `K_ab = V (λ ∇N_a ∇N_bᵀ + μ ∇N_b ∇N_aᵀ + μ (∇N_a·∇N_b) I)`
    /// of nodes `a` and `b` (0 to 3), N/m.
    ///
    /// Computed when asked rather than stored: the sixteen blocks would make the element
    /// 1.5 kB instead of 0.3 kB, and a step reads every element's rest data.
    pub fn stiffness_block(&self, a: usize, b: usize) -> Matrix3<f64> {
        let (lambda, mu) = self.lame;
        let (ga, gb) = (self.grads[a], self.grads[b]);
        (ga * gb.transpose() * lambda
            + gb * ga.transpose() * mu
            + Matrix3::identity() * (mu * ga.dot(&gb)))
            * self.volume
    }

    /// Deformation gradient `F` at current node positions `x` (the product
    /// `[x_1 − x_0, x_2 − x_0, x_3 − x_0] Dm⁻¹` written out in nalgebra's order).
    pub fn deformation_gradient(&self, x: &[Point3<f64>; 4]) -> Matrix3<f64> {
        matrix(&mul(&edges(x), &rows(&self.dm_inv)))
    }

    /// The rotation of the polar decomposition of `F`, robust to inversion.
    pub fn rotation(f: &Matrix3<f64>) -> Matrix3<f64> {
        let svd = f.svd(true, true);
        let (Some(mut u), Some(v_t)) = (svd.u, svd.v_t) else {
            return Matrix3::identity();
        };
        let mut r = u * v_t;
        if r.determinant() < 0.0 {
            let (i, _) =
                svd.singular_values
                    .iter()
                    .enumerate()
                    .fold(
                        (0, f64::INFINITY),
                        |m, (i, s)| if *s < m.1 { (i, *s) } else { m },
                    );
            let mut col = u.column_mut(i);
            col *= -1.0;
            r = u * v_t;
        }
        r
    }

    /// The polar rotation of `F`, warm-started at `guess` (the previous step's
    /// rotation): with `S = guessᵀ F`, nearly symmetric positive definite, the Newton
    /// iteration `X ← ½ (γ X + (γ X)⁻ᵀ)` (Higham) from `X = S` converges quadratically
    /// to the polar factor of `S`, and `R = guess · X`. `X⁻ᵀ` is the cofactor matrix
    /// over `det X`; the scaling `γ = |det X|^(−1/3)`, which only speeds up the first
    /// steps from far away, is used while `|det X − 1| > ½` and is 1 after. As
    /// `X = U (I + E)` with `E` symmetric becomes `U (I + E²/2 + …)`, a step that changes
    /// `X` by `δ < 10⁻⁷` leaves an error of about `δ²/2 < 10⁻¹⁴`: the iteration stops
    /// there. Nearly inverted or inverted elements (`det F < 0.2`), and any iteration
    /// that has not converged in 12 steps, use the SVD of [`Tet::rotation`].
    ///
    /// Written out on arrays rather than through nalgebra's products (18 % fewer
    /// instructions in the 8-cell Figure 8 bench), with every sum in nalgebra's order:
    /// the same results, bit for bit.
    pub fn rotation_from(f: &Matrix3<f64>, guess: &Matrix3<f64>) -> Matrix3<f64> {
        if f.determinant() < 0.2 {
            return Self::rotation(f);
        }
        let (fa, g) = (rows(f), rows(guess));
        let mut x = tmul(&g, &fa);
        for _ in 0..12 {
            let cof = cofactor_rows(&x);
            let det = x[0][0] * cof[0][0] + x[0][1] * cof[0][1] + x[0][2] * cof[0][2];
            if det.is_nan() || det.abs() <= f64::MIN_POSITIVE {
                break;
            }
            let mut next = [[0.0; 3]; 3];
            if (det - 1.0).abs() > 0.5 {
                let gamma = 1.0 / det.abs().cbrt();
                let c = 1.0 / (det * gamma);
                for i in 0..3 {
                    for j in 0..3 {
                        next[i][j] = (x[i][j] * gamma + cof[i][j] * c) * 0.5;
                    }
                }
            } else {
                // γ = 1: `1 · X` is `X` exactly.
                let c = 1.0 / det;
                for i in 0..3 {
                    for j in 0..3 {
                        next[i][j] = (x[i][j] + cof[i][j] * c) * 0.5;
                    }
                }
            }
            let mut change = 0.0f64;
            for i in 0..3 {
                for j in 0..3 {
                    change = change.max((next[i][j] - x[i][j]).abs());
                }
            }
            x = next;
            if change < 1e-7 {
                return matrix(&mul(&g, &x));
            }
        }
        Self::rotation(f)
    }

    /// Elastic forces on the four nodes, the rotation used, and the elastic energy, at
    /// current positions `x`.
    pub fn forces(&self, x: &[Point3<f64>; 4]) -> ([Vector3<f64>; 4], Matrix3<f64>, f64) {
        let r = Self::rotation(&self.deformation_gradient(x));
        self.forces_with_rotation(x, r)
    }

    /// Like [`Tet::forces`], with the corotation `r` given.
    pub fn forces_with_rotation(
        &self,
        x: &[Point3<f64>; 4],
        r: Matrix3<f64>,
    ) -> ([Vector3<f64>; 4], Matrix3<f64>, f64) {
        let rt = r.transpose();
        // Displacement in the unrotated frame: Rᵀ x − X (about node 0, which is
        // equivalent since K annihilates translations).
        let mut u = [Vector3::zeros(); 4];
        for a in 0..4 {
            u[a] = rt * (x[a] - x[0]) - (self.rest[a] - self.rest[0]);
        }
        let mut f = [Vector3::zeros(); 4];
        let mut energy = 0.0;
        for a in 0..4 {
            let s: Vector3<f64> = (0..4).map(|b| self.stiffness_block(a, b) * u[b]).sum();
            energy += 0.5 * u[a].dot(&s);
            f[a] = -(r * s);
        }
        (f, r, energy)
    }
}

/// The arithmetic the element's written-out formulas run on: one `f64`, or several
/// elements' values at once ([`crate::lanes::Lanes`]), each operation rounded as one
/// `f64` operation, so the two give the same results, bit for bit.
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `x` (in every lane).
    fn splat(x: f64) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
}

/// A 3 × 3 matrix as rows, `m[i][j]` its entry `(i, j)`.
pub(crate) type Rows<T = f64> = [[T; 3]; 3];

#[inline(always)]
fn rows(m: &Matrix3<f64>) -> Rows {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = m[(i, j)];
        }
    }
    r
}

#[inline(always)]
pub(crate) fn matrix(m: &Rows) -> Matrix3<f64> {
    Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    )
}

/// The columns `p_1 − p_0, p_2 − p_0, p_3 − p_0` of four nodes' positions or velocities.
#[inline(always)]
fn edges<P: std::ops::Index<usize, Output = f64>>(p: &[P; 4]) -> Rows {
    let mut e = [[0.0; 3]; 3];
    for (i, row) in e.iter_mut().enumerate() {
        for (k, d) in row.iter_mut().enumerate() {
            *d = p[k + 1][i] - p[0][i];
        }
    }
    e
}

/// `a b`, each entry summed over `k = 0, 1, 2` in that order, as nalgebra's product.
#[inline(always)]
pub(crate) fn mul<T: Real>(a: &Rows<T>, b: &Rows<T>) -> Rows<T> {
    let mut c = [[T::splat(0.0); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    c
}

/// `aᵀ b`, as nalgebra's `a.transpose() * b`.
#[inline(always)]
pub(crate) fn tmul<T: Real>(a: &Rows<T>, b: &Rows<T>) -> Rows<T> {
    let mut c = [[T::splat(0.0); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = a[0][i] * b[0][j] + a[1][i] * b[1][j] + a[2][i] * b[2][j];
        }
    }
    c
}

/// The cofactor matrix of `m` (`m⁻ᵀ det m`).
#[inline(always)]
pub(crate) fn cofactor_rows<T: Real>(m: &Rows<T>) -> Rows<T> {
    let mut c = [[T::splat(0.0); 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        for (j, x) in row.iter_mut().enumerate() {
            let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
            *x = m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
        }
    }
    c
}

/// `det m` by nalgebra's formula for 3 × 3 matrices (the expansion along the first
/// row, its minors and sums in nalgebra's order).
#[inline(always)]
pub(crate) fn determinant<T: Real>(m: &Rows<T>) -> T {
    let minor_12_23 = m[1][1] * m[2][2] - m[2][1] * m[1][2];
    let minor_11_23 = m[1][0] * m[2][2] - m[2][0] * m[1][2];
    let minor_11_22 = m[1][0] * m[2][1] - m[2][0] * m[1][1];
    m[0][0] * minor_12_23 - m[0][1] * minor_11_23 + m[0][2] * minor_11_22
}

/// What [`stress_terms`] needs of an element's rest data: Lamé parameters (Pa), rest
/// volume (m³), `Dm⁻¹` and the gradients `∇N_1`, `∇N_2`, `∇N_3` (1/m).
pub(crate) struct RestTerms<T> {
    pub lambda: T,
    pub mu: T,
    pub volume: T,
    pub dm_inv: Rows<T>,
    pub grads: [[T; 3]; 3],
}

/// The stress `λ tr(ε) I + 2 μ ε` of the strain `ε = sym(g)`.
#[inline(always)]
fn stress<T: Real>(g: &Rows<T>, lambda: T, two_mu: T) -> Rows<T> {
    let mut e = [[T::splat(0.0); 3]; 3];
    for (i, row) in e.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (g[i][j] + g[j][i]) * T::splat(0.5);
        }
    }
    let lt = lambda * (e[0][0] + e[1][1] + e[2][2]);
    for (i, row) in e.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = if i == j {
                lt + *x * two_mu
            } else {
                *x * two_mu
            };
        }
    }
    e
}

/// `s m`, every entry.
#[inline(always)]
fn scaled<T: Real>(mut m: Rows<T>, s: T) -> Rows<T> {
    for row in m.iter_mut() {
        for x in row.iter_mut() {
            *x = *x * s;
        }
    }
    m
}

/// `m g`.
#[inline(always)]
fn apply<T: Real>(m: &Rows<T>, g: &[T; 3]) -> [T; 3] {
    [
        m[0][0] * g[0] + m[0][1] * g[1] + m[0][2] * g[2],
        m[1][0] * g[0] + m[1][1] * g[1] + m[1][2] * g[2],
        m[2][0] * g[0] + m[2][1] * g[1] + m[2][2] * g[2],
    ]
}

/// The arithmetic of [`Tet::corotated`] at deformation gradient `fa`, velocity edges
/// `dv` (`[v_b − v_0]`, columns) and rotation `ra`: the node forces, `R K Rᵀ v` and
/// the rotated gradients `R ∇N_a`, nodes 0 to 3.
#[inline(always)]
pub(crate) fn stress_terms<T: Real>(
    k: &RestTerms<T>,
    fa: &Rows<T>,
    dv: &Rows<T>,
    ra: &Rows<T>,
) -> [[[T; 3]; 4]; 3] {
    let two_mu = T::splat(2.0) * k.mu;
    let mut strain = tmul(ra, fa);
    for (i, row) in strain.iter_mut().enumerate() {
        row[i] = row[i] - T::splat(1.0);
    }
    let sigma = stress(&strain, k.lambda, two_mu);
    let sigma_dot = stress(&tmul(ra, &mul(dv, &k.dm_inv)), k.lambda, two_mu);
    // R σ and R σ̇ once; node 0's terms are minus the sum of the others' (its
    // gradient is minus theirs).
    let (p, pd) = (
        scaled(mul(ra, &sigma), k.volume),
        scaled(mul(ra, &sigma_dot), k.volume),
    );
    let zero = [T::splat(0.0); 3];
    let mut out = [[zero; 4]; 3];
    for (a, g) in (1..4).zip(&k.grads) {
        let f = apply(&p, g);
        out[0][a] = [-f[0], -f[1], -f[2]];
        out[1][a] = apply(&pd, g);
        out[2][a] = apply(ra, g);
    }
    for m in out.iter_mut() {
        let [_, a, b, c] = *m;
        m[0] = [
            -(a[0] + b[0] + c[0]),
            -(a[1] + b[1] + c[1]),
            -(a[2] + b[2] + c[2]),
        ];
    }
    out
}

/// An element's corotated quantities at one state (see [`Tet::corotated`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corotated {
    /// Elastic forces `−R K (Rᵀ x − X)` on the four nodes, N.
    pub forces: [Vector3<f64>; 4],
    /// `R K Rᵀ v` on the four nodes, N/s.
    pub kv: [Vector3<f64>; 4],
    /// Rotated shape-function gradients `R ∇N_a`, 1/m.
    pub rotated_grads: [Vector3<f64>; 4],
    /// `det F`: the current over the rest volume.
    pub volume_ratio: f64,
}

impl Tet {
    /// Forces, `K v` and rotated gradients at deformation gradient `f`
    /// ([`Tet::deformation_gradient`]) with rotation `r`, through stresses rather
    /// than the 12 × 12 matrix: with `ε = sym(Rᵀ F) − I` and `σ = λ tr(ε) I + 2 μ ε`,
    /// `f_a = −V R σ ∇N_a`, which equals `−R Σ_b K_ab (Rᵀ x_b − X_b)` exactly; likewise
    /// for `K v` with the velocity gradient `Ḟ = [v_b − v_0] Dm⁻¹`.
    ///
    /// Written out on arrays rather than through nalgebra's products, with every sum in
    /// nalgebra's order: the same results, bit for bit.
    pub fn corotated(
        &self,
        f: &Matrix3<f64>,
        v: &[Vector3<f64>; 4],
        r: &Matrix3<f64>,
    ) -> Corotated {
        let [forces, kv, rotated] = stress_terms(&self.rest_terms(), &rows(f), &edges(v), &rows(r));
        Corotated {
            forces: forces.map(Vector3::from),
            kv: kv.map(Vector3::from),
            rotated_grads: rotated.map(Vector3::from),
            volume_ratio: f.determinant(),
        }
    }

    /// The rest data [`stress_terms`] reads.
    #[inline(always)]
    pub(crate) fn rest_terms(&self) -> RestTerms<f64> {
        let (lambda, mu) = self.lame;
        RestTerms {
            lambda,
            mu,
            volume: self.volume,
            dm_inv: rows(&self.dm_inv),
            grads: [1, 2, 3].map(|a| self.grads[a].into()),
        }
    }

    /// The corotated stiffness `R K Rᵀ`, packed ([`packed_index`]: the blocks `(a, b)`,
    /// `a ≥ b`, of the 12 × 12 matrix, each 3 × 3 row-major), from the rotated
    /// gradients `h = R ∇N`: block `(a, b)` is
    /// `V (λ h_a h_bᵀ + μ h_b h_aᵀ + μ (∇N_a·∇N_b) I)`, N/m; the blocks above the
    /// diagonal are their transposes. A diagonal block is symmetric; its entries above
    /// the diagonal are computed like those below but are not read by the tissue.
    pub fn rotated_stiffness(&self, h: &[Vector3<f64>; 4]) -> [f64; PACKED] {
        let (lambda, mu) = self.lame;
        let (vl, vm) = (self.volume * lambda, self.volume * mu);
        let h: [[f64; 3]; 4] = h.map(|v| [v.x, v.y, v.z]);
        let mut m = [0.0; PACKED];
        for (block, &(a, b)) in m.chunks_exact_mut(9).zip(&BLOCK_PAIRS) {
            let (ha, hb) = (h[a], h[b]);
            let la = ha.map(|c| c * vl);
            let mb = hb.map(|c| c * vm);
            let d = vm * self.grads[a].dot(&self.grads[b]);
            for (i, row) in block.chunks_exact_mut(3).enumerate() {
                for (j, x) in row.iter_mut().enumerate() {
                    *x = la[i] * hb[j] + mb[i] * ha[j] + if i == j { d } else { 0.0 };
                }
            }
        }
        m
    }
}

/// The node pairs `(a, b)`, `a ≥ b`, of an element's packed matrix, in order.
const BLOCK_PAIRS: [(usize, usize); 10] = [
    (0, 0),
    (1, 0),
    (1, 1),
    (2, 0),
    (2, 1),
    (2, 2),
    (3, 0),
    (3, 1),
    (3, 2),
    (3, 3),
];

/// Entries of an element's packed symmetric 12 × 12 matrix: ten 3 × 3 node blocks.
pub const PACKED: usize = 90;

/// Where entry (row `3 a + i`, column `3 b + j`) of an element's symmetric 12 × 12
/// matrix sits in its packed form: block `(a, b)` for `a ≥ b` (the blocks in the order
/// `(0,0), (1,0), (1,1), (2,0), …, (3,3)`, each 3 × 3 row-major), block `(b, a)`
/// transposed for `a < b`. In a diagonal block `(a, a)` only `i ≥ j` is meant to be
/// read (the tissue stores the lower triangle).
pub const fn packed_index(row: usize, col: usize) -> usize {
    let (a, i, b, j) = (row / 3, row % 3, col / 3, col % 3);
    if a >= b {
        9 * (a * (a + 1) / 2 + b) + 3 * i + j
    } else {
        9 * (b * (b + 1) / 2 + a) + 3 * j + i
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};
    use proptest::prelude::*;

    /// [`Tet::rotation_from`] through nalgebra's matrix products, as it was first
    /// written: the reference of the written-out form.
    fn rotation_from_matrices(f: &Matrix3<f64>, guess: &Matrix3<f64>) -> Matrix3<f64> {
        if f.determinant() < 0.2 {
            return Tet::rotation(f);
        }
        let mut x = guess.transpose() * f;
        for _ in 0..12 {
            let cof = matrix(&cofactor_rows(&rows(&x)));
            let det = x.component_mul(&cof).row(0).sum();
            if det.is_nan() || det.abs() <= f64::MIN_POSITIVE {
                break;
            }
            let gamma = if (det - 1.0).abs() > 0.5 {
                1.0 / det.abs().cbrt()
            } else {
                1.0
            };
            let next = (x * gamma + cof * (1.0 / (det * gamma))) * 0.5;
            let change = (next - x).abs().max();
            x = next;
            if change < 1e-7 {
                return guess * x;
            }
        }
        Tet::rotation(f)
    }

    /// [`Tet::corotated`] through nalgebra's matrix products, as it was first written:
    /// the reference of the written-out form.
    fn corotated_matrices(
        t: &Tet,
        f: &Matrix3<f64>,
        v: &[Vector3<f64>; 4],
        r: &Matrix3<f64>,
    ) -> Corotated {
        let (lambda, mu) = t.lame;
        let rt = r.transpose();
        let fdot = Matrix3::from_columns(&[v[1] - v[0], v[2] - v[0], v[3] - v[0]]) * t.dm_inv;
        let stress = |g: Matrix3<f64>| {
            let e = (g + g.transpose()) * 0.5;
            Matrix3::identity() * (lambda * e.trace()) + e * (2.0 * mu)
        };
        let sigma = stress(rt * f - Matrix3::identity());
        let sigma_dot = stress(rt * fdot);
        // R σ and R σ̇ once; node 0's terms are minus the sum of the others' (its
        // gradient is minus theirs).
        let (p, pd) = (r * sigma * t.volume, r * sigma_dot * t.volume);
        let mut forces = [Vector3::zeros(); 4];
        let mut kv = [Vector3::zeros(); 4];
        let mut rotated_grads = [Vector3::zeros(); 4];
        for a in 1..4 {
            let g = &t.grads[a];
            forces[a] = -(p * g);
            kv[a] = pd * g;
            rotated_grads[a] = r * g;
        }
        forces[0] = -(forces[1] + forces[2] + forces[3]);
        kv[0] = -(kv[1] + kv[2] + kv[3]);
        rotated_grads[0] = -(rotated_grads[1] + rotated_grads[2] + rotated_grads[3]);
        Corotated {
            forces,
            kv,
            rotated_grads,
            volume_ratio: f.determinant(),
        }
    }

    proptest! {
        /// The written-out polar iteration gives the matrix form's rotation, bit for bit,
        /// for stretches from 10⁻⁹ to 0.5 (one to several Newton steps, with and without
        /// the scaling γ) and rotations up to π away from the guess.
        #[test]
        fn written_out_rotation_is_the_matrix_form(
            axis in prop::array::uniform3(-1.0f64..1.0),
            angle in -3.0f64..3.0,
            guess_angle in -3.0f64..3.0,
            stretch in prop::array::uniform3(-9.0f64..-0.3),
            shear in prop::array::uniform3(-1.0f64..1.0),
            scale in 0.3f64..3.0,
        ) {
            let axis = Unit::new_normalize(Vector3::from(axis) + Vector3::new(0.0, 0.0, 1e-3));
            let rot = Rotation3::from_axis_angle(&axis, angle);
            let guess = *Rotation3::from_axis_angle(&axis, guess_angle).matrix();
            let s = stretch.map(|e| 10f64.powf(e));
            let sym = Matrix3::new(
                1.0 + s[0], shear[0] * s[1], shear[1] * s[2],
                shear[0] * s[1], 1.0 - s[1], shear[2] * s[0],
                shear[1] * s[2], shear[2] * s[0], 1.0 + s[2],
            ) * scale;
            let f = rot.matrix() * sym;
            prop_assert_eq!(Tet::rotation_from(&f, &guess), rotation_from_matrices(&f, &guess));
        }

        /// The written-out deformation gradient is nalgebra's product, bit for bit.
        #[test]
        fn written_out_deformation_gradient_is_the_product(x in prop::array::uniform12(-0.2f64..0.2)) {
            let t = tet();
            let x = [0, 1, 2, 3].map(|a| Point3::new(x[3 * a], x[3 * a + 1], x[3 * a + 2]));
            let ds = Matrix3::from_columns(&[x[1] - x[0], x[2] - x[0], x[3] - x[0]]);
            prop_assert_eq!(t.deformation_gradient(&x), ds * t.dm_inv);
        }

        /// The written-out corotated forces, `K v` and rotated gradients are the matrix
        /// form's, bit for bit.
        #[test]
        fn written_out_corotation_is_the_matrix_form(
            f in prop::array::uniform9(-1.5f64..1.5),
            v in prop::array::uniform12(-0.1f64..0.1),
            axis in prop::array::uniform3(-1.0f64..1.0),
            angle in -3.0f64..3.0,
        ) {
            let t = tet();
            let f = Matrix3::from_row_slice(&f) + Matrix3::identity();
            let v = [0, 1, 2, 3].map(|a| Vector3::new(v[3 * a], v[3 * a + 1], v[3 * a + 2]));
            let axis = Unit::new_normalize(Vector3::from(axis) + Vector3::new(0.0, 0.0, 1e-3));
            let r = *Rotation3::from_axis_angle(&axis, angle).matrix();
            prop_assert_eq!(t.corotated(&f, &v, &r), corotated_matrices(&t, &f, &v, &r));
        }
    }

    fn tet() -> Tet {
        let rest = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.01, 0.0, 0.0),
            Point3::new(0.002, 0.012, 0.0),
            Point3::new(0.003, 0.001, 0.011),
        ];
        Tet::new(0, [0, 1, 2, 3], rest, &Material::default()).unwrap()
    }

    /// A rigid rotation or translation of a tet gives zero elastic force.
    #[test]
    fn rigid_motions_give_zero_force() {
        let t = tet();
        for (axis, angle, shift) in [
            (
                Vector3::new(0.0, 0.0, 1.0),
                0.0,
                Vector3::new(0.3, -0.2, 0.1),
            ),
            (Vector3::new(1.0, 2.0, -0.5), 1.1, Vector3::zeros()),
            (
                Vector3::new(-0.3, 0.2, 1.0),
                3.0,
                Vector3::new(-1.0, 2.0, 0.5),
            ),
        ] {
            let q = Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle);
            let x = t.rest.map(|p| q * p + shift);
            let (f, r, e) = t.forces(&x);
            let scale = t.stiffness_block(0, 0).norm() * 0.01;
            for fa in f {
                assert!(fa.norm() < 1e-9 * scale, "{fa}");
            }
            assert!((r - q.matrix()).norm() < 1e-9);
            assert!(e.abs() < 1e-12);
        }
    }

    /// The stiffness blocks form a symmetric matrix whose null space contains the
    /// translations; forces balance (sum to zero) for any deformation.
    #[test]
    fn stiffness_is_symmetric_and_forces_balance() {
        let t = tet();
        for a in 0..4 {
            let mut row = Matrix3::zeros();
            for b in 0..4 {
                assert!(
                    (t.stiffness_block(a, b) - t.stiffness_block(b, a).transpose()).norm()
                        < 1e-9 * t.stiffness_block(0, 0).norm()
                );
                row += t.stiffness_block(a, b);
            }
            assert!(row.norm() < 1e-9 * t.stiffness_block(0, 0).norm());
        }
        let x = [
            t.rest[0] + Vector3::new(0.001, 0.0, 0.0),
            t.rest[1],
            t.rest[2] + Vector3::new(0.0, -0.002, 0.001),
            t.rest[3],
        ];
        let (f, _, e) = t.forces(&x);
        assert!((f[0] + f[1] + f[2] + f[3]).norm() < 1e-9);
        assert!(e > 0.0);
    }

    /// The warm-started iteration agrees with the SVD polar rotation.
    #[test]
    fn iterative_rotation_matches_svd() {
        let t = tet();
        let q = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.2, 1.0, -0.4)), 0.7);
        let x = t
            .rest
            .map(|p| q * Point3::new(p.x * 1.1, p.y * 0.95, p.z + 0.1 * p.x));
        let f = t.deformation_gradient(&x);
        let svd = Tet::rotation(&f);
        for guess in [Matrix3::identity(), *q.matrix()] {
            assert!((Tet::rotation_from(&f, &guess) - svd).norm() < 1e-12);
        }
    }

    /// The cofactor matrix is the inverse transpose times the determinant.
    #[test]
    fn cofactors_are_the_scaled_inverse_transpose() {
        let m = Matrix3::new(1.1, 0.2, -0.3, 0.05, 0.9, 0.4, -0.2, 0.3, 1.3);
        let want = m.try_inverse().unwrap().transpose() * m.determinant();
        assert!((matrix(&cofactor_rows(&rows(&m))) - want).norm() < 1e-15);
    }

    /// An inverted element still gets a proper rotation (det = +1) and finite forces.
    #[test]
    fn inverted_element_is_handled() {
        let t = tet();
        let mut x = t.rest;
        x[3].z = -0.011; // reflect the apex through the base
        let f = t.deformation_gradient(&x);
        assert!(f.determinant() < 0.0);
        let r = Tet::rotation(&f);
        assert!((r.determinant() - 1.0).abs() < 1e-9);
        let (forces, _, _) = t.forces(&x);
        assert!(forces.iter().all(|v| v.iter().all(|c| c.is_finite())));
    }

    /// The stress-based fast path equals the explicit `R K Rᵀ` products.
    #[test]
    fn corotated_fast_path_matches_the_stiffness_blocks() {
        let t = tet();
        let r = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -1.0, 0.5)), 0.7)
            .into_inner();
        let x = [
            Point3::new(0.001, 0.0, 0.0),
            Point3::new(0.0105, 0.001, -0.0005),
            Point3::new(0.0025, 0.0118, 0.0003),
            Point3::new(0.0028, 0.0015, 0.0113),
        ];
        let v = [
            Vector3::new(0.1, -0.2, 0.05),
            Vector3::new(0.0, 0.3, -0.1),
            Vector3::new(-0.2, 0.1, 0.2),
            Vector3::new(0.05, 0.0, -0.3),
        ];
        let c = t.corotated(&t.deformation_gradient(&x), &v, &r);
        let (f, _, _) = t.forces_with_rotation(&x, r);
        let scale = f.iter().map(|v| v.norm()).fold(0.0, f64::max);
        for (a, fa) in f.iter().enumerate() {
            assert!((c.forces[a] - fa).norm() < 1e-12 * scale, "{a}");
            let want: Vector3<f64> = (0..4)
                .map(|b| r * t.stiffness_block(a, b) * r.transpose() * v[b])
                .sum();
            assert!(
                (c.kv[a] - want).norm() < 1e-10 * want.norm().max(1.0),
                "{a}"
            );
            let m = t.rotated_stiffness(&c.rotated_grads);
            for b in 0..4 {
                let want = r * t.stiffness_block(a, b) * r.transpose();
                let got = Matrix3::from_fn(|i, j| {
                    // The packed form holds the lower triangle of a diagonal block.
                    let (i, j) = if a == b { (i.max(j), i.min(j)) } else { (i, j) };
                    m[packed_index(3 * a + i, 3 * b + j)]
                });
                assert!((got - want).norm() < 1e-10 * want.norm(), "{a}{b}");
            }
        }
    }

    /// The packed form holds each entry of the lower triangle once, and an entry above
    /// it where its transpose is (off the diagonal blocks): 78 distinct places of 90
    /// for the lower triangle.
    #[test]
    fn packed_index_covers_the_lower_triangle_once() {
        let mut seen = std::collections::HashSet::new();
        for row in 0..12 {
            for col in 0..=row {
                let k = packed_index(row, col);
                assert!(k < PACKED);
                assert!(seen.insert(k), "({row}, {col}) shares {k}");
                if row / 3 != col / 3 {
                    assert_eq!(packed_index(col, row), k);
                }
            }
        }
        assert_eq!(seen.len(), 78);
    }
}
