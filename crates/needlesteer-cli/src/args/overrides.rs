//! Overrides of a scenario's controller and estimator.

use super::finite;
use clap::{Args, ValueEnum};

/// Overrides of a scenario's controller and estimator (extensions of the paper).
#[derive(Debug, Args, Clone, Default)]
pub struct OverrideArgs {
    /// Predict every proposal under twist lag, with its band rate estimated online
    /// unless --lag-eta gives it ([controller] lag_compensation = true).
    #[arg(long)]
    pub lag_compensation: bool,
    /// The twist lag's band rate eta >= 0, degrees per r (implies --lag-compensation).
    #[arg(long, value_name = "DEG_PER_R", allow_hyphen_values = true, value_parser = finite)]
    pub lag_eta: Option<f64>,
    /// Filter the images before the controller ([estimator] kind).
    #[arg(long, value_enum, value_name = "KIND")]
    pub estimator: Option<EstimatorChoice>,
    /// Estimate the curvature radius online from the imaged bending ([estimator]
    /// curvature = true).
    #[arg(long)]
    pub estimate_curvature: bool,
}

/// The estimator of --estimator.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum EstimatorChoice {
    /// The raw images (the paper's controller).
    None,
    /// Kalman filters of the target and of the tip pose.
    Kalman,
}

impl OverrideArgs {
    /// The library's overrides from the command line's.
    pub fn library(&self) -> needlesteer_experiments::Overrides {
        use needlesteer_control::EstimatorKind;
        needlesteer_experiments::Overrides {
            lag_compensation: self.lag_compensation || self.lag_eta.is_some(),
            lag_eta_deg_per_r: self.lag_eta,
            estimator: self.estimator.map(|e| match e {
                EstimatorChoice::None => EstimatorKind::None,
                EstimatorChoice::Kalman => EstimatorKind::Kalman,
            }),
            estimate_curvature: self.estimate_curvature,
        }
    }
}
