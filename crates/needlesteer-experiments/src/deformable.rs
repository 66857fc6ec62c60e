//! The deformable-tissue experiments of Section VII: closed-loop control versus
//! open-loop execution in the FEM tissue (Figures 1, 8 and 9).
//!
//! **Units.** The scene files give lengths in cm, forces in N and times in s; inside,
//! everything is SI (m), including the controller, which runs with `r` in metres
//! (`ControllerConfig::for_radius(0.05)`: refresh `0.02 r` = 1 mm of insertion).
//!
//! **Closed loop.** At every refresh the imaging system reports the needle tip pose
//! (position, heading = tip frame `z`, bevel = tip frame `y`) and the current world
//! position of the target, a material point embedded in the tissue. The controller
//! (Section IV, workspace = the tissue cube) returns a twist rate and an insertion
//! length; the robot feeds the needle at the insertion speed, twisting at that rate,
//! until the next refresh.
//!
//! **Open loop.** The controller is run once on the rigid kinematic model (radius
//! `r`, no perturbations) from the initial tip state to the initial target, and the
//! executed twist rate is recorded against insertion length. That schedule is then
//! replayed in the FEM tissue with no feedback, for the planned length.
//!
//! The final error is the distance from the needle tip to the target's current
//! position when the controller terminates (closed loop) or the schedule ends (open
//! loop), in mm.

use crate::scenario::{key_line, toml_error};
use crate::ExperimentError;
use nalgebra::{Matrix3, Point3, Rotation3, UnitQuaternion, Vector3};
use needlesteer_control::{Controller, ControllerConfig, Step, Termination, Workspace};
use needlesteer_fem::embedding::{locate_rest, Embedded};
use needlesteer_fem::{FemError, Insertion, Material, NeedleParams, TipPose, Tissue};
use needlesteer_math::kinematics::advance;
use needlesteer_math::Pose;
use needlesteer_sim::{run_trial, trial_rng, RigidTissue, TrialConfig};
use serde::{Deserialize, Serialize};
use std::time::Instant;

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
pub const FIG8: &str = include_str!("../../../scenarios/tissue-fig8.toml");
/// Figure 1's scene file.
pub const FIG1: &str = include_str!("../../../scenarios/tissue-fig1.toml");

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
        pose_of(&TipPose {
            position: self.entry,
            heading: self.heading,
            bevel: self.bevel,
        })
    }
}

/// The pose of a tip: rotation columns `x = y × z`, `y` = bevel, `z` = heading.
pub fn pose_of(tip: &TipPose) -> Pose {
    let z = tip.heading.normalize();
    let y = (tip.bevel - z * tip.bevel.dot(&z)).normalize();
    let x = y.cross(&z);
    let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
    Pose::from_parts(
        tip.position.coords.into(),
        UnitQuaternion::from_rotation_matrix(&r),
    )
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

/// A twist-rate schedule: `(end of segment, twist rate)` pairs in insertion order (m,
/// rad/m); the rate holds from the previous end.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Schedule {
    /// Segments.
    pub segments: Vec<(f64, f64)>,
}

impl Schedule {
    /// Planned length, m.
    pub fn length(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.0)
    }

    /// `∫ φ ds` over `[a, b]`, rad.
    pub fn twist_between(&self, a: f64, b: f64) -> f64 {
        let mut start = 0.0;
        let mut total = 0.0;
        for &(end, rate) in &self.segments {
            let (lo, hi) = (a.max(start), b.min(end));
            if hi > lo {
                total += rate * (hi - lo);
            }
            start = end;
        }
        total
    }
}

/// The open-loop plan: the controller on the rigid model from the scene's initial
/// tip state to its initial target. Returns the schedule and the planned tip path.
pub fn plan_rigid(scene: &Scene) -> Result<(Schedule, Vec<Point3<f64>>, f64), ExperimentError> {
    let mut controller = Controller::new(ControllerConfig::for_radius(scene.radius))?
        .with_workspace(cube_workspace());
    let mut rigid = RigidTissue::new(scene.start_pose(), scene.target, scene.radius)?
        .with_workspace(cube_workspace());
    let cfg = TrialConfig {
        record_trace: true,
        max_insertion: scene.max_insertion,
        ..TrialConfig::for_radius(scene.radius)
    };
    // No perturbations: the generator is never drawn from.
    let r = run_trial(&mut controller, &mut rigid, &cfg, &mut trial_rng(0, 0))?;
    let segments = r.trace.iter().skip(1).map(|t| (t.s, t.twist)).collect();
    let path = r.trace.iter().map(|t| Point3::new(t.x, t.y, t.z)).collect();
    Ok((Schedule { segments }, path, r.final_error))
}

/// A snapshot handed to an [`Observer`].
#[derive(Debug)]
pub struct Frame<'a> {
    /// Frame number, from 0.
    pub index: usize,
    /// The simulation.
    pub insertion: &'a Insertion,
    /// The target's current position, m.
    pub target: Point3<f64>,
    /// The predicted path (the selected helix, or the open-loop plan), m.
    pub predicted: &'a [Point3<f64>],
}

/// Watches a trial: progress and snapshots.
pub trait Observer {
    /// `inserted` of about `expected` metres are done.
    fn progress(&mut self, _inserted: f64, _expected: f64) {}
    /// A snapshot at the start, every `frame_spacing` of insertion, and at the end.
    fn frame(&mut self, _frame: &Frame<'_>) -> Result<(), ExperimentError> {
        Ok(())
    }
}

/// An observer that does nothing.
pub struct Quiet;
impl Observer for Quiet {}

/// The outcome of a deformable trial. Lengths in mm in the `_mm` fields.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrialOutcome {
    /// Scene name.
    pub scenario: String,
    /// `closed` or `open`.
    pub mode: Mode,
    /// Tip–target distance at the end, mm.
    pub final_error_mm: f64,
    /// Mesh nodes.
    pub nodes: usize,
    /// Mesh tetrahedra.
    pub tets: usize,
    /// Time steps.
    pub steps: usize,
    /// Simulated time, s.
    pub sim_time_s: f64,
    /// Wall time, s.
    pub wall_time_s: f64,
    /// Inserted length, mm.
    pub inserted_length_mm: f64,
    /// Why the trial ended (`converged`, `blocked`, `length_limit`, `plan_complete`,
    /// `left_tissue`).
    pub termination: String,
    /// Controller iterations (closed loop).
    pub controller_iterations: usize,
    /// Open loop: the final error of the plan in the rigid model, mm.
    pub plan_error_mm: Option<f64>,
    /// How far the target moved, mm.
    pub target_displacement_mm: f64,
    /// Smallest element volume ratio over the trial (no inversion if > 0).
    pub min_volume_ratio: f64,
    /// Largest tip force, N.
    pub max_tip_force_n: f64,
    /// Largest total friction force on the shaft, N.
    pub max_friction_n: f64,
    /// Final needle path from the guide to the front, m.
    #[serde(skip)]
    pub needle: Vec<Point3<f64>>,
    /// Final target position, m.
    #[serde(skip)]
    pub target: Point3<f64>,
    /// The path predicted at the start (closed loop: the first selected helix; open
    /// loop: the rigid plan), m.
    #[serde(skip)]
    pub predicted: Vec<Point3<f64>>,
    /// The deformed boundary grid lines of the cube at the end, m.
    #[serde(skip)]
    pub grid: Vec<Vec<Point3<f64>>>,
    /// The trace: one row per refresh (closed) or millimetre (open).
    #[serde(skip)]
    pub trace: Vec<TissueTraceRow>,
    /// Wall time of every simulation step (needle coupling and tissue solve), s.
    #[serde(skip)]
    pub step_times_s: Vec<f64>,
    /// The tissue solver's cumulative phase timings.
    #[serde(skip)]
    pub timings: needlesteer_fem::StepTimings,
    /// Symbolic analyses of the tissue's system (1 + one per growth of the pattern).
    pub analyses: usize,
}

/// Points along the helix from `pose` with `twist` (rad/m) over `length` (m).
fn helix_points(pose: &Pose, radius: f64, twist: f64, length: f64) -> Vec<Point3<f64>> {
    let n = 40;
    (0..=n)
        .map(|k| {
            let p = advance(pose, radius, twist, length * k as f64 / n as f64);
            Point3::from(p.translation.vector)
        })
        .collect()
}

/// The boundary grid lines of a structured cube mesh in its current configuration.
pub fn boundary_grid(t: &Tissue) -> Vec<Vec<Point3<f64>>> {
    let n = t.mesh.cells + 1;
    let id = |i: usize, j: usize, k: usize| (i * n + j) * n + k;
    let mut lines = Vec::new();
    let ends = [0, n - 1];
    for a in 0..n {
        for &e in &ends {
            // Lines along each axis on the two faces normal to each other axis.
            let mut push =
                |f: &dyn Fn(usize) -> usize| lines.push((0..n).map(|s| t.x[f(s)]).collect());
            push(&|s| id(s, a, e));
            push(&|s| id(s, e, a));
            push(&|s| id(a, s, e));
            push(&|s| id(e, s, a));
            push(&|s| id(a, e, s));
            push(&|s| id(e, a, s));
        }
    }
    lines
}

/// One row of a trial's trace, at each controller refresh (closed loop) or every
/// millimetre (open loop). Positions in mm (world frame), forces in N.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TissueTraceRow {
    /// Inserted length, mm.
    pub inserted_mm: f64,
    /// Tip position, mm.
    pub tip_x_mm: f64,
    /// Tip position, mm.
    pub tip_y_mm: f64,
    /// Tip position, mm.
    pub tip_z_mm: f64,
    /// Target's current position, mm.
    pub target_x_mm: f64,
    /// Target's current position, mm.
    pub target_y_mm: f64,
    /// Target's current position, mm.
    pub target_z_mm: f64,
    /// Tip–target distance, mm.
    pub distance_mm: f64,
    /// Twist rate commanded for the next segment, rad/m.
    pub twist_rad_per_m: f64,
    /// Axial tip force at the last step, N.
    pub tip_force_n: f64,
    /// Total shaft friction at the last step, N.
    pub friction_n: f64,
}

/// The running state of one trial.
struct Run<'a> {
    scene: &'a Scene,
    ins: Insertion,
    target: Embedded,
    steps: usize,
    frames: usize,
    max_tip: f64,
    max_friction: f64,
    last: needlesteer_fem::insertion::StepReport,
    trace: Vec<TissueTraceRow>,
    step_times: Vec<f64>,
}

impl Run<'_> {
    fn goal(&self) -> Point3<f64> {
        self.target.position(&self.ins.tissue.x)
    }

    fn snapshot(
        &mut self,
        predicted: &[Point3<f64>],
        observer: &mut dyn Observer,
    ) -> Result<(), ExperimentError> {
        observer.frame(&Frame {
            index: self.frames,
            insertion: &self.ins,
            target: self.goal(),
            predicted,
        })?;
        self.frames += 1;
        Ok(())
    }

    fn record(&mut self, twist: f64) {
        let (tip, goal) = (self.ins.tip().position * 1e3, self.goal() * 1e3);
        self.trace.push(TissueTraceRow {
            inserted_mm: self.ins.inserted_length() * 1e3,
            tip_x_mm: tip.x,
            tip_y_mm: tip.y,
            tip_z_mm: tip.z,
            target_x_mm: goal.x,
            target_y_mm: goal.y,
            target_z_mm: goal.z,
            distance_mm: (tip - goal).norm(),
            twist_rad_per_m: twist,
            tip_force_n: self.last.tip_force,
            friction_n: self.last.friction_force,
        });
    }

    /// Feeds `length` (m), twisting by `twist(a, b)` over each step's insertion
    /// `[a, b]`. `false` if the tip would leave the tissue.
    fn feed(
        &mut self,
        length: f64,
        twist: &dyn Fn(f64, f64) -> f64,
    ) -> Result<bool, ExperimentError> {
        let chunk = self.scene.speed * self.scene.time_step;
        let mut done = 0.0;
        while done < length - 1e-12 {
            let d = chunk.min(length - done);
            let s0 = self.ins.inserted_length();
            self.ins.twist(twist(s0, s0 + d));
            let t0 = Instant::now();
            let result = self.ins.step(d / self.scene.speed, self.scene.speed);
            self.step_times.push(t0.elapsed().as_secs_f64());
            match result {
                Ok(r) => {
                    self.max_tip = self.max_tip.max(r.tip_force);
                    self.max_friction = self.max_friction.max(r.friction_force);
                    self.last = r;
                }
                Err(FemError::LeftTissue { .. }) => return Ok(false),
                Err(e) => return Err(e.into()),
            }
            self.steps += 1;
            done += d;
        }
        Ok(true)
    }
}

/// Runs one trial of `scene` in `mode`; `frame_spacing` (m) spaces the snapshots.
pub fn run_trial_fem(
    scene: &Scene,
    mode: Mode,
    frame_spacing: f64,
    observer: &mut dyn Observer,
) -> Result<TrialOutcome, ExperimentError> {
    let wall = Instant::now();
    let tissue = Tissue::paper_cube(scene.cells, scene.material)?;
    let (nodes, tets) = (tissue.x.len(), tissue.mesh.tets.len());
    let target: Embedded =
        locate_rest(&tissue, &scene.target).ok_or_else(|| ExperimentError::Scenario {
            origin: scene.name.clone(),
            line: None,
            message: "the target is outside the tissue".into(),
        })?;
    let ins = Insertion::new(
        tissue,
        scene.needle,
        scene.entry,
        scene.heading,
        scene.bevel,
    )?;
    let plan = match mode {
        Mode::Open => Some(plan_rigid(scene)?),
        Mode::Closed => None,
    };
    let mut run = Run {
        scene,
        ins,
        target,
        steps: 0,
        frames: 0,
        max_tip: 0.0,
        max_friction: 0.0,
        last: needlesteer_fem::insertion::StepReport {
            tip_force: 0.0,
            friction_force: 0.0,
            cut: 0.0,
        },
        trace: Vec::new(),
        step_times: Vec::new(),
    };
    let mut controller = Controller::new(ControllerConfig::for_radius(scene.radius))?
        .with_workspace(cube_workspace());
    let mut predicted: Vec<Point3<f64>> = plan.as_ref().map(|p| p.1.clone()).unwrap_or_default();
    let mut initial_predicted = predicted.clone();
    let mut iterations = 0usize;
    let mut next_frame = 0.0;
    let termination: String = match &plan {
        Some((schedule, _, _)) => {
            let total = schedule.length();
            let mut reason = "plan_complete";
            run.snapshot(&predicted, observer)?;
            next_frame += frame_spacing;
            let rate_at = |s: f64| {
                schedule
                    .segments
                    .iter()
                    .find(|(end, _)| *end > s)
                    .map_or(0.0, |(_, r)| *r)
            };
            while run.ins.inserted_length() < total - 1e-12 {
                let s = run.ins.inserted_length();
                run.record(rate_at(s));
                let seg = (total - s).min(0.001);
                if !run.feed(seg, &|a, b| schedule.twist_between(a, b))? {
                    reason = "left_tissue";
                    break;
                }
                observer.progress(run.ins.inserted_length(), total);
                if run.ins.inserted_length() >= next_frame {
                    run.snapshot(&predicted, observer)?;
                    next_frame += frame_spacing;
                }
            }
            reason.to_string()
        }
        None => {
            let expected = (scene.target - scene.entry).norm() * 1.15;
            loop {
                let tip = run.ins.tip();
                let pose = pose_of(&tip);
                let estimate = needlesteer_control::Estimate {
                    tip: pose,
                    target: run.goal(),
                };
                let step = controller.step(&estimate)?;
                let twist = match &step {
                    Step::Insert { command, report } => {
                        predicted = helix_points(
                            &pose,
                            scene.radius,
                            command.twist_rate,
                            report.predicted_insertion,
                        );
                        command.twist_rate
                    }
                    Step::Done { .. } => 0.0,
                };
                run.record(twist);
                if run.frames == 0 {
                    initial_predicted = predicted.clone();
                }
                if run.frames == 0 || run.ins.inserted_length() >= next_frame {
                    run.snapshot(&predicted, observer)?;
                    next_frame = run.ins.inserted_length() + frame_spacing;
                }
                match step {
                    Step::Done { termination, .. } => break termination.as_str().to_string(),
                    Step::Insert { command, .. } => {
                        iterations += 1;
                        if run.ins.inserted_length() >= scene.max_insertion {
                            break Termination::LengthLimit.as_str().to_string();
                        }
                        let rate = command.twist_rate;
                        if !run.feed(command.insertion, &|a, b| rate * (b - a))? {
                            break "left_tissue".to_string();
                        }
                        observer.progress(run.ins.inserted_length(), expected);
                    }
                }
            }
        }
    };
    run.snapshot(&predicted, observer)?;
    let goal = run.goal();
    let tip = run.ins.tip();
    Ok(TrialOutcome {
        scenario: scene.name.clone(),
        mode,
        final_error_mm: (tip.position - goal).norm() * 1e3,
        nodes,
        tets,
        steps: run.steps,
        sim_time_s: run.ins.time,
        wall_time_s: wall.elapsed().as_secs_f64(),
        inserted_length_mm: run.ins.inserted_length() * 1e3,
        termination,
        controller_iterations: iterations,
        plan_error_mm: plan.as_ref().map(|p| p.2 * 1e3),
        target_displacement_mm: (goal - scene.target).norm() * 1e3,
        min_volume_ratio: run
            .ins
            .min_volume_ratio
            .min(run.ins.tissue.min_volume_ratio()),
        max_tip_force_n: run.max_tip,
        max_friction_n: run.max_friction,
        needle: run.ins.path_points(),
        target: goal,
        predicted: initial_predicted,
        grid: boundary_grid(&run.ins.tissue),
        trace: run.trace,
        step_times_s: run.step_times,
        timings: run.ins.tissue.timings,
        analyses: run.ins.tissue.symbolic_analyses(),
    })
}
/// One target of Figure 9: the final error of closed-loop control in deformable and
/// in rigid tissue.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fig9Row {
    /// Target `x`, cm.
    pub x_cm: f64,
    /// Target `z`, cm (`y = 5 cm`).
    pub z_cm: f64,
    /// Final error in the FEM tissue, mm.
    pub deformable_mm: f64,
    /// Final error in rigid tissue (the kinematic model), mm.
    pub rigid_mm: f64,
    /// Why the deformable trial ended.
    pub deformable_termination: String,
    /// Why the rigid trial ended.
    pub rigid_termination: String,
    /// How far the target moved in the FEM tissue, mm.
    pub target_displacement_mm: f64,
    /// FEM time steps.
    pub steps: usize,
    /// Smallest element volume ratio of the FEM trial.
    pub min_volume_ratio: f64,
}

/// The targets of Figure 9: the centres of an `n × n` grid over the `x, z` slice
/// `[0, 10]² cm` at `y = 5 cm`, `x`-major.
pub fn fig9_targets(n: usize) -> Vec<Point3<f64>> {
    let c = |k: usize| (k as f64 + 0.5) * 0.1 / n as f64;
    (0..n)
        .flat_map(|i| (0..n).map(move |j| Point3::new(c(i), 0.05, c(j))))
        .collect()
}

/// Figure 9: closed-loop trials toward every target of [`fig9_targets`] from Figure
/// 8's insertion (tip at `(0, 5, 5)` cm, horizontal, bevel up), in the FEM tissue with
/// `cells` hexes per side and in rigid tissue. Trials run in parallel (rayon); the
/// result does not depend on the thread count. `tick` is called after each target.
pub fn fig9(
    n: usize,
    cells: usize,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<Fig9Row>, ExperimentError> {
    use rayon::prelude::*;
    let base = Scene::builtin("fig8")?;
    fig9_targets(n)
        .par_iter()
        .map(|t| {
            let scene = Scene {
                target: *t,
                cells,
                ..base.clone()
            };
            let fem = run_trial_fem(&scene, Mode::Closed, f64::INFINITY, &mut Quiet)?;
            let mut controller = Controller::new(ControllerConfig::for_radius(scene.radius))?
                .with_workspace(cube_workspace());
            let mut rigid = RigidTissue::new(scene.start_pose(), *t, scene.radius)?
                .with_workspace(cube_workspace());
            let cfg = TrialConfig {
                max_insertion: scene.max_insertion,
                ..TrialConfig::for_radius(scene.radius)
            };
            let r = run_trial(&mut controller, &mut rigid, &cfg, &mut trial_rng(0, 0))?;
            tick();
            Ok(Fig9Row {
                x_cm: t.x * 100.0,
                z_cm: t.z * 100.0,
                deformable_mm: fem.final_error_mm,
                rigid_mm: r.final_error * 1e3,
                deformable_termination: fem.termination,
                rigid_termination: r.termination.as_str().to_string(),
                target_displacement_mm: fem.target_displacement_mm,
                steps: fem.steps,
                min_volume_ratio: fem.min_volume_ratio,
            })
        })
        .collect()
}

/// An observer that writes each frame as legacy VTK files into a directory:
/// `frame_NN_tissue.vtk` (mesh with displacement), `frame_NN_needle.vtk` (needle
/// polyline), `frame_NN_predicted.vtk` (predicted path) and `frame_NN_target.vtk`
/// (target point). Coordinates in metres.
pub struct VtkFrames {
    /// Output directory.
    pub dir: std::path::PathBuf,
    /// Files written, relative to `dir`.
    pub written: Vec<String>,
}

impl Observer for VtkFrames {
    fn frame(&mut self, f: &Frame<'_>) -> Result<(), ExperimentError> {
        use needlesteer_fem::vtk;
        let files = [
            ("tissue", vtk::tissue_vtk(&f.insertion.tissue)),
            (
                "needle",
                vtk::polydata_vtk(&[f.insertion.path_points()], &[f.insertion.tip().position]),
            ),
            ("predicted", vtk::polydata_vtk(&[f.predicted.to_vec()], &[])),
            ("target", vtk::polydata_vtk(&[], &[f.target])),
        ];
        for (what, text) in files {
            let name = format!("frame_{:02}_{what}.vtk", f.index);
            let path = self.dir.join(&name);
            vtk::write(&path, &text).map_err(|e| ExperimentError::Io {
                path: path.display().to_string(),
                source: e,
            })?;
            self.written.push(name);
        }
        Ok(())
    }
}
