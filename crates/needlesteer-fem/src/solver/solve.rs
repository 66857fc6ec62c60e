//! The tissue's sparse solver: when the factor serves, when it is renewed, and the
//! system matrix as an operator.

use super::factor::{fill_reducing_order, Factor, Order};
use super::pattern::{block_slots, Pattern};
use super::pcg::pcg;
use super::stats::SolveStats;
use crate::element::Tet;
use crate::FemError;
use faer::sparse::SymbolicSparseColMat;
use nalgebra::Point3;
use std::borrow::Cow;

/// The tissue's sparse system: the fill-reducing order, the pattern and the factor.
pub(crate) struct Solver {
    /// The fill-reducing DOF order.
    pub(super) order: Order,
    /// The current pattern and its slots.
    pub(super) pattern: Pattern,
    /// The last numeric factor, with the analysis of the pattern it was computed on.
    pub(super) factor: Factor,
    /// What the solves so far took.
    pub(super) stats: SolveStats,
}

/// Most solves one numeric factorization serves as the preconditioner of conjugate
/// gradients before it is computed anew; it is renewed sooner when the solves on it
/// cost more than their mean, the factorization's cost included ([`crate::solver::renewal`]).
/// In the Figure 8 bench a factor serves 39 solves on average at 8 cells and 31 at 16.
pub const MAX_FACTOR_AGE: usize = 100;

/// Most preconditioned conjugate-gradient iterations before a solve falls back to a
/// fresh factorization. When the needle's bending couples a new vertex, the external
/// stiffness gains blocks that the old factor lacks, and the solves on it took 6 to 11
/// iterations where the others took 1 to 5 (Figure 8 bench, 8 to 16 cells, factors
/// renewed at 20 solves). At 6, such a solve stops and factorizes anew: 6 % (8 cells)
/// to 8 % (16 cells) fewer iterations per step, for one more factorization per trial.
pub const MAX_PCG_ITERATIONS: usize = 6;

/// Most conjugate-gradient iterations on a fresh factorization (one in the Figure 8
/// trial at 12 cells, to the time step's tolerance); past them the solve is an error.
pub const MAX_FRESH_PCG_ITERATIONS: usize = 100;

/// Relative residual `‖b − A y‖ / ‖b‖` at which conjugate gradients stop in a static
/// solve.
pub const PCG_TOLERANCE: f64 = 1e-10;

/// Relative residual at which conjugate gradients stop in a time step (the unknown is
/// the step's velocity change `Δv`). The Figure 8 and Figure 1 trials' target
/// displacements and open-loop final errors at 10⁻⁵ agree with those at 10⁻⁸ to
/// 1.5·10⁻⁶ of their values on 8 and 12 cells, the closed-loop final errors to
/// 1.5·10⁻⁶ but for Figure 1 on 8 cells, 0.52010 against 0.52030 mm (the controller's
/// decisions amplify the difference); 27 % (8 cells) and 29 % (12 cells) fewer
/// iterations. A looser 10⁻⁴ saved at most 8 % of the wall time.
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

    /// Whether the time steps run on the rayon pool's threads ([`crate::parallel`]):
    /// faer's factorization, and the caller's element pass and products.
    pub(crate) fn parallel(&self) -> bool {
        self.factor.parallel
    }

    /// Runs the time steps on the pool's threads or not, from now on.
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
    /// `A`'s units), which the preconditioner follows ([`crate::solver::rank_update`]).
    fn moving_spring(&self) -> Option<(Vec<f64>, f64)> {
        None
    }
}

/// A matrix given by its CSC values.
pub(super) struct Assembled<'a> {
    pub(super) csc: &'a SymbolicSparseColMat<usize>,
    pub(super) vals: &'a [f64],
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

#[cfg(test)]
mod tests {
    use super::super::factor::supernodal;
    use super::super::pattern::{for_block_entries, slot, visit_entries};
    use super::super::renewal::factorization_cost;
    use super::*;
    use faer::sparse::Pair;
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
    /// ([`crate::solver::renewal`]) long before [`MAX_FACTOR_AGE`]: the matrix drifts further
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
        // The stale run's iterations are counted; the fresh factor's first guess may
        // already be within the tolerance.
        assert!(stats.pcg_iterations >= MAX_PCG_ITERATIONS, "{stats:?}");
        let (_, mut fresh, _) = three_cell_solver();
        let mut direct = b.clone();
        fresh
            .solve(&stiff, &mut direct, STEP_PCG_TOLERANCE)
            .unwrap();
        assert_close(&y, &direct, 1e-4);
    }

    /// The factorization's estimated cost ([`super::renewal::factorization_cost`]) grows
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

    /// The preconditioner is the inverse of the factored matrix to single precision:
    /// `A M⁻¹ b = b` to a relative residual below 10⁻⁴, on the 6-cell cube's pattern and
    /// on one grown by a coupling of two far nodes; the factorization on the rayon
    /// pool's threads agrees with the one on the calling thread to single-precision
    /// rounding; a matrix that is not positive definite is an error, and the next
    /// factorization serves again.
    #[test]
    fn the_preconditioner_inverts_the_factored_matrix() {
        let (t, dof, n, mut solver) = six_cell_solver();
        let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        let check = |solver: &mut Solver, vals: &[f64]| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(2)
                .build()
                .unwrap();
            let mut z = vec![0.0; n];
            let mut z_seq = vec![0.0; n];
            for (parallel, z) in [(true, &mut z), (false, &mut z_seq)] {
                solver.factor.parallel = parallel;
                pool.install(|| solver.factor.factorize(&solver.pattern, vals))
                    .unwrap();
                solver.factor.precondition(&b, z);
            }
            assert_close(&z, &z_seq, 1e-5);
            let az = times(&solver.pattern.csc, vals, &z);
            let res = az.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>();
            let norm = b.iter().map(|y| y * y).sum::<f64>();
            assert!(
                (res / norm).sqrt() < 1e-4,
                "residual {}",
                (res / norm).sqrt()
            );
        };
        let a = t.system_matrix(1.0, 4e-4).unwrap();
        check(&mut solver, a.val());
        let (_, mut vals) = grow_across_the_top(&t, &dof, &mut solver, &a);
        check(&mut solver, &vals);
        let diagonal = solver.pattern.csc.col_ptr()[n / 2];
        let kept = vals[diagonal];
        vals[diagonal] = -1.0;
        assert!(solver.factor.factorize(&solver.pattern, &vals).is_err());
        vals[diagonal] = kept;
        check(&mut solver, &vals);
    }

    /// The 3-cell cube, a solver of its free DOFs (parallel) and a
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
    /// and its solver (parallel).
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
