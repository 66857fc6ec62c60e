//! A solid bounded by a closed, consistently oriented triangle mesh (an organ, a bone, a
//! vessel tree, or the region the needle must stay in).
//!
//! As an obstacle it is a [`Shape`]: its clearance is the exact Euclidean distance to the
//! surface (the closest triangle, found through a bounding-volume hierarchy), negative
//! inside; inside is decided by the angle-weighted pseudo-normal of the closest feature
//! (Bærentzen and Aanæs), which is exact for a closed, consistently oriented mesh away
//! from rounding at the surface. [`Shape::disjoint_from`] and [`Shape::contains_box`] are
//! conservative: a box is disjoint when its circumscribed ball misses the solid, or when no
//! triangle touches the box (grown by a small slack) and its centre is outside; it is
//! contained likewise with the centre inside. A [`Workspace`](super::Workspace) takes a
//! mesh as an obstacle ([`with_obstacle`](super::Workspace::with_obstacle)) or as a region
//! the needle must stay inside ([`with_region`](super::Workspace::with_region)).
//!
//! **Units and frame.** The mesh keeps the coordinates it is given, as they are, in the
//! controller's length unit and world frame: a scene in millimetres (anatomy in RAS mm)
//! gives a controller whose radius `r` is in millimetres too. Nothing is rescaled.
//!
//! **Orientation.** The triangles must be consistently oriented; a mesh whose triangles
//! all face inward (negative enclosed volume) is flipped to face outward, not refused.
//!
//! **Regions.** A needle inside a mesh region must start inside it by more than the
//! mesh's slack (`10⁻⁹` of its size plus its largest coordinate), not on its surface
//! (the box bounds, by contrast, admit a start on a face).
//!
//! ```
//! use nalgebra::Point3;
//! use needlesteer_control::workspace::{mesh_fixtures::icosphere, paper_box, Shape};
//! use std::sync::Arc;
//!
//! // A meshed ball of radius 0.5 r at (0, -1, 3) r, in the Table I box.
//! let organ = Arc::new(icosphere(Point3::new(0.0, -1.0, 3.0), 0.5, 3).unwrap());
//! let ws = paper_box(1.0).with_obstacle(organ.clone());
//! assert!(organ.clearance(&Point3::new(0.0, -1.0, 3.0)) < -0.49);
//! assert!(!ws.admits(&Point3::new(0.0, -1.2, 3.0)) && ws.admits(&Point3::origin()));
//! ```

use super::mesh_check::check_mesh;
use super::shapes::Shape;
use super::triangle_box::triangle_touches_box;
use crate::ControlError;
use nalgebra::Point3;
use needlesteer_math::Aabb;
use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use std::fmt;

pub use super::mesh_check::{MAX_TRIANGLES, MIN_TRIANGLES};

/// Slack, relative to the mesh's size, by which a box is grown before the triangle test,
/// so rounding in the test cannot miss a contact.
const RELATIVE_SLACK: f64 = 1e-9;

/// A solid bounded by a closed, consistently oriented triangle mesh, in the controller's
/// length unit and world frame.
#[derive(Clone)]
pub struct MeshSolid {
    mesh: TriMesh,
    bounds: Aabb,
    volume: f64,
    slack: f64,
}

impl fmt::Debug for MeshSolid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MeshSolid")
            .field("triangles", &self.triangle_count())
            .field("vertices", &self.vertex_count())
            .field("bounds", &self.bounds)
            .field("volume", &self.volume)
            .finish()
    }
}

fn to_parry(p: &Point3<f64>) -> Vector {
    Vector::new(p.x, p.y, p.z)
}

fn from_parry(v: Vector) -> Point3<f64> {
    Point3::new(v.x, v.y, v.z)
}

impl MeshSolid {
    /// The solid bounded by `triangles` (indices into `vertices`, counter-clockwise seen
    /// from outside; a mesh wound the other way throughout is flipped). Refused with an
    /// error naming the first offence (in vertex or triangle order): a non-finite vertex ([`ControlError::MeshVertex`]),
    /// fewer than [`MIN_TRIANGLES`] or more than [`MAX_TRIANGLES`] triangles, an index out
    /// of range or a degenerate triangle ([`ControlError::MeshTriangle`]), an edge not
    /// shared by exactly two triangles in opposite directions ([`ControlError::MeshEdge`],
    /// with its two vertex indices), a vertex where two sheets of the surface touch
    /// ([`ControlError::MeshVertexFan`]), or a zero enclosed volume. Self-intersection is
    /// not checked (it would cost far more than the queries); a self-intersecting mesh
    /// has no well-defined inside.
    pub fn new(vertices: Vec<Point3<f64>>, triangles: Vec<[u32; 3]>) -> Result<Self, ControlError> {
        let volume = check_mesh(&vertices, &triangles)?;
        let mut triangles = triangles;
        if volume < 0.0 {
            triangles.iter_mut().for_each(|t| t.swap(1, 2));
        }
        let (lo, hi) = vertices
            .iter()
            .fold((vertices[0], vertices[0]), |(lo, hi), p| {
                (lo.inf(p), hi.sup(p))
            });
        let bounds = Aabb::new(lo, hi);
        let size = (hi - lo).norm() + lo.coords.abs().max().max(hi.coords.abs().max());
        let points = vertices.iter().map(to_parry).collect();
        let mesh =
            TriMesh::with_flags(points, triangles, TriMeshFlags::ORIENTED).map_err(|_| {
                ControlError::InvalidConfig {
                    name: "mesh triangle count",
                    value: 0.0,
                    expected: "a non-empty mesh",
                }
            })?;
        Ok(Self {
            mesh,
            bounds,
            volume: volume.abs(),
            slack: RELATIVE_SLACK * size,
        })
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.mesh.num_triangles()
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.mesh.vertices().len()
    }

    /// Vertex `i` (panics if `i ≥ vertex_count()`).
    pub fn vertex(&self, i: usize) -> Point3<f64> {
        from_parry(self.mesh.vertices()[i])
    }

    /// Triangle `i` as vertex indices, counter-clockwise seen from outside (panics if
    /// `i ≥ triangle_count()`).
    pub fn triangle(&self, i: usize) -> [u32; 3] {
        self.mesh.indices()[i]
    }

    /// The bounding box of the vertices.
    pub fn bounds(&self) -> &Aabb {
        &self.bounds
    }

    /// The enclosed volume (length unit cubed, > 0).
    pub fn volume(&self) -> f64 {
        self.volume
    }

    /// Whether `p` is inside the closed solid.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        self.clearance(p) <= 0.0
    }

    /// Whether some triangle touches the box grown by the slack.
    fn touches_surface(&self, aabb: &Aabb) -> bool {
        let b = aabb.dilated(self.slack);
        let (lo, hi) = (to_parry(&b.min), to_parry(&b.max));
        let overlaps = |mins: Vector, maxs: Vector| {
            mins.x <= hi.x
                && mins.y <= hi.y
                && mins.z <= hi.z
                && maxs.x >= lo.x
                && maxs.y >= lo.y
                && maxs.z >= lo.z
        };
        let mut leaves = self.mesh.bvh().leaves(|node| {
            let a = node.aabb();
            overlaps(a.mins, a.maxs)
        });
        leaves.any(|i| {
            let t = self.mesh.triangle(i);
            triangle_touches_box(&[from_parry(t.a), from_parry(t.b), from_parry(t.c)], &b)
        })
    }
}

impl Shape for MeshSolid {
    fn clearance(&self, p: &Point3<f64>) -> f64 {
        let q = to_parry(p);
        let proj = self.mesh.project_local_point(q, false);
        let d = (proj.point - q).length();
        if proj.is_inside {
            -d
        } else {
            d
        }
    }

    fn disjoint_from(&self, aabb: &Aabb) -> bool {
        if !self.bounds.dilated(self.slack).intersects(aabb) {
            return true;
        }
        let c = self.clearance(&aabb.center());
        if c > aabb.half_extents().norm() + self.slack {
            return true;
        }
        // The box is connected: if the surface misses it, it is all inside or all outside.
        c > 0.0 && !self.touches_surface(aabb)
    }

    fn contains_box(&self, aabb: &Aabb) -> bool {
        if !self.bounds.contains(aabb) {
            return false;
        }
        let c = self.clearance(&aabb.center());
        if -c > aabb.half_extents().norm() + self.slack {
            return true;
        }
        c < 0.0 && !self.touches_surface(aabb)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::workspace::mesh_fixtures::icosphere_triangles;

    fn tetrahedron() -> (Vec<Point3<f64>>, Vec<[u32; 3]>) {
        let v = vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
        ];
        (v, vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    }

    #[test]
    fn a_tetrahedron_is_a_solid_and_inward_winding_is_flipped() {
        let (v, f) = tetrahedron();
        let m = MeshSolid::new(v.clone(), f.clone()).unwrap();
        assert!((m.volume() - 1.0 / 6.0).abs() < 1e-15);
        let inward: Vec<_> = f.iter().map(|t| [t[0], t[2], t[1]]).collect();
        let flipped = MeshSolid::new(v, inward).unwrap();
        assert!((flipped.volume() - 1.0 / 6.0).abs() < 1e-15);
        for s in [&m, &flipped] {
            assert!(s.clearance(&Point3::new(0.1, 0.1, 0.1)) < 0.0);
            assert!((s.clearance(&Point3::new(-1.0, 0.2, 0.2)) - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn an_open_mesh_is_refused_naming_its_first_bad_edge() {
        let (v, mut f) = tetrahedron();
        f.push([0, 1, 2]); // a fifth triangle doubles edge 0 -> 1's reverse...
        let e = MeshSolid::new(v.clone(), f).unwrap_err();
        assert!(matches!(e, ControlError::MeshEdge { .. }), "{e}");
        let (v2, f2) = icosphere_triangles(1);
        let open = f2[1..].to_vec();
        let e = MeshSolid::new(v2, open).unwrap_err();
        // Triangle 0 was [a, ab, ca]; the first triangle left that borders it names the edge.
        match e {
            ControlError::MeshEdge { from, to, problem } => {
                assert!(problem.starts_with("open"), "{problem}");
                let t0 = icosphere_triangles(1).1[0];
                let edges = [(t0[1], t0[0]), (t0[2], t0[1]), (t0[0], t0[2])];
                assert!(edges.contains(&(from, to)), "{from} -> {to} of {t0:?}");
            }
            e => panic!("{e}"),
        }
        // Inconsistent orientation: one triangle reversed.
        let (v3, mut f3) = tetrahedron();
        f3[3].swap(1, 2);
        let e = MeshSolid::new(v3, f3).unwrap_err();
        assert!(matches!(e, ControlError::MeshEdge { .. }), "{e}");
        assert!(e.is_input());
        let _ = v;
    }

    /// Two tetrahedra touching at one vertex pass the edge check but not the fan check.
    #[test]
    fn two_solids_touching_at_a_vertex_are_refused() {
        let (mut v, f) = tetrahedron();
        let mirrored: Vec<_> = v[1..].iter().map(|p| Point3::from(-p.coords)).collect();
        v.extend(mirrored);
        let mut g = f.clone();
        // The mirror image reverses orientation, so each triangle is wound the other way.
        let shift = |i: u32| if i == 0 { 0 } else { i + 3 };
        g.extend(f.iter().map(|t| [shift(t[0]), shift(t[2]), shift(t[1])]));
        let e = MeshSolid::new(v, g).unwrap_err();
        assert_eq!(e, ControlError::MeshVertexFan { vertex: 0 }, "{e}");
    }

    #[test]
    fn bad_vertices_and_triangles_are_refused() {
        let (mut v, f) = tetrahedron();
        v[2].y = f64::NAN;
        let e = MeshSolid::new(v, f.clone()).unwrap_err();
        assert!(
            matches!(e, ControlError::MeshVertex { vertex: 2, .. }),
            "{e}"
        );
        let (v, _) = tetrahedron();
        let e = MeshSolid::new(v.clone(), f[..3].to_vec()).unwrap_err();
        assert!(matches!(e, ControlError::InvalidConfig { .. }), "{e}");
        let mut g = f.clone();
        g[1] = [0, 1, 9];
        let e = MeshSolid::new(v.clone(), g).unwrap_err();
        assert!(
            matches!(e, ControlError::MeshTriangle { triangle: 1, .. }),
            "{e}"
        );
        let mut w = v.clone();
        w[3] = Point3::new(0.5, 0.5, 0.0); // on the plane of the base: zero-area faces
        let e = MeshSolid::new(w, f.clone()).unwrap_err();
        assert!(matches!(e, ControlError::MeshTriangle { .. }), "{e}");
        let many = vec![[0, 1, 2]; MAX_TRIANGLES + 1];
        let e = MeshSolid::new(v, many).unwrap_err();
        assert!(matches!(e, ControlError::OutOfRange { .. }), "{e}");
    }
}
