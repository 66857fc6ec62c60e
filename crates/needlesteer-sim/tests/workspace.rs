//! Safe execution in bounded workspaces with obstacles.

use nalgebra::Point3;
use needlesteer_control::{workspace, Controller, ControllerConfig, Termination, Workspace};
use needlesteer_math::Pose;
use needlesteer_sim::{region_r_grid, run_trial, trial_rng, RigidTissue, TrialConfig};
use rand::Rng;

fn trial(
    cfg: ControllerConfig,
    ws: &Workspace,
    target: Point3<f64>,
    index: u64,
) -> needlesteer_sim::TrialResult {
    let mut c = Controller::new(cfg).unwrap().with_workspace(ws.clone());
    let mut tissue = RigidTissue::new(Pose::identity(), target, 1.0)
        .unwrap()
        .with_workspace(ws.clone());
    let tc = TrialConfig {
        record_trace: true,
        ..TrialConfig::for_radius(1.0)
    };
    run_trial(&mut c, &mut tissue, &tc, &mut trial_rng(3, index)).unwrap()
}

/// With the exact model, the executed tip path never leaves the box or enters an
/// obstacle, over many random scenes of boxes, spheres, box obstacles and capsules.
#[test]
fn executed_paths_never_collide() {
    let mut rng = trial_rng(2026, 0);
    let mut trials = 0;
    for scene in 0..24u64 {
        let half = rng.random_range(1.5..3.5);
        let mut ws = Workspace::boxed(
            Point3::new(-half, -half, 0.0),
            Point3::new(half, half, rng.random_range(3.0..7.0)),
        )
        .unwrap();
        for _ in 0..rng.random_range(2..8) {
            let c = Point3::new(
                rng.random_range(-1.5..1.5),
                rng.random_range(-1.5..1.5),
                rng.random_range(0.8..5.0),
            );
            ws = match rng.random_range(0..3) {
                0 => ws.with_sphere(c, rng.random_range(0.1..0.6)).unwrap(),
                1 => ws
                    .with_box(c, c + nalgebra::Vector3::new(0.4, 0.3, 0.5))
                    .unwrap(),
                _ => ws
                    .with_capsule(c, c + nalgebra::Vector3::new(1.0, 0.5, 0.2), 0.15)
                    .unwrap(),
            };
        }
        if !ws.admits(&Point3::origin()) {
            continue;
        }
        for k in 0..4u64 {
            let target = Point3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-2.5..2.5),
                rng.random_range(1.5..5.5),
            );
            let cfg = ControllerConfig {
                refine: k % 2 == 0,
                maneuver: k != 3,
                ..Default::default()
            };
            let r = trial(cfg, &ws, target, scene * 4 + k);
            trials += 1;
            assert!(!r.collided, "scene {scene} target {target}: collided");
            for row in &r.trace {
                let p = Point3::new(row.x, row.y, row.z);
                assert!(
                    ws.clearance(&p) >= 0.0,
                    "scene {scene}: trace point {p} in collision"
                );
            }
        }
    }
    assert!(trials >= 60, "only {trials} trials ran");
}

/// Mean ≤ 1.0 % r over region R in the Table I box (paper: 1.0).
#[test]
fn accuracy_in_the_paper_box() {
    let ws = workspace::paper_box(1.0);
    let grid = region_r_grid(7, 1.0);
    let errors: Vec<f64> = grid
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let r = trial(ControllerConfig::default(), &ws, *t, i as u64);
            assert!(!r.collided);
            r.final_error
        })
        .collect();
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    assert!(mean <= 0.01, "mean {:.3} % r", 100.0 * mean);
}

/// When every proposal is blocked the controller stops with `blocked` instead
/// of colliding. Here the workspace is a slab 0.001 r thick around the insertion point.
#[test]
fn blocked_when_every_proposal_is_cut() {
    let ws = Workspace::boxed(Point3::new(-1.0, -1.0, 0.0), Point3::new(1.0, 1.0, 0.001)).unwrap();
    let r = trial(
        ControllerConfig::default(),
        &ws,
        Point3::new(0.0, 0.0, 3.0),
        0,
    );
    assert_eq!(r.termination, Termination::Blocked);
    assert!(!r.collided);
    assert!(r.inserted_length <= 0.001 + 1e-12);
}

/// An obstacle straight between the needle and the target is avoided, and the needle
/// still gets close to the target behind it.
#[test]
fn obstacle_in_the_way_is_avoided() {
    let ws = workspace::paper_box(1.0)
        .with_sphere(Point3::new(0.0, 0.0, 2.0), 0.4)
        .unwrap();
    let r = trial(
        ControllerConfig::default(),
        &ws,
        Point3::new(0.0, 0.0, 4.0),
        0,
    );
    assert!(!r.collided);
    assert!(r.min_clearance >= 0.0);
    assert!(r.final_error < 0.05, "final error {}", r.final_error);
}
