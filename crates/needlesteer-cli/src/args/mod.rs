//! Command-line arguments. Lengths are in units of `--radius` (default 1, so the unit is
//! the curvature radius r); twist rates are in rad per that unit.

mod bench;
mod cli;
mod experiment;
mod finite;
mod overrides;
mod steer;
mod study;
mod tissue;

pub use bench::{BenchArgs, Suite};
pub use cli::{Cli, Command};
pub use experiment::{
    BaselinesArgs, ConvergenceArgs, ExperimentArgs, ExperimentCommand, Fig9Args, PaperArgs,
};
pub use finite::finite;
pub use overrides::OverrideArgs;
pub use steer::{ControllerArgs, ControllerChoice, DemoArgs, HelixArgs, SteerArgs};
pub use study::{MergeArgs, ReproduceArgs, RunArgs, ViewArgs};
pub use tissue::{CalibrateArgs, ModeName, TissueArgs};
