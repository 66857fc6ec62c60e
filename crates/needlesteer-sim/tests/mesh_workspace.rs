//! Closed-loop trials among triangle-mesh obstacles and inside a mesh region: the
//! executed tip path, traced every 0.002 r, never enters a mesh obstacle nor leaves the
//! mesh region, judged by the winding number of the meshes (independent of the meshes'
//! own inside test).

use nalgebra::Point3;
use needlesteer_control::workspace::mesh_fixtures::{
    icosphere, torus, triangle_points, winding_number,
};
use needlesteer_control::workspace::MeshSolid;
use needlesteer_control::{Controller, ControllerConfig, Workspace};
use needlesteer_math::Pose;
use needlesteer_sim::{run_trial, trial_rng, RigidTissue, TrialConfig, TrialResult};
use rand::Rng;
use std::sync::Arc;

fn trial(ws: &Workspace, target: Point3<f64>, index: u64) -> TrialResult {
    let mut c = Controller::new(ControllerConfig::default())
        .unwrap()
        .with_workspace(ws.clone());
    let mut tissue = RigidTissue::new(Pose::identity(), target, 1.0)
        .unwrap()
        .with_workspace(ws.clone());
    let tc = TrialConfig {
        record_trace: true,
        trace_spacing: 0.002,
        ..TrialConfig::for_radius(1.0)
    };
    run_trial(&mut c, &mut tissue, &tc, &mut trial_rng(9, index)).unwrap()
}

/// The winding number of the mesh about `p`: 1 inside, 0 outside.
fn winding(m: &MeshSolid, p: &Point3<f64>) -> f64 {
    winding_number(triangle_points(m), p)
}

fn trace_points(r: &TrialResult) -> impl Iterator<Item = Point3<f64>> + '_ {
    r.trace.iter().map(|row| Point3::new(row.x, row.y, row.z))
}

#[test]
fn executed_paths_never_enter_a_mesh_obstacle() {
    let mut rng = trial_rng(2028, 0);
    let mut trials = 0;
    for scene in 0..10u64 {
        let mut ws =
            Workspace::boxed(Point3::new(-3.0, -3.0, 0.0), Point3::new(3.0, 3.0, 6.0)).unwrap();
        let mut meshes = Vec::new();
        for k in 0..3 {
            let c = Point3::new(
                rng.random_range(-1.2..1.2),
                rng.random_range(-2.0..1.0),
                rng.random_range(1.0..4.5),
            );
            let m = if k == 1 {
                torus(c, 0.6, 0.2, (24, 12)).unwrap()
            } else {
                icosphere(c, rng.random_range(0.2..0.6), 2).unwrap()
            };
            let m = Arc::new(m);
            ws = ws.with_obstacle(m.clone());
            meshes.push(m);
        }
        if !ws.admits(&Point3::origin()) {
            continue;
        }
        for k in 0..3u64 {
            let target = Point3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-2.5..2.5),
                rng.random_range(1.5..5.5),
            );
            let r = trial(&ws, target, scene * 3 + k);
            trials += 1;
            assert!(
                !r.collided && r.min_clearance >= 0.0,
                "scene {scene}: collided"
            );
            assert!(r.trace.len() > 10);
            for p in trace_points(&r) {
                for m in &meshes {
                    if m.bounds().dilated(1e-9).contains_point(&p) {
                        assert!(winding(m, &p) < 0.5, "scene {scene}: {p} inside a mesh");
                    }
                }
            }
        }
    }
    assert!(trials >= 15, "only {trials} trials ran");
}

/// The tissue is a meshed ball the needle enters at its surface; targets inside it are
/// reached without the tip leaving it.
#[test]
fn executed_paths_stay_inside_a_mesh_region() {
    // The ball of radius 3 about (0, 0, 2.999): the origin is just inside its surface.
    let tissue = Arc::new(icosphere(Point3::new(0.0, 0.0, 2.999), 3.0, 4).unwrap());
    let ws = Workspace::unbounded().with_region(tissue.clone());
    assert!(ws.admits(&Point3::origin()));
    let mut rng = trial_rng(2029, 0);
    let mut close = 0;
    for k in 0..12u64 {
        let target = Point3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-2.0..0.5),
            rng.random_range(2.0..5.0),
        );
        let r = trial(&ws, target, k);
        assert!(
            !r.collided && r.min_clearance >= 0.0,
            "target {target}: left the region"
        );
        for p in trace_points(&r) {
            assert!(
                winding(&tissue, &p) > 0.5,
                "target {target}: {p} outside the tissue"
            );
        }
        close += (r.final_error < 0.05) as usize;
    }
    assert!(close >= 6, "only {close} of 12 targets reached");
}
