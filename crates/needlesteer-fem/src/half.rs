//! Half-precision storage of the preconditioner's Cholesky factor, and the dense
//! kernels of its triangular solves.
//!
//! Applying the factor streams all of it twice (a forward and a backward solve), a
//! few times per step; on the 16-cell mesh the factor is 6.2 million entries, far
//! beyond a core's L2 cache, so the solves read it from the shared cache or memory,
//! and the kernels are written to keep that stream going rather than wait on chains
//! of dependent operations (the diagonal blocks in blocks of four columns forward and
//! of eight backward, several columns' dot products at once). Stored in IEEE
//! binary16 (`u16` bits: 1 sign, 5 exponent, 10 mantissa bits, relative rounding
//! `2⁻¹¹ ≈ 4.9·10⁻⁴`) it reads half the bytes of single precision. The arithmetic
//! stays single precision: each entry is widened as it is read, and the conjugate
//! gradients around the solves work in double precision, so the rounding only makes
//! the preconditioner a slightly worse approximation of `A⁻¹` (in the Figure 8 trial
//! 3.36 instead of 3.30 iterations per step at 8 cells, 3.89 instead of 3.81 at 12,
//! 5.07 instead of 4.97 at 16).
//!
//! The factor is scaled by a power of two `2⁻ᵏ` before rounding so that its largest
//! entry lies in `[2¹³, 2¹⁴]`, well inside binary16's range (largest finite 65504) and
//! with normal numbers down to `3.7·10⁻⁹` of it; `(L Lᵀ)⁻¹ = 2⁻²ᵏ (L̃ L̃ᵀ)⁻¹` exactly.
//!
//! The kernels come in two forms with the same arithmetic, bit for bit: AVX2 with FMA
//! and F16C, chosen at run time where the processor has them, and a portable scalar
//! form. Every sum has a fixed order: an *axpy* `y_i ← fma(a_i, s, y_i)` element by
//! element, a *dot* product over eight lanes (`i mod 8`, the last eight zero-padded)
//! reduced as `((l₀+l₄)+(l₂+l₆))+((l₁+l₅)+(l₃+l₇))`.

/// Whether this processor runs the vector kernels (AVX2, FMA and F16C).
pub(crate) fn simd_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("f16c")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `x` rounded to the nearest binary16 (ties to even; overflow to infinity, NaN
/// kept), as its bits.
pub(crate) fn to_half(x: f32) -> u16 {
    let bits = x.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let abs = bits & 0x7fff_ffff;
    if abs >= 0x7f80_0000 {
        // Infinity, or NaN (kept quiet).
        return sign | 0x7c00 | if abs > 0x7f80_0000 { 0x0200 } else { 0 };
    }
    if abs >= 0x477f_f000 {
        // 65520 and above round to infinity.
        return sign | 0x7c00;
    }
    if abs < 0x3880_0000 {
        // Below 2⁻¹⁴: a subnormal (or zero) in units of 2⁻²⁴; the scaling is exact,
        // and a round up to 2¹⁰ units is the smallest normal's encoding.
        let units = (f32::from_bits(abs) * 16_777_216.0).round_ties_even();
        return sign | units as u16;
    }
    let exponent = (abs >> 23) - 112;
    let mantissa = abs & 0x007f_ffff;
    let mut h = (exponent << 10) | (mantissa >> 13);
    let rest = mantissa & 0x1fff;
    if rest > 0x1000 || (rest == 0x1000 && h & 1 == 1) {
        // A carry into the exponent is the right rounding too.
        h += 1;
    }
    sign | h as u16
}

/// The binary16 with bits `h`, widened (exactly).
pub(crate) fn from_half(h: u16) -> f32 {
    let sign = u32::from(h & 0x8000) << 16;
    let exponent = u32::from((h >> 10) & 0x1f);
    let mantissa = u32::from(h & 0x03ff);
    let magnitude = match exponent {
        0 => mantissa as f32 * f32::from_bits(0x3380_0000), // units of 2⁻²⁴
        31 => f32::from_bits(0x7f80_0000 | (mantissa << 13)),
        _ => f32::from_bits(((exponent + 112) << 23) | (mantissa << 13)),
    };
    f32::from_bits(sign | magnitude.to_bits())
}

/// A supernodal factor's values in binary16, scaled by `2⁻ᵏ`, with the kernels to
/// solve with it.
pub(crate) struct HalfValues {
    values: Vec<u16>,
    /// `k`: the stored values are `2⁻ᵏ L`.
    scale_exponent: i32,
    simd: bool,
}

impl HalfValues {
    /// Storage for `len` values, the kernels chosen for this processor.
    pub(crate) fn new(len: usize) -> Self {
        Self::with_kernels(len, simd_available())
    }

    /// Storage for `len` values with the vector kernels if `simd` (and available) or
    /// the scalar ones.
    pub(crate) fn with_kernels(len: usize, simd: bool) -> Self {
        Self {
            values: vec![0; len],
            scale_exponent: 0,
            simd: simd && simd_available(),
        }
    }

    /// Stores `values` (the same length), scaled and rounded (see the module
    /// documentation).
    pub(crate) fn store(&mut self, values: &[f32]) {
        debug_assert_eq!(values.len(), self.values.len());
        let largest = values.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        self.scale_exponent = if largest.is_finite() && largest > 0.0 {
            // The exponent e with 2^(e−1) ≤ largest < 2^e (for a normal largest), from
            // the bits; k = e − 14, kept within ±126 so that 2⁻ᵏ is a normal f32.
            let e = ((largest.to_bits() >> 23) as i32) - 126;
            (e - 14).clamp(-126, 126)
        } else {
            0
        };
        let scale = power_of_two(-self.scale_exponent);
        if self.simd {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `simd` is set only where the processor has AVX2, FMA and F16C.
            unsafe {
                avx::store(&mut self.values, values, scale)
            };
            return;
        }
        for (h, v) in self.values.iter_mut().zip(values) {
            *h = to_half(v * scale);
        }
    }

    /// The factor `2⁻²ᵏ` by which a solve with the stored values is multiplied to be
    /// one with the factor itself.
    pub(crate) fn solve_scale(&self) -> f64 {
        // Exact: a power of two within f64's normal range.
        2f64.powi(-2 * self.scale_exponent)
    }

    /// The stored values (binary16 bits).
    pub(crate) fn values(&self) -> &[u16] {
        &self.values
    }

    /// The kernels' form.
    pub(crate) fn kernels(&self) -> Kernels {
        Kernels { simd: self.simd }
    }
}

/// `2ᵉ`, exactly, for `|e| ≤ 126`.
fn power_of_two(e: i32) -> f32 {
    debug_assert!(e.abs() <= 126);
    f32::from_bits(((e + 127) as u32) << 23)
}

/// The dense kernels of a supernode, vector or scalar (the same results).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Kernels {
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    simd: bool,
}

impl Kernels {
    /// The forward part of supernode with `size` columns stored column-major in `node`
    /// (`rows = node.len() / size` rows: the diagonal block, then the rows below):
    /// `x ← L_d⁻¹ x` (`x` the supernode's `size` entries) and `below ← L_b x` (`below`
    /// of the `rows − size` rows below).
    pub(crate) fn forward(&self, node: &[u16], size: usize, x: &mut [f32], below: &mut [f32]) {
        #[cfg(target_arch = "x86_64")]
        if self.simd {
            // SAFETY: `simd` is set only where the processor has AVX2, FMA and F16C.
            return unsafe { avx::forward(node, size, x, below) };
        }
        scalar::forward(node, size, x, below);
    }

    /// The backward part of the same supernode: `x ← L_d⁻ᵀ (x − L_bᵀ below)`.
    pub(crate) fn backward(&self, node: &[u16], size: usize, x: &mut [f32], below: &[f32]) {
        #[cfg(target_arch = "x86_64")]
        if self.simd {
            // SAFETY: as in `forward`.
            return unsafe { avx::backward(node, size, x, below) };
        }
        scalar::backward(node, size, x, below);
    }
}

/// The supernode's forward and backward parts over a module's `axpy`, `axpy4`, `dot`
/// and `dots` (the same loops for the vector and the scalar kernels).
macro_rules! node_kernels {
    ($(#[$feature:meta] $unsafety:ident)?) => {
        $(#[$feature])?
        #[allow(unused_unsafe)]
        pub(super) $($unsafety)? fn forward(node: &[u16], size: usize, x: &mut [f32], below: &mut [f32]) {
            let rows = node.len() / size;
            // The diagonal block four columns at a time: the 4 × 4 triangle column by
            // column, then its columns' updates of the rows below it in one pass
            // (`axpy4`). Each entry takes the same fused multiply-adds in the same
            // (column) order as one axpy per column, which would wait at every column
            // for its diagonal entry and run a scalar tail.
            let mut j = 0;
            while j + 4 <= size {
                for k in j..j + 4 {
                    let col = &node[k * rows..(k + 1) * rows];
                    let xk = x[k] / unsafe { from_half(col[k]) };
                    x[k] = xk;
                    for i in k + 1..j + 4 {
                        x[i] = unsafe { from_half(col[i]) }.mul_add(-xk, x[i]);
                    }
                }
                let s = [-x[j], -x[j + 1], -x[j + 2], -x[j + 3]];
                let block = &node[j * rows..(j + 4) * rows];
                unsafe { axpy4(block, rows, j + 4, s, &mut x[j + 4..size]) };
                j += 4;
            }
            for j in j..size {
                let col = &node[j * rows..(j + 1) * rows];
                let xj = x[j] / unsafe { from_half(col[j]) };
                x[j] = xj;
                unsafe { axpy(&col[j + 1..size], -xj, &mut x[j + 1..size]) };
            }
            let m = rows - size;
            let below = &mut below[..m];
            below.fill(0.0);
            let mut j = 0;
            while j + 4 <= size {
                let block = &node[j * rows..(j + 4) * rows];
                unsafe { axpy4(block, rows, size, [x[j], x[j + 1], x[j + 2], x[j + 3]], below) };
                j += 4;
            }
            for j in j..size {
                unsafe { axpy(&node[j * rows + size..(j + 1) * rows], x[j], below) };
            }
        }

        $(#[$feature])?
        #[allow(unused_unsafe)]
        pub(super) $($unsafety)? fn backward(node: &[u16], size: usize, x: &mut [f32], below: &[f32]) {
            let rows = node.len() / size;
            let below = &below[..rows - size];
            // Eight columns' dot products at a time (independent chains of fused
            // multiply-adds), then four, then one.
            let mut j = 0;
            while j + 8 <= size {
                let block = &node[j * rows..(j + 8) * rows];
                let d: [f32; 8] = unsafe { dots(block, rows, size, below) };
                for k in 0..8 {
                    x[j + k] -= d[k];
                }
                j += 8;
            }
            while j + 4 <= size {
                let block = &node[j * rows..(j + 4) * rows];
                let d: [f32; 4] = unsafe { dots(block, rows, size, below) };
                for k in 0..4 {
                    x[j + k] -= d[k];
                }
                j += 4;
            }
            for j in j..size {
                x[j] -= unsafe { dot(&node[j * rows + size..(j + 1) * rows], below) };
            }
            // The diagonal block eight columns at a time from the last: the block's
            // dot products with the rows after it, solved already (eight independent
            // chains of fused multiply-adds, `dots`), then the block's own triangle
            // column by column, each entry's sum continued by fused multiply-adds. A
            // dot product per column over all the rows after it would be one chain,
            // each column waiting for the one after it.
            let mut end = size;
            while end > 0 {
                let start = end.saturating_sub(8);
                let (head, tail) = x.split_at_mut(end);
                let tail = &tail[..size - end];
                let mut d = [0.0f32; 8];
                if start + 8 == end {
                    d = unsafe { dots(&node[start * rows..end * rows], rows, end, tail) };
                } else {
                    for (k, d) in d.iter_mut().enumerate().take(end - start) {
                        let col = &node[(start + k) * rows..(start + k + 1) * rows];
                        *d = unsafe { dot(&col[end..], tail) };
                    }
                }
                for j in (start..end).rev() {
                    let col = &node[j * rows..(j + 1) * rows];
                    let mut s = d[j - start];
                    for i in j + 1..end {
                        s = unsafe { from_half(col[i]) }.mul_add(head[i], s);
                    }
                    head[j] = (head[j] - s) / unsafe { from_half(col[j]) };
                }
                end = start;
            }
        }
    };
}

/// The portable kernels.
mod scalar {
    use super::from_half;

    node_kernels!();

    fn axpy(a: &[u16], s: f32, y: &mut [f32]) {
        for (y, a) in y.iter_mut().zip(a) {
            *y = from_half(*a).mul_add(s, *y);
        }
    }

    fn axpy4(block: &[u16], rows: usize, skip: usize, s: [f32; 4], y: &mut [f32]) {
        for (k, s) in s.into_iter().enumerate() {
            axpy(&block[k * rows + skip..(k + 1) * rows], s, y);
        }
    }

    fn dot(a: &[u16], b: &[f32]) -> f32 {
        let n = a.len().min(b.len());
        let mut lanes = [0.0f32; 8];
        for start in (0..n).step_by(8) {
            for k in 0..8 {
                // Past the end, the zero padding of the vector kernel.
                let (x, y) = match start + k < n {
                    true => (from_half(a[start + k]), b[start + k]),
                    false => (0.0, 0.0),
                };
                lanes[k] = x.mul_add(y, lanes[k]);
            }
        }
        let l = lanes;
        ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]))
    }

    fn dots<const K: usize>(block: &[u16], rows: usize, skip: usize, b: &[f32]) -> [f32; K] {
        std::array::from_fn(|k| dot(&block[k * rows + skip..(k + 1) * rows], b))
    }
}

/// The AVX2 + FMA + F16C kernels (the same arithmetic as [`scalar`]).
#[cfg(target_arch = "x86_64")]
mod avx {
    use super::to_half;
    use std::arch::x86_64::*;

    node_kernels!(#[target_feature(enable = "avx2,fma,f16c")] unsafe);

    /// Eight binary16 at `p`, widened.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn load8(p: *const u16) -> __m256 {
        _mm256_cvtph_ps(_mm_loadu_si128(p.cast()))
    }

    /// The lanes' sum in the module's order.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn reduce(v: __m256) -> f32 {
        // (l0+l4, l1+l5, l2+l6, l3+l7), then (.. + l2+l6, .. + l3+l7), then the two.
        let s4 = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps::<1>(v));
        let s2 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
        let s1 = _mm_add_ss(s2, _mm_shuffle_ps::<0b01>(s2, s2));
        _mm_cvtss_f32(s1)
    }

    #[target_feature(enable = "avx2,fma,f16c")]
    pub(super) unsafe fn store(out: &mut [u16], values: &[f32], scale: f32) {
        let n = out.len().min(values.len());
        let body = n - n % 8;
        let s = _mm256_set1_ps(scale);
        for i in (0..body).step_by(8) {
            let v = _mm256_mul_ps(_mm256_loadu_ps(values.as_ptr().add(i)), s);
            let h = _mm256_cvtps_ph::<_MM_FROUND_TO_NEAREST_INT>(v);
            _mm_storeu_si128(out.as_mut_ptr().add(i).cast(), h);
        }
        for i in body..n {
            out[i] = to_half(values[i] * scale);
        }
    }

    /// The binary16 `h`, widened by the processor (exactly, as [`super::from_half`]).
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn from_half(h: u16) -> f32 {
        _mm_cvtss_f32(_mm_cvtph_ps(_mm_cvtsi32_si128(i32::from(h))))
    }

    /// The first `n < 8` binary16 at `p`, widened, zeros after. Built in a register
    /// (not through a buffer in memory, whose narrow stores a wide load cannot take
    /// over without a stall).
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn load_partial(p: *const u16, n: usize) -> __m256 {
        let h = |i: usize| if i < n { *p.add(i) as i16 } else { 0 };
        let v = _mm_setr_epi16(h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7));
        _mm256_cvtph_ps(v)
    }

    /// The mask of the first `n < 8` lanes.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn first_lanes(n: usize) -> __m256i {
        _mm256_cmpgt_epi32(
            _mm256_set1_epi32(n as i32),
            _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
        )
    }

    /// The first `n < 8` f32 at `p`, zeros after.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn load_partial_f32(p: *const f32, n: usize) -> __m256 {
        _mm256_maskload_ps(p, first_lanes(n))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn axpy(a: &[u16], s: f32, y: &mut [f32]) {
        let n = a.len().min(y.len());
        let body = n - n % 8;
        let sv = _mm256_set1_ps(s);
        let (pa, py) = (a.as_ptr(), y.as_mut_ptr());
        for i in (0..body).step_by(8) {
            let r = _mm256_fmadd_ps(load8(pa.add(i)), sv, _mm256_loadu_ps(py.add(i)));
            _mm256_storeu_ps(py.add(i), r);
        }
        // The last few one by one, the same fused multiply-add per entry: a masked
        // store there would stall the next column's read of its first entry.
        for i in body..n {
            *py.add(i) = from_half(*pa.add(i)).mul_add(s, *py.add(i));
        }
    }

    /// Four axpys, column by column: the columns of `block` (`rows` each) from row
    /// `skip` on.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn axpy4(block: &[u16], rows: usize, skip: usize, s: [f32; 4], y: &mut [f32]) {
        assert!(block.len() >= 4 * rows && skip <= rows);
        let n = (rows - skip).min(y.len());
        let body = n - n % 8;
        let sv = s.map(|s| _mm256_set1_ps(s));
        let pa = [0, 1, 2, 3].map(|k| block.as_ptr().add(k * rows + skip));
        let py = y.as_mut_ptr();
        for i in (0..body).step_by(8) {
            let mut r = _mm256_loadu_ps(py.add(i));
            for k in 0..4 {
                r = _mm256_fmadd_ps(load8(pa[k].add(i)), sv[k], r);
            }
            _mm256_storeu_ps(py.add(i), r);
        }
        for i in body..n {
            let mut r = *py.add(i);
            for k in 0..4 {
                r = from_half(*pa[k].add(i)).mul_add(s[k], r);
            }
            *py.add(i) = r;
        }
    }

    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn dot(a: &[u16], b: &[f32]) -> f32 {
        let n = a.len().min(b.len());
        let body = n - n % 8;
        let mut acc = _mm256_setzero_ps();
        for i in (0..body).step_by(8) {
            acc = _mm256_fmadd_ps(
                load8(a.as_ptr().add(i)),
                _mm256_loadu_ps(b.as_ptr().add(i)),
                acc,
            );
        }
        if body < n {
            let k = n - body;
            acc = _mm256_fmadd_ps(
                load_partial(a.as_ptr().add(body), k),
                load_partial_f32(b.as_ptr().add(body), k),
                acc,
            );
        }
        reduce(acc)
    }

    /// `K` dot products of the columns of `block` (`rows` each) from row `skip` on
    /// with `b`, side by side (independent chains of fused multiply-adds).
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    unsafe fn dots<const K: usize>(block: &[u16], rows: usize, skip: usize, b: &[f32]) -> [f32; K] {
        assert!(block.len() >= K * rows && skip <= rows);
        let n = (rows - skip).min(b.len());
        let body = n - n % 8;
        let mut acc = [_mm256_setzero_ps(); K];
        let pa: [*const u16; K] = std::array::from_fn(|k| block.as_ptr().add(k * rows + skip));
        for i in (0..body).step_by(8) {
            let bv = _mm256_loadu_ps(b.as_ptr().add(i));
            for k in 0..K {
                acc[k] = _mm256_fmadd_ps(load8(pa[k].add(i)), bv, acc[k]);
            }
        }
        if body < n {
            let m = n - body;
            let bv = load_partial_f32(b.as_ptr().add(body), m);
            for k in 0..K {
                acc[k] = _mm256_fmadd_ps(load_partial(pa[k].add(body), m), bv, acc[k]);
            }
        }
        acc.map(|a| reduce(a))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_pcg::Pcg64;

    /// Every binary16 widens and rounds back to itself (NaNs to a NaN), and the
    /// rounding of any f32 is the nearest binary16, checked in f64 against the two
    /// neighbours of the result.
    #[test]
    fn conversions_round_to_nearest_even() {
        for h in 0..=u16::MAX {
            let f = from_half(h);
            if f.is_nan() {
                assert!(from_half(to_half(f)).is_nan());
            } else {
                assert_eq!(to_half(f), h, "{h:#06x} -> {f:e}");
            }
        }
        let mut rng = Pcg64::seed_from_u64(7);
        for _ in 0..200_000 {
            let x = f32::from_bits(rng.random_range(0..0x4780_0000u32))
                * if rng.random::<bool>() { 1.0 } else { -1.0 };
            let h = to_half(x);
            let got = f64::from(from_half(h));
            let err = (got - f64::from(x)).abs();
            for nb in [h.wrapping_sub(1), h.wrapping_add(1)] {
                let other = f64::from(from_half(nb));
                if other.is_finite() && (other.signum() == got.signum() || other == 0.0) {
                    let e2 = (other - f64::from(x)).abs();
                    assert!(
                        err < e2 || (err == e2 && h & 1 == 0),
                        "{x:e}: {got:e} vs {other:e}"
                    );
                }
            }
        }
        assert_eq!(to_half(65519.0), 0x7bff);
        assert_eq!(to_half(65520.0), 0x7c00);
        assert_eq!(to_half(f32::from_bits(0x3380_0000)), 1); // 2⁻²⁴
        assert_eq!(to_half(f32::from_bits(0x3300_0000)), 0); // 2⁻²⁵ ties to even (0)
    }

    /// The stored values are the factor times an exact power of two that puts its
    /// largest entry in `[2¹³, 2¹⁴]`, and the solve scale is that power squared.
    #[test]
    fn storage_scales_the_largest_entry_into_range() {
        for largest in [3.378_f32, 1e-9, 4096.0, 16384.0, 7e12, 1e-30, 3e38] {
            let values = [0.5 * largest, -largest, 0.0, 1e-3 * largest];
            let mut h = HalfValues::with_kernels(values.len(), false);
            h.store(&values);
            let stored: Vec<f32> = h.values().iter().map(|v| from_half(*v)).collect();
            let top = stored.iter().fold(0.0f32, |m, v| m.max(v.abs()));
            assert!((8192.0..=16384.0).contains(&top), "{largest}: {top}");
            let factor = h.solve_scale().sqrt() as f32;
            assert_eq!(factor.to_bits() & 0x007f_ffff, 0, "a power of two");
            for (s, v) in stored.iter().zip(values) {
                assert_eq!(*s, from_half(to_half(v * factor)));
            }
        }
    }

    /// The processor's conversion (F16C) and the portable one agree on every value.
    #[test]
    fn vector_storage_matches_the_portable_rounding() {
        if !simd_available() {
            return;
        }
        let mut rng = Pcg64::seed_from_u64(8);
        let values: Vec<f32> = (0..100_003)
            .map(|_| {
                f32::from_bits(rng.random_range(0..0x4780_0000u32))
                    * if rng.random::<bool>() { 1.0 } else { -1.0 }
            })
            .collect();
        let (mut v, mut s) = (
            HalfValues::with_kernels(values.len(), true),
            HalfValues::with_kernels(values.len(), false),
        );
        v.store(&values);
        s.store(&values);
        assert!(v.simd && !s.simd);
        assert_eq!(v.values(), s.values());
        assert_eq!(v.solve_scale(), s.solve_scale());
    }

    /// A random dense lower-triangular supernode: the forward then backward kernels
    /// solve `L Lᵀ x = b` to binary16 accuracy of `L` (checked in f64 against the
    /// stored, rounded values), and the vector and scalar kernels agree bit for bit.
    #[test]
    fn kernels_solve_a_supernode_and_agree_bit_for_bit() {
        let mut rng = Pcg64::seed_from_u64(9);
        for (size, below) in [(1, 0), (3, 5), (7, 17), (12, 40), (33, 9)] {
            let rows = size + below;
            let mut l = vec![0.0f32; rows * size];
            for j in 0..size {
                l[j * rows + j] = rng.random_range(1.0..2.0);
                for i in j + 1..rows {
                    l[j * rows + i] = rng.random_range(-0.3..0.3) / size as f32;
                }
            }
            let mut results = Vec::new();
            for simd in [false, true] {
                let mut hv = HalfValues::with_kernels(l.len(), simd);
                hv.store(&l);
                let k = hv.kernels();
                let b: Vec<f32> = (0..size).map(|i| (i as f32 * 0.37).sin()).collect();
                let mut x = b.clone();
                let mut tmp = vec![0.0f32; below];
                k.forward(hv.values(), size, &mut x, &mut tmp);
                // The stored (scaled, rounded) factor, in f64.
                let lh: Vec<f64> = hv
                    .values()
                    .iter()
                    .map(|h| f64::from(from_half(*h)))
                    .collect();
                // Each row to single-precision rounding of its terms' magnitudes.
                let close = |terms: &[f64], want: f64, what: &str| {
                    let got: f64 = terms.iter().sum();
                    let size: f64 = terms.iter().map(|t| t.abs()).sum::<f64>() + want.abs();
                    assert!((got - want).abs() <= 1e-6 * size, "{what}: {got} vs {want}");
                };
                // Forward: L_d x = b and tmp = L_b x.
                for i in 0..size {
                    let terms: Vec<f64> = (0..=i)
                        .map(|j| lh[j * rows + i] * f64::from(x[j]))
                        .collect();
                    close(&terms, f64::from(b[i]), "forward");
                }
                for i in 0..below {
                    let terms: Vec<f64> = (0..size)
                        .map(|j| lh[j * rows + size + i] * f64::from(x[j]))
                        .collect();
                    close(&terms, f64::from(tmp[i]), "below");
                }
                let y = x.clone();
                let g: Vec<f32> = (0..below).map(|i| (i as f32 * 0.11).cos()).collect();
                k.backward(hv.values(), size, &mut x, &g);
                // Backward: L_dᵀ x + L_bᵀ g = y.
                for j in 0..size {
                    let mut terms: Vec<f64> = (j..size)
                        .map(|i| lh[j * rows + i] * f64::from(x[i]))
                        .collect();
                    terms.extend((0..below).map(|i| lh[j * rows + size + i] * f64::from(g[i])));
                    close(&terms, f64::from(y[j]), "backward");
                }
                results.push((x, tmp));
            }
            if simd_available() {
                let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&results[0].0), bits(&results[1].0), "size {size}");
                assert_eq!(bits(&results[0].1), bits(&results[1].1), "size {size}");
            }
        }
    }

    /// The kernels' arithmetic, bit for bit, against a reference written one column
    /// at a time. Forward: `x_j ← x_j / L_jj` then `x_i ← fma(L_ij, −x_j, x_i)` for
    /// the rows below it and `below_i ← fma(L_ij, x_j, below_i)` from zero, column
    /// after column. Backward: each column's dot product with the rows below the
    /// supernode subtracted; then the diagonal block in blocks of eight columns from
    /// the last (the first block the remainder), each column's dot product with the
    /// rows after its block, continued by `s ← fma(L_ij, x_i, s)` over the block's rows
    /// after it, `x_j ← (x_j − s) / L_jj`. Dot products are over eight lanes (`i mod
    /// 8`) reduced in the module's order. Sizes around the blocks of four and eight
    /// columns, both kernel forms. Pins the blocked forms to the order they define.
    #[test]
    fn kernels_keep_their_defined_arithmetic() {
        fn dot(a: &[f32], b: &[f32]) -> f32 {
            let mut lanes = [0.0f32; 8];
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                lanes[i % 8] = x.mul_add(*y, lanes[i % 8]);
            }
            let l = lanes;
            ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]))
        }
        let mut rng = Pcg64::seed_from_u64(10);
        for size in (1..=13).chain([16, 17, 23, 40]) {
            for below in [0, 3, 8, 21] {
                let rows = size + below;
                let mut l = vec![0.0f32; rows * size];
                for j in 0..size {
                    l[j * rows + j] = rng.random_range(1.0..2.0);
                    for i in j + 1..rows {
                        l[j * rows + i] = rng.random_range(-0.5..0.5);
                    }
                }
                let b: Vec<f32> = (0..size).map(|_| rng.random_range(-1.0..1.0)).collect();
                let g: Vec<f32> = (0..below).map(|_| rng.random_range(-1.0..1.0)).collect();
                for simd in [false, true] {
                    let mut hv = HalfValues::with_kernels(l.len(), simd);
                    hv.store(&l);
                    let lh: Vec<f32> = hv.values().iter().map(|h| from_half(*h)).collect();
                    let col = |j: usize| &lh[j * rows..(j + 1) * rows];
                    // The reference, one column at a time.
                    let mut x = b.clone();
                    let mut tmp = vec![0.0f32; below];
                    for j in 0..size {
                        x[j] /= col(j)[j];
                        for i in j + 1..size {
                            x[i] = col(j)[i].mul_add(-x[j], x[i]);
                        }
                    }
                    for (j, xj) in x.iter().enumerate() {
                        for (t, a) in tmp.iter_mut().zip(&col(j)[size..]) {
                            *t = a.mul_add(*xj, *t);
                        }
                    }
                    let forward = (x.clone(), tmp);
                    for (j, xj) in x.iter_mut().enumerate() {
                        *xj -= dot(&col(j)[size..], &g);
                    }
                    let mut end = size;
                    while end > 0 {
                        let start = end.saturating_sub(8);
                        for j in (start..end).rev() {
                            let mut s = dot(&col(j)[end..size], &x[end..size]);
                            for (a, xi) in col(j)[j + 1..end].iter().zip(&x[j + 1..end]) {
                                s = a.mul_add(*xi, s);
                            }
                            x[j] = (x[j] - s) / col(j)[j];
                        }
                        end = start;
                    }
                    let k = hv.kernels();
                    let mut got = b.clone();
                    let mut got_below = vec![0.0f32; below];
                    k.forward(hv.values(), size, &mut got, &mut got_below);
                    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    let case = format!("size {size}, below {below}, simd {simd}");
                    assert_eq!(bits(&got), bits(&forward.0), "forward, {case}");
                    assert_eq!(bits(&got_below), bits(&forward.1), "below, {case}");
                    k.backward(hv.values(), size, &mut got, &g);
                    assert_eq!(bits(&got), bits(&x), "backward, {case}");
                }
            }
        }
    }
}
