//! The closest point of one proposal to the target: a constant-twist helix, truncated
//! to the workspace if it could still win, or the alternating-twist maneuver.

use super::search::Search;
use crate::maneuver::ManeuverSearch;
use needlesteer_math::{Helix, HelixQuery, Pose};

impl Search<'_> {
    /// The closest point of the proposal with base twist rate `h.twist()`: helix `h`
    /// itself, or under compensated twist lag the frozen arc and then the following
    /// helix it actually produces. Makes it the best and returns `true` only if it beats
    /// the best by more than the tolerance.
    pub(super) fn proposal(&mut self, h: &Helix) -> bool {
        match self.lag().copied() {
            None => self.plain(h, self.query().horizon),
            Some(lag) => self.lagged(h, &lag),
        }
    }

    /// The closest point of helix `h` itself (from this search's tip, up to insertion
    /// `horizon`), truncated to the workspace if it could still win; makes it the best
    /// and returns `true` only if it beats the best by more than the tolerance.
    pub(super) fn plain(&mut self, h: &Helix, horizon: f64) -> bool {
        let c = self.controller();
        let tol = c.config.tolerance;
        let p = self.query().p;
        if let (Some(n), true) = (c.config.dense_samples, c.workspace.is_unbounded()) {
            // The baseline samples every helix: no bound prunes any.
            return self.dense(&HelixQuery::new(h, &p), horizon, n);
        }
        let Some(q) = HelixQuery::within(h, &p, self.best().distance - tol) else {
            self.stats().pruned += 1;
            return false;
        };
        let hi = if c.workspace.is_unbounded() {
            horizon
        } else {
            // Truncate only helices that could still win, over [0, d̄].
            let Some((_, d_bar)) = q.candidate_interval(0.0, horizon, self.best().distance, tol)
            else {
                self.stats().pruned += 1;
                return false;
            };
            let tip = self.query().tip;
            c.workspace.truncate(
                &tip,
                h,
                0.0..d_bar,
                &c.truncation(),
                &mut self.stats().boxes,
            )
        };
        if let Some(n) = c.config.dense_samples {
            return self.dense(&q, hi, n);
        }
        let upper = self.best().distance;
        match q.closest(0.0, hi, upper, tol, self.stats()) {
            Some(closest) => self.improve(closest),
            None => false,
        }
    }

    /// The closest point of the alternating-twist maneuver from its current phase, each
    /// segment truncated to the workspace; makes it the best and returns `true` only if
    /// it beats the best by more than the tolerance.
    pub(super) fn maneuver_closest(&mut self) -> bool {
        let c = self.controller();
        let Some(m) = &c.maneuver else {
            return false;
        };
        let (ws, how) = (&c.workspace, c.truncation());
        let tip = self.query().tip;
        let mut boxes = 0;
        let mut limit = |start: &Pose, h: &Helix, len: f64| {
            ws.truncate(&(tip * start), h, 0.0..len, &how, &mut boxes)
        };
        let search = ManeuverSearch {
            phase: c.phase.unwrap_or(0.0),
            horizon: self.query().horizon,
            upper: self.best().distance,
            tolerance: c.config.tolerance,
            bounded: !ws.is_unbounded(),
        };
        let p = self.query().p;
        let found = m.closest(&p, &search, self.stats(), &mut limit);
        self.stats().boxes += boxes;
        match found {
            Some(closest) => self.improve(closest),
            None => false,
        }
    }
}
