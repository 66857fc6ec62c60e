//! Online estimate of the curvature `κ = 1/r̃` from the imaged bending, in the spirit
//! of Moreira and Misra (2015).
//!
//! Over a command of insertion `Δ` the tip's body rotation is `Δ · (κ, 0, ψ)` for a
//! constant tip twist `ψ` (Section III-B), so the `x` component `b` of the rotation
//! vector of `R_prevᵀ R_now` measures `κ Δ`. The estimate is the scalar Kalman filter
//! of a constant `κ` under these measurements: prior `N(1/r, (0.25/r)²)` (the model's
//! radius, ±25 %), each measurement `b = κ Δ + n` with the noise variance of `n`
//! learned from the residuals, starting from a default of `(0.01 rad)²` held by five
//! pseudo-samples (so the first few bends cannot make it overconfident; exact images
//! drive it down toward the floor `(1e-4 rad)²`). The model radius follows the estimate
//! only once its standard deviation is below 5 % of `κ`: until then the controller keeps
//! its configured radius. Twist lag or roll within a step changes the other components,
//! not `b`, to first order.

/// Prior standard deviation of `κ`, relative to the model's `1/r`.
const PRIOR_RELATIVE_SIGMA: f64 = 0.25;
/// Floor of the bend measurement's noise variance, rad².
const MIN_BEND_VARIANCE: f64 = 1e-8;
/// Largest relative change of `r̃` from the model's `r` that the estimate may report.
const MAX_RELATIVE_CHANGE: f64 = 0.5;
/// Default bend-noise variance (rad²) and its weight in pseudo-samples.
const DEFAULT_BEND_VARIANCE: (f64, f64) = (1e-4, 5.0);
/// Relative standard deviation of `κ̂` below which the estimate is used.
const CONFIDENT: f64 = 0.05;

/// Scalar Kalman filter of the curvature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvatureEstimate {
    prior: f64,
    kappa: f64,
    variance: f64,
    residual_sq: f64,
    n: usize,
}

impl CurvatureEstimate {
    /// The prior for a needle of model radius `radius`.
    pub fn new(radius: f64) -> Self {
        let prior = 1.0 / radius;
        Self {
            prior,
            kappa: prior,
            variance: (PRIOR_RELATIVE_SIGMA * prior).powi(2),
            residual_sq: 0.0,
            n: 0,
        }
    }

    /// Takes one measured bend `bend` (rad) over an insertion `insertion`.
    pub fn update(&mut self, bend: f64, insertion: f64) {
        if insertion <= 0.0 || !bend.is_finite() {
            return;
        }
        let innovation = bend - self.kappa * insertion;
        self.residual_sq += innovation * innovation;
        self.n += 1;
        let (v0, w0) = DEFAULT_BEND_VARIANCE;
        let noise = ((self.residual_sq + w0 * v0) / (self.n as f64 + w0)).max(MIN_BEND_VARIANCE);
        let s = insertion * insertion * self.variance + noise;
        let k = self.variance * insertion / s;
        self.kappa += k * innovation;
        self.variance *= 1.0 - k * insertion;
        let (lo, hi) = (
            self.prior / (1.0 + MAX_RELATIVE_CHANGE),
            self.prior / (1.0 - MAX_RELATIVE_CHANGE),
        );
        self.kappa = self.kappa.clamp(lo, hi);
    }

    /// The estimated curvature radius `r̃ = 1/κ̂`, once confident (else the prior's).
    pub fn radius(&self) -> f64 {
        if self.variance.sqrt() < CONFIDENT * self.kappa {
            1.0 / self.kappa
        } else {
            1.0 / self.prior
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact bends (one refresh each): within 1 % after 1 r of insertion, 0.1 % after
    /// 4 r.
    #[test]
    fn exact_bends_give_the_true_radius() {
        for truth in [0.8, 1.2] {
            let mut c = CurvatureEstimate::new(1.0);
            for k in 1..=200 {
                c.update(0.02 / truth, 0.02);
                if k == 50 {
                    assert!((c.radius() - truth).abs() < 1e-2 * truth, "{}", c.radius());
                }
            }
            assert!((c.radius() - truth).abs() < 1e-3 * truth, "{}", c.radius());
        }
    }

    /// Noisy bends (0.03 rad per measurement, larger than the bend itself): the estimate
    /// is not used before it is confident, and never leaves the clamp.
    #[test]
    fn noisy_bends_keep_the_prior_until_confident() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, Normal};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
        let n = Normal::new(0.0, 0.03).unwrap();
        let mut c = CurvatureEstimate::new(1.0);
        for _ in 0..5 {
            c.update(0.02 / 0.8 + n.sample(&mut rng), 0.02);
            assert_eq!(c.radius(), 1.0);
        }
        for _ in 0..20_000 {
            c.update(0.02 / 0.8 + n.sample(&mut rng), 0.02);
        }
        // 20 000 bends: σ(κ̂) = 0.03 / (0.02 √20000) ≈ 1 %, so 5 % is a 5 σ bound.
        assert!((c.radius() - 0.8).abs() < 0.05 * 0.8, "{}", c.radius());
    }
}
