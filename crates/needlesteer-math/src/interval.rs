//! Interval bounds on helix segments (Section V-D): conservative axis-aligned bounding
//! boxes of `t_φ([d0, d1])`, by interval arithmetic on the closed form.
//!
//! With `u = q d`, `t_φ(d) = [−a sinθ sin u + d sinθ cosθ, a (cos u − 1),
//! a cosθ sin u + d sin²θ]` (eq. (5), with the erratum). Over `d ∈ [d0, d1]` the exact
//! ranges of `sin u` and `cos u` are combined with the exact range of the linear terms;
//! dropping the dependency between them only enlarges the box. A small outward margin
//! covers rounding. As `d1 − d0 → 0` the box shrinks linearly, so bisection converges.

use crate::kinematics::Pose;
use crate::Helix;
use nalgebra::{Point3, Vector3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// An axis-aligned box `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Lower corner.
    pub min: Point3<f64>,
    /// Upper corner.
    pub max: Point3<f64>,
}

impl Aabb {
    /// The box with corners `min` and `max` (each coordinate `min ≤ max`).
    pub fn new(min: Point3<f64>, max: Point3<f64>) -> Self {
        Self { min, max }
    }

    /// Centre of the box.
    pub fn center(&self) -> Point3<f64> {
        nalgebra::center(&self.min, &self.max)
    }

    /// Half the extents.
    pub fn half_extents(&self) -> Vector3<f64> {
        (self.max - self.min) * 0.5
    }

    /// The box grown by `m` on every side.
    pub fn dilated(&self, m: f64) -> Aabb {
        let v = Vector3::repeat(m);
        Aabb::new(self.min - v, self.max + v)
    }

    /// Whether `p` is in the closed box.
    pub fn contains_point(&self, p: &Point3<f64>) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] && p[i] <= self.max[i])
    }

    /// Whether `other` lies inside this closed box.
    pub fn contains(&self, other: &Aabb) -> bool {
        (0..3).all(|i| other.min[i] >= self.min[i] && other.max[i] <= self.max[i])
    }

    /// Whether the two closed boxes share a point.
    pub fn intersects(&self, other: &Aabb) -> bool {
        (0..3).all(|i| other.min[i] <= self.max[i] && other.max[i] >= self.min[i])
    }

    /// Euclidean distance from `p` to the box (0 inside).
    pub fn distance_to_point(&self, p: &Point3<f64>) -> f64 {
        let mut s = 0.0;
        for i in 0..3 {
            let d = (self.min[i] - p[i]).max(p[i] - self.max[i]).max(0.0);
            s += d * d;
        }
        s.sqrt()
    }

    /// A box containing the image of this box under `pose` (centre and half extents
    /// mapped by `|R|`).
    pub fn transformed(&self, pose: &Pose) -> Aabb {
        let c = pose * self.center();
        let r = pose.rotation.to_rotation_matrix().into_inner().abs();
        let h = r * self.half_extents();
        Aabb::new(c - h, c + h)
    }
}

/// The exact range of `sin` over `[u0, u1]`.
pub fn sin_range(u0: f64, u1: f64) -> (f64, f64) {
    if u1 - u0 >= TAU || u0.is_nan() || u1.is_nan() || u0.abs().max(u1.abs()) > 1e9 {
        return (-1.0, 1.0);
    }
    let (s0, s1) = (u0.sin(), u1.sin());
    let (mut lo, mut hi) = (s0.min(s1), s0.max(s1));
    // Does [u0, u1] contain π/2 + 2kπ (a maximum) or −π/2 + 2kπ (a minimum)?
    let contains = |c: f64| {
        let k = ((u0 - c) / TAU).ceil();
        c + k * TAU <= u1
    };
    if contains(FRAC_PI_2) {
        hi = 1.0;
    }
    if contains(-FRAC_PI_2) {
        lo = -1.0;
    }
    (lo, hi)
}

/// Interval `s · [lo, hi]`.
fn scale(s: f64, (lo, hi): (f64, f64)) -> (f64, f64) {
    if s >= 0.0 {
        (s * lo, s * hi)
    } else {
        (s * hi, s * lo)
    }
}

impl Helix {
    /// A conservative AABB of the segment `t_φ([d0, d1])` in the helix's start tip frame.
    /// Requires `d0 ≤ d1`.
    pub fn segment_aabb(&self, d0: f64, d1: f64) -> Aabb {
        let (a, s, c, q) = (
            self.helix_radius(),
            self.axial_rate(),
            self.cos_slope(),
            self.angular_rate(),
        );
        let (u0, u1) = (q * d0, q * d1);
        let sin = sin_range(u0, u1);
        let cos = sin_range(u0 + FRAC_PI_2, u1 + FRAC_PI_2);
        let lin_x = scale(s * c, (d0, d1));
        let lin_z = scale(s * s, (d0, d1));
        let osc_x = scale(-a * s, sin);
        let osc_z = scale(a * c, sin);
        let y = (a * (cos.0 - 1.0), a * (cos.1 - 1.0));
        let x = (osc_x.0 + lin_x.0, osc_x.1 + lin_x.1);
        let z = (osc_z.0 + lin_z.0, osc_z.1 + lin_z.1);
        // Outward margin for rounding in the closed form (relative 1e-12 plus absolute).
        let m = 1e-12 * (1.0 + a + d0.abs().max(d1.abs())) + 4.0 * f64::EPSILON * PI;
        Aabb::new(
            Point3::new(x.0 - m, y.0 - m, z.0 - m),
            Point3::new(x.1 + m, y.1 + m, z.1 + m),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]

        /// The interval box contains every point of the segment, on random
        /// segments including φ = 0 and huge |φ|.
        #[test]
        fn segment_box_contains_dense_samples(
            theta_frac in -1.0f64..1.0, kind in 0u8..4, d0 in 0.0f64..8.0, w in 0.0f64..4.0,
            r in 0.2f64..4.0,
        ) {
            let h = match kind {
                0 => Helix::new(r, 0.0).unwrap(),
                1 => Helix::new(r, 1e7 * theta_frac.signum()).unwrap(),
                _ => Helix::from_slope(r, theta_frac * 1.5).unwrap(),
            };
            let (d0, d1) = (d0 * r, (d0 + w) * r);
            let b = h.segment_aabb(d0, d1);
            for i in 0..=2000 {
                let d = d0 + (d1 - d0) * i as f64 / 2000.0;
                let p = Point3::from(h.position(d));
                prop_assert!(b.contains_point(&p), "d={} p={} box={:?}", d, p, b);
            }
        }

        /// Samples strictly inside `[u0, u1]`: the test once sampled at `u0 + (500 w)/500`,
        /// which rounds past `u1` (the case in proptest-regressions/interval.txt).
        #[test]
        fn sin_range_contains_samples(u0 in -20.0f64..20.0, w in 0.0f64..7.0) {
            let u1 = u0 + w;
            let (lo, hi) = sin_range(u0, u1);
            for i in 0..=500 {
                let v = (u0 + w * (i as f64 / 500.0)).clamp(u0, u1).sin();
                prop_assert!(v >= lo - 1e-15 && v <= hi + 1e-15);
            }
        }

        /// The transformed box contains the transformed samples.
        #[test]
        fn transformed_box_is_conservative(phi in -10.0f64..10.0, d0 in 0.0f64..3.0, w in 0.0f64..1.0,
                                           ax in -1.0f64..1.0, ay in -1.0f64..1.0, ang in -3.0f64..3.0) {
            let h = Helix::new(1.0, phi).unwrap();
            let axis = nalgebra::Unit::new_normalize(Vector3::new(ax, ay, 0.5));
            let pose = Pose::from_parts(nalgebra::Translation3::new(1.0, -2.0, 0.5),
                                        nalgebra::UnitQuaternion::from_axis_angle(&axis, ang));
            let b = h.segment_aabb(d0, d0 + w).transformed(&pose);
            for i in 0..=200 {
                let p = pose * Point3::from(h.position(d0 + w * i as f64 / 200.0));
                prop_assert!(b.contains_point(&p));
            }
        }
    }

    #[test]
    fn boxes_shrink_with_the_interval() {
        let h = Helix::new(1.0, 2.0).unwrap();
        let big = h.segment_aabb(1.0, 2.0).half_extents().norm();
        let small = h.segment_aabb(1.0, 1.001).half_extents().norm();
        assert!(small < 2e-3 * big.max(1.0));
    }
}
