//! The deformable-tissue section of `REPORT.md` (Section VII of the paper).

use crate::deformable::{Scene, TrialOutcome};
use crate::ExperimentError;
use needlesteer_fem::mesh::SWEEP_CELLS;

/// A scene's closed- and open-loop trials, and the paper's (closed, open) errors in mm.
pub type TrialPair = (TrialOutcome, TrialOutcome, Option<(f64, f64)>);

/// What the deformable-tissue section of the report states.
#[derive(Debug, Clone)]
pub struct DeformableReport {
    /// Per scene: closed loop, open loop, the paper's (closed, open) errors in mm.
    pub trials: Vec<TrialPair>,
    /// The same trials on the other meshes of the convergence study, finest first
    /// (empty if not run).
    pub refined: Vec<(TrialOutcome, TrialOutcome)>,
    /// Turning-radius calibration: hexes per side, measured radius (cm), bevel radius (cm).
    pub calibration: Vec<(usize, f64, f64)>,
    /// The tissue's material.
    pub material: needlesteer_fem::Material,
    /// Worker threads: that many trials run at a time, so each step rate is measured
    /// with the machine shared.
    pub threads: usize,
    /// Figure 9's summary line, if run.
    pub fig9: Option<String>,
    /// The Figure 8 scene imaged with noise, closed loop, over several imaging seeds:
    /// final errors (mm) without and with the Kalman filter.
    pub imaging: Option<(Vec<f64>, Vec<f64>)>,
    /// The ultrasound scene, closed loop, over the same imaging seeds: final errors (mm)
    /// without and with the Kalman filter.
    pub ultrasound: Option<(Vec<f64>, Vec<f64>)>,
    /// The sensing and torsion trials: what each ran, and its outcome.
    pub sensing: Vec<(String, TrialOutcome)>,
    /// The scene files of the noisy-imaging, ultrasound and torsion trials, in their
    /// own words.
    pub scenes: SensingScenes,
    /// The lag compensation's band rate in the torsion trial, deg per r.
    pub torsion_eta_deg_per_r: f64,
    /// The mesh-convergence table (Markdown), if run.
    pub convergence: Option<String>,
    /// Figures: caption, file (relative to the report).
    pub figures: Vec<(String, String)>,
}

/// A scene file in its own words: its path, its `description` and whether its images
/// show the bevel's roll.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneNote {
    /// The scene file, relative to the repository.
    pub file: String,
    /// The file's `description`.
    pub description: String,
    /// Whether the scene images the bevel's roll.
    pub roll_imaged: bool,
}

impl SceneNote {
    /// The note of the built-in scene `name` ([`Scene::builtin`]).
    pub fn builtin(name: &str) -> Result<Self, ExperimentError> {
        let scene = Scene::builtin(name)?;
        Ok(Self {
            file: Scene::builtin_file(name).unwrap_or_default().into(),
            description: scene.description,
            roll_imaged: scene.roll_imaged,
        })
    }
}

/// The scene files of the report's sensing trials.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SensingScenes {
    /// Figure 8 imaged with noise (`fig8-imaging`).
    pub imaging: SceneNote,
    /// Figure 8 under ultrasound (`fig8-ultrasound`).
    pub ultrasound: SceneNote,
    /// Figure 8 with shaft torsion (`fig8-torsion`).
    pub torsion: SceneNote,
}

impl SensingScenes {
    /// The notes of the built-in scenes.
    pub fn builtin() -> Result<Self, ExperimentError> {
        Ok(Self {
            imaging: SceneNote::builtin("fig8-imaging")?,
            ultrasound: SceneNote::builtin("fig8-ultrasound")?,
            torsion: SceneNote::builtin("fig8-torsion")?,
        })
    }
}

fn improvement(closed: &TrialOutcome, open: &TrialOutcome) -> f64 {
    100.0 * (1.0 - closed.final_error_mm / open.final_error_mm)
}

/// One row of the deformable-tissue table: a scene's closed- and open-loop trials and
/// the paper's (closed, open) errors, mm.
fn trial_row(c: &TrialOutcome, o: &TrialOutcome, paper: Option<(f64, f64)>) -> String {
    let rate = (c.steps + o.steps) as f64 / (c.wall_time_s + o.wall_time_s).max(1e-9);
    format!(
        "| {} | {} nodes | {:.2} | {:.2} | {:.1} % | {} | {} | {:.2} | {:.3} | {:.0} | {:.1} / {:.1}, {:.1} / {:.1} |\n",
        c.scenario,
        c.nodes,
        c.final_error_mm,
        o.final_error_mm,
        improvement(c, o),
        paper.map_or("-".into(), |(a, b)| format!("{a} / {b}")),
        paper.map_or("-".into(), |(a, b)| format!("{:.0} %", 100.0 * (1.0 - a / b))),
        c.target_displacement_mm,
        c.min_volume_ratio.min(o.min_volume_ratio),
        rate,
        c.wall_time_s,
        c.sim_time_s,
        o.wall_time_s,
        o.sim_time_s,
    )
}

/// The deformable-tissue section of `REPORT.md` (Section VII of the paper).
pub fn deformable_markdown(d: &DeformableReport) -> String {
    let mut s = trials_table(d);
    s.push_str(&refined_lines(d));
    s.push_str(&study_lines(d));
    s.push_str(&sensing_section(d));
    if let Some(c) = &d.convergence {
        s.push_str(&convergence_section(c));
    }
    for (caption, file) in &d.figures {
        s.push_str(&format!("### {caption}\n\n![{caption}]({file})\n\n"));
    }
    s
}

/// The section's heading, its setting and the table of closed- against open-loop
/// trials.
fn trials_table(d: &DeformableReport) -> String {
    let mut s = String::from(
        "## Deformable tissue (Section VII): closed loop vs open loop

",
    );
    s.push_str(&format!(
        "FEM tissue: the 10 cm cube, bottom face fixed, corotational linear tetrahedra, \
         E = {} kPa, Poisson ratio {}, linearized backward Euler; flexible bevel-tip needle \
         coupled to the tissue (cutting force, friction coefficient as in each scene). \
         Errors are tip-to-target distances (mm) at the end; open loop replays the plan \
         made in rigid tissue. Improvement = 1 - closed/open.\n\n",
        d.material.youngs_modulus / 1e3,
        d.material.poisson_ratio
    ));
    s.push_str(&format!("| scene | mesh | closed (mm) | open (mm) | improvement | paper closed / open (mm) | paper improvement | target moved (mm) | min volume ratio | steps/s (trials run {} at a time) | wall / simulated (s), closed, open |\n|---|---|---|---|---|---|---|---|---|---|---|\n", d.threads));
    for (c, o, p) in &d.trials {
        s.push_str(&trial_row(c, o, *p));
    }
    for (c, o) in &d.refined {
        s.push_str(&trial_row(c, o, None));
    }
    s.push('\n');
    s
}

/// The trials on the finest mesh against those on the default one (or why there are
/// none).
fn refined_lines(d: &DeformableReport) -> String {
    if d.refined.is_empty() {
        return "Trials on the other meshes: not run in quick mode (run the full report, or `needlesteer tissue --cells 16`).\n\n".into();
    }
    let mut s = format!(
        "Against the finest mesh ({} nodes, same needle):\n\n",
        d.refined[0].0.nodes
    );
    for ((c, o, _), (c2, o2)) in d.trials.iter().zip(&d.refined) {
        s.push_str(&format!(
            "- {}: closed {:.2} -> {:.2} mm, open {:.2} -> {:.2} mm, improvement {:.0} % -> {:.0} %, target displacement {:.2} -> {:.2} mm\n",
            c.scenario,
            c.final_error_mm,
            c2.final_error_mm,
            o.final_error_mm,
            o2.final_error_mm,
            improvement(c, o),
            improvement(c2, o2),
            c.target_displacement_mm,
            c2.target_displacement_mm
        ));
    }
    s.push('\n');
    s
}

/// The calibration, Figure 9 and noisy-imaging lines, each scene described by its
/// own file.
fn study_lines(d: &DeformableReport) -> String {
    let mut s = String::new();
    for (cells, radius, bevel) in &d.calibration {
        s.push_str(&format!(
            "- Turning-radius calibration ({} hexes per side, {} nodes): free insertion turns with radius {:.3} cm (bevel radius r_b = {:.2} cm; the paper's 5 +- 0.3 cm).\n",
            cells,
            (cells + 1).pow(3),
            radius,
            bevel
        ));
    }
    if let Some(f) = &d.fig9 {
        s.push_str(&format!("- {f}\n"));
    }
    let list = |v: &[f64]| {
        v.iter()
            .map(|e| format!("{e:.2}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    for (scene, pair) in [
        (&d.scenes.imaging, &d.imaging),
        (&d.scenes.ultrasound, &d.ultrasound),
    ] {
        let Some((raw, filtered)) = pair else {
            continue;
        };
        s.push_str(&format!(
            "- {} ({}), closed loop over {} imaging seeds on the sweep mesh ({SWEEP_CELLS} hexes per side, {} nodes): mean {:.2} mm on the raw images ({}), mean {:.2} mm with the Kalman filter, noise learned online ({}).\n",
            scene.description,
            scene.file,
            raw.len(),
            (SWEEP_CELLS + 1).pow(3),
            crate::stats::mean(raw),
            list(raw),
            crate::stats::mean(filtered),
            list(filtered)
        ));
    }
    s.push('\n');
    s
}

/// The sensing and torsion subsection, if its trials ran: the scenes in their files'
/// words, then a row per trial.
fn sensing_section(d: &DeformableReport) -> String {
    if d.sensing.is_empty() {
        return String::new();
    }
    let (us, tor) = (&d.scenes.ultrasound, &d.scenes.torsion);
    let unseen = if tor.roll_imaged {
        ""
    } else {
        "; the roll is not imaged, so the lag goes unseen"
    };
    let mut s = format!(
        "### Realistic sensing and shaft torsion\n\n\
         Ultrasound ({}): {}. Torsion ({}): {}{unseen}; lag compensation is given \
         eta = {} deg/r{}.\n\n\
         | Trial | Final error, mm | Ended | Inserted, mm | Largest tip lag, deg |\n\
         |---|---|---|---|---|\n",
        us.file,
        us.description,
        tor.file,
        tor.description,
        d.torsion_eta_deg_per_r,
        if tor.roll_imaged {
            ""
        } else {
            " (it cannot estimate it without an imaged roll)"
        },
    );
    for (label, t) in &d.sensing {
        s.push_str(&format!(
            "| {label} | {:.2} | {} | {:.1} | {:.1} |\n",
            t.final_error_mm, t.termination, t.inserted_length_mm, t.max_lag_deg
        ));
    }
    s.push('\n');
    s
}

/// The mesh-convergence subsection around its table `table` (Markdown).
fn convergence_section(table: &str) -> String {
    use crate::deformable::{CONVERGENCE_CELLS, MAX_CLOSED_TARGETS};
    let meshes = CONVERGENCE_CELLS.map(|c| c.to_string());
    let (last, first) = meshes.split_last().expect("four meshes");
    format!(
        "### Mesh convergence\n\n\
         The Figure 8 and Figure 1 trials and the free-insertion turning radius on meshes \
         of {} and {last} hexes per side (`needlesteer experiment mesh-convergence`). \
         Goal: a change of at most 10 % from 12 to 16 cells, or 0.1 mm where the value \
         is below 1 mm; the observed order is fitted to the three finest meshes. The \
         closed-loop rows are one trial each, at the scene's own target: one trial's \
         final error is decided within its last refresh (1 mm) and moves by tenths of a \
         millimetre with any small change of the physics, the mesh among them; \
         `needlesteer experiment mesh-convergence --closed-targets {MAX_CLOSED_TARGETS}` makes them the \
         mean over the scene's target and {} moved by 5 mm in y, z or both ({MAX_CLOSED_TARGETS} times the closed-loop trials).\n\n{table}\n",
        first.join(", "),
        MAX_CLOSED_TARGETS - 1,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The deformable section states what ran: it once said "E = 60 kPa" and "2 at a
    /// time" whatever the material and the thread count.
    #[test]
    fn deformable_section_states_the_material_and_threads_that_ran() {
        let d = DeformableReport {
            trials: Vec::new(),
            refined: Vec::new(),
            calibration: Vec::new(),
            material: needlesteer_fem::Material {
                youngs_modulus: 30e3,
                poisson_ratio: 0.4,
                ..Default::default()
            },
            threads: 3,
            fig9: None,
            imaging: None,
            ultrasound: None,
            sensing: Vec::new(),
            scenes: SensingScenes::default(),
            torsion_eta_deg_per_r: 6.0,
            convergence: None,
            figures: Vec::new(),
        };
        let md = deformable_markdown(&d);
        assert!(md.contains("E = 30 kPa, Poisson ratio 0.4"), "{md}");
        assert!(md.contains("trials run 3 at a time"), "{md}");
    }
}
