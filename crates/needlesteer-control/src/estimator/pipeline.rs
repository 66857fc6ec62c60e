//! The estimator as the controller runs it: raw image in, filtered estimate out, the
//! commanded motion recorded in between.

use super::{CurvatureEstimate, EstimatorConfig, EstimatorKind, PoseFilter, TargetFilter};
use crate::step::{Command, Estimate};
use needlesteer_math::Pose;

/// The filters of one trial, as configured.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimator {
    config: EstimatorConfig,
    radius: f64,
    target: TargetFilter,
    pose: PoseFilter,
    curvature: CurvatureEstimate,
    /// The last raw image's orientation and the insertion commanded from it.
    last: Option<(nalgebra::UnitQuaternion<f64>, f64)>,
}

impl Estimator {
    /// The estimator `config` for a needle of model radius `radius`.
    pub fn new(config: EstimatorConfig, radius: f64) -> Self {
        Self {
            target: TargetFilter::new(radius, config.target_sigma),
            pose: PoseFilter::new(
                radius,
                config.position_sigma,
                config.orientation_sigma_deg.map(f64::to_radians),
            ),
            curvature: CurvatureEstimate::new(radius),
            last: None,
            config,
            radius,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &EstimatorConfig {
        &self.config
    }

    /// Forgets the trial.
    pub fn reset(&mut self) {
        *self = Self::new(self.config, self.radius);
    }

    /// Takes the raw image and returns what the controller acts on.
    pub fn filter(&mut self, raw: &Estimate) -> Estimate {
        if self.config.curvature {
            if let Some((orientation, insertion)) = self.last.take() {
                let bend = (orientation.inverse() * raw.tip.rotation).scaled_axis().x;
                self.curvature.update(bend, insertion);
            }
        }
        match self.config.kind {
            EstimatorKind::None => *raw,
            EstimatorKind::Kalman => Estimate {
                tip: self.pose.update(&raw.tip),
                target: self.target.update(raw.target),
            },
        }
    }

    /// Records the command about to run from raw image `raw`, and the motion (tip frame
    /// before → after) the controller predicts for it.
    pub fn commanded(&mut self, raw: &Estimate, command: &Command, motion: Pose) {
        self.last = Some((raw.tip.rotation, command.insertion));
        self.pose.commanded(motion);
    }

    /// The estimated curvature radius, when curvature estimation is on.
    pub fn radius(&self) -> Option<f64> {
        self.config.curvature.then(|| self.curvature.radius())
    }

    /// The target filter.
    pub fn target_filter(&self) -> &TargetFilter {
        &self.target
    }

    /// The pose filter.
    pub fn pose_filter(&self) -> &PoseFilter {
        &self.pose
    }
}
