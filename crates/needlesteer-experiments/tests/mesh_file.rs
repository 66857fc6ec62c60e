//! The STL and OBJ readers: small meshes written here (binary and ASCII STL, OBJ) read
//! back as the same solid; open, corrupt, truncated, missing and non-finite files refused
//! with errors naming the file (and, for an open mesh, the edge).

use nalgebra::Point3;
use needlesteer_control::workspace::mesh_fixtures::icosphere_triangles;
use needlesteer_control::workspace::{Shape, MAX_TRIANGLES};
use needlesteer_control::ControlError;
use needlesteer_experiments::anatomy::{read_mesh, read_obj, read_stl};
use needlesteer_experiments::ExperimentError;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("needlesteer-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The icosphere of radius 2 about (1, 0, 3), in coordinates exact in f32.
fn sphere() -> (Vec<Point3<f64>>, Vec<[u32; 3]>) {
    let (v, f) = icosphere_triangles(1);
    let v = v
        .iter()
        .map(|p| (Point3::new(1.0, 0.0, 3.0) + p.coords * 2.0).map(|x| x as f32 as f64))
        .collect();
    (v, f)
}

fn stl_triangles(v: &[Point3<f64>], f: &[[u32; 3]]) -> Vec<stl_io::Triangle> {
    f.iter()
        .map(|t| stl_io::Triangle {
            normal: stl_io::Normal::new([0.0; 3]),
            vertices: t.map(|i| {
                let p = v[i as usize];
                stl_io::Vertex::new([p.x as f32, p.y as f32, p.z as f32])
            }),
        })
        .collect()
}

fn write_binary_stl(path: &Path, v: &[Point3<f64>], f: &[[u32; 3]]) {
    let mut file = std::fs::File::create(path).unwrap();
    stl_io::write_stl(&mut file, stl_triangles(v, f).iter()).unwrap();
}

fn write_ascii_stl(path: &Path, v: &[Point3<f64>], f: &[[u32; 3]]) {
    let mut s = String::from("solid sphere\n");
    for t in f {
        s += "facet normal 0 0 0\nouter loop\n";
        for &i in t {
            let p = v[i as usize];
            writeln!(s, "vertex {} {} {}", p.x as f32, p.y as f32, p.z as f32).unwrap();
        }
        s += "endloop\nendfacet\n";
    }
    s += "endsolid sphere\n";
    std::fs::write(path, s).unwrap();
}

fn write_obj(path: &Path, v: &[Point3<f64>], f: &[[u32; 3]]) {
    let mut s = String::from("# icosphere\no sphere\n");
    for p in v {
        writeln!(s, "v {} {} {}", p.x, p.y, p.z).unwrap();
    }
    for t in f {
        writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1).unwrap();
    }
    std::fs::write(path, s).unwrap();
}

/// Every format reads back to the same solid: same triangle count, the volume of the
/// original, and the same clearance at probe points.
#[test]
fn stl_and_obj_read_back_as_the_written_solid() {
    let (v, f) = sphere();
    let reference = needlesteer_control::workspace::MeshSolid::new(v.clone(), f.clone()).unwrap();
    let d = dir();
    let (bin, ascii, obj) = (d.join("s.stl"), d.join("s_ascii.STL"), d.join("s.obj"));
    write_binary_stl(&bin, &v, &f);
    write_ascii_stl(&ascii, &v, &f);
    write_obj(&obj, &v, &f);
    let probes = [
        Point3::new(1.0, 0.0, 3.0),
        Point3::new(4.0, 1.0, 3.0),
        Point3::new(1.5, -1.0, 2.0),
    ];
    for (path, mesh) in [
        (&bin, read_stl(&bin).unwrap()),
        (&ascii, read_mesh(&ascii).unwrap()),
        (&obj, read_obj(&obj).unwrap()),
    ] {
        assert_eq!(mesh.triangle_count(), f.len(), "{}", path.display());
        assert_eq!(mesh.vertex_count(), v.len(), "{}: welded", path.display());
        assert!((mesh.volume() - reference.volume()).abs() < 1e-12 * reference.volume());
        for p in &probes {
            let (a, b) = (mesh.clearance(p), reference.clearance(p));
            assert!(
                (a - b).abs() < 1e-12,
                "{}: {a} vs {b} at {p}",
                path.display()
            );
        }
    }
    assert!(mesh_is_inside_first_probe(&bin));
}

fn mesh_is_inside_first_probe(path: &Path) -> bool {
    read_stl(path)
        .unwrap()
        .contains(&Point3::new(1.0, 0.0, 3.0))
}

/// An open mesh (one triangle removed) is refused naming the file and an edge of the
/// hole, in every format.
#[test]
fn an_open_mesh_is_refused_naming_the_file_and_the_edge() {
    let (v, f) = sphere();
    let hole = f[0];
    let open = &f[1..];
    let d = dir();
    let (bin, obj) = (d.join("open.stl"), d.join("open.obj"));
    write_binary_stl(&bin, &v, open);
    write_obj(&obj, &v, open);
    for path in [&bin, &obj] {
        let e = read_mesh(path).unwrap_err();
        let text = e.to_string();
        assert!(text.contains(&path.display().to_string()), "{text}");
        assert!(e.is_input());
        match e {
            ExperimentError::MeshInvalid {
                source: ControlError::MeshEdge { from, to, .. },
                ..
            } => {
                // Welding numbers the vertices by first appearance; the edge's ends are
                // two corners of the removed triangle.
                let mesh_v = welded_order(&v, open);
                let corners = hole.map(|i| v[i as usize]);
                for k in [from, to] {
                    assert!(corners.contains(&mesh_v[k as usize]), "{text}");
                }
                assert!(text.contains(&format!("{from} -> {to}")), "{text}");
            }
            e => panic!("{e}"),
        }
    }
}

/// The vertex order after welding a soup: first appearance.
fn welded_order(v: &[Point3<f64>], f: &[[u32; 3]]) -> Vec<Point3<f64>> {
    let mut out: Vec<Point3<f64>> = Vec::new();
    for &i in f.iter().flatten() {
        if !out.contains(&v[i as usize]) {
            out.push(v[i as usize]);
        }
    }
    out
}

#[test]
fn bad_files_are_refused_naming_the_file() {
    let (v, f) = sphere();
    let d = dir();
    // Truncated binary STL: the header promises more triangles than the file holds.
    let bin = d.join("full.stl");
    write_binary_stl(&bin, &v, &f);
    let bytes = std::fs::read(&bin).unwrap();
    let cut = d.join("truncated.stl");
    std::fs::write(&cut, &bytes[..bytes.len() - 30]).unwrap();
    // Corrupt ASCII STL.
    let corrupt = d.join("corrupt.stl");
    std::fs::write(
        &corrupt,
        "solid x\nfacet normal 0 0 0\nouter loop\nvertex 1 2 zebra\n",
    )
    .unwrap();
    // Corrupt OBJ: a face referring to a vertex that does not exist.
    let bad_obj = d.join("corrupt.obj");
    std::fs::write(&bad_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    for path in [&cut, &corrupt, &bad_obj] {
        let e = read_mesh(path).unwrap_err();
        assert!(
            matches!(e, ExperimentError::MeshRead { .. }),
            "{}: {e}",
            path.display()
        );
        assert!(e.to_string().contains(&path.display().to_string()), "{e}");
    }
    // NaN vertices.
    let mut nan = v.clone();
    nan[3].x = f64::NAN;
    let nan_path = d.join("nan.stl");
    write_binary_stl(&nan_path, &nan, &f);
    let e = read_stl(&nan_path).unwrap_err();
    assert!(
        matches!(
            e,
            ExperimentError::MeshInvalid {
                source: ControlError::MeshVertex { .. },
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("nan.stl"), "{e}");
    // A binary header stating more than MAX_TRIANGLES triangles.
    let mut huge = vec![0u8; 80];
    huge.extend_from_slice(&(MAX_TRIANGLES as u32 + 1).to_le_bytes());
    let huge_path = d.join("huge.stl");
    std::fs::write(&huge_path, &huge).unwrap();
    let e = read_stl(&huge_path).unwrap_err();
    assert!(
        matches!(
            e,
            ExperimentError::MeshInvalid {
                source: ControlError::OutOfRange { .. },
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("huge.stl"), "{e}");
    // Missing file, unknown extension.
    let missing = d.join("missing.stl");
    let e = read_mesh(&missing).unwrap_err();
    assert!(matches!(e, ExperimentError::Io { .. }) && e.to_string().contains("missing.stl"));
    let e = read_mesh(&d.join("mesh.ply")).unwrap_err();
    assert!(matches!(e, ExperimentError::MeshRead { .. }) && e.to_string().contains("mesh.ply"));
}

/// OBJ quads are triangulated: a unit cube of six quads (as two objects sharing
/// vertices by position) is one solid of 12 triangles and volume 1.
#[test]
fn obj_quads_are_triangulated_and_objects_joined() {
    let corners = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
    let obj = format!(
        "{corners}o bottom_and_sides\nf 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\no top_and_rest\nf 3 4 8 7\nf 4 1 5 8\nf 5 6 7 8\n"
    );
    let path = dir().join("cube.obj");
    std::fs::write(&path, obj).unwrap();
    let cube = read_obj(&path).unwrap();
    assert_eq!((cube.triangle_count(), cube.vertex_count()), (12, 8));
    assert!((cube.volume() - 1.0).abs() < 1e-15);
    assert!((cube.clearance(&Point3::new(0.5, 0.5, 0.25)) + 0.25).abs() < 1e-15);
    assert!((cube.clearance(&Point3::new(2.0, 0.5, 0.5)) - 1.0).abs() < 1e-15);
}
