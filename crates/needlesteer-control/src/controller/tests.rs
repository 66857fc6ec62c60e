//! The controller's selection and iteration, against independent truths.

use crate::config::ControllerConfig;
use crate::step::{Estimate, Selected, Step, Termination};
use crate::{ControlError, Controller, ProposalSet};
use nalgebra::Point3;
use needlesteer_math::kinematics::advance;
use needlesteer_math::{Pose, SearchStats};

fn run(config: ControllerConfig, target: Point3<f64>) -> (f64, usize, Termination) {
    let mut c = Controller::new(config).unwrap();
    let mut tip = Pose::identity();
    for i in 0..5000 {
        match c.step(&Estimate { tip, target }).unwrap() {
            Step::Insert { command, .. } => {
                tip = advance(&tip, 1.0, command.twist_rate, command.insertion)
            }
            Step::Done { termination, .. } => {
                return (
                    (tip.translation.vector - target.coords).norm(),
                    i,
                    termination,
                )
            }
        }
    }
    panic!("did not terminate")
}

#[test]
fn reaches_a_point_on_a_proposal_helix() {
    // A target exactly on helix 37: the controller must get within ε of it.
    let cfg = ControllerConfig::default();
    let set = ProposalSet::new(1.0, cfg.max_twist, cfg.helices).unwrap();
    let target = Point3::from(set.helices()[37].position(2.5));
    let (err, _, term) = run(cfg, target);
    assert_eq!(term, Termination::Converged);
    assert!(err < 1e-3, "{err}");
}

#[test]
fn selection_is_the_global_minimum_over_the_proposal_set() {
    // Independent truth: dense sampling of every helix.
    let c = Controller::new(ControllerConfig {
        maneuver: false,
        helices: 15,
        ..Default::default()
    })
    .unwrap();
    for p in [
        Point3::new(0.0, -1.0, 2.0),
        Point3::new(1.0, 0.5, 3.0),
        Point3::new(-0.2, 2.0, 4.0),
    ] {
        let (_, best) = c.select(&Pose::identity(), &p, &mut SearchStats::default());
        let mut dense = p.coords.norm();
        for h in c.proposals().helices() {
            for k in 0..=60_000 {
                let d = 10.0 * k as f64 / 60_000.0;
                dense = dense.min((h.position(d) - p.coords).norm());
            }
        }
        assert!(
            best.distance <= dense + 1e-6,
            "{} vs {dense}",
            best.distance
        );
    }
}

/// The dense-sampling baseline and branch and bound agree on the best closest
/// distance (to the polish's precision), since both search every helix's initial
/// interval; branch and bound is never worse.
#[test]
fn dense_baseline_agrees_with_branch_and_bound() {
    let bb = Controller::new(ControllerConfig::default()).unwrap();
    let dense = Controller::new(ControllerConfig {
        dense_samples: Some(1000),
        ..Default::default()
    })
    .unwrap();
    for p in [
        Point3::new(0.0, -1.0, 2.0),
        Point3::new(1.0, 0.5, 3.0),
        Point3::new(-0.2, 2.0, 4.0),
        Point3::new(0.0, -2.5, 1.6),
    ] {
        let (_, a) = bb.select(&Pose::identity(), &p, &mut SearchStats::default());
        let (_, b) = dense.select(&Pose::identity(), &p, &mut SearchStats::default());
        assert!(
            a.distance <= b.distance + 1e-6,
            "{p}: {} vs {}",
            a.distance,
            b.distance
        );
        assert!(
            b.distance - a.distance < 1e-3,
            "{p}: {} vs {}",
            a.distance,
            b.distance
        );
    }
}

#[test]
fn maneuver_keeps_its_phase() {
    // A target straight ahead is best reached by the maneuver; while it is executed
    // the commanded twist must alternate sign after each full turn.
    let mut c = Controller::new(ControllerConfig::default()).unwrap();
    let target = Point3::new(0.0, 0.0, 3.0);
    let mut tip = Pose::identity();
    let mut twists = Vec::new();
    for _ in 0..200 {
        match c.step(&Estimate { tip, target }).unwrap() {
            Step::Insert { command, report } => {
                if matches!(report.selected, Selected::Maneuver { .. }) {
                    twists.push(command.twist_rate);
                }
                tip = advance(&tip, 1.0, command.twist_rate, command.insertion);
            }
            Step::Done { .. } => break,
        }
    }
    assert!(twists.iter().any(|t| *t > 0.0) && twists.iter().any(|t| *t < 0.0));
}

#[test]
fn rejects_bad_config_and_estimates() {
    for cfg in [
        ControllerConfig {
            radius: 0.0,
            ..Default::default()
        },
        ControllerConfig {
            refresh: -1.0,
            ..Default::default()
        },
        ControllerConfig {
            epsilon: f64::NAN,
            ..Default::default()
        },
        ControllerConfig {
            helices: 0,
            ..Default::default()
        },
        ControllerConfig {
            max_twist: f64::INFINITY,
            ..Default::default()
        },
    ] {
        assert!(Controller::new(cfg).is_err());
    }
    let mut c = Controller::new(ControllerConfig::default()).unwrap();
    let bad = Estimate {
        tip: Pose::identity(),
        target: Point3::new(f64::NAN, 0.0, 1.0),
    };
    assert!(matches!(
        c.step(&bad),
        Err(ControlError::NonFiniteInput { name: "target", .. })
    ));
}
