//! The proposal set `P` of constant-twist helices (Sections IV-A and V-A).
//!
//! `n` twist rates evenly spaced in the slope `θ = atan(r φ)` over
//! `[−atan(r φ_max), atan(r φ_max)]`, which covers the reachable set more uniformly than
//! even spacing in `φ` (Section V-A). The endpoints are exactly `±φ_max`.

use crate::ControlError;
use nalgebra::Point3;
use needlesteer_math::Helix;

/// A fixed set of constant-twist helices, all relative to the current tip frame.
#[derive(Debug, Clone)]
pub struct ProposalSet {
    helices: Vec<Helix>,
    /// Each helix's radius `a`, `sin θ` and `cos θ`, side by side for
    /// [`ProposalSet::radial_gaps`].
    a: Vec<f64>,
    sin: Vec<f64>,
    cos: Vec<f64>,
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
        let mut set = Self {
            helices,
            a: vec![0.0; n],
            sin: vec![0.0; n],
            cos: vec![0.0; n],
        };
        set.columns();
        Ok(set)
    }

    /// Fills the side-by-side columns from the helices.
    fn columns(&mut self) {
        for (i, h) in self.helices.iter().enumerate() {
            self.a[i] = h.helix_radius();
            self.sin[i] = h.axial_rate();
            self.cos[i] = h.cos_slope();
        }
    }

    /// Writes into `out` (one entry per helix) each helix's cylinder gap `|r_p − a|` for
    /// the point `p` (tip frame): a lower bound on the distance from `p` to every point of
    /// that helix ([`needlesteer_math::HelixQuery::radial_gap`]). A branch-free loop over
    /// the columns, which the compiler vectorises.
    ///
    /// # Panics
    /// If `out.len()` is not the number of helices.
    pub fn radial_gaps(&self, p: &Point3<f64>, out: &mut [f64]) {
        assert_eq!(out.len(), self.helices.len(), "one gap per helix");
        let (px, py, pz) = (p.x, p.y, p.z);
        for (((g, &a), &s), &c) in out.iter_mut().zip(&self.a).zip(&self.sin).zip(&self.cos) {
            let x = py + a;
            let y = c * pz - s * px;
            *g = ((x * x + y * y).sqrt() - a).abs();
        }
    }

    /// The same set for curvature radius `radius`, in place (no allocation).
    pub fn rebuild(&mut self, radius: f64, max_twist: f64) -> Result<(), ControlError> {
        needlesteer_math::non_negative("max_twist", max_twist)?;
        let n = self.helices.len();
        for i in 0..n {
            self.helices[i] = Self::helix(i, n, radius, max_twist)?;
        }
        self.columns();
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
            // Held to the bound: with a subnormal bound, r φ_max and its arctangent round
            // up to the smallest subnormal, and tan(θ)/r would come out above φ_max.
            let phi = (t.tan() / radius).max(-max_twist).min(max_twist);
            Helix::new(radius, phi)?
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

    /// Regression (found by fuzzing `Controller::step`): with radius 0.01 and the
    /// subnormal twist bound 2.9e-322, the interior helices' twist came out as 4.94e-322,
    /// beyond the bound, and so did the command. Every helix stays within the bound.
    #[test]
    fn a_subnormal_twist_bound_bounds_every_helix() {
        for (radius, max_twist) in [
            (0.01, 2.9e-322),
            (1.0, 5e-324),
            (1e-6, 1e-310),
            (3.0, 1e-300),
        ] {
            let set = ProposalSet::new(radius, max_twist, 75).unwrap();
            for h in set.helices() {
                assert!(
                    h.twist().abs() <= max_twist,
                    "{radius} {max_twist}: {}",
                    h.twist()
                );
            }
        }
    }

    /// The batched gaps are the per-helix cylinder gaps, before and after a rebuild.
    #[test]
    fn radial_gaps_match_each_helix() {
        let mut set = ProposalSet::new(1.0, 10.0 * std::f64::consts::PI, 37).unwrap();
        let p = Point3::new(0.3, -1.2, 2.5);
        let mut out = vec![0.0; 37];
        for radius in [1.0, 1.3] {
            set.rebuild(radius, 10.0 * std::f64::consts::PI).unwrap();
            set.radial_gaps(&p, &mut out);
            for (g, h) in out.iter().zip(set.helices()) {
                assert_eq!(*g, needlesteer_math::HelixQuery::radial_gap(h, &p));
            }
        }
    }
}
