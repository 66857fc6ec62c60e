//! Meshed analytic solids (an icosphere and a torus), for tests, benchmarks and examples.
//! Lengths in the controller's unit, world coordinates; triangles face outward.

use super::mesh::MeshSolid;
use crate::ControlError;
use nalgebra::{Point3, Vector3};
use std::collections::HashMap;
use std::f64::consts::TAU;

/// The vertices and triangles of the unit icosphere: the icosahedron with each triangle
/// split `subdivisions` times into four, its vertices pushed onto the unit sphere
/// (`20 · 4^subdivisions` triangles).
pub fn icosphere_triangles(subdivisions: u32) -> (Vec<Point3<f64>>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<Vector3<f64>> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| Vector3::new(x, y, z).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..subdivisions {
        let mut mid = HashMap::new();
        let mut midpoint = |a: u32, b: u32, v: &mut Vec<Vector3<f64>>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                v.push((v[a as usize] + v[b as usize]).normalize());
                v.len() as u32 - 1
            })
        };
        f = f
            .iter()
            .flat_map(|&[a, b, c]| {
                let (ab, bc, ca) = (
                    midpoint(a, b, &mut v),
                    midpoint(b, c, &mut v),
                    midpoint(c, a, &mut v),
                );
                [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
            })
            .collect();
    }
    (v.into_iter().map(Point3::from).collect(), f)
}

/// The icosphere of [`icosphere_triangles`] scaled to `radius` about `center`.
pub fn icosphere(
    center: Point3<f64>,
    radius: f64,
    subdivisions: u32,
) -> Result<MeshSolid, ControlError> {
    let (v, f) = icosphere_triangles(subdivisions);
    MeshSolid::new(v.iter().map(|p| center + p.coords * radius).collect(), f)
}

/// A torus about the `z` axis through `center`: tube radius `minor` about the circle of
/// radius `major`, on an `n × m` grid (`2 n m` triangles; `n` around the axis, `m`
/// around the tube).
pub fn torus(
    center: Point3<f64>,
    major: f64,
    minor: f64,
    (n, m): (u32, u32),
) -> Result<MeshSolid, ControlError> {
    let mut v = Vec::with_capacity((n * m) as usize);
    for i in 0..n {
        let u = TAU * i as f64 / n as f64;
        for j in 0..m {
            let w = TAU * j as f64 / m as f64;
            let rho = major + minor * w.cos();
            v.push(center + Vector3::new(rho * u.cos(), rho * u.sin(), minor * w.sin()));
        }
    }
    let id = |i: u32, j: u32| (i % n) * m + (j % m);
    let mut f = Vec::with_capacity(2 * (n * m) as usize);
    for i in 0..n {
        for j in 0..m {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            f.push([a, b, c]);
            f.push([a, c, d]);
        }
    }
    MeshSolid::new(v, f)
}

/// The winding number of the closed surface `triangles` about `p`, from the triangles'
/// solid angles (Van Oosterom and Strackee, 1983):
/// `w = (1/4π) Σ 2 atan2(a·(b×c), |a||b||c| + (a·b)|c| + (b·c)|a| + (c·a)|b|)`, with
/// `a, b, c` the vertices relative to `p`. It is 1 inside a closed outward mesh and 0
/// outside: a check of a mesh's inside test that shares nothing with it.
pub fn winding_number(
    triangles: impl IntoIterator<Item = [Point3<f64>; 3]>,
    p: &Point3<f64>,
) -> f64 {
    let sum: f64 = triangles
        .into_iter()
        .map(|[a, b, c]| {
            let (a, b, c) = (a - p, b - p, c - p);
            let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
            let num = a.dot(&b.cross(&c));
            let den = la * lb * lc + a.dot(&b) * lc + b.dot(&c) * la + c.dot(&a) * lb;
            2.0 * num.atan2(den)
        })
        .sum();
    sum / (4.0 * std::f64::consts::PI)
}

/// The triangles of `mesh` as vertex positions, in triangle order.
pub fn triangle_points(mesh: &MeshSolid) -> impl Iterator<Item = [Point3<f64>; 3]> + '_ {
    (0..mesh.triangle_count()).map(|i| mesh.triangle(i).map(|k| mesh.vertex(k as usize)))
}
