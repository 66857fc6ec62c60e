//! Arguments of the deformable-tissue commands `tissue` and `calibrate-needle`.

use super::{finite, OverrideArgs};
use clap::{Args, ValueEnum};
use needlesteer_fem::mesh::{DEFAULT_CELLS, MAX_CELLS};
use std::path::PathBuf;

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
