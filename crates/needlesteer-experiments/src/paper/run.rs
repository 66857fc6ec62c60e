//! Running a set of scenarios (or one shard of them) into a [`Partial`] result.

use super::registry::Experiment;
use crate::sweep::{run_scenario, Shard, TrialRecord};
use crate::{ExperimentError, Scenario};
use serde::{Deserialize, Serialize};

/// What a run is of: a built-in experiment or a user's scenario file. Serde form (the
/// `experiment` field of a partial result): the experiment's name (`table1`, …) or
/// `scenario`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Study {
    /// A built-in experiment.
    Experiment(Experiment),
    /// A user's scenario file.
    Scenario(ScenarioFileTag),
}

/// The serde form `"scenario"` of [`Study::Scenario`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ScenarioFileTag {
    /// `"scenario"`.
    #[serde(rename = "scenario")]
    Scenario,
}

impl Study {
    /// A user's scenario file.
    pub const SCENARIO: Study = Study::Scenario(ScenarioFileTag::Scenario);

    /// The name in file names and partial results.
    pub fn name(&self) -> &'static str {
        match self {
            Study::Experiment(e) => e.name(),
            Study::Scenario(_) => "scenario",
        }
    }
}

impl std::fmt::Display for Study {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What a run (or one shard of it) produced: every trial record, per scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Partial {
    /// The built-in experiment, or a user's scenario file.
    pub experiment: Study,
    /// The grid override, if any.
    pub grid: Option<usize>,
    /// The seed override, if any.
    pub seed: Option<u64>,
    /// The shard, or `None` for a whole run.
    pub shard: Option<Shard>,
    /// The text of each scenario (so a merge can rebuild them exactly).
    pub scenarios: Vec<String>,
    /// Where each scenario came from.
    pub sources: Vec<String>,
    /// Records per scenario, in index order.
    pub records: Vec<Vec<TrialRecord>>,
}

/// What identifies a run: the experiment (or `scenario`), the overrides and the shard.
#[derive(Debug, Clone, PartialEq)]
pub struct RunHeader {
    /// The built-in experiment, or a user's scenario file.
    pub experiment: Study,
    /// The grid override, if any.
    pub grid: Option<usize>,
    /// The seed override, if any.
    pub seed: Option<u64>,
    /// The shard, or `None` for a whole run.
    pub shard: Option<Shard>,
}

/// Runs `scenarios` (parsed from `texts`, which came from `sources`), or one shard of
/// them, calling `progress` after each trial.
pub fn run(
    header: RunHeader,
    scenarios: &[Scenario],
    texts: Vec<String>,
    sources: Vec<String>,
    progress: &(dyn Fn() + Sync),
) -> Result<Partial, ExperimentError> {
    run_memo(
        header,
        scenarios,
        texts,
        sources,
        progress,
        &mut Memo::default(),
    )
}

/// Records already run in this process, by scenario text, grid, seed and shard: a
/// scenario that two experiments share (Table I's and Table II's reference row) runs
/// once. Trials are deterministic in these, so a memoised row is the row.
pub type Memo =
    std::collections::HashMap<(String, Option<usize>, u64, Option<Shard>), Vec<TrialRecord>>;

/// [`run`], reusing and filling `memo`.
pub fn run_memo(
    header: RunHeader,
    scenarios: &[Scenario],
    texts: Vec<String>,
    sources: Vec<String>,
    progress: &(dyn Fn() + Sync),
    memo: &mut Memo,
) -> Result<Partial, ExperimentError> {
    let mut records = Vec::with_capacity(scenarios.len());
    for (s, text) in scenarios.iter().zip(&texts) {
        let key = (text.clone(), header.grid, s.file.seed, header.shard);
        let recs = match memo.get(&key) {
            Some(r) => {
                for _ in r {
                    progress();
                }
                r.clone()
            }
            None => {
                let r = run_scenario(s, header.shard, progress)?;
                memo.insert(key, r.clone());
                r
            }
        };
        records.push(recs);
    }
    Ok(Partial {
        experiment: header.experiment,
        grid: header.grid,
        seed: header.seed,
        shard: header.shard,
        scenarios: texts,
        sources,
        records,
    })
}

/// Number of trials a run of `scenarios` (or a shard) will execute.
pub fn trial_count(scenarios: &[Scenario], shard: Option<Shard>) -> usize {
    scenarios
        .iter()
        .map(|s| {
            (0..s.targets.len())
                .filter(|i| shard.is_none_or(|sh| sh.contains(*i)))
                .count()
        })
        .sum()
}
