//! The workspace `W` and obstacles, and the safe truncation of proposals (Section V-D).
//!
//! A proposal `t([0, D])` is admitted only if it provably stays inside the workspace
//! bounds and outside every obstacle. `D` is found by the paper's recursive bisection:
//! on `I = [d0, d1]`, if the interval bounding box of the segment
//! ([`Helix::segment_aabb`]) is safe, all of `I` is; if `|I| < tol` we cannot rule out a
//! collision and stop at `I`'s lower end; otherwise we bisect, recurse on the lower half,
//! and on the upper half only if the lower half was entirely safe. The result is
//! conservative: every admitted point is safe, though up to `tol` of safe insertion may
//! be given up before a boundary.
//!
//! Shapes implement [`Shape`]: a point test, a signed clearance, and a conservative
//! "surely disjoint from this box" test. New shapes need no change to the controller.
//! Lengths are in the controller's unit (default `r`), in world coordinates.

use crate::ControlError;
use nalgebra::Point3;
use needlesteer_math::{Aabb, Helix, Pose};
use std::fmt::Debug;
use std::sync::Arc;

/// Slack (length units) by which the workspace bounds are widened in box tests: far
/// below any physical tolerance, far above the rounding margin of [`Helix::segment_aabb`].
pub const BOUNDARY_SLACK: f64 = 1e-9;

/// Most interval boxes one truncation may examine (a bound on worst-case latency).
pub const MAX_BOXES: usize = 256;

/// A solid obstacle shape.
pub trait Shape: Debug + Send + Sync {
    /// Signed clearance of `p`: the distance to the surface, positive outside, negative
    /// inside (an exact Euclidean distance or a lower bound of it outside).
    fn clearance(&self, p: &Point3<f64>) -> f64;
    /// `true` only if the closed box surely does not touch the shape (conservative:
    /// `false` when unsure).
    fn disjoint_from(&self, aabb: &Aabb) -> bool;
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
    fn clearance(&self, p: &Point3<f64>) -> f64 {
        (p - self.center).norm() - self.radius
    }
    fn disjoint_from(&self, aabb: &Aabb) -> bool {
        aabb.distance_to_point(&self.center) > self.radius
    }
}

/// A solid axis-aligned box obstacle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxObstacle {
    /// Its extent.
    pub aabb: Aabb,
}

impl Shape for BoxObstacle {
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
    fn clearance(&self, p: &Point3<f64>) -> f64 {
        self.axis_distance(p) - self.radius
    }
    fn disjoint_from(&self, aabb: &Aabb) -> bool {
        // The box lies in the ball of radius |half extents| about its centre.
        self.axis_distance(&aabb.center()) - aabb.half_extents().norm() > self.radius
    }
}

/// The workspace: optional box bounds and any number of obstacles.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    bounds: Option<Aabb>,
    obstacles: Vec<Arc<dyn Shape>>,
}

impl Workspace {
    /// All of R³ with no obstacles (the paper's reference).
    pub fn unbounded() -> Self {
        Self::default()
    }

    /// The axis-aligned box `[min, max]`; each `min` coordinate must be below `max`.
    pub fn boxed(min: Point3<f64>, max: Point3<f64>) -> Result<Self, ControlError> {
        let b = checked_box(min, max, "workspace box")?;
        Ok(Self {
            bounds: Some(b),
            obstacles: Vec::new(),
        })
    }

    /// Adds an obstacle.
    pub fn with_obstacle(mut self, shape: Arc<dyn Shape>) -> Self {
        self.obstacles.push(shape);
        self
    }

    /// Adds a sphere, checking its radius.
    pub fn with_sphere(self, center: Point3<f64>, radius: f64) -> Result<Self, ControlError> {
        check_radius(radius, "sphere radius")?;
        check_point(&center, "sphere centre")?;
        Ok(self.with_obstacle(Arc::new(Sphere { center, radius })))
    }

    /// Adds a box obstacle, checking its corners.
    pub fn with_box(self, min: Point3<f64>, max: Point3<f64>) -> Result<Self, ControlError> {
        let aabb = checked_box(min, max, "box obstacle")?;
        Ok(self.with_obstacle(Arc::new(BoxObstacle { aabb })))
    }

    /// Adds a capsule, checking its radius.
    pub fn with_capsule(
        self,
        a: Point3<f64>,
        b: Point3<f64>,
        radius: f64,
    ) -> Result<Self, ControlError> {
        check_radius(radius, "capsule radius")?;
        check_point(&a, "capsule end")?;
        check_point(&b, "capsule end")?;
        Ok(self.with_obstacle(Arc::new(Capsule { a, b, radius })))
    }

    /// The box bounds, if any.
    pub fn bounds(&self) -> Option<&Aabb> {
        self.bounds.as_ref()
    }

    /// Number of obstacles.
    pub fn obstacle_count(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether the workspace constrains anything at all.
    pub fn is_unbounded(&self) -> bool {
        self.bounds.is_none() && self.obstacles.is_empty()
    }

    /// Signed clearance of `p`: the smallest distance to a bound or obstacle surface,
    /// positive when `p` is admissible (`+∞` for an unbounded workspace).
    pub fn clearance(&self, p: &Point3<f64>) -> f64 {
        let mut c = f64::INFINITY;
        if let Some(b) = &self.bounds {
            let outside = b.distance_to_point(p);
            c = if outside > 0.0 {
                -outside
            } else {
                (0..3)
                    .map(|i| (p[i] - b.min[i]).min(b.max[i] - p[i]))
                    .fold(f64::INFINITY, f64::min)
            };
        }
        for o in &self.obstacles {
            c = c.min(o.clearance(p));
        }
        c
    }

    /// Whether `p` is admissible (inside the bounds, outside every obstacle).
    pub fn admits(&self, p: &Point3<f64>) -> bool {
        self.clearance(p) >= 0.0
    }

    /// Whether every point of the closed box is admissible (conservative). The bounds
    /// are widened by [`BOUNDARY_SLACK`] so that a needle starting on a face (the paper's
    /// box has the insertion point on `z = 0`) is not rejected for the rounding margin of
    /// its own bounding boxes.
    ///
    /// Obstacles are tested against the box grown by `margin` (a clearance to keep from
    /// them); the bounds are not, since the needle enters through a face.
    pub fn admits_box(&self, aabb: &Aabb, margin: f64) -> bool {
        if let Some(b) = &self.bounds {
            if !b.dilated(BOUNDARY_SLACK).contains(aabb) {
                return false;
            }
        }
        if self.obstacles.is_empty() {
            return true;
        }
        let grown = aabb.dilated(margin);
        self.obstacles.iter().all(|o| o.disjoint_from(&grown))
    }

    /// The Section V-D truncation: the largest `D ∈ [d0, d1]` found by bisection to
    /// tolerance `tol` such that the helix segment `t([d0, D])`, started at world pose
    /// `start`, provably stays inside the bounds and keeps a clearance of at least
    /// `margin ≥ 0` from every obstacle. Returns `d0` if nothing can be admitted. `boxes` counts the
    /// bounding boxes examined.
    #[allow(clippy::too_many_arguments)]
    pub fn truncate(
        &self,
        start: &Pose,
        helix: &Helix,
        d0: f64,
        d1: f64,
        tol: f64,
        margin: f64,
        boxes: &mut u64,
    ) -> f64 {
        if self.is_unbounded() {
            return d1;
        }
        // The recursion of Section V-D, run as adaptive stepping: `lo` is proven safe up
        // to itself; a rejected box is halved, an accepted one lets the next box double.
        // Both stop at the same criterion (a rejected box narrower than `tol`), but this
        // order needs O(1) rejected boxes per accepted one, not O(log), so paths that
        // run close to a boundary stay cheap.
        //
        // Worst-case latency is bounded: after `MAX_BOXES` boxes the segment is cut at the
        // last proven point, which is conservative (paths that run along a boundary, where
        // boxes must shrink to the clearance, are cut short rather than searched long).
        let mut lo = d0;
        let mut w = d1 - d0;
        let mut used = 0;
        while lo < d1 && used < MAX_BOXES {
            let hi = (lo + w).min(d1);
            used += 1;
            let b = helix.segment_aabb(lo, hi).transformed(start);
            if self.admits_box(&b, margin) {
                lo = hi;
                w *= 2.0;
            } else if hi - lo < tol {
                break;
            } else {
                w = 0.5 * (hi - lo);
            }
        }
        *boxes += used as u64;
        lo
    }
}

fn check_point(p: &Point3<f64>, name: &'static str) -> Result<(), ControlError> {
    for v in p.iter() {
        if !v.is_finite() {
            return Err(ControlError::InvalidConfig {
                name,
                value: *v,
                expected: "finite coordinates",
            });
        }
    }
    Ok(())
}

fn check_radius(r: f64, name: &'static str) -> Result<(), ControlError> {
    if r.is_finite() && r > 0.0 {
        Ok(())
    } else {
        Err(ControlError::InvalidConfig {
            name,
            value: r,
            expected: "a finite radius > 0",
        })
    }
}

fn checked_box(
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

/// The bounded workspace of Table I, `[−3r, 3r] × [−3r, 3r] × [0, 6r]`.
pub fn paper_box(radius: f64) -> Workspace {
    Workspace::boxed(
        Point3::new(-3.0, -3.0, 0.0) * radius,
        Point3::new(3.0, 3.0, 6.0) * radius,
    )
    .expect("a valid box")
}

/// The `bench --suite obstacles` scene: [`paper_box`] with 10 spheres of radius
/// `0.3 r`, at fixed positions (in units of `r`) near the region R plane `x = 0`:
/// `(±0.5, −2, 2)`, `(0.4, −1, 3.5)`, `(−0.4, 0, 2.5)`, `(0.5, 1, 4)`, `(−0.5, 2, 3)`,
/// `(0, −2.5, 5)`, `(0.6, 0.5, 5.5)`, `(−0.6, −0.5, 4.5)`, `(0, 2.5, 1.5)`.
pub fn bench_obstacles(radius: f64) -> Workspace {
    let centers = [
        (0.5, -2.0, 2.0),
        (-0.5, -2.0, 2.0),
        (0.4, -1.0, 3.5),
        (-0.4, 0.0, 2.5),
        (0.5, 1.0, 4.0),
        (-0.5, 2.0, 3.0),
        (0.0, -2.5, 5.0),
        (0.6, 0.5, 5.5),
        (-0.6, -0.5, 4.5),
        (0.0, 2.5, 1.5),
    ];
    centers.iter().fold(paper_box(radius), |w, &(x, y, z)| {
        w.with_sphere(Point3::new(x, y, z) * radius, 0.3 * radius)
            .expect("a valid sphere")
    })
}

/// Offsets `v` along each axis; used by tests.
#[cfg(test)]
fn offset(p: Point3<f64>, v: f64) -> Point3<f64> {
    p + nalgebra::Vector3::repeat(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn shape_clearances() {
        let s = Sphere {
            center: Point3::origin(),
            radius: 1.0,
        };
        assert!((s.clearance(&Point3::new(2.0, 0.0, 0.0)) - 1.0).abs() < 1e-15);
        let b = BoxObstacle {
            aabb: Aabb::new(Point3::origin(), offset(Point3::origin(), 2.0)),
        };
        assert!((b.clearance(&Point3::new(1.0, 1.0, 1.5)) + 0.5).abs() < 1e-15);
        assert!((b.clearance(&Point3::new(3.0, 1.0, 1.0)) - 1.0).abs() < 1e-15);
        let c = Capsule {
            a: Point3::origin(),
            b: Point3::new(0.0, 0.0, 4.0),
            radius: 0.5,
        };
        assert!((c.clearance(&Point3::new(1.0, 0.0, 2.0)) - 0.5).abs() < 1e-15);
        assert!((c.clearance(&Point3::new(0.0, 0.0, 5.0)) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn invalid_shapes_are_rejected() {
        assert!(Workspace::boxed(Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 1.0)).is_err());
        assert!(Workspace::unbounded()
            .with_sphere(Point3::origin(), -1.0)
            .is_err());
        assert!(Workspace::unbounded()
            .with_capsule(Point3::origin(), Point3::origin(), 0.0)
            .is_err());
        assert!(Workspace::unbounded()
            .with_box(Point3::origin(), Point3::new(1.0, 1.0, f64::NAN))
            .is_err());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        /// Truncation is conservative: every sampled point of t([0, D]) is
        /// admissible, and it is tight to within about `tol` of the first collision.
        #[test]
        fn truncation_never_admits_a_colliding_point(
            phi in -30.0f64..30.0, cx in -1.0f64..1.0, cy in -1.5f64..0.5, cz in 0.5f64..3.0,
            rad in 0.1f64..0.6, bz in 2.0f64..6.0,
        ) {
            let ws = Workspace::boxed(Point3::new(-2.0, -2.0, -0.5), Point3::new(2.0, 2.0, bz)).unwrap()
                .with_sphere(Point3::new(cx, cy, cz), rad).unwrap()
                .with_capsule(Point3::new(-1.0, 1.0, 1.0), Point3::new(1.0, 1.0, 2.0), 0.2).unwrap();
            prop_assume!(ws.admits(&Point3::origin()));
            let h = Helix::new(1.0, phi).unwrap();
            let tol = 1e-3;
            let mut boxes = 0;
            let d = ws.truncate(&Pose::identity(), &h, 0.0, 8.0, tol, 0.0, &mut boxes);
            let n = 4000;
            for i in 0..=n {
                let s = d * i as f64 / n as f64;
                prop_assert!(ws.admits(&Point3::from(h.position(s))), "s={} of D={}", s, d);
            }
            // Tightness: unless nothing was cut, the tip at D is within a few tol of a
            // surface (the rejected box of width < tol lies within ~2√3 tol of t(D)).
            if d < 8.0 {
                let c = ws.clearance(&Point3::from(h.position(d)));
                prop_assert!(c < 4.0 * tol, "D={} clearance {}", d, c);
            }
        }
    }
}
