//! Atomic writers: a file appears complete or not at all (written as `.partial`, then
//! renamed).

use crate::ExperimentError;
use serde::Serialize;
use std::path::Path;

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

/// Creates the output folder `dir` and its parents.
pub fn create_dir(dir: &Path) -> Result<(), ExperimentError> {
    std::fs::create_dir_all(dir).map_err(|e| ExperimentError::OutputDir {
        path: dir.display().to_string(),
        source: e,
    })
}
