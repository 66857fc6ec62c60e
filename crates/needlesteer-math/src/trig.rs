//! Sine and cosine together, in plain IEEE arithmetic: the same bits on every platform,
//! and a short, fixed instruction path for the controller's real-time loop.
//!
//! The method is the classic one of fdlibm (Sun Microsystems, 1993), which most C
//! libraries descend from:
//!
//! * **Reduction.** `x = n π/2 + y` with `n = round(2x/π)` and `y = y₀ + y₁` a
//!   double-double, by Cody and Waite's method: `π/2` split into three parts of 33 bits
//!   (each product `n · part` is exact for `|n| < 2²⁰`), using the second and third parts
//!   only when the first leaves too few significant bits (`y` near a multiple of
//!   `π/2`).
//! * **Kernels.** On `|y| ≤ π/4`, minimax polynomials of degree 13 (sine) and 14
//!   (cosine), with the tail `y₁` entering to first order.
//! * **Quadrant.** `n mod 4` permutes and negates the pair.
//!
//! Both results are within one unit in the last place of the true values. Arguments of
//! magnitude `2²⁰ π/2 ≈ 1.6e6` or more, and non-finite ones, go to the standard
//! library's `sin_cos` (whose results may differ across platforms in the last place).
//! Angles in radians.

// The constants are the published decimal expansions, kept as printed.
#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

/// `1.5 · 2⁵²`: adding and subtracting it rounds to the nearest integer.
const TO_INT: f64 = 6_755_399_441_055_744.0;
const PIO2_1: f64 = 1.57079632673412561417e+00; // first 33 bits of π/2
const PIO2_1T: f64 = 6.07710050650619224932e-11; // π/2 − PIO2_1
const PIO2_2: f64 = 6.07710050630396597660e-11; // second 33 bits of π/2
const PIO2_2T: f64 = 2.02226624879595063154e-21; // π/2 − (PIO2_1 + PIO2_2)
const PIO2_3: f64 = 2.02226624871116645580e-21; // third 33 bits of π/2
const PIO2_3T: f64 = 8.47842766036889956997e-32; // π/2 − (PIO2_1 + PIO2_2 + PIO2_3)
/// Below this magnitude the reduction above is exact enough; `2²⁰ π/2`.
const MEDIUM: f64 = 1647099.3446911745;

const S1: f64 = -1.66666666666666324348e-01;
const S2: f64 = 8.33333333332248946124e-03;
const S3: f64 = -1.98412698298579493134e-04;
const S4: f64 = 2.75573137070700676789e-06;
const S5: f64 = -2.50507602534068634195e-08;
const S6: f64 = 1.58969099521155010221e-10;

const C1: f64 = 4.16666666666666019037e-02;
const C2: f64 = -1.38888888888741095749e-03;
const C3: f64 = 2.48015872894767294178e-05;
const C4: f64 = -2.75573143513906633035e-07;
const C5: f64 = 2.08757232129817482790e-09;
const C6: f64 = -1.13596475577881948265e-11;

/// `sin(y₀ + y₁)` for `|y₀| ≤ π/4`, `|y₁|` below half an ulp of `y₀`.
#[inline]
fn kernel_sin(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// `cos(y₀ + y₁)` for `|y₀| ≤ π/4`, `|y₁|` below half an ulp of `y₀`.
#[inline]
fn kernel_cos(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// The biased binary exponent of `x`.
#[inline]
fn exponent(x: f64) -> i64 {
    ((x.to_bits() >> 52) & 0x7ff) as i64
}

/// `(sin x, cos x)`, each within one ulp; bit-identical on every IEEE-754 platform for
/// `|x| < 2²⁰ π/2`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= std::f64::consts::FRAC_PI_4 {
        return (kernel_sin(x, 0.0), kernel_cos(x, 0.0));
    }
    // Large or not finite (NaN fails every comparison).
    if x.abs() >= MEDIUM || x.is_nan() {
        return x.sin_cos();
    }
    let f = (x * std::f64::consts::FRAC_2_PI + TO_INT) - TO_INT;
    let n = f as i64;
    let mut r = x - f * PIO2_1;
    let mut w = f * PIO2_1T;
    let mut y0 = r - w;
    let ex = exponent(x);
    if ex - exponent(y0) > 16 {
        // y is near a multiple of π/2: the next 33 bits of π/2.
        let t = r;
        w = f * PIO2_2;
        r = t - w;
        w = f * PIO2_2T - ((t - r) - w);
        y0 = r - w;
        if ex - exponent(y0) > 49 {
            let t = r;
            w = f * PIO2_3;
            r = t - w;
            w = f * PIO2_3T - ((t - r) - w);
            y0 = r - w;
        }
    }
    let y1 = (r - y0) - w;
    let (s, c) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Distance in units in the last place between two finite floats of one sign, or
    /// the absolute difference in ulps of 1e-300 near zero.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let key = |x: f64| {
            let i = x.to_bits() as i64;
            if i < 0 {
                i64::MIN - i
            } else {
                i
            }
        };
        (key(a) - key(b)).unsigned_abs()
    }

    /// Both within 2 ulps of the standard library's (each is within one of the truth).
    fn check(x: f64) -> Result<(), TestCaseError> {
        let (s, c) = sin_cos(x);
        let (s0, c0) = x.sin_cos();
        prop_assert!(ulps(s, s0) <= 2, "sin({x:e}) = {s:e}, std {s0:e}");
        prop_assert!(ulps(c, c0) <= 2, "cos({x:e}) = {c:e}, std {c0:e}");
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        #[test]
        fn matches_the_standard_library_near_zero(x in -4.0f64..4.0) {
            check(x)?;
        }

        #[test]
        fn matches_the_standard_library_far_out(x in -2.0e6f64..2.0e6) {
            check(x)?;
        }

        /// Near multiples of π/2, where the reduction cancels most bits.
        #[test]
        fn matches_near_multiples_of_half_pi(k in -600_000i64..600_000, e in -1e-9f64..1e-9) {
            check(k as f64 * std::f64::consts::FRAC_PI_2 + e)?;
        }
    }

    #[test]
    fn special_values() {
        for x in [
            0.0,
            -0.0,
            1e-300,
            -5e-324,
            std::f64::consts::FRAC_PI_4,
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::PI,
            1e6,
            MEDIUM,
            1e300,
        ] {
            check(x).unwrap();
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }
}
