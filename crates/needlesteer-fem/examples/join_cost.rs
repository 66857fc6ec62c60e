//! What handing half of a step's work to another thread costs on this machine, the
//! measurement behind `needlesteer_fem::parallel::PARALLEL_MIN_TETS`, and how fast one
//! core streams arrays of the factor's sizes.
//!
//! Run: `cargo run --release -p needlesteer-fem --example join_cost`.
//!
//! Prints, for a `rayon::join` of two halves of 5 µs busy work after a serial gap of
//! 0 to 300 µs (the other thread has gone idle, or to sleep, by then), the mean wall
//! time of the join from outside the rayon pool and from inside it (ideal: 5 µs); then
//! the best of 20 sums over `f32` arrays of 0.5 to 64 MB (GB/s).
use std::time::Instant;

/// Busy work for `us` microseconds.
fn spin(us: f64) {
    let t = Instant::now();
    while t.elapsed().as_secs_f64() * 1e6 < us {
        std::hint::spin_loop();
    }
}

/// Mean wall time (µs) of a join of two 5 µs halves, each after `gap` µs of serial work.
fn join_us(gap: f64) -> f64 {
    let n = 2000;
    let mut total = 0.0;
    for _ in 0..n {
        spin(gap);
        let t = Instant::now();
        rayon::join(|| spin(5.0), || spin(5.0));
        total += t.elapsed().as_secs_f64();
    }
    total / n as f64 * 1e6
}

fn main() {
    let gaps = [0.0, 10.0, 30.0, 100.0, 300.0];
    println!("rayon::join of two 5 us halves, mean wall time (us), after a serial gap of:");
    println!(
        "{:>16} {}",
        "gap (us)",
        gaps.map(|g| format!("{g:>7}")).join("")
    );
    let outside = gaps.map(join_us);
    let inside = rayon::scope(|_| gaps.map(join_us));
    for (name, row) in [("outside the pool", outside), ("inside the pool", inside)] {
        println!("{name:>16} {}", row.map(|t| format!("{t:>7.1}")).join(""));
    }
    println!("one core summing an f32 array, best of 20:");
    for mb in [0.5, 4.0, 16.0, 64.0] {
        let a = vec![1.0f32; (mb * 1024.0 * 1024.0 / 4.0) as usize];
        let mut best = f64::INFINITY;
        let mut sum = 0.0;
        for _ in 0..20 {
            let t = Instant::now();
            let mut lanes = [0.0f32; 16];
            for c in a.chunks_exact(16) {
                for (l, x) in lanes.iter_mut().zip(c) {
                    *l += x;
                }
            }
            sum += lanes.iter().sum::<f32>();
            best = best.min(t.elapsed().as_secs_f64());
        }
        println!(
            "{mb:>6} MB: {:>5.1} GB/s (sum {sum})",
            mb / 1024.0 / best * (1024.0 * 1024.0 * 1024.0 / 1e9)
        );
    }
}
