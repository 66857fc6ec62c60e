//! The deadline (anytime) mode, made deterministic with a node budget: cut-short steps
//! still command only proven-admissible motions in a workspace with obstacles, trials
//! end by the controller's rule, and the cuts are reported.

use needlesteer_control::workspace;
use needlesteer_sim::prelude::*;

#[test]
fn budgeted_steps_stay_safe_and_end_by_the_rule() {
    let ws = workspace::bench_obstacles(1.0);
    let mut cut = 0usize;
    let mut steps = 0usize;
    for (i, target) in region_r_grid(6, 1.0).into_iter().enumerate() {
        if !ws.admits(&target) {
            continue;
        }
        for budget in [1u64, 8, 40] {
            let config = ControllerConfig {
                node_budget: Some(budget),
                ..Default::default()
            };
            let mut c = Controller::new(config).unwrap().with_workspace(ws.clone());
            let mut t = RigidTissue::new(Pose::identity(), target, 1.0)
                .unwrap()
                .with_workspace(ws.clone());
            let mut rng = trial_rng(3, i as u64);
            let mut ended = None;
            for _ in 0..20_000 {
                let e = t.image(&mut rng);
                let s = c.step(&e).unwrap();
                steps += 1;
                cut += usize::from(s.report().cut_short);
                match s {
                    Step::Insert { command, .. } => {
                        t.execute(&command, 0.005, &mut rng, |p| {
                            assert!(p.clearance() >= 0.0, "collision toward {target}");
                        });
                    }
                    Step::Done { termination, .. } => {
                        ended = Some(termination);
                        break;
                    }
                }
            }
            assert!(
                matches!(
                    ended,
                    Some(Termination::Converged | Termination::Blocked | Termination::Stalled)
                ),
                "{ended:?} toward {target} with a budget of {budget} nodes"
            );
        }
    }
    assert!(
        cut > steps / 10,
        "only {cut} of {steps} steps were cut: the test proves little"
    );
}

/// A node budget is deterministic: the same trial twice gives the same path (all but
/// the wall times).
#[test]
fn node_budget_is_reproducible() {
    let run = || {
        Trial::new(1.0)
            .controller(ControllerConfig {
                node_budget: Some(20),
                ..Default::default()
            })
            .run(Point3::new(0.3, -1.2, 4.0))
            .unwrap()
    };
    let (a, b) = (run(), run());
    assert_eq!(a.final_error.to_bits(), b.final_error.to_bits());
    assert_eq!(
        (a.iterations, a.termination, &a.step_nodes),
        (b.iterations, b.termination, &b.step_nodes)
    );
}
