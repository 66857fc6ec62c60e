//! The estimator, lag compensation and the stall rule in the FEM tissue: the Figure 8
//! scene imaged with noise (0.8 mm, 2°) ends by the controller's own rule with every
//! option, and the Kalman filter does better than the raw images at the scene's seed.

use needlesteer_control::{EstimatorKind, Termination};
use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};

fn run(kind: EstimatorKind, lag: bool) -> (f64, Termination) {
    let mut scene = Scene::builtin("fig8-imaging").unwrap();
    scene.estimator.kind = kind;
    scene.controller.lag_compensation = lag;
    let r = run_trial_fem(&scene, Mode::Closed, f64::INFINITY, &mut Quiet).unwrap();
    (r.final_error_mm, r.termination)
}

#[test]
fn noisy_imaging_in_deformable_tissue() {
    let (raw, t_raw) = run(EstimatorKind::None, false);
    let (kalman, t_kalman) = run(EstimatorKind::Kalman, false);
    // The FEM needle has no torsional friction: compensation must find no lag and
    // change nothing that matters.
    let (lagged, t_lag) = run(EstimatorKind::Kalman, true);
    for t in [t_raw, t_kalman, t_lag] {
        assert!(
            matches!(
                t,
                Termination::Converged | Termination::Blocked | Termination::Stalled
            ),
            "{t}"
        );
    }
    assert!(kalman < raw, "kalman {kalman} mm, raw {raw} mm");
    assert!(
        kalman < 2.0 && lagged < 2.0,
        "kalman {kalman} mm, with lag compensation {lagged} mm"
    );
}
