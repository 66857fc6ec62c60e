//! The tip-pose filter: an error-state Kalman filter on SE(3) whose process model is
//! the commanded motion.
//!
//! **Why error-state.** The pose lives on a curved space; its error is small and lives
//! in the tangent space, where a Kalman filter is linear to first order. The true pose
//! is `T = T̂ · exp(δ)` with `δ = (ρ, θ)` in the tip (body) frame: `ρ` a position error,
//! `θ` a rotation vector. An EKF on the 7 quaternion-and-position numbers would need a
//! normalisation constraint; a UKF would need sigma points on the manifold for no gain
//! at these small errors.
//!
//! * **Predict** with the command's motion `M` (the screw exponential of Section III-B,
//!   or the lagged motion): `T̂ ← T̂ M`, `P ← F P Fᵀ + Q` with `F = Ad(M⁻¹)`, the adjoint
//!   that carries a body-frame error across `M`:
//!   `F = [[Rᵀ, −Rᵀ [t]×], [0, Rᵀ]]` for `M = (R, t)`.
//! * **Update** with the image `Z`: the innovation `y = (R̂ᵀ (t_Z − t̂), log(R̂ᵀ R_Z))`,
//!   `K = P (P + R_meas)⁻¹`, `T̂ ← T̂ exp(K y)`, `P ← (I − K) P (I − K)ᵀ + K R_meas Kᵀ`.
//! * **Noise levels** per axis, for position and orientation separately: the user's,
//!   or learned from the residuals of the images through the model
//!   ([`super::ResidualNoise`]), written in the world frame (the lag-one correlation
//!   that reveals the measurement noise survives only in a common frame). Isotropic noise in the world frame is isotropic in the
//!   body frame, so the body-frame model fits the imaging models of Section VI-B.

use super::noise::ResidualNoise;
use nalgebra::{Matrix3, Matrix6, Translation3, UnitQuaternion, Vector3, Vector6};
use needlesteer_math::Pose;

/// Smallest process variance per step, position (`r²`) and orientation (rad²).
const MIN_Q: (f64, f64) = (1e-10, 1e-10);

/// Error-state Kalman filter of the tip pose.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseFilter {
    radius: f64,
    given_r: (Option<f64>, Option<f64>),
    estimate: Option<(Pose, Matrix6<f64>)>,
    /// The last image and the motion commanded from it (for the residuals).
    last_raw: Option<Pose>,
    motion: Option<Pose>,
    position: ResidualNoise,
    orientation: ResidualNoise,
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// The body-frame error `(ρ, θ)` of pose `b` relative to `a`, to first order.
fn difference(a: &Pose, b: &Pose) -> (Vector3<f64>, Vector3<f64>) {
    let rho = a.rotation.inverse() * (b.translation.vector - a.translation.vector);
    let theta = (a.rotation.inverse() * b.rotation).scaled_axis();
    (rho, theta)
}

impl PoseFilter {
    /// A filter for a needle of radius `radius`; `position_sigma` (length) and
    /// `orientation_sigma` (rad) are the imaging noise's standard deviations if known.
    pub fn new(radius: f64, position_sigma: Option<f64>, orientation_sigma: Option<f64>) -> Self {
        Self {
            radius,
            given_r: (
                position_sigma.map(|s| s * s),
                orientation_sigma.map(|s| s * s),
            ),
            estimate: None,
            last_raw: None,
            motion: None,
            position: ResidualNoise::default(),
            orientation: ResidualNoise::default(),
        }
    }

    /// Whether both measurement variances are known (given or learned): until then the
    /// filter passes the images through.
    fn ready(&self) -> bool {
        (self.given_r.0.is_some() || self.position.estimate().is_some())
            && (self.given_r.1.is_some() || self.orientation.estimate().is_some())
    }

    /// `((Q_p, R_p), (Q_o, R_o))` per axis in use; `R = 0` until learned.
    pub fn noise(&self) -> ((f64, f64), (f64, f64)) {
        let pick = |n: &ResidualNoise, given: Option<f64>, floor: f64| match (n.estimate(), given) {
            (Some((q, r)), g) => (q.max(floor), g.unwrap_or(r)),
            (None, Some(r)) => (floor, r),
            (None, None) => (floor, 0.0),
        };
        let r2 = self.radius * self.radius;
        (
            pick(&self.position, self.given_r.0, MIN_Q.0 * r2),
            pick(&self.orientation, self.given_r.1, MIN_Q.1),
        )
    }

    /// Records the motion `motion` (tip frame before → after) commanded from the last
    /// estimate; the next [`PoseFilter::update`] predicts with it.
    pub fn commanded(&mut self, motion: Pose) {
        self.motion = Some(motion);
    }

    /// Takes the imaged tip pose `z` and returns the filtered pose.
    pub fn update(&mut self, z: &Pose) -> Pose {
        let motion = self.motion.take();
        match (self.last_raw, motion) {
            (Some(last), Some(m)) => {
                // World-frame residuals: consecutive ones share the measurement noise of
                // the image between them only if they are written in one frame.
                let predicted = last * m;
                let rho = z.translation.vector - predicted.translation.vector;
                let theta = (z.rotation * predicted.rotation.inverse()).scaled_axis();
                self.position.push(rho);
                self.orientation.push(theta);
            }
            _ => {
                self.position.break_chain();
                self.orientation.break_chain();
            }
        }
        self.last_raw = Some(*z);
        let ((qp, rp), (qo, ro)) = self.noise();
        let r_meas = Matrix6::from_diagonal(&Vector6::new(rp, rp, rp, ro, ro, ro));
        if !self.ready() {
            // No covariance is known yet: the image is all there is, and the filter
            // starts from it (with the learned covariance) once the noise is known.
            self.estimate = None;
            return *z;
        }
        let (mut pose, mut p) = match (self.estimate, motion) {
            (Some((pose, p)), Some(m)) => {
                let f = adjoint_inverse(&m);
                let q = Matrix6::from_diagonal(&Vector6::new(qp, qp, qp, qo, qo, qo));
                (pose * m, f * p * f.transpose() + q)
            }
            _ => {
                self.estimate = Some((*z, r_meas));
                return *z;
            }
        };
        let (rho, theta) = difference(&pose, z);
        let y = Vector6::new(rho.x, rho.y, rho.z, theta.x, theta.y, theta.z);
        let s = p + r_meas;
        let Some(s_inv) = s.try_inverse() else {
            self.estimate = Some((*z, r_meas));
            return *z;
        };
        let k = p * s_inv;
        let dx = k * y;
        let i_k = Matrix6::identity() - k;
        p = i_k * p * i_k.transpose() + k * r_meas * k.transpose();
        let dp = Vector3::new(dx[0], dx[1], dx[2]);
        let dtheta = Vector3::new(dx[3], dx[4], dx[5]);
        pose = Pose::from_parts(
            Translation3::from(pose.translation.vector + pose.rotation * dp),
            pose.rotation * UnitQuaternion::from_scaled_axis(dtheta),
        );
        self.estimate = Some((pose, p));
        pose
    }

    /// The current estimate.
    pub fn estimate(&self) -> Option<Pose> {
        self.estimate.map(|e| e.0)
    }

    /// The covariance of the current estimate's error `(ρ, θ)`.
    pub fn covariance(&self) -> Option<Matrix6<f64>> {
        self.estimate.map(|e| e.1)
    }
}

/// `Ad(M⁻¹)` in `(ρ, θ)` order: carries a body-frame error at the start of `M` to its end.
fn adjoint_inverse(m: &Pose) -> Matrix6<f64> {
    let rt = m.rotation.inverse().to_rotation_matrix().into_inner();
    let t = m.translation.vector;
    let mut f = Matrix6::zeros();
    f.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    f.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-rt * skew(&t)));
    f.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use needlesteer_math::screw_exp;

    /// The adjoint carries a small body-frame error exactly to first order:
    /// `exp(δ) M ≈ M exp(F δ)`.
    #[test]
    fn adjoint_carries_errors_across_a_motion() {
        let m = screw_exp(1.0, 3.0, 0.4);
        let d = Vector6::new(1e-6, -2e-6, 3e-6, 2e-6, 1e-6, -1e-6);
        let e = Pose::from_parts(
            Translation3::new(d[0], d[1], d[2]),
            UnitQuaternion::from_scaled_axis(Vector3::new(d[3], d[4], d[5])),
        );
        let lhs = e * m;
        let fd = adjoint_inverse(&m) * d;
        let rhs = m * Pose::from_parts(
            Translation3::new(fd[0], fd[1], fd[2]),
            UnitQuaternion::from_scaled_axis(Vector3::new(fd[3], fd[4], fd[5])),
        );
        let (rho, theta) = difference(&lhs, &rhs);
        assert!(rho.norm() < 1e-10 && theta.norm() < 1e-10, "{rho} {theta}");
    }
}
