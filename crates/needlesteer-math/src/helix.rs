//! Closed-form constant-twist helices (Section IV-B, eq. (5) with the erratum).
//!
//! Inserting at constant twist rate `φ` from the identity tip frame, the tip follows
//! a helix. With `q = sqrt(1/r² + φ²)`, `sin θ = φ/q`, `cos θ = 1/(r q)` (so
//! `tan θ = r φ`), helix radius `a = r cos²θ = 1/(r q²)` (the paper's second form
//! `r/(1/r² + φ²)` is a misprint) and `u = q d = (d/r) sec θ` (the paper prints `csc`),
//!
//! ```text
//! t_φ(d) = [ -a sinθ sin(u) + d sinθ cosθ,
//!             a cos(u) - a,
//!             a cosθ sin(u) + d sin²θ ]
//! ```
//!
//! The helix frame `A` has axes `h_x = [0, 1, 0]`, `h_y = [-sinθ, 0, cosθ]`,
//! `h_z = [cosθ, 0, sinθ] = ω/q` and origin `h_o = [0, -a, 0]`, all in the start tip
//! frame. In `A`'s cylindrical coordinates the helix is `(ρ, angle, z) = (a, q d, d sinθ)`,
//! i.e. `(a, u, u b)` with pitch `b = a tan θ`. The tip orientation after `d` is the
//! rotation about `ω/q` by `q d`.
//!
//! Everything is computed from `q`, `sin θ` and `cos θ` directly, so `φ = 0` (a circle of
//! radius `r`) and very large `|φ|` (nearly straight, `a → 0`) are both exact and finite.

use crate::kinematics::{angular_velocity, Pose};
use crate::{check_finite, MathError};
use nalgebra::{Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// A point in a helix's cylindrical coordinates (relative to the helix frame `A`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylindrical {
    /// Distance `r_p` from the helix axis.
    pub rho: f64,
    /// Angle `θ_p` about the axis, in `(-π, π]`, measured from `h_x`.
    pub angle: f64,
    /// Coordinate `z_p` along the axis `h_z`, from the helix origin.
    pub z: f64,
}

/// The tip position on a helix and its first derivatives ([`Helix::jet`]), in the start
/// tip frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HelixJet {
    /// `t_φ(d)`.
    pub position: Vector3<f64>,
    /// `∂t/∂d`: the unit tangent, the tip's `z` axis.
    pub tangent: Vector3<f64>,
    /// `∂t/∂φ`: how the point moves with the twist rate at fixed insertion.
    pub twist: Vector3<f64>,
    /// `∂²t/∂d²`: the curvature vector, of length `1/r`.
    pub tangent_rate: Vector3<f64>,
    /// `∂²t/∂d∂φ`: how the tangent turns with the twist rate.
    pub tangent_twist: Vector3<f64>,
    /// `∂²t/∂φ²`.
    pub twist_twist: Vector3<f64>,
}

/// The tip trajectory `t_φ(d)` under a constant twist rate `φ`, relative to the tip frame
/// at `d = 0` (Section IV-B).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helix {
    radius: f64,
    twist: f64,
    q: f64,
    sin_t: f64,
    cos_t: f64,
    a: f64,
}

impl Helix {
    /// The helix for curvature radius `radius` (> 0) and twist rate `twist` (rad per
    /// unit length), both finite.
    pub fn new(radius: f64, twist: f64) -> Result<Self, MathError> {
        check_finite("radius", radius)?;
        check_finite("twist", twist)?;
        if radius <= 0.0 {
            return Err(MathError::NonPositive {
                name: "radius",
                value: radius,
            });
        }
        let k = 1.0 / radius;
        // hypot guards against overflow, which only inputs beyond 1e150 can reach.
        let q = if k < 1e150 && twist.abs() < 1e150 {
            (k * k + twist * twist).sqrt()
        } else {
            k.hypot(twist)
        };
        Ok(Self {
            radius,
            twist,
            q,
            sin_t: twist / q,
            cos_t: k / q,
            a: k / (q * q),
        })
    }

    /// The helix whose slope is `theta = atan(r φ)` (radians, in `(-π/2, π/2)`).
    pub fn from_slope(radius: f64, theta: f64) -> Result<Self, MathError> {
        check_finite("theta", theta)?;
        Self::new(radius, theta.tan() / radius)
    }

    /// Curvature radius `r` of the needle model.
    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// Twist rate `φ`, rad per unit insertion.
    pub fn twist(&self) -> f64 {
        self.twist
    }
    /// `q = ‖ω‖ = sqrt(1/r² + φ²)`: the rate (rad per unit insertion) at which the tip
    /// turns about the helix axis.
    pub fn angular_rate(&self) -> f64 {
        self.q
    }
    /// Slope `θ = atan(r φ)` in radians.
    pub fn slope(&self) -> f64 {
        self.sin_t.atan2(self.cos_t)
    }
    /// `sin θ`: the speed of the tip along the helix axis per unit insertion.
    pub fn axial_rate(&self) -> f64 {
        self.sin_t
    }
    /// `cos θ = 1/(r q)`.
    pub fn cos_slope(&self) -> f64 {
        self.cos_t
    }
    /// Helix radius `a = r cos²θ = 1/(r q²)` (erratum 2).
    pub fn helix_radius(&self) -> f64 {
        self.a
    }
    /// Pitch `b = a tan θ` per radian of `u`.
    pub fn pitch(&self) -> f64 {
        self.a * self.radius * self.twist
    }
    /// Insertion length of one full turn about the axis, `2π/q = 2π r cos θ`.
    pub fn turn_length(&self) -> f64 {
        std::f64::consts::TAU / self.q
    }

    /// Tip position `t_φ(d)` in the start tip frame (eq. (5), with the erratum).
    pub fn position(&self, d: f64) -> Vector3<f64> {
        let su = (self.q * d).sin();
        let (s, c, a) = (self.sin_t, self.cos_t, self.a);
        // a cos u - a = -2 a sin²(u/2) keeps precision for small u.
        let half = (0.5 * self.q * d).sin();
        Vector3::new(
            -a * s * su + d * s * c,
            -2.0 * a * half * half,
            a * c * su + d * s * s,
        )
    }

    /// The tip position `t_φ(d)` and its partial derivatives in the insertion `d` and
    /// the twist rate `φ`, from one `sin_cos(u/2)`, `u = q d`.
    ///
    /// With `S = sin u`, `C = cos u`, `H = sin(u/2)` and the rates `dq/dφ = sin θ`,
    /// `d(sin θ)/dφ = cos²θ / q`, `d(cos θ)/dφ = −sin θ cos θ / q`,
    /// `da/dφ = −2 a sin θ / q`, `du/dφ = d sin θ`, differentiating eq. (5) gives
    ///
    /// ```text
    /// ∂t/∂d = [ sinθ cosθ (1 − C),  −cosθ S,  cos²θ C + sin²θ ]
    /// ∂t/∂φ = [ (a/q)(2 sin²θ − cos²θ) S − a d sin²θ C + (d cosθ / q)(cos²θ − sin²θ),
    ///           (4 a sinθ / q) H² − a d sinθ S,
    ///           −(3 a sinθ cosθ / q) S + a d sinθ cosθ C + 2 d sinθ cos²θ / q ]
    /// ```
    ///
    /// (`∂t/∂d` is the tip's `z` axis, a unit vector), and the second derivatives
    ///
    /// ```text
    /// ∂²t/∂d²  = q cosθ [ sinθ S, −C, −cosθ S ]
    /// ∂²t/∂d∂φ = [ (cosθ (cos²θ − sin²θ)/q)(1 − C) + d sin²θ cosθ S,
    ///              (sinθ cosθ / q) S − d sinθ cosθ C,
    ///              2 sinθ cos²θ (1 − C)/q − d sinθ cos²θ S ]
    /// ```
    ///
    /// and `∂²t/∂φ²` by differentiating `∂t/∂φ` once more with the same rates (see the
    /// source; it is checked against central differences). Lengths in the unit of the radius,
    /// `φ` in rad per unit length.
    pub fn jet(&self, d: f64) -> HelixJet {
        let (s, c, a, q) = (self.sin_t, self.cos_t, self.a, self.q);
        let (h, hc) = crate::trig::sin_cos(0.5 * q * d);
        let su = 2.0 * h * hc;
        let cu = 1.0 - 2.0 * h * h;
        let position = Vector3::new(
            -a * s * su + d * s * c,
            -2.0 * a * h * h,
            a * c * su + d * s * s,
        );
        let tangent = Vector3::new(s * c * (1.0 - cu), -c * su, c * c * cu + s * s);
        let twist = Vector3::new(
            (a / q) * (2.0 * s * s - c * c) * su - a * d * s * s * cu
                + (d * c / q) * (c * c - s * s),
            (4.0 * a * s / q) * h * h - a * d * s * su,
            -(3.0 * a * s * c / q) * su + a * d * s * c * cu + 2.0 * d * s * c * c / q,
        );
        // Second derivatives: ∂²t/∂d² is the curvature vector, ∂²t/∂d∂φ the tangent's rate.
        let tangent_rate = Vector3::new(s * c * q * su, -c * q * cu, -c * c * q * su);
        let tangent_twist = Vector3::new(
            (c * (c * c - s * s) / q) * (1.0 - cu) + s * s * c * d * su,
            (s * c / q) * su - s * c * d * cu,
            2.0 * s * c * c * (1.0 - cu) / q - s * c * c * d * su,
        );
        let (q2, d2) = (q * q, d * d);
        let twist_twist = Vector3::new(
            (a * s / q2) * (9.0 * c * c - 6.0 * s * s) * su
                + (a * d * s / q) * (2.0 * s * s - c * c) * cu
                - (2.0 * a * d * s / q) * (c * c - s * s) * cu
                + a * d2 * s * s * s * su
                - (d * s * c / q2) * (6.0 * c * c - 2.0 * s * s),
            (4.0 * a / q2) * (c * c - 3.0 * s * s) * h * h + (2.0 * a * d * s * s / q) * su
                - (a * d / q) * (c * c - 2.0 * s * s) * su
                - a * d2 * s * s * cu,
            -(3.0 * a * c / q2) * (c * c - 4.0 * s * s) * su - (3.0 * a * d * s * s * c / q) * cu
                + (a * d * c / q) * (c * c - 3.0 * s * s) * cu
                - a * d2 * s * s * c * su
                + 2.0 * d * (c * c / q2) * (c * c - 3.0 * s * s),
        );
        HelixJet {
            position,
            tangent,
            twist,
            tangent_rate,
            tangent_twist,
            twist_twist,
        }
    }

    /// Tip orientation after inserting `d`: the rotation about `ω/q` by `q d`.
    pub fn rotation(&self, d: f64) -> UnitQuaternion<f64> {
        let axis = angular_velocity(self.radius, self.twist) / self.q;
        // Reduce the angle mod 2π so that huge |φ d| stays finite.
        UnitQuaternion::from_scaled_axis(axis * (self.q * d).rem_euclid(std::f64::consts::TAU))
    }

    /// The full tip frame after inserting `d`, relative to the start tip frame.
    pub fn frame(&self, d: f64) -> Pose {
        Pose::from_parts(Translation3::from(self.position(d)), self.rotation(d))
    }

    /// The helix frame `A` (axes `h_x, h_y, h_z`, origin `h_o`) in the start tip frame.
    pub fn axis_frame(&self) -> Pose {
        let (s, c) = (self.sin_t, self.cos_t);
        let m = Matrix3::new(
            0.0, -s, c, //
            1.0, 0.0, 0.0, //
            0.0, c, s,
        );
        let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m));
        Pose::from_parts(Translation3::new(0.0, -self.a, 0.0), rot)
    }

    /// Cylindrical coordinates of `p` (given in the start tip frame) about the helix axis.
    pub fn cylindrical(&self, p: &Point3<f64>) -> Cylindrical {
        let (s, c) = (self.sin_t, self.cos_t);
        // p - h_o, projected on h_x, h_y, h_z.
        let v = Vector3::new(p.x, p.y + self.a, p.z);
        let x = v.y;
        let y = -s * v.x + c * v.z;
        let z = c * v.x + s * v.z;
        Cylindrical {
            rho: x.hypot(y),
            angle: y.atan2(x),
            z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{screw_exp, screw_matrix};
    use proptest::prelude::*;

    fn max_pose_diff(a: &Pose, m: &nalgebra::Matrix4<f64>) -> f64 {
        (a.to_homogeneous() - m).abs().max()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(512))]

        /// The closed form matches the screw exponential exp(d V̂) to 1e-9 r
        /// for φ ∈ [-60, 60]/r and d ∈ [0, 12 r].
        #[test]
        fn closed_form_matches_screw_exponential(phi in -60.0f64..60.0, d in 0.0f64..12.0) {
            let h = Helix::new(1.0, phi).unwrap();
            // Independent truth: the 4x4 matrix exponential of d·V̂ (as printed, with the
            // corner misprint corrected).
            let truth = (screw_matrix(1.0, phi) * d).exp();
            prop_assert!(max_pose_diff(&h.frame(d), &truth) < 1e-9);
            // And the SE(3) closed-form exponential used by the simulator.
            prop_assert!(max_pose_diff(&h.frame(d), &screw_exp(1.0, phi, d).to_homogeneous()) < 1e-9);
        }

        /// Scale invariance (Section IV-C): a needle of radius `α r` at twist `φ/α`
        /// reaches `α t_φ(d)` after inserting `α d`.
        #[test]
        fn scale_invariance(phi in -20.0f64..20.0, d in 0.0f64..6.0, alpha in 0.1f64..10.0) {
            let h = Helix::new(1.0, phi).unwrap();
            let hs = Helix::new(alpha, phi / alpha).unwrap();
            prop_assert!((hs.position(alpha * d) - h.position(d) * alpha).norm() < 1e-9 * alpha.max(1.0));
        }

        /// The helix lies on its cylinder: cylindrical coords are (a, q d mod 2π, d sin θ).
        #[test]
        fn cylindrical_coordinates_of_helix_points(phi in -60.0f64..60.0, d in 0.0f64..12.0, r in 0.2f64..5.0) {
            let h = Helix::new(r, phi).unwrap();
            let c = h.cylindrical(&Point3::from(h.position(d)));
            prop_assert!((c.rho - h.helix_radius()).abs() < 1e-9 * r);
            prop_assert!((c.z - d * h.axial_rate()).abs() < 1e-9 * r);
            let dang = (c.angle - h.angular_rate() * d).rem_euclid(std::f64::consts::TAU);
            prop_assert!(dang.min(std::f64::consts::TAU - dang) < 1e-6);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// The jet's position is eq. (5), and its derivatives match central differences
        /// of eq. (5) in `d` and in `φ`.
        #[test]
        fn jet_matches_finite_differences(phi in -40.0f64..40.0, d in 0.0f64..8.0, r in 0.3f64..3.0) {
            let h = Helix::new(r, phi).unwrap();
            let j = h.jet(d);
            prop_assert!((j.position - h.position(d)).norm() < 1e-12 * r.max(1.0));
            prop_assert!((j.tangent.norm() - 1.0).abs() < 1e-12);
            let e = 1e-6;
            let fd = (h.position(d + e) - h.position((d - e).max(0.0))) / (d + e - (d - e).max(0.0));
            prop_assert!((fd - j.tangent).norm() < 1e-5, "d: {fd} vs {}", j.tangent);
            let ep = 1e-6 * (1.0 + phi.abs());
            let hp = Helix::new(r, phi + ep).unwrap();
            let hm = Helix::new(r, phi - ep).unwrap();
            let fp = (hp.position(d) - hm.position(d)) / (2.0 * ep);
            let scale = 1.0 + j.twist.norm();
            prop_assert!((fp - j.twist).norm() < 1e-5 * scale, "phi: {fp} vs {}", j.twist);
            let (jp, jm) = (h.jet(d + e), h.jet((d - e).max(0.0)));
            let fdd = (jp.tangent - jm.tangent) / (d + e - (d - e).max(0.0));
            prop_assert!((fdd - j.tangent_rate).norm() < 1e-5 * (1.0 + fdd.norm()), "dd: {fdd} vs {}", j.tangent_rate);
            prop_assert!((j.tangent_rate.norm() - 1.0 / r).abs() < 1e-9 / r);
            let fpd = (hp.jet(d).tangent - hm.jet(d).tangent) / (2.0 * ep);
            prop_assert!((fpd - j.tangent_twist).norm() < 1e-5 * (1.0 + fpd.norm()), "pd: {fpd} vs {}", j.tangent_twist);
            let fpp = (hp.jet(d).twist - hm.jet(d).twist) / (2.0 * ep);
            prop_assert!((fpp - j.twist_twist).norm() < 1e-5 * (1.0 + fpp.norm()), "pp: {fpp} vs {}", j.twist_twist);
        }
    }

    #[test]
    fn circle_is_exact() {
        let h = Helix::new(2.0, 0.0).unwrap();
        assert_eq!(h.pitch(), 0.0);
        assert_eq!(h.helix_radius(), 2.0);
        let p = h.position(std::f64::consts::TAU); // half a circle of radius 2
        assert!((p - Vector3::new(0.0, -4.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn huge_twist_is_finite_and_straight() {
        for phi in [1e8, -1e12, 1e300] {
            let h = Helix::new(1.0, phi).unwrap();
            let p = h.position(3.0);
            assert!(p.iter().all(|x| x.is_finite()));
            assert!(
                (p - Vector3::new(0.0, 0.0, 3.0)).norm() < 1e-7,
                "{phi}: {p}"
            );
            let f = h.frame(3.0);
            assert!(f.rotation.coords.iter().all(|x| x.is_finite()));
        }
    }

    #[test]
    fn full_turn_displacement_matches_section_iv_d() {
        // After a full turn: (2π r sinθ cos²θ, 0, 2π r sin²θ cosθ), orientation unchanged.
        let r = 1.5;
        let h = Helix::new(r, 4.0).unwrap();
        let (s, c) = (h.axial_rate(), h.cos_slope());
        let p = h.position(h.turn_length());
        let tau = std::f64::consts::TAU;
        let want = Vector3::new(tau * r * s * c * c, 0.0, tau * r * s * s * c);
        assert!((p - want).norm() < 1e-12);
        assert!(h.rotation(h.turn_length()).angle() < 1e-9);
    }

    #[test]
    fn axis_frame_maps_cylindrical_helix_to_trajectory() {
        let h = Helix::new(1.0, 2.5).unwrap();
        let a = h.axis_frame();
        for i in 0..20 {
            let d = i as f64 * 0.37;
            let u = h.angular_rate() * d;
            let local = Point3::new(
                h.helix_radius() * u.cos(),
                h.helix_radius() * u.sin(),
                d * h.axial_rate(),
            );
            let world = a * local;
            assert!((world.coords - h.position(d)).norm() < 1e-12);
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            Helix::new(0.0, 1.0),
            Err(MathError::NonPositive { name: "radius", .. })
        ));
        assert!(matches!(
            Helix::new(1.0, f64::NAN),
            Err(MathError::NonFiniteInput { name: "twist", .. })
        ));
        assert!(Helix::new(f64::INFINITY, 1.0).is_err());
    }
}
