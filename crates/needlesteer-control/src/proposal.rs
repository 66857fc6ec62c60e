//! The proposal set `P` of constant-twist helices (Sections IV-A and V-A).
//!
//! `n` twist rates evenly spaced in the slope `θ = atan(r φ)` over
//! `[−atan(r φ_max), atan(r φ_max)]`, which covers the reachable set more uniformly than
//! even spacing in `φ` (Section V-A). The endpoints are exactly `±φ_max`.

use crate::ControlError;
use needlesteer_math::Helix;

/// A fixed set of constant-twist helices, all relative to the current tip frame.
#[derive(Debug, Clone)]
pub struct ProposalSet {
    helices: Vec<Helix>,
}

impl ProposalSet {
    /// `n ≥ 1` helices for radius `r` (> 0) with twist rates in `[−max_twist, max_twist]`
    /// (rad per unit length, ≥ 0), evenly spaced in `θ`. With `n = 1` the only helix is
    /// `φ = 0`.
    pub fn new(radius: f64, max_twist: f64, n: usize) -> Result<Self, ControlError> {
        crate::config::helix_count("helices", n)?;
        needlesteer_math::non_negative("max_twist", max_twist)?;
        let helices = (0..n)
            .map(|i| Self::helix(i, n, radius, max_twist))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self { helices })
    }

    /// The same set for curvature radius `radius`, in place (no allocation).
    pub fn rebuild(&mut self, radius: f64, max_twist: f64) -> Result<(), ControlError> {
        needlesteer_math::non_negative("max_twist", max_twist)?;
        let n = self.helices.len();
        for i in 0..n {
            self.helices[i] = Self::helix(i, n, radius, max_twist)?;
        }
        Ok(())
    }

    /// Helix `i` of `n`: twist rates evenly spaced in `θ = atan(r φ)` over
    /// `[−atan(r φ_max), atan(r φ_max)]`, the ends exactly `±φ_max`.
    fn helix(i: usize, n: usize, radius: f64, max_twist: f64) -> Result<Helix, ControlError> {
        let theta_max = (radius * max_twist).atan();
        Ok(if n == 1 {
            Helix::new(radius, 0.0)?
        } else if i == 0 {
            Helix::new(radius, -max_twist)?
        } else if i == n - 1 {
            Helix::new(radius, max_twist)?
        } else {
            let t = -theta_max + 2.0 * theta_max * i as f64 / (n - 1) as f64;
            Helix::from_slope(radius, t)?
        })
    }

    /// The helices, in increasing twist rate.
    pub fn helices(&self) -> &[Helix] {
        &self.helices
    }

    /// Number of helices.
    pub fn len(&self) -> usize {
        self.helices.len()
    }

    /// Whether the set is empty (never true for a constructed set).
    pub fn is_empty(&self) -> bool {
        self.helices.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evenly_spaced_in_slope_with_exact_endpoints() {
        let set = ProposalSet::new(1.0, 10.0 * std::f64::consts::PI, 100).unwrap();
        let h = set.helices();
        assert_eq!(h.len(), 100);
        assert_eq!(h[0].twist(), -10.0 * std::f64::consts::PI);
        assert_eq!(h[99].twist(), 10.0 * std::f64::consts::PI);
        let dt = h[1].slope() - h[0].slope();
        for w in h.windows(2) {
            assert!((w[1].slope() - w[0].slope() - dt).abs() < 1e-12);
        }
        assert!(ProposalSet::new(1.0, 1.0, 0).is_err());
        assert_eq!(
            ProposalSet::new(1.0, 1.0, 1).unwrap().helices()[0].twist(),
            0.0
        );
    }
}
