//! The stall rule: the controller's guarantee that every trial ends, whatever the plant
//! does.
//!
//! The paper's rule (Section IV-A) stops when no proposal improves the distance by more
//! than `ε`. Under a perturbation the model does not know (twist lag, deflections) the
//! predicted improvement can stay large while the true distance does not shrink, so that
//! rule alone may never fire. The stall rule watches what the controller observes, the
//! current tip–target distance `‖p‖` of each iteration:
//!
//! * a **record** is an iteration whose `‖p‖` is below the best so far by more than `ε`;
//! * a **window** is `W` of insertion (default `2πr`, one full circle of the unturned
//!   needle) or `K = ⌈4W / refresh⌉` iterations, whichever comes first;
//! * after one window without a record the controller switches to **recovery** (short
//!   prediction horizons first, [`ControllerConfig::recovery_lead`](crate::ControllerConfig::recovery_lead)) for
//!   the rest of the trial; after a second window without a record it stops with
//!   [`Termination::Stalled`](crate::Termination::Stalled);
//! * whatever the records, it also stops (stalled) once the trial has inserted
//!   `B (d₀ + W)` in all, with `d₀` the first observed distance and the **budget**
//!   `B` ([`ControllerConfig::stall_budget`](crate::ControllerConfig::stall_budget),
//!   default 6): progress by a string of tiny records cannot go on for ever either.
//!   No trial of the paper's tables needs more than 4.6 (`d₀ + 2πr`) (measured over
//!   every row of Tables I and II with `needlesteer run --out`), and in region R the
//!   budget, at most 6 (6.7 r + 2πr) ≈ 78 r, stays below a trial's 100 r length limit.
//!   No proposal is predicted further than the budget has left
//!   ([`StallWatch::remaining`]): a plan that would need longer is never begun (a
//!   near-planar helix can promise the target after a dozen circles).
//!
//! **Termination argument.** Let `d₀` be the first observed distance. Every record lowers
//! the best distance by more than `ε`, and distances are `≥ 0`, so there are at most
//! `⌊d₀/ε⌋ + 1` records. Between two records there are at most two windows, so a trial
//! ends after at most `2K (⌊d₀/ε⌋ + 1)` iterations and `2(W + refresh)(⌊d₀/ε⌋ + 1)` of
//! insertion; the budget caps the insertion at `B (d₀ + W) + refresh` besides. The
//! argument uses only the controller's own observations, so it holds for every plant,
//! every perturbation and every noise sequence.

/// The stall rule's parameters (lengths in the controller's unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StallRule {
    /// The record margin `ε`: a record beats the best distance so far by more.
    pub epsilon: f64,
    /// The window length `W`, insertion.
    pub window: f64,
    /// The window's iteration count `K`.
    pub max_steps: usize,
    /// The factor `B` of the insertion budget `B (d₀ + W)`.
    pub budget: f64,
}

/// The stall rule's state over one trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StallWatch {
    /// Best observed distance at a record (`+∞` before the first iteration).
    record: f64,
    /// Insertion since the last record (or since recovery began).
    since: f64,
    /// Iterations since the last record (or since recovery began).
    steps: usize,
    /// Whether the first window has run out.
    recovering: bool,
    /// Insertion since the start, and the first observed distance.
    total: f64,
    first: Option<f64>,
}

/// What the stall rule says about the current iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StallState {
    /// Progress is being made: select as usual.
    Progressing,
    /// One window without progress: select with short horizons first.
    Recovering,
    /// Two windows without progress: stop.
    Stalled,
}

impl Default for StallWatch {
    fn default() -> Self {
        Self::new()
    }
}

impl StallWatch {
    /// The state at the start of a trial.
    pub fn new() -> Self {
        Self {
            record: f64::INFINITY,
            since: 0.0,
            steps: 0,
            recovering: false,
            total: 0.0,
            first: None,
        }
    }

    /// Takes the observed distance `current` of this iteration, under `rule`.
    pub fn observe(&mut self, current: f64, rule: &StallRule) -> StallState {
        let StallRule {
            epsilon,
            window,
            max_steps,
            budget,
        } = *rule;
        let d0 = *self.first.get_or_insert(current);
        if self.total >= budget * (d0 + window) {
            return StallState::Stalled;
        }
        if current < self.record - epsilon {
            self.record = current;
            self.since = 0.0;
            self.steps = 0;
        } else if self.since >= window || self.steps >= max_steps {
            if self.recovering {
                return StallState::Stalled;
            }
            self.recovering = true;
            self.since = 0.0;
            self.steps = 0;
        }
        if self.recovering {
            StallState::Recovering
        } else {
            StallState::Progressing
        }
    }

    /// Counts an executed command of length `insertion`.
    pub fn inserted(&mut self, insertion: f64) {
        self.since += insertion;
        self.total += insertion;
        self.steps += 1;
    }

    /// The insertion left before the budget `B (d₀ + W)` of `rule` stops the trial
    /// (`+∞` before the first observation).
    pub fn remaining(&self, rule: &StallRule) -> f64 {
        match self.first {
            Some(d0) => (rule.budget * (d0 + rule.window) - self.total).max(0.0),
            None => f64::INFINITY,
        }
    }

    /// Whether recovery has begun.
    pub fn recovering(&self) -> bool {
        self.recovering
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The termination argument, for any sequence of observed distances and
        /// insertions: the watch says `Stalled` within `2K (⌊d₀/ε⌋ + 1)` iterations.
        #[test]
        fn any_observation_sequence_stalls_within_the_bound(
            d0 in 0.0f64..10.0,
            seq in proptest::collection::vec((0.0f64..1.0, 0.0f64..0.05), 1..64),
        ) {
            let (eps, window) = (0.002, 2.0 * std::f64::consts::PI);
            let k = (4.0 * window / 0.02).ceil() as usize;
            let bound = 2 * k * ((d0 / eps).floor() as usize + 1);
            let rule = StallRule {
                epsilon: eps,
                window,
                max_steps: k,
                budget: f64::INFINITY,
            };
            let mut w = StallWatch::new();
            let mut stopped = None;
            for i in 0..=bound + 1 {
                // Distances anywhere in [0, d0], insertions in [0, 0.05): the worst the
                // plant can do.
                let (f, ins) = seq[i % seq.len()];
                let current = if i == 0 { d0 } else { d0 * f };
                if w.observe(current, &rule) == StallState::Stalled {
                    stopped = Some(i);
                    break;
                }
                w.inserted(ins);
            }
            prop_assert!(stopped.is_some_and(|i| i <= bound), "{stopped:?} > {bound}");
        }
    }

    /// A string of tiny records (ε and a little more per window) would take
    /// `2 W d₀ / ε` of insertion; the budget stops it at `B (d₀ + W)`.
    #[test]
    fn the_budget_caps_slow_progress() {
        let (eps, window, budget) = (0.002, std::f64::consts::TAU, 6.0);
        let rule = StallRule {
            epsilon: eps,
            window,
            max_steps: usize::MAX,
            budget,
        };
        let mut w = StallWatch::new();
        let (mut d, mut inserted) = (3.0, 0.0);
        loop {
            match w.observe(d, &rule) {
                StallState::Stalled => break,
                _ => {
                    w.inserted(0.02);
                    inserted += 0.02;
                    d -= 1.01 * eps / 300.0; // a record about every 300 steps
                }
            }
        }
        assert!(
            inserted <= budget * (3.0 + window) + 0.02 + 1e-9,
            "{inserted}"
        );
        assert!(
            inserted >= budget * (3.0 + window) - 0.02 - 1e-9,
            "{inserted}"
        );
    }

    #[test]
    fn steady_progress_never_stalls() {
        let rule = StallRule {
            epsilon: 0.002,
            window: std::f64::consts::TAU,
            max_steps: 1000,
            budget: f64::INFINITY,
        };
        let mut w = StallWatch::new();
        for i in 0..100_000 {
            let d = 1000.0 - 0.003 * i as f64;
            assert_eq!(w.observe(d, &rule), StallState::Progressing);
            w.inserted(0.02);
        }
    }
}
