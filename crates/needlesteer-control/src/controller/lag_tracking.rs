//! The predictions under compensated twist lag ([`crate::lag`]): each proposal is the
//! motion that actually follows its command, a frozen (untwisted) arc while the slack is
//! taken up, then the helix at the tip's twist rate.

use super::search::{Query, Search};
use super::Controller;
use crate::step::Command;
use crate::LagTracker;
use nalgebra::{Point3, Quaternion, Translation3, UnitQuaternion, Vector3};
use needlesteer_math::kinematics::advance;
use needlesteer_math::{circle_closest, ClosestPoint, Helix, HelixQuery, LagState, Pose};

/// What every proposal's lagged prediction shares within one iteration: the lag state,
/// the band rate and the untwisted circle's closest point.
#[derive(Debug, Clone, Copy)]
pub(super) struct LagFrame {
    state: LagState,
    eta: f64,
    circle: ClosestPoint,
}

/// The end of a frozen arc of length `arc` (tip frame): the circle point there and the
/// frame, a rotation about the tip `x` axis by `arc / r`, from the half-angle's sine and
/// cosine.
struct ArcEnd {
    arc: f64,
    sh: f64,
    ch: f64,
    sa: f64,
    ca: f64,
}

impl ArcEnd {
    /// The end of the arc of length `arc` on the circle of radius `r`.
    fn new(r: f64, arc: f64) -> Self {
        let (sh, ch) = (0.5 * arc / r).sin_cos();
        let (sa, ca) = (2.0 * sh * ch, ch * ch - sh * sh);
        Self {
            arc,
            sh,
            ch,
            sa,
            ca,
        }
    }

    /// The arc's end point, tip frame.
    fn position(&self, r: f64) -> Vector3<f64> {
        Vector3::new(0.0, -r + r * self.ca, r * self.sa)
    }

    /// The frame at the arc's end, relative to the tip.
    fn pose(&self, r: f64) -> Pose {
        Pose::from_parts(
            Translation3::new(0.0, -r + r * self.ca, r * self.sa),
            UnitQuaternion::from_quaternion(Quaternion::new(self.ch, self.sh, 0.0, 0.0)),
        )
    }
}

impl Controller {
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
    pub(super) fn lag_frame(&self, p: &Point3<f64>) -> Option<LagFrame> {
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
}

impl LagFrame {
    /// A local minimum of the distance from the target of `query` along the lagged
    /// proposal with base rate `h.twist()` (curvature radius `r`), by Newton iterations
    /// from insertion `d_start`.
    pub(super) fn local_min(&self, r: f64, h: &Helix, query: &Query, d_start: f64) -> ClosestPoint {
        let (p, horizon) = (&query.p, query.horizon);
        let m = self.state.motion(self.eta, h.twist());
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
}

impl Search<'_> {
    /// The closest point of the lagged proposal with base twist rate `h.twist()`: the
    /// frozen arc, then the helix that follows it. Makes it the best and returns `true`
    /// only if it beats the best by more than the tolerance.
    pub(super) fn lagged(&mut self, h: &Helix, lag: &LagFrame) -> bool {
        let r = self.controller().radius;
        let horizon = self.query().horizon;
        let m = lag.state.motion(lag.eta, h.twist());
        let end = ArcEnd::new(r, m.frozen.min(horizon));
        let (mut found, admitted) = if end.arc > 0.0 {
            match self.frozen_arc(lag, &end) {
                Some(arc) => arc,
                None => return false,
            }
        } else {
            (false, end.arc)
        };
        if end.arc < horizon && admitted >= end.arc {
            let Ok(h1) = Helix::new(r, m.tip_twist) else {
                return found;
            };
            found |= self.following_helix(&h1, &end);
        }
        found
    }

    /// The frozen arc's closest point, ending at `end`: whether it is the new best and
    /// the length of the arc the workspace admits (`None` if no untwisted helix exists).
    fn frozen_arc(&mut self, lag: &LagFrame, end: &ArcEnd) -> Option<(bool, f64)> {
        let c = self.controller();
        let (r, arc) = (c.radius, end.arc);
        if !c.workspace.is_unbounded() {
            let h0 = Helix::new(r, 0.0).ok()?;
            let found = self.plain(&h0, arc);
            let tip = self.query().tip;
            let admitted = c.workspace.truncate(
                &tip,
                &h0,
                0.0..arc,
                &c.truncation(),
                &mut self.stats().boxes,
            );
            return Some((found, admitted));
        }
        // The untwisted arc is a circle: its closest point is in closed form, the
        // circle's minimum if the arc reaches it, else an end.
        self.stats().searched += 1;
        let closest = if lag.circle.insertion <= arc {
            lag.circle
        } else {
            let p = self.query().p;
            let (d0, d1) = (p.coords.norm(), (end.position(r) - p.coords).norm());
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
        let found = closest.distance < self.best().distance - c.config.tolerance;
        Some((found && self.improve(closest), arc))
    }

    /// The closest point of helix `h1`, which follows the frozen arc ending at `end`;
    /// makes it the best and returns `true` only if it beats the best by more than the
    /// tolerance.
    fn following_helix(&mut self, h1: &Helix, end: &ArcEnd) -> bool {
        let c = self.controller();
        let (r, arc, query) = (c.radius, end.arc, *self.query());
        let start = end.pose(r);
        let segment = Query {
            tip: if c.workspace.is_unbounded() {
                query.tip
            } else {
                query.tip * start
            },
            p: start.inverse_transform_point(&query.p),
            horizon: query.horizon - arc,
        };
        let best = *self.best();
        let from = ClosestPoint {
            distance: best.distance,
            insertion: (best.insertion - arc).max(0.0),
        };
        let mut search = self.segment(segment, from);
        if !search.plain(h1, segment.horizon) {
            return false;
        }
        let c = *search.best();
        self.improve(ClosestPoint {
            distance: c.distance,
            insertion: c.insertion + arc,
        })
    }
}
