//! The error type of the simulator layer.

use needlesteer_control::ControlError;
use needlesteer_math::InvalidValue;

/// Errors raised by the simulators.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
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
    /// An error from the controller.
    #[error(transparent)]
    Control(#[from] ControlError),
}

impl From<InvalidValue> for SimError {
    fn from(e: InvalidValue) -> Self {
        SimError::InvalidParameter {
            name: e.name,
            value: e.value,
            expected: e.expected,
        }
    }
}

impl SimError {
    /// Whether the error is about the caller's input.
    pub fn is_input(&self) -> bool {
        match self {
            SimError::InvalidParameter { .. } => true,
            SimError::Control(c) => c.is_input(),
        }
    }
}
