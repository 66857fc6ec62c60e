//! The rigid-tissue simulator: the true needle and target under the exact kinematic
//! model (Section III-B).

use crate::perturbation::{DeflectionScaling, Perturbations};
use crate::plant::{Executed, Plant, Truth};
use crate::SimError;
use nalgebra::Point3;
use needlesteer_control::{Command, Estimate, Workspace, MAX_COORDINATE};
use needlesteer_math::{finite, kinematics::screw_exp, positive, LagState, Pose};
use rand::{Rng, RngCore};

/// The true state of a needle in rigid tissue.
///
/// Commands are executed with the screw exponential `exp(d V̂)` using the *true*
/// curvature radius `radius` (set it different from the controller's model for the
/// curvature-error study of Section VI-B 4). The [`Perturbations`] add imaging noise,
/// Wiener-process deflections and twist lag; with none, imaging is exact.
#[derive(Debug, Clone)]
pub struct RigidTissue {
    /// True tip pose (tip frame → world).
    tip: Pose,
    /// True target position.
    target: Point3<f64>,
    /// True curvature radius `r̃` of the needle in this tissue.
    radius: f64,
    /// Total length inserted so far.
    inserted: f64,
    /// The true workspace (bounds and obstacles), for measuring clearance.
    workspace: Workspace,
    /// Perturbation models (none by default).
    perturbations: Perturbations,
    /// Base twist angle `θ_b` (twist lag model), radians.
    base_angle: f64,
    /// Tip twist angle `θ_t` (twist lag model), radians.
    tip_angle: f64,
}

impl RigidTissue {
    /// A needle at `tip` with true radius `radius` (> 0) and a target at `target`.
    pub fn new(tip: Pose, target: Point3<f64>, radius: f64) -> Result<Self, SimError> {
        positive("radius", radius)?;
        for v in target.coords.iter().chain(tip.translation.vector.iter()) {
            finite("start or target coordinate", *v)?;
            if v.abs() > MAX_COORDINATE * radius {
                return Err(SimError::InvalidParameter {
                    name: "start or target coordinate",
                    value: *v,
                    expected: "within the limit MAX_COORDINATE = 1e12 r",
                });
            }
        }
        Ok(Self {
            tip,
            target,
            radius,
            inserted: 0.0,
            workspace: Workspace::unbounded(),
            perturbations: Perturbations::default(),
            base_angle: 0.0,
            tip_angle: 0.0,
        })
    }

    /// True tip pose (tip frame → world).
    pub fn tip(&self) -> &Pose {
        &self.tip
    }

    /// True target position.
    pub fn target(&self) -> Point3<f64> {
        self.target
    }

    /// True curvature radius `r̃` of the needle in this tissue.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Total length inserted so far.
    pub fn inserted(&self) -> f64 {
        self.inserted
    }

    /// The true workspace.
    pub fn workspace(&self) -> &Workspace {
        &self.workspace
    }

    /// The perturbation models.
    pub fn perturbations(&self) -> &Perturbations {
        &self.perturbations
    }

    /// Base and tip twist angles `(θ_b, θ_t)` of the twist-lag model, radians.
    pub fn twist_angles(&self) -> (f64, f64) {
        (self.base_angle, self.tip_angle)
    }

    /// The same tissue with `perturbations`.
    pub fn with_perturbations(mut self, perturbations: Perturbations) -> Self {
        self.perturbations = perturbations;
        self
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

    /// The imaging system's report: the true tip pose and target, with the target and
    /// pose noise models applied if present (Section VI-B 1, 2).
    pub fn image(&self, rng: &mut impl Rng) -> Estimate {
        let p = &self.perturbations;
        Estimate {
            tip: match &p.pose_noise {
                Some(n) => n.apply(&self.tip, rng),
                None => self.tip,
            },
            target: match &p.target_noise {
                Some(n) => n.apply(&self.target, rng),
                None => self.target,
            },
        }
    }

    /// Inserts `distance` with base twist rate `twist`: the exact model, with twist lag
    /// in the closed form of [`needlesteer_math::twist_lag`] (the tip is frozen until
    /// `|θ_b − θ_t|` reaches `η L`, then rolls at the base rate less `η`), and then a
    /// deflection increment, if modelled.
    pub fn insert(&mut self, twist: f64, distance: f64, rng: &mut impl Rng) {
        let Some(lag) = self.perturbations.twist_lag else {
            let motion = screw_exp(self.radius, twist, distance);
            return self.insert_motion(&motion, distance, rng);
        };
        let state = LagState {
            slack: self.base_angle - self.tip_angle,
            inserted: self.inserted,
        };
        self.tip = state.advance_pose(&self.tip, self.radius, lag.eta, twist, distance);
        let (_, roll) = state.advance(lag.eta, twist, distance);
        self.base_angle += twist * distance;
        self.tip_angle += roll;
        self.finish_insert(distance, rng);
    }

    /// Inserts `distance` along the screw motion `motion` (its exponential, relative to
    /// the tip frame; no twist lag), then a deflection increment, if modelled.
    fn insert_motion(&mut self, motion: &Pose, distance: f64, rng: &mut impl Rng) {
        self.tip *= motion;
        self.finish_insert(distance, rng);
    }

    /// The Wiener deflection increment of an insertion of `distance`, if modelled, and
    /// the inserted length.
    fn finish_insert(&mut self, distance: f64, rng: &mut impl Rng) {
        if let Some(d) = &self.perturbations.deflection {
            if d.scaling == DeflectionScaling::Wiener {
                self.tip = d.apply(&self.tip, distance, rng);
            }
        }
        self.inserted += distance;
    }

    /// Executes `command`, in sub-steps no longer than `max_substep`, calling `visit`
    /// after each sub-step (for tracing).
    pub fn execute(
        &mut self,
        command: &Command,
        max_substep: f64,
        rng: &mut impl Rng,
        mut visit: impl FnMut(&Self),
    ) {
        let n = (command.insertion / max_substep).ceil().max(1.0) as usize;
        let ds = command.insertion / n as f64;
        // Without twist lag every sub-step is the same screw motion: one exponential
        // serves them all (the same product as one by one, so bit for bit the same).
        let step = self
            .perturbations
            .twist_lag
            .is_none()
            .then(|| screw_exp(self.radius, command.twist_rate, ds));
        for _ in 0..n {
            match &step {
                Some(m) => self.insert_motion(m, ds, rng),
                None => self.insert(command.twist_rate, ds, rng),
            }
            visit(self);
        }
        if let Some(d) = self.perturbations.deflection {
            if d.scaling == DeflectionScaling::PerRefreshLinear {
                self.tip = d.apply_scaled(&self.tip, command.insertion / d.unit, rng);
                visit(self);
            }
        }
    }
}

impl Plant for RigidTissue {
    type Error = SimError;

    fn observe(&mut self, mut rng: &mut dyn RngCore) -> Estimate {
        self.image(&mut rng)
    }

    fn execute(
        &mut self,
        command: &Command,
        max_substep: f64,
        mut rng: &mut dyn RngCore,
        visit: &mut dyn FnMut(&Self),
    ) -> Result<Executed, SimError> {
        RigidTissue::execute(self, command, max_substep, &mut rng, visit);
        Ok(Executed::Completed)
    }

    fn truth(&self) -> Truth {
        Truth {
            tip: Point3::from(self.tip.translation.vector),
            target: self.target,
            inserted: self.inserted,
            clearance: self.clearance(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perturbation::TwistLag;
    use crate::trial_rng;

    /// Twist lag: under a constant base twist the tip angle trails the base by η L, and
    /// a reversal freezes the tip until the base has turned back by 2 η L.
    #[test]
    fn twist_lag_dead_band() {
        let eta = 0.1;
        let mut t = RigidTissue::new(Pose::identity(), Point3::new(0.0, 0.0, 5.0), 1.0)
            .unwrap()
            .with_perturbations(Perturbations {
                twist_lag: Some(TwistLag { eta }),
                ..Default::default()
            });
        let mut rng = trial_rng(0, 0);
        for _ in 0..100 {
            t.insert(2.0, 0.02, &mut rng);
        }
        let lag = t.base_angle - t.tip_angle;
        assert!((lag - eta * t.inserted).abs() < 1e-12, "lag {lag}");
        // Reverse: the tip stays put while the base turns back through 2 η L.
        let tip_before = t.tip_angle;
        let base_before = t.base_angle;
        while base_before - t.base_angle < 2.0 * eta * t.inserted - 0.05 {
            t.insert(-2.0, 0.005, &mut rng);
        }
        assert!((t.tip_angle - tip_before).abs() < 1e-12);
        for _ in 0..40 {
            t.insert(-2.0, 0.005, &mut rng);
        }
        assert!(t.tip_angle < tip_before);
    }

    /// Without perturbations, imaging is exact.
    #[test]
    fn exact_imaging() {
        let t = RigidTissue::new(Pose::identity(), Point3::new(0.1, 0.2, 3.0), 1.0).unwrap();
        let e = t.image(&mut trial_rng(0, 0));
        assert_eq!(e.target, t.target);
        assert_eq!(e.tip, t.tip);
    }
}
