//! Closed-loop convergence in rigid tissue: golden sweeps with fixed seeds.

use nalgebra::Point3;
use needlesteer_control::{Controller, ControllerConfig, StepPolicy, Termination};
use needlesteer_math::Pose;
use needlesteer_sim::{region_r_grid, run_trial, trial_rng, RigidTissue, TrialConfig};

fn sweep(cfg: ControllerConfig, targets: &[Point3<f64>]) -> Vec<(f64, Termination)> {
    let mut c = Controller::new(cfg).unwrap();
    targets
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let mut tissue = RigidTissue::new(Pose::identity(), *t, 1.0).unwrap();
            let mut rng = trial_rng(2009, i as u64);
            let r =
                run_trial(&mut c, &mut tissue, &TrialConfig::for_radius(1.0), &mut rng).unwrap();
            (r.final_error, r.termination)
        })
        .collect()
}

fn mean(v: &[(f64, Termination)]) -> f64 {
    v.iter().map(|x| x.0).sum::<f64>() / v.len() as f64
}

/// Mean final error over region R with default parameters ≤ 0.3 % r.
#[test]
fn default_controller_is_accurate_over_region_r() {
    let grid = region_r_grid(8, 1.0);
    let res = sweep(ControllerConfig::default(), &grid);
    assert!(res.iter().all(|r| r.1 == Termination::Converged));
    let m = mean(&res);
    assert!(m <= 0.003, "mean final error {:.4} % r", 100.0 * m);
}

/// Stepping exactly to d* (the default) beats overshooting with full
/// refreshes, the failure mode of a plain implementation.
#[test]
fn clamped_steps_beat_full_refreshes() {
    let grid = region_r_grid(6, 1.0);
    let discrete = ControllerConfig {
        refine: false,
        ..Default::default()
    };
    let clamped = mean(&sweep(discrete.clone(), &grid));
    let full = mean(&sweep(
        ControllerConfig {
            step_policy: StepPolicy::FullRefresh,
            ..discrete
        },
        &grid,
    ));
    assert!(clamped < full, "clamped {clamped} vs full {full}");
}

/// Random targets in R (fixed seed) meet the same mean bound, ≤ 0.3 % r, as the grid.
#[test]
fn random_targets_in_region_r() {
    use rand::Rng;
    let mut rng = trial_rng(42, 0);
    let targets: Vec<Point3<f64>> = (0..40)
        .map(|_| Point3::new(0.0, rng.random_range(-3.0..3.0), rng.random_range(1.5..6.0)))
        .collect();
    let res = sweep(ControllerConfig::default(), &targets);
    let m = mean(&res);
    assert!(m <= 0.003, "mean final error {:.4} % r", 100.0 * m);
}

/// Scale invariance end to end (Section IV-C): a needle of radius 5 needs the same
/// iterations and 5× the insertion, and misses 5× targets by 5× the error, because every
/// default length scales with r. Exact in exact arithmetic; in floating point the two
/// runs differ by rounding, which the searches' tolerance decisions (1e-6 r) can turn
/// into differences of that order in a selected insertion, and the closed loop carries
/// them on (measured: 3.8e-6 of the total insertion), so lengths agree to 1e-4 and the
/// final errors to 1e-5 r.
#[test]
fn radius_scales_the_whole_loop() {
    let t = Point3::new(0.3, -1.2, 3.5);
    let run = |r: f64| {
        let mut c = Controller::new(ControllerConfig::for_radius(r)).unwrap();
        let mut tissue = RigidTissue::new(Pose::identity(), t * r, r).unwrap();
        let res = run_trial(
            &mut c,
            &mut tissue,
            &TrialConfig::for_radius(r),
            &mut trial_rng(0, 0),
        )
        .unwrap();
        (res.final_error, res.iterations, res.inserted_length)
    };
    let (e1, n1, l1) = run(1.0);
    let (e5, n5, l5) = run(5.0);
    assert_eq!(n1, n5);
    assert!((l5 - 5.0 * l1).abs() < 1e-4 * l5, "{l5} vs 5 × {l1}");
    // Final errors of 7e-5 r: they agree to 1e-5 r (measured 5e-7 r).
    assert!((e5 - 5.0 * e1).abs() < 1e-5 * 5.0, "{e5} vs 5 × {e1}");
}
