//! The stall rule's termination argument (see `needlesteer_control::stall`), end to end:
//! random perturbed trials, with every perturbation at or beyond the paper's strength,
//! always end by the controller's own rule (`converged`, `blocked` or `stalled`), never
//! by the runner's length or iteration limit, and within the argument's bound.

use needlesteer_sim::prelude::*;
use proptest::prelude::*;

fn perturbations(kind: u8, strength: f64) -> Perturbations {
    let mut p = Perturbations::default();
    match kind {
        0 => {
            p.target_noise = Some(TargetNoise {
                sigma: 0.04 * strength,
            })
        }
        1 => {
            p.pose_noise = Some(PoseNoise {
                position: 0.04 * strength,
                orientation: (2.0 * strength).to_radians(),
            })
        }
        // The true Wiener process: far beyond what feedback can correct.
        2 => p.deflection = Some(Deflection::table_ii(1.0)),
        3 => {
            p.deflection = Some(Deflection {
                scaling: DeflectionScaling::PerRefreshLinear,
                ..Deflection::table_ii(1.0)
            })
        }
        _ => {
            p.twist_lag = Some(TwistLag {
                eta: (6.0 * strength).to_radians(),
            })
        }
    }
    p
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn perturbed_trials_end_by_the_rule_not_a_limit(
        y in -3.0f64..3.0,
        z in 1.5f64..6.0,
        kind in 0u8..5,
        strength in 1.0f64..3.0,
        true_radius in 0.8f64..1.2,
        seed in 0u64..1000,
    ) {
        let config = ControllerConfig::default();
        let target = Point3::new(0.0, y, z);
        // The bound of the argument, with the first observed distance at most ‖target‖
        // plus the largest imaging error these models make (well under 1 r).
        let records = ((target.coords.norm() + 1.0) / config.epsilon).floor() + 1.0;
        let by_records = 2.0 * (config.stall_length + config.refresh) * records;
        let by_budget = config.stall_budget * (target.coords.norm() + 1.0 + config.stall_length)
            + config.refresh;
        let bound = by_records.min(by_budget);
        let r = Trial::new(1.0)
            .perturbations(perturbations(kind, strength))
            .true_radius(true_radius)
            .seed(7, seed)
            .limits(TrialConfig {
                max_insertion: bound,
                ..TrialConfig::for_radius(1.0)
            })
            .run(target)
            .unwrap();
        prop_assert!(
            matches!(
                r.termination,
                Termination::Converged | Termination::Blocked | Termination::Stalled
            ),
            "{:?} after {} r",
            r.termination,
            r.inserted_length
        );
        prop_assert!(r.inserted_length <= bound);
    }
}

/// The pose filter learns the imaging noise from the images alone: after a trial under
/// Table II's pose noise (σp = 4 % r per axis, σo = 2° about a random axis), the learned
/// position variance is within 15 % of σp² (about 500 residual pairs: the standard error
/// of the lag-one moment is about 5 %).
#[test]
fn pose_filter_learns_the_imaging_noise() {
    let mut c = Controller::new(ControllerConfig::default())
        .unwrap()
        .with_estimator(EstimatorConfig {
            kind: EstimatorKind::Kalman,
            ..Default::default()
        })
        .unwrap();
    let mut t = RigidTissue::new(Pose::identity(), Point3::new(0.0, 1.5, 4.875), 1.0)
        .unwrap()
        .with_perturbations(Perturbations {
            pose_noise: Some(PoseNoise::table_ii(1.0)),
            ..Default::default()
        });
    let mut rng = trial_rng(2009, 77);
    let mut learned = None;
    for _ in 0..5000 {
        let e = t.image(&mut rng);
        match c.step(&e).unwrap() {
            Step::Insert { command, .. } => {
                learned = Some(c.estimator().pose_filter().noise());
                t.execute(&command, 0.005, &mut rng, |_| {});
            }
            Step::Done { .. } => break,
        }
    }
    let ((q_p, r_p), _) = learned.unwrap();
    assert!((r_p / 0.0016 - 1.0).abs() < 0.15, "R_p {r_p}");
    assert!(
        q_p < 0.1 * r_p,
        "Q_p {q_p}: the exact model has no process noise"
    );
}

/// Regression: without the maneuver, toward (0, 0.42, 5.955) r the best proposal was a
/// near-planar helix (φ ≈ 0.016 / r) that reaches the target after 14 precessing circles
/// (a plan 144 r long). The controller followed it, each circle a new closest approach by
/// more than ε, so the stall rule never fired and the trial ran into the 100 r length
/// limit. Plans are cut at the insertion the stall budget has left, and the budget
/// (6 (d₀ + 2πr)) is below the length limit in region R.
#[test]
fn a_plan_longer_than_the_stall_budget_is_not_followed() {
    let config = ControllerConfig {
        maneuver: false,
        ..ControllerConfig::default()
    };
    let target = Point3::new(0.0, 0.42, 5.955);
    let r = Trial::new(1.0)
        .controller(config.clone())
        .run(target)
        .unwrap();
    assert!(
        matches!(r.termination, Termination::Converged | Termination::Stalled),
        "{:?} after {} r",
        r.termination,
        r.inserted_length
    );
    let budget = config.stall_budget * (target.coords.norm() + config.stall_length);
    assert!(budget < TrialConfig::for_radius(1.0).max_insertion);
    assert!(r.inserted_length <= budget + config.refresh);
}
