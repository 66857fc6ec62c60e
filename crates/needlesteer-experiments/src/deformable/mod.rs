//! The deformable-tissue experiments of Section VII: closed-loop control versus
//! open-loop execution in the FEM tissue (Figures 1, 8 and 9).
//!
//! **Units.** The scene files give lengths in cm, forces in N and times in s; inside,
//! everything is SI (m), including the controller, which runs with `r` in metres
//! (`ControllerConfig::for_radius(0.05)`: refresh `0.02 r` = 1 mm of insertion).
//!
//! **Closed loop.** At every refresh the imaging system reports the needle tip pose
//! (position, heading = tip frame `z`, bevel = tip frame `y`) and the current world
//! position of the target, a material point embedded in the tissue. The controller
//! (Section IV, workspace = the tissue cube) returns a twist rate and an insertion
//! length; the robot feeds the needle at the insertion speed, twisting at that rate,
//! until the next refresh.
//!
//! **Open loop.** The controller is run once on the rigid kinematic model (radius
//! `r`, no perturbations) from the initial tip state to the initial target, and the
//! commands it executed are recorded. They are then replayed in the FEM tissue with no
//! feedback (a [`needlesteer_sim::Replay`] policy).
//!
//! The final error is the distance from the needle tip to the target's current
//! position when the controller terminates (closed loop) or the schedule ends (open
//! loop), in mm.

mod convergence;
mod fig9;
pub(crate) mod observer;
mod plan;
mod scene;
pub(crate) mod section;
mod trial;

pub use convergence::{
    convergence_markdown, mesh_convergence, observed_order, table as convergence_table,
    Convergence, ConvergenceSetup, MeshRuns, Metric, CONVERGENCE_CELLS, MAX_CLOSED_TARGETS,
};
pub use fig9::{fig9, fig9_targets, Fig9Row};
pub use observer::{boundary_grid, Frame, Observer, Quiet, TissueTraceRow, VtkFrames};
pub use plan::{plan_rigid, rigid_trial, Plan};
pub use scene::{
    cube_workspace, Mode, Scene, ENTRY_FACE_SLACK, FIG1, FIG8, MAX_CELLS, MAX_STEPS,
    NEARBY_TARGET_SHIFTS,
};
pub use section::{reproduce_section, write_fig9, write_trial, Fig9Summary};
pub use trial::{run_policy_fem, run_trial_fem, TrialOutcome};
