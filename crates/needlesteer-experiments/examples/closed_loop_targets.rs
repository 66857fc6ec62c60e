//! The closed-loop error of a deformable scene over six targets (the scene's own and
//! five moved by 5 mm in y and z, `Scene::nearby_targets`) on each of several meshes:
//! one trial's final error is decided within the last refresh (1 mm) and varies by
//! tenths of a millimetre between neighbouring targets, so a mesh study of the closed
//! loop needs a mean.
//!
//! ```text
//! cargo run --release -p needlesteer-experiments --example closed_loop_targets -- fig8 8 12 16
//! cargo run --release -p needlesteer-experiments --example closed_loop_targets -- fig8-torsion 8 eta=6
//! cargo run --release -p needlesteer-experiments --example closed_loop_targets -- fig1 12 16 grid
//! ```
//!
//! `eta=D` turns on lag compensation with the band rate given, D degrees per r. `grid`
//! adds the three other diagonal shifts of the 3 × 3 grid of 5 mm steps
//! ([`GRID_DIAGONALS`]): nine targets.

use needlesteer_experiments::deformable::{
    run_trial_fem, Mode, Quiet, Scene, NEARBY_TARGET_SHIFTS,
};
use needlesteer_experiments::ExperimentError;
use rayon::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "fig8".into());
    let (flags, cells): (Vec<String>, Vec<String>) =
        args.partition(|a| a.starts_with("eta=") || a == "grid");
    let grid = flags.iter().any(|a| a == "grid");
    let eta: Vec<&String> = flags.iter().filter(|a| a.starts_with("eta=")).collect();
    let cells: Vec<usize> = cells.iter().map(|a| a.parse()).collect::<Result<_, _>>()?;
    let cells = if cells.is_empty() {
        vec![needlesteer_fem::mesh::SWEEP_CELLS]
    } else {
        cells
    };
    let mut base = Scene::builtin(&name)?;
    if let Some(eta) = eta.last() {
        base.controller.lag_compensation = true;
        base.controller.lag_eta_deg_per_r = Some(eta["eta=".len()..].parse()?);
    }
    let jobs: Vec<Scene> = cells
        .iter()
        .flat_map(|&c| {
            Scene {
                cells: c,
                ..base.clone()
            }
            .nearby_targets()
            .into_iter()
            .chain(grid.then(|| diagonals(&base, c)).into_iter().flatten())
        })
        .collect();
    let errors: Vec<f64> = jobs
        .par_iter()
        .map(|s| Ok(run_trial_fem(s, Mode::Closed, None, &mut Quiet)?.final_error_mm))
        .collect::<Result<_, ExperimentError>>()?;
    let per = NEARBY_TARGET_SHIFTS.len() + if grid { GRID_DIAGONALS.len() } else { 0 };
    for (k, c) in cells.iter().enumerate() {
        let e = &errors[k * per..(k + 1) * per];
        let list: Vec<String> = e.iter().map(|x| format!("{x:.3}")).collect();
        println!(
            "{name}, {c} cells: mean {:.3} mm over {} targets ({})",
            e.iter().sum::<f64>() / e.len() as f64,
            e.len(),
            list.join(", ")
        );
    }
    Ok(())
}

/// Target offsets `(Δy, Δz)`, m, that with [`NEARBY_TARGET_SHIFTS`] make the 3 × 3 grid
/// of 5 mm steps around the scene's target.
const GRID_DIAGONALS: [(f64, f64); 3] = [(-0.005, -0.005), (0.005, -0.005), (-0.005, 0.005)];

/// The scene on `cells` with its target moved by each of [`GRID_DIAGONALS`].
fn diagonals(base: &Scene, cells: usize) -> Vec<Scene> {
    GRID_DIAGONALS
        .iter()
        .map(|&(dy, dz)| {
            let mut s = Scene {
                cells,
                ..base.clone()
            };
            s.target += nalgebra::Vector3::new(0.0, dy, dz);
            s
        })
        .collect()
}
