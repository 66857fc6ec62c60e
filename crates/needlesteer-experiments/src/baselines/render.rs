//! The comparison as Markdown and as CSV.

use super::BaselineTable;
use crate::ExperimentError;

/// The comparison as a Markdown table (errors in % r or mm, as the row's unit).
pub fn markdown(table: &BaselineTable) -> String {
    let mut s = String::from(
        "| Condition | Controller | Trials | Mean | Std | Median | p95 | Success ≤ 2 % r | Length / distance | Rotation, rad | Collisions | Step median, µs | Step max, µs |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &table.rows {
        let (unit, m, sd, med, p95) = match (r.mean_pct_r, r.mean_mm) {
            (Some(m), _) => (
                "% r",
                m,
                r.std_pct_r.unwrap_or(f64::NAN),
                r.median_pct_r.unwrap_or(f64::NAN),
                r.p95_pct_r.unwrap_or(f64::NAN),
            ),
            (None, m) => (
                "mm",
                m.unwrap_or(f64::NAN),
                r.std_mm.unwrap_or(f64::NAN),
                r.median_mm.unwrap_or(f64::NAN),
                r.p95_mm.unwrap_or(f64::NAN),
            ),
        };
        s.push_str(&format!(
            "| {} | {} | {} | {m:.2} {unit} | {sd:.2} | {med:.2} | {p95:.2} | {:.0} % | {:.2} | {:.1} | {} | {:.1} | {:.0} |\n",
            r.condition.name(),
            r.controller.name(),
            r.trials,
            100.0 * r.success_rate,
            r.length_ratio,
            r.rotation_rad,
            r.collisions,
            r.step_us_median,
            r.step_us_max,
        ));
    }
    s
}

/// The CSV form of `table`: one line per row; the error columns of the other unit are
/// empty.
pub fn csv(table: &BaselineTable) -> Result<String, ExperimentError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let fmt = |v: Option<f64>| v.map(|v| format!("{v}")).unwrap_or_default();
    let header = [
        "controller",
        "condition",
        "trials",
        "mean_pct_r",
        "std_pct_r",
        "median_pct_r",
        "p95_pct_r",
        "mean_mm",
        "std_mm",
        "median_mm",
        "p95_mm",
        "success_rate",
        "length_ratio",
        "rotation_rad",
        "collisions",
        "step_us_median",
        "step_us_max",
    ];
    let bad = |e: csv::Error| ExperimentError::Format {
        path: "baselines.csv".into(),
        message: e.to_string(),
    };
    w.write_record(header).map_err(bad)?;
    for r in &table.rows {
        w.write_record([
            r.controller.name().to_string(),
            r.condition.name().to_string(),
            r.trials.to_string(),
            fmt(r.mean_pct_r),
            fmt(r.std_pct_r),
            fmt(r.median_pct_r),
            fmt(r.p95_pct_r),
            fmt(r.mean_mm),
            fmt(r.std_mm),
            fmt(r.median_mm),
            fmt(r.p95_mm),
            r.success_rate.to_string(),
            r.length_ratio.to_string(),
            r.rotation_rad.to_string(),
            r.collisions.to_string(),
            r.step_us_median.to_string(),
            r.step_us_max.to_string(),
        ])
        .map_err(bad)?;
    }
    let bytes = w.into_inner().map_err(|e| ExperimentError::Format {
        path: "baselines.csv".into(),
        message: e.to_string(),
    })?;
    Ok(String::from_utf8(bytes).expect("the CSV writer writes the UTF-8 it is given"))
}
