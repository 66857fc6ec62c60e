//! The FEM trial at 10× and 0.1× every scene parameter: it completes, or stops with a
//! named error, with finite results and the smallest element volume ratio reported;
//! and two soaks, a long trial at high friction and a slow insertion.
//!
//! The sweep and the soaks run in a short form by default (coarse meshes, a few
//! centimetres of insertion: seconds in release), so CI runs them; in full (the built-in
//! scenes' meshes, to each trial's end: minutes) with
//!
//! ```text
//! NEEDLESTEER_SOAK=full cargo test --release -p needlesteer-experiments --test fem_robustness
//! ```

use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene, TrialOutcome};
use needlesteer_experiments::ExperimentError;

/// The parameters a scene sets, each scaled by `factor` (the Poisson ratio goes to 0.49
/// instead of 4.5).
const PARAMETERS: [&str; 8] = [
    "youngs_modulus",
    "poisson_ratio",
    "cutting_force",
    "friction_coefficient",
    "viscous_friction",
    "damping",
    "speed",
    "time_step",
];

fn scaled(base: &Scene, parameter: &str, factor: f64) -> Scene {
    let mut s = base.clone();
    match parameter {
        "youngs_modulus" => s.material.youngs_modulus *= factor,
        "poisson_ratio" => {
            s.material.poisson_ratio = if factor > 1.0 {
                0.49
            } else {
                s.material.poisson_ratio * factor
            }
        }
        "cutting_force" => s.needle.cutting_force *= factor,
        "friction_coefficient" => s.needle.friction_coefficient *= factor,
        "viscous_friction" => s.needle.viscous_friction *= factor,
        "damping" => {
            s.material.mass_damping *= factor;
            s.material.stiffness_damping *= factor;
        }
        "speed" => s.speed *= factor,
        "time_step" => s.time_step *= factor,
        other => panic!("unknown parameter {other}"),
    }
    s
}

/// Completed with finite results, or a named error; never NaN.
fn check(label: &str, r: Result<TrialOutcome, ExperimentError>) {
    match r {
        Ok(t) => {
            for (name, v) in [
                ("final error", t.final_error_mm),
                ("inserted length", t.inserted_length_mm),
                ("target displacement", t.target_displacement_mm),
                ("tip force", t.max_tip_force_n),
                ("friction", t.max_friction_n),
                ("volume ratio", t.min_volume_ratio),
            ] {
                assert!(v.is_finite(), "{label}: {name} = {v}");
            }
            assert!(
                t.needle.iter().all(|p| p.iter().all(|c| c.is_finite())),
                "{label}"
            );
        }
        Err(e) => {
            let m = e.to_string();
            assert!(!m.is_empty() && !m.contains('\n'), "{label}: {m}");
        }
    }
}

/// One short closed-loop case per parameter (1 cm of insertion on a 4-cell mesh).
#[test]
fn every_parameter_scaled_gives_a_result_or_a_named_error() {
    let base = Scene {
        cells: 4,
        max_insertion: 0.01,
        ..Scene::builtin("fig8").unwrap()
    };
    for (k, p) in PARAMETERS.iter().enumerate() {
        let factor = if k % 2 == 0 { 10.0 } else { 0.1 };
        let s = scaled(&base, p, factor);
        check(
            &format!("{p} x {factor}"),
            run_trial_fem(&s, Mode::Closed, None, &mut Quiet),
        );
    }
}

/// Whether `NEEDLESTEER_SOAK=full` asks for the full sweep and soaks.
fn full() -> bool {
    std::env::var("NEEDLESTEER_SOAK").is_ok_and(|v| v == "full")
}

/// `scene` as the short form runs it: `cells` hexes per side and at most `insertion`
/// (m); as it is in full.
fn sized(scene: Scene, cells: usize, insertion: f64) -> Scene {
    if full() {
        scene
    } else {
        Scene {
            cells,
            max_insertion: scene.max_insertion.min(insertion),
            ..scene
        }
    }
}

/// The sweep: both factors, every parameter, both modes, both scenes (short form: a
/// 6-cell mesh and 2 cm of insertion; in full, each scene to its trial's end).
#[test]
fn parameter_sweep() {
    for scene in ["fig8", "fig1"] {
        let base = sized(Scene::builtin(scene).unwrap(), 6, 0.02);
        for p in PARAMETERS {
            for factor in [10.0, 0.1] {
                for mode in [Mode::Closed, Mode::Open] {
                    let s = scaled(&base, p, factor);
                    let label = format!("{scene} {p} x {factor} {mode:?}");
                    check(&label, run_trial_fem(&s, mode, None, &mut Quiet));
                }
            }
        }
    }
}

/// Soak: the Figure 1 scene at 10× friction, to the trial's end (short form: an 8-cell
/// mesh and 10 cm of insertion).
#[test]
fn soak_figure_1_at_ten_times_friction() {
    let base = sized(Scene::builtin("fig1").unwrap(), 8, 0.1);
    let s = scaled(
        &scaled(&base, "friction_coefficient", 10.0),
        "viscous_friction",
        10.0,
    );
    check(
        "fig1 friction x 10",
        run_trial_fem(&s, Mode::Closed, None, &mut Quiet),
    );
}

/// Soak: a slow insertion at 0.1 cm/s for 60 s of simulated time (6 cm), with the
/// tissue's displacement bounded (the target moves less than 1 cm). Short form: an
/// 8-cell mesh and 2 cm (20 s simulated).
#[test]
fn soak_slow_insertion() {
    let s = sized(
        Scene {
            speed: 0.001,
            max_insertion: 0.06,
            ..Scene::builtin("fig8").unwrap()
        },
        8,
        0.02,
    );
    let r = run_trial_fem(&s, Mode::Open, None, &mut Quiet).unwrap();
    let limit = s.max_insertion / s.speed;
    assert!(r.sim_time_s <= limit + 1e-6, "{} > {limit}", r.sim_time_s);
    assert!(
        r.target_displacement_mm < 10.0,
        "{}",
        r.target_displacement_mm
    );
    assert!(r.min_volume_ratio > 0.0);
}
