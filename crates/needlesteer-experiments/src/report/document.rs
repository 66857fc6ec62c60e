//! The text of `REPORT.md`: the stamp, the rigid-tissue tables and figures, then the
//! deformable-tissue and baseline sections.

use super::table::{bar, markdown_table, within_bar, PAPER_MARGIN_PCT_R};
use crate::paper::Row;
use crate::stamp::{self, Stamp};
use needlesteer_control::ControllerConfig;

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
    /// The deformable-tissue section (see [`crate::report::deformable_markdown`]), if run.
    pub deformable: Option<String>,
    /// The baseline comparison section ([`crate::baselines::markdown`] with its
    /// figures), if run.
    pub baselines: Option<String>,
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
    s.push_str(&format!(
        "Units: lengths in units of the curvature radius r; errors are final tip-target \
         distances in % r over region R (x = 0, y in [-3r, 3r], z in [1.5r, 6r]). The \
         controller is needlesteer's default ({}) unless \
         a row says otherwise; rows marked extension go beyond the paper and are judged \
         against their own goal (Bar); the paper's rows against the paper's mean + {} % r; \
         the row \
         \"Reference, discrete selection\" is the paper's discrete selection. Where Table \
         II and the text disagree (docs/paper-errata.md), Table II's values are used; \
         each row's parameters say which.\n\n",
        controller_text(&ControllerConfig::default()),
        number(PAPER_MARGIN_PCT_R),
    ));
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

/// `v` with at most three decimals and no trailing zeros (`10`, `0.2`).
fn number(v: f64) -> String {
    let t = format!("{v:.3}");
    t.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The controller `c` in words, lengths in units of its radius.
fn controller_text(c: &ControllerConfig) -> String {
    use needlesteer_control::StepPolicy;
    let r = c.radius;
    let pi = std::f64::consts::PI;
    let on = |b: bool| if b { "on" } else { "off" };
    let steps = match c.step_policy {
        StepPolicy::ClampToClosest => "steps clamped to the predicted closest point",
        StepPolicy::FullRefresh => "steps of the full refresh distance",
    };
    format!(
        "{} helices, phi_max = {} pi rad/r, refresh {} % r, epsilon {} % r, maneuver {}, \
         continuous twist refinement {}, {steps}, and the stall rule: a trial with no new \
         closest approach by epsilon within {} pi r switches to short-horizon recovery, and \
         stops (stalled) after a second such window, so no trial runs to a limit",
        c.helices,
        number(c.max_twist * r / pi),
        number(100.0 * c.refresh / r),
        number(100.0 * c.epsilon / r),
        on(c.maneuver),
        on(c.refine),
        number(c.stall_length / (pi * r)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The report's words for the default controller are computed from it.
    #[test]
    fn the_default_controller_in_words() {
        let t = controller_text(&ControllerConfig::default());
        assert!(
            t.starts_with("100 helices, phi_max = 10 pi rad/r, refresh 2 % r, epsilon 0.2 % r, maneuver on, continuous twist refinement on, steps clamped"),
            "{t}"
        );
        assert!(t.contains("within 2 pi r"), "{t}");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(10.0), "10");
    }
}
