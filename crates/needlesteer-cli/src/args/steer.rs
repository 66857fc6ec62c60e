//! Arguments of `demo`, `helix` and `steer`, and the controller options `steer`
//! and `bench` share.

use super::finite;
use clap::{Args, ValueEnum};
use std::path::PathBuf;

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
