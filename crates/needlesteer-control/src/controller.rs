//! The propose / select / execute loop of Section IV-A.
//!
//! Every call to [`Controller::step`] takes the imaged tip pose and target, expresses the
//! target in the tip frame, and searches every proposal (constant-twist helices, plus the
//! alternating-twist maneuver) for the closest point with branch and bound. If the best
//! closest distance does not improve on the current distance by more than `ε`, the
//! controller stops ([`Termination::Converged`]); otherwise it commands the first
//! twist rate of the best proposal for one refresh distance.
//!
//! Choices the paper leaves open (see `docs/paper-errata.md`), made explicit here:
//! * **Termination.** Stop when `‖p‖ − f* ≤ ε`, where `‖p‖` is the current tip–target
//!   distance and `f*` the best predicted closest distance.
//! * **Step length.** [`StepPolicy::ClampToClosest`] (default) inserts
//!   `min(refresh, d*)`, so the needle stops at the predicted closest point instead of
//!   overshooting it; [`StepPolicy::FullRefresh`] always inserts the refresh distance.
//!   A maneuver step also ends where the maneuver switches twist.
//! * **Maneuver phase.** Kept across iterations while the maneuver stays selected;
//!   reset when a helix is selected.
//! * **Temporal coherence (Section V-A).** The previously selected proposal is searched
//!   first, then the helices nearest it in twist, so its closest point becomes the
//!   initial upper bound that prunes the rest.

use crate::budget::Budget;
use crate::config::{ControllerConfig, StepPolicy, MAX_COORDINATE};
use crate::estimator::{Estimator, EstimatorConfig};
use crate::lag::LagTracker;
use crate::maneuver::ManeuverSearch;
use crate::stall::{StallState, StallWatch};
use crate::step::{Command, Estimate, Selected, Step, StepReport, Termination};
use crate::workspace::Truncation;
use crate::{ControlError, Maneuver, ProposalSet, Workspace};
use nalgebra::{Point3, Quaternion, Translation3, UnitQuaternion, Vector3};
use needlesteer_math::kinematics::advance;
use needlesteer_math::minimize::brent;
use needlesteer_math::{
    circle_closest, refine_twist, ClosestPoint, Helix, HelixQuery, LagState, Pose, SearchStats,
    TwistProblem, MAX_REFINE_ITERATIONS,
};

/// Helix sets up to this size have their cylinder gaps computed in one batch per
/// iteration (the paper's set has 100).
const GAP_BATCH: usize = 128;
// Batched candidate indices are stored as bytes.
const _: () = assert!(GAP_BATCH <= 256);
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
use std::time::Instant;

/// Candidate indices nearest a start index first, ties upward: `start`, `start + 1`,
/// `start − 1`, `start + 2`, … among all of `0..len`, or among an ascending list.
struct Outward<'a> {
    live: Option<&'a [u8]>,
    start: usize,
    up: usize,
    down: usize,
    len: usize,
}

impl<'a> Outward<'a> {
    /// Every index of `0..len` (`start < len`).
    fn all(len: usize, start: usize) -> Self {
        Self {
            live: None,
            start,
            up: start,
            down: start,
            len,
        }
    }

    /// The entries of `live` (ascending).
    fn among(live: &'a [u8], start: usize) -> Self {
        let split = live.partition_point(|&i| usize::from(i) < start);
        Self {
            live: Some(live),
            start,
            up: split,
            down: split,
            len: live.len(),
        }
    }

    fn at(&self, k: usize) -> usize {
        self.live.map_or(k, |l| usize::from(l[k]))
    }
}

impl Iterator for Outward<'_> {
    type Item = usize;

    fn next(&mut self) -> Option<usize> {
        let take_up = self.up < self.len
            && (self.down == 0
                || self.at(self.up) - self.start <= self.start - self.at(self.down - 1));
        if take_up {
            self.up += 1;
            Some(self.at(self.up - 1))
        } else if self.down > 0 {
            self.down -= 1;
            Some(self.at(self.down))
        } else {
            None
        }
    }
}

/// What every proposal's lagged prediction shares within one iteration: the lag state,
/// the band rate and the untwisted circle's closest point.
#[derive(Debug, Clone, Copy)]
struct LagFrame {
    state: LagState,
    eta: f64,
    circle: ClosestPoint,
}

/// The model-predictive helical controller. Holds the proposal set and the state that
/// carries over between iterations (previous selection, maneuver phase).
#[derive(Debug, Clone)]
pub struct Controller {
    config: ControllerConfig,
    proposals: ProposalSet,
    maneuver: Option<Maneuver>,
    workspace: Workspace,
    previous: Selected,
    phase: Option<f64>,
    /// Iterations since the start of the trial: the refinement probes one end of its
    /// bracket on even ones and the other on odd ones.
    iterations: u64,
    /// Insertion from the current tip to the previous selection's closest point, if the
    /// needle followed its plan (the plan's remainder), length units.
    ahead: Option<f64>,
    stall: StallWatch,
    lag: Option<LagTracker>,
    estimator: Estimator,
    /// The curvature radius the predictions use: `config.radius`, or its online
    /// estimate.
    radius: f64,
}

impl Controller {
    /// A controller with `config`, validated.
    pub fn new(config: ControllerConfig) -> Result<Self, ControlError> {
        config.validate()?;
        let proposals = ProposalSet::new(config.radius, config.max_twist, config.helices)?;
        let maneuver = if config.maneuver && config.max_twist > 0.0 {
            Some(Maneuver::new(config.radius, config.max_twist)?)
        } else {
            None
        };
        Ok(Self {
            proposals,
            maneuver,
            workspace: Workspace::unbounded(),
            previous: Selected::None,
            phase: None,
            iterations: 0,
            ahead: None,
            stall: StallWatch::new(),
            lag: config.lag_compensation.then(|| {
                LagTracker::new(
                    config.radius,
                    config
                        .lag_eta_deg_per_r
                        .map(|d| d.to_radians() / config.radius),
                )
            }),
            estimator: Estimator::new(EstimatorConfig::default(), config.radius),
            radius: config.radius,
            config,
        })
    }

    /// The same controller with state estimation `estimator` between the images and the
    /// selection ([`crate::estimator`]).
    pub fn with_estimator(mut self, estimator: EstimatorConfig) -> Result<Self, ControlError> {
        estimator.validate()?;
        self.estimator = Estimator::new(estimator, self.config.radius);
        Ok(self)
    }

    /// The estimator.
    pub fn estimator(&self) -> &Estimator {
        &self.estimator
    }

    /// The curvature radius the predictions use (the configured one, or its online
    /// estimate).
    pub fn model_radius(&self) -> f64 {
        self.radius
    }

    /// Uses curvature radius `radius` for the predictions from now on, rebuilding the
    /// proposals when it has moved by more than 0.1 %.
    fn set_model_radius(&mut self, radius: f64) -> Result<(), ControlError> {
        if (radius / self.radius - 1.0).abs() <= 1e-3 {
            return Ok(());
        }
        self.rebuild(radius)
    }

    /// Rebuilds the proposals and the maneuver for curvature radius `radius`.
    fn rebuild(&mut self, radius: f64) -> Result<(), ControlError> {
        let cfg = &self.config;
        self.proposals.rebuild(radius, cfg.max_twist)?;
        if let Some(m) = &mut self.maneuver {
            *m = Maneuver::new(radius, cfg.max_twist)?;
        }
        self.radius = radius;
        Ok(())
    }

    /// The same controller, restricted to `workspace` (Section V-D): every proposal is
    /// truncated where it could leave the bounds or touch an obstacle.
    pub fn with_workspace(mut self, workspace: Workspace) -> Self {
        self.workspace = workspace;
        self
    }

    /// The workspace the controller keeps the needle in.
    pub fn workspace(&self) -> &Workspace {
        &self.workspace
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The constant-twist proposal set.
    pub fn proposals(&self) -> &ProposalSet {
        &self.proposals
    }

    /// Forgets the state of the previous trial.
    pub fn reset(&mut self) {
        self.previous = Selected::None;
        self.iterations = 0;
        self.ahead = None;
        self.phase = None;
        self.stall = StallWatch::new();
        if let Some(l) = &mut self.lag {
            l.reset();
        }
        self.estimator.reset();
        if self.radius != self.config.radius {
            // The configured radius built these proposals once already.
            let _ = self.rebuild(self.config.radius);
        }
    }

    /// The tip pose the controller predicts after `command` from the imaged pose `tip`:
    /// the screw exponential of Section III-B, or under compensated twist lag the
    /// frozen arc and then the following helix ([`needlesteer_math::twist_lag`]).
    pub fn predict(&self, tip: &Pose, command: &Command) -> Pose {
        let r = self.radius;
        match self.lag_model() {
            Some((state, eta)) => {
                state.advance_pose(tip, r, eta, command.twist_rate, command.insertion)
            }
            None => advance(tip, r, command.twist_rate, command.insertion),
        }
    }

    /// The band rate `η` of twist lag the controller compensates (given or estimated),
    /// rad per length unit; `None` without lag compensation.
    pub fn lag_eta(&self) -> Option<f64> {
        self.lag.as_ref().map(LagTracker::eta)
    }

    /// The twist-lag state the controller predicts from (slack and inserted length);
    /// `None` without lag compensation.
    pub fn lag_state(&self) -> Option<LagState> {
        self.lag.as_ref().map(LagTracker::state)
    }

    /// What the lagged predictions of one iteration share, for target `p` (tip frame):
    /// `None` without compensated lag.
    fn lag_frame(&self, p: &Point3<f64>) -> Option<LagFrame> {
        self.lag_model().map(|(state, eta)| LagFrame {
            state,
            eta,
            circle: circle_closest(self.radius, p, f64::INFINITY),
        })
    }

    /// The lag state and band rate the predictions use, when compensating a known or
    /// estimated (non-zero) twist lag.
    fn lag_model(&self) -> Option<(LagState, f64)> {
        let l = self.lag.as_ref()?;
        let eta = l.eta();
        (eta > 0.0).then(|| (l.state(), eta))
    }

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
        self.search(tip, p, horizon, &mut unlimited, stats)
    }

    /// [`Controller::select_within`] under `budget`: no proposal search starts once it
    /// is spent ([`crate::budget`]).
    fn search(
        &self,
        tip: &Pose,
        p: &Point3<f64>,
        horizon: f64,
        budget: &mut Budget,
        stats: &mut SearchStats,
    ) -> (Selected, ClosestPoint) {
        let cfg = &self.config;
        let mut best = ClosestPoint {
            distance: p.coords.norm(),
            insertion: 0.0,
        };
        let mut selected = Selected::None;
        let phase = self.phase.unwrap_or(0.0);
        let lag = self.lag_frame(p);
        let search_helix = |h: &Helix, best: &mut ClosestPoint, st: &mut SearchStats| {
            self.search_helix(tip, p, h, lag.as_ref(), horizon, best, st)
        };
        let search_maneuver = |best: &mut ClosestPoint, st: &mut SearchStats| {
            self.search_maneuver(tip, p, horizon, best, st)
        };
        let seedable =
            lag.is_none() && cfg.dense_samples.is_none() && self.workspace.is_unbounded();
        // Temporal coherence: the previous selection first, as the initial upper bound.
        match self.previous {
            Selected::Maneuver { .. } => {
                if search_maneuver(&mut best, stats) {
                    selected = Selected::Maneuver { phase };
                }
            }
            Selected::Helix { index, twist } => {
                if let Ok(h) = Helix::new(self.radius, twist) {
                    // The previous closest point, at the plan's remainder: a tight bound
                    // for the search of its own helix (a point of a proposal, admissible
                    // when the workspace is unbounded).
                    if let (Some(d), true) = (self.ahead, seedable && self.ahead <= Some(horizon)) {
                        let distance = (h.position(d) - p.coords).norm();
                        if distance < best.distance {
                            best = ClosestPoint {
                                distance,
                                insertion: d,
                            };
                            selected = Selected::Helix { index, twist };
                        }
                    }
                    if search_helix(&h, &mut best, stats) {
                        selected = Selected::Helix { index, twist };
                    }
                }
            }
            Selected::None => {}
        }
        let helices = self.proposals.helices();
        let n = helices.len();
        let start = match self.previous {
            Selected::Helix { index, .. } => index.min(n - 1),
            _ => n / 2,
        };
        // Without lag each proposal is its helix, and its cylinder bound (no point of the
        // helix is nearer than |r_p − a|) is checked here, before any call (the dense
        // baseline prunes nothing).
        let quick = lag.is_none() && cfg.dense_samples.is_none();
        let tol = cfg.tolerance;
        // The gaps of up to GAP_BATCH helices in one vectorised pass; beyond, one by one.
        let mut gaps = [0.0f64; GAP_BATCH];
        let batched = quick && n <= GAP_BATCH;
        if batched {
            self.proposals.radial_gaps(p, &mut gaps[..n]);
        }
        // The helices the bound so far leaves (it only tightens, so no other could win),
        // in index order; then every candidate, nearest the previous selection first.
        let mut live = [0u8; GAP_BATCH];
        let mut pruned = 0u64;
        let outward = if batched {
            let cut = best.distance - tol;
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
                HelixQuery::radial_gap(&helices[index], p)
            } else {
                f64::NEG_INFINITY
            };
            if gap >= best.distance - tol {
                pruned += 1;
                continue;
            }
            if !budget.allows(stats.nodes) {
                break;
            }
            let h = &helices[index];
            if search_helix(h, &mut best, stats) {
                selected = Selected::Helix {
                    index,
                    twist: h.twist(),
                };
            }
        }
        stats.pruned += pruned;
        if !matches!(self.previous, Selected::Maneuver { .. })
            && budget.allows(stats.nodes)
            && search_maneuver(&mut best, stats)
        {
            selected = Selected::Maneuver { phase };
        }
        if let (true, Selected::Helix { index, twist }) =
            (cfg.refine && budget.allows(stats.nodes), selected)
        {
            if let Some((twist, c)) =
                self.refine(index, twist, tip, p, lag.as_ref(), horizon, &best, stats)
            {
                best = c;
                selected = Selected::Helix { index, twist };
            }
        }
        (selected, best)
    }

    /// The closest point of the proposal with base twist rate `h.twist()`: helix `h`
    /// itself, or under compensated twist lag the frozen arc and then the following
    /// helix it actually produces. Replaces `best` and returns `true` only if it beats
    /// `best` by more than the tolerance.
    #[allow(clippy::too_many_arguments)]
    fn search_helix(
        &self,
        tip: &Pose,
        p: &Point3<f64>,
        h: &Helix,
        lag: Option<&LagFrame>,
        horizon: f64,
        best: &mut ClosestPoint,
        st: &mut SearchStats,
    ) -> bool {
        let Some(lag) = lag else {
            return self.search_plain(tip, p, h, horizon, best, st);
        };
        let r = self.radius;
        let m = lag.state.motion(lag.eta, h.twist());
        let arc = m.frozen.min(horizon);
        let mut found = false;
        let mut admitted = arc;
        // The arc's end: the circle point at `arc` and the frame there (a rotation about
        // the tip x axis by arc / r).
        let (sh, ch) = (0.5 * arc / r).sin_cos();
        let (sa, ca) = (2.0 * sh * ch, ch * ch - sh * sh);
        if arc > 0.0 {
            if self.workspace.is_unbounded() {
                // The untwisted arc is a circle: its closest point is in closed form, the
                // circle's minimum if the arc reaches it, else an end.
                st.searched += 1;
                let c = if lag.circle.insertion <= arc {
                    lag.circle
                } else {
                    let end = Vector3::new(0.0, -r + r * ca, r * sa);
                    let (d0, d1) = (p.coords.norm(), (end - p.coords).norm());
                    if d1 < d0 {
                        ClosestPoint {
                            distance: d1,
                            insertion: arc,
                        }
                    } else {
                        ClosestPoint {
                            distance: d0,
                            insertion: 0.0,
                        }
                    }
                };
                if c.distance < best.distance - self.config.tolerance {
                    *best = c;
                    found = true;
                }
            } else {
                let Ok(h0) = Helix::new(r, 0.0) else {
                    return false;
                };
                found |= self.search_plain(tip, p, &h0, arc, best, st);
                admitted =
                    self.workspace
                        .truncate(tip, &h0, 0.0..arc, &self.truncation(), &mut st.boxes);
            }
        }
        if arc < horizon && admitted >= arc {
            let Ok(h1) = Helix::new(r, m.tip_twist) else {
                return found;
            };
            let start = Pose::from_parts(
                Translation3::new(0.0, -r + r * ca, r * sa),
                UnitQuaternion::from_quaternion(Quaternion::new(ch, sh, 0.0, 0.0)),
            );
            let p1 = start.inverse_transform_point(p);
            let mut b1 = ClosestPoint {
                distance: best.distance,
                insertion: (best.insertion - arc).max(0.0),
            };
            let start_world = if self.workspace.is_unbounded() {
                *tip
            } else {
                tip * start
            };
            if self.search_plain(&start_world, &p1, &h1, horizon - arc, &mut b1, st) {
                *best = ClosestPoint {
                    distance: b1.distance,
                    insertion: b1.insertion + arc,
                };
                found = true;
            }
        }
        found
    }

    /// The closest point of helix `h` (from the tip at `tip`, target `p` in the tip
    /// frame), truncated to the workspace if it could still win; replaces `best` and
    /// returns `true` only if it beats `best` by more than the tolerance.
    fn search_plain(
        &self,
        tip: &Pose,
        p: &Point3<f64>,
        h: &Helix,
        horizon: f64,
        best: &mut ClosestPoint,
        st: &mut SearchStats,
    ) -> bool {
        let tol = self.config.tolerance;
        if let (Some(n), true) = (self.config.dense_samples, self.workspace.is_unbounded()) {
            // The baseline samples every helix: no bound prunes any.
            return Self::dense(&HelixQuery::new(h, p), horizon, n, p, best, tol, st);
        }
        let Some(q) = HelixQuery::within(h, p, best.distance - tol) else {
            st.pruned += 1;
            return false;
        };
        let hi = if self.workspace.is_unbounded() {
            horizon
        } else {
            // Truncate only helices that could still win, over [0, d̄].
            let Some((_, d_bar)) = q.candidate_interval(0.0, horizon, best.distance, tol) else {
                st.pruned += 1;
                return false;
            };
            self.workspace
                .truncate(tip, h, 0.0..d_bar, &self.truncation(), &mut st.boxes)
        };
        if let Some(n) = self.config.dense_samples {
            return Self::dense(&q, hi, n, p, best, tol, st);
        }
        match q.closest(0.0, hi, best.distance, tol, st) {
            Some(c) => {
                *best = c;
                true
            }
            None => false,
        }
    }

    /// Dense sampling of helix query `q` (target `p`) over its initial interval within
    /// `[0, hi]` (Section V-B, with the current distance `‖p‖` as the bound, not the best
    /// so far): `n` evenly spaced samples, then the local polish from the best. Replaces
    /// `best` only if it beats it by more than `tol`. Counts the samples as nodes.
    #[allow(clippy::too_many_arguments)]
    fn dense(
        q: &HelixQuery,
        hi: f64,
        n: usize,
        p: &Point3<f64>,
        best: &mut ClosestPoint,
        tol: f64,
        st: &mut SearchStats,
    ) -> bool {
        let Some((a, b)) = q.candidate_interval(0.0, hi, p.coords.norm(), tol) else {
            st.pruned += 1;
            return false;
        };
        // The initial interval is finite but for degenerate helices; cap it at 100 r.
        let b = if b.is_finite() { b } else { a + 100.0 };
        st.searched += 1;
        st.nodes += n as u64;
        let mut at = (a, q.distance_sq(a));
        for k in 1..n {
            let d = a + (b - a) * k as f64 / (n - 1).max(1) as f64;
            let v = q.distance_sq(d);
            if v < at.1 {
                at = (d, v);
            }
        }
        let c = q.local_min(at.0, a, b, 9);
        if c.distance < best.distance - tol {
            *best = c;
            true
        } else {
            false
        }
    }

    /// The same for the alternating-twist maneuver from its current phase, each
    /// segment truncated to the workspace.
    fn search_maneuver(
        &self,
        tip: &Pose,
        p: &Point3<f64>,
        horizon: f64,
        best: &mut ClosestPoint,
        st: &mut SearchStats,
    ) -> bool {
        let Some(m) = &self.maneuver else {
            return false;
        };
        let (ws, how) = (&self.workspace, self.truncation());
        let mut boxes = 0;
        let mut limit = |start: &Pose, h: &Helix, len: f64| {
            ws.truncate(&(tip * start), h, 0.0..len, &how, &mut boxes)
        };
        let search = ManeuverSearch {
            phase: self.phase.unwrap_or(0.0),
            horizon,
            upper: best.distance,
            tolerance: self.config.tolerance,
            bounded: !ws.is_unbounded(),
        };
        let found = m.closest(p, &search, st, &mut limit);
        st.boxes += boxes;
        match found {
            Some(c) => {
                *best = c;
                true
            }
            None => false,
        }
    }

    /// The longest insertion a proposal may predict.
    fn horizon(&self) -> f64 {
        self.config.horizon.unwrap_or(f64::INFINITY)
    }

    /// A local minimum of the distance from `p` along the proposal with base rate
    /// `h.twist()` (lagged as in [`Controller::search_helix`]), by Newton iterations from
    /// insertion `d_start`.
    fn local_min(
        &self,
        h: &Helix,
        p: &Point3<f64>,
        lag: Option<&LagFrame>,
        d_start: f64,
        horizon: f64,
    ) -> ClosestPoint {
        let Some(lag) = lag else {
            return HelixQuery::new(h, p).local_min(d_start, 0.0, horizon, 9);
        };
        let r = self.radius;
        let m = lag.state.motion(lag.eta, h.twist());
        let arc = m.frozen.min(horizon);
        let mut best = circle_closest(r, p, arc);
        if arc < horizon {
            let Ok(h1) = Helix::new(r, m.tip_twist) else {
                return best;
            };
            let start = advance(&Pose::identity(), r, 0.0, arc);
            let p1 = start.inverse_transform_point(p);
            let c = HelixQuery::new(&h1, &p1).local_min(
                (d_start - arc).max(0.0),
                0.0,
                horizon - arc,
                9,
            );
            if c.distance < best.distance {
                best = ClosestPoint {
                    distance: c.distance,
                    insertion: c.insertion + arc,
                };
            }
        }
        best
    }

    /// Continuous refinement of the twist rate between the neighbours of helix `index`:
    /// the local minimum of `‖t_φ(d) − p‖` over `φ ∈ [φ_{i−1}, φ_{i+1}]` and
    /// `d ∈ [0, horizon]`, by Newton's method on both from the selection's closest point
    /// (at twist `twist`: the discrete helix `index`, or the previous iteration's refined
    /// twist when that still wins, so the run continues where the last one converged),
    /// then from one end of the bracket, the lower on even iterations and the upper on
    /// odd ones ([`needlesteer_math::refine_twist`]); under compensated twist lag by
    /// [`Controller::refine_lagged`]. Local, not a global branch-and-bound search: inside
    /// one bracket the closest point moves continuously with `φ`. The helix evaluations
    /// are counted in [`SearchStats::refinements`]. Returns a twist and closest point
    /// only if it beats `best`, so the result is never worse than the discrete
    /// selection, whose closest point is global.
    #[allow(clippy::too_many_arguments)]
    fn refine(
        &self,
        index: usize,
        twist: f64,
        tip: &Pose,
        p: &Point3<f64>,
        lag: Option<&LagFrame>,
        horizon: f64,
        best: &ClosestPoint,
        stats: &mut SearchStats,
    ) -> Option<(f64, ClosestPoint)> {
        let helices = self.proposals.helices();
        let (below, above) = (
            &helices[index.saturating_sub(1)],
            &helices[(index + 1).min(helices.len() - 1)],
        );
        if above.twist() <= below.twist() {
            return None;
        }
        let found = match lag {
            None => {
                let problem = TwistProblem {
                    radius: self.radius,
                    twist_lo: below.twist(),
                    twist_hi: above.twist(),
                    horizon,
                    twist,
                    insertion: best.insertion,
                    tolerance: self.config.tolerance,
                    iterations: MAX_REFINE_ITERATIONS,
                };
                // Newton from the selection, then from one end of the bracket (a local
                // method: the ends catch a better basin at the bracket's edge, such as
                // the near-straight fastest twist on a final approach). The ends take
                // turns: a basin found from one is kept by the next iteration's start
                // from the selection, so probing both every time buys little (it cost
                // a third of the iteration).
                let mut out: Option<(f64, ClosestPoint)> = None;
                let end = if self.iterations % 2 == 0 {
                    problem.twist_lo
                } else {
                    problem.twist_hi
                };
                for (twist, iterations) in
                    [(problem.twist, problem.iterations), (end, REFINE_END_PROBE)]
                {
                    // A probe from the end where the main run stopped repeats it, and
                    // none can beat a main run that reached the target.
                    if out.is_some_and(|(t, c)| t == twist || c.distance <= problem.tolerance) {
                        continue;
                    }
                    let start = TwistProblem {
                        twist,
                        iterations,
                        ..problem
                    };
                    let Some(r) = refine_twist(&start, p) else {
                        continue;
                    };
                    stats.refinements += u64::from(r.evaluations);
                    if out.is_none_or(|(_, c)| r.closest.distance < c.distance) {
                        out = Some((r.twist, r.closest));
                    }
                }
                out
            }
            Some(_) => {
                self.refine_lagged(below.slope(), above.slope(), p, lag, horizon, best, stats)
            }
        };
        let (twist, mut c) = found?;
        if !self.workspace.is_unbounded() {
            // One truncation of the final candidate (Section V-D); if it is cut short,
            // keep its best point within the admitted length.
            let h = Helix::new(self.radius, twist).ok()?;
            let d = self.workspace.truncate(
                tip,
                &h,
                0.0..c.insertion,
                &self.truncation(),
                &mut stats.boxes,
            );
            if d < c.insertion {
                c = HelixQuery::new(&h, p).local_min(d, 0.0, d, 0);
            }
        }
        (c.distance < best.distance).then_some((twist, c))
    }

    /// The refinement under compensated twist lag, where a proposal is a frozen arc and
    /// then a helix (no closed-form Jacobian): golden section, then Brent's method
    /// ([`needlesteer_math::minimize::brent`]) on `g(θ) = min_d ‖t_θ(d) − p‖` over the
    /// slopes `[lo, hi]`, each `g` a local minimisation in `d` from the best insertion so
    /// far ([`Controller::local_min`]).
    #[allow(clippy::too_many_arguments)]
    fn refine_lagged(
        &self,
        lo: f64,
        hi: f64,
        p: &Point3<f64>,
        lag: Option<&LagFrame>,
        horizon: f64,
        best: &ClosestPoint,
        stats: &mut SearchStats,
    ) -> Option<(f64, ClosestPoint)> {
        let mut found: Option<(f64, ClosestPoint)> = None;
        // Each evaluation is a local minimisation in d from the best insertion so far:
        // the closest point moves continuously with θ inside one bracket.
        let mut d_start = best.insertion;
        let mut eval = |theta: f64, found: &mut Option<(f64, ClosestPoint)>| -> f64 {
            let Ok(h) = Helix::from_slope(self.radius, theta) else {
                return f64::INFINITY;
            };
            stats.refinements += 1;
            let c = self.local_min(&h, p, lag, d_start, horizon);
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

    /// One controller iteration from the imaged `estimate` (Section IV-A).
    pub fn step(&mut self, estimate: &Estimate) -> Result<Step, ControlError> {
        let start = Instant::now();
        check_estimate(estimate, self.config.radius)?;
        let raw = *estimate;
        let estimate = &self.estimator.filter(&raw);
        if let Some(r) = self.estimator.radius() {
            self.set_model_radius(r)?;
        }
        let tip = estimate.tip;
        if let Some(l) = &mut self.lag {
            l.observe(&tip);
        }
        let p = tip.inverse_transform_point(&estimate.target);
        let current = p.coords.norm();
        let mut stats = SearchStats::default();
        let mut report = StepReport {
            current_distance: current,
            predicted_distance: current,
            predicted_insertion: 0.0,
            selected: Selected::None,
            stats,
            elapsed_s: 0.0,
            cut_short: false,
        };
        let ws = &self.workspace;
        if !ws.admits(&Point3::from(tip.translation.vector)) {
            return Ok(self.finish(Termination::Blocked, report, start));
        }
        let cfg = &self.config;
        let window_steps = (4.0 * cfg.stall_length / cfg.refresh).ceil().min(1e15) as usize;
        let (lead, gain) = match self.stall.observe(
            current,
            cfg.epsilon,
            cfg.stall_length,
            window_steps,
            cfg.stall_budget,
        ) {
            StallState::Stalled => return Ok(self.finish(Termination::Stalled, report, start)),
            StallState::Recovering => (Some(cfg.recovery_lead), cfg.recovery_progress),
            StallState::Progressing => (cfg.lead, 0.0),
        };
        // Adaptive horizon: the shortest of lead, 2 lead, 4 lead, … (then the full
        // horizon) within which some proposal improves on the current distance by more
        // than ε (in recovery: by more than max(ε, gain · min(horizon, ‖p‖))).
        // No plan longer than the insertion the stall budget has left: the controller
        // would give it up before it arrives.
        let full = self
            .horizon()
            .min(self.stall.remaining(cfg.stall_length, cfg.stall_budget));
        let mut horizon = lead.map_or(full, |l| l.min(full));
        let mut budget = Budget::new(
            start,
            self.config
                .deadline_us
                .map(|us| std::time::Duration::from_secs_f64(us * 1e-6)),
            self.config.node_budget,
        );
        let (selected, best) = loop {
            let (mut selected, mut best) = self.search(&tip, &p, horizon, &mut budget, &mut stats);
            if budget.spent() && current - best.distance <= self.config.epsilon {
                // A cut search does not decide convergence: finish it.
                budget.lift();
                (selected, best) = self.search(&tip, &p, horizon, &mut budget, &mut stats);
                report.cut_short = true;
            }
            let want = self.config.epsilon.max(gain * horizon.min(current));
            if horizon >= full || current - best.distance > want {
                break (selected, best);
            }
            horizon = if 2.0 * horizon >= full {
                full
            } else {
                2.0 * horizon
            };
            if horizon > 64.0 * self.config.radius {
                horizon = full;
            }
        };
        report.cut_short |= budget.spent();
        report.predicted_distance = best.distance;
        report.predicted_insertion = best.insertion;
        report.selected = selected;
        report.stats = stats;
        if current - best.distance <= self.config.epsilon || selected == Selected::None {
            let termination = if self.can_move(&tip, &mut report.stats) {
                Termination::Converged
            } else {
                Termination::Blocked
            };
            return Ok(self.finish(termination, report, start));
        }
        let mut insertion = match self.config.step_policy {
            StepPolicy::ClampToClosest => self.config.refresh.min(best.insertion),
            StepPolicy::FullRefresh => self.config.refresh,
        };
        // The twist in force and how far it holds (a maneuver switches twist).
        let (twist_rate, holds) = match selected {
            Selected::Maneuver { phase } => self
                .maneuver
                .as_ref()
                .expect("maneuver selected")
                .segment_at(phase),
            Selected::Helix { twist, .. } => (twist, f64::INFINITY),
            Selected::None => unreachable!("handled above"),
        };
        insertion = insertion.min(holds);
        if !ws.is_unbounded() {
            // Never command past the truncated length (Section V-D).
            let h = Helix::new(self.radius, twist_rate)?;
            insertion = ws.truncate(
                &tip,
                &h,
                0.0..insertion,
                &self.truncation(),
                &mut report.stats.boxes,
            );
        }
        self.phase = match (selected, &self.maneuver) {
            (Selected::Maneuver { phase }, Some(m)) => Some(m.wrap(phase + insertion)),
            _ => None,
        };
        if insertion <= 0.0 {
            return Ok(self.finish(Termination::Blocked, report, start));
        }
        self.previous = selected;
        self.iterations += 1;
        self.ahead = Some(best.insertion - insertion).filter(|d| *d >= 0.0);
        self.stall.inserted(insertion);
        let command = Command {
            twist_rate,
            insertion,
        };
        if self.estimator.config().is_active() {
            let motion = self.predict(&Pose::identity(), &command);
            self.estimator.commanded(&raw, &command, motion);
        }
        if let Some(l) = &mut self.lag {
            l.commanded(&tip, twist_rate, insertion);
        }
        report.elapsed_s = start.elapsed().as_secs_f64();
        Ok(Step::Insert { command, report })
    }

    /// How proposals are truncated to the workspace: to `ε`, keeping the margin.
    fn truncation(&self) -> Truncation {
        Truncation {
            tolerance: self.config.epsilon,
            margin: self.config.margin,
        }
    }

    /// Ends the trial: clears the carried state and stamps the time.
    fn finish(&mut self, termination: Termination, mut report: StepReport, start: Instant) -> Step {
        self.reset();
        report.elapsed_s = start.elapsed().as_secs_f64();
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

#[cfg(test)]
mod tests {
    use super::*;
    use needlesteer_math::kinematics::advance;

    fn run(config: ControllerConfig, target: Point3<f64>) -> (f64, usize, Termination) {
        let mut c = Controller::new(config).unwrap();
        let mut tip = Pose::identity();
        for i in 0..5000 {
            match c.step(&Estimate { tip, target }).unwrap() {
                Step::Insert { command, .. } => {
                    tip = advance(&tip, 1.0, command.twist_rate, command.insertion)
                }
                Step::Done { termination, .. } => {
                    return (
                        (tip.translation.vector - target.coords).norm(),
                        i,
                        termination,
                    )
                }
            }
        }
        panic!("did not terminate")
    }

    #[test]
    fn reaches_a_point_on_a_proposal_helix() {
        // A target exactly on helix 37: the controller must get within ε of it.
        let cfg = ControllerConfig::default();
        let set = ProposalSet::new(1.0, cfg.max_twist, cfg.helices).unwrap();
        let target = Point3::from(set.helices()[37].position(2.5));
        let (err, _, term) = run(cfg, target);
        assert_eq!(term, Termination::Converged);
        assert!(err < 1e-3, "{err}");
    }

    #[test]
    fn selection_is_the_global_minimum_over_the_proposal_set() {
        // Independent truth: dense sampling of every helix.
        let c = Controller::new(ControllerConfig {
            maneuver: false,
            helices: 15,
            ..Default::default()
        })
        .unwrap();
        for p in [
            Point3::new(0.0, -1.0, 2.0),
            Point3::new(1.0, 0.5, 3.0),
            Point3::new(-0.2, 2.0, 4.0),
        ] {
            let (_, best) = c.select(&Pose::identity(), &p, &mut SearchStats::default());
            let mut dense = p.coords.norm();
            for h in c.proposals().helices() {
                for k in 0..=60_000 {
                    let d = 10.0 * k as f64 / 60_000.0;
                    dense = dense.min((h.position(d) - p.coords).norm());
                }
            }
            assert!(
                best.distance <= dense + 1e-6,
                "{} vs {dense}",
                best.distance
            );
        }
    }

    /// The dense-sampling baseline and branch and bound agree on the best closest
    /// distance (to the polish's precision), since both search every helix's initial
    /// interval; branch and bound is never worse.
    #[test]
    fn dense_baseline_agrees_with_branch_and_bound() {
        let bb = Controller::new(ControllerConfig::default()).unwrap();
        let dense = Controller::new(ControllerConfig {
            dense_samples: Some(1000),
            ..Default::default()
        })
        .unwrap();
        for p in [
            Point3::new(0.0, -1.0, 2.0),
            Point3::new(1.0, 0.5, 3.0),
            Point3::new(-0.2, 2.0, 4.0),
            Point3::new(0.0, -2.5, 1.6),
        ] {
            let (_, a) = bb.select(&Pose::identity(), &p, &mut SearchStats::default());
            let (_, b) = dense.select(&Pose::identity(), &p, &mut SearchStats::default());
            assert!(
                a.distance <= b.distance + 1e-6,
                "{p}: {} vs {}",
                a.distance,
                b.distance
            );
            assert!(
                b.distance - a.distance < 1e-3,
                "{p}: {} vs {}",
                a.distance,
                b.distance
            );
        }
    }

    /// The candidate order is nearest the start first, ties upward, and a candidate list
    /// keeps the order of the whole range.
    #[test]
    fn outward_order_is_nearest_first() {
        let all: Vec<usize> = Outward::all(6, 2).collect();
        assert_eq!(all, [2, 3, 1, 4, 0, 5]);
        let every: Vec<u8> = (0..10).collect();
        for start in 0..10 {
            let whole: Vec<usize> = Outward::all(10, start).collect();
            assert_eq!(whole, Outward::among(&every, start).collect::<Vec<_>>());
            let live: Vec<u8> = every.iter().copied().filter(|i| i % 3 != 1).collect();
            let kept: Vec<usize> = whole.into_iter().filter(|i| i % 3 != 1).collect();
            assert_eq!(kept, Outward::among(&live, start).collect::<Vec<_>>());
        }
    }

    #[test]
    fn maneuver_keeps_its_phase() {
        // A target straight ahead is best reached by the maneuver; while it is executed
        // the commanded twist must alternate sign after each full turn.
        let mut c = Controller::new(ControllerConfig::default()).unwrap();
        let target = Point3::new(0.0, 0.0, 3.0);
        let mut tip = Pose::identity();
        let mut twists = Vec::new();
        for _ in 0..200 {
            match c.step(&Estimate { tip, target }).unwrap() {
                Step::Insert { command, report } => {
                    if matches!(report.selected, Selected::Maneuver { .. }) {
                        twists.push(command.twist_rate);
                    }
                    tip = advance(&tip, 1.0, command.twist_rate, command.insertion);
                }
                Step::Done { .. } => break,
            }
        }
        assert!(twists.iter().any(|t| *t > 0.0) && twists.iter().any(|t| *t < 0.0));
    }

    #[test]
    fn rejects_bad_config_and_estimates() {
        for cfg in [
            ControllerConfig {
                radius: 0.0,
                ..Default::default()
            },
            ControllerConfig {
                refresh: -1.0,
                ..Default::default()
            },
            ControllerConfig {
                epsilon: f64::NAN,
                ..Default::default()
            },
            ControllerConfig {
                helices: 0,
                ..Default::default()
            },
            ControllerConfig {
                max_twist: f64::INFINITY,
                ..Default::default()
            },
        ] {
            assert!(Controller::new(cfg).is_err());
        }
        let mut c = Controller::new(ControllerConfig::default()).unwrap();
        let bad = Estimate {
            tip: Pose::identity(),
            target: Point3::new(f64::NAN, 0.0, 1.0),
        };
        assert!(matches!(
            c.step(&bad),
            Err(ControlError::NonFiniteInput { name: "target", .. })
        ));
    }
}
