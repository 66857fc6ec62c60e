//! What the estimator does, as a scenario file's `[estimator]` table states it.

/// Which filter runs on the images. Serde form: `"none"` or `"kalman"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "lowercase")
)]
pub enum EstimatorKind {
    /// The controller acts on the raw images (the paper's controller).
    #[default]
    None,
    /// Kalman filters of the target ([`super::TargetFilter`]) and of the tip pose
    /// ([`super::PoseFilter`]).
    Kalman,
}

/// Estimator settings. Every field is optional in the serde form (`[estimator]`:
/// `kind`, `curvature`, `target_sigma`, `position_sigma`, `orientation_sigma_deg`); the
/// noise levels, if left out, are learned online from the images. Lengths in the
/// controller's unit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct EstimatorConfig {
    /// Which filter (default none).
    pub kind: EstimatorKind,
    /// Estimate the curvature radius online from the imaged bending
    /// ([`super::CurvatureEstimate`]; default off).
    pub curvature: bool,
    /// Standard deviation of the imaged target, per axis, if known.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub target_sigma: Option<f64>,
    /// Standard deviation of the imaged tip position, per axis, if known.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub position_sigma: Option<f64>,
    /// Standard deviation of the imaged tip orientation (rotation angle about a random
    /// axis), degrees, if known.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub orientation_sigma_deg: Option<f64>,
}

impl EstimatorConfig {
    /// Checks the given noise levels (finite, `≥ 0`).
    pub fn validate(&self) -> Result<(), crate::ControlError> {
        for (name, v) in [
            ("target_sigma", self.target_sigma),
            ("position_sigma", self.position_sigma),
            ("orientation_sigma_deg", self.orientation_sigma_deg),
        ] {
            if let Some(v) = v {
                needlesteer_math::non_negative(name, v)?;
            }
        }
        Ok(())
    }

    /// Whether anything is estimated at all.
    pub fn is_active(&self) -> bool {
        self.kind != EstimatorKind::None || self.curvature
    }
}
