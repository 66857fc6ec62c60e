//! Arguments of `experiment`: each experiment's own flags.

use clap::{Args, Subcommand};
use std::path::PathBuf;

/// `needlesteer experiment NAME [FLAGS]`: each experiment takes its own flags.
#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// Which experiment.
    #[command(subcommand)]
    pub which: ExperimentCommand,
}

/// The experiments of `needlesteer experiment`.
#[derive(Debug, Subcommand)]
pub enum ExperimentCommand {
    /// Table I: accuracy under varying controller parameters (rigid tissue).
    Table1(PaperArgs),
    /// Table II: accuracy under simulated perturbations (rigid tissue).
    Table2(PaperArgs),
    /// Figure 4: the constant-twist reachable set.
    Fig4(PaperArgs),
    /// Figure 5: alternating-twist maneuvers.
    Fig5(PaperArgs),
    /// Figure 7: accuracy over the z,-y plane.
    Fig7(PaperArgs),
    /// Deformable-tissue accuracy images (FEM), beside rigid tissue.
    Fig9(Fig9Args),
    /// Sliding mode, duty cycling and the helical MPC side by side, rigid and FEM.
    Baselines(BaselinesArgs),
    /// Mesh convergence of the FEM trials at 6, 8, 12 and 16 hexes per side.
    MeshConvergence(ConvergenceArgs),
}

/// Flags every experiment takes: JSON output and worker threads.
#[derive(Debug, Args)]
pub struct CommonArgs {
    /// Print the result as JSON (the paper's experiments: {"rows":[{"name":..,
    /// "mean_pct_r":..,..}]}).
    #[arg(long)]
    pub json: bool,
    /// Worker threads [default: all cores]. Results do not depend on it.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub threads: Option<u32>,
}

/// Flags of the paper's experiments (table1, table2, fig4, fig5, fig7).
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Cells per side of the target grid [default: the scenario files' (the paper's
    /// 50)].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub grid: Option<u32>,
    /// Master seed [default: the scenario files' 2009].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory for CSVs, figures and partial results [default: out/NAME].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only shard I of N (trials i with i mod N = I) and write a partial result.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Flags of `experiment fig9` (its trials are deterministic: no seed, no shards).
#[derive(Debug, Args)]
pub struct Fig9Args {
    /// Cells per side of the target grid, 1 to 64 [default: 8].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub grid: Option<u32>,
    /// Output directory for the figure [default: out/fig9].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Flags of `experiment baselines`.
#[derive(Debug, Args)]
pub struct BaselinesArgs {
    /// Cells per side of the target grid of every rigid condition [default: 20; at most
    /// 100].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub grid: Option<u32>,
    /// Master seed [default: the scenario files' 2009].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory for the CSV, JSON and figures [default: out/baselines].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Skip the deformable-tissue (FEM) scenes.
    #[arg(long)]
    pub no_tissue: bool,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Flags of `experiment mesh-convergence` (its trials are deterministic: no grid, seed
/// or shards).
#[derive(Debug, Args)]
pub struct ConvergenceArgs {
    /// The meshes, hexes per side, ascending, comma-separated [default: 6,8,12,16; each
    /// 2 to 32]. A 20-cell mesh (9261 nodes) adds about 10 CPU-minutes.
    #[arg(long, value_delimiter = ',', value_parser = clap::value_parser!(u32).range(2..=32))]
    pub cells: Vec<u32>,
    /// Closed-loop trials per scene and mesh, 1 to 6 (the scene's target, then targets
    /// moved by 5 mm in y, z or both); the closed-loop metric is their mean [default: 1].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32)
        .range(1..=needlesteer_experiments::deformable::MAX_CLOSED_TARGETS as i64))]
    pub closed_targets: Option<u32>,
    /// Also write the table as DIR/mesh-convergence.md and its data as
    /// DIR/mesh-convergence.json.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub common: CommonArgs,
}
