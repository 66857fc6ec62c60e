//! Reading closed triangle meshes from STL (binary or ASCII) and OBJ files into a
//! [`MeshSolid`].
//!
//! **Units and frame.** The coordinates are kept as the file has them, in the controller's
//! length unit and world frame: a segmentation exported in RAS millimetres gives a mesh in
//! millimetres, to be used with a controller whose radius `r` is in millimetres. Nothing
//! is rescaled or moved.
//!
//! STL stores a soup of triangles, so identical vertices are welded (exactly equal
//! coordinates, `-0` equal to `0`) before the mesh's edges are checked; OBJ faces are
//! triangulated, and all of a file's objects form one mesh. A file that is missing gives
//! [`ExperimentError::Io`]; truncated or corrupt, [`ExperimentError::MeshRead`]; a mesh
//! that is open or not consistently oriented (with the first bad edge's two vertex
//! indices, after welding), has a NaN or infinite vertex, or more than
//! [`MAX_TRIANGLES`] triangles, [`ExperimentError::MeshInvalid`]. Every error names the
//! file.

use crate::ExperimentError;
use nalgebra::Point3;
use needlesteer_control::workspace::{MeshSolid, MAX_TRIANGLES};
use needlesteer_control::ControlError;
use std::collections::HashMap;
use std::fs::File;
use std::io::BufReader;
use std::path::Path;

/// Reads a mesh by its file extension: `.stl` or `.obj` (any case).
pub fn read_mesh(path: &Path) -> Result<MeshSolid, ExperimentError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("stl") => read_stl(path),
        Some("obj") => read_obj(path),
        _ => Err(ExperimentError::MeshRead {
            path: path.display().to_string(),
            message: "unknown mesh format: expected a .stl or .obj file".into(),
        }),
    }
}

/// Reads a binary or ASCII STL file, welding identical vertices.
pub fn read_stl(path: &Path) -> Result<MeshSolid, ExperimentError> {
    let name = path.display().to_string();
    let mut file = BufReader::new(open(path)?);
    let read_error = |e: std::io::Error| ExperimentError::MeshRead {
        path: name.clone(),
        message: format!("not a readable STL file ({e})"),
    };
    let reader = stl_io::create_stl_reader(&mut file).map_err(read_error)?;
    // A binary file's header states its triangle count: refuse a huge one unread.
    let (stated, _) = reader.size_hint();
    if stated > MAX_TRIANGLES {
        return Err(too_many(&name, stated));
    }
    let mut corners = Vec::new();
    for t in reader {
        let t = t.map_err(read_error)?;
        if corners.len() / 3 >= MAX_TRIANGLES {
            return Err(too_many(&name, corners.len() / 3 + 1));
        }
        corners.extend(t.vertices.iter().map(|v| v.0.map(f64::from)));
    }
    let (vertices, indices) = weld(corners.iter().copied());
    build(&name, vertices, indices)
}

/// Reads an OBJ file (faces triangulated, all objects as one mesh), welding identical
/// vertices across objects.
pub fn read_obj(path: &Path) -> Result<MeshSolid, ExperimentError> {
    let name = path.display().to_string();
    let mut file = BufReader::new(open(path)?);
    let options = tobj::LoadOptions {
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let no_materials = |_: &Path| Err(tobj::LoadError::OpenFileFailed);
    let (models, _) = tobj::load_obj_buf(&mut file, &options, no_materials).map_err(|e| {
        ExperimentError::MeshRead {
            path: name.clone(),
            message: format!("not a readable OBJ file ({e})"),
        }
    })?;
    let triangles: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();
    if triangles > MAX_TRIANGLES {
        return Err(too_many(&name, triangles));
    }
    let corners = models.iter().flat_map(|m| {
        let p = &m.mesh.positions;
        m.mesh.indices.iter().map(move |&i| {
            let k = 3 * i as usize;
            [p[k], p[k + 1], p[k + 2]].map(f64::from)
        })
    });
    let (vertices, indices) = weld(corners);
    build(&name, vertices, indices)
}

/// Welds a triangle soup (three corners per triangle) into vertices and triangles:
/// corners with exactly equal coordinates (`-0` equal to `0`) become one vertex, numbered
/// in order of first appearance.
pub fn weld(corners: impl Iterator<Item = [f64; 3]>) -> (Vec<Point3<f64>>, Vec<[u32; 3]>) {
    let mut index: HashMap<[u64; 3], u32> = HashMap::new();
    let mut vertices = Vec::new();
    let mut ids = Vec::new();
    for c in corners {
        // `+ 0.0` turns -0 into +0, so the two weld.
        let key = c.map(|x| (x + 0.0).to_bits());
        let id = *index.entry(key).or_insert_with(|| {
            vertices.push(Point3::from(c));
            vertices.len() as u32 - 1
        });
        ids.push(id);
    }
    let triangles = ids.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
    (vertices, triangles)
}

fn open(path: &Path) -> Result<File, ExperimentError> {
    File::open(path).map_err(|source| ExperimentError::Io {
        path: path.display().to_string(),
        source,
    })
}

fn too_many(name: &str, triangles: usize) -> ExperimentError {
    ExperimentError::MeshInvalid {
        path: name.to_string(),
        source: ControlError::OutOfRange {
            name: "mesh triangle count",
            value: triangles as f64,
            limit: "MAX_TRIANGLES = 2000000",
        },
    }
}

fn build(
    name: &str,
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
) -> Result<MeshSolid, ExperimentError> {
    MeshSolid::new(vertices, triangles).map_err(|source| ExperimentError::MeshInvalid {
        path: name.to_string(),
        source,
    })
}
