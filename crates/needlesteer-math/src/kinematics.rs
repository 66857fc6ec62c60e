//! Needle-tip kinematics of Section III-B: the body-frame screw `V̂` and its exact
//! exponential.
//!
//! With insertion factored out to unit speed (`v = 1`), the tip frame moves with the
//! body twist `ξ = (v, ω)` where the linear velocity is `v = [0, 0, 1]` (forward along
//! tip `z`) and the angular velocity is `ω = [1/r, 0, φ]`: a rotation about tip `x` at
//! rate `1/r` (the bevel bends the needle toward `-y`) plus the twist `φ` about tip `z`.
//! Inserting a distance `d` at constant `φ` transforms the tip frame by
//! `T(d) = exp(d V̂)`, applied on the right (body frame): `T_world(d) = T_world(0) · T(d)`.

use nalgebra::{Isometry3, Matrix4, Translation3, UnitQuaternion, Vector3};

/// A rigid tip pose in SE(3). It maps tip-frame coordinates to world (or start-frame)
/// coordinates; the columns of its rotation matrix are the tip `x`, `y` (bevel) and `z`
/// (forward) axes.
pub type Pose = Isometry3<f64>;

/// The angular velocity `ω = [1/r, 0, φ]` of the tip per unit insertion (tip frame).
pub fn angular_velocity(radius: f64, twist: f64) -> Vector3<f64> {
    Vector3::new(1.0 / radius, 0.0, twist)
}

/// The 4×4 screw matrix `V̂` of Section III-B at unit insertion speed (`v = 1`), as
/// printed in the paper but for its bottom-right corner, which is 0 here (a twist has a
/// zero bottom row; see `docs/paper-errata.md`). Used by tests as independent truth
/// through the matrix exponential.
pub fn screw_matrix(radius: f64, twist: f64) -> Matrix4<f64> {
    let k = 1.0 / radius;
    Matrix4::new(
        0.0, -twist, 0.0, 0.0, //
        twist, 0.0, -k, 0.0, //
        0.0, k, 0.0, 1.0, //
        0.0, 0.0, 0.0, 0.0,
    )
}

/// The exact constant-twist screw step `T(d) = exp(d V̂)` (Section III-B) as a pose
/// relative to the starting tip frame.
///
/// Computed with the closed-form SE(3) exponential: with `q = ‖ω‖ = sqrt(1/r² + φ²)`,
/// `W = [ω]×` and `α = q d`,
/// `R = I + (sin α / q) W + ((1 − cos α)/q²) W²` and
/// `p = (d I + ((1 − cos α)/q²) W + ((α − sin α)/q³) W²) e_z`.
///
/// `radius` must be positive and finite, `twist` and `distance` finite; the result is
/// exact (to rounding) for any twist, including `φ = 0` and very large `|φ|`.
pub fn screw_exp(radius: f64, twist: f64, distance: f64) -> Pose {
    let w = angular_velocity(radius, twist);
    let q = w.norm();
    let alpha = q * distance;
    let axis = w / q;
    // Rotation about the unit axis by alpha (Rodrigues, via a unit quaternion).
    let rot = UnitQuaternion::from_scaled_axis(axis * alpha.rem_euclid(std::f64::consts::TAU));
    // Translation: p = d e_z + (1 - cos α)/q² (ω × e_z) + (α - sin α)/q³ (ω × (ω × e_z)).
    let ez = Vector3::z();
    let wxe = w.cross(&ez);
    let wwxe = w.cross(&wxe);
    // (1 - cos α) = 2 sin²(α/2) keeps precision for small α.
    let half = 0.5 * alpha;
    let one_minus_cos = 2.0 * half.sin().powi(2);
    let c1 = one_minus_cos / (q * q);
    // (α - sin α)/q³ = d (α - sin α)/α / q²: use the series for small α.
    let c2 = if alpha.abs() < 1e-4 {
        distance * alpha * alpha / 6.0 / (q * q)
    } else {
        (alpha - alpha.sin()) / (q * q * q)
    };
    let p = ez * distance + wxe * c1 + wwxe * c2;
    Isometry3::from_parts(Translation3::from(p), rot)
}

/// Advances a world tip pose by inserting `distance` at constant `twist`:
/// `pose · exp(distance · V̂)`.
pub fn advance(pose: &Pose, radius: f64, twist: f64, distance: f64) -> Pose {
    pose * screw_exp(radius, twist, distance)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exp_matrix(radius: f64, twist: f64, d: f64) -> Matrix4<f64> {
        (screw_matrix(radius, twist) * d).exp()
    }

    #[test]
    fn screw_exp_matches_matrix_exponential() {
        for &(r, phi, d) in &[
            (1.0, 0.0, 1.0),
            (1.0, 3.0, 2.5),
            (2.0, -1.5, 4.0),
            (0.5, 10.0, 0.3),
            (1.0, 1e-7, 0.01),
        ] {
            let m = exp_matrix(r, phi, d);
            let t = screw_exp(r, phi, d).to_homogeneous();
            assert!((m - t).abs().max() < 1e-10, "r={r} phi={phi} d={d}");
        }
    }

    #[test]
    fn no_twist_bends_toward_minus_y() {
        let t = screw_exp(1.0, 0.0, 1e-3);
        // t(d) ≈ [0, -d²/(2r), d]
        assert!(t.translation.vector.y < 0.0);
        assert!((t.translation.vector.y + 0.5e-6).abs() < 1e-12);
        // A quarter circle ends at (0, -r, r) heading -y.
        let q = screw_exp(1.0, 0.0, std::f64::consts::FRAC_PI_2);
        assert!((q.translation.vector - Vector3::new(0.0, -1.0, 1.0)).norm() < 1e-14);
        let heading = q.rotation * Vector3::z();
        assert!((heading - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-14);
    }

    #[test]
    fn pure_twist_limit_is_straight() {
        let t = screw_exp(1.0, 1e9, 2.0);
        assert!((t.translation.vector - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-8);
    }
}
