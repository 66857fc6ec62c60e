//! The needle's material: the bending stiffness of a round wire (SI units).
//!
//! The needle's bending energy is the discrete elastic rod's (Bergou et al., *Discrete
//! Elastic Rods*, 2008) in its quadratic form on the embedded path
//! ([`crate::insertion`]); the full rod, its reference model, is checked against beam
//! theory in the crate's `tests/elastic_rod.rs`.

/// Bending stiffness `EI` (N m²) of a solid round wire of Young's modulus `e` (Pa) and
/// diameter `d` (m): `E π d⁴ / 64`.
pub fn wire_bending_stiffness(e: f64, d: f64) -> f64 {
    e * std::f64::consts::PI * d.powi(4) / 64.0
}
