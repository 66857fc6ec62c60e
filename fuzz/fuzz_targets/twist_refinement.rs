//! The continuous twist refinement on arbitrary needles, brackets, starts and points:
//! it returns a finite point inside the box, on its helix at the reported insertion, and
//! never worse than its start.
#![no_main]
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use nalgebra::Point3;
use needlesteer_math::{refine_twist, Helix, TwistProblem, MAX_REFINE_ITERATIONS};

fn setup(u: &mut Unstructured) -> Result<(TwistProblem, Point3<f64>)> {
    let radius = 10f64.powi(u.int_in_range(-3..=3)?);
    let tw = |u: &mut Unstructured| -> Result<f64> {
        Ok(u.int_in_range(-100_000..=100_000)? as f64 / 1000.0 / radius)
    };
    let (a, b) = (tw(u)?, tw(u)?);
    let c = |u: &mut Unstructured| -> Result<f64> {
        Ok(u.int_in_range(-800_000..=800_000)? as f64 / 1e5 * radius)
    };
    let p = Point3::new(c(u)?, c(u)?, c(u)?);
    let horizon = if u.arbitrary()? {
        f64::INFINITY
    } else {
        u.int_in_range(1..=2000)? as f64 / 100.0 * radius
    };
    let problem = TwistProblem {
        radius,
        twist_lo: a.min(b),
        twist_hi: a.max(b),
        horizon,
        twist: tw(u)?,
        insertion: u.int_in_range(0..=3000)? as f64 / 100.0 * radius,
        tolerance: if u.arbitrary()? { 0.0 } else { 1e-6 * radius },
        iterations: u.int_in_range(0..=MAX_REFINE_ITERATIONS)?,
    };
    Ok((problem, p))
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok((problem, p)) = setup(&mut u) else {
        return;
    };
    let r = refine_twist(&problem, &p).expect("a finite twist and positive radius");
    let (lo, hi) = (problem.twist_lo, problem.twist_hi);
    assert!(r.twist >= lo && r.twist <= hi, "{r:?} outside [{lo}, {hi}]");
    let d = r.closest.insertion;
    assert!(d >= 0.0 && d <= problem.horizon, "{r:?}");
    assert!(r.closest.distance.is_finite(), "{r:?}");
    let at = Helix::new(problem.radius, r.twist).unwrap().position(d);
    let scale = problem.radius.max(p.coords.norm()).max(d);
    assert!(
        ((at - p.coords).norm() - r.closest.distance).abs() <= 1e-9 * scale,
        "{r:?}: on the helix {}",
        (at - p.coords).norm()
    );
    let start_twist = problem.twist.max(lo).min(hi);
    let start_d = problem.insertion.max(0.0).min(problem.horizon);
    let start = Helix::new(problem.radius, start_twist)
        .unwrap()
        .position(start_d);
    let f0 = (start - p.coords).norm();
    assert!(
        r.closest.distance <= f0 + 1e-12 * scale,
        "{r:?} worse than the start {f0}"
    );
    assert!(r.evaluations <= problem.iterations + 1, "{r:?}");
});
