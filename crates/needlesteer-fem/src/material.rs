//! Linear elastic material with Rayleigh damping (SI units).

use crate::FemError;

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
        let check = |name, value: f64, ok: bool, expected| {
            if value.is_finite() && ok {
                Ok(())
            } else {
                Err(FemError::InvalidParameter {
                    name,
                    value,
                    expected,
                })
            }
        };
        check(
            "youngs_modulus",
            self.youngs_modulus,
            self.youngs_modulus > 0.0,
            "> 0 Pa",
        )?;
        check(
            "poisson_ratio",
            self.poisson_ratio,
            self.poisson_ratio > -1.0 && self.poisson_ratio < 0.5,
            "in (-1, 0.5)",
        )?;
        check("density", self.density, self.density > 0.0, "> 0 kg/m^3")?;
        check(
            "mass_damping",
            self.mass_damping,
            self.mass_damping >= 0.0,
            ">= 0 /s",
        )?;
        check(
            "stiffness_damping",
            self.stiffness_damping,
            self.stiffness_damping >= 0.0,
            ">= 0 s",
        )
    }

    /// Lamé parameters `(λ, μ)`.
    pub fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
        let mu = e / (2.0 * (1.0 + nu));
        let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
        (lambda, mu)
    }
}
