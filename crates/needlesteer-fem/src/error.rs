//! The error type of the FEM layer.

/// Errors of meshes, materials and solves.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FemError {
    /// A parameter is out of range.
    #[error("invalid {name} = {value:?}: {expected}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// An element has zero or negative rest volume.
    #[error("tetrahedron {index} has non-positive rest volume {volume}")]
    DegenerateElement {
        /// Element index.
        index: usize,
        /// Its signed volume, m³.
        volume: f64,
    },
    /// A node index at or beyond the tissue's node count.
    #[error("{what} names node {index}, but the tissue has {nodes} nodes (indices below {nodes})")]
    NodeOutOfRange {
        /// What named the node.
        what: &'static str,
        /// The bad index.
        index: usize,
        /// The node count: the exclusive limit of valid indices.
        nodes: usize,
    },
    /// A per-node array with the wrong number of entries.
    #[error("{what} has {given} entries for {nodes} nodes")]
    NodeCount {
        /// The array.
        what: &'static str,
        /// Its length.
        given: usize,
        /// The node count it must match.
        nodes: usize,
    },
    /// An entry that the sparsity pattern of the system matrix does not hold (the
    /// pattern is built from every entry that is later written, so this is a broken
    /// invariant of the solver, reported rather than written elsewhere).
    #[error("the sparsity pattern has no entry at row {row}, column {col}")]
    MissingPatternEntry {
        /// Free-DOF row.
        row: usize,
        /// Free-DOF column.
        col: usize,
    },
    /// The system matrix is not positive definite (or the solver failed).
    #[error("the system matrix could not be factorized: {0}")]
    Factorization(String),
    /// The needle's cutting front would leave the tissue.
    #[error("the needle tip left the tissue at ({x}, {y}, {z}) m")]
    LeftTissue {
        /// World x, m.
        x: f64,
        /// World y, m.
        y: f64,
        /// World z, m.
        z: f64,
    },
    /// A time step produced a non-finite velocity update (a material or time step
    /// beyond what the integrator resolves); the state is left at the last finite step.
    #[error("time step {step} diverged (velocity update {value:?}): check the material constants and the time step")]
    NonFiniteStep {
        /// Steps taken before it.
        step: usize,
        /// The first non-finite value.
        value: f64,
    },
    /// An error of the controller driving the needle.
    #[error(transparent)]
    Control(#[from] needlesteer_control::ControlError),
}

impl From<needlesteer_math::InvalidValue> for FemError {
    fn from(e: needlesteer_math::InvalidValue) -> Self {
        FemError::InvalidParameter {
            name: e.name,
            value: e.value,
            expected: e.expected,
        }
    }
}

impl FemError {
    /// Whether the error is about the caller's input (a parameter or node index out of
    /// range), not a failure of the simulation.
    pub fn is_input(&self) -> bool {
        match self {
            FemError::InvalidParameter { .. }
            | FemError::NodeOutOfRange { .. }
            | FemError::NodeCount { .. } => true,
            FemError::Control(c) => c.is_input(),
            _ => false,
        }
    }
}
