//! Material points embedded in the mesh by barycentric coordinates (SI units).
//!
//! A point embedded in tetrahedron `t` with barycentric weights `w` (in the rest
//! configuration, `Σ w = 1`) is at `x = Σ_k w_k x_{t_k}` in any configuration: it moves
//! with the tissue. The needle's cut path and the target are such points.

use crate::{Mesh, Tissue};
use nalgebra::{Matrix3, Point3, Vector3};

/// A material point: a tetrahedron and barycentric weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Embedded {
    /// Index of the tetrahedron.
    pub tet: usize,
    /// Its four node indices.
    pub nodes: [usize; 4],
    /// Barycentric weights, summing to one.
    pub weights: [f64; 4],
}

impl Embedded {
    /// The point's position for node positions `x`, m.
    pub fn position(&self, x: &[Point3<f64>]) -> Point3<f64> {
        let mut p = Vector3::zeros();
        for (n, w) in self.nodes.iter().zip(&self.weights) {
            p += x[*n].coords * *w;
        }
        Point3::from(p)
    }

    /// The point's velocity for node velocities `v`, m/s.
    pub fn velocity(&self, v: &[Vector3<f64>]) -> Vector3<f64> {
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(n, w)| v[*n] * *w)
            .sum()
    }
}

/// Barycentric coordinates of `p` in the tetrahedron with corners `c`, or `None` if
/// the tetrahedron is degenerate.
pub fn barycentric(c: &[Point3<f64>; 4], p: &Point3<f64>) -> Option<[f64; 4]> {
    let m = Matrix3::from_columns(&[c[1] - c[0], c[2] - c[0], c[3] - c[0]]);
    let l = m.try_inverse()? * (p - c[0]);
    Some([1.0 - l.x - l.y - l.z, l.x, l.y, l.z])
}

/// Tolerance on barycentric weights for a point on a face or edge, dimensionless.
const INSIDE_TOL: f64 = 1e-9;

/// The structured cell `(i, j, k)` of `mesh` containing rest point `x`, clamped to the
/// mesh (cells of side `size / cells`).
fn cell_of(mesh: &Mesh, x: &Point3<f64>) -> [usize; 3] {
    let h = mesh.size / mesh.cells as f64;
    let c = |v: f64| ((v / h).floor().max(0.0) as usize).min(mesh.cells - 1);
    [c(x.x), c(x.y), c(x.z)]
}

/// Embeds `p` in the tetrahedron of a structured cube mesh (see [`Mesh::cube`]) that
/// contains it in the configuration `x`, searching the cells within `reach` of the
/// cell that contains the rest point `guess`. Returns `None` if no searched
/// tetrahedron contains `p` (for example, `p` is outside the body).
pub fn locate(
    mesh: &Mesh,
    x: &[Point3<f64>],
    p: &Point3<f64>,
    guess: &Point3<f64>,
    reach: usize,
) -> Option<Embedded> {
    search(mesh, guess, reach, |t| {
        barycentric(&mesh.tets[t].map(|a| x[a]), p)
    })
}

/// The tetrahedron among the cells within `reach` of `guess`'s cell whose smallest
/// barycentric weight (`weights(t)`, `None` for a degenerate one) is largest, if that
/// weight is not below [`INSIDE_TOL`]'s margin; the first such in the search order on
/// ties.
fn search(
    mesh: &Mesh,
    guess: &Point3<f64>,
    reach: usize,
    weights: impl Fn(usize) -> Option<[f64; 4]>,
) -> Option<Embedded> {
    let n = mesh.cells;
    let [ci, cj, ck] = cell_of(mesh, guess);
    let range = |c: usize| c.saturating_sub(reach)..(c + reach + 1).min(n);
    let mut best: Option<(f64, Embedded)> = None;
    for i in range(ci) {
        for j in range(cj) {
            for k in range(ck) {
                let first = 6 * ((i * n + j) * n + k);
                for t in first..first + 6 {
                    let Some(w) = weights(t) else {
                        continue;
                    };
                    let worst = w.iter().copied().fold(f64::INFINITY, f64::min);
                    if best.as_ref().is_none_or(|(b, _)| worst > *b) {
                        best = Some((
                            worst,
                            Embedded {
                                tet: t,
                                nodes: mesh.tets[t],
                                weights: w,
                            },
                        ));
                    }
                }
            }
        }
    }
    best.filter(|(worst, _)| *worst >= -INSIDE_TOL)
        .map(|(_, e)| e)
}

/// Embeds the rest point `p` of `tissue`'s structured mesh (rest configuration). The
/// weights are [`barycentric`]'s, from the elements' stored inverse edge matrices
/// `Dm⁻¹` (the same inverse of the same rest edges, so the same numbers) instead of
/// inverting six edge matrices per point.
pub fn locate_rest(tissue: &Tissue, p: &Point3<f64>) -> Option<Embedded> {
    let tets = tissue.elements();
    search(tissue.mesh(), p, 0, |t| {
        let e = &tets[t];
        let l = e.dm_inv * (p - e.rest[0]);
        Some([1.0 - l.x - l.y - l.z, l.x, l.y, l.z])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Material;

    /// Embedded points reproduce their rest position and follow an affine motion
    /// exactly (linear interpolation is exact for affine fields).
    #[test]
    fn embedded_points_follow_affine_motion() {
        let t = Tissue::paper_cube(4, Material::default()).unwrap();
        let pts = [
            Point3::new(0.0, 0.05, 0.05),
            Point3::new(0.013, 0.071, 0.0999),
            Point3::new(0.1, 0.1, 0.1),
            Point3::new(0.025, 0.05, 0.075),
        ];
        let embedded: Vec<Embedded> = pts.iter().map(|p| locate_rest(&t, p).unwrap()).collect();
        for (e, p) in embedded.iter().zip(&pts) {
            assert!((e.position(t.positions()) - p).norm() < 1e-15);
            assert!((e.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        let a = Matrix3::new(1.01, 0.02, 0.0, -0.01, 0.98, 0.03, 0.0, 0.01, 1.02);
        let b = Vector3::new(0.001, -0.002, 0.0005);
        // Any configuration of the nodes, also one that moves the fixed bottom face.
        let x: Vec<Point3<f64>> = t
            .positions()
            .iter()
            .map(|x| Point3::from(a * x.coords + b))
            .collect();
        for (e, p) in embedded.iter().zip(&pts) {
            let want = a * p.coords + b;
            assert!((e.position(&x).coords - want).norm() < 1e-15);
            // And it is found again from its deformed position.
            let again = locate(t.mesh(), &x, &Point3::from(want), p, 1).unwrap();
            assert!((again.position(&x).coords - want).norm() < 1e-14);
        }
        assert!(locate_rest(&t, &Point3::new(0.11, 0.05, 0.05)).is_none());
        // The stored inverses give the inverted edge matrices' weights, bit for bit, at
        // points inside cells, on faces, edges and nodes.
        let mesh = t.mesh();
        for i in 0..=40 {
            let p = Point3::new(
                0.0025 * i as f64,
                0.1 - 0.00237 * i as f64,
                0.05 + 0.0011 * i as f64,
            );
            for q in [p, Point3::new(0.025 * (i % 5) as f64, p.y, p.z)] {
                let want = locate(mesh, &mesh.nodes, &q, &q, 0);
                let got = locate_rest(&t, &q);
                let bits = |e: &Option<Embedded>| e.map(|e| (e.tet, e.weights.map(f64::to_bits)));
                assert_eq!(bits(&got), bits(&want), "{q}");
            }
        }
    }
}
