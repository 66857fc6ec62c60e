//! Tests of the shapes, the workspace and the truncation.

use super::*;
use nalgebra::Point3;

use needlesteer_math::{Aabb, Helix, Pose};
use proptest::prelude::*;

#[test]
fn shape_clearances() {
    let s = Sphere {
        center: Point3::origin(),
        radius: 1.0,
    };
    assert!((s.clearance(&Point3::new(2.0, 0.0, 0.0)) - 1.0).abs() < 1e-15);
    let b = BoxObstacle {
        aabb: Aabb::new(Point3::origin(), offset(Point3::origin(), 2.0)),
    };
    assert!((b.clearance(&Point3::new(1.0, 1.0, 1.5)) + 0.5).abs() < 1e-15);
    assert!((b.clearance(&Point3::new(3.0, 1.0, 1.0)) - 1.0).abs() < 1e-15);
    let c = Capsule {
        a: Point3::origin(),
        b: Point3::new(0.0, 0.0, 4.0),
        radius: 0.5,
    };
    assert!((c.clearance(&Point3::new(1.0, 0.0, 2.0)) - 0.5).abs() < 1e-15);
    assert!((c.clearance(&Point3::new(0.0, 0.0, 5.0)) - 0.5).abs() < 1e-15);
}

#[test]
fn invalid_shapes_are_rejected() {
    assert!(Workspace::boxed(Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 1.0)).is_err());
    assert!(Workspace::unbounded()
        .with_sphere(Point3::origin(), -1.0)
        .is_err());
    assert!(Workspace::unbounded()
        .with_capsule(Point3::origin(), Point3::origin(), 0.0)
        .is_err());
    assert!(Workspace::unbounded()
        .with_box(Point3::origin(), Point3::new(1.0, 1.0, f64::NAN))
        .is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Truncation is conservative: every sampled point of t([0, D]) is
    /// admissible, and it is tight to within about `tol` of the first collision.
    #[test]
    fn truncation_never_admits_a_colliding_point(
        phi in -30.0f64..30.0, cx in -1.0f64..1.0, cy in -1.5f64..0.5, cz in 0.5f64..3.0,
        rad in 0.1f64..0.6, bz in 2.0f64..6.0,
    ) {
        let ws = Workspace::boxed(Point3::new(-2.0, -2.0, -0.5), Point3::new(2.0, 2.0, bz)).unwrap()
            .with_sphere(Point3::new(cx, cy, cz), rad).unwrap()
            .with_capsule(Point3::new(-1.0, 1.0, 1.0), Point3::new(1.0, 1.0, 2.0), 0.2).unwrap();
        prop_assume!(ws.admits(&Point3::origin()));
        let h = Helix::new(1.0, phi).unwrap();
        let tol = 1e-3;
        let mut boxes = 0;
        let how = Truncation { tolerance: tol, margin: 0.0 };
        let d = ws.truncate(&Pose::identity(), &h, 0.0..8.0, &how, &mut boxes);
        let n = 4000;
        for i in 0..=n {
            let s = d * i as f64 / n as f64;
            prop_assert!(ws.admits(&Point3::from(h.position(s))), "s={} of D={}", s, d);
        }
        // Tightness: unless nothing was cut, the tip at D is within a few tol of a
        // surface (the rejected box of width < tol lies within ~2√3 tol of t(D)).
        if d < 8.0 {
            let c = ws.clearance(&Point3::from(h.position(d)));
            prop_assert!(c < 4.0 * tol, "D={} clearance {}", d, c);
        }
    }
}

/// Offsets `v` along each axis.
fn offset(p: Point3<f64>, v: f64) -> Point3<f64> {
    p + nalgebra::Vector3::repeat(v)
}

/// `contains_box` of the built-in shapes never vouches for a box with a sampled point
/// outside, and vouches for boxes well inside.
#[test]
fn builtin_contains_box_is_conservative() {
    use rand::{Rng, SeedableRng};
    let shapes: [&dyn Shape; 3] = [
        &Sphere {
            center: Point3::new(0.2, 0.0, 0.1),
            radius: 1.0,
        },
        &BoxObstacle {
            aabb: Aabb::new(Point3::new(-1.0, -0.8, -0.5), Point3::new(0.9, 1.0, 1.2)),
        },
        &Capsule {
            a: Point3::new(-0.8, 0.0, 0.0),
            b: Point3::new(0.8, 0.3, 0.2),
            radius: 0.6,
        },
    ];
    let mut rng = rand_pcg::Pcg64::seed_from_u64(4);
    for s in shapes {
        let mut vouched = 0;
        for _ in 0..2000 {
            let c = Point3::new(rng.random(), rng.random(), rng.random()) * 2.0
                - offset(Point3::origin(), 1.0).coords;
            let h = nalgebra::Vector3::new(rng.random(), rng.random(), rng.random()) * 0.3;
            let b = Aabb::new(c - h, c + h);
            if s.contains_box(&b) {
                vouched += 1;
                for k in 0..125 {
                    let t = |i: usize| (i % 5) as f64 / 4.0;
                    let p = b.min
                        + (b.max - b.min).component_mul(&nalgebra::Vector3::new(
                            t(k),
                            t(k / 5),
                            t(k / 25),
                        ));
                    assert!(s.clearance(&p) <= 1e-12, "{s:?}: {b:?} holds {p} outside");
                }
            }
        }
        assert!(vouched > 50, "{s:?}: only {vouched} boxes vouched for");
    }
    let ws = Workspace::unbounded().with_region(std::sync::Arc::new(Sphere {
        center: Point3::new(0.0, 0.0, 1.0),
        radius: 1.5,
    }));
    assert!(ws.admits(&Point3::origin()) && !ws.admits(&Point3::new(0.0, 0.0, -0.6)));
    assert!((ws.clearance(&Point3::origin()) - 0.5).abs() < 1e-15);
}
