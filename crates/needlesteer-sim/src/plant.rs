//! The plant: what a closed loop drives. One trait for every simulator (rigid tissue,
//! FEM tissue) and, through it, for a real robot.
//!
//! A plant does three things in the loop of Section IV-A:
//! * **observe**: the imaging system's report at a refresh, an [`Estimate`] of the tip
//!   pose and the target in world coordinates (noisy, if the plant models noise);
//! * **execute**: carry out a [`Command`] (insert while twisting at the base), reporting
//!   every sub-step so a caller can trace the path and measure clearance;
//! * **truth**: what only the simulator knows, the true tip and target, the inserted
//!   length and the clearance, from which the trial's error is measured.
//!
//! Lengths and frames are the plant's own: units of `r` for [`RigidTissue`](crate::RigidTissue),
//! metres for the FEM plant. The tip frame has `z` forward and `y` the bevel direction.

use nalgebra::Point3;
use needlesteer_control::{Command, ControlError, Estimate, Termination};
use needlesteer_math::InvalidValue;
use rand::RngCore;

/// The true state of a plant, as only a simulator knows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truth {
    /// True tip position (world frame).
    pub tip: Point3<f64>,
    /// True target position (world frame; it moves in deformable tissue).
    pub target: Point3<f64>,
    /// Length inserted so far.
    pub inserted: f64,
    /// Signed clearance of the true tip from the workspace boundary and the obstacles:
    /// positive when admissible, `+∞` when the plant knows no workspace.
    pub clearance: f64,
}

impl Truth {
    /// The true tip–target distance `‖tip − target‖`.
    pub fn error(&self) -> f64 {
        (self.tip - self.target).norm()
    }
}

/// How the execution of a command ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Executed {
    /// The whole command ran; the loop goes on.
    Completed,
    /// The plant cannot go on (for example, the tip left the tissue): the trial ends
    /// with this reason.
    Stopped(Termination),
}

/// A needle in a medium that a closed loop can drive.
///
/// Randomness (imaging noise, deflections) is drawn from the generator the caller
/// passes, so every trial can draw from its own seeded stream.
pub trait Plant {
    /// The plant's error type. The loop's controller errors convert into it.
    type Error: From<ControlError> + From<InvalidValue>;

    /// The imaging system's report at this refresh.
    fn observe(&mut self, rng: &mut dyn RngCore) -> Estimate;

    /// Executes `command`, in sub-steps no longer than `max_substep` where the plant can
    /// choose its sub-steps (the FEM plant steps by its time step), calling
    /// `visit(self)` after each.
    fn execute(
        &mut self,
        command: &Command,
        max_substep: f64,
        rng: &mut dyn RngCore,
        visit: &mut dyn FnMut(&Self),
    ) -> Result<Executed, Self::Error>;

    /// The true state.
    fn truth(&self) -> Truth;
}
