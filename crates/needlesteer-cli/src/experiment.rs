//! The `experiment` command: one function per experiment, each with its own flags.

use crate::args::{
    BaselinesArgs, ConvergenceArgs, ExperimentArgs, ExperimentCommand, Fig9Args, PaperArgs,
};
use crate::input_error;
use crate::outln;
use crate::progress::Bars;
use crate::study::{parse_shard, partial_name, print_rows, with_threads};
use anyhow::Result;
use needlesteer_experiments::experiment::{
    Baselines, Fig9, Fig9Options, MeshConvergence, PaperExperiment, PaperOptions, PaperOutcome,
    RunExperiment,
};
use needlesteer_experiments::paper::{self, Experiment};
use needlesteer_experiments::render::Render;
use std::path::{Path, PathBuf};

/// `needlesteer experiment NAME`.
pub fn experiment(a: &ExperimentArgs) -> Result<()> {
    match &a.which {
        ExperimentCommand::Table1(p) => paper_experiment(Experiment::Table1, p),
        ExperimentCommand::Table2(p) => paper_experiment(Experiment::Table2, p),
        ExperimentCommand::Fig4(p) => paper_experiment(Experiment::Fig4, p),
        ExperimentCommand::Fig5(p) => paper_experiment(Experiment::Fig5, p),
        ExperimentCommand::Fig7(p) => paper_experiment(Experiment::Fig7, p),
        ExperimentCommand::Fig9(f) => fig9(f),
        ExperimentCommand::Baselines(b) => baselines(b),
        ExperimentCommand::MeshConvergence(c) => mesh_convergence(c),
    }
}

/// `out`, or `out/NAME` by default.
fn out_dir(out: &Option<PathBuf>, name: &str) -> PathBuf {
    out.clone()
        .unwrap_or_else(|| PathBuf::from("out").join(name))
}

/// Prints "wrote DIR/FILE" for each of `files`.
fn print_written(out: &Path, files: &[String]) {
    for f in files {
        outln!("wrote {}", out.join(f).display());
    }
}

/// `needlesteer experiment table1|table2|fig4|fig5|fig7`.
fn paper_experiment(exp: Experiment, a: &PaperArgs) -> Result<()> {
    let options = PaperOptions {
        experiment: exp,
        grid: a.grid.map(|g| g as usize),
        seed: a.seed,
        shard: parse_shard(&a.shard)?,
        out: out_dir(&a.out, exp.name()),
    };
    let out = &options.out;
    let bars = Bars::default();
    let done = match with_threads(a.common.threads, || PaperExperiment::run(&options, &bars))?? {
        PaperOutcome::Partial(p) => {
            std::fs::create_dir_all(out)
                .map_err(|e| input_error!("cannot create --out '{}': {e}", out.display()))?;
            let path = out.join(partial_name(&p));
            paper::write_json(&path, &p)?;
            eprintln!("wrote partial result {}", path.display());
            return Ok(());
        }
        PaperOutcome::Finished(done) => done,
    };
    let json = a.common.json;
    if done.rows.is_empty() {
        if json {
            outln!("{}", serde_json::json!({ "figures": done.figures }));
        } else {
            print_written(out, &done.figures);
        }
        return Ok(());
    }
    print_rows(&done.rows, json)?;
    if !json {
        print_written(out, &done.figures);
    }
    Ok(())
}

/// `needlesteer experiment fig9`.
fn fig9(a: &Fig9Args) -> Result<()> {
    let out = out_dir(&a.out, "fig9");
    let grid = a.grid.map_or(8, |g| g as usize);
    let bars = Bars::default();
    let options = Fig9Options { grid, out };
    let s = with_threads(a.common.threads, || Fig9::run(&options, &bars))??;
    let out = options.out;
    if a.common.json {
        outln!("{}", serde_json::to_string(&s)?);
    } else {
        outln!("{s}");
        outln!("wrote {}", out.join("fig9.png").display());
    }
    Ok(())
}

/// `needlesteer experiment baselines`.
fn baselines(a: &BaselinesArgs) -> Result<()> {
    use needlesteer_experiments::baselines;
    let out = out_dir(&a.out, "baselines");
    let options = baselines::BaselineOptions {
        grid: a.grid.map_or(20, |g| g as usize),
        seed: a.seed,
        conditions: baselines::Condition::ALL
            .into_iter()
            .filter(|c| !(a.no_tissue && c.is_tissue()))
            .collect(),
    };
    let bars = Bars::default();
    let table = with_threads(a.common.threads, || Baselines::run(&options, &bars))??;
    let files = baselines::write(&out, &table)?;
    if a.common.json {
        outln!("{}", serde_json::to_string(&table)?);
    } else {
        outln!("{}", table.markdown().trim_end());
        for f in files {
            outln!("wrote {}", f.display());
        }
    }
    Ok(())
}

/// `needlesteer experiment mesh-convergence`.
fn mesh_convergence(a: &ConvergenceArgs) -> Result<()> {
    use needlesteer_experiments::deformable::{ConvergenceSetup, CONVERGENCE_CELLS};
    let cells: Vec<usize> = if a.cells.is_empty() {
        CONVERGENCE_CELLS.to_vec()
    } else {
        a.cells.iter().map(|&c| c as usize).collect()
    };
    let setup = ConvergenceSetup {
        cells,
        closed_targets: a.closed_targets.map_or(1, |n| n as usize),
    };
    let bars = Bars::default();
    let c = with_threads(a.common.threads, || MeshConvergence::run(&setup, &bars))??;
    let markdown = c.markdown();
    if let Some(dir) = &a.out {
        paper::create_dir(dir)?;
        paper::write_text(&dir.join("mesh-convergence.md"), &markdown)?;
        paper::write_json(&dir.join("mesh-convergence.json"), &c)?;
    }
    if a.common.json {
        outln!("{}", serde_json::to_string(&c)?);
    } else {
        outln!("{}", markdown.trim_end());
    }
    Ok(())
}
