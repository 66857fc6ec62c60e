//! Figure 9: closed-loop accuracy over a slice of targets, in deformable and in rigid
//! tissue, from Figure 8's insertion.

use super::observer::Quiet;
use super::plan::rigid_trial;
use super::scene::{Mode, Scene};
use super::trial::run_trial_fem;
use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::Termination;
use serde::{Deserialize, Serialize};

/// One target of Figure 9: the final error of closed-loop control in deformable and
/// in rigid tissue.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fig9Row {
    /// Target `x`, cm.
    pub x_cm: f64,
    /// Target `z`, cm (`y = 5 cm`).
    pub z_cm: f64,
    /// Final error in the FEM tissue, mm.
    pub deformable_mm: f64,
    /// Final error in rigid tissue (the kinematic model), mm.
    pub rigid_mm: f64,
    /// Why the deformable trial ended.
    pub deformable_termination: Termination,
    /// Why the rigid trial ended.
    pub rigid_termination: Termination,
    /// How far the target moved in the FEM tissue, mm.
    pub target_displacement_mm: f64,
    /// FEM time steps.
    pub steps: usize,
    /// Smallest element volume ratio of the FEM trial.
    pub min_volume_ratio: f64,
}

/// The targets of Figure 9: the centres of an `n × n` grid over the `x, z` slice
/// `[0, 10]² cm` at `y = 5 cm`, `x`-major.
pub fn fig9_targets(n: usize) -> Vec<Point3<f64>> {
    let c = |k: usize| (k as f64 + 0.5) * 0.1 / n as f64;
    (0..n)
        .flat_map(|i| (0..n).map(move |j| Point3::new(c(i), 0.05, c(j))))
        .collect()
}

/// Figure 9: closed-loop trials toward every target of [`fig9_targets`] from Figure
/// 8's insertion (tip at `(0, 5, 5)` cm, horizontal, bevel up), in the FEM tissue with
/// `cells` hexes per side and in rigid tissue. Trials run in parallel (rayon); the
/// result does not depend on the thread count. `tick` is called after each target.
pub fn fig9(
    n: usize,
    cells: usize,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<Fig9Row>, ExperimentError> {
    use rayon::prelude::*;
    let base = Scene::builtin("fig8")?;
    fig9_targets(n)
        .par_iter()
        .map(|t| {
            let scene = Scene {
                target: *t,
                cells,
                ..base.clone()
            };
            let fem = run_trial_fem(&scene, Mode::Closed, None, &mut Quiet)?;
            let r = rigid_trial(&scene, false)?;
            tick();
            Ok(Fig9Row {
                x_cm: t.x * 100.0,
                z_cm: t.z * 100.0,
                deformable_mm: fem.final_error_mm,
                rigid_mm: r.final_error * 1e3,
                deformable_termination: fem.termination,
                rigid_termination: r.termination,
                target_displacement_mm: fem.target_displacement_mm,
                steps: fem.steps,
                min_volume_ratio: fem.min_volume_ratio,
            })
        })
        .collect()
}
