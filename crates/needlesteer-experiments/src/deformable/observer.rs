//! Watching a deformable trial: progress, snapshots (VTK frames), and the per-refresh
//! trace. Positions in the trace are in mm, snapshots in m.

use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::{Estimate, Step, Termination};
use needlesteer_fem::{FemPlant, Insertion, Tissue};
use needlesteer_math::{kinematics::advance, Pose};
use needlesteer_sim::Plant;
use serde::Serialize;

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
    /// Whether this is the trial's last snapshot (at its end).
    pub last: bool,
}

/// Watches a trial: progress and snapshots.
pub trait Observer {
    /// `inserted` of about `expected` metres are done.
    fn progress(&mut self, _inserted: f64, _expected: f64) {}
    /// A snapshot at the start, every `frame_spacing` of insertion (if one is given),
    /// and at the end.
    fn frame(&mut self, _frame: &Frame<'_>) -> Result<(), ExperimentError> {
        Ok(())
    }
}

/// An observer that does nothing.
pub struct Quiet;
impl Observer for Quiet {}

/// Points along the helix from `pose` with `twist` (rad/m) over `length` (m).
pub(crate) fn helix_points(pose: &Pose, radius: f64, twist: f64, length: f64) -> Vec<Point3<f64>> {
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
    let n = t.mesh().cells + 1;
    let id = |i: usize, j: usize, k: usize| (i * n + j) * n + k;
    let mut lines = Vec::new();
    let ends = [0, n - 1];
    for a in 0..n {
        for &e in &ends {
            // Lines along each axis on the two faces normal to each other axis.
            let mut push = |f: &dyn Fn(usize) -> usize| {
                lines.push((0..n).map(|s| t.positions()[f(s)]).collect())
            };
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
            ("tissue", vtk::tissue_vtk(f.insertion.tissue())),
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

/// The adapter between the trial runner and a deformable trial's [`Observer`]: records
/// a trace row at every refresh, hands out snapshots every `frame_spacing` of insertion
/// (and at the start and the end), reports progress, and keeps the predicted path.
pub(crate) struct Recorder<'a> {
    pub(crate) user: &'a mut dyn Observer,
    pub(crate) radius: f64,
    pub(crate) frame_spacing: Option<f64>,
    pub(crate) expected: f64,
    /// The predicted path: the selected helix (closed loop) or the plan (open loop).
    pub(crate) predicted: Vec<Point3<f64>>,
    /// Whether `predicted` follows the controller's selection.
    pub(crate) follow_selection: bool,
    pub(crate) initial_predicted: Vec<Point3<f64>>,
    pub(crate) trace: Vec<TissueTraceRow>,
    next_frame: f64,
    frames: usize,
    /// The first error an observer returned: it stops the trial, and the trial returns
    /// it.
    pub(crate) error: Option<ExperimentError>,
}

impl<'a> Recorder<'a> {
    pub(crate) fn new(
        user: &'a mut dyn Observer,
        radius: f64,
        frame_spacing: Option<f64>,
        expected: f64,
        predicted: Vec<Point3<f64>>,
        follow_selection: bool,
    ) -> Self {
        Self {
            user,
            radius,
            frame_spacing,
            expected,
            predicted,
            follow_selection,
            initial_predicted: Vec::new(),
            trace: Vec::new(),
            next_frame: 0.0,
            frames: 0,
            error: None,
        }
    }

    fn snapshot(&mut self, plant: &FemPlant, last: bool) {
        let frame = Frame {
            index: self.frames,
            insertion: plant.insertion(),
            target: plant.target(),
            predicted: &self.predicted,
            last,
        };
        if let Err(e) = self.user.frame(&frame) {
            self.error.get_or_insert(e);
        }
        self.frames += 1;
    }

    fn record(&mut self, plant: &FemPlant, twist: f64) {
        let truth = plant.truth();
        let (tip, goal) = (truth.tip * 1e3, truth.target * 1e3);
        let last = plant.last_step();
        self.trace.push(TissueTraceRow {
            inserted_mm: truth.inserted * 1e3,
            tip_x_mm: tip.x,
            tip_y_mm: tip.y,
            tip_z_mm: tip.z,
            target_x_mm: goal.x,
            target_y_mm: goal.y,
            target_z_mm: goal.z,
            distance_mm: (tip - goal).norm(),
            twist_rad_per_m: twist,
            tip_force_n: last.tip_force,
            friction_n: last.friction_force,
        });
    }
}

impl needlesteer_sim::Observer<FemPlant> for Recorder<'_> {
    fn stop(&self) -> bool {
        self.error.is_some() || crate::interrupt::requested()
    }

    fn refresh(&mut self, plant: &FemPlant, estimate: &Estimate, step: &Step) {
        let twist = match step {
            Step::Insert { command, report } => {
                if self.follow_selection {
                    self.predicted = helix_points(
                        &estimate.tip,
                        self.radius,
                        command.twist_rate,
                        report.predicted_insertion,
                    );
                }
                command.twist_rate
            }
            Step::Done { .. } => 0.0,
        };
        self.record(plant, twist);
        if self.frames == 0 {
            self.initial_predicted = self.predicted.clone();
        }
        let inserted = plant.insertion().inserted_length();
        if self.frames == 0 || inserted >= self.next_frame {
            self.snapshot(plant, false);
            self.next_frame = self.frame_spacing.map_or(f64::INFINITY, |s| inserted + s);
        }
    }

    fn substep(&mut self, plant: &FemPlant, _command: &needlesteer_control::Command, _: usize) {
        self.user
            .progress(plant.insertion().inserted_length(), self.expected);
    }

    fn finish(&mut self, plant: &FemPlant, _termination: Termination) {
        self.snapshot(plant, true);
    }
}
