//! Markdown tables beside the paper's values, and the reproduction report.

use crate::deformable::TrialOutcome;
use crate::paper::Row;
use crate::stamp::{self, Stamp};
use needlesteer_fem::mesh::SWEEP_CELLS;

/// How far above the paper's mean a reproduced row may lie, % r.
pub const PAPER_MARGIN_PCT_R: f64 = 0.5;

/// The acceptance bar of `row`, % r: its goal if it has one (the rows beyond the
/// paper), else the paper's mean + [`PAPER_MARGIN_PCT_R`].
pub fn bar(row: &Row) -> Option<f64> {
    row.goal_pct_r
        .or(row.paper_mean_pct_r.map(|p| p + PAPER_MARGIN_PCT_R))
}

/// Whether `row`'s mean is at or below its [`bar`].
pub fn within_bar(row: &Row) -> Option<bool> {
    bar(row).map(|b| row.mean_pct_r <= b)
}

/// A Markdown table of `rows` beside the paper's values.
pub fn markdown_table(rows: &[Row]) -> String {
    let mut s = String::from(
        "| Simulation | Parameters | Accuracy (std), % r | Paper, % r | Trials | Blocked | Stalled | Ended by a limit | Bar, % r | Within bar |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let paper = match (r.paper_mean_pct_r, r.paper_std_pct_r) {
            (Some(m), Some(sd)) => format!("{m} ({sd})"),
            _ => "-".into(),
        };
        let (limit, verdict) = match bar(r) {
            Some(b) if r.mean_pct_r <= b => {
                let kind = if r.goal_pct_r.is_some() {
                    "goal"
                } else {
                    "paper + 0.5"
                };
                (format!("{b:.2} ({kind})"), "yes".to_string())
            }
            Some(b) => {
                let kind = if r.goal_pct_r.is_some() {
                    "goal"
                } else {
                    "paper + 0.5"
                };
                (
                    format!("{b:.2} ({kind})"),
                    format!("no: {:.2} over", r.mean_pct_r - b),
                )
            }
            None => ("-".into(), "-".into()),
        };
        let stalled = r
            .terminations
            .get(&needlesteer_control::Termination::Stalled)
            .copied()
            .unwrap_or(0);
        s.push_str(&format!(
            "| {} | {} | {:.2} ({:.2}) | {} | {} | {} | {} | {} | {} | {} |\n",
            r.name,
            r.parameters,
            r.mean_pct_r,
            r.std_pct_r,
            paper,
            r.trials,
            r.blocked,
            stalled,
            limits(r),
            limit,
            verdict
        ));
    }
    s
}

/// The trials of `row` that ended by the length or iteration limit, e.g. `4 (length 4)`.
fn limits(row: &Row) -> String {
    use needlesteer_control::Termination::{IterationLimit, LengthLimit};
    let count = |t| row.terminations.get(&t).copied().unwrap_or(0);
    let (l, i) = (count(LengthLimit), count(IterationLimit));
    match (l, i) {
        (0, 0) => "0".into(),
        _ => format!("{} (length {l}, iterations {i})", l + i),
    }
}

/// Everything the report states.
#[derive(Debug, Clone)]
pub struct ReportInput {
    /// Quick mode (coarse grids).
    pub quick: bool,
    /// Grid cells per side used for tables and Figure 7.
    pub grid: usize,
    /// Master seed.
    pub seed: u64,
    /// Tables: title, rows.
    pub tables: Vec<(String, Vec<Row>)>,
    /// Figures: caption, file (relative to the report).
    pub figures: Vec<(String, String)>,
    /// Wall time of the whole run, seconds.
    pub wall_s: f64,
    /// Per-part wall times: name, seconds.
    pub timings: Vec<(String, f64)>,
    /// Worker threads used.
    pub threads: usize,
    /// The deformable-tissue section (see [`deformable_markdown`]), if run.
    pub deformable: Option<String>,
    /// The baseline comparison section ([`crate::baselines::markdown`] with its
    /// figures), if run.
    pub baselines: Option<String>,
}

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
    /// The mesh-convergence table (Markdown), if run.
    pub convergence: Option<String>,
    /// Figures: caption, file (relative to the report).
    pub figures: Vec<(String, String)>,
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
    if d.refined.is_empty() {
        s.push_str("Trials on the other meshes: not run in quick mode (run the full report, or `needlesteer tissue --cells 16`).\n\n");
    } else {
        s.push_str(&format!(
            "Against the finest mesh ({} nodes, same needle):\n\n",
            d.refined[0].0.nodes
        ));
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
    }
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
        (
            "Figure 8 imaged with noise (scenarios/tissue-fig8-imaging.toml: tip position 0.8 mm per axis, orientation 2 deg)",
            &d.imaging,
        ),
        (
            "Figure 8 under ultrasound (scenarios/tissue-fig8-ultrasound.toml: tip position 0.5 mm per axis, heading 2 deg, roll not imaged)",
            &d.ultrasound,
        ),
    ] {
        let Some((raw, filtered)) = pair else { continue };
        s.push_str(&format!(
            "- {scene}, closed loop over {} imaging seeds on the sweep mesh ({SWEEP_CELLS} hexes per side, {} nodes): mean {:.2} mm on the raw images ({}), mean {:.2} mm with the Kalman filter, noise learned online ({}).\n",
            raw.len(),
            (SWEEP_CELLS + 1).pow(3),
            crate::stats::mean(raw),
            list(raw),
            crate::stats::mean(filtered),
            list(filtered)
        ));
    }
    s.push('\n');
    if !d.sensing.is_empty() {
        s.push_str(
            "### Realistic sensing and shaft torsion\n\n\
             Ultrasound (scenarios/tissue-fig8-ultrasound.toml): tip position 0.5 mm per axis, \
             heading 2 deg, one image per mm, the bevel's roll not imaged (dead-reckoned from \
             the base rotation). Torsion (scenarios/tissue-fig8-torsion.toml): GJ of a 0.5 mm \
             nitinol shaft and torsional friction in the tissue, a band of about 6 deg per r, \
             the roll not imaged, so the lag goes unseen; lag compensation is given the \
             scene's eta = 6 deg/r (it cannot estimate it without an imaged roll).\n\n\
             | Trial | Final error, mm | Ended | Inserted, mm | Largest tip lag, deg |\n\
             |---|---|---|---|---|\n",
        );
        for (label, t) in &d.sensing {
            s.push_str(&format!(
                "| {label} | {:.2} | {} | {:.1} | {:.1} |\n",
                t.final_error_mm, t.termination, t.inserted_length_mm, t.max_lag_deg
            ));
        }
        s.push('\n');
    }
    if let Some(c) = &d.convergence {
        s.push_str(
            "### Mesh convergence\n\n\
             The Figure 8 and Figure 1 trials and the free-insertion turning radius on meshes \
             of 6, 8, 12 and 16 hexes per side (`needlesteer experiment mesh-convergence`). \
             Goal: a change of at most 10 % from 12 to 16 cells, or 0.1 mm where the value \
             is below 1 mm; the observed order is fitted to the three finest meshes. The \
             closed-loop rows are one trial each, at the scene's own target: one trial's \
             final error is decided within its last refresh (1 mm) and moves by tenths of a \
             millimetre with any small change of the physics, the mesh among them; \
             `needlesteer experiment mesh-convergence --closed-targets 6` makes them the \
             mean over the scene's target and five moved by 5 mm in y, z or both (six times the closed-loop trials).\n\n",
        );
        s.push_str(c);
        s.push('\n');
    }
    for (caption, file) in &d.figures {
        s.push_str(&format!("### {caption}\n\n![{caption}]({file})\n\n"));
    }
    s
}

/// The text of `REPORT.md`.
pub fn report_markdown(r: &ReportInput) -> String {
    let title = if r.deformable.is_some() {
        "needlesteer: reproduction of Hauser et al., RSS 2009 (rigid and deformable tissue)"
    } else {
        "needlesteer: reproduction of Hauser et al., RSS 2009 (rigid tissue)"
    };
    let stamp = Stamp {
        title: title.into(),
        commit: stamp::COMMIT.into(),
        machine: stamp::cpu_description(),
        threads: r.threads,
        date: stamp::utc_now(),
        mode: format!(
            "{}; grid {} x {} cell centres{}; master seed {} (trial i draws from trial_rng(seed, i))",
            if r.quick { "quick (coarse grids)" } else { "full" },
            r.grid,
            r.grid,
            if r.quick {
                ""
            } else {
                " (the extension rows of Table II 25 x 25: see each row's trial count)"
            },
            r.seed,
        ),
        wall_s: r.wall_s,
        timings: r.timings.clone(),
    };
    let mut s = stamp.markdown();
    s.push_str(
        "Units: lengths in units of the curvature radius r; errors are final tip-target \
         distances in % r over region R (x = 0, y in [-3r, 3r], z in [1.5r, 6r]). The \
         controller is needlesteer's default (100 helices, phi_max = 10 pi rad/r, refresh \
         2 % r, epsilon 0.2 % r, maneuver on, continuous twist refinement on, steps \
         clamped to the predicted closest point, and the stall rule: a trial with no new \
         closest approach by epsilon within 2 pi r switches to short-horizon recovery, and \
         stops (stalled) after a second such window, so no trial runs to a limit) unless \
         a row says otherwise; rows marked extension go beyond the paper and are judged \
         against their own goal (Bar); the paper's rows against the paper's mean + 0.5 % r; \
         the row \
         \"Reference, discrete selection\" is the paper's discrete selection. Where Table \
         II and the text disagree (docs/paper-errata.md), Table II's values are used; \
         each row's parameters say which.\n\n",
    );
    for (title, rows) in &r.tables {
        s.push_str(&format!("## {title}\n\n"));
        s.push_str(&markdown_table(rows));
        let misses: Vec<&Row> = rows
            .iter()
            .filter(|x| within_bar(x) == Some(false))
            .collect();
        if !misses.is_empty() {
            s.push_str("\nRows above their bar:\n\n");
            for m in misses {
                let b = bar(m).unwrap_or(0.0);
                s.push_str(&format!(
                    "- {} ({}): {:.2} % r against a bar of {:.2} % r, {:.2} % r over. {}\n",
                    m.name,
                    m.parameters,
                    m.mean_pct_r,
                    b,
                    m.mean_pct_r - b,
                    m.note.as_deref().unwrap_or("")
                ));
            }
        }
        s.push('\n');
    }
    for (caption, file) in &r.figures {
        s.push_str(&format!("### {caption}\n\n![{caption}]({file})\n\n"));
    }
    if let Some(d) = &r.deformable {
        s.push_str(d);
    }
    if let Some(b) = &r.baselines {
        s.push_str(b);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(mean: f64, paper: Option<f64>) -> Row {
        Row {
            name: "n".into(),
            parameters: "p".into(),
            mean_pct_r: mean,
            std_pct_r: 0.1,
            paper_mean_pct_r: paper,
            paper_std_pct_r: paper,
            goal_pct_r: None,
            trials: 4,
            median_pct_r: mean,
            max_pct_r: mean,
            blocked: 0,
            collided: 0,
            terminations: Default::default(),
            source: "s".into(),
            note: None,
        }
    }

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
            convergence: None,
            figures: Vec::new(),
        };
        let md = deformable_markdown(&d);
        assert!(md.contains("E = 30 kPa, Poisson ratio 0.4"), "{md}");
        assert!(md.contains("trials run 3 at a time"), "{md}");
    }

    #[test]
    fn bar_is_the_goal_or_paper_mean_plus_half() {
        assert_eq!(within_bar(&row(0.69, Some(0.2))), Some(true));
        assert_eq!(within_bar(&row(0.71, Some(0.2))), Some(false));
        assert_eq!(within_bar(&row(0.31, None)), None);
        let t = markdown_table(&[row(0.71, Some(0.2))]);
        assert!(t.contains("no: 0.01 over"), "{t}");
        let goal = Row {
            goal_pct_r: Some(0.3),
            ..row(0.31, Some(0.9))
        };
        assert_eq!(within_bar(&goal), Some(false));
    }
}
