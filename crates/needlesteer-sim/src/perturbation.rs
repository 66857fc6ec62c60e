//! The perturbation models of Section VI-B.
//!
//! Each model is a plain parameter type; the simulator draws from the per-trial
//! generator it is given. Lengths are in the controller's unit (default `r`), angles in
//! radians. "Isotropic Gaussian with standard deviation σ" means each coordinate is
//! independently `N(0, σ²)`. A rotation "about a uniformly random axis by a Gaussian
//! angle" uses an axis uniform on the sphere and an angle `N(0, σ²)`.
//!
//! Where the paper's text and Table II disagree (see `docs/paper-errata.md`), the
//! constructors named `table_ii` give the table's values and `text` the text's.

use nalgebra::{Point3, Unit, UnitQuaternion, Vector3};
use needlesteer_math::Pose;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// Noise on the target position estimate, drawn afresh at each refresh
/// (Section VI-B 1): isotropic Gaussian with standard deviation `sigma`. Serde form: the
/// scalar σ (`≥ 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "f64", into = "f64")
)]
pub struct TargetNoise {
    /// σ, length units (Table II: 2 % r and 4 % r).
    pub sigma: f64,
}

/// Noise on the imaged needle pose (Section VI-B 2): position isotropic Gaussian with
/// standard deviation `position`, orientation a rotation about a uniformly random axis by
/// an angle with standard deviation `orientation`. Serde form:
/// `{ position, orientation_deg }`, both `≥ 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct PoseNoise {
    /// σp, length units.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "needlesteer_math::de::non_negative")
    )]
    pub position: f64,
    /// σo, radians.
    #[cfg_attr(
        feature = "serde",
        serde(rename = "orientation_deg", with = "serde_form::degrees")
    )]
    pub orientation: f64,
}

impl PoseNoise {
    /// Table II: σp = 4 % r, σo = 2°.
    pub fn table_ii(radius: f64) -> Self {
        Self {
            position: 0.04 * radius,
            orientation: 2f64.to_radians(),
        }
    }
    /// Section VI-B text: σp = 2 % r, σo = 2°.
    pub fn text(radius: f64) -> Self {
        Self {
            position: 0.02 * radius,
            orientation: 2f64.to_radians(),
        }
    }
}

/// How deflection deviations scale with the inserted length. Serde form: `"wiener"` or
/// `"linear"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "lowercase")
)]
pub enum DeflectionScaling {
    /// A Wiener process (the default): over an insertion `ds` the deviations are
    /// `σ · sqrt(ds / unit)`, drawn at every simulator sub-step.
    #[default]
    Wiener,
    /// Once per executed command of length `Δ`, deviations `σ · Δ / unit`: σ read as a
    /// rate per `unit` inserted. An alternative reading of the paper, offered for
    /// comparison; it is far milder at a 2 % r refresh.
    #[cfg_attr(feature = "serde", serde(rename = "linear"))]
    PerRefreshLinear,
}

/// How a deflection's position displacement is drawn. Serde form: `"axes"` or
/// `"direction"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "lowercase")
)]
pub enum PositionSpread {
    /// Each coordinate `N(0, σ²)` (the default; `E‖δ‖² = 3σ²`).
    #[default]
    Axes,
    /// Along a uniformly random direction by a length `N(0, σ²)` (`E‖δ‖² = σ²`): the
    /// position counterpart of the paper's orientation model, a rotation about a random
    /// axis by an angle of standard deviation `σ_o`.
    Direction,
}

/// Random deflections of the true tip (Section VI-B 3). With the default
/// [`DeflectionScaling::Wiener`], a Wiener process on the tip pose: over an insertion `ds`
/// the position moves by an isotropic Gaussian with standard deviation
/// `position · sqrt(ds / unit)` and the orientation turns about a uniformly random axis
/// by a Gaussian angle with standard deviation `orientation · sqrt(ds / unit)`.
///
/// Serde form: `{ position, orientation_deg, scaling = "wiener" | "linear",
/// position_spread = "axes" | "direction" }` (scaling and spread optional: Wiener, axes
/// by default); `unit` is not written: it is `r`, set by [`Perturbations::per_radius`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Deflection {
    /// σp: position standard deviation per `unit` inserted, length units.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "needlesteer_math::de::non_negative")
    )]
    pub position: f64,
    /// σo: orientation standard deviation per `unit` inserted, radians.
    #[cfg_attr(
        feature = "serde",
        serde(rename = "orientation_deg", with = "serde_form::degrees")
    )]
    pub orientation: f64,
    /// The insertion length the deviations refer to (the curvature radius `r`).
    #[cfg_attr(feature = "serde", serde(skip, default = "serde_form::one"))]
    pub unit: f64,
    /// How the deviations scale with the inserted length.
    #[cfg_attr(feature = "serde", serde(default))]
    pub scaling: DeflectionScaling,
    /// How the position displacement is spread over the axes.
    #[cfg_attr(feature = "serde", serde(default))]
    pub position_spread: PositionSpread,
}

impl Deflection {
    /// Table II: σp = 40 % r and σo = 25° per r inserted.
    pub fn table_ii(radius: f64) -> Self {
        Self {
            position: 0.4 * radius,
            orientation: 25f64.to_radians(),
            unit: radius,
            scaling: DeflectionScaling::Wiener,
            position_spread: PositionSpread::Axes,
        }
    }
    /// Section VI-B text: σp = 0.4 r and σo = 5° per r inserted.
    pub fn text(radius: f64) -> Self {
        Self {
            position: 0.4 * radius,
            orientation: 5f64.to_radians(),
            unit: radius,
            scaling: DeflectionScaling::Wiener,
            position_spread: PositionSpread::Axes,
        }
    }
}

/// Twist lag (Section VI-B 5): base angle `θ_b` and tip angle `θ_t` evolve as
/// `θ̇_b = φ`, and `θ̇_t = 0` while `|θ_b − θ_t| < η L`, else `θ̇_t = φ`, where `L` is the
/// inserted length. The tip turns at the commanded rate only once the lag is taken up.
///
/// Serde form: the scalar η in degrees per `r` (`≥ 0`), converted to radians per length
/// unit by [`Perturbations::per_radius`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "f64", into = "f64")
)]
pub struct TwistLag {
    /// η, radians per length unit (Table II: 6° per r).
    pub eta: f64,
}

/// All perturbations applied in one trial. The curvature error of Section VI-B 4 is the
/// simulator's true radius ([`crate::RigidTissue::radius`]), not a field here.
///
/// Serde form (a scenario file's `[perturbations]` table): `target_noise`,
/// `pose_noise`, `deflection` and `twist_lag_deg_per_r`, each optional. Rates per `r`
/// in that form become rates per length unit with [`Perturbations::per_radius`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct Perturbations {
    /// Target estimate noise.
    pub target_noise: Option<TargetNoise>,
    /// Needle pose estimate noise.
    pub pose_noise: Option<PoseNoise>,
    /// Wiener-process deflections of the true tip.
    pub deflection: Option<Deflection>,
    /// Twist lag.
    #[cfg_attr(feature = "serde", serde(rename = "twist_lag_deg_per_r"))]
    pub twist_lag: Option<TwistLag>,
}

impl Perturbations {
    /// The same perturbations with their per-`r` quantities, as a file states them,
    /// expressed for a needle of curvature radius `radius` in its length unit: the
    /// twist-lag rate `η` is divided by `radius` and the deflections refer to an
    /// insertion of `radius`. The identity for `radius = 1`.
    pub fn per_radius(mut self, radius: f64) -> Self {
        if let Some(lag) = &mut self.twist_lag {
            lag.eta /= radius;
        }
        if let Some(d) = &mut self.deflection {
            d.unit = radius;
        }
        self
    }
}

#[cfg(feature = "serde")]
mod serde_form {
    //! Field forms of the perturbation models' serde representation.

    use super::{TargetNoise, TwistLag};
    use needlesteer_math::InvalidValue;

    /// An angle written in degrees (`≥ 0`), stored in radians.
    pub mod degrees {
        use serde::{Deserializer, Serializer};

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
            Ok(needlesteer_math::de::non_negative(d)?.to_radians())
        }

        pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_f64(v.to_degrees())
        }
    }

    pub fn one() -> f64 {
        1.0
    }

    impl TryFrom<f64> for TargetNoise {
        type Error = InvalidValue;
        fn try_from(sigma: f64) -> Result<Self, InvalidValue> {
            Ok(TargetNoise {
                sigma: needlesteer_math::non_negative("target_noise", sigma)?,
            })
        }
    }

    impl From<TargetNoise> for f64 {
        fn from(n: TargetNoise) -> f64 {
            n.sigma
        }
    }

    /// From degrees per `r` to radians per `r`.
    impl TryFrom<f64> for TwistLag {
        type Error = InvalidValue;
        fn try_from(deg_per_r: f64) -> Result<Self, InvalidValue> {
            let v = needlesteer_math::non_negative("twist_lag_deg_per_r", deg_per_r)?;
            Ok(TwistLag {
                eta: v.to_radians(),
            })
        }
    }

    impl From<TwistLag> for f64 {
        fn from(lag: TwistLag) -> f64 {
            lag.eta.to_degrees()
        }
    }
}

/// An isotropic Gaussian vector, each coordinate `N(0, σ²)`.
pub fn gaussian_vector(rng: &mut impl Rng, sigma: f64) -> Vector3<f64> {
    let mut n = || -> f64 { StandardNormal.sample(rng) };
    Vector3::new(n(), n(), n()) * sigma
}

/// A rotation about a uniformly random axis by an angle `N(0, σ²)`.
pub fn random_rotation(rng: &mut impl Rng, sigma: f64) -> UnitQuaternion<f64> {
    let angle: f64 = StandardNormal.sample(rng);
    let axis = random_direction(rng);
    UnitQuaternion::from_axis_angle(&axis, angle * sigma)
}

/// A direction uniform on the unit sphere (a normalised isotropic Gaussian).
pub fn random_direction(rng: &mut impl Rng) -> Unit<Vector3<f64>> {
    loop {
        let v = gaussian_vector(rng, 1.0);
        if v.norm() > 1e-9 {
            break Unit::new_normalize(v);
        }
    }
}

impl TargetNoise {
    /// The noisy estimate of `target`.
    pub fn apply(&self, target: &Point3<f64>, rng: &mut impl Rng) -> Point3<f64> {
        target + gaussian_vector(rng, self.sigma)
    }
}

impl PoseNoise {
    /// The noisy estimate of `pose`.
    pub fn apply(&self, pose: &Pose, rng: &mut impl Rng) -> Pose {
        let dp = gaussian_vector(rng, self.position);
        let dr = random_rotation(rng, self.orientation);
        Pose::from_parts((pose.translation.vector + dp).into(), dr * pose.rotation)
    }
}

impl Deflection {
    /// Deflects the true `pose` with deviations `σ · k` (`k = sqrt(ds / unit)` for a
    /// Wiener increment over `ds`, `Δ / unit` per refresh for the linear reading).
    pub fn apply_scaled(&self, pose: &Pose, k: f64, rng: &mut impl Rng) -> Pose {
        let dp = match self.position_spread {
            PositionSpread::Axes => gaussian_vector(rng, self.position * k),
            PositionSpread::Direction => {
                let length: f64 = StandardNormal.sample(rng);
                random_direction(rng).into_inner() * (length * self.position * k)
            }
        };
        let dr = random_rotation(rng, self.orientation * k);
        Pose::from_parts((pose.translation.vector + dp).into(), dr * pose.rotation)
    }

    /// A Wiener increment of the true `pose` over an insertion of `ds`.
    pub fn apply(&self, pose: &Pose, ds: f64, rng: &mut impl Rng) -> Pose {
        self.apply_scaled(pose, (ds / self.unit).max(0.0).sqrt(), rng)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trial_rng;

    fn var(v: &[f64]) -> f64 {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64
    }

    /// Sample variances match the parameters (n = 20 000: relative s.e. of a variance
    /// is sqrt(2/n) = 1 %, so 5 % is a > 4.5 σ tolerance).
    #[test]
    fn target_noise_statistics() {
        let mut rng = trial_rng(1, 0);
        let n = TargetNoise { sigma: 0.04 };
        let s: Vec<Vector3<f64>> = (0..20_000)
            .map(|_| n.apply(&Point3::origin(), &mut rng).coords)
            .collect();
        for i in 0..3 {
            let v = var(&s.iter().map(|x| x[i]).collect::<Vec<_>>());
            assert!((v / 0.0016 - 1.0).abs() < 0.05, "axis {i}: {v}");
        }
    }

    #[test]
    fn pose_noise_statistics() {
        let mut rng = trial_rng(2, 0);
        let n = PoseNoise::table_ii(1.0);
        let mut px = vec![];
        let mut ang = vec![];
        let mut axis_z = vec![];
        for _ in 0..20_000 {
            let p = n.apply(&Pose::identity(), &mut rng);
            px.push(p.translation.vector.x);
            let (axis, a) = p
                .rotation
                .axis_angle()
                .map(|(ax, a)| (ax.into_inner(), a))
                .unwrap_or((Vector3::z(), 0.0));
            ang.push(a);
            axis_z.push(axis.z);
        }
        assert!((var(&px) / 0.0016 - 1.0).abs() < 0.05);
        // |angle| of N(0, σ²): E[a²] = σ².
        let m2 = ang.iter().map(|a| a * a).sum::<f64>() / ang.len() as f64;
        let s2 = 2f64.to_radians().powi(2);
        assert!((m2 / s2 - 1.0).abs() < 0.05, "{m2} vs {s2}");
        // Uniform axis: E[z] = 0, E[z²] = 1/3.
        let mz2 = axis_z.iter().map(|z| z * z).sum::<f64>() / axis_z.len() as f64;
        assert!((mz2 - 1.0 / 3.0).abs() < 0.02);
    }

    /// A Wiener process: the variance of the accumulated displacement is σp² L / unit,
    /// whatever the step size.
    #[test]
    fn deflection_is_a_wiener_process() {
        let d = Deflection::table_ii(1.0);
        let mut rng = trial_rng(3, 0);
        let mut x = vec![];
        for _ in 0..4000 {
            let mut pose = Pose::identity();
            for _ in 0..50 {
                pose = d.apply(&pose, 0.02, &mut rng); // L = 1 r in 50 steps
            }
            x.push(pose.translation.vector.x);
        }
        let v = var(&x);
        // n = 4000: relative s.e. 2.2 %; allow 10 %.
        assert!((v / 0.16 - 1.0).abs() < 0.10, "{v}");
    }

    /// The direction spread: `E‖δ‖² = σ²` (a third of the axes spread's), and the
    /// direction uniform (`E[δ_z²] = σ²/3`). n = 20 000: relative s.e. about 1.6 %.
    #[test]
    fn direction_spread_statistics() {
        let d = Deflection {
            scaling: DeflectionScaling::PerRefreshLinear,
            position_spread: PositionSpread::Direction,
            ..Deflection::table_ii(1.0)
        };
        let mut rng = trial_rng(4, 0);
        let (mut m2, mut z2) = (0.0, 0.0);
        let n = 20_000;
        for _ in 0..n {
            let p = d.apply_scaled(&Pose::identity(), 0.02, &mut rng);
            m2 += p.translation.vector.norm_squared();
            z2 += p.translation.vector.z.powi(2);
        }
        let s2 = (0.4f64 * 0.02).powi(2);
        assert!(
            (m2 / n as f64 / s2 - 1.0).abs() < 0.05,
            "{}",
            m2 / n as f64 / s2
        );
        assert!((z2 / n as f64 / (s2 / 3.0) - 1.0).abs() < 0.08);
    }

    #[test]
    fn table_and_text_values() {
        assert_eq!(PoseNoise::table_ii(1.0).position, 0.04);
        assert_eq!(PoseNoise::text(1.0).position, 0.02);
        assert!((Deflection::table_ii(1.0).orientation - 25f64.to_radians()).abs() < 1e-15);
        assert!((Deflection::text(1.0).orientation - 5f64.to_radians()).abs() < 1e-15);
    }
}
