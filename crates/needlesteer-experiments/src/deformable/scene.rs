//! Deformable scene files (TOML): the tissue, the needle and the insertion of one
//! trial. Files give lengths in cm, forces in N and times in s; a [`Scene`] is in SI.

use crate::scenario::{key_line, toml_error};
use crate::ExperimentError;
use nalgebra::{Point3, Vector3};
use needlesteer_control::Workspace;
use needlesteer_fem::{FemError, Material, NeedleParams, TipPose};
use needlesteer_math::Pose;
use serde::{Deserialize, Serialize};

/// Closed-loop control or open-loop execution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Feedback at every refresh.
    Closed,
    /// Replay of the rigid-tissue plan.
    Open,
}

impl Mode {
    /// `"closed"` or `"open"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Mode::Closed => "closed",
            Mode::Open => "open",
        }
    }
}

/// A deformable scene file (TOML), as written. Lengths in cm.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    paper: Option<PaperFile>,
    #[serde(default)]
    tissue: TissueFile,
    #[serde(default)]
    needle: NeedleFile,
    insertion: InsertionFile,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct PaperFile {
    closed_mm: f64,
    open_mm: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct TissueFile {
    cells: usize,
    youngs_modulus_pa: f64,
    poisson_ratio: f64,
    density_kg_m3: f64,
    rayleigh_alpha: f64,
    rayleigh_beta: f64,
}

impl Default for TissueFile {
    fn default() -> Self {
        let m = Material::default();
        Self {
            cells: 8,
            youngs_modulus_pa: m.youngs_modulus,
            poisson_ratio: m.poisson_ratio,
            density_kg_m3: m.density,
            rayleigh_alpha: m.mass_damping,
            rayleigh_beta: m.stiffness_damping,
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct NeedleFile {
    cutting_force_n: f64,
    friction_coefficient: f64,
    viscous_friction: f64,
    radius_cm: f64,
}

impl Default for NeedleFile {
    fn default() -> Self {
        let n = NeedleParams::default();
        Self {
            cutting_force_n: n.cutting_force,
            friction_coefficient: n.friction_coefficient,
            viscous_friction: n.viscous_friction,
            radius_cm: 5.0,
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct InsertionFile {
    entry_cm: [f64; 3],
    #[serde(default)]
    pitch_down_deg: f64,
    #[serde(default)]
    bevel_roll_deg: f64,
    target_cm: [f64; 3],
    #[serde(default = "default_speed")]
    speed_cm_s: f64,
    #[serde(default = "default_step")]
    time_step_s: f64,
    #[serde(default = "default_max_insertion")]
    max_insertion_cm: f64,
}

fn default_speed() -> f64 {
    1.0
}
fn default_step() -> f64 {
    0.02
}
fn default_max_insertion() -> f64 {
    25.0
}

/// A validated deformable scene (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Name.
    pub name: String,
    /// One-line description.
    pub description: String,
    /// The paper's closed- and open-loop errors, mm, if it reports them.
    pub paper_mm: Option<(f64, f64)>,
    /// Hexes per side of the 10 cm cube.
    pub cells: usize,
    /// Tissue material.
    pub material: Material,
    /// Needle and interaction parameters.
    pub needle: NeedleParams,
    /// The controller's (and the open-loop planner's) curvature radius `r`, m.
    pub radius: f64,
    /// Entry point (rest), m.
    pub entry: Point3<f64>,
    /// Initial heading (unit).
    pub heading: Vector3<f64>,
    /// Initial bevel direction (unit, orthogonal to the heading; "up" tilted with it).
    pub bevel: Vector3<f64>,
    /// Target (rest position of the material point), m.
    pub target: Point3<f64>,
    /// Insertion speed, m/s.
    pub speed: f64,
    /// Time step, s.
    pub time_step: f64,
    /// Insertion limit, m.
    pub max_insertion: f64,
}

/// Figure 8's scene file.
pub const FIG8: &str = include_str!("../../../../scenarios/tissue-fig8.toml");
/// Figure 1's scene file.
pub const FIG1: &str = include_str!("../../../../scenarios/tissue-fig1.toml");

impl Scene {
    /// A built-in scene by name: `fig8` or `fig1`.
    pub fn builtin(name: &str) -> Result<Self, ExperimentError> {
        match name {
            "fig8" => Self::parse(FIG8, "scenarios/tissue-fig8.toml"),
            "fig1" => Self::parse(FIG1, "scenarios/tissue-fig1.toml"),
            _ => Err(ExperimentError::Scenario {
                origin: "--scenario".into(),
                line: None,
                message: format!(
                    "unknown tissue scenario '{name}': expected fig8, fig1 or a .toml file"
                ),
            }),
        }
    }

    /// Parses and validates scene `text`; `source` names it in errors.
    pub fn parse(text: &str, source: &str) -> Result<Self, ExperimentError> {
        let file: SceneFile = toml::from_str(text).map_err(|e| toml_error(source, text, e))?;
        let bad = |key: &str, value: f64, expected: &str| ExperimentError::Scenario {
            origin: source.to_string(),
            line: key_line(text, key),
            message: format!("{key} = {value}: expected {expected}"),
        };
        let t = &file.tissue;
        if !(1..=32).contains(&t.cells) {
            return Err(bad(
                "tissue.cells",
                t.cells as f64,
                "1 to 32 hexes per side",
            ));
        }
        let material = Material {
            youngs_modulus: t.youngs_modulus_pa,
            poisson_ratio: t.poisson_ratio,
            density: t.density_kg_m3,
            mass_damping: t.rayleigh_alpha,
            stiffness_damping: t.rayleigh_beta,
        };
        if let Err(FemError::InvalidParameter {
            name,
            value,
            expected,
        }) = material.validate()
        {
            let key = match name {
                "youngs_modulus" => "tissue.youngs_modulus_pa",
                "poisson_ratio" => "tissue.poisson_ratio",
                "density" => "tissue.density_kg_m3",
                "mass_damping" => "tissue.rayleigh_alpha",
                _ => "tissue.rayleigh_beta",
            };
            return Err(bad(key, value, expected));
        }
        let n = &file.needle;
        let needle = NeedleParams {
            cutting_force: n.cutting_force_n,
            friction_coefficient: n.friction_coefficient,
            viscous_friction: n.viscous_friction,
            ..NeedleParams::default()
        };
        if let Err(FemError::InvalidParameter {
            name,
            value,
            expected,
        }) = needle.validate()
        {
            let key = match name {
                "cutting force" => "needle.cutting_force_n",
                "friction coefficient" => "needle.friction_coefficient",
                _ => "needle.viscous_friction",
            };
            return Err(bad(key, value, expected));
        }
        let positive = |key: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(bad(key, v, "a finite value > 0"))
            }
        };
        let radius = positive("needle.radius_cm", n.radius_cm)? / 100.0;
        let i = &file.insertion;
        let inside = |key: &str, p: [f64; 3]| -> Result<Point3<f64>, ExperimentError> {
            for v in p {
                if !(v.is_finite() && (0.0..=10.0).contains(&v)) {
                    return Err(bad(key, v, "coordinates in [0, 10] cm (inside the cube)"));
                }
            }
            Ok(Point3::new(p[0], p[1], p[2]) / 100.0)
        };
        let entry = inside("insertion.entry_cm", i.entry_cm)?;
        if entry.x != 0.0 {
            return Err(bad(
                "insertion.entry_cm",
                entry.x * 100.0,
                "x = 0 (the entry face)",
            ));
        }
        let target = inside("insertion.target_cm", i.target_cm)?;
        if !(i.pitch_down_deg.is_finite() && i.pitch_down_deg.abs() < 80.0) {
            return Err(bad(
                "insertion.pitch_down_deg",
                i.pitch_down_deg,
                "an angle in (-80, 80) degrees",
            ));
        }
        let pitch = i.pitch_down_deg.to_radians();
        let heading = Vector3::new(pitch.cos(), -pitch.sin(), 0.0);
        if !i.bevel_roll_deg.is_finite() {
            return Err(bad(
                "insertion.bevel_roll_deg",
                i.bevel_roll_deg,
                "a finite angle in degrees",
            ));
        }
        // "Up" tilted with the heading, then rolled about the heading.
        let up = Vector3::new(pitch.sin(), pitch.cos(), 0.0);
        let roll = i.bevel_roll_deg.to_radians();
        let bevel = up * roll.cos() + heading.cross(&up) * roll.sin();
        let speed = positive("insertion.speed_cm_s", i.speed_cm_s)? / 100.0;
        let time_step = positive("insertion.time_step_s", i.time_step_s)?;
        let max_insertion = positive("insertion.max_insertion_cm", i.max_insertion_cm)? / 100.0;
        Ok(Self {
            name: file.name,
            description: file.description,
            paper_mm: file.paper.map(|p| (p.closed_mm, p.open_mm)),
            cells: t.cells,
            material,
            needle,
            radius,
            entry,
            heading,
            bevel,
            target,
            speed,
            time_step,
            max_insertion,
        })
    }

    /// The initial tip pose (tip frame → world, m).
    pub fn start_pose(&self) -> Pose {
        TipPose {
            position: self.entry,
            heading: self.heading,
            bevel: self.bevel,
        }
        .pose()
    }
}

/// How far the controller's workspace extends behind the entry face `x = 0`, m.
///
/// The needle enters through that face, so a tip on it is legitimately on the
/// boundary; the conservative interval boxes of Section V-D would otherwise truncate
/// every proposal that curves back toward the face to zero length at the start.
pub const ENTRY_FACE_SLACK: f64 = 0.005;

/// The tissue cube `[0, 0.1]³ m` as the controller's workspace (extended by
/// [`ENTRY_FACE_SLACK`] behind the entry face), m.
pub fn cube_workspace() -> Workspace {
    Workspace::boxed(
        Point3::new(-ENTRY_FACE_SLACK, 0.0, 0.0),
        Point3::new(0.1, 0.1, 0.1),
    )
    .expect("the tissue cube is a valid box")
}
