//! The `bench` command: controller-iteration latency on fixed suites.

use crate::args::{BenchArgs, Suite};
use crate::outln;
use anyhow::Result;
use nalgebra::Point3;
use needlesteer_control::{
    workspace, ControlError, Controller, ControllerConfig, Estimate, Step, Workspace,
};
use needlesteer_math::Pose;
use needlesteer_sim::{region_r_grid, run_trial, trial_rng, Policy, RigidTissue, TrialConfig};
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

/// Statistics of `times` (seconds); sorts it. The quantiles are the nearest-rank ones
/// of [`needlesteer_experiments::stats::quantile`]; no times give zeros.
pub fn latency(times: &mut [f64]) -> Latency {
    use needlesteer_experiments::stats::{mean, quantile};
    times.sort_by(f64::total_cmp);
    let us = |v: f64| if times.is_empty() { 0.0 } else { 1e6 * v };
    Latency {
        iterations: times.len(),
        mean_us: us(mean(times)),
        p50_us: us(quantile(times, 0.5)),
        p99_us: us(quantile(times, 0.99)),
        max_us: us(quantile(times, 1.0)),
    }
}

/// The controller, each iteration timed `samples` times from the same state (clones
/// for all but the last) and the fastest kept in `times`, s.
struct Fastest {
    controller: Controller,
    samples: usize,
    times: Vec<f64>,
}

impl Policy for Fastest {
    fn reset(&mut self) {
        self.controller.reset();
    }

    fn step(&mut self, estimate: &Estimate) -> Result<Step, ControlError> {
        let mut best = f64::INFINITY;
        for _ in 1..self.samples {
            let mut probe = self.controller.clone();
            let t0 = Instant::now();
            let _ = std::hint::black_box(probe.step(estimate)?);
            best = best.min(t0.elapsed().as_secs_f64());
        }
        let t0 = Instant::now();
        let step = self.controller.step(estimate)?;
        self.times.push(best.min(t0.elapsed().as_secs_f64()));
        Ok(step)
    }
}

/// `needlesteer bench`.
///
/// Every trial runs through the trial runner, as any other; every iteration is timed
/// `--samples` times from the same controller state (a clone) and the fastest is kept: this measures the controller's own cost
/// and filters out preemption by the OS, which on a shared VM can stall any thread for
/// tens of milliseconds. `--samples 1` gives single-shot timings.
pub fn bench(a: &BenchArgs) -> Result<()> {
    if matches!(a.suite, Suite::Tissue) {
        return bench_tissue(a);
    }
    if a.cells.is_some() {
        return Err(crate::input_error!(
            "--cells applies to --suite tissue only"
        ));
    }
    let mut cfg = ControllerConfig {
        deadline_us: a.deadline_us,
        ..Default::default()
    };
    let mut estimator = needlesteer_control::EstimatorConfig::default();
    a.overrides.library().apply_to(&mut cfg, &mut estimator);
    cfg.validate()?;
    let (ws, name) = match a.suite {
        Suite::Unbounded => (
            Workspace::unbounded(),
            "unbounded: 10 x 10 cell centres over region R, default controller",
        ),
        Suite::Box => (
            workspace::paper_box(1.0),
            "box: 10 x 10 cell centres over region R in [-3,3]x[-3,3]x[0,6] r, default controller",
        ),
        Suite::Tissue => unreachable!("handled above"),
        Suite::Obstacles => (
            workspace::bench_obstacles(1.0),
            "obstacles: the box with 10 fixed spheres of radius 0.3 r, 10 x 10 grid over R (targets in obstacles skipped)",
        ),
    };
    let targets: Vec<Point3<f64>> = region_r_grid(10, 1.0)
        .into_iter()
        .filter(|t| ws.admits(t))
        .collect();
    if a.compare {
        return compare(a, &ws, &targets, name);
    }
    let controller = Controller::new(cfg)?
        .with_workspace(ws.clone())
        .with_estimator(estimator)?;
    let (times, _) = run_suite(controller, &ws, &targets, a.samples, a.repeat)?;
    let mut times = times;
    let l = latency(&mut times);
    if a.json {
        outln!("{}", serde_json::to_string(&l)?);
    } else {
        outln!(
            "suite {name}; fastest of {} timings per iteration",
            a.samples
        );
        outln!(
            "{} controller iterations: mean {:.2} us, median {:.2} us, p99 {:.2} us, max {:.2} us",
            l.iterations,
            l.mean_us,
            l.p50_us,
            l.p99_us,
            l.max_us
        );
    }
    Ok(())
}

/// Runs the suite's `targets` through `controller` in `ws`: one untimed warm-up trial,
/// then `repeat` timed passes. The fastest-of-`samples` time of every iteration (s), and
/// every trial's final error (units of r).
fn run_suite(
    controller: Controller,
    ws: &Workspace,
    targets: &[Point3<f64>],
    samples: u32,
    repeat: u32,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let mut policy = Fastest {
        controller,
        samples: samples.max(1) as usize,
        times: Vec::new(),
    };
    let limits = TrialConfig {
        max_iterations: 100_000,
        max_insertion: f64::INFINITY,
        trace_spacing: 1.0,
        record_trace: false,
    };
    let mut errors = Vec::new();
    for pass in 0..=repeat {
        for (i, t) in targets.iter().enumerate() {
            if pass == 0 && i > 0 {
                break;
            }
            needlesteer_experiments::interrupt::check()?;
            let mut tissue =
                RigidTissue::new(Pose::identity(), *t, 1.0)?.with_workspace(ws.clone());
            let before = policy.times.len();
            let r = run_trial(
                &mut policy,
                &mut tissue,
                &limits,
                &mut trial_rng(0, i as u64),
            )?;
            if pass == 0 {
                policy.times.truncate(before);
            } else if pass == 1 {
                errors.push(r.final_error);
            }
        }
    }
    Ok((policy.times, errors))
}

/// One selector of `bench --compare`.
#[derive(Debug, Serialize)]
struct Selector {
    name: &'static str,
    p50_us: f64,
    p99_us: f64,
    max_us: f64,
    mean_error_pct_r: f64,
    speedup_vs_dense: f64,
}

/// `bench --compare`: the default, the paper's discrete selection, dense sampling and
/// the deadline mode at 20 µs, on the same suite.
fn compare(a: &BenchArgs, ws: &Workspace, targets: &[Point3<f64>], name: &str) -> Result<()> {
    let base = ControllerConfig::default();
    let configs: [(&'static str, ControllerConfig); 4] = [
        ("default", base.clone()),
        (
            "paper-discrete",
            ControllerConfig {
                refine: false,
                ..base.clone()
            },
        ),
        (
            "dense",
            ControllerConfig {
                dense_samples: Some(1000),
                ..base.clone()
            },
        ),
        (
            "deadline-20us",
            ControllerConfig {
                deadline_us: Some(20.0),
                ..base
            },
        ),
    ];
    let mut rows = Vec::new();
    let mut histograms = Vec::new();
    for (sel, cfg) in configs {
        let c = Controller::new(cfg)?.with_workspace(ws.clone());
        let (mut times, errors) = run_suite(c, ws, targets, a.samples, a.repeat)?;
        let l = latency(&mut times);
        histograms.push((sel, times.iter().map(|t| t * 1e6).collect::<Vec<f64>>()));
        let mean = 100.0 * errors.iter().sum::<f64>() / errors.len().max(1) as f64;
        rows.push(Selector {
            name: sel,
            p50_us: l.p50_us,
            p99_us: l.p99_us,
            max_us: l.max_us,
            mean_error_pct_r: mean,
            speedup_vs_dense: 0.0,
        });
    }
    let dense = rows[2].p50_us;
    for r in &mut rows {
        r.speedup_vs_dense = dense / r.p50_us;
    }
    let json = serde_json::json!({ "suite": name, "selectors": rows });
    if let Some(dir) = &a.out {
        needlesteer_experiments::paper::create_dir(dir)?;
        needlesteer_experiments::figures::latency_histogram(&dir.join("latency.png"), &histograms)?;
        needlesteer_experiments::paper::write_text(
            &dir.join("compare.json"),
            &format!("{json}\n"),
        )?;
    }
    if a.json {
        outln!("{json}");
    } else {
        outln!(
            "suite {name}; fastest of {} timings per iteration",
            a.samples
        );
        outln!("| selector | p50 us | p99 us | max us | mean error % r | speed-up vs dense |");
        outln!("|---|---|---|---|---|---|");
        for r in &rows {
            outln!(
                "| {} | {:.2} | {:.2} | {:.2} | {:.3} | {:.1} |",
                r.name,
                r.p50_us,
                r.p99_us,
                r.max_us,
                r.mean_error_pct_r,
                r.speedup_vs_dense
            );
        }
    }
    Ok(())
}

/// Steps per second of the deformable-tissue simulator.
#[derive(Debug, Serialize)]
pub struct TissueBench {
    pub suite: &'static str,
    pub nodes: usize,
    pub tets: usize,
    pub time_step_s: f64,
    pub steps: usize,
    /// Steps per wall-clock second over the whole trial (the fastest of `--repeat` runs).
    pub steps_per_s: f64,
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    /// Per-step latency (all runs), microseconds.
    pub step: Latency,
    /// Median and 99th-percentile step, milliseconds (the same as `step`).
    pub p50_step_ms: f64,
    pub p99_step_ms: f64,
    /// Mean per step, milliseconds: element forces, external terms and right-hand side,
    /// the linear solve.
    pub elements_ms: f64,
    pub rhs_ms: f64,
    pub solve_ms: f64,
    /// Symbolic analyses (one more at a factorization after the pattern grew), the
    /// pattern's growths (as the needle couples new node pairs) and their total time, s.
    pub analyses: usize,
    pub pattern_growths: usize,
    pub pattern_growth_s: f64,
    /// Numeric Cholesky factorizations, and conjugate-gradient iterations (on a stale or
    /// a fresh factor), per step.
    pub factorizations_per_step: f64,
    pub pcg_iterations_per_step: f64,
    /// Why the factor was renewed, counts over the trial (the first factorization
    /// aside): the renewal rule (a solve dearer than the factor's mean), the age limit,
    /// or a stale solve that did not converge.
    pub renewals_by_rule: usize,
    pub renewals_at_age_limit: usize,
    pub renewals_after_stale_failure: usize,
    /// Forward solves per step for the tip contact's moving spring, which the
    /// preconditioner follows between factorizations (each about half a preconditioner
    /// application).
    pub spring_solves_per_step: f64,
    /// Whether the step's halves ran on two threads (the scene's `[tissue]
    /// step_threads`; by default meshes of at least
    /// `needlesteer_fem::parallel::PARALLEL_MIN_TETS` elements).
    pub parallel_step: bool,
}

/// `needlesteer bench --suite tissue`: the Figure 8 closed-loop trial, `--repeat`
/// times (after one untimed warm-up of 2 cm).
fn bench_tissue(a: &BenchArgs) -> Result<()> {
    use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
    let mut scene = Scene::builtin("fig8")?;
    if let Some(c) = a.cells {
        scene.cells = c as usize;
    }
    let warm = Scene {
        max_insertion: 0.02,
        ..scene.clone()
    };
    run_trial_fem(&warm, Mode::Closed, None, &mut Quiet)?;
    let mut best: Option<needlesteer_experiments::deformable::TrialOutcome> = None;
    let mut times = Vec::new();
    for _ in 0..a.repeat {
        let r = run_trial_fem(&scene, Mode::Closed, None, &mut Quiet)?;
        times.extend_from_slice(&r.step_times_s);
        if best.as_ref().is_none_or(|b| r.wall_time_s < b.wall_time_s) {
            best = Some(r);
        }
    }
    let r = best.expect("at least one run");
    let n = r.timings.steps.max(1) as f64;
    let step = latency(&mut times);
    let out = TissueBench {
        suite: "tissue: fig8 closed loop, 20 ms steps at 1 cm/s (--cells sets the mesh)",
        nodes: r.nodes,
        tets: r.tets,
        time_step_s: scene.time_step,
        steps: r.steps,
        steps_per_s: r.steps as f64 / r.wall_time_s,
        sim_time_s: r.sim_time_s,
        wall_time_s: r.wall_time_s,
        p50_step_ms: step.p50_us / 1e3,
        p99_step_ms: step.p99_us / 1e3,
        step,
        elements_ms: 1e3 * r.timings.elements_s / n,
        rhs_ms: 1e3 * r.timings.rhs_s / n,
        solve_ms: 1e3 * r.timings.solve_s / n,
        analyses: r.analyses,
        pattern_growths: r.timings.solver.pattern_growths,
        pattern_growth_s: r.timings.pattern_growth_s,
        factorizations_per_step: r.timings.solver.factorizations as f64 / n,
        pcg_iterations_per_step: r.timings.solver.pcg_iterations as f64 / n,
        spring_solves_per_step: r.timings.solver.spring_solves as f64 / n,
        renewals_by_rule: r.timings.solver.renewals_by_rule,
        renewals_at_age_limit: r.timings.solver.renewals_at_age_limit,
        renewals_after_stale_failure: r.timings.solver.renewals_after_stale_failure,
        parallel_step: scene.step_threads.parallel(r.tets),
    };
    if a.json {
        outln!("{}", serde_json::to_string(&out)?);
    } else {
        print_tissue_bench(&out);
    }
    Ok(())
}

/// The text form of `bench --suite tissue`.
fn print_tissue_bench(out: &TissueBench) {
    outln!("{}", out.suite);
    outln!(
        "  {} steps: {:.0} steps/s, {:.2} s wall for {:.2} s simulated ({:.1}x real time)",
        out.steps,
        out.steps_per_s,
        out.wall_time_s,
        out.sim_time_s,
        out.sim_time_s / out.wall_time_s
    );
    outln!(
        "  per step: mean {:.2} ms, p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms; elements {:.2} ms, external terms and right-hand side {:.2} ms, solve (products, factor, assembly) {:.2} ms",
        out.step.mean_us / 1e3,
        out.step.p50_us / 1e3,
        out.step.p99_us / 1e3,
        out.step.max_us / 1e3,
        out.elements_ms,
        out.rhs_ms,
        out.solve_ms
    );
    outln!(
        "  the pattern grew {} times as the needle reached new elements ({:.3} s in all); {} symbolic analyses",
        out.pattern_growths,
        out.pattern_growth_s,
        out.analyses
    );
    outln!(
        "  per step: {:.3} Cholesky factorizations, {:.2} conjugate-gradient iterations, {:.2} forward solves for the moving tip contact; the step on {}",
        out.factorizations_per_step,
        out.pcg_iterations_per_step,
        out.spring_solves_per_step,
        if out.parallel_step { "two threads" } else { "one thread" }
    );
    outln!(
        "  the factor renewed {} times by the renewal rule, {} at the age limit, {} after a stale solve did not converge",
        out.renewals_by_rule,
        out.renewals_at_age_limit,
        out.renewals_after_stale_failure
    );
}
