//! Why a point load cannot be mesh-converged, and a spread one can: the static
//! displacement under 1 N at an interior point of the paper's cube, on meshes of 6, 8,
//! 12 and 16 hexes per side, for the load at an embedded point (its tet's four nodes)
//! and spread over a ball of 1.25 cm ([`needlesteer_fem::Spread`]). The displacement
//! measured is the load's work-conjugate one (the point's, interpolated with the same
//! weights), the quantity that moves a needle tip.

use nalgebra::{Point3, Vector3};
use needlesteer_fem::embedding::locate_rest;
use needlesteer_fem::{Material, Spread, Tissue};

const CELLS: [usize; 4] = [6, 8, 12, 16];

/// Displacement (m) along the load, under 1 N along x at `c`, point or spread.
fn displacement(cells: usize, spread: Option<f64>) -> f64 {
    // The default (Figure 8) material; a static solve does not see its damping.
    let mut t = Tissue::paper_cube(cells, Material::default()).unwrap();
    let c = Point3::new(0.0437, 0.0613, 0.0521);
    let f = Vector3::new(1.0, 0.0, 0.0);
    let mut forces = vec![Vector3::zeros(); t.mesh().nodes.len()];
    let weights: Vec<(usize, f64)> = match spread {
        Some(r) => Spread::ball(&t, &c, r).unwrap().weights().to_vec(),
        None => {
            let e = locate_rest(&t, &c).unwrap();
            e.nodes.iter().copied().zip(e.weights).collect()
        }
    };
    for (n, w) in &weights {
        forces[*n] += f * *w;
    }
    t.solve_static(&forces).unwrap();
    let rest = &t.mesh().nodes;
    weights
        .iter()
        .map(|(n, w)| (t.positions()[*n] - rest[*n]).x * w)
        .sum()
}

/// Under a point load the displacement keeps growing with refinement (it has no
/// limit; measured +18 %, +31 %, +11 %); spread over a ball of 1.25 cm it changes by
/// less at every refinement, and by less than 10 % from 12 to 16 cells (+11 %, +10 %,
/// +6 %).
#[test]
fn a_spread_load_converges_where_a_point_load_does_not() {
    let point: Vec<f64> = CELLS.iter().map(|&n| displacement(n, None)).collect();
    let spread: Vec<f64> = CELLS
        .iter()
        .map(|&n| displacement(n, Some(0.0125)))
        .collect();
    eprintln!("cells {CELLS:?}\npoint  {point:?} m\nspread {spread:?} m");
    let change = |v: &[f64], i: usize| (v[i + 1] - v[i]).abs() / v[i + 1].abs();
    assert!(point.windows(2).all(|w| w[1] > w[0]), "point {point:?}");
    assert!(change(&spread, 2) < 0.10, "spread {spread:?}");
    for i in 0..3 {
        assert!(
            change(&spread, i) < change(&point, i),
            "{i}: {spread:?} vs {point:?}"
        );
    }
}
