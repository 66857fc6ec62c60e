//! The controllers a researcher would pick instead of ours, on the same trials:
//! sliding mode ([`SlidingMode`], Rucker et al. 2013), duty cycling with replanning
//! ([`DutyCycling`], Minhas et al. 2007; Engh et al. 2010), and the helical MPC in three
//! settings (the paper's discrete selection, the default, and with the estimator and
//! lag compensation).
//!
//! Every controller runs under the same actuation limits (the scenario's `φ_max`,
//! refresh, twist only while inserting), on the same targets with the same per-trial
//! seeds (so the same image noise), through the one trial runner, in every plant:
//!
//! - **rigid conditions** (lengths in `r`, errors in % r): region R unperturbed, each
//!   perturbation of Table II (its scenario file, on an `n × n` grid), and the bounded
//!   workspace with the 10-sphere obstacle suite (targets inside an obstacle skipped).
//!   The baselines do not know the workspace; their collisions are measured and
//!   reported;
//! - **deformable conditions** (errors in mm): the FEM scenes `fig8`, `fig1`,
//!   `fig8-imaging`, `fig8-ultrasound` and `fig8-torsion` on the sweep mesh
//!   ([`needlesteer_fem::mesh::SWEEP_CELLS`] hexes per side: the comparison runs five
//!   controllers on each), one trial each.
//!
//! Metrics per row: mean, standard deviation (population), median and 95th percentile
//! (nearest rank) of the final error; success rate (error ≤ 2 % r, 1 mm at
//! r = 5 cm); inserted length over the straight-line distance from the start to the
//! target; total base rotation `Σ |φ| d` (rad, mean per trial); collisions (rigid: the
//! path left the workspace or entered an obstacle; FEM: the tip left the tissue); the
//! controller's wall time per step (median and max over every step of the row, µs,
//! measured while the row's trials run in parallel, so on a loaded machine).

use crate::deformable::{cube_workspace, run_policy_fem, Quiet, Scene};
use crate::figures;
use crate::paper::{create_dir, write_json, write_text, TABLE1, TABLE2};
use crate::progress::Progress;
use crate::sweep::Terminations;
use crate::{ExperimentError, Scenario};
use nalgebra::Point3;
use needlesteer_control::{
    workspace::fixtures::bench_obstacles, Controller, ControllerConfig, DutyCycling,
    EstimatorConfig, EstimatorKind, SlidingMode, Termination, Workspace,
};
use needlesteer_sim::{Policy, Trial, TrialResult, Unobserved};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A controller of the comparison. Its serde form is [`ControllerKind::name`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Sliding mode, Rucker et al. 2013 ([`SlidingMode`]).
    SlidingMode,
    /// Duty-cycled spinning with replanning ([`DutyCycling`]).
    DutyCycling,
    /// The helical MPC with the paper's discrete selection (`refine = false`).
    HelicalMpcPaper,
    /// The helical MPC as configured by default (continuous twist refinement).
    HelicalMpc,
    /// The default helical MPC with the Kalman estimator, online curvature estimation
    /// and twist-lag compensation.
    HelicalMpcRobust,
}

impl ControllerKind {
    /// Every controller, in the table's order.
    pub const ALL: [Self; 5] = [
        Self::SlidingMode,
        Self::DutyCycling,
        Self::HelicalMpcPaper,
        Self::HelicalMpc,
        Self::HelicalMpcRobust,
    ];

    /// `"sliding-mode"`, `"duty-cycling"`, `"helical-mpc-paper"`, `"helical-mpc"` or
    /// `"helical-mpc-robust"`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::SlidingMode => "sliding-mode",
            Self::DutyCycling => "duty-cycling",
            Self::HelicalMpcPaper => "helical-mpc-paper",
            Self::HelicalMpc => "helical-mpc",
            Self::HelicalMpcRobust => "helical-mpc-robust",
        }
    }

    /// This controller under the limits of `config` (a condition's controller), with
    /// `estimator` and `workspace` where it uses them (the helical MPC only).
    pub fn policy(
        &self,
        config: &ControllerConfig,
        estimator: EstimatorConfig,
        workspace: &Workspace,
    ) -> Result<Box<dyn Policy>, ExperimentError> {
        let helical = |config: ControllerConfig, estimator| -> Result<Box<dyn Policy>, _> {
            Ok(Box::new(
                Controller::new(config)?
                    .with_workspace(workspace.clone())
                    .with_estimator(estimator)?,
            ))
        };
        match self {
            Self::SlidingMode => Ok(Box::new(SlidingMode::new(config)?)),
            Self::DutyCycling => Ok(Box::new(DutyCycling::new(config)?)),
            Self::HelicalMpcPaper => helical(
                ControllerConfig {
                    refine: false,
                    ..config.clone()
                },
                estimator,
            ),
            Self::HelicalMpc => helical(config.clone(), estimator),
            Self::HelicalMpcRobust => helical(
                ControllerConfig {
                    lag_compensation: true,
                    ..config.clone()
                },
                EstimatorConfig {
                    kind: EstimatorKind::Kalman,
                    curvature: true,
                    ..estimator
                },
            ),
        }
    }
}

/// A condition of the comparison. Its serde form is [`Condition::name`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Condition {
    /// Region R, no perturbation (`table1-reference.toml`).
    #[serde(rename = "unperturbed")]
    Unperturbed,
    /// Target noise σ = 2 % r.
    #[serde(rename = "target-noise-2")]
    TargetNoise2,
    /// Target noise σ = 4 % r.
    #[serde(rename = "target-noise-4")]
    TargetNoise4,
    /// Needle pose noise.
    #[serde(rename = "pose-noise")]
    PoseNoise,
    /// Needle deflections.
    #[serde(rename = "deflections")]
    Deflections,
    /// True curvature radius 0.8 r.
    #[serde(rename = "curvature-0.8")]
    Curvature08,
    /// True curvature radius 1.2 r.
    #[serde(rename = "curvature-1.2")]
    Curvature12,
    /// Twist lag, η = 6°/r.
    #[serde(rename = "twist-lag")]
    TwistLag,
    /// The box `[−3r, 3r]² × [0, 6r]` with the 10 spheres of radius `0.3 r` of
    /// `bench --suite obstacles`.
    #[serde(rename = "obstacles")]
    Obstacles,
    /// The FEM scene of Figure 8.
    #[serde(rename = "fig8")]
    Fig8,
    /// The FEM scene of Figure 1.
    #[serde(rename = "fig1")]
    Fig1,
    /// The Figure 8 scene imaged with noise.
    #[serde(rename = "fig8-imaging")]
    Fig8Imaging,
    /// The Figure 8 scene under ultrasound (noisy position and heading, roll unseen).
    #[serde(rename = "fig8-ultrasound")]
    Fig8Ultrasound,
    /// The Figure 8 scene with shaft torsion (roll unseen).
    #[serde(rename = "fig8-torsion")]
    Fig8Torsion,
}

impl Condition {
    /// Every condition, in the table's order: rigid, then deformable.
    pub const ALL: [Self; 14] = [
        Self::Unperturbed,
        Self::TargetNoise2,
        Self::TargetNoise4,
        Self::PoseNoise,
        Self::Deflections,
        Self::Curvature08,
        Self::Curvature12,
        Self::TwistLag,
        Self::Obstacles,
        Self::Fig8,
        Self::Fig1,
        Self::Fig8Imaging,
        Self::Fig8Ultrasound,
        Self::Fig8Torsion,
    ];

    /// The condition's name in files: `"unperturbed"`, `"target-noise-2"`,
    /// `"target-noise-4"`, `"pose-noise"`, `"deflections"`, `"curvature-0.8"`,
    /// `"curvature-1.2"`, `"twist-lag"`, `"obstacles"`, `"fig8"`, `"fig1"`,
    /// `"fig8-imaging"`, `"fig8-ultrasound"`, `"fig8-torsion"`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Unperturbed => "unperturbed",
            Self::TargetNoise2 => "target-noise-2",
            Self::TargetNoise4 => "target-noise-4",
            Self::PoseNoise => "pose-noise",
            Self::Deflections => "deflections",
            Self::Curvature08 => "curvature-0.8",
            Self::Curvature12 => "curvature-1.2",
            Self::TwistLag => "twist-lag",
            Self::Obstacles => "obstacles",
            Self::Fig8 => "fig8",
            Self::Fig1 => "fig1",
            Self::Fig8Imaging => "fig8-imaging",
            Self::Fig8Ultrasound => "fig8-ultrasound",
            Self::Fig8Torsion => "fig8-torsion",
        }
    }

    /// The scenario file of a rigid condition; `None` for the FEM scenes.
    fn scenario_file(&self) -> Option<&'static str> {
        Some(match self {
            Self::Unperturbed | Self::Obstacles => "table1-reference.toml",
            Self::TargetNoise2 => "table2-target-noise-2.toml",
            Self::TargetNoise4 => "table2-target-noise-4.toml",
            Self::PoseNoise => "table2-pose-noise.toml",
            Self::Deflections => "table2-deflections.toml",
            Self::Curvature08 => "table2-curvature-08.toml",
            Self::Curvature12 => "table2-curvature-12.toml",
            Self::TwistLag => "table2-twist-lag.toml",
            Self::Fig8
            | Self::Fig1
            | Self::Fig8Imaging
            | Self::Fig8Ultrasound
            | Self::Fig8Torsion => return None,
        })
    }

    /// Whether this is a deformable-tissue (FEM) condition.
    pub fn is_tissue(&self) -> bool {
        self.scenario_file().is_none()
    }

    /// The condition's scenario on an `n × n` grid over region R (seed `seed`, or the
    /// file's), with the obstacle suite for [`Condition::Obstacles`] and the targets
    /// inside an obstacle dropped.
    fn scenario(&self, n: usize, seed: Option<u64>) -> Result<Option<Scenario>, ExperimentError> {
        let Some(file) = self.scenario_file() else {
            return Ok(None);
        };
        let text = TABLE1
            .iter()
            .chain(TABLE2)
            .find(|(f, _)| *f == file)
            .map(|(_, t)| *t)
            .expect("every rigid condition names a scenario file of Tables I and II");
        let mut s = Scenario::parse(text, &format!("scenarios/{file}"), Some(n))?;
        if let Some(seed) = seed {
            s.file.seed = seed;
        }
        if *self == Self::Obstacles {
            s.workspace = bench_obstacles(s.controller.radius);
            let ws = &s.workspace;
            s.targets.retain(|t| ws.admits(t));
            s.grid = None;
        }
        Ok(Some(s))
    }
}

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
    fn conditions(&self) -> impl Iterator<Item = Condition> + '_ {
        Condition::ALL
            .into_iter()
            .filter(|c| self.conditions.contains(c))
    }
}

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
struct Counted {
    error: f64,
    success: bool,
    length_ratio: f64,
    rotation: f64,
    collided: bool,
    termination: Termination,
    step_times_s: Vec<f64>,
}

/// A final error at most this fraction of `r` counts as a success (2 % r: 1 mm at
/// r = 5 cm).
pub const SUCCESS_FRACTION_R: f64 = 0.02;

fn counted_rigid(r: TrialResult, target: &Point3<f64>, radius: f64) -> Counted {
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
fn summarize(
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

/// The rigid trials of `controller` over `scenario`, in parallel.
fn rigid_row(
    controller: ControllerKind,
    condition: Condition,
    scenario: &Scenario,
    progress: &dyn Progress,
) -> Result<BaselineRow, ExperimentError> {
    let radius = scenario.controller.radius;
    let trial = Trial::new(radius)
        .controller(scenario.controller.clone())
        .workspace(scenario.workspace.clone())
        .perturbations(scenario.perturbations)
        .true_radius(scenario.true_radius);
    let trials = scenario
        .targets
        .par_iter()
        .enumerate()
        .map(|(i, target)| {
            crate::interrupt::check()?;
            let mut policy = controller.policy(
                &scenario.controller,
                scenario.file.estimator,
                &scenario.workspace,
            )?;
            let r = trial
                .clone()
                .seed(scenario.file.seed, i as u64)
                .run_policy(policy.as_mut(), *target, &mut Unobserved)?;
            progress.tick();
            Ok(counted_rigid(r, target, radius))
        })
        .collect::<Result<Vec<_>, ExperimentError>>()?;
    Ok(summarize(controller, condition, trials, radius))
}

/// The FEM trial of `controller` in `scene` (on the scene's mesh).
fn tissue_trial(controller: ControllerKind, scene: &Scene) -> Result<Counted, ExperimentError> {
    let mut policy = controller.policy(&scene.controller, scene.estimator, &cube_workspace())?;
    let t = run_policy_fem(scene, policy.as_mut(), None, &mut Quiet)?;
    let straight_mm = (scene.target - scene.entry).norm() * 1e3;
    let r_mm = scene.radius * 1e3;
    Ok(Counted {
        error: t.final_error_mm,
        success: t.final_error_mm <= SUCCESS_FRACTION_R * r_mm,
        length_ratio: t.inserted_length_mm / straight_mm,
        rotation: t.rotation_rad,
        collided: t.termination == Termination::LeftTissue,
        termination: t.termination,
        step_times_s: t.controller_times_s,
    })
}

/// The number of trials [`run`] will run for `options` (for progress).
pub fn trial_count(options: &BaselineOptions) -> Result<usize, ExperimentError> {
    let mut n = 0;
    for c in options.conditions() {
        n += ControllerKind::ALL.len()
            * match c.scenario(options.grid, options.seed)? {
                Some(s) => s.targets.len(),
                None => 1,
            };
    }
    Ok(n)
}

/// Runs the comparison: every controller under every condition of `options`, ticking
/// `progress` once per trial. Rows are in
/// [`Condition::ALL`] then [`ControllerKind::ALL`] order and do not depend on the
/// thread count (step times aside).
pub fn run(
    options: &BaselineOptions,
    progress: &dyn Progress,
) -> Result<BaselineTable, ExperimentError> {
    if !(1..=MAX_GRID).contains(&options.grid) {
        return Err(ExperimentError::OutOfRange {
            name: "grid",
            value: options.grid as f64,
            limit: "1 to MAX_GRID = 100 cells per side",
        });
    }
    progress.begin("baselines", trial_count(options)?, "trials");
    let mut rows = Vec::new();
    for condition in options.conditions() {
        match condition.scenario(options.grid, options.seed)? {
            Some(s) => {
                for controller in ControllerKind::ALL {
                    rows.push(rigid_row(controller, condition, &s, progress)?);
                }
            }
            None => {
                let scene = Scene {
                    cells: needlesteer_fem::mesh::SWEEP_CELLS,
                    ..Scene::builtin(condition.name())?
                };
                let r_mm = scene.radius * 1e3;
                let trials = ControllerKind::ALL
                    .par_iter()
                    .map(|&c| {
                        crate::interrupt::check()?;
                        let t = tissue_trial(c, &scene);
                        progress.tick();
                        t
                    })
                    .collect::<Result<Vec<_>, ExperimentError>>()?;
                for (c, t) in ControllerKind::ALL.into_iter().zip(trials) {
                    rows.push(summarize(c, condition, vec![t], r_mm));
                }
            }
        }
    }
    progress.end("");
    Ok(BaselineTable { rows })
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_serde_forms() {
        for c in ControllerKind::ALL {
            assert_eq!(serde_json::to_value(c).unwrap(), c.name());
        }
        for c in Condition::ALL {
            assert_eq!(serde_json::to_value(c).unwrap(), c.name());
        }
    }

    /// The obstacle condition keeps only targets outside every sphere, and every rigid
    /// condition parses at the grid asked for.
    #[test]
    fn conditions_build_their_scenarios() {
        for c in Condition::ALL {
            match c.scenario(4, Some(7)).unwrap() {
                Some(s) => {
                    assert_eq!(s.file.seed, 7);
                    if c != Condition::Obstacles {
                        assert_eq!(s.targets.len(), 16, "{c:?}");
                    }
                }
                None => assert!(c.is_tissue()),
            }
        }
        // On a 20 x 20 grid some targets of region R lie inside a sphere.
        let s = Condition::Obstacles.scenario(20, None).unwrap().unwrap();
        assert!(s.targets.len() < 400);
        assert!(s.targets.iter().all(|t| s.workspace.admits(t)));
    }
}
