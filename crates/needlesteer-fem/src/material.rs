//! Linear elastic material with Rayleigh damping (SI units).

use crate::FemError;
use needlesteer_math::{non_negative, positive};

/// Material constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus `E`, Pa (prostate-like: 60 kPa).
    pub youngs_modulus: f64,
    /// Poisson ratio `ν`, in `(-1, 0.5)` (default 0.45).
    pub poisson_ratio: f64,
    /// Density `ρ`, kg/m³ (about 1000).
    pub density: f64,
    /// Rayleigh mass damping `α`, 1/s: `D = α M + β K`.
    pub mass_damping: f64,
    /// Rayleigh stiffness damping `β`, s.
    pub stiffness_damping: f64,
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
        // The open interval also excludes NaN and the infinities.
        let nu = self.poisson_ratio;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(FemError::InvalidParameter {
                name: "poisson_ratio",
                value: nu,
                expected: "in (-1, 0.5)",
            });
        }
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
