//! A patient's anatomy: triangle meshes of organs, bones and vessels read from STL and
//! OBJ files, as obstacles or as the region the needle must stay in.
//!
//! * [`mesh_file`]: the STL and OBJ readers.

pub mod mesh_file;

pub use mesh_file::{read_mesh, read_obj, read_stl, weld};
