//! The `tissue` and `calibrate-needle` commands (deformable-tissue FEM simulator).
//! Inputs in cm, results in mm; the simulator is SI.

use crate::args::{CalibrateArgs, ModeName, TissueArgs};
use crate::input_error;
use crate::outln;
use crate::study::{lib_err, progress};
use anyhow::Result;
use indicatif::ProgressBar;
use needlesteer_experiments::deformable::{self, Frame, Mode, Observer, Scene, VtkFrames};
use needlesteer_experiments::{figures, paper, report, ExperimentError};
use needlesteer_fem::calibration::{self, CalibrationSetup};
use std::path::Path;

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
    fn new(label: &str, vtk: Option<VtkFrames>, show: bool) -> Self {
        let bar = show.then(|| progress(100, label, "mm inserted"));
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

/// Runs one trial of `scene`; with `out`, writes `trial.png`, `trace.csv` and
/// `result.json` there (and VTK frames if `vtk`). A progress bar shows if `bar` and
/// stderr is a terminal.
pub fn run_one(
    scene: &Scene,
    mode: Mode,
    out: Option<&Path>,
    vtk: bool,
    bar: bool,
) -> Result<deformable::TrialOutcome> {
    if let Some(dir) = out {
        std::fs::create_dir_all(dir)
            .map_err(|e| input_error!("cannot create --out '{}': {e}", dir.display()))?;
        // A previous result must not look like this run's.
        let _ = std::fs::remove_file(dir.join("result.json"));
    }
    let frames = match out {
        Some(dir) if vtk => Some(VtkFrames {
            dir: dir.to_path_buf(),
            written: Vec::new(),
        }),
        _ => None,
    };
    let mut watch = Watch::new(&format!("{} {}", scene.name, mode.as_str()), frames, bar);
    let r = deformable::run_trial_fem(scene, mode, 0.02, &mut watch).map_err(lib_err)?;
    if let Some(pb) = &watch.bar {
        pb.finish_and_clear();
    }
    if let Some(dir) = out {
        let title = format!(
            "{} {} ({} nodes): final error {:.2} mm",
            scene.name,
            mode.as_str(),
            r.nodes,
            r.final_error_mm
        );
        figures::deformable_trial(&dir.join("trial.png"), &title, &r).map_err(lib_err)?;
        paper::write_records_csv(&dir.join("trace.csv"), &r.trace).map_err(lib_err)?;
        paper::write_json(&dir.join("result.json"), &r).map_err(lib_err)?;
    }
    Ok(r)
}

/// The deformable-tissue part of `reproduce`: the Figure 8 and Figure 1 trials (both
/// modes) and the calibration; in full mode also the trials at half the mesh spacing,
/// the calibration there, and Figure 9. Writes under `out/tissue`; returns the report
/// section.
pub fn reproduce_section(out: &Path, quick: bool) -> Result<String> {
    use rayon::prelude::*;
    let dir = out.join("tissue");
    let scenes = [
        Scene::builtin("fig8").map_err(lib_err)?,
        Scene::builtin("fig1").map_err(lib_err)?,
    ];
    let jobs: Vec<(usize, Mode, usize)> = [8usize]
        .into_iter()
        .chain((!quick).then_some(16))
        .flat_map(|cells| {
            (0..scenes.len()).flat_map(move |k| [(k, Mode::Closed, cells), (k, Mode::Open, cells)])
        })
        .collect();
    let results: Vec<deformable::TrialOutcome> = jobs
        .par_iter()
        .map(|(k, mode, cells)| {
            let scene = Scene {
                cells: *cells,
                ..scenes[*k].clone()
            };
            let sub = dir.join(format!("{}-{}-{}cells", scene.name, mode.as_str(), cells));
            run_one(&scene, *mode, Some(&sub), false, false)
        })
        .collect::<Result<_>>()?;
    let pick = |cells: usize| -> Vec<(deformable::TrialOutcome, deformable::TrialOutcome)> {
        jobs.iter()
            .zip(&results)
            .filter(|((_, m, c), _)| *c == cells && *m == Mode::Closed)
            .map(|((k, _, _), closed)| {
                let open = jobs
                    .iter()
                    .zip(&results)
                    .find(|((k2, m2, c2), _)| k2 == k && *m2 == Mode::Open && *c2 == cells)
                    .map(|(_, r)| r.clone())
                    .expect("both modes run");
                (closed.clone(), open)
            })
            .collect()
    };
    let trials = pick(8)
        .into_iter()
        .zip(&scenes)
        .map(|((c, o), sc)| (c, o, sc.paper_mm))
        .collect();
    let refined = if quick { Vec::new() } else { pick(16) };
    let mut calibration = Vec::new();
    for cells in [8usize].into_iter().chain((!quick).then_some(16)) {
        let setup = CalibrationSetup {
            cells,
            ..CalibrationSetup::default()
        };
        let c = calibration::free_insertion(&setup)?;
        calibration.push((cells, c.fit.radius * 100.0, c.bevel_radius * 100.0));
    }
    let mut figures = Vec::new();
    for sc in &scenes {
        for mode in [Mode::Closed, Mode::Open] {
            figures.push((
                format!(
                    "{} ({}), {} loop, 729 nodes",
                    match sc.name.as_str() {
                        "fig8" => "Figure 8",
                        "fig1" => "Figure 1",
                        other => other,
                    },
                    sc.description,
                    mode.as_str()
                ),
                format!("tissue/{}-{}-8cells/trial.png", sc.name, mode.as_str()),
            ));
        }
    }
    let fig9 = if quick {
        None
    } else {
        let s = fig9(8, &dir.join("fig9"))?;
        figures.push((
            "Figure 9: final error over the x, z slice at y = 5 cm, deformable vs rigid".into(),
            "tissue/fig9/fig9.png".into(),
        ));
        Some(fig9_line(&s))
    };
    Ok(report::deformable_markdown(&report::DeformableReport {
        trials,
        refined,
        calibration,
        poisson_ratio: scenes[0].material.poisson_ratio,
        fig9,
        figures,
    }))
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
    let r = run_one(&scene, mode, a.out.as_deref(), true, true)?;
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

/// Summary of a Figure 9 run (errors in mm).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Fig9Summary {
    /// Targets per side.
    pub grid: usize,
    /// Mean and median final error in deformable tissue, mm.
    pub deformable_mean_mm: f64,
    /// Median, mm.
    pub deformable_median_mm: f64,
    /// Mean final error in rigid tissue, mm.
    pub rigid_mean_mm: f64,
    /// Median, mm.
    pub rigid_median_mm: f64,
    /// Targets where both reach within 1 mm.
    pub both_within_1mm: usize,
    /// Smallest element volume ratio over all FEM trials.
    pub min_volume_ratio: f64,
    /// Wall time, s.
    pub wall_time_s: f64,
}

fn mean_median(v: &[f64]) -> (f64, f64) {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let mean = s.iter().sum::<f64>() / s.len().max(1) as f64;
    let median = if s.is_empty() {
        f64::NAN
    } else if s.len() % 2 == 1 {
        s[s.len() / 2]
    } else {
        0.5 * (s[s.len() / 2 - 1] + s[s.len() / 2])
    };
    (mean, median)
}

/// One line describing a Figure 9 summary.
pub fn fig9_line(s: &Fig9Summary) -> String {
    format!(
        "fig9 ({0}x{0} targets at y = 5 cm): deformable mean {1:.2} mm (median {2:.2}), rigid mean {3:.2} mm (median {4:.2}); {5} targets within 1 mm in both; {6:.0} s",
        s.grid,
        s.deformable_mean_mm,
        s.deformable_median_mm,
        s.rigid_mean_mm,
        s.rigid_median_mm,
        s.both_within_1mm,
        s.wall_time_s
    )
}

/// Runs Figure 9 on an `n × n` grid and writes `fig9.csv`, `fig9.json` and
/// `fig9.png` into `out`.
pub fn fig9(n: usize, out: &Path) -> Result<Fig9Summary> {
    std::fs::create_dir_all(out)
        .map_err(|e| input_error!("cannot create --out '{}': {e}", out.display()))?;
    let t0 = std::time::Instant::now();
    let bar = progress(n * n, "fig9", "targets");
    let tick = || bar.inc(1);
    let rows = deformable::fig9(n, 8, &tick).map_err(lib_err)?;
    bar.finish_and_clear();
    let def: Vec<f64> = rows.iter().map(|r| r.deformable_mm).collect();
    let rig: Vec<f64> = rows.iter().map(|r| r.rigid_mm).collect();
    let (dm, dmed) = mean_median(&def);
    let (rm, rmed) = mean_median(&rig);
    let s = Fig9Summary {
        grid: n,
        deformable_mean_mm: dm,
        deformable_median_mm: dmed,
        rigid_mean_mm: rm,
        rigid_median_mm: rmed,
        both_within_1mm: rows
            .iter()
            .filter(|r| r.deformable_mm <= 1.0 && r.rigid_mm <= 1.0)
            .count(),
        min_volume_ratio: rows
            .iter()
            .map(|r| r.min_volume_ratio)
            .fold(f64::INFINITY, f64::min),
        wall_time_s: t0.elapsed().as_secs_f64(),
    };
    paper::write_records_csv(&out.join("fig9.csv"), &rows).map_err(lib_err)?;
    let x: Vec<f64> = rows.iter().map(|r| r.x_cm).collect();
    let z: Vec<f64> = rows.iter().map(|r| r.z_cm).collect();
    figures::accuracy_images(
        &out.join("fig9.png"),
        &x,
        &z,
        [
            ("(a) deformable tissue (FEM), final error", &def),
            ("(b) rigid tissue, final error", &rig),
        ],
        10.0 / n as f64,
        50.0,
    )
    .map_err(lib_err)?;
    paper::write_json(&out.join("fig9.json"), &s).map_err(lib_err)?;
    Ok(s)
}
