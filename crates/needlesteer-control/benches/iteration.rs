//! Criterion bench of one controller iteration: the full propose / select step
//! from a fresh controller (no temporal coherence) and mid-trial (with it).

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Point3;
use needlesteer_control::{Controller, ControllerConfig, Estimate, Step};
use needlesteer_math::{kinematics::advance, Pose};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let target = Point3::new(0.0, -1.2, 4.0);
    let fresh = Estimate {
        tip: Pose::identity(),
        target,
    };
    let mut g = c.benchmark_group("controller_step");
    for (name, cfg) in [
        ("default", ControllerConfig::default()),
        (
            "paper_discrete",
            ControllerConfig {
                refine: false,
                ..Default::default()
            },
        ),
    ] {
        let mut ctl = Controller::new(cfg).unwrap();
        g.bench_function(format!("{name}/first_iteration"), |b| {
            b.iter(|| {
                ctl.reset();
                black_box(ctl.step(black_box(&fresh)).unwrap())
            })
        });
        // Mid-trial: advance 40 iterations, then time the next one repeatedly from the
        // same state (cloned), so temporal coherence is in effect.
        let mut tip = Pose::identity();
        ctl.reset();
        for _ in 0..40 {
            if let Step::Insert { command, .. } = ctl.step(&Estimate { tip, target }).unwrap() {
                tip = advance(&tip, 1.0, command.twist_rate, command.insertion);
            }
        }
        let mid = Estimate { tip, target };
        g.bench_function(format!("{name}/mid_trial"), |b| {
            b.iter_batched(
                || ctl.clone(),
                |mut c| black_box(c.step(black_box(&mid)).unwrap()),
                criterion::BatchSize::SmallInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
