//! The controllers a researcher would pick instead of ours, on the same trials:
//! sliding mode ([`SlidingMode`](needlesteer_control::SlidingMode), Rucker et al. 2013), duty cycling with replanning
//! ([`DutyCycling`](needlesteer_control::DutyCycling), Minhas et al. 2007; Engh et al. 2010), and the helical MPC in three
//! settings (the paper's discrete selection, the default, and with the estimator and
//! lag compensation).
//!
//! Every controller runs under the same actuation limits (the scenario's `φ_max`,
//! refresh, twist only while inserting), on the same targets with the same per-trial
//! seeds (so the same image noise), through the one trial runner, in every plant:
//!
//! - **rigid conditions** (lengths in `r`, errors in % r): region R unperturbed, each
//!   perturbation of Table II (its scenario file, on an `n × n` grid), and the bounded
//!   workspace with the 10-sphere obstacle suite (targets inside an obstacle skipped).
//!   The baselines do not know the workspace; their collisions are measured and
//!   reported;
//! - **deformable conditions** (errors in mm): the FEM scenes `fig8`, `fig1`,
//!   `fig8-imaging`, `fig8-ultrasound` and `fig8-torsion` on the sweep mesh
//!   ([`needlesteer_fem::mesh::SWEEP_CELLS`] hexes per side: the comparison runs five
//!   controllers on each), one trial each.
//!
//! Metrics per row: mean, standard deviation (population), median and 95th percentile
//! (nearest rank) of the final error; success rate (error ≤ 2 % r, 1 mm at
//! r = 5 cm); inserted length over the straight-line distance from the start to the
//! target; total base rotation `Σ |φ| d` (rad, mean per trial); collisions (rigid: the
//! path left the workspace or entered an obstacle; FEM: the tip left the tissue); the
//! controller's wall time per step (median and max over every step of the row, µs,
//! measured while the row's trials run in parallel, so on a loaded machine).

mod condition;
mod controller;
mod options;
mod render;
mod run;
mod summary;
mod write;

pub use condition::Condition;
pub use controller::ControllerKind;
pub use options::{BaselineOptions, MAX_GRID};
pub use render::{csv, markdown};
pub use run::{run, trial_count};
pub use summary::{BaselineRow, BaselineTable, SUCCESS_FRACTION_R};
pub use write::{write, FILES};
