//! Results pinned to the last bit: a dozen rigid-tissue trials across the shipped
//! scenarios (every perturbation model), the Table I reference row at grid 10, and the
//! Figure 8 closed-loop error in the FEM tissue. A change to any of them is a change of
//! behaviour, made on purpose in a commit of its own that re-pins them.

use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_experiments::{sweep, Scenario};

/// (scenario file, trial index at grid 5, final error's bits).
const RIGID: [(&str, usize, u64); 13] = [
    ("table1-reference", 3, 0x3efd72178215dbe5),
    ("table1-reference-discrete", 7, 0x3f73510ebcc8113b),
    ("table1-reduced-twist", 11, 0x3f7eb0de09e75af7),
    ("table1-no-maneuver", 16, 0x3f8b124c6bdc0597),
    ("table1-bounded", 20, 0x3f2df829da023ad0),
    ("table2-target-noise-2", 2, 0x3f8f38ad9f6aa5c4),
    ("table2-target-noise-4", 8, 0x3fb3b047ac8e15ab),
    ("table2-pose-noise", 13, 0x3fa3882b5d199689),
    ("table2-deflections", 18, 0x3f99c570c60c5013),
    ("table2-deflections-axes", 18, 0x3faa13608502c348),
    ("table2-curvature-08", 6, 0x3f81c013e6f957b9),
    ("table2-curvature-12", 22, 0x3f70418495cc974d),
    ("table2-twist-lag", 12, 0x3f32950cf6ed7fe7),
];

fn scenario(name: &str, grid: usize) -> Scenario {
    let path = format!("{}/../../scenarios/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Scenario::parse(&text, &path, Some(grid)).unwrap()
}

#[test]
fn a_dozen_rigid_trials_are_bit_identical() {
    let mut got = Vec::new();
    for (name, index, _) in RIGID {
        let r = sweep::run_one(&scenario(name, 5), index).unwrap();
        got.push(r.final_error.to_bits());
    }
    let want: Vec<u64> = RIGID.iter().map(|r| r.2).collect();
    assert_eq!(got, want);
}

#[test]
fn table1_reference_row_at_grid_10_is_bit_identical() {
    let s = scenario("table1-reference", 10);
    let records = sweep::run_scenario(&s, None, &|| {}).unwrap();
    let summary = sweep::Summary::of(&records, s.controller.radius);
    assert_eq!(summary.trials, 100);
    assert_eq!(summary.mean_pct_r.to_bits(), 0x3fb7af8ae9a0e59d); // 0.09252231792279138 % r
    assert_eq!(summary.std_pct_r.to_bits(), 0x3fc928d70317d1f1); // 0.19655883456256576 % r
}

/// The Figure 8 closed loop on the default mesh (12 cells).
#[test]
fn fig8_closed_loop_error_on_the_default_mesh_is_bit_identical() {
    let scene = Scene::builtin("fig8").unwrap();
    assert_eq!(scene.cells, needlesteer_fem::mesh::DEFAULT_CELLS);
    let r = run_trial_fem(&scene, Mode::Closed, None, &mut Quiet).unwrap();
    assert_eq!(r.final_error_mm, 0.1456825493892824);
}

/// The Figure 8 closed loop's final error on the sweep mesh (8 cells), where the studies
/// of many trials run, mm: the same bits on one thread per step and on two.
const FIG8_SWEEP_MESH_ERROR_MM: f64 = 0.0823437937081029;

/// The Figure 8 closed loop's final error on the sweep mesh with `threads` per step
/// (`[tissue] step_threads`), mm.
fn fig8_on_the_sweep_mesh(threads: needlesteer_fem::StepThreads) -> f64 {
    let scene = Scene {
        cells: needlesteer_fem::mesh::SWEEP_CELLS,
        step_threads: threads,
        ..Scene::builtin("fig8").unwrap()
    };
    run_trial_fem(&scene, Mode::Closed, None, &mut Quiet)
        .unwrap()
        .final_error_mm
}

/// On one thread per step (`step_threads = "one"`; the default there is two).
#[test]
fn fig8_closed_loop_error_is_bit_identical() {
    let got = fig8_on_the_sweep_mesh(needlesteer_fem::StepThreads::One);
    assert_eq!(got, FIG8_SWEEP_MESH_ERROR_MM);
}

/// On two threads per step (`step_threads = "two"`): the same bits as on one.
#[test]
fn fig8_closed_loop_error_on_two_threads_per_step_is_bit_identical() {
    let got = fig8_on_the_sweep_mesh(needlesteer_fem::StepThreads::Two);
    assert_eq!(got, FIG8_SWEEP_MESH_ERROR_MM);
}
