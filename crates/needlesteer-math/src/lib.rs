//! # needlesteer-math
//!
//! The pure mathematics of the paper (Hauser et al., RSS 2009, "Feedback Control for
//! Steering Needles Through 3D Deformable Tissue Using Helical Paths"): no I/O, no RNG.
//!
//! ## Units and frames
//! * Lengths are in any consistent unit; the rest of needlesteer uses units of the
//!   curvature radius `r` (so `r = 1` by default).
//! * Twist rates `φ` are in radians per unit of insertion length.
//! * The **tip frame** has `z` forward (the insertion direction) and `y` the bevel
//!   direction. With no twist the needle bends toward `-y` with curvature `1/r` (a
//!   rotation about the tip `x` axis).
//! * A [`Pose`] maps tip-frame coordinates to world coordinates: its rotation matrix has
//!   the tip axes as columns.
//!
//! ## Modules
//! * [`kinematics`]: the body-frame screw `V̂` of Section III-B and its exact exponential.
//! * [`helix`]: the closed-form constant-twist helix of Section IV-B (eq. (5), with the
//!   erratum: the angle argument is `(d/r) sec θ = q d`, and `a = r cos²θ = 1/(r q²)`).
//! * [`closest_point`]: the branch-and-bound closest point of Section V-A to V-C.
//! * [`interval`]: conservative bounding boxes of helix segments (Section V-D).
//! * [`minimize`]: Brent's scalar minimisation on a bracket.
//! * [`trig`]: sine and cosine in plain IEEE arithmetic (the same bits everywhere).
//! * [`twist_lag`]: the twist-lag model of Section VI-B 5 in closed form.
//! * [`twist_refinement`]: the closest point over a continuous range of twist rates
//!   (Levenberg–Marquardt on the helix family, closed-form Jacobian).
//! * [`validate`]: the range checks every layer uses on its scalar inputs.
#![warn(missing_docs)]

pub mod closest_point;
pub mod error;
pub mod helix;
pub mod interval;
pub mod kinematics;
pub mod minimize;
pub mod trig;
pub mod twist_lag;
pub mod twist_refinement;
pub mod validate;

pub use closest_point::{circle_closest, ClosestPoint, HelixQuery, SearchStats};
pub use error::MathError;
pub use helix::{Helix, HelixJet};
pub use interval::Aabb;
pub use kinematics::{screw_exp, Pose};
pub use twist_lag::{LagState, LaggedMotion};
pub use twist_refinement::{refine_twist, Refined, TwistProblem, MAX_REFINE_ITERATIONS};
#[cfg(feature = "serde")]
pub use validate::de;
pub use validate::{finite, non_negative, positive, InvalidValue};

/// Returns `Ok(value)` if `value` is finite, else a [`MathError::NonFiniteInput`] naming it.
pub fn check_finite(name: &'static str, value: f64) -> Result<f64, MathError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MathError::NonFiniteInput { name, value })
    }
}
