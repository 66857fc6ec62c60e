//! The continuous refinement of the selected helix's twist rate between its neighbours
//! in the proposal set: Newton's method on twist and insertion, or under compensated
//! twist lag golden section and then Brent's method on the slope.

use super::lag_tracking::LagFrame;
use super::search::Search;
use needlesteer_math::minimize::brent;
use needlesteer_math::{
    refine_twist, ClosestPoint, Helix, HelixQuery, TwistProblem, MAX_REFINE_ITERATIONS,
};

/// Newton iterations of the refinement's probes from the ends of the bracket.
const REFINE_END_PROBE: u32 = 3;
/// Tolerance of the lagged twist refinement in the slope `θ = atan(r φ)`, rad (the
/// paper's 100-helix spacing is 0.031 rad).
const REFINE_TOLERANCE: f64 = 1e-9;
/// Golden-section iterations before Brent's method takes over (the bracket shrinks to
/// 0.618⁶ ≈ 6 % of the helix spacing).
const REFINE_GOLDEN: usize = 6;
/// Most evaluations of the refinement (Brent's method needs about 10 on a smooth
/// minimum; golden section alone would need 26 for the same tolerance).
const REFINE_MAX_EVALS: usize = 30;

/// A twist rate and the closest point of its proposal.
type Refined = (f64, ClosestPoint);

impl Search<'_> {
    /// Continuous refinement of the twist rate between the neighbours of helix `index`:
    /// the local minimum of `‖t_φ(d) − p‖` over `φ ∈ [φ_{i−1}, φ_{i+1}]` and
    /// `d ∈ [0, horizon]`, by Newton's method on both from the selection's closest point
    /// (at twist `twist`: the discrete helix `index`, or the previous iteration's refined
    /// twist when that still wins, so the run continues where the last one converged),
    /// then from one end of the bracket, the lower on even iterations and the upper on
    /// odd ones ([`needlesteer_math::refine_twist`]); under compensated twist lag by
    /// golden section and Brent's method. Local, not a global branch-and-bound search:
    /// inside one bracket the closest point moves continuously with `φ`. The helix
    /// evaluations are counted in [`SearchStats::refinements`]. Returns a twist and
    /// closest point only if it beats the best, so the result is never worse than the
    /// discrete selection, whose closest point is global.
    ///
    /// [`SearchStats::refinements`]: needlesteer_math::SearchStats::refinements
    pub(super) fn refinement(&mut self, index: usize, twist: f64) -> Option<Refined> {
        let helices = self.controller().proposals.helices();
        let (below, above) = (
            &helices[index.saturating_sub(1)],
            &helices[(index + 1).min(helices.len() - 1)],
        );
        if above.twist() <= below.twist() {
            return None;
        }
        let found = match self.lag().copied() {
            None => self.newton(below.twist(), above.twist(), twist),
            Some(lag) => self.lagged_refinement(below.slope(), above.slope(), &lag),
        };
        let (twist, c) = found?;
        let c = self.admitted(twist, c)?;
        (c.distance < self.best().distance).then_some((twist, c))
    }

    /// Newton's method on twist and insertion within `[lo, hi]`, from the selection
    /// (twist `twist`) and then from one end of the bracket (a local method: the ends
    /// catch a better basin at the bracket's edge, such as the near-straight fastest
    /// twist on a final approach). The ends take turns, one per iteration: a basin found
    /// from one is kept by the next iteration's start from the selection.
    fn newton(&mut self, lo: f64, hi: f64, twist: f64) -> Option<Refined> {
        let c = self.controller();
        let problem = TwistProblem {
            radius: c.radius,
            twist_lo: lo,
            twist_hi: hi,
            horizon: self.query().horizon,
            twist,
            insertion: self.best().insertion,
            tolerance: c.config.tolerance,
            iterations: MAX_REFINE_ITERATIONS,
        };
        let p = self.query().p;
        let mut out: Option<Refined> = None;
        let end = if c.iterations % 2 == 0 {
            problem.twist_lo
        } else {
            problem.twist_hi
        };
        for (twist, iterations) in [(problem.twist, problem.iterations), (end, REFINE_END_PROBE)] {
            // A probe from the end where the main run stopped repeats it, and none can
            // beat a main run that reached the target.
            if out.is_some_and(|(t, c)| t == twist || c.distance <= problem.tolerance) {
                continue;
            }
            let start = TwistProblem {
                twist,
                iterations,
                ..problem
            };
            let Some(r) = refine_twist(&start, &p) else {
                continue;
            };
            self.stats().refinements += u64::from(r.evaluations);
            if out.is_none_or(|(_, c)| r.closest.distance < c.distance) {
                out = Some((r.twist, r.closest));
            }
        }
        out
    }

    /// The refinement under compensated twist lag, where a proposal is a frozen arc and
    /// then a helix (no closed-form Jacobian): golden section, then Brent's method
    /// ([`needlesteer_math::minimize::brent`]) on `g(θ) = min_d ‖t_θ(d) − p‖` over the
    /// slopes `[lo, hi]`, each `g` a local minimisation in `d` from the best insertion so
    /// far ([`LagFrame::local_min`]).
    fn lagged_refinement(&mut self, lo: f64, hi: f64, lag: &LagFrame) -> Option<Refined> {
        let (radius, query, best) = (self.controller().radius, *self.query(), *self.best());
        let stats = self.stats();
        let mut found: Option<Refined> = None;
        // Each evaluation is a local minimisation in d from the best insertion so far:
        // the closest point moves continuously with θ inside one bracket.
        let mut d_start = best.insertion;
        let mut eval = |theta: f64, found: &mut Option<Refined>| -> f64 {
            let Ok(h) = Helix::from_slope(radius, theta) else {
                return f64::INFINITY;
            };
            stats.refinements += 1;
            let c = lag.local_min(radius, &h, &query, d_start);
            let current = found.map_or(best.distance, |f| f.1.distance);
            if c.distance < current {
                *found = Some((h.twist(), c));
                d_start = c.insertion;
            }
            c.distance
        };
        // Golden section first, which picks the basin as a plain golden search would,
        // then Brent's method inside the last bracket.
        const INV_PHI: f64 = 0.618_033_988_749_894_8;
        let (mut a, mut b) = (lo, hi);
        let mut c = b - INV_PHI * (b - a);
        let mut d = a + INV_PHI * (b - a);
        let mut fc = eval(c, &mut found);
        let mut fd = eval(d, &mut found);
        for _ in 0..REFINE_GOLDEN {
            if fc < fd {
                b = d;
                d = c;
                fd = fc;
                c = b - INV_PHI * (b - a);
                fc = eval(c, &mut found);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + INV_PHI * (b - a);
                fd = eval(d, &mut found);
            }
        }
        brent(
            |theta| eval(theta, &mut found),
            a,
            b,
            REFINE_TOLERANCE,
            REFINE_MAX_EVALS,
        );
        found
    }

    /// The refined candidate at `twist` with closest point `c`, truncated once to the
    /// workspace (Section V-D): if it is cut short, its best point within the admitted
    /// length. `None` if no helix has that twist.
    fn admitted(&mut self, twist: f64, c: ClosestPoint) -> Option<ClosestPoint> {
        let ctl = self.controller();
        if ctl.workspace.is_unbounded() {
            return Some(c);
        }
        let h = Helix::new(ctl.radius, twist).ok()?;
        let (tip, p) = (self.query().tip, self.query().p);
        let d = ctl.workspace.truncate(
            &tip,
            &h,
            0.0..c.insertion,
            &ctl.truncation(),
            &mut self.stats().boxes,
        );
        if d < c.insertion {
            return Some(HelixQuery::new(&h, &p).local_min(d, 0.0, d, 0));
        }
        Some(c)
    }
}
