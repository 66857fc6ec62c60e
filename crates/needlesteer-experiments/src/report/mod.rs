//! Markdown tables beside the paper's values, and the reproduction report.

mod deformable;
mod document;
mod table;

pub use deformable::{deformable_markdown, DeformableReport, SceneNote, SensingScenes, TrialPair};
pub use document::{report_markdown, ReportInput};
pub use table::{bar, markdown_table, within_bar, PAPER_MARGIN_PCT_R};
