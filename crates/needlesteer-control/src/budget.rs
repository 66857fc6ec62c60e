//! The deadline (anytime) mode: a step stops starting new proposal searches once its
//! time or node budget is spent, and commands the best proposal found so far.
//!
//! * **Order.** The previous selection is searched first (temporal coherence), then the
//!   helices outward from it in twist, then the maneuver, then the refinement; each
//!   search that starts runs to its end, so every proposal compared is exact and, in a
//!   workspace, truncated (proven admissible) before it can be selected.
//! * **What a cut never decides.** A step cut short that has found no proposal better
//!   than the current distance by `ε` does not conclude `converged` from an incomplete
//!   search: it finishes the search, deadline or not. So the deadline bounds the
//!   iterations that move the needle, and termination stays the full search's.
//! * **Determinism.** A wall-clock deadline depends on the machine's speed: runs with
//!   one are not bit-reproducible. The node budget is: it counts branch-and-bound nodes.
//!   The clock is read once per eight proposals (a read costs tens of nanoseconds).

use std::time::{Duration, Instant};

/// The budget of one controller step.
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    start: Instant,
    deadline: Option<Duration>,
    nodes: Option<u64>,
    checks: u32,
    spent: bool,
}

impl Budget {
    /// A budget from now: `deadline` of wall time and/or `nodes` branch-and-bound nodes
    /// (neither: unlimited).
    pub fn new(start: Instant, deadline: Option<Duration>, nodes: Option<u64>) -> Self {
        Self {
            start,
            deadline,
            nodes,
            checks: 0,
            spent: false,
        }
    }

    /// Whether a search may start, given the `nodes` searched so far this step.
    pub fn allows(&mut self, nodes: u64) -> bool {
        if self.spent {
            return false;
        }
        if self.nodes.is_some_and(|n| nodes >= n) {
            self.spent = true;
        } else if let Some(d) = self.deadline {
            self.checks += 1;
            if self.checks % 8 == 1 && self.start.elapsed() >= d {
                self.spent = true;
            }
        }
        !self.spent
    }

    /// Whether the budget ran out (some search was not started).
    pub fn spent(&self) -> bool {
        self.spent
    }

    /// Lifts the budget (to finish a search that must not be cut).
    pub fn lift(&mut self) {
        self.deadline = None;
        self.nodes = None;
        self.spent = false;
    }
}
