//! Obstacle shapes: spheres, boxes and capsules (vessels). Each implements [`Shape`]: a
//! signed clearance and a conservative "surely disjoint from this box" test (and, for a
//! shape used as a region, "surely contains this box"), which is all the truncation of Section V-D needs, so new shapes need no change to the
//! controller. Lengths in the controller's unit (default `r`), world coordinates.

use crate::ControlError;
use nalgebra::Point3;
use needlesteer_math::{finite, Aabb};
use std::fmt::Debug;

/// A solid obstacle shape.
pub trait Shape: Debug + Send + Sync {
    /// Signed clearance of `p`: the distance to the surface, positive outside, negative
    /// inside (an exact Euclidean distance or a lower bound of it outside).
    fn clearance(&self, p: &Point3<f64>) -> f64;
    /// `true` only if the closed box surely does not touch the shape (conservative:
    /// `false` when unsure).
    fn disjoint_from(&self, aabb: &Aabb) -> bool;
    /// `true` only if the closed box surely lies inside the shape (conservative: `false`
    /// when unsure). Used when the shape is a region the needle must stay in; the
    /// default never vouches for a box.
    fn contains_box(&self, _aabb: &Aabb) -> bool {
        false
    }
    /// The shape as one of the built-in primitives, for drawing (`None` for any other
    /// shape).
    fn primitive(&self) -> Option<Primitive> {
        None
    }
}

/// The built-in obstacle shapes, as plain data (for drawing and files).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Primitive {
    /// A solid sphere.
    Sphere(Sphere),
    /// A solid axis-aligned box.
    Box(Aabb),
    /// A solid capsule.
    Capsule(Capsule),
}

/// Distance from `p` to the segment `a`–`b`.
pub fn point_segment_distance(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

/// A solid sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre.
    pub center: Point3<f64>,
    /// Radius (> 0).
    pub radius: f64,
}

impl Shape for Sphere {
    fn primitive(&self) -> Option<Primitive> {
        Some(Primitive::Sphere(*self))
    }
    fn clearance(&self, p: &Point3<f64>) -> f64 {
        (p - self.center).norm() - self.radius
    }
    fn disjoint_from(&self, aabb: &Aabb) -> bool {
        aabb.distance_to_point(&self.center) > self.radius
    }
    fn contains_box(&self, aabb: &Aabb) -> bool {
        // The ball is convex: it holds the box if it holds every corner.
        corners(aabb).all(|p| (p - self.center).norm() <= self.radius)
    }
}

/// A solid axis-aligned box obstacle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxObstacle {
    /// Its extent.
    pub aabb: Aabb,
}

impl Shape for BoxObstacle {
    fn primitive(&self) -> Option<Primitive> {
        Some(Primitive::Box(self.aabb))
    }
    fn clearance(&self, p: &Point3<f64>) -> f64 {
        let outside = self.aabb.distance_to_point(p);
        if outside > 0.0 {
            return outside;
        }
        // Inside: minus the distance to the nearest face.
        -(0..3)
            .map(|i| (p[i] - self.aabb.min[i]).min(self.aabb.max[i] - p[i]))
            .fold(f64::INFINITY, f64::min)
    }
    fn disjoint_from(&self, aabb: &Aabb) -> bool {
        !self.aabb.intersects(aabb)
    }
    fn contains_box(&self, aabb: &Aabb) -> bool {
        self.aabb.contains(aabb)
    }
}

/// A solid capsule: all points within `radius` of the segment `a`–`b` (a vessel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capsule {
    /// One end of the axis.
    pub a: Point3<f64>,
    /// The other end.
    pub b: Point3<f64>,
    /// Radius (> 0).
    pub radius: f64,
}

impl Capsule {
    fn axis_distance(&self, p: &Point3<f64>) -> f64 {
        point_segment_distance(p, &self.a, &self.b)
    }
}

impl Shape for Capsule {
    fn primitive(&self) -> Option<Primitive> {
        Some(Primitive::Capsule(*self))
    }
    fn clearance(&self, p: &Point3<f64>) -> f64 {
        self.axis_distance(p) - self.radius
    }
    fn disjoint_from(&self, aabb: &Aabb) -> bool {
        // The box lies in the ball of radius |half extents| about its centre.
        self.axis_distance(&aabb.center()) - aabb.half_extents().norm() > self.radius
    }
    fn contains_box(&self, aabb: &Aabb) -> bool {
        // The capsule is convex: it holds the box if it holds every corner.
        corners(aabb).all(|p| self.axis_distance(&p) <= self.radius)
    }
}

/// The eight corners of a box.
fn corners(aabb: &Aabb) -> impl Iterator<Item = Point3<f64>> + '_ {
    (0..8).map(move |k| {
        let pick = |bit: usize, i: usize| {
            if k >> bit & 1 == 1 {
                aabb.max[i]
            } else {
                aabb.min[i]
            }
        };
        Point3::new(pick(0, 0), pick(1, 1), pick(2, 2))
    })
}

pub(crate) fn check_point(p: &Point3<f64>, name: &'static str) -> Result<(), ControlError> {
    for v in p.iter() {
        finite(name, *v)?;
    }
    Ok(())
}

pub(crate) fn checked_box(
    min: Point3<f64>,
    max: Point3<f64>,
    name: &'static str,
) -> Result<Aabb, ControlError> {
    check_point(&min, name)?;
    check_point(&max, name)?;
    for i in 0..3 {
        if min[i] >= max[i] {
            return Err(ControlError::InvalidConfig {
                name,
                value: max[i] - min[i],
                expected: "min < max on every axis (an inverted or empty box)",
            });
        }
    }
    Ok(Aabb::new(min, max))
}
