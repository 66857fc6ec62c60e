//! The comparison's runner: every controller under every condition, in parallel.

use super::summary::{counted_rigid, summarize, Counted};
use super::{
    BaselineOptions, BaselineRow, BaselineTable, Condition, ControllerKind, MAX_GRID,
    SUCCESS_FRACTION_R,
};
use crate::deformable::{cube_workspace, run_policy_fem, Quiet, Scene};
use crate::progress::Progress;
use crate::{ExperimentError, Scenario};
use needlesteer_control::Termination;
use needlesteer_sim::{Trial, Unobserved};
use rayon::prelude::*;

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
