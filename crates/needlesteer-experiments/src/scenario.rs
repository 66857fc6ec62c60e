//! Scenario files: a user's own study, in TOML.
//!
//! A scenario holds the needle, the controller, the workspace and obstacles, the targets
//! (a list, or a grid of cell centres over a plane), the perturbations, the seed and the
//! outputs. Lengths are in units of the curvature radius `r` (`needle.radius`, default
//! 1); twist rates in rad per length unit; angles in degrees. The paper's experiments
//! ship as scenario files under `scenarios/`, and the built-in experiments parse those
//! same files.
//!
//! ```toml
//! name = "Target noise"
//! parameters = "sigma = 2 % r"
//! seed = 2009
//! paper = { mean_pct_r = 2.8, std_pct_r = 1.5 }   # optional, for reports
//!
//! [needle]
//! radius = 1.0          # r, the model's curvature radius
//! true_radius = 1.0     # the simulated tissue's (curvature-error studies)
//!
//! [controller]          # every key optional; defaults are the paper's reference
//! max_twist = 31.4159   # rad per length unit (default 10 pi / r)
//! helices = 100
//! refresh = 0.02
//! epsilon = 0.002
//! maneuver = true
//! refine = true         # false: the paper's discrete selection
//! step = "clamp"        # or "full": always the full refresh
//! margin = 0.0          # clearance kept from obstacles
//!
//! [workspace]           # optional: all of R^3 without it
//! box = [-3.0, 3.0, -3.0, 3.0, 0.0, 6.0]   # xmin, xmax, ymin, ymax, zmin, zmax
//! obstacles = [ { sphere = [0.0, 0.0, 2.0, 0.4] },
//!               { box = [1.0, 2.0, -1.0, 1.0, 1.0, 2.0] },
//!               { capsule = [-1.0, 1.0, 3.0, 1.0, 1.0, 3.0, 0.2] } ]
//!
//! [targets]             # either a grid of cell centres on a plane ...
//! grid = { x = 0.0, y = [-3.0, 3.0], z = [1.5, 6.0], n = [50, 50] }
//! # ... or points = [[0.0, -1.0, 3.0], [0.5, 1.0, 4.0]]
//!
//! [perturbations]       # every key optional
//! target_noise = 0.02
//! pose_noise = { position = 0.04, orientation_deg = 2.0 }
//! deflection = { position = 0.4, orientation_deg = 25.0 }   # per r inserted
//! twist_lag_deg_per_r = 6.0
//!
//! [output]
//! heatmap = true        # a PNG heat map for grid targets
//! ```

use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::{ControllerConfig, StepPolicy, Workspace};
use needlesteer_sim::{
    Deflection, DeflectionScaling, Perturbations, PoseNoise, TargetNoise, TwistLag,
};
use serde::{Deserialize, Serialize};

/// The parsed file, exactly as written.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Name of the study (a table row's name).
    pub name: String,
    /// A short description of the parameters (a table row's parameters).
    #[serde(default)]
    pub parameters: String,
    /// Master seed: trial `i` draws from `trial_rng(seed, i)`.
    #[serde(default)]
    pub seed: u64,
    /// The paper's result for this row, if any.
    #[serde(default)]
    pub paper: Option<PaperValue>,
    /// A note for reports (e.g. why a row differs from the paper).
    #[serde(default)]
    pub note: Option<String>,
    /// The needle.
    #[serde(default)]
    pub needle: NeedleSection,
    /// The controller.
    #[serde(default)]
    pub controller: ControllerSection,
    /// The workspace.
    #[serde(default)]
    pub workspace: Option<WorkspaceSection>,
    /// The targets.
    pub targets: TargetsSection,
    /// The perturbations.
    #[serde(default)]
    pub perturbations: PerturbationsSection,
    /// The outputs.
    #[serde(default)]
    pub output: OutputSection,
}

/// A paper value: mean and standard deviation of the final error, % r.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PaperValue {
    /// Mean, % r.
    pub mean_pct_r: f64,
    /// Standard deviation, % r.
    pub std_pct_r: f64,
}

/// `[needle]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct NeedleSection {
    /// Model curvature radius `r` (> 0).
    #[serde(default = "one")]
    pub radius: f64,
    /// True curvature radius of the simulated tissue (default: `radius`).
    #[serde(default)]
    pub true_radius: Option<f64>,
}

fn one() -> f64 {
    1.0
}

impl Default for NeedleSection {
    fn default() -> Self {
        Self {
            radius: 1.0,
            true_radius: None,
        }
    }
}

/// `[controller]`; every key defaults to the paper's reference controller.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerSection {
    /// `φ_max`, rad per length unit.
    pub max_twist: Option<f64>,
    /// Number of helices.
    pub helices: Option<usize>,
    /// Refresh distance.
    pub refresh: Option<f64>,
    /// Termination threshold ε.
    pub epsilon: Option<f64>,
    /// Alternating-twist maneuver on/off.
    pub maneuver: Option<bool>,
    /// Continuous twist refinement on/off.
    pub refine: Option<bool>,
    /// `"clamp"` (default) or `"full"`.
    pub step: Option<String>,
    /// Clearance kept from obstacles.
    pub margin: Option<f64>,
}

/// `[workspace]`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSection {
    /// `[xmin, xmax, ymin, ymax, zmin, zmax]`.
    #[serde(rename = "box")]
    pub bounds: Option<[f64; 6]>,
    /// Obstacles.
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
}

/// One obstacle.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields, rename_all = "lowercase")]
pub enum ObstacleSpec {
    /// `[x, y, z, radius]`.
    Sphere([f64; 4]),
    /// `[xmin, xmax, ymin, ymax, zmin, zmax]`.
    Box([f64; 6]),
    /// `[x1, y1, z1, x2, y2, z2, radius]`.
    Capsule([f64; 7]),
}

/// `[targets]`: exactly one of `grid` and `points`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TargetsSection {
    /// A grid of cell centres on an axis-aligned plane.
    pub grid: Option<GridSpec>,
    /// Explicit targets.
    pub points: Option<Vec<[f64; 3]>>,
}

/// One coordinate of a grid: a fixed value (the plane) or a range.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(untagged)]
pub enum Axis {
    /// The plane's coordinate.
    Fixed(f64),
    /// `[min, max]`, divided into cells.
    Range([f64; 2]),
}

/// A grid of cell centres: one of `x`, `y`, `z` fixed, the other two ranges, with
/// `n = [cells along the first range, cells along the second]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GridSpec {
    /// x: fixed or range.
    pub x: Axis,
    /// y: fixed or range.
    pub y: Axis,
    /// z: fixed or range.
    pub z: Axis,
    /// Cells along the two ranged axes, in x, y, z order.
    pub n: [usize; 2],
}

/// `[perturbations]`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PerturbationsSection {
    /// Target noise σ, length units.
    pub target_noise: Option<f64>,
    /// Needle pose noise.
    pub pose_noise: Option<NoiseSpec>,
    /// Wiener-process deflections, per `r` inserted.
    pub deflection: Option<NoiseSpec>,
    /// Twist lag η, degrees per `r`.
    pub twist_lag_deg_per_r: Option<f64>,
}

/// Position (length units) and orientation (degrees) standard deviations.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseSpec {
    /// σp.
    pub position: f64,
    /// σo, degrees.
    pub orientation_deg: f64,
    /// Deflections only: `"wiener"` (default, σ·sqrt(ds/r)) or `"linear"` (σ·Δ/r once
    /// per refresh of length Δ).
    #[serde(default)]
    pub scaling: Option<String>,
}

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSection {
    /// Draw a heat map of a grid's final errors.
    #[serde(default)]
    pub heatmap: bool,
}

/// A validated scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file it came from.
    pub file: ScenarioFile,
    /// Controller configuration.
    pub controller: ControllerConfig,
    /// Workspace (shared by controller and simulator).
    pub workspace: Workspace,
    /// Perturbations.
    pub perturbations: Perturbations,
    /// True curvature radius of the tissue.
    pub true_radius: f64,
    /// Targets, in trial-index order.
    pub targets: Vec<Point3<f64>>,
    /// Grid shape `(n_first, n_second)` if the targets are a grid.
    pub grid: Option<(usize, usize)>,
}

/// One-line error for a TOML problem, with the line number from the span.
pub(crate) fn toml_error(source: &str, text: &str, e: toml::de::Error) -> ExperimentError {
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
    ExperimentError::Scenario {
        origin: source.to_string(),
        line,
        message: e.message().replace('\n', " "),
    }
}

/// The line (1-based) where dotted `key` is written in `text`: the line of its first
/// component under the section header (or at the top level), falling back to the
/// section header itself. `None` if the key is not written (a default was used).
pub fn key_line(text: &str, key: &str) -> Option<usize> {
    let key = key.split('[').next().unwrap_or(key);
    let parts: Vec<&str> = key.split('.').collect();
    let mut section = "";
    let mut header_line = None;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(h) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = h.trim_matches(|c| c == '[' || c == ']').trim();
            if section == parts[0] && header_line.is_none() {
                header_line = Some(i + 1);
            }
            continue;
        }
        let name = line.split('=').next().unwrap_or("").trim();
        let (want_section, want_key) = if parts.len() == 1 {
            ("", parts[0])
        } else {
            (parts[0], parts[1])
        };
        if section == want_section && name == want_key {
            return Some(i + 1);
        }
    }
    header_line
}

fn invalid(source: &str, text: &str, key: &str, message: String) -> ExperimentError {
    ExperimentError::Scenario {
        origin: source.to_string(),
        line: key_line(text, key),
        message: format!("{key}: {message}"),
    }
}

impl Scenario {
    /// Parses and validates scenario `text`; `source` names it in errors (a path).
    /// `grid_override` replaces a grid's cell counts by `n × n`.
    pub fn parse(
        text: &str,
        source: &str,
        grid_override: Option<usize>,
    ) -> Result<Self, ExperimentError> {
        let file: ScenarioFile = toml::from_str(text).map_err(|e| toml_error(source, text, e))?;
        Self::validate(file, source, text, grid_override)
    }

    /// Validates a parsed file; `text` is its source, for line numbers in errors.
    fn validate(
        file: ScenarioFile,
        source: &str,
        text: &str,
        grid_override: Option<usize>,
    ) -> Result<Self, ExperimentError> {
        let bad = |key: &str, m: String| invalid(source, text, key, m);
        let r = file.needle.radius;
        if !(r.is_finite() && r > 0.0) {
            return Err(bad(
                "needle.radius",
                format!("expected a number > 0, got {r}"),
            ));
        }
        let true_radius = file.needle.true_radius.unwrap_or(r);
        if !(true_radius.is_finite() && true_radius > 0.0) {
            return Err(bad(
                "needle.true_radius",
                format!("expected a number > 0, got {true_radius}"),
            ));
        }
        let c = &file.controller;
        let mut cfg = ControllerConfig::for_radius(r);
        if let Some(v) = c.max_twist {
            cfg.max_twist = v;
        }
        if let Some(v) = c.helices {
            cfg.helices = v;
        }
        if let Some(v) = c.refresh {
            cfg.refresh = v;
        }
        if let Some(v) = c.epsilon {
            cfg.epsilon = v;
        }
        if let Some(v) = c.maneuver {
            cfg.maneuver = v;
        }
        if let Some(v) = c.refine {
            cfg.refine = v;
        }
        if let Some(v) = c.margin {
            cfg.margin = v;
        }
        cfg.step_policy = match c.step.as_deref() {
            None | Some("clamp") => StepPolicy::ClampToClosest,
            Some("full") => StepPolicy::FullRefresh,
            Some(other) => {
                return Err(bad(
                    "controller.step",
                    format!("expected \"clamp\" or \"full\", got \"{other}\""),
                ))
            }
        };
        cfg.validate()
            .map_err(|e| bad("controller", e.to_string()))?;

        let mut ws = Workspace::unbounded();
        if let Some(w) = &file.workspace {
            if let Some(b) = w.bounds {
                ws = Workspace::boxed(Point3::new(b[0], b[2], b[4]), Point3::new(b[1], b[3], b[5]))
                    .map_err(|e| bad("workspace.box", e.to_string()))?;
            }
            for (i, o) in w.obstacles.iter().enumerate() {
                let key = format!("workspace.obstacles[{i}]");
                ws = match o {
                    ObstacleSpec::Sphere(v) => ws.with_sphere(Point3::new(v[0], v[1], v[2]), v[3]),
                    ObstacleSpec::Box(v) => {
                        ws.with_box(Point3::new(v[0], v[2], v[4]), Point3::new(v[1], v[3], v[5]))
                    }
                    ObstacleSpec::Capsule(v) => ws.with_capsule(
                        Point3::new(v[0], v[1], v[2]),
                        Point3::new(v[3], v[4], v[5]),
                        v[6],
                    ),
                }
                .map_err(|e| bad(&key, e.to_string()))?;
            }
            if !ws.admits(&Point3::origin()) {
                return Err(bad(
                    "workspace",
                    "the start pose (the origin) is outside the workspace or inside an obstacle"
                        .into(),
                ));
            }
        }

        let p = &file.perturbations;
        let nonneg = |key: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err(bad(key, format!("expected a number >= 0, got {v}")))
            }
        };
        let perturbations = Perturbations {
            target_noise: p
                .target_noise
                .map(|s| nonneg("perturbations.target_noise", s).map(|sigma| TargetNoise { sigma }))
                .transpose()?,
            pose_noise: p
                .pose_noise
                .as_ref()
                .map(|n| {
                    if n.scaling.is_some() {
                        return Err(bad(
                            "perturbations.pose_noise.scaling",
                            "only deflections have a scaling".into(),
                        ));
                    }
                    Ok::<_, ExperimentError>(PoseNoise {
                        position: nonneg("perturbations.pose_noise.position", n.position)?,
                        orientation: nonneg(
                            "perturbations.pose_noise.orientation_deg",
                            n.orientation_deg,
                        )?
                        .to_radians(),
                    })
                })
                .transpose()?,
            deflection: p
                .deflection
                .as_ref()
                .map(|n| {
                    let scaling = match n.scaling.as_deref() {
                        None | Some("wiener") => DeflectionScaling::Wiener,
                        Some("linear") => DeflectionScaling::PerRefreshLinear,
                        Some(o) => {
                            return Err(bad(
                                "perturbations.deflection.scaling",
                                format!("expected \"wiener\" or \"linear\", got \"{o}\""),
                            ))
                        }
                    };
                    Ok::<_, ExperimentError>(Deflection {
                        scaling,
                        position: nonneg("perturbations.deflection.position", n.position)?,
                        orientation: nonneg(
                            "perturbations.deflection.orientation_deg",
                            n.orientation_deg,
                        )?
                        .to_radians(),
                        unit: r,
                    })
                })
                .transpose()?,
            twist_lag: p
                .twist_lag_deg_per_r
                .map(|e| {
                    nonneg("perturbations.twist_lag_deg_per_r", e).map(|e| TwistLag {
                        eta: e.to_radians() / r,
                    })
                })
                .transpose()?,
        };

        let t = &file.targets;
        let (targets, grid) = match (&t.grid, &t.points) {
            (Some(g), None) => {
                let (pts, shape) =
                    grid_targets(g, grid_override).map_err(|m| bad("targets.grid", m))?;
                (pts, Some(shape))
            }
            (None, Some(points)) => {
                if points.is_empty() {
                    return Err(bad("targets.points", "expected at least one point".into()));
                }
                let pts: Vec<Point3<f64>> = points
                    .iter()
                    .map(|p| Point3::new(p[0], p[1], p[2]))
                    .collect();
                if let Some(p) = pts.iter().find(|p| p.iter().any(|v| !v.is_finite())) {
                    return Err(bad("targets.points", format!("non-finite point {p}")));
                }
                (pts, None)
            }
            _ => {
                return Err(bad(
                    "targets",
                    "expected exactly one of `grid` and `points`".into(),
                ))
            }
        };
        Ok(Self {
            file,
            controller: cfg,
            workspace: ws,
            perturbations,
            true_radius,
            targets,
            grid,
        })
    }
}

/// Grid targets and their shape.
type GridTargets = (Vec<Point3<f64>>, (usize, usize));

/// Cell centres of a grid, ordered by the first ranged axis, then the second.
fn grid_targets(g: &GridSpec, grid_override: Option<usize>) -> Result<GridTargets, String> {
    let axes = [g.x, g.y, g.z];
    let ranged: Vec<(usize, [f64; 2])> = axes
        .iter()
        .enumerate()
        .filter_map(|(i, a)| match a {
            Axis::Range(r) => Some((i, *r)),
            Axis::Fixed(_) => None,
        })
        .collect();
    if ranged.len() != 2 {
        return Err("expected one fixed coordinate and two [min, max] ranges".into());
    }
    let n = match grid_override {
        Some(k) => [k, k],
        None => g.n,
    };
    if n[0] == 0 || n[1] == 0 {
        return Err(format!("n: expected cell counts >= 1, got {n:?}"));
    }
    for (_, r) in &ranged {
        if !(r[0].is_finite() && r[1].is_finite() && r[0] < r[1]) {
            return Err(format!("expected finite ranges with min < max, got {r:?}"));
        }
    }
    let mut base = [0.0; 3];
    for (i, a) in axes.iter().enumerate() {
        if let Axis::Fixed(v) = a {
            if !v.is_finite() {
                return Err(format!("non-finite plane coordinate {v}"));
            }
            base[i] = *v;
        }
    }
    let ((a0, r0), (a1, r1)) = (ranged[0], ranged[1]);
    let mut out = Vec::with_capacity(n[0] * n[1]);
    for i in 0..n[0] {
        for j in 0..n[1] {
            let mut p = base;
            p[a0] = r0[0] + (r0[1] - r0[0]) * (i as f64 + 0.5) / n[0] as f64;
            p[a1] = r1[0] + (r1[1] - r1[0]) * (j as f64 + 0.5) / n[1] as f64;
            out.push(Point3::new(p[0], p[1], p[2]));
        }
    }
    Ok((out, (n[0], n[1])))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = "name = \"t\"\n[targets]\npoints = [[0.0, -1.0, 3.0]]\n";

    #[test]
    fn minimal_scenario_uses_paper_defaults() {
        let s = Scenario::parse(MINIMAL, "t.toml", None).unwrap();
        assert_eq!(s.controller, ControllerConfig::default());
        assert!(s.workspace.is_unbounded());
        assert_eq!(s.targets.len(), 1);
    }

    #[test]
    fn unknown_key_names_key_line_and_expectation() {
        let text =
            "name = \"t\"\n[controller]\nhelixes = 100\n[targets]\npoints = [[0.0, 0.0, 1.0]]\n";
        let e = Scenario::parse(text, "s.toml", None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.toml"), "{e}");
        assert!(e.contains("line 3"), "{e}");
        assert!(e.contains("helixes"), "{e}");
        assert!(e.contains("expected one of"), "{e}");
        assert_eq!(e.lines().count(), 1);
    }

    #[test]
    fn bad_values_are_named() {
        for (text, needle) in [
            ("name=\"t\"\n[needle]\nradius = -1.0\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "needle.radius"),
            ("name=\"t\"\n[controller]\nstep = \"half\"\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "controller.step"),
            ("name=\"t\"\n[controller]\nrefresh = 0.0\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "refresh"),
            ("name=\"t\"\n[workspace]\nbox = [1.0, -1.0, -1.0, 1.0, 0.0, 1.0]\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "workspace.box"),
            ("name=\"t\"\n[workspace]\nobstacles = [{ sphere = [0.0, 0.0, 2.0, -1.0] }]\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "workspace.obstacles[0]"),
            ("name=\"t\"\n[targets]\ngrid = { x = 0.0, y = 1.0, z = [0.0, 1.0], n = [2, 2] }\n", "targets.grid"),
            ("name=\"t\"\n[targets]\n", "targets"),
            ("name=\"t\"\n[needle]\nradius = 1.0\ntrue_radius = -2.0\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "line 4"),
            ("name=\"t\"\n[perturbations]\ntarget_noise = -0.1\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "perturbations.target_noise"),
            ("name=\"t\"\n[controller]\nhelices = \"many\"\n[targets]\npoints=[[0.0,0.0,1.0]]\n", "line 3"),
        ] {
            let e = Scenario::parse(text, "s.toml", None).unwrap_err().to_string();
            assert!(e.contains(needle), "{needle}: {e}");
            assert!(e.contains(" line "), "no line number: {e}");
            assert_eq!(e.lines().count(), 1, "{e}");
        }
    }

    #[test]
    fn grid_is_cell_centres_in_order() {
        let text = "name=\"t\"\n[targets]\ngrid = { x = 0.0, y = [-3.0, 3.0], z = [1.5, 6.0], n = [2, 3] }\n";
        let s = Scenario::parse(text, "s", None).unwrap();
        assert_eq!(s.grid, Some((2, 3)));
        assert_eq!(s.targets[0], Point3::new(0.0, -1.5, 2.25));
        assert_eq!(s.targets[1], Point3::new(0.0, -1.5, 3.75));
        assert_eq!(s.targets[5], Point3::new(0.0, 1.5, 5.25));
        let s = Scenario::parse(text, "s", Some(4)).unwrap();
        assert_eq!(s.targets.len(), 16);
    }
}
