//! The mesh solid against independent truth: its clearance against the brute-force
//! distance to every triangle, its inside test against the mesh's winding number and the
//! analytic shape, its box tests against dense sampling, and the truncation among mesh
//! obstacles and inside a mesh region against dense sampling of the admitted paths.

use nalgebra::{Point3, Vector3};
use needlesteer_control::workspace::mesh_fixtures::{icosphere, torus, winding_number};
use needlesteer_control::workspace::{MeshSolid, Shape, Truncation, Workspace};
use needlesteer_math::{Aabb, Helix, Pose};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use std::sync::Arc;

/// Closest point of triangle `abc` to `p` (Ericson, Real-Time Collision Detection 5.1.5).
fn closest_on_triangle(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> Point3<f64> {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

fn triangles(m: &MeshSolid) -> Vec<[Point3<f64>; 3]> {
    (0..m.triangle_count())
        .map(|i| m.triangle(i).map(|k| m.vertex(k as usize)))
        .collect()
}

/// Distance to the surface, over all triangles.
fn brute_distance(tris: &[[Point3<f64>; 3]], p: &Point3<f64>) -> f64 {
    tris.iter()
        .map(|[a, b, c]| (closest_on_triangle(p, a, b, c) - p).norm())
        .fold(f64::INFINITY, f64::min)
}

/// The winding number of the surface about `p` ([`winding_number`]).
fn winding(tris: &[[Point3<f64>; 3]], p: &Point3<f64>) -> f64 {
    winding_number(tris.iter().copied(), p)
}

fn inside_by_winding(tris: &[[Point3<f64>; 3]], p: &Point3<f64>) -> bool {
    winding(tris, p) > 0.5
}

fn random_point(rng: &mut Pcg64, lo: f64, hi: f64) -> Point3<f64> {
    Point3::new(
        rng.random_range(lo..hi),
        rng.random_range(lo..hi),
        rng.random_range(lo..hi),
    )
}

fn torus_sdf(p: &Point3<f64>, major: f64, minor: f64) -> f64 {
    let q = (p.x.hypot(p.y) - major).hypot(p.z);
    q - minor
}

/// The clearance is the distance to the nearest triangle, signed by the winding number,
/// and agrees in sign with the analytic sphere and torus away from their surfaces.
#[test]
fn clearance_matches_brute_force_on_a_sphere_and_a_torus() {
    let sphere = icosphere(Point3::origin(), 1.0, 3).unwrap();
    let ring = torus(Point3::origin(), 1.0, 0.35, (48, 24)).unwrap();
    let mut rng = Pcg64::seed_from_u64(11);
    for (name, mesh, sdf) in [
        (
            "sphere",
            &sphere,
            &(|p: &Point3<f64>| p.coords.norm() - 1.0) as &dyn Fn(&Point3<f64>) -> f64,
        ),
        ("torus", &ring, &|p: &Point3<f64>| torus_sdf(p, 1.0, 0.35)),
    ] {
        let tris = triangles(mesh);
        let mut inside = 0;
        for _ in 0..1500 {
            let p = random_point(&mut rng, -1.6, 1.6);
            let c = mesh.clearance(&p);
            let d = brute_distance(&tris, &p);
            assert!(
                (c.abs() - d).abs() <= 1e-12 * (1.0 + d),
                "{name} {p}: {c} vs {d}"
            );
            if d > 1e-9 {
                let w = inside_by_winding(&tris, &p);
                assert_eq!(
                    c < 0.0,
                    w,
                    "{name} {p}: clearance {c}, winding {}",
                    winding(&tris, &p)
                );
                inside += w as usize;
            }
            let s = sdf(&p);
            if s.abs() > 0.03 {
                assert_eq!(c < 0.0, s < 0.0, "{name} {p}: clearance {c}, analytic {s}");
            }
        }
        assert!(inside > 50, "{name}: only {inside} points inside");
    }
}

/// Near the surface (within a tenth of an edge), where the closest feature is often an
/// edge or a vertex, the sign still follows the winding number.
#[test]
fn the_sign_is_right_close_to_edges_and_vertices() {
    let mesh = torus(Point3::new(0.2, -0.1, 0.3), 1.0, 0.3, (20, 10)).unwrap();
    let tris = triangles(&mesh);
    let mut rng = Pcg64::seed_from_u64(5);
    for _ in 0..3000 {
        let t = &tris[rng.random_range(0..tris.len())];
        // A vertex, an edge midpoint or a face point, pushed off by a small random vector.
        let (u, v) = match rng.random_range(0..3) {
            0 => (0.0, 0.0),
            1 => (0.5, 0.0),
            _ => (rng.random_range(0.0..0.5), rng.random_range(0.0..0.5)),
        };
        let base = t[0] + (t[1] - t[0]) * u + (t[2] - t[0]) * v;
        let off = Vector3::new(rng.random(), rng.random(), rng.random()) - Vector3::repeat(0.5);
        let p = base + off * 0.03;
        let d = brute_distance(&tris, &p);
        if d < 1e-9 {
            continue;
        }
        let c = mesh.clearance(&p);
        assert!((c.abs() - d).abs() <= 1e-12, "{p}: {c} vs {d}");
        assert_eq!(c < 0.0, inside_by_winding(&tris, &p), "{p}: clearance {c}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// At any point, the clearance of a sphere mesh is the brute-force distance, with the
    /// winding number's sign.
    #[test]
    fn sphere_clearance_is_exact(x in -2.0f64..2.0, y in -2.0f64..2.0, z in -2.0f64..2.0) {
        let mesh = icosphere(Point3::new(0.1, 0.0, -0.2), 0.9, 2).unwrap();
        let tris = triangles(&mesh);
        let p = Point3::new(x, y, z);
        let c = mesh.clearance(&p);
        let d = brute_distance(&tris, &p);
        prop_assert!((c.abs() - d).abs() <= 1e-12 * (1.0 + d));
        if d > 1e-9 {
            prop_assert_eq!(c < 0.0, inside_by_winding(&tris, &p));
        }
    }
}

fn random_box(rng: &mut Pcg64, lo: f64, hi: f64) -> Aabb {
    let c = random_point(rng, lo, hi);
    let h = Vector3::new(rng.random(), rng.random(), rng.random()) * rng.random_range(0.01..0.8);
    Aabb::new(c - h, c + h)
}

fn box_samples(b: &Aabb, n: usize) -> impl Iterator<Item = Point3<f64>> + '_ {
    let t = move |i: usize| i as f64 / (n - 1) as f64;
    (0..n * n * n).map(move |k| {
        let (i, j, l) = (k % n, (k / n) % n, k / (n * n));
        Point3::new(
            b.min.x + (b.max.x - b.min.x) * t(i),
            b.min.y + (b.max.y - b.min.y) * t(j),
            b.min.z + (b.max.z - b.min.z) * t(l),
        )
    })
}

/// `disjoint_from` never calls a box disjoint that holds a point of the solid, and
/// `contains_box` never vouches for a box that holds a point outside; both answer for
/// most boxes far from the surface (they are not trivially `false`).
#[test]
fn box_tests_are_conservative_under_dense_sampling() {
    let ring = torus(Point3::origin(), 1.0, 0.4, (32, 16)).unwrap();
    let tris = triangles(&ring);
    let mut rng = Pcg64::seed_from_u64(3);
    let (mut disjoint, mut contained) = (0, 0);
    for _ in 0..1500 {
        let b = random_box(&mut rng, -1.6, 1.6);
        let samples: Vec<_> = box_samples(&b, 7).collect();
        let any_in = samples.iter().any(|p| inside_by_winding(&tris, p));
        let any_out = samples.iter().any(|p| !inside_by_winding(&tris, p));
        if ring.disjoint_from(&b) {
            assert!(!any_in, "{b:?} holds a point of the solid");
            disjoint += 1;
        }
        if ring.contains_box(&b) {
            assert!(!any_out, "{b:?} holds a point outside");
            contained += 1;
        }
        if !any_in && ring.clearance(&b.center()) > b.half_extents().norm() {
            assert!(ring.disjoint_from(&b));
        }
    }
    assert!(
        disjoint > 300 && contained > 10,
        "{disjoint} disjoint, {contained} contained"
    );
    // A box wholly inside the solid is not disjoint from it.
    let inner = Aabb::new(
        Point3::new(0.95, -0.05, -0.05),
        Point3::new(1.05, 0.05, 0.05),
    );
    assert!(!ring.disjoint_from(&inner) && ring.contains_box(&inner));
}

/// A mesh obstacle and its triangles (for the independent checks).
type Obstacle = (Arc<MeshSolid>, Vec<[Point3<f64>; 3]>);

fn truncation_scene(rng: &mut Pcg64) -> (Workspace, Vec<Obstacle>) {
    let mut ws =
        Workspace::boxed(Point3::new(-3.0, -3.0, 0.0), Point3::new(3.0, 3.0, 6.0)).unwrap();
    let mut meshes = Vec::new();
    for k in 0..4 {
        let c = Point3::new(
            rng.random_range(-1.5..1.5),
            rng.random_range(-2.0..1.0),
            rng.random_range(0.8..4.5),
        );
        let m = if k % 2 == 0 {
            icosphere(c, rng.random_range(0.2..0.7), 2).unwrap()
        } else {
            torus(
                c,
                rng.random_range(0.4..0.8),
                rng.random_range(0.1..0.25),
                (24, 12),
            )
            .unwrap()
        };
        let m = Arc::new(m);
        ws = ws.with_obstacle(m.clone());
        let tris = triangles(&m);
        meshes.push((m, tris));
    }
    (ws, meshes)
}

/// Random helices from the origin among mesh obstacles: every densely sampled point of
/// the admitted segment is outside every mesh (by the winding number, independent of the
/// mesh's own inside test), and a cut segment ends close to a surface.
#[test]
fn truncation_among_mesh_obstacles_never_admits_a_collision() {
    let mut rng = Pcg64::seed_from_u64(2027);
    let tol = 1e-3;
    let how = Truncation {
        tolerance: tol,
        margin: 0.0,
    };
    let mut cut = 0;
    for _ in 0..40 {
        let (ws, meshes) = truncation_scene(&mut rng);
        if !ws.admits(&Point3::origin()) {
            continue;
        }
        for _ in 0..6 {
            let h = Helix::new(1.0, rng.random_range(-20.0..20.0)).unwrap();
            let mut boxes = 0;
            let d = ws.truncate(&Pose::identity(), &h, 0.0..8.0, &how, &mut boxes);
            for i in 0..=2000 {
                let p = Point3::from(h.position(d * i as f64 / 2000.0));
                for (m, tris) in &meshes {
                    // Outside its bounding box a point is outside the mesh.
                    if m.bounds().dilated(1e-9).contains_point(&p) {
                        assert!(
                            !inside_by_winding(tris, &p),
                            "{p} at s = {} of {d} inside a mesh",
                            d * i as f64 / 2000.0
                        );
                    }
                }
            }
            if d < 8.0 {
                cut += 1;
                assert!(ws.clearance(&Point3::from(h.position(d))) < 4.0 * tol);
            }
        }
    }
    assert!(cut > 20, "only {cut} segments were cut");
}

/// Inside a mesh region (a sphere the needle starts in), every admitted point stays
/// inside the region by its winding number, and a cut segment ends close to its surface.
#[test]
fn truncation_inside_a_mesh_region_stays_inside() {
    let region = Arc::new(icosphere(Point3::new(0.0, 0.0, 1.5), 2.0, 3).unwrap());
    let tris = triangles(&region);
    let ws = Workspace::unbounded().with_region(region.clone());
    assert!(ws.admits(&Point3::origin()) && !ws.admits(&Point3::new(0.0, 0.0, -0.6)));
    let tol = 1e-3;
    let how = Truncation {
        tolerance: tol,
        margin: 0.0,
    };
    let mut rng = Pcg64::seed_from_u64(8);
    let mut cut = 0;
    for _ in 0..60 {
        let h = Helix::new(1.0, rng.random_range(-10.0..10.0)).unwrap();
        let mut boxes = 0;
        let d = ws.truncate(&Pose::identity(), &h, 0.0..12.0, &how, &mut boxes);
        assert!(d > 0.5, "only {d} admitted from the region's interior");
        for i in 0..=2000 {
            let p = Point3::from(h.position(d * i as f64 / 2000.0));
            assert!(
                brute_distance(&tris, &p) < 1e-6 || inside_by_winding(&tris, &p),
                "{p} outside"
            );
        }
        if d < 12.0 {
            cut += 1;
            assert!(ws.clearance(&Point3::from(h.position(d))) < 4.0 * tol);
        }
    }
    assert!(cut > 30, "only {cut} segments were cut");
}
