//! Command-line overrides of a scenario's controller and estimator, applied to the
//! scenario's text, so the text a result records (and a merge re-reads) is the one that
//! ran.

use crate::ExperimentError;
use needlesteer_control::{ControllerConfig, EstimatorConfig, EstimatorKind};

/// What the command line may change in a scenario (everything optional; `false` and
/// `None` leave the file's value).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Overrides {
    /// Turn twist-lag compensation on (`[controller] lag_compensation = true`).
    pub lag_compensation: bool,
    /// The lag's band rate, degrees per `r` (`[controller] lag_eta_deg_per_r`).
    pub lag_eta_deg_per_r: Option<f64>,
    /// The estimator (`[estimator] kind`).
    pub estimator: Option<EstimatorKind>,
    /// Turn curvature estimation on (`[estimator] curvature = true`).
    pub estimate_curvature: bool,
}

impl Overrides {
    /// Whether anything is overridden.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// The overrides applied to configurations already in memory (a scene, a bench):
    /// the same settings [`Overrides::apply`] writes into a scenario's text.
    pub fn apply_to(&self, controller: &mut ControllerConfig, estimator: &mut EstimatorConfig) {
        controller.lag_compensation |= self.lag_compensation;
        if self.lag_eta_deg_per_r.is_some() {
            controller.lag_eta_deg_per_r = self.lag_eta_deg_per_r;
        }
        if let Some(kind) = self.estimator {
            estimator.kind = kind;
        }
        estimator.curvature |= self.estimate_curvature;
    }

    /// Scenario `text` with the overrides written into it, and its `parameters` line
    /// saying so. Comments are not kept when anything changes.
    pub fn apply(&self, text: &str, source: &str) -> Result<String, ExperimentError> {
        if self.is_empty() {
            return Ok(text.to_string());
        }
        let bad = |message: String| ExperimentError::Scenario {
            origin: source.to_string(),
            line: None,
            message,
        };
        let mut doc: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| bad(e.message().to_string()))?;
        let mut said = Vec::new();
        fn table<'a>(
            doc: &'a mut toml::Table,
            name: &str,
            bad: &dyn Fn(String) -> ExperimentError,
        ) -> Result<&'a mut toml::Table, ExperimentError> {
            doc.entry(name)
                .or_insert_with(|| toml::Value::Table(Default::default()))
                .as_table_mut()
                .ok_or_else(|| bad(format!("[{name}] is not a table")))
        }
        if self.lag_compensation {
            table(&mut doc, "controller", &bad)?.insert("lag_compensation".into(), true.into());
            said.push("lag compensation".to_string());
        }
        if let Some(eta) = self.lag_eta_deg_per_r {
            table(&mut doc, "controller", &bad)?.insert("lag_eta_deg_per_r".into(), eta.into());
            // Scientific notation beyond everyday magnitudes keeps the line short.
            let shown = if eta != 0.0 && !(1e-4..1e15).contains(&eta.abs()) {
                format!("{eta:e}")
            } else {
                format!("{eta}")
            };
            said.push(format!("lag eta {shown} deg/r"));
        }
        if let Some(kind) = self.estimator {
            let name = match kind {
                EstimatorKind::None => "none",
                EstimatorKind::Kalman => "kalman",
            };
            table(&mut doc, "estimator", &bad)?.insert("kind".into(), name.into());
            said.push(format!("estimator {name}"));
        }
        if self.estimate_curvature {
            table(&mut doc, "estimator", &bad)?.insert("curvature".into(), true.into());
            said.push("curvature estimation".to_string());
        }
        let parameters = doc
            .get("parameters")
            .and_then(|v| v.as_str())
            .unwrap_or("")
            .to_string();
        doc.insert(
            "parameters".into(),
            format!("{parameters} (command line: {})", said.join(", ")).into(),
        );
        toml::to_string(&doc).map_err(|e| bad(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scenario;

    #[test]
    fn overrides_reach_the_parsed_scenario() {
        let text = "name = \"t\"\nparameters = \"p\"\n[targets]\npoints = [[0.0, 0.0, 1.0]]\n";
        let o = Overrides {
            lag_compensation: true,
            lag_eta_deg_per_r: Some(6.0),
            estimator: Some(EstimatorKind::Kalman),
            estimate_curvature: true,
        };
        let s = Scenario::parse(&o.apply(text, "t").unwrap(), "t", None).unwrap();
        assert!(s.controller.lag_compensation);
        assert_eq!(s.controller.lag_eta_deg_per_r, Some(6.0));
        assert_eq!(s.file.estimator.kind, EstimatorKind::Kalman);
        assert!(s.file.estimator.curvature);
        assert!(
            s.file.parameters.contains("lag compensation"),
            "{}",
            s.file.parameters
        );
        assert_eq!(Overrides::default().apply(text, "t").unwrap(), text);
        // The in-memory form sets the same values.
        let (mut c, mut e) = (ControllerConfig::default(), EstimatorConfig::default());
        o.apply_to(&mut c, &mut e);
        assert_eq!(c, s.controller);
        assert_eq!(e, s.file.estimator);
    }
}
