//! The controller's parameters (Section VI-A's reference values by default) and how far
//! it inserts per iteration. Lengths are in the unit of `radius` (default `r = 1`);
//! twist rates in rad per that unit.

use crate::ControlError;

/// Most constant-twist helices a controller may propose: each iteration's time and the
/// proposal set's memory grow with the count (the paper uses 100).
pub const MAX_HELICES: usize = 10_000;

/// Largest coordinate, in units of `r`, of any tip position or target the controller
/// accepts (beyond it squared distances lose all precision); the controller works up to
/// it.
pub const MAX_COORDINATE: f64 = 1e12;

/// Largest twist rate `φ_max`, in rad per `r` (`|φ| r`), the controller accepts.
pub const MAX_TWIST: f64 = 1e9;
use needlesteer_math::{non_negative, positive, InvalidValue};

/// How far to insert each iteration (see the module documentation of
/// [`crate::controller`]). Serde form: `"clamp"` or `"full"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum StepPolicy {
    /// Insert `min(refresh, d*)`: never past the predicted closest point (default).
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "clamp"))]
    ClampToClosest,
    /// Always insert the full refresh distance (one reading of the paper).
    #[cfg_attr(feature = "serde", serde(rename = "full"))]
    FullRefresh,
}

/// Controller parameters. Lengths are in the unit of `radius` (default `r = 1`).
///
/// Serde form (a scenario file's `[controller]` table): the field names, with
/// `step_policy` written `step`. Every key is optional; a missing one takes its value
/// from [`ControllerConfig::for_radius`] of the given (or default, 1) `radius`, so the
/// defaults scale with the needle. Each value is range-checked as it is read, so an
/// error points at the offending key.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ControllerConfig {
    /// Curvature radius `r` of the needle model (> 0).
    pub radius: f64,
    /// Maximum twist rate `φ_max`, rad per unit length (paper: `10π rad / r`).
    pub max_twist: f64,
    /// Number of constant-twist helices `n` (paper: 100).
    pub helices: usize,
    /// Refresh distance: insertion per iteration (paper: `2 % r`).
    pub refresh: f64,
    /// Termination threshold `ε` (paper: `0.2 % r`).
    pub epsilon: f64,
    /// Include the alternating-twist maneuver at `φ_max` (Section IV-D).
    pub maneuver: bool,
    /// Branch-and-bound tolerance on the closest distance (default `1e-6 r`).
    pub tolerance: f64,
    /// How far to insert each iteration.
    #[cfg_attr(feature = "serde", serde(rename = "step"))]
    pub step_policy: StepPolicy,
    /// Longest insertion any proposal may predict, or `None` for unbounded.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub horizon: Option<f64>,
    /// The first prediction horizon of each iteration, or `None` to predict to
    /// `horizon` at once. Each iteration searches within `lead`, then `2 lead`,
    /// `4 lead`, … up to `64 r`, then `horizon`, and stops widening at the first horizon
    /// within which a proposal improves on the current distance by more than `ε`. So
    /// short plans win when they exist, and the controller converges only when nothing
    /// improves within the full horizon.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub lead: Option<f64>,
    /// The stall window `W` of [`crate::stall`] (default `2π r`): the insertion after
    /// which an iteration without a new closest approach sends the controller into
    /// recovery, and a second one stops it ([`crate::Termination::Stalled`]).
    pub stall_length: f64,
    /// The stall rule's insertion budget factor `B` (default 6): a trial stops
    /// (stalled) once it has inserted `B (d₀ + stall_length)`, `d₀` the first observed
    /// distance.
    pub stall_budget: f64,
    /// The first prediction horizon in recovery (default `1 r`; widened as `lead` is).
    pub recovery_lead: f64,
    /// In recovery, a horizon `H` is kept only if a proposal within it improves the
    /// distance by more than `max(ε, recovery_progress · min(H, ‖p‖))` (default 0.5):
    /// short plans must make real progress, not creep.
    pub recovery_progress: f64,
    /// The deadline of one step, µs ([`crate::budget`]): once spent, no new proposal
    /// search starts and the best found so far is commanded. `None` (default):
    /// unlimited. Runs with a deadline depend on the machine's speed and are not
    /// bit-reproducible.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub deadline_us: Option<f64>,
    /// The same with a deterministic budget: branch-and-bound nodes per step.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub node_budget: Option<u64>,
    /// Select by dense sampling instead of branch and bound: this many evenly spaced
    /// samples of each helix's initial interval (Section V-B), then the same local
    /// polish and the same twist refinement. The baseline of `bench --compare`; not a
    /// scenario key. `None` (default): branch and bound.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub dense_samples: Option<usize>,
    /// Predict each proposal under twist lag ([`crate::lag`]; an extension of the
    /// paper). Off by default.
    pub lag_compensation: bool,
    /// The twist-lag band rate `η` in degrees per `r`, if known; without it the
    /// controller estimates `η` online. Used only with `lag_compensation`.
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub lag_eta_deg_per_r: Option<f64>,
    /// Refine the selected helix's twist continuously between its neighbours (an
    /// extension of the paper; `false` gives the paper's discrete selection).
    pub refine: bool,
    /// Clearance every admitted proposal keeps from the obstacles (default 0).
    pub margin: f64,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        Self::for_radius(1.0)
    }
}

impl ControllerConfig {
    /// The paper's reference controller (Section VI-A) for a needle of radius `radius`:
    /// `φ_max = 10π / r`, 100 helices, refresh `0.02 r`, `ε = 0.002 r`, maneuver on.
    pub fn for_radius(radius: f64) -> Self {
        Self {
            radius,
            max_twist: 10.0 * std::f64::consts::PI / radius,
            helices: 100,
            refresh: 0.02 * radius,
            epsilon: 0.002 * radius,
            maneuver: true,
            tolerance: 1e-6 * radius,
            step_policy: StepPolicy::ClampToClosest,
            horizon: None,
            lead: None,
            stall_length: 2.0 * std::f64::consts::PI * radius,
            stall_budget: 6.0,
            recovery_lead: radius,
            recovery_progress: 0.5,
            deadline_us: None,
            dense_samples: None,
            node_budget: None,
            lag_compensation: false,
            lag_eta_deg_per_r: None,
            refine: true,
            margin: 0.0,
        }
    }

    /// Checks every value, naming the first bad one.
    pub fn validate(&self) -> Result<(), ControlError> {
        positive("radius", self.radius)?;
        positive("refresh", self.refresh)?;
        positive("epsilon", self.epsilon)?;
        positive("tolerance", self.tolerance)?;
        non_negative("max_twist", self.max_twist)?;
        if self.max_twist * self.radius > MAX_TWIST {
            return Err(ControlError::OutOfRange {
                name: "max_twist",
                value: self.max_twist,
                limit: "MAX_TWIST = 1e9 rad / r",
            });
        }
        helix_count("helices", self.helices)?;
        positive("stall_length", self.stall_length)?;
        positive("recovery_lead", self.recovery_lead)?;
        positive("stall_budget", self.stall_budget)?;
        if !(0.0..=1.0).contains(&self.recovery_progress) {
            return Err(ControlError::OutOfRange {
                name: "recovery_progress",
                value: self.recovery_progress,
                limit: "between 0 and 1",
            });
        }
        if let Some(l) = self.lead {
            positive("lead", l)?;
        }
        if let Some(h) = self.horizon {
            positive("horizon", h)?;
        }
        non_negative("margin", self.margin)?;
        if let Some(d) = self.deadline_us {
            positive("deadline_us", d)?;
            if d > 1e9 {
                return Err(ControlError::OutOfRange {
                    name: "deadline_us",
                    value: d,
                    limit: "at most 1e9 µs",
                });
            }
        }
        if let Some(n) = self.dense_samples {
            if !(1..=1_000_000).contains(&n) {
                return Err(ControlError::OutOfRange {
                    name: "dense_samples",
                    value: n as f64,
                    limit: "1 to 10^6 samples",
                });
            }
        }
        if self.node_budget == Some(0) {
            return Err(ControlError::OutOfRange {
                name: "node_budget",
                value: 0.0,
                limit: "at least 1 node",
            });
        }
        if let Some(eta) = self.lag_eta_deg_per_r {
            non_negative("lag_eta_deg_per_r", eta)?;
        }
        Ok(())
    }
}

/// `n` if it is a valid helix count: 1 to [`MAX_HELICES`].
pub(crate) fn helix_count(name: &'static str, n: usize) -> Result<usize, InvalidValue> {
    if (1..=MAX_HELICES).contains(&n) {
        Ok(n)
    } else {
        Err(InvalidValue {
            name,
            value: n as f64,
            expected: "1 to MAX_HELICES = 10000",
        })
    }
}

#[cfg(feature = "serde")]
mod serde_form {
    //! `Deserialize` for [`ControllerConfig`], by hand because the defaults of the
    //! missing keys depend on the `radius` key.

    use super::{helix_count, ControllerConfig, StepPolicy};
    use needlesteer_math::{non_negative, positive, InvalidValue};
    use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, Visitor};
    use serde::Deserialize;

    const FIELDS: &[&str] = &[
        "radius",
        "max_twist",
        "helices",
        "refresh",
        "epsilon",
        "maneuver",
        "tolerance",
        "step",
        "horizon",
        "lead",
        "stall_length",
        "stall_budget",
        "recovery_lead",
        "recovery_progress",
        "deadline_us",
        "node_budget",
        "lag_compensation",
        "lag_eta_deg_per_r",
        "refine",
        "margin",
    ];

    /// A number read and range-checked in one go, so the error is the value's.
    struct Checked<T>(&'static str, fn(&'static str, T) -> Result<T, InvalidValue>);

    impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for Checked<T> {
        type Value = T;
        fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<T, D::Error> {
            let v = T::deserialize(d)?;
            (self.1)(self.0, v).map_err(de::Error::custom)
        }
    }

    /// A key, checked against [`FIELDS`] as it is read.
    struct Key(usize);

    impl<'de> Deserialize<'de> for Key {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            struct KeyVisitor;
            impl Visitor<'_> for KeyVisitor {
                type Value = Key;
                fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                    f.write_str("a controller key")
                }
                fn visit_str<E: de::Error>(self, v: &str) -> Result<Key, E> {
                    FIELDS
                        .iter()
                        .position(|f| *f == v)
                        .map(Key)
                        .ok_or_else(|| E::unknown_field(v, FIELDS))
                }
            }
            d.deserialize_identifier(KeyVisitor)
        }
    }

    /// One key's value, applied once the defaults are known.
    type Setter = Box<dyn FnOnce(&mut ControllerConfig)>;

    struct ConfigVisitor;

    impl<'de> Visitor<'de> for ConfigVisitor {
        type Value = ControllerConfig;

        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a table of controller parameters")
        }

        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<ControllerConfig, A::Error> {
            // Read everything first: the defaults depend on `radius`, wherever it is.
            let mut radius = None;
            let mut set: Vec<Setter> = Vec::new();
            let mut seen = [false; FIELDS.len()];
            while let Some(Key(k)) = map.next_key()? {
                if std::mem::replace(&mut seen[k], true) {
                    return Err(de::Error::duplicate_field(FIELDS[k]));
                }
                match FIELDS[k] {
                    "radius" => {
                        radius = Some(map.next_value_seed(Checked::<f64>("radius", positive))?)
                    }
                    key => set.push(setter(key, &mut map)?),
                }
            }
            let mut config = ControllerConfig::for_radius(radius.unwrap_or(1.0));
            for f in set {
                f(&mut config);
            }
            // The rules across keys (and the same rules again: one definition of valid).
            config.validate().map_err(de::Error::custom)?;
            Ok(config)
        }
    }

    /// The value of `key` (any key but `radius`), read from `map` and checked, as the
    /// setter that applies it.
    fn setter<'de, A: MapAccess<'de>>(key: &'static str, map: &mut A) -> Result<Setter, A::Error> {
        Ok(match key {
            "max_twist" => checked(map, key, non_negative, |c, v| c.max_twist = v)?,
            "helices" => checked(map, key, helix_count, |c, v| c.helices = v)?,
            "refresh" => checked(map, key, positive, |c, v| c.refresh = v)?,
            "epsilon" => checked(map, key, positive, |c, v| c.epsilon = v)?,
            "tolerance" => checked(map, key, positive, |c, v| c.tolerance = v)?,
            "horizon" => {
                let v: Option<f64> = map.next_value()?;
                if let Some(h) = v {
                    positive("horizon", h).map_err(de::Error::custom)?;
                }
                Box::new(move |c| c.horizon = v)
            }
            "lead" => checked(map, key, positive, |c, v| c.lead = Some(v))?,
            "stall_length" => checked(map, key, positive, |c, v| c.stall_length = v)?,
            "stall_budget" => checked(map, key, positive, |c, v| c.stall_budget = v)?,
            "recovery_lead" => checked(map, key, positive, |c, v| c.recovery_lead = v)?,
            "recovery_progress" => checked(map, key, non_negative, |c, v| c.recovery_progress = v)?,
            "deadline_us" => checked(map, key, positive, |c, v| c.deadline_us = Some(v))?,
            "node_budget" => {
                let v: u64 = map.next_value()?;
                if v == 0 {
                    return Err(de::Error::custom(
                        "invalid node_budget = 0: expected at least 1 node",
                    ));
                }
                Box::new(move |c| c.node_budget = Some(v))
            }
            "lag_compensation" => value(map, |c, v| c.lag_compensation = v)?,
            "lag_eta_deg_per_r" => {
                checked(map, key, non_negative, |c, v| c.lag_eta_deg_per_r = Some(v))?
            }
            "margin" => checked(map, key, non_negative, |c, v| c.margin = v)?,
            "maneuver" => value(map, |c, v| c.maneuver = v)?,
            "refine" => value(map, |c, v| c.refine = v)?,
            _ => value(map, |c, v: StepPolicy| c.step_policy = v)?,
        })
    }

    /// The next value of `map`, range-checked by `check` as the value of `key`, as the
    /// setter `apply`.
    fn checked<'de, T, A>(
        map: &mut A,
        key: &'static str,
        check: fn(&'static str, T) -> Result<T, InvalidValue>,
        apply: fn(&mut ControllerConfig, T),
    ) -> Result<Setter, A::Error>
    where
        T: Deserialize<'de> + 'static,
        A: MapAccess<'de>,
    {
        let v = map.next_value_seed(Checked::<T>(key, check))?;
        Ok(Box::new(move |c| apply(c, v)))
    }

    /// The next value of `map` as the setter `apply`.
    fn value<'de, T, A>(
        map: &mut A,
        apply: fn(&mut ControllerConfig, T),
    ) -> Result<Setter, A::Error>
    where
        T: Deserialize<'de> + 'static,
        A: MapAccess<'de>,
    {
        let v: T = map.next_value()?;
        Ok(Box::new(move |c| apply(c, v)))
    }

    impl<'de> Deserialize<'de> for ControllerConfig {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            d.deserialize_struct("ControllerConfig", FIELDS, ConfigVisitor)
        }
    }
}
