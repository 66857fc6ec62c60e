//! The sparse solver of the tissue step.
//!
//! The system matrix `A` of a step is symmetric positive definite over the free degrees
//! of freedom; its lower triangle is stored in compressed sparse columns (CSC). The
//! pattern holds every entry that an element couples (in the fixed order of
//! [`visit_entries`]), the whole diagonal, and the entries of node pairs that only
//! external terms couple. Assembly adds into the CSC values through precomputed *slots*
//! (an entry's position in the values), so a step never searches the pattern.
//!
//! The fill-reducing order is a nested dissection of the nodes
//! ([`crate::mesh::nested_dissection`]), each node's free DOFs kept together. The
//! supernodal symbolic Cholesky analysis of a pattern is done once and reused, with the
//! factor's storage and the scratch buffers, by every numeric factorization `A = L Lᵀ`,
//! faer's serial supernodal factorization in single precision.
//! A numeric factor serves the next solves as the preconditioner of conjugate gradients
//! (to a relative residual of [`PCG_TOLERANCE`] in a static solve, of
//! [`STEP_PCG_TOLERANCE`] in a time step) until the renewal rule holds it due (the
//! last solve cost more iterations than the factor's mean per solve so far, its
//! factorization's estimated cost included, [`crate::renewal`]), until it is
//! [`MAX_FACTOR_AGE`] solves old, or until conjugate gradients do not converge within
//! [`MAX_PCG_ITERATIONS`] iterations; then it is computed anew. Between factorizations
//! the preconditioner follows the matrix's moving spring (the needle's tip contact)
//! exactly, by a Woodbury update between its forward and backward solves
//! ([`crate::rank_update`]). A solve sees the matrix as an [`Operator`]: its products,
//! its values when a factorization needs them, and its moving spring. A time step's
//! matrix is applied element by element and assembled only then ([`crate::system`]);
//! a matrix given by its values is multiplied on two halves of its columns. The factor's
//! triangular solves run on the two subtrees below the top separator at once
//! ([`crate::subtree_solve`]). A given matrix's halves run on two threads when the rayon
//! pool has them, a time step's subtrees only on large meshes ([`crate::parallel`]),
//! with the same arithmetic whatever the number of threads. When an external term
//! couples a node pair for the first time, the pattern grows in place: the new entries
//! are merged into their columns and every slot moves along. The factor of the smaller
//! pattern stays the preconditioner (it is a factor of the same order and size); the
//! grown pattern is analysed when the factor is next computed.

use crate::element::Tet;
use crate::half::HalfValues;
use crate::rank_update::{RankUpdate, SolvedTerm};
use crate::renewal::{factorization_cost, Renewal};
use crate::subtree_solve::SubtreeSolve;
use crate::FemError;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw,
    SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{Pair, SparseColMatRef, SymbolicSparseColMat};
use faer::{Par, Side};
use nalgebra::Point3;
use rustc_hash::FxHashMap as HashMap;
use std::borrow::Cow;

/// A permutation of the free DOFs: (forward, inverse).
type Order = (Vec<usize>, Vec<usize>);

/// The tissue's sparse system: the fill-reducing order, the pattern and the factor.
pub(crate) struct Solver {
    /// The fill-reducing DOF order.
    order: Order,
    /// The current pattern and its slots.
    pattern: Pattern,
    /// The last numeric factor, with the analysis of the pattern it was computed on.
    factor: Factor,
    /// What the solves so far took.
    stats: SolveStats,
}

/// What the solves of a [`crate::Tissue`] took, counted over all solves.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolveStats {
    /// Solves.
    pub solves: usize,
    /// Numeric Cholesky factorizations: the first, then one per renewal (the three
    /// counts below add up to the rest).
    pub factorizations: usize,
    /// Renewals because the last solve cost more than the factor's mean per solve, the
    /// factorization's estimated cost included (the renewal rule of the private
    /// `renewal` module).
    pub renewals_by_rule: usize,
    /// Renewals of a factor that had served the most solves one may (100).
    pub renewals_at_age_limit: usize,
    /// Renewals after a solve on the stale factor did not converge within the stale
    /// solve's 6 iterations (those iterations are in `pcg_iterations`).
    pub renewals_after_stale_failure: usize,
    /// Conjugate-gradient iterations (each one product with the matrix and one solve
    /// with the factor), those of runs that did not converge included.
    pub pcg_iterations: usize,
    /// Symbolic analyses (1 after construction; one more at each factorization after
    /// the pattern grew).
    pub analyses: usize,
    /// Times the pattern grew (an external term coupled a node pair for the first
    /// time).
    pub pattern_growths: usize,
    /// Forward solves for the moving spring ([`crate::External::moving_spring`]; each
    /// less than half a preconditioner application): one at each factorization, and one
    /// at each solve whose spring differs from the factored one.
    pub spring_solves: usize,
}

/// A pattern with its slots.
pub(crate) struct Pattern {
    csc: SymbolicSparseColMat<usize>,
    /// For each element entry in assembly order (the order of [`visit_entries`]), its
    /// position in the CSC values. Four bytes: every assembly reads them all (at 12
    /// cells 0.8 million of them), and the finest mesh's pattern
    /// ([`crate::mesh::MAX_CELLS`]: about 4.3 million entries) is far below `u32::MAX`.
    slots: Vec<u32>,
    /// CSC slots of the lower-triangle entries of each externally coupled node block
    /// (row-major 3×3, or `usize::MAX` for entries on fixed DOFs or above the diagonal).
    extra_slots: HashMap<(usize, usize), [usize; 9]>,
    /// How many node pairs `(a ≥ b)` only external terms couple.
    extra_pairs: usize,
    /// Growths so far: which pattern a factor's analysis belongs to.
    version: usize,
}

/// A symbolic analysis, the numeric factor computed on it, and reusable storage.
///
/// The factor is computed in single precision and stored for the solves in half
/// precision ([`crate::half`]): it only preconditions conjugate gradients, which work
/// in double precision and reach their tolerance whatever the factor's rounding; a
/// triangular solve with it reads a quarter of the bytes of a double-precision one.
struct Factor {
    symbolic: SymbolicCholesky<usize>,
    /// The [`Pattern::version`] analysed.
    version: usize,
    values: Vec<f32>,
    /// The factor's values in half precision, what the solves read ([`crate::half`]).
    half: HalfValues,
    /// A right-hand side in the factor's order, rounded to single precision.
    work: Vec<f32>,
    /// The matrix's values rounded to single precision, what faer factors.
    matrix: Vec<f32>,
    /// faer's scratch for the numeric factorization.
    scratch: MemBuffer,
    /// The solves' split of the supernodes into two independent subtrees.
    subtree: SubtreeSolve,
    /// The costs of the factor's cycle, which say when it is due to be computed anew
    /// ([`crate::renewal`]), and its age ([`Factor::age`]).
    renewal: Renewal,
    /// Whether the two subtrees' solves run on two threads ([`crate::parallel`]).
    parallel: bool,
    /// The moving spring of the factored matrix, forward-solved.
    factored_spring: Option<SolvedTerm>,
    /// The present solve's update for the spring's move ([`crate::rank_update`]).
    update: Option<RankUpdate>,
}

/// Most solves one numeric factorization serves as the preconditioner of conjugate
/// gradients before it is computed anew; it is renewed sooner when the solves on it
/// cost more than their mean, the factorization's cost included ([`crate::renewal`]).
pub const MAX_FACTOR_AGE: usize = 100;

/// Most preconditioned conjugate-gradient iterations before a solve falls back to a
/// fresh factorization. When the needle's bending couples a new vertex, the external
/// stiffness gains blocks that the old factor lacks, and the solves on it take more
/// iterations than the renewal rule would allow; such a solve stops at this count and
/// factorizes anew (the renewals it causes are counted in
/// [`SolveStats::renewals_after_stale_failure`]).
pub const MAX_PCG_ITERATIONS: usize = 6;

/// Most conjugate-gradient iterations on a fresh factorization (one in the Figure 8
/// trial at 12 cells, to the time step's tolerance); past them the solve is an error.
pub const MAX_FRESH_PCG_ITERATIONS: usize = 100;

/// Relative residual `‖b − A y‖ / ‖b‖` at which conjugate gradients stop in a static
/// solve.
pub const PCG_TOLERANCE: f64 = 1e-10;

/// Relative residual at which conjugate gradients stop in a time step (the unknown is
/// the step's velocity change `Δv`). The trials' target displacements and final errors
/// at this tolerance agree with those of a tighter one to a few parts in a million,
/// except where the controller's decisions amplify the difference.
pub const STEP_PCG_TOLERANCE: f64 = 1e-5;

impl std::fmt::Debug for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solver")
            .field("dofs", &self.pattern.csc.ncols())
            .field("entries", &self.pattern.csc.row_idx().len())
            .field("factor_entries", &self.factor.values.len())
            .field("extra_pairs", &self.pattern.extra_pairs)
            .field("stats", &self.stats)
            .finish()
    }
}

/// A pattern whose entry `slot` does not fit the four-byte tissue slots.
fn too_many_entries(slot: usize) -> FemError {
    FemError::Factorization(format!(
        "pattern entry {slot} past the 2^32 entries of the tissue slots"
    ))
}

fn factorization_error(e: impl std::fmt::Debug) -> FemError {
    FemError::Factorization(format!("{e:?}"))
}

impl Solver {
    /// The solver of a body with rest node positions `nodes`, elements `tets` and DOF
    /// numbering `dof` (global DOF `3 node + axis` → free index, `free` of them):
    /// orders the DOFs and analyses the elements' pattern.
    pub(crate) fn new(
        nodes: &[Point3<f64>],
        tets: &[Tet],
        dof: &[Option<usize>],
        free: usize,
        parallel: bool,
    ) -> Result<Self, FemError> {
        let order = fill_reducing_order(nodes, dof, free);
        let pattern = Pattern::new(tets, dof, free)?;
        let factor = Factor::new(&pattern, &order, parallel)?;
        Ok(Self {
            order,
            pattern,
            factor,
            stats: SolveStats {
                analyses: 1,
                ..Default::default()
            },
        })
    }

    /// Whether the time steps run their halves on two threads ([`crate::parallel`]):
    /// the factor's two subtrees, and the caller's element pass and products.
    pub(crate) fn parallel(&self) -> bool {
        self.factor.parallel
    }

    /// Runs the time steps' halves on two threads or not, from now on.
    pub(crate) fn set_parallel(&mut self, parallel: bool) {
        self.factor.parallel = parallel;
    }

    /// What the solves so far took.
    pub(crate) fn stats(&self) -> SolveStats {
        self.stats
    }

    /// The pattern (lower triangle, free DOFs).
    pub(crate) fn pattern(&self) -> &SymbolicSparseColMat<usize> {
        &self.pattern.csc
    }

    /// The pattern with its slots.
    pub(crate) fn slots(&self) -> &Pattern {
        &self.pattern
    }

    /// Makes sure every node block `(a, b)` (`a ≥ b`) of `blocks` has slots, growing
    /// the pattern if one is missing. Returns the wall time of the growth (s), or
    /// `None` if the pattern held every block.
    pub(crate) fn ensure_blocks(
        &mut self,
        dof: &[Option<usize>],
        blocks: impl Iterator<Item = (usize, usize)>,
    ) -> Result<Option<f64>, FemError> {
        let mut missing = Vec::new();
        for (a, b) in blocks {
            if self.pattern.extra_slots.contains_key(&(a, b)) {
                continue;
            }
            match block_slots(&self.pattern.csc, dof, a, b) {
                Ok(s) => {
                    self.pattern.extra_slots.insert((a, b), s);
                }
                Err(_) => missing.push((a, b)),
            }
        }
        if missing.is_empty() {
            return Ok(None);
        }
        missing.sort_unstable();
        missing.dedup();
        let t0 = std::time::Instant::now();
        self.pattern.grow(dof, &missing)?;
        self.stats.pattern_growths += 1;
        Ok(Some(t0.elapsed().as_secs_f64()))
    }

    /// Solves `A y = rhs` in place for the matrix with CSC values `vals` on the
    /// pattern, to the relative residual `tolerance` (see [`Solver::solve_operator`]).
    pub(crate) fn solve(
        &mut self,
        vals: &[f64],
        rhs: &mut [f64],
        tolerance: f64,
    ) -> Result<(), FemError> {
        let a = Assembled {
            csc: &self.pattern.csc,
            vals,
        };
        solve_parts(
            &self.order,
            &self.pattern,
            &mut self.factor,
            &mut self.stats,
            &a,
            rhs,
            tolerance,
        )
    }

    /// Solves `A y = rhs` in place to the relative residual `tolerance`: by conjugate
    /// gradients preconditioned with the last numeric factorization while it is at most
    /// [`MAX_FACTOR_AGE`] solves old and converges within [`MAX_PCG_ITERATIONS`]
    /// iterations (the corotated matrix changes slowly from step to step), else by
    /// conjugate gradients on a fresh factorization `A = L Lᵀ` of `a`'s values (on a
    /// fresh analysis if the pattern grew since the last).
    pub(crate) fn solve_operator(
        &mut self,
        a: &dyn Operator,
        rhs: &mut [f64],
        tolerance: f64,
    ) -> Result<(), FemError> {
        solve_parts(
            &self.order,
            &self.pattern,
            &mut self.factor,
            &mut self.stats,
            a,
            rhs,
            tolerance,
        )
    }
}

/// A symmetric positive definite system matrix over the free DOFs as the solver uses
/// it: products, and the values on the pattern when a factorization needs them.
pub(crate) trait Operator {
    /// `A x`, `x` over the free DOFs.
    fn times(&self, x: &[f64]) -> Vec<f64>;
    /// The CSC values of `A`'s lower triangle on `pattern`.
    fn values(&self, pattern: &Pattern) -> Cow<'_, [f64]>;
    /// The moving spring `c u uᵀ` that `A` holds, if any (`u` over the free DOFs, `c` in
    /// `A`'s units), which the preconditioner follows ([`crate::rank_update`]).
    fn moving_spring(&self) -> Option<(Vec<f64>, f64)> {
        None
    }
}

/// A matrix given by its CSC values.
struct Assembled<'a> {
    csc: &'a SymbolicSparseColMat<usize>,
    vals: &'a [f64],
}

impl Operator for Assembled<'_> {
    fn times(&self, x: &[f64]) -> Vec<f64> {
        times(self.csc, self.vals, x)
    }

    fn values(&self, _pattern: &Pattern) -> Cow<'_, [f64]> {
        Cow::Borrowed(self.vals)
    }
}

/// [`Solver::solve_operator`] on the solver's parts.
fn solve_parts(
    order: &Order,
    pattern: &Pattern,
    factor: &mut Factor,
    stats: &mut SolveStats,
    a: &dyn Operator,
    rhs: &mut [f64],
    tolerance: f64,
) -> Result<(), FemError> {
    stats.solves += 1;
    match factor.age() {
        None => {}
        Some(age) if age >= MAX_FACTOR_AGE => stats.renewals_at_age_limit += 1,
        Some(_) if factor.renewal.due() => stats.renewals_by_rule += 1,
        Some(_) => {
            let (k, converged) = iterate(factor, stats, a, rhs, tolerance, MAX_PCG_ITERATIONS);
            if converged {
                factor.renewal.record(k);
                return Ok(());
            }
            stats.renewals_after_stale_failure += 1;
        }
    }
    if factor.version != pattern.version {
        *factor = Factor::new(pattern, order, factor.parallel)?;
        stats.analyses += 1;
    }
    factor.factorize(pattern, &a.values(pattern))?;
    factor.factored_spring = a.moving_spring().map(|(u, c)| {
        stats.spring_solves += 1;
        factor.solve_term(u, c)
    });
    stats.factorizations += 1;
    let (k, converged) = iterate(factor, stats, a, rhs, tolerance, MAX_FRESH_PCG_ITERATIONS);
    factor.renewal.restart();
    factor.renewal.record(k);
    if converged {
        Ok(())
    } else {
        Err(FemError::Factorization(format!(
            "conjugate gradients on a fresh factor did not reach a relative residual of {tolerance:e} in {k} iterations"
        )))
    }
}

/// Conjugate gradients with the current factor ([`pcg`]), counted.
fn iterate(
    factor: &mut Factor,
    stats: &mut SolveStats,
    a: &dyn Operator,
    rhs: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
) -> (usize, bool) {
    if factor.follow(a.moving_spring()) {
        stats.spring_solves += 1;
    }
    let (k, converged) = pcg(factor, a, rhs, tolerance, max_iterations);
    stats.pcg_iterations += k;
    (k, converged)
}

/// The fill-reducing order of the free DOFs: nested dissection of the nodes, each
/// node's free DOFs in axis order.
fn fill_reducing_order(nodes: &[Point3<f64>], dof: &[Option<usize>], free: usize) -> Order {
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

/// The position of entry `(r, c)` in the CSC values of `pattern`.
///
/// The pattern is built from every entry that is later written, so a miss is a broken
/// invariant: it is an error, never a write into some other entry.
fn slot(pattern: &SymbolicSparseColMat<usize>, r: usize, c: usize) -> Result<usize, FemError> {
    let range = pattern.col_range(c);
    let rows = &pattern.row_idx()[range.clone()];
    rows.binary_search(&r)
        .map(|i| range.start + i)
        .map_err(|_| FemError::MissingPatternEntry { row: r, col: c })
}

/// The CSC slots of node block `(a, b)` in `pattern` (row-major, `usize::MAX` for
/// entries not stored), or the first of its entries that the pattern does not hold.
fn block_slots(
    pattern: &SymbolicSparseColMat<usize>,
    dof: &[Option<usize>],
    a: usize,
    b: usize,
) -> Result<[usize; 9], FemError> {
    let mut out = [usize::MAX; 9];
    let mut result = Ok(());
    for_block_entries(dof, a, b, |k, r, c| {
        if result.is_ok() {
            match slot(pattern, r, c) {
                Ok(s) => out[k] = s,
                Err(e) => result = Err(e),
            }
        }
    });
    result.map(|()| out)
}

/// faer's serial numeric factorization of the matrix with CSC values `vals` on
/// `pattern` (analysed by `symbolic`), rounded into `matrix`, into `values`: on the
/// calling thread, so that a factor has the same bits whatever the number of threads.
fn faer_factorize(
    symbolic: &SymbolicCholesky<usize>,
    pattern: &Pattern,
    vals: &[f64],
    matrix: &mut [f32],
    scratch: &mut MemBuffer,
    values: &mut [f32],
) -> Result<(), FemError> {
    for (m, v) in matrix.iter_mut().zip(vals) {
        *m = *v as f32;
    }
    let mat = SparseColMatRef::new(pattern.csc.as_ref(), &matrix[..]);
    symbolic
        .factorize_numeric_llt(
            values,
            mat,
            Side::Lower,
            Default::default(),
            Par::Seq,
            MemStack::new(scratch),
            Default::default(),
        )
        .map(|_| ())
        .map_err(factorization_error)
}

/// The supernodal part of an analysis (always there: [`analyse`] forces it).
fn supernodal(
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
fn analyse(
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

impl Pattern {
    /// Zeroed CSC values for the pattern.
    pub(crate) fn zero_values(&self) -> Vec<f64> {
        vec![0.0; self.csc.row_idx().len()]
    }

    /// The slots of the tissue entries, in assembly order: element entries in the
    /// order of [`visit_entries`].
    pub(crate) fn tissue_slots(&self) -> &[u32] {
        &self.slots
    }

    /// The slots of node block `(a, b)`, `a ≥ b`, of an external term (see
    /// [`Solver::ensure_blocks`]); `usize::MAX` marks entries not stored.
    ///
    /// # Panics
    /// If the block was never passed to [`Solver::ensure_blocks`].
    pub(crate) fn extra_slots(&self, a: usize, b: usize) -> [usize; 9] {
        self.extra_slots[&(a, b)]
    }

    /// The pattern of the tissue entries, with their slots.
    fn new(tets: &[Tet], dof: &[Option<usize>], free: usize) -> Result<Self, FemError> {
        let mut pairs = Vec::new();
        visit_entries(tets, dof, |_, r, c| pairs.push(Pair::new(r, c)));
        let elements = pairs.len();
        pairs.extend((0..free).map(|d| Pair::new(d, d)));
        let (csc, _) = SymbolicSparseColMat::try_new_from_indices(free, free, &pairs)
            .map_err(factorization_error)?;
        let slots = pairs[..elements]
            .iter()
            .map(|p| {
                let s = slot(&csc, p.row, p.col)?;
                u32::try_from(s).map_err(|_| too_many_entries(s))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            csc,
            slots,
            extra_slots: HashMap::default(),
            extra_pairs: 0,
            version: 0,
        })
    }

    /// Adds the entries of node blocks `blocks` (`a ≥ b`, not all held) to the pattern:
    /// merged into their columns in row order, every slot moved to its entry's new
    /// position; then gives the blocks their slots.
    fn grow(&mut self, dof: &[Option<usize>], blocks: &[(usize, usize)]) -> Result<(), FemError> {
        let mut add = Vec::new();
        for &(a, b) in blocks {
            for_block_entries(dof, a, b, |_, r, c| {
                if slot(&self.csc, r, c).is_err() {
                    add.push((c, r));
                }
            });
        }
        add.sort_unstable();
        add.dedup();
        let n = self.csc.ncols();
        let (old_ptr, old_rows) = (self.csc.col_ptr(), self.csc.row_idx());
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut rows = Vec::with_capacity(old_rows.len() + add.len());
        let mut moved = vec![0; old_rows.len()];
        let mut new = add.iter().peekable();
        col_ptr.push(0);
        for c in 0..n {
            let mut old = old_ptr[c]..old_ptr[c + 1];
            loop {
                let next_new = new.peek().filter(|(col, _)| *col == c).map(|(_, r)| *r);
                match (old.clone().next(), next_new) {
                    (Some(p), Some(r)) if r < old_rows[p] => {
                        rows.push(r);
                        new.next();
                    }
                    (None, Some(r)) => {
                        rows.push(r);
                        new.next();
                    }
                    (Some(p), _) => {
                        moved[p] = rows.len();
                        rows.push(old_rows[p]);
                        old.next();
                    }
                    (None, None) => break,
                }
            }
            col_ptr.push(rows.len());
        }
        self.csc = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, rows);
        for s in &mut self.slots {
            let m = moved[*s as usize];
            *s = u32::try_from(m).map_err(|_| too_many_entries(m))?;
        }
        for block in self.extra_slots.values_mut() {
            for s in block.iter_mut().filter(|s| **s != usize::MAX) {
                *s = moved[*s];
            }
        }
        for &(a, b) in blocks {
            let s = block_slots(&self.csc, dof, a, b)?;
            self.extra_slots.insert((a, b), s);
        }
        self.extra_pairs += blocks.len();
        self.version += 1;
        Ok(())
    }
}

impl Factor {
    /// The symbolic analysis of `pattern` in the order `order`, with storage for its
    /// factor.
    fn new(pattern: &Pattern, order: &Order, parallel: bool) -> Result<Self, FemError> {
        let symbolic = analyse(&pattern.csc, order)?;
        let n = pattern.csc.ncols();
        let subtree = SubtreeSolve::new(supernodal(&symbolic)?);
        let renewal = Renewal::new(factorization_cost(supernodal(&symbolic)?));
        if symbolic.perm().is_none() {
            return Err(FemError::Factorization(
                "the symbolic analysis has no fill-reducing order".into(),
            ));
        }
        let scratch = MemBuffer::new(
            symbolic.factorize_numeric_llt_scratch::<f32>(Par::Seq, Default::default()),
        );
        Ok(Self {
            values: vec![0.0; symbolic.len_val()],
            half: HalfValues::new(symbolic.len_val()),
            work: vec![0.0; n],
            matrix: vec![0.0; pattern.csc.row_idx().len()],
            scratch,
            subtree,
            parallel,
            symbolic,
            version: pattern.version,
            renewal,
            factored_spring: None,
            update: None,
        })
    }

    /// The numeric factorization of the matrix with CSC values `vals` on `pattern`
    /// (the one analysed), in single precision, stored in half precision.
    fn factorize(&mut self, pattern: &Pattern, vals: &[f64]) -> Result<(), FemError> {
        debug_assert_eq!(self.version, pattern.version);
        faer_factorize(
            &self.symbolic,
            pattern,
            vals,
            &mut self.matrix,
            &mut self.scratch,
            &mut self.values,
        )?;
        self.half.store(&self.values);
        Ok(())
    }

    /// Solves served since `values` was computed, the fresh solve after the
    /// factorization excluded; `None` before the first factorization's solve. Every
    /// solve on the factor is counted in its cycle ([`Renewal::solves`]): the fresh one
    /// after [`Renewal::restart`], each converged stale one after it.
    fn age(&self) -> Option<usize> {
        self.renewal.solves().checked_sub(1)
    }

    /// The term `c u uᵀ` forward-solved with the stored factor ([`SolvedTerm`]).
    fn solve_term(&mut self, u: Vec<f64>, c: f64) -> SolvedTerm {
        let mut v = vec![0.0; u.len()];
        if let (Ok(symbolic), Some(perm)) = (supernodal(&self.symbolic), self.symbolic.perm()) {
            for (w, f) in v.iter_mut().zip(perm.arrays().0) {
                *w = u[*f] as f32;
            }
            let nonzero: Vec<usize> = (0..v.len()).filter(|i| v[*i] != 0.0).collect();
            self.subtree
                .forward_sparse(symbolic, &self.half, &mut v, &nonzero);
        }
        SolvedTerm {
            d: self.half.solve_scale() * c,
            u,
            c,
            v,
        }
    }

    /// Sets the update of the next solves for the moving spring `spring` of their
    /// matrix (see [`crate::rank_update`]); returns whether that took a forward solve
    /// (the spring differs from the factored one).
    fn follow(&mut self, spring: Option<(Vec<f64>, f64)>) -> bool {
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

    /// `z ← M'⁻¹ r` with the stored factor (in half precision) and the present update
    /// for the moving spring, if any ([`crate::rank_update`]): permuted into the
    /// analysis's order (the fill-reducing order with faer's postorder of the
    /// elimination tree), solved forward and backward on two subtrees at once
    /// ([`SubtreeSolve`]) with the update between, permuted back and scaled.
    /// Returns `r · z`, summed in index order from `−0` (as `Iterator::sum`), in the
    /// pass that writes `z`.
    fn precondition(&mut self, r: &[f64], z: &mut [f64]) -> f64 {
        // Factor::new accepts only supernodal analyses with an order (else: no
        // preconditioner).
        let (Ok(symbolic), Some(perm)) = (supernodal(&self.symbolic), self.symbolic.perm()) else {
            z.copy_from_slice(r);
            return r.iter().map(|r| r * r).sum();
        };
        let (fwd, inv) = perm.arrays();
        for (w, f) in self.work.iter_mut().zip(fwd) {
            *w = r[*f] as f32;
        }
        self.subtree
            .forward(symbolic, &self.half, &mut self.work, self.parallel);
        if let Some(update) = &self.update {
            update.apply(&mut self.work);
        }
        self.subtree
            .backward(symbolic, &self.half, &mut self.work, self.parallel);
        let scale = self.half.solve_scale();
        let mut rz = -0.0;
        for ((z, i), r) in z.iter_mut().zip(inv).zip(r) {
            *z = f64::from(self.work[*i]) * scale;
            rz += r * *z;
        }
        rz
    }
}

/// `A x` for the symmetric matrix whose lower triangle has CSC values `vals` on
/// `pattern` (each column's first entry is its diagonal: the pattern holds the whole
/// diagonal and its rows are sorted).
///
/// The columns split where half the entries are behind (on two threads when the rayon
/// pool has them): the first part's products go into a whole-length buffer, the second
/// part's (rows from the split on) into one of its own, added in order: the same sums
/// whatever the number of threads.
fn times(pattern: &SymbolicSparseColMat<usize>, vals: &[f64], x: &[f64]) -> Vec<f64> {
    let cols = pattern.col_ptr();
    let n = x.len();
    let split = cols[..n].partition_point(|&c| c < cols[n] / 2);
    let (mut y, upper) = rayon::join(
        || times_columns(pattern, vals, x, 0..split),
        || times_columns(pattern, vals, x, split..n),
    );
    for (a, b) in y[split..].iter_mut().zip(&upper) {
        *a += b;
    }
    y
}

/// The products of the columns `range` of [`times`], indexed from `range.start` (a
/// column's entries lie on and below its diagonal).
fn times_columns(
    pattern: &SymbolicSparseColMat<usize>,
    vals: &[f64],
    x: &[f64],
    range: std::ops::Range<usize>,
) -> Vec<f64> {
    let offset = range.start;
    let mut y = vec![0.0; x.len() - offset];
    let (cols, rows) = (pattern.col_ptr(), pattern.row_idx());
    for j in range {
        let (start, end) = (cols[j], cols[j + 1]);
        debug_assert_eq!(rows[start], j);
        let xj = x[j];
        let mut yj = vals[start] * xj;
        for (&i, &v) in rows[start + 1..end].iter().zip(&vals[start + 1..end]) {
            y[i - offset] += v * xj;
            yj += v * x[i];
        }
        y[j - offset] += yj;
    }
    y
}

/// Preconditioned conjugate gradients for `A y = rhs` from the factor's solution,
/// preconditioned by the factor, for at most `max_iterations`. Returns the iterations
/// and whether they reached the relative residual `tolerance`; only then does `rhs`
/// hold `y` (else it is unchanged).
fn pcg(
    factor: &mut Factor,
    a: &dyn Operator,
    rhs: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
) -> (usize, bool) {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let b = rhs.to_vec();
    let norm_b = dot(&b, &b).sqrt();
    if norm_b == 0.0 {
        rhs.iter_mut().for_each(|v| *v = 0.0);
        return (0, true);
    }
    let tol = tolerance * norm_b;
    // `|r|²` here and `r · z` in the preconditioner are summed as `dot` sums (in index
    // order, from −0), in the passes that write their terms.
    let mut x = vec![0.0; b.len()];
    factor.precondition(&b, &mut x);
    let ax = a.times(&x);
    let mut r = vec![0.0; b.len()];
    let mut rr = -0.0;
    for ((r, b), ax) in r.iter_mut().zip(&b).zip(&ax) {
        *r = b - ax;
        rr += *r * *r;
    }
    if rr.sqrt() <= tol {
        // The first preconditioned guess is close enough: no direction to search.
        return finish(rhs, &x, 0);
    }
    let mut z = vec![0.0; r.len()];
    let mut rz = factor.precondition(&r, &mut z);
    let mut p = z.clone();
    let mut iterations = 0;
    while iterations < max_iterations {
        iterations += 1;
        let ap = a.times(&p);
        let pap = dot(&p, &ap);
        if !(pap > 0.0 && pap.is_finite()) {
            return (iterations, false);
        }
        let alpha = rz / pap;
        for i in 0..x.len() {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        // `|r|²` in a pass of its own: summed in the update loop, it would keep the
        // updates from vector instructions.
        if dot(&r, &r).sqrt() <= tol {
            return finish(rhs, &x, iterations);
        }
        let rz_next = factor.precondition(&r, &mut z);
        let beta = rz_next / rz;
        rz = rz_next;
        for i in 0..p.len() {
            p[i] = z[i] + beta * p[i];
        }
    }
    (iterations, false)
}

/// The end of a converged [`pcg`] run after `iterations`: `rhs ← x` if `x` is finite.
fn finish(rhs: &mut [f64], x: &[f64], iterations: usize) -> (usize, bool) {
    let finite = x.iter().all(|v| v.is_finite());
    if finite {
        rhs.copy_from_slice(x);
    }
    (iterations, finite)
}

/// Calls `f(k, row, col)` for the lower-triangle free entries of node block `(a, b)`,
/// `k = 3 i + j` being the entry's index in the row-major 3×3 block.
pub(crate) fn for_block_entries(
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

/// Calls `f(local, row, col)` for every lower-triangle stiffness entry between free
/// DOFs, in the fixed order in which the tissue fills the matrix: element by element,
/// node blocks `(a, b)` with `a ≥ b` in element order, entries as in
/// [`for_block_entries`]; `local = 12 (3 a' + i) + 3 b' + j` is the entry's index in the
/// element's row-major 12 × 12 matrix (`a'`, `b'` the nodes' places in the element).
pub(crate) fn visit_entries(
    tets: &[Tet],
    dof: &[Option<usize>],
    mut f: impl FnMut(usize, usize, usize),
) {
    for t in tets {
        for (la, &a) in t.nodes.iter().enumerate() {
            for (lb, &b) in t.nodes.iter().enumerate() {
                if a >= b {
                    for_block_entries(dof, a, b, |k, r, c| {
                        f(12 * (3 * la + k / 3) + 3 * lb + k % 3, r, c)
                    });
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// Looking up an entry that the pattern does not hold is an error naming it; it
    /// does not fall back to the first entry of the column.
    #[test]
    fn missing_pattern_entry_is_an_error_not_a_write_into_entry_zero() {
        let pairs = [(0, 0), (2, 0), (1, 1), (2, 2)].map(|(r, c)| Pair::new(r, c));
        let (pattern, _) = SymbolicSparseColMat::try_new_from_indices(3, 3, &pairs).unwrap();
        assert_eq!(slot(&pattern, 0, 0), Ok(0));
        assert_eq!(slot(&pattern, 2, 0), Ok(1));
        assert_eq!(slot(&pattern, 2, 2), Ok(3));
        let missing = FemError::MissingPatternEntry { row: 1, col: 0 };
        assert_eq!(slot(&pattern, 1, 0), Err(missing.clone()));
        // A node block with such an entry has no slots either.
        let dof = [Some(0), Some(1), Some(2)];
        assert_eq!(block_slots(&pattern, &dof, 0, 0), Err(missing));
        // Entries on fixed DOFs are not looked up.
        let dof = [Some(0), None, Some(2)];
        assert_eq!(
            block_slots(&pattern, &dof, 0, 0),
            Ok([
                0,
                usize::MAX,
                usize::MAX,
                usize::MAX,
                usize::MAX,
                usize::MAX,
                1,
                usize::MAX,
                3
            ])
        );
    }

    /// With a stale factor, the preconditioned solve of a changed matrix agrees with a
    /// fresh factorization of it to the tolerance, and the factor ages until it is
    /// computed anew.
    #[test]
    fn conjugate_gradients_on_a_stale_factor_match_a_fresh_factorization() {
        let (t, mut solver, b) = three_cell_solver();
        let vals0 = t.system_matrix(1.0, 4e-4).unwrap().val().to_vec();
        let mut y = b.clone();
        solver.solve(&vals0, &mut y, PCG_TOLERANCE).unwrap();
        assert_eq!(solver.factor.age(), Some(0));
        // A changed matrix: the stiffness weighted 30 % more.
        let vals1 = t.system_matrix(1.0, 5.2e-4).unwrap().val().to_vec();
        let mut pcg = b.clone();
        solver.solve(&vals1, &mut pcg, PCG_TOLERANCE).unwrap();
        assert_eq!(solver.factor.age(), Some(1), "served by the stale factor");
        let (_, mut fresh, _) = three_cell_solver();
        let mut direct = b.clone();
        fresh.solve(&vals1, &mut direct, PCG_TOLERANCE).unwrap();
        assert_close(&pcg, &direct, 1e-7);
        for _ in 1..MAX_FACTOR_AGE {
            solver.solve(&vals1, &mut b.clone(), PCG_TOLERANCE).unwrap();
        }
        assert_eq!(solver.factor.age(), Some(MAX_FACTOR_AGE));
        solver.solve(&vals1, &mut b.clone(), PCG_TOLERANCE).unwrap();
        assert_eq!(solver.factor.age(), Some(0), "computed anew");
        let stats = solver.stats();
        assert_eq!(
            (stats.solves, stats.factorizations),
            (MAX_FACTOR_AGE + 2, 2)
        );
        assert_eq!(renewals(&stats), (0, 1, 0));
        assert!(stats.pcg_iterations >= MAX_FACTOR_AGE);
    }

    /// A factor whose solves grow dearer is renewed by the renewal rule
    /// ([`crate::renewal`]) long before [`MAX_FACTOR_AGE`]: the matrix drifts further
    /// from the factored one at every solve (its stiffness weighted 3 % more each
    /// time), and the cycle ends once a solve costs more than the cycle's mean.
    #[test]
    fn a_factor_whose_solves_grow_dearer_is_renewed_early() {
        let (t, mut solver, b) = three_cell_solver();
        // (age before the solve, whether the rule held the factor due) per renewal.
        let mut renewals = Vec::new();
        for k in 0..40 {
            let weight = 4e-4 * 1.03f64.powi(k);
            let vals = t.system_matrix(1.0, weight).unwrap().val().to_vec();
            let (age, due) = (solver.factor.age(), solver.factor.renewal.due());
            solver
                .solve(&vals, &mut b.clone(), STEP_PCG_TOLERANCE)
                .unwrap();
            if k > 0 && solver.factor.age() == Some(0) {
                renewals.push((age.unwrap(), due));
            }
        }
        // Renewed by the rule (not by a solve that failed on the stale factor), and
        // long before the age limit.
        assert!(!renewals.is_empty());
        assert!(
            renewals
                .iter()
                .all(|(age, due)| *due && *age < MAX_FACTOR_AGE / 4),
            "renewals {renewals:?}"
        );
        let stats = solver.stats();
        assert_eq!(stats.factorizations, 1 + renewals.len());
        assert_eq!(self::renewals(&stats), (renewals.len(), 0, 0));
    }

    /// A solve on a factor of a matrix far from the present one does not converge
    /// within [`MAX_PCG_ITERATIONS`]; it is counted as such, and the factor renewed for
    /// the same solve.
    #[test]
    fn a_stale_solve_that_does_not_converge_is_counted_and_renews_the_factor() {
        let (t, mut solver, b) = three_cell_solver();
        let soft = t.system_matrix(1.0, 4e-4).unwrap().val().to_vec();
        solver
            .solve(&soft, &mut b.clone(), STEP_PCG_TOLERANCE)
            .unwrap();
        // The stiffness weighted a thousand times more: far from the factored matrix.
        let stiff = t.system_matrix(1.0, 0.4).unwrap().val().to_vec();
        let mut y = b.clone();
        solver.solve(&stiff, &mut y, STEP_PCG_TOLERANCE).unwrap();
        let stats = solver.stats();
        assert_eq!(solver.factor.age(), Some(0), "renewed");
        assert_eq!(stats.factorizations, 2);
        assert_eq!(renewals(&stats), (0, 0, 1));
        assert!(stats.pcg_iterations > MAX_PCG_ITERATIONS, "{stats:?}");
        let (_, mut fresh, _) = three_cell_solver();
        let mut direct = b.clone();
        fresh
            .solve(&stiff, &mut direct, STEP_PCG_TOLERANCE)
            .unwrap();
        assert_close(&y, &direct, 1e-4);
    }

    /// The factorization's estimated cost ([`crate::renewal::factorization_cost`]) grows
    /// with the mesh and, at 6 and 12 cells, is the fitted one.
    #[test]
    fn the_estimated_factorization_cost_grows_with_the_mesh() {
        let costs: Vec<f64> = [6, 8, 12]
            .iter()
            .map(|&cells| {
                let t = crate::Tissue::paper_cube(cells, crate::Material::default()).unwrap();
                let (tets, dof) = t.solver_parts();
                let n = t.free_dofs();
                let solver = Solver::new(&t.mesh().nodes, &tets, &dof, n, true).unwrap();
                factorization_cost(supernodal(&solver.factor.symbolic).unwrap())
            })
            .collect();
        assert!(costs.windows(2).all(|w| w[0] < w[1]), "{costs:?}");
        assert!((14.0..18.0).contains(&costs[0]), "{costs:?}");
        assert!((28.0..34.0).contains(&costs[2]), "{costs:?}");
    }

    /// A matrix given by its values plus a spring `c u uᵀ`, named or not.
    struct WithSpring<'a> {
        base: Assembled<'a>,
        u: Vec<f64>,
        c: f64,
        named: bool,
    }

    impl Operator for WithSpring<'_> {
        fn times(&self, x: &[f64]) -> Vec<f64> {
            let ux: f64 = self.u.iter().zip(x).map(|(a, b)| a * b).sum();
            let mut y = self.base.times(x);
            for (y, u) in y.iter_mut().zip(&self.u) {
                *y += self.c * u * ux;
            }
            y
        }

        fn values(&self, _pattern: &Pattern) -> Cow<'_, [f64]> {
            let mut vals = self.base.vals.to_vec();
            for (c, uc) in self.u.iter().enumerate().filter(|(_, u)| **u != 0.0) {
                for (r, ur) in self
                    .u
                    .iter()
                    .enumerate()
                    .filter(|(r, u)| **u != 0.0 && *r >= c)
                {
                    vals[slot(self.base.csc, r, c).unwrap()] += self.c * ur * uc;
                }
            }
            Cow::Owned(vals)
        }

        fn moving_spring(&self) -> Option<(Vec<f64>, f64)> {
            self.named.then(|| (self.u.clone(), self.c))
        }
    }

    /// A stiff spring (8 kg against node masses of 0.04 kg) that moves between two
    /// elements far apart after the factorization: when the solver is told of it, the
    /// stale factor with the Woodbury update solves the moved system in at most two
    /// iterations where it took more without, and the solution is the fresh factor's.
    #[test]
    fn a_named_moving_spring_is_followed_by_the_stale_factor() {
        use crate::{Material, Tissue};
        let t = Tissue::paper_cube(3, Material::default()).unwrap();
        let a = t.system_matrix(1.0, 4e-4).unwrap();
        let n = a.ncols();
        let (tets, dof) = t.solver_parts();
        let spring_on = |e: usize, weights: [f64; 4]| {
            let dir = Vector3::new(0.2, 0.3, 0.93).normalize();
            let mut u = vec![0.0; n];
            for (node, w) in tets[e].nodes.iter().zip(weights) {
                for i in 0..3 {
                    if let Some(d) = dof[3 * node + i] {
                        u[d] += w * dir[i];
                    }
                }
            }
            u
        };
        let last = tets.len() - 1;
        let (u0, u1) = (
            spring_on(last, [0.25; 4]),
            spring_on(last - 40, [0.1, 0.2, 0.3, 0.4]),
        );
        let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        let csc = Solver::new(&t.mesh().nodes, &tets, &dof, n, false)
            .unwrap()
            .pattern
            .csc
            .clone();
        assert_eq!(csc.row_idx(), a.symbolic().row_idx());
        let mut iterations = Vec::new();
        let mut solutions = Vec::new();
        for named in [true, false] {
            let base = || Assembled {
                csc: &csc,
                vals: a.val(),
            };
            let mut solver = Solver::new(&t.mesh().nodes, &tets, &dof, n, false).unwrap();
            let first = WithSpring {
                base: base(),
                u: u0.clone(),
                c: 8.0,
                named,
            };
            solver
                .solve_operator(&first, &mut b.clone(), STEP_PCG_TOLERANCE)
                .unwrap();
            let moved = WithSpring {
                base: base(),
                u: u1.clone(),
                c: 8.0,
                named,
            };
            let before = solver.stats();
            let mut y = b.clone();
            solver
                .solve_operator(&moved, &mut y, STEP_PCG_TOLERANCE)
                .unwrap();
            let after = solver.stats();
            assert_eq!(after.factorizations, 1, "served by the stale factor");
            assert_eq!(
                after.spring_solves - before.spring_solves,
                usize::from(named)
            );
            iterations.push(after.pcg_iterations - before.pcg_iterations);
            solutions.push(y);
        }
        assert!(iterations[0] <= 2, "{iterations:?}");
        assert!(iterations[1] > iterations[0] + 1, "{iterations:?}");
        let mut fresh = Solver::new(&t.mesh().nodes, &tets, &dof, n, false).unwrap();
        let mut direct = b.clone();
        let moved = WithSpring {
            base: Assembled {
                csc: &csc,
                vals: a.val(),
            },
            u: u1,
            c: 8.0,
            named: false,
        };
        let vals = moved.values(&fresh.pattern).to_vec();
        fresh.solve(&vals, &mut direct, 1e-12).unwrap();
        for y in &solutions {
            assert_close(y, &direct, 1e-4);
        }
    }

    /// The preconditioner's solve on two subtrees at once agrees with faer's serial
    /// supernodal solve (the same factor, as stored in half precision) to
    /// single-precision rounding, on a pattern that splits evenly and on one grown by a
    /// coupling of two far nodes, and `A y = b` holds to the half-precision factor's
    /// accuracy (a relative residual of 7.4·10⁻⁴ on the first).
    #[test]
    fn subtree_solve_matches_the_serial_supernodal_solve() {
        use faer::sparse::linalg::cholesky::LltRef;
        let (t, dof, n, mut solver) = six_cell_solver();
        let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        let check = |solver: &mut Solver, vals: &[f64]| {
            let [a, bb, top] = solver.factor.subtree.group_sizes();
            assert!(a > 0 && bb > 0, "groups {a} / {bb} / {top}");
            assert!(a.min(bb) * 3 > a.max(bb), "balanced: {a} / {bb}");
            let mut split = vec![0.0; n];
            solver.factor.precondition(&b, &mut split);
            // The two subtrees one after the other: the same, bit for bit.
            solver.factor.parallel = false;
            let mut one_thread = vec![0.0; n];
            solver.factor.precondition(&b, &mut one_thread);
            solver.factor.parallel = true;
            assert_eq!(one_thread, split);
            let f = &mut solver.factor;
            // faer's serial solve with the factor as stored: rounded to half precision.
            let unscale = (1.0 / f.half.solve_scale().sqrt()) as f32;
            let stored: Vec<f32> = f
                .half
                .values()
                .iter()
                .map(|h| crate::half::from_half(*h) * unscale)
                .collect();
            let mut serial: Vec<f32> = b.iter().map(|v| *v as f32).collect();
            let mut scratch = MemBuffer::new(f.symbolic.solve_in_place_scratch::<f32>(1, Par::Seq));
            LltRef::new(&f.symbolic, &stored).solve_in_place_with_conj(
                faer::Conj::No,
                faer::MatMut::from_column_major_slice_mut(&mut serial, n, 1),
                Par::Seq,
                MemStack::new(&mut scratch),
            );
            let serial: Vec<f64> = serial.iter().map(|v| f64::from(*v)).collect();
            assert_close(&split, &serial, 1e-5);
            let ay = times(&solver.pattern.csc, vals, &split);
            let res = ay.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>();
            let norm = b.iter().map(|y| y * y).sum::<f64>();
            assert!(
                (res / norm).sqrt() < 2e-3,
                "residual {}",
                (res / norm).sqrt()
            );
            // A right-hand side nonzero in four columns (in both subtrees and the top):
            // the forward solve on their supernodes and those supernodes' ancestors
            // alone agrees with the whole forward solve, which leaves the other columns
            // zero.
            let f = &mut solver.factor;
            let symbolic = supernodal(&f.symbolic).unwrap();
            let (col_b, col_top) = f.subtree.group_columns();
            let cols = [1, col_b + 2, col_top + 1, n - 1];
            let mut full = vec![0.0f32; n];
            for (k, c) in cols.iter().enumerate() {
                full[*c] = 1.0 + k as f32;
            }
            let mut sparse = full.clone();
            f.subtree.forward(symbolic, &f.half, &mut full, true);
            f.subtree
                .forward_sparse(symbolic, &f.half, &mut sparse, &cols);
            let support = |x: &[f32]| x.iter().filter(|v| **v != 0.0).count();
            assert_eq!(support(&sparse), support(&full));
            assert!(support(&full) < n / 2, "{} of {n}", support(&full));
            let wide = |x: &[f32]| x.iter().map(|v| f64::from(*v)).collect::<Vec<_>>();
            assert_close(&wide(&sparse), &wide(&full), 1e-6);
        };
        let a = t.system_matrix(1.0, 4e-4).unwrap();
        solver.factor.factorize(&solver.pattern, a.val()).unwrap();
        check(&mut solver, a.val());
        let (pair, vals) = grow_across_the_top(&t, &dof, &mut solver, &a);
        solver.factor.factorize(&solver.pattern, &vals).unwrap();
        check(&mut solver, &vals);
        // The node on the far side became an ancestor of the near one: it joined the
        // top, and the near one stayed in the first group.
        let inv = solver.factor.symbolic.perm().unwrap().arrays().1;
        let column = |node: usize| inv[dof[3 * node].unwrap()];
        let (col_b, col_top) = solver.factor.subtree.group_columns();
        assert!(column(pair.0) >= col_top, "{} < {col_top}", column(pair.0));
        assert!(column(pair.1) < col_b);
    }

    /// The 3-cell cube, a solver of its free DOFs (subtrees on two threads) and a
    /// right-hand side over them.
    fn three_cell_solver() -> (crate::Tissue, Solver, Vec<f64>) {
        let t = crate::Tissue::paper_cube(3, crate::Material::default()).unwrap();
        let (tets, dof) = t.solver_parts();
        let n = t.free_dofs();
        let solver = Solver::new(&t.mesh().nodes, &tets, &dof, n, true).unwrap();
        let b = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        (t, solver, b)
    }

    /// The renewals counted in `stats`: by the rule, at the age limit, after a stale
    /// solve that did not converge.
    fn renewals(stats: &SolveStats) -> (usize, usize, usize) {
        (
            stats.renewals_by_rule,
            stats.renewals_at_age_limit,
            stats.renewals_after_stale_failure,
        )
    }

    /// The 6-cell cube, its DOF numbering (global DOF → free index), its free DOF count
    /// and its solver (subtrees on two threads).
    fn six_cell_solver() -> (crate::Tissue, Vec<Option<usize>>, usize, Solver) {
        let t = crate::Tissue::paper_cube(6, crate::Material::default()).unwrap();
        let (tets, dof) = t.solver_parts();
        let n = t.free_dofs();
        let solver = Solver::new(&t.mesh().nodes, &tets, &dof, n, true).unwrap();
        (t, dof, n, solver)
    }

    /// Couples two far free nodes on either side of the top separator (z = 0.1 and
    /// 0 m), which grows the pattern, gives the solver a factor of the grown pattern,
    /// and returns the pair and `a`'s values on the grown pattern (the coupling's
    /// entries zero).
    fn grow_across_the_top(
        t: &crate::Tissue,
        dof: &[Option<usize>],
        solver: &mut Solver,
        a: &faer::sparse::SparseColMat<usize, f64>,
    ) -> ((usize, usize), Vec<f64>) {
        let nodes = &t.mesh().nodes;
        let far = |z: f64| {
            (0..nodes.len())
                .find(|&i| {
                    (nodes[i] - Point3::new(0.05, 0.1, z)).norm() < 1e-9 && dof[3 * i].is_some()
                })
                .unwrap()
        };
        let pair = (far(0.1), far(0.0));
        solver.ensure_blocks(dof, [pair].into_iter()).unwrap();
        solver.factor = Factor::new(&solver.pattern, &solver.order, true).unwrap();
        let mut vals = solver.slots().zero_values();
        for c in 0..a.ncols() {
            for k in a.symbolic().col_range(c) {
                let r = a.symbolic().row_idx()[k];
                vals[slot(&solver.pattern.csc, r, c).unwrap()] = a.val()[k];
            }
        }
        (pair, vals)
    }

    fn assert_close(got: &[f64], want: &[f64], rel: f64) {
        let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < rel * scale, "{g} vs {w}");
        }
    }

    /// A pattern grown in place by node pairs that no element couples: every tissue and
    /// external slot still points at its own entry, the pattern equals one built with
    /// those pairs from the start, and the solve of a matrix using the new entries,
    /// preconditioned by the factor of the smaller pattern, matches a fresh
    /// factorization; the grown pattern is analysed at the next factorization.
    #[test]
    fn pattern_grown_in_place_keeps_its_slots_and_its_stale_factor_serves() {
        use crate::{Material, Tissue};
        let t = Tissue::paper_cube(3, Material::default()).unwrap();
        let (tets, dof) = t.solver_parts();
        let nodes = &t.mesh().nodes;
        let n = t.free_dofs();
        let mut solver = Solver::new(nodes, &tets, &dof, n, true).unwrap();
        let a = t.system_matrix(1.0, 4e-4).unwrap();
        let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        solver
            .solve(a.val(), &mut b.clone(), PCG_TOLERANCE)
            .unwrap();
        // Opposite corners of the cube (63 and 0 is fixed; 63 and 4 are free) and a
        // block the elements already hold.
        let (far, near) = ((63, 4), (5, 4));
        assert!(block_slots(solver.pattern(), &dof, far.0, far.1).is_err());
        assert!(solver
            .ensure_blocks(&dof, [near].into_iter())
            .unwrap()
            .is_none());
        let before = solver.slots().extra_slots(near.0, near.1);
        assert!(solver
            .ensure_blocks(&dof, [far, near].into_iter())
            .unwrap()
            .is_some());
        assert_eq!(solver.stats().pattern_growths, 1);
        let p = solver.pattern();
        let mut want = Vec::new();
        visit_entries(&tets, &dof, |_, r, c| want.push((r, c)));
        assert_eq!(solver.slots().tissue_slots().len(), want.len());
        for (&k, &(r, c)) in solver.slots().tissue_slots().iter().zip(&want) {
            let k = k as usize;
            assert!(p.col_range(c).contains(&k) && p.row_idx()[k] == r);
        }
        for (a, b) in [far, near] {
            let got = solver.slots().extra_slots(a, b);
            assert_eq!(got, block_slots(p, &dof, a, b).unwrap());
            for_block_entries(&dof, a, b, |k, r, c| {
                assert!(p.col_range(c).contains(&got[k]) && p.row_idx()[got[k]] == r);
            });
        }
        assert_ne!(
            before,
            solver.slots().extra_slots(near.0, near.1),
            "moved along"
        );
        // The same pattern as one built with the pair from the start.
        let mut pairs: Vec<_> = want.iter().map(|&(r, c)| Pair::new(r, c)).collect();
        pairs.extend((0..n).map(|d| Pair::new(d, d)));
        for_block_entries(&dof, far.0, far.1, |_, r, c| pairs.push(Pair::new(r, c)));
        let (direct, _) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).unwrap();
        assert_eq!(p.col_ptr(), direct.col_ptr());
        assert_eq!(p.row_idx(), direct.row_idx());
        // A matrix that couples the far pair: the tissue's values moved to the grown
        // pattern plus a small symmetric block between the two nodes.
        let mut vals = solver.slots().zero_values();
        let old = Solver::new(nodes, &tets, &dof, n, true).unwrap();
        for (k, s) in old.slots().tissue_slots().iter().enumerate() {
            vals[solver.slots().tissue_slots()[k] as usize] = a.val()[*s as usize];
        }
        let diag = a.val()[slot(old.pattern(), 0, 0).unwrap()];
        for s in solver
            .slots()
            .extra_slots(far.0, far.1)
            .into_iter()
            .filter(|s| *s != usize::MAX)
        {
            vals[s] += 0.05 * diag;
        }
        let mut y = b.clone();
        solver.solve(&vals, &mut y, PCG_TOLERANCE).unwrap();
        assert_eq!(
            solver.factor.age(),
            Some(1),
            "served by the smaller pattern's factor"
        );
        assert_eq!(solver.stats().analyses, 1);
        let mut fresh = Solver::new(nodes, &tets, &dof, n, true).unwrap();
        fresh.ensure_blocks(&dof, [far].into_iter()).unwrap();
        let mut direct = b.clone();
        fresh.solve(&vals, &mut direct, PCG_TOLERANCE).unwrap();
        assert_close(&y, &direct, 1e-7);
        // Aged out: the grown pattern is analysed and factorized.
        for _ in 1..MAX_FACTOR_AGE {
            solver.solve(&vals, &mut b.clone(), PCG_TOLERANCE).unwrap();
        }
        let mut last = b.clone();
        solver.solve(&vals, &mut last, PCG_TOLERANCE).unwrap();
        assert_eq!(solver.stats().analyses, 2);
        assert_close(&last, &direct, 1e-12);
    }
}
