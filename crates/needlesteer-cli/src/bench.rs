//! The `bench` command: controller-iteration latency on fixed suites.

use crate::args::{BenchArgs, Suite};
use crate::steer::run_one;
use anyhow::Result;
use needlesteer_control::{Controller, ControllerConfig};
use needlesteer_sim::region_r_grid;
use serde::Serialize;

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
pub fn bench(a: &BenchArgs) -> Result<()> {
    let (cfg, targets, name) = match a.suite {
        Suite::Unbounded => (
            ControllerConfig::default(),
            region_r_grid(10, 1.0),
            "unbounded: 10 x 10 cell centres over region R, default controller",
        ),
    };
    let mut controller = Controller::new(cfg)?;
    // Warm-up: one trial untimed (page faults, caches).
    run_one(&mut controller, targets[0], 0, 0, false)?;
    let mut times = Vec::new();
    for _ in 0..a.repeat {
        for (i, t) in targets.iter().enumerate() {
            let r = run_one(&mut controller, *t, 0, i as u64, false)?;
            times.extend(r.step_times_s);
        }
    }
    let l = latency(&mut times);
    if a.json {
        println!("{}", serde_json::to_string(&l)?);
    } else {
        println!("suite {name}");
        println!(
            "{} controller iterations: mean {:.2} us, median {:.2} us, p99 {:.2} us, max {:.2} us",
            l.iterations, l.mean_us, l.p50_us, l.p99_us, l.max_us
        );
    }
    Ok(())
}
