//! Branch and bound on arbitrary helices and points: the closest point it returns is
//! never worse than any sampled point of the interval (within the tolerance), and its
//! distance is the distance at its insertion.
#![no_main]
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use nalgebra::Point3;
use needlesteer_math::{Helix, HelixQuery, SearchStats};

fn setup(u: &mut Unstructured) -> Result<(f64, f64, Point3<f64>, f64)> {
    let radius = 10f64.powi(u.int_in_range(-2..=2)?);
    let twist = u.int_in_range(-4000..=4000)? as f64 / 100.0 / radius;
    let c = |u: &mut Unstructured| -> Result<f64> {
        Ok(u.int_in_range(-600_000..=600_000)? as f64 / 1e5 * radius)
    };
    let p = Point3::new(c(u)?, c(u)?, c(u)?);
    let hi = u.int_in_range(1..=1000)? as f64 / 100.0 * radius;
    Ok((radius, twist, p, hi))
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok((radius, twist, p, hi)) = setup(&mut u) else {
        return;
    };
    let Ok(h) = Helix::new(radius, twist) else {
        return;
    };
    let tol = 1e-9 * radius;
    let q = HelixQuery::new(&h, &p);
    let mut stats = SearchStats::default();
    let Some(c) = q.closest(0.0, hi, f64::INFINITY, tol, &mut stats) else {
        panic!("an infinite bound admits a point");
    };
    assert!((0.0..=hi).contains(&c.insertion), "{c:?} outside [0, {hi}]");
    let at = (h.position(c.insertion) - p.coords).norm();
    assert!(
        (at - c.distance).abs() <= 1e-9 * radius.max(p.coords.norm()),
        "{at} vs {c:?}"
    );
    let n = 4000;
    for k in 0..=n {
        let d = hi * k as f64 / n as f64;
        let sampled = (h.position(d) - p.coords).norm();
        assert!(
            c.distance <= sampled + tol + 1e-9 * radius.max(p.coords.norm()),
            "B&B {} worse than the sample {sampled} at d = {d}",
            c.distance
        );
    }
});
