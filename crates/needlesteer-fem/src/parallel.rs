//! Whether a step's work runs on two threads.
//!
//! A time step splits three kinds of work into two fixed halves: the element pass
//! ([`crate::Tissue::step`]), the matrix-free products with the step's matrix, and the
//! triangular solves with the preconditioner's factor on the two subtrees below its top
//! separator. Each half sums into buffers of its own, and the halves are added in a
//! fixed order, so the result is the same, bit for bit, whether the two halves run one
//! after the other or at once.
//!
//! Running them at once pays only when each half is long against the cost of handing it
//! to the other thread, and handing a half to a sleeping worker costs tens of
//! microseconds or more. A tissue therefore splits its step across two threads only
//! from [`PARALLEL_MIN_TETS`] elements on, and runs it on the calling thread below. A
//! two-thread step called from outside the pool runs inside it (one hand-over per step
//! instead of one per join), with the other worker kept awake and taking the halves for
//! the step's duration (the private `in_pool_kept_awake`);
//! [`crate::Tissue::set_parallel_step`] (or [`StepThreads`], a scene's
//! `[tissue] step_threads`) chooses either way for a given tissue, on a machine where
//! the balance differs. A sweep of many trials keeps both cores busy with
//! trials of its own (the experiments' `rayon` iterators), whatever a step does.

use std::sync::atomic::{AtomicBool, Ordering};

/// The fewest elements for which a tissue runs the halves of its step on two threads
/// (when the rayon pool has them): the 8-cell mesh's 3072. `needlesteer bench --suite
/// tissue --cells N` with `[tissue] step_threads` one and two measures the balance on a
/// given machine; on 6 cells one thread is faster, on 8 to 16 cells two.
pub const PARALLEL_MIN_TETS: usize = 3_072;

/// Whether a tissue of `tets` elements runs its step on two threads
/// ([`PARALLEL_MIN_TETS`]).
pub fn step_is_parallel(tets: usize) -> bool {
    tets >= PARALLEL_MIN_TETS
}

/// How many threads a tissue's step runs on: the scene files' `[tissue] step_threads`
/// (`"auto"`, `"one"` or `"two"`). The results are the same, bit for bit, either way;
/// only the wall time differs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Deserialize, serde::Serialize),
    serde(rename_all = "kebab-case")
)]
pub enum StepThreads {
    /// Two threads from [`PARALLEL_MIN_TETS`] elements on, one below
    /// ([`step_is_parallel`]).
    #[default]
    Auto,
    /// One thread: the halves one after the other.
    One,
    /// Two threads (when the rayon pool has them) whatever the mesh size.
    Two,
}

impl StepThreads {
    /// Whether a tissue of `tets` elements runs the halves of its step at once.
    pub fn parallel(self, tets: usize) -> bool {
        match self {
            StepThreads::Auto => step_is_parallel(tets),
            StepThreads::One => false,
            StepThreads::Two => true,
        }
    }
}

/// `f()` run inside the rayon pool (called from outside it), with the pool's other
/// worker kept busy taking the halves of `f`'s joins until `f` returns or unwinds.
///
/// Without it the other worker goes to sleep between a step's joins (about ten per
/// step) and has to be woken for each half. The job that keeps it awake ([`keep_awake`])
/// never runs on `f`'s own thread while `f` needs that thread: it is spawned first, so it
/// is the first job another worker steals, `f`'s thread pops only the halves it pushed
/// after it, and if no other worker has taken it by the time `f` is done (a pool of one
/// thread), the scope runs it then, and it returns at once.
pub(crate) fn in_pool_kept_awake<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    let done = AtomicBool::new(false);
    rayon::scope(|s| {
        s.spawn(|_| keep_awake(&done));
        // Set however `f` ends: if it unwinds, the scope waits for the keeper before
        // passing the panic on.
        let _done = SetOnDrop(&done);
        f()
    })
}

/// Sets its flag when dropped.
struct SetOnDrop<'a>(&'a AtomicBool);

impl Drop for SetOnDrop<'_> {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Release);
    }
}

/// Runs the rayon pool's pending work on this thread, spinning between, until `done`.
fn keep_awake(done: &AtomicBool) {
    while !done.load(Ordering::Acquire) {
        if rayon::yield_now() != Some(rayon::Yield::Executed) {
            std::hint::spin_loop();
        }
    }
}

/// `(a(), b())`: at once through [`rayon::join`] when `parallel`, else `a` then `b` on
/// the calling thread.
pub(crate) fn join<A, B, RA, RB>(parallel: bool, a: A, b: B) -> (RA, RB)
where
    A: FnOnce() -> RA + Send,
    B: FnOnce() -> RB + Send,
    RA: Send,
    RB: Send,
{
    if parallel {
        rayon::join(a, b)
    } else {
        (a(), b())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A panic inside the pool ends the job that keeps the other worker awake, and is
    /// passed on to the caller instead of leaving the scope waiting for that job.
    #[test]
    fn a_panic_kept_awake_is_passed_on_not_hung() {
        let (send, receive) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let caught = std::panic::catch_unwind(|| {
                in_pool_kept_awake(|| {
                    let (a, b) = join(true, || 1, || 2);
                    if a + b == 3 {
                        panic!("inside the pool");
                    }
                })
            });
            send.send(caught.is_err()).unwrap();
        });
        let panicked = receive
            .recv_timeout(std::time::Duration::from_secs(60))
            .expect("the panic came back within 60 s");
        assert!(panicked);
        assert_eq!(in_pool_kept_awake(|| join(true, || 4, || 5)), (4, 5));
    }

    /// Both forms return the two results in order; the threshold splits the meshes
    /// measured: 6 cells run on one thread, 8, 12 and 16 cells on two.
    #[test]
    fn join_returns_both_results_and_the_threshold_splits_the_meshes() {
        for parallel in [false, true] {
            assert_eq!(join(parallel, || 1, || "two"), (1, "two"));
        }
        let tets = |cells: usize| 6 * cells.pow(3);
        assert!(!step_is_parallel(tets(6)));
        assert!(step_is_parallel(tets(8)));
        assert!(step_is_parallel(tets(12)));
        assert!(step_is_parallel(tets(16)));
        for cells in [6, 8, 12, 16] {
            assert_eq!(
                StepThreads::Auto.parallel(tets(cells)),
                step_is_parallel(tets(cells))
            );
            assert!(!StepThreads::One.parallel(tets(cells)));
            assert!(StepThreads::Two.parallel(tets(cells)));
        }
    }
}
