//! Twist-lag compensation (an extension of the paper, after Reed et al., its
//! reference \[21\]): the controller tracks the slack between the base angle it commanded
//! and the tip roll it sees, and predicts each proposal as the motion that actually
//! follows (see [`needlesteer_math::twist_lag`]): a planar arc while the slack is taken
//! up, then a helix at the base rate less the band rate `η`.
//!
//! * **Base angle** `θ_b`: the sum of the commanded `φ Δ`.
//! * **Slack** for prediction: the best candidate's model state (below), run on the
//!   commanded twists; the imaged slack is kept for inspection.
//! * **Tip roll** `θ̂_t`: the sum of the imaged roll increments, each the `z` component
//!   of the rotation vector of `R_prevᵀ R_now` (exact for a constant-twist step, whose
//!   body rotation is `Δ · (1/r, 0, ψ)`). The sum telescopes, so imaging noise on the
//!   roll does not accumulate.
//! * **Band rate** `η`: given by the user, or estimated online by a bank of models:
//!   candidates `η_k = k · 0.5°/r` for `k = 0 … 120` (up to [`MAX_ETA_DEG_PER_R`]), each
//!   run open loop on the commanded twists, each scoring the squared difference between
//!   the roll it predicts and the roll imaged. The estimate is the best-scoring candidate
//!   (the smallest among ties: while every command was slow enough to leave the tip
//!   frozen, all large enough `η` explain it equally). Every command is evidence, small
//!   twists included: once the tip stays frozen, `η = 0` no longer explains the images.
//!
//! Angles in radians, lengths in the controller's unit.

use needlesteer_math::{LagState, Pose};

/// Largest band rate the online estimate considers, degrees per `r`; a stronger lag is
/// estimated as this.
pub const MAX_ETA_DEG_PER_R: f64 = 60.0;
/// Spacing of the estimate's candidates, degrees per `r`.
const ETA_STEP_DEG_PER_R: f64 = 0.5;

/// The slack tracker and band-rate estimator of one trial.
#[derive(Debug, Clone, PartialEq)]
pub struct LagTracker {
    radius: f64,
    given: Option<f64>,
    base: f64,
    tip: f64,
    inserted: f64,
    last: Option<Last>,
    /// Candidate band rates (rad per length unit), their open-loop states and scores.
    candidates: Vec<Candidate>,
    /// Index of the best-scoring candidate (the smallest among ties).
    best: usize,
}

/// The command in flight and the orientation it started from.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Last {
    orientation: nalgebra::UnitQuaternion<f64>,
    twist_rate: f64,
    insertion: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Candidate {
    eta: f64,
    state: LagState,
    score: f64,
}

impl LagTracker {
    /// A tracker for a needle of curvature radius `radius`, with band rate `eta` (rad per
    /// length unit) if known.
    pub fn new(radius: f64, eta: Option<f64>) -> Self {
        let etas: Vec<f64> = match eta {
            Some(e) => vec![e],
            None => {
                let n = (MAX_ETA_DEG_PER_R / ETA_STEP_DEG_PER_R).round() as usize;
                (0..=n)
                    .map(|k| (k as f64 * ETA_STEP_DEG_PER_R).to_radians() / radius)
                    .collect()
            }
        };
        Self {
            radius,
            given: eta,
            base: 0.0,
            tip: 0.0,
            inserted: 0.0,
            last: None,
            candidates: etas
                .into_iter()
                .map(|eta| Candidate {
                    eta,
                    state: LagState::default(),
                    score: 0.0,
                })
                .collect(),
            best: 0,
        }
    }

    /// Forgets the trial (in place: the candidates' storage is kept).
    pub fn reset(&mut self) {
        self.base = 0.0;
        self.tip = 0.0;
        self.inserted = 0.0;
        self.last = None;
        self.best = 0;
        for c in &mut self.candidates {
            c.state = LagState::default();
            c.score = 0.0;
        }
    }

    /// Takes the imaged tip pose of this iteration: runs the candidates over the command
    /// since the last one, and scores each on the roll it predicted against the roll
    /// imaged.
    pub fn observe(&mut self, tip: &Pose) {
        let Some(last) = self.last.take() else {
            return;
        };
        let roll = (last.orientation.inverse() * tip.rotation).scaled_axis().z;
        self.tip += roll;
        self.base += last.twist_rate * last.insertion;
        self.inserted += last.insertion;
        for c in &mut self.candidates {
            let (next, predicted) = c.state.advance(c.eta, last.twist_rate, last.insertion);
            c.state = next;
            c.score += (roll - predicted).powi(2);
        }
        let min = self
            .candidates
            .iter()
            .map(|c| c.score)
            .fold(f64::INFINITY, f64::min);
        let tie = min * (1.0 + 1e-9) + 1e-15;
        self.best = self
            .candidates
            .iter()
            .position(|c| c.score <= tie)
            .unwrap_or(0);
    }

    /// Records the command about to run from the imaged pose `tip` (taken into account at
    /// the next [`LagTracker::observe`]).
    pub fn commanded(&mut self, tip: &Pose, twist_rate: f64, insertion: f64) {
        self.last = Some(Last {
            orientation: tip.rotation,
            twist_rate,
            insertion,
        });
    }

    fn best(&self) -> &Candidate {
        &self.candidates[self.best]
    }

    /// The band rate `η` in use: the given one, else the estimate (0 until the images
    /// rule it out), rad per length unit.
    pub fn eta(&self) -> f64 {
        self.best().eta
    }

    /// The lag state the controller predicts from: that of the best candidate, whose
    /// slack is its model run on the commanded twists (exact when its `η` is the
    /// tissue's; the imaged slack `θ_b − θ̂_t` carries the imaging noise).
    pub fn state(&self) -> LagState {
        self.best().state
    }

    /// The imaged slack `θ_b − θ̂_t`, radians.
    pub fn imaged_slack(&self) -> f64 {
        self.base - self.tip
    }
}
