//! The registry of the paper's experiments: which scenario files make each table and
//! figure, compiled in from `scenarios/`.

use super::run::{run_memo, Memo, Partial, RunHeader, Study};
use crate::{ExperimentError, Scenario, Shard};
use serde::{Deserialize, Serialize};

/// A built-in experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Experiment {
    /// Table I: accuracy under varying controller parameters.
    Table1,
    /// Table II: accuracy under perturbations.
    Table2,
    /// Figure 4: the constant-twist reachable set.
    Fig4,
    /// Figure 5: alternating-twist maneuvers.
    Fig5,
    /// Figure 7: accuracy maps at x = 0, 1, 2 r.
    Fig7,
}

impl std::str::FromStr for Experiment {
    type Err = ExperimentError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Ok(match s {
            "table1" => Self::Table1,
            "table2" => Self::Table2,
            "fig4" => Self::Fig4,
            "fig5" => Self::Fig5,
            "fig7" => Self::Fig7,
            _ => return Err(ExperimentError::UnknownExperiment(s.to_string())),
        })
    }
}

impl Experiment {
    /// The command-line name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Table1 => "table1",
            Self::Table2 => "table2",
            Self::Fig4 => "fig4",
            Self::Fig5 => "fig5",
            Self::Fig7 => "fig7",
        }
    }

    /// The scenario files of this experiment, in the paper's row order (extension rows
    /// last). Empty for the purely geometric figures.
    pub fn files(&self) -> &'static [(&'static str, &'static str)] {
        match self {
            Self::Table1 => TABLE1,
            Self::Table2 => TABLE2,
            Self::Fig7 => FIG7,
            Self::Fig4 | Self::Fig5 => &[],
        }
    }
}

macro_rules! scenario_files {
    ($($f:literal),* $(,)?) => {
        &[$(($f, include_str!(concat!("../../../../scenarios/", $f)))),*]
    };
}

/// Table I rows; the last row is an extension (the paper's discrete selection).
pub const TABLE1: &[(&str, &str)] = scenario_files!(
    "table1-reference.toml",
    "table1-reduced-twist.toml",
    "table1-no-maneuver.toml",
    "table1-bounded.toml",
    "table1-reference-discrete.toml",
);

/// Table II rows: the paper's eight, then the extensions (the true Wiener reading and
/// the per-axis reading of the deflections, the estimator, curvature estimation and lag compensation).
pub const TABLE2: &[(&str, &str)] = scenario_files!(
    "table1-reference.toml",
    "table2-target-noise-2.toml",
    "table2-target-noise-4.toml",
    "table2-pose-noise.toml",
    "table2-deflections.toml",
    "table2-curvature-08.toml",
    "table2-curvature-12.toml",
    "table2-twist-lag.toml",
    "table2-deflections-wiener.toml",
    "table2-deflections-axes.toml",
    "table2-target-noise-2-kalman.toml",
    "table2-target-noise-4-kalman.toml",
    "table2-pose-noise-kalman.toml",
    "table2-curvature-08-estimated.toml",
    "table2-curvature-12-estimated.toml",
    "table2-twist-lag-compensated.toml",
    "table2-twist-lag-12-compensated.toml",
    "table2-twist-lag-20-compensated.toml",
);

/// Figure 7 slices.
pub const FIG7: &[(&str, &str)] = scenario_files!("fig7-x0.toml", "fig7-x1.toml", "fig7-x2.toml");

/// Figure 5's twist rates, rad/r.
pub const FIG5_TWISTS: [f64; 4] = [1.0, 2.5, 5.0, 10.0 * std::f64::consts::PI];

/// The parsed scenarios of `experiment`, with an optional `n × n` grid and seed.
pub fn scenarios(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
) -> Result<Vec<Scenario>, ExperimentError> {
    experiment
        .files()
        .iter()
        .map(|(file, text)| {
            let mut s = Scenario::parse(text, &format!("scenarios/{file}"), grid)?;
            if let Some(seed) = seed {
                s.file.seed = seed;
            }
            Ok(s)
        })
        .collect()
}

/// Runs a built-in experiment (or one shard of it).
pub fn run_experiment(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<Partial, ExperimentError> {
    run_experiment_memo(
        experiment,
        grid,
        seed,
        shard,
        progress,
        &mut Memo::default(),
    )
}

/// [`run_experiment`], reusing and filling `memo` (rows shared between experiments run
/// once).
pub fn run_experiment_memo(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
    memo: &mut Memo,
) -> Result<Partial, ExperimentError> {
    let sc = scenarios(experiment, grid, seed)?;
    let files = experiment.files();
    run_memo(
        RunHeader {
            experiment: Study::Experiment(experiment),
            grid,
            seed,
            shard,
        },
        &sc,
        files.iter().map(|(_, t)| t.to_string()).collect(),
        files
            .iter()
            .map(|(f, _)| format!("scenarios/{f}"))
            .collect(),
        progress,
        memo,
    )
}
