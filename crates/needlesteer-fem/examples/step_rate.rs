//! Steps per second of the 729-node sweep-mesh tissue (and the 4913-node refinement).
//! Run: `cargo run --release -p needlesteer-fem --example step_rate`.
use nalgebra::Vector3;
use needlesteer_fem::{Material, Tissue};

fn main() {
    for cells in [8, 16] {
        let mut t = Tissue::paper_cube(cells, Material::default()).unwrap();
        // A lateral push on the top face, then free vibration.
        let mut f = vec![Vector3::zeros(); t.positions().len()];
        for (i, p) in t.mesh().nodes.iter().enumerate() {
            if (p.y - 0.1).abs() < 1e-12 {
                f[i].x = 0.05;
            }
        }
        let steps = if cells == 8 { 400 } else { 40 };
        let t0 = std::time::Instant::now();
        for _ in 0..steps {
            t.step(1e-3, &f).unwrap();
        }
        let dt = t0.elapsed().as_secs_f64();
        println!(
            "{} nodes, {} tets, {} free DOFs: {:.0} steps/s (h = 1 ms), min volume ratio {:.3}",
            t.positions().len(),
            t.mesh().tets.len(),
            t.free_dofs(),
            steps as f64 / dt,
            t.min_volume_ratio()
        );
        let n = 20;
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            std::hint::black_box(t.energy());
        }
        let asm = t0.elapsed().as_secs_f64() / n as f64;
        let t0 = std::time::Instant::now();
        for _ in 0..n {
            std::hint::black_box(t.system_matrix(1.0, 1e-6).unwrap());
        }
        let mat = t0.elapsed().as_secs_f64() / n as f64;
        println!(
            "  per step: element forces {:.2} ms, system matrix (incl. forces) {:.2} ms",
            asm * 1e3,
            mat * 1e3
        );
    }
}
