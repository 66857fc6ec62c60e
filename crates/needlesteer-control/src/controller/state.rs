//! The [`Controller`] and the state it carries from one iteration to the next.

use crate::config::ControllerConfig;
use crate::estimator::{Estimator, EstimatorConfig};
use crate::lag::LagTracker;
use crate::stall::StallWatch;
use crate::step::Selected;
use crate::workspace::Truncation;
use crate::{ControlError, Maneuver, ProposalSet, Workspace};

/// The model-predictive helical controller. Holds the proposal set and the state that
/// carries over between iterations (previous selection, maneuver phase).
#[derive(Debug, Clone)]
pub struct Controller {
    pub(super) config: ControllerConfig,
    pub(super) proposals: ProposalSet,
    pub(super) maneuver: Option<Maneuver>,
    pub(super) workspace: Workspace,
    pub(super) previous: Selected,
    pub(super) phase: Option<f64>,
    /// Iterations since the start of the trial: the refinement probes one end of its
    /// bracket on even ones and the other on odd ones.
    pub(super) iterations: u64,
    /// Insertion from the current tip to the previous selection's closest point, if the
    /// needle followed its plan (the plan's remainder), length units.
    pub(super) ahead: Option<f64>,
    pub(super) stall: StallWatch,
    pub(super) lag: Option<LagTracker>,
    pub(super) estimator: Estimator,
    /// The curvature radius the predictions use: `config.radius`, or its online
    /// estimate.
    pub(super) radius: f64,
}

impl Controller {
    /// A controller with `config`, validated.
    pub fn new(config: ControllerConfig) -> Result<Self, ControlError> {
        config.validate()?;
        let proposals = ProposalSet::new(config.radius, config.max_twist, config.helices)?;
        let maneuver = if config.maneuver && config.max_twist > 0.0 {
            Some(Maneuver::new(config.radius, config.max_twist)?)
        } else {
            None
        };
        Ok(Self {
            proposals,
            maneuver,
            workspace: Workspace::unbounded(),
            previous: Selected::None,
            phase: None,
            iterations: 0,
            ahead: None,
            stall: StallWatch::new(),
            lag: config.lag_compensation.then(|| {
                LagTracker::new(
                    config.radius,
                    config
                        .lag_eta_deg_per_r
                        .map(|d| d.to_radians() / config.radius),
                )
            }),
            estimator: Estimator::new(EstimatorConfig::default(), config.radius),
            radius: config.radius,
            config,
        })
    }

    /// The same controller with state estimation `estimator` between the images and the
    /// selection ([`crate::estimator`]).
    pub fn with_estimator(mut self, estimator: EstimatorConfig) -> Result<Self, ControlError> {
        estimator.validate()?;
        self.estimator = Estimator::new(estimator, self.config.radius);
        Ok(self)
    }

    /// The estimator.
    pub fn estimator(&self) -> &Estimator {
        &self.estimator
    }

    /// The curvature radius the predictions use (the configured one, or its online
    /// estimate).
    pub fn model_radius(&self) -> f64 {
        self.radius
    }

    /// Uses curvature radius `radius` for the predictions from now on, rebuilding the
    /// proposals when it has moved by more than 0.1 %.
    pub(super) fn set_model_radius(&mut self, radius: f64) -> Result<(), ControlError> {
        if (radius / self.radius - 1.0).abs() <= 1e-3 {
            return Ok(());
        }
        self.rebuild(radius)
    }

    /// Rebuilds the proposals and the maneuver for curvature radius `radius`.
    fn rebuild(&mut self, radius: f64) -> Result<(), ControlError> {
        let cfg = &self.config;
        self.proposals.rebuild(radius, cfg.max_twist)?;
        if let Some(m) = &mut self.maneuver {
            *m = Maneuver::new(radius, cfg.max_twist)?;
        }
        self.radius = radius;
        Ok(())
    }

    /// The same controller, restricted to `workspace` (Section V-D): every proposal is
    /// truncated where it could leave the bounds or touch an obstacle.
    pub fn with_workspace(mut self, workspace: Workspace) -> Self {
        self.workspace = workspace;
        self
    }

    /// The workspace the controller keeps the needle in.
    pub fn workspace(&self) -> &Workspace {
        &self.workspace
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The constant-twist proposal set.
    pub fn proposals(&self) -> &ProposalSet {
        &self.proposals
    }

    /// Forgets the state of the previous trial.
    pub fn reset(&mut self) {
        self.previous = Selected::None;
        self.iterations = 0;
        self.ahead = None;
        self.phase = None;
        self.stall = StallWatch::new();
        if let Some(l) = &mut self.lag {
            l.reset();
        }
        self.estimator.reset();
        if self.radius != self.config.radius {
            // The configured radius is valid: it built the first proposals.
            let _ = self.rebuild(self.config.radius);
        }
    }

    /// The longest insertion a proposal may predict.
    pub(super) fn horizon(&self) -> f64 {
        self.config.horizon.unwrap_or(f64::INFINITY)
    }

    /// How proposals are truncated to the workspace: to `ε`, keeping the margin.
    pub(super) fn truncation(&self) -> Truncation {
        Truncation {
            tolerance: self.config.epsilon,
            margin: self.config.margin,
        }
    }
}
