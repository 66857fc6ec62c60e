//! Results pinned to the last bit: a dozen rigid-tissue trials across the shipped
//! scenarios (every perturbation model), the Table I reference row at grid 10, and the
//! Figure 8 closed-loop error in the FEM tissue (on one thread per step and on two: the
//! same bits). A change to any of them is a change of behaviour, made on purpose in a
//! commit of its own that re-pins them.
//!
//! The pinned values live in `tests/pins.toml`. To regenerate them after a deliberate
//! change of behaviour, run
//!
//! ```text
//! NEEDLESTEER_REPIN=1 cargo test --release -p needlesteer-experiments --test pinned
//! ```
//!
//! which writes every pin's present value into the file instead of comparing it, and
//! review the change with `git diff`. The physics itself is carried by tolerance tests
//! against independent truth (CalculiX, analytic solutions, mesh convergence), not by
//! these pins.

use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use needlesteer_experiments::{sweep, Scenario};
use std::collections::BTreeMap;
use std::sync::Mutex;

/// The pins file, beside this test.
const PINS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/pins.toml");

/// Serialises the read-modify-write of the pins file when re-pinning.
static REPIN: Mutex<()> = Mutex::new(());

/// Compares `got` with the pin `name` of `tests/pins.toml` to the last bit, or writes it
/// there when `NEEDLESTEER_REPIN` is set.
fn pin(name: &str, got: f64) {
    let read = || -> BTreeMap<String, f64> {
        let text = std::fs::read_to_string(PINS).unwrap_or_default();
        toml::from_str(&text).unwrap_or_else(|e| panic!("{PINS}: {e}"))
    };
    if std::env::var_os("NEEDLESTEER_REPIN").is_some() {
        let _lock = REPIN.lock().unwrap_or_else(|e| e.into_inner());
        let mut pins = read();
        pins.insert(name.to_string(), got);
        let mut text = String::from(
            "# Pinned results of tests/pinned.rs.\n\
             # Regenerate: NEEDLESTEER_REPIN=1 cargo test --release -p needlesteer-experiments --test pinned\n",
        );
        for (k, v) in &pins {
            text.push_str(&format!("\"{k}\" = {v:?}\n"));
        }
        std::fs::write(PINS, text).unwrap();
        return;
    }
    let want = read()
        .get(name)
        .copied()
        .unwrap_or_else(|| panic!("no pin {name:?} in {PINS}"));
    assert_eq!(
        got.to_bits(),
        want.to_bits(),
        "{name}: got {got:?}, pinned {want:?}"
    );
}

/// (scenario file, trial index at grid 5).
const RIGID: [(&str, usize); 13] = [
    ("table1-reference", 3),
    ("table1-reference-discrete", 7),
    ("table1-reduced-twist", 11),
    ("table1-no-maneuver", 16),
    ("table1-bounded", 20),
    ("table2-target-noise-2", 2),
    ("table2-target-noise-4", 8),
    ("table2-pose-noise", 13),
    ("table2-deflections", 18),
    ("table2-deflections-axes", 18),
    ("table2-curvature-08", 6),
    ("table2-curvature-12", 22),
    ("table2-twist-lag", 12),
];

fn scenario(name: &str, grid: usize) -> Scenario {
    let path = format!("{}/../../scenarios/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    Scenario::parse(&text, &path, Some(grid)).unwrap()
}

#[test]
fn a_dozen_rigid_trials_are_bit_identical() {
    for (name, index) in RIGID {
        let r = sweep::run_one(&scenario(name, 5), index).unwrap();
        pin(&format!("rigid {name} trial {index}"), r.final_error);
    }
}

#[test]
fn table1_reference_row_at_grid_10_is_bit_identical() {
    let s = scenario("table1-reference", 10);
    let records = sweep::run_scenario(&s, None, &|| {}).unwrap();
    let summary = sweep::Summary::of(&records, s.controller.radius);
    assert_eq!(summary.trials, 100);
    pin("table1 reference grid 10 mean % r", summary.mean_pct_r);
    pin("table1 reference grid 10 std % r", summary.std_pct_r);
}

/// The Figure 8 closed loop on the default mesh (12 cells).
#[test]
fn fig8_closed_loop_error_on_the_default_mesh_is_bit_identical() {
    let scene = Scene::builtin("fig8").unwrap();
    assert_eq!(scene.cells, needlesteer_fem::mesh::DEFAULT_CELLS);
    let r = run_trial_fem(&scene, Mode::Closed, None, &mut Quiet).unwrap();
    pin("fig8 closed default mesh mm", r.final_error_mm);
}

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

/// On the sweep mesh (8 cells), where the studies of many trials run, on one thread
/// per step (`step_threads = "one"`; the default there is two).
#[test]
fn fig8_closed_loop_error_is_bit_identical() {
    let got = fig8_on_the_sweep_mesh(needlesteer_fem::StepThreads::One);
    pin("fig8 closed sweep mesh mm", got);
}

/// On two threads per step (`step_threads = "two"`): the same bits as on one (a step's
/// halves are fixed and added in order, and the factorization runs on one thread).
#[test]
fn fig8_closed_loop_error_on_two_threads_per_step_is_bit_identical() {
    let got = fig8_on_the_sweep_mesh(needlesteer_fem::StepThreads::Two);
    pin("fig8 closed sweep mesh mm", got);
}
