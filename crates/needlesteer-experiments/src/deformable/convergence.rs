//! Mesh convergence of the deformable-tissue trials: the Figure 8 and Figure 1 trials
//! (closed and open loop) and the free-insertion turning radius on meshes of 6, 8, 12
//! and 16 hexes per side, with the change from 12 to 16 cells and the observed order of
//! convergence.
//!
//! **Observed order.** With `h = 1/cells` and a metric `f(h) ≈ f* + C h^p`, the three
//! finest meshes give `(f₈ − f₁₂)/(f₁₂ − f₁₆) = (h₈^p − h₁₂^p)/(h₁₂^p − h₁₆^p)`, solved
//! for `p` by bisection on `[0.05, 8]`. No order is reported when the differences change
//! sign or the ratio has no solution there (the metric is not yet in its asymptotic
//! range, or does not converge).
//!
//! **Goal.** A metric meets it when it changes by at most 10 % from 12 to 16 cells, or
//! by at most 0.1 mm when its value is below 1 mm.
//!
//! **Closed loop over several targets.** One closed-loop trial's final error is decided
//! within its last refresh (1 mm of insertion) and changes by tenths of a millimetre
//! with any small change of the physics, the mesh among them; with
//! [`ConvergenceSetup::closed_targets`] above one, the closed-loop metric is the mean
//! over the scene's target and the next targets of [`Scene::nearby_targets`].

use super::observer::Quiet;
use super::scene::{Mode, Scene};
use super::trial::{run_trial_fem, TrialOutcome};
use crate::progress::Progress;
use crate::ExperimentError;
use needlesteer_fem::calibration::{self, CalibrationSetup};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The meshes of the study, hexes per side.
pub const CONVERGENCE_CELLS: [usize; 4] = [6, 8, 12, 16];

/// One metric on every mesh.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metric {
    /// What it measures, with its unit.
    pub name: String,
    /// Its value on each mesh of [`Convergence::cells`].
    pub values: Vec<f64>,
    /// Change from the second finest to the finest mesh, relative to the finest.
    pub change_pct: f64,
    /// The observed order of convergence, if the three finest meshes give one.
    pub observed_order: Option<f64>,
    /// Whether it meets the goal (see the module documentation).
    pub meets_goal: bool,
}

/// The convergence table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Convergence {
    /// Hexes per side of each mesh.
    pub cells: Vec<usize>,
    /// Nodes of each mesh.
    pub nodes: Vec<usize>,
    /// The metrics.
    pub metrics: Vec<Metric>,
}

/// The observed order `p` from the values on the three meshes `h = 1/c` (see the module
/// documentation).
pub fn observed_order(cells: [usize; 3], f: [f64; 3]) -> Option<f64> {
    let (d1, d2) = (f[0] - f[1], f[1] - f[2]);
    if d1 == 0.0 || d2 == 0.0 || d1.signum() != d2.signum() {
        return None;
    }
    let target = d1 / d2;
    let h = cells.map(|c| 1.0 / c as f64);
    let ratio = |p: f64| (h[0].powf(p) - h[1].powf(p)) / (h[1].powf(p) - h[2].powf(p));
    let (mut lo, mut hi) = (0.05, 8.0);
    let (rlo, rhi) = (ratio(lo), ratio(hi));
    if !(rlo.min(rhi)..=rlo.max(rhi)).contains(&target) {
        return None;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if (ratio(mid) - target).signum() == (rlo - target).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

fn metric(name: &str, cells: &[usize], values: Vec<f64>, mm: bool) -> Metric {
    let n = values.len();
    let (fine, coarse) = (values[n - 1], values[n - 2]);
    let change = (fine - coarse).abs();
    let change_pct = 100.0 * change / fine.abs().max(1e-300);
    let meets_goal = change <= 0.1 * fine.abs() || (mm && fine.abs() < 1.0 && change <= 0.1);
    let observed_order = (n >= 3)
        .then(|| {
            observed_order(
                [cells[n - 3], cells[n - 2], cells[n - 1]],
                [values[n - 3], values[n - 2], values[n - 1]],
            )
        })
        .flatten();
    Metric {
        name: name.to_string(),
        values,
        change_pct,
        observed_order,
        meets_goal,
    }
}

/// What the study runs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConvergenceSetup {
    /// The meshes, hexes per side, ascending (at least two).
    pub cells: Vec<usize>,
    /// Closed-loop trials per scene and mesh, 1 to [`MAX_CLOSED_TARGETS`]: the scene's
    /// own target, then the nearby targets in order ([`Scene::nearby_targets`]).
    pub closed_targets: usize,
}

impl Default for ConvergenceSetup {
    /// [`CONVERGENCE_CELLS`], one closed-loop target.
    fn default() -> Self {
        Self {
            cells: CONVERGENCE_CELLS.to_vec(),
            closed_targets: 1,
        }
    }
}

/// The most closed-loop targets per scene and mesh: the scene's own and its five
/// nearby targets.
pub const MAX_CLOSED_TARGETS: usize = super::scene::NEARBY_TARGET_SHIFTS.len();
// The error message and the CLI's range say 6.
const _: () = assert!(MAX_CLOSED_TARGETS == 6);

/// Checks `setup`: 1 to [`MAX_CLOSED_TARGETS`] closed-loop targets, and at least two
/// meshes, ascending.
fn validate(setup: &ConvergenceSetup) -> Result<(), ExperimentError> {
    let cells = &setup.cells[..];
    if !(1..=MAX_CLOSED_TARGETS).contains(&setup.closed_targets) {
        return Err(ExperimentError::OutOfRange {
            name: "closed-loop targets",
            value: setup.closed_targets as f64,
            limit: "1 to 6 (the scene's target and its five nearby targets)",
        });
    }
    if cells.len() < 2 {
        return Err(ExperimentError::OutOfRange {
            name: "number of meshes",
            value: cells.len() as f64,
            limit: "at least 2",
        });
    }
    if let Some(w) = cells.windows(2).find(|w| w[1] <= w[0]) {
        return Err(ExperimentError::OutOfRange {
            name: "mesh (hexes per side)",
            value: w[1] as f64,
            limit: "more than the mesh before it (ascending)",
        });
    }
    Ok(())
}

/// Runs the study of `setup`, ticking `progress` once per trial or calibration.
pub fn mesh_convergence(
    setup: &ConvergenceSetup,
    progress: &dyn Progress,
) -> Result<Convergence, ExperimentError> {
    validate(setup)?;
    let cells = &setup.cells[..];
    let scenes: Vec<Vec<Scene>> = [Scene::builtin("fig8")?, Scene::builtin("fig1")?]
        .iter()
        .map(Scene::nearby_targets)
        .collect();
    let targets = setup.closed_targets;
    // (mesh, scene, mode, target)
    let jobs: Vec<(usize, usize, Mode, usize)> = cells
        .iter()
        .flat_map(|&c| {
            (0..scenes.len()).flat_map(move |s| {
                (0..targets)
                    .map(move |t| (c, s, Mode::Closed, t))
                    .chain([(c, s, Mode::Open, 0)])
            })
        })
        .collect();
    progress.begin("mesh convergence", jobs.len() + cells.len(), "runs");
    let trials: Vec<TrialOutcome> = jobs
        .par_iter()
        .map(|&(c, s, mode, target)| {
            crate::interrupt::check()?;
            let scene = Scene {
                cells: c,
                ..scenes[s][target].clone()
            };
            let t = run_trial_fem(&scene, mode, None, &mut Quiet);
            progress.tick();
            t
        })
        .collect::<Result<_, ExperimentError>>()?;
    let radii: Vec<f64> = cells
        .par_iter()
        .map(|&c| {
            crate::interrupt::check()?;
            let r = calibration::free_insertion(&CalibrationSetup {
                cells: c,
                ..CalibrationSetup::default()
            });
            progress.tick();
            Ok(r?.fit.radius * 100.0)
        })
        .collect::<Result<_, ExperimentError>>()?;
    progress.end("");
    Ok(table(&mesh_runs(cells, &jobs, &trials, &radii)))
}

/// The trials of `jobs` (mesh, scene, mode, target), run as `trials`, and the turning
/// radii `radii` (cm), gathered mesh by mesh.
fn mesh_runs(
    cells: &[usize],
    jobs: &[(usize, usize, Mode, usize)],
    trials: &[TrialOutcome],
    radii: &[f64],
) -> Vec<MeshRuns> {
    cells
        .iter()
        .enumerate()
        .map(|(k, &c)| {
            let at = |s: usize, mode: Mode| -> Vec<TrialOutcome> {
                jobs.iter()
                    .zip(trials)
                    .filter(|((jc, js, jm, _), _)| *jc == c && *js == s && *jm == mode)
                    .map(|(_, t)| t.clone())
                    .collect()
            };
            let one = |s: usize| {
                at(s, Mode::Open)
                    .pop()
                    .expect("every mesh ran every scene open loop")
            };
            MeshRuns {
                cells: c,
                closed: [at(0, Mode::Closed), at(1, Mode::Closed)],
                open: [one(0), one(1)],
                radius_cm: radii[k],
            }
        })
        .collect()
}

/// What the study measures on one mesh: the Figure 8 and Figure 1 trials (in that
/// order) closed and open loop, and the free-insertion turning radius (cm).
#[derive(Debug, Clone)]
pub struct MeshRuns {
    /// Hexes per side.
    pub cells: usize,
    /// Closed-loop trials: Figure 8, Figure 1, each on the same number (at least one)
    /// of targets on every mesh, the scene's own first (the metric's name gives the
    /// first mesh's number; an empty list gives a NaN mean).
    pub closed: [Vec<TrialOutcome>; 2],
    /// Open-loop trials: Figure 8, Figure 1.
    pub open: [TrialOutcome; 2],
    /// Free-insertion turning radius, cm.
    pub radius_cm: f64,
}

/// The convergence table of `runs` (sorted by mesh here).
pub fn table(runs: &[MeshRuns]) -> Convergence {
    let mut runs: Vec<&MeshRuns> = runs.iter().collect();
    runs.sort_by_key(|r| r.cells);
    let cells: Vec<usize> = runs.iter().map(|r| r.cells).collect();
    let mut metrics = Vec::new();
    for (s, label) in [(0, "Figure 8"), (1, "Figure 1")] {
        let col = |f: &dyn Fn(&MeshRuns) -> f64| runs.iter().map(|r| f(r)).collect::<Vec<_>>();
        metrics.push(metric(
            &format!("{label}: target displacement (open loop), mm"),
            &cells,
            col(&|r| r.open[s].target_displacement_mm),
            true,
        ));
        metrics.push(metric(
            &format!("{label}: open-loop error, mm"),
            &cells,
            col(&|r| r.open[s].final_error_mm),
            true,
        ));
        let targets = runs.first().map_or(1, |r| r.closed[s].len());
        let name = if targets > 1 {
            format!("{label}: closed-loop error, mean over {targets} targets, mm")
        } else {
            format!("{label}: closed-loop error, mm")
        };
        metrics.push(metric(
            &name,
            &cells,
            col(&|r| {
                let e = &r.closed[s];
                // No trial has no mean (NaN), not 0.
                e.iter().map(|t| t.final_error_mm).sum::<f64>() / e.len() as f64
            }),
            true,
        ));
        metrics.push(metric(
            &format!("{label}: largest tip force (open loop), N"),
            &cells,
            col(&|r| r.open[s].max_tip_force_n),
            false,
        ));
    }
    metrics.push(metric(
        "free-insertion turning radius, cm",
        &cells,
        runs.iter().map(|r| r.radius_cm).collect(),
        false,
    ));
    Convergence {
        nodes: cells.iter().map(|c| (c + 1).pow(3)).collect(),
        cells,
        metrics,
    }
}

/// The table in Markdown.
pub fn convergence_markdown(c: &Convergence) -> String {
    let mut s = String::from("| Metric |");
    for (cells, nodes) in c.cells.iter().zip(&c.nodes) {
        s.push_str(&format!(" {cells} cells ({nodes} nodes) |"));
    }
    s.push_str(" Change, last two meshes | Observed order | Goal met |\n|---|");
    for _ in &c.cells {
        s.push_str("---|");
    }
    s.push_str("---|---|---|\n");
    for m in &c.metrics {
        s.push_str(&format!("| {} |", m.name));
        for v in &m.values {
            s.push_str(&format!(" {v:.3} |"));
        }
        s.push_str(&format!(
            " {:.1} % | {} | {} |\n",
            m.change_pct,
            m.observed_order.map_or("-".into(), |p| format!("{p:.2}")),
            if m.meets_goal { "yes" } else { "no" }
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A metric `f* + C h^p` gives back its order `p`; oscillating differences give none.
    #[test]
    fn the_observed_order_of_a_power_law_is_its_exponent() {
        for p in [0.5, 1.0, 2.0, 3.0] {
            let f = [8usize, 12, 16].map(|c| 3.0 + 0.7 * (1.0 / c as f64).powf(p));
            let got = observed_order([8, 12, 16], f).unwrap();
            assert!((got - p).abs() < 1e-9, "{p}: {got}");
        }
        assert_eq!(observed_order([8, 12, 16], [1.0, 2.0, 1.5]), None);
        assert_eq!(observed_order([8, 12, 16], [1.0, 1.0, 1.0]), None);
    }

    #[test]
    fn the_goal_is_ten_percent_or_a_tenth_of_a_millimetre() {
        let cells = [8, 12, 16];
        assert!(metric("a", &cells, vec![1.0, 2.0, 2.1], false).meets_goal);
        assert!(!metric("a", &cells, vec![1.0, 2.0, 2.5], false).meets_goal);
        assert!(metric("a", &cells, vec![0.1, 0.3, 0.38], true).meets_goal);
        assert!(!metric("a", &cells, vec![0.1, 0.3, 0.38], false).meets_goal);
    }
}
