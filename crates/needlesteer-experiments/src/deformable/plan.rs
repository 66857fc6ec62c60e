//! The open-loop plan: the controller run once on the rigid kinematic model (radius `r`,
//! no perturbations) from a scene's initial tip state to its initial target. The
//! commands it executed are what an open-loop robot replays.

use super::scene::{cube_workspace, Scene};
use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::{Command, Controller, ControllerConfig};
use needlesteer_sim::{run_observed, trial_rng, Observer, RigidTissue, TrialConfig};
use needlesteer_sim::{Replay, TrialResult};

/// A rigid-tissue plan: the commands to replay and the path they trace.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The executed commands, in order (m, rad/m).
    pub replay: Replay,
    /// The planned tip path, m.
    pub path: Vec<Point3<f64>>,
    /// The plan's own final error in the rigid model, m.
    pub error: f64,
}

/// Collects the commands as executed (after the length limit has cut the last).
#[derive(Default)]
struct Commands {
    executed: Vec<Command>,
    iteration: usize,
}

impl Observer<RigidTissue> for Commands {
    fn substep(&mut self, _plant: &RigidTissue, command: &Command, iteration: usize) {
        if iteration != self.iteration {
            self.iteration = iteration;
            self.executed.push(*command);
        }
    }
}

/// The rigid trial of `scene`'s controller toward its target, in the tissue cube.
pub fn rigid_trial(scene: &Scene, record_trace: bool) -> Result<TrialResult, ExperimentError> {
    let (result, _) = rigid_run(scene, record_trace)?;
    Ok(result)
}

fn rigid_run(
    scene: &Scene,
    record_trace: bool,
) -> Result<(TrialResult, Vec<Command>), ExperimentError> {
    let mut controller = Controller::new(ControllerConfig::for_radius(scene.radius))?
        .with_workspace(cube_workspace());
    let mut rigid = RigidTissue::new(scene.start_pose(), scene.target, scene.radius)?
        .with_workspace(cube_workspace());
    let cfg = TrialConfig {
        record_trace,
        max_insertion: scene.max_insertion,
        ..TrialConfig::for_radius(scene.radius)
    };
    let mut commands = Commands::default();
    // No perturbations: the generator is never drawn from.
    let r = run_observed(
        &mut controller,
        &mut rigid,
        &cfg,
        &mut trial_rng(0, 0),
        &mut commands,
    )?;
    Ok((r, commands.executed))
}

/// The open-loop plan of `scene`.
pub fn plan_rigid(scene: &Scene) -> Result<Plan, ExperimentError> {
    let (r, commands) = rigid_run(scene, true)?;
    Ok(Plan {
        replay: Replay::new(commands),
        path: r.trace.iter().map(|t| Point3::new(t.x, t.y, t.z)).collect(),
        error: r.final_error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The replayed commands add up to the plan's inserted length, and each is at most
    /// one refresh (1 mm) long.
    #[test]
    fn plan_commands_cover_the_planned_insertion() {
        let scene = Scene::builtin("fig8").unwrap();
        let plan = plan_rigid(&scene).unwrap();
        let r = rigid_trial(&scene, false).unwrap();
        assert!((plan.replay.length() - r.inserted_length).abs() < 1e-12);
        assert!(plan
            .replay
            .commands()
            .iter()
            .all(|c| c.insertion > 0.0 && c.insertion <= 0.001 + 1e-15));
        assert!(plan.error < 5e-4, "plan error {} m", plan.error);
    }
}
