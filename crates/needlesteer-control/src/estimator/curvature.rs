//! Online estimate of the curvature `κ = 1/r̃` from the imaged bending, in the spirit
//! of Moreira and Misra (2015).
//!
//! Over a command of insertion `Δ` the tip's body rotation is `Δ · (κ, 0, ψ)` for a
//! constant tip twist `ψ` (Section III-B), so the `x` component `b` of the rotation
//! vector of `R_prevᵀ R_now` measures `κ Δ`. The estimate is the scalar Kalman filter
//! of a constant `κ` under these measurements: prior `N(1/r, (0.25/r)²)` (the model's
//! radius, ±25 %), each measurement `b = κ Δ + n` with the noise variance of `n`
//! learned from the residuals (floored at `(1e-4 rad)²`; exact images make it that
//! small). Twist lag or roll within a step changes the other components, not `b`, to
//! first order.

/// Prior standard deviation of `κ`, relative to the model's `1/r`.
const PRIOR_RELATIVE_SIGMA: f64 = 0.25;
/// Floor of the bend measurement's noise variance, rad².
const MIN_BEND_VARIANCE: f64 = 1e-8;
/// Largest relative change of `r̃` from the model's `r` that the estimate may report.
const MAX_RELATIVE_CHANGE: f64 = 0.5;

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
        let noise = (self.residual_sq / self.n as f64).max(MIN_BEND_VARIANCE);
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

    /// The estimated curvature radius `r̃ = 1/κ̂`.
    pub fn radius(&self) -> f64 {
        1.0 / self.kappa
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_bends_give_the_true_radius() {
        for truth in [0.8, 1.2] {
            let mut c = CurvatureEstimate::new(1.0);
            for _ in 0..50 {
                c.update(0.02 / truth, 0.02);
            }
            assert!((c.radius() - truth).abs() < 1e-3 * truth, "{}", c.radius());
        }
    }
}
