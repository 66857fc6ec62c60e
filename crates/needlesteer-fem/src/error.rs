//! The error type of the FEM layer.

/// Errors of meshes, materials and solves.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FemError {
    /// A parameter is out of range.
    #[error("invalid {name} = {value}: {expected}")]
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
