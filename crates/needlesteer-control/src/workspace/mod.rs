//! The workspace `W` and obstacles, and the safe truncation of proposals (Section V-D).
//!
//! * [`shapes`]: obstacle shapes (spheres, boxes, capsules) and the [`Shape`] trait;
//! * [`mesh`]: a solid bounded by a closed triangle mesh, as an obstacle or a region;
//! * [`mesh_fixtures`]: meshed analytic solids (an icosphere, a torus);
//! * [`region`]: the [`Workspace`], bounds plus obstacles, with its point and box tests;
//! * [`triangle_box`]: the triangle–box overlap test the mesh's box tests use;
//! * [`truncation`]: the Section V-D truncation of a helix segment to the workspace;
//! * [`fixtures`]: the paper's bounded workspace and the latency benchmark's obstacles.

pub mod fixtures;
pub mod mesh;
mod mesh_check;
pub mod mesh_fixtures;
pub mod region;
pub mod shapes;
pub mod triangle_box;
pub mod truncation;

pub use fixtures::{bench_obstacles, paper_box};
pub use mesh::{MeshSolid, MAX_TRIANGLES, MIN_TRIANGLES};
pub use region::{Workspace, BOUNDARY_SLACK};
pub use shapes::{point_segment_distance, BoxObstacle, Capsule, Primitive, Shape, Sphere};
pub use truncation::{Truncation, MAX_BOXES};

#[cfg(test)]
mod tests;
