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
//! goal_pct_r = 1.4      # optional: a row beyond the paper states its own bar
//!
//! [needle]
//! radius = 1.0          # r, the model's curvature radius
//! true_radius = 1.0     # the simulated tissue's (curvature-error studies)
//!
//! [controller]          # every key optional; defaults are the paper's reference
//!                       # for the needle's radius (radius = needle.radius unless given)
//! max_twist = 31.4159   # rad per length unit (default 10 pi / r)
//! helices = 100
//! refresh = 0.02
//! epsilon = 0.002
//! maneuver = true
//! refine = true         # false: the paper's discrete selection
//! step = "clamp"        # or "full": always the full refresh
//! margin = 0.0          # clearance kept from obstacles
//! stall_length = 6.2832 # the stall rule's window (default 2 pi r)
//! lag_compensation = false        # predict under twist lag (extension)
//! # lag_eta_deg_per_r = 6.0       # the lag's band rate, if known (else estimated)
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
//! [estimator]           # every key optional; the noise levels are learned if left out
//! kind = "kalman"       # or "none" (default): filter the target and the tip pose
//! curvature = true      # estimate the curvature radius online (default false)
//! target_sigma = 0.02   # imaging noise, length units / degrees
//! position_sigma = 0.04
//! orientation_sigma_deg = 2.0
//!
//! [output]
//! heatmap = true        # a PNG heat map for grid targets
//! ```

use crate::toml_file::Document;
use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::{ControllerConfig, EstimatorConfig, Workspace};
use needlesteer_sim::Perturbations;
use serde::Deserialize;
use std::ops::Range;
use toml::Spanned;

/// The parsed file, in the library's own types where it has them: the controller's
/// [`ControllerConfig`] (its `radius` is the needle's) and the [`Perturbations`] (rates
/// per `r` as written; [`Scenario`] holds them per length unit).
#[derive(Debug, Clone, Deserialize)]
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
    /// The row's own goal, % r (rows beyond the paper), for reports.
    #[serde(default)]
    pub goal_pct_r: Option<f64>,
    /// The needle.
    #[serde(default)]
    pub needle: NeedleSection,
    /// The controller.
    #[serde(default)]
    pub controller: ControllerConfig,
    /// The workspace.
    #[serde(default)]
    pub workspace: Option<Spanned<WorkspaceSection>>,
    /// The targets.
    pub targets: Spanned<TargetsSection>,
    /// The perturbations, rates per `r`.
    #[serde(default)]
    pub perturbations: Perturbations,
    /// State estimation between the images and the controller.
    #[serde(default)]
    pub estimator: EstimatorConfig,
    /// The outputs.
    #[serde(default)]
    pub output: OutputSection,
}

/// A paper value: mean and standard deviation of the final error, % r.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperValue {
    /// Mean, % r.
    pub mean_pct_r: f64,
    /// Standard deviation, % r.
    pub std_pct_r: f64,
}

/// `[needle]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NeedleSection {
    /// Model curvature radius `r` (> 0).
    #[serde(default = "one", deserialize_with = "needlesteer_math::de::positive")]
    pub radius: f64,
    /// True curvature radius of the simulated tissue (default: `radius`).
    #[serde(default, deserialize_with = "needlesteer_math::de::positive_option")]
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

/// `[workspace]`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSection {
    /// `[xmin, xmax, ymin, ymax, zmin, zmax]`.
    #[serde(rename = "box")]
    pub bounds: Option<Spanned<[f64; 6]>>,
    /// Obstacles.
    #[serde(default)]
    pub obstacles: Vec<Spanned<ObstacleSpec>>,
}

/// One obstacle.
#[derive(Debug, Clone, PartialEq, Deserialize)]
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
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetsSection {
    /// A grid of cell centres on an axis-aligned plane.
    pub grid: Option<Spanned<GridSpec>>,
    /// Explicit targets.
    pub points: Option<Spanned<Vec<[f64; 3]>>>,
}

/// One coordinate of a grid: a fixed value (the plane) or a range.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Axis {
    /// The plane's coordinate.
    Fixed(f64),
    /// `[min, max]`, divided into cells.
    Range([f64; 2]),
}

/// A grid of cell centres: one of `x`, `y`, `z` fixed, the other two ranges, with
/// `n = [cells along the first range, cells along the second]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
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

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSection {
    /// Draw a heat map of a grid's final errors.
    #[serde(default)]
    pub heatmap: bool,
}

/// Most targets one scenario may hold (a grid's cells or a list's points): memory and
/// the sweep's time grow with the count.
pub const MAX_TARGETS: usize = 1_000_000;

/// A validated scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file it came from.
    pub file: ScenarioFile,
    /// Controller configuration.
    pub controller: ControllerConfig,
    /// Workspace (shared by controller and simulator).
    pub workspace: Workspace,
    /// Perturbations, rates per length unit.
    pub perturbations: Perturbations,
    /// True curvature radius of the tissue.
    pub true_radius: f64,
    /// Targets, in trial-index order.
    pub targets: Vec<Point3<f64>>,
    /// Grid shape `(n_first, n_second)` if the targets are a grid.
    pub grid: Option<(usize, usize)>,
}

impl Scenario {
    /// Parses and validates scenario `text`; `source` names it in errors (a path).
    /// `grid_override` replaces a grid's cell counts by `n × n`.
    pub fn parse(
        text: &str,
        source: &str,
        grid_override: Option<usize>,
    ) -> Result<Self, ExperimentError> {
        let mut doc = Document::parse(text, source)?;
        doc.forbid(("controller", "radius"), "the radius is needle.radius")?;
        doc.inherit(("needle", "radius"), ("controller", "radius"));
        let file: ScenarioFile = doc.deserialize()?;
        Self::validate(file, &doc, grid_override)
    }

    /// What the types cannot check alone: the workspace as a whole (and the start in
    /// it) and the targets.
    fn validate(
        file: ScenarioFile,
        doc: &Document<'_>,
        grid_override: Option<usize>,
    ) -> Result<Self, ExperimentError> {
        let r = file.needle.radius;
        let workspace = match &file.workspace {
            Some(w) => workspace(w, doc)?,
            None => Workspace::unbounded(),
        };
        let (targets, grid) = targets(&file.targets, grid_override, doc)?;
        Ok(Self {
            controller: file.controller.clone(),
            workspace,
            perturbations: file.perturbations.per_radius(r),
            true_radius: file.needle.true_radius.unwrap_or(r),
            targets,
            grid,
            file,
        })
    }
}

fn corners(b: &[f64; 6]) -> (Point3<f64>, Point3<f64>) {
    (Point3::new(b[0], b[2], b[4]), Point3::new(b[1], b[3], b[5]))
}

/// The workspace of a `[workspace]` table; the start (the origin) must be admissible.
fn workspace(
    w: &Spanned<WorkspaceSection>,
    doc: &Document<'_>,
) -> Result<Workspace, ExperimentError> {
    let bad = |span: Range<usize>, e: &dyn std::fmt::Display| doc.invalid(span, e.to_string());
    let mut ws = Workspace::unbounded();
    if let Some(b) = &w.get_ref().bounds {
        let (lo, hi) = corners(b.get_ref());
        ws = Workspace::boxed(lo, hi).map_err(|e| bad(b.span(), &e))?;
    }
    for o in &w.get_ref().obstacles {
        ws = match *o.get_ref() {
            ObstacleSpec::Sphere(v) => ws.with_sphere(Point3::new(v[0], v[1], v[2]), v[3]),
            ObstacleSpec::Box(v) => {
                let (lo, hi) = corners(&v);
                ws.with_box(lo, hi)
            }
            ObstacleSpec::Capsule(v) => ws.with_capsule(
                Point3::new(v[0], v[1], v[2]),
                Point3::new(v[3], v[4], v[5]),
                v[6],
            ),
        }
        .map_err(|e| bad(o.span(), &e))?;
    }
    if !ws.admits(&Point3::origin()) {
        return Err(bad(
            w.span(),
            &"the start pose (the origin) is outside the workspace or inside an obstacle",
        ));
    }
    Ok(ws)
}

/// Targets and, for a grid, its shape.
type GridTargets = (Vec<Point3<f64>>, Option<(usize, usize)>);

/// The targets of a `[targets]` table and, for a grid, its shape.
fn targets(
    t: &Spanned<TargetsSection>,
    grid_override: Option<usize>,
    doc: &Document<'_>,
) -> Result<GridTargets, ExperimentError> {
    match (&t.get_ref().grid, &t.get_ref().points) {
        (Some(g), None) => {
            let (pts, shape) =
                grid_targets(g.get_ref(), grid_override).map_err(|m| doc.invalid(g.span(), m))?;
            Ok((pts, Some(shape)))
        }
        (None, Some(points)) => {
            let pts: Vec<Point3<f64>> = points
                .get_ref()
                .iter()
                .map(|p| Point3::new(p[0], p[1], p[2]))
                .collect();
            if pts.is_empty() {
                return Err(doc.invalid(points.span(), "expected at least one point".into()));
            }
            if pts.len() > MAX_TARGETS {
                return Err(doc.invalid(
                    points.span(),
                    format!(
                        "{} points: more targets than the limit MAX_TARGETS = {MAX_TARGETS}",
                        pts.len()
                    ),
                ));
            }
            if let Some(p) = pts.iter().find(|p| p.iter().any(|v| !v.is_finite())) {
                return Err(doc.invalid(points.span(), format!("non-finite point {p}")));
            }
            Ok((pts, None))
        }
        _ => Err(doc.invalid(
            t.span(),
            "targets: expected exactly one of `grid` and `points`".into(),
        )),
    }
}

/// Grid targets and their shape.
type GridCells = (Vec<Point3<f64>>, (usize, usize));

/// Cell centres of a grid, ordered by the first ranged axis, then the second.
fn grid_targets(g: &GridSpec, grid_override: Option<usize>) -> Result<GridCells, String> {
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
    if n[0].checked_mul(n[1]).is_none_or(|t| t > MAX_TARGETS) {
        return Err(format!(
            "n = {n:?}: more targets than the limit MAX_TARGETS = {MAX_TARGETS}"
        ));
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

    /// The controller's defaults scale with the needle's radius (the radius is the
    /// needle's, read into the controller's own type), while explicit values are kept as
    /// written, in the file's length unit.
    #[test]
    fn controller_defaults_follow_the_needle_radius() {
        let text = "name=\"t\"\n[needle]\nradius = 5.0\n[targets]\npoints=[[0.0,0.0,1.0]]\n";
        let s = Scenario::parse(text, "s", None).unwrap();
        assert_eq!(s.controller, ControllerConfig::for_radius(5.0));
        let text = "name=\"t\"\n[needle]\nradius = 5.0\n[controller]\nrefresh = 0.02\nstep = \"full\"\n[perturbations]\ntwist_lag_deg_per_r = 6.0\ndeflection = { position = 0.4, orientation_deg = 25.0, scaling = \"linear\" }\n[targets]\npoints=[[0.0,0.0,1.0]]\n";
        let s = Scenario::parse(text, "s", None).unwrap();
        let want = ControllerConfig {
            refresh: 0.02,
            step_policy: needlesteer_control::StepPolicy::FullRefresh,
            ..ControllerConfig::for_radius(5.0)
        };
        assert_eq!(s.controller, want);
        // Rates per r as written, per length unit once validated.
        let lag = s.perturbations.twist_lag.unwrap();
        assert!((lag.eta - 6f64.to_radians() / 5.0).abs() < 1e-15);
        let d = s.perturbations.deflection.unwrap();
        assert_eq!(d.unit, 5.0);
        assert_eq!(
            d.scaling,
            needlesteer_sim::DeflectionScaling::PerRefreshLinear
        );
        assert!((d.orientation - 25f64.to_radians()).abs() < 1e-15);
    }

    /// Every shipped scenario parses, with the perturbation each one's name promises.
    #[test]
    fn shipped_scenarios_parse() {
        for exp in [
            crate::paper::Experiment::Table1,
            crate::paper::Experiment::Table2,
            crate::paper::Experiment::Fig7,
        ] {
            for (file, text) in exp.files() {
                let s = Scenario::parse(text, file, Some(2)).unwrap();
                let p = &s.perturbations;
                assert_eq!(file.contains("twist-lag"), p.twist_lag.is_some(), "{file}");
                assert_eq!(
                    file.contains("deflections"),
                    p.deflection.is_some(),
                    "{file}"
                );
                assert_eq!(
                    file.contains("pose-noise"),
                    p.pose_noise.is_some(),
                    "{file}"
                );
                assert_eq!(
                    file.contains("target-noise"),
                    p.target_noise.is_some(),
                    "{file}"
                );
                assert_eq!(s.targets.len(), 4, "{file}");
            }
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
