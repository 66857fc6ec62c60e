//! The error type of the experiments layer.

use needlesteer_control::ControlError;
use needlesteer_sim::SimError;

/// Errors of scenarios, sweeps, figures and reports.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExperimentError {
    /// A scenario file is malformed or holds a bad value.
    #[error("{origin}{}: {message}", line.map(|l| format!(" line {l}")).unwrap_or_default())]
    Scenario {
        /// Where the scenario came from (a path or a built-in name).
        origin: String,
        /// The line of the problem, when known.
        line: Option<usize>,
        /// What is wrong and what was expected.
        message: String,
    },
    /// A shard specification is not `I/N` with `0 ≤ I < N`.
    #[error("invalid shard '{0}': expected I/N with 0 <= I < N")]
    InvalidShard(String),
    /// Partial results do not fit together.
    #[error("cannot merge: {0}")]
    Merge(String),
    /// An unknown experiment name.
    #[error("unknown experiment '{0}': expected one of table1, table2, fig4, fig5, fig7")]
    UnknownExperiment(String),
    /// Drawing a figure failed.
    #[error("figure {path}: {message}")]
    Figure {
        /// The figure's path.
        path: String,
        /// The backend's message.
        message: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// (De)serialising results failed.
    #[error("{path}: {message}")]
    Format {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// An output folder could not be created (the user's `--out`).
    #[error("cannot create the output folder {path}: {source}")]
    OutputDir {
        /// The folder.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A parameter of an experiment beyond its documented limit.
    #[error("invalid {name} = {value}: expected {limit}")]
    OutOfRange {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The limit, by name and value.
        limit: &'static str,
    },
    /// A mesh file could not be parsed (truncated, corrupt, or of an unknown format).
    #[error("mesh file {path}: {message}")]
    MeshRead {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A mesh file was read but its mesh was refused (open or inconsistently oriented,
    /// with the first bad edge; a non-finite vertex; too many triangles).
    #[error("mesh file {path}: {source}")]
    MeshInvalid {
        /// The file.
        path: String,
        /// Why the mesh was refused.
        #[source]
        source: ControlError,
    },
    /// The user interrupted the run (Ctrl-C, [`crate::interrupt`]).
    #[error("interrupted")]
    Interrupted,
    /// From the controller.
    #[error(transparent)]
    Control(#[from] ControlError),
    /// From the simulator.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// From the FEM simulator.
    #[error(transparent)]
    Fem(#[from] needlesteer_fem::FemError),
}

impl ExperimentError {
    /// Whether the error is the user's input (a scenario or scene file, a shard, a merge
    /// of mismatched parts, an unknown name, an invalid parameter) rather than a failure
    /// of the run (I/O, a figure, a solver). Command-line tools exit with code 2 for
    /// these.
    pub fn is_input(&self) -> bool {
        match self {
            ExperimentError::Scenario { .. }
            | ExperimentError::InvalidShard(_)
            | ExperimentError::Merge(_)
            | ExperimentError::UnknownExperiment(_)
            | ExperimentError::OutOfRange { .. }
            | ExperimentError::OutputDir { .. }
            | ExperimentError::MeshRead { .. }
            | ExperimentError::MeshInvalid { .. } => true,
            ExperimentError::Control(c) => c.is_input(),
            ExperimentError::Sim(e) => e.is_input(),
            ExperimentError::Fem(e) => e.is_input(),
            _ => false,
        }
    }
}
