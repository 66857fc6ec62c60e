//! The proposal search of one iteration (Sections IV-A and V): every proposal's closest
//! point to the target, the best one selected, with the bound of the best so far pruning
//! the rest, in the order of [`Controller::select`].

use super::lag_tracking::LagFrame;
use super::outward::Outward;
use super::Controller;
use crate::budget::Budget;
use crate::step::Selected;
use nalgebra::Point3;
use needlesteer_math::{ClosestPoint, Helix, HelixQuery, Pose, SearchStats};
use std::time::Instant;

/// Helix sets up to this size have their cylinder gaps computed in one batch per
/// iteration (the paper's set has 100).
const GAP_BATCH: usize = 128;
// Batched candidate indices are stored as bytes.
const _: () = assert!(GAP_BATCH <= 256);

/// What one search predicts from: the world pose of the tip, the target in the tip
/// frame, and the longest insertion a proposal may predict.
#[derive(Debug, Clone, Copy)]
pub(super) struct Query {
    /// The tip pose (tip frame → world), where the proposals start.
    pub(super) tip: Pose,
    /// The target, tip frame.
    pub(super) p: Point3<f64>,
    /// Every proposal's prediction is cut at this insertion.
    pub(super) horizon: f64,
}

/// The state every proposal's search shares within one selection: the query, the lag
/// frame, the best closest point so far with the proposal that has it, and the
/// instrumentation. The best distance only decreases (every new best goes through
/// [`Search::improve`]), and after each proposal's search the selection names the
/// proposal of the best point (`Selected::None` while the tip itself is best).
pub(super) struct Search<'a> {
    controller: &'a Controller,
    query: Query,
    lag: Option<LagFrame>,
    best: ClosestPoint,
    selected: Selected,
    stats: &'a mut SearchStats,
}

impl Controller {
    /// Propose and select (Sections IV-A and V): the best proposal for target `p` given
    /// in the frame of the tip at world pose `tip`. Returns the selection and its closest
    /// point; if nothing beats the tip itself, `Selected::None` with distance `‖p‖` at
    /// insertion 0. Every proposal is first truncated to the workspace (Section V-D).
    ///
    /// Search order (each proposal's closest point is global; the order only decides how
    /// much the bound prunes): the previous selection first, seeded, in an unbounded
    /// workspace, by its previous closest point at the plan's remainder; then the
    /// helices whose cylinder bound `|ρ − a|` can still win, nearest the previous one
    /// first; then the maneuver; then the continuous twist refinement of a winning helix.
    pub fn select(
        &self,
        tip: &Pose,
        p: &Point3<f64>,
        stats: &mut SearchStats,
    ) -> (Selected, ClosestPoint) {
        self.select_within(tip, p, self.horizon(), stats)
    }

    /// [`Controller::select`] with every proposal's prediction cut at insertion `horizon`.
    pub fn select_within(
        &self,
        tip: &Pose,
        p: &Point3<f64>,
        horizon: f64,
        stats: &mut SearchStats,
    ) -> (Selected, ClosestPoint) {
        let mut unlimited = Budget::new(Instant::now(), None, None);
        let query = Query {
            tip: *tip,
            p: *p,
            horizon,
        };
        Search::new(self, query, stats).run(&mut unlimited)
    }
}

impl<'a> Search<'a> {
    /// A search of `controller`'s proposals for `query`, from the tip itself as the best
    /// point (distance `‖p‖` at insertion 0).
    pub(super) fn new(
        controller: &'a Controller,
        query: Query,
        stats: &'a mut SearchStats,
    ) -> Self {
        Self {
            controller,
            lag: controller.lag_frame(&query.p),
            best: ClosestPoint {
                distance: query.p.coords.norm(),
                insertion: 0.0,
            },
            selected: Selected::None,
            query,
            stats,
        }
    }

    /// The search of one segment of a proposal: `query`, without lag, from `best`, with
    /// this search's controller and instrumentation.
    pub(super) fn segment(&mut self, query: Query, best: ClosestPoint) -> Search<'_> {
        Search {
            controller: self.controller,
            query,
            lag: None,
            best,
            selected: self.selected,
            stats: &mut *self.stats,
        }
    }

    /// The whole search under `budget`: no proposal search starts once it is spent
    /// ([`crate::budget`]). Returns the selection and its closest point.
    pub(super) fn run(mut self, budget: &mut Budget) -> (Selected, ClosestPoint) {
        let c = self.controller;
        // Temporal coherence: the previous selection first, as the initial upper bound.
        self.previous_first();
        self.helices(budget);
        if !matches!(c.previous, Selected::Maneuver { .. }) && budget.allows(self.stats.nodes) {
            self.maneuver();
        }
        if let (true, Selected::Helix { index, twist }) = (
            c.config.refine && budget.allows(self.stats.nodes),
            self.selected,
        ) {
            if let Some((twist, closest)) = self.refinement(index, twist) {
                self.improve(closest);
                self.selected = Selected::Helix { index, twist };
            }
        }
        (self.selected, self.best)
    }

    /// The previous selection's search, seeded by its previous closest point.
    fn previous_first(&mut self) {
        match self.controller.previous {
            Selected::Maneuver { .. } => self.maneuver(),
            Selected::Helix { index, twist } => {
                if let Ok(h) = Helix::new(self.controller.radius, twist) {
                    let selected = Selected::Helix { index, twist };
                    self.seed(&h, selected);
                    if self.proposal(&h) {
                        self.selected = selected;
                    }
                }
            }
            Selected::None => {}
        }
    }

    /// The previous closest point, at the plan's remainder, on `h` (the previous
    /// selection `selected`): a tight bound for the search of its own helix (a point of
    /// a proposal, admissible when the workspace is unbounded).
    fn seed(&mut self, h: &Helix, selected: Selected) {
        let c = self.controller;
        let seedable =
            self.lag.is_none() && c.config.dense_samples.is_none() && c.workspace.is_unbounded();
        if let (Some(d), true) = (c.ahead, seedable && c.ahead <= Some(self.query.horizon)) {
            let distance = (h.position(d) - self.query.p.coords).norm();
            if distance < self.best.distance {
                self.improve(ClosestPoint {
                    distance,
                    insertion: d,
                });
                self.selected = selected;
            }
        }
    }

    /// Every helix of the proposal set that the bound so far leaves, nearest the
    /// previous selection first, while `budget` allows.
    fn helices(&mut self, budget: &mut Budget) {
        let c = self.controller;
        let helices = c.proposals.helices();
        let n = helices.len();
        let start = match c.previous {
            Selected::Helix { index, .. } => index.min(n - 1),
            _ => n / 2,
        };
        // Without lag each proposal is its helix, and its cylinder bound (no point of the
        // helix is nearer than |r_p − a|) is checked here, before any call (the dense
        // baseline prunes nothing).
        let quick = self.lag.is_none() && c.config.dense_samples.is_none();
        let tol = c.config.tolerance;
        // The gaps of up to GAP_BATCH helices in one vectorised pass; beyond, one by one.
        let mut gaps = [0.0f64; GAP_BATCH];
        let batched = quick && n <= GAP_BATCH;
        if batched {
            c.proposals.radial_gaps(&self.query.p, &mut gaps[..n]);
        }
        // The helices the bound so far leaves (it only tightens, so no other could win),
        // in index order; then every candidate, nearest the previous selection first.
        let mut live = [0u8; GAP_BATCH];
        let mut pruned = 0u64;
        let outward = if batched {
            let cut = self.best.distance - tol;
            let mut m = 0;
            for (i, &g) in gaps[..n].iter().enumerate() {
                live[m] = i as u8;
                m += usize::from(g < cut);
            }
            pruned += (n - m) as u64;
            Outward::among(&live[..m], start)
        } else {
            Outward::all(n, start)
        };
        for index in outward {
            let gap = if batched {
                gaps[index]
            } else if quick {
                HelixQuery::radial_gap(&helices[index], &self.query.p)
            } else {
                f64::NEG_INFINITY
            };
            if gap >= self.best.distance - tol {
                pruned += 1;
                continue;
            }
            if !budget.allows(self.stats.nodes) {
                break;
            }
            let h = &helices[index];
            if self.proposal(h) {
                self.selected = Selected::Helix {
                    index,
                    twist: h.twist(),
                };
            }
        }
        self.stats.pruned += pruned;
    }

    /// The maneuver's search from its current phase.
    fn maneuver(&mut self) {
        if self.maneuver_closest() {
            self.selected = Selected::Maneuver {
                phase: self.controller.phase.unwrap_or(0.0),
            };
        }
    }

    /// The controller searched.
    pub(super) fn controller(&self) -> &'a Controller {
        self.controller
    }

    /// The query.
    pub(super) fn query(&self) -> &Query {
        &self.query
    }

    /// What the lagged predictions share: `None` without compensated lag.
    pub(super) fn lag(&self) -> Option<&LagFrame> {
        self.lag.as_ref()
    }

    /// The best closest point so far.
    pub(super) fn best(&self) -> &ClosestPoint {
        &self.best
    }

    /// The instrumentation.
    pub(super) fn stats(&mut self) -> &mut SearchStats {
        self.stats
    }

    /// Makes `closest`, a point of the proposal being searched that beats the best so
    /// far by the rule of its caller, the best; returns `true`.
    pub(super) fn improve(&mut self, closest: ClosestPoint) -> bool {
        debug_assert!(closest.distance <= self.best.distance);
        self.best = closest;
        true
    }
}
