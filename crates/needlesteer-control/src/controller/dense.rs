//! The dense-sampling baseline of Section V-B: every helix sampled evenly over its
//! initial interval, then polished locally, in place of branch and bound.

use super::search::Search;
use needlesteer_math::HelixQuery;

impl Search<'_> {
    /// Dense sampling of helix query `q` (this search's target) over its initial
    /// interval within `[0, hi]` (Section V-B, with the current distance `‖p‖` as the
    /// bound, not the best so far): `n` evenly spaced samples, then the local polish from
    /// the best. Makes the result the best only if it beats it by more than the
    /// tolerance. Counts the samples as nodes.
    pub(super) fn dense(&mut self, q: &HelixQuery, hi: f64, n: usize) -> bool {
        let tol = self.controller().config.tolerance;
        let current = self.query().p.coords.norm();
        let Some((a, b)) = q.candidate_interval(0.0, hi, current, tol) else {
            self.stats().pruned += 1;
            return false;
        };
        // The initial interval is finite but for degenerate helices; cap it at 100 r.
        let b = if b.is_finite() { b } else { a + 100.0 };
        self.stats().searched += 1;
        self.stats().nodes += n as u64;
        let mut at = (a, q.distance_sq(a));
        for k in 1..n {
            let d = a + (b - a) * k as f64 / (n - 1).max(1) as f64;
            let v = q.distance_sq(d);
            if v < at.1 {
                at = (d, v);
            }
        }
        let c = q.local_min(at.0, a, b, 9);
        if c.distance < self.best().distance - tol {
            self.improve(c)
        } else {
            false
        }
    }
}
