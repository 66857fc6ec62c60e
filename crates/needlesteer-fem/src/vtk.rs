//! Legacy ASCII VTK output (opens in ParaView): the tissue mesh with its displacement,
//! and polylines (a needle, a predicted path) and points (a target). Coordinates in
//! metres, as everywhere in this crate.

use crate::Tissue;
use nalgebra::Point3;
use std::fmt::Write as _;
use std::path::Path;

/// The VTK text of the tissue's current configuration: an unstructured grid of
/// tetrahedra (cell type 10) with the point data `displacement` (m).
pub fn tissue_vtk(t: &Tissue) -> String {
    let mut s = String::new();
    let (mesh, x) = (t.mesh(), t.positions());
    let n = x.len();
    let _ = writeln!(
        s,
        "# vtk DataFile Version 3.0\nneedlesteer tissue\nASCII\nDATASET UNSTRUCTURED_GRID"
    );
    let _ = writeln!(s, "POINTS {n} double");
    for p in x {
        let _ = writeln!(s, "{} {} {}", p.x, p.y, p.z);
    }
    let m = mesh.tets.len();
    let _ = writeln!(s, "CELLS {m} {}", 5 * m);
    for c in &mesh.tets {
        let _ = writeln!(s, "4 {} {} {} {}", c[0], c[1], c[2], c[3]);
    }
    let _ = writeln!(s, "CELL_TYPES {m}");
    for _ in 0..m {
        let _ = writeln!(s, "10");
    }
    let _ = writeln!(s, "POINT_DATA {n}\nVECTORS displacement double");
    for (p, x) in mesh.nodes.iter().zip(x) {
        let d = x - p;
        let _ = writeln!(s, "{} {} {}", d.x, d.y, d.z);
    }
    s
}

/// The VTK text of polylines (each a sequence of points) and isolated points, as
/// polydata.
pub fn polydata_vtk(lines: &[Vec<Point3<f64>>], points: &[Point3<f64>]) -> String {
    let mut s = String::new();
    let total: usize = lines.iter().map(Vec::len).sum::<usize>() + points.len();
    let _ = writeln!(
        s,
        "# vtk DataFile Version 3.0\nneedlesteer curves\nASCII\nDATASET POLYDATA"
    );
    let _ = writeln!(s, "POINTS {total} double");
    for p in lines.iter().flatten().chain(points) {
        let _ = writeln!(s, "{} {} {}", p.x, p.y, p.z);
    }
    let mut offset = 0;
    if !lines.is_empty() {
        let size: usize = lines.iter().map(|l| l.len() + 1).sum();
        let _ = writeln!(s, "LINES {} {size}", lines.len());
        for l in lines {
            let ids: Vec<String> = (offset..offset + l.len()).map(|i| i.to_string()).collect();
            let _ = writeln!(s, "{} {}", l.len(), ids.join(" "));
            offset += l.len();
        }
    }
    if !points.is_empty() {
        let _ = writeln!(s, "VERTICES {} {}", points.len(), 2 * points.len());
        for i in 0..points.len() {
            let _ = writeln!(s, "1 {}", offset + i);
        }
    }
    s
}

/// Writes `text` to `path` atomically (a `.partial` file renamed when complete).
pub fn write(path: &Path, text: &str) -> std::io::Result<()> {
    let tmp = path.with_extension("vtk.partial");
    std::fs::write(&tmp, text)?;
    std::fs::rename(&tmp, path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Material, Tissue};

    #[test]
    fn tissue_file_has_consistent_counts() {
        let t = Tissue::paper_cube(2, Material::default()).unwrap();
        let s = tissue_vtk(&t);
        let lines: Vec<&str> = s.lines().collect();
        assert!(lines.contains(&"POINTS 27 double"));
        assert!(lines.contains(&"CELLS 48 240"));
        assert!(lines.contains(&"CELL_TYPES 48"));
        assert_eq!(lines.iter().filter(|l| **l == "10").count(), 48);
        // Every cell line names four valid point indices.
        let start = lines.iter().position(|l| l.starts_with("CELLS")).unwrap() + 1;
        for l in &lines[start..start + 48] {
            let v: Vec<usize> = l.split(' ').map(|x| x.parse().unwrap()).collect();
            assert_eq!(v[0], 4);
            assert!(v[1..].iter().all(|i| *i < 27));
        }
    }

    #[test]
    fn polydata_indices() {
        let a = vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0)];
        let b = vec![Point3::new(0.0, 1.0, 0.0); 3];
        let s = polydata_vtk(&[a, b], &[Point3::new(0.0, 0.0, 1.0)]);
        assert!(s.contains("POINTS 6 double"));
        assert!(s.contains("LINES 2 7\n2 0 1\n3 2 3 4\n"));
        assert!(s.contains("VERTICES 1 2\n1 5\n"));
    }
}
