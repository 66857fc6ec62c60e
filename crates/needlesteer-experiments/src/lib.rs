//! # needlesteer-experiments
//!
//! The experiments and I/O layer: user scenarios in TOML ([`scenario`]) and target lists
//! in CSV ([`targets`]), anatomy meshes in STL and OBJ ([`anatomy`]), parallel, shardable sweeps ([`sweep`]), the paper's tables and
//! figures ([`paper`], [`figures`]), the deformable-tissue experiments
//! ([`deformable`]), the baseline controllers side by side with ours ([`baselines`]),
//! the whole reproduction ([`mod@reproduce`]) and its report
//! ([`report`]), every experiment behind one interface ([`experiment`]) presented by one
//! renderer ([`render`]), the 3D viewer pages ([`view`]), with progress reported through [`progress`] and shared statistics in
//! [`stats`].
//!
//! Lengths are in units of the curvature radius `r` unless a scenario sets another
//! `needle.radius`; errors are reported in % r.
#![warn(missing_docs)]

pub mod anatomy;
pub mod baselines;
pub mod deformable;
pub mod error;
pub mod experiment;
pub mod figures;
pub mod interrupt;
pub mod overrides;
pub mod paper;
pub mod progress;
pub mod render;
pub mod report;
pub mod reproduce;
pub mod scenario;
pub mod stamp;
pub mod stats;
pub mod sweep;
pub mod targets;
mod toml_file;
pub mod view;

pub use error::ExperimentError;
pub use overrides::Overrides;
pub use progress::{Progress, Silent};
pub use reproduce::{reproduce, ReproduceOptions, Reproduced};
pub use scenario::Scenario;
pub use sweep::{run_scenario, Shard, Summary, TrialRecord};
