//! Twist lag (Section VI-B 5): the tip turns only once the torsion along the shaft
//! exceeds a dead band that grows with the inserted length.
//!
//! The paper's model: base angle `θ_b` and tip angle `θ_t` evolve as `θ̇_b = φ` and
//! `θ̇_t = 0` while `|θ_b − θ_t| < η L`, else `θ̇_t = φ`, where `L` is the inserted length
//! and dots are derivatives in insertion length. Write the **slack** `s = θ_b − θ_t`.
//! The right-hand side is discontinuous at `|s| = η L`; its solution in the sense of
//! Filippov (the limit of ever finer time steps) is, for a base rate `φ ≠ 0` with sign
//! `σ` and `u = σ s`:
//!
//! * **taking up the slack:** the tip is frozen (no roll, a planar arc) for an insertion
//!   `x₀ = (η L − u) / (|φ| − η)` if `u < η L` and `|φ| > η`; forever if `|φ| ≤ η`
//!   (the band widens at `η` per unit length, faster than the base turns);
//! * **following:** then the slack stays on the band, `s = σ η (L + x)`, and the tip
//!   rolls at `σ (|φ| − η)`: the base rate less the band's growth.
//!
//! A base rate `φ = 0` never rolls the tip. Angles in radians, lengths in the unit of
//! `η` (radians per length unit).

use crate::kinematics::{advance, Pose};

/// The lag state: slack `s = θ_b − θ_t` (rad) and inserted length `L`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LagState {
    /// `θ_b − θ_t`, radians.
    pub slack: f64,
    /// Inserted length `L`.
    pub inserted: f64,
}

/// How the tip moves under one base twist rate from a [`LagState`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaggedMotion {
    /// Insertion during which the tip does not roll (`+∞`: never, in this command).
    pub frozen: f64,
    /// The tip's twist rate once it follows, rad per length unit.
    pub tip_twist: f64,
}

impl LagState {
    /// The tip's motion under base rate `phi` with band rate `eta ≥ 0` (see the module
    /// documentation).
    pub fn motion(&self, eta: f64, phi: f64) -> LaggedMotion {
        if phi == 0.0 || phi.abs() <= eta {
            return LaggedMotion {
                frozen: f64::INFINITY,
                tip_twist: 0.0,
            };
        }
        let sigma = phi.signum();
        let band = eta * self.inserted;
        let u = sigma * self.slack;
        let frozen = if u >= band {
            0.0
        } else {
            (band - u) / (phi.abs() - eta)
        };
        LaggedMotion {
            frozen,
            tip_twist: sigma * (phi.abs() - eta),
        }
    }

    /// The state after inserting `distance` at base rate `phi`, and the tip's roll over
    /// it (`Δθ_t`).
    pub fn advance(&self, eta: f64, phi: f64, distance: f64) -> (LagState, f64) {
        let m = self.motion(eta, phi);
        let following = (distance - m.frozen).max(0.0);
        let roll = m.tip_twist * following;
        let next = LagState {
            slack: self.slack + phi * distance - roll,
            inserted: self.inserted + distance,
        };
        (next, roll)
    }

    /// The tip pose after inserting `distance` at base rate `phi` from `tip`, for a
    /// needle of curvature radius `radius`: the frozen arc, then the following helix.
    pub fn advance_pose(&self, tip: &Pose, radius: f64, eta: f64, phi: f64, distance: f64) -> Pose {
        let m = self.motion(eta, phi);
        let arc = m.frozen.min(distance);
        let arc_end = advance(tip, radius, 0.0, arc);
        if distance > arc {
            advance(&arc_end, radius, m.tip_twist, distance - arc)
        } else {
            arc_end
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Independent truth: the paper's equations integrated literally, in tiny steps of
    /// insertion (the tip rolls at `φ` in a step only if `|s| ≥ η L` at its start). The
    /// closed form must be the limit: within a few steps' worth of roll and position.
    fn integrate(
        state: LagState,
        eta: f64,
        phi: f64,
        distance: f64,
        steps: usize,
    ) -> (LagState, Pose) {
        let ds = distance / steps as f64;
        let (mut s, mut l, mut tip) = (state.slack, state.inserted, Pose::identity());
        for _ in 0..steps {
            let tip_twist = if s.abs() < eta * l { 0.0 } else { phi };
            s += (phi - tip_twist) * ds;
            l += ds;
            tip = advance(&tip, 1.0, tip_twist, ds);
        }
        (
            LagState {
                slack: s,
                inserted: l,
            },
            tip,
        )
    }

    #[test]
    fn closed_form_is_the_limit_of_the_papers_equations() {
        let eta = 6f64.to_radians();
        for &(slack, inserted, phi, distance) in &[
            (0.0, 3.0, 5.0, 0.5),  // take up a full band, then follow
            (-0.3, 3.0, 5.0, 0.4), // reversal: through the whole band
            (0.2, 2.0, -8.0, 0.3),
            (0.1, 1.0, 0.05, 1.0),   // |φ| < η: never rolls
            (0.1047, 1.0, 2.0, 0.2), // already on the band: follows at once
        ] {
            let state = LagState { slack, inserted };
            let (closed, roll) = state.advance(eta, phi, distance);
            let pose = state.advance_pose(&Pose::identity(), 1.0, eta, phi, distance);
            let steps = 400_000;
            let (num, num_pose) = integrate(state, eta, phi, distance, steps);
            // The literal integration chatters about the band: each step errs by at
            // most |φ| ds in slack, and the arc-then-helix path by about as much.
            let tol = 4.0 * phi.abs() * distance / steps as f64 + 1e-9;
            assert!(
                (closed.slack - num.slack).abs() < tol,
                "{closed:?} vs {num:?}"
            );
            assert!((closed.inserted - num.inserted).abs() < 1e-9);
            let dp = (pose.translation.vector - num_pose.translation.vector).norm();
            assert!(dp < 10.0 * tol, "position {dp}");
            assert!(pose.rotation.angle_to(&num_pose.rotation) < 10.0 * tol);
            assert!((roll - (phi * distance - (closed.slack - slack))).abs() < 1e-12);
        }
    }

    #[test]
    fn following_keeps_the_slack_on_the_band() {
        let eta = 0.1;
        let s = LagState {
            slack: 0.0,
            inserted: 2.0,
        };
        let (after, _) = s.advance(eta, 3.0, 1.0);
        assert!((after.slack - eta * after.inserted).abs() < 1e-12);
        let m = s.motion(eta, 3.0);
        assert!((m.frozen - 0.2 / 2.9).abs() < 1e-12);
        assert!((m.tip_twist - 2.9).abs() < 1e-12);
    }
}
