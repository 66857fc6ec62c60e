//! Noise levels learned from the images: the covariance method for a random walk seen
//! through white measurement noise.
//!
//! Let the residual of step `k` be `e_k = w_k + v_{k+1} − v_k`: what the images moved
//! beyond the process model, with `w` the process noise (variance `Q` per axis) and `v`
//! the measurement noise (variance `R` per axis), all independent. Then
//!
//! `E[e_k²] = Q + 2R` and `E[e_k e_{k+1}] = −R`,
//!
//! so `R̂ = −c₁` and `Q̂ = c₀ − 2R̂` from the sample moments `c₀` (mean square) and `c₁`
//! (lag-one mean product), pooled over the axes. A deterministic model error `b` per
//! step (a wrong curvature, say) adds `b²` to both moments: `Q̂` then grows by `3b²`, so
//! the filter keeps listening to the images. Raw moments, not centred ones, for that
//! reason.

use nalgebra::Vector3;

/// Fewest residual pairs before the estimates are used.
pub const MIN_PAIRS: usize = 8;

/// Running moments of a 3-axis residual sequence.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ResidualNoise {
    previous: Option<Vector3<f64>>,
    sum_sq: f64,
    sum_lag: f64,
    n: usize,
    pairs: usize,
}

impl ResidualNoise {
    /// Adds the residual of one step.
    pub fn push(&mut self, e: Vector3<f64>) {
        self.sum_sq += e.norm_squared();
        self.n += 1;
        if let Some(p) = self.previous {
            self.sum_lag += p.dot(&e);
            self.pairs += 1;
        }
        self.previous = Some(e);
    }

    /// Forgets the lag-one link (the next residual does not follow the last one).
    pub fn break_chain(&mut self) {
        self.previous = None;
    }

    /// `(Q̂, R̂)` per axis, once [`MIN_PAIRS`] pairs are in.
    pub fn estimate(&self) -> Option<(f64, f64)> {
        if self.pairs < MIN_PAIRS {
            return None;
        }
        let c0 = self.sum_sq / (3.0 * self.n as f64);
        let c1 = self.sum_lag / (3.0 * self.pairs as f64);
        let r = (-c1).max(0.0);
        let q = (c0 - 2.0 * r).max(0.0);
        Some((q, r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    /// Simulated `e_k = w_k + v_{k+1} − v_k` with known Q and R: the estimates land
    /// within 5 % (n = 100 000 per axis × 3: the relative standard error of each moment
    /// is below 1 %).
    #[test]
    fn recovers_process_and_measurement_variance() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        for (q, r) in [(1e-4, 4e-4), (4e-4, 0.0), (0.0, 1e-4)] {
            let (nw, nv) = (
                Normal::new(0.0, f64::sqrt(q)).unwrap(),
                Normal::new(0.0, f64::sqrt(r)).unwrap(),
            );
            let v = |rng: &mut rand_pcg::Pcg64| {
                Vector3::new(nv.sample(rng), nv.sample(rng), nv.sample(rng))
            };
            let mut est = ResidualNoise::default();
            let mut last = v(&mut rng);
            for _ in 0..100_000 {
                let next = v(&mut rng);
                let w = Vector3::new(
                    nw.sample(&mut rng),
                    nw.sample(&mut rng),
                    nw.sample(&mut rng),
                );
                est.push(w + next - last);
                last = next;
            }
            let (qh, rh) = est.estimate().unwrap();
            let scale = q + r;
            assert!((qh - q).abs() < 0.05 * scale, "Q {qh} vs {q}");
            assert!((rh - r).abs() < 0.05 * scale, "R {rh} vs {r}");
        }
    }
}
