//! Deformable-tissue outputs: a trial written to a folder (picture, trace, result), the
//! Figure 9 summary and files, and the deformable section of the report.

use super::fig9::fig9;
use super::observer::{Observer, Quiet};
use super::scene::{Mode, Scene};
use super::trial::{run_trial_fem, TrialOutcome};
use crate::paper::{create_dir, write_json, write_records_csv};
use crate::progress::Progress;
use crate::stats::{mean, median};
use crate::{figures, report, ExperimentError};
use needlesteer_fem::calibration::{self, CalibrationSetup};
use needlesteer_fem::mesh::{DEFAULT_CELLS, SWEEP_CELLS};
use std::path::Path;

/// Insertion between the snapshots a written trial keeps for the viewer, m (the VTK
/// frames stay 2 cm apart).
pub const VIEW_FRAME_SPACING: f64 = 0.0025;

/// Runs one trial of `scene` in `mode` and writes `trial.png` (Figure 8 style),
/// `trace.csv`, `result.json` and the viewer's `view.json` (a snapshot every 2.5 mm)
/// into `dir`; `observer` sees snapshots every 2 cm. A previous `result.json` is removed
/// first, so it never looks like this run's.
pub fn write_trial(
    scene: &Scene,
    mode: Mode,
    dir: &Path,
    observer: &mut dyn Observer,
) -> Result<TrialOutcome, ExperimentError> {
    create_dir(dir)?;
    let _ = std::fs::remove_file(dir.join("result.json"));
    let tissue = needlesteer_fem::Tissue::paper_cube(scene.cells, scene.material)?;
    let mut recorder = crate::view::FemRecorder::new(&tissue, observer, 0.02)?;
    let r = run_trial_fem(scene, mode, Some(VIEW_FRAME_SPACING), &mut recorder)?;
    let summary = format!(
        "{} {}: {} after {:.1} mm, final error {:.2} mm",
        scene.name,
        mode.as_str(),
        r.termination,
        r.inserted_length_mm,
        r.final_error_mm
    );
    crate::view::write_dataset(
        dir,
        &crate::view::Dataset::Trial(
            recorder.finish(format!("{} {}", scene.name, mode.as_str()), summary),
        ),
    )?;
    let title = format!(
        "{} {} ({} nodes): final error {:.2} mm",
        scene.name,
        mode.as_str(),
        r.nodes,
        r.final_error_mm
    );
    figures::deformable_trial(&dir.join("trial.png"), &title, &r)?;
    write_records_csv(&dir.join("trace.csv"), &r.trace)?;
    write_json(&dir.join("result.json"), &r)?;
    Ok(r)
}

/// The deformable-tissue part of `reproduce`: the Figure 8 and Figure 1 trials (both
/// modes), the calibration, the noisy-imaging, sensing and torsion trials; in full mode
/// also the trials at half the mesh spacing, the calibration there, Figure 9 and the
/// mesh-convergence table. Writes under `out/tissue`; returns the report section.
pub fn reproduce_section(
    out: &Path,
    quick: bool,
    progress: &dyn Progress,
) -> Result<String, ExperimentError> {
    let dir = out.join("tissue");
    let scenes = [Scene::builtin("fig8")?, Scene::builtin("fig1")?];
    let meshes = section_meshes(quick);
    // The trials on every mesh (the 16-cell ones run longest) beside everything else
    // of the section, so that both cores stay busy to the end.
    let (all, side) = rayon::join(
        || trial_pairs(&scenes, &meshes, &dir),
        || side_studies(&meshes, &dir, quick, progress),
    );
    let all = all?;
    let side = side?;
    let errors = |v: &[TrialOutcome]| v.iter().map(|t| t.final_error_mm).collect::<Vec<_>>();
    let mut pairs = all.clone().into_iter();
    let trials = pairs
        .by_ref()
        .take(scenes.len())
        .zip(&scenes)
        .map(|((c, o), sc)| (c, o, sc.paper_mm))
        .collect();
    let refined = pairs.collect();
    let convergence = (!quick).then(|| convergence_of(&meshes, &all, &side.calibration));
    if let Some(c) = &convergence {
        crate::paper::write_json(&dir.join("mesh-convergence.json"), c)?;
    }
    let convergence = convergence.as_ref().map(super::convergence_markdown);
    let mut figures = trial_figures(&scenes);
    let fig9 = side.fig9.map(|s| {
        figures.push((
            "Figure 9: final error over the x, z slice at y = 5 cm, deformable vs rigid".into(),
            "tissue/fig9/fig9.png".into(),
        ));
        s.to_string()
    });
    Ok(report::deformable_markdown(&report::DeformableReport {
        trials,
        refined,
        calibration: side.calibration,
        material: scenes[0].material,
        threads: rayon::current_num_threads(),
        fig9,
        imaging: Some((errors(&side.imaging.0), errors(&side.imaging.1))),
        ultrasound: Some((errors(&side.ultrasound.0), errors(&side.ultrasound.1))),
        sensing: side.sensing,
        scenes: report::SensingScenes::builtin()?,
        torsion_eta_deg_per_r: TORSION_LAG_ETA_DEG_PER_R,
        convergence,
        figures,
    }))
}

/// The meshes of the section (hexes per side): the default first, then (full mode)
/// the other meshes of the convergence study, finest first.
fn section_meshes(quick: bool) -> Vec<usize> {
    let mut meshes = vec![DEFAULT_CELLS];
    if !quick {
        let mut others: Vec<usize> = super::CONVERGENCE_CELLS
            .into_iter()
            .filter(|&c| c != DEFAULT_CELLS)
            .collect();
        others.sort_unstable_by(|a, b| b.cmp(a));
        meshes.extend(others);
    }
    meshes
}

/// The trials without and with the Kalman filter, seed by seed.
type ImagingTrials = (Vec<TrialOutcome>, Vec<TrialOutcome>);

/// The section's studies beside the closed- and open-loop trials.
struct SideStudies {
    /// Per mesh: hexes per side, turning radius (cm), bevel radius (cm).
    calibration: Vec<(usize, f64, f64)>,
    imaging: ImagingTrials,
    ultrasound: ImagingTrials,
    sensing: Vec<(String, TrialOutcome)>,
    fig9: Option<Fig9Summary>,
}

/// Runs the calibration on every mesh of `meshes`, the noisy-imaging and ultrasound
/// seeds, the sensing trials and (full mode) Figure 9, in parallel, writing under
/// `dir`.
fn side_studies(
    meshes: &[usize],
    dir: &Path,
    quick: bool,
    progress: &dyn Progress,
) -> Result<SideStudies, ExperimentError> {
    use rayon::prelude::*;
    let seeds = if quick { 2 } else { IMAGING_SEEDS };
    let calibration = meshes
        .par_iter()
        .map(|&cells| {
            let setup = CalibrationSetup {
                cells,
                ..CalibrationSetup::default()
            };
            let c = calibration::free_insertion(&setup)?;
            Ok((cells, c.fit.radius * 100.0, c.bevel_radius * 100.0))
        })
        .collect::<Result<Vec<_>, ExperimentError>>()?;
    let (imaging, (ultrasound, sensing)) = rayon::join(
        || imaging_pair("fig8-imaging", dir, seeds),
        || {
            rayon::join(
                || imaging_pair("fig8-ultrasound", dir, seeds),
                sensing_trials,
            )
        },
    );
    let fig9 = if quick {
        None
    } else {
        Some(write_fig9(8, &dir.join("fig9"), progress)?)
    };
    Ok(SideStudies {
        calibration,
        imaging: imaging?,
        ultrasound: ultrasound?,
        sensing: sensing?,
        fig9,
    })
}

/// The mesh-convergence table of the section's trials `all` ((closed, open) pairs of
/// Figure 8 and Figure 1, mesh-major over `meshes`) and its `calibration`.
fn convergence_of(
    meshes: &[usize],
    all: &[(TrialOutcome, TrialOutcome)],
    calibration: &[(usize, f64, f64)],
) -> super::Convergence {
    let runs: Vec<super::MeshRuns> = meshes
        .iter()
        .enumerate()
        .map(|(k, &cells)| {
            let (f8, f1) = (&all[2 * k], &all[2 * k + 1]);
            super::MeshRuns {
                cells,
                closed: [vec![f8.0.clone()], vec![f1.0.clone()]],
                open: [f8.1.clone(), f1.1.clone()],
                radius_cm: calibration[k].1,
            }
        })
        .collect();
    super::convergence_table(&runs)
}

/// The band rate lag compensation is given in the torsion trial, deg per r: the
/// torsion scene's band (it cannot be estimated without an imaged roll).
pub const TORSION_LAG_ETA_DEG_PER_R: f64 = 6.0;

/// The realistic-sensing and torsion trials of the report, on the scenes' own (the
/// default) mesh: Figure 8 under ultrasound in open loop and in closed loop on the raw
/// images and through the Kalman filter, and with shaft torsion closed, with and
/// without lag compensation given [`TORSION_LAG_ETA_DEG_PER_R`]; in parallel.
pub fn sensing_trials() -> Result<Vec<(String, TrialOutcome)>, ExperimentError> {
    use needlesteer_control::EstimatorKind;
    use rayon::prelude::*;
    let us = Scene::builtin("fig8-ultrasound")?;
    let tor = Scene::builtin("fig8-torsion")?;
    let with = |base: &Scene, kind: EstimatorKind, lag: bool| {
        let mut s = base.clone();
        s.estimator.kind = kind;
        s.controller.lag_compensation = lag;
        s.controller.lag_eta_deg_per_r = lag.then_some(TORSION_LAG_ETA_DEG_PER_R);
        s
    };
    let jobs: Vec<(&str, Scene, Mode)> = vec![
        ("ultrasound, open loop", us.clone(), Mode::Open),
        (
            "ultrasound, closed loop, raw images",
            with(&us, EstimatorKind::None, false),
            Mode::Closed,
        ),
        (
            "ultrasound, closed loop, Kalman filter",
            with(&us, EstimatorKind::Kalman, false),
            Mode::Closed,
        ),
        (
            "torsion, closed loop",
            with(&tor, EstimatorKind::None, false),
            Mode::Closed,
        ),
        (
            "torsion, closed loop, lag compensation",
            with(&tor, EstimatorKind::None, true),
            Mode::Closed,
        ),
    ];
    jobs.par_iter()
        .map(|(label, scene, mode)| {
            let t = run_trial_fem(scene, *mode, None, &mut Quiet)?;
            Ok((label.to_string(), t))
        })
        .collect()
}

/// Imaging seeds of the noisy Figure 8 study (full mode; quick mode runs 2).
pub const IMAGING_SEEDS: u64 = 8;

/// The noisy-imaging scene `name` on the sweep mesh ([`SWEEP_CELLS`]), closed loop,
/// on the raw images and through the Kalman filter, for `seeds` imaging seeds (the
/// scene's seed and those after it); the first seed's trials are written under `dir`.
/// The trials, without and with the filter, seed by seed.
fn imaging_pair(
    name: &str,
    dir: &Path,
    seeds: u64,
) -> Result<(Vec<TrialOutcome>, Vec<TrialOutcome>), ExperimentError> {
    use needlesteer_control::EstimatorKind;
    use rayon::prelude::*;
    let base = Scene {
        cells: SWEEP_CELLS,
        ..Scene::builtin(name)?
    };
    let jobs: Vec<(u64, EstimatorKind)> = (0..seeds)
        .flat_map(|i| [(i, EstimatorKind::None), (i, EstimatorKind::Kalman)])
        .collect();
    let trials: Vec<TrialOutcome> = jobs
        .par_iter()
        .map(|&(i, kind)| {
            let mut scene = base.clone();
            scene.estimator.kind = kind;
            scene.seed = base.seed + i;
            let r = if i == 0 {
                let file = match kind {
                    EstimatorKind::None => format!("{name}-closed-raw"),
                    EstimatorKind::Kalman => format!("{name}-closed-kalman"),
                };
                write_trial(&scene, Mode::Closed, &dir.join(file), &mut Quiet)?
            } else {
                run_trial_fem(&scene, Mode::Closed, None, &mut Quiet)?
            };
            Ok(r)
        })
        .collect::<Result<_, ExperimentError>>()?;
    Ok((
        trials.iter().step_by(2).cloned().collect(),
        trials.iter().skip(1).step_by(2).cloned().collect(),
    ))
}

/// Closed- and open-loop trials of every scene on every mesh (hexes per side), run in
/// parallel and written under `dir`: the (closed, open) pairs, mesh-major.
fn trial_pairs(
    scenes: &[Scene],
    meshes: &[usize],
    dir: &Path,
) -> Result<Vec<(TrialOutcome, TrialOutcome)>, ExperimentError> {
    use rayon::prelude::*;
    let jobs: Vec<(&Scene, Mode, usize)> = meshes
        .iter()
        .flat_map(|&cells| {
            scenes
                .iter()
                .flat_map(move |sc| [(sc, Mode::Closed, cells), (sc, Mode::Open, cells)])
        })
        .collect();
    let results: Vec<TrialOutcome> = jobs
        .par_iter()
        .map(|&(sc, mode, cells)| {
            let scene = Scene {
                cells,
                ..sc.clone()
            };
            let sub = dir.join(trial_folder(&scene.name, mode, cells));
            write_trial(&scene, mode, &sub, &mut Quiet)
        })
        .collect::<Result<_, ExperimentError>>()?;
    let mut it = results.into_iter();
    let mut pairs = Vec::new();
    while let (Some(closed), Some(open)) = (it.next(), it.next()) {
        pairs.push((closed, open));
    }
    Ok(pairs)
}

/// The folder of scene `name`'s trial in `mode` on `cells` hexes per side, under the
/// report's `tissue/`: `fig8-closed-12cells`.
fn trial_folder(name: &str, mode: Mode, cells: usize) -> String {
    format!("{name}-{}-{cells}cells", mode.as_str())
}

/// The report's figures of the trials on the default mesh: caption, file.
fn trial_figures(scenes: &[Scene]) -> Vec<(String, String)> {
    let mut figures = Vec::new();
    for sc in scenes {
        let title = match sc.name.as_str() {
            "fig8" => "Figure 8",
            "fig1" => "Figure 1",
            other => other,
        };
        for mode in [Mode::Closed, Mode::Open] {
            figures.push((
                format!(
                    "{title} ({}), {} loop, {} nodes",
                    sc.description,
                    mode.as_str(),
                    (DEFAULT_CELLS + 1).pow(3)
                ),
                format!(
                    "tissue/{}/trial.png",
                    trial_folder(&sc.name, mode, DEFAULT_CELLS)
                ),
            ));
        }
    }
    figures
}

/// Summary of a Figure 9 run (errors in mm).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Fig9Summary {
    /// Targets per side.
    pub grid: usize,
    /// Hexes per side of the mesh.
    pub cells: usize,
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

impl std::fmt::Display for Fig9Summary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = self;
        write!(
            f,
        "fig9 ({0}x{0} targets at y = 5 cm, {7} hexes per side): deformable mean {1:.2} mm (median {2:.2}), rigid mean {3:.2} mm (median {4:.2}); {5} targets within 1 mm in both; {6:.0} s",
        s.grid,
        s.deformable_mean_mm,
        s.deformable_median_mm,
        s.rigid_mean_mm,
        s.rigid_median_mm,
        s.both_within_1mm,
        s.wall_time_s,
        s.cells
        )
    }
}

/// Runs Figure 9 on an `n × n` grid of targets, on the sweep mesh
/// ([`SWEEP_CELLS`]), and writes `fig9.csv`, `fig9.json` and
/// `fig9.png` into `out`.
pub fn write_fig9(
    n: usize,
    out: &Path,
    progress: &dyn Progress,
) -> Result<Fig9Summary, ExperimentError> {
    create_dir(out)?;
    let t0 = std::time::Instant::now();
    progress.begin("fig9", n * n, "targets");
    let rows = fig9(n, SWEEP_CELLS, &|| progress.tick())?;
    progress.end("");
    let def: Vec<f64> = rows.iter().map(|r| r.deformable_mm).collect();
    let rig: Vec<f64> = rows.iter().map(|r| r.rigid_mm).collect();
    let (dm, dmed) = (mean(&def), median(&def));
    let (rm, rmed) = (mean(&rig), median(&rig));
    let s = Fig9Summary {
        grid: n,
        cells: SWEEP_CELLS,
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
    write_records_csv(&out.join("fig9.csv"), &rows)?;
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
    )?;
    write_json(&out.join("fig9.json"), &s)?;
    Ok(s)
}
