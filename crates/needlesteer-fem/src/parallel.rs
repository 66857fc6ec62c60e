//! Whether a step's work runs on the rayon pool's threads.
//!
//! A time step splits two kinds of work into two fixed halves: the element pass
//! ([`crate::Tissue::step`]) and the matrix-free products with the step's matrix. Each
//! half sums into buffers of its own, and the halves are added in a fixed order, so
//! their result is the same, bit for bit, whether the halves run one after the other or
//! at once. The factorization of the preconditioner is faer's, on the pool's threads
//! (`Par::rayon`) when the step is parallel: its rounding may differ with the thread
//! count, within single precision, and the conjugate gradients that it preconditions
//! reach the same tolerance either way (the determinism contract of ARCHITECTURE.md).
//!
//! Handing a half to another thread costs microseconds, so a tissue runs its step on
//! the pool's threads only from [`PARALLEL_MIN_TETS`] elements on, and on the calling
//! thread below; a parallel step called from outside the pool runs inside it (one
//! hand-over per step instead of one per join). [`crate::Tissue::set_parallel_step`]
//! (or [`StepThreads`], a scene's `[tissue] step_threads`) chooses either way for a
//! given tissue. A sweep of many trials keeps the cores busy with trials of its own (the
//! experiments' `rayon` iterators), whatever a step does.

/// The fewest elements for which a tissue runs its step on the rayon pool's threads:
/// the 8-cell mesh's 3072 (`needlesteer bench --suite tissue --cells N` with
/// `step_threads` one and two measures the balance on a given machine).
pub const PARALLEL_MIN_TETS: usize = 3_072;

/// Whether a tissue of `tets` elements runs its step on the pool's threads
/// ([`PARALLEL_MIN_TETS`]).
pub fn step_is_parallel(tets: usize) -> bool {
    tets >= PARALLEL_MIN_TETS
}

/// How many threads a tissue's step runs on: the scene files' `[tissue] step_threads`
/// (`"auto"`, `"one"` or `"two"`). The element pass and the products give the same bits
/// either way; faer's factorization of the preconditioner may round differently, so
/// results agree within the solver's tolerance, not bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Deserialize, serde::Serialize),
    serde(rename_all = "kebab-case")
)]
pub enum StepThreads {
    /// The pool's threads from [`PARALLEL_MIN_TETS`] elements on, one below
    /// ([`step_is_parallel`]).
    #[default]
    Auto,
    /// One thread: the halves one after the other.
    One,
    /// The rayon pool's threads whatever the mesh size.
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

/// `f()` run inside the rayon pool when called from outside it, so that its joins hand
/// their halves to the pool's other threads directly.
pub(crate) fn in_pool<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    rayon::scope(|_| f())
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

    /// A panic inside the pool is passed on to the caller.
    #[test]
    fn a_panic_in_the_pool_is_passed_on() {
        let caught = std::panic::catch_unwind(|| {
            in_pool(|| {
                let (a, b) = join(true, || 1, || 2);
                if a + b == 3 {
                    panic!("inside the pool");
                }
            })
        });
        assert!(caught.is_err());
        assert_eq!(in_pool(|| join(true, || 4, || 5)), (4, 5));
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
