//! The controllers of the comparison: the baselines and the helical MPC's settings.

use crate::ExperimentError;
use needlesteer_control::{
    Controller, ControllerConfig, DutyCycling, EstimatorConfig, EstimatorKind, SlidingMode,
    Workspace,
};
use needlesteer_sim::Policy;
use serde::{Deserialize, Serialize};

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
