//! The paper's experiments (Section VI): Tables I and II, Figures 4, 5 and 7.
//!
//! The tables and Figure 7 are the scenario files under `scenarios/`, compiled in and
//! parsed by the same code as `needlesteer run`. Each run produces a [`Partial`] (all
//! trials, or one shard of them); [`merge`] joins shards and [`finish`] turns a complete
//! set into rows, CSV files and figures.

use crate::figures;
use crate::sweep::{run_scenario, Shard, Summary, TrialRecord};
use crate::{ExperimentError, Scenario};
use serde::{Deserialize, Serialize};
use std::path::Path;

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
        &[$(($f, include_str!(concat!("../../../scenarios/", $f)))),*]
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

/// Table II rows; the last row is an extension (deflections read as a linear rate).
pub const TABLE2: &[(&str, &str)] = scenario_files!(
    "table1-reference.toml",
    "table2-target-noise-2.toml",
    "table2-target-noise-4.toml",
    "table2-pose-noise.toml",
    "table2-deflections.toml",
    "table2-curvature-08.toml",
    "table2-curvature-12.toml",
    "table2-twist-lag.toml",
    "table2-deflections-linear.toml",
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

/// What a run (or one shard of it) produced: every trial record, per scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Partial {
    /// The experiment name (`table1`, …) or `scenario` for a user's file.
    pub experiment: String,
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
    /// The experiment name (`table1`, …) or `scenario` for a user's file.
    pub experiment: String,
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
    let records = scenarios
        .iter()
        .map(|s| run_scenario(s, header.shard, progress))
        .collect::<Result<Vec<_>, _>>()?;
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

/// Runs a built-in experiment (or one shard of it).
pub fn run_experiment(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<Partial, ExperimentError> {
    let sc = scenarios(experiment, grid, seed)?;
    let files = experiment.files();
    run(
        RunHeader {
            experiment: experiment.name().to_string(),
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
    )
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

/// Joins shards into one complete [`Partial`]. The parts must come from the same run
/// (experiment, scenarios, grid and seed), with shard counts that agree and every shard
/// present exactly once. The result equals an unsharded run.
pub fn merge(mut parts: Vec<Partial>) -> Result<Partial, ExperimentError> {
    let err = |m: String| ExperimentError::Merge(m);
    let first = parts
        .first()
        .cloned()
        .ok_or_else(|| err("no partial results given".into()))?;
    if first.shard.is_none() && parts.len() == 1 {
        return Ok(first);
    }
    let count = first
        .shard
        .ok_or_else(|| err("a whole (unsharded) result cannot be merged with others".into()))?
        .count;
    let mut seen = vec![false; count];
    for p in &parts {
        if p.experiment != first.experiment
            || p.scenarios != first.scenarios
            || p.grid != first.grid
            || p.seed != first.seed
        {
            return Err(err(format!(
                "parts come from different runs ({} vs {})",
                first.experiment, p.experiment
            )));
        }
        let s = p
            .shard
            .ok_or_else(|| err("a whole result among shards".into()))?;
        if s.count != count {
            return Err(err(format!("shard counts differ ({} vs {count})", s.count)));
        }
        if std::mem::replace(&mut seen[s.index], true) {
            return Err(err(format!("shard {}/{count} given twice", s.index)));
        }
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(err(format!("shard {missing}/{count} is missing")));
    }
    let mut records: Vec<Vec<TrialRecord>> = vec![Vec::new(); first.records.len()];
    for p in parts.drain(..) {
        for (k, r) in p.records.into_iter().enumerate() {
            records[k].extend(r);
        }
    }
    for r in &mut records {
        r.sort_by_key(|t| t.index);
    }
    Ok(Partial {
        shard: None,
        records,
        ..first
    })
}

/// One row of a table, as printed and as JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Simulation name.
    pub name: String,
    /// Parameters.
    pub parameters: String,
    /// Mean final error, % r.
    pub mean_pct_r: f64,
    /// Standard deviation, % r.
    pub std_pct_r: f64,
    /// The paper's mean, % r.
    pub paper_mean_pct_r: Option<f64>,
    /// The paper's standard deviation, % r.
    pub paper_std_pct_r: Option<f64>,
    /// Trials.
    pub trials: usize,
    /// Median, % r.
    pub median_pct_r: f64,
    /// Maximum, % r.
    pub max_pct_r: f64,
    /// Trials that ended blocked.
    pub blocked: usize,
    /// Trials that collided.
    pub collided: usize,
    /// The scenario file.
    pub source: String,
    /// The scenario's note, if any.
    pub note: Option<String>,
}

/// Rows of a complete [`Partial`].
pub fn rows(p: &Partial) -> Result<Vec<Row>, ExperimentError> {
    if p.shard.is_some() {
        return Err(ExperimentError::Merge(
            "a single shard holds part of the trials; merge all shards first".into(),
        ));
    }
    p.scenarios
        .iter()
        .zip(&p.sources)
        .zip(&p.records)
        .map(|((text, source), recs)| {
            let s = Scenario::parse(text, source, p.grid)?;
            let sum = Summary::of(recs, s.controller.radius);
            Ok(Row {
                name: s.file.name.clone(),
                parameters: s.file.parameters.clone(),
                mean_pct_r: sum.mean_pct_r,
                std_pct_r: sum.std_pct_r,
                paper_mean_pct_r: s.file.paper.map(|v| v.mean_pct_r),
                paper_std_pct_r: s.file.paper.map(|v| v.std_pct_r),
                trials: sum.trials,
                median_pct_r: sum.median_pct_r,
                max_pct_r: sum.max_pct_r,
                blocked: sum.blocked,
                collided: sum.collided,
                source: source.clone(),
                note: s.file.note.clone(),
            })
        })
        .collect()
}

/// Writes `records` (one row each, header from the field names) as CSV, atomically: a
/// `.partial` file renamed when complete.
pub fn write_records_csv<T: Serialize>(path: &Path, records: &[T]) -> Result<(), ExperimentError> {
    let tmp = path.with_extension("csv.partial");
    let io = |e: std::io::Error| ExperimentError::Io {
        path: path.display().to_string(),
        source: e,
    };
    let fmt = |e: csv::Error| ExperimentError::Format {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    {
        let mut w = csv::Writer::from_path(&tmp).map_err(fmt)?;
        for r in records {
            w.serialize(r).map_err(fmt)?;
        }
        w.flush().map_err(io)?;
    }
    std::fs::rename(&tmp, path).map_err(io)
}

/// Writes a JSON value atomically.
pub fn write_json<T: Serialize>(path: &Path, value: &T) -> Result<(), ExperimentError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| ExperimentError::Format {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    write_text(path, &text)
}

/// Writes text atomically.
pub fn write_text(path: &Path, text: &str) -> Result<(), ExperimentError> {
    let io = |e: std::io::Error| ExperimentError::Io {
        path: path.display().to_string(),
        source: e,
    };
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

/// What [`finish`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Finished {
    /// Table rows (one per scenario; for Figure 7, one per slice).
    pub rows: Vec<Row>,
    /// Figure files written, relative to the output directory.
    pub figures: Vec<String>,
}

/// Writes the outputs of a complete run of `experiment` into `out`: per-scenario trial
/// CSVs, `NAME.json` with the rows, and the figures. Figures 4 and 5 need no trials.
pub fn finish(
    experiment: Experiment,
    p: Option<&Partial>,
    out: &Path,
) -> Result<Finished, ExperimentError> {
    std::fs::create_dir_all(out).map_err(|e| ExperimentError::Io {
        path: out.display().to_string(),
        source: e,
    })?;
    let name = experiment.name();
    let mut figures_out = Vec::new();
    match experiment {
        Experiment::Fig4 => {
            let f = format!("{name}.png");
            figures::reachable_set(&out.join(&f))?;
            figures_out.push(f);
            return Ok(Finished {
                rows: vec![],
                figures: figures_out,
            });
        }
        Experiment::Fig5 => {
            let f = format!("{name}.png");
            figures::maneuvers(&out.join(&f), &FIG5_TWISTS)?;
            figures_out.push(f);
            return Ok(Finished {
                rows: vec![],
                figures: figures_out,
            });
        }
        _ => {}
    }
    let p = p.ok_or_else(|| ExperimentError::Merge(format!("{name} needs trial results")))?;
    let rows = rows(p)?;
    for ((source, recs), text) in p.sources.iter().zip(&p.records).zip(&p.scenarios) {
        let stem = Path::new(source)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into());
        write_records_csv(&out.join(format!("{stem}.csv")), recs)?;
        if experiment == Experiment::Fig7 {
            let s = Scenario::parse(text, source, p.grid)?;
            if let Some(shape) = s.grid {
                let f = format!("{stem}.png");
                figures::accuracy_heatmap(
                    &out.join(&f),
                    &format!("{}: final error", s.file.name),
                    recs,
                    shape,
                    s.controller.radius,
                    FIG7_CAP_PCT,
                )?;
                figures_out.push(f);
            }
        }
    }
    write_json(
        &out.join(format!("{name}.json")),
        &serde_json::json!({ "rows": rows }),
    )?;
    Ok(Finished {
        rows,
        figures: figures_out,
    })
}

/// Upper end of Figure 7's colour scale, % r (errors above it share the top colour).
pub const FIG7_CAP_PCT: f64 = 10.0;

/// Writes the outputs of a complete run of a user's scenario into `out`: `trials.csv`,
/// `summary.json`, and `heatmap.png` when the targets are a grid and `output.heatmap`
/// is set. Returns the summary row.
pub fn finish_scenario(p: &Partial, out: &Path) -> Result<Row, ExperimentError> {
    std::fs::create_dir_all(out).map_err(|e| ExperimentError::Io {
        path: out.display().to_string(),
        source: e,
    })?;
    let row = rows(p)?
        .into_iter()
        .next()
        .ok_or_else(|| ExperimentError::Merge("no scenario in the result".into()))?;
    let s = Scenario::parse(&p.scenarios[0], &p.sources[0], p.grid)?;
    write_records_csv(&out.join("trials.csv"), &p.records[0])?;
    if let (true, Some(shape)) = (s.file.output.heatmap, s.grid) {
        figures::accuracy_heatmap(
            &out.join("heatmap.png"),
            &format!("{}: final error", s.file.name),
            &p.records[0],
            shape,
            s.controller.radius,
            FIG7_CAP_PCT,
        )?;
    }
    write_json(&out.join("summary.json"), &row)?;
    Ok(row)
}
