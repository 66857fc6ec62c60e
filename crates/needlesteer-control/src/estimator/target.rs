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
    given_q: Option<f64>,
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
            given_q: None,
            given_r: sigma.map(|s| s * s),
            estimate: None,
            last_raw: None,
            noise: ResidualNoise::default(),
        }
    }

    /// The textbook filter: process variance `q` and measurement variance `r` per axis
    /// per step, both known (nothing is learned).
    pub fn with_known_noise(radius: f64, q: f64, r: f64) -> Self {
        Self {
            given_q: Some(q),
            given_r: Some(r),
            ..Self::new(radius, None)
        }
    }

    /// `(Q, R)` per axis in use (`R = 0` until learned: the raw image is then passed on).
    pub fn noise(&self) -> (f64, f64) {
        if let (Some(q), Some(r)) = (self.given_q, self.given_r) {
            return (q, r);
        }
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
        if self.given_r.is_none() && self.noise.estimate().is_none() {
            // The measurement noise is not known yet: pass the image through, and start
            // filtering from it once it is.
            self.estimate = None;
            return z;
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    fn gauss(rng: &mut rand_pcg::Pcg64, sigma: f64) -> Vector3<f64> {
        let mut n = || -> f64 { StandardNormal.sample(rng) };
        Vector3::new(n(), n(), n()) * sigma
    }

    /// Mean normalised estimation error squared (3 degrees of freedom per run) after
    /// `steps` steps, over `runs` independent runs of a random-walk target.
    fn mean_nees(runs: u64, steps: usize, q: f64, r: f64, learned: bool) -> f64 {
        let mut total = 0.0;
        for seed in 0..runs {
            let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
            let mut f = if learned {
                TargetFilter::new(1.0, None)
            } else {
                TargetFilter::with_known_noise(1.0, q, r)
            };
            let mut x = Point3::new(0.0, -1.0, 3.0);
            let mut est = x;
            for k in 0..steps {
                if k > 0 {
                    x += gauss(&mut rng, q.sqrt());
                }
                est = f.update(x + gauss(&mut rng, r.sqrt()));
            }
            total += (est - x).norm_squared() / f.variance().unwrap();
        }
        total / runs as f64
    }

    /// Consistency on the linear case, with the noise known: the mean NEES over 400
    /// runs is χ²(1200)/400, whose two-sided 99 % interval is [2.70, 3.31].
    #[test]
    fn nees_within_chi_square_bounds() {
        let nees = mean_nees(400, 200, 1e-4, 1.6e-3, false);
        assert!((2.70..=3.31).contains(&nees), "mean NEES {nees}");
    }

    /// With the noise learned online the filter is consistent to the accuracy of the
    /// learned variances when the process noise is not swamped by the measurement noise
    /// (here `Q = R`; after 300 images each learned variance is within about 15 %): the
    /// mean NEES stays within 30 % of 3. (When `Q ≪ R` the learned `Q` is a small
    /// difference of two noisy moments and is floored, which suits the fixed targets of
    /// rigid tissue.)
    #[test]
    fn learned_noise_is_nearly_consistent() {
        let nees = mean_nees(400, 300, 1e-3, 1e-3, true);
        assert!((2.1..=3.9).contains(&nees), "mean NEES {nees}");
    }
}
