//! Whether a triangle and an axis-aligned box share a point: the separating-axis test
//! (Akenine-Möller) on the box's three face normals, the triangle's normal and the nine
//! edge cross products. Lengths in any unit, world coordinates.

use nalgebra::{Point3, Vector3};
use needlesteer_math::Aabb;

/// Whether the closed triangle `t` and the closed box share a point (up to rounding: a
/// caller that must not miss a contact grows the box by a small slack first).
pub fn triangle_touches_box(t: &[Point3<f64>; 3], aabb: &Aabb) -> bool {
    let c = aabb.center();
    let h = aabb.half_extents();
    let v = t.map(|p| p - c);
    let e = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];
    let separated = |axis: &Vector3<f64>| {
        let (lo, hi) = v
            .iter()
            .map(|p| p.dot(axis))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
                (lo.min(d), hi.max(d))
            });
        let r = h.x * axis.x.abs() + h.y * axis.y.abs() + h.z * axis.z.abs();
        lo > r || hi < -r
    };
    // The box's face normals: the triangle's bounding box against the box.
    for i in 0..3 {
        let (lo, hi) = (
            v[0][i].min(v[1][i]).min(v[2][i]),
            v[0][i].max(v[1][i]).max(v[2][i]),
        );
        if lo > h[i] || hi < -h[i] {
            return false;
        }
    }
    if separated(&e[0].cross(&e[1])) {
        return false;
    }
    for edge in &e {
        for axis in [Vector3::x(), Vector3::y(), Vector3::z()] {
            if separated(&axis.cross(edge)) {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Against dense sampling: a box that holds a sampled point of the triangle is
    /// touched; a touched box is within a sampling step of the triangle.
    #[test]
    fn agrees_with_dense_sampling() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let mut p = || Point3::new(rng.random(), rng.random(), rng.random()) * 2.0;
        for _ in 0..3000 {
            let t = [p(), p(), p()];
            let (a, b) = (p(), p());
            let aabb = Aabb::new(a.inf(&b), a.sup(&b));
            let n = 60;
            let mut hit = false;
            let mut nearest = f64::INFINITY;
            for i in 0..=n {
                for j in 0..=(n - i) {
                    let (u, w) = (i as f64 / n as f64, j as f64 / n as f64);
                    let q = t[0] + (t[1] - t[0]) * u + (t[2] - t[0]) * w;
                    hit |= aabb.contains_point(&q);
                    nearest = nearest.min(aabb.distance_to_point(&q));
                }
            }
            let longest = (0..3)
                .map(|k| (t[(k + 1) % 3] - t[k]).norm())
                .fold(0.0, f64::max);
            let touches = triangle_touches_box(&t, &aabb);
            if hit {
                assert!(touches, "{t:?} {aabb:?}");
            }
            if touches {
                assert!(
                    nearest <= 2.0 * longest / n as f64,
                    "{t:?} {aabb:?} {nearest}"
                );
            }
        }
    }
}
