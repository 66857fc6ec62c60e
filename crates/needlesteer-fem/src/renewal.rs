//! When the preconditioner's factor is computed anew: the renewal rule.
//!
//! A numeric factorization serves the solves after it as the preconditioner of
//! conjugate gradients ([`crate::solver`]), and they take more iterations as the
//! matrix moves away from the factored one. Measured in conjugate-gradient
//! iterations, a factorization costs `F` and the `j`-th solve on it costs
//! `c_j = k_j + 1` (its `k_j` iterations and the first preconditioned guess), so a
//! factor that serves `a` solves costs, per solve,
//!
//! ```text
//! g(a) = (F + c_1 + … + c_a) / a.
//! ```
//!
//! While the costs grow with the factor's age, `g` falls as long as the solves cost
//! less than the mean so far and rises after: its least value is where `c_a` first
//! exceeds `g(a)` (the replacement rule of renewal theory). The factor is computed anew
//! before the next solve once the last solve cost more than the mean of the factor's
//! cycle, or once it is [`crate::solver::MAX_FACTOR_AGE`] solves old. The rule reads
//! iteration counts only, so its choices, like the iterations themselves, are the
//! same whatever the number of threads.
//!
//! `F` is estimated from the analysis: with `w` columns and `m` rows (the diagonal
//! block's and those below) per supernode, the factorization's multiply-adds
//! `W = Σ (w m² − ⅔ w³)` and one triangular solve's entries `E = Σ (w m − w²/2)`,
//!
//! ```text
//! F = 9.4 + 0.05 W / E   (iterations),
//! ```
//!
//! fitted to the factorization and iteration times of the Figure 8 bench on this
//! project's 2-core test machine at 6 to 16 cells (`F` = 16, 20, 31 and 45 at 6, 8, 12
//! and 16 cells; a factorization's dense updates run faster per multiply-add than a
//! solve reads an entry, and faster still on larger supernodes). The average cost is
//! flat about its least value, so an `F` off by a third changes the step's time by a
//! few per cent.

use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;

/// The factorization's estimated cost in conjugate-gradient iterations for the
/// analysis `symbolic` (see the module documentation).
pub(crate) fn factorization_cost(symbolic: &SymbolicSupernodalCholesky<usize>) -> f64 {
    let (mut work, mut entries) = (0.0, 0.0);
    for s in 0..symbolic.n_supernodes() {
        let w = (symbolic.supernode_end()[s] - symbolic.supernode_begin()[s]) as f64;
        let m = w + symbolic.supernode(s).pattern().len() as f64;
        work += w * m * m - 2.0 / 3.0 * w * w * w;
        entries += w * m - w * w / 2.0;
    }
    if entries > 0.0 {
        9.4 + 0.05 * work / entries
    } else {
        9.4
    }
}

/// The costs of a factor's cycle so far (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Renewal {
    /// `F`, iterations.
    factorization: f64,
    /// `F + c_1 + … + c_a`.
    spent: f64,
    /// `a`, the solves on the factor.
    solves: usize,
    /// `c_a`.
    last: f64,
}

impl Renewal {
    /// A cycle of a factorization of cost `factorization` (iterations), before its
    /// first solve.
    pub(crate) fn new(factorization: f64) -> Self {
        Self {
            factorization,
            spent: factorization,
            solves: 0,
            last: 0.0,
        }
    }

    /// A new cycle: the factor has just been computed.
    pub(crate) fn restart(&mut self) {
        *self = Self::new(self.factorization);
    }

    /// Counts a solve on the factor that took `iterations`.
    pub(crate) fn record(&mut self, iterations: usize) {
        let cost = iterations as f64 + 1.0;
        self.spent += cost;
        self.solves += 1;
        self.last = cost;
    }

    /// The solves counted in the cycle.
    pub(crate) fn solves(&self) -> usize {
        self.solves
    }

    /// Whether the factor is due to be computed anew: the last solve cost more than
    /// the cycle's mean cost per solve, `c_a > g(a)`.
    pub(crate) fn due(&self) -> bool {
        self.solves > 0 && self.last * self.solves as f64 > self.spent
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// For solve costs that grow with the factor's age, the rule renews the factor
        /// after the number of solves that minimizes the cost per solve, found by
        /// trying every cycle length (a tie, within rounding, counts for both).
        #[test]
        fn the_rule_renews_at_the_least_mean_cost(
            factorization in 1.0f64..80.0,
            first in 0usize..4,
            steps in prop::collection::vec(0usize..3, 1..60),
        ) {
            // Iterations 1 to ~100, nondecreasing in age; the last cost repeats.
            let mut iterations = vec![first];
            for s in &steps {
                iterations.push(iterations.last().unwrap() + s);
            }
            let cost = |j: usize| iterations[j.min(iterations.len() - 1)] as f64 + 1.0;
            let mut r = Renewal::new(factorization);
            let mut a = 0;
            while !r.due() && a < 1000 {
                r.record(iterations[a.min(iterations.len() - 1)]);
                a += 1;
            }
            // The mean cost per solve of a cycle of `n` solves.
            let mean = |n: usize| (factorization + (0..n).map(cost).sum::<f64>()) / n as f64;
            let best = (1..=1000).map(mean).fold(f64::INFINITY, f64::min);
            // The rule stops one solve past the least mean (it sees `c_a > g(a)` only
            // after the solve): the cycle of `a − 1` solves has the least mean cost.
            if a < 1000 {
                prop_assert!(mean(a - 1) <= best * (1.0 + 1e-12), "a = {a}: {} > {best}", mean(a - 1));
            } else {
                // Never due: the costs stay below the mean for ever.
                prop_assert!(mean(1000) <= best * (1.0 + 1e-12));
            }
        }
    }
}
