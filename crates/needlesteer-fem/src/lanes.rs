//! The element pass on four elements at once (SI units).
//!
//! [`Lanes`] holds one `f64` per element and rounds every operation as the `f64`
//! operation of each lane, so the written-out formulas of [`crate::element`] (generic
//! over [`Real`]) give each element the results of its own scalar pass, bit for bit,
//! while the processor works on the four elements in the same instructions (AVX where
//! the processor has it, chosen at run time through `pulp`; SSE2 otherwise).
//!
//! [`corotated4`] is [`Tet::deformation_gradient`], [`Tet::rotation_from`] and
//! [`Tet::corotated`] for four elements. The polar iteration runs in step on all four:
//! an element leaves it when its step changes `X` by less than `10⁻⁷`, as in the
//! scalar loop. An element that the scalar loop would treat otherwise (`det F < 0.2`,
//! a scaled Newton step at `|det X − 1| > ½`, a vanishing or NaN `det X`, no
//! convergence in 12 steps) leaves the lanes and takes the scalar pass whole.

use crate::element::{
    cofactor_rows, determinant, matrix, mul, stress_terms, tmul, Corotated, Real, RestTerms, Rows,
};
use crate::Tet;
use nalgebra::{Matrix3, Point3, Vector3};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// How many elements [`corotated4`] takes.
pub(crate) const LANES: usize = 4;

/// One `f64` per element, each operation that lane's `f64` operation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes(pub [f64; LANES]);

impl Lanes {
    /// Lane `l` holds `f(l)`.
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        Self([f(0), f(1), f(2), f(3)])
    }

    /// `|x|` in each lane.
    #[inline(always)]
    fn abs(self) -> Self {
        let a = self.0;
        Self([a[0].abs(), a[1].abs(), a[2].abs(), a[3].abs()])
    }

    /// [`f64::max`] in each lane (the other lane where one is NaN).
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        let (a, b) = (self.0, other.0);
        Self([
            a[0].max(b[0]),
            a[1].max(b[1]),
            a[2].max(b[2]),
            a[3].max(b[3]),
        ])
    }

    /// `self` in the lanes where `keep` holds, `other` elsewhere.
    #[inline(always)]
    fn select(self, keep: [bool; LANES], other: Self) -> Self {
        let (a, b) = (self.0, other.0);
        Self([
            if keep[0] { a[0] } else { b[0] },
            if keep[1] { a[1] } else { b[1] },
            if keep[2] { a[2] } else { b[2] },
            if keep[3] { a[3] } else { b[3] },
        ])
    }
}

// Written out lane by lane (no closures or iterators), so that the operations stay
// inlined into the element pass, which the compiler vectorizes.
macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Lanes {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                let (a, b) = (self.0, other.0);
                Self([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl Neg for Lanes {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let a = self.0;
        Self([-a[0], -a[1], -a[2], -a[3]])
    }
}

impl Real for Lanes {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; LANES])
    }
}

/// Lane `l` of a matrix of lanes.
#[inline(always)]
fn lane(m: &Rows<Lanes>, l: usize) -> Rows {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = m[i][j].0[l];
        }
    }
    out
}

/// A matrix of lanes, lane `l` of entry `(i, j)` being `m(l, i, j)`.
#[inline(always)]
fn gather(m: impl Fn(usize, usize, usize) -> f64) -> Rows<Lanes> {
    let mut out = [[Lanes::splat(0.0); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = Lanes::from_fn(|l| m(l, i, j));
        }
    }
    out
}

/// The edge matrices `[p_1 − p_0, p_2 − p_0, p_3 − p_0]` (columns) of four elements,
/// `p(l, n, i)` coordinate `i` of node `n` of element `l`.
#[inline(always)]
fn edges(p: impl Fn(usize, usize, usize) -> f64) -> Rows<Lanes> {
    gather(|l, i, k| p(l, k + 1, i) - p(l, 0, i))
}

/// Node `a`'s vector of lane `l`.
#[inline(always)]
fn node(m: &[[Lanes; 3]; 4], a: usize, l: usize) -> Vector3<f64> {
    Vector3::new(m[a][0].0[l], m[a][1].0[l], m[a][2].0[l])
}

/// The rotation and the corotated quantities of four elements `tets` at node positions
/// `x` and velocities `v` (one array per element, in its node order), each polar
/// iteration warm-started at its element's `guesses`: what
/// `Tet::rotation_from(&F, guess)` and `Tet::corotated(&F, v, &R)` give with
/// `F = t.deformation_gradient(x)`, bit for bit, handed to `sink(lane, R, corotated)`
/// lane after lane.
#[inline(always)]
pub(crate) fn corotated4(
    tets: [&Tet; LANES],
    x: &[[Point3<f64>; 4]; LANES],
    v: &[[Vector3<f64>; 4]; LANES],
    guesses: [&Matrix3<f64>; LANES],
    mut sink: impl FnMut(usize, Matrix3<f64>, &Corotated),
) {
    let dm_inv = gather(|l, i, j| tets[l].dm_inv[(i, j)]);
    let f = mul(&edges(|l, n, i| x[l][n][i]), &dm_inv);
    let det_f = determinant(&f);
    let g = gather(|l, i, j| guesses[l][(i, j)]);
    // Which elements leave the lanes for the scalar pass, and which still iterate.
    let mut scalar = [false; LANES];
    let mut active = [false; LANES];
    for l in 0..LANES {
        scalar[l] = det_f.0[l] < 0.2;
        active[l] = !scalar[l];
    }
    let mut p = tmul(&g, &f);
    for _ in 0..12 {
        if active == [false; LANES] {
            break;
        }
        let cof = cofactor_rows(&p);
        let det = p[0][0] * cof[0][0] + p[0][1] * cof[0][1] + p[0][2] * cof[0][2];
        for l in 0..LANES {
            let d = det.0[l];
            if active[l] && (d.is_nan() || d.abs() <= f64::MIN_POSITIVE || (d - 1.0).abs() > 0.5) {
                active[l] = false;
                scalar[l] = true;
            }
        }
        let c = Lanes::splat(1.0) / det;
        let mut change = Lanes::splat(0.0);
        for i in 0..3 {
            for j in 0..3 {
                let next = (p[i][j] + cof[i][j] * c) * Lanes::splat(0.5);
                change = change.max((next - p[i][j]).abs());
                p[i][j] = next.select(active, p[i][j]);
            }
        }
        for (a, change) in active.iter_mut().zip(change.0) {
            if change < 1e-7 {
                *a = false;
            }
        }
    }
    for l in 0..LANES {
        // Not converged in 12 steps.
        scalar[l] |= active[l];
    }
    let r = mul(&g, &p);
    let mut grads = [[Lanes::splat(0.0); 3]; 3];
    for (a, row) in grads.iter_mut().enumerate() {
        for (i, x) in row.iter_mut().enumerate() {
            *x = Lanes::from_fn(|l| tets[l].grads[a + 1][i]);
        }
    }
    let rest = RestTerms {
        lambda: Lanes::from_fn(|l| tets[l].lame.0),
        mu: Lanes::from_fn(|l| tets[l].lame.1),
        volume: Lanes::from_fn(|l| tets[l].volume),
        dm_inv,
        grads,
    };
    let [forces, kv, rotated] = stress_terms(&rest, &f, &edges(|l, n, i| v[l][n][i]), &r);
    for l in 0..LANES {
        if scalar[l] {
            let f_l = matrix(&lane(&f, l));
            let r = Tet::rotation_from(&f_l, guesses[l]);
            sink(l, r, &tets[l].corotated(&f_l, &v[l], &r));
            continue;
        }
        let c = Corotated {
            forces: [
                node(&forces, 0, l),
                node(&forces, 1, l),
                node(&forces, 2, l),
                node(&forces, 3, l),
            ],
            kv: [
                node(&kv, 0, l),
                node(&kv, 1, l),
                node(&kv, 2, l),
                node(&kv, 3, l),
            ],
            rotated_grads: [
                node(&rotated, 0, l),
                node(&rotated, 1, l),
                node(&rotated, 2, l),
                node(&rotated, 3, l),
            ],
            volume_ratio: det_f.0[l],
        };
        sink(l, matrix(&lane(&r, l)), &c);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Material, Mesh};
    use nalgebra::{Rotation3, Unit};
    use proptest::prelude::*;

    /// One element's state for the test: its deformation `F` (a rotation times a
    /// symmetric stretch, scaled, or a general matrix), translation and guess.
    #[derive(Debug, Clone)]
    struct Case {
        axis: [f64; 3],
        angle: f64,
        guess_angle: f64,
        stretch: [f64; 3],
        scale: f64,
        general: Option<[f64; 9]>,
        velocity: [f64; 12],
    }

    fn case() -> impl Strategy<Value = Case> {
        (
            prop::array::uniform3(-1.0f64..1.0),
            -3.0f64..3.0,
            -3.0f64..3.0,
            prop::array::uniform3(-0.5f64..0.5),
            // Below 0.58 det F < 0.2 (the SVD); to 0.8 and above 1.15 the scaled
            // Newton steps; in between the plain ones.
            prop_oneof![
                0.3f64..0.6,
                0.6f64..0.8,
                0.8f64..1.15,
                1.15f64..2.0,
                0.98f64..1.02
            ],
            prop::option::weighted(0.15, prop::array::uniform9(-2.0f64..2.0)),
            prop::array::uniform12(-1.0f64..1.0),
        )
            .prop_map(
                |(axis, angle, guess_angle, stretch, scale, general, velocity)| Case {
                    axis,
                    angle,
                    guess_angle,
                    stretch: stretch.map(|s| s * s * s),
                    scale,
                    general,
                    velocity,
                },
            )
    }

    /// The lanes as the element pass compiles them: a `pulp` operation, for the best
    /// vector instructions the processor has.
    struct Vectorized<'a, F> {
        tets: [&'a Tet; LANES],
        x: &'a [[Point3<f64>; 4]; LANES],
        v: &'a [[Vector3<f64>; 4]; LANES],
        guesses: [&'a Matrix3<f64>; LANES],
        sink: F,
    }

    impl<F: FnMut(usize, Matrix3<f64>, &Corotated)> pulp::WithSimd for Vectorized<'_, F> {
        type Output = ();

        #[inline(always)]
        fn with_simd<S: pulp::Simd>(self, _simd: S) {
            corotated4(self.tets, self.x, self.v, self.guesses, self.sink)
        }
    }

    proptest! {
        /// Four elements at once give each element its scalar pass's rotation and
        /// corotated quantities, bit for bit (`==` on every `f64`, and NaN where the
        /// scalar pass has NaN), whichever way each element's polar iteration goes:
        /// the plain Newton steps, the scaled ones or the SVD of a nearly inverted
        /// element, mixed within one call; in both compiled forms.
        #[test]
        fn four_elements_at_once_are_four_scalar_passes(cases in prop::array::uniform4(case())) {
            let mesh = Mesh::cube(0.01, 1).unwrap();
            let tets: Vec<Tet> = mesh
                .tets
                .iter()
                .enumerate()
                .map(|(i, t)| Tet::new(i, *t, t.map(|n| mesh.nodes[n]), &Material::default()).unwrap())
                .collect();
            let tets: [&Tet; LANES] = [&tets[0], &tets[1], &tets[3], &tets[5]];
            let mut xs = [[Point3::origin(); 4]; LANES];
            let mut vs = [[Vector3::zeros(); 4]; LANES];
            let mut guesses = [Matrix3::identity(); LANES];
            for (l, c) in cases.iter().enumerate() {
                let axis = Unit::new_normalize(Vector3::from(c.axis) + Vector3::new(0.0, 0.0, 1e-3));
                let rot = Rotation3::from_axis_angle(&axis, c.angle);
                guesses[l] = *Rotation3::from_axis_angle(&axis, c.guess_angle).matrix();
                let s = c.stretch;
                let sym = Matrix3::new(
                    1.0 + s[0], s[1], s[2],
                    s[1], 1.0 - s[1], s[0],
                    s[2], s[0], 1.0 + s[2],
                ) * c.scale;
                let f = match c.general {
                    Some(m) => Matrix3::from_row_slice(&m),
                    None => rot.matrix() * sym,
                };
                for a in 0..4 {
                    let rest = tets[l].rest[a];
                    xs[l][a] = Point3::from(f * rest.coords) + Vector3::new(0.01, -0.02, 0.03);
                    vs[l][a] = Vector3::new(c.velocity[3 * a], c.velocity[3 * a + 1], c.velocity[3 * a + 2]);
                }
            }
            let guess_refs = [0, 1, 2, 3].map(|l| &guesses[l]);
            let want: Vec<(Matrix3<f64>, Corotated)> = (0..LANES)
                .map(|l| {
                    let f = tets[l].deformation_gradient(&xs[l]);
                    let r = Tet::rotation_from(&f, &guesses[l]);
                    (r, tets[l].corotated(&f, &vs[l], &r))
                })
                .collect();
            let bits = |(r, c): &(Matrix3<f64>, Corotated)| -> Vec<u64> {
                let vectors = c.forces.iter().chain(&c.kv).chain(&c.rotated_grads);
                r.iter()
                    .chain(vectors.flat_map(|v| v.iter()))
                    .chain([c.volume_ratio].iter())
                    .map(|x| x.to_bits())
                    .collect()
            };
            let mut got = Vec::new();
            corotated4(tets, &xs, &vs, guess_refs, |l, r, c| got.push((l, bits(&(r, *c)))));
            let mut vectorized = Vec::new();
            pulp::Arch::new().dispatch(Vectorized {
                tets,
                x: &xs,
                v: &vs,
                guesses: guess_refs,
                sink: |l, r, c: &Corotated| vectorized.push((l, bits(&(r, *c)))),
            });
            prop_assert_eq!(&vectorized, &got);
            let want: Vec<(usize, Vec<u64>)> = want.iter().enumerate().map(|(l, w)| (l, bits(w))).collect();
            prop_assert_eq!(got, want);
        }
    }
}
