//! The command line: its commands.

use super::{
    BenchArgs, CalibrateArgs, DemoArgs, ExperimentArgs, HelixArgs, MergeArgs, ReproduceArgs,
    RunArgs, SteerArgs, TissueArgs, ViewArgs,
};
use clap::{Parser, Subcommand};

/// Closed-loop steering of bevel-tip flexible needles along helical paths
/// (Hauser et al., RSS 2009).
///
/// Frames: the needle starts at the origin heading +z with the bevel along +y; with no
/// twist it bends toward -y. Lengths are in units of --radius (default 1: units of the
/// curvature radius r). Twist rates are in rad per length unit.
#[derive(Debug, Parser)]
#[command(name = "needlesteer", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a demonstration: one readable trial and a small accuracy sweep over region R.
    Demo(DemoArgs),
    /// Tip frame after inserting --distance at constant --twist from the identity.
    Helix(HelixArgs),
    /// Run closed-loop rigid-tissue trials toward one target or a file of targets.
    Steer(SteerArgs),
    /// Measure controller-iteration latency on a fixed, documented suite of trials.
    Bench(BenchArgs),
    /// Run one experiment: the paper's table1, table2, fig4, fig5, fig7 and fig9, or
    /// baselines or mesh-convergence, each with its own flags.
    Experiment(ExperimentArgs),
    /// Reproduce every table and figure of the paper, rigid and deformable tissue, into
    /// DIR/REPORT.md.
    Reproduce(ReproduceArgs),
    /// Run a study described by a scenario file (TOML; see scenarios/).
    Run(RunArgs),
    /// Merge the partial results of sharded runs into the same outputs as one run.
    Merge(MergeArgs),
    /// Run a deformable-tissue (FEM) trial: closed-loop control or open-loop execution.
    Tissue(TissueArgs),
    /// Measure the needle's turning radius in free insertion into homogeneous tissue.
    CalibrateNeedle(CalibrateArgs),
    /// Write a self-contained 3D viewer page (HTML, works offline) of the trials and
    /// sweeps in the output folder of steer --out, tissue --out, run --out or reproduce.
    View(ViewArgs),
}
