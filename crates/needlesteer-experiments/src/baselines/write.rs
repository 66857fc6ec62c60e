//! The comparison's files: CSV, JSON and figures.

use super::{csv, BaselineTable, Condition, ControllerKind};
use crate::figures;
use crate::paper::{create_dir, write_json, write_text};
use crate::ExperimentError;
use std::path::{Path, PathBuf};

/// The files [`write()`] makes, relative to its folder.
pub const FILES: [&str; 4] = [
    "baselines.csv",
    "baselines.json",
    "baselines-error.png",
    "baselines-rotation.png",
];

/// Writes `baselines.csv`, `baselines.json` (`{"rows": [...]}`), the grouped bars of
/// mean error per condition (`baselines-error.png`) and the error against total
/// rotation (`baselines-rotation.png`) into `dir`; returns their paths.
pub fn write(dir: &Path, table: &BaselineTable) -> Result<Vec<PathBuf>, ExperimentError> {
    create_dir(dir)?;
    write_text(&dir.join(FILES[0]), &csv(table)?)?;
    write_json(&dir.join(FILES[1]), table)?;
    let conditions: Vec<&str> = Condition::ALL
        .iter()
        .filter(|c| table.rows.iter().any(|r| r.condition == **c))
        .map(|c| c.name())
        .collect();
    let controllers: Vec<&str> = ControllerKind::ALL.iter().map(|c| c.name()).collect();
    let bars: Vec<(usize, usize, f64)> = table
        .rows
        .iter()
        .filter_map(|r| {
            let i = conditions.iter().position(|c| *c == r.condition.name())?;
            let j = ControllerKind::ALL
                .iter()
                .position(|c| *c == r.controller)?;
            Some((i, j, r.mean_error_pct_r()))
        })
        .collect();
    figures::grouped_bars(
        &dir.join(FILES[2]),
        "Mean final error per condition (FEM scenes: mm converted at r = 5 cm)",
        "mean final error (% r, log scale)",
        &conditions,
        &controllers,
        &bars,
    )?;
    let points: Vec<(usize, f64, f64)> = table
        .rows
        .iter()
        .filter_map(|r| {
            let j = ControllerKind::ALL
                .iter()
                .position(|c| *c == r.controller)?;
            Some((j, r.rotation_rad, r.mean_error_pct_r()))
        })
        .collect();
    figures::scatter_by_group(
        &dir.join(FILES[3]),
        "Mean final error against total base rotation (one marker per condition)",
        "mean total base rotation per trial (rad, log scale)",
        "mean final error (% r, log scale)",
        &controllers,
        &points,
    )?;
    Ok(FILES.iter().map(|f| dir.join(f)).collect())
}
