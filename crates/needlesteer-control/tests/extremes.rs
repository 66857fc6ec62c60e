//! Numerically extreme but valid input: coordinates up to `MAX_COORDINATE` r, twist
//! rates up to `MAX_TWIST` / r, radii from 1e-6 to 1e6, refresh and ε over 12 orders of
//! magnitude. Every step returns a finite, admissible command or ends the trial; no
//! NaN reaches the output.

use nalgebra::Point3;
use needlesteer_control::{Controller, ControllerConfig, Estimate, Step, MAX_COORDINATE};
use needlesteer_math::{kinematics::advance, Pose};
use proptest::prelude::*;

/// A command, if any, is finite and within the bounds of `c`; a report is finite.
fn check(c: &ControllerConfig, step: &Step) {
    let r = step.report();
    assert!(r.current_distance.is_finite(), "{r:?}");
    assert!(r.predicted_distance.is_finite(), "{r:?}");
    assert!(r.predicted_insertion.is_finite(), "{r:?}");
    if let Step::Insert { command, .. } = step {
        assert!(command.twist_rate.is_finite(), "{command:?}");
        assert!(
            command.twist_rate.abs() <= c.max_twist * (1.0 + 1e-12),
            "{command:?}"
        );
        assert!(command.insertion > 0.0, "{command:?}");
        assert!(
            command.insertion <= c.refresh * (1.0 + 1e-12),
            "{command:?}"
        );
    }
}

/// A few steps of `c` toward `target` under the exact model.
fn steps(c: &ControllerConfig, target: Point3<f64>, n: usize) {
    let mut controller = Controller::new(c.clone()).unwrap();
    let mut tip = Pose::identity();
    for _ in 0..n {
        let step = controller.step(&Estimate { tip, target }).unwrap();
        check(c, &step);
        match step {
            Step::Insert { command, .. } => {
                tip = advance(&tip, c.radius, command.twist_rate, command.insertion);
                assert!(tip.translation.vector.iter().all(|v| v.is_finite()));
            }
            Step::Done { .. } => break,
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Radii from 1e-6 to 1e6, targets anywhere up to the coordinate limit.
    #[test]
    fn radii_and_far_targets(
        radius_exp in -6.0f64..6.0,
        x in -1.0f64..1.0, y in -1.0f64..1.0, z in -1.0f64..1.0,
        distance_exp in -3.0f64..12.0,
    ) {
        let radius = 10f64.powf(radius_exp);
        let dir = nalgebra::Vector3::new(x, y, z + 1e-3);
        let scale = 10f64.powf(distance_exp).min(0.999 * MAX_COORDINATE) * radius;
        let target = Point3::from(dir.normalize() * scale);
        steps(&ControllerConfig::for_radius(radius), target, 3);
    }

    /// Twist bounds up to 1e9 / r, refresh and ε over 12 orders of magnitude.
    #[test]
    fn twist_refresh_and_epsilon(
        twist_exp in -3.0f64..9.0,
        refresh_exp in -6.0f64..6.0,
        epsilon_exp in -9.0f64..3.0,
        y in -3.0f64..3.0, z in 0.5f64..6.0,
    ) {
        let c = ControllerConfig {
            max_twist: 10f64.powf(twist_exp),
            refresh: 10f64.powf(refresh_exp),
            epsilon: 10f64.powf(epsilon_exp),
            ..ControllerConfig::default()
        };
        steps(&c, Point3::new(0.0, y, z), 3);
    }
}

/// At the limits themselves: the farthest target, the fastest twist, the extreme radii.
#[test]
fn at_the_limits() {
    let far = Point3::new(0.0, 0.0, MAX_COORDINATE);
    steps(&ControllerConfig::default(), far, 2);
    let fast = ControllerConfig {
        max_twist: needlesteer_control::MAX_TWIST,
        ..ControllerConfig::default()
    };
    steps(&fast, Point3::new(0.0, 0.5, 3.0), 5);
    for radius in [1e-6, 1e6] {
        steps(
            &ControllerConfig::for_radius(radius),
            Point3::new(0.0, -radius, 3.0 * radius),
            5,
        );
    }
}

/// Found by fuzzing: a twist bound of 6e-308 rad per length unit makes every helix
/// near-planar, and one controller step searched for minutes (branch and bound could not
/// tell the turns apart over an interval of 1e306). The search has a work cap; the
/// step ends, with a finite command or the end of the trial.
#[test]
fn near_planar_helices_do_not_hang_the_search() {
    use nalgebra::{Translation3, UnitQuaternion};
    let c = ControllerConfig {
        max_twist: 6.097_476_835_605_99e-308,
        helices: 16,
        maneuver: false,
        refine: false,
        ..ControllerConfig::for_radius(0.01)
    };
    let mut controller = Controller::new(c.clone()).unwrap();
    let tip = Pose::from_parts(
        Translation3::new(-0.00841672, -0.00841672, 0.00184805),
        UnitQuaternion::identity(),
    );
    let target = Point3::new(0.0110883, -0.05050032, 0.01036518);
    let t0 = std::time::Instant::now();
    let step = controller.step(&Estimate { tip, target }).unwrap();
    check(&c, &step);
    assert!(t0.elapsed().as_secs_f64() < 5.0, "{:?}", t0.elapsed());
}
