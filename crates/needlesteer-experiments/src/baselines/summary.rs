//! The comparison's rows: one trial as a row counts it, and a row's statistics.

use super::{Condition, ControllerKind};
use crate::sweep::Terminations;
use nalgebra::Point3;
use needlesteer_control::Termination;
use needlesteer_sim::TrialResult;
use serde::{Deserialize, Serialize};

/// One controller under one condition. Errors are in % r for rigid rows
/// (`*_pct_r`) and in mm for FEM rows (`*_mm`); the other unit's fields are absent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BaselineRow {
    /// The controller.
    pub controller: ControllerKind,
    /// The condition.
    pub condition: Condition,
    /// Trials.
    pub trials: usize,
    /// Mean final error, % r (rigid).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub mean_pct_r: Option<f64>,
    /// Standard deviation of the final error, % r (rigid).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub std_pct_r: Option<f64>,
    /// Median final error, % r (rigid).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub median_pct_r: Option<f64>,
    /// 95th percentile of the final error, % r (rigid).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub p95_pct_r: Option<f64>,
    /// Mean final error, mm (FEM).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub mean_mm: Option<f64>,
    /// Standard deviation of the final error, mm (FEM).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub std_mm: Option<f64>,
    /// Median final error, mm (FEM).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub median_mm: Option<f64>,
    /// 95th percentile of the final error, mm (FEM).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub p95_mm: Option<f64>,
    /// Fraction of trials with a final error ≤ 2 % r.
    pub success_rate: f64,
    /// Mean inserted length over the straight-line distance from start to target.
    pub length_ratio: f64,
    /// Mean total base rotation per trial, rad.
    pub rotation_rad: f64,
    /// Trials that collided (rigid) or left the tissue (FEM).
    pub collisions: usize,
    /// Median controller time per step, µs.
    pub step_us_median: f64,
    /// Largest controller time of any step, µs.
    pub step_us_max: f64,
    /// Trials by how they ended.
    pub terminations: Terminations,
    /// The curvature radius in the unit of the row's errors (1 for rigid rows in `r`,
    /// 50 for FEM rows in mm at r = 5 cm): the scale of [`BaselineRow::mean_error_pct_r`].
    #[serde(skip)]
    radius: f64,
}

impl BaselineRow {
    /// The mean error in % r, whatever the row's unit.
    pub fn mean_error_pct_r(&self) -> f64 {
        match self.mean_pct_r {
            Some(m) => m,
            None => 100.0 * self.mean_mm.unwrap_or(f64::NAN) / self.radius,
        }
    }
}

/// The comparison: one row per controller and condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BaselineTable {
    /// Rows, by condition, then controller.
    pub rows: Vec<BaselineRow>,
}

/// One trial as the table counts it: the final error and success in the row's unit,
/// the insertion over the straight distance, rotation, collision, how it ended and
/// the controller's step times (s).
pub(super) struct Counted {
    pub(super) error: f64,
    pub(super) success: bool,
    pub(super) length_ratio: f64,
    pub(super) rotation: f64,
    pub(super) collided: bool,
    pub(super) termination: Termination,
    pub(super) step_times_s: Vec<f64>,
}

/// A final error at most this fraction of `r` counts as a success (2 % r: 1 mm at
/// r = 5 cm).
pub const SUCCESS_FRACTION_R: f64 = 0.02;

pub(super) fn counted_rigid(r: TrialResult, target: &Point3<f64>, radius: f64) -> Counted {
    Counted {
        error: 100.0 * r.final_error / radius,
        success: r.final_error <= SUCCESS_FRACTION_R * radius,
        length_ratio: r.inserted_length / target.coords.norm(),
        rotation: r.rotation,
        collided: r.collided,
        termination: r.termination,
        step_times_s: r.step_times_s,
    }
}

/// Summarizes `trials` of `controller` under `condition`; `radius` is `r` in the unit
/// of the errors (the condition says which unit: mm or % r).
pub(super) fn summarize(
    controller: ControllerKind,
    condition: Condition,
    trials: Vec<Counted>,
    radius: f64,
) -> BaselineRow {
    let errors: Vec<f64> = trials.iter().map(|t| t.error).collect();
    let n = trials.len().max(1) as f64;
    let mean = crate::stats::mean(&errors);
    let std = if errors.is_empty() {
        0.0
    } else {
        crate::stats::std_dev(&errors, mean)
    };
    let median = crate::stats::median(&errors);
    let p95 = crate::stats::quantile(&errors, 0.95);
    let times: Vec<f64> = trials
        .iter()
        .flat_map(|t| t.step_times_s.iter().map(|s| s * 1e6))
        .collect();
    let step_us_max = times.iter().copied().fold(0.0, f64::max);
    let step_us_median = crate::stats::median(&times);
    let mut terminations = Terminations::new();
    for t in &trials {
        *terminations.entry(t.termination).or_default() += 1;
    }
    let tissue = condition.is_tissue();
    let pick = |v: f64| (!tissue).then_some(v);
    let mm = |v: f64| tissue.then_some(v);
    BaselineRow {
        controller,
        condition,
        trials: trials.len(),
        mean_pct_r: pick(mean),
        std_pct_r: pick(std),
        median_pct_r: pick(median),
        p95_pct_r: pick(p95),
        mean_mm: mm(mean),
        std_mm: mm(std),
        median_mm: mm(median),
        p95_mm: mm(p95),
        success_rate: trials.iter().filter(|t| t.success).count() as f64 / n,
        length_ratio: crate::stats::mean(
            &trials.iter().map(|t| t.length_ratio).collect::<Vec<_>>(),
        ),
        rotation_rad: crate::stats::mean(&trials.iter().map(|t| t.rotation).collect::<Vec<_>>()),
        collisions: trials.iter().filter(|t| t.collided).count(),
        step_us_median,
        step_us_max,
        terminations,
        radius,
    }
}
