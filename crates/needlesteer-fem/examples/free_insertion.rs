//! Free insertion: turning radius for a given bevel radius and time step.
//! Run: `cargo run --release -p needlesteer-fem --example free_insertion -- RB H CELLS`.
use needlesteer_fem::calibration::{free_insertion, CalibrationSetup};
fn main() {
    let arg = |i: usize, d: f64| std::env::args().nth(i).map(|s| s.parse().unwrap()).unwrap_or(d);
    let mut s = CalibrationSetup::default();
    s.needle.bevel_radius = arg(1, s.needle.bevel_radius);
    s.time_step = arg(2, s.time_step);
    s.cells = arg(3, 8.0) as usize;
    let t0 = std::time::Instant::now();
    let c = free_insertion(&s).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "r_b {:.4} m, h {} s, cells {}: radius {:.4} m (rms {:.2e} m, {} points), {} steps in {wall:.2} s = {:.0} steps/s",
        s.needle.bevel_radius, s.time_step, s.cells, c.fit.radius, c.fit.rms, c.points, c.steps, c.steps as f64 / wall
    );
}
