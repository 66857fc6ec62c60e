//! The `tissue` and `calibrate-needle` commands (deformable-tissue FEM simulator).
//! Inputs in cm, results in mm; the simulator is SI.

use crate::args::{CalibrateArgs, ModeName, TissueArgs};
use crate::input_error;
use crate::outln;
use crate::progress::bar;
use anyhow::Result;
use indicatif::ProgressBar;
use needlesteer_experiments::deformable::{self, Frame, Mode, Observer, Scene, VtkFrames};
use needlesteer_experiments::ExperimentError;
use needlesteer_fem::calibration::{self, CalibrationSetup};

/// Loads `fig8`, `fig1` or a scene file.
pub fn load_scene(name: &str) -> Result<Scene> {
    if name.ends_with(".toml") {
        let text = std::fs::read_to_string(name)
            .map_err(|e| input_error!("cannot read --scenario '{name}': {e}"))?;
        Ok(Scene::parse(&text, name)?)
    } else {
        Ok(Scene::builtin(name)?)
    }
}

/// A progress bar in mm of insertion, on a terminal only; also writes VTK frames.
struct Watch {
    bar: Option<ProgressBar>,
    vtk: Option<VtkFrames>,
}

impl Watch {
    fn new(label: &str, vtk: Option<VtkFrames>, show: bool) -> Self {
        let bar = show.then(|| bar(100, label, "mm inserted"));
        Self { bar, vtk }
    }
}

impl Watch {
    fn done(&self) {
        if let Some(pb) = &self.bar {
            pb.finish_and_clear();
        }
    }
}

impl Observer for Watch {
    fn progress(&mut self, inserted: f64, expected: f64) {
        if let Some(pb) = &self.bar {
            let mm = (inserted * 1e3).round() as u64;
            pb.set_length(((expected * 1e3).round() as u64).max(mm));
            pb.set_position(mm);
        }
    }
    fn frame(&mut self, f: &Frame<'_>) -> Result<(), ExperimentError> {
        match &mut self.vtk {
            Some(v) => v.frame(f),
            None => Ok(()),
        }
    }
}

/// `needlesteer tissue`.
pub fn tissue(a: &TissueArgs) -> Result<()> {
    let mut scene = load_scene(&a.scenario)?;
    a.overrides
        .library()
        .apply_to(&mut scene.controller, &mut scene.estimator);
    scene.controller.validate()?;
    if let Some(c) = a.cells {
        scene.cells = c as usize;
    }
    if let Some(h) = a.time_step {
        if !(h > 0.0 && h <= 1.0) {
            return Err(input_error!(
                "invalid --time-step {}: expected a step in (0, 1] s",
                crate::show(h)
            ));
        }
        scene.time_step = h;
        scene.check_step_count("--time-step")?;
    }
    let mode = match a.mode {
        ModeName::Closed => Mode::Closed,
        ModeName::Open => Mode::Open,
    };
    let label = format!("{} {}", scene.name, mode.as_str());
    let r = match &a.out {
        Some(dir) => {
            let frames = VtkFrames {
                dir: dir.clone(),
                written: Vec::new(),
            };
            let mut watch = Watch::new(&label, Some(frames), true);
            let r = deformable::write_trial(&scene, mode, dir, &mut watch);
            watch.done();
            r?
        }
        None => {
            let mut watch = Watch::new(&label, None, true);
            let r = deformable::run_trial_fem(&scene, mode, Some(0.02), &mut watch);
            watch.done();
            r?
        }
    };
    if a.json {
        outln!("{}", serde_json::to_string(&r)?);
    } else {
        outln!(
            "{} {}: final error {:.2} mm after {:.1} mm inserted ({}), target moved {:.2} mm",
            r.scenario,
            r.mode.as_str(),
            r.final_error_mm,
            r.inserted_length_mm,
            r.termination,
            r.target_displacement_mm
        );
        outln!(
            "  {} nodes, {} tets, {} steps: {:.2} s simulated in {:.2} s wall ({:.0} steps/s); min volume ratio {:.3}; max tip force {:.2} N, max friction {:.2} N",
            r.nodes,
            r.tets,
            r.steps,
            r.sim_time_s,
            r.wall_time_s,
            r.steps as f64 / r.wall_time_s.max(1e-9),
            r.min_volume_ratio,
            r.max_tip_force_n,
            r.max_friction_n
        );
        if let Some(dir) = &a.out {
            outln!(
                "  wrote {}/trial.png, trace.csv, result.json and VTK frames",
                dir.display()
            );
        }
    }
    Ok(())
}

/// `needlesteer calibrate-needle`.
pub fn calibrate(a: &CalibrateArgs) -> Result<()> {
    let setup = CalibrationSetup {
        cells: a.cells as usize,
        ..CalibrationSetup::default()
    };
    let t0 = std::time::Instant::now();
    let c = if a.tune {
        calibration::tune(&setup, 0.05, 0.0001, 6)
    } else {
        calibration::free_insertion(&setup)
    }
    .map_err(anyhow::Error::new)?;
    let wall = t0.elapsed().as_secs_f64();
    if a.json {
        outln!(
            "{}",
            serde_json::json!({
                "radius_cm": c.fit.radius * 100.0,
                "fit_rms_mm": c.fit.rms * 1e3,
                "bevel_radius_cm": c.bevel_radius * 100.0,
                "inserted_length_cm": c.inserted_length * 100.0,
                "points": c.points,
                "steps": c.steps,
                "cells": setup.cells,
                "wall_time_s": wall,
            })
        );
    } else {
        outln!(
            "turning radius {:.3} cm (circle fit to {} path points beyond 1 cm, rms {:.3} mm) after {:.1} cm of free insertion; bevel radius r_b = {:.3} cm; {} hexes per side, {:.1} s",
            c.fit.radius * 100.0,
            c.points,
            c.fit.rms * 1e3,
            c.inserted_length * 100.0,
            c.bevel_radius * 100.0,
            setup.cells,
            wall
        );
    }
    Ok(())
}
