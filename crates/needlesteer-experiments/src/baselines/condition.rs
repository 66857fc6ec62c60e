//! The conditions of the comparison: rigid-tissue scenarios and FEM scenes.

use crate::paper::{TABLE1, TABLE2};
use crate::{ExperimentError, Scenario};
use needlesteer_control::workspace::fixtures::bench_obstacles;
use serde::{Deserialize, Serialize};

/// A condition of the comparison. Its serde form is [`Condition::name`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Condition {
    /// Region R, no perturbation (`table1-reference.toml`).
    #[serde(rename = "unperturbed")]
    Unperturbed,
    /// Target noise σ = 2 % r.
    #[serde(rename = "target-noise-2")]
    TargetNoise2,
    /// Target noise σ = 4 % r.
    #[serde(rename = "target-noise-4")]
    TargetNoise4,
    /// Needle pose noise.
    #[serde(rename = "pose-noise")]
    PoseNoise,
    /// Needle deflections.
    #[serde(rename = "deflections")]
    Deflections,
    /// True curvature radius 0.8 r.
    #[serde(rename = "curvature-0.8")]
    Curvature08,
    /// True curvature radius 1.2 r.
    #[serde(rename = "curvature-1.2")]
    Curvature12,
    /// Twist lag, η = 6°/r.
    #[serde(rename = "twist-lag")]
    TwistLag,
    /// The box `[−3r, 3r]² × [0, 6r]` with the 10 spheres of radius `0.3 r` of
    /// `bench --suite obstacles`.
    #[serde(rename = "obstacles")]
    Obstacles,
    /// The FEM scene of Figure 8.
    #[serde(rename = "fig8")]
    Fig8,
    /// The FEM scene of Figure 1.
    #[serde(rename = "fig1")]
    Fig1,
    /// The Figure 8 scene imaged with noise.
    #[serde(rename = "fig8-imaging")]
    Fig8Imaging,
    /// The Figure 8 scene under ultrasound (noisy position and heading, roll unseen).
    #[serde(rename = "fig8-ultrasound")]
    Fig8Ultrasound,
    /// The Figure 8 scene with shaft torsion (roll unseen).
    #[serde(rename = "fig8-torsion")]
    Fig8Torsion,
}

impl Condition {
    /// Every condition, in the table's order: rigid, then deformable.
    pub const ALL: [Self; 14] = [
        Self::Unperturbed,
        Self::TargetNoise2,
        Self::TargetNoise4,
        Self::PoseNoise,
        Self::Deflections,
        Self::Curvature08,
        Self::Curvature12,
        Self::TwistLag,
        Self::Obstacles,
        Self::Fig8,
        Self::Fig1,
        Self::Fig8Imaging,
        Self::Fig8Ultrasound,
        Self::Fig8Torsion,
    ];

    /// The condition's name in files: `"unperturbed"`, `"target-noise-2"`,
    /// `"target-noise-4"`, `"pose-noise"`, `"deflections"`, `"curvature-0.8"`,
    /// `"curvature-1.2"`, `"twist-lag"`, `"obstacles"`, `"fig8"`, `"fig1"`,
    /// `"fig8-imaging"`, `"fig8-ultrasound"`, `"fig8-torsion"`.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Unperturbed => "unperturbed",
            Self::TargetNoise2 => "target-noise-2",
            Self::TargetNoise4 => "target-noise-4",
            Self::PoseNoise => "pose-noise",
            Self::Deflections => "deflections",
            Self::Curvature08 => "curvature-0.8",
            Self::Curvature12 => "curvature-1.2",
            Self::TwistLag => "twist-lag",
            Self::Obstacles => "obstacles",
            Self::Fig8 => "fig8",
            Self::Fig1 => "fig1",
            Self::Fig8Imaging => "fig8-imaging",
            Self::Fig8Ultrasound => "fig8-ultrasound",
            Self::Fig8Torsion => "fig8-torsion",
        }
    }

    /// The scenario file of a rigid condition; `None` for the FEM scenes.
    fn scenario_file(&self) -> Option<&'static str> {
        Some(match self {
            Self::Unperturbed | Self::Obstacles => "table1-reference.toml",
            Self::TargetNoise2 => "table2-target-noise-2.toml",
            Self::TargetNoise4 => "table2-target-noise-4.toml",
            Self::PoseNoise => "table2-pose-noise.toml",
            Self::Deflections => "table2-deflections.toml",
            Self::Curvature08 => "table2-curvature-08.toml",
            Self::Curvature12 => "table2-curvature-12.toml",
            Self::TwistLag => "table2-twist-lag.toml",
            Self::Fig8
            | Self::Fig1
            | Self::Fig8Imaging
            | Self::Fig8Ultrasound
            | Self::Fig8Torsion => return None,
        })
    }

    /// Whether this is a deformable-tissue (FEM) condition.
    pub fn is_tissue(&self) -> bool {
        self.scenario_file().is_none()
    }

    /// The condition's scenario on an `n × n` grid over region R (seed `seed`, or the
    /// file's), with the obstacle suite for [`Condition::Obstacles`] and the targets
    /// inside an obstacle dropped.
    pub(super) fn scenario(
        &self,
        n: usize,
        seed: Option<u64>,
    ) -> Result<Option<Scenario>, ExperimentError> {
        let Some(file) = self.scenario_file() else {
            return Ok(None);
        };
        let text = TABLE1
            .iter()
            .chain(TABLE2)
            .find(|(f, _)| *f == file)
            .map(|(_, t)| *t)
            .expect("every rigid condition names a scenario file of Tables I and II");
        let mut s = Scenario::parse(text, &format!("scenarios/{file}"), Some(n))?;
        if let Some(seed) = seed {
            s.file.seed = seed;
        }
        if *self == Self::Obstacles {
            s.workspace = bench_obstacles(s.controller.radius);
            let ws = &s.workspace;
            s.targets.retain(|t| ws.admits(t));
            s.grid = None;
        }
        Ok(Some(s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baselines::ControllerKind;

    #[test]
    fn names_are_the_serde_forms() {
        for c in ControllerKind::ALL {
            assert_eq!(serde_json::to_value(c).unwrap(), c.name());
        }
        for c in Condition::ALL {
            assert_eq!(serde_json::to_value(c).unwrap(), c.name());
        }
    }

    /// The obstacle condition keeps only targets outside every sphere, and every rigid
    /// condition parses at the grid asked for.
    #[test]
    fn conditions_build_their_scenarios() {
        for c in Condition::ALL {
            match c.scenario(4, Some(7)).unwrap() {
                Some(s) => {
                    assert_eq!(s.file.seed, 7);
                    if c != Condition::Obstacles {
                        assert_eq!(s.targets.len(), 16, "{c:?}");
                    }
                }
                None => assert!(c.is_tissue()),
            }
        }
        // On a 20 x 20 grid some targets of region R lie inside a sphere.
        let s = Condition::Obstacles.scenario(20, None).unwrap().unwrap();
        assert!(s.targets.len() < 400);
        assert!(s.targets.iter().all(|t| s.workspace.admits(t)));
    }
}
