//! Preconditioned conjugate gradients in double precision.

use super::factor::Factor;
use super::solve::Operator;

/// Preconditioned conjugate gradients for `A y = rhs` from the factor's solution,
/// preconditioned by the factor, for at most `max_iterations`. Returns the iterations
/// and whether they reached the relative residual `tolerance`; only then does `rhs`
/// hold `y` (else it is unchanged).
pub(super) fn pcg(
    factor: &mut Factor,
    a: &dyn Operator,
    rhs: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
) -> (usize, bool) {
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let b = rhs.to_vec();
    let norm_b = dot(&b, &b).sqrt();
    if norm_b == 0.0 {
        rhs.iter_mut().for_each(|v| *v = 0.0);
        return (0, true);
    }
    let tol = tolerance * norm_b;
    // `|r|²` here and `r · z` in the preconditioner are summed as `dot` sums (in index
    // order, from −0), in the passes that write their terms.
    let mut x = vec![0.0; b.len()];
    factor.precondition(&b, &mut x);
    let ax = a.times(&x);
    let mut r = vec![0.0; b.len()];
    let mut rr = -0.0;
    for ((r, b), ax) in r.iter_mut().zip(&b).zip(&ax) {
        *r = b - ax;
        rr += *r * *r;
    }
    if rr.sqrt() <= tol {
        // The first preconditioned guess is close enough: no direction to search.
        return finish(rhs, &x, 0);
    }
    let mut z = vec![0.0; r.len()];
    let mut rz = factor.precondition(&r, &mut z);
    let mut p = z.clone();
    let mut iterations = 0;
    while iterations < max_iterations {
        iterations += 1;
        let ap = a.times(&p);
        let pap = dot(&p, &ap);
        if !(pap > 0.0 && pap.is_finite()) {
            return (iterations, false);
        }
        let alpha = rz / pap;
        for i in 0..x.len() {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        // `|r|²` in a pass of its own: summed in the update loop, it would keep the
        // updates from vector instructions.
        if dot(&r, &r).sqrt() <= tol {
            return finish(rhs, &x, iterations);
        }
        let rz_next = factor.precondition(&r, &mut z);
        let beta = rz_next / rz;
        rz = rz_next;
        for i in 0..p.len() {
            p[i] = z[i] + beta * p[i];
        }
    }
    (iterations, false)
}

/// The end of a converged [`pcg`] run after `iterations`: `rhs ← x` if `x` is finite.
fn finish(rhs: &mut [f64], x: &[f64], iterations: usize) -> (usize, bool) {
    let finite = x.iter().all(|v| v.is_finite());
    if finite {
        rhs.copy_from_slice(x);
    }
    (iterations, finite)
}
