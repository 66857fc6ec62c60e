//! Arguments of `view`, `reproduce`, `run` and `merge`.

use super::OverrideArgs;
use clap::Args;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct ViewArgs {
    /// The output folder (its view.json files, and those of its sub-folders).
    pub path: PathBuf,
    /// The page to write [default: PATH/view.html].
    #[arg(long, value_name = "FILE.html")]
    pub out: Option<PathBuf>,
    /// Open the page in the default browser (xdg-open) once written.
    #[arg(long)]
    pub open: bool,
}

#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Output directory [default: out/reproduce].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Coarse 10 x 10 grids: the whole report in well under a minute.
    #[arg(long)]
    pub quick: bool,
    /// Master seed.
    #[arg(long, default_value_t = 2009)]
    pub seed: u64,
    /// Worker threads [default: all cores]. Results do not depend on it.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub threads: Option<u32>,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario file.
    pub scenario: PathBuf,
    #[command(flatten)]
    pub overrides: OverrideArgs,
    /// Output directory [default: out/<scenario file stem>].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Override a grid's cell counts by N x N.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub grid: Option<u32>,
    /// Run only shard I of N and write a partial result.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
    /// Worker threads [default: all cores]. Results do not depend on it.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub threads: Option<u32>,
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Partial results (partial-*.json) of every shard of one run.
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// Output directory.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Print the rows as JSON.
    #[arg(long)]
    pub json: bool,
}
