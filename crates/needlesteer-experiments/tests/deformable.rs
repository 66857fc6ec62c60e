//! The deformable-tissue trials of the shipped scenes (Figures 8 and 1).

use needlesteer_control::Termination;
use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_fem::mesh::SWEEP_CELLS;

/// Closed loop beats open loop by at least 80 % in both shipped scenes, the Figure 8
/// closed-loop error is at most 1.5 mm, and no element inverts.
fn closed_loop_beats_open_loop(name: &str) {
    {
        let scene = Scene {
            cells: SWEEP_CELLS,
            ..Scene::builtin(name).unwrap()
        };
        let closed = run_trial_fem(&scene, Mode::Closed, Some(0.05), &mut Quiet).unwrap();
        let open = run_trial_fem(&scene, Mode::Open, Some(0.05), &mut Quiet).unwrap();
        for r in [&closed, &open] {
            assert!(
                r.min_volume_ratio > 0.5,
                "{name} {:?}: volume ratio {}",
                r.mode,
                r.min_volume_ratio
            );
            assert_eq!(r.nodes, (SWEEP_CELLS + 1).pow(3));
            assert_eq!(r.tets, 6 * SWEEP_CELLS.pow(3));
            assert!(r.inserted_length_mm > 50.0);
        }
        assert_eq!(closed.termination, Termination::Converged, "{name}");
        assert_eq!(open.termination, Termination::PlanComplete, "{name}");
        // The plan itself reaches the target in the rigid model: the open-loop error is
        // the deformation's doing.
        assert!(
            open.plan_error_mm.unwrap() < 0.5,
            "{name} plan {:?}",
            open.plan_error_mm
        );
        let improvement = 1.0 - closed.final_error_mm / open.final_error_mm;
        assert!(
            improvement >= 0.8,
            "{name}: closed {} mm, open {} mm",
            closed.final_error_mm,
            open.final_error_mm
        );
        if name == "fig8" {
            assert!(closed.final_error_mm <= 1.5, "{}", closed.final_error_mm);
        }
        // The tissue really deformed: the embedded target moved.
        assert!(closed.target_displacement_mm > 0.1);
    }
}

#[test]
fn fig8_closed_loop_beats_open_loop() {
    closed_loop_beats_open_loop("fig8");
}

#[test]
fn fig1_closed_loop_beats_open_loop() {
    closed_loop_beats_open_loop("fig1");
}

/// A bad scene value is named with its key and line; unknown keys are refused.
#[test]
fn bad_scenes_are_reported_with_key_and_line() {
    let good = needlesteer_experiments::deformable::FIG8;
    let bad = good.replace("poisson_ratio = 0.45", "poisson_ratio = 0.7");
    let e = Scene::parse(&bad, "s.toml").unwrap_err().to_string();
    assert!(
        e.contains("s.toml line") && e.contains("tissue.poisson_ratio") && e.contains("0.7"),
        "{e}"
    );
    let bad = good.replace(
        "target_cm = [8.0, 2.0, 8.0]",
        "target_cm = [8.0, 2.0, 12.0]",
    );
    let e = Scene::parse(&bad, "s.toml").unwrap_err().to_string();
    assert!(e.contains("insertion.target_cm") && e.contains("12"), "{e}");
    let bad = good.replace("[needle]", "[needle]\nfriction = 3");
    let e = Scene::parse(&bad, "s.toml").unwrap_err().to_string();
    assert!(e.contains("unknown field") && e.contains("friction"), "{e}");
    let bad = good.replace("cutting_force_n = 1.0", "cutting_force_n = -1.0");
    let e = Scene::parse(&bad, "s.toml").unwrap_err().to_string();
    assert!(e.contains("needle.cutting_force_n"), "{e}");
    let threads = |value: &str| {
        good.replace(
            "# step_threads = \"auto\"",
            &format!("step_threads = {value}"),
        )
    };
    assert_ne!(threads("\"two\""), good);
    let two = Scene::parse(&threads("\"two\""), "s.toml").unwrap();
    assert_eq!(two.step_threads, needlesteer_fem::StepThreads::Two);
    assert_eq!(
        Scene::parse(good, "s.toml").unwrap().step_threads,
        needlesteer_fem::StepThreads::Auto
    );
    let e = Scene::parse(&threads("\"four\""), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("tissue.step_threads") && e.contains("four"),
        "{e}"
    );
}

/// The mesh study's closed-loop metric over several targets is the mean of those
/// trials run one by one (the scene's own target, then its nearby targets in order),
/// and its open-loop metrics are those of the scene's own target.
#[test]
fn mesh_study_closed_loop_over_targets_is_the_mean_of_the_single_trials() {
    use needlesteer_experiments::deformable::{mesh_convergence, ConvergenceSetup};
    let setup = ConvergenceSetup {
        cells: vec![2, 3],
        closed_targets: 2,
    };
    let study = mesh_convergence(&setup, &needlesteer_experiments::progress::Silent).unwrap();
    let metric = |name: &str| {
        study
            .metrics
            .iter()
            .find(|m| m.name == name)
            .unwrap_or_else(|| panic!("no metric {name}"))
            .values
            .clone()
    };
    let closed = metric("Figure 8: closed-loop error, mean over 2 targets, mm");
    let open = metric("Figure 8: open-loop error, mm");
    for (k, cells) in [2, 3].into_iter().enumerate() {
        let scene = Scene {
            cells,
            ..Scene::builtin("fig8").unwrap()
        };
        let errors: Vec<f64> = scene.nearby_targets()[..2]
            .iter()
            .map(|s| {
                run_trial_fem(s, Mode::Closed, None, &mut Quiet)
                    .unwrap()
                    .final_error_mm
            })
            .collect();
        assert_eq!(closed[k], (errors[0] + errors[1]) / 2.0, "{cells} cells");
        assert_ne!(errors[0], errors[1], "two different trials");
        let own = run_trial_fem(&scene, Mode::Open, None, &mut Quiet).unwrap();
        assert_eq!(open[k], own.final_error_mm, "{cells} cells");
    }
}

/// Every shipped tissue scene runs on the default mesh, and a scene file without
/// `[tissue] cells` gets it too.
#[test]
fn shipped_scenes_use_the_default_mesh() {
    use needlesteer_fem::mesh::DEFAULT_CELLS;
    for name in [
        "fig8",
        "fig1",
        "fig8-imaging",
        "fig8-ultrasound",
        "fig8-torsion",
    ] {
        assert_eq!(Scene::builtin(name).unwrap().cells, DEFAULT_CELLS, "{name}");
    }
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/tissue-fig8.toml"
    ))
    .unwrap();
    let without: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("cells"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_ne!(without, text);
    let scene = Scene::parse(&without, "tissue-fig8.toml without cells").unwrap();
    assert_eq!(scene.cells, DEFAULT_CELLS);
}
