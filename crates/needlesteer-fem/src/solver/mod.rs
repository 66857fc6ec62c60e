//! The sparse solver of the tissue step.
//!
//! The system matrix `A` of a step is symmetric positive definite over the free degrees
//! of freedom; its lower triangle is stored in compressed sparse columns (CSC). The
//! pattern holds every entry that an element couples (in the fixed order of
//! [`visit_entries`]), the whole diagonal, and the entries of node pairs that only
//! external terms couple. Assembly adds into the CSC values through precomputed *slots*
//! (an entry's position in the values), so a step never searches the pattern
//! ([`pattern`]). When an external term couples a node pair for the first time, the
//! pattern grows in place: the new entries are merged into their columns and every slot
//! moves along.
//!
//! The fill-reducing order is a nested dissection of the nodes
//! ([`crate::mesh::nested_dissection`]), each node's free DOFs kept together. faer
//! analyses the pattern once (supernodal symbolic Cholesky) and computes the numeric
//! factor `A ≈ L Lᵀ` in single precision, on the rayon pool's threads when the step is
//! parallel ([`factor`]). The factor serves the next solves as the preconditioner of
//! conjugate gradients in double precision ([`pcg`]; to a relative residual of
//! `PCG_TOLERANCE` = 10⁻¹⁰ in a static solve, of `STEP_PCG_TOLERANCE` = 10⁻⁵ in a time
//! step) until the renewal rule holds it due ([`renewal`]: the last solve cost more
//! iterations than the factor's mean per solve so far, its factorization's estimated
//! cost included), until it is 100 solves old, or until conjugate gradients do not
//! converge within 6 iterations on it; then it is computed anew ([`solve`]). The factor
//! of a smaller pattern stays the preconditioner after a growth (it is a factor of the
//! same order and size); the grown pattern is analysed when the factor is next computed.
//!
//! Between factorizations the preconditioner follows the matrix's moving spring (the
//! needle's tip contact) exactly, by a Woodbury update between faer's forward and
//! backward solves ([`rank_update`]). A solve sees the matrix as an `Operator`: its
//! products, its values when a factorization needs them, and its moving spring. A time
//! step's matrix is applied element by element (matrix-free) and assembled only when a
//! factorization needs its values ([`system`]).
//!
//! What the solves took is counted in [`SolveStats`] ([`stats`]).

pub(crate) mod factor;
pub(crate) mod pattern;
pub(crate) mod pcg;
pub(crate) mod rank_update;
pub(crate) mod renewal;
pub(crate) mod solve;
pub(crate) mod stats;
pub(crate) mod system;

pub(crate) use pattern::{visit_entries, Pattern};
pub(crate) use solve::{Operator, Solver, PCG_TOLERANCE, STEP_PCG_TOLERANCE};
pub use stats::SolveStats;
pub(crate) use system::{element_values, ElementSlots, RotatedElement, StepSystem};
