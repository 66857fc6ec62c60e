//! The target filter: a Kalman filter of the target position, modelled as a random walk
//! (`x_{k+1} = x_k + w_k`: fixed in rigid tissue, drifting slowly in deformable tissue)
//! seen through isotropic noise (`z_k = x_k + v_k`). The covariance is `P I` (the
//! model is isotropic, so one scalar per filter); the noise levels `Q`, `R` are the
//! user's or learned online ([`super::ResidualNoise`] on `z_{k+1} − z_k`).

use super::noise::ResidualNoise;
use nalgebra::Point3;

/// Smallest process variance per step, in units of `r²` (`(1e-4 r)²`): the filter never
/// stops listening to the images entirely.
const MIN_Q: f64 = 1e-8;

/// Kalman filter of the target position.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetFilter {
    radius: f64,
    given_r: Option<f64>,
    estimate: Option<(Point3<f64>, f64)>,
    last_raw: Option<Point3<f64>>,
    noise: ResidualNoise,
}

impl TargetFilter {
    /// A filter for a needle of radius `radius`; `sigma` is the imaging noise's standard
    /// deviation per axis if known.
    pub fn new(radius: f64, sigma: Option<f64>) -> Self {
        Self {
            radius,
            given_r: sigma.map(|s| s * s),
            estimate: None,
            last_raw: None,
            noise: ResidualNoise::default(),
        }
    }

    /// `(Q, R)` per axis in use (`R = 0` until learned: the raw image is then passed on).
    pub fn noise(&self) -> (f64, f64) {
        let floor = MIN_Q * self.radius * self.radius;
        match (self.noise.estimate(), self.given_r) {
            (Some((q, r)), given) => (q.max(floor), given.unwrap_or(r)),
            (None, Some(r)) => (floor, r),
            (None, None) => (floor, 0.0),
        }
    }

    /// Takes the imaged target `z` and returns the filtered one.
    pub fn update(&mut self, z: Point3<f64>) -> Point3<f64> {
        if let Some(last) = self.last_raw.replace(z) {
            self.noise.push(z - last);
        }
        let (q, r) = self.noise();
        let (x, p) = match self.estimate {
            None => (z, r),
            Some((x, p)) => {
                let p = p + q;
                let k = if p + r > 0.0 { p / (p + r) } else { 1.0 };
                (x + (z - x) * k, (1.0 - k) * p)
            }
        };
        self.estimate = Some((x, p));
        x
    }

    /// The variance per axis of the current estimate.
    pub fn variance(&self) -> Option<f64> {
        self.estimate.map(|e| e.1)
    }
}
