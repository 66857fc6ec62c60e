//! Loads with a physical support: a force spread over a ball of tissue instead of a
//! point (SI units).
//!
//! A point load in a linear elastic solid has no converged displacement: Kelvin's
//! solution is `u ∝ F/(μ ρ)` at distance `ρ`, so the displacement under the load grows
//! without bound as the mesh is refined (like `1/h` for linear tetrahedra of size `h`).
//! A force `F` spread over a ball of radius `R` with a smooth density
//! `ψ(y) ∝ (1 − |y − c|²/R²)²` has a finite, mesh-independent response once `h ≪ R`.
//!
//! The density is integrated over the tets the ball crosses by a symmetric lattice
//! quadrature: sample points `y_j = c + R ξ_j` on a cubic lattice of spacing `R/k`
//! inside the unit ball, weighted by `ψ(ξ_j)` and normalised to one, each embedded in
//! the rest mesh with its barycentric weights. The node weights are
//! `W_n = Σ_j ψ_j w_n(y_j)`: they sum to one, and their first moment is the centre
//! (`Σ_n W_n X_n = Σ_j ψ_j y_j = c`, the lattice being symmetric and the interpolation
//! exact for affine fields), so a spread point sits at `c` at rest and follows any affine
//! motion of the tissue exactly; in a deformed tissue it is at the ψ-weighted mean
//! position of its ball. A force `F` on it gives `W_n F` to node `n` (the consistent
//! load of the density), and its virtual work is `F · Σ W_n δx_n`.
//!
//! Samples outside the body are dropped with their mirror image (`ξ` and `−ξ`), so the
//! first moment stays exact next to a face.
//!
//! The same weights give the ball's mean deformation gradient
//! ([`Spread::mean_gradient`], a weighted least-squares affine fit of the node
//! positions), whose polar rotation is the tissue's mean rotation around the point: the
//! rotation that turns the needle's tip ([`crate::insertion`]).
//!
//! The needle uses spread points twice ([`crate::insertion`]): for its tip's contact
//! force, and for each path point of its bending energy (the energy of the polyline
//! through the spread points, whose forces are then spread by construction).

use crate::embedding::{locate_rest, Embedded};
use crate::Tissue;
use nalgebra::{Matrix3, Point3, Vector3};

/// Lattice points per radius of the quadrature (`k`): `(2k + 1)³` candidates, about
/// `4.2 k³` of them inside the ball (123 at `k = 3`).
pub const SPREAD_LATTICE: usize = 3;

/// A point of the tissue whose load is spread over a ball: node weights summing to one
/// with first moment the ball's centre (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Spread {
    /// Rest centre `c`, m.
    centre: Point3<f64>,
    /// Ball radius `R`, m.
    radius: f64,
    /// Node indices and weights `W_n` (distinct nodes, weights summing to one).
    weights: Vec<(usize, f64)>,
}

impl Spread {
    /// The ball of radius `radius` (m, > 0) about rest point `centre` of `tissue`'s
    /// structured mesh, or `None` if the centre is outside the body or the radius is
    /// not positive and finite.
    pub fn ball(tissue: &Tissue, centre: &Point3<f64>, radius: f64) -> Option<Self> {
        if !(radius > 0.0 && radius.is_finite()) {
            return None;
        }
        let middle = locate_rest(tissue, centre)?;
        let k = SPREAD_LATTICE as i64;
        let mut acc: Vec<(usize, f64)> = Vec::new();
        let mut total = 0.0;
        let add = |e: &Embedded, psi: f64, acc: &mut Vec<(usize, f64)>| {
            for (n, w) in e.nodes.iter().zip(&e.weights) {
                match acc.iter_mut().find(|(m, _)| m == n) {
                    Some((_, v)) => *v += psi * w,
                    None => acc.push((*n, psi * w)),
                }
            }
        };
        for i in -k..=k {
            for j in -k..=k {
                for l in -k..=k {
                    // Each mirror pair once: the first non-zero coordinate positive.
                    let key = if i != 0 {
                        i
                    } else if j != 0 {
                        j
                    } else {
                        l
                    };
                    if key < 0 {
                        continue;
                    }
                    let xi = Vector3::new(i as f64, j as f64, l as f64) / k as f64;
                    let s = xi.norm_squared();
                    if s >= 1.0 {
                        continue;
                    }
                    let psi = (1.0 - s) * (1.0 - s);
                    if key == 0 {
                        add(&middle, psi, &mut acc);
                        total += psi;
                        continue;
                    }
                    let a = locate_rest(tissue, &(centre + xi * radius));
                    let b = locate_rest(tissue, &(centre - xi * radius));
                    if let (Some(a), Some(b)) = (a, b) {
                        add(&a, psi, &mut acc);
                        add(&b, psi, &mut acc);
                        total += 2.0 * psi;
                    }
                }
            }
        }
        for (_, w) in &mut acc {
            *w /= total;
        }
        acc.retain(|(_, w)| *w != 0.0);
        acc.sort_by_key(|(n, _)| *n);
        Some(Self {
            centre: *centre,
            radius,
            weights: acc,
        })
    }

    /// The rest centre, m.
    pub fn centre(&self) -> Point3<f64> {
        self.centre
    }

    /// The ball radius, m.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The node weights `(node, W_n)`, ascending by node, summing to one.
    pub fn weights(&self) -> &[(usize, f64)] {
        &self.weights
    }

    /// The ball's mean deformation gradient at node positions `x` (`rest` the rest
    /// positions of all nodes): the weighted least-squares fit of an affine map to the
    /// node positions, `F̄ = C D⁻¹` with `C = Σ W_n (x_n − x̄)(X_n − c)ᵀ` and
    /// `D = Σ W_n (X_n − c)(X_n − c)ᵀ` (`x̄` the spread point's position, `c` the
    /// centre). Exact for affine motions (`F̄ = A` for `x = A X + b`). `None` if the
    /// weighted nodes do not span space.
    pub fn mean_gradient(&self, rest: &[Point3<f64>], x: &[Point3<f64>]) -> Option<Matrix3<f64>> {
        let xbar = self.position(x);
        let mut c = Matrix3::zeros();
        let mut d = Matrix3::zeros();
        for (n, w) in &self.weights {
            let dx = x[*n] - xbar;
            let dr = rest[*n] - self.centre;
            c += dx * dr.transpose() * *w;
            d += dr * dr.transpose() * *w;
        }
        d.try_inverse().map(|di| c * di)
    }

    /// The point's position `Σ W_n x_n` for node positions `x`, m.
    pub fn position(&self, x: &[Point3<f64>]) -> Point3<f64> {
        Point3::from(
            self.weights
                .iter()
                .map(|(n, w)| x[*n].coords * *w)
                .sum::<Vector3<f64>>(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Material;

    /// The weights sum to one and reproduce the centre at rest and any affine motion,
    /// inside the body and next to a face (mirror pairs dropped together).
    #[test]
    fn a_spread_point_follows_affine_motion() {
        let t = Tissue::paper_cube(8, Material::default()).unwrap();
        let a = Matrix3::new(1.01, 0.02, 0.0, -0.01, 0.98, 0.03, 0.0, 0.01, 1.02);
        let b = Vector3::new(0.001, -0.002, 0.0005);
        let x: Vec<Point3<f64>> = t
            .positions()
            .iter()
            .map(|p| Point3::from(a * p.coords + b))
            .collect();
        for (c, r) in [
            (Point3::new(0.05, 0.05, 0.05), 0.0125),
            (Point3::new(0.031, 0.067, 0.052), 0.01),
            (Point3::new(0.004, 0.05, 0.05), 0.0125),
        ] {
            let s = Spread::ball(&t, &c, r).unwrap();
            let sum: f64 = s.weights().iter().map(|(_, w)| w).sum();
            assert!((sum - 1.0).abs() < 1e-12, "{sum}");
            assert!((s.position(t.positions()) - c).norm() < 1e-15);
            assert!((s.position(&x).coords - (a * c.coords + b)).norm() < 1e-15);
            let f = s.mean_gradient(t.positions(), &x).unwrap();
            assert!((f - a).norm() < 1e-12, "{f}");
            assert!(
                s.weights().len() > 4,
                "spread over {} nodes",
                s.weights().len()
            );
        }
        assert!(Spread::ball(&t, &Point3::new(0.2, 0.05, 0.05), 0.01).is_none());
        assert!(Spread::ball(&t, &Point3::new(0.05, 0.05, 0.05), 0.0).is_none());
    }
}
