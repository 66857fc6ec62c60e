//! The workspace `W`: optional box bounds, any number of regions the needle must stay
//! inside (a [`MeshSolid`](super::MeshSolid) of the tissue, say) and any number of
//! obstacles, with the point and box tests the truncation of Section V-D is built on. Lengths in the controller's
//! unit (default `r`), world coordinates.

use super::shapes::{check_point, checked_box, BoxObstacle, Capsule, Shape, Sphere};
use crate::ControlError;
use nalgebra::Point3;
use needlesteer_math::{positive, Aabb};
use std::sync::Arc;

/// Slack (length units) by which the workspace bounds are widened in box tests: far
/// below any physical tolerance, far above the rounding margin of
/// [`Helix::segment_aabb`](needlesteer_math::Helix::segment_aabb).
pub const BOUNDARY_SLACK: f64 = 1e-9;

/// The workspace: optional box bounds, regions and obstacles. A point is admissible when
/// it is inside the bounds and every region and outside every obstacle.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    bounds: Option<Aabb>,
    regions: Vec<Arc<dyn Shape>>,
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
            ..Self::default()
        })
    }

    /// Adds a region the needle must stay inside, like the bounds: its box test is
    /// [`Shape::contains_box`], with the same [`BOUNDARY_SLACK`] and no margin (the needle
    /// enters through its surface). Its clearance inside should be exact, since the
    /// workspace's clearance is minus the region's.
    pub fn with_region(mut self, shape: Arc<dyn Shape>) -> Self {
        self.regions.push(shape);
        self
    }

    /// Adds an obstacle.
    pub fn with_obstacle(mut self, shape: Arc<dyn Shape>) -> Self {
        self.obstacles.push(shape);
        self
    }

    /// Adds a sphere, checking its radius.
    pub fn with_sphere(self, center: Point3<f64>, radius: f64) -> Result<Self, ControlError> {
        positive("sphere radius", radius)?;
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
        positive("capsule radius", radius)?;
        check_point(&a, "capsule end")?;
        check_point(&b, "capsule end")?;
        Ok(self.with_obstacle(Arc::new(Capsule { a, b, radius })))
    }

    /// The box bounds, if any.
    pub fn bounds(&self) -> Option<&Aabb> {
        self.bounds.as_ref()
    }

    /// The regions the needle must stay inside.
    pub fn regions(&self) -> &[Arc<dyn Shape>] {
        &self.regions
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[Arc<dyn Shape>] {
        &self.obstacles
    }

    /// Number of obstacles.
    pub fn obstacle_count(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether the workspace constrains anything at all.
    pub fn is_unbounded(&self) -> bool {
        self.bounds.is_none() && self.regions.is_empty() && self.obstacles.is_empty()
    }

    /// Signed clearance of `p`: the smallest distance to a bound, region or obstacle surface,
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
        for r in &self.regions {
            c = c.min(-r.clearance(p));
        }
        for o in &self.obstacles {
            c = c.min(o.clearance(p));
        }
        c
    }

    /// Whether `p` is admissible (inside the bounds and every region, outside every
    /// obstacle).
    pub fn admits(&self, p: &Point3<f64>) -> bool {
        self.clearance(p) >= 0.0
    }

    /// Whether every point of the closed box is admissible (conservative). The bounds
    /// are widened by [`BOUNDARY_SLACK`] so that a needle starting on a face (the paper's
    /// box has the insertion point on `z = 0`) is not rejected for the rounding margin of
    /// its own bounding boxes. Regions are tested likewise, against the box shrunk by
    /// [`BOUNDARY_SLACK`].
    ///
    /// Obstacles are tested against the box grown by `margin` (a clearance to keep from
    /// them); the bounds are not, since the needle enters through a face.
    pub fn admits_box(&self, aabb: &Aabb, margin: f64) -> bool {
        if let Some(b) = &self.bounds {
            if !b.dilated(BOUNDARY_SLACK).contains(aabb) {
                return false;
            }
        }
        if !self.regions.is_empty() {
            let inner = shrunk(aabb, BOUNDARY_SLACK);
            if !self.regions.iter().all(|r| r.contains_box(&inner)) {
                return false;
            }
        }
        if self.obstacles.is_empty() {
            return true;
        }
        let grown = aabb.dilated(margin);
        self.obstacles.iter().all(|o| o.disjoint_from(&grown))
    }
}

/// The box shrunk by `m` on every side (to its centre plane on an axis thinner than `2m`).
fn shrunk(aabb: &Aabb, m: f64) -> Aabb {
    let c = aabb.center();
    let mut b = *aabb;
    for i in 0..3 {
        b.min[i] = (b.min[i] + m).min(c[i]);
        b.max[i] = (b.max[i] - m).max(c[i]);
    }
    b
}
