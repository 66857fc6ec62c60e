//! The `experiment`, `reproduce`, `run` and `merge` commands.

use crate::args::{ExperimentArgs, ExperimentName, MergeArgs, ReproduceArgs, RunArgs};
use crate::input_error;
use crate::outln;
use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use needlesteer_experiments::paper::{self, Experiment, Partial, Row};
use needlesteer_experiments::report::{self, ReportInput};
use needlesteer_experiments::{ExperimentError, Scenario, Shard};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Maps library errors: scenario, shard and merge problems are the user's input.
pub(crate) fn lib_err(e: ExperimentError) -> anyhow::Error {
    match e {
        ExperimentError::Scenario { .. }
        | ExperimentError::InvalidShard(_)
        | ExperimentError::Merge(_)
        | ExperimentError::UnknownExperiment(_) => input_error!("{e}"),
        other => anyhow::Error::new(other),
    }
}

fn experiment_of(n: ExperimentName) -> Experiment {
    match n {
        ExperimentName::Table1 => Experiment::Table1,
        ExperimentName::Table2 => Experiment::Table2,
        ExperimentName::Fig4 => Experiment::Fig4,
        ExperimentName::Fig5 => Experiment::Fig5,
        ExperimentName::Fig7 => Experiment::Fig7,
        ExperimentName::Fig9 => unreachable!("fig9 is a deformable-tissue experiment"),
    }
}

/// A progress bar on a terminal (stderr; indicatif hides it otherwise) counting `unit`.
pub(crate) fn progress(total: usize, label: &str, unit: &str) -> ProgressBar {
    let pb = ProgressBar::new(total as u64);
    if let Ok(style) = ProgressStyle::with_template(&format!(
        "{{prefix:>10}} [{{bar:40}}] {{pos}}/{{len}} {unit}, {{elapsed}} elapsed, ETA {{eta}}"
    )) {
        pb.set_style(style.progress_chars("=> "));
    }
    pb.set_prefix(label.to_string());
    pb
}

/// Runs `f` in a rayon pool with `threads` workers (all cores if `None`).
fn with_threads<T: Send>(threads: Option<u32>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match threads {
        None => Ok(f()),
        Some(n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n as usize)
                .build()?;
            Ok(pool.install(f))
        }
    }
}

fn parse_shard(s: &Option<String>) -> Result<Option<Shard>> {
    s.as_deref()
        .map(|s| Shard::parse(s).map_err(lib_err))
        .transpose()
}

fn partial_name(p: &Partial) -> String {
    let s = p.shard.expect("a shard");
    format!("partial-{}-{}-of-{}.json", p.experiment, s.index, s.count)
}

fn run_trials(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
    shard: Option<Shard>,
) -> Result<Option<Partial>> {
    if experiment.files().is_empty() {
        return Ok(None);
    }
    let sc = paper::scenarios(experiment, grid, seed).map_err(lib_err)?;
    let pb = progress(paper::trial_count(&sc, shard), experiment.name(), "trials");
    let tick = || pb.inc(1);
    let p = paper::run_experiment(experiment, grid, seed, shard, &tick).map_err(lib_err)?;
    pb.finish_and_clear();
    Ok(Some(p))
}

fn print_rows(rows: &[Row], json: bool) -> Result<()> {
    if json {
        outln!("{}", serde_json::json!({ "rows": rows }));
    } else {
        outln!("{}", report::markdown_table(rows).trim_end());
    }
    Ok(())
}

/// `needlesteer experiment NAME`.
pub fn experiment(a: &ExperimentArgs) -> Result<()> {
    if matches!(a.name, ExperimentName::Fig9) {
        if a.shard.is_some() || a.seed.is_some() {
            return Err(input_error!(
                "fig9 takes no --shard or --seed: its trials are deterministic"
            ));
        }
        let out = a
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("out").join("fig9"));
        let grid = a.grid.map_or(8, |g| g as usize);
        if grid > 64 {
            return Err(input_error!(
                "invalid --grid {grid} for fig9: expected 1 to 64"
            ));
        }
        let s = with_threads(a.threads, || crate::tissue::fig9(grid, &out))??;
        if a.json {
            outln!("{}", serde_json::to_string(&s)?);
        } else {
            outln!("{}", crate::tissue::fig9_line(&s));
            outln!("wrote {}", out.join("fig9.png").display());
        }
        return Ok(());
    }
    let exp = experiment_of(a.name);
    let shard = parse_shard(&a.shard)?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(exp.name()));
    let grid = a.grid.map(|g| g as usize);
    let p = with_threads(a.threads, || run_trials(exp, grid, a.seed, shard))??;
    if let (Some(_), Some(p)) = (shard, &p) {
        std::fs::create_dir_all(&out)
            .map_err(|e| input_error!("cannot create --out '{}': {e}", out.display()))?;
        let path = out.join(partial_name(p));
        paper::write_json(&path, p).map_err(lib_err)?;
        eprintln!("wrote partial result {}", path.display());
        return Ok(());
    }
    let done = paper::finish(exp, p.as_ref(), &out).map_err(lib_err)?;
    if done.rows.is_empty() {
        if a.json {
            outln!("{}", serde_json::json!({ "figures": done.figures }));
        } else {
            for f in &done.figures {
                outln!("wrote {}", out.join(f).display());
            }
        }
        return Ok(());
    }
    print_rows(&done.rows, a.json)?;
    if !a.json {
        for f in &done.figures {
            outln!("wrote {}", out.join(f).display());
        }
    }
    Ok(())
}

/// `needlesteer run SCENARIO.toml`.
pub fn run(a: &RunArgs) -> Result<()> {
    let path = &a.scenario;
    let text = std::fs::read_to_string(path)
        .map_err(|e| input_error!("cannot read scenario '{}': {e}", path.display()))?;
    let source = path.display().to_string();
    if text.lines().any(|l| l.trim() == "[insertion]") {
        return Err(input_error!(
            "{source} is a deformable-tissue scene: run it with `needlesteer tissue --scenario {source}`"
        ));
    }
    let grid = a.grid.map(|g| g as usize);
    let s = Scenario::parse(&text, &source, grid).map_err(lib_err)?;
    let shard = parse_shard(&a.shard)?;
    let out = a.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(
            path.file_stem()
                .map_or("scenario".into(), |s| s.to_string_lossy().into_owned()),
        )
    });
    let pb = progress(
        paper::trial_count(std::slice::from_ref(&s), shard),
        "run",
        "trials",
    );
    let tick = || pb.inc(1);
    let p = with_threads(a.threads, || {
        paper::run(
            paper::RunHeader {
                experiment: "scenario".into(),
                grid,
                seed: None,
                shard,
            },
            std::slice::from_ref(&s),
            vec![text.clone()],
            vec![source.clone()],
            &tick,
        )
    })?
    .map_err(lib_err)?;
    pb.finish_and_clear();
    if shard.is_some() {
        std::fs::create_dir_all(&out)
            .map_err(|e| input_error!("cannot create --out '{}': {e}", out.display()))?;
        let file = out.join(partial_name(&p));
        paper::write_json(&file, &p).map_err(lib_err)?;
        eprintln!("wrote partial result {}", file.display());
        return Ok(());
    }
    let row = paper::finish_scenario(&p, &out).map_err(lib_err)?;
    report_scenario(&row, &out, a.json)
}

fn report_scenario(row: &Row, out: &Path, json: bool) -> Result<()> {
    if json {
        outln!("{}", serde_json::to_string(row)?);
    } else {
        outln!(
            "{}",
            report::markdown_table(std::slice::from_ref(row)).trim_end()
        );
        outln!("wrote {}", out.display());
    }
    Ok(())
}

/// `needlesteer merge PARTS… --out DIR`.
pub fn merge(a: &MergeArgs) -> Result<()> {
    let parts = a
        .parts
        .iter()
        .map(|path| {
            let text = std::fs::read_to_string(path).map_err(|e| {
                input_error!("cannot read partial result '{}': {e}", path.display())
            })?;
            serde_json::from_str::<Partial>(&text)
                .map_err(|e| input_error!("'{}' is not a partial result: {e}", path.display()))
        })
        .collect::<Result<Vec<_>>>()?;
    let whole = paper::merge(parts).map_err(lib_err)?;
    if whole.experiment == "scenario" {
        let row = paper::finish_scenario(&whole, &a.out).map_err(lib_err)?;
        return report_scenario(&row, &a.out, a.json);
    }
    let exp: Experiment = whole.experiment.parse().map_err(lib_err)?;
    let done = paper::finish(exp, Some(&whole), &a.out).map_err(lib_err)?;
    print_rows(&done.rows, a.json)
}

/// `needlesteer reproduce`: every rigid-tissue table and figure into DIR/REPORT.md.
pub fn reproduce(a: &ReproduceArgs) -> Result<()> {
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join("reproduce"));
    std::fs::create_dir_all(&out)
        .map_err(|e| input_error!("cannot create --out '{}': {e}", out.display()))?;
    // Remove a previous report first, so a failed run never leaves one looking complete.
    let report_path = out.join("REPORT.md");
    let _ = std::fs::remove_file(&report_path);
    let grid = if a.quick { 10 } else { 50 };
    let start = Instant::now();
    let threads = a
        .threads
        .map_or_else(rayon::current_num_threads, |t| t as usize);
    let mut tables = Vec::new();
    let mut figures = Vec::new();
    let mut timings = Vec::new();
    for (exp, title) in [
        (
            Experiment::Table1,
            "Table I: accuracy under varying controller parameters",
        ),
        (
            Experiment::Table2,
            "Table II: accuracy under simulated perturbations",
        ),
        (
            Experiment::Fig7,
            "Figure 7: accuracy over the z,-y plane (mean per slice)",
        ),
        (Experiment::Fig4, ""),
        (Experiment::Fig5, ""),
    ] {
        let t0 = Instant::now();
        let p = with_threads(a.threads, || {
            run_trials(exp, Some(grid), Some(a.seed), None)
        })??;
        let done = paper::finish(exp, p.as_ref(), &out.join(exp.name())).map_err(lib_err)?;
        if !done.rows.is_empty() {
            tables.push((title.to_string(), done.rows));
        }
        for f in done.figures {
            let caption = match exp {
                Experiment::Fig4 => {
                    "Figure 4: constant-twist reachable set, d in [0, 2 pi r]".to_string()
                }
                Experiment::Fig5 => {
                    "Figure 5: alternating-twist maneuvers (two cycles)".to_string()
                }
                _ => format!(
                    "Figure 7: final error (% r, capped at 10) at {}",
                    f.trim_end_matches(".png")
                ),
            };
            figures.push((caption, format!("{}/{f}", exp.name())));
        }
        timings.push((exp.name().to_string(), t0.elapsed().as_secs_f64()));
        eprintln!("{} done in {:.1} s", exp.name(), t0.elapsed().as_secs_f64());
    }
    let t0 = Instant::now();
    let deformable = with_threads(a.threads, || {
        crate::tissue::reproduce_section(&out, a.quick)
    })??;
    timings.push(("tissue".to_string(), t0.elapsed().as_secs_f64()));
    eprintln!("tissue done in {:.1} s", t0.elapsed().as_secs_f64());
    let input = ReportInput {
        deformable: Some(deformable),
        quick: a.quick,
        grid,
        seed: a.seed,
        tables,
        figures,
        wall_s: start.elapsed().as_secs_f64(),
        timings,
        threads,
    };
    paper::write_text(&report_path, &report::report_markdown(&input)).map_err(lib_err)?;
    outln!(
        "wrote {} ({} mode, {:.1} s)",
        report_path.display(),
        if a.quick { "quick" } else { "full" },
        input.wall_s
    );
    Ok(())
}
