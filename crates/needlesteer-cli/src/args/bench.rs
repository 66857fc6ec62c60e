//! Arguments of `bench`.

use super::{finite, OverrideArgs};
use clap::{Args, ValueEnum};
use needlesteer_fem::mesh::MAX_CELLS;

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum Suite {
    /// Unbounded workspace: a 10 x 10 grid of cell centres over region R
    /// (x = 0, y in [-3r, 3r], z in [1.5r, 6r]), default controller, every iteration timed.
    Unbounded,
    /// The same grid in the Table I box [-3r,3r] x [-3r,3r] x [0,6r].
    Box,
    /// The box with 10 spherical obstacles of radius 0.3r at fixed positions (see
    /// `needlesteer_control::workspace::bench_obstacles`); targets inside an obstacle are
    /// skipped.
    Obstacles,
    /// The deformable-tissue simulator: the Figure 8 closed-loop trial on the scene's
    /// (default 2197-node) mesh; every simulation step timed (steps/s, phase breakdown, tail latency).
    Tissue,
}

#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Which fixed suite of trials to time.
    #[arg(long, value_enum, default_value = "unbounded")]
    pub suite: Suite,
    /// Print one JSON line: {"iterations":N,"mean_us":..,"p50_us":..,"p99_us":..,"max_us":..}.
    #[arg(long)]
    pub json: bool,
    /// Times each iteration this many times from the same state and keeps the fastest,
    /// filtering out preemption by the OS (1 = single-shot timing).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    pub samples: u32,
    /// Repeat the suite this many times (more samples for the tail).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub repeat: u32,
    /// The controller's extensions to time (the suite's images are exact: the filters
    /// run their full arithmetic all the same).
    #[command(flatten)]
    pub overrides: OverrideArgs,
    /// Deadline of each controller step, µs (the deadline mode).
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = finite)]
    pub deadline_us: Option<f64>,
    /// Time four selectors on the same suite in one run: the default controller, the
    /// paper's discrete selection, dense sampling (1000 samples per helix, same polish
    /// and refinement) and the deadline mode at 20 µs. JSON: {"selectors":[{"name",
    /// "p50_us","p99_us","max_us","mean_error_pct_r","speedup_vs_dense"}]}.
    #[arg(long)]
    pub compare: bool,
    /// With --compare: write the latency histogram (latency.png) and the selectors'
    /// JSON (compare.json) into DIR.
    #[arg(long, value_name = "DIR", requires = "compare")]
    pub out: Option<std::path::PathBuf>,
    /// With --suite tissue: hexes per side of the mesh [default: the scene's].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=MAX_CELLS as i64))]
    pub cells: Option<u32>,
}
