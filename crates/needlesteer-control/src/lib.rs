//! # needlesteer-control
//!
//! The model-predictive helical controller of Hauser et al. (RSS 2009), Section IV-A:
//! every iteration it **proposes** trajectories from the estimated tip pose (constant-twist
//! helices and the alternating-twist maneuver), **selects** the one whose closest point
//! to the target is nearest (branch and bound, Section V), and **executes** it for one
//! refresh distance. It stops when no proposal improves the distance by more than `ε`.
//!
//! ## Units and frames
//! Lengths are in units of the curvature radius `r` unless you choose another unit for
//! [`ControllerConfig::radius`]; twist rates are radians per that length unit. Poses map
//! tip-frame coordinates to world coordinates; the tip frame has `z` forward and `y` the
//! bevel direction (the needle bends toward `-y`).
//!
//! ```
//! use needlesteer_control::{Controller, ControllerConfig, Estimate, Step};
//! use needlesteer_math::{kinematics::advance, Pose};
//! use nalgebra::Point3;
//!
//! let mut controller = Controller::new(ControllerConfig::default()).unwrap();
//! let target = Point3::new(0.0, -1.0, 3.0);
//! let mut tip = Pose::identity();
//! loop {
//!     match controller.step(&Estimate { tip, target }).unwrap() {
//!         Step::Insert { command, .. } => {
//!             tip = advance(&tip, 1.0, command.twist_rate, command.insertion);
//!         }
//!         Step::Done { .. } => break,
//!     }
//! }
//! let error = (tip.translation.vector - target.coords).norm();
//! assert!(error < 0.01, "final error {error} r");
//! ```
#![warn(missing_docs)]

pub mod baseline;
pub mod budget;
pub mod config;
pub mod controller;
pub mod error;
pub mod estimator;
pub mod lag;
pub mod maneuver;
pub mod proposal;
pub mod stall;
pub mod step;
pub mod workspace;

pub use baseline::{DutyCycling, SlidingMode};
pub use config::{ControllerConfig, StepPolicy, MAX_COORDINATE, MAX_HELICES, MAX_TWIST};
pub use controller::Controller;
pub use error::ControlError;
pub use estimator::{EstimatorConfig, EstimatorKind};
pub use lag::LagTracker;
pub use maneuver::{Maneuver, ManeuverSearch};
pub use proposal::ProposalSet;
pub use stall::{StallRule, StallState, StallWatch};
pub use step::{Command, Estimate, Selected, Step, StepReport, Termination};
pub use workspace::{Shape, Truncation, Workspace};
