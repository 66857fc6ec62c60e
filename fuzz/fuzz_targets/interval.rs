//! Interval bounding boxes of helix segments contain every point of the segment, in the
//! helix frame and after any rigid transform.
#![no_main]
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use nalgebra::{Point3, Translation3, UnitQuaternion, Vector3};
use needlesteer_math::{Helix, Pose};

fn setup(u: &mut Unstructured) -> Result<(f64, f64, f64, f64, Pose)> {
    let radius = 10f64.powi(u.int_in_range(-2..=2)?);
    let twist = u.int_in_range(-5000..=5000)? as f64 / 100.0 / radius;
    let d0 = u.int_in_range(0..=2000)? as f64 / 100.0 * radius;
    let len = u.int_in_range(0..=1000)? as f64 / 100.0 * radius;
    let axis = Vector3::new(
        u.int_in_range(-100..=100)? as f64,
        u.int_in_range(-100..=100)? as f64,
        u.int_in_range(-100..=100)? as f64 + 0.5,
    );
    let angle = u.int_in_range(-314..=314)? as f64 / 100.0;
    let t = Vector3::new(
        u.int_in_range(-100..=100)? as f64,
        u.int_in_range(-100..=100)? as f64,
        u.int_in_range(-100..=100)? as f64,
    ) * radius;
    let pose = Pose::from_parts(
        Translation3::from(t),
        UnitQuaternion::from_scaled_axis(axis.normalize() * angle),
    );
    Ok((radius, twist, d0, d0 + len, pose))
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok((radius, twist, d0, d1, pose)) = setup(&mut u) else {
        return;
    };
    let Ok(h) = Helix::new(radius, twist) else {
        return;
    };
    let local = h.segment_aabb(d0, d1);
    let world = local.transformed(&pose);
    let slack = 1e-9 * radius.max(d1);
    let n = 500;
    for k in 0..=n {
        let d = d0 + (d1 - d0) * k as f64 / n as f64;
        let p = Point3::from(h.position(d));
        assert!(
            local.dilated(slack).contains_point(&p),
            "{p} outside {local:?} at d = {d}"
        );
        let q = pose * p;
        assert!(
            world.dilated(slack).contains_point(&q),
            "{q} outside {world:?}"
        );
    }
});
