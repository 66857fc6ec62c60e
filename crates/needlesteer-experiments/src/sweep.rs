//! Parallel sweeps of a scenario's trials, with deterministic shards.
//!
//! Trial `i` of a scenario always draws from `trial_rng(seed, i)` and runs with its own
//! controller, so results do not depend on the thread count, on the order trials run in,
//! or on how the trials are split into shards. Rayon runs the trials in parallel.

use crate::{ExperimentError, Scenario};
use needlesteer_control::Termination;
use needlesteer_sim::Trial;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The outcome of one trial, as written to CSV and partial results. Lengths in the
/// scenario's unit (`r` by default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// Trial index within the scenario.
    pub index: usize,
    /// Target x.
    pub x: f64,
    /// Target y.
    pub y: f64,
    /// Target z.
    pub z: f64,
    /// Final tip–target distance.
    pub final_error: f64,
    /// Controller iterations.
    pub iterations: usize,
    /// Inserted length.
    pub inserted_length: f64,
    /// Why the trial ended (`converged`, `blocked`, `iteration_limit` or
    /// `length_limit` in files).
    pub termination: Termination,
    /// Whether the true path left the workspace or entered an obstacle.
    pub collided: bool,
    /// Smallest clearance along the path (empty when unbounded).
    pub min_clearance: Option<f64>,
}

/// A deterministic slice `index / count` of a sweep: trials `i` with
/// `i % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "ShardFields")]
pub struct Shard {
    /// This shard, `0 ≤ index < count`.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

/// The serde form of a [`Shard`], checked on the way in: a partial result whose shard
/// index is at or above its count is refused, not merged.
#[derive(Deserialize)]
struct ShardFields {
    index: usize,
    count: usize,
}

impl TryFrom<ShardFields> for Shard {
    type Error = String;
    fn try_from(f: ShardFields) -> Result<Self, String> {
        if f.count == 0 || f.index >= f.count {
            Err(format!(
                "invalid shard {}/{}: expected I/N with 0 <= I < N",
                f.index, f.count
            ))
        } else {
            Ok(Shard {
                index: f.index,
                count: f.count,
            })
        }
    }
}

impl Shard {
    /// Parses `I/N`.
    pub fn parse(s: &str) -> Result<Self, ExperimentError> {
        let bad = || ExperimentError::InvalidShard(s.to_string());
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Self { index, count })
    }

    /// Whether trial `i` belongs to this shard.
    pub fn contains(&self, i: usize) -> bool {
        i % self.count == self.index
    }
}

/// Trial `index` of `scenario`, ready to run toward its target: the scenario's
/// controller, workspace, perturbations, estimator and true radius, and the trial's
/// own seed.
pub fn trial(scenario: &Scenario, index: usize) -> Trial {
    Trial::new(1.0)
        .controller(scenario.controller.clone())
        .workspace(scenario.workspace.clone())
        .perturbations(scenario.perturbations)
        .estimator(scenario.file.estimator)
        .true_radius(scenario.true_radius)
        .seed(scenario.file.seed, index as u64)
}

/// Runs one trial of `scenario` (trial `index`).
pub fn run_one(scenario: &Scenario, index: usize) -> Result<TrialRecord, ExperimentError> {
    let target = scenario.targets[index];
    let r = trial(scenario, index).run(target)?;
    Ok(TrialRecord {
        index,
        x: target.x,
        y: target.y,
        z: target.z,
        final_error: r.final_error,
        iterations: r.iterations,
        inserted_length: r.inserted_length,
        termination: r.termination,
        collided: r.collided,
        min_clearance: r.min_clearance.is_finite().then_some(r.min_clearance),
    })
}

/// Runs every trial of `scenario` (or of one shard) in parallel, calling `progress`
/// after each. Records are returned in index order. Fails with
/// [`ExperimentError::Interrupted`] once the user interrupts ([`crate::interrupt`]).
pub fn run_scenario(
    scenario: &Scenario,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<TrialRecord>, ExperimentError> {
    (0..scenario.targets.len())
        .into_par_iter()
        .filter(|i| shard.is_none_or(|s| s.contains(*i)))
        .map(|i| {
            // A user's interrupt stops the sweep between trials.
            crate::interrupt::check()?;
            let r = run_one(scenario, i);
            progress();
            r
        })
        .collect()
}

/// Summary statistics of a set of trials, in % of the curvature radius.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Number of trials.
    pub trials: usize,
    /// Mean final error, % r.
    pub mean_pct_r: f64,
    /// Standard deviation of the final error (population), % r.
    pub std_pct_r: f64,
    /// Median final error, % r.
    pub median_pct_r: f64,
    /// Largest final error, % r.
    pub max_pct_r: f64,
    /// Trials whose path collided.
    pub collided: usize,
    /// Trials that ended `blocked`.
    pub blocked: usize,
    /// Trials that hit an iteration or length limit.
    pub limited: usize,
    /// Trials by how they ended; `converged`, `blocked`, `length_limit`,
    /// `iteration_limit` and `stalled` are always present.
    pub terminations: Terminations,
}

/// Trial counts by [`Termination`].
pub type Terminations = std::collections::BTreeMap<Termination, usize>;

/// The counts of `records` by termination, with the five usual ways of ending present
/// even at zero.
fn terminations(records: &[TrialRecord]) -> Terminations {
    let mut t: Terminations = [
        Termination::Converged,
        Termination::Blocked,
        Termination::LengthLimit,
        Termination::IterationLimit,
        Termination::Stalled,
    ]
    .into_iter()
    .map(|k| (k, 0))
    .collect();
    for r in records {
        *t.entry(r.termination).or_default() += 1;
    }
    t
}

impl Summary {
    /// Statistics of `records` for a needle of radius `radius`.
    pub fn of(records: &[TrialRecord], radius: f64) -> Self {
        let mut e: Vec<f64> = records
            .iter()
            .map(|r| 100.0 * r.final_error / radius)
            .collect();
        let mean = if e.is_empty() {
            0.0
        } else {
            crate::stats::mean(&e)
        };
        // Summed in trial order, before the sort below.
        let std = if e.is_empty() {
            0.0
        } else {
            crate::stats::std_dev(&e, mean)
        };
        let median = if e.is_empty() {
            0.0
        } else {
            crate::stats::median(&e)
        };
        e.sort_by(f64::total_cmp);
        Self {
            trials: records.len(),
            mean_pct_r: mean,
            std_pct_r: std,
            median_pct_r: median,
            max_pct_r: e.last().copied().unwrap_or(0.0),
            collided: records.iter().filter(|r| r.collided).count(),
            blocked: records
                .iter()
                .filter(|r| r.termination == Termination::Blocked)
                .count(),
            limited: records
                .iter()
                .filter(|r| {
                    matches!(
                        r.termination,
                        Termination::IterationLimit | Termination::LengthLimit
                    )
                })
                .count(),
            terminations: terminations(records),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_partition() {
        assert_eq!(Shard::parse("1/3").unwrap(), Shard { index: 1, count: 3 });
        for bad in ["3/3", "1", "a/2", "0/0", "-1/2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        let shards: Vec<Shard> = (0..3).map(|i| Shard { index: i, count: 3 }).collect();
        for i in 0..30 {
            assert_eq!(shards.iter().filter(|s| s.contains(i)).count(), 1);
        }
    }
}
