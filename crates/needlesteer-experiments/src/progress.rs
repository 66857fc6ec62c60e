//! Progress of long runs: the library reports, the caller shows (a progress bar on a
//! terminal, a log line, or nothing).

/// Receives the progress of a long run. Called from worker threads, so it is `Sync`.
pub trait Progress: Sync {
    /// A stage begins: `label`, with `total` units of `unit` to do.
    fn begin(&self, _label: &str, _total: usize, _unit: &str) {}
    /// `done` units of the current stage are done (absolute).
    fn set(&self, _done: usize) {}
    /// One more unit of the current stage is done.
    fn tick(&self) {}
    /// The current stage has ended; `summary` says what it did.
    fn end(&self, _summary: &str) {}
}

/// Shows nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;
impl Progress for Silent {}
