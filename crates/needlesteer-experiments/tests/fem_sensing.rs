//! Realistic sensing and shaft torsion in the FEM tissue: the shipped ultrasound and
//! torsion scenes.

use needlesteer_control::{EstimatorKind, Termination};
use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_fem::mesh::SWEEP_CELLS;

/// The ultrasound scene images one frame per mm and hides the roll; under its noise,
/// over eight imaging seeds, the closed loop on the raw images and through the Kalman
/// filter both beat open-loop execution on average, and every trial ends by its own
/// rule. (Measured on the sweep mesh: open 1.41 mm, raw 0.89 mm, Kalman 0.56 mm; which
/// of the two closed loops ends nearer is not asserted: their paired difference, 0.33 mm,
/// is 1.2 standard errors.)
#[test]
fn ultrasound_closed_loop_beats_open_loop() {
    use rayon::prelude::*;
    let scene = Scene {
        cells: SWEEP_CELLS,
        ..Scene::builtin("fig8-ultrasound").unwrap()
    };
    assert!(!scene.roll_imaged);
    assert!((scene.controller.refresh - 0.001).abs() < 1e-15);
    assert!(scene.imaging.is_some());
    let open = run_trial_fem(&scene, Mode::Open, None, &mut Quiet).unwrap();
    assert_eq!(open.termination, Termination::PlanComplete);
    assert_eq!(open.max_lag_deg, 0.0);
    let closed = |kind: EstimatorKind| -> f64 {
        let errors: Vec<f64> = (0..8)
            .into_par_iter()
            .map(|i| {
                let mut s = scene.clone();
                s.seed = scene.seed + i;
                s.estimator.kind = kind;
                let t = run_trial_fem(&s, Mode::Closed, None, &mut Quiet).unwrap();
                assert_eq!(t.termination, Termination::Converged, "seed {}", s.seed);
                t.final_error_mm
            })
            .collect();
        errors.iter().sum::<f64>() / errors.len() as f64
    };
    let (raw, kalman) = (closed(EstimatorKind::None), closed(EstimatorKind::Kalman));
    assert!(
        kalman < open.final_error_mm && raw < open.final_error_mm,
        "open {} mm, raw {raw} mm, Kalman {kalman} mm (means)",
        open.final_error_mm,
    );
}

/// The torsion scene's shaft lags by the band of its physics (6 to 7°/r over the
/// trial: at most t_f L (L/2 + L_f) / GJ at the final depth), unseen by the images;
/// lag compensation with the scene's η does better than without on average over the
/// scene's target and five moved by 5 mm (measured on the sweep mesh: 0.75 against
/// 0.89 mm; per target it loses on two of the six).
#[test]
fn shaft_torsion_lags_and_compensation_helps() {
    use rayon::prelude::*;
    let scene = Scene {
        cells: SWEEP_CELLS,
        ..Scene::builtin("fig8-torsion").unwrap()
    };
    let torsion = scene.torsion.unwrap();
    assert!(!scene.roll_imaged);
    let runs: Vec<(f64, f64)> = scene
        .nearby_targets()
        .par_iter()
        .map(|s| {
            let plain = run_trial_fem(s, Mode::Closed, None, &mut Quiet).unwrap();
            let band = torsion.band(plain.inserted_length_mm * 1e-3).to_degrees();
            assert!(
                plain.max_lag_deg > 0.5 * band && plain.max_lag_deg <= band + 1e-9,
                "lag {} deg, band at the end {band} deg",
                plain.max_lag_deg
            );
            let mut s = s.clone();
            s.controller.lag_compensation = true;
            s.controller.lag_eta_deg_per_r = Some(6.0);
            let comp = run_trial_fem(&s, Mode::Closed, None, &mut Quiet).unwrap();
            assert_eq!(plain.termination, Termination::Converged);
            assert_eq!(comp.termination, Termination::Converged);
            (plain.final_error_mm, comp.final_error_mm)
        })
        .collect();
    let mean = |f: fn(&(f64, f64)) -> f64| runs.iter().map(f).sum::<f64>() / runs.len() as f64;
    let (plain, comp) = (mean(|r| r.0), mean(|r| r.1));
    assert!(
        comp < plain,
        "compensated {comp} mm, plain {plain} mm (means): {runs:?}"
    );
}

/// A bad value in the new keys is an input error naming the key.
#[test]
fn bad_sensing_and_torsion_keys_are_named() {
    let base = include_str!("../../../scenarios/tissue-fig8-torsion.toml");
    for (from, to, key) in [
        (
            "roll_imaged = false",
            "roll_imaged = false\nperiod_mm = -1",
            "period_mm",
        ),
        (
            "torsional_rigidity_n_m2 = 1.15e-4",
            "torsional_rigidity_n_m2 = 0",
            "torsional_rigidity_n_m2",
        ),
        (
            "friction_torque_n_m_per_m = 1.9e-3",
            "friction_torque_n_m_per_m = -1",
            "friction_torque_n_m_per_m",
        ),
    ] {
        let text = base.replacen(from, to, 1);
        assert_ne!(text, base);
        let e = Scene::parse(&text, "t.toml").unwrap_err();
        assert!(e.is_input() && e.to_string().contains(key), "{e}");
    }
}
