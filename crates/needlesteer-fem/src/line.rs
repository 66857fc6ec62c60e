//! The shaft's line load: a force per unit length along a straight segment of the
//! needle's rest track, integrated exactly over the tetrahedra the segment crosses (SI
//! units).
//!
//! A load `q` per unit length along the rest segment `[a, b]` gives node `n` the
//! consistent load `q ∫ N_n(X(s)) ds`. The shape functions are linear inside each
//! tetrahedron, and a tetrahedron is convex, so a piece of the segment whose two ends
//! lie in one tetrahedron lies in it entirely, and the midpoint rule integrates `N_n`
//! over that piece exactly. [`segment_quadrature`] bisects the segment until every
//! piece has both ends in one tetrahedron, at most [`LINE_DEPTH`] times: a piece still
//! crossing a face then (at most `|b − a| / 2^LINE_DEPTH` long) takes its midpoint's
//! tetrahedron.

use crate::embedding::{locate_rest, Embedded};
use crate::Tissue;
use nalgebra::Point3;

/// Most bisections of a segment (pieces down to 1/64 of it).
pub const LINE_DEPTH: u32 = 6;

/// The quadrature of the rest segment `[a, b]` of `tissue`: each piece's midpoint,
/// embedded, with the piece's length over the segment's (the fractions sum to one).
/// Empty if an end is outside the body.
pub fn segment_quadrature(
    tissue: &Tissue,
    a: &Point3<f64>,
    b: &Point3<f64>,
) -> Vec<(Embedded, f64)> {
    let mut out = Vec::new();
    if let (Some(ea), Some(eb)) = (locate_rest(tissue, a), locate_rest(tissue, b)) {
        split(tissue, (a, &ea), (b, &eb), 1.0, LINE_DEPTH, &mut out);
    }
    out
}

/// Appends the pieces of `[a, b]` (a fraction `fraction` of the whole segment).
fn split(
    tissue: &Tissue,
    (a, ea): (&Point3<f64>, &Embedded),
    (b, eb): (&Point3<f64>, &Embedded),
    fraction: f64,
    depth: u32,
    out: &mut Vec<(Embedded, f64)>,
) {
    let mid = Point3::from((a.coords + b.coords) * 0.5);
    if ea.tet == eb.tet {
        // Barycentric weights are affine along the piece.
        let mut e = *ea;
        for (w, wb) in e.weights.iter_mut().zip(&eb.weights) {
            *w = 0.5 * (*w + wb);
        }
        out.push((e, fraction));
        return;
    }
    let Some(em) = locate_rest(tissue, &mid) else {
        return;
    };
    if depth == 0 {
        out.push((em, fraction));
        return;
    }
    split(tissue, (a, ea), (&mid, &em), 0.5 * fraction, depth - 1, out);
    split(tissue, (&mid, &em), (b, eb), 0.5 * fraction, depth - 1, out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Material;

    /// The node integrals `∫ N_n ds / |b − a|` of a segment crossing several tets at an
    /// oblique angle match a dense midpoint rule (4000 samples, each embedded), the
    /// fractions sum to one, and every piece's midpoint lies in its tet.
    #[test]
    fn segment_quadrature_integrates_the_shape_functions_over_the_tets_crossed() {
        let t = Tissue::paper_cube(4, Material::default()).unwrap();
        let (a, b) = (
            Point3::new(0.013, 0.021, 0.017),
            Point3::new(0.061, 0.047, 0.033),
        );
        let q = segment_quadrature(&t, &a, &b);
        let tets: std::collections::HashSet<usize> = q.iter().map(|(e, _)| e.tet).collect();
        assert!(tets.len() >= 4, "crosses {} tets", tets.len());
        assert!((q.iter().map(|(_, f)| f).sum::<f64>() - 1.0).abs() < 1e-12);
        let n = t.positions().len();
        let integrate = |points: &[(Embedded, f64)]| {
            let mut s = vec![0.0; n];
            for (e, f) in points {
                assert!(e.weights.iter().all(|w| *w >= -1e-9), "{:?}", e.weights);
                for (node, w) in e.nodes.iter().zip(&e.weights) {
                    s[*node] += f * w;
                }
            }
            s
        };
        let samples = 4000;
        let dense: Vec<(Embedded, f64)> = (0..samples)
            .map(|k| {
                let s = (k as f64 + 0.5) / samples as f64;
                let p = a + (b - a) * s;
                (locate_rest(&t, &p).unwrap(), 1.0 / samples as f64)
            })
            .collect();
        let (got, want) = (integrate(&q), integrate(&dense));
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 2e-4, "{g} vs {w}");
        }
        assert!(segment_quadrature(&t, &a, &Point3::new(0.2, 0.0, 0.0)).is_empty());
    }
}
