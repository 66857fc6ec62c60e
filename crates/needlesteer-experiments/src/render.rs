//! The one renderer of results: every experiment's typed result becomes Markdown, and
//! CSV where it has a table of its own. Computing never formats; this module never
//! computes.

use crate::baselines::{self, BaselineTable};
use crate::deformable::{convergence_markdown, Convergence, Fig9Summary};
use crate::paper::{Finished, Row};
use crate::report::markdown_table;
use crate::ExperimentError;

/// A result that can be presented.
pub trait Render {
    /// The result as Markdown.
    fn markdown(&self) -> String;
    /// The result as CSV, if it has a table of its own (`None`: its CSV files are
    /// written beside its figures, one per scenario).
    fn csv(&self) -> Result<Option<String>, ExperimentError> {
        Ok(None)
    }
}

impl Render for BaselineTable {
    fn markdown(&self) -> String {
        baselines::markdown(self)
    }
    fn csv(&self) -> Result<Option<String>, ExperimentError> {
        baselines::csv(self).map(Some)
    }
}

impl Render for Convergence {
    fn markdown(&self) -> String {
        convergence_markdown(self)
    }
}

impl Render for Fig9Summary {
    fn markdown(&self) -> String {
        format!("{self}\n")
    }
}

impl Render for [Row] {
    fn markdown(&self) -> String {
        markdown_table(self)
    }
}

impl Render for Finished {
    /// The table of its rows; nothing for a figure without rows.
    fn markdown(&self) -> String {
        if self.rows.is_empty() {
            String::new()
        } else {
            self.rows.markdown()
        }
    }
}
