//! The `bench` command: controller-iteration latency on fixed suites.

use crate::args::{BenchArgs, Suite};
use anyhow::Result;
use nalgebra::Point3;
use needlesteer_control::{workspace, Controller, ControllerConfig, Step, Workspace};
use needlesteer_math::Pose;
use needlesteer_sim::{region_r_grid, trial_rng, RigidTissue};
use serde::Serialize;
use std::time::Instant;

/// Latency statistics, microseconds.
#[derive(Debug, Serialize)]
pub struct Latency {
    pub iterations: usize,
    pub mean_us: f64,
    pub p50_us: f64,
    pub p99_us: f64,
    pub max_us: f64,
}

/// Statistics of `times` (seconds); sorts it.
pub fn latency(times: &mut [f64]) -> Latency {
    times.sort_by(f64::total_cmp);
    let n = times.len();
    let q = |f: f64| -> f64 {
        if n == 0 {
            0.0
        } else {
            1e6 * times[((n as f64 * f).ceil() as usize).clamp(1, n) - 1]
        }
    };
    Latency {
        iterations: n,
        mean_us: if n == 0 {
            0.0
        } else {
            1e6 * times.iter().sum::<f64>() / n as f64
        },
        p50_us: q(0.5),
        p99_us: q(0.99),
        max_us: q(1.0),
    }
}

/// `needlesteer bench`.
///
/// Every iteration of every trial is timed `--samples` times from the same controller
/// state (a clone) and the fastest is kept: this measures the controller's own cost
/// and filters out preemption by the OS, which on a shared VM can stall any thread for
/// tens of milliseconds. `--samples 1` gives single-shot timings.
pub fn bench(a: &BenchArgs) -> Result<()> {
    let cfg = ControllerConfig::default();
    let (ws, name) = match a.suite {
        Suite::Unbounded => (
            Workspace::unbounded(),
            "unbounded: 10 x 10 cell centres over region R, default controller",
        ),
        Suite::Box => (
            workspace::paper_box(1.0),
            "box: 10 x 10 cell centres over region R in [-3,3]x[-3,3]x[0,6] r, default controller",
        ),
        Suite::Obstacles => (
            workspace::bench_obstacles(1.0),
            "obstacles: the box with 10 fixed spheres of radius 0.3 r, 10 x 10 grid over R (targets in obstacles skipped)",
        ),
    };
    let targets: Vec<Point3<f64>> = region_r_grid(10, 1.0)
        .into_iter()
        .filter(|t| ws.admits(t))
        .collect();
    let mut controller = Controller::new(cfg)?.with_workspace(ws.clone());
    let mut times = Vec::new();
    // One untimed warm-up trial (page faults, caches), then the timed suite.
    for pass in 0..=a.repeat {
        for (i, t) in targets.iter().enumerate() {
            if pass == 0 && i > 0 {
                break;
            }
            {
                let mut tissue =
                    RigidTissue::new(Pose::identity(), *t, 1.0)?.with_workspace(ws.clone());
                controller.reset();
                let mut rng = trial_rng(0, i as u64);
                for _ in 0..100_000 {
                    let estimate = tissue.image(&mut rng);
                    let mut best = f64::INFINITY;
                    for _ in 1..a.samples {
                        let mut probe = controller.clone();
                        let t0 = Instant::now();
                        let _ = std::hint::black_box(probe.step(&estimate)?);
                        best = best.min(t0.elapsed().as_secs_f64());
                    }
                    let t0 = Instant::now();
                    let step = controller.step(&estimate)?;
                    best = best.min(t0.elapsed().as_secs_f64());
                    if pass > 0 {
                        times.push(best);
                    }
                    match step {
                        Step::Insert { command, .. } => {
                            tissue.execute(&command, 1.0, &mut rng, |_| {});
                        }
                        Step::Done { .. } => break,
                    }
                }
            }
        }
    }
    let l = latency(&mut times);
    if a.json {
        println!("{}", serde_json::to_string(&l)?);
    } else {
        println!(
            "suite {name}; fastest of {} timings per iteration",
            a.samples
        );
        println!(
            "{} controller iterations: mean {:.2} us, median {:.2} us, p99 {:.2} us, max {:.2} us",
            l.iterations, l.mean_us, l.p50_us, l.p99_us, l.max_us
        );
    }
    Ok(())
}
