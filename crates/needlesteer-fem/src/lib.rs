//! # needlesteer-fem
//!
//! The deformable-tissue simulator of Section VII: a tetrahedral mesh
//! with corotational linear elasticity, consistent mass, Rayleigh damping and linearized
//! backward-Euler time integration ([`tissue`]), solved by conjugate gradients
//! preconditioned with faer's sparse Cholesky factor of a recent step (symbolic analysis
//! once, redone only after the needle coupled new nodes; a single-precision numeric
//! factorization, stored in half precision for the solves, renewed once the solves on it
//! cost more than their mean, its own cost included, and updated between factorizations
//! for the needle's moving tip contact).
//!
//! **Units: SI** (metres, kilograms, seconds, pascals, newtons), unlike the rest of
//! needlesteer. The default scene is the paper's: a 10 cm cube `[0, 0.1]³ m`, `y` up,
//! bottom face `y = 0` fixed, prostate-like material (`E = 60 kPa`), on the default mesh
//! of 12 × 12 × 12 hexes of 0.83 cm each split into 6 tetrahedra (2197 nodes, 10 368
//! tets; [`mesh::DEFAULT_CELLS`]); studies of many trials use the 729-node sweep mesh
//! ([`mesh::SWEEP_CELLS`]).
//!
//! The needle ([`insertion`]) is a flexible bevel-tip needle that follows the path it
//! cuts: a polyline of material points [`embedding`] in the tissue, whose bending
//! energy enters the tissue's implicit step ([`External`] terms, [`coupling`]), so
//! needle and tissue are solved together. The tip cuts only above the cutting force,
//! the bevel bends the cut, friction acts along the shaft. [`calibration`] measures the turning radius.
//! [`spread`] gives a load a physical support (a ball of tissue instead of a point).
//! [`sensing`] is what the imaging system sees of the tip (the roll dead-reckoned when
//! it is not imaged), [`torsion`] the shaft's twist between base and tip.
//! [`plant`] drives the insertion as a `needlesteer_sim::Plant`, so the same trial
//! runner closes the loop in rigid and in deformable tissue. The experiments (Figures
//! 1, 8 and 9) are in `needlesteer-experiments::deformable`.
#![warn(missing_docs)]

pub mod calibration;
pub mod coupling;
pub mod element;
pub mod embedding;
pub mod error;
mod half;
pub mod insertion;
mod lanes;
pub mod line;
pub mod material;
pub mod mesh;
pub mod needle;
pub mod parallel;
pub mod plant;
mod rank_update;
mod renewal;
pub mod sensing;
mod solver;
pub mod spread;
mod subtree_solve;
mod system;
pub mod tissue;
pub mod torsion;
pub mod vtk;

pub use coupling::{External, MovingSpring};
pub use element::Tet;
pub use embedding::Embedded;
pub use error::FemError;
pub use insertion::{Insertion, NeedleParams, TipPose};
pub use material::Material;
pub use mesh::Mesh;
pub use parallel::StepThreads;
pub use plant::{Drive, FemPlant};
pub use sensing::RollReckoner;
pub use solver::SolveStats;
pub use spread::Spread;
pub use tissue::{StepTimings, Tissue};
pub use torsion::{Shaft, Torsion};
