//! The error type of the math layer.

/// Errors raised by the math layer for invalid input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MathError {
    /// An input that must be finite was NaN or infinite.
    #[error("{name} must be finite, got {value:?}")]
    NonFiniteInput {
        /// Name of the offending input.
        name: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// An input that must be strictly positive was not.
    #[error("{name} must be positive, got {value:?}")]
    NonPositive {
        /// Name of the offending input.
        name: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// An input that must be non-negative was negative.
    #[error("{name} must be non-negative, got {value:?}")]
    Negative {
        /// Name of the offending input.
        name: &'static str,
        /// The value that was given.
        value: f64,
    },
}
