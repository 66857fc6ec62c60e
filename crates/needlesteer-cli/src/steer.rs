//! The `demo`, `helix` and `steer` commands.

use crate::args::{ControllerArgs, DemoArgs, HelixArgs, SteerArgs};
use crate::input_error;
use crate::outln;
use anyhow::Result;
use nalgebra::Point3;
use needlesteer_control::{
    Controller, ControllerConfig, EstimatorConfig, StepPolicy, Termination, Workspace,
    MAX_COORDINATE,
};
use needlesteer_experiments::targets::parse_targets;
use needlesteer_experiments::view::{write_dataset, Dataset, RigidRecorder};
use needlesteer_experiments::ExperimentError;
use needlesteer_math::{non_negative, positive, Helix, Pose};
use needlesteer_sim::{
    region_r_grid, run_observed, trial_rng, Observer, Plant, Policy, RigidTissue, TrialConfig,
    TrialResult,
};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// Builds and validates the controller configuration, naming the bad flag.
pub fn controller_config(a: &ControllerArgs) -> Result<ControllerConfig> {
    let mut c = ControllerConfig::for_radius(positive("--radius", a.radius)?);
    if let Some(v) = a.max_twist {
        c.max_twist = non_negative("--max-twist", v)?;
    }
    c.helices = a.helices;
    if let Some(v) = a.refresh {
        c.refresh = positive("--refresh", v)?;
    }
    if let Some(v) = a.epsilon {
        c.epsilon = positive("--epsilon", v)?;
    }
    if let Some(m) = a.margin {
        c.margin = non_negative("--margin", m)?;
    }
    c.maneuver = !a.no_maneuver;
    c.refine = !a.no_refine;
    c.deadline_us = a.deadline_us;
    if a.full_refresh {
        c.step_policy = StepPolicy::FullRefresh;
    }
    c.validate()?;
    Ok(c)
}

/// Parses `N` comma-separated finite numbers, naming the flag and value on error.
fn parse_numbers(s: &str, n: usize, what: &str, form: &str) -> Result<Vec<f64>> {
    parse_values(s, s, n, what, form)
}

/// Like [`parse_numbers`] for the part `s` of the whole value `shown` (e.g. after a
/// `sphere:` prefix), quoting `shown` in errors.
fn parse_values(s: &str, shown: &str, n: usize, what: &str, form: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != n {
        return Err(input_error!("invalid {what} '{shown}': expected {form}"));
    }
    parts
        .iter()
        .map(|p| {
            p.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    input_error!("invalid {what} '{shown}': '{p}' is not a finite number")
                })
        })
        .collect()
}

/// Parses the shape `s` of `--workspace` or `--obstacle` (the part after its prefix of
/// the whole value `shown`): `n` finite numbers, each of magnitude at most `limit`.
fn parse_shape(
    s: &str,
    shown: &str,
    n: usize,
    (what, form): (&str, &str),
    limit: f64,
) -> Result<Vec<f64>> {
    let v = parse_values(s, shown, n, what, form)?;
    if let Some(x) = v.iter().find(|x| x.abs() > limit) {
        return Err(input_error!(
            "invalid {what} '{shown}': {} exceeds the limit of {} length units (MAX_COORDINATE = 1e12 r)",
            crate::show(*x),
            crate::show(limit)
        ));
    }
    Ok(v)
}

/// Parses `--workspace` and `--obstacle` into a workspace, and checks that the start
/// (the origin) is admissible. Every coordinate and radius is at most
/// [`MAX_COORDINATE`] `r` in magnitude, as the controller's coordinates are.
pub fn workspace(a: &ControllerArgs) -> Result<Workspace> {
    let limit = MAX_COORDINATE * a.radius;
    let parse_values = |s: &str, shown: &str, n: usize, what: &str, form: &str| {
        parse_shape(s, shown, n, (what, form), limit)
    };
    let box_form = "box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX";
    let corners = |v: &[f64]| (Point3::new(v[0], v[2], v[4]), Point3::new(v[1], v[3], v[5]));
    let mut ws = match &a.workspace {
        None => Workspace::unbounded(),
        Some(spec) => {
            let Some(body) = spec.strip_prefix("box:") else {
                return Err(input_error!(
                    "invalid --workspace '{spec}': expected {box_form}"
                ));
            };
            let v = parse_values(body, spec, 6, "--workspace", box_form)?;
            let (lo, hi) = corners(&v);
            Workspace::boxed(lo, hi)
                .map_err(|e| input_error!("invalid --workspace '{spec}': {e}"))?
        }
    };
    for spec in &a.obstacle {
        let bad =
            |e: needlesteer_control::ControlError| input_error!("invalid --obstacle '{spec}': {e}");
        ws = if let Some(body) = spec.strip_prefix("sphere:") {
            let v = parse_values(body, spec, 4, "--obstacle", "sphere:X,Y,Z,RADIUS")?;
            ws.with_sphere(Point3::new(v[0], v[1], v[2]), v[3])
                .map_err(bad)?
        } else if let Some(body) = spec.strip_prefix("box:") {
            let v = parse_values(body, spec, 6, "--obstacle", box_form)?;
            let (lo, hi) = corners(&v);
            ws.with_box(lo, hi).map_err(bad)?
        } else if let Some(body) = spec.strip_prefix("capsule:") {
            let v = parse_values(
                body,
                spec,
                7,
                "--obstacle",
                "capsule:X1,Y1,Z1,X2,Y2,Z2,RADIUS",
            )?;
            ws.with_capsule(
                Point3::new(v[0], v[1], v[2]),
                Point3::new(v[3], v[4], v[5]),
                v[6],
            )
            .map_err(bad)?
        } else {
            return Err(input_error!(
                "invalid --obstacle '{spec}': expected sphere:X,Y,Z,RADIUS, {box_form} or capsule:X1,Y1,Z1,X2,Y2,Z2,RADIUS"
            ));
        };
    }
    let c = ws.clearance(&Point3::origin());
    if c < 0.0 {
        return Err(input_error!(
            "the start pose (the origin) is outside the workspace or inside an obstacle (clearance {c})"
        ));
    }
    Ok(ws)
}

/// Parses `X,Y,Z` into a point, naming the flag and value on error.
pub fn parse_point(s: &str, what: &str) -> Result<Point3<f64>> {
    let v = parse_numbers(s, 3, what, "X,Y,Z (three numbers)")?;
    Ok(Point3::new(v[0], v[1], v[2]))
}

/// Reads and validates a targets CSV (see `needlesteer_experiments::targets`).
pub fn read_targets(path: &Path) -> Result<Vec<Point3<f64>>> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| input_error!("cannot read --targets '{}': {e}", path.display()))?;
    Ok(parse_targets(&text, &path.display().to_string())?)
}

/// One JSON line of `steer --json`.
#[derive(Serialize)]
struct TrialJson {
    target: [f64; 3],
    final_error: f64,
    final_error_pct_r: f64,
    iterations: usize,
    inserted_length: f64,
    termination: &'static str,
    mean_step_us: f64,
    max_step_us: f64,
    nodes: u64,
    collided: bool,
    /// `null` for an unbounded workspace.
    min_clearance: Option<f64>,
}

fn trial_json(target: &Point3<f64>, r: &TrialResult, radius: f64) -> TrialJson {
    let n = r.step_times_s.len().max(1) as f64;
    TrialJson {
        target: [target.x, target.y, target.z],
        final_error: r.final_error,
        final_error_pct_r: 100.0 * r.final_error / radius,
        iterations: r.iterations,
        inserted_length: r.inserted_length,
        termination: r.termination.as_str(),
        mean_step_us: 1e6 * r.step_times_s.iter().sum::<f64>() / n,
        max_step_us: 1e6 * r.step_times_s.iter().cloned().fold(0.0, f64::max),
        nodes: r.step_nodes.iter().sum(),
        collided: r.collided,
        min_clearance: r.min_clearance.is_finite().then_some(r.min_clearance),
    }
}

/// Runs one rigid-tissue trial of the helical `controller` from the identity pose
/// toward `target`.
pub fn run_one(
    controller: &mut Controller,
    target: Point3<f64>,
    seed: u64,
    index: u64,
    trace: bool,
) -> Result<TrialResult> {
    let radius = controller.config().radius;
    let ws = controller.workspace().clone();
    run_recorded(
        controller,
        radius,
        &ws,
        target,
        (seed, index),
        trace,
        &mut Interruptible,
    )
}

/// Runs one rigid-tissue trial of `policy` (radius `radius`) from the identity pose
/// toward `target`, the tissue measuring clearance against `workspace`; `seed` is
/// (master seed, trial index); watched by `observer` (which also decides when the
/// user's interrupt stops the trial).
fn run_recorded(
    policy: &mut dyn Policy,
    radius: f64,
    workspace: &Workspace,
    target: Point3<f64>,
    seed: (u64, u64),
    trace: bool,
    observer: &mut dyn Observer<RigidTissue>,
) -> Result<TrialResult> {
    let mut tissue =
        RigidTissue::new(Pose::identity(), target, radius)?.with_workspace(workspace.clone());
    let mut cfg = TrialConfig::for_radius(radius);
    cfg.record_trace = trace;
    let mut rng = trial_rng(seed.0, seed.1);
    let r = run_observed(policy, &mut tissue, &cfg, &mut rng, observer)?;
    if r.termination == Termination::Interrupted {
        return Err(ExperimentError::Interrupted.into());
    }
    Ok(r)
}

/// Ends a trial at the user's interrupt (Ctrl-C).
struct Interruptible;

impl<P: Plant> Observer<P> for Interruptible {
    fn stop(&self) -> bool {
        needlesteer_experiments::interrupt::requested()
    }
}

/// `needlesteer helix`.
pub fn helix(a: &HelixArgs) -> Result<()> {
    if a.radius <= 0.0 {
        return Err(input_error!(
            "invalid --radius {}: expected a number > 0",
            crate::show(a.radius)
        ));
    }
    if a.distance < 0.0 {
        return Err(input_error!(
            "invalid --distance {}: expected a length >= 0",
            crate::show(a.distance)
        ));
    }
    let h = Helix::new(a.radius, a.twist)?;
    let f = h.frame(a.distance);
    let p = f.translation.vector;
    let m = f.rotation.to_rotation_matrix().into_inner();
    let shape = [h.slope(), h.helix_radius(), h.pitch()];
    if !(p.iter().chain(m.iter()).chain(shape.iter())).all(|v| v.is_finite()) {
        return Err(input_error!(
            "invalid --twist {}, --distance {} and --radius {}: the tip frame overflows a 64-bit float (expected smaller twist times distance, or a larger radius)",
            crate::show(a.twist),
            crate::show(a.distance),
            crate::show(a.radius)
        ));
    }
    let rows: Vec<[f64; 3]> = (0..3).map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]).collect();
    if a.json {
        let v = serde_json::json!({ "position": [p.x, p.y, p.z], "rotation": rows });
        outln!("{v}");
    } else {
        outln!(
            "helix r = {} , phi = {} rad/unit: slope theta = {:.6} rad, helix radius a = {:.6}, pitch b = {:.6} per rad",
            crate::show(a.radius),
            crate::show(a.twist),
            h.slope(),
            h.helix_radius(),
            h.pitch()
        );
        outln!(
            "tip after d = {}: position [{:.9}, {:.9}, {:.9}]",
            crate::show(a.distance),
            p.x,
            p.y,
            p.z
        );
        for (name, col) in ["x", "y (bevel)", "z (forward)"].iter().zip(0..3) {
            outln!(
                "  tip {name:11} axis [{:.9}, {:.9}, {:.9}]",
                m[(0, col)],
                m[(1, col)],
                m[(2, col)]
            );
        }
    }
    Ok(())
}

fn write_trace(path: &Path, r: &TrialResult) -> Result<()> {
    // Write beside the destination, then rename: no partial file looks complete.
    let tmp = path.with_extension("csv.partial");
    let io = |e: std::io::Error| input_error!("cannot write --trace '{}': {e}", path.display());
    {
        let mut w = csv::Writer::from_path(&tmp)
            .map_err(|e| input_error!("cannot write --trace '{}': {e}", path.display()))?;
        w.write_record(["s", "x", "y", "z", "twist", "iteration"])?;
        for row in &r.trace {
            w.write_record(&[
                row.s.to_string(),
                row.x.to_string(),
                row.y.to_string(),
                row.z.to_string(),
                row.twist.to_string(),
                row.iteration.to_string(),
            ])?;
        }
        w.flush().map_err(io)?;
    }
    std::fs::rename(&tmp, path).map_err(io)?;
    Ok(())
}

/// `needlesteer steer`.
pub fn steer(a: &SteerArgs) -> Result<()> {
    let cfg = controller_config(&a.controller)?;
    let targets = match (&a.target, &a.targets) {
        (Some(t), _) => vec![parse_point(t, "--target")?],
        (None, Some(path)) => read_targets(path)?,
        (None, None) => return Err(input_error!("give --target X,Y,Z or --targets FILE.csv")),
    };
    let radius = cfg.radius;
    let ws = workspace(&a.controller)?;
    let mut policy = a
        .kind
        .kind()
        .policy(&cfg, EstimatorConfig::default(), &ws)?;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for (i, target) in targets.iter().enumerate() {
        // With --out the recorder observes the trial (and writes its view afterwards).
        let mut rec = a.out.as_ref().map(|_| RigidRecorder::new(radius));
        let mut plain = Interruptible;
        let observer: &mut dyn Observer<RigidTissue> = match &mut rec {
            Some(rec) => rec,
            None => &mut plain,
        };
        let r = run_recorded(
            policy.as_mut(),
            radius,
            &ws,
            *target,
            (a.seed, i as u64),
            a.trace.is_some(),
            observer,
        )?;
        if let (Some(dir), Some(rec)) = (&a.out, rec) {
            let dir = if targets.len() > 1 {
                dir.join(format!("target-{i:03}"))
            } else {
                dir.clone()
            };
            write_view(&dir, rec, a.kind, (target, &r, radius), &ws)?;
        }
        if let Some(path) = &a.trace {
            write_trace(path, &r)?;
        }
        print_trial(&mut out, target, &r, radius, a.json)?;
    }
    Ok(())
}

/// Writes the trial `(target, result, radius)` of controller `kind`, as recorded by
/// `rec`, into `dir` for `needlesteer view`.
fn write_view(
    dir: &Path,
    rec: RigidRecorder,
    kind: crate::args::ControllerChoice,
    (target, r, radius): (&Point3<f64>, &TrialResult, f64),
    ws: &Workspace,
) -> Result<()> {
    let name = format!(
        "{} to ({}, {}, {})",
        kind.kind().name(),
        target.x,
        target.y,
        target.z
    );
    let summary = format!(
        "{} after {} iterations, final error {:.3} % r",
        r.termination,
        r.iterations,
        100.0 * r.final_error / radius
    );
    write_dataset(dir, &Dataset::Trial(rec.finish(name, summary, ws)))?;
    Ok(())
}

/// Prints one trial of `steer` to `out`: a JSON line, or a line of text (and one of
/// clearance in a bounded workspace).
fn print_trial(
    out: &mut impl Write,
    target: &Point3<f64>,
    r: &TrialResult,
    radius: f64,
    json: bool,
) -> Result<()> {
    let j = trial_json(target, r, radius);
    if json {
        writeln!(out, "{}", serde_json::to_string(&j)?)?;
        return Ok(());
    }
    writeln!(
        out,
        "target [{}, {}, {}]: {} after {} iterations, inserted {:.4}; final error {:.6} ({:.3} % r); controller {:.1} us/iteration mean, {:.1} us max",
        target.x, target.y, target.z, j.termination, j.iterations, j.inserted_length,
        j.final_error, j.final_error_pct_r, j.mean_step_us, j.max_step_us
    )?;
    if let Some(c) = j.min_clearance {
        writeln!(
            out,
            "  workspace: min clearance {c:.6}{}",
            if j.collided {
                " -- COLLIDED"
            } else {
                ", no collision"
            }
        )?;
    }
    Ok(())
}

/// `needlesteer demo`: one readable trial and a small sweep over region R.
pub fn demo(a: &DemoArgs) -> Result<()> {
    let cfg = ControllerConfig::default();
    outln!("needlesteer demo: rigid tissue, exact kinematic model, r = 1 (lengths in units of r)");
    outln!(
        "controller: {} helices, phi_max = {:.4} rad/r, refresh {} r, epsilon {} r, maneuver on, twist refinement on",
        cfg.helices, cfg.max_twist, cfg.refresh, cfg.epsilon
    );
    let mut controller = Controller::new(cfg)?;
    let target = Point3::new(0.5, -1.5, 4.0);
    let r = run_one(&mut controller, target, 0, 0, false)?;
    let j = trial_json(&target, &r, 1.0);
    outln!(
        "\none trial: target (0.5, -1.5, 4.0) r from the tip at the origin heading +z, bevel +y"
    );
    outln!(
        "  {} after {} iterations and {:.3} r of insertion; final error {:.4} % r; {:.1} us per iteration (mean)",
        j.termination, j.iterations, j.inserted_length, j.final_error_pct_r, j.mean_step_us
    );
    let n = a.grid as usize;
    let grid = region_r_grid(n, 1.0);
    let t0 = std::time::Instant::now();
    let mut errors = Vec::with_capacity(grid.len());
    let mut times = Vec::new();
    for (i, t) in grid.iter().enumerate() {
        let r = run_one(&mut controller, *t, 0, i as u64, false)?;
        errors.push(100.0 * r.final_error);
        times.extend(r.step_times_s);
    }
    let mean = needlesteer_experiments::stats::mean(&errors);
    let sd = needlesteer_experiments::stats::std_dev(&errors, mean);
    let max = errors.iter().cloned().fold(0.0, f64::max);
    let stats = crate::bench::latency(&mut times);
    outln!(
        "\nsweep: {n} x {n} targets over region R (x = 0, y in [-3, 3] r, z in [1.5, 6] r), {:.1} s",
        t0.elapsed().as_secs_f64()
    );
    outln!("  final error: mean {mean:.3} % r, std {sd:.3}, max {max:.3}   (paper, Table I reference: 0.2 (0.2) % r)");
    outln!(
        "  controller iteration: median {:.1} us, p99 {:.1} us, max {:.1} us over {} iterations",
        stats.p50_us,
        stats.p99_us,
        stats.max_us,
        stats.iterations
    );
    Ok(())
}
