//! Turning-radius calibration of the bevel-tip needle (SI units).
//!
//! The paper tuned its simulated needle so that free insertion into homogeneous
//! tissue turns with a radius of 5 cm. [`free_insertion`] inserts the needle with a
//! fixed bevel (no twist) from the middle of the `x = 0` face along `+x`, the bevel
//! pointing along `+z` so the needle curves in the horizontal plane `y = 5 cm`, and fits
//! a circle to the cut path (the needle's embedded points, in world coordinates)
//! beyond the first centimetre. [`tune`] adjusts the bevel radius `r_b` by fixed-point
//! iteration `r_b ← r_b · (R* / R)` until the measured radius `R` is within tolerance
//! of the wanted `R*`.

use crate::{FemError, Insertion, Material, NeedleParams, Tissue};
use nalgebra::{Matrix3, Point3, SymmetricEigen, Vector2, Vector3};
use needlesteer_math::{non_negative, positive};

/// A circle fitted to points in 3D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircleFit {
    /// Centre, m.
    pub center: Point3<f64>,
    /// Radius, m.
    pub radius: f64,
    /// Unit normal of the best-fit plane.
    pub normal: Vector3<f64>,
    /// Root-mean-square distance of the points from the circle, m.
    pub rms: f64,
}

/// Fits a circle to `points`: the least-squares plane (principal axes), then the
/// algebraic (Kåsa) circle fit in that plane. `None` for fewer than 3 points or
/// collinear points.
pub fn fit_circle(points: &[Point3<f64>]) -> Option<CircleFit> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let mean: Vector3<f64> = points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n;
    let cov: Matrix3<f64> = points
        .iter()
        .map(|p| (p.coords - mean) * (p.coords - mean).transpose())
        .sum();
    let eig = SymmetricEigen::new(cov);
    let mut order = [0, 1, 2];
    order.sort_by(|a, b| eig.eigenvalues[*b].total_cmp(&eig.eigenvalues[*a]));
    let (e1, e2) = (
        eig.eigenvectors.column(order[0]).into_owned(),
        eig.eigenvectors.column(order[1]).into_owned(),
    );
    let normal = e1.cross(&e2).normalize();
    // Kåsa: minimize Σ (u² + v² + D u + E v + F)².
    let uv: Vec<Vector2<f64>> = points
        .iter()
        .map(|p| Vector2::new((p.coords - mean).dot(&e1), (p.coords - mean).dot(&e2)))
        .collect();
    let mut a = Matrix3::zeros();
    let mut b = Vector3::zeros();
    for q in &uv {
        let row = Vector3::new(q.x, q.y, 1.0);
        a += row * row.transpose();
        b -= row * q.norm_squared();
    }
    let sol = a.try_inverse()? * b;
    let c2 = Vector2::new(-sol.x / 2.0, -sol.y / 2.0);
    let r2 = positive("squared radius", c2.norm_squared() - sol.z).ok()?;
    let radius = r2.sqrt();
    let rms = (uv
        .iter()
        .map(|q| ((q - c2).norm() - radius).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Some(CircleFit {
        center: Point3::from(mean + e1 * c2.x + e2 * c2.y),
        radius,
        normal,
        rms,
    })
}

/// The conditions of a calibration run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationSetup {
    /// Hexes per side of the 10 cm cube ([`crate::mesh::DEFAULT_CELLS`] by default).
    pub cells: usize,
    /// Tissue material.
    pub material: Material,
    /// Needle parameters (the bevel radius is the one tuned).
    pub needle: NeedleParams,
    /// Inserted length, m.
    pub length: f64,
    /// Time step, s.
    pub time_step: f64,
    /// Insertion speed, m/s.
    pub speed: f64,
}

impl Default for CalibrationSetup {
    /// The default mesh and tissue, the default needle, 6 cm at 1 cm/s in 20 ms steps.
    fn default() -> Self {
        Self {
            cells: crate::mesh::DEFAULT_CELLS,
            material: Material::default(),
            needle: NeedleParams::default(),
            length: 0.06,
            time_step: 0.02,
            speed: 0.01,
        }
    }
}

pub use crate::mesh::MAX_CELLS;

/// The most time steps a calibration run may take, `length / (speed · time_step)`.
pub const MAX_STEPS: f64 = 1e6;

impl CalibrationSetup {
    /// Checks every value, naming the first bad one: `cells` in `1..=`[`MAX_CELLS`],
    /// the material and needle, a finite length, time step and speed `> 0`, and at most
    /// [`MAX_STEPS`] time steps.
    pub fn validate(&self) -> Result<(), FemError> {
        if !(1..=MAX_CELLS).contains(&self.cells) {
            return Err(FemError::InvalidParameter {
                name: "cells",
                value: self.cells as f64,
                expected: "1 to 32 hexes per side",
            });
        }
        self.material.validate()?;
        self.needle.validate()?;
        positive("inserted length", self.length)?;
        positive("time step", self.time_step)?;
        positive("insertion speed", self.speed)?;
        // Never NaN here: a finite length over a product `≥ 0` (`+∞` if it underflows).
        let steps = self.length / (self.speed * self.time_step);
        if steps > MAX_STEPS {
            return Err(FemError::InvalidParameter {
                name: "time steps (inserted length / (speed × time step))",
                value: steps,
                expected: "at most 1e6",
            });
        }
        Ok(())
    }
}

/// The result of a free insertion.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// The circle fitted to the cut path beyond the first centimetre.
    pub fit: CircleFit,
    /// The bevel radius used, m.
    pub bevel_radius: f64,
    /// Inserted length, m.
    pub inserted_length: f64,
    /// Path points fitted.
    pub points: usize,
    /// Time steps taken.
    pub steps: usize,
    /// The path (world positions from the guide to the front), m.
    pub path: Vec<Point3<f64>>,
}

/// Inserts the needle freely (no twist) and measures its turning radius. The setup is
/// checked first ([`CalibrationSetup::validate`]), and every step must advance the
/// inserted length, so the insertion ends.
pub fn free_insertion(setup: &CalibrationSetup) -> Result<Calibration, FemError> {
    setup.validate()?;
    let tissue = Tissue::paper_cube(setup.cells, setup.material)?;
    let mut ins = Insertion::new(
        tissue,
        setup.needle,
        Point3::new(0.0, 0.05, 0.05),
        Vector3::x(),
        Vector3::z(),
    )?;
    let mut steps = 0;
    while ins.inserted_length() < setup.length {
        let before = ins.inserted_length();
        ins.step(setup.time_step, setup.speed)?;
        steps += 1;
        if ins.inserted_length() <= before {
            return Err(FemError::InvalidParameter {
                name: "feed per step (speed × time step)",
                value: setup.speed * setup.time_step,
                expected: "large enough to advance the inserted length",
            });
        }
    }
    let path = ins.path_points();
    // Skip the guide points and the first centimetre (the clamp's transition).
    let fitted: Vec<Point3<f64>> = path
        .iter()
        .skip(2)
        .filter(|p| p.x >= 0.01)
        .copied()
        .collect();
    let fit = fit_circle(&fitted).ok_or(FemError::InvalidParameter {
        name: "inserted length",
        value: setup.length,
        expected: "long enough to cut a curved path to fit (> 2 cm)",
    })?;
    Ok(Calibration {
        fit,
        bevel_radius: setup.needle.bevel_radius,
        inserted_length: ins.inserted_length(),
        points: fitted.len(),
        steps,
        path,
    })
}

/// Tunes the bevel radius until free insertion turns with radius `target` (m) within
/// `tolerance` (m), at most `iterations` insertions. Returns the last calibration.
pub fn tune(
    setup: &CalibrationSetup,
    target: f64,
    tolerance: f64,
    iterations: usize,
) -> Result<Calibration, FemError> {
    positive("target turning radius", target)?;
    non_negative("turning radius tolerance", tolerance)?;
    let mut s = *setup;
    let mut last = free_insertion(&s)?;
    for _ in 1..iterations {
        if (last.fit.radius - target).abs() <= tolerance {
            break;
        }
        s.needle.bevel_radius *= target / last.fit.radius;
        last = free_insertion(&s)?;
    }
    Ok(last)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fit recovers a known circle in a tilted plane.
    #[test]
    fn circle_fit_recovers_a_known_circle() {
        let c = Point3::new(0.01, 0.05, -0.02);
        let (u, v) = (
            Vector3::new(1.0, 0.2, 0.0).normalize(),
            Vector3::new(-0.2, 1.0, 0.3).normalize(),
        );
        let v = (v - u * v.dot(&u)).normalize();
        let pts: Vec<Point3<f64>> = (0..30)
            .map(|i| {
                let a = 0.05 * i as f64;
                c + (u * a.cos() + v * a.sin()) * 0.05
            })
            .collect();
        let fit = fit_circle(&pts).unwrap();
        assert!((fit.radius - 0.05).abs() < 1e-12, "{}", fit.radius);
        assert!((fit.center - c).norm() < 1e-12);
        assert!(fit.rms < 1e-12);
        assert!(fit_circle(&pts[..2]).is_none());
    }

    /// A setup that cannot finish (zero, negative or NaN speed; a bad time step,
    /// length or mesh) is an error naming the value, returned at once instead of an
    /// insertion that never ends.
    #[test]
    fn zero_speed_free_insertion_is_an_error_not_an_endless_loop() {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let setup = CalibrationSetup {
                speed: 0.0,
                ..CalibrationSetup::default()
            };
            let _ = tx.send(free_insertion(&setup));
        });
        let result = rx
            .recv_timeout(std::time::Duration::from_secs(30))
            .expect("free insertion at speed 0 did not return within 30 s");
        assert_eq!(
            result.unwrap_err(),
            FemError::InvalidParameter {
                name: "insertion speed",
                value: 0.0,
                expected: "a finite number > 0",
            }
        );
        let bad = |s: CalibrationSetup| match free_insertion(&s) {
            Err(FemError::InvalidParameter { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        let d = CalibrationSetup::default();
        for speed in [-0.01, f64::NAN, f64::INFINITY] {
            assert_eq!(bad(CalibrationSetup { speed, ..d }), "insertion speed");
        }
        for time_step in [0.0, -0.02, f64::NAN] {
            assert_eq!(bad(CalibrationSetup { time_step, ..d }), "time step");
        }
        for length in [0.0, f64::NAN] {
            assert_eq!(bad(CalibrationSetup { length, ..d }), "inserted length");
        }
        for cells in [0, MAX_CELLS + 1] {
            assert_eq!(bad(CalibrationSetup { cells, ..d }), "cells");
        }
        let creep = CalibrationSetup { speed: 1e-12, ..d };
        assert!(bad(creep).starts_with("time steps"));
        assert!(tune(&CalibrationSetup { speed: 0.0, ..d }, 0.05, 1e-4, 3).is_err());
        assert!(tune(&d, f64::NAN, 1e-4, 3).is_err());
    }

    /// The calibrated needle turns with a radius of 5 cm ± 0.3 cm in free
    /// insertion into the default tissue on the default mesh.
    #[test]
    fn calibrated_turning_radius_is_five_cm() {
        let c = free_insertion(&CalibrationSetup::default()).unwrap();
        assert!(
            (c.fit.radius - 0.05).abs() <= 0.003,
            "radius {} m",
            c.fit.radius
        );
        // The path really is a circle arc, not a fit to noise.
        assert!(c.fit.rms < 1e-4, "rms {} m", c.fit.rms);
        assert!(c.points >= 15);
    }
}
