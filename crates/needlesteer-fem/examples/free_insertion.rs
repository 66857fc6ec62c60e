//! Free insertion: turning radius for a given bevel radius, time step, mesh and
//! interaction scale (cutting force, friction coefficient and viscous friction x SCALE).
//! Run: `cargo run --release -p needlesteer-fem --example free_insertion -- RB H CELLS SCALE`.
use needlesteer_fem::calibration::{free_insertion, CalibrationSetup};
fn main() {
    let arg = |i: usize, d: f64| {
        std::env::args()
            .nth(i)
            .map(|s| s.parse().unwrap())
            .unwrap_or(d)
    };
    let mut s = CalibrationSetup::default();
    s.needle.bevel_radius = arg(1, s.needle.bevel_radius);
    s.time_step = arg(2, s.time_step);
    s.cells = arg(3, 8.0) as usize;
    let k = arg(4, 1.0);
    s.needle.cutting_force *= k;
    s.needle.friction_coefficient *= k;
    s.needle.viscous_friction *= k;
    let t0 = std::time::Instant::now();
    let c = free_insertion(&s).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "r_b {:.4} m, h {} s, cells {}, scale {k}: radius {:.4} m (rms {:.2e} m, {} points), {} steps in {wall:.2} s = {:.0} steps/s",
        s.needle.bevel_radius, s.time_step, s.cells, c.fit.radius, c.fit.rms, c.points, c.steps, c.steps as f64 / wall
    );
}
