//! `Controller::step` on arbitrary estimates (finite or not) under random workspaces and
//! configurations: an error, or a command that is finite and admissible (|φ| ≤ φ_max,
//! 0 < insertion ≤ refresh), run twice to exercise the carried state.
#![no_main]
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use nalgebra::{Point3, Quaternion, Translation3, UnitQuaternion};
use needlesteer_control::{Controller, ControllerConfig, Estimate, Step, StepPolicy, Workspace};
use needlesteer_math::Pose;

/// A float that is usually moderate, sometimes anything (NaN, infinities, huge).
fn value(u: &mut Unstructured, scale: f64) -> Result<f64> {
    Ok(if u.ratio(1, 8)? {
        f64::from_bits(u.arbitrary()?)
    } else {
        (u.int_in_range(-1_000_000..=1_000_000)? as f64 / 1e6) * scale
    })
}

fn point(u: &mut Unstructured, scale: f64) -> Result<Point3<f64>> {
    Ok(Point3::new(
        value(u, scale)?,
        value(u, scale)?,
        value(u, scale)?,
    ))
}

fn setup(u: &mut Unstructured) -> Result<(ControllerConfig, Workspace, Vec<Estimate>)> {
    let radius = 10f64.powi(u.int_in_range(-3..=3)?);
    let mut c = ControllerConfig::for_radius(radius);
    c.helices = u.int_in_range(1..=120)?;
    c.max_twist = value(u, 40.0 / radius)?.abs();
    c.maneuver = u.arbitrary()?;
    c.refine = u.arbitrary()?;
    if u.arbitrary()? {
        c.step_policy = StepPolicy::FullRefresh;
    }
    if u.ratio(1, 4)? {
        c.horizon = Some(value(u, 5.0 * radius)?.abs());
    }
    let mut ws = Workspace::unbounded();
    if u.arbitrary()? {
        let (lo, hi) = (point(u, 3.0 * radius)?, point(u, 6.0 * radius)?);
        if let Ok(w) = Workspace::boxed(lo, hi) {
            ws = w;
        }
    }
    for _ in 0..u.int_in_range(0..=3)? {
        if let Ok(w) = ws
            .clone()
            .with_sphere(point(u, 3.0 * radius)?, value(u, radius)?)
        {
            ws = w;
        }
    }
    let mut estimates = Vec::new();
    for _ in 0..2 {
        let q = Quaternion::new(
            value(u, 1.0)?,
            value(u, 1.0)?,
            value(u, 1.0)?,
            value(u, 1.0)?,
        );
        let rotation = if q.norm() > 1e-6 && q.norm().is_finite() {
            UnitQuaternion::from_quaternion(q)
        } else {
            UnitQuaternion::identity()
        };
        let t = point(u, radius)?;
        let tip = Pose::from_parts(Translation3::from(t.coords), rotation);
        estimates.push(Estimate {
            tip,
            target: point(u, 6.0 * radius)?,
        });
    }
    Ok((c, ws, estimates))
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok((config, ws, estimates)) = setup(&mut u) else {
        return;
    };
    if std::env::var_os("FUZZ_DEBUG").is_some() {
        eprintln!("{config:?}\n{ws:?}\n{estimates:?}");
    }
    let Ok(controller) = Controller::new(config.clone()) else {
        return;
    };
    let mut controller = controller.with_workspace(ws);
    for e in &estimates {
        match controller.step(e) {
            Ok(Step::Insert { command, .. }) => {
                assert!(command.twist_rate.is_finite(), "{command:?}");
                assert!(
                    command.twist_rate.abs() <= config.max_twist * (1.0 + 1e-12),
                    "{command:?} beyond {}",
                    config.max_twist
                );
                assert!(
                    command.insertion > 0.0 && command.insertion <= config.refresh * (1.0 + 1e-12),
                    "{command:?} refresh {}",
                    config.refresh
                );
            }
            Ok(Step::Done { .. }) => {}
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
});
