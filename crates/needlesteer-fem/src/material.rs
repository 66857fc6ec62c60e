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

/// `v` if it is positive and a normal number: a subnormal stiffness or density (below
/// 2.2e-308) makes the integrator divide by zero.
fn normal(name: &'static str, v: f64) -> Result<f64, InvalidValue> {
    positive(name, v)?;
    if v.is_normal() {
        Ok(v)
    } else {
        Err(InvalidValue {
            name,
            value: v,
            expected: "a normal positive number (at least 2.2e-308)",
        })
    }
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
        normal("youngs_modulus", self.youngs_modulus)?;
        poisson_ratio("poisson_ratio", self.poisson_ratio)?;
        normal("density", self.density)?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Tissue;
    use nalgebra::Vector3;

    /// Found by fuzzing: a subnormal stiffness and density (7.3e-320 Pa, 3.1e-319
    /// kg/m³) passed validation and an accepted step returned non-finite positions.
    /// Such a material is refused, and a step that diverges is an error that leaves the
    /// state finite.
    #[test]
    fn subnormal_material_is_refused_and_no_step_returns_nan() {
        let fuzzed = Material {
            youngs_modulus: 7.336e-320,
            poisson_ratio: -0.99,
            density: 3.099e-319,
            mass_damping: 0.371_535_229_097_172_6,
            stiffness_damping: 0.007_762_471_166_286_917,
        };
        let e = Tissue::paper_cube(1, fuzzed).unwrap_err().to_string();
        assert!(e.contains("youngs_modulus") && e.contains("normal"), "{e}");
        // Extreme but normal values: each step is finite or an error.
        for (e_mod, rho) in [(1e-300, 1e-300), (1e300, 1e-300), (1e-300, 1e300)] {
            let m = Material {
                youngs_modulus: e_mod,
                density: rho,
                ..Material::default()
            };
            let mut t = Tissue::paper_cube(1, m).unwrap();
            let mut f = vec![Vector3::zeros(); t.positions().len()];
            f[2] = Vector3::new(1e-3, 0.0, 0.0);
            for _ in 0..3 {
                let ok = t.step(0.001_177_687_310_711_178, &f).is_ok();
                assert!(t
                    .positions()
                    .iter()
                    .all(|p| p.iter().all(|c| c.is_finite())));
                if !ok {
                    break;
                }
            }
        }
    }
}
