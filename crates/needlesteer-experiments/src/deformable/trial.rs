//! One deformable-tissue trial: closed-loop control or open-loop replay of the rigid
//! plan, through the same runner as every rigid trial.

use super::observer::{boundary_grid, Observer, Recorder, TissueTraceRow};
use super::plan::{plan_rigid, Plan};
use super::scene::{cube_workspace, Mode, Scene};
use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::{Controller, Termination};
use needlesteer_fem::embedding::locate_rest;
use needlesteer_fem::{Drive, FemPlant, Insertion, Tissue};
use needlesteer_sim::{run_observed, trial_rng, Policy, TrialConfig};
use serde::Serialize;
use std::time::Instant;

/// The outcome of a deformable trial. Lengths in mm in the `_mm` fields.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrialOutcome {
    /// Scene name.
    pub scenario: String,
    /// `closed` or `open`.
    pub mode: Mode,
    /// Tip–target distance at the end, mm.
    pub final_error_mm: f64,
    /// Mesh nodes.
    pub nodes: usize,
    /// Mesh tetrahedra.
    pub tets: usize,
    /// Time steps.
    pub steps: usize,
    /// Simulated time, s.
    pub sim_time_s: f64,
    /// Wall time, s.
    pub wall_time_s: f64,
    /// Inserted length, mm.
    pub inserted_length_mm: f64,
    /// Why the trial ended (`converged`, `blocked`, `length_limit`, `plan_complete`,
    /// `left_tissue`).
    pub termination: Termination,
    /// Controller iterations (closed loop).
    pub controller_iterations: usize,
    /// Open loop: the final error of the plan in the rigid model, mm.
    pub plan_error_mm: Option<f64>,
    /// How far the target moved, mm.
    pub target_displacement_mm: f64,
    /// Smallest element volume ratio over the trial (no inversion if > 0).
    pub min_volume_ratio: f64,
    /// Largest tip force, N.
    pub max_tip_force_n: f64,
    /// Largest total friction force on the shaft, N.
    pub max_friction_n: f64,
    /// Total rotation commanded at the base, rad.
    pub rotation_rad: f64,
    /// Largest lag of the tip's roll behind the base's over the trial, degrees (0
    /// without shaft torsion).
    pub max_lag_deg: f64,
    /// Wall time of every controller call, s.
    #[serde(skip)]
    pub controller_times_s: Vec<f64>,
    /// Final needle path from the guide to the front, m.
    #[serde(skip)]
    pub needle: Vec<Point3<f64>>,
    /// Final target position, m.
    #[serde(skip)]
    pub target: Point3<f64>,
    /// The path predicted at the start (closed loop: the first selected helix; open
    /// loop: the rigid plan), m.
    #[serde(skip)]
    pub predicted: Vec<Point3<f64>>,
    /// The deformed boundary grid lines of the cube at the end, m.
    #[serde(skip)]
    pub grid: Vec<Vec<Point3<f64>>>,
    /// The trace: one row per controller refresh (closed) or replayed command (open),
    /// and a last row at the end.
    #[serde(skip)]
    pub trace: Vec<TissueTraceRow>,
    /// Wall time of every simulation step (needle coupling and tissue solve), s.
    #[serde(skip)]
    pub step_times_s: Vec<f64>,
    /// The tissue solver's cumulative phase timings.
    #[serde(skip)]
    pub timings: needlesteer_fem::StepTimings,
    /// Symbolic analyses of the tissue's system (1 + one per factorization after the
    /// pattern grew).
    pub analyses: usize,
}

/// The needle at the scene's entry, in its tissue, toward its embedded target.
fn fem_plant(scene: &Scene) -> Result<FemPlant, ExperimentError> {
    let mut tissue = Tissue::paper_cube(scene.cells, scene.material)?;
    tissue.set_step_threads(scene.step_threads);
    let target = locate_rest(&tissue, &scene.target).ok_or_else(|| ExperimentError::Scenario {
        origin: scene.name.clone(),
        line: None,
        message: "the target is outside the tissue".into(),
    })?;
    let insertion = Insertion::new(
        tissue,
        scene.needle,
        scene.entry,
        scene.heading,
        scene.bevel,
    )?;
    let drive = Drive {
        speed: scene.speed,
        time_step: scene.time_step,
    };
    let mut plant = FemPlant::new(insertion, target, drive)?.with_roll_imaged(scene.roll_imaged);
    if let Some(noise) = scene.imaging {
        plant = plant.with_imaging(noise);
    }
    if let Some(t) = scene.torsion {
        plant = plant.with_torsion(t)?;
    }
    Ok(plant)
}

/// A trial's policy, its open-loop plan if any, and the insertion it is expected to
/// take (m, for progress).
type PolicyOf = (Box<dyn Policy>, Option<Plan>, f64);

/// The controller (closed loop) or the replay of the rigid plan (open loop).
fn policy(scene: &Scene, mode: Mode) -> Result<PolicyOf, ExperimentError> {
    Ok(match mode {
        Mode::Closed => {
            let controller = Controller::new(scene.controller.clone())?
                .with_workspace(cube_workspace())
                .with_estimator(scene.estimator)?;
            let expected = (scene.target - scene.entry).norm() * 1.15;
            (Box::new(controller), None, expected)
        }
        Mode::Open => {
            let plan = plan_rigid(scene)?;
            let expected = plan.replay.length();
            (Box::new(plan.replay.clone()), Some(plan), expected)
        }
    })
}

/// Runs one trial of `scene` in `mode`; `frame_spacing` (m) spaces the snapshots handed
/// to `observer` between the start and the end (`None`: the start and the end only).
///
/// Closed loop: the controller (Section IV, `r` = the scene's radius, workspace = the
/// tissue cube) is imaged at every refresh. Open loop: the rigid plan's commands are
/// replayed with no feedback. Either way the trial is [`needlesteer_sim::run_trial`]
/// on a [`FemPlant`], with the scene's insertion limit.
pub fn run_trial_fem(
    scene: &Scene,
    mode: Mode,
    frame_spacing: Option<f64>,
    observer: &mut dyn Observer,
) -> Result<TrialOutcome, ExperimentError> {
    let (mut policy, plan, expected) = policy(scene, mode)?;
    run(
        scene,
        mode,
        (policy.as_mut(), plan, expected),
        frame_spacing,
        observer,
    )
}

/// Runs one closed-loop trial of `scene` with `policy` in place of the scene's
/// controller (a baseline, already configured in SI): the same tissue, needle, imaging
/// and insertion limit. The outcome's mode is `closed`.
pub fn run_policy_fem(
    scene: &Scene,
    policy: &mut dyn Policy,
    frame_spacing: Option<f64>,
    observer: &mut dyn Observer,
) -> Result<TrialOutcome, ExperimentError> {
    let expected = (scene.target - scene.entry).norm() * 1.15;
    run(
        scene,
        Mode::Closed,
        (policy, None, expected),
        frame_spacing,
        observer,
    )
}

/// The trial of `scene` with its policy, its open-loop plan (if any) and expected
/// insertion.
fn run(
    scene: &Scene,
    mode: Mode,
    (policy, plan, expected): (&mut dyn Policy, Option<Plan>, f64),
    frame_spacing: Option<f64>,
    observer: &mut dyn Observer,
) -> Result<TrialOutcome, ExperimentError> {
    let wall = Instant::now();
    let mut plant = fem_plant(scene)?;
    let (nodes, tets) = {
        let t = plant.insertion().tissue();
        (t.positions().len(), t.mesh().tets.len())
    };
    let predicted = plan.as_ref().map(|p| p.path.clone()).unwrap_or_default();
    let mut recorder = Recorder::new(
        observer,
        scene.radius,
        frame_spacing,
        expected,
        predicted,
        plan.is_none(),
    );
    let cfg = TrialConfig {
        max_insertion: scene.max_insertion,
        ..TrialConfig::for_radius(scene.radius)
    };
    // Only the imaging noise draws random numbers.
    let r = run_observed(
        policy,
        &mut plant,
        &cfg,
        &mut trial_rng(scene.seed, 0),
        &mut recorder,
    )?;
    if let Some(e) = recorder.error.take() {
        return Err(e);
    }
    crate::interrupt::check()?;
    let ins = plant.insertion();
    let goal = plant.target();
    Ok(TrialOutcome {
        scenario: scene.name.clone(),
        mode,
        final_error_mm: r.final_error * 1e3,
        nodes,
        tets,
        steps: plant.steps(),
        sim_time_s: ins.time(),
        wall_time_s: wall.elapsed().as_secs_f64(),
        inserted_length_mm: r.inserted_length * 1e3,
        termination: r.termination,
        controller_iterations: if plan.is_none() { r.iterations } else { 0 },
        plan_error_mm: plan.as_ref().map(|p| p.error * 1e3),
        target_displacement_mm: (goal - scene.target).norm() * 1e3,
        min_volume_ratio: ins.min_volume_ratio().min(ins.tissue().min_volume_ratio()),
        max_tip_force_n: plant.max_tip_force(),
        max_friction_n: plant.max_friction(),
        rotation_rad: r.rotation,
        max_lag_deg: plant.max_slack().to_degrees(),
        controller_times_s: r.step_times_s,
        needle: ins.path_points(),
        target: goal,
        predicted: recorder.initial_predicted,
        grid: boundary_grid(ins.tissue()),
        trace: recorder.trace,
        step_times_s: plant.step_times_s().to_vec(),
        timings: ins.tissue().timings(),
        analyses: ins.tissue().symbolic_analyses(),
    })
}
