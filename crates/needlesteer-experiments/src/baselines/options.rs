//! What the comparison runs: its grid, seed and conditions.

use super::Condition;

/// Largest grid of the comparison (`n × n` trials per rigid row): every step's time of
/// a row is held until the row is summarized.
pub const MAX_GRID: usize = 100;

/// Which rows to run.
#[derive(Debug, Clone, PartialEq)]
pub struct BaselineOptions {
    /// Cells per side of the target grid of every rigid condition, 1 to [`MAX_GRID`].
    pub grid: usize,
    /// Master seed [default: the scenario files' 2009].
    pub seed: Option<u64>,
    /// The conditions to run, in the table's order whatever their order here (a FEM
    /// condition is one trial per controller).
    pub conditions: Vec<Condition>,
}

impl Default for BaselineOptions {
    /// A 20 × 20 grid, the files' seed, every condition.
    fn default() -> Self {
        Self {
            grid: 20,
            seed: None,
            conditions: Condition::ALL.to_vec(),
        }
    }
}

impl BaselineOptions {
    /// The conditions of `self` in the table's order.
    pub(super) fn conditions(&self) -> impl Iterator<Item = Condition> + '_ {
        Condition::ALL
            .into_iter()
            .filter(|c| self.conditions.contains(c))
    }
}
