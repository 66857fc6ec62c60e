//! Structured tetrahedral meshes of a box (SI units).

use crate::FemError;
use nalgebra::Point3;
use needlesteer_math::positive;

/// The finest structured cube mesh, hexes per side (35 937 nodes, 196 608 tets): memory
/// and time per step grow with its cube.
pub const MAX_CELLS: usize = 32;

/// The default mesh of the 10 cm cube, hexes per side (2197 nodes, 10 368 tets, near
/// the paper's 2763 vertices and 13 375 tets): the resolution of a single trial unless a
/// scene or a flag says otherwise. The finest mesh of the convergence study that runs
/// faster than real time (about 100 steps of 20 ms per second on two cores, against 25
/// on 16 cells), and one whose target displacements, open-loop errors, tip forces and
/// turning radius are within 10 % (or 0.1 mm below 1 mm) of those on 16 cells. The
/// closed-loop errors, decided within a trial's last millimetre, spread between nearby
/// targets by more than that (0.03 to 0.87 mm on 12 cells in Figure 1), so their means
/// over six targets meet the goal or miss it by about one standard error.
pub const DEFAULT_CELLS: usize = 12;

/// The sweep mesh, hexes per side (8: 729 nodes, 3072 tets): the resolution of the
/// studies that run many trials (Figure 9's targets, the imaging seeds, the baselines'
/// tissue rows) and of the tests of properties that do not depend on the mesh.
pub const SWEEP_CELLS: usize = 8;

/// A tetrahedral mesh: rest node positions and tetrahedra (node indices, positively
/// oriented).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Rest positions, m.
    pub nodes: Vec<Point3<f64>>,
    /// Tetrahedra, each four node indices with positive signed volume.
    pub tets: Vec<[usize; 4]>,
    /// Cells per side (for structured meshes).
    pub cells: usize,
    /// Edge length of the cube, m.
    pub size: f64,
}

impl Mesh {
    /// The cube `[0, size]³` with `cells` hexahedra per side, each split into 6
    /// tetrahedra around its main diagonal (the Freudenthal split, conforming between
    /// neighbours): `(cells + 1)³` nodes and `6 cells³` tets. `Mesh::cube(0.1, 12)` is
    /// the default 2197-node, 10 368-tet mesh ([`DEFAULT_CELLS`]), `Mesh::cube(0.1, 8)`
    /// the 729-node sweep mesh ([`SWEEP_CELLS`]).
    pub fn cube(size: f64, cells: usize) -> Result<Self, FemError> {
        positive("size", size)?;
        if !(1..=MAX_CELLS).contains(&cells) {
            return Err(FemError::InvalidParameter {
                name: "cells",
                value: cells as f64,
                expected: "1 to MAX_CELLS = 32 cells per side",
            });
        }
        let n = cells + 1;
        let h = size / cells as f64;
        let id = |i: usize, j: usize, k: usize| (i * n + j) * n + k;
        let mut nodes = Vec::with_capacity(n * n * n);
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    nodes.push(Point3::new(i as f64 * h, j as f64 * h, k as f64 * h));
                }
            }
        }
        const PERMS: [[usize; 3]; 6] = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        let mut tets = Vec::with_capacity(6 * cells * cells * cells);
        for i in 0..cells {
            for j in 0..cells {
                for k in 0..cells {
                    for p in PERMS {
                        let mut c = [i, j, k];
                        let mut t = [id(c[0], c[1], c[2]); 4];
                        for (s, axis) in p.iter().enumerate() {
                            c[*axis] += 1;
                            t[s + 1] = id(c[0], c[1], c[2]);
                        }
                        if signed_volume(&nodes, &t) < 0.0 {
                            t.swap(2, 3);
                        }
                        tets.push(t);
                    }
                }
            }
        }
        Ok(Self {
            nodes,
            tets,
            cells,
            size,
        })
    }
}

/// A nested-dissection order of `nodes` (a fill-reducing order for the Cholesky
/// factorization): split the node set at the middle distinct coordinate of its longest
/// extent, order each side recursively, the nodes on the splitting plane last. For a
/// structured grid the plane is a grid plane and separates the two sides exactly; for
/// any node set the result is a permutation.
pub fn nested_dissection(nodes: &[Point3<f64>]) -> Vec<usize> {
    fn recurse(nodes: &[Point3<f64>], ids: Vec<usize>, out: &mut Vec<usize>) {
        if ids.len() <= 16 {
            out.extend(ids);
            return;
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for &i in &ids {
            for a in 0..3 {
                lo[a] = lo[a].min(nodes[i][a]);
                hi[a] = hi[a].max(nodes[i][a]);
            }
        }
        let axis = (0..3)
            .max_by(|a, b| (hi[*a] - lo[*a]).total_cmp(&(hi[*b] - lo[*b])))
            .unwrap_or(0);
        let mut values: Vec<f64> = ids.iter().map(|&i| nodes[i][axis]).collect();
        values.sort_by(f64::total_cmp);
        values.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (1.0 + b.abs()));
        if values.len() < 3 {
            out.extend(ids);
            return;
        }
        let mid = values[values.len() / 2];
        let tol = 1e-12 * (1.0 + mid.abs());
        let (mut left, mut right, mut sep) = (Vec::new(), Vec::new(), Vec::new());
        for i in ids {
            let v = nodes[i][axis];
            if (v - mid).abs() <= tol {
                sep.push(i);
            } else if v < mid {
                left.push(i);
            } else {
                right.push(i);
            }
        }
        recurse(nodes, left, out);
        recurse(nodes, right, out);
        out.extend(sep);
    }
    let mut out = Vec::with_capacity(nodes.len());
    recurse(nodes, (0..nodes.len()).collect(), &mut out);
    out
}

/// Signed volume of tetrahedron `t`.
pub fn signed_volume(nodes: &[Point3<f64>], t: &[usize; 4]) -> f64 {
    let (a, b, c, d) = (nodes[t[0]], nodes[t[1]], nodes[t[2]], nodes[t[3]]);
    (b - a).cross(&(c - a)).dot(&(d - a)) / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_mesh_counts_and_volume() {
        let m = Mesh::cube(0.1, 8).unwrap();
        assert_eq!(m.nodes.len(), 729);
        assert_eq!(m.tets.len(), 3072);
        let v: f64 = m.tets.iter().map(|t| signed_volume(&m.nodes, t)).sum();
        assert!((v - 1e-3).abs() < 1e-15);
        assert!(m.tets.iter().all(|t| signed_volume(&m.nodes, t) > 0.0));
        assert_eq!(Mesh::cube(0.1, 16).unwrap().nodes.len(), 4913);
    }

    /// The nested-dissection order is a permutation.
    #[test]
    fn nested_dissection_is_a_permutation() {
        let m = Mesh::cube(0.1, 8).unwrap();
        let mut order = nested_dissection(&m.nodes);
        order.sort();
        assert_eq!(order, (0..m.nodes.len()).collect::<Vec<_>>());
    }

    /// Conformity: every interior triangular face is shared by exactly two tets.
    #[test]
    fn mesh_is_conforming() {
        let m = Mesh::cube(1.0, 3).unwrap();
        let mut faces = std::collections::HashMap::new();
        for t in &m.tets {
            for skip in 0..4 {
                let mut f: Vec<usize> = (0..4).filter(|i| *i != skip).map(|i| t[i]).collect();
                f.sort();
                *faces.entry(f).or_insert(0) += 1;
            }
        }
        let boundary = faces.values().filter(|c| **c == 1).count();
        assert!(faces.values().all(|c| *c == 1 || *c == 2));
        // 6 faces × 3² squares × 2 triangles.
        assert_eq!(boundary, 6 * 9 * 2);
    }
}
