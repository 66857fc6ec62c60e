//! Exploration: accuracy and latency over region R in several workspaces.
use needlesteer_control::{workspace, Controller, ControllerConfig, Workspace};
use needlesteer_math::Pose;
use needlesteer_sim::{region_r_grid, run_trial, trial_rng, RigidTissue, TrialConfig};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(12);
    let cases: Vec<(&str, ControllerConfig, Workspace)> = vec![
        (
            "unbounded",
            ControllerConfig::default(),
            Workspace::unbounded(),
        ),
        (
            "box",
            ControllerConfig::default(),
            workspace::paper_box(1.0),
        ),
        (
            "box-discrete",
            ControllerConfig {
                refine: false,
                ..Default::default()
            },
            workspace::paper_box(1.0),
        ),
        (
            "obstacles",
            ControllerConfig::default(),
            workspace::bench_obstacles(1.0),
        ),
    ];
    for (name, cfg, ws) in cases {
        let mut c = Controller::new(cfg).unwrap().with_workspace(ws.clone());
        let (mut errs, mut times, mut coll, mut blocked, mut minc) =
            (vec![], vec![], 0, 0, f64::INFINITY);
        let t0 = std::time::Instant::now();
        for (i, t) in region_r_grid(n, 1.0).into_iter().enumerate() {
            if !ws.admits(&t) {
                continue;
            }
            let mut tis = RigidTissue::new(Pose::identity(), t, 1.0)
                .unwrap()
                .with_workspace(ws.clone());
            let r = run_trial(
                &mut c,
                &mut tis,
                &TrialConfig::for_radius(1.0),
                &mut trial_rng(0, i as u64),
            )
            .unwrap();
            errs.push(r.final_error);
            times.extend(r.step_times_s.iter().copied());
            coll += r.collided as usize;
            blocked += (r.termination.as_str() == "blocked") as usize;
            minc = minc.min(r.min_clearance);
        }
        let m = errs.iter().sum::<f64>() / errs.len() as f64;
        let sd = (errs.iter().map(|e| (e - m).powi(2)).sum::<f64>() / errs.len() as f64).sqrt();
        times.sort_by(f64::total_cmp);
        let q = |f: f64| times[((times.len() as f64 * f) as usize).min(times.len() - 1)] * 1e6;
        println!("{name:13} trials {} mean {:.3}%r sd {:.3} collided {coll} blocked {blocked} minclear {minc:.4} | p50 {:.1}us p99 {:.1}us max {:.0}us wall {:.1}s",
            errs.len(), m * 100.0, sd * 100.0, q(0.5), q(0.99), q(1.0), t0.elapsed().as_secs_f64());
    }
}
