//! Scalar minimisation on a bracket: Brent's method (R. P. Brent, *Algorithms for
//! Minimization without Derivatives*, 1973, ch. 5), the golden-section search
//! accelerated by parabolic interpolation. On a smooth minimum it converges
//! superlinearly; where a parabola would step badly it falls back to a golden step, so
//! it is never much slower than golden section. No I/O, no allocation.

/// `2 − φ`, the golden-section fraction.
const CGOLD: f64 = 0.381_966_011_250_105_1;

/// A local minimum of `f` on `[a, b]`, to within `tol` (absolute, > 0) in the
/// argument, with at most `max_evals` evaluations: `(x, f(x))`, the best point
/// evaluated.
pub fn brent(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    max_evals: usize,
) -> (f64, f64) {
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 1..max_evals {
        let xm = 0.5 * (a + b);
        let tol1 = tol;
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // A parabola through x, w, v.
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let e_prev = e;
            e = d;
            if p.abs() < (0.5 * q * e_prev).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Smooth minima, against the analytic argmin: within the tolerance, in far fewer
    /// evaluations than golden section needs for the same bracket (≈ 30).
    #[test]
    fn finds_smooth_minima_quickly() {
        for (c, lo, hi) in [(0.3, -1.0, 2.0), (-1.2, -1.5, 1.5), (1.499, -1.5, 1.5)] {
            let mut evals = 0;
            let (x, fx) = brent(
                |t| {
                    evals += 1;
                    (t - c).powi(2) * (1.0 + 0.5 * (t - c).powi(2))
                        + 0.25 * (3.0 * (t - c)).sin().powi(2)
                },
                lo,
                hi,
                1e-7,
                60,
            );
            assert!((x - c).abs() < 1e-6, "{x} vs {c}");
            assert!(fx < 1e-11);
            assert!(evals <= 20, "{evals} evaluations");
        }
    }

    /// A minimum at the bracket's end and a flat function: it stays in the bracket and
    /// stops within the evaluation budget.
    #[test]
    fn ends_and_flat_functions() {
        let (x, _) = brent(|t| t, 0.0, 1.0, 1e-7, 60);
        assert!(x < 1e-6, "{x}");
        let mut evals = 0;
        let (x, _) = brent(
            |_| {
                evals += 1;
                1.0
            },
            0.0,
            1.0,
            1e-7,
            25,
        );
        assert!((0.0..=1.0).contains(&x) && evals <= 25);
    }
}
