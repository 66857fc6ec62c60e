//! Fixed workspaces of the paper's experiments and of the latency benchmark.

use super::region::Workspace;
use nalgebra::Point3;

/// The bounded workspace of Table I, `[−3r, 3r] × [−3r, 3r] × [0, 6r]`.
pub fn paper_box(radius: f64) -> Workspace {
    Workspace::boxed(
        Point3::new(-3.0, -3.0, 0.0) * radius,
        Point3::new(3.0, 3.0, 6.0) * radius,
    )
    .expect("a valid box")
}

/// The `bench --suite obstacles` scene: [`paper_box`] with 10 spheres of radius
/// `0.3 r`, at fixed positions (in units of `r`) near the region R plane `x = 0`:
/// `(±0.5, −2, 2)`, `(0.4, −1, 3.5)`, `(−0.4, 0, 2.5)`, `(0.5, 1, 4)`, `(−0.5, 2, 3)`,
/// `(0, −2.5, 5)`, `(0.6, 0.5, 5.5)`, `(−0.6, −0.5, 4.5)`, `(0, 2.5, 1.5)`.
pub fn bench_obstacles(radius: f64) -> Workspace {
    let centers = [
        (0.5, -2.0, 2.0),
        (-0.5, -2.0, 2.0),
        (0.4, -1.0, 3.5),
        (-0.4, 0.0, 2.5),
        (0.5, 1.0, 4.0),
        (-0.5, 2.0, 3.0),
        (0.0, -2.5, 5.0),
        (0.6, 0.5, 5.5),
        (-0.6, -0.5, 4.5),
        (0.0, 2.5, 1.5),
    ];
    centers.iter().fold(paper_box(radius), |w, &(x, y, z)| {
        w.with_sphere(Point3::new(x, y, z) * radius, 0.3 * radius)
            .expect("a valid sphere")
    })
}
