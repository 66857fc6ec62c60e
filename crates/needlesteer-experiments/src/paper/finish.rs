//! The outputs of a complete run: table rows, per-scenario trial CSVs, the rows' JSON
//! and the figures.

use super::registry::{Experiment, FIG5_TWISTS};
use super::run::Partial;
use super::writers::{create_dir, write_json, write_records_csv};
use crate::figures;
use crate::sweep::Summary;
use crate::{ExperimentError, Scenario};
use serde::{Deserialize, Serialize};
use std::path::Path;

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
    /// The row's own goal, % r, for rows beyond the paper (the bar is then the goal,
    /// not the paper's mean).
    #[serde(default)]
    pub goal_pct_r: Option<f64>,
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
    /// Trials by how they ended (`converged`, `blocked`, `length_limit`,
    /// `iteration_limit`, and any other way that occurred).
    pub terminations: crate::sweep::Terminations,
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
                goal_pct_r: s.file.goal_pct_r,
                trials: sum.trials,
                median_pct_r: sum.median_pct_r,
                max_pct_r: sum.max_pct_r,
                blocked: sum.blocked,
                collided: sum.collided,
                terminations: sum.terminations.clone(),
                source: source.clone(),
                note: s.file.note.clone(),
            })
        })
        .collect()
}

/// What [`finish`] wrote.
#[derive(Debug, Clone, PartialEq, Serialize)]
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
    create_dir(out)?;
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
    create_dir(out)?;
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
