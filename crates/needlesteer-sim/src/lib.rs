//! # needlesteer-sim
//!
//! Simulators that close the loop around the controller.
//!
//! * [`tissue`]: the rigid-tissue simulator. It executes each command with the exact
//!   kinematic model of Section III-B (the screw exponential), with its own true curvature
//!   radius, and images the exact tip pose and target.
//! * [`builder`]: [`Trial`], a rigid-tissue trial in one expression; [`prelude`] is the
//!   one `use` a study needs.
//! * [`plant`]: the [`Plant`] trait every simulator implements: observe, execute, truth.
//! * [`policy`]: the [`Policy`] trait that closes the loop: the controller, or an
//!   open-loop [`Replay`] of planned commands.
//! * [`trial`]: the one runner of every trial, for any plant and policy; records the
//!   trace, per-step timing and branch-and-bound node counts.
//!
//! ## Units and frames
//! Lengths are in the controller's unit (default: units of the curvature radius `r`).
//! World coordinates: the needle starts at the origin, heading `+z`, bevel `+y`, unless a
//! start pose is given.
//!
//! Randomness: the runner takes the trial's generator and hands it to the plant
//! (`&mut dyn RngCore`), so each trial draws from its own seeded stream
//! ([`trial_rng`]). The exact model draws nothing.
#![warn(missing_docs)]

pub mod builder;
pub mod error;
pub mod perturbation;
pub mod plant;
pub mod policy;
pub mod prelude;
pub mod tissue;
pub mod trial;

pub use builder::Trial;
pub use error::SimError;
pub use perturbation::{
    Deflection, DeflectionScaling, Perturbations, PoseNoise, PositionSpread, TargetNoise, TwistLag,
};
pub use plant::{Executed, Plant, Truth};
pub use policy::{Policy, Replay};
pub use tissue::RigidTissue;
pub use trial::{
    region_r_grid, run_observed, run_trial, trial_rng, Observer, TraceRow, TrialConfig,
    TrialResult, Unobserved, MAX_INSERTION, MAX_ITERATIONS, MAX_TRACE_ROWS,
};

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
