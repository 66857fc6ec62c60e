//! The experiments behind one interface: each is its options, then a run, then a typed
//! serde result, which [`crate::render::Render`] presents.

use crate::baselines::{self, BaselineOptions, BaselineTable};
use crate::deformable::{mesh_convergence, write_fig9, Convergence, ConvergenceSetup, Fig9Summary};
use crate::paper::{self, Experiment, Finished, Partial};
use crate::progress::Progress;
use crate::render::Render;
use crate::reproduce::run_trials;
use crate::{ExperimentError, Shard};
use serde::Serialize;
use std::path::PathBuf;

/// One experiment: options in, a typed result out.
pub trait RunExperiment {
    /// What the experiment is asked to do.
    type Options;
    /// What it found.
    type Output: Serialize;
    /// Runs the experiment, ticking `progress`; uses the current rayon pool.
    fn run(
        options: &Self::Options,
        progress: &dyn Progress,
    ) -> Result<Self::Output, ExperimentError>;
}

/// The baseline controllers beside the helical MPC ([`crate::baselines`]).
#[derive(Debug, Clone, Copy)]
pub struct Baselines;

impl RunExperiment for Baselines {
    type Options = BaselineOptions;
    type Output = BaselineTable;
    fn run(
        options: &BaselineOptions,
        progress: &dyn Progress,
    ) -> Result<BaselineTable, ExperimentError> {
        baselines::run(options, progress)
    }
}

/// The mesh-convergence study of the FEM trials.
#[derive(Debug, Clone, Copy)]
pub struct MeshConvergence;

impl RunExperiment for MeshConvergence {
    type Options = ConvergenceSetup;
    type Output = Convergence;
    fn run(
        options: &ConvergenceSetup,
        progress: &dyn Progress,
    ) -> Result<Convergence, ExperimentError> {
        mesh_convergence(options, progress)
    }
}

/// Figure 9's options: targets per side, and the folder of its figure and data.
#[derive(Debug, Clone, PartialEq)]
pub struct Fig9Options {
    /// Targets per side of the grid.
    pub grid: usize,
    /// Output folder.
    pub out: PathBuf,
}

/// Figure 9: deformable against rigid tissue over a slice of targets.
#[derive(Debug, Clone, Copy)]
pub struct Fig9;

impl RunExperiment for Fig9 {
    type Options = Fig9Options;
    type Output = Fig9Summary;
    fn run(options: &Fig9Options, progress: &dyn Progress) -> Result<Fig9Summary, ExperimentError> {
        write_fig9(options.grid, &options.out, progress)
    }
}

/// The options of one of the paper's experiments.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperOptions {
    /// Which.
    pub experiment: Experiment,
    /// Cells per side of every grid (`None`: each scenario file's own).
    pub grid: Option<usize>,
    /// Master seed (`None`: the files').
    pub seed: Option<u64>,
    /// Only this shard of the trials (its result is a partial one).
    pub shard: Option<Shard>,
    /// Output folder of the tables' CSVs and the figures.
    pub out: PathBuf,
}

/// What one of the paper's experiments gives: a shard's partial result, or the
/// finished tables and figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum PaperOutcome {
    /// One shard's trials, to merge with the others'.
    Partial(Box<Partial>),
    /// The whole experiment, written under the options' folder.
    Finished(Finished),
}

/// One of the paper's experiments (Tables I and II, Figures 4, 5 and 7).
#[derive(Debug, Clone, Copy)]
pub struct PaperExperiment;

impl RunExperiment for PaperExperiment {
    type Options = PaperOptions;
    type Output = PaperOutcome;
    fn run(o: &PaperOptions, progress: &dyn Progress) -> Result<PaperOutcome, ExperimentError> {
        let p = run_trials(o.experiment, o.grid, o.seed, o.shard, progress)?;
        match (o.shard, p) {
            (Some(_), Some(p)) => Ok(PaperOutcome::Partial(Box::new(p))),
            (_, p) => Ok(PaperOutcome::Finished(paper::finish(
                o.experiment,
                p.as_ref(),
                &o.out,
            )?)),
        }
    }
}

impl Render for PaperOutcome {
    /// The finished tables; nothing for a partial result.
    fn markdown(&self) -> String {
        match self {
            Self::Partial(_) => String::new(),
            Self::Finished(f) => f.markdown(),
        }
    }
}
