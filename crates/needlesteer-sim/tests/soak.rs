//! Soak of the controller: 10⁶ iterations over random targets, workspaces and
//! perturbations with no error at all (every input here is valid) and no non-finite
//! output. Run once with `cargo test --release -p needlesteer-sim --test soak --
//! --ignored --nocapture`; it prints the iteration count and the terminations.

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

#[test]
#[ignore = "a minute or more: run once for the record"]
fn a_million_controller_iterations_without_an_error() {
    let mut rng = trial_rng(2026, 0);
    let (mut iterations, mut trials) = (0usize, 0u64);
    let mut terminations: BTreeMap<String, usize> = BTreeMap::new();
    while iterations < 1_000_000 {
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
