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
                | ControlError::Math(_)
        )
    }
}
