//! State estimation between the imaging system and the controller: a Kalman filter
//! of the target position, an error-state Kalman filter of the tip pose on SE(3) whose
//! process model is the commanded motion, and an online estimate of the curvature
//! radius. The filters learn their noise levels from the images
//! ([`noise::ResidualNoise`]) unless the user gives them.

pub mod config;
pub mod curvature;
pub mod noise;
pub mod pipeline;
pub mod pose;
pub mod target;

pub use config::{EstimatorConfig, EstimatorKind};
pub use curvature::CurvatureEstimate;
pub use noise::ResidualNoise;
pub use pipeline::Estimator;
pub use pose::PoseFilter;
pub use target::TargetFilter;
