//! A user's interrupt (Ctrl-C): one process-wide flag, raised by the command line's
//! signal handler, that long runs check between units of work.
//!
//! * A sweep stops starting trials and fails with [`ExperimentError::Interrupted`], so
//!   no result file is written for it (writers write a `.partial` file and rename it
//!   only when complete); experiments already finished keep their files.
//! * A deformable-tissue trial stops at its next time step with the termination
//!   `interrupted`, which its output says.
//!
//! Signals are process-wide, so the flag is too; nothing else in the library is global.

use crate::ExperimentError;
use std::sync::atomic::{AtomicBool, Ordering};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Raises the flag (from a signal handler: lock-free, no allocation).
pub fn request() {
    INTERRUPTED.store(true, Ordering::SeqCst);
}

/// Whether an interrupt was requested.
pub fn requested() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Lowers the flag: for a host that keeps running after an interrupted call (the Python
/// bindings, after raising `KeyboardInterrupt`).
pub fn clear() {
    INTERRUPTED.store(false, Ordering::SeqCst);
}

/// `Err(ExperimentError::Interrupted)` once an interrupt was requested.
pub fn check() -> Result<(), ExperimentError> {
    if requested() {
        Err(ExperimentError::Interrupted)
    } else {
        Ok(())
    }
}
