//! Criterion bench of the mesh solid's queries on a torus of 100,000 triangles (tube
//! radius 0.3 about a circle of radius 1, in units of r): the signed clearance at random
//! points near the surface, the box tests on small boxes near it, the truncation of a
//! helix the torus cuts, and building the solid.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Point3;
use needlesteer_control::workspace::mesh_fixtures::torus;
use needlesteer_control::workspace::{paper_box, Shape, Truncation};
use needlesteer_math::{Aabb, Helix, Pose};
use rand::{Rng, SeedableRng};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let grid = (500, 100);
    let mesh = torus(Point3::origin(), 1.0, 0.3, grid).unwrap();
    assert_eq!(mesh.triangle_count(), 100_000);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
    let points: Vec<Point3<f64>> = (0..1024)
        .map(|_| {
            let u = rng.random_range(0.0..std::f64::consts::TAU);
            let rho = 1.0 + rng.random_range(-0.5..0.5);
            Point3::new(rho * u.cos(), rho * u.sin(), rng.random_range(-0.5..0.5))
        })
        .collect();
    let mut g = c.benchmark_group("mesh_100k");
    let mut i = 0;
    g.bench_function("clearance", |b| {
        b.iter(|| {
            i = (i + 1) % points.len();
            black_box(mesh.clearance(black_box(&points[i])))
        })
    });
    let boxes: Vec<Aabb> = points
        .iter()
        .map(|p| Aabb::new(*p, *p).dilated(0.02))
        .collect();
    g.bench_function("disjoint_from_0.04_box", |b| {
        b.iter(|| {
            i = (i + 1) % boxes.len();
            black_box(mesh.disjoint_from(black_box(&boxes[i])))
        })
    });
    // The Section V-D truncation of an 8 r helix from the origin, twisting fast so that it
    // runs nearly straight along z, which the torus's tube (moved to pass through the z
    // axis at z = 3 r) cuts, in the Table I box.
    let ring = std::sync::Arc::new(torus(Point3::new(0.0, -1.0, 3.0), 1.0, 0.3, grid).unwrap());
    let ws = paper_box(1.0).with_obstacle(ring);
    let helix = Helix::new(1.0, 20.0).unwrap();
    let how = Truncation {
        tolerance: 0.01,
        margin: 0.0,
    };
    let mut boxes = 0;
    let d = ws.truncate(&Pose::identity(), &helix, 0.0..8.0, &how, &mut boxes);
    let tip = Point3::from(helix.position(d));
    assert!(
        d < 8.0 && ws.obstacles()[0].clearance(&tip) < 0.05,
        "the torus must cut the helix"
    );
    eprintln!("truncation: D = {d:.4} r after {boxes} boxes");
    g.bench_function("truncate_8r_helix", |b| {
        b.iter(|| {
            let mut n = 0;
            black_box(ws.truncate(&Pose::identity(), &helix, 0.0..8.0, &how, &mut n))
        })
    });
    g.sample_size(10);
    g.bench_function("build", |b| {
        b.iter(|| black_box(torus(Point3::origin(), 1.0, 0.3, grid).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
