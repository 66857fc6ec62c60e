//! Linear elastic material with Rayleigh damping (SI units).

use crate::FemError;
use needlesteer_math::{non_negative, positive, InvalidValue};

/// Material constants.
///
/// Serde form (a scene file's `[tissue]` table), every key optional with the default's
/// value: `youngs_modulus_pa`, `poisson_ratio`, `density_kg_m3`, `rayleigh_alpha`
/// (1/s), `rayleigh_beta` (s); each range-checked as it is read.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct Material {
    /// Young's modulus `E`, Pa (prostate-like: 60 kPa).
    #[cfg_attr(
        feature = "serde",
        serde(
            rename = "youngs_modulus_pa",
            deserialize_with = "needlesteer_math::de::positive"
        )
    )]
    pub youngs_modulus: f64,
    /// Poisson ratio `ν`, in `(-1, 0.5)` (default 0.45).
    #[cfg_attr(feature = "serde", serde(deserialize_with = "de_poisson_ratio"))]
    pub poisson_ratio: f64,
    /// Density `ρ`, kg/m³ (about 1000).
    #[cfg_attr(
        feature = "serde",
        serde(
            rename = "density_kg_m3",
            deserialize_with = "needlesteer_math::de::positive"
        )
    )]
    pub density: f64,
    /// Rayleigh mass damping `α`, 1/s: `D = α M + β K`.
    #[cfg_attr(
        feature = "serde",
        serde(
            rename = "rayleigh_alpha",
            deserialize_with = "needlesteer_math::de::non_negative"
        )
    )]
    pub mass_damping: f64,
    /// Rayleigh stiffness damping `β`, s.
    #[cfg_attr(
        feature = "serde",
        serde(
            rename = "rayleigh_beta",
            deserialize_with = "needlesteer_math::de::non_negative"
        )
    )]
    pub stiffness_damping: f64,
}

/// `ν` if it is in the open interval `(-1, 0.5)` (which excludes NaN and the
/// infinities).
fn poisson_ratio(name: &'static str, nu: f64) -> Result<f64, InvalidValue> {
    if nu > -1.0 && nu < 0.5 {
        Ok(nu)
    } else {
        Err(InvalidValue {
            name,
            value: nu,
            expected: "in (-1, 0.5)",
        })
    }
}

#[cfg(feature = "serde")]
fn de_poisson_ratio<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    let v = <f64 as serde::Deserialize>::deserialize(d)?;
    poisson_ratio("value", v)
        .map_err(|e| serde::de::Error::custom(format!("expected {}, got {v:?}", e.expected)))
}

impl Default for Material {
    /// Prostate-like tissue: `E = 60 kPa`, `ν = 0.45`, `ρ = 1000 kg/m³`,
    /// `α = 1 /s`, `β = 0.01 s`.
    fn default() -> Self {
        Self {
            youngs_modulus: 60e3,
            poisson_ratio: 0.45,
            density: 1000.0,
            mass_damping: 1.0,
            stiffness_damping: 0.01,
        }
    }
}

impl Material {
    /// Checks every value, naming the first bad one.
    pub fn validate(&self) -> Result<(), FemError> {
        positive("youngs_modulus", self.youngs_modulus)?;
        poisson_ratio("poisson_ratio", self.poisson_ratio)?;
        positive("density", self.density)?;
        non_negative("mass_damping", self.mass_damping)?;
        non_negative("stiffness_damping", self.stiffness_damping)?;
        Ok(())
    }

    /// Lamé parameters `(λ, μ)`.
    pub fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
        let mu = e / (2.0 * (1.0 + nu));
        let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
        (lambda, mu)
    }
}
