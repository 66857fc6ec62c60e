//! Command-line arguments. Lengths are in units of `--radius` (default 1, so the unit is
//! the curvature radius r); twist rates are in rad per that unit.

use clap::{Args, Parser, Subcommand, ValueEnum};
use needlesteer_fem::mesh::{DEFAULT_CELLS, MAX_CELLS};
use std::path::PathBuf;

/// Closed-loop steering of bevel-tip flexible needles along helical paths
/// (Hauser et al., RSS 2009).
///
/// Frames: the needle starts at the origin heading +z with the bevel along +y; with no
/// twist it bends toward -y. Lengths are in units of --radius (default 1: units of the
/// curvature radius r). Twist rates are in rad per length unit.
#[derive(Debug, Parser)]
#[command(name = "needlesteer", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a demonstration: one readable trial and a small accuracy sweep over region R.
    Demo(DemoArgs),
    /// Tip frame after inserting --distance at constant --twist from the identity.
    Helix(HelixArgs),
    /// Run closed-loop rigid-tissue trials toward one target or a file of targets.
    Steer(SteerArgs),
    /// Measure controller-iteration latency on a fixed, documented suite of trials.
    Bench(BenchArgs),
    /// Run one experiment: the paper's table1, table2, fig4, fig5, fig7 and fig9, or
    /// baselines or mesh-convergence, each with its own flags.
    Experiment(ExperimentArgs),
    /// Reproduce every table and figure of the paper, rigid and deformable tissue, into
    /// DIR/REPORT.md.
    Reproduce(ReproduceArgs),
    /// Run a study described by a scenario file (TOML; see scenarios/).
    Run(RunArgs),
    /// Merge the partial results of sharded runs into the same outputs as one run.
    Merge(MergeArgs),
    /// Run a deformable-tissue (FEM) trial: closed-loop control or open-loop execution.
    Tissue(TissueArgs),
    /// Measure the needle's turning radius in free insertion into homogeneous tissue.
    CalibrateNeedle(CalibrateArgs),
    /// Write a self-contained 3D viewer page (HTML, works offline) of the trials and
    /// sweeps in the output folder of steer --out, tissue --out, run --out or reproduce.
    View(ViewArgs),
}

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

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ModeName {
    /// Feedback control at every 1 mm refresh.
    Closed,
    /// Replay of the plan made in rigid tissue.
    Open,
}

/// Lengths of the deformable-tissue commands are in cm on input and mm in results;
/// the simulator is SI. The cube is [0, 10]^3 cm, y up, bottom face fixed.
#[derive(Debug, Args)]
pub struct TissueArgs {
    /// Built-in scene `fig8`, `fig1`, `fig8-imaging`, `fig8-ultrasound` or `fig8-torsion`, or a scene file (TOML, see
    /// scenarios/tissue-*.toml).
    #[arg(
        long,
        default_value = "fig8",
        value_name = "fig8|fig1|fig8-imaging|fig8-ultrasound|fig8-torsion|FILE.toml"
    )]
    pub scenario: String,
    /// Closed-loop control or open-loop execution.
    #[arg(long, value_enum, default_value = "closed")]
    pub mode: ModeName,
    /// Print one JSON line: {"final_error_mm":..,"nodes":..,"tets":..,"steps":..,
    /// "sim_time_s":..,"wall_time_s":..,"inserted_length_mm":..,...}.
    #[arg(long)]
    pub json: bool,
    /// Write VTK frames (tissue, needle, target, predicted path), a PNG rendering and
    /// result.json into DIR.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Override the scene's hexes per side ((cells + 1)³ nodes: 8 gives 729, 12 gives 2197, 16 gives 4913).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=MAX_CELLS as i64))]
    pub cells: Option<u32>,
    /// Override the scene's time step, s.
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = finite)]
    pub time_step: Option<f64>,
    #[command(flatten)]
    pub overrides: OverrideArgs,
}

#[derive(Debug, Args)]
pub struct CalibrateArgs {
    /// Print one JSON line: {"radius_cm":..,"bevel_radius_cm":..,...}.
    #[arg(long)]
    pub json: bool,
    /// Hexes per side of the 10 cm cube (the default mesh's unless given).
    #[arg(long, default_value_t = DEFAULT_CELLS as u32, value_parser = clap::value_parser!(u32).range(1..=MAX_CELLS as i64))]
    pub cells: u32,
    /// Tune the bevel radius until the turning radius is 5 cm (within 0.01 cm).
    #[arg(long)]
    pub tune: bool,
}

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

/// Overrides of a scenario's controller and estimator (extensions of the paper).
#[derive(Debug, Args, Clone, Default)]
pub struct OverrideArgs {
    /// Predict every proposal under twist lag, with its band rate estimated online
    /// unless --lag-eta gives it ([controller] lag_compensation = true).
    #[arg(long)]
    pub lag_compensation: bool,
    /// The twist lag's band rate eta >= 0, degrees per r (implies --lag-compensation).
    #[arg(long, value_name = "DEG_PER_R", allow_hyphen_values = true, value_parser = finite)]
    pub lag_eta: Option<f64>,
    /// Filter the images before the controller ([estimator] kind).
    #[arg(long, value_enum, value_name = "KIND")]
    pub estimator: Option<EstimatorChoice>,
    /// Estimate the curvature radius online from the imaged bending ([estimator]
    /// curvature = true).
    #[arg(long)]
    pub estimate_curvature: bool,
}

/// The estimator of --estimator.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum EstimatorChoice {
    /// The raw images (the paper's controller).
    None,
    /// Kalman filters of the target and of the tip pose.
    Kalman,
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

#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Cells per side of the accuracy sweep over region R (x = 0, y in [-3r, 3r],
    /// z in [1.5r, 6r]).
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=200))]
    pub grid: u32,
}

#[derive(Debug, Args)]
pub struct HelixArgs {
    /// Twist rate phi, rad per length unit.
    #[arg(long, value_name = "PHI", allow_hyphen_values = true, value_parser = finite)]
    pub twist: f64,
    /// Insertion distance d >= 0, length units.
    #[arg(long, value_name = "D", allow_hyphen_values = true, value_parser = finite)]
    pub distance: f64,
    /// Curvature radius r > 0, length units.
    #[arg(long, value_name = "R", default_value_t = 1.0, allow_hyphen_values = true, value_parser = finite)]
    pub radius: f64,
    /// Print one JSON line: {"position":[x,y,z],"rotation":[[..],[..],[..]]}.
    #[arg(long)]
    pub json: bool,
}

/// Controller options shared by `steer` and `bench`.
#[derive(Debug, Args, Clone)]
pub struct ControllerArgs {
    /// Curvature radius r > 0, length units.
    #[arg(long, value_name = "R", default_value_t = 1.0, allow_hyphen_values = true, value_parser = finite)]
    pub radius: f64,
    /// Maximum twist rate phi_max >= 0, rad per length unit [default: 10*pi/R].
    #[arg(long, value_name = "PHI", allow_hyphen_values = true, value_parser = finite)]
    pub max_twist: Option<f64>,
    /// Number of constant-twist helices (>= 1).
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub helices: usize,
    /// Refresh distance > 0: insertion per controller iteration [default: 0.02*R].
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = finite)]
    pub refresh: Option<f64>,
    /// Termination threshold epsilon > 0 [default: 0.002*R].
    #[arg(long, value_name = "E", allow_hyphen_values = true, value_parser = finite)]
    pub epsilon: Option<f64>,
    /// Disable the alternating-twist maneuver (Section IV-D).
    #[arg(long)]
    pub no_maneuver: bool,
    /// The paper's discrete selection: no continuous refinement of the twist rate.
    #[arg(long)]
    pub no_refine: bool,
    /// Always insert the full refresh distance, even past the predicted closest point.
    #[arg(long)]
    pub full_refresh: bool,
    /// Workspace bounds `box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX` [default: all of R^3]. The
    /// start (the origin) must lie in it; it may lie on a face.
    #[arg(
        long,
        value_name = "box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX",
        allow_hyphen_values = true
    )]
    pub workspace: Option<String>,
    /// An obstacle (repeatable): `sphere:X,Y,Z,RADIUS`, `box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX`
    /// or `capsule:X1,Y1,Z1,X2,Y2,Z2,RADIUS` (a vessel).
    #[arg(long, value_name = "SHAPE:VALUES", allow_hyphen_values = true)]
    pub obstacle: Vec<String>,
    /// Clearance to keep from obstacles, length units [default: 0].
    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = finite)]
    pub margin: Option<f64>,
    /// Deadline of each controller step, µs: once spent, no new proposal search starts
    /// and the best found so far is commanded (not bit-reproducible across machines).
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = finite)]
    pub deadline_us: Option<f64>,
}

#[derive(Debug, Args)]
pub struct SteerArgs {
    /// Target X,Y,Z in length units (world frame = initial tip frame).
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        conflicts_with = "targets",
        required_unless_present = "targets"
    )]
    pub target: Option<String>,
    /// CSV file of targets, one `x,y,z` per line (an `x,y,z` header and `#` comments are
    /// allowed). Validated before anything runs.
    #[arg(long, value_name = "FILE.csv")]
    pub targets: Option<PathBuf>,
    #[command(flatten)]
    pub controller: ControllerArgs,
    /// Print one JSON line per target.
    #[arg(long)]
    pub json: bool,
    /// Write the executed tip path as CSV (s,x,y,z,twist,iteration), a row at least every
    /// 0.005*R of insertion. Single --target only.
    #[arg(long, value_name = "FILE.csv", conflicts_with = "targets")]
    pub trace: Option<PathBuf>,
    /// Master seed of the per-trial random generators (the exact model draws nothing).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Which controller steers: the helical MPC, or a baseline under the same limits
    /// (--max-twist, --refresh, --epsilon; the baselines ignore the workspace).
    #[arg(long = "controller", value_enum, default_value = "helical-mpc")]
    pub kind: ControllerChoice,
    /// Write each trial into a folder for `needlesteer view`: DIR/view.json (and
    /// DIR/target-NNN/view.json with --targets).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The controller of `steer --controller` and `tissue --controller`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ControllerChoice {
    /// The helical MPC as configured by the other options.
    HelicalMpc,
    /// The helical MPC with the paper's discrete selection (as --no-refine).
    HelicalMpcPaper,
    /// The helical MPC with the Kalman estimator, curvature estimation and lag
    /// compensation.
    HelicalMpcRobust,
    /// Sliding mode (Rucker et al. 2013).
    SlidingMode,
    /// Duty-cycled spinning with replanning (Minhas et al. 2007; Engh et al. 2010).
    DutyCycling,
}

impl ControllerChoice {
    /// The library's controller kind.
    pub fn kind(self) -> needlesteer_experiments::baselines::ControllerKind {
        use needlesteer_experiments::baselines::ControllerKind as K;
        match self {
            Self::HelicalMpc => K::HelicalMpc,
            Self::HelicalMpcPaper => K::HelicalMpcPaper,
            Self::HelicalMpcRobust => K::HelicalMpcRobust,
            Self::SlidingMode => K::SlidingMode,
            Self::DutyCycling => K::DutyCycling,
        }
    }
}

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

/// A float that must be finite (rejects NaN and infinities by name).
pub fn finite(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("'{s}' is not finite"))
    }
}
