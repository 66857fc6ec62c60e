//! Results pinned to the last bit: a dozen rigid-tissue trials across the shipped
//! scenarios (every perturbation model), the Table I reference row at grid 10, and the
//! Figure 8 closed-loop error in the FEM tissue. A change to any of them is a change of
//! behaviour, made on purpose in a commit of its own that re-pins them.

use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_experiments::{sweep, Scenario};

/// (scenario file, trial index at grid 5, final error's bits).
const RIGID: [(&str, usize, u64); 13] = [
    ("table1-reference", 3, 0x3e4d926f3a62db12),
    ("table1-reference-discrete", 7, 0x3f73510ebcc8113b),
    ("table1-reduced-twist", 11, 0x3f7eae322856b9a3),
    ("table1-no-maneuver", 16, 0x3f88fb26d567a8a2),
    ("table1-bounded", 20, 0x3ee8d95c9885f237),
    ("table2-target-noise-2", 2, 0x3f8a7fa01bb9ec75),
    ("table2-target-noise-4", 8, 0x3fa58f2141a45ed3),
    ("table2-pose-noise", 13, 0x3fa8d4973b08911d),
    ("table2-deflections", 18, 0x3f8c623098b83ce8),
    ("table2-deflections-axes", 18, 0x3f8f096000927067),
    ("table2-curvature-08", 6, 0x3f7d29e26dfd6b07),
    ("table2-curvature-12", 22, 0x3f6ab9ad52cba5ab),
    ("table2-twist-lag", 12, 0x3f1c339f70477527),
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
    assert_eq!(summary.mean_pct_r.to_bits(), 0x3faf1801b02c6b6c); // 0.06073003078036873 % r
    assert_eq!(summary.std_pct_r.to_bits(), 0x3fcb29e7dd87fa95); // 0.2122163612074998 % r
}

#[test]
fn fig8_closed_loop_error_is_bit_identical() {
    let scene = Scene::builtin("fig8").unwrap();
    let r = run_trial_fem(&scene, Mode::Closed, f64::INFINITY, &mut Quiet).unwrap();
    assert_eq!(r.final_error_mm, 0.005331754397529873);
}
