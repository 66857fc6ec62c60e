//! Twist-lag compensation against the lagged simulator: the controller's prediction of
//! a command is the path the simulator then executes (exactly: both follow the closed
//! form of the paper's lag equations, and the closed form is checked against the
//! literal equations in `needlesteer_math::twist_lag`), and the online estimate of `η`
//! finds the tissue's band rate from the images alone.

use needlesteer_sim::prelude::*;

fn lagged(eta_deg: f64) -> Perturbations {
    Perturbations {
        twist_lag: Some(TwistLag {
            eta: eta_deg.to_radians(),
        }),
        ..Default::default()
    }
}

/// Every command of a trial, predicted from the imaged pose before it runs, against the
/// true pose after it: with the band rate given, identical to rounding.
#[test]
fn prediction_is_the_executed_path_for_every_command() {
    let config = ControllerConfig {
        lag_compensation: true,
        lag_eta_deg_per_r: Some(6.0),
        ..Default::default()
    };
    let mut c = Controller::new(config).unwrap();
    let target = Point3::new(0.0, 0.3, 3.075);
    let mut t = RigidTissue::new(Pose::identity(), target, 1.0)
        .unwrap()
        .with_perturbations(lagged(6.0));
    let mut rng = trial_rng(0, 0);
    let mut checked = 0;
    let mut frozen = 0;
    for _ in 0..2000 {
        let e = t.image(&mut rng);
        let Step::Insert { command, .. } = c.step(&e).unwrap() else {
            break;
        };
        let predicted = c.predict(&e.tip, &command);

        let (base0, tip0) = t.twist_angles();
        t.execute(&command, 0.005, &mut rng, |_| {});
        let (base1, tip1) = t.twist_angles();

        if (tip1 - tip0).abs() < 0.5 * (base1 - base0).abs() {
            frozen += 1;
        }
        let dp = (predicted.translation.vector - t.tip().translation.vector).norm();
        let dr = predicted.rotation.angle_to(&t.tip().rotation);
        assert!(
            dp < 1e-12 && dr < 1e-12,
            "command {checked}: {dp} r, {dr} rad"
        );
        checked += 1;
    }
    assert!(checked > 50, "{checked} commands");
    assert!(
        frozen > 0,
        "no command met the lag: the test would prove nothing"
    );
}

/// The online estimate: after a trial under lag the estimate is within one candidate
/// spacing (0.5°/r) of the true η, for strengths the paper did not try; without lag it
/// stays 0.
#[test]
fn online_estimate_finds_the_band_rate() {
    for eta_deg in [0.0, 6.0, 12.0, 25.0] {
        let config = ControllerConfig {
            lag_compensation: true,
            ..Default::default()
        };
        let mut c = Controller::new(config).unwrap();
        let mut t = RigidTissue::new(Pose::identity(), Point3::new(0.0, -1.0, 4.0), 1.0)
            .unwrap()
            .with_perturbations(lagged(eta_deg));
        let mut rng = trial_rng(0, 0);
        let mut last = None;
        for _ in 0..2000 {
            let e = t.image(&mut rng);
            match c.step(&e).unwrap() {
                Step::Insert { command, .. } => {
                    last = c.lag_eta();
                    t.execute(&command, 0.005, &mut rng, |_| {});
                }
                Step::Done { .. } => break,
            }
        }
        let got = last.unwrap().to_degrees();
        assert!(
            (got - eta_deg).abs() <= 0.5 + 1e-9,
            "η = {eta_deg}°/r estimated as {got}°/r"
        );
    }
}
