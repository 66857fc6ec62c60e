//! Soak of the controller: random targets, workspaces and perturbations, every trial
//! without an error (every input here is valid) and with finite outputs. The short form
//! runs with the other tests: the first [`SHORT`] controller iterations. The full soak,
//! [`FULL`] iterations over the same sequence of trials, runs with
//!
//! ```text
//! NEEDLESTEER_SOAK=full cargo test --release -p needlesteer-sim --test soak -- --nocapture
//! ```
//!
//! Both print the iteration count and the terminations.

use needlesteer_sim::prelude::*;
use rand::Rng;
use std::collections::BTreeMap;

fn random_trial(rng: &mut impl Rng) -> (Trial, Point3<f64>) {
    let target = Point3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-3.0..3.0),
        rng.random_range(0.5..6.0),
    );
    let mut ws = Workspace::unbounded();
    if rng.random_bool(0.5) {
        ws = Workspace::boxed(Point3::new(-3.0, -3.0, 0.0), Point3::new(3.0, 3.0, 6.5)).unwrap();
        for _ in 0..rng.random_range(0..6) {
            let c = Point3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-3.0..3.0),
                rng.random_range(1.0..6.0),
            );
            let w = ws
                .clone()
                .with_sphere(c, rng.random_range(0.05..0.5))
                .unwrap();
            if w.admits(&Point3::origin()) {
                ws = w;
            }
        }
    }
    let mut p = Perturbations::default();
    match rng.random_range(0..6) {
        0 => p.target_noise = Some(TargetNoise { sigma: 0.04 }),
        1 => p.pose_noise = Some(PoseNoise::table_ii(1.0)),
        2 => {
            p.deflection = Some(Deflection {
                scaling: DeflectionScaling::PerRefreshLinear,
                ..Deflection::table_ii(1.0)
            })
        }
        3 => {
            p.twist_lag = Some(TwistLag {
                eta: 6f64.to_radians(),
            })
        }
        _ => {}
    }
    let trial = Trial::new(1.0)
        .workspace(ws)
        .perturbations(p)
        .true_radius(rng.random_range(0.8..1.2));
    (trial, target)
}

/// Controller iterations of the short form.
const SHORT: usize = 100_000;
/// Controller iterations of the full soak.
const FULL: usize = 1_000_000;

/// The iteration count `NEEDLESTEER_SOAK` asks for: `full`, or unset for the short form.
fn soak_iterations() -> usize {
    match std::env::var_os("NEEDLESTEER_SOAK") {
        None => SHORT,
        Some(v) if v == "full" => FULL,
        Some(v) => panic!("NEEDLESTEER_SOAK = {v:?}: expected `full` or unset"),
    }
}

#[test]
fn controller_iterations_without_an_error() {
    let goal = soak_iterations();
    let mut rng = trial_rng(2026, 0);
    let (mut iterations, mut trials) = (0usize, 0u64);
    let mut terminations: BTreeMap<String, usize> = BTreeMap::new();
    while iterations < goal {
        let (trial, target) = random_trial(&mut rng);
        let r = trial
            .seed(2026, trials)
            .run(target)
            .unwrap_or_else(|e| panic!("trial {trials} toward {target}: {e}"));
        assert!(
            r.final_error.is_finite() && r.inserted_length.is_finite(),
            "{r:?}"
        );
        assert!(r.step_times_s.iter().all(|t| t.is_finite()));
        iterations += r.iterations + 1;
        trials += 1;
        *terminations.entry(r.termination.to_string()).or_default() += 1;
    }
    println!("{iterations} controller iterations in {trials} trials: {terminations:?}");
}
