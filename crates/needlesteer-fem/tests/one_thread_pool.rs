//! A two-thread step called from outside a rayon pool of one thread.
//!
//! The step moves into the pool and spawns a job that keeps the other worker busy
//! taking its halves until the step ends. With one worker there is no other: the job
//! must then wait in the queue and return at once when the scope runs it after the
//! step, rather than take the only thread while the step still needs it (which would
//! hang). This file is its own process, so it can make the global pool one thread.

use nalgebra::Vector3;
use needlesteer_fem::{Material, Tissue};
use std::sync::mpsc;
use std::time::Duration;

/// Three steps of an 8-cell cube under a lateral push on its top face.
fn steps(parallel: bool) -> Vec<nalgebra::Point3<f64>> {
    let mut t = Tissue::paper_cube(8, Material::default()).unwrap();
    t.set_parallel_step(parallel);
    let mut f = vec![Vector3::zeros(); t.positions().len()];
    for (i, p) in t.mesh().nodes.iter().enumerate() {
        if (p.y - 0.1).abs() < 1e-12 {
            f[i].x = 0.05;
        }
    }
    for _ in 0..3 {
        t.step(0.02, &f).unwrap();
    }
    t.positions().to_vec()
}

#[test]
fn two_thread_step_from_outside_a_one_thread_pool_finishes_with_the_serial_bits() {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .expect("this test's process sets the global pool first");
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || send.send(steps(true)).unwrap());
    let two = receive
        .recv_timeout(Duration::from_secs(120))
        .expect("the two-thread step finished within 120 s");
    assert!(two == steps(false), "the same positions, bit for bit");
    assert!(
        two != Tissue::paper_cube(8, Material::default())
            .unwrap()
            .positions()
    );
}
