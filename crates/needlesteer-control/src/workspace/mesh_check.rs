//! The checks a triangle mesh must pass before it is used as a solid: finite vertices,
//! a size within [`MAX_TRIANGLES`], no degenerate triangle, every edge shared by exactly
//! two triangles in opposite directions (closed and consistently oriented), the triangles
//! around every vertex forming one fan (manifold), and a non-zero enclosed volume.

use crate::ControlError;
use nalgebra::Point3;

/// Most triangles a mesh may have (a bound on memory and on the time to build its
/// bounding-volume hierarchy).
pub const MAX_TRIANGLES: usize = 2_000_000;

/// Fewest triangles of a closed mesh (a tetrahedron).
pub const MIN_TRIANGLES: usize = 4;

/// A triangle whose two edges from its first vertex make an angle with sine below this
/// is degenerate (a sliver has no usable normal).
const DEGENERATE_SINE: f64 = 1e-12;

/// Checks the vertices and triangles of a mesh and returns its signed volume (positive
/// when the triangles are ordered counter-clockwise seen from outside).
pub(crate) fn check_mesh(
    vertices: &[Point3<f64>],
    triangles: &[[u32; 3]],
) -> Result<f64, ControlError> {
    check_size(triangles.len())?;
    for (vertex, p) in vertices.iter().enumerate() {
        if let Some(&value) = p.iter().find(|v| !v.is_finite()) {
            return Err(ControlError::MeshVertex { vertex, value });
        }
    }
    for (triangle, t) in triangles.iter().enumerate() {
        check_triangle(vertices, triangle, *t)?;
    }
    check_edges(triangles)?;
    check_fans(triangles)?;
    let volume = signed_volume(vertices, triangles);
    if volume == 0.0 || !volume.is_finite() {
        return Err(ControlError::InvalidConfig {
            name: "mesh enclosed volume",
            value: volume,
            expected: "a non-zero volume (the mesh encloses a solid)",
        });
    }
    Ok(volume)
}

fn check_size(n: usize) -> Result<(), ControlError> {
    if n < MIN_TRIANGLES {
        return Err(ControlError::InvalidConfig {
            name: "mesh triangle count",
            value: n as f64,
            expected: "at least 4 triangles (a closed mesh)",
        });
    }
    if n > MAX_TRIANGLES {
        return Err(ControlError::OutOfRange {
            name: "mesh triangle count",
            value: n as f64,
            limit: "MAX_TRIANGLES = 2000000",
        });
    }
    Ok(())
}

fn check_triangle(
    vertices: &[Point3<f64>],
    triangle: usize,
    t: [u32; 3],
) -> Result<(), ControlError> {
    let bad = |problem| ControlError::MeshTriangle {
        triangle,
        vertices: t,
        problem,
    };
    if t.iter().any(|&i| i as usize >= vertices.len()) {
        return Err(bad("a vertex index is out of range"));
    }
    if t[0] == t[1] || t[1] == t[2] || t[2] == t[0] {
        return Err(bad("degenerate (a repeated vertex)"));
    }
    let [a, b, c] = t.map(|i| vertices[i as usize]);
    let (u, v) = (b - a, c - a);
    let area2 = u.cross(&v).norm();
    if area2.is_nan() || area2 <= DEGENERATE_SINE * u.norm() * v.norm() {
        return Err(bad("degenerate (zero area)"));
    }
    Ok(())
}

/// Every directed edge `a → b` must occur once, and its reverse `b → a` once: then each
/// undirected edge is shared by exactly two triangles that traverse it in opposite
/// directions. The first failing edge, in triangle order, is reported.
fn check_edges(triangles: &[[u32; 3]]) -> Result<(), ControlError> {
    let directed = |t: &[u32; 3]| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])];
    let mut edges: Vec<(u32, u32)> = triangles.iter().flat_map(directed).collect();
    edges.sort_unstable();
    let count = |e: (u32, u32)| {
        let lo = edges.partition_point(|x| *x < e);
        edges[lo..].iter().take_while(|x| **x == e).count()
    };
    for t in triangles {
        for (from, to) in directed(t) {
            let problem = if count((from, to)) > 1 {
                "two triangles traverse it in the same direction (inconsistent orientation, \
                 or more than two triangles share it)"
            } else {
                match count((to, from)) {
                    0 => "open (no triangle traverses it the other way)",
                    1 => continue,
                    _ => "shared by more than two triangles (not manifold)",
                }
            };
            return Err(ControlError::MeshEdge { from, to, problem });
        }
    }
    Ok(())
}

/// Around each vertex `v`, each triangle `(v, a, b)` steps from neighbour `a` to `b`;
/// with the edges checked, these steps form cycles, and the vertex is manifold when they
/// form one. The lowest failing vertex is reported.
fn check_fans(triangles: &[[u32; 3]]) -> Result<(), ControlError> {
    let mut steps: Vec<(u32, u32, u32)> = triangles
        .iter()
        .flat_map(|t| [(t[0], t[1], t[2]), (t[1], t[2], t[0]), (t[2], t[0], t[1])])
        .collect();
    steps.sort_unstable();
    for fan in steps.chunk_by(|x, y| x.0 == y.0) {
        let next = |a: u32| fan[fan.partition_point(|s| s.1 < a)].2;
        let start = fan[0].1;
        let (mut a, mut len) = (next(start), 1);
        while a != start && len <= fan.len() {
            a = next(a);
            len += 1;
        }
        if len != fan.len() {
            return Err(ControlError::MeshVertexFan { vertex: fan[0].0 });
        }
    }
    Ok(())
}

/// Signed volume enclosed by the triangles (divergence theorem), computed about the
/// centroid of the vertices to limit cancellation.
pub(crate) fn signed_volume(vertices: &[Point3<f64>], triangles: &[[u32; 3]]) -> f64 {
    let o = vertices.iter().fold(Point3::origin(), |s, p| s + p.coords) / vertices.len() as f64;
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize] - o);
            a.dot(&b.cross(&c))
        })
        .sum::<f64>()
        / 6.0
}
