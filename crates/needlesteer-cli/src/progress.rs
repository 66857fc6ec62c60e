//! Progress bars on a terminal (stderr; indicatif hides them when stderr is not one).

use indicatif::{ProgressBar, ProgressStyle};
use needlesteer_experiments::Progress;
use std::sync::Mutex;

/// A progress bar counting `unit`, labelled `label`.
pub fn bar(total: usize, label: &str, unit: &str) -> ProgressBar {
    let pb = ProgressBar::new(total as u64);
    if let Ok(style) = ProgressStyle::with_template(&format!(
        "{{prefix:>10}} [{{bar:40}}] {{pos}}/{{len}} {unit}, {{elapsed}} elapsed, ETA {{eta}}"
    )) {
        pb.set_style(style.progress_chars("=> "));
    }
    pb.set_prefix(label.to_string());
    pb
}

/// Shows the library's progress as one bar per stage, and each stage's summary on
/// stderr.
#[derive(Default)]
pub struct Bars {
    current: Mutex<Option<ProgressBar>>,
}

impl Bars {
    fn with(&self, f: impl FnOnce(&ProgressBar)) {
        if let Ok(guard) = self.current.lock() {
            if let Some(pb) = guard.as_ref() {
                f(pb);
            }
        }
    }
}

impl Progress for Bars {
    fn begin(&self, label: &str, total: usize, unit: &str) {
        if let Ok(mut guard) = self.current.lock() {
            *guard = Some(bar(total, label, unit));
        }
    }
    fn set(&self, done: usize) {
        self.with(|pb| pb.set_position(done as u64));
    }
    fn tick(&self) {
        self.with(|pb| pb.inc(1));
    }
    fn end(&self, summary: &str) {
        if let Ok(mut guard) = self.current.lock() {
            if let Some(pb) = guard.take() {
                pb.finish_and_clear();
            }
        }
        if !summary.is_empty() {
            eprintln!("{summary}");
        }
    }
}
