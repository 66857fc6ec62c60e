//! The Markdown table of a study's rows beside the paper's values, and each row's
//! acceptance bar.

use crate::paper::Row;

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
