//! The error type of the controller layer.

use needlesteer_math::{InvalidValue, MathError};

/// Errors raised by the controller for invalid configuration or input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ControlError {
    /// A configuration value is out of range.
    #[error("invalid {name} = {value:?}: {expected}")]
    InvalidConfig {
        /// The configuration key.
        name: &'static str,
        /// The value that was given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// An estimate (tip pose or target) contained NaN or infinity.
    #[error("{name} must be finite, got {value:?}")]
    NonFiniteInput {
        /// Which input.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A value beyond a documented limit of the controller.
    #[error("{name} = {value:?} exceeds the limit {limit}")]
    OutOfRange {
        /// Which input.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The limit, by name and value.
        limit: &'static str,
    },
    /// A vertex of a triangle mesh has a NaN or infinite coordinate.
    #[error("mesh vertex {vertex} has the non-finite coordinate {value:?}")]
    MeshVertex {
        /// The vertex index.
        vertex: usize,
        /// The offending coordinate.
        value: f64,
    },
    /// A triangle of a mesh is unusable (a vertex index out of range, or degenerate).
    #[error("mesh triangle {triangle} {vertices:?}: {problem}")]
    MeshTriangle {
        /// The triangle index.
        triangle: usize,
        /// Its three vertex indices.
        vertices: [u32; 3],
        /// What is wrong.
        problem: &'static str,
    },
    /// An edge of a mesh is not shared by exactly two triangles in opposite directions:
    /// the mesh is open, not manifold, or not consistently oriented.
    #[error("mesh edge {from} -> {to}: {problem}")]
    MeshEdge {
        /// The edge's first vertex index (as the triangle traverses it).
        from: u32,
        /// The edge's second vertex index.
        to: u32,
        /// What is wrong.
        problem: &'static str,
    },
    /// The triangles around a mesh vertex form more than one fan: two sheets of the
    /// surface touch at it (the mesh is not manifold there).
    #[error("mesh vertex {vertex}: its triangles form more than one fan (two sheets of the surface touch there)")]
    MeshVertexFan {
        /// The vertex index.
        vertex: u32,
    },
    /// An error from the math layer.
    #[error(transparent)]
    Math(#[from] MathError),
}

impl From<InvalidValue> for ControlError {
    fn from(e: InvalidValue) -> Self {
        ControlError::InvalidConfig {
            name: e.name,
            value: e.value,
            expected: e.expected,
        }
    }
}

impl ControlError {
    /// Whether the error is about the caller's input (a parameter out of range), not a
    /// failure inside the controller. A non-finite estimate is an internal failure of
    /// whatever produced it.
    pub fn is_input(&self) -> bool {
        matches!(
            self,
            ControlError::InvalidConfig { .. }
                | ControlError::OutOfRange { .. }
                | ControlError::MeshVertex { .. }
                | ControlError::MeshTriangle { .. }
                | ControlError::MeshEdge { .. }
                | ControlError::MeshVertexFan { .. }
                | ControlError::Math(_)
        )
    }
}
