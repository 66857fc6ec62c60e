//! Following a moving rank-one term of the step's matrix in the preconditioner: a
//! Woodbury update of the factor between its factorizations.
//!
//! The factor `M = L Lᵀ` of [`crate::solver`] serves the steps until it is renewed
//! ([`crate::renewal`]). Most of the matrix changes slowly (the
//! element rotations), but the needle's tip contact, a spring `c u uᵀ` with
//! `c = h² k_c` and `u = w ⊗ t` on the cutting front's tet ([`crate::MovingSpring`]),
//! moves at every step, and it is stiff: `h² k_c` = 8 kg in the 20 ms step against a
//! node's mass of about 0.6 g on the default mesh, so without the update a factor one
//! step old already costs conjugate gradients extra iterations.
//!
//! The preconditioner therefore inverts the factored matrix with its spring moved:
//! `M' = M − c_f u_f u_fᵀ + c u uᵀ` (`c_f u_f u_fᵀ` the spring in the factored matrix,
//! `c u uᵀ` the present one), exactly up to the factor's rounding. With `L̃` the stored
//! factor and `σ` its scale (`M⁻¹ = σ (L̃ L̃ᵀ)⁻¹`, [`crate::half`]), `ṽ_j = L̃⁻¹ u_j`
//! (forward solves in the factor's order) and `D = diag(σ c_j)`,
//!
//! ```text
//! M'⁻¹ = σ L̃⁻ᵀ (I + Ṽ D Ṽᵀ)⁻¹ L̃⁻¹,   (I + Ṽ D Ṽᵀ)⁻¹ = I − Ṽ S⁻¹ Ṽᵀ,   S = D⁻¹ + ṼᵀṼ,
//! ```
//!
//! the Woodbury identity: between the forward and the backward solve, `y ← y − Ṽ S⁻¹ Ṽᵀ y`,
//! two dot products and two updates of the vector. `ṽ_f` is computed once per
//! factorization, `ṽ` once per step: half a preconditioner application. The update
//! keeps the preconditioner symmetric; it stays positive definite when `S` has the
//! inertia of `D⁻¹` (Haynsworth), which holds when the factored matrix without its
//! spring is positive definite, and is checked: an update that fails it is not used.
//!
//! It costs one forward solve per step (`spring_solves` in [`crate::SolveStats`]).

use nalgebra::{DMatrix, DVector};

/// A term `c u uᵀ` of a matrix over the free DOFs, forward-solved with a factor:
/// `ṽ = L̃⁻¹ u` in the factor's order, and `σ c`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SolvedTerm {
    /// `u` over the free DOFs, in their order (what the term was made from).
    pub(crate) u: Vec<f64>,
    /// `c`, in the matrix's units.
    pub(crate) c: f64,
    /// `ṽ = L̃⁻¹ P u`.
    pub(crate) v: Vec<f32>,
    /// `σ c`.
    pub(crate) d: f64,
}

/// The update `y ← y − Ṽ S⁻¹ Ṽᵀ y` of one solve (see the module documentation).
#[derive(Debug, Clone)]
pub(crate) struct RankUpdate {
    /// The columns `ṽ_j`.
    v: Vec<Vec<f32>>,
    /// `S⁻¹`.
    s_inv: DMatrix<f64>,
}

impl RankUpdate {
    /// The update that adds the terms `add` and removes the term `remove` (each at most
    /// one here, but any number would do; a term with a zero coefficient changes
    /// nothing and is left out): `None` if there is nothing to change (no term left, or
    /// the same term added as removed), if a coefficient is not finite, or if the
    /// updated matrix would not be positive definite (checked through the inertia of
    /// `S`).
    pub(crate) fn new(add: Option<&SolvedTerm>, remove: Option<&SolvedTerm>) -> Option<Self> {
        if let (Some(a), Some(r)) = (add, remove) {
            if a.u == r.u && a.c == r.c {
                return None;
            }
        }
        let terms: Vec<(&[f32], f64)> = add
            .map(|t| (&t.v[..], t.d))
            .into_iter()
            .chain(remove.map(|t| (&t.v[..], -t.d)))
            .filter(|(_, d)| *d != 0.0)
            .collect();
        if terms.is_empty() || terms.iter().any(|(_, d)| !d.is_finite()) {
            return None;
        }
        let k = terms.len();
        let s = DMatrix::from_fn(k, k, |i, j| {
            let vv = dot(terms[i].0, terms[j].0);
            if i == j {
                vv + 1.0 / terms[i].1
            } else {
                vv
            }
        });
        let negative = |m: &DVector<f64>| m.iter().filter(|e| **e < 0.0).count();
        let inertia_kept = s
            .clone()
            .try_symmetric_eigen(f64::EPSILON, 100)
            .is_some_and(|e| {
                e.eigenvalues.iter().all(|l| l.is_finite() && *l != 0.0)
                    && negative(&e.eigenvalues) == terms.iter().filter(|(_, d)| *d < 0.0).count()
            });
        if !inertia_kept {
            return None;
        }
        let s_inv = s.try_inverse()?;
        if s_inv.iter().any(|x| !x.is_finite()) {
            return None;
        }
        Some(Self {
            v: terms.iter().map(|(v, _)| v.to_vec()).collect(),
            s_inv,
        })
    }

    /// `y ← y − Ṽ S⁻¹ Ṽᵀ y` (`y` in the factor's order, between the forward and the
    /// backward solve).
    pub(crate) fn apply(&self, y: &mut [f32]) {
        let w = DVector::from_iterator(self.v.len(), self.v.iter().map(|v| dot(v, y)));
        let c = &self.s_inv * w;
        for (v, cj) in self.v.iter().zip(c.iter()) {
            let cj = *cj as f32;
            for (yi, vi) in y.iter_mut().zip(v) {
                *yi -= cj * vi;
            }
        }
    }
}

/// `aᵀ b`, summed in double precision.
fn dot(a: &[f32], b: &[f32]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| f64::from(*x) * f64::from(*y))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn term(u: Vec<f64>, c: f64) -> SolvedTerm {
        // With L̃ = I and σ = 1: ṽ = u, σ c = c.
        SolvedTerm {
            v: u.iter().map(|x| *x as f32).collect(),
            d: c,
            u,
            c,
        }
    }

    /// `(I + Σ c_j u_j u_jᵀ)⁻¹ b` by a dense inverse.
    fn dense(terms: &[(&SolvedTerm, f64)], b: &[f32]) -> DVector<f64> {
        let n = b.len();
        let mut m = DMatrix::<f64>::identity(n, n);
        for (t, sign) in terms {
            let u = DVector::from_vec(t.u.clone());
            m += &u * u.transpose() * (t.c * sign);
        }
        m.try_inverse().unwrap() * DVector::from_iterator(n, b.iter().map(|x| f64::from(*x)))
    }

    /// With `L̃ = I` (σ = 1) the updated preconditioner is the exact inverse of
    /// `I + c u uᵀ − c_f u_f u_fᵀ`: checked against a dense inverse, for a spring added,
    /// and for one added while a softer one is removed.
    #[test]
    fn update_inverts_the_identity_with_a_spring_moved() {
        let add = term(vec![0.5, 0.5, 0.0, 0.0, 0.25, 0.0], 8.0);
        let remove = term(vec![0.0, 0.75, 0.25, 0.0, 0.0, 0.0], 0.5);
        let b: Vec<f32> = vec![1.0, -2.0, 0.5, 3.0, 1.5, -1.0];
        for (up, terms) in [
            (RankUpdate::new(Some(&add), None), vec![(&add, 1.0)]),
            (
                RankUpdate::new(Some(&add), Some(&remove)),
                vec![(&add, 1.0), (&remove, -1.0)],
            ),
        ] {
            let mut y = b.clone();
            up.unwrap().apply(&mut y);
            for (g, w) in y.iter().zip(dense(&terms, &b).iter()) {
                assert!((f64::from(*g) - w).abs() < 1e-6, "{g} vs {w}");
            }
        }
    }

    /// Removing a spring that the matrix does not hold can leave it indefinite
    /// (`I − 8 u uᵀ` with `|u|² = 0.625` has the eigenvalue −4): the update refuses,
    /// as it does when nothing changes; a spring of zero stiffness is left out of an
    /// update.
    #[test]
    fn an_update_that_would_lose_definiteness_or_change_nothing_is_refused() {
        let spring = term(vec![0.0, 0.75, 0.25, 0.0, 0.0, 0.0], 8.0);
        assert!(RankUpdate::new(None, Some(&spring)).is_none());
        assert!(RankUpdate::new(Some(&spring), Some(&spring)).is_none());
        assert!(RankUpdate::new(None, None).is_none());
        assert!(RankUpdate::new(Some(&term(vec![1.0; 6], 0.0)), None).is_none());
        // A spring of zero stiffness added while a soft one is removed: the removal
        // alone, which keeps the identity positive definite (1 − 0.5 · 0.625 > 0).
        let soft = term(vec![0.0, 0.75, 0.25, 0.0, 0.0, 0.0], 0.5);
        let up = RankUpdate::new(Some(&term(vec![1.0; 6], 0.0)), Some(&soft)).unwrap();
        assert_eq!(up.v.len(), 1);
    }
}
