//! The preconditioner's factor: faer's supernodal Cholesky analysis and numeric
//! factorization in single precision, its triangular solves, and the update that
//! follows the matrix's moving spring between factorizations.

use super::pattern::Pattern;
use super::rank_update::{RankUpdate, SolvedTerm};
use super::renewal::{factorization_cost, Renewal};
use crate::FemError;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::supernodal::{SupernodalLltRef, SymbolicSupernodalCholesky};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw,
    SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par, Side};
use nalgebra::Point3;

/// A permutation of the free DOFs: (forward, inverse).
pub(super) type Order = (Vec<usize>, Vec<usize>);

/// A symbolic analysis, the numeric factor computed on it, and reusable storage.
///
/// The factor is faer's supernodal Cholesky factor, computed and stored in single
/// precision: it only preconditions conjugate gradients, which work in double precision
/// and reach their tolerance whatever the factor's rounding, and a triangular solve with
/// it reads half the bytes of a double-precision one.
pub(super) struct Factor {
    pub(super) symbolic: SymbolicCholesky<usize>,
    /// The [`Pattern::version`] analysed.
    pub(super) version: usize,
    /// The factor's values (faer's supernodal layout).
    pub(super) values: Vec<f32>,
    /// The matrix's values rounded to single precision, what faer factors.
    pub(super) matrix: Vec<f32>,
    /// faer's scratch for the factorization and the triangular solves.
    pub(super) scratch: MemBuffer,
    /// A right-hand side in the factor's order, rounded to single precision.
    pub(super) work: Vec<f32>,
    /// The costs of the factor's cycle, which say when it is due to be computed anew
    /// ([`crate::solver::renewal`]), and its age ([`Factor::age`]).
    pub(super) renewal: Renewal,
    /// Whether faer's factorization runs on the rayon pool's threads
    /// ([`crate::parallel`]).
    pub(super) parallel: bool,
    /// The moving spring of the factored matrix, forward-solved.
    pub(super) factored_spring: Option<SolvedTerm>,
    /// The present solve's update for the spring's move ([`crate::solver::rank_update`]).
    pub(super) update: Option<RankUpdate>,
}

pub(super) fn factorization_error(e: impl std::fmt::Debug) -> FemError {
    FemError::Factorization(format!("{e:?}"))
}

/// The fill-reducing order of the free DOFs: nested dissection of the nodes, each
/// node's free DOFs in axis order.
pub(super) fn fill_reducing_order(
    nodes: &[Point3<f64>],
    dof: &[Option<usize>],
    free: usize,
) -> Order {
    let mut fwd = Vec::with_capacity(free);
    for node in crate::mesh::nested_dissection(nodes) {
        fwd.extend((0..3).filter_map(|axis| dof[3 * node + axis]));
    }
    let mut inv = vec![0; free];
    for (i, d) in fwd.iter().enumerate() {
        inv[*d] = i;
    }
    (fwd, inv)
}

/// The supernodal part of an analysis (always there: [`analyse`] forces it).
pub(super) fn supernodal(
    symbolic: &SymbolicCholesky<usize>,
) -> Result<&SymbolicSupernodalCholesky<usize>, FemError> {
    match symbolic.raw() {
        SymbolicCholeskyRaw::Supernodal(s) => Ok(s),
        SymbolicCholeskyRaw::Simplicial(_) => Err(FemError::Factorization(
            "the symbolic analysis is simplicial, not supernodal".into(),
        )),
    }
}

/// The supernodal symbolic Cholesky analysis of `pattern` in the order `order`.
pub(super) fn analyse(
    pattern: &SymbolicSparseColMat<usize>,
    order: &Order,
) -> Result<SymbolicCholesky<usize>, FemError> {
    let perm = PermRef::new_checked(&order.0, &order.1, pattern.ncols());
    factorize_symbolic_cholesky(
        pattern.as_ref(),
        Side::Lower,
        SymmetricOrdering::Custom(perm),
        CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
            ..Default::default()
        },
    )
    .map_err(factorization_error)
}

impl Factor {
    /// The symbolic analysis of `pattern` in the order `order`, with storage for its
    /// factor.
    pub(super) fn new(pattern: &Pattern, order: &Order, parallel: bool) -> Result<Self, FemError> {
        let symbolic = analyse(&pattern.csc, order)?;
        let n = pattern.csc.ncols();
        let renewal = Renewal::new(factorization_cost(supernodal(&symbolic)?));
        if symbolic.perm().is_none() {
            return Err(FemError::Factorization(
                "the symbolic analysis has no fill-reducing order".into(),
            ));
        }
        let scratch = faer::dyn_stack::StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f32>(par(true), Default::default()),
            supernodal(&symbolic)?.solve_in_place_scratch::<f32>(1, par(true)),
        ]);
        Ok(Self {
            values: vec![0.0; symbolic.len_val()],
            matrix: vec![0.0; pattern.csc.row_idx().len()],
            scratch: MemBuffer::new(scratch),
            work: vec![0.0; n],
            parallel,
            symbolic,
            version: pattern.version,
            renewal,
            factored_spring: None,
            update: None,
        })
    }

    /// The numeric factorization `A = L Lᵀ` of the matrix with CSC values `vals` on
    /// `pattern` (the one analysed), by faer in single precision.
    pub(super) fn factorize(&mut self, pattern: &Pattern, vals: &[f64]) -> Result<(), FemError> {
        debug_assert_eq!(self.version, pattern.version);
        for (m, v) in self.matrix.iter_mut().zip(vals) {
            *m = *v as f32;
        }
        let mat = SparseColMatRef::new(pattern.csc.as_ref(), &self.matrix[..]);
        self.symbolic
            .factorize_numeric_llt(
                &mut self.values,
                mat,
                Side::Lower,
                Default::default(),
                par(self.parallel),
                MemStack::new(&mut self.scratch),
                Default::default(),
            )
            .map(|_| ())
            .map_err(factorization_error)
    }

    /// Solves served since `values` was computed, the fresh solve after the
    /// factorization excluded; `None` before the first factorization's solve. Every
    /// solve on the factor is counted in its cycle ([`Renewal::solves`]): the fresh one
    /// after [`Renewal::restart`], each converged stale one after it.
    pub(super) fn age(&self) -> Option<usize> {
        self.renewal.solves().checked_sub(1)
    }

    /// `y ← L⁻¹ y` (`forward`) or `y ← L⁻ᵀ y`, `y` in the analysis's order.
    fn triangular_solve(&mut self, y: &mut [f32], forward: bool) {
        let Ok(symbolic) = supernodal(&self.symbolic) else {
            return;
        };
        let llt = SupernodalLltRef::new(symbolic, &self.values);
        let rhs = faer::MatMut::from_column_major_slice_mut(y, y.len(), 1);
        let stack = MemStack::new(&mut self.scratch);
        if forward {
            llt.l_solve_with_conj(Conj::No, rhs, Par::Seq, stack);
        } else {
            llt.l_transpose_solve_with_conj(Conj::No, rhs, Par::Seq, stack);
        }
    }

    /// The term `c u uᵀ` forward-solved with the stored factor ([`SolvedTerm`]).
    pub(super) fn solve_term(&mut self, u: Vec<f64>, c: f64) -> SolvedTerm {
        let mut v = vec![0.0; u.len()];
        if let Some(perm) = self.symbolic.perm() {
            for (w, f) in v.iter_mut().zip(perm.arrays().0) {
                *w = u[*f] as f32;
            }
            self.triangular_solve(&mut v, true);
        }
        SolvedTerm { u, c, v }
    }

    /// Sets the update of the next solves for the moving spring `spring` of their
    /// matrix (see [`crate::solver::rank_update`]); returns whether that took a forward solve
    /// (the spring differs from the factored one).
    pub(super) fn follow(&mut self, spring: Option<(Vec<f64>, f64)>) -> bool {
        let unchanged = match (&spring, &self.factored_spring) {
            (Some((u, c)), Some(f)) => *u == f.u && *c == f.c,
            (None, None) => true,
            _ => false,
        };
        if unchanged {
            self.update = None;
            return false;
        }
        let solved = spring.map(|(u, c)| self.solve_term(u, c));
        self.update = RankUpdate::new(solved.as_ref(), self.factored_spring.as_ref());
        solved.is_some()
    }

    /// `z ← M'⁻¹ r` with the stored factor and the present update for the moving
    /// spring, if any ([`crate::solver::rank_update`]): permuted into the analysis's order (the
    /// fill-reducing order with faer's postorder of the elimination tree), solved
    /// forward and backward by faer with the update between, and permuted back.
    /// Returns `r · z`, summed in index order from `−0` (as `Iterator::sum`), in the
    /// pass that writes `z`.
    pub(super) fn precondition(&mut self, r: &[f64], z: &mut [f64]) -> f64 {
        // Factor::new accepts only analyses with an order.
        let Some(perm) = self.symbolic.perm() else {
            z.copy_from_slice(r);
            return r.iter().map(|r| r * r).sum();
        };
        let (fwd, _) = perm.arrays();
        let mut work = std::mem::take(&mut self.work);
        for (w, f) in work.iter_mut().zip(fwd) {
            *w = r[*f] as f32;
        }
        self.triangular_solve(&mut work, true);
        if let Some(update) = &self.update {
            update.apply(&mut work);
        }
        self.triangular_solve(&mut work, false);
        let inv = self.symbolic.perm().map(|p| p.arrays().1).unwrap_or(&[]);
        let mut rz = -0.0;
        for ((z, i), r) in z.iter_mut().zip(inv).zip(r) {
            *z = f64::from(work[*i]);
            rz += r * *z;
        }
        self.work = work;
        rz
    }
}

/// faer's parallelism for a factorization: the rayon pool's threads or the calling
/// thread.
fn par(parallel: bool) -> Par {
    if parallel {
        Par::rayon(0)
    } else {
        Par::Seq
    }
}
