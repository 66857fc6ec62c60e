//! The propose / select / execute loop of Section IV-A.
//!
//! Every call to [`Controller::step`] takes the imaged tip pose and target, expresses the
//! target in the tip frame, and searches every proposal (constant-twist helices, plus the
//! alternating-twist maneuver) for the closest point with branch and bound. If the best
//! closest distance does not improve on the current distance by more than `ε`, the
//! controller stops ([`Termination::Converged`](crate::Termination::Converged));
//! otherwise it commands the first twist rate of the best proposal for one refresh
//! distance.
//!
//! Choices the paper leaves open (see `docs/paper-errata.md`), made explicit here:
//! * **Termination.** Stop when `‖p‖ − f* ≤ ε`, where `‖p‖` is the current tip–target
//!   distance and `f*` the best predicted closest distance.
//! * **Step length.** [`StepPolicy::ClampToClosest`](crate::StepPolicy::ClampToClosest)
//!   (default) inserts `min(refresh, d*)`, so the needle stops at the predicted closest
//!   point instead of overshooting it;
//!   [`StepPolicy::FullRefresh`](crate::StepPolicy::FullRefresh) always inserts the
//!   refresh distance. A maneuver step also ends where the maneuver switches twist.
//! * **Maneuver phase.** Kept across iterations while the maneuver stays selected;
//!   reset when a helix is selected.
//! * **Temporal coherence (Section V-A).** The previously selected proposal is searched
//!   first, then the helices nearest it in twist, so its closest point becomes the
//!   initial upper bound that prunes the rest.
//!
//! The parts, one concept each:
//! * `state`: the [`Controller`] and the state it carries between iterations;
//! * `iteration`: one iteration ([`Controller::step`]): stall watch, adaptive horizon,
//!   the command and its bookkeeping;
//! * `search`: the proposal search of one iteration, its order and its bound (the state
//!   every proposal's search shares);
//! * `outward`: the order of the helix candidates, nearest the previous selection first;
//! * `closest`: the closest point of one helix or of the maneuver, truncated to the
//!   workspace;
//! * `dense`: the dense-sampling baseline of Section V-B;
//! * `lag_tracking`: the predictions under compensated twist lag (a frozen arc, then a
//!   helix);
//! * `refinement`: the continuous refinement of the selected helix's twist rate.

mod closest;
mod dense;
mod iteration;
mod lag_tracking;
mod outward;
mod refinement;
mod search;
mod state;

pub(crate) use iteration::check_estimate;
pub use state::Controller;

#[cfg(test)]
mod tests;
