//! One controller iteration ([`Controller::step`]): the imaged estimate filtered and
//! checked, the stall watch, the search within an adaptive horizon, and the command for
//! one refresh distance with the state it leaves for the next iteration.

use super::search::{Query, Search};
use super::Controller;
use crate::budget::Budget;
use crate::config::{StepPolicy, MAX_COORDINATE};
use crate::stall::{StallRule, StallState};
use crate::step::{Command, Estimate, Selected, Step, StepReport, Termination};
use crate::ControlError;
use nalgebra::Point3;
use needlesteer_math::{ClosestPoint, Helix, Pose, SearchStats};
use std::time::{Duration, Instant};

/// One iteration's input, filtered, and its report so far.
struct Iteration {
    /// When the iteration started.
    start: Instant,
    /// The estimate as imaged.
    raw: Estimate,
    /// The tip pose the iteration predicts from.
    tip: Pose,
    /// The target, tip frame.
    p: Point3<f64>,
    report: StepReport,
}

/// How far the first search of an iteration looks and the progress a horizon must
/// promise before the search stops widening it.
struct Lookahead {
    /// The first horizon (`None`: the full horizon at once).
    lead: Option<f64>,
    /// Progress per unit horizon required beyond `ε` (in recovery).
    gain: f64,
}

impl Controller {
    /// One controller iteration from the imaged `estimate` (Section IV-A).
    pub fn step(&mut self, estimate: &Estimate) -> Result<Step, ControlError> {
        let start = Instant::now();
        check_estimate(estimate, self.config.radius)?;
        let mut it = self.observe(estimate, start)?;
        // A tip outside the workspace stops rather than collide (Section V-D).
        if !self
            .workspace
            .admits(&Point3::from(it.tip.translation.vector))
        {
            return Ok(self.finish(Termination::Blocked, it));
        }
        let Some(look) = self.lookahead(it.report.current_distance) else {
            return Ok(self.finish(Termination::Stalled, it));
        };
        let (selected, best) = self.adaptive_search(&mut it, &look);
        if it.report.current_distance - best.distance <= self.config.epsilon
            || selected == Selected::None
        {
            let termination = if self.can_move(&it.tip, &mut it.report.stats) {
                Termination::Converged
            } else {
                Termination::Blocked
            };
            return Ok(self.finish(termination, it));
        }
        let Some(command) = self.command(&mut it, selected)? else {
            return Ok(self.finish(Termination::Blocked, it));
        };
        self.commit(&it, selected, &best, &command);
        it.report.elapsed_s = start.elapsed().as_secs_f64();
        Ok(Step::Insert {
            command,
            report: it.report,
        })
    }

    /// Filters the imaged `estimate` (and follows the curvature and lag estimates):
    /// the iteration's tip pose and target, with an empty report.
    fn observe(&mut self, estimate: &Estimate, start: Instant) -> Result<Iteration, ControlError> {
        let raw = *estimate;
        let estimate = self.estimator.filter(&raw);
        if let Some(r) = self.estimator.radius() {
            self.set_model_radius(r)?;
        }
        let tip = estimate.tip;
        if let Some(l) = &mut self.lag {
            l.observe(&tip);
        }
        let p = tip.inverse_transform_point(&estimate.target);
        let current = p.coords.norm();
        let report = StepReport {
            current_distance: current,
            predicted_distance: current,
            predicted_insertion: 0.0,
            selected: Selected::None,
            stats: SearchStats::default(),
            elapsed_s: 0.0,
            cut_short: false,
        };
        Ok(Iteration {
            start,
            raw,
            tip,
            p,
            report,
        })
    }

    /// The stall watch's verdict on distance `current`: the iteration's lookahead, or
    /// `None` when the trial has stalled.
    fn lookahead(&mut self, current: f64) -> Option<Lookahead> {
        let rule = self.stall_rule();
        let cfg = &self.config;
        match self.stall.observe(current, &rule) {
            StallState::Stalled => None,
            StallState::Recovering => Some(Lookahead {
                lead: Some(cfg.recovery_lead),
                gain: cfg.recovery_progress,
            }),
            StallState::Progressing => Some(Lookahead {
                lead: cfg.lead,
                gain: 0.0,
            }),
        }
    }

    /// The stall rule of the configuration: windows of `stall_length` or
    /// `⌈4 stall_length / refresh⌉` iterations, the budget `stall_budget`.
    fn stall_rule(&self) -> StallRule {
        let cfg = &self.config;
        StallRule {
            epsilon: cfg.epsilon,
            window: cfg.stall_length,
            max_steps: (4.0 * cfg.stall_length / cfg.refresh).ceil().min(1e15) as usize,
            budget: cfg.stall_budget,
        }
    }

    /// The search within an adaptive horizon: the shortest of lead, 2 lead, 4 lead, …
    /// (then the full horizon) within which some proposal improves on the current
    /// distance by more than ε (in recovery: by more than max(ε, gain · min(horizon,
    /// ‖p‖))). No plan is longer than the insertion the stall budget has left: the
    /// controller would give it up before it arrives. Records the selection in the
    /// report.
    fn adaptive_search(&self, it: &mut Iteration, look: &Lookahead) -> (Selected, ClosestPoint) {
        let cfg = &self.config;
        let current = it.report.current_distance;
        let full = self.horizon().min(self.stall.remaining(&self.stall_rule()));
        let mut horizon = look.lead.map_or(full, |l| l.min(full));
        let mut budget = Budget::new(
            it.start,
            cfg.deadline_us.map(|us| Duration::from_secs_f64(us * 1e-6)),
            cfg.node_budget,
        );
        let (selected, best) = loop {
            let query = Query {
                tip: it.tip,
                p: it.p,
                horizon,
            };
            let (mut selected, mut best) =
                Search::new(self, query, &mut it.report.stats).run(&mut budget);
            if budget.spent() && current - best.distance <= cfg.epsilon {
                // A cut search does not decide convergence: finish it.
                budget.lift();
                (selected, best) = Search::new(self, query, &mut it.report.stats).run(&mut budget);
                it.report.cut_short = true;
            }
            let want = cfg.epsilon.max(look.gain * horizon.min(current));
            if horizon >= full || current - best.distance > want {
                break (selected, best);
            }
            horizon = if 2.0 * horizon >= full {
                full
            } else {
                2.0 * horizon
            };
            if horizon > 64.0 * cfg.radius {
                horizon = full;
            }
        };
        it.report.cut_short |= budget.spent();
        it.report.predicted_distance = best.distance;
        it.report.predicted_insertion = best.insertion;
        it.report.selected = selected;
        (selected, best)
    }

    /// The command for the proposal `selected`: its twist in force, inserted for one
    /// refresh (or to its closest point, or to where the maneuver switches twist), never
    /// past the truncated length (Section V-D). Moves the maneuver's phase on. `None`
    /// when the workspace admits no insertion.
    fn command(
        &mut self,
        it: &mut Iteration,
        selected: Selected,
    ) -> Result<Option<Command>, ControlError> {
        let cfg = &self.config;
        let mut insertion = match cfg.step_policy {
            StepPolicy::ClampToClosest => cfg.refresh.min(it.report.predicted_insertion),
            StepPolicy::FullRefresh => cfg.refresh,
        };
        // The twist in force and how far it holds (a maneuver switches twist).
        let (twist_rate, holds) = match selected {
            Selected::Maneuver { phase } => self
                .maneuver
                .as_ref()
                .expect("maneuver selected")
                .segment_at(phase),
            Selected::Helix { twist, .. } => (twist, f64::INFINITY),
            Selected::None => unreachable!("handled by the caller"),
        };
        insertion = insertion.min(holds);
        let ws = &self.workspace;
        if !ws.is_unbounded() {
            let h = Helix::new(self.radius, twist_rate)?;
            insertion = ws.truncate(
                &it.tip,
                &h,
                0.0..insertion,
                &self.truncation(),
                &mut it.report.stats.boxes,
            );
        }
        self.phase = match (selected, &self.maneuver) {
            (Selected::Maneuver { phase }, Some(m)) => Some(m.wrap(phase + insertion)),
            _ => None,
        };
        if insertion <= 0.0 {
            return Ok(None);
        }
        Ok(Some(Command {
            twist_rate,
            insertion,
        }))
    }

    /// Carries the iteration's selection `selected` (closest point `best`) and its
    /// `command` over to the next iteration, and tells the estimators.
    fn commit(
        &mut self,
        it: &Iteration,
        selected: Selected,
        best: &ClosestPoint,
        command: &Command,
    ) {
        let insertion = command.insertion;
        self.previous = selected;
        self.iterations += 1;
        self.ahead = Some(best.insertion - insertion).filter(|d| *d >= 0.0);
        self.stall.inserted(insertion);
        if self.estimator.config().is_active() {
            let motion = self.predict(&Pose::identity(), command);
            self.estimator.commanded(&it.raw, command, motion);
        }
        if let Some(l) = &mut self.lag {
            l.commanded(&it.tip, command.twist_rate, insertion);
        }
    }

    /// Ends the trial: clears the carried state and stamps the time.
    fn finish(&mut self, termination: Termination, it: Iteration) -> Step {
        self.reset();
        let mut report = it.report;
        report.elapsed_s = it.start.elapsed().as_secs_f64();
        Step::Done {
            termination,
            report,
        }
    }

    /// Whether any proposal admits a positive insertion from `tip` (always true in an
    /// unbounded workspace). Distinguishes `Blocked` from `Converged`.
    fn can_move(&self, tip: &Pose, stats: &mut SearchStats) -> bool {
        let ws = &self.workspace;
        if ws.is_unbounded() {
            return true;
        }
        let (r, how) = (self.config.refresh, self.truncation());
        let helix_moves = self
            .proposals
            .helices()
            .iter()
            .any(|h| ws.truncate(tip, h, 0.0..r, &how, &mut stats.boxes) > 0.0);
        helix_moves
            || self.maneuver.as_ref().is_some_and(|m| {
                let mut limit = |start: &Pose, h: &Helix, len: f64| {
                    ws.truncate(&(tip * start), h, 0.0..len, &how, &mut stats.boxes)
                };
                m.admissible_length(self.phase.unwrap_or(0.0), r, &mut limit) > 0.0
            })
    }
}

/// Checks that every coordinate of `e` is finite and within [`MAX_COORDINATE`] `r`.
pub(crate) fn check_estimate(e: &Estimate, radius: f64) -> Result<(), ControlError> {
    let t = &e.tip;
    let limit = MAX_COORDINATE * radius;
    let values = t
        .translation
        .vector
        .iter()
        .map(|v| ("tip position", *v))
        .chain(t.rotation.coords.iter().map(|v| ("tip orientation", *v)))
        .chain(e.target.coords.iter().map(|v| ("target", *v)));
    for (name, value) in values {
        if !value.is_finite() {
            return Err(ControlError::NonFiniteInput { name, value });
        }
        if value.abs() > limit {
            return Err(ControlError::OutOfRange {
                name,
                value,
                limit: "MAX_COORDINATE = 1e12 r",
            });
        }
    }
    Ok(())
}
