//! The baseline comparison: every controller in every rigid condition and in the FEM
//! tissue, measured the same way.

use needlesteer_control::{SlidingMode, Termination};
use needlesteer_experiments::baselines::{self, BaselineOptions, Condition, ControllerKind};
use needlesteer_experiments::deformable::{run_policy_fem, Quiet, Scene};
use needlesteer_experiments::Silent;
use needlesteer_fem::mesh::SWEEP_CELLS;
use std::collections::HashSet;

fn rigid() -> Vec<Condition> {
    Condition::ALL
        .into_iter()
        .filter(|c| !c.is_tissue())
        .collect()
}

/// One row per controller and rigid condition, each with the same trials; the
/// baselines reach region R unperturbed (sliding mode within 2 % r on nearly every
/// target, as Rucker et al. report for reachable targets); the helical MPC never
/// collides with the obstacle suite it knows; the CSV holds every row.
#[test]
fn every_controller_runs_every_rigid_condition() {
    let options = BaselineOptions {
        grid: 5,
        seed: Some(3),
        conditions: rigid(),
    };
    let t = baselines::run(&options, &Silent).unwrap();
    assert_eq!(t.rows.len(), 9 * ControllerKind::ALL.len());
    let keys: HashSet<_> = t.rows.iter().map(|r| (r.controller, r.condition)).collect();
    assert_eq!(keys.len(), t.rows.len());
    for r in &t.rows {
        // The same trials for every controller; the obstacle condition drops targets
        // inside a sphere.
        let first = t.rows.iter().find(|q| q.condition == r.condition).unwrap();
        assert_eq!(r.trials, first.trials, "{r:?}");
        if r.condition != Condition::Obstacles {
            assert_eq!(r.trials, 25, "{r:?}");
        }
        assert!(r.trials > 0 && r.trials <= 25);
        let m = r.mean_pct_r.unwrap();
        assert!(m.is_finite() && m >= 0.0 && r.mean_mm.is_none());
        assert!(r.median_pct_r.unwrap() <= r.p95_pct_r.unwrap());
        assert!((0.0..=1.0).contains(&r.success_rate));
        // No path is shorter than the straight line to its target, less the arrival
        // tolerance.
        assert!(r.length_ratio >= 0.99, "{r:?}");
        assert!(r.rotation_rad > 0.0);
        let ended: usize = r.terminations.values().sum();
        assert_eq!(ended, r.trials);
        assert_eq!(r.terminations.get(&Termination::LengthLimit), None);
        assert_eq!(r.terminations.get(&Termination::IterationLimit), None);
    }
    let row = |c, k| {
        t.rows
            .iter()
            .find(|r| r.controller == c && r.condition == k)
            .unwrap()
    };
    use ControllerKind::*;
    let sm = row(SlidingMode, Condition::Unperturbed);
    assert!(sm.success_rate >= 0.95, "{sm:?}");
    assert_eq!(sm.terminations[&Termination::Passed], 25);
    assert!(row(DutyCycling, Condition::Unperturbed).success_rate >= 0.8);
    assert!(row(HelicalMpc, Condition::Unperturbed).mean_pct_r.unwrap() < 0.3);
    for c in [HelicalMpcPaper, HelicalMpc, HelicalMpcRobust] {
        assert_eq!(row(c, Condition::Obstacles).collisions, 0, "{c:?}");
    }
    let csv = baselines::csv(&t).unwrap();
    assert_eq!(csv.lines().count(), 1 + t.rows.len());
    assert!(csv.starts_with("controller,condition,trials,mean_pct_r"));
    let dir = std::env::temp_dir().join(format!("needlesteer-baselines-{}", std::process::id()));
    let files = baselines::write(&dir, &t).unwrap();
    for f in files {
        assert!(
            std::fs::metadata(&f).unwrap().len() > 100,
            "{}",
            f.display()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The same seed gives the same table whatever the thread count (step times aside).
#[test]
fn the_table_does_not_depend_on_the_thread_count() {
    let options = BaselineOptions {
        grid: 3,
        seed: None,
        conditions: rigid(),
    };
    let strip = |mut t: baselines::BaselineTable| {
        for r in &mut t.rows {
            r.step_us_median = 0.0;
            r.step_us_max = 0.0;
        }
        t
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| baselines::run(&options, &Silent).unwrap());
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| baselines::run(&options, &Silent).unwrap());
    assert_eq!(strip(one), strip(two));
}

/// Sliding mode runs in the FEM tissue through the same plant as the helical
/// controller and reaches the Figure 8 target within 1 mm (2 % r), stopping by its own
/// rule; it rotates at φ_max throughout, so its base rotation is φ_max times the
/// inserted length.
#[test]
fn sliding_mode_steers_in_deformable_tissue() {
    let scene = Scene {
        cells: SWEEP_CELLS,
        ..Scene::builtin("fig8").unwrap()
    };
    let mut sm = SlidingMode::new(&scene.controller).unwrap();
    let t = run_policy_fem(&scene, &mut sm, None, &mut Quiet).unwrap();
    assert_eq!(t.termination, Termination::Passed);
    assert!(t.final_error_mm < 1.0, "{} mm", t.final_error_mm);
    let expected = scene.controller.max_twist * t.inserted_length_mm * 1e-3;
    assert!(
        (t.rotation_rad - expected).abs() < 1e-6 * expected,
        "{} vs {expected}",
        t.rotation_rad
    );
    assert!(t.min_volume_ratio > 0.5);
}

/// A grid beyond the documented limit is refused with the value named.
#[test]
fn an_oversized_grid_is_refused() {
    let e = baselines::run(
        &BaselineOptions {
            grid: baselines::MAX_GRID + 1,
            ..Default::default()
        },
        &Silent,
    )
    .unwrap_err();
    assert!(e.is_input());
    assert!(e.to_string().contains("101"), "{e}");
}
