//! The discrete elastic rod: the reference model of the needle's bending energy
//! (bending and stretching; SI units), checked against finite differences and beam theory.
//! The insertion uses this energy's quadratic form on the embedded path
//! (`needlesteer_fem::insertion`), equal to it to second order in the turning angle.
//!
//! Nodes `x_0 … x_n`, edges `e_i = x_{i+1} − x_i` of rest length `l`. At each interior
//! vertex the discrete curvature binormal (Bergou et al., *Discrete Elastic Rods*, 2008)
//! is `κb_i = 2 e_{i−1} × e_i / (|e_{i−1}| |e_i| + e_{i−1}·e_i)`, with `|κb| = 2 tan(φ/2)`
//! for the turning angle `φ`. The energy is
//! `E = Σ_i EI |κb_i|² / (2 l) + Σ_i EA (|e_i| − l)² / (2 l)`: bending with stiffness
//! `EI`, and a stiff stretching term that keeps the rod effectively inextensible.
//! The paper's needle transmits twist from base to tip directly and models no torsional
//! friction, so the rod carries no twist degree of freedom (the bevel direction is a
//! frame carried along; a torsional model can be added here).

use nalgebra::{DMatrix, DVector, Point3, Vector3};
use needlesteer_fem::needle::wire_bending_stiffness;
use needlesteer_fem::FemError;
use needlesteer_math::positive;

/// A discrete elastic rod.
#[derive(Debug, Clone, PartialEq)]
struct Rod {
    /// Node positions, m.
    x: Vec<Point3<f64>>,
    /// Rest length of every edge, m.
    rest_length: f64,
    /// Bending stiffness `EI`, N m².
    bending_stiffness: f64,
    /// Axial stiffness `EA`, N.
    axial_stiffness: f64,
}

impl Rod {
    /// A straight rod of `segments` edges and total `length` from `start` along `dir`.
    fn straight(
        start: Point3<f64>,
        dir: Vector3<f64>,
        length: f64,
        segments: usize,
        bending_stiffness: f64,
        axial_stiffness: f64,
    ) -> Result<Self, FemError> {
        positive("length", length)?;
        positive("bending_stiffness", bending_stiffness)?;
        positive("axial_stiffness", axial_stiffness)?;
        positive("direction norm", dir.norm())?;
        if segments < 2 {
            return Err(FemError::InvalidParameter {
                name: "segments",
                value: segments as f64,
                expected: "at least 2",
            });
        }
        let l = length / segments as f64;
        let d = dir.normalize();
        Ok(Self {
            x: (0..=segments).map(|i| start + d * (l * i as f64)).collect(),
            rest_length: l,
            bending_stiffness,
            axial_stiffness,
        })
    }

    /// The rod's energy at positions `x`, J.
    fn energy(&self, x: &[Point3<f64>]) -> f64 {
        let l = self.rest_length;
        let mut e = 0.0;
        for w in x.windows(2) {
            let s = (w[1] - w[0]).norm() - l;
            e += 0.5 * self.axial_stiffness * s * s / l;
        }
        for w in x.windows(3) {
            let (a, b) = (w[1] - w[0], w[2] - w[1]);
            let kb = a.cross(&b) * (2.0 / (a.norm() * b.norm() + a.dot(&b)));
            e += 0.5 * self.bending_stiffness * kb.norm_squared() / l;
        }
        e
    }

    /// The gradient `∂E/∂x_i` at positions `x`, N (the elastic force is its negative).
    fn gradient(&self, x: &[Point3<f64>]) -> Vec<Vector3<f64>> {
        let l = self.rest_length;
        let mut g = vec![Vector3::zeros(); x.len()];
        for i in 0..x.len() - 1 {
            let e = x[i + 1] - x[i];
            let n = e.norm();
            let f = e * (self.axial_stiffness * (n - l) / (l * n));
            g[i + 1] += f;
            g[i] -= f;
        }
        for i in 1..x.len() - 1 {
            let (a, b) = (x[i] - x[i - 1], x[i + 1] - x[i]);
            let denom = a.norm() * b.norm() + a.dot(&b);
            let kb = a.cross(&b) * (2.0 / denom);
            // d κb / d a and d κb / d b (3 × 3), from κb = 2 a × b / D,
            // D = |a||b| + a·b: dκb/da = (−2 [b]× − κb (∂D/∂a)ᵀ) / D, likewise for b.
            let dd_da = a * (b.norm() / a.norm()) + b;
            let dd_db = b * (a.norm() / b.norm()) + a;
            let dk_da = (b.cross_matrix() * -2.0 - kb * dd_da.transpose()) / denom;
            let dk_db = (a.cross_matrix() * 2.0 - kb * dd_db.transpose()) / denom;
            let c = self.bending_stiffness / l;
            // dE/dκb = c κb; a = x_i − x_{i−1}, b = x_{i+1} − x_i.
            let ga = dk_da.transpose() * kb * c;
            let gb = dk_db.transpose() * kb * c;
            g[i - 1] -= ga;
            g[i] += ga - gb;
            g[i + 1] += gb;
        }
        g
    }

    /// Static equilibrium under node forces `f_ext` (N) with the first `clamped` nodes
    /// held in place, by Newton's method on `∇E = f_ext` with a finite-difference
    /// Hessian of the analytic gradient (dense; meant for rods of tens of nodes).
    /// Returns the number of Newton iterations.
    fn solve_static(&mut self, clamped: usize, f_ext: &[Vector3<f64>]) -> Result<usize, FemError> {
        let n = self.x.len();
        let free = n.saturating_sub(clamped);
        let dofs = 3 * free;
        let model = self.clone();
        let residual = |x: &[Point3<f64>]| -> DVector<f64> {
            let g = model.gradient(x);
            DVector::from_fn(dofs, |k, _| {
                let (node, axis) = (clamped + k / 3, k % 3);
                g[node][axis] - f_ext.get(node).map_or(0.0, |f| f[axis])
            })
        };
        let scale = self.axial_stiffness * self.rest_length;
        for it in 0..50 {
            let r = residual(&self.x);
            // Converged at the rounding floor of the stiff axial forces (~EA · 1e-16 per
            // node) or once Newton steps no longer move the nodes.
            if r.norm() < 1e-10 * scale {
                return Ok(it);
            }
            let h = 1e-7 * self.rest_length;
            let mut jac = DMatrix::zeros(dofs, dofs);
            for k in 0..dofs {
                let (node, axis) = (clamped + k / 3, k % 3);
                let mut xp = self.x.clone();
                xp[node][axis] += h;
                let mut xm = self.x.clone();
                xm[node][axis] -= h;
                let col = (residual(&xp) - residual(&xm)) / (2.0 * h);
                jac.set_column(k, &col);
            }
            let jac = (&jac + jac.transpose()) * 0.5;
            let step = jac
                .lu()
                .solve(&(-r))
                .ok_or_else(|| FemError::Factorization("singular rod Hessian".into()))?;
            for k in 0..dofs {
                self.x[clamped + k / 3][k % 3] += step[k];
            }
            if step.norm() < 1e-13 * self.rest_length * n as f64 {
                return Ok(it + 1);
            }
        }
        Err(FemError::Factorization(
            "rod statics did not converge in 50 Newton iterations".into(),
        ))
    }
}

fn rod() -> Rod {
    // A 0.5 mm nitinol wire (E ≈ 60 GPa), 10 cm long.
    let ei = wire_bending_stiffness(60e9, 0.5e-3);
    let ea = 60e9 * std::f64::consts::PI * (0.25e-3f64).powi(2);
    Rod::straight(Point3::origin(), Vector3::x(), 0.1, 40, ei, ea).unwrap()
}

/// The analytic gradient matches central finite differences of the energy.
#[test]
fn gradient_matches_finite_differences() {
    let mut r = rod();
    for (i, p) in r.x.iter_mut().enumerate() {
        p.y += 0.002 * (i as f64 * 0.3).sin();
        p.z += 0.001 * (i as f64 * 0.7).cos();
        p.x *= 1.0 + 1e-4 * (i as f64 * 0.2).sin();
    }
    let g = r.gradient(&r.x);
    let h = 1e-9;
    for i in [0, 1, 7, 20, 39, 40] {
        for axis in 0..3 {
            let mut xp = r.x.clone();
            xp[i][axis] += h;
            let mut xm = r.x.clone();
            xm[i][axis] -= h;
            let fd = (r.energy(&xp) - r.energy(&xm)) / (2.0 * h);
            let tol = 1e-5 * g[i].norm().max(1e-3) + 1e-6;
            assert!(
                (fd - g[i][axis]).abs() < tol,
                "node {i} axis {axis}: {fd} vs {}",
                g[i][axis]
            );
        }
    }
}

/// A cantilevered rod under a tip load matches beam theory, F L³ / (3 EI),
/// within a few percent (small deflection: 1 % of the length), and converges to it
/// at first order in the segment length (the clamp holds the first edge).
#[test]
fn cantilever_matches_beam_theory() {
    let l: f64 = 0.1;
    let error = |segments: usize| {
        let ei = wire_bending_stiffness(60e9, 0.5e-3);
        let ea = 60e9 * std::f64::consts::PI * (0.25e-3f64).powi(2);
        let mut r = Rod::straight(Point3::origin(), Vector3::x(), l, segments, ei, ea).unwrap();
        let delta = 1e-3;
        let force = 3.0 * ei * delta / l.powi(3);
        let mut f = vec![Vector3::zeros(); r.x.len()];
        *f.last_mut().unwrap() = Vector3::new(0.0, -force, 0.0);
        r.solve_static(2, &f).unwrap();
        // The rod stays inextensible.
        for w in r.x.windows(2) {
            assert!(((w[1] - w[0]).norm() / r.rest_length - 1.0).abs() < 1e-6);
        }
        (-r.x.last().unwrap().y / delta - 1.0).abs()
    };
    let (e40, e80) = (error(40), error(80));
    assert!(
        e80 < 0.03,
        "80 segments: {:.2} % off beam theory",
        100.0 * e80
    );
    assert!(
        e80 < 0.6 * e40,
        "no first-order convergence: {e40} then {e80}"
    );
}

#[test]
fn straight_rod_has_zero_energy_and_rejects_bad_input() {
    let r = rod();
    assert!(r.energy(&r.x).abs() < 1e-20);
    assert!(Rod::straight(Point3::origin(), Vector3::x(), -1.0, 10, 1.0, 1.0).is_err());
    assert!(Rod::straight(Point3::origin(), Vector3::zeros(), 1.0, 10, 1.0, 1.0).is_err());
    assert!(Rod::straight(Point3::origin(), Vector3::x(), 1.0, 1, 1.0, 1.0).is_err());
}
