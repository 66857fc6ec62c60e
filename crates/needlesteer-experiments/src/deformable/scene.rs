//! Deformable scene files (TOML): the tissue, the needle and the insertion of one
//! trial. Files give lengths in cm, forces in N and times in s; a [`Scene`] is in SI.

use crate::toml_file::Document;
use crate::ExperimentError;
use nalgebra::{Point3, Vector3};
use needlesteer_control::{ControllerConfig, EstimatorConfig, Workspace};
use needlesteer_fem::{Material, NeedleParams, StepThreads, TipPose, Torsion};
use needlesteer_math::Pose;
use needlesteer_sim::PoseNoise;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize};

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

/// A deformable scene file (TOML), as written: lengths in cm (imaging noise in mm and
/// degrees), the material, the needle and the estimator in the library's own types (SI,
/// as their keys say). `[tissue] cells`, `[tissue] step_threads` and
/// `[needle] radius_cm` are hoisted out of those tables before the rest is read as a
/// [`Material`] and [`NeedleParams`].
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    paper: Option<PaperFile>,
    #[serde(
        rename = "tissue.cells",
        default = "default_cells",
        deserialize_with = "cells"
    )]
    cells: usize,
    #[serde(rename = "tissue.step_threads", default)]
    step_threads: StepThreads,
    #[serde(default)]
    tissue: Material,
    #[serde(
        rename = "needle.radius_cm",
        default = "default_radius_cm",
        deserialize_with = "needlesteer_math::de::positive"
    )]
    radius_cm: f64,
    #[serde(default)]
    needle: NeedleParams,
    insertion: InsertionFile,
    #[serde(default)]
    imaging: Option<ImagingFile>,
    #[serde(default)]
    torsion: Option<Torsion>,
    #[serde(default)]
    estimator: EstimatorConfig,
}

/// `[imaging]`: noise on the imaged tip pose (mm and degrees), the seed it draws from,
/// the imaging period (mm of insertion: one image and one controller iteration each)
/// and whether the bevel's roll is seen (default not: it is dead-reckoned from the base
/// rotation).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ImagingFile {
    #[serde(default, deserialize_with = "needlesteer_math::de::non_negative")]
    position_sigma_mm: f64,
    #[serde(default, deserialize_with = "needlesteer_math::de::non_negative")]
    heading_sigma_deg: f64,
    #[serde(default)]
    seed: u64,
    #[serde(default, deserialize_with = "needlesteer_math::de::positive_option")]
    period_mm: Option<f64>,
    #[serde(default)]
    roll_imaged: bool,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct PaperFile {
    closed_mm: f64,
    open_mm: f64,
}

pub use needlesteer_fem::mesh::MAX_CELLS;

fn default_cells() -> usize {
    needlesteer_fem::mesh::DEFAULT_CELLS
}

fn default_radius_cm() -> f64 {
    5.0
}

fn cells<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
    let n = usize::deserialize(d)?;
    if (1..=MAX_CELLS).contains(&n) {
        Ok(n)
    } else {
        Err(D::Error::custom(format!(
            "{n}: expected 1 to {MAX_CELLS} hexes per side"
        )))
    }
}

/// A point of the cube `[0, 10]³` cm.
fn cube_point<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    let p = <[f64; 3]>::deserialize(d)?;
    match p
        .iter()
        .find(|v| !(v.is_finite() && (0.0..=10.0).contains(*v)))
    {
        Some(v) => Err(D::Error::custom(format!(
            "coordinate {v}: expected coordinates in [0, 10] cm (inside the cube)"
        ))),
        None => Ok(p),
    }
}

/// A point of the entry face `x = 0` of the cube, cm.
fn entry_point<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    let p = cube_point(d)?;
    if p[0] != 0.0 {
        return Err(D::Error::custom(format!(
            "x = {}: expected x = 0 (the entry face)",
            p[0]
        )));
    }
    Ok(p)
}

fn pitch<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    let v = f64::deserialize(d)?;
    if v.is_finite() && v.abs() < 80.0 {
        Ok(v)
    } else {
        Err(D::Error::custom(format!(
            "{v}: expected an angle in (-80, 80) degrees"
        )))
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct InsertionFile {
    #[serde(deserialize_with = "entry_point")]
    entry_cm: [f64; 3],
    #[serde(default, deserialize_with = "pitch")]
    pitch_down_deg: f64,
    #[serde(default, deserialize_with = "needlesteer_math::de::finite")]
    bevel_roll_deg: f64,
    #[serde(deserialize_with = "cube_point")]
    target_cm: [f64; 3],
    #[serde(
        default = "default_speed",
        deserialize_with = "needlesteer_math::de::positive"
    )]
    speed_cm_s: f64,
    #[serde(
        default = "default_step",
        deserialize_with = "needlesteer_math::de::positive"
    )]
    time_step_s: f64,
    #[serde(
        default = "default_max_insertion",
        deserialize_with = "needlesteer_math::de::positive"
    )]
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
    /// How many threads a step of the tissue runs on (`[tissue] step_threads`; the same
    /// results either way).
    pub step_threads: StepThreads,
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
    /// Noise on the imaged tip pose (SI: m, rad), if any.
    pub imaging: Option<PoseNoise>,
    /// Master seed of the imaging noise (the trial draws from `trial_rng(seed, 0)`).
    pub seed: u64,
    /// Whether the image shows the bevel's roll (`[imaging] roll_imaged`; without an
    /// `[imaging]` table the tip pose is imaged exactly, roll included); if not, the
    /// roll is dead-reckoned from the base rotation ([`needlesteer_fem::sensing`]).
    pub roll_imaged: bool,
    /// Shaft torsion (`[torsion]`), if modelled: the tip's roll lags the base's.
    pub torsion: Option<Torsion>,
    /// The controller: the paper's reference for the scene's radius.
    pub controller: ControllerConfig,
    /// State estimation between the images and the controller; its noise levels, if
    /// given, are in SI (m, degrees).
    pub estimator: EstimatorConfig,
}

/// Figure 8's scene file.
pub const FIG8: &str = include_str!("../../../../scenarios/tissue-fig8.toml");
/// Figure 1's scene file.
pub const FIG1: &str = include_str!("../../../../scenarios/tissue-fig1.toml");
/// Figure 8's scene imaged with noise.
pub const FIG8_IMAGING: &str = include_str!("../../../../scenarios/tissue-fig8-imaging.toml");
/// Figure 8 under ultrasound: noisy position and heading, the roll not imaged.
pub const FIG8_ULTRASOUND: &str = include_str!("../../../../scenarios/tissue-fig8-ultrasound.toml");
/// Figure 8 with shaft torsion.
pub const FIG8_TORSION: &str = include_str!("../../../../scenarios/tissue-fig8-torsion.toml");

/// The most simulation steps a scene's insertion may take (see
/// [`Scene::step_count`]): about an hour of simulation on the default mesh.
pub const MAX_STEPS: f64 = 1e6;

/// Target offsets `(Δy, Δz)` of [`Scene::nearby_targets`], m.
pub const NEARBY_TARGET_SHIFTS: [(f64, f64); 6] = [
    (0.0, 0.0),
    (0.005, 0.0),
    (-0.005, 0.0),
    (0.0, 0.005),
    (0.0, -0.005),
    (0.005, 0.005),
];

impl Scene {
    /// The scene with its own target and with five targets moved by 5 mm in `y` and
    /// `z` ([`NEARBY_TARGET_SHIFTS`]): one closed-loop trial's error is decided within
    /// the last refresh and varies by tenths of a millimetre between such targets, so a
    /// comparison of closed loops needs their mean.
    pub fn nearby_targets(&self) -> Vec<Scene> {
        NEARBY_TARGET_SHIFTS
            .iter()
            .map(|&(dy, dz)| {
                let mut s = self.clone();
                s.target += Vector3::new(0.0, dy, dz);
                s
            })
            .collect()
    }

    /// The built-in scenes: name, scene file (relative to the repository), its text.
    pub const BUILTIN: [(&'static str, &'static str, &'static str); 5] = [
        ("fig8", "scenarios/tissue-fig8.toml", FIG8),
        ("fig1", "scenarios/tissue-fig1.toml", FIG1),
        (
            "fig8-imaging",
            "scenarios/tissue-fig8-imaging.toml",
            FIG8_IMAGING,
        ),
        (
            "fig8-ultrasound",
            "scenarios/tissue-fig8-ultrasound.toml",
            FIG8_ULTRASOUND,
        ),
        (
            "fig8-torsion",
            "scenarios/tissue-fig8-torsion.toml",
            FIG8_TORSION,
        ),
    ];

    /// The scene file of the built-in scene `name`, relative to the repository.
    pub fn builtin_file(name: &str) -> Option<&'static str> {
        Self::BUILTIN
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|(_, file, _)| *file)
    }

    /// A built-in scene by name: `fig8`, `fig1`, `fig8-imaging`, `fig8-ultrasound` or
    /// `fig8-torsion`.
    pub fn builtin(name: &str) -> Result<Self, ExperimentError> {
        match Self::BUILTIN.iter().find(|(n, _, _)| *n == name) {
            Some((_, file, text)) => Self::parse(text, file),
            None => Err(ExperimentError::Scenario {
                origin: "--scenario".into(),
                line: None,
                message: format!(
                    "unknown tissue scenario '{name}': expected fig8, fig1, fig8-imaging, fig8-ultrasound, fig8-torsion or a .toml file"
                ),
            }),
        }
    }

    /// Parses and validates scene `text`; `source` names it in errors.
    pub fn parse(text: &str, source: &str) -> Result<Self, ExperimentError> {
        let mut doc = Document::parse(text, source)?;
        doc.hoist("tissue", "cells", "tissue.cells");
        doc.hoist("tissue", "step_threads", "tissue.step_threads");
        doc.hoist("needle", "radius_cm", "needle.radius_cm");
        let file: SceneFile = doc.deserialize()?;
        let i = &file.insertion;
        let cm = |p: [f64; 3]| Point3::new(p[0], p[1], p[2]) / 100.0;
        let pitch = i.pitch_down_deg.to_radians();
        let heading = Vector3::new(pitch.cos(), -pitch.sin(), 0.0);
        // "Up" tilted with the heading, then rolled about the heading.
        let up = Vector3::new(pitch.sin(), pitch.cos(), 0.0);
        let roll = i.bevel_roll_deg.to_radians();
        let bevel = up * roll.cos() + heading.cross(&up) * roll.sin();
        let scene = Self {
            name: file.name,
            description: file.description,
            paper_mm: file.paper.map(|p| (p.closed_mm, p.open_mm)),
            cells: file.cells,
            step_threads: file.step_threads,
            material: file.tissue,
            needle: file.needle,
            radius: file.radius_cm / 100.0,
            entry: cm(i.entry_cm),
            heading,
            bevel,
            target: cm(i.target_cm),
            speed: i.speed_cm_s / 100.0,
            time_step: i.time_step_s,
            max_insertion: i.max_insertion_cm / 100.0,
            imaging: file.imaging.as_ref().map(|m| PoseNoise {
                position: m.position_sigma_mm / 1000.0,
                orientation: m.heading_sigma_deg.to_radians(),
            }),
            seed: file.imaging.as_ref().map_or(0, |m| m.seed),
            roll_imaged: file.imaging.as_ref().is_none_or(|m| m.roll_imaged),
            torsion: file.torsion,
            controller: ControllerConfig {
                refresh: file
                    .imaging
                    .as_ref()
                    .and_then(|m| m.period_mm)
                    .map_or(0.02 * file.radius_cm / 100.0, |p| p / 1000.0),
                ..ControllerConfig::for_radius(file.radius_cm / 100.0)
            },
            estimator: file.estimator,
        };
        scene.check_step_count(source)?;
        Ok(scene)
    }

    /// The simulation steps of an insertion to the limit: `max_insertion / (speed ·
    /// time_step)`.
    pub fn step_count(&self) -> f64 {
        self.max_insertion / (self.speed * self.time_step)
    }

    /// Checks that an insertion to the limit takes at most [`MAX_STEPS`] steps;
    /// `origin` names the scene (or the flag that set its time step) in the error.
    pub fn check_step_count(&self, origin: &str) -> Result<(), ExperimentError> {
        let n = self.step_count();
        if n <= MAX_STEPS {
            return Ok(());
        }
        Err(ExperimentError::Scenario {
            origin: origin.into(),
            line: None,
            message: format!(
                "time step {:?} s at {:?} cm/s up to {:?} cm takes {} steps: expected at most {MAX_STEPS:e}",
                self.time_step,
                self.speed * 100.0,
                self.max_insertion * 100.0,
                if n.is_finite() {
                    format!("{n:.3e}")
                } else {
                    "too many".into()
                }
            ),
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
