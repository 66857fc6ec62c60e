//! What the solves of a tissue took, counted over all solves.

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
