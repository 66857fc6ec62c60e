//! The estimator, lag compensation and the stall rule in the FEM tissue: the Figure 8
//! scene imaged with noise (0.8 mm, 2°) ends by the controller's own rule with every
//! option (lag compensation too, which has no torsional lag to find here), and over
//! eight imaging seeds the Kalman filter does better than the raw
//! images on average (measured on the sweep mesh: 0.67 against 1.50 mm; one seed alone
//! can go either way: at the scene's own seed the filter ends at 2.36 mm, the raw images
//! at 0.60 mm).

use needlesteer_control::{EstimatorKind, Termination};
use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_fem::mesh::SWEEP_CELLS;
use rayon::prelude::*;

fn run(kind: EstimatorKind, lag: bool, seed: u64) -> (f64, Termination) {
    let mut scene = Scene {
        cells: SWEEP_CELLS,
        ..Scene::builtin("fig8-imaging").unwrap()
    };
    scene.estimator.kind = kind;
    scene.controller.lag_compensation = lag;
    scene.seed += seed;
    let r = run_trial_fem(&scene, Mode::Closed, None, &mut Quiet).unwrap();
    (r.final_error_mm, r.termination)
}

#[test]
fn noisy_imaging_in_deformable_tissue() {
    let seeds = 8;
    let jobs: Vec<(EstimatorKind, bool, u64)> = (0..seeds)
        .flat_map(|i| {
            [
                (EstimatorKind::None, false, i),
                (EstimatorKind::Kalman, false, i),
            ]
        })
        .chain([(EstimatorKind::Kalman, true, 0)])
        .collect();
    let runs: Vec<(f64, Termination)> = jobs
        .par_iter()
        .map(|&(kind, lag, seed)| run(kind, lag, seed))
        .collect();
    for ((kind, lag, seed), (_, t)) in jobs.iter().zip(&runs) {
        assert!(
            matches!(
                t,
                Termination::Converged | Termination::Blocked | Termination::Stalled
            ),
            "{kind:?}, lag compensation {lag}, seed {seed}: {t}"
        );
    }
    let mean = |kind: EstimatorKind| {
        jobs.iter()
            .zip(&runs)
            .filter(|((k, lag, _), _)| *k == kind && !lag)
            .map(|(_, (e, _))| e)
            .sum::<f64>()
            / seeds as f64
    };
    let (raw, kalman) = (mean(EstimatorKind::None), mean(EstimatorKind::Kalman));
    assert!(
        kalman < raw,
        "mean over {seeds} seeds: kalman {kalman} mm, raw {raw} mm"
    );
}
