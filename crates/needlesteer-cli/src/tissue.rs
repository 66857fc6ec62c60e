//! The `tissue` and `calibrate-needle` commands (deformable-tissue FEM simulator).
//! Inputs in cm, results in mm; the simulator is SI.

use crate::args::{CalibrateArgs, ModeName, TissueArgs};
use crate::input_error;
use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use needlesteer_experiments::deformable::{self, Frame, Mode, Observer, Scene, VtkFrames};
use needlesteer_experiments::{figures, paper, ExperimentError};
use needlesteer_fem::calibration::{self, CalibrationSetup};
use std::io::IsTerminal;
use std::path::Path;

/// Scene problems are the user's input; everything else is ours.
fn lib_err(e: ExperimentError) -> anyhow::Error {
    match e {
        ExperimentError::Scenario { .. } => input_error!("{e}"),
        other => anyhow::Error::new(other),
    }
}

/// Loads `fig8`, `fig1` or a scene file.
pub fn load_scene(name: &str) -> Result<Scene> {
    if name.ends_with(".toml") {
        let text = std::fs::read_to_string(name)
            .map_err(|e| input_error!("cannot read --scenario '{name}': {e}"))?;
        Scene::parse(&text, name).map_err(lib_err)
    } else {
        Scene::builtin(name).map_err(lib_err)
    }
}

/// A progress bar in mm of insertion, on a terminal only; also writes VTK frames.
struct Watch {
    bar: Option<ProgressBar>,
    vtk: Option<VtkFrames>,
}

impl Watch {
    fn new(label: &str, vtk: Option<VtkFrames>) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let pb = ProgressBar::new(100);
            if let Ok(style) = ProgressStyle::with_template(
                "{prefix:>12} [{bar:40}] {pos}/{len} mm inserted, {elapsed} elapsed, ETA {eta}",
            ) {
                pb.set_style(style.progress_chars("=> "));
            }
            pb.set_prefix(label.to_string());
            pb
        });
        Self { bar, vtk }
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

/// Runs one trial of `scene` with optional output directory; prints nothing.
pub fn run_one(scene: &Scene, mode: Mode, out: Option<&Path>) -> Result<deformable::TrialOutcome> {
    let vtk = match out {
        Some(dir) => {
            std::fs::create_dir_all(dir)
                .map_err(|e| input_error!("cannot create --out '{}': {e}", dir.display()))?;
            // A previous result must not look like this run's.
            let _ = std::fs::remove_file(dir.join("result.json"));
            Some(VtkFrames {
                dir: dir.to_path_buf(),
                written: Vec::new(),
            })
        }
        None => None,
    };
    let mut watch = Watch::new(&format!("{} {}", scene.name, mode.as_str()), vtk);
    let r = deformable::run_trial_fem(scene, mode, 0.02, &mut watch).map_err(lib_err)?;
    if let Some(pb) = &watch.bar {
        pb.finish_and_clear();
    }
    if let Some(dir) = out {
        let title = format!(
            "{} {}: final error {:.2} mm",
            scene.name,
            mode.as_str(),
            r.final_error_mm
        );
        figures::deformable_trial(&dir.join("trial.png"), &title, &r).map_err(lib_err)?;
        paper::write_records_csv(&dir.join("trace.csv"), &r.trace).map_err(lib_err)?;
        paper::write_json(&dir.join("result.json"), &r).map_err(lib_err)?;
    }
    Ok(r)
}

/// `needlesteer tissue`.
pub fn tissue(a: &TissueArgs) -> Result<()> {
    let mut scene = load_scene(&a.scenario)?;
    if let Some(c) = a.cells {
        scene.cells = c as usize;
    }
    if let Some(h) = a.time_step {
        if !(h > 0.0 && h <= 1.0) {
            return Err(input_error!(
                "invalid --time-step {h}: expected a step in (0, 1] s"
            ));
        }
        scene.time_step = h;
    }
    let mode = match a.mode {
        ModeName::Closed => Mode::Closed,
        ModeName::Open => Mode::Open,
    };
    let r = run_one(&scene, mode, a.out.as_deref())?;
    if a.json {
        println!("{}", serde_json::to_string(&r)?);
    } else {
        println!(
            "{} {}: final error {:.2} mm after {:.1} mm inserted ({}), target moved {:.2} mm",
            r.scenario,
            r.mode.as_str(),
            r.final_error_mm,
            r.inserted_length_mm,
            r.termination,
            r.target_displacement_mm
        );
        println!(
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
            println!(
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
    .map_err(|e| anyhow::Error::new(e))?;
    let wall = t0.elapsed().as_secs_f64();
    if a.json {
        println!(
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
        println!(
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
