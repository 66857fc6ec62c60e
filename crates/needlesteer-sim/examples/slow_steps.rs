//! Exploration: the slowest controller steps in the box workspace.
use needlesteer_control::{workspace, Controller, ControllerConfig, Estimate, Step};
use needlesteer_math::{kinematics::advance, Pose};
use needlesteer_sim::region_r_grid;

fn main() {
    let ws = workspace::bench_obstacles(1.0);
    let mut c = Controller::new(ControllerConfig::default())
        .unwrap()
        .with_workspace(ws);
    let mut rows = vec![];
    for target in region_r_grid(12, 1.0) {
        let mut tip = Pose::identity();
        c.reset();
        for it in 0..100000 {
            let s = c.step(&Estimate { tip, target }).unwrap();
            let r = *s.report();
            rows.push((
                r.elapsed_s * 1e6,
                r.stats,
                it,
                tip.translation.vector,
                r.current_distance,
                r.predicted_distance,
                format!("{:?}", r.selected),
                matches!(s, Step::Done { .. }),
            ));
            match s {
                Step::Insert { command, .. } => {
                    tip = advance(&tip, 1.0, command.twist_rate, command.insertion)
                }
                Step::Done { .. } => break,
            }
        }
    }
    println!("steps {}", rows.len());
    rows.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap());
    for r in rows.iter().take(12) {
        println!(
            "{:.0}us {:?} it {} tip [{:.3},{:.3},{:.3}] cur {:.4} pred {:.4} {} done {}",
            r.0, r.1, r.2, r.3.x, r.3.y, r.3.z, r.4, r.5, r.6, r.7
        );
    }
}
