//! The closed-loop error of a deformable scene over six targets (the scene's own and
//! five moved by 5 mm in y and z, `Scene::nearby_targets`) on each of several meshes:
//! one trial's final error is decided within the last refresh (1 mm) and varies by
//! tenths of a millimetre between neighbouring targets, so a mesh study of the closed
//! loop needs a mean.
//!
//! ```text
//! cargo run --release -p needlesteer-experiments --example closed_loop_targets -- fig8 8 12 16
//! cargo run --release -p needlesteer-experiments --example closed_loop_targets -- fig8-torsion 8 eta=6
//! ```
//!
//! `eta=D` turns on lag compensation with the band rate given, D degrees per r.

use needlesteer_experiments::deformable::{
    run_trial_fem, Mode, Quiet, Scene, NEARBY_TARGET_SHIFTS,
};
use needlesteer_experiments::ExperimentError;
use rayon::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "fig8".into());
    let (eta, cells): (Vec<String>, Vec<String>) = args.partition(|a| a.starts_with("eta="));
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
        })
        .collect();
    let errors: Vec<f64> = jobs
        .par_iter()
        .map(|s| Ok(run_trial_fem(s, Mode::Closed, f64::INFINITY, &mut Quiet)?.final_error_mm))
        .collect::<Result<_, ExperimentError>>()?;
    let per = NEARBY_TARGET_SHIFTS.len();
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
