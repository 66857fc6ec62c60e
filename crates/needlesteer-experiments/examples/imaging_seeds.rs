//! The closed loop of an imaged deformable scene on the raw images and through the
//! Kalman filter over N imaging seeds (the scene's seed, then the next ones): the means,
//! and the mean of the per-seed differences (raw − filtered) with its standard error.
//! Errors are final tip–target distances, mm. The third argument is the mesh, hexes per
//! side (default: the sweep mesh, 8; the scenes' own is 12).
//!
//! ```text
//! cargo run --release -p needlesteer-experiments --example imaging_seeds -- fig8-ultrasound 16 [CELLS]
//! ```

use needlesteer_control::EstimatorKind;
use needlesteer_experiments::deformable::{run_trial_fem, Mode, Quiet, Scene};
use rayon::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "fig8-ultrasound".into());
    let seeds: u64 = args.next().map_or(Ok(8), |s| s.parse())?;
    if seeds < 2 {
        return Err(format!("invalid seed count {seeds}: expected at least 2").into());
    }
    let cells: usize = args
        .next()
        .map_or(Ok(needlesteer_fem::mesh::SWEEP_CELLS), |s| s.parse())?;
    let scene = Scene {
        cells,
        ..Scene::builtin(&name)?
    };
    let run = |seed: u64, kind: EstimatorKind| {
        let mut s = scene.clone();
        s.seed = scene.seed + seed;
        s.estimator.kind = kind;
        run_trial_fem(&s, Mode::Closed, None, &mut Quiet).map(|t| t.final_error_mm)
    };
    let pairs: Vec<(f64, f64)> = (0..seeds)
        .into_par_iter()
        .map(|i| Ok((run(i, EstimatorKind::None)?, run(i, EstimatorKind::Kalman)?)))
        .collect::<Result<_, needlesteer_experiments::ExperimentError>>()?;
    let n = pairs.len() as f64;
    let mean = |f: fn(&(f64, f64)) -> f64| pairs.iter().map(f).sum::<f64>() / n;
    let diff = mean(|p| p.0 - p.1);
    let var = pairs
        .iter()
        .map(|p| (p.0 - p.1 - diff).powi(2))
        .sum::<f64>()
        / (n - 1.0);
    println!(
        "{name}, {seeds} seeds, {cells} cells: raw {:.3} mm, Kalman {:.3} mm, difference {diff:.3} mm (standard error {:.3})",
        mean(|p| p.0),
        mean(|p| p.1),
        (var / n).sqrt()
    );
    Ok(())
}
