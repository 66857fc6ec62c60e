//! Continuous refinement of the twist rate: the closest point to `p` over a continuous
//! family of helices rather than the paper's discrete set (Section V-A selects among
//! `n` fixed twist rates).
//!
//! Over twist rates `φ ∈ [φ_lo, φ_hi]` and insertions `d ∈ [0, d_max]` we minimise
//! `F(φ, d) = ‖t_φ(d) − p‖²`, a nonlinear least-squares problem in two unknowns with the
//! residual `ρ(φ, d) = t_φ(d) − p ∈ ℝ³`. Its Jacobian `J = [∂t/∂φ, ∂t/∂d]` is in closed
//! form ([`Helix::jet`]), so each iteration costs one `sin_cos`.
//!
//! * **Step.** Levenberg–Marquardt: `(JᵀJ + λ diag(JᵀJ) + λ μ I) Δ = −Jᵀρ`, with `λ = 0`
//!   (the Gauss–Newton step) while steps succeed and raised tenfold on a failed one. When
//!   the target is reachable the residual at the minimum is zero, and Gauss–Newton
//!   converges quadratically there; a scalar search on `g(φ) = min_d ‖t_φ(d) − p‖`, whose
//!   minimum is then a kink (`g ≥ 0` touches zero linearly), can only converge linearly.
//! * **Bounds.** Projection onto the box, with an active set: a variable at a bound whose
//!   descent direction points out of the box is held fixed and the step solved for the
//!   other. At `d = 0` every helix passes through the tip (`∂t/∂φ = 0`), so there only `d`
//!   moves.
//! * **Monotone.** A step is accepted only if it lowers `F`, so the result is never worse
//!   than the start. It is a local minimum near the start, not a global one: the caller
//!   starts from the global closest point of the nearest discrete helix, found by branch
//!   and bound ([`crate::closest_point`]).
//!
//! Lengths in the unit of the radius, twist rates in rad per unit length. No I/O, no
//! allocation.

use crate::closest_point::ClosestPoint;
use crate::helix::{Helix, HelixJet};
use nalgebra::{Point3, Vector3};

/// Most iterations of one refinement (each one `sin_cos`). Gauss–Newton from the nearest
/// discrete helix needs 3 to 6 on a reachable target.
pub const MAX_REFINE_ITERATIONS: u32 = 32;

/// A continuous twist refinement: the needle, the box of twist rates and insertions, and
/// the start (the discrete selection).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwistProblem {
    /// Curvature radius `r` (> 0), length units.
    pub radius: f64,
    /// Smallest twist rate `φ_lo`, rad per length unit.
    pub twist_lo: f64,
    /// Largest twist rate `φ_hi` (≥ `φ_lo`), rad per length unit.
    pub twist_hi: f64,
    /// Longest insertion `d_max` (> 0, may be `+∞`), length units.
    pub horizon: f64,
    /// Twist rate to start from, rad per length unit (projected into the box).
    pub twist: f64,
    /// Insertion to start from, length units (projected into the box).
    pub insertion: f64,
    /// Stop once a step is predicted to gain less than this in distance (≥ 0, length
    /// units; the branch-and-bound tolerance is the natural choice).
    pub tolerance: f64,
    /// Most Newton iterations (each one helix evaluation), at most
    /// [`MAX_REFINE_ITERATIONS`].
    pub iterations: u32,
}

/// The result of [`refine_twist`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Refined {
    /// The refined twist rate, rad per length unit.
    pub twist: f64,
    /// Its closest point to the target (distance and insertion, length units).
    pub closest: ClosestPoint,
    /// Helix evaluations spent (one `sin_cos` each).
    pub evaluations: u32,
}

/// The local minimum of `‖t_φ(d) − p‖` over the problem's box, from its start
/// (`p` in the start tip frame). `None` if the start's helix cannot be built (a
/// non-finite twist or a non-positive radius).
pub fn refine_twist(problem: &TwistProblem, p: &Point3<f64>) -> Option<Refined> {
    let (lo, hi) = (problem.twist_lo, problem.twist_hi.max(problem.twist_lo));
    let d_max = problem.horizon.max(0.0);
    let project = |phi: f64, d: f64| (phi.max(lo).min(hi), d.max(0.0).min(d_max));
    let eval = |phi: f64, d: f64| -> Option<(HelixJet, Vector3<f64>, f64)> {
        let jet = Helix::new(problem.radius, phi).ok()?.jet(d);
        let res = jet.position - p.coords;
        Some((jet, res, res.norm_squared()))
    };
    let (mut phi, mut d) = project(problem.twist, problem.insertion);
    let (mut jet, mut res, mut f) = eval(phi, d)?;
    let mut evaluations = 1;
    let mut lambda = 0.0f64;
    let r = problem.radius;
    // Closer than 1e-13 r is exact for any use: stop there.
    let tiny = (1e-13 * r).powi(2);
    for _ in 0..problem.iterations.min(MAX_REFINE_ITERATIONS) {
        if f <= tiny {
            break;
        }
        let (jp, jd) = (jet.twist, jet.tangent);
        // Gradient and Newton's Hessian of F/2 (JᵀJ + Σ ρᵢ ∇²tᵢ) in the dimensionless
        // variables u = r φ, v = d / r, so that every choice below is scale invariant.
        let g = [jp.dot(&res) / r, jd.dot(&res) * r];
        let free_phi = !((phi <= lo && g[0] > 0.0) || (phi >= hi && g[0] < 0.0));
        let free_d = !((d <= 0.0 && g[1] > 0.0) || (d >= d_max && g[1] < 0.0));
        let a11 = (jp.norm_squared() + res.dot(&jet.twist_twist)) / (r * r);
        let a12 = jp.dot(&jd) + res.dot(&jet.tangent_twist);
        let a22 = (jd.norm_squared() + res.dot(&jet.tangent_rate)) * (r * r);
        // Newton's step on the Hessian with its eigenvalues replaced by their absolute
        // values (a descent step at a saddle too, at the saddle's own scale), plus
        // Levenberg's damping λ·(|a₁₁| + |a₂₂|) after failed steps.
        let scale = a11.abs() + a22.abs() + f64::MIN_POSITIVE;
        let floor = 1e-9 * scale;
        let damp = lambda * scale;
        let step = match (free_phi, free_d) {
            (true, true) => {
                // Eigen-decomposition of [[a11, a12], [a12, a22]].
                let (m, h) = (
                    0.5 * (a11 + a22),
                    (0.25 * (a11 - a22).powi(2) + a12 * a12).sqrt(),
                );
                let (l1, l2) = (m + h, m - h);
                let (vx, vy) = if a12 != 0.0 {
                    let (x, y) = (l1 - a22, a12);
                    let n = (x * x + y * y).sqrt();
                    (x / n, y / n)
                } else if a11 >= a22 {
                    (1.0, 0.0)
                } else {
                    (0.0, 1.0)
                };
                // Components of g along v1 = (vx, vy) and v2 = (−vy, vx).
                let (g1, g2) = (vx * g[0] + vy * g[1], -vy * g[0] + vx * g[1]);
                let (s1, s2) = (
                    -g1 / (l1.abs().max(floor) + damp),
                    -g2 / (l2.abs().max(floor) + damp),
                );
                Some((vx * s1 - vy * s2, vy * s1 + vx * s2))
            }
            (false, true) => Some((0.0, -g[1] / (a22.abs().max(floor) + damp))),
            (true, false) => Some((-g[0] / (a11.abs().max(floor) + damp), 0.0)),
            (false, false) => None,
        };
        let Some((du, dv)) = step else { break };
        let (dphi, dd) = (du / r, dv * r);
        // Converged: the model predicts a decrease of F below its rounding, or an
        // undamped step a gain in distance below the tolerance (F falls by about −g·Δ,
        // so the distance √F by −g·Δ / (2√F)), or a step below 1e-11 of the variables
        // (near a minimum Newton's error is the square of its step).
        let gain = -(g[0] * du + g[1] * dv);
        if gain <= 1e-15 * f
            || (lambda == 0.0 && gain <= 2.0 * f.sqrt() * problem.tolerance)
            || (du.abs() <= 1e-11 * (1.0 + r * phi.abs()) && dv.abs() <= 1e-11 * (1.0 + d / r))
        {
            break;
        }
        let (phi_c, d_c) = project(phi + dphi, d + dd);
        if phi_c == phi && d_c == d {
            break;
        }
        let (jet_c, res_c, f_c) = eval(phi_c, d_c)?;
        evaluations += 1;
        if f_c < f {
            let small = r * (phi_c - phi).abs() <= 1e-13 * (1.0 + r * phi.abs())
                && (d_c - d).abs() <= 1e-13 * (r + d);
            (phi, d, jet, res, f) = (phi_c, d_c, jet_c, res_c, f_c);
            lambda = if lambda < 1e-6 { 0.0 } else { 0.1 * lambda };
            if small {
                break;
            }
        } else {
            lambda = if lambda == 0.0 { 1e-3 } else { 10.0 * lambda };
            if lambda > 1e10 {
                break;
            }
        }
    }
    Some(Refined {
        twist: phi,
        closest: ClosestPoint {
            distance: f.sqrt(),
            insertion: d,
        },
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closest_point::{HelixQuery, SearchStats};
    use proptest::prelude::*;

    /// Independent truth: the best of a dense grid of twist rates over the bracket, each
    /// with the local minimum in `d` reached by Newton's method from the start insertion
    /// (the same basin; a global search in `d` may find another turn of a tight helix,
    /// which no local method is asked to find).
    fn dense(problem: &TwistProblem, p: &Point3<f64>, n: usize) -> (f64, f64) {
        let mut best = (f64::NAN, f64::INFINITY);
        for i in 0..=n {
            let phi =
                problem.twist_lo + (problem.twist_hi - problem.twist_lo) * i as f64 / n as f64;
            let h = Helix::new(problem.radius, phi).unwrap();
            let c = HelixQuery::new(&h, p).local_min(problem.insertion, 0.0, problem.horizon, 60);
            if c.distance < best.1 {
                best = (phi, c.distance);
            }
        }
        best
    }

    #[test]
    fn finds_a_reachable_point_exactly() {
        // A point on the helix of twist 1.234 at d = 2.1, started from a neighbour.
        let h = Helix::new(1.0, 1.234).unwrap();
        let p = Point3::from(h.position(2.1));
        let problem = TwistProblem {
            radius: 1.0,
            twist_lo: 1.0,
            twist_hi: 1.5,
            horizon: f64::INFINITY,
            twist: 1.2,
            insertion: 2.0,
            tolerance: 0.0,
            iterations: MAX_REFINE_ITERATIONS,
        };
        let r = refine_twist(&problem, &p).unwrap();
        assert!(r.closest.distance < 1e-12, "{r:?}");
        assert!((r.twist - 1.234).abs() < 1e-9 && (r.closest.insertion - 2.1).abs() < 1e-9);
        assert!(r.evaluations <= 8, "{r:?}");
    }

    #[test]
    fn holds_a_bound_and_moves_the_other_variable() {
        // The target needs more twist than the box allows: φ stays at its bound and the
        // insertion still converges to that helix's closest point.
        let h = Helix::new(1.0, 3.0).unwrap();
        let p = Point3::from(h.position(1.5));
        let problem = TwistProblem {
            radius: 1.0,
            twist_lo: 0.0,
            twist_hi: 1.0,
            horizon: 10.0,
            twist: 0.9,
            insertion: 1.4,
            tolerance: 0.0,
            iterations: MAX_REFINE_ITERATIONS,
        };
        let r = refine_twist(&problem, &p).unwrap();
        assert_eq!(r.twist, 1.0);
        let edge = Helix::new(1.0, 1.0).unwrap();
        let truth = HelixQuery::new(&edge, &p).local_min(1.4, 0.0, 10.0, 30);
        assert!(
            (r.closest.distance - truth.distance).abs() < 1e-9,
            "{r:?} vs {truth:?}"
        );
    }

    #[test]
    fn starts_at_the_tip_without_a_singular_step() {
        // d = 0: every helix passes through the tip; only d can move at first.
        let p = Point3::new(0.1, -0.4, 1.5);
        let problem = TwistProblem {
            radius: 1.0,
            twist_lo: -2.0,
            twist_hi: 2.0,
            horizon: f64::INFINITY,
            twist: 0.3,
            insertion: 0.0,
            tolerance: 0.0,
            iterations: MAX_REFINE_ITERATIONS,
        };
        let r = refine_twist(&problem, &p).unwrap();
        assert!(r.closest.distance.is_finite() && r.closest.distance < p.coords.norm());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(128))]

        /// From the discrete selection (the best of the paper's 100 helices),
        /// the refinement is never worse than that start, ends at a first-order
        /// stationary point, and where the family is smooth it is as good as a dense
        /// search of 2001 twist rates over the bracket.
        #[test]
        fn matches_dense_search_over_the_bracket(
            y in -3.0f64..3.0, z in 1.5f64..6.0, x in -1.0f64..1.0
        ) {
            let p = Point3::new(x, y, z);
            // The controller's start: the best of the paper's 100 helices (twist evenly
            // spaced in atan(r φ) up to 10π/r), each searched globally.
            let phi_max = 10.0 * std::f64::consts::PI;
            let twist = |i: usize| ((i as f64 / 99.0 * 2.0 - 1.0) * phi_max.atan()).tan();
            let mut st = SearchStats::default();
            let (k, start) = (0..100)
                .map(|i| {
                    let h = Helix::new(1.0, twist(i)).unwrap();
                    (i, HelixQuery::new(&h, &p).closest(0.0, f64::INFINITY, f64::INFINITY, 1e-12, &mut st).unwrap())
                })
                .min_by(|a, b| a.1.distance.total_cmp(&b.1.distance))
                .unwrap();
            let (lo, mid, hi) = (twist(k.saturating_sub(1)), twist(k), twist((k + 1).min(99)));
            let problem = TwistProblem {
                radius: 1.0, twist_lo: lo, twist_hi: hi, horizon: f64::INFINITY,
                twist: mid, insertion: start.insertion, tolerance: 0.0,
                iterations: MAX_REFINE_ITERATIONS,
            };
            let r = refine_twist(&problem, &p).unwrap();
            prop_assert!(r.closest.distance <= start.distance + 1e-15);
            prop_assert!(r.twist >= lo && r.twist <= hi);
            // The refined point is really on its helix at the reported insertion.
            let at = Helix::new(1.0, r.twist).unwrap().position(r.closest.insertion);
            prop_assert!(((at - p.coords).norm() - r.closest.distance).abs() < 1e-12);
            // A stationary point of the box-constrained problem (first-order conditions):
            // a free variable's gradient vanishes, one at a bound points out of the box.
            let jet = Helix::new(1.0, r.twist).unwrap().jet(r.closest.insertion);
            let res = jet.position - p.coords;
            let (g_phi, g_d) = (jet.twist.dot(&res), jet.tangent.dot(&res));
            let tol = 1e-6 * res.norm() * (1.0 + jet.twist.norm());
            if r.twist > lo && r.twist < hi {
                prop_assert!(g_phi.abs() <= tol, "∂F/∂φ = {g_phi} at {r:?}");
            } else {
                let outward = if r.twist == lo { g_phi >= -tol } else { g_phi <= tol };
                prop_assert!(outward, "∂F/∂φ = {} at a bound, {:?}", g_phi, r);
            }
            if r.closest.insertion > 0.0 {
                prop_assert!(g_d.abs() <= tol, "∂F/∂d = {g_d} at {r:?}");
            }
            // Where the family is smooth (|φ| up to about 1/r: turns longer than the
            // region), the local minimum is the bracket's best: as good as a dense search.
            if (20..=80).contains(&k) {
                let (_, dense_best) = dense(&problem, &p, 2000);
                prop_assert!(r.closest.distance <= dense_best + 1e-6,
                    "refined {} vs dense {}", r.closest.distance, dense_best);
            }
        }
    }
}
