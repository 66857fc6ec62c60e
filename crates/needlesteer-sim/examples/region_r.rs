//! Exploration: accuracy over region R for several controller settings.
use nalgebra::Point3;
use needlesteer_control::{Controller, ControllerConfig, StepPolicy};
use needlesteer_math::Pose;
use needlesteer_sim::{run_trial, RigidTissue, TrialConfig};
use rand::SeedableRng;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(12);
    let configs: Vec<(&str, ControllerConfig)> = vec![
        ("default", ControllerConfig::default()),
        (
            "paper-discrete",
            ControllerConfig {
                refine: false,
                ..Default::default()
            },
        ),
        (
            "refine-h50",
            ControllerConfig {
                helices: 50,
                ..Default::default()
            },
        ),
        (
            "full-refresh",
            ControllerConfig {
                step_policy: StepPolicy::FullRefresh,
                ..Default::default()
            },
        ),
        (
            "h400",
            ControllerConfig {
                helices: 400,
                ..Default::default()
            },
        ),
        (
            "no-maneuver",
            ControllerConfig {
                maneuver: false,
                ..Default::default()
            },
        ),
    ];
    for (name, cfg) in configs {
        let mut c = Controller::new(cfg).unwrap();
        let mut errs = vec![];
        let mut times = vec![];
        let mut nodes = 0u64;
        let t0 = std::time::Instant::now();
        for i in 0..n {
            for j in 0..n {
                let y = -3.0 + 6.0 * (i as f64 + 0.5) / n as f64;
                let z = 1.5 + 4.5 * (j as f64 + 0.5) / n as f64;
                let mut t =
                    RigidTissue::new(Pose::identity(), Point3::new(0.0, y, z), 1.0).unwrap();
                let mut rng = rand::rngs::StdRng::seed_from_u64(0);
                let r = run_trial(&mut c, &mut t, &TrialConfig::for_radius(1.0), &mut rng).unwrap();
                errs.push(r.final_error);
                times.extend(r.step_times_s.iter().copied());
                nodes += r.step_nodes.iter().sum::<u64>();
            }
        }
        let m = errs.iter().sum::<f64>() / errs.len() as f64;
        let sd = (errs.iter().map(|e| (e - m).powi(2)).sum::<f64>() / errs.len() as f64).sqrt();
        let mx = errs.iter().cloned().fold(0.0, f64::max);
        times.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let p50 = times[times.len() / 2] * 1e6;
        let p99 = times[times.len() * 99 / 100] * 1e6;
        let tmax = times.last().unwrap() * 1e6;
        println!("{name:14} mean {:.3}%r sd {:.3} max {:.2}  iters {} p50 {p50:.1}us p99 {p99:.1}us max {tmax:.0}us nodes/it {:.0} wall {:.1}s",
            m * 100.0, sd * 100.0, mx * 100.0, times.len(), nodes as f64 / times.len() as f64, t0.elapsed().as_secs_f64());
    }
}
