//! Exploration: which controller steps are slow.
use nalgebra::Point3;
use needlesteer_control::{Controller, ControllerConfig, Estimate, Step};
use needlesteer_math::{kinematics::advance, Pose};

fn main() {
    let n = 12;
    let mut c = Controller::new(ControllerConfig::default()).unwrap();
    let mut rows = vec![];
    for i in 0..n {
        for j in 0..n {
            let y = -3.0 + 6.0 * (i as f64 + 0.5) / n as f64;
            let z = 1.5 + 4.5 * (j as f64 + 0.5) / n as f64;
            let target = Point3::new(0.0, y, z);
            let mut tip = Pose::identity();
            c.reset();
            for it in 0..100000 {
                let s = c.step(&Estimate { tip, target }).unwrap();
                let r = *s.report();
                let p = tip.inverse_transform_point(&target);
                rows.push((
                    r.elapsed_s * 1e6,
                    r.stats.nodes,
                    r.stats.searched,
                    it,
                    p,
                    r.current_distance,
                    r.predicted_distance,
                    format!("{:?}", r.selected),
                ));
                match s {
                    Step::Insert { command, .. } => {
                        tip = advance(&tip, 1.0, command.twist_rate, command.insertion)
                    }
                    Step::Done { .. } => break,
                }
            }
        }
    }
    rows.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap());
    for r in rows.iter().take(15) {
        println!(
            "{:.0}us nodes {} searched {} it {} p [{:.3},{:.3},{:.3}] cur {:.4} pred {:.4} {}",
            r.0, r.1, r.2, r.3, r.4.x, r.4.y, r.4.z, r.5, r.6, r.7
        );
    }
}
