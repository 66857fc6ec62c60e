//! `Controller::step` allocates nothing after its first call, in every configuration:
//! a counting global allocator watches every call of whole trials (including the call
//! that ends a trial and the next trial's first), unbounded and in a workspace with
//! obstacles (built-in shapes, and a mesh region with mesh obstacles), with lag compensation, the Kalman filter and curvature estimation.

use nalgebra::Point3;
use needlesteer_control::{
    workspace, Controller, ControllerConfig, Estimate, EstimatorConfig, EstimatorKind, Step,
};
use needlesteer_math::{kinematics::advance, Pose};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations of the thread that switched counting on (the test harness's
/// own threads allocate as they please).
struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    if COUNTING.with(Cell::get) {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Runs two trials per target through `c`, on a needle whose true radius is
/// `true_radius`, counting the allocations of every step after the very first.
fn allocations(mut c: Controller, true_radius: f64) -> usize {
    let targets = [
        Point3::new(0.0, -1.0, 3.0),
        Point3::new(0.5, 1.5, 4.0),
        Point3::new(0.0, 0.3, 3.075),
    ];
    let mut first = true;
    let mut count = 0;
    for target in targets.iter().chain(targets.iter()) {
        let mut tip = Pose::identity();
        for _ in 0..5000 {
            let e = Estimate {
                tip,
                target: *target,
            };
            ALLOCATIONS.with(|a| a.set(0));
            COUNTING.with(|on| on.set(!first));
            let step = c.step(&e).unwrap();
            COUNTING.with(|on| on.set(false));
            count += ALLOCATIONS.with(Cell::get);
            first = false;
            match step {
                Step::Insert { command, .. } => {
                    tip = advance(&tip, true_radius, command.twist_rate, command.insertion)
                }
                Step::Done { .. } => break,
            }
        }
    }
    count
}

#[test]
fn step_allocates_nothing_after_the_first_call() {
    let plain = Controller::new(ControllerConfig::default()).unwrap();
    assert_eq!(allocations(plain, 1.0), 0, "default");

    let bounded = Controller::new(ControllerConfig::default())
        .unwrap()
        .with_workspace(workspace::bench_obstacles(1.0));
    assert_eq!(allocations(bounded, 1.0), 0, "workspace with obstacles");

    let organ = workspace::mesh_fixtures::icosphere(Point3::new(0.3, -0.5, 2.0), 0.4, 4).unwrap();
    let ring =
        workspace::mesh_fixtures::torus(Point3::new(0.0, 1.0, 3.0), 0.5, 0.15, (64, 32)).unwrap();
    let tissue = workspace::mesh_fixtures::icosphere(Point3::new(0.0, 0.0, 2.9), 3.0, 4).unwrap();
    let meshes = Controller::new(ControllerConfig::default())
        .unwrap()
        .with_workspace(
            workspace::Workspace::unbounded()
                .with_region(std::sync::Arc::new(tissue))
                .with_obstacle(std::sync::Arc::new(organ))
                .with_obstacle(std::sync::Arc::new(ring)),
        );
    assert_eq!(allocations(meshes, 1.0), 0, "mesh region and obstacles");

    let lag = Controller::new(ControllerConfig {
        lag_compensation: true,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(allocations(lag, 1.0), 0, "lag compensation");

    let estimated = Controller::new(ControllerConfig::default())
        .unwrap()
        .with_estimator(EstimatorConfig {
            kind: EstimatorKind::Kalman,
            curvature: true,
            ..Default::default()
        })
        .unwrap();
    assert_eq!(
        allocations(estimated, 0.8),
        0,
        "Kalman filter and curvature estimation"
    );
}
