//! The rigid-tissue simulator: the true needle and target under the exact kinematic
//! model (Section III-B).

use crate::SimError;
use nalgebra::Point3;
use needlesteer_control::{Command, Estimate, Workspace};
use needlesteer_math::{kinematics::advance, Pose};
use rand::Rng;

/// The true state of a needle in rigid tissue.
///
/// Commands are executed with the screw exponential `exp(d V̂)` using the *true*
/// curvature radius (which a perturbation study may set different from the
/// controller's model). Imaging returns the exact tip pose and target.
#[derive(Debug, Clone)]
pub struct RigidTissue {
    /// True tip pose (tip frame → world).
    pub tip: Pose,
    /// True target position.
    pub target: Point3<f64>,
    /// True curvature radius `r̃` of the needle in this tissue.
    pub radius: f64,
    /// Total length inserted so far.
    pub inserted: f64,
    /// The true workspace (bounds and obstacles), for measuring clearance.
    pub workspace: Workspace,
}

impl RigidTissue {
    /// A needle at `tip` with true radius `radius` (> 0) and a target at `target`.
    pub fn new(tip: Pose, target: Point3<f64>, radius: f64) -> Result<Self, SimError> {
        if !(radius.is_finite() && radius > 0.0) {
            return Err(SimError::InvalidParameter {
                name: "radius",
                value: radius,
                expected: "a finite number > 0",
            });
        }
        for v in target.coords.iter().chain(tip.translation.vector.iter()) {
            if !v.is_finite() {
                return Err(SimError::InvalidParameter {
                    name: "start or target coordinate",
                    value: *v,
                    expected: "a finite number",
                });
            }
        }
        Ok(Self {
            tip,
            target,
            radius,
            inserted: 0.0,
            workspace: Workspace::unbounded(),
        })
    }

    /// The same tissue with true workspace `workspace`.
    pub fn with_workspace(mut self, workspace: Workspace) -> Self {
        self.workspace = workspace;
        self
    }

    /// Signed clearance of the true tip from the workspace boundary and obstacles
    /// (positive when admissible, `+∞` when unbounded).
    pub fn clearance(&self) -> f64 {
        self.workspace
            .clearance(&Point3::from(self.tip.translation.vector))
    }

    /// The imaging system's report. Exact for this simulator; the generator is where
    /// imaging-noise models draw from.
    pub fn image(&self, _rng: &mut impl Rng) -> Estimate {
        Estimate {
            tip: self.tip,
            target: self.target,
        }
    }

    /// Inserts `distance` at constant `twist` with the exact model.
    pub fn insert(&mut self, twist: f64, distance: f64) {
        self.tip = advance(&self.tip, self.radius, twist, distance);
        self.inserted += distance;
    }

    /// Executes `command`, in sub-steps no longer than `max_substep`, calling `visit`
    /// after each sub-step (for tracing).
    pub fn execute(
        &mut self,
        command: &Command,
        max_substep: f64,
        _rng: &mut impl Rng,
        mut visit: impl FnMut(&Self),
    ) {
        let n = (command.insertion / max_substep).ceil().max(1.0) as usize;
        let ds = command.insertion / n as f64;
        for _ in 0..n {
            self.insert(command.twist_rate, ds);
            visit(self);
        }
    }

    /// Distance from the true tip to the true target.
    pub fn error(&self) -> f64 {
        (self.tip.translation.vector - self.target.coords).norm()
    }
}
