//! `reproduce`: every table and figure of the paper, rigid and deformable, into one
//! `REPORT.md`. Quick mode runs 10 × 10 grids and the deformable trials on the default
//! mesh; full mode the paper's 50 × 50 grids, the trials at half the mesh spacing,
//! Figure 9 and the mesh-convergence table. Both end with the baseline comparison (6 × 6
//! in quick mode, 20 × 20 in full).

use crate::deformable::section;
use crate::paper::{self, create_dir, Experiment, Partial};
use crate::progress::Progress;
use crate::render::Render;
use crate::report::{self, ReportInput};
use crate::{ExperimentError, Shard};
use std::path::PathBuf;
use std::time::Instant;

/// What to reproduce, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ReproduceOptions {
    /// Output folder (`REPORT.md` and one folder per experiment).
    pub out: PathBuf,
    /// Coarse grids, no mesh refinement, no Figure 9.
    pub quick: bool,
    /// Master seed of every sweep.
    pub seed: u64,
}

/// What a reproduction wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Reproduced {
    /// The report.
    pub report: PathBuf,
    /// Wall time, s.
    pub wall_s: f64,
}

/// Runs `experiment`'s trials (if it has any), with `progress` counting trials.
pub fn run_trials(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
    shard: Option<Shard>,
    progress: &dyn Progress,
) -> Result<Option<Partial>, ExperimentError> {
    run_trials_memo(
        experiment,
        grid,
        seed,
        shard,
        progress,
        &mut paper::Memo::default(),
    )
}

/// [`run_trials`], reusing and filling `memo`.
pub fn run_trials_memo(
    experiment: Experiment,
    grid: Option<usize>,
    seed: Option<u64>,
    shard: Option<Shard>,
    progress: &dyn Progress,
    memo: &mut paper::Memo,
) -> Result<Option<Partial>, ExperimentError> {
    if experiment.files().is_empty() {
        return Ok(None);
    }
    let sc = paper::scenarios(experiment, grid, seed)?;
    progress.begin(experiment.name(), paper::trial_count(&sc, shard), "trials");
    let p = paper::run_experiment_memo(experiment, grid, seed, shard, &|| progress.tick(), memo)?;
    progress.end("");
    Ok(Some(p))
}

/// The rigid-tissue experiments of the report, with their titles.
const RIGID: [(Experiment, &str); 5] = [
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
];

fn caption(exp: Experiment, file: &str) -> String {
    match exp {
        Experiment::Fig4 => "Figure 4: constant-twist reachable set, d in [0, 2 pi r]".into(),
        Experiment::Fig5 => "Figure 5: alternating-twist maneuvers (two cycles)".into(),
        _ => format!(
            "Figure 7: final error (% r, capped at 10) at {}",
            file.trim_end_matches(".png")
        ),
    }
}

/// Grid of the baseline comparison in quick and full mode.
pub const BASELINE_GRID: (usize, usize) = (6, 20);

/// The baseline comparison ([`crate::baselines`]) on a 6 × 6 grid with the Figure 8
/// FEM scene (quick) or a 20 × 20 grid with every FEM scene, written under
/// `out/baselines`, as a report section.
fn baselines_section(
    out: &std::path::Path,
    options: &ReproduceOptions,
    progress: &dyn Progress,
) -> Result<String, ExperimentError> {
    use crate::baselines;
    let grid = if options.quick {
        BASELINE_GRID.0
    } else {
        BASELINE_GRID.1
    };
    let table = baselines::run(
        &baselines::BaselineOptions {
            grid,
            seed: Some(options.seed),
            conditions: baselines::Condition::ALL
                .into_iter()
                .filter(|c| !options.quick || !c.is_tissue() || *c == baselines::Condition::Fig8)
                .collect(),
        },
        progress,
    )?;
    baselines::write(&out.join("baselines"), &table)?;
    let fem_radius_mm = crate::deformable::Scene::builtin("fig8")?.radius * 1e3;
    let success = baselines::SUCCESS_FRACTION_R;
    Ok(format!(
        "## Baselines: sliding mode, duty cycling and the helical MPC on the same trials\n\n\
         Rigid conditions on a {grid} x {grid} grid over region R (errors in % r), the FEM \
         scenes{} on the {}-cell sweep mesh (one trial each, errors in mm). Success: final error \
         at most {} % r ({} mm at r = {} cm). Rotation: mean total base rotation per trial. \
         Step times are wall times while the trials ran in parallel. The data are in \
         baselines/baselines.csv and baselines.json.\n\n{}\n\
         ![Mean error per condition](baselines/baselines-error.png)\n\n\
         ![Error against rotation](baselines/baselines-rotation.png)\n\n",
        if options.quick {
            " (quick mode: Figure 8 only)"
        } else {
            ""
        },
        needlesteer_fem::mesh::SWEEP_CELLS,
        100.0 * success,
        success * fem_radius_mm,
        fem_radius_mm / 10.0,
        table.markdown()
    ))
}

/// Runs everything and writes `REPORT.md` into `options.out`. A previous report is
/// removed first, so a failed run never leaves one looking complete. Uses the current
/// rayon pool.
pub fn reproduce(
    options: &ReproduceOptions,
    progress: &dyn Progress,
) -> Result<Reproduced, ExperimentError> {
    let out = &options.out;
    create_dir(out)?;
    let report_path = out.join("REPORT.md");
    let _ = std::fs::remove_file(&report_path);
    let grid = if options.quick { 10 } else { 50 };
    let start = Instant::now();
    let mut input = ReportInput {
        deformable: None,
        quick: options.quick,
        grid,
        seed: options.seed,
        tables: Vec::new(),
        figures: Vec::new(),
        wall_s: 0.0,
        timings: Vec::new(),
        threads: rayon::current_num_threads(),
        baselines: None,
    };
    let mut memo = paper::Memo::default();
    for (exp, title) in RIGID {
        let t0 = Instant::now();
        // Full mode runs each file's own grid: the paper's rows 50 x 50, the extension
        // rows 25 x 25.
        let grid = options.quick.then_some(grid);
        let p = run_trials_memo(exp, grid, Some(options.seed), None, progress, &mut memo)?;
        let done = paper::finish(exp, p.as_ref(), &out.join(exp.name()))?;
        if !done.rows.is_empty() {
            input.tables.push((title.to_string(), done.rows));
        }
        for f in done.figures {
            input
                .figures
                .push((caption(exp, &f), format!("{}/{f}", exp.name())));
        }
        let secs = t0.elapsed().as_secs_f64();
        input.timings.push((exp.name().to_string(), secs));
        progress.end(&format!("{} done in {secs:.1} s", exp.name()));
    }
    let t0 = Instant::now();
    input.deformable = Some(section::reproduce_section(out, options.quick, progress)?);
    let secs = t0.elapsed().as_secs_f64();
    input.timings.push(("tissue".to_string(), secs));
    progress.end(&format!("tissue done in {secs:.1} s"));
    let t0 = Instant::now();
    input.baselines = Some(baselines_section(out, options, progress)?);
    let secs = t0.elapsed().as_secs_f64();
    input.timings.push(("baselines".to_string(), secs));
    progress.end(&format!("baselines done in {secs:.1} s"));
    input.wall_s = start.elapsed().as_secs_f64();
    paper::write_text(&report_path, &report::report_markdown(&input))?;
    Ok(Reproduced {
        report: report_path,
        wall_s: input.wall_s,
    })
}
